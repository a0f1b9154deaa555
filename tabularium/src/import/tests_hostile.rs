//! Hostile models: lengths that claim gigabytes, numbers that overflow to infinity, offsets past
//! the data, animation keys that point nowhere. Each is an error naming its place, found before
//! anything of the claimed size is allocated.

use gltf::json::Value;

use super::tests::{err, err_bytes, json, triangle};

/// A GLB of `json_text` whose header and chunk lengths are as given.
fn glb_claiming(total: u32, json_len: u32, json_text: &[u8]) -> Vec<u8> {
    let mut glb = b"glTF".to_vec();
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&total.to_le_bytes());
    glb.extend_from_slice(&json_len.to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(json_text);
    glb
}

#[test]
fn four_gigabyte_length_fields_are_refused_without_allocating_them() {
    let text = br#"{"asset":{"version":"2.0"}}   "#;
    // The container says 4 GB.
    let e = err_bytes(&glb_claiming(u32::MAX, text.len() as u32, text));
    assert!(e.contains("GLB header declares 4294967295 bytes"), "{e}");
    // The JSON chunk says 4 GB.
    let n = 20 + text.len() as u32;
    let e = err_bytes(&glb_claiming(n, u32::MAX, text));
    assert!(e.contains("declares 4294967295 bytes"), "{e}");
    // A buffer says 4 GB; its data URI holds 68 bytes.
    let mut v = triangle();
    v["buffers"][0]["byteLength"] = Value::from(u64::from(u32::MAX));
    let e = err(&v);
    assert!(
        e.contains("buffers[0]") && e.contains("byteLength is 4294967295"),
        "{e}"
    );
    // A buffer view and an accessor that reach 4 GB into a small buffer.
    let mut v = triangle();
    v["bufferViews"][0]["byteOffset"] = Value::from(u64::from(u32::MAX));
    let e = err(&v);
    assert!(
        e.contains("bufferViews[0]") && e.contains("exceed buffers[0]"),
        "{e}"
    );
    let mut v = triangle();
    v["accessors"][0]["byteOffset"] = Value::from(u64::from(u32::MAX) - 3);
    let e = err(&v);
    assert!(
        e.contains("accessors[0]") && e.contains("exceeds bufferViews[0]"),
        "{e}"
    );
    // An accessor of 2^32 elements with no buffer view (zero-filled): the element limit refuses it
    // before the zeroes are allocated.
    let mut v = triangle();
    v["accessors"][0]
        .as_object_mut()
        .expect("accessor")
        .remove("bufferView");
    v["accessors"][0]["count"] = Value::from(1u64 << 32);
    let e = err(&v);
    assert!(e.contains("exceeds the import limit"), "{e}");
}

#[test]
fn numbers_that_overflow_to_infinity_are_named() {
    // JSON has no NaN or infinity: 1e39 overflows f32. Each field is named.
    type Edit<'a> = (&'a str, &'a dyn Fn(&mut Value));
    let cases: [Edit<'_>; 5] = [
        ("nodes[0]", &|v| {
            v["nodes"][0]["translation"] = json("[1e39, 0, 0]")
        }),
        ("nodes[0]", &|v| {
            v["nodes"][0]["scale"] = json("[1, -1e39, 1]")
        }),
        ("nodes[0].matrix", &|v| {
            v["nodes"][0]["matrix"] = json("[1,0,0,0, 0,1,0,0, 0,0,1,0, 1e39,0,0,1]");
            v["nodes"][0]
                .as_object_mut()
                .expect("node")
                .remove("translation");
        }),
        ("materials[0].pbrMetallicRoughness.baseColorFactor", &|v| {
            v["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = json("[1e39, 0, 0, 1]")
        }),
        ("materials[0].emissiveFactor", &|v| {
            v["materials"][0]["emissiveFactor"] = json("[0, 1e39, 0]")
        }),
    ];
    for (place, edit) in cases {
        let mut v = triangle();
        edit(&mut v);
        let e = err(&v);
        assert!(e.contains(place) && e.contains("finite"), "{place}: {e}");
    }
    // A zero rotation is no rotation.
    let mut v = triangle();
    v["nodes"][0]["rotation"] = json("[0, 0, 0, 0]");
    let e = err(&v);
    assert!(e.contains("nodes[0].rotation"), "{e}");
}

#[test]
fn a_node_two_scenes_and_an_animation_cannot_reach_is_named() {
    let mut v = triangle();
    v["scene"] = Value::from(3);
    let e = err(&v);
    assert!(e.contains("scene"), "{e}");
    let mut v = triangle();
    v["nodes"][0]["children"] = json("[0]");
    let e = err(&v);
    assert!(e.contains("cycle"), "{e}");
    // A camera index past the cameras: gltf-json's validation names it.
    let mut v = triangle();
    v["nodes"][0]["camera"] = Value::from(4);
    let e = err(&v);
    assert!(e.contains("nodes[0].camera"), "{e}");
}

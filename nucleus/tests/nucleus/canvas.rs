//! Procedural textures: texture tabulae draw with the ALI canvas (tiny-skia) in `_texture_`, and
//! the pictures match the seed's test textures drawn by `examples/make_test_textures.rs`; misuse is
//! a clear error.

use ermes::{SgMessage, SgNodeDesc, TextureDesc};
use nucleus::{Nucleus, NucleusLimits};

use super::{channel, sg};

const TEXTURES: [(&str, &str); 4] = [
    ("TexAlpha", "TextureAlpha"),
    ("TexRefImage", "TextureRefImage"),
    ("TexGrid", "TextureRefGrid"),
    ("TexSpot", "TextureYellowSpot"),
];

fn gallery(file: &str) -> String {
    let path = format!(
        "{}/../channels/002-gallery/gallery/{file}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn run(name: &str, files: &[(&str, &str)]) -> Result<Vec<SgMessage>, String> {
    let ch = channel(name, files);
    let serial = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let mut n = Nucleus::new(ch.tabularium, NucleusLimits::default());
    n.start(serial).map_err(|e| e.to_string())?;
    Ok(sg(&mut n))
}

#[test]
fn texture_tabulae_paint_the_seed_test_textures() {
    let mut root =
        String::from("#include \"ali.h\"\n#include \"lib.h\"\nvoid _new_() {\n    u32 t;\n");
    let mut files: Vec<(String, String)> = Vec::new();
    for (tabula, _) in TEXTURES {
        root.push_str(&format!(
            "    t = ALI_SgCreateNode(UM_SG_TEXTURE);\n    ALI_SgTextureFromTabula(t, UM_TAB_lib_{tabula});\n    ALI_SgInitialize(t);\n"
        ));
        files.push((format!("{tabula}.c"), gallery(&format!("{tabula}.c"))));
    }
    root.push_str("}\n");
    let mut all: Vec<(&str, &str)> = vec![("Root.c", &root)];
    all.extend(files.iter().map(|(f, s)| (f.as_str(), s.as_str())));
    let msgs = run("canvas-seed", &all).expect("start");
    let painted: Vec<&TextureDesc> = msgs
        .iter()
        .filter_map(|m| match m.set_desc() {
            Some(SgNodeDesc::Texture(t)) => Some(t),
            _ => None,
        })
        .collect();
    assert_eq!(painted.len(), 4);
    for ((tabula, png), got) in TEXTURES.iter().zip(painted) {
        let path = format!(
            "{}/../channels/001-boxes/zsmpl_library/{png}.png",
            env!("CARGO_MANIFEST_DIR")
        );
        let want = image::open(&path).expect("png").to_rgba8();
        assert_eq!((got.width, got.height), want.dimensions(), "{tabula}");
        let mut worst = 0u8;
        let mut off = 0usize;
        for (a, b) in got.rgba8.iter().zip(want.as_raw()) {
            let d = a.abs_diff(*b);
            worst = worst.max(d);
            if d > 0 {
                off += 1;
            }
        }
        // The same drawing in the same rasteriser; coordinates and colours pass through f64 in
        // Carmina instead of f32, so an anti-aliased edge pixel may differ by a level.
        assert!(worst <= 2, "{tabula}: a channel differs by {worst}");
        assert!(
            off * 100 <= got.rgba8.len(),
            "{tabula}: {off} channels differ"
        );
    }
}

#[test]
fn a_texture_tabula_may_only_draw() {
    let root = "#include \"ali.h\"\nvoid _new_() {}\n";
    let sneaky = r#"
#include "ali.h"
u32 _texture_() {
    u32 c = ALI_CanvasCreate(8, 8);
    ALI_SgCreateNode(UM_SG_MESH);
    return c;
}
"#;
    let err =
        run("canvas-sneaky", &[("Root.c", root), ("Sneaky.c", sneaky)]).expect_err("scene call");
    assert!(err.contains("lib/Sneaky"), "{err}");
    assert!(err.contains("only the ALI_Canvas* functions"), "{err}");
    let lost = r#"
#include "ali.h"
u32 _texture_() { ALI_CanvasCreate(8, 8); return 7; }
"#;
    let err = run("canvas-lost", &[("Root.c", root), ("Lost.c", lost)]).expect_err("bad handle");
    assert!(err.contains("canvas 7 does not exist"), "{err}");
    for (name, body, want) in [
        ("huge", "ALI_CanvasCreate(5000, 8);", "not within 1..4096"),
        (
            "colour",
            "u32 c = ALI_CanvasCreate(8, 8); ALI_CanvasFill(c, 2.0, 0, 0, 1);",
            "within 0..1",
        ),
        (
            "nan",
            "u32 c = ALI_CanvasCreate(8, 8); ALI_CanvasRect(c, 0.0 / 0.0, 0, 1, 1, 0, 0, 0, 1);",
            "must be finite",
        ),
        (
            "path",
            "u32 c = ALI_CanvasCreate(8, 8); ALI_CanvasFillPath(c, 0, 0, 0, 1);",
            "the path is empty",
        ),
        (
            "stops",
            "u32 c = ALI_CanvasCreate(8, 8); ALI_CanvasGradientStop(c, 0.0, 0, 0, 0, 1); ALI_CanvasRadialGradient(c, 4, 4, 4, 0, 0, 8, 8);",
            "at least two stops",
        ),
    ] {
        let src = format!("#include \"ali.h\"\nu32 _texture_() {{ {body} return 0; }}\n");
        let err = run(
            &format!("canvas-{name}"),
            &[("Root.c", root), ("Bad.c", &src)],
        )
        .expect_err(name);
        assert!(err.contains(want), "{name}: {err}");
        assert!(err.contains("ALI_Canvas"), "{name}: {err}");
    }
}

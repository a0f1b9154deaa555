//! Integration tests of the Nucleus: legions in scratch folders, run through Psaltria, checked by the
//! Ermes scene-graph messages they produce.

#[path = "nucleus/ali_models.rs"]
mod ali_models;
#[path = "nucleus/canvas.rs"]
mod canvas;
#[path = "nucleus/cellula.rs"]
mod cellula;
#[path = "nucleus/detail.rs"]
mod detail;
#[path = "nucleus/generation.rs"]
mod generation;
#[path = "nucleus/precision.rs"]
mod precision;
#[path = "nucleus/visitors.rs"]
mod visitors;

use std::path::PathBuf;

use ermes::{Message, NodeId, SgMessage, SgNodeDesc, SgNodeKind, Tick};
use nucleus::{Channel, Nucleus, NucleusError, NucleusLimits};

/// Writes a channel with one legion `lib` holding `files` (name, contents), and loads it.
fn channel<B: AsRef<[u8]>>(name: &str, files: &[(&str, B)]) -> Channel {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("nucleus-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("lib")).expect("mkdir");
    std::fs::write(
        dir.join("channel.toml"),
        "number = 9\ntitle = \"test\"\nroot = \"lib/Root\"\n",
    )
    .expect("write");
    for (file, contents) in files {
        std::fs::write(dir.join("lib").join(file), contents).expect("write");
    }
    Channel::load(&dir).expect("load channel")
}

fn start(ch: Channel) -> Result<Nucleus, NucleusError> {
    let root = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let mut n = Nucleus::new(ch.tabularium, NucleusLimits::default());
    n.start(root)?;
    Ok(n)
}

fn sg(n: &mut Nucleus) -> Vec<SgMessage> {
    n.drain_specus()
        .into_iter()
        .filter_map(|e| match e.body {
            Message::Sg(m) => Some(m),
            _ => None,
        })
        .collect()
}

const CHILD: &str = r#"
#include "ali.h"
void _new_() {
    u32 m = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgSetTranslation(m, ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION), 0, 0);
    ALI_SgInitialize(m);
    ALI_SgAttach(m, UM_SG_CELLULA);
}
"#;

#[test]
fn instancing_builds_cellula_groups_and_passes_parameters() {
    let root = r#"
#include "ali.h"
#include "lib.h"
void _new_() {
    int i;
    for (i = 0; i < 3; i++) {
        ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 10 * i);
        ALI_InstanceTranslatedCellula(UM_TAB_lib_Child, false, i, 0, 0);
    }
}
"#;
    let mut n = start(channel("inst", &[("Root.c", root), ("Child.c", CHILD)])).expect("start");
    assert_eq!(n.instance_count(), 4);
    let msgs = sg(&mut n);
    // Each instance gets a cellula group attached to its parent's group; the root's hangs from ROOT.
    let groups: Vec<NodeId> = msgs
        .iter()
        .filter_map(|m| match m {
            SgMessage::CreateSgNode {
                id,
                kind: SgNodeKind::Group,
            } => Some(*id),
            _ => None,
        })
        .collect();
    assert_eq!(groups.len(), 4);
    assert!(msgs.contains(&SgMessage::AttachSgNodeToSgNode {
        child: groups[0],
        parent: NodeId::ROOT
    }));
    for g in &groups[1..] {
        assert!(msgs.contains(&SgMessage::AttachSgNodeToSgNode {
            child: *g,
            parent: groups[0]
        }));
    }
    // Children got their own parameter (x = 10 * i) and their cellula translation (i, 0, 0).
    let mesh_x: Vec<f64> = msgs
        .iter()
        .filter_map(|m| match m.set_desc() {
            Some(SgNodeDesc::Mesh { transform }) => Some(transform.translation[0]),
            _ => None,
        })
        .collect();
    assert_eq!(mesh_x, vec![0.0, 10.0, 20.0]);
    let group_x: Vec<f64> = msgs
        .iter()
        .filter_map(|m| match m.set_desc() {
            Some(SgNodeDesc::Group { transform }) => Some(transform.translation[0]),
            _ => None,
        })
        .collect();
    assert_eq!(group_x, vec![0.0, 0.0, 1.0, 2.0]);
    // Every node is created before it is set, set before initialised.
    for (i, m) in msgs.iter().enumerate() {
        if let SgMessage::InitializeSgNode { id } = m {
            assert!(
                msgs[..i]
                    .iter()
                    .any(|p| matches!(p, SgMessage::SetSgNode { id: s, .. } if s == id))
            );
        }
    }
}

#[test]
fn tabulae_without_tick_handlers_execute_nothing_on_ticks() {
    let mut n = start(channel("idle", &[("Root.c", CHILD)])).expect("start");
    let before = n.instructions_executed();
    assert!(before > 0);
    for frame in 0..10 {
        n.tick(Tick {
            frame,
            time_s: frame as f64,
        })
        .expect("tick");
    }
    assert_eq!(n.instructions_executed(), before);
    sg(&mut n);
    n.tick(Tick {
        frame: 10,
        time_s: 10.0,
    })
    .expect("tick");
    assert!(
        sg(&mut n).is_empty(),
        "an idle tick produced scene messages"
    );
}

#[test]
fn tick_handlers_run_with_the_simulation_time_and_keep_state() {
    let root = r#"
#include "ali.h"
u32 cam; int ticks;
void _new_() { cam = ALI_SgCreateNode(UM_SG_CAMERA); ALI_SgCamera(cam, 0, -5, 2, 0, 0, 0, 40); ALI_SgInitialize(cam); ALI_SgAttach(cam, UM_SG_ROOT); }
void _tick_(f64 t) { ticks++; ALI_SgCamera(cam, t, -5, 2, 0, 0, 0, 40 + ticks); ALI_SgInitialize(cam); }
"#;
    let mut n = start(channel("tick", &[("Root.c", root)])).expect("start");
    sg(&mut n);
    n.tick(Tick {
        frame: 0,
        time_s: 1.5,
    })
    .expect("tick");
    n.tick(Tick {
        frame: 1,
        time_s: 2.5,
    })
    .expect("tick");
    let cams: Vec<(f64, f32)> = sg(&mut n)
        .into_iter()
        .filter_map(|m| match m.set_desc() {
            Some(SgNodeDesc::Camera(c)) => Some((c.eye[0], c.fov_y_deg)),
            _ => None,
        })
        .collect();
    assert_eq!(cams, vec![(1.5, 41.0), (2.5, 42.0)]);
}

#[test]
fn misuse_of_ali_stops_the_tabula_with_a_clear_error() {
    let cases = [
        ("ALI_SgCreateNode(99);", "node kind 99"),
        (
            "ALI_SgAddTriangle(ALI_SgCreateNode(UM_SG_PRIMITIVES), 0, 1, 2);",
            "vertex index 0 out of range",
        ),
        (
            "ALI_SgMaterialColor(ALI_SgCreateNode(UM_SG_MESH), 1, 1, 1, 1, 1);",
            "expected a material node",
        ),
        (
            "ALI_SgAttach(12345, UM_SG_ROOT);",
            "node#12345 does not exist",
        ),
        (
            "ALI_InstanceTranslatedCellula(77, false, 0, 0, 0);",
            "no tabula with serial #77",
        ),
        (
            "ALI_SgCamera(ALI_SgCreateNode(UM_SG_CAMERA), 0, 0, 0, 0, 0, 0, 50);",
            "eye and target coincide",
        ),
        (
            "ALI_SgSetTranslation(ALI_SgCreateNode(UM_SG_MESH), 0.0 / 0.0, 0, 0);",
            "must be finite",
        ),
        (
            "ALI_SgCamera(ALI_SgCreateNode(UM_SG_CAMERA), 1, 2, 10, 1, 2, 0, 50);",
            "along its up axis",
        ),
    ];
    for (i, (body, expect)) in cases.iter().enumerate() {
        let src = format!("#include \"ali.h\"\nvoid _new_() {{\n    {body}\n}}\n");
        let err = start(channel(&format!("misuse{i}"), &[("Root.c", &src)])).expect_err(body);
        let msg = err.to_string();
        assert!(msg.contains(expect), "{body}: {msg}");
        assert!(msg.contains("lib/Root"), "the tabula is not named: {msg}");
        assert!(msg.contains(":3:"), "no source line in: {msg}");
    }
}

#[test]
fn undeclared_host_functions_and_wrong_signatures_are_refused() {
    let src = "void ALI_Teleport(int x);\nvoid _new_() { ALI_Teleport(1); }\n";
    let err = start(channel("unknown-host", &[("Root.c", src)])).expect_err("unknown");
    assert!(
        err.to_string()
            .contains("`ALI_Teleport`, which is not an ALI host function"),
        "{err}"
    );
    let src = "void ALI_SgAttach(int a);\nvoid _new_() { ALI_SgAttach(1); }\n";
    let err = start(channel("bad-sig", &[("Root.c", src)])).expect_err("signature");
    assert!(err.to_string().contains("wrong signature"), "{err}");
}

#[test]
fn a_tabula_cannot_touch_another_tabulas_nodes() {
    let root = r#"
#include "ali.h"
#include "lib.h"
u32 mine;
void _new_() {
    mine = ALI_SgCreateNode(UM_SG_GROUP);
    ALI_SetTabulaParamInt(UM_VB_MESS_TEXTURE, mine);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Thief, false, 0, 0, 0);
}
"#;
    let thief = "#include \"ali.h\"\nvoid _new_() {\n  ALI_SgSetTranslation(ALI_GetTabulaParamInt(UM_VB_MESS_TEXTURE), 1, 2, 3);\n}\n";
    let err =
        start(channel("thief", &[("Root.c", root), ("Thief.c", thief)])).expect_err("must refuse");
    assert!(
        err.to_string().contains("belongs to another tabula"),
        "{err}"
    );
    assert!(err.to_string().contains("lib/Thief"), "{err}");
}

#[test]
fn the_generated_ali_header_declares_every_function() {
    let h = nucleus::ali::ali_header();
    for f in nucleus::ali::ALI_FUNCTIONS {
        assert!(h.contains(&format!(" {}(", f.name)), "{} missing", f.name);
    }
}

#[test]
fn a_tabula_can_hide_its_nodes_and_its_cellula() {
    let root = "#include \"ali.h\"\nvoid _new_() {\n  u32 g = ALI_SgCreateNode(UM_SG_GROUP);\n  ALI_SgSetVisible(g, 0);\n  ALI_SgSetVisible(UM_SG_CELLULA, false);\n}\n";
    let mut n = start(channel("visible", &[("Root.c", root)])).expect("start");
    let hidden: Vec<(NodeId, bool)> = sg(&mut n)
        .into_iter()
        .filter_map(|m| match m {
            SgMessage::SetSgNodeVisible { id, visible } => Some((id, visible)),
            _ => None,
        })
        .collect();
    assert_eq!(hidden, vec![(NodeId(2), false), (NodeId(1), false)]);
}

#[test]
fn the_psaltria_reference_page_lists_every_ali_function_and_constant() {
    let page = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../psaltria/README.md"
    ))
    .expect("psaltria/README.md");
    for f in nucleus::ali::ALI_FUNCTIONS {
        assert!(
            page.contains(&format!("`{}`", f.name)),
            "psaltria/README.md does not list {}",
            f.name
        );
        assert!(
            page.contains(f.doc),
            "psaltria/README.md has a stale description of {}",
            f.name
        );
    }
    for (name, value, _) in nucleus::ali::ALI_CONSTANTS {
        assert!(
            page.contains(&format!("| `{name}` | `{value}` |")),
            "psaltria/README.md does not list {name} = {value}"
        );
    }
}

#[test]
fn point_and_spot_lights_are_sent_with_their_parameters() {
    let root = r#"
#include "ali.h"
void _new_() {
    u32 p = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightPoint(p, 1.5e11, -2.0, 3.25, 1.0, 0.5, 0.25, 1.0, 0.125, 0.0625);
    ALI_SgInitialize(p);
    u32 s = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightSpot(s, 0, 0, 10, 0, 0, -1, 2, 2, 2, 30, 8, 1, 0, 0);
    ALI_SgInitialize(s);
}
"#;
    let mut n = start(channel("lights", &[("Root.c", root)])).expect("start");
    let lights: Vec<ermes::LightDesc> = sg(&mut n)
        .iter()
        .filter_map(|m| match m.set_desc() {
            Some(SgNodeDesc::Light(l)) => Some(*l),
            _ => None,
        })
        .collect();
    assert_eq!(
        lights,
        vec![
            ermes::LightDesc::Point {
                position: [1.5e11, -2.0, 3.25],
                color: [1.0, 0.5, 0.25],
                attenuation: [1.0, 0.125, 0.0625],
            },
            ermes::LightDesc::Spot {
                position: [0.0, 0.0, 10.0],
                direction: [0.0, 0.0, -1.0],
                color: [2.0; 3],
                cutoff_deg: 30.0,
                exponent: 8.0,
                attenuation: [1.0, 0.0, 0.0],
            },
        ]
    );
}

#[test]
fn bad_point_and_spot_lights_stop_the_tabula_with_a_clear_error() {
    let cases = [
        (
            "ALI_SgLightPoint(ALI_SgCreateNode(UM_SG_LIGHT), 0, 0, 0, 1, 1, 1, 0, 0, 0);",
            "not all zero",
        ),
        (
            "ALI_SgLightPoint(ALI_SgCreateNode(UM_SG_MESH), 0, 0, 0, 1, 1, 1, 1, 0, 0);",
            "expected a light node",
        ),
        (
            "ALI_SgLightSpot(ALI_SgCreateNode(UM_SG_LIGHT), 0, 0, 0, 0, 0, -1, 1, 1, 1, 120, 1, 1, 0, 0);",
            "spot cutoff 120",
        ),
        (
            "ALI_SgLightSpot(ALI_SgCreateNode(UM_SG_LIGHT), 0, 0, 0, 0, 0, 0, 1, 1, 1, 30, 1, 1, 0, 0);",
            "non-zero direction",
        ),
        (
            "ALI_SgLightSpot(ALI_SgCreateNode(UM_SG_LIGHT), 0, 0, 0, 0, 0, -1, 1, 1, 1, 30, -2, 1, 0, 0);",
            "spot exponent -2",
        ),
    ];
    for (i, (body, expect)) in cases.iter().enumerate() {
        let src = format!("#include \"ali.h\"\nvoid _new_() {{\n    {body}\n}}\n");
        let err = start(channel(&format!("badlight{i}"), &[("Root.c", &src)])).expect_err(body);
        let msg = err.to_string();
        assert!(msg.contains(expect), "{body}: {msg}");
        assert!(msg.contains("lib/Root"), "the tabula is not named: {msg}");
    }
}

#[test]
fn texture_roles_are_sent_and_bad_ones_stop_the_tabula_with_a_clear_error() {
    let root = r#"
#include "ali.h"
void _new_() {
    u32 t = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgTextureMetallicRoughness(t, 0.75, 0.5);
    ALI_SgInitialize(t);
    ALI_SgAttach(t, UM_SG_CELLULA);
    t = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgTextureRole(t, UM_SG_TEXTURE_OCCLUSION, 0.25);
    ALI_SgTextureUv(t, 1, 0.5, 0.25, 1.5, 2.0, 4.0);
    ALI_SgInitialize(t);
    ALI_SgAttach(t, UM_SG_CELLULA);
}
"#;
    let mut n = start(channel("roles", &[("Root.c", root)])).expect("start");
    let textures: Vec<_> = sg(&mut n)
        .into_iter()
        .filter_map(|m| match m {
            SgMessage::SetSgNode { desc, .. } => match *desc {
                SgNodeDesc::Texture(t) => Some((t.role, t.uv)),
                _ => None,
            },
            _ => None,
        })
        .collect();
    assert_eq!(
        textures,
        vec![
            (
                ermes::TextureRole::MetallicRoughness {
                    metallic: 0.75,
                    roughness: 0.5
                },
                ermes::UvMapping::default()
            ),
            (
                ermes::TextureRole::Occlusion { strength: 0.25 },
                ermes::UvMapping {
                    set: 1,
                    offset: [0.5, 0.25],
                    rotation: 1.5,
                    scale: [2.0, 4.0]
                }
            ),
        ]
    );
    let cases = [
        (
            "ALI_SgTextureMetallicRoughness(ALI_SgCreateNode(UM_SG_TEXTURE), 1.5, 0.5);",
            "must be in 0..1, got 1.5 and 0.5",
        ),
        (
            "float z = 0.0; ALI_SgTextureMetallicRoughness(ALI_SgCreateNode(UM_SG_TEXTURE), 0.5, z / z);",
            "must be finite",
        ),
        (
            "ALI_SgTextureMetallicRoughness(ALI_SgCreateNode(UM_SG_MATERIAL), 0.5, 0.5);",
            "expected an image texture node",
        ),
        (
            "ALI_SgTextureRole(ALI_SgCreateNode(UM_SG_TEXTURE), 9, 0.5);",
            "role 9",
        ),
        (
            "ALI_SgTextureUv(ALI_SgCreateNode(UM_SG_TEXTURE), 2, 0, 0, 0, 1, 1);",
            "UV set 2 is not 0 or 1",
        ),
        (
            "ALI_SgTextureUv(ALI_SgCreateNode(UM_SG_TEXTURE), 0, 0, 0, 0, 1e300, 1);",
            "must be finite",
        ),
        (
            "ALI_SgTextureUv(ALI_SgCreateNode(UM_SG_MATERIAL), 0, 0, 0, 0, 1, 1);",
            "expected an image texture node",
        ),
    ];
    for (i, (body, expect)) in cases.iter().enumerate() {
        let src = format!("#include \"ali.h\"\nvoid _new_() {{\n    {body}\n}}\n");
        let err = start(channel(&format!("badrole{i}"), &[("Root.c", &src)])).expect_err(body);
        let msg = err.to_string();
        assert!(msg.contains(expect), "{body}: {msg}");
        assert!(msg.contains("lib/Root"), "the tabula is not named: {msg}");
    }
}

#[test]
fn lighters_are_sent_and_bad_ones_stop_the_tabula_with_a_clear_error() {
    let root = r#"
#include "ali.h"
void _new_() {
    u32 l = ALI_SgCreateNode(UM_SG_LIGHTER);
    ALI_SgLighter(l, 6, 2048, UM_SG_SH_HAMMERSLEY, UM_SG_SH_UNSHADOWED);
    ALI_SgLighterSky(l, 0.25, 0.5, 1.0);
    ALI_SgLighterBounces(l, 3);
    ALI_SgLighterSubdivide(l, 0.25);
    ALI_SgInitialize(l);
    ALI_SgAttach(l, UM_SG_CELLULA);
    l = ALI_SgCreateNode(UM_SG_LIGHTER);
    ALI_SgLighterEnvironment(l, 1, 2, 3, 4, 5, 6, 0, 0.5, 0);
    ALI_SgLighterEnvironmentMap(l, 2.5);
    ALI_SgInitialize(l);
    ALI_SgAttach(l, UM_SG_CELLULA);
}
"#;
    let mut n = start(channel("lighter", &[("Root.c", root)])).expect("start");
    let sent: Vec<_> = sg(&mut n)
        .into_iter()
        .filter_map(|m| match m {
            SgMessage::SetSgNode { desc, .. } => match *desc {
                SgNodeDesc::Lighter(l) => Some(l),
                _ => None,
            },
            _ => None,
        })
        .collect();
    let sky = [0.25, 0.5, 1.0];
    assert_eq!(
        sent,
        [
            ermes::LighterDesc {
                order: 6,
                samples: 2048,
                sampling: ermes::ShSampling::Hammersley,
                transfer: ermes::ShTransfer::Unshadowed,
                bounces: 3,
                max_edge: 0.25,
                sky,
                horizon: sky,
                ground: sky,
                ..ermes::LighterDesc::default()
            },
            ermes::LighterDesc {
                sky: [1.0, 2.0, 3.0],
                horizon: [4.0, 5.0, 6.0],
                ground: [0.0, 0.5, 0.0],
                environment_scale: 2.5,
                ..ermes::LighterDesc::default()
            }
        ]
    );
    let cases = [
        (
            "ALI_SgLighter(ALI_SgCreateNode(UM_SG_LIGHTER), 9, 1024, 0, 1);",
            "SH order 9",
        ),
        (
            "ALI_SgLighter(ALI_SgCreateNode(UM_SG_LIGHTER), 4, 8, 0, 1);",
            "SH sample count 8",
        ),
        (
            "ALI_SgLighter(ALI_SgCreateNode(UM_SG_LIGHTER), 4, 1024, 2, 1);",
            "SH sampling 2",
        ),
        (
            "ALI_SgLighter(ALI_SgCreateNode(UM_SG_LIGHTER), 4, 1024, 0, 5);",
            "SH transfer 5",
        ),
        (
            "ALI_SgLighter(ALI_SgCreateNode(UM_SG_GROUP), 4, 1024, 0, 1);",
            "expected a lighter node",
        ),
        (
            "ALI_SgLighterSky(ALI_SgCreateNode(UM_SG_LIGHTER), 0, -1, 0);",
            "must not be negative",
        ),
        (
            "ALI_SgLighterSky(ALI_SgCreateNode(UM_SG_LIGHTER), 0, 0.0 / 0.0, 0);",
            "sky radiance",
        ),
        (
            "ALI_SgLighterEnvironment(ALI_SgCreateNode(UM_SG_LIGHTER), 1, 1, 1, 1, 1, 1, 0, 0, -2);",
            "must not be negative",
        ),
        (
            "ALI_SgLighterBounces(ALI_SgCreateNode(UM_SG_LIGHTER), 5);",
            "SH bounces 5",
        ),
        (
            "ALI_SgLighterSubdivide(ALI_SgCreateNode(UM_SG_LIGHTER), -0.5);",
            "longest edge -0.5 m must be >= 0",
        ),
        (
            "ALI_SgLighterSubdivide(ALI_SgCreateNode(UM_SG_LIGHTER), 0.0 / 0.0);",
            "the longest edge",
        ),
        (
            "ALI_SgLighterEnvironmentMap(ALI_SgCreateNode(UM_SG_LIGHTER), -1);",
            "environment map scale -1 must be >= 0",
        ),
        (
            "ALI_SgLighterEnvironmentMap(ALI_SgCreateNode(UM_SG_LIGHTER), 1.0 / 0.0);",
            "the environment map's scale",
        ),
    ];
    for (i, (body, expect)) in cases.iter().enumerate() {
        let src = format!("#include \"ali.h\"\nvoid _new_() {{\n    {body}\n}}\n");
        let err = start(channel(&format!("badlighter{i}"), &[("Root.c", &src)])).expect_err(body);
        let msg = err.to_string();
        assert!(msg.contains(expect), "{body}: {msg}");
        assert!(msg.contains("lib/Root"), "the tabula is not named: {msg}");
    }
}

#[test]
fn fog_nodes_and_texture_combinations_are_sent() {
    let root = r#"
#include "ali.h"
void _new_() {
    u32 g = ALI_SgCreateNode(UM_SG_GROUP);
    u32 fog = ALI_SgCreateNode(UM_SG_FOG);
    ALI_SgFog(fog, UM_SG_FOG_EXP2, 0, 0, 0.125, 0.5, 0.25, 1);
    ALI_SgInitialize(fog);
    ALI_SgInitialize(g);
    ALI_SgAttach(fog, g);
    u32 m = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialCombine(m, UM_TEXT_F_AM_DECAL);
    ALI_SgInitialize(m);
}
"#;
    let mut n = start(channel("fog", &[("Root.c", root)])).expect("start");
    let msgs = sg(&mut n);
    let (fog_id, fog) = msgs
        .iter()
        .find_map(|m| match m {
            SgMessage::SetSgNode { id, desc } => match **desc {
                SgNodeDesc::Fog(f) => Some((*id, f)),
                _ => None,
            },
            _ => None,
        })
        .expect("a fog node is sent");
    let fog = Some(fog);
    assert_eq!(
        fog,
        Some(ermes::FogDesc {
            mode: ermes::FogMode::Exp2 { density: 0.125 },
            color: [0.5, 0.25, 1.0],
        })
    );
    let combine = msgs.iter().find_map(|m| match m.set_desc() {
        Some(SgNodeDesc::Material(mat)) => Some(mat.combine),
        _ => None,
    });
    assert_eq!(combine, Some(ermes::TextureCombine::Decal));
    assert!(msgs.iter().any(|m| matches!(
        m,
        SgMessage::AttachSgNodeToSgNode { child, .. } if *child == fog_id
    )));
    let cases = [
        (
            "ALI_SgFog(ALI_SgCreateNode(UM_SG_FOG), UM_SG_FOG_LINEAR, 10, 5, 0, 1, 1, 1);",
            "linear fog needs start < end",
        ),
        (
            "ALI_SgFog(ALI_SgCreateNode(UM_SG_FOG), 9, 0, 1, 0, 1, 1, 1);",
            "fog mode 9",
        ),
        (
            "ALI_SgFog(ALI_SgCreateNode(UM_SG_MESH), UM_SG_FOG_EXP, 0, 1, 0.1, 1, 1, 1);",
            "expected a fog node",
        ),
        (
            "ALI_SgMaterialCombine(ALI_SgCreateNode(UM_SG_MATERIAL), UM_TEXT_F_AM_REPLACE);",
            "texture combination 0",
        ),
    ];
    for (i, (body, expect)) in cases.iter().enumerate() {
        let src = format!("#include \"ali.h\"\nvoid _new_() {{\n    {body}\n}}\n");
        let err = start(channel(&format!("badfog{i}"), &[("Root.c", &src)])).expect_err(body);
        let msg = err.to_string();
        assert!(msg.contains(expect), "{body}: {msg}");
    }
}

#[test]
fn tunnel_input_reaches_only_the_tabulae_that_handle_it() {
    let root = r#"
#include "ali.h"
#include "lib.h"
u32 cam;
f64 x = 0;
void _new_() {
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, x, 0, 2, x + 1, 0, 2, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Child, false, 5, 0, 0);
}
/* The avatar's tunnel: W (code 87) pressed moves the ultranaut 1 m forward. */
void _key_(u32 code, u32 pressed) {
    if (code == 87 && pressed) {
        x = x + 1.0;
        ALI_SgCamera(cam, x, 0, 2, x + 1, 0, 2, 60.0);
        ALI_SgInitialize(cam);
    }
}
"#;
    let mut n = start(channel("input", &[("Root.c", root), ("Child.c", CHILD)])).expect("start");
    sg(&mut n);
    let before = n.instructions_executed();
    // No tabula handles the pointer: nothing runs.
    n.input(ermes::TunnelInput::Pointer {
        x: 3.0,
        y: 4.0,
        buttons: 1,
    })
    .expect("pointer");
    assert_eq!(n.instructions_executed(), before);
    assert!(sg(&mut n).is_empty());
    n.input(ermes::TunnelInput::Key {
        code: 87,
        pressed: true,
    })
    .expect("key");
    let msgs = sg(&mut n);
    let eye = msgs.iter().find_map(|m| match m.set_desc() {
        Some(SgNodeDesc::Camera(c)) => Some(c.eye),
        _ => None,
    });
    assert_eq!(eye, Some([1.0, 0.0, 2.0]));
    // Ticks do not run a tabula that only handles input.
    let before = n.instructions_executed();
    n.tick(Tick {
        frame: 0,
        time_s: 0.0,
    })
    .expect("tick");
    assert_eq!(n.instructions_executed(), before);
    // File input reaches nobody here (no tabula defines `_file_`): nothing runs.
    n.input(ermes::TunnelInput::File {
        path: "x".into(),
        bytes: vec![1, 2],
    })
    .expect("file input");
    assert_eq!(n.instructions_executed(), before);
}

#[test]
fn network_and_file_tunnels_deliver_their_bytes() {
    let root = r#"
#include "ali.h"
u32 sum = 0;
u32 got = 0;
u32 cam;
void _new_() {
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, 0, 0, 1, 0, 0, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
}
/* Network: the sum of the bytes, shown as the camera's x; channel 9 reads one byte too many. */
void _network_(u32 channel, u32 length) {
    u32 i;
    u32 n = channel == 9 ? length + 1 : length;
    sum = 0;
    for (i = 0; i < n; i++) sum += ALI_TunnelByte(i);
    ALI_SgCamera(cam, sum, 0, 0, sum + 1, 0, 0, 60.0);
    ALI_SgInitialize(cam);
}
/* File: the camera's y is the data length, z the path's first byte. */
void _file_(u32 length, u32 path_length) {
    ALI_SgCamera(cam, 0, length, ALI_TunnelPathByte(0), 1, length, ALI_TunnelPathByte(0), 60.0);
    ALI_SgInitialize(cam);
}
void _tick_(f64 t) { ALI_TunnelByte(0); }
"#;
    let mut n = start(channel("tunnels", &[("Root.c", root)])).expect("start");
    sg(&mut n);
    let eye = |n: &mut Nucleus| {
        sg(n).iter().find_map(|m| match m.set_desc() {
            Some(SgNodeDesc::Camera(c)) => Some(c.eye),
            _ => None,
        })
    };
    n.input(ermes::TunnelInput::Network {
        channel: 1,
        bytes: vec![10, 20, 30],
    })
    .expect("network");
    assert_eq!(eye(&mut n), Some([60.0, 0.0, 0.0]));
    n.input(ermes::TunnelInput::File {
        path: "A.txt".into(),
        bytes: vec![0; 5],
    })
    .expect("file");
    assert_eq!(eye(&mut n), Some([0.0, 5.0, 65.0]));
    let err = n
        .input(ermes::TunnelInput::Network {
            channel: 9,
            bytes: vec![1, 2],
        })
        .expect_err("past the end")
        .to_string();
    assert!(
        err.contains("ALI_TunnelByte") && err.contains("past the end"),
        "{err}"
    );
    // Outside a tunnel handler there is nothing to read.
    let mut n = start(channel("tunnels2", &[("Root.c", root)])).expect("start");
    let err = n
        .tick(Tick {
            frame: 0,
            time_s: 0.0,
        })
        .expect_err("tick read")
        .to_string();
    assert!(err.contains("no tunnel data"), "{err}");
}

/// The inspector's question: a picked mesh's tabula, described by the Nucleus with its record's
/// identity, the comment its source opens with and the values its parameters took.
#[test]
fn describe_names_a_running_tabula_and_its_parameter_values() {
    let ch = channel(
        "describe",
        &[
            (
                "Block.interface",
                "[[param]]\nname = \"size\"\ndefault = 0.5\nrange = [0.1, 2.0]\ndescription = \"half the side (m)\"\n\n[[param]]\nname = \"shade\"\ndefault = 1\ndescription = \"1: red\"\n\n[[param]]\nname = \"motto\"\ndefault = \"stay\"\ndescription = \"text\"\n",
            ),
            (
                "Root.c",
                "#include \"ali.h\"\n#include \"lib.h\"\nvoid _new_() {\n    ALI_SetTabulaParamFloat(UM_PARAM_lib_Block_size, 1.5);\n    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 2.0);\n    ALI_InstanceTranslatedCellula(UM_TAB_lib_Block, true, 2, 0, 0);\n}\n",
            ),
            (
                "Block.c",
                "/*\n * Block: one mesh node.\n * Sized by `size`.\n */\n#include \"ali.h\"\n#include \"lib.h\"\nvoid _new_() {\n    u32 m = ALI_SgCreateNode(UM_SG_MESH);\n    ALI_SgInitialize(m);\n    ALI_SgAttach(m, UM_SG_CELLULA);\n}\n",
            ),
        ],
    );
    let mut n = start(ch).expect("start");
    let mesh = sg(&mut n)
        .into_iter()
        .find_map(|m| match m {
            SgMessage::CreateSgNode {
                id,
                kind: SgNodeKind::Mesh,
            } => Some(id),
            _ => None,
        })
        .expect("the block's mesh");
    let tabula = n.tabula_of(mesh).expect("its tabula");
    let Message::TabulaDescription(d) = n.describe(tabula).expect("describe") else {
        panic!("not a description");
    };
    assert_eq!((d.legion.as_str(), d.name.as_str()), ("lib", "Block"));
    assert_eq!(d.tabula, tabula);
    assert_eq!(d.version, None, "read from a folder, not a store");
    assert_eq!(d.description, "Block: one mesh node.\nSized by `size`.");
    assert!(d.parent.is_some(), "instanced by the root");
    let shown: Vec<(u32, String, String, String)> = d
        .params
        .iter()
        .map(|p| {
            (
                p.id,
                p.name.clone(),
                p.value.to_string(),
                p.description.clone(),
            )
        })
        .collect();
    let row = |id: u32, name: &str, value: &str, doc: &str| {
        (id, name.to_string(), value.to_string(), doc.to_string())
    };
    assert_eq!(
        shown,
        vec![
            row(1, "UM_VB_MESS_X_DIMENSION", "2", "box width (m)"),
            row(1000, "size", "1.5", "half the side (m)"),
            row(1001, "shade", "1", "1: red"),
            row(1002, "motto", "\"stay\"", "text"),
        ]
    );
    let nobody = ermes::InstanceId(9999);
    let err = n.describe(nobody).expect_err("no such instance");
    assert!(
        matches!(err, NucleusError::UnknownInstance(i) if i == nobody),
        "{err}"
    );
}

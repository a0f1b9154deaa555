//! The texture apply modes (seed G5) and multitexture (G6) checked exactly: one rendered test pattern
//! of quads, one per (apply mode, two-texture combination) plus cascades of 3 and 8 layers, each
//! pixel compared with the seed's equations evaluated on the CPU for the same inputs, within 1/255 per
//! channel.

use crate::support;

use ermes::{
    ApplyMode, CameraDesc, MaterialDesc, NodeId, SgMessage, SgNodeDesc, TextureCombine,
    TextureDesc, Transform,
};
use specus::render::srgb_to_linear;
use specus::{RenderSettings, Renderer, SceneGraph};
use support::{element, encode, gpu, matte, node, quad};

const PW: u32 = 320;
const PH: u32 = 240;
/// The unlit colour `Ill` every quad starts from: its emission, with the diffuse opacity as alpha.
const ILL: [f32; 4] = [0.3, 0.55, 0.8, 0.7];
/// Texture layers (sRGB bytes, straight alpha): T0, T1, then the modulating layers.
const LAYERS: [[u8; 4]; 8] = [
    [200, 120, 40, 180],
    [60, 160, 230, 100],
    [250, 200, 150, 255],
    [230, 240, 250, 240],
    [255, 250, 245, 250],
    [240, 255, 235, 255],
    [250, 245, 255, 230],
    [245, 250, 240, 255],
];
const MODES: [ApplyMode; 5] = [
    ApplyMode::Replace,
    ApplyMode::Modulate,
    ApplyMode::HardAdd,
    ApplyMode::SoftAdd,
    ApplyMode::Decal,
];
const COMBINES: [TextureCombine; 4] = [
    TextureCombine::Modulate,
    TextureCombine::HardAdd,
    TextureCombine::SoftAdd,
    TextureCombine::Decal,
];

type Rgba = [f32; 4];

fn texel(c: [u8; 4]) -> Rgba {
    [
        srgb_to_linear(c[0]),
        srgb_to_linear(c[1]),
        srgb_to_linear(c[2]),
        f32::from(c[3]) / 255.0,
    ]
}

/// The colour the seed's equations ([`ermes::texenv`], evaluated on the CPU) give for `layers`
/// textures, the combination and the apply mode.
fn expected(mode: ApplyMode, combine: TextureCombine, layers: usize) -> [u8; 3] {
    let texels: Vec<Rgba> = LAYERS.iter().take(layers).map(|c| texel(*c)).collect();
    let c = ermes::texenv::shade(mode, combine, &texels, ILL);
    [c[0], c[1], c[2]].map(|v| encode(f64::from(v)))
}

/// One cell of the pattern.
struct Cell {
    mode: ApplyMode,
    combine: TextureCombine,
    layers: usize,
}

fn cells() -> Vec<Cell> {
    let mut v = Vec::new();
    for mode in MODES {
        v.push(Cell {
            mode,
            combine: TextureCombine::Modulate,
            layers: 1,
        });
        for combine in COMBINES {
            v.push(Cell {
                mode,
                combine,
                layers: 2,
            });
        }
    }
    for (mode, combine, layers) in [
        (ApplyMode::Modulate, TextureCombine::SoftAdd, 3),
        (ApplyMode::Decal, TextureCombine::HardAdd, 8),
        (ApplyMode::Modulate, TextureCombine::Modulate, 0),
        (ApplyMode::Replace, TextureCombine::Decal, 3),
        (ApplyMode::SoftAdd, TextureCombine::Modulate, 5),
    ] {
        v.push(Cell {
            mode,
            combine,
            layers,
        });
    }
    v
}

/// Where cell `i` sits: 6 columns x 5 rows in the plane y = 0.
fn position(i: usize) -> [f64; 3] {
    let (col, row) = ((i / 5) as f64, (i % 5) as f64);
    [(col - 2.5) * 0.8, 0.0, (2.0 - row) * 0.8]
}

#[test]
fn every_apply_mode_and_two_texture_combination_matches_the_seed_equations() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    let fov = 40.0f32;
    let cam = CameraDesc {
        eye: [0.0, -10.0, 0.0],
        target: [0.0; 3],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: fov,
        near: 0.1,
        far: 100.0,
    };
    node(&mut sg, 1, SgNodeDesc::Camera(cam), 0);
    let cells = cells();
    let h = std::f32::consts::FRAC_1_SQRT_2;
    for (i, c) in cells.iter().enumerate() {
        let id = 1000 + 100 * i as u32;
        let material = MaterialDesc {
            emissive: [ILL[0], ILL[1], ILL[2]],
            apply_mode: c.mode,
            combine: c.combine,
            ..matte([0.0, 0.0, 0.0, ILL[3]])
        };
        element(&mut sg, id, 0, [0.0; 3], material, quad(0.3));
        let upright = Transform {
            translation: position(i),
            rotation: [h, 0.0, 0.0, h],
            scale: [1.0; 3],
        };
        sg.apply(&SgMessage::SetSgNode {
            id: NodeId(id),
            desc: Box::new(SgNodeDesc::Mesh { transform: upright }),
        })
        .expect("place");
        for (k, layer) in LAYERS[..c.layers].iter().enumerate() {
            let tex = TextureDesc {
                width: 4,
                height: 4,
                rgba8: layer.repeat(16),
                sampler: Default::default(),
                role: ermes::TextureRole::Color,
                uv: Default::default(),
            };
            node(
                &mut sg,
                id + 10 + k as u32,
                SgNodeDesc::Texture(tex),
                id + 1,
            );
        }
    }
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(PW, PH)
    };
    let mut r = Renderer::with_settings(&g, settings).expect("renderer");
    let f = r.render(&g, &sg).expect("render");
    // Metres to pixels at distance 10.
    let scale = f64::from(PH) / 2.0 / (10.0 * f64::from(fov / 2.0).to_radians().tan());
    let mut worst = 0;
    for (i, c) in cells.iter().enumerate() {
        let p = position(i);
        let want = expected(c.mode, c.combine, c.layers);
        let cx = (f64::from(PW) / 2.0 + p[0] * scale) as i64;
        let cy = (f64::from(PH) / 2.0 - p[2] * scale) as i64;
        for (dx, dy) in [(0, 0), (-4, -4), (4, 4), (-4, 4), (4, -4)] {
            let (x, y) = ((cx + dx) as u32, (cy + dy) as u32);
            let got = f.pixel(x, y);
            let err = (0..3).map(|k| got[k].abs_diff(want[k])).max().unwrap_or(0);
            worst = worst.max(err);
            assert!(
                err <= 1,
                "{:?} / {:?} / {} layers at ({x}, {y}): {got:?} vs {want:?}",
                c.mode,
                c.combine,
                c.layers
            );
        }
    }
    eprintln!("{} cells, worst channel error {worst}/255", cells.len());
    support::check_reference(&f, "multitexture-pattern");
    // The pattern is not degenerate: the combinations give different colours.
    let distinct: std::collections::BTreeSet<[u8; 3]> = cells
        .iter()
        .map(|c| expected(c.mode, c.combine, c.layers))
        .collect();
    assert!(
        distinct.len() >= 24,
        "only {} distinct colours",
        distinct.len()
    );
}

#[test]
fn a_ninth_texture_layer_is_refused_naming_the_material() {
    let mut sg = SceneGraph::new();
    element(&mut sg, 10, 0, [0.0; 3], matte([1.0; 4]), quad(1.0));
    let tex = || {
        SgNodeDesc::Texture(TextureDesc {
            width: 1,
            height: 1,
            rgba8: vec![255; 4],
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        })
    };
    for k in 0..8 {
        node(&mut sg, 100 + k, tex(), 11);
    }
    let id = NodeId(200);
    sg.apply_all(&[
        SgMessage::CreateSgNode {
            id,
            kind: ermes::SgNodeKind::Texture,
        },
        SgMessage::SetSgNode {
            id,
            desc: Box::new(tex()),
        },
        SgMessage::InitializeSgNode { id },
    ])
    .expect("texture node");
    let err = sg
        .apply(&SgMessage::AttachSgNodeToSgNode {
            child: id,
            parent: NodeId(11),
        })
        .expect_err("ninth layer");
    let msg = err.to_string();
    assert!(
        msg.contains("node#11") && msg.contains("node#200") && msg.contains('8'),
        "{msg}"
    );
    assert_eq!(sg.extract_drawables()[0].textures.len(), 8);
}

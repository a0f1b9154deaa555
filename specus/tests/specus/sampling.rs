//! Sampler settings: nearest filtering shows only texel colours, bilinear blends them; repeat tiles
//! the texture over UVs beyond 1, clamp stretches its edge texels.

use ermes::{
    ApplyMode, CameraDesc, MaterialDesc, PrimitivesDesc, SamplerDesc, SgNodeDesc, TextureDesc,
    TextureFilter, TextureWrap, Transform,
};
use specus::{FrameImage, RenderSettings, Renderer, SceneGraph};

use super::{gpu, node, white};

/// A 2x2 checker: black, white / white, black.
fn checker(sampler: SamplerDesc) -> TextureDesc {
    let (b, w) = ([0, 0, 0, 255], [255, 255, 255, 255]);
    TextureDesc {
        width: 2,
        height: 2,
        rgba8: [b, w, w, b].concat(),
        sampler,
        role: ermes::TextureRole::Color,
        uv: Default::default(),
    }
}

/// A quad filling the view with UVs 0..2 on both axes, textured (Replace: C = T) with `sampler`.
fn render(sampler: SamplerDesc) -> FrameImage {
    let uvs = vec![[0.0, 2.0], [2.0, 2.0], [2.0, 0.0], [0.0, 0.0]];
    render_quad(4.0, uvs, Vec::new(), &[checker(sampler)])
}

/// A square of side `2 * half` at z = 0 seen head-on by a 90° camera 2 m away (so `half` 2 fills the
/// 64x64 view), with UV sets `uvs` and `uvs1`, drawn with the texture layers `layers` (Replace; two
/// layers combine by Modulate).
fn render_quad(
    half: f32,
    uvs: Vec<[f32; 2]>,
    uvs1: Vec<[f32; 2]>,
    layers: &[TextureDesc],
) -> FrameImage {
    let g = gpu();
    let mut sg = SceneGraph::new();
    let camera = CameraDesc {
        eye: [0.0, 0.0, 2.0],
        target: [0.0; 3],
        up: [0.0, 1.0, 0.0],
        fov_y_deg: 90.0,
        near: 0.1,
        far: 10.0,
    };
    node(&mut sg, 1, SgNodeDesc::Camera(camera), 0);
    let mesh = SgNodeDesc::Mesh {
        transform: Transform::IDENTITY,
    };
    node(&mut sg, 10, mesh, 0);
    let material = MaterialDesc {
        apply_mode: ApplyMode::Replace,
        ..white()
    };
    node(&mut sg, 11, SgNodeDesc::Material(material), 10);
    for (k, t) in layers.iter().enumerate() {
        node(&mut sg, 20 + k as u32, SgNodeDesc::Texture(t.clone()), 11);
    }
    let h = half;
    let prims = PrimitivesDesc {
        topology: ermes::Topology::Triangles,
        positions: vec![[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        uvs,
        colors: Vec::new(),
        indices: vec![0, 1, 2, 0, 2, 3],
        tangents: Vec::new(),
        uvs1,
    };
    node(&mut sg, 12, SgNodeDesc::Primitives(prims), 10);
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(64, 64)
    };
    let mut r = Renderer::with_settings(&g, settings).expect("renderer");
    r.render(&g, &sg).expect("render")
}

/// The view spans x, y in [-2, 2] on the quad, i.e. UVs 0.5..1.5.
fn at(f: &FrameImage, u: f64, v: f64) -> u8 {
    let px = ((u - 0.5) * 64.0) as u32;
    let py = ((v - 0.5) * 64.0) as u32;
    f.pixel(px.min(63), py.min(63))[0]
}

#[test]
fn nearest_shows_texels_and_linear_blends_them() {
    let nearest = render(SamplerDesc {
        filter: TextureFilter::Nearest,
        ..SamplerDesc::default()
    });
    assert!(
        nearest.rgba8.chunks(4).all(|p| p[0] == 0 || p[0] == 255),
        "nearest filtering made a colour no texel has"
    );
    let linear = render(SamplerDesc::default());
    let between = linear
        .rgba8
        .chunks(4)
        .filter(|p| p[0] > 20 && p[0] < 235)
        .count();
    assert!(between > 64 * 64 / 4, "only {between} blended pixels");
}

#[test]
fn repeat_tiles_and_clamp_stretches_the_edge() {
    let nearest = |wrap| {
        render(SamplerDesc {
            wrap,
            filter: TextureFilter::Nearest,
            mipmaps: false,
        })
    };
    let repeat = nearest(TextureWrap::Repeat);
    let clamp = nearest(TextureWrap::Clamp);
    // The view shows UVs 0.5..1.5: inside [0, 1] it is texel (1, 1), black, for every wrap.
    for f in [&repeat, &clamp] {
        assert_eq!(at(f, 0.6, 0.6), 0);
    }
    // Beyond 1, repeat starts again at texel 0 (white next to black); clamp keeps the edge texel.
    assert_eq!(at(&repeat, 1.2, 0.6), 255);
    assert_eq!(at(&repeat, 0.6, 1.2), 255);
    assert_eq!(at(&repeat, 1.2, 1.2), 0);
    for (u, v) in [(1.2, 0.6), (0.6, 1.2), (1.4, 1.4)] {
        assert_eq!(at(&clamp, u, v), 0, "clamp at ({u}, {v})");
    }
    // Mirror reflects: just past 1 it shows the edge texel again.
    let mirror = nearest(TextureWrap::Mirror);
    assert_eq!(at(&mirror, 1.2, 0.6), 0);
    assert_eq!(at(&mirror, 1.2, 1.2), 0);
}

/// A 4x4 image, each texel its own colour: red 60·x + 15, green 60·y + 15.
fn texel_grid() -> TextureDesc {
    let rgba8 = (0..16u8)
        .flat_map(|i| [60 * (i % 4) + 15, 60 * (i / 4) + 15, 128, 255])
        .collect();
    TextureDesc {
        width: 4,
        height: 4,
        rgba8,
        sampler: SamplerDesc {
            wrap: TextureWrap::Repeat,
            filter: TextureFilter::Nearest,
            mipmaps: false,
        },
        role: ermes::TextureRole::Color,
        uv: Default::default(),
    }
}

/// A quad exactly filling the view, its UV set 0 the view's (u right, v down, 0..1) and its set 1
/// mirrored (1 − u, v), drawn with `layers`.
fn render_layers(layers: &[TextureDesc]) -> FrameImage {
    let uvs = vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
    let uvs1 = vec![[1.0, 1.0], [0.0, 1.0], [0.0, 0.0], [1.0, 0.0]];
    render_quad(2.0, uvs, uvs1, layers)
}

/// The pixels of `f` whose colour is not the texel `mapping` puts there (from the pixel centre's
/// UVs of set `mapping.set`, wrapped), leaving out pixels within 0.03 texel of a texel edge.
fn wrong_texels(f: &FrameImage, mapping: ermes::UvMapping) -> Vec<(u32, u32, [u8; 2], [u8; 2])> {
    let mut wrong = Vec::new();
    for py in 0..64 {
        for px in 0..64 {
            let (u, v) = ((px as f32 + 0.5) / 64.0, (py as f32 + 0.5) / 64.0);
            let uv = if mapping.set == 1 {
                [1.0 - u, v]
            } else {
                [u, v]
            };
            let t = mapping.apply(uv).map(|x| x * 4.0);
            if t.iter().any(|x| (x - x.round()).abs() < 0.03) {
                continue;
            }
            let [x, y] = t.map(|x| x.floor().rem_euclid(4.0) as u8);
            let want = [60 * x + 15, 60 * y + 15];
            let p = f.pixel(px, py);
            if (0..2).any(|c| p[c].abs_diff(want[c]) > 2) {
                wrong.push((px, py, [p[0], p[1]], want));
            }
        }
    }
    wrong
}

#[test]
fn textures_sample_their_own_uv_set_through_their_own_transform() {
    // A material samples every layer with its first layer's sampler: nearest for both.
    let white_layer = TextureDesc {
        width: 1,
        height: 1,
        rgba8: vec![255; 4],
        ..texel_grid()
    };
    let mappings = [
        ermes::UvMapping::default(),
        ermes::UvMapping {
            set: 1,
            ..Default::default()
        },
        // Set 1 squeezed and shifted: u' = 0.5 (1 − u) + 0.25.
        ermes::UvMapping {
            set: 1,
            offset: [0.25, 0.0],
            scale: [0.5, 1.0],
            ..Default::default()
        },
        // KHR_texture_transform's example on set 0: u' = v, v' = 1 − u (turned a quarter).
        ermes::UvMapping {
            set: 0,
            offset: [0.0, 1.0],
            rotation: std::f32::consts::FRAC_PI_2,
            scale: [1.0, 1.0],
        },
        // Tiled three times (repeat wrap), with a turn of 0.3 rad.
        ermes::UvMapping {
            set: 1,
            offset: [0.1, 0.2],
            rotation: 0.3,
            scale: [3.0, 3.0],
        },
    ];
    for mapping in mappings {
        let layer = TextureDesc {
            uv: mapping,
            ..texel_grid()
        };
        // As the only layer, and as the second of two (a white first layer, Modulate).
        for layers in [vec![layer.clone()], vec![white_layer.clone(), layer]] {
            let f = render_layers(&layers);
            let wrong = wrong_texels(&f, mapping);
            assert!(
                wrong.is_empty(),
                "{mapping:?}, {} layer(s): {} wrong pixels, first {:?}",
                layers.len(),
                wrong.len(),
                &wrong[..wrong.len().min(4)]
            );
        }
    }
    // Sampling set 0 where set 1 was meant is caught by the same check.
    let f = render_layers(&[texel_grid()]);
    let meant = ermes::UvMapping {
        set: 1,
        ..Default::default()
    };
    assert!(wrong_texels(&f, meant).len() > 1000);
}

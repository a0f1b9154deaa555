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
    }
}

/// A quad filling the view with UVs 0..2 on both axes, textured (Replace: C = T) with `sampler`.
fn render(sampler: SamplerDesc) -> FrameImage {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(
        &mut sg,
        1,
        SgNodeDesc::Camera(CameraDesc {
            eye: [0.0, 0.0, 2.0],
            target: [0.0; 3],
            up: [0.0, 1.0, 0.0],
            fov_y_deg: 90.0,
            near: 0.1,
            far: 10.0,
        }),
        0,
    );
    node(
        &mut sg,
        10,
        SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
        0,
    );
    let material = MaterialDesc {
        apply_mode: ApplyMode::Replace,
        ..white()
    };
    node(&mut sg, 11, SgNodeDesc::Material(material), 10);
    node(&mut sg, 13, SgNodeDesc::Texture(checker(sampler)), 11);
    let h = 4.0;
    let prims = PrimitivesDesc {
        topology: ermes::Topology::Triangles,
        positions: vec![[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        uvs: vec![[0.0, 2.0], [2.0, 2.0], [2.0, 0.0], [0.0, 0.0]],
        colors: Vec::new(),
        indices: vec![0, 1, 2, 0, 2, 3],
        tangents: Vec::new(),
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

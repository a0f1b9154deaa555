//! Off-screen views (seed G4): rendering through another camera into a target with its own colour
//! and depth, read back, gives exactly the image of a renderer whose active camera that is, and
//! leaves the renderer's own frames alone.

use ermes::{CameraDesc, NodeId, SgNodeDesc};
use specus::{RenderError, Renderer, SceneGraph};

use super::{box_element, gpu, node, white};

fn cam(eye: [f64; 3]) -> SgNodeDesc {
    SgNodeDesc::Camera(CameraDesc {
        eye,
        target: [0.0, 0.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 50.0,
        near: 0.1,
        far: 100.0,
    })
}

/// Two boxes, one behind the other from the second camera (depth decides), and the given cameras.
fn scene(cameras: &[(u32, [f64; 3])]) -> SceneGraph {
    let mut sg = SceneGraph::new();
    for &(id, eye) in cameras {
        node(&mut sg, id, cam(eye), 0);
    }
    node(&mut sg, 5, super::LIGHT, 0);
    box_element(&mut sg, 10, [0.0, 0.0, 0.0], white());
    box_element(&mut sg, 20, [0.0, 3.0, 0.0], white());
    sg
}

#[test]
fn a_view_through_another_camera_is_that_cameras_frame() {
    let g = gpu();
    let both = scene(&[(1, [0.0, -6.0, 1.0]), (2, [4.0, -5.0, 3.0])]);
    let only_b = scene(&[(2, [4.0, -5.0, 3.0])]);
    let mut r = Renderer::new(&g, 160, 120).expect("renderer");
    let before = r.render(&g, &both).expect("frame");
    let view = r.render_view(&g, &both, NodeId(2), 96, 64).expect("view");
    let after = r.render(&g, &both).expect("frame");
    assert_eq!(
        before, after,
        "the renderer's own frame changed after a view"
    );
    assert_eq!((view.width, view.height), (96, 64));
    let mut reference = Renderer::new(&g, 96, 64).expect("renderer");
    let want = reference.render(&g, &only_b).expect("frame");
    assert_eq!(view, want, "the view differs from camera 2's own frame");
    assert_ne!(view.rgba8, before.rgba8[..view.rgba8.len()].to_vec());
    // A second view of the same size reuses its targets and gives the same image.
    assert_eq!(
        r.render_view(&g, &both, NodeId(2), 96, 64).expect("view"),
        want
    );
}

#[test]
fn a_view_needs_a_camera_and_a_valid_size() {
    let g = gpu();
    let sg = scene(&[(1, [0.0, -6.0, 1.0])]);
    let mut r = Renderer::new(&g, 64, 48).expect("renderer");
    assert!(matches!(
        r.render_view(&g, &sg, NodeId(10), 32, 32),
        Err(RenderError::NotACamera(NodeId(10)))
    ));
    assert!(matches!(
        r.render_view(&g, &sg, NodeId(99), 32, 32),
        Err(RenderError::NotACamera(NodeId(99)))
    ));
    assert!(matches!(
        r.render_view(&g, &sg, NodeId(1), 0, 32),
        Err(RenderError::InvalidSize { .. })
    ));
}

/// A live view texture (render to texture): a "monitor" quad in front of the main camera shows what
/// a second camera sees — a red box — and it equals that camera's own frame, sampled; the monitor is
/// left out of its own view.
#[test]
fn a_view_texture_shows_another_cameras_live_view() {
    use ermes::{ApplyMode, MaterialDesc, PrimitivesDesc, SamplerDesc, TextureFilter, Transform};
    let g = gpu();
    let mut sg = SceneGraph::new();
    // Main camera looking at the monitor (a quad at y = 5 facing -Y); camera 2 looks at a red box
    // far away at x = 50, with the monitor behind it (it must not draw itself).
    let main_cam = SgNodeDesc::Camera(CameraDesc {
        eye: [0.0, 0.0, 0.0],
        target: [0.0, 5.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 50.0,
        near: 0.1,
        far: 100.0,
    });
    node(&mut sg, 1, main_cam, 0);
    node(
        &mut sg,
        2,
        SgNodeDesc::Camera(CameraDesc {
            eye: [50.0, -6.0, 1.0],
            target: [50.0, 0.0, 0.0],
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 40.0,
            near: 0.1,
            far: 100.0,
        }),
        0,
    );
    node(&mut sg, 5, super::LIGHT, 0);
    let red = MaterialDesc {
        emissive: [1.0, 0.0, 0.0],
        diffuse: [0.0, 0.0, 0.0, 1.0],
        ..white()
    };
    box_element(&mut sg, 20, [50.0, 0.0, 0.0], red);
    // The monitor: self-lit so that it shows the texture exactly (Replace).
    node(
        &mut sg,
        30,
        SgNodeDesc::Mesh {
            transform: Transform::from_translation([0.0, 5.0, 0.0]),
        },
        0,
    );
    let screen = MaterialDesc {
        apply_mode: ApplyMode::Replace,
        ..white()
    };
    node(&mut sg, 31, SgNodeDesc::Material(screen), 30);
    let view = ermes::ViewTextureDesc {
        camera: NodeId(2),
        width: 96,
        height: 64,
        sampler: SamplerDesc {
            filter: TextureFilter::Nearest,
            ..SamplerDesc::default()
        },
    };
    node(&mut sg, 33, SgNodeDesc::ViewTexture(view), 31);
    let h = 3.0;
    node(
        &mut sg,
        32,
        SgNodeDesc::Primitives(PrimitivesDesc {
            topology: ermes::Topology::Triangles,
            positions: vec![[-h, 0.0, -h], [h, 0.0, -h], [h, 0.0, h], [-h, 0.0, h]],
            normals: vec![[0.0, -1.0, 0.0]; 4],
            uvs: vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
            colors: Vec::new(),
            indices: vec![0, 2, 1, 0, 3, 2],
            tangents: Vec::new(),
            uvs1: Vec::new(),
        }),
        30,
    );
    let mut r = Renderer::new(&g, 160, 120).expect("renderer");
    let frame = r.render(&g, &sg).expect("frame");
    // The monitor's centre shows the centre of camera 2's view: the red box.
    let want = r.render_view(&g, &sg, NodeId(2), 96, 64).expect("view");
    let centre = frame.pixel(80, 60);
    let view_centre = want.pixel(48, 32);
    assert!(
        view_centre[0] > 200 && view_centre[1] < 40,
        "{view_centre:?}"
    );
    for k in 0..3 {
        assert!(
            centre[k].abs_diff(view_centre[k]) <= 3,
            "monitor {centre:?} vs view {view_centre:?}"
        );
    }
    // A corner of the view is background, and so is the matching part of the monitor.
    let bg = want.pixel(2, 2);
    let corner = frame.pixel(80 - 20, 60 - 13);
    assert!(
        corner[0] < 100,
        "monitor top-left {corner:?}, view background {bg:?}"
    );
    // Camera 2 turned to the monitor itself: the monitor is left out of its own view (sampling a
    // texture while drawing into it is not allowed), so the frame renders, and shows background.
    sg.apply(&ermes::SgMessage::SetSgNode {
        id: NodeId(2),
        desc: Box::new(SgNodeDesc::Camera(CameraDesc {
            eye: [0.0, -3.0, 0.0],
            target: [0.0, 5.0, 0.0],
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 40.0,
            near: 0.1,
            far: 100.0,
        })),
    })
    .expect("camera 2");
    sg.apply(&ermes::SgMessage::InitializeSgNode { id: NodeId(2) })
        .expect("init");
    let mirror = r.render(&g, &sg).expect("a view of the monitor itself");
    let c = mirror.pixel(80, 60);
    assert!(c[0] < 100, "the monitor shows itself: {c:?}");
    // A view texture of a node that is not a camera is a clear error naming both.
    let bad = ermes::ViewTextureDesc {
        camera: NodeId(20),
        ..view
    };
    sg.apply(&ermes::SgMessage::SetSgNode {
        id: NodeId(33),
        desc: Box::new(SgNodeDesc::ViewTexture(bad)),
    })
    .expect("set");
    sg.apply(&ermes::SgMessage::InitializeSgNode { id: NodeId(33) })
        .expect("init");
    let err = r.render(&g, &sg).expect_err("not a camera").to_string();
    assert!(err.contains("node#33") && err.contains("node#20"), "{err}");
}

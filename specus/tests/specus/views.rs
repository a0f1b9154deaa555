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

//! The model's own cameras as views one can play: every node of the scene holding a perspective
//! camera gets a view tabula `<legion>/Camera<k>` (in scene order), lit as the default view is, whose
//! camera stands where the node's rest transform puts it (turned Z-up), looking down the node's -Z
//! with the file's vertical field of view and clip distances.
//!
//! The scene graph's camera is a look-at with Z up, so a camera's roll about its view axis is not
//! kept (noted when there is one); a camera looking straight up or down keeps its heading by aiming
//! a hair towards its own up. Orthographic cameras are noted and skipped; so is a camera whose
//! numbers are unusable (a field of view outside (0, π), `znear <= 0`, `zfar <= znear`), with its
//! JSON path.

use glam::{DMat4, DVec3};
use gltf::json::Root;

use super::carmina::text_comment;
use super::scene::{Tree, y_up_to_z_up};

/// A camera of the model, placed in the model's Z-up frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelCamera {
    /// The glTF node holding it and the camera's index.
    pub node: usize,
    pub camera: usize,
    pub eye: DVec3,
    pub target: DVec3,
    pub fov_y_deg: f64,
    pub near: f64,
    pub far: f64,
    /// What the view's comment calls it: `camera 0 "Name" (nodes[3])`.
    pub description: String,
}

/// The perspective cameras the scene places, and notes on those it cannot.
pub(crate) fn place(
    root: &Root,
    tree: &Tree,
    bounds: Option<(DVec3, DVec3)>,
) -> (Vec<ModelCamera>, Vec<String>) {
    let (mut cameras, mut notes) = (Vec::new(), Vec::new());
    let turn = DMat4::from_quat(y_up_to_z_up());
    let mut stack: Vec<(usize, DMat4)> = tree.roots.iter().rev().map(|&r| (r, turn)).collect();
    // How far a camera with no far plane needs to see: past the whole model from anywhere near it.
    let extent = bounds.map_or(1000.0, |(lo, hi)| (hi - lo).length().max(1.0));
    while let Some((n, parent)) = stack.pop() {
        let Some((trs, kids)) = tree.nodes.get(&n) else {
            continue;
        };
        let world = parent * trs.matrix();
        stack.extend(kids.iter().rev().map(|&c| (c, world)));
        let Some(c) = root
            .nodes
            .get(n)
            .and_then(|node| node.camera)
            .map(|c| c.value())
        else {
            continue;
        };
        let path = format!("cameras[{c}]");
        let Some(cam) = root.cameras.get(c) else {
            notes.push(format!(
                "nodes[{n}].camera: camera {c} does not exist; skipped"
            ));
            continue;
        };
        let Some(p) = &cam.perspective else {
            notes.push(format!(
                "{path}: an orthographic camera (the scene graph has perspective cameras only); skipped"
            ));
            continue;
        };
        let (yfov, near) = (f64::from(p.yfov), f64::from(p.znear));
        let far = p.zfar.map_or(near + 4.0 * extent, f64::from);
        if !(yfov > 0.0
            && yfov < std::f64::consts::PI
            && near > 0.0
            && far > near
            && far.is_finite())
        {
            notes.push(format!(
                "{path}.perspective: yfov {yfov}, znear {near}, zfar {far} cannot make a view; skipped"
            ));
            continue;
        }
        let eye = world.transform_point3(DVec3::ZERO);
        let forward = world.transform_vector3(DVec3::NEG_Z).normalize_or_zero();
        let up = world.transform_vector3(DVec3::Y).normalize_or_zero();
        if !(eye.is_finite() && forward != DVec3::ZERO && up != DVec3::ZERO) {
            notes.push(format!(
                "nodes[{n}]: its camera's frame is degenerate; skipped"
            ));
            continue;
        }
        let name = cam.name.as_deref().unwrap_or("");
        // With Z up, the look-at's up is Z made perpendicular to the view; any other up is roll.
        let upright = (DVec3::Z - forward * forward.dot(DVec3::Z)).normalize_or_zero();
        let mut aim = forward;
        if upright == DVec3::ZERO || upright.dot(DVec3::Z) < 1e-3 {
            // Straight up or down: lean towards the camera's own up, which keeps its heading.
            aim = (forward + up * 1e-3).normalize();
        } else if upright.dot(up) < 0.9998 {
            notes.push(format!(
                "nodes[{n}]: camera {c} is rolled {:.1} degrees about its view axis; shown upright",
                upright.dot(up).clamp(-1.0, 1.0).acos().to_degrees()
            ));
        }
        cameras.push(ModelCamera {
            node: n,
            camera: c,
            eye,
            target: eye + aim * near.max(1e-3) * 10.0,
            fov_y_deg: yfov.to_degrees(),
            near,
            far,
            description: format!("camera {c} {} (nodes[{n}])", text_comment(name)),
        });
    }
    (cameras, notes)
}

//! Frustum culling of world-space bounding spheres to the visible set (seed G2).
//!
//! The frustum is built in camera-relative f64 space (the eye at the origin), and each sphere is made
//! camera-relative in f64 before it is tested, so culling is as exact 1.5e11 m from the world origin
//! as at it. A sphere is inside a plane when its signed distance is at least its radius, outside when
//! it is below minus its radius, and straddling otherwise; only spheres outside some plane are culled.

use ermes::NodeId;
use glam::DVec3;

use super::bounds::BoundingSphere;
use super::extract::ExtractedCamera;

/// A bounding sphere that cannot be tested (NaN or infinite centre or radius).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("culling: {node} has a non-finite bounding sphere (centre {center:?}, radius {radius})")]
pub struct CullError {
    pub node: NodeId,
    pub center: [f64; 3],
    pub radius: f64,
}

/// Where a sphere lies relative to the frustum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Containment {
    Inside,
    Straddling,
    Outside,
}

/// A plane `n·p + d = 0` with unit inward normal `n`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Plane {
    n: DVec3,
    d: f64,
}

/// The six planes of a camera's view volume, camera-relative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frustum {
    eye: DVec3,
    planes: [Plane; 6],
}

impl Frustum {
    /// The frustum of `cam` for an output of the given aspect ratio (width / height).
    pub fn new(cam: &ExtractedCamera, aspect: f64) -> Frustum {
        let f = (cam.target - cam.eye).normalize();
        let s = f.cross(cam.up).normalize();
        let u = s.cross(f);
        let ty = (0.5 * f64::from(cam.fov_y_deg).to_radians()).tan();
        let tx = ty * aspect;
        let side = |axis: DVec3, t: f64| Plane {
            n: (axis + t * f).normalize(),
            d: 0.0,
        };
        Frustum {
            eye: cam.eye,
            planes: [
                Plane {
                    n: f,
                    d: -f64::from(cam.near),
                },
                Plane {
                    n: -f,
                    d: f64::from(cam.far),
                },
                side(s, tx),
                side(-s, tx),
                side(u, ty),
                side(-u, ty),
            ],
        }
    }

    /// The box of an orthographic view (a directional light's): from `eye` along unit `forward`,
    /// `near..far` deep, `half_width` x `half_height` across, `up` giving the vertical (not parallel
    /// to `forward`).
    pub fn orthographic(
        eye: DVec3,
        forward: DVec3,
        up: DVec3,
        (half_width, half_height): (f64, f64),
        (near, far): (f64, f64),
    ) -> Frustum {
        let f = forward.normalize();
        let s = f.cross(up).normalize();
        let u = s.cross(f);
        let plane = |n: DVec3, d: f64| Plane { n, d };
        Frustum {
            eye,
            planes: [
                plane(f, -near),
                plane(-f, far),
                plane(s, half_width),
                plane(-s, half_width),
                plane(u, half_height),
                plane(-u, half_height),
            ],
        }
    }

    /// Classifies a world-space sphere; `node` names it in the error when it is not finite.
    pub fn classify(
        &self,
        node: NodeId,
        sphere: &BoundingSphere,
    ) -> Result<Containment, CullError> {
        if !sphere.is_finite() || !self.eye.is_finite() {
            return Err(CullError {
                node,
                center: sphere.center.to_array(),
                radius: sphere.radius,
            });
        }
        let c = sphere.center - self.eye;
        let r = sphere.radius;
        let mut result = Containment::Inside;
        for p in &self.planes {
            let dist = p.n.dot(c) + p.d;
            if dist < -r {
                return Ok(Containment::Outside);
            }
            if dist < r {
                result = Containment::Straddling;
            }
        }
        Ok(result)
    }
}

/// The indices of the spheres not outside the frustum, in input order. `None` bounds (no geometry)
/// are never visible.
pub fn visible_set(
    frustum: &Frustum,
    spheres: impl IntoIterator<Item = (NodeId, Option<BoundingSphere>)>,
) -> Result<Vec<usize>, CullError> {
    let mut out = Vec::new();
    for (i, (node, sphere)) in spheres.into_iter().enumerate() {
        let Some(sphere) = sphere else { continue };
        if frustum.classify(node, &sphere)? != Containment::Outside {
            out.push(i);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(eye: DVec3) -> ExtractedCamera {
        ExtractedCamera {
            node: NodeId(1),
            eye,
            target: eye + DVec3::Y,
            up: DVec3::Z,
            fov_y_deg: 60.0,
            near: 0.1,
            far: 100.0,
        }
    }

    fn sphere(c: DVec3, r: f64) -> BoundingSphere {
        BoundingSphere {
            center: c,
            radius: r,
        }
    }

    fn classify(f: &Frustum, c: DVec3, r: f64) -> Containment {
        f.classify(NodeId(7), &sphere(c, r)).expect("finite")
    }

    #[test]
    fn inside_outside_and_straddling() {
        let f = Frustum::new(&camera(DVec3::ZERO), 4.0 / 3.0);
        assert_eq!(
            classify(&f, DVec3::new(0.0, 10.0, 0.0), 1.0),
            Containment::Inside
        );
        // Behind the eye, beyond the far plane, far to each side, above and below.
        for c in [
            DVec3::new(0.0, -10.0, 0.0),
            DVec3::new(0.0, 200.0, 0.0),
            DVec3::new(100.0, 10.0, 0.0),
            DVec3::new(-100.0, 10.0, 0.0),
            DVec3::new(0.0, 10.0, 100.0),
            DVec3::new(0.0, 10.0, -100.0),
        ] {
            assert_eq!(classify(&f, c, 1.0), Containment::Outside, "{c}");
        }
        // Across the far plane, the near plane, and the right edge (x = y tan(hfov/2) there).
        assert_eq!(
            classify(&f, DVec3::new(0.0, 100.0, 0.0), 5.0),
            Containment::Straddling
        );
        assert_eq!(classify(&f, DVec3::ZERO, 0.5), Containment::Straddling);
        let tx = (30.0f64).to_radians().tan() * 4.0 / 3.0;
        let edge = DVec3::new(10.0 * tx, 10.0, 0.0);
        assert_eq!(classify(&f, edge, 0.5), Containment::Straddling);
        // Just outside the right edge by more than the radius.
        let n = DVec3::new(1.0, -tx, 0.0).normalize();
        assert_eq!(classify(&f, edge + n * 0.6, 0.5), Containment::Outside);
        assert_eq!(classify(&f, edge - n * 0.6, 0.5), Containment::Inside);
    }

    #[test]
    fn huge_coordinates_cull_as_precisely_as_at_the_origin() {
        let eye = DVec3::new(1.5e11, -1.5e11, 4.0e9);
        let f = Frustum::new(&camera(eye), 1.0);
        let tan = (30.0f64).to_radians().tan();
        let edge = DVec3::new(10.0 * tan, 10.0, 0.0);
        let n = DVec3::new(1.0, -tan, 0.0).normalize();
        // A centimetre-sized sphere a millimetre beyond the side plane, and a millimetre inside it.
        assert_eq!(
            classify(&f, eye + edge + n * 0.011, 0.01),
            Containment::Outside
        );
        assert_eq!(
            classify(&f, eye + edge - n * 0.011, 0.01),
            Containment::Inside
        );
        assert_eq!(
            classify(&f, eye + DVec3::new(0.0, -1.0, 0.0), 0.5),
            Containment::Outside
        );
    }

    #[test]
    fn non_finite_bounds_are_an_error_naming_the_node() {
        let f = Frustum::new(&camera(DVec3::ZERO), 1.0);
        for s in [
            sphere(DVec3::new(f64::NAN, 0.0, 0.0), 1.0),
            sphere(DVec3::new(0.0, 10.0, 0.0), f64::NAN),
            sphere(DVec3::new(0.0, f64::INFINITY, 0.0), 1.0),
        ] {
            let err = f.classify(NodeId(42), &s).expect_err("non-finite");
            assert_eq!(err.node, NodeId(42));
            assert!(err.to_string().contains("node#42"), "{err}");
        }
        let list = [
            (NodeId(1), Some(sphere(DVec3::new(0.0, 5.0, 0.0), 1.0))),
            (NodeId(2), Some(sphere(DVec3::new(0.0, 5.0, f64::NAN), 1.0))),
        ];
        let err = visible_set(&f, list).expect_err("NaN in the list");
        assert_eq!(err.node, NodeId(2));
    }

    #[test]
    fn visible_set_keeps_input_order_and_skips_empty_geometry() {
        let f = Frustum::new(&camera(DVec3::ZERO), 1.0);
        let list = [
            (NodeId(1), Some(sphere(DVec3::new(0.0, 5.0, 0.0), 1.0))),
            (NodeId(2), Some(sphere(DVec3::new(0.0, -5.0, 0.0), 1.0))),
            (NodeId(3), None),
            (NodeId(4), Some(sphere(DVec3::new(0.0, 50.0, 0.0), 1.0))),
        ];
        assert_eq!(visible_set(&f, list).expect("finite"), vec![0, 3]);
    }

    #[test]
    fn world_bounds_follow_translation_and_largest_scale() {
        let p = ermes::PrimitivesDesc {
            positions: vec![[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0], [0.0, 0.5, 0.0]],
            ..Default::default()
        };
        let b = BoundingSphere::from_primitives(&p).expect("bounds");
        assert_eq!(b.center, DVec3::ZERO);
        assert!((b.radius - 3.0f64.sqrt()).abs() < 1e-12);
        let world = glam::DMat4::from_scale_rotation_translation(
            DVec3::new(1.0, 4.0, 2.0),
            glam::DQuat::from_rotation_z(0.3),
            DVec3::new(1e11, 0.0, 0.0),
        );
        let w = b.transformed(&world);
        assert_eq!(w.center, DVec3::new(1e11, 0.0, 0.0));
        assert!((w.radius - 4.0 * 3.0f64.sqrt()).abs() < 1e-9);
        assert!(BoundingSphere::from_primitives(&ermes::PrimitivesDesc::default()).is_none());
    }
}

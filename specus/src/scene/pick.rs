//! Picking: which mesh (and triangle) is under a pixel of the active camera's image.
//!
//! The ray goes through the pixel's centre with the same camera as the renderer (right-handed view
//! from the eye along `target - eye`, vertical field of view, aspect `width / height`). Everything is
//! computed relative to the eye in f64 — triangles are moved into eye-relative space with the f64
//! world matrix — so a pick is as exact far from the origin as at it. Triangles are tested with the
//! Möller–Trumbore algorithm; each mesh is first rejected by its bounding sphere; degenerate
//! (zero-area) triangles and hits outside the camera's `near..far` range never count. Only what the
//! frame would draw is considered (visible, reachable from the root). The nearest hit wins; equal
//! distances go to the mesh met first in drawing order.

use ermes::{NodeId, SgNodeDesc};
use glam::{DMat4, DVec3};

use super::extract::Anchoring;
use super::extract::ExtractedCamera;
use super::graph::SceneGraph;

/// What is under a pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pick {
    pub mesh: NodeId,
    pub primitives: NodeId,
    /// Index of the triangle in the primitives' index list (`indices[3t..3t+3]`).
    pub triangle: u32,
    /// Distance from the eye along the ray, metres.
    pub distance: f64,
    /// The hit point in the frame of the camera's group (the extraction's anchor: path-relative).
    pub point: DVec3,
}

/// Why a pick could not be answered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PickError {
    #[error("pixel ({x}, {y}) is outside the {width}x{height} image")]
    OutsideImage {
        x: f64,
        y: f64,
        width: u32,
        height: u32,
    },
    #[error("the scene has no camera to pick through")]
    NoCamera,
}

/// The eye-relative ray through pixel `(x, y)` (pixels from the top-left corner, `+0.5` is a pixel
/// centre) of a `width x height` image.
pub fn pixel_ray(cam: &ExtractedCamera, x: f64, y: f64, width: u32, height: u32) -> DVec3 {
    let f = (cam.target - cam.eye).normalize();
    let s = f.cross(cam.up).normalize();
    let u = s.cross(f);
    let tan = (f64::from(cam.fov_y_deg).to_radians() * 0.5).tan();
    let aspect = f64::from(width) / f64::from(height);
    let nx = 2.0 * x / f64::from(width) - 1.0;
    let ny = 1.0 - 2.0 * y / f64::from(height);
    (f + s * (nx * tan * aspect) + u * (ny * tan)).normalize()
}

/// Möller–Trumbore: distance along `dir` (unit) from the origin to triangle `(a, b, c)`, if hit.
fn hit_triangle(dir: DVec3, a: DVec3, b: DVec3, c: DVec3) -> Option<f64> {
    let e1 = b - a;
    let e2 = c - a;
    let p = dir.cross(e2);
    let det = e1.dot(p);
    // Relative to the triangle's size, so tiny triangles are not mistaken for degenerate ones.
    let scale = e1.length() * e2.length();
    // NaN compares false, so a NaN determinant is rejected too.
    let solid = det.abs() > 1e-12 * scale;
    if !solid {
        return None;
    }
    let inv = 1.0 / det;
    let t0 = -a;
    let u = t0.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = t0.cross(e1);
    let v = dir.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0 && t.is_finite()).then_some(t)
}

impl SceneGraph {
    /// The nearest mesh under pixel `(x, y)` of a `width x height` image of the active camera
    /// (see the module doc); `Ok(None)` when the ray meets nothing.
    pub fn pick(&self, x: f64, y: f64, width: u32, height: u32) -> Result<Option<Pick>, PickError> {
        Ok(self.pick_many(&[(x, y)], width, height)?[0])
    }

    /// [`pick`](Self::pick) for several pixels of the same image at once: the scene is extracted
    /// and each mesh moved into eye-relative space once for all of them (the viewer's ultranaut
    /// probes a few directions every frame to know how near the nearest surface is).
    pub fn pick_many(
        &self,
        pixels: &[(f64, f64)],
        width: u32,
        height: u32,
    ) -> Result<Vec<Option<Pick>>, PickError> {
        for &(x, y) in pixels {
            let inside = width > 0
                && height > 0
                && x >= 0.0
                && y >= 0.0
                && x <= f64::from(width)
                && y <= f64::from(height);
            if !inside {
                return Err(PickError::OutsideImage {
                    x,
                    y,
                    width,
                    height,
                });
            }
        }
        let frame = self.extract_frame(Anchoring::Camera);
        let cam = frame.camera.ok_or(PickError::NoCamera)?;
        let dirs: Vec<DVec3> = pixels
            .iter()
            .map(|&(x, y)| pixel_ray(&cam, x, y, width, height))
            .collect();
        let forward = (cam.target - cam.eye).normalize();
        let (near, far) = (f64::from(cam.near), f64::from(cam.far));
        let mut best: Vec<Option<Pick>> = vec![None; pixels.len()];
        let mut verts: Vec<DVec3> = Vec::new();
        // A ray meets a sphere about `centre` (eye-relative) of `radius`, in front of the eye.
        let meets = |dir: DVec3, centre: DVec3, radius: f64| {
            let along = centre.dot(dir);
            let miss2 = centre.length_squared() - along * along;
            miss2 <= radius * radius * (1.0 + 1e-9) + 1e-18 && along + radius >= 0.0
        };
        for d in &frame.drawables {
            if !d.shown {
                continue;
            }
            // The extraction's bounds first: most meshes are missed by every ray, and are not
            // transformed at all.
            if let Some(b) = d.bounds {
                let centre = b.center - cam.eye;
                let slack = b.radius * (1.0 + 1e-6) + 1e-9 * centre.length();
                if !dirs.iter().any(|&dir| meets(dir, centre, slack)) {
                    continue;
                }
            }
            // Only surfaces are picked (a line or a point is a pixel wide).
            let Some(SgNodeDesc::Primitives(p)) = self.node(d.primitives).and_then(|n| n.desc())
            else {
                continue;
            };
            if p.topology != ermes::Topology::Triangles {
                continue;
            }
            let rel = DMat4::from_translation(-cam.eye) * d.world;
            verts.clear();
            verts.extend(
                p.positions
                    .iter()
                    .map(|v| rel.transform_point3(DVec3::from(v.map(f64::from)))),
            );
            if verts.is_empty() {
                continue;
            }
            // Bounding sphere about the vertices' mean: reject the mesh when the ray misses it.
            let centre = verts.iter().copied().sum::<DVec3>() / verts.len() as f64;
            let radius = verts.iter().map(|v| v.distance(centre)).fold(0.0, f64::max);
            for (dir, best) in dirs.iter().zip(best.iter_mut()) {
                let dir = *dir;
                if !meets(dir, centre, radius) {
                    continue;
                }
                for (t, tri) in p.indices.chunks_exact(3).enumerate() {
                    let get = |i: u32| verts.get(i as usize).copied();
                    let (Some(a), Some(b), Some(c)) = (get(tri[0]), get(tri[1]), get(tri[2]))
                    else {
                        continue;
                    };
                    let Some(dist) = hit_triangle(dir, a, b, c) else {
                        continue;
                    };
                    let depth = dist * dir.dot(forward);
                    if depth < near || depth > far {
                        continue;
                    }
                    if best.is_none_or(|b| dist < b.distance) {
                        *best = Some(Pick {
                            mesh: d.mesh,
                            primitives: d.primitives,
                            triangle: t as u32,
                            distance: dist,
                            point: cam.eye + dir * dist,
                        });
                    }
                }
            }
        }
        Ok(best)
    }
}

//! Bounding spheres: computed once per primitives description (object space) and carried to world
//! space with the mesh's f64 world matrix for frustum culling (seed G1, G2).

use ermes::PrimitivesDesc;
use glam::{DMat4, DVec3};

/// A sphere in f64: object space on a primitives node, world space on a drawable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundingSphere {
    pub center: DVec3,
    pub radius: f64,
}

impl BoundingSphere {
    /// The sphere centred on the positions' axis-aligned box that encloses them all; `None` when
    /// there are no positions.
    pub fn from_primitives(p: &PrimitivesDesc) -> Option<BoundingSphere> {
        let first = DVec3::from(p.positions.first()?.map(f64::from));
        let (min, max) = p.positions.iter().fold((first, first), |(lo, hi), v| {
            let v = DVec3::from(v.map(f64::from));
            (lo.min(v), hi.max(v))
        });
        let center = 0.5 * (min + max);
        let radius = p
            .positions
            .iter()
            .map(|v| DVec3::from(v.map(f64::from)).distance_squared(center))
            .fold(0.0f64, f64::max)
            .sqrt();
        Some(BoundingSphere { center, radius })
    }

    /// The sphere carried by `world`: centre transformed, radius scaled by the largest axis scale
    /// (so it still encloses the object under non-uniform scale).
    pub fn transformed(&self, world: &DMat4) -> BoundingSphere {
        let scale = [world.x_axis, world.y_axis, world.z_axis]
            .iter()
            .map(|a| a.truncate().length())
            .fold(0.0f64, f64::max);
        BoundingSphere {
            center: world.transform_point3(self.center),
            radius: self.radius * scale,
        }
    }

    pub fn is_finite(&self) -> bool {
        self.center.is_finite() && self.radius.is_finite() && self.radius >= 0.0
    }
}

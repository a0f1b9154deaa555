//! Cellula frames: where a cellula's origin and axes lie relative to the root cellula, composed in f64
//! down the chain of instancing calls (seed C1: a cellula is a reference frame with a full 3-axis
//! orientation). A frame reached only by translations keeps no linear part, so its points are computed
//! exactly as the plain sums they always were.

/// An affine frame: `point(v) = origin + linear · v`; `linear` is `None` for the identity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellulaFrame {
    pub origin: [f64; 3],
    /// Row-major 3×3 matrix (rotation times scale), `None` when it is the identity.
    pub linear: Option<[[f64; 3]; 3]>,
}

/// A child cellula's transform relative to its parent: scale, then rotation, then translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellulaTransform {
    pub translation: [f64; 3],
    /// Unit quaternion `[x, y, z, w]`.
    pub rotation: [f64; 4],
    pub scale: [f64; 3],
}

impl CellulaTransform {
    pub fn translated(t: [f64; 3]) -> Self {
        CellulaTransform {
            translation: t,
            rotation: [0.0, 0.0, 0.0, 1.0],
            scale: [1.0; 3],
        }
    }

    /// The rotation-and-scale matrix, or `None` when both are the identity.
    fn linear(&self) -> Option<[[f64; 3]; 3]> {
        if self.rotation == [0.0, 0.0, 0.0, 1.0] && self.scale == [1.0; 3] {
            return None;
        }
        let [x, y, z, w] = self.rotation;
        let r = [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - z * w),
                2.0 * (x * z + y * w),
            ],
            [
                2.0 * (x * y + z * w),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - x * w),
            ],
            [
                2.0 * (x * z - y * w),
                2.0 * (y * z + x * w),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ];
        Some(r.map(|row| {
            [
                row[0] * self.scale[0],
                row[1] * self.scale[1],
                row[2] * self.scale[2],
            ]
        }))
    }
}

fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

fn apply(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    m.map(|row| row[0] * v[0] + row[1] * v[1] + row[2] * v[2])
}

impl CellulaFrame {
    /// The root cellula's frame.
    pub const ROOT: CellulaFrame = CellulaFrame {
        origin: [0.0; 3],
        linear: None,
    };

    /// The frame of a child cellula placed by `t` in this one.
    pub fn child(&self, t: &CellulaTransform) -> CellulaFrame {
        let offset = self.vector(t.translation);
        let origin = [
            self.origin[0] + offset[0],
            self.origin[1] + offset[1],
            self.origin[2] + offset[2],
        ];
        let linear = match (&self.linear, t.linear()) {
            (None, l) => l,
            (Some(p), None) => Some(*p),
            (Some(p), Some(l)) => Some(mul(p, &l)),
        };
        CellulaFrame { origin, linear }
    }

    /// A direction (or offset) of this frame in root coordinates.
    pub fn vector(&self, v: [f64; 3]) -> [f64; 3] {
        match &self.linear {
            None => v,
            Some(m) => apply(m, v),
        }
    }

    /// The point of root coordinates `p` in this frame (the inverse of [`point`](Self::point));
    /// a degenerate frame (zero scale) gives the offset from its origin.
    pub fn local_point(&self, p: [f64; 3]) -> [f64; 3] {
        let d = [
            p[0] - self.origin[0],
            p[1] - self.origin[1],
            p[2] - self.origin[2],
        ];
        let Some(m) = &self.linear else {
            return d;
        };
        let cof = |r0: usize, r1: usize, c0: usize, c1: usize| {
            m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
        };
        let det = m[0][0] * cof(1, 2, 1, 2) - m[0][1] * cof(1, 2, 0, 2) + m[0][2] * cof(1, 2, 0, 1);
        if det == 0.0 || !det.is_finite() {
            return d;
        }
        // The inverse is the adjugate over the determinant.
        let inv = [
            [cof(1, 2, 1, 2), -cof(0, 2, 1, 2), cof(0, 1, 1, 2)],
            [-cof(1, 2, 0, 2), cof(0, 2, 0, 2), -cof(0, 1, 0, 2)],
            [cof(1, 2, 0, 1), -cof(0, 2, 0, 1), cof(0, 1, 0, 1)],
        ];
        let v = apply(&inv, d);
        [v[0] / det, v[1] / det, v[2] / det]
    }

    /// A point of this frame in root coordinates.
    pub fn point(&self, v: [f64; 3]) -> [f64; 3] {
        let d = self.vector(v);
        [
            self.origin[0] + d[0],
            self.origin[1] + d[1],
            self.origin[2] + d[2],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_point_inverts_point() {
        let t = CellulaTransform {
            translation: [3.0, -2.0, 7.5],
            rotation: [0.2, -0.4, 0.1, (1.0f64 - 0.04 - 0.16 - 0.01).sqrt()],
            scale: [2.0, 0.5, 3.0],
        };
        let f = CellulaFrame::ROOT
            .child(&t)
            .child(&CellulaTransform::translated([1.0, 1.0, 1.0]));
        for p in [[0.0, 0.0, 0.0], [1.5, -4.0, 9.0], [1e6, 2e-3, -7.0]] {
            let back = f.point(f.local_point(p));
            for k in 0..3 {
                assert!(
                    (back[k] - p[k]).abs() <= 1e-9 * (1.0 + p[k].abs()),
                    "{p:?} -> {back:?}"
                );
            }
        }
        let plain = CellulaFrame::ROOT.child(&CellulaTransform::translated([1.0, 2.0, 3.0]));
        assert_eq!(plain.local_point([1.0, 2.0, 3.0]), [0.0; 3]);
    }

    #[test]
    fn translations_stay_exact_sums_and_rotations_compose() {
        let a = CellulaFrame::ROOT.child(&CellulaTransform::translated([0.1, 0.2, 0.3]));
        let b = a.child(&CellulaTransform::translated([0.7, 0.0, -0.3]));
        assert_eq!(b.linear, None);
        assert_eq!(b.origin, [0.1 + 0.7, 0.2 + 0.0, 0.3 + -0.3]);
        // +90° about Z, scale 2: a child at (1, 0, 0) of it lands at (0, 2, 0).
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let turned = CellulaFrame::ROOT.child(&CellulaTransform {
            translation: [10.0, 0.0, 0.0],
            rotation: [0.0, 0.0, h, h],
            scale: [2.0; 3],
        });
        let c = turned.child(&CellulaTransform::translated([1.0, 0.0, 0.0]));
        for (got, want) in c.origin.iter().zip([10.0, 2.0, 0.0]) {
            assert!((got - want).abs() < 1e-12, "{:?}", c.origin);
        }
        let p = turned.point([0.0, 1.0, 0.0]);
        assert!((p[0] - 8.0).abs() < 1e-12 && p[1].abs() < 1e-12, "{p:?}");
    }
}

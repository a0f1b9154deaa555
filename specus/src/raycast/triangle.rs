//! Rays and the watertight ray-triangle test (Woop, Benthin, Wald, "Watertight Ray/Triangle
//! Intersection", JCGT 2(1), 2013), for one triangle and for a packet of four.
//!
//! Per ray: `kz` is the axis of the largest direction component, `kx`, `ky` the next two
//! (cyclically); the shear `sx = d[kx]/d[kz]`, `sy = d[ky]/d[kz]`, `sz = 1/d[kz]` maps the ray to the
//! +z axis. Per vertex `p`: `a = p - origin`, `x = a[kx] - sx·a[kz]`, `y = a[ky] - sy·a[kz]`,
//! `z = sz·a[kz]`. Edge functions `U = cx·by - cy·bx`, `V = ax·cy - ay·cx`, `W = bx·ay - by·ax`
//! (the barycentric weights of a, b, c, scaled by the determinant `U + V + W`). The hit is inside when
//! U, V, W are all `>= 0` or all `<= 0`; when any of them is exactly 0 in `f32`, all three (and the
//! rest) are recomputed in `f64`, where the products of two `f32`s are exact.
//!
//! The packet code performs the very same `f32` operations lane by lane as the scalar code, so the
//! BVH and the brute-force reference agree bit for bit.

use std::ops::{Add, Mul, Sub};

use glam::Vec3;

/// A ray `origin + t · dir`, with what every query precomputes: the inverse direction and box-plane
/// selection of the slab test, and the permutation and shear of the triangle test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    pub(crate) o: [f32; 3],
    d: [f32; 3],
    /// `1 / dir` per axis (`±inf` for a `±0` component).
    pub(crate) inv: [f32; 3],
    /// Shear `[sx, sy, sz]`.
    pub(crate) s: [f32; 3],
    /// The row of a node (rows 0..3 the minima x, y, z, rows 3..6 the maxima) of the plane the ray
    /// enters (exits) a box through, per axis.
    pub(crate) near: [u8; 3],
    pub(crate) far: [u8; 3],
    /// The axis of the largest direction component.
    pub(crate) kz: u8,
    valid: bool,
}

impl Ray {
    /// A ray from `origin` along `dir` (not necessarily normalised). A ray with a non-finite origin
    /// or direction, or a zero direction, is allowed and hits nothing.
    pub fn new(origin: Vec3, dir: Vec3) -> Ray {
        let d = dir.to_array();
        let valid = origin.is_finite() && dir.is_finite() && dir != Vec3::ZERO;
        let a = [d[0].abs(), d[1].abs(), d[2].abs()];
        let kz = if a[0] >= a[1] && a[0] >= a[2] {
            0
        } else if a[1] >= a[2] {
            1
        } else {
            2
        };
        let (kx, ky) = ((kz + 1) % 3, (kz + 2) % 3);
        let (s, inv) = if valid {
            let dz = d[kz];
            ([d[kx] / dz, d[ky] / dz, 1.0 / dz], d.map(|c| 1.0 / c))
        } else {
            ([0.0; 3], [0.0; 3])
        };
        // The sign bit, so that -0.0 (inverse -inf) enters through the max plane.
        let neg = d.map(|c| c.is_sign_negative());
        let near = std::array::from_fn(|k| k as u8 + if neg[k] { 3 } else { 0 });
        let far = std::array::from_fn(|k| k as u8 + if neg[k] { 0 } else { 3 });
        Ray {
            o: origin.to_array(),
            d,
            inv,
            s,
            near,
            far,
            kz: kz as u8,
            valid,
        }
    }

    pub fn origin(&self) -> Vec3 {
        Vec3::from_array(self.o)
    }

    pub fn dir(&self) -> Vec3 {
        Vec3::from_array(self.d)
    }

    /// The point at distance `t`.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin() + t * self.dir()
    }

    /// Whether the ray can hit anything (finite origin and direction, direction not zero).
    pub fn is_valid(&self) -> bool {
        self.valid
    }
}

/// Transforms a vertex into the ray's sheared space (module doc); `KZ` is the ray's `kz`.
#[inline(always)]
fn transform<const KZ: usize>(p: [f32; 3], r: &Ray) -> [f32; 3] {
    let (kx, ky) = ((KZ + 1) % 3, (KZ + 2) % 3);
    let az = p[KZ] - r.o[KZ];
    let ax = p[kx] - r.o[kx];
    let ay = p[ky] - r.o[ky];
    [ax - r.s[0] * az, ay - r.s[1] * az, r.s[2] * az]
}

/// The `f32` part after the edge functions: sign test, determinant, distance and range. Returns
/// `(t, det)` of a hit.
#[inline(always)]
fn finish(e: [f32; 3], z: [f32; 3], t_min: f32, t_max: f32) -> Option<(f32, f32)> {
    let [u, v, w] = e;
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let t = (u * z[0] + v * z[1] + w * z[2]) / det;
    (t >= t_min && t <= t_max && t.is_finite()).then_some((t, det))
}

/// The whole test in `f64` from the transformed vertices, for when an `f32` edge function is 0.
/// Returns `(t, u, v)`.
#[cold]
#[inline(never)]
fn solve_f64(a: [f32; 3], b: [f32; 3], c: [f32; 3], t_min: f32, t_max: f32) -> Option<[f32; 3]> {
    let [ax, ay, az] = a.map(f64::from);
    let [bx, by, bz] = b.map(f64::from);
    let [cx, cy, cz] = c.map(f64::from);
    let u = cx * by - cy * bx;
    let v = ax * cy - ay * cx;
    let w = bx * ay - by * ax;
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let t = ((u * az + v * bz + w * cz) / det) as f32;
    let ok = t >= t_min && t <= t_max && t.is_finite();
    ok.then_some([t, (v / det) as f32, (w / det) as f32])
}

/// One triangle, `KZ` being the ray's `kz`; returns `(t, u, v)`.
#[inline(always)]
fn intersect<const KZ: usize>(
    tri: [[f32; 3]; 3],
    r: &Ray,
    t_min: f32,
    t_max: f32,
) -> Option<[f32; 3]> {
    let a = transform::<KZ>(tri[0], r);
    let b = transform::<KZ>(tri[1], r);
    let c = transform::<KZ>(tri[2], r);
    let u = c[0] * b[1] - c[1] * b[0];
    let v = a[0] * c[1] - a[1] * c[0];
    let w = b[0] * a[1] - b[1] * a[0];
    if u == 0.0 || v == 0.0 || w == 0.0 {
        return solve_f64(a, b, c, t_min, t_max);
    }
    let (t, det) = finish([u, v, w], [a[2], b[2], c[2]], t_min, t_max)?;
    Some([t, v / det, w / det])
}

/// The watertight test of one triangle: `(t, u, v)` of the hit with `t_min <= t <= t_max`, the hit
/// point being `(1 - u - v) · tri[0] + u · tri[1] + v · tri[2]`. Degenerate triangles that project
/// to a zero area miss; this function does not reject the others (the BVH leaves degenerate
/// triangles out, see the module doc of [`raycast`](super)). This is the brute-force reference of
/// the BVH: its results agree bit for bit.
pub fn intersect_triangle(
    tri: &[Vec3; 3],
    ray: &Ray,
    t_min: f32,
    t_max: f32,
) -> Option<(f32, f32, f32)> {
    if !ray.valid {
        return None;
    }
    let tri = tri.map(|p| p.to_array());
    let r = match ray.kz {
        0 => intersect::<0>(tri, ray, t_min, t_max),
        1 => intersect::<1>(tri, ray, t_min, t_max),
        _ => intersect::<2>(tri, ray, t_min, t_max),
    };
    r.map(|[t, u, v]| (t, u, v))
}

/// Four lanes of `f32`, written so that the compiler emits SIMD.
#[derive(Debug, Clone, Copy)]
pub(crate) struct F4(pub(crate) [f32; 4]);

impl F4 {
    #[inline(always)]
    pub(crate) fn splat(x: f32) -> F4 {
        F4([x; 4])
    }

    /// Lane-wise `if o > self { o } else { self }`: a NaN in `o` is ignored (SSE `maxps`).
    #[inline(always)]
    pub(crate) fn max_ignoring_nan(self, o: F4) -> F4 {
        F4(std::array::from_fn(|l| {
            if o.0[l] > self.0[l] {
                o.0[l]
            } else {
                self.0[l]
            }
        }))
    }

    /// Lane-wise `if o < self { o } else { self }`: a NaN in `o` is ignored (SSE `minps`).
    #[inline(always)]
    pub(crate) fn min_ignoring_nan(self, o: F4) -> F4 {
        F4(std::array::from_fn(|l| {
            if o.0[l] < self.0[l] {
                o.0[l]
            } else {
                self.0[l]
            }
        }))
    }

    /// The mask of lanes where `self <= o`.
    #[inline(always)]
    pub(crate) fn le_mask(self, o: F4) -> u32 {
        bits(std::array::from_fn(|l| self.0[l] <= o.0[l]))
    }

    #[inline(always)]
    pub(crate) fn abs(self) -> F4 {
        F4(self.0.map(f32::abs))
    }
}

/// The lanes set in `b`, as bits.
#[inline(always)]
fn bits(b: [bool; 4]) -> u32 {
    (0..4).fold(0, |m, l| m | (u32::from(b[l]) << l))
}

impl Add for F4 {
    type Output = F4;
    #[inline(always)]
    fn add(self, o: F4) -> F4 {
        F4(std::array::from_fn(|l| self.0[l] + o.0[l]))
    }
}

impl Sub for F4 {
    type Output = F4;
    #[inline(always)]
    fn sub(self, o: F4) -> F4 {
        F4(std::array::from_fn(|l| self.0[l] - o.0[l]))
    }
}

impl Mul for F4 {
    type Output = F4;
    #[inline(always)]
    fn mul(self, o: F4) -> F4 {
        F4(std::array::from_fn(|l| self.0[l] * o.0[l]))
    }
}

/// Four triangles in structure-of-arrays form: `v[vertex][axis][lane]`. Unused lanes hold NaN
/// vertices, which fail every comparison and so never hit (nor trigger the `f64` path).
#[derive(Debug, Clone, Copy)]
#[repr(C, align(16))]
pub(crate) struct Packet {
    pub(crate) v: [[[f32; 4]; 3]; 3],
}

impl Packet {
    pub(crate) const EMPTY: Packet = Packet {
        v: [[[f32::NAN; 4]; 3]; 3],
    };

    /// Puts triangle `tri` into lane `lane` (< 4).
    pub(crate) fn set(&mut self, lane: usize, tri: &[Vec3; 3]) {
        for (vertex, p) in tri.iter().enumerate() {
            for (axis, c) in p.to_array().into_iter().enumerate() {
                self.v[vertex][axis][lane] = c;
            }
        }
    }

    /// The triangle in lane `lane`.
    #[cfg(test)]
    pub(crate) fn get(&self, lane: usize) -> [[f32; 3]; 3] {
        std::array::from_fn(|vertex| std::array::from_fn(|axis| self.v[vertex][axis][lane]))
    }
}

/// The transformed vertices and edge functions of a packet.
struct PacketSetup {
    x: [F4; 3],
    y: [F4; 3],
    z: [F4; 3],
    e: [F4; 3],
}

#[inline(always)]
fn setup<const KZ: usize>(p: &Packet, r: &Ray) -> PacketSetup {
    let (kx, ky) = ((KZ + 1) % 3, (KZ + 2) % 3);
    let (sx, sy, sz) = (F4::splat(r.s[0]), F4::splat(r.s[1]), F4::splat(r.s[2]));
    let mut x = [F4::splat(0.0); 3];
    let mut y = x;
    let mut z = x;
    for i in 0..3 {
        let az = F4(p.v[i][KZ]) - F4::splat(r.o[KZ]);
        let ax = F4(p.v[i][kx]) - F4::splat(r.o[kx]);
        let ay = F4(p.v[i][ky]) - F4::splat(r.o[ky]);
        x[i] = ax - sx * az;
        y[i] = ay - sy * az;
        z[i] = sz * az;
    }
    let u = x[2] * y[1] - y[2] * x[1];
    let v = x[0] * y[2] - y[0] * x[2];
    let w = x[1] * y[0] - y[1] * x[0];
    PacketSetup {
        x,
        y,
        z,
        e: [u, v, w],
    }
}

impl PacketSetup {
    fn lane_vertices(&self, l: usize) -> [[f32; 3]; 3] {
        std::array::from_fn(|i| [self.x[i].0[l], self.y[i].0[l], self.z[i].0[l]])
    }

    /// Whether some lane has an edge function that is exactly 0.
    #[inline(always)]
    fn any_zero(&self) -> bool {
        let [u, v, w] = self.e;
        bits(std::array::from_fn(|l| {
            (u.0[l] == 0.0) | (v.0[l] == 0.0) | (w.0[l] == 0.0)
        })) != 0
    }

    /// The nearest hit lane by the scalar path (when some edge function is 0).
    #[cold]
    #[inline(never)]
    fn slow(&self, t_min: f32, t_max: f32) -> Option<(usize, [f32; 3])> {
        let mut best: Option<(usize, [f32; 3])> = None;
        for l in 0..4 {
            if let Some(h) = self.lane(l, t_min, t_max)
                && best.is_none_or(|(_, b)| h[0] < b[0])
            {
                best = Some((l, h));
            }
        }
        best
    }

    /// Lane `l` by the scalar path (`f32`, or `f64` when an edge function is 0): `(t, u, v)`.
    fn lane(&self, l: usize, t_min: f32, t_max: f32) -> Option<[f32; 3]> {
        let [a, b, c] = self.lane_vertices(l);
        let e = [self.e[0].0[l], self.e[1].0[l], self.e[2].0[l]];
        if e.contains(&0.0) {
            return solve_f64(a, b, c, t_min, t_max);
        }
        let (t, det) = finish(e, [a[2], b[2], c[2]], t_min, t_max)?;
        Some([t, e[1] / det, e[2] / det])
    }

    /// Per lane `t` (of the `f32` path), the mask of lanes hit in `[t_min, t_max]`, and the
    /// determinants.
    #[inline(always)]
    fn distances(&self, t_min: f32, t_max: f32) -> ([f32; 4], u32, F4) {
        let [u, v, w] = self.e;
        let det = u + v + w;
        let num = u * self.z[0] + v * self.z[1] + w * self.z[2];
        let t: [f32; 4] = std::array::from_fn(|l| num.0[l] / det.0[l]);
        let ok = bits(std::array::from_fn(|l| {
            let (u, v, w) = (u.0[l], v.0[l], w.0[l]);
            let neg = (u < 0.0) | (v < 0.0) | (w < 0.0);
            let pos = (u > 0.0) | (v > 0.0) | (w > 0.0);
            let tl = t[l];
            !(neg & pos)
                & (det.0[l] != 0.0)
                & (tl >= t_min)
                & (tl <= t_max)
                & (tl.abs() < f32::INFINITY)
        }));
        (t, ok, det)
    }
}

/// Whether some triangle of the packet is hit in `[t_min, t_max]`.
#[inline(always)]
pub(crate) fn packet_any<const KZ: usize>(p: &Packet, r: &Ray, t_min: f32, t_max: f32) -> bool {
    let s = setup::<KZ>(p, r);
    if s.any_zero() {
        return s.slow(t_min, t_max).is_some();
    }
    s.distances(t_min, t_max).1 != 0
}

/// The nearest hit of the packet in `[t_min, t_max]`: `(lane, t, u, v)`; the lowest lane among
/// equal distances.
#[inline(always)]
pub(crate) fn packet_closest<const KZ: usize>(
    p: &Packet,
    r: &Ray,
    t_min: f32,
    t_max: f32,
) -> Option<(usize, [f32; 3])> {
    let s = setup::<KZ>(p, r);
    if s.any_zero() {
        return s.slow(t_min, t_max);
    }
    let (t, mut hits, det) = s.distances(t_min, t_max);
    let mut best = None;
    let mut best_t = f32::INFINITY;
    while hits != 0 {
        let l = hits.trailing_zeros() as usize;
        hits &= hits - 1;
        if t[l] < best_t {
            best_t = t[l];
            best = Some(l);
        }
    }
    let l = best?;
    let d = det.0[l];
    Some((l, [best_t, s.e[1].0[l] / d, s.e[2].0[l] / d]))
}

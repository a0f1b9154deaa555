//! What a motion item means over time (seed C2 with the motion given as samples rather than an
//! equation): a cellula's translation, rotation and scale relative to its parent as functions of
//! simulation time, sampled from the keys of a [`super::motion`] item with step, linear or
//! cubic-spline interpolation as glTF 2.0 §3.11.2 defines them, repeating with the clip's duration.
//! The Nucleus samples it every tick (`nucleus::cellula::keyframes`), the importer to bound what an
//! animation sweeps; [`Keyframed::sample`] is pure, so a replay at the same times gives the same
//! poses bit for bit.

use glam::{DQuat, DVec3};

use super::motion::{Interpolation, MotionChannel, MotionData, MotionPath};

/// A checked keyframed motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Keyframed {
    data: MotionData,
}

/// Where a keyframed cellula is at one time; `None` for what no channel animates (the cellula keeps
/// its instancing transform there).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub translation: Option<DVec3>,
    pub rotation: Option<DQuat>,
    pub scale: Option<DVec3>,
}

impl Keyframed {
    /// The motion of `data`, or what is wrong with it.
    pub fn new(data: MotionData) -> Result<Keyframed, String> {
        data.check()?;
        Ok(Keyframed { data })
    }

    /// Properties it animates (1 to 3).
    pub fn channel_count(&self) -> usize {
        self.data.channels.len()
    }

    /// The clip's length (s).
    pub fn duration(&self) -> f64 {
        f64::from(self.data.duration)
    }

    /// The pose at simulation time `t` (s), `t` taken modulo the duration (negative times too).
    pub fn sample(&self, t: f64) -> Pose {
        let d = self.duration();
        let local = if t.is_finite() { t.rem_euclid(d) } else { 0.0 };
        let mut pose = Pose {
            translation: None,
            rotation: None,
            scale: None,
        };
        for c in &self.data.channels {
            let v = sample_channel(c, local);
            match c.path {
                MotionPath::Translation => pose.translation = Some(DVec3::new(v[0], v[1], v[2])),
                MotionPath::Scale => pose.scale = Some(DVec3::new(v[0], v[1], v[2])),
                MotionPath::Rotation => {
                    let q = DQuat::from_xyzw(v[0], v[1], v[2], v[3]);
                    let len = q.length();
                    pose.rotation = Some(if len > 1e-12 {
                        q / len
                    } else {
                        DQuat::IDENTITY
                    });
                }
            }
        }
        pose
    }
}

/// The value (`width` components, f64) of `c` at local time `t`.
fn sample_channel(c: &MotionChannel, t: f64) -> [f64; 4] {
    let w = c.path.width();
    let times = &c.times;
    let n = times.len();
    let per_key = w * c.interpolation.values_per_key();
    // The value proper of key `k` (the middle of a cubic spline's triple).
    let value = |k: usize| -> [f64; 4] {
        let at = k * per_key
            + if c.interpolation == Interpolation::CubicSpline {
                w
            } else {
                0
            };
        let mut out = [0.0; 4];
        for (i, o) in out.iter_mut().enumerate().take(w) {
            *o = f64::from(c.values[at + i]);
        }
        out
    };
    // Before the first key and after the last: their values.
    if t <= f64::from(times[0]) {
        return value(0);
    }
    if t >= f64::from(times[n - 1]) {
        return value(n - 1);
    }
    // The interval [k, k + 1] holding t.
    let k = times.partition_point(|&x| f64::from(x) <= t) - 1;
    let (t0, t1) = (f64::from(times[k]), f64::from(times[k + 1]));
    let dt = t1 - t0;
    let s = (t - t0) / dt;
    match c.interpolation {
        Interpolation::Step => value(k),
        Interpolation::Linear => {
            let (a, b) = (value(k), value(k + 1));
            if c.path == MotionPath::Rotation {
                let qa = DQuat::from_xyzw(a[0], a[1], a[2], a[3]);
                let qb = DQuat::from_xyzw(b[0], b[1], b[2], b[3]);
                let q = slerp(qa, qb, s);
                [q.x, q.y, q.z, q.w]
            } else {
                std::array::from_fn(|i| a[i] + (b[i] - a[i]) * s)
            }
        }
        Interpolation::CubicSpline => {
            // p(s) = h00 p0 + h10 dt m0 + h01 p1 + h11 dt m1, m0 the out-tangent of key k, m1 the
            // in-tangent of key k + 1.
            let comp = |key: usize, part: usize, i: usize| {
                f64::from(c.values[key * per_key + part * w + i])
            };
            let (s2, s3) = (s * s, s * s * s);
            let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
            let h10 = s3 - 2.0 * s2 + s;
            let h01 = -2.0 * s3 + 3.0 * s2;
            let h11 = s3 - s2;
            let mut out = [0.0; 4];
            for (i, o) in out.iter_mut().enumerate().take(w) {
                *o = h00 * comp(k, 1, i)
                    + h10 * dt * comp(k, 2, i)
                    + h01 * comp(k + 1, 1, i)
                    + h11 * dt * comp(k + 1, 0, i);
            }
            out
        }
    }
}

/// Spherical linear interpolation along the shorter arc (glTF's keys may flip sign between keys);
/// linear and renormalised where the two are almost parallel.
fn slerp(a: DQuat, b: DQuat, s: f64) -> DQuat {
    let mut dot = a.dot(b);
    let b = if dot < 0.0 {
        dot = -dot;
        -b
    } else {
        b
    };
    if dot > 0.9995 {
        return (a + (b - a) * s).normalize();
    }
    let theta = dot.clamp(-1.0, 1.0).acos();
    let sin = theta.sin();
    (a * (((1.0 - s) * theta).sin() / sin) + b * ((s * theta).sin() / sin)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn channel(
        path: MotionPath,
        interpolation: Interpolation,
        times: &[f32],
        values: &[f32],
    ) -> MotionChannel {
        MotionChannel {
            path,
            interpolation,
            times: times.to_vec(),
            values: values.to_vec(),
        }
    }

    #[test]
    fn step_linear_and_repetition() {
        let k = Keyframed::new(MotionData {
            duration: 4.0,
            channels: vec![
                channel(
                    MotionPath::Translation,
                    Interpolation::Linear,
                    &[1.0, 3.0],
                    &[0.0, 0.0, 0.0, 2.0, 4.0, 6.0],
                ),
                channel(
                    MotionPath::Scale,
                    Interpolation::Step,
                    &[0.0, 2.0],
                    &[1.0, 1.0, 1.0, 3.0, 3.0, 3.0],
                ),
            ],
        })
        .expect("valid");
        let p = k.sample(2.0);
        assert_eq!(p.translation, Some(DVec3::new(1.0, 2.0, 3.0)));
        assert_eq!(p.scale, Some(DVec3::splat(3.0)));
        assert_eq!(p.rotation, None);
        // Held before the first key, repeating with the duration, negative times too.
        assert_eq!(k.sample(0.5).translation, Some(DVec3::ZERO));
        assert_eq!(k.sample(6.0), k.sample(2.0));
        assert_eq!(k.sample(-2.0), k.sample(2.0));
        assert_eq!(k.sample(1.9).scale, Some(DVec3::ONE));
        assert_eq!(k.sample(f64::NAN), k.sample(0.0));
    }

    #[test]
    fn rotations_slerp_the_short_way_at_constant_speed() {
        let half = std::f32::consts::FRAC_1_SQRT_2;
        // 0 to 90 degrees about z; the second key stored with its sign flipped.
        let k = Keyframed::new(MotionData {
            duration: 1.0,
            channels: vec![channel(
                MotionPath::Rotation,
                Interpolation::Linear,
                &[0.0, 1.0],
                &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -half, -half],
            )],
        })
        .expect("valid");
        for (t, deg) in [(0.25, 22.5f64), (0.5, 45.0), (0.75, 67.5)] {
            let q = k.sample(t).rotation.expect("rotation");
            let want = DQuat::from_rotation_z(deg.to_radians());
            assert!(q.dot(want).abs() > 1.0 - 1e-12, "{t}: {q:?} vs {want:?}");
        }
    }

    #[test]
    fn cubic_splines_are_hermite_with_tangents_scaled_by_the_interval() {
        // One component: p0 = 0, p1 = 1, out-tangent of key 0 = 2 per second, in-tangent of key 1 =
        // 0, keys 2 s apart. p(s) = h10·2·2 + h01·1.
        let k = Keyframed::new(MotionData {
            duration: 2.0,
            channels: vec![channel(
                MotionPath::Translation,
                Interpolation::CubicSpline,
                &[0.0, 2.0],
                &[
                    9.0, 9.0, 9.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, // key 0: in, value, out
                    0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 9.0, 9.0, 9.0, // key 1
                ],
            )],
        })
        .expect("valid");
        for s in [0.0, 0.25, 0.5, 0.75] {
            let x = k.sample(2.0 * s).translation.expect("t").x;
            let want = (s * s * s - 2.0 * s * s + s) * 4.0 + (-2.0 * s * s * s + 3.0 * s * s);
            assert!((x - want).abs() < 1e-12, "{s}: {x} vs {want}");
        }
        // Keys hit exactly.
        assert_eq!(k.sample(0.0).translation, Some(DVec3::ZERO));
    }
}

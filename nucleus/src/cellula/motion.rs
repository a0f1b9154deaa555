//! Equations of motion of a cellula's centre relative to its parent (seed C2), evaluated at simulation
//! time `t` in seconds (f64), and the spin of its orientation.
//!
//! Elliptical orbits are Keplerian with the parent's centre at one focus: the mean anomaly
//! `M = phase + 2π t / period` is turned into the eccentric anomaly `E` by solving Kepler's equation
//! `M = E − e sin E` ([`solve_kepler`]) with a safeguarded Newton iteration. `E` is bracketed by
//! `[M − e, M + e]` (because `|E − M| = e |sin E| ≤ e`) and `f(E) = E − e sin E − M` is strictly
//! increasing, so a Newton step that leaves the bracket is replaced by bisection: the solver converges for
//! every `e` in `[0, 1)`, including the 0.99 of a sun-grazing comet near perihelion, where plain Newton
//! from `E₀ = M` overshoots.

use std::f64::consts::{PI, TAU};

use glam::{DQuat, DVec3};

/// How a cellula's centre moves in its parent's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// At rest at `position`.
    Fixed { position: DVec3 },
    /// Uniform motion: at `start` when `t = 0`, moving with `velocity` (m/s).
    Linear { start: DVec3, velocity: DVec3 },
    /// A circle of `radius` about the parent's centre in the plane perpendicular to `axis`, counter-
    /// clockwise seen from the tip of `axis`; `phase` is the angle (radians) at `t = 0`.
    Circular {
        radius: f64,
        period: f64,
        phase: f64,
        axis: DVec3,
    },
    /// A Kepler ellipse with the parent's centre at a focus. In the orbital frame the ellipse lies in the
    /// x–y plane with perihelion on +x; `orientation` turns that frame into the parent's. `phase` is the
    /// mean anomaly at `t = 0` (0: at perihelion).
    Elliptical {
        semi_major: f64,
        eccentricity: f64,
        period: f64,
        phase: f64,
        orientation: DQuat,
    },
}

/// A uniform rotation of a cellula's frame about `axis` (in the cellula's base orientation), one turn
/// per `period` seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spin {
    pub axis: DVec3,
    pub period: f64,
}

/// The largest eccentricity accepted by [`Motion::validate`].
pub const MAX_ECCENTRICITY: f64 = 0.999;

impl Motion {
    /// At rest at the parent's centre.
    pub const ORIGIN: Motion = Motion::Fixed {
        position: DVec3::ZERO,
    };

    /// Checks that every number is finite and in range; returns what is wrong otherwise.
    pub fn validate(&self) -> Result<(), &'static str> {
        let finite = |v: DVec3| v.is_finite();
        match *self {
            Motion::Fixed { position } => finite(position)
                .then_some(())
                .ok_or("fixed position is not finite"),
            Motion::Linear { start, velocity } => (finite(start) && finite(velocity))
                .then_some(())
                .ok_or("linear start or velocity is not finite"),
            Motion::Circular {
                radius,
                period,
                phase,
                axis,
            } => {
                if !(radius.is_finite() && radius >= 0.0) {
                    Err("circular radius must be finite and >= 0")
                } else if !(period.is_finite() && period > 0.0) {
                    Err("circular period must be finite and > 0")
                } else if !phase.is_finite() {
                    Err("circular phase is not finite")
                } else if !(finite(axis) && axis.length_squared() > 0.0) {
                    Err("circular axis must be finite and non-zero")
                } else {
                    Ok(())
                }
            }
            Motion::Elliptical {
                semi_major,
                eccentricity,
                period,
                phase,
                orientation,
            } => {
                if !(semi_major.is_finite() && semi_major >= 0.0) {
                    Err("semi-major axis must be finite and >= 0")
                } else if !(0.0..=MAX_ECCENTRICITY).contains(&eccentricity) {
                    Err("eccentricity must be in [0, 0.999]")
                } else if !(period.is_finite() && period > 0.0) {
                    Err("orbital period must be finite and > 0")
                } else if !phase.is_finite() {
                    Err("orbital phase is not finite")
                } else if !(orientation.is_finite() && orientation.length_squared() > 0.0) {
                    Err("orbit orientation must be a finite non-zero quaternion")
                } else {
                    Ok(())
                }
            }
        }
    }

    /// Whether the position changes with time.
    pub fn is_moving(&self) -> bool {
        match *self {
            Motion::Fixed { .. } => false,
            Motion::Linear { velocity, .. } => velocity != DVec3::ZERO,
            Motion::Circular { radius, .. } => radius != 0.0,
            Motion::Elliptical { semi_major, .. } => semi_major != 0.0,
        }
    }

    /// The centre's position in the parent's frame at time `t`.
    pub fn position(&self, t: f64) -> DVec3 {
        match *self {
            Motion::Fixed { position } => position,
            Motion::Linear { start, velocity } => start + velocity * t,
            Motion::Circular {
                radius,
                period,
                phase,
                axis,
            } => {
                let (u, v) = plane_basis(axis);
                let angle = phase + TAU * (t / period).fract();
                let (s, c) = angle.sin_cos();
                (u * c + v * s) * radius
            }
            Motion::Elliptical {
                semi_major,
                eccentricity: e,
                period,
                phase,
                orientation,
            } => {
                let mean = phase + TAU * (t / period).fract();
                let ecc = solve_kepler(mean, e);
                let (s, c) = ecc.sin_cos();
                let b = semi_major * (1.0 - e * e).sqrt();
                orientation.normalize() * DVec3::new(semi_major * (c - e), b * s, 0.0)
            }
        }
    }

    /// The largest distance from the parent's centre over all times up to `t` (for enclosing radii):
    /// the orbit's farthest point for periodic motions, the current distance bound for linear motion.
    pub fn reach(&self, t: f64) -> f64 {
        match *self {
            Motion::Fixed { position } => position.length(),
            Motion::Linear { start, velocity } => {
                start.length() + velocity.length() * t.abs().max(0.0)
            }
            Motion::Circular { radius, .. } => radius,
            Motion::Elliptical {
                semi_major,
                eccentricity,
                ..
            } => semi_major * (1.0 + eccentricity),
        }
    }
}

impl Spin {
    pub fn validate(&self) -> Result<(), &'static str> {
        if !(self.axis.is_finite() && self.axis.length_squared() > 0.0) {
            Err("spin axis must be finite and non-zero")
        } else if !(self.period.is_finite() && self.period != 0.0) {
            Err("spin period must be finite and non-zero")
        } else {
            Ok(())
        }
    }

    /// The rotation after `t` seconds.
    pub fn rotation(&self, t: f64) -> DQuat {
        let angle = TAU * (t / self.period).fract();
        DQuat::from_axis_angle(self.axis.normalize(), angle)
    }
}

/// Two unit vectors `(u, v)` spanning the plane perpendicular to `axis`, with `u × v = axis`.
fn plane_basis(axis: DVec3) -> (DVec3, DVec3) {
    let n = axis.normalize();
    let u = n.any_orthonormal_vector();
    (u, n.cross(u))
}

/// Solves Kepler's equation `M = E − e sin E` for the eccentric anomaly `E` (radians), for `e` in
/// `[0, 1)`. The result lies in the same turn as `M` reduced to `[−π, π]`.
pub fn solve_kepler(mean_anomaly: f64, e: f64) -> f64 {
    if !mean_anomaly.is_finite() || !e.is_finite() {
        return f64::NAN;
    }
    // Reduce to [-π, π]; the solution is odd in M.
    let mut m = mean_anomaly.rem_euclid(TAU);
    if m > PI {
        m -= TAU;
    }
    let e = e.clamp(0.0, MAX_ECCENTRICITY);
    let (mut lo, mut hi) = (m - e, m + e);
    // Safe start (Danby): E0 = M + 0.85 e sign(sin M).
    let mut x = (m + 0.85 * e * m.signum()).clamp(lo, hi);
    for _ in 0..64 {
        let (s, c) = x.sin_cos();
        let f = x - e * s - m;
        if f == 0.0 {
            return x;
        }
        if f > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let fp = 1.0 - e * c;
        let mut next = x - f / fp;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - x).abs() <= 1e-15 * (1.0 + x.abs()) {
            return next;
        }
        x = next;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kepler_residual_is_tiny_for_all_eccentricities() {
        for &e in &[0.0, 0.1, 0.5, 0.9, 0.97, 0.99, 0.999] {
            for i in 0..=2000 {
                let m = -PI + TAU * f64::from(i) / 2000.0;
                let ecc = solve_kepler(m, e);
                // Modulo a whole turn: M = -π and M = π are the same point.
                let r = (ecc - e * ecc.sin() - m + PI).rem_euclid(TAU) - PI;
                assert!(r.abs() < 1e-12, "e={e} M={m}: residual {r}");
            }
        }
    }
}

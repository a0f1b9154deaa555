//! The ultranaut's own camera in the viewer: taking the view from a channel's scripted camera,
//! flying and looking, and easing back to the scripted path.
//!
//! The view lives in the frame of the group the scripted camera is attached to (the extraction's
//! anchor), in f64, and reaches Specus as `SetUltranautView` messages, which a recording keeps as
//! inputs. The flying speed is the distance to the nearest surface per second (picked by Specus in a
//! few directions each frame), so one second of flight covers the way to what is in front at any
//! scale — from orbit to street level — and the near plane follows that distance down.

use ermes::CameraDesc;
use glam::DVec3;

/// The pixels of a `width` x `height` image whose nearest hit sets the flying speed: the centre and
/// four points at 20% and 80% across and down (one `SceneGraph::pick_many` per frame).
pub fn speed_probes(width: u32, height: u32) -> [(f64, f64); 5] {
    let (w, h) = (f64::from(width), f64::from(height));
    [
        (w * 0.5, h * 0.5),
        (w * 0.2, h * 0.5),
        (w * 0.8, h * 0.5),
        (w * 0.5, h * 0.2),
        (w * 0.5, h * 0.8),
    ]
}

/// How long the way back to the scripted camera takes, seconds.
pub const RETURN_S: f64 = 1.0;
/// Speed per metre of distance to the nearest surface, 1/s.
pub const SPEED_PER_METRE: f64 = 1.0;
/// The nearest distance the speed is computed from, metres (so that touching a surface is not
/// standing still).
pub const MIN_DISTANCE: f64 = 1.0e-3;
/// The speed factor while Shift is held.
pub const FAST: f64 = 5.0;
/// How near to straight up or down the view may pitch, radians.
const POLE_MARGIN: f64 = 0.02;

/// What the keys and the mouse ask of the ultranaut this frame: each axis in -1..=1 (forward,
/// right, up), and the look change in radians (yaw to the right, pitch up).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Controls {
    pub forward: f64,
    pub right: f64,
    pub up: f64,
    pub fast: bool,
    pub yaw: f64,
    pub pitch: f64,
}

impl Controls {
    pub fn is_idle(&self) -> bool {
        *self
            == Controls {
                fast: self.fast,
                ..Controls::default()
            }
    }
}

/// The ultranaut's camera.
#[derive(Debug, Clone, PartialEq)]
pub struct Ultranaut {
    eye: DVec3,
    /// Unit view direction.
    forward: DVec3,
    /// The scripted camera's up, which yaw turns about.
    up: DVec3,
    fov_y_deg: f32,
    near: f32,
    far: f32,
    /// The last distance to a surface (what the speed uses when nothing is in sight).
    distance: f64,
    /// Seconds into the way back to the scripted camera, when returning.
    returning: Option<f64>,
}

impl Ultranaut {
    /// Takes the view from the scripted camera `scripted`.
    pub fn take(scripted: &CameraDesc) -> Ultranaut {
        let eye = DVec3::from(scripted.eye);
        let target = DVec3::from(scripted.target);
        Ultranaut {
            eye,
            forward: (target - eye).normalize(),
            up: DVec3::from(scripted.up.map(f64::from)).normalize(),
            fov_y_deg: scripted.fov_y_deg,
            near: scripted.near,
            far: scripted.far,
            distance: eye.distance(target),
            returning: None,
        }
    }

    #[cfg(test)]
    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    pub fn is_returning(&self) -> bool {
        self.returning.is_some()
    }

    /// The speed the ultranaut flies at, metres per second, with the nearest surface `distance`
    /// away.
    pub fn speed(distance: f64, fast: bool) -> f64 {
        SPEED_PER_METRE * distance.max(MIN_DISTANCE) * if fast { FAST } else { 1.0 }
    }

    /// One frame of flight: `dt` seconds of `controls`, the nearest surface `surface` metres away
    /// (`None`: nothing in sight, the last distance holds). Returns the new view. Flying cancels a
    /// way back.
    pub fn fly(&mut self, controls: &Controls, dt: f64, surface: Option<f64>) -> CameraDesc {
        if let Some(d) = surface.filter(|d| d.is_finite() && *d > 0.0) {
            self.distance = d;
        }
        if !controls.is_idle() {
            self.returning = None;
        }
        self.look(controls.yaw, controls.pitch);
        let right = self.forward.cross(self.up).normalize();
        let step = Self::speed(self.distance, controls.fast) * dt;
        let motion =
            self.forward * controls.forward + right * controls.right + self.up * controls.up;
        if motion.length_squared() > 0.0 {
            self.eye += motion.normalize() * step * motion.length().min(1.0);
        }
        self.view()
    }

    /// Turns the view: yaw about the scripted up, pitch about the right axis, never through the
    /// poles.
    fn look(&mut self, yaw: f64, pitch: f64) {
        if yaw != 0.0 {
            self.forward = glam::DQuat::from_axis_angle(self.up, -yaw) * self.forward;
        }
        if pitch != 0.0 {
            let from_up = self.forward.dot(self.up).clamp(-1.0, 1.0).acos();
            let to = (from_up - pitch).clamp(POLE_MARGIN, std::f64::consts::PI - POLE_MARGIN);
            let right = self.forward.cross(self.up).normalize();
            self.forward = glam::DQuat::from_axis_angle(right, from_up - to) * self.forward;
        }
        self.forward = self.forward.normalize();
    }

    /// The view as Specus takes it: looking `distance` ahead, the near plane a hundredth of the
    /// distance to the nearest surface (never beyond the scripted camera's), the far plane the
    /// scripted camera's or, flown far out, ten such distances.
    pub fn view(&self) -> CameraDesc {
        let near = ((self.distance * 0.01) as f32).clamp(1.0e-5, self.near);
        let far = self.far.max((self.distance * 10.0) as f32).max(near * 2.0);
        CameraDesc {
            eye: self.eye.into(),
            target: (self.eye + self.forward * self.distance.max(MIN_DISTANCE)).into(),
            up: self.up.as_vec3().into(),
            fov_y_deg: self.fov_y_deg,
            near,
            far,
        }
    }

    /// Starts easing back to the scripted camera.
    pub fn start_return(&mut self) {
        self.returning.get_or_insert(0.0);
    }

    /// One frame of the way back towards `scripted` (where it is now: it may be moving): the view
    /// to show, or `None` once the ultranaut has arrived and the scripted camera has the view again.
    /// The eye and direction follow a smoothstep over [`RETURN_S`].
    pub fn step_return(&mut self, scripted: &CameraDesc, dt: f64) -> Option<CameraDesc> {
        let t = self.returning.as_mut()?;
        *t += dt;
        if *t >= RETURN_S {
            return None;
        }
        // Each frame covers the share of what is left that keeps the whole way on the smoothstep.
        let left_before = 1.0 - smoothstep(((*t - dt) / RETURN_S).clamp(0.0, 1.0));
        let left_after = 1.0 - smoothstep(*t / RETURN_S);
        let k = if left_before > 0.0 {
            1.0 - left_after / left_before
        } else {
            1.0
        };
        let goal = Ultranaut::take(scripted);
        self.eye += (goal.eye - self.eye) * k;
        let f = self.forward + (goal.forward - self.forward) * k;
        if f.length_squared() > 1e-12 {
            self.forward = f.normalize();
        }
        self.fov_y_deg += (goal.fov_y_deg - self.fov_y_deg) * k as f32;
        self.distance += (goal.distance - self.distance) * k;
        self.up = goal.up;
        Some(self.view())
    }
}

fn smoothstep(s: f64) -> f64 {
    s * s * (3.0 - 2.0 * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scripted() -> CameraDesc {
        CameraDesc {
            eye: [0.0, -10.0, 2.0],
            target: [0.0, 0.0, 2.0],
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 50.0,
            near: 0.1,
            far: 500.0,
        }
    }

    fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
        DVec3::from(a).distance(DVec3::from(b)) <= tol
    }

    #[test]
    fn taking_the_view_keeps_the_scripted_camera_exactly() {
        let u = Ultranaut::take(&scripted());
        let v = u.view();
        assert_eq!(v.eye, scripted().eye);
        assert!(close(v.target, scripted().target, 1e-12));
        assert_eq!((v.fov_y_deg, v.near, v.far), (50.0, 0.1, 500.0));
    }

    #[test]
    fn one_second_forward_covers_the_distance_to_the_surface_at_any_scale() {
        for distance in [1.0e-2, 1.0, 1.0e3, 1.0e7] {
            let mut u = Ultranaut::take(&scripted());
            let go = Controls {
                forward: 1.0,
                ..Controls::default()
            };
            for _ in 0..10 {
                u.fly(&go, 0.1, Some(distance));
            }
            let moved = u.eye().distance(DVec3::from(scripted().eye));
            assert!(
                (moved - distance).abs() <= 1e-9 * distance,
                "{distance}: {moved}"
            );
            assert!(u.view().near <= (distance * 0.01).max(1e-5) as f32 * 1.0001);
        }
    }

    #[test]
    fn looking_turns_about_the_up_axis_and_stops_short_of_the_poles() {
        let mut u = Ultranaut::take(&scripted());
        let quarter = Controls {
            yaw: std::f64::consts::FRAC_PI_2,
            ..Controls::default()
        };
        let v = u.fly(&quarter, 0.0, None);
        // Looking along +y, a quarter turn right looks along +x.
        let dir = DVec3::from(v.target) - DVec3::from(v.eye);
        assert!(dir.normalize().distance(DVec3::X) < 1e-12, "{dir}");
        let up = Controls {
            pitch: 10.0,
            ..Controls::default()
        };
        let v = u.fly(&up, 0.0, None);
        let dir = (DVec3::from(v.target) - DVec3::from(v.eye)).normalize();
        let from_up = dir.dot(DVec3::Z).acos();
        assert!((from_up - POLE_MARGIN).abs() < 1e-9, "{from_up}");
    }

    #[test]
    fn the_way_back_ends_on_the_scripted_camera_in_one_second() {
        let mut u = Ultranaut::take(&scripted());
        let away = Controls {
            forward: 1.0,
            right: 1.0,
            yaw: 1.0,
            ..Controls::default()
        };
        for _ in 0..20 {
            u.fly(&away, 0.05, Some(30.0));
        }
        u.start_return();
        let mut frames = 0;
        let mut last = u.view();
        let mut steps = Vec::new();
        while let Some(v) = u.step_return(&scripted(), 0.02) {
            steps.push(DVec3::from(v.eye).distance(DVec3::from(last.eye)));
            last = v;
            frames += 1;
            assert!(frames < 100, "never arrives");
        }
        assert_eq!(frames, 49, "1 s at 50 frames per second");
        assert!(close(last.eye, scripted().eye, 0.05), "{:?}", last.eye);
        // Smooth: slow at both ends, fastest midway.
        let mid = steps[steps.len() / 2];
        assert!(
            steps[0] < mid && *steps.last().expect("steps") < mid,
            "{steps:?}"
        );
    }
}

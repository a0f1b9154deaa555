//! The Tabularium motion format: keyframed translation, rotation and scale of one cellula over time
//! (seed C2, a cellula's motion equations), in a Data item of kind `animation`. glTF node animations
//! become these ([`super::animation`]); the Nucleus samples them every tick (`ALI_CellulaAnimate`).
//!
//! # The format, version 1
//!
//! All numbers are little-endian; `f32` is IEEE 754 binary32.
//!
//! ```text
//! offset size  field
//! 0      4     magic          "UMOT"
//! 4      2     version        u16, = 1 (MOTION_FORMAT_VERSION)
//! 6      2     channel_count  u16, 1..=3
//! 8      4     duration       f32 > 0 and finite: the clip's length; motion repeats with this period
//! 12     ...   channels, each:
//!              path           u8: 0 translation (3 components), 1 rotation (4: x y z w), 2 scale (3)
//!              interpolation  u8: 0 step, 1 linear, 2 cubic spline
//!              reserved       u16 = 0
//!              key_count      u32 >= 1
//!              times          key_count × f32, finite, strictly increasing, in 0..=duration
//!              values         key_count × components f32 (× 3 for cubic spline: in-tangent, value,
//!                             out-tangent per key, as glTF stores them), finite
//! ```
//!
//! A path appears at most once. [`decode`] checks all of that, never panics and allocates only after
//! the lengths are known to fit the input; failures are [`MotionDecodeError`]s naming the byte offset.

/// The magic at the start of every motion item.
pub const MOTION_MAGIC: [u8; 4] = *b"UMOT";
/// The version this code writes and reads.
pub const MOTION_FORMAT_VERSION: u16 = 1;
/// The name of the Data item an imported node tabula keeps its motion in.
pub const MOTION_ITEM: &str = "motion.umot";

/// What a channel animates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum MotionPath {
    Translation,
    Rotation,
    Scale,
}

impl MotionPath {
    /// Components of one value.
    pub fn width(self) -> usize {
        match self {
            MotionPath::Rotation => 4,
            _ => 3,
        }
    }

    fn tag(self) -> u8 {
        match self {
            MotionPath::Translation => 0,
            MotionPath::Rotation => 1,
            MotionPath::Scale => 2,
        }
    }
}

/// How values between keys are found (glTF 2.0 §3.11.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// The previous key's value.
    Step,
    /// Linear; spherical linear for rotations.
    Linear,
    /// Cubic Hermite with the stored tangents.
    CubicSpline,
}

impl Interpolation {
    fn tag(self) -> u8 {
        match self {
            Interpolation::Step => 0,
            Interpolation::Linear => 1,
            Interpolation::CubicSpline => 2,
        }
    }

    /// Stored values per key and component.
    pub fn values_per_key(self) -> usize {
        match self {
            Interpolation::CubicSpline => 3,
            _ => 1,
        }
    }
}

/// One animated property.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionChannel {
    pub path: MotionPath,
    pub interpolation: Interpolation,
    pub times: Vec<f32>,
    /// `times.len() × path.width() × interpolation.values_per_key()` numbers.
    pub values: Vec<f32>,
}

/// A cellula's keyframed motion.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionData {
    /// The period after which the motion repeats (the whole clip's length, the same for every
    /// cellula the clip moves, so they stay in step).
    pub duration: f32,
    pub channels: Vec<MotionChannel>,
}

/// Why a motion item could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("motion data byte {offset}: {problem}")]
pub struct MotionDecodeError {
    pub offset: usize,
    pub problem: String,
}

fn fail<T>(offset: usize, problem: impl Into<String>) -> Result<T, MotionDecodeError> {
    Err(MotionDecodeError {
        offset,
        problem: problem.into(),
    })
}

impl MotionData {
    /// What is wrong with it as [`decode`] would see it, if anything.
    pub fn check(&self) -> Result<(), String> {
        if !(self.duration.is_finite() && self.duration > 0.0) {
            return Err(format!("duration {} is not finite and > 0", self.duration));
        }
        if self.channels.is_empty() || self.channels.len() > 3 {
            return Err(format!("{} channels (1 to 3)", self.channels.len()));
        }
        for (i, c) in self.channels.iter().enumerate() {
            if self.channels[..i].iter().any(|o| o.path == c.path) {
                return Err(format!("channel {i}: a second {:?} channel", c.path));
            }
            if c.times.is_empty() {
                return Err(format!("channel {i}: no keys"));
            }
            let want = c.times.len() * c.path.width() * c.interpolation.values_per_key();
            if c.values.len() != want {
                return Err(format!(
                    "channel {i}: {} values, {want} expected",
                    c.values.len()
                ));
            }
            if let Some(k) = c
                .times
                .iter()
                .position(|&t| !(t.is_finite() && (0.0..=self.duration).contains(&t)))
            {
                return Err(format!(
                    "channel {i}: key {k} at {} is outside 0..={}",
                    c.times[k], self.duration
                ));
            }
            if let Some(k) = c.times.windows(2).position(|w| w[1] <= w[0]) {
                return Err(format!(
                    "channel {i}: key times do not increase at key {}",
                    k + 1
                ));
            }
            if c.values.iter().any(|v| !v.is_finite()) {
                return Err(format!("channel {i}: a value is not finite"));
            }
        }
        Ok(())
    }
}

/// The item's bytes. `motion` must pass [`MotionData::check`].
pub fn encode(motion: &MotionData) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(&MOTION_MAGIC);
    out.extend_from_slice(&MOTION_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(motion.channels.len() as u16).to_le_bytes());
    out.extend_from_slice(&motion.duration.to_le_bytes());
    for c in &motion.channels {
        out.extend_from_slice(&[c.path.tag(), c.interpolation.tag(), 0, 0]);
        out.extend_from_slice(&(c.times.len() as u32).to_le_bytes());
        for x in c.times.iter().chain(&c.values) {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    out
}

/// Reads a motion item (see the module doc for what is checked).
pub fn decode(bytes: &[u8]) -> Result<MotionData, MotionDecodeError> {
    let u16_at = |at: usize| {
        bytes
            .get(at..at + 2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
    };
    let u32_at = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    if bytes.get(..4) != Some(&MOTION_MAGIC[..]) {
        return fail(0, "not a motion item (magic UMOT)");
    }
    match u16_at(4) {
        Some(MOTION_FORMAT_VERSION) => {}
        Some(v) => return fail(4, format!("version {v}, expected {MOTION_FORMAT_VERSION}")),
        None => return fail(4, "truncated header"),
    }
    let Some(count) = u16_at(6) else {
        return fail(6, "truncated header");
    };
    if !(1..=3).contains(&count) {
        return fail(6, format!("{count} channels (1 to 3)"));
    }
    let Some(duration) = u32_at(8).map(f32::from_bits) else {
        return fail(8, "truncated header");
    };
    let mut at = 12;
    let mut channels = Vec::new();
    for _ in 0..count {
        let head = at;
        let (Some(&path), Some(&interp)) = (bytes.get(at), bytes.get(at + 1)) else {
            return fail(at, "truncated channel header");
        };
        let path = match path {
            0 => MotionPath::Translation,
            1 => MotionPath::Rotation,
            2 => MotionPath::Scale,
            p => return fail(at, format!("unknown path {p}")),
        };
        let interpolation = match interp {
            0 => Interpolation::Step,
            1 => Interpolation::Linear,
            2 => Interpolation::CubicSpline,
            i => return fail(at + 1, format!("unknown interpolation {i}")),
        };
        if u16_at(at + 2) != Some(0) {
            return fail(at + 2, "reserved bytes are not 0");
        }
        let Some(keys) = u32_at(at + 4) else {
            return fail(at + 4, "truncated channel header");
        };
        at += 8;
        let per_key = 1 + path.width() * interpolation.values_per_key();
        let need = (keys as usize)
            .checked_mul(per_key)
            .and_then(|n| n.checked_mul(4));
        let Some(body) = need.and_then(|n| bytes.get(at..at.checked_add(n)?)) else {
            return fail(head, format!("{keys} keys run past the item's end"));
        };
        let floats: Vec<f32> = body
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        let (times, values) = floats.split_at(keys as usize);
        channels.push(MotionChannel {
            path,
            interpolation,
            times: times.to_vec(),
            values: values.to_vec(),
        });
        at += body.len();
    }
    if at != bytes.len() {
        return fail(
            at,
            format!("{} bytes after the last channel", bytes.len() - at),
        );
    }
    let motion = MotionData { duration, channels };
    match motion.check() {
        Ok(()) => Ok(motion),
        Err(problem) => fail(12, problem),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> MotionData {
        MotionData {
            duration: 2.0,
            channels: vec![
                MotionChannel {
                    path: MotionPath::Translation,
                    interpolation: Interpolation::Linear,
                    times: vec![0.0, 2.0],
                    values: vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0],
                },
                MotionChannel {
                    path: MotionPath::Rotation,
                    interpolation: Interpolation::CubicSpline,
                    times: vec![0.5],
                    values: vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
                },
            ],
        }
    }

    #[test]
    fn round_trip_and_every_truncation_is_an_error() {
        let m = sample();
        let bytes = encode(&m);
        assert_eq!(decode(&bytes), Ok(m));
        for n in 0..bytes.len() {
            assert!(decode(&bytes[..n]).is_err(), "{n}");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode(&longer).is_err());
    }

    #[test]
    fn bad_values_are_named() {
        let check = |edit: &dyn Fn(&mut MotionData), want: &str| {
            let mut m = sample();
            edit(&mut m);
            let e = decode(&encode(&m)).expect_err(want).to_string();
            assert!(e.contains(want), "{e}");
        };
        check(&|m| m.duration = f32::NAN, "duration");
        check(&|m| m.channels[0].times = vec![1.0, 1.0], "do not increase");
        check(&|m| m.channels[0].times = vec![0.0, 3.0], "outside");
        check(&|m| m.channels[0].values[4] = f32::INFINITY, "not finite");
        check(
            &|m| {
                m.channels[1].path = MotionPath::Translation;
                m.channels[1].values = vec![0.0; 9];
            },
            "second Translation",
        );
        let mut bytes = encode(&sample());
        bytes[12] = 7;
        assert!(
            decode(&bytes)
                .expect_err("path")
                .to_string()
                .contains("unknown path")
        );
    }
}

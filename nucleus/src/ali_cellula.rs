//! The ALI calls with which a tabula tells two-pass generation what its cellula holds: its own
//! radius, importance and threshold (`ALI_CellulaContent`) and its detail levels with their costs
//! (`ALI_CellulaLevel`). The Nucleus reads them into [`Content`] for the generator (see
//! [`crate::detail`]). Their signatures are in [`crate::ali::ALI_FUNCTIONS`] with the others.

use psaltria::Value;

use crate::ali::{AliCall, f, finite};
use crate::generation::{Content, CostVector, DetailLevel};

fn count(a: &[Value], i: usize, what: &str) -> Result<u64, String> {
    let v = a.get(i).map(Value::as_i64).unwrap_or(0);
    u64::try_from(v).map_err(|_| format!("{what} must be >= 0, got {v}"))
}

impl AliCall<'_> {
    /// `ALI_CellulaPeriod(start_s, tag)`.
    pub(crate) fn cellula_period(&mut self, a: &[Value]) -> Result<(), String> {
        let start = f(a, 0);
        finite(&[start], "the period's start")?;
        let tag = a.get(1).map(Value::as_i64).unwrap_or(0);
        if tag < 1 {
            return Err(format!("a period's tag must be 1 or more, got {tag}"));
        }
        let earlier = self
            .state
            .periods
            .iter()
            .filter(|(i, _, _)| *i == self.caller)
            .map(|(_, s, _)| *s)
            .fold(f64::NEG_INFINITY, f64::max);
        if start <= earlier {
            return Err(format!(
                "period starts must increase: {start} after {earlier}"
            ));
        }
        self.state.periods.push((self.caller, start, tag as u32));
        Ok(())
    }

    /// `ALI_CellulaOrbit(semi_major, eccentricity, period, phase, qx, qy, qz, qw)`.
    pub(crate) fn cellula_orbit(&mut self, a: &[Value]) -> Result<(), String> {
        let v: Vec<f64> = (0..8).map(|i| f(a, i)).collect();
        finite(&v, "the orbit")?;
        let q = glam::DQuat::from_xyzw(v[4], v[5], v[6], v[7]);
        let turns = q.length() > 1e-9;
        if !turns {
            return Err(format!(
                "the orbit's quaternion {:?} has no direction",
                &v[4..]
            ));
        }
        let motion = crate::cellula::Motion::Elliptical {
            semi_major: v[0],
            eccentricity: v[1],
            period: v[2],
            phase: v[3],
            orientation: q.normalize(),
        };
        motion.validate().map_err(|e| format!("the orbit: {e}"))?;
        self.state.orbits.push((self.caller, motion));
        Ok(())
    }

    /// `ALI_CellulaContent(radius, importance, min_score)`.
    pub(crate) fn cellula_content(&mut self, a: &[Value]) -> Result<(), String> {
        let (radius, importance, min_score) = (f(a, 0), f(a, 1), f(a, 2));
        finite(&[radius, importance, min_score], "the cellula content")?;
        if radius < 0.0 || importance < 0.0 || min_score < 0.0 {
            return Err(format!(
                "radius, importance and min_score must be >= 0, got {radius}, {importance}, {min_score}"
            ));
        }
        let c = self.state.content.entry(self.caller).or_default();
        c.importance = importance;
        c.min_score = min_score;
        self.state.radius.insert(self.caller, radius);
        self.state.content_changed = true;
        Ok(())
    }

    /// `ALI_CellulaLevel(min_score, triangles, texture_bytes, instructions)`.
    pub(crate) fn cellula_level(&mut self, a: &[Value]) -> Result<Value, String> {
        let min_score = f(a, 0);
        finite(&[min_score], "the level's min_score")?;
        let cost = CostVector::new(
            count(a, 1, "triangles")?,
            count(a, 2, "texture_bytes")?,
            count(a, 3, "instructions")?,
            0,
        );
        let c = self
            .state
            .content
            .entry(self.caller)
            .or_insert_with(|| Content {
                importance: 1.0,
                ..Content::default()
            });
        let mut next = c.clone();
        next.levels.push(DetailLevel { min_score, cost });
        next.validate()
            .map_err(|e| format!("level {}: {e}", c.levels.len()))?;
        let n = next.levels.len() - 1;
        *c = next;
        self.state.content_changed = true;
        Ok(Value::U32(n as u32))
    }

    /// `ALI_CellulaAnimate(item)`: the keyframed motion in the caller's Data item `item`.
    pub(crate) fn cellula_animate(&mut self, a: &[Value]) -> Result<Value, String> {
        let item = a.first().map(Value::as_i64).unwrap_or(0);
        let tabula = self
            .tabularium
            .get(self.serial)
            .ok_or_else(|| format!("the calling tabula {} is not loaded", self.serial))?;
        let entry = usize::try_from(item)
            .ok()
            .and_then(|i| tabula.data.values().nth(i))
            .ok_or_else(|| {
                format!(
                    "tabula {} has no Data item {item} (it has {})",
                    tabula.qualified_name(),
                    tabula.data.len()
                )
            })?;
        let motion = tabularium::import::motion::decode(&entry.bytes)
            .map_err(|e| format!("tabula {}: {}: {e}", tabula.qualified_name(), entry.name))?;
        let keyframed = crate::cellula::Keyframed::new(motion)
            .map_err(|e| format!("tabula {}: {}: {e}", tabula.qualified_name(), entry.name))?;
        let channels = keyframed.channel_count() as u32;
        self.state
            .animations
            .push((self.caller, std::sync::Arc::new(keyframed)));
        Ok(Value::U32(channels))
    }

    /// `ALI_CellulaMoveTo(x, y, z)`: the caller's cellula at rest there in its parent's frame,
    /// from the next tick on (as an orbit, which it replaces).
    pub(crate) fn cellula_move_to(&mut self, a: &[Value]) -> Result<(), String> {
        let v = [f(a, 0), f(a, 1), f(a, 2)];
        finite(&v, "the cellula's position")?;
        let motion = crate::cellula::Motion::Fixed {
            position: glam::DVec3::from_array(v),
        };
        self.state.orbits.push((self.caller, motion));
        Ok(())
    }
}

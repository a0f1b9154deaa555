//! Cellulae in time and generation: orbits and moves applied each tick, time periods, and the
//! two-pass generation that calls `_detail_` where levels changed.

use super::*;

impl Nucleus {
    /// Runs two-pass generation at time `t` and `_detail_(level)` in every instance whose level
    /// changed (see [`crate::detail`]).
    pub(super) fn generate(&mut self, t: f64) -> Result<(), NucleusError> {
        if !self.state.orbits.is_empty() || !self.state.animations.is_empty() {
            // Orbits declared by constructors just run take effect at once.
            self.move_cellulae(t)?;
        }
        let changed =
            self.detail
                .run(t, &mut self.state)
                .map_err(|e| NucleusError::Generation {
                    serial: self.instances.first().map_or(Serial(0), |i| i.serial),
                    name: self
                        .instances
                        .first()
                        .map(|i| i.name.clone())
                        .unwrap_or_default(),
                    message: e.to_string(),
                })?;
        for (index, level) in changed {
            if self.instances[index].has_detail {
                self.run(index, "_detail_", &[Value::I32(level)])?;
            }
        }
        self.settle()
    }

    /// Takes the periods declared since the last time into the cellula tree.
    pub(super) fn take_periods(&mut self) -> Result<(), NucleusError> {
        for (index, start, tag) in std::mem::take(&mut self.state.periods) {
            let Some(inst) = self.instances.get(index) else {
                continue;
            };
            self.detail
                .add_period(index, start, tag)
                .map_err(|e| NucleusError::Generation {
                    serial: inst.serial,
                    name: inst.name.clone(),
                    message: e.to_string(),
                })?;
        }
        Ok(())
    }

    /// Puts orbiting cellulae where their orbits are at time `t`: takes the orbits declared since the
    /// last time, moves each one's cellula group (an Ermes `SetSgNode` of its transform) and
    /// recomposes the cellula frames below it, all in f64.
    pub(super) fn move_cellulae(&mut self, t: f64) -> Result<(), NucleusError> {
        for (index, motion) in std::mem::take(&mut self.state.orbits) {
            let Some(inst) = self.instances.get_mut(index) else {
                continue;
            };
            inst.orbit = Some(motion);
            inst.animation = None;
            self.orbiting = true;
            self.detail
                .set_motion(index, motion)
                .map_err(|e| NucleusError::Generation {
                    serial: inst.serial,
                    name: inst.name.clone(),
                    message: e.to_string(),
                })?;
        }
        for (index, keyframed) in std::mem::take(&mut self.state.animations) {
            if let Some(inst) = self.instances.get_mut(index) {
                inst.orbit = None;
                inst.animation = Some(keyframed);
                self.orbiting = true;
            }
        }
        if !self.orbiting {
            return Ok(());
        }
        for index in 0..self.instances.len() {
            let (parent_frame, moved) = {
                let inst = &self.instances[index];
                let parent_frame = inst
                    .parent
                    .map_or(CellulaFrame::ROOT, |p| self.instances[p].cellula_frame);
                (parent_frame, inst.orbit.map(|m| m.position(t).to_array()))
            };
            let inst = &mut self.instances[index];
            if let Some(pose) = inst.animation.as_ref().map(|k| k.sample(t)) {
                let tr = &mut inst.transform;
                if let Some(p) = pose.translation {
                    tr.translation = p.to_array();
                }
                if let Some(q) = pose.rotation {
                    tr.rotation = q.to_array();
                }
                if let Some(s) = pose.scale {
                    tr.scale = s.to_array();
                }
                let group = inst.cellula_group;
                if let Ok(SgNodeDesc::Group { transform }) =
                    self.state.scene.desc_mut(Owner::Nucleus, group)
                {
                    transform.translation = tr.translation;
                    transform.rotation = tr.rotation.map(|x| x as f32);
                    transform.scale = tr.scale.map(|x| x as f32);
                }
                let _ = self.state.scene.initialize(Owner::Nucleus, group);
            }
            if let Some(at) = moved {
                inst.transform.translation = at;
                let group = inst.cellula_group;
                if let Ok(SgNodeDesc::Group { transform }) =
                    self.state.scene.desc_mut(Owner::Nucleus, group)
                {
                    transform.translation = at;
                }
                let _ = self.state.scene.initialize(Owner::Nucleus, group);
            }
            inst.cellula_frame = parent_frame.child(&inst.transform);
            self.detail.set_frame(index, inst.cellula_frame);
        }
        Ok(())
    }

    /// Delivers one period's statistics (time base and Specus) to the Nucleus as an Ermes `Stats`
    /// message; it is read at the next tick and adapts the generation budget.
    pub fn post_stats(&mut self, stats: FrameStats) -> Result<(), NucleusError> {
        self.bus
            .post(SPECUS, NUCLEUS, Message::Stats(Box::new(stats)))?;
        Ok(())
    }

    /// The generation state: budget, scale, levels.
    pub fn detail(&self) -> &Detail {
        &self.detail
    }
}

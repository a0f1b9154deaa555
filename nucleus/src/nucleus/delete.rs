//! Deleting instances (`ALI_DeleteCellula`): an instance and every instance below it stop running,
//! their nodes and cellula groups leave the scene, and their cellulae generate nothing more.

use super::*;

impl Nucleus {
    /// Carries out the deletions the last handlers asked for.
    pub(super) fn delete_instances(&mut self) {
        for id in std::mem::take(&mut self.state.deletions) {
            let Some(top) = self.instances.iter().position(|i| i.id.0 == id) else {
                continue;
            };
            // The instance and those below it (children come after their parents).
            let mut doomed = vec![false; self.instances.len()];
            doomed[top] = true;
            for k in top + 1..self.instances.len() {
                if let Some(p) = self.instances[k].parent {
                    doomed[k] = doomed[p];
                }
            }
            let mut nodes = Vec::new();
            for (k, gone) in doomed.iter().enumerate() {
                if !gone || self.state.deleted.contains(&self.instances[k].id.0) {
                    continue;
                }
                let inst = &mut self.instances[k];
                inst.has_tick = false;
                inst.has_input = false;
                inst.has_detail = false;
                self.state.deleted.insert(inst.id.0);
                nodes.push(inst.cellula_group);
                nodes.extend(self.state.scene.owned_by(Owner::Instance(k)));
                let c = self.state.content.entry(k).or_default();
                c.importance = 0.0;
                c.levels.clear();
                self.state.content_changed = true;
            }
            self.state.scene.delete_all(&nodes);
            self.state
                .mail
                .retain(|m| !self.state.deleted.contains(&m.1));
        }
    }
}

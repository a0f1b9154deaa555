//! Visitors of a served world (seed N-1, E1: every product is multi-user): each ultranaut who
//! joins with an avatar of their own gets one from the world's tabulae, and their input goes to
//! that avatar alone.
//!
//! How a visitor is received is the world's own code: every live tabula that defines
//! `_visitor_(u32 visitor)` runs it (in creation order), and the first instance that this creates
//! is the visitor's avatar — typically an ultranaut tabula with a body the others see and a camera
//! the visitor sees through. The world's own tunnel input ([`Nucleus::input`]) never reaches an
//! avatar or anything below it; a visitor's ([`Nucleus::input_to`]) reaches nothing else.

use super::input::input_call;
use super::*;

/// What [`Nucleus::visit`] made for a visitor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VisitorAvatar {
    /// The avatar's instance (its Ermes address is where the visitor's input goes).
    pub tabula: InstanceId,
    /// The first camera the avatar made, if any: the visitor's view.
    pub camera: Option<NodeId>,
}

impl Nucleus {
    /// Receives visitor `visitor` (see the module doc). Returns the avatar, or `None` when no
    /// tabula made one (the world has no `_visitor_`, or it made nothing): the visitor then only
    /// watches.
    pub fn visit(&mut self, visitor: u32) -> Result<Option<VisitorAvatar>, NucleusError> {
        let before = self.instances.len();
        for index in 0..before {
            let live = !self.state.deleted.contains(&self.instances[index].id.0);
            if live && self.instances[index].vm.program().has_function("_visitor_") {
                self.run(index, "_visitor_", &[Value::U32(visitor)])?;
            }
        }
        self.settle()?;
        let Some(avatar) = self.instances.get_mut(before) else {
            return Ok(None);
        };
        avatar.visitor = Some(visitor);
        let tabula = avatar.id;
        // Its input comes through its Ermes queue, subscribed or not before.
        self.bus.register(Address::Tabula(tabula));
        let camera = self
            .state
            .scene
            .owned_by(Owner::Instance(before))
            .into_iter()
            .find(|&id| self.state.scene.is_camera(id));
        Ok(Some(VisitorAvatar { tabula, camera }))
    }

    /// Delivers a visitor's tunnel input to its avatar `tabula` only (if the avatar handles it).
    /// Input for an instance that is not a live avatar is refused.
    pub fn input_to(&mut self, tabula: InstanceId, input: TunnelInput) -> Result<(), NucleusError> {
        let Some(index) = self
            .instances
            .iter()
            .position(|i| i.id == tabula && i.visitor.is_some())
            .filter(|_| !self.state.deleted.contains(&tabula.0))
        else {
            return Err(NucleusError::NotAnAvatar(tabula));
        };
        let (function, args) = input_call(&input)?;
        self.state.tunnel = Some(input.clone());
        let delivered = self.deliver_input_at(index, &input, function, &args);
        self.state.tunnel = None;
        delivered?;
        self.settle()
    }

    /// Whether instance `index` is an avatar or below one.
    pub(super) fn in_avatar(&self, index: usize) -> bool {
        let mut at = Some(index);
        while let Some(k) = at {
            let Some(inst) = self.instances.get(k) else {
                return false;
            };
            if inst.visitor.is_some() {
                return true;
            }
            at = inst.parent;
        }
        false
    }

    /// Visitor `visitor` left: its avatar and everything below it are deleted (as
    /// `ALI_DeleteCellula` does). Returns whether it had one.
    pub fn leave(&mut self, visitor: u32) -> Result<bool, NucleusError> {
        let Some(id) = self
            .instances
            .iter()
            .find(|i| i.visitor == Some(visitor) && !self.state.deleted.contains(&i.id.0))
            .map(|i| i.id)
        else {
            return Ok(false);
        };
        self.state.deletions.push(id.0);
        self.settle()?;
        Ok(true)
    }
}

//! Tabula-to-tabula messages (seed E2): `ALI_SendMessage(instance, kind, value)` queues a message
//! for another tabula instance; the Nucleus delivers it through Ermes (a `User` message from the
//! sender's address to the receiver's) and the receiver's `_message_(u32 from, u32 kind, f64 value)`
//! runs — event–action: a tabula without `_message_` ignores what it is sent.
//!
//! **Queues.** Each receiver holds at most [`MESSAGE_QUEUE`] undelivered messages. A send to a full
//! queue is refused: `ALI_SendMessage` returns 0 and nothing is queued (nothing already queued is
//! dropped; the sender decides whether to retry). It returns 1 when the message is queued.
//!
//! **Delivery.** After each handler the Nucleus delivers the queued messages in the order they were
//! sent, in rounds: the messages sent by the handlers of one round are delivered in the next, at most
//! [`MAX_ROUNDS`] rounds per tick, input or pick; what is left waits for the next one. So a
//! ping-pong between two tabulae cannot hold up the time base.
//!
//! **Errors.** A send to an instance that does not exist is a trap of the sender, naming the
//! instance; it never reaches another tabula. In a Nucleus spread over processes a message to an
//! instance of another process goes there (a frame later); one to an instance no process has is
//! dropped there.

use psaltria::Value;

use crate::ali::AliCall;
use crate::ali_args::AliArgs;
use crate::ali_table::AliFn;

/// Undelivered messages a receiver may hold.
pub const MESSAGE_QUEUE: usize = 64;
/// Delivery rounds per tick, input or pick.
pub const MAX_ROUNDS: usize = 16;

/// A queued message: (sender's instance id, receiver's instance id, kind, value).
pub type Mail = (u32, u32, u32, f64);

impl AliCall<'_> {
    /// `ALI_SendMessage(instance, kind, value)`.
    pub(crate) fn send_message(&mut self, a: &[Value]) -> Result<Value, String> {
        let args = AliArgs::decode(AliFn::SendMessage, a).map_err(|e| e.to_string())?;
        let (to, kind, value) = (args.u32("instance"), args.u32("kind"), args.f64("value"));
        if self.state.deleted.contains(&to) {
            return Err(format!(
                "tabula instance {to} was deleted (ALI_DeleteCellula); message kind {kind} not sent"
            ));
        }
        if to >= self.state.next_instance && !self.state.distributed {
            return Err(format!(
                "no tabula instance {to} to send message kind {kind} to (instances are 0..{})",
                self.state.next_instance
            ));
        }
        let queued = self.state.mail.iter().filter(|m| m.1 == to).count();
        if queued >= MESSAGE_QUEUE {
            return Ok(Value::U32(0));
        }
        let from = self
            .state
            .instance_ids
            .get(self.caller)
            .copied()
            .unwrap_or(0);
        self.state.mail.push((from, to, kind, value));
        Ok(Value::U32(1))
    }

    /// `ALI_DeleteCellula(instance)`.
    pub(crate) fn delete_cellula(&mut self, a: &[Value]) -> Result<(), String> {
        let id = AliArgs::decode(AliFn::DeleteCellula, a)
            .map_err(|e| e.to_string())?
            .u32("instance");
        if id >= self.state.next_instance {
            return Err(format!("no tabula instance {id} to delete"));
        }
        if self.state.deleted.contains(&id) || self.state.deletions.contains(&id) {
            return Err(format!("tabula instance {id} is already deleted"));
        }
        // Its parent: an instance made already, or one instanced in this very handler.
        let parent_of = |id: u32| -> Option<usize> {
            match self.state.instance_ids.iter().position(|&i| i == id) {
                Some(k) => self.state.instance_parents.get(k).copied().flatten(),
                None => self
                    .state
                    .spawns
                    .iter()
                    .find(|s| s.instance == id)
                    .map(|s| s.parent),
            }
        };
        let mut at = parent_of(id);
        while let Some(k) = at {
            if k == self.caller {
                self.state.deletions.push(id);
                return Ok(());
            }
            at = self.state.instance_parents.get(k).copied().flatten();
        }
        Err(format!(
            "tabula instance {id} is not below the caller: a tabula deletes only what it instanced"
        ))
    }
}

//! Tabula-to-tabula messages (seed E2, [`crate::ali_messages`]): delivery rounds through Ermes.

use super::*;

impl Nucleus {
    /// One round of tabula messages: each queued one through Ermes to its receiver, whose
    /// `_message_(from, kind, value)` runs if it has one.
    pub(super) fn deliver_mail(&mut self) -> Result<(), NucleusError> {
        for (from, to, kind, value) in std::mem::take(&mut self.state.mail) {
            let Some(index) = self.instances.iter().position(|i| i.id.0 == to) else {
                // In another process of a spread Nucleus: it goes there.
                if self.state.distributed {
                    self.parts.mail_out.push((from, to, kind, value));
                }
                continue;
            };
            if self.state.deleted.contains(&to) {
                continue;
            }
            let address = Address::Tabula(InstanceId(to));
            let body = Message::User {
                kind,
                payload: value.to_le_bytes().to_vec(),
            };
            self.bus
                .post(Address::Tabula(InstanceId(from)), address, body)?;
            while let Some(env) = self.bus.recv(address) {
                if let (Message::User { kind, payload }, Address::Tabula(sender)) =
                    (&env.body, env.from)
                {
                    let value =
                        <[u8; 8]>::try_from(payload.as_slice()).map_or(0.0, f64::from_le_bytes);
                    if self.instances[index].vm.program().has_function("_message_") {
                        let args = [Value::U32(sender.0), Value::U32(*kind), Value::F64(value)];
                        self.run(index, "_message_", &args)?;
                    }
                }
                self.delivered.push(env);
            }
        }
        Ok(())
    }

    /// Takes the tabula messages delivered since the last call, in delivery order (for recordings).
    pub fn drain_messages(&mut self) -> Vec<Envelope> {
        std::mem::take(&mut self.delivered)
    }
}

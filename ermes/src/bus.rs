//! In-process delivery.
//!
//! Semantics:
//! - Every posted message gets the next global sequence number; [`Bus::pop_next`] hands messages out in that
//!   order, so one Nucleus step is deterministic whatever the number of destinations.
//! - Per destination, delivery is FIFO ([`Bus::recv`] returns the oldest message for that address).
//! - Destinations must be registered. A message for an address that is not (or no longer) registered is
//!   not queued: it becomes a [`DeadLetter`] record, kept for inspection, and posting still succeeds.
//! - Each destination queue is bounded (`capacity`). Posting to a full queue is refused with
//!   [`BusError::QueueFull`]: back-pressure goes to the sender, nothing already queued is dropped.

use std::collections::{BTreeMap, VecDeque};

use crate::address::Address;
use crate::message::{Envelope, Message};

#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum BusError {
    #[error("queue for {to} is full ({capacity} messages); message from {from} refused")]
    QueueFull {
        from: Address,
        to: Address,
        capacity: usize,
    },
}

/// A message whose destination did not exist when it was posted.
#[derive(Debug, Clone, PartialEq)]
pub struct DeadLetter {
    pub envelope: Envelope,
}

#[derive(Debug)]
pub struct Bus {
    capacity: usize,
    next_seq: u64,
    queues: BTreeMap<Address, VecDeque<Envelope>>,
    dead_letters: Vec<DeadLetter>,
}

impl Bus {
    /// A bus whose destination queues hold at most `capacity` messages each.
    pub fn new(capacity: usize) -> Self {
        Bus {
            capacity: capacity.max(1),
            next_seq: 0,
            queues: BTreeMap::new(),
            dead_letters: Vec::new(),
        }
    }

    pub fn register(&mut self, address: Address) {
        self.queues.entry(address).or_default();
    }

    /// Removes a destination; messages still queued for it become dead letters.
    pub fn unregister(&mut self, address: Address) {
        if let Some(q) = self.queues.remove(&address) {
            self.dead_letters
                .extend(q.into_iter().map(|envelope| DeadLetter { envelope }));
        }
    }

    pub fn is_registered(&self, address: Address) -> bool {
        self.queues.contains_key(&address)
    }

    /// Posts a message; returns its global sequence number.
    pub fn post(&mut self, from: Address, to: Address, body: Message) -> Result<u64, BusError> {
        let seq = self.next_seq;
        match self.queues.get_mut(&to) {
            Some(q) if q.len() >= self.capacity => {
                return Err(BusError::QueueFull {
                    from,
                    to,
                    capacity: self.capacity,
                });
            }
            Some(q) => q.push_back(Envelope {
                seq,
                from,
                to,
                body,
            }),
            None => self.dead_letters.push(DeadLetter {
                envelope: Envelope {
                    seq,
                    from,
                    to,
                    body,
                },
            }),
        }
        self.next_seq += 1;
        Ok(seq)
    }

    /// The oldest message for `to`.
    pub fn recv(&mut self, to: Address) -> Option<Envelope> {
        self.queues.get_mut(&to)?.pop_front()
    }

    /// The oldest message on the whole bus (lowest sequence number).
    pub fn pop_next(&mut self) -> Option<Envelope> {
        let (_, q) = self
            .queues
            .iter_mut()
            .filter(|(_, q)| !q.is_empty())
            .min_by_key(|(_, q)| q.front().map(|e| e.seq))?;
        q.pop_front()
    }

    pub fn pending(&self) -> usize {
        self.queues.values().map(VecDeque::len).sum()
    }

    pub fn dead_letters(&self) -> &[DeadLetter] {
        &self.dead_letters
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::address::{InstanceId, Subsystem};
    use crate::message::Tick;

    fn tick(frame: u64) -> Message {
        Message::Tick(Tick {
            frame,
            time_s: frame as f64,
        })
    }

    #[test]
    fn fifo_per_destination_and_global_order() {
        let mut bus = Bus::new(16);
        let a = Address::Tabula(InstanceId(1));
        let b = Address::Subsystem(Subsystem::Specus);
        bus.register(a);
        bus.register(b);
        let n = Address::Subsystem(Subsystem::Nucleus);
        bus.post(n, a, tick(0)).expect("room");
        bus.post(n, b, tick(1)).expect("room");
        bus.post(n, a, tick(2)).expect("room");
        let order: Vec<u64> = std::iter::from_fn(|| bus.pop_next())
            .map(|e| e.seq)
            .collect();
        assert_eq!(order, vec![0, 1, 2]);
        bus.post(n, a, tick(3)).expect("room");
        bus.post(n, a, tick(4)).expect("room");
        assert_eq!(bus.recv(a).map(|e| e.body), Some(tick(3)));
        assert_eq!(bus.recv(a).map(|e| e.body), Some(tick(4)));
        assert_eq!(bus.recv(a), None);
    }

    #[test]
    fn dead_letters_and_back_pressure() {
        let mut bus = Bus::new(2);
        let a = Address::Tabula(InstanceId(7));
        let n = Address::Subsystem(Subsystem::Nucleus);
        bus.post(n, a, tick(0)).expect("dead letter, not an error");
        assert_eq!(bus.dead_letters().len(), 1);
        bus.register(a);
        bus.post(n, a, tick(1)).expect("room");
        bus.post(n, a, tick(2)).expect("room");
        let err = bus.post(n, a, tick(3)).expect_err("full");
        assert_eq!(
            err,
            BusError::QueueFull {
                from: n,
                to: a,
                capacity: 2
            }
        );
        assert_eq!(bus.pending(), 2);
        bus.unregister(a);
        assert_eq!(bus.dead_letters().len(), 3);
    }
}

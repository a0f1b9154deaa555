//! In-process delivery.
//!
//! Semantics:
//! - Every post gets the next global sequence number; [`Bus::pop_next`] hands messages out in that
//!   order, so one Nucleus step is deterministic whatever the number of destinations.
//! - Per destination, delivery is FIFO ([`Bus::recv`] returns the oldest message for that address).
//! - Destinations must be registered. A message for an address that is not (or no longer) registered is
//!   not queued: it becomes a [`DeadLetter`] record, kept for inspection, and posting still succeeds.
//!   Messages still queued for an address that is unregistered become dead letters too. The dead-letter
//!   record keeps the most recent [`DEAD_LETTER_LIMIT`] letters and counts all of them.
//! - A broadcast group (`Address::Group`) is delivered, at posting time, to every member registered in
//!   it (in address order), each copy with the post's sequence number; a group with no members makes a
//!   dead letter.
//! - Each destination queue is bounded (`capacity`). Posting to a full queue is refused with
//!   [`BusError::QueueFull`]: back-pressure goes to the sender, nothing already queued is dropped. A
//!   group post is refused whole if any member's queue is full.

use std::collections::{BTreeMap, BTreeSet, VecDeque};

use crate::address::Address;
use crate::message::{Envelope, Message};

/// How many dead letters are kept (the count is exact beyond it).
pub const DEAD_LETTER_LIMIT: usize = 1024;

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
struct Queue {
    items: VecDeque<Envelope>,
}

#[derive(Debug)]
pub struct Bus {
    capacity: usize,
    next_seq: u64,
    /// Address → index into `queues`; indices of removed queues are reused.
    index: BTreeMap<Address, usize>,
    queues: Vec<Queue>,
    free: Vec<usize>,
    groups: BTreeMap<u32, BTreeSet<Address>>,
    /// The last destination looked up: streams to one destination skip the map.
    last: Option<(Address, usize)>,
    dead_letters: VecDeque<DeadLetter>,
    dead_letter_count: u64,
}

impl Bus {
    /// A bus whose destination queues hold at most `capacity` messages each.
    pub fn new(capacity: usize) -> Self {
        Bus {
            capacity: capacity.max(1),
            next_seq: 0,
            index: BTreeMap::new(),
            queues: Vec::new(),
            free: Vec::new(),
            groups: BTreeMap::new(),
            last: None,
            dead_letters: VecDeque::new(),
            dead_letter_count: 0,
        }
    }

    /// Registers a destination (a tabula or subsystem; groups are joined with [`Bus::join`]).
    pub fn register(&mut self, address: Address) {
        if self.index.contains_key(&address) {
            return;
        }
        let queue = Queue {
            items: VecDeque::new(),
        };
        let slot = match self.free.pop() {
            Some(i) => {
                self.queues[i] = queue;
                i
            }
            None => {
                self.queues.push(queue);
                self.queues.len() - 1
            }
        };
        self.index.insert(address, slot);
    }

    /// Removes a destination and its group memberships; its queued messages become dead letters.
    pub fn unregister(&mut self, address: Address) {
        if let Some(slot) = self.index.remove(&address) {
            let items = std::mem::take(&mut self.queues[slot].items);
            for envelope in items {
                self.bury(envelope);
            }
            self.free.push(slot);
            self.last = None;
        }
        for members in self.groups.values_mut() {
            members.remove(&address);
        }
    }

    /// Adds a registered (or later registered) destination to broadcast group `group`.
    pub fn join(&mut self, group: u32, member: Address) {
        self.groups.entry(group).or_default().insert(member);
    }

    pub fn leave(&mut self, group: u32, member: Address) {
        if let Some(m) = self.groups.get_mut(&group) {
            m.remove(&member);
        }
    }

    pub fn is_registered(&self, address: Address) -> bool {
        self.index.contains_key(&address)
    }

    fn slot(&mut self, address: Address) -> Option<usize> {
        if let Some((a, s)) = self.last
            && a == address
        {
            return Some(s);
        }
        let s = *self.index.get(&address)?;
        self.last = Some((address, s));
        Some(s)
    }

    fn bury(&mut self, envelope: Envelope) {
        if self.dead_letters.len() == DEAD_LETTER_LIMIT {
            self.dead_letters.pop_front();
        }
        self.dead_letters.push_back(DeadLetter { envelope });
        self.dead_letter_count += 1;
    }

    /// Posts a message; returns its global sequence number.
    pub fn post(&mut self, from: Address, to: Address, body: Message) -> Result<u64, BusError> {
        let seq = self.next_seq;
        if let Address::Group(g) = to {
            return self.post_group(seq, from, g, body);
        }
        match self.slot(to) {
            Some(slot) => {
                let q = &mut self.queues[slot].items;
                if q.len() >= self.capacity {
                    return Err(BusError::QueueFull {
                        from,
                        to,
                        capacity: self.capacity,
                    });
                }
                q.push_back(Envelope {
                    seq,
                    from,
                    to,
                    body,
                });
            }
            None => self.bury(Envelope {
                seq,
                from,
                to,
                body,
            }),
        }
        self.next_seq += 1;
        Ok(seq)
    }

    fn post_group(
        &mut self,
        seq: u64,
        from: Address,
        group: u32,
        body: Message,
    ) -> Result<u64, BusError> {
        let to = Address::Group(group);
        let members: Vec<usize> = self
            .groups
            .get(&group)
            .map(|m| {
                m.iter()
                    .filter_map(|a| self.index.get(a).copied())
                    .collect()
            })
            .unwrap_or_default();
        if members.is_empty() {
            self.bury(Envelope {
                seq,
                from,
                to,
                body,
            });
        } else {
            if let Some(&full) = members
                .iter()
                .find(|&&s| self.queues[s].items.len() >= self.capacity)
            {
                let member = self
                    .index
                    .iter()
                    .find(|(_, s)| **s == full)
                    .map(|(a, _)| *a)
                    .unwrap_or(to);
                return Err(BusError::QueueFull {
                    from,
                    to: member,
                    capacity: self.capacity,
                });
            }
            for slot in members {
                self.queues[slot].items.push_back(Envelope {
                    seq,
                    from,
                    to,
                    body: body.clone(),
                });
            }
        }
        self.next_seq += 1;
        Ok(seq)
    }

    /// The oldest message for `to`.
    pub fn recv(&mut self, to: Address) -> Option<Envelope> {
        let slot = self.slot(to)?;
        self.queues[slot].items.pop_front()
    }

    /// The oldest message on the whole bus (lowest sequence number; for a group post, the member copies
    /// come out in address order).
    pub fn pop_next(&mut self) -> Option<Envelope> {
        let slot = self
            .index
            .values()
            .filter_map(|&s| self.queues[s].items.front().map(|e| (e.seq, s)))
            .min_by_key(|&(seq, _)| seq)?
            .1;
        self.queues[slot].items.pop_front()
    }

    pub fn pending(&self) -> usize {
        self.index
            .values()
            .map(|&s| self.queues[s].items.len())
            .sum()
    }

    /// The most recent dead letters (at most [`DEAD_LETTER_LIMIT`]).
    pub fn dead_letters(&self) -> impl ExactSizeIterator<Item = &DeadLetter> {
        self.dead_letters.iter()
    }

    /// How many messages have become dead letters in all.
    pub fn dead_letter_count(&self) -> u64 {
        self.dead_letter_count
    }
}

#[cfg(test)]
mod tests;

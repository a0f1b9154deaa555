//! Delivery semantics, one test per rule of the module doc.

use super::*;
use crate::address::{InstanceId, Subsystem};
use crate::message::Tick;

fn tick(frame: u64) -> Message {
    Message::Tick(Tick {
        frame,
        time_s: frame as f64,
    })
}

const N: Address = Address::Subsystem(Subsystem::Nucleus);

fn tab(i: u32) -> Address {
    Address::Tabula(InstanceId(i))
}

#[test]
fn fifo_per_destination_and_global_order() {
    let mut bus = Bus::new(16);
    let (a, b) = (tab(1), Address::Subsystem(Subsystem::Specus));
    bus.register(a);
    bus.register(b);
    bus.post(N, a, tick(0)).expect("room");
    bus.post(N, b, tick(1)).expect("room");
    bus.post(N, a, tick(2)).expect("room");
    let order: Vec<u64> = std::iter::from_fn(|| bus.pop_next())
        .map(|e| e.seq)
        .collect();
    assert_eq!(order, vec![0, 1, 2]);
    bus.post(N, a, tick(3)).expect("room");
    bus.post(N, a, tick(4)).expect("room");
    assert_eq!(bus.recv(a).map(|e| e.body), Some(tick(3)));
    assert_eq!(bus.recv(a).map(|e| e.body), Some(tick(4)));
    assert_eq!(bus.recv(a), None);
}

#[test]
fn dead_letters_and_back_pressure() {
    let mut bus = Bus::new(2);
    let a = tab(7);
    bus.post(N, a, tick(0)).expect("dead letter, not an error");
    assert_eq!(bus.dead_letters().len(), 1);
    bus.register(a);
    bus.post(N, a, tick(1)).expect("room");
    bus.post(N, a, tick(2)).expect("room");
    let err = bus.post(N, a, tick(3)).expect_err("full");
    assert_eq!(
        err,
        BusError::QueueFull {
            from: N,
            to: a,
            capacity: 2
        }
    );
    assert_eq!(bus.pending(), 2, "a refused post drops nothing");
    bus.unregister(a);
    assert_eq!(bus.dead_letters().len(), 3);
    assert_eq!(bus.recv(a), None);
    // A re-registered address starts empty and reuses the slot.
    bus.register(a);
    assert_eq!(bus.pending(), 0);
    bus.post(N, a, tick(9)).expect("room");
    assert_eq!(bus.recv(a).map(|e| e.body), Some(tick(9)));
}

#[test]
fn the_dead_letter_record_is_bounded_but_counts_everything() {
    let mut bus = Bus::new(4);
    for i in 0..(DEAD_LETTER_LIMIT as u64 + 10) {
        bus.post(N, tab(99), tick(i)).expect("dead letter");
    }
    assert_eq!(bus.dead_letters().len(), DEAD_LETTER_LIMIT);
    assert_eq!(bus.dead_letter_count(), DEAD_LETTER_LIMIT as u64 + 10);
    assert_eq!(
        bus.dead_letters().next().map(|d| d.envelope.seq),
        Some(10),
        "the oldest were dropped"
    );
}

#[test]
fn groups_reach_every_member_with_one_sequence_number() {
    let mut bus = Bus::new(2);
    for i in [3, 1, 2] {
        bus.register(tab(i));
        bus.join(5, tab(i));
    }
    bus.post(N, Address::Group(5), tick(0)).expect("room");
    bus.leave(5, tab(2));
    bus.post(N, Address::Group(5), tick(1)).expect("room");
    let got: Vec<(u64, Address)> = std::iter::from_fn(|| bus.pop_next())
        .map(|e| (e.seq, e.to))
        .collect();
    let g = Address::Group(5);
    assert_eq!(got, vec![(0, g), (0, g), (0, g), (1, g), (1, g)]);
    // Members fill up: the whole group post is refused, naming the full member.
    bus.post(N, Address::Group(5), tick(2)).expect("room");
    bus.post(N, Address::Group(5), tick(3)).expect("room");
    let err = bus.post(N, Address::Group(5), tick(4)).expect_err("full");
    assert!(
        matches!(
            err,
            BusError::QueueFull {
                to: Address::Tabula(_),
                ..
            }
        ),
        "{err}"
    );
    assert_eq!(bus.pending(), 4);
    // An empty group makes a dead letter.
    bus.post(N, Address::Group(77), tick(5))
        .expect("dead letter");
    assert_eq!(
        bus.dead_letters().last().map(|d| d.envelope.to),
        Some(Address::Group(77))
    );
}

#[test]
fn unregistering_leaves_groups() {
    let mut bus = Bus::new(8);
    bus.register(tab(1));
    bus.join(1, tab(1));
    bus.unregister(tab(1));
    bus.register(tab(1));
    bus.post(N, Address::Group(1), tick(0))
        .expect("dead letter");
    assert_eq!(bus.recv(tab(1)), None);
    assert_eq!(bus.dead_letter_count(), 1);
}

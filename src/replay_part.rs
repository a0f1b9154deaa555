//! `ultraport replay --check` of a Nucleus part's own log (`ultraport nucleus --record`): the part
//! is re-run from what the world sent it — the cellulae it was given to host and the ticks, with the
//! ultranaut's eye — without the world, and every scene-graph and tabula message it produces is
//! compared with the recorded one, then the hash of the whole output stream.

use std::collections::VecDeque;

use anyhow::{Context, Result, bail};
use ermes::{Envelope, Message, SessionMark, SgMessage};
use nucleus::{Channel, Nucleus, NucleusLimits};
use ultraport::session_log::{RecordedSession, SessionEvent, StreamHash};

use crate::replay::{Divergence, ReplayReport, mail_divergence};

/// The channel a world's start mark names: a folder, or a channel of the store
/// (`crate::stored_channel`).
pub fn load_world(channel: &str) -> Result<Channel> {
    match crate::stored_channel::parse_recording_name(channel) {
        Some((db, number)) => crate::stored_channel::load(&db, number, None),
        None => Channel::load(std::path::Path::new(channel))
            .with_context(|| format!("loading the world's channel {channel}")),
    }
}

/// Replays the log of part `part` (module doc).
pub fn run(log: &RecordedSession, part: u16) -> Result<ReplayReport> {
    let SessionMark::Start {
        channel, budget, ..
    } = &log.start
    else {
        bail!("record 0 is not a SessionStart: this log is not a recorded session");
    };
    let limits = NucleusLimits {
        generation_budget: Some(nucleus::generation::CostVector(*budget)),
        ..NucleusLimits::default()
    };
    let mut n = Nucleus::new(load_world(channel)?.tabularium, limits);
    n.become_part(part)?;
    let mut pending: VecDeque<SgMessage> = VecDeque::new();
    let mut mail: VecDeque<Envelope> = VecDeque::new();
    let mut hash = StreamHash::default();
    let mut frame: Option<u64> = None;
    let (mut index, mut messages) = (0usize, 0usize);
    let mut produced_by = |n: &mut Nucleus,
                           pending: &mut VecDeque<SgMessage>,
                           mail: &mut VecDeque<Envelope>|
     -> Result<()> {
        let produced = n.drain_outputs();
        for m in nucleus::sg_messages(&produced) {
            hash.add(m)?;
            pending.push_back(m.clone());
        }
        mail.extend(
            produced
                .iter()
                .filter(|e| matches!(e.body, Message::User { .. }))
                .cloned(),
        );
        Ok(())
    };
    let settled = |frame: Option<u64>,
                   index: usize,
                   pending: &VecDeque<SgMessage>,
                   mail: &VecDeque<Envelope>|
     -> Result<()> {
        if let Some(extra) = pending.front() {
            bail!("{}", Divergence::of_sg(frame, index, None, Some(extra)));
        }
        if let Some(extra) = mail.front() {
            bail!("{}", mail_divergence(frame, None, Some(extra)));
        }
        Ok(())
    };
    for (seq, event) in &log.events {
        match event {
            SessionEvent::Hosting(_) => {}
            SessionEvent::Host(h) => {
                settled(frame, index, &pending, &mail)?;
                n.host(h)
                    .with_context(|| format!("record {seq}: hosting instance {}", h.instance.0))?;
                produced_by(&mut n, &mut pending, &mut mail)?;
            }
            SessionEvent::PartTick { tick, eye } => {
                settled(frame, index, &pending, &mail)?;
                frame = Some(tick.frame);
                index = 0;
                n.set_world_eye(*eye);
                n.tick(*tick)
                    .with_context(|| format!("frame {}", tick.frame))?;
                produced_by(&mut n, &mut pending, &mut mail)?;
            }
            SessionEvent::RemoteMail(from, to, kind, value) => {
                n.post_mail((*from, *to, *kind, *value))
                    .with_context(|| format!("record {seq}: a tabula message"))?;
                produced_by(&mut n, &mut pending, &mut mail)?;
            }
            SessionEvent::Sg(expected) => {
                let got = pending.pop_front();
                if got.as_ref() != Some(expected) {
                    bail!(
                        "{}",
                        Divergence::of_sg(frame, index, Some(expected), got.as_ref())
                    );
                }
                index += 1;
                messages += 1;
            }
            SessionEvent::Mail(record) => {
                let got = mail.pop_front();
                let same = got.as_ref().is_some_and(|g| {
                    (g.from, g.to, &g.body) == (record.from, record.to, &record.body)
                });
                if !same {
                    bail!(
                        "record {seq}: {}",
                        mail_divergence(frame, Some(record), got.as_ref())
                    );
                }
            }
            other => bail!("record {seq}: {other:?} has no place in a Nucleus part's log"),
        }
    }
    settled(frame, index, &pending, &mail)?;
    if hash.value() != log.scene_hash {
        bail!(
            "replay of the part diverges at the end: output hash {:016x}, recorded {:016x}",
            hash.value(),
            log.scene_hash
        );
    }
    Ok(ReplayReport {
        frames: log.frames,
        messages,
        scene_hash: hash.value(),
    })
}

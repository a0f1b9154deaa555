//! The session log: one type, [`SessionLog`], that writes a recorded session (`play --record`) and
//! reads one back as the events of its grammar, so that nothing else decodes the grammar by hand.
//!
//! The grammar, in record order (see [`crate::session`]):
//!
//! ```text
//! log      : Start Parts? startup* frame* End   (Parts: the world's delegation, `--delegate`)
//! part log : Start Hosting (Host output* | PartTick output* | mail)* End
//!                               (`ultraport nucleus --record`: what the world sent a part, and what
//!                                it produced; its End hash is the hash of that output stream)
//! startup  : output
//! frame    : Tick output* (pick | input | visit | leave | lost | mail | view | stats)*
//! pick     : PickRequest PickReply output*
//! input    : Input output*      (to the Nucleus: the world's tunnel; to a tabula: a visitor's)
//! visit    : Visit output*      (a visitor of a served world received, `_visitor_`)
//! leave    : Leave output*      (a visitor gone, its avatar deleted)
//! view     : SetUltranautView   (the viewer's ultranaut: an input, applied to the scene)
//! output   : Mail | Sg | Remote (the tabula messages delivered, then the scene-graph messages;
//!                                Remote: a scene-graph message of a Nucleus part, an input here)
//! lost     : PartLost output*   (a part stopped answering: its cellulae marked unavailable)
//! mail     : PartMail output*   (a tabula message from another process of a spread Nucleus)
//! ```
//!
//! A frame is rendered once all of its records are applied (its tick's messages, then its picks,
//! input and views).
//!
//! Reading checks the framing (a `SessionStart` first, one `SessionEnd` last, no record of a kind
//! a session does not hold) and names the record at fault.

use std::fs::File;
use std::io::{BufReader, BufWriter};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use ermes::{
    Envelope, FrameStats, LogReader, LogWriter, Message, SessionMark, SgMessage, Tick, TunnelInput,
};

/// One event of a recorded session.
#[derive(Debug, Clone, PartialEq)]
pub enum SessionEvent {
    /// A scene-graph message the Nucleus produced (an output).
    Sg(SgMessage),
    /// A tabula message delivered (an output), with its sender and receiver.
    Mail(Envelope),
    /// The time base's tick of a frame (an input).
    Tick(Tick),
    /// A period's timings fed to the Nucleus (an input of an adaptive session).
    Stats(FrameStats),
    /// A pick of pixel (x, y) (an input) and the reply recorded for it (an output).
    PickRequest {
        x: u32,
        y: u32,
    },
    PickReply(Message),
    /// Tunnel input (an input): the world's own (`to` none, every tabula that handles it but the
    /// avatars), or a visitor's for its avatar `to`.
    Input {
        to: Option<ermes::InstanceId>,
        input: TunnelInput,
    },
    /// A visitor of a served world arrived (an input): `_visitor_` ran.
    Visit(u32),
    /// A visitor left (an input): its avatar was deleted.
    Leave(u32),
    /// A scene-graph message from a part of a Nucleus spread over processes (an input of the
    /// world: applied, not re-derived).
    Remote(SgMessage),
    /// A part was lost and these cellulae of it marked unavailable (an input).
    PartLost(Vec<ermes::InstanceId>),
    /// The tabulae the world delegated to its parts (right after the start).
    Parts(Vec<String>),
    /// A Nucleus part's own log: which part (right after the start).
    Hosting(u16),
    /// A part's input: a cellula the world gave it to host.
    Host(Box<ermes::HostCellula>),
    /// A part's input: the world's tick, with the ultranaut's eye.
    PartTick {
        tick: Tick,
        eye: Option<[f64; 3]>,
    },
    /// A tabula message from another process of a spread Nucleus (an input): (sender, receiver,
    /// kind, value).
    RemoteMail(u32, u32, u32, f64),
    /// The ultranaut's view in the viewer (`SetUltranautView`, an input): `None` gives the view back
    /// to the scene's camera.
    View(Option<ermes::CameraDesc>),
}

/// A recorded session: its start mark, its events, and the end mark's frame count and scene hash.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedSession {
    pub start: SessionMark,
    pub events: Vec<(u64, SessionEvent)>,
    pub frames: u64,
    pub scene_hash: u64,
}

/// Writes a session log ([`SessionLog::create`]) or reads one ([`SessionLog::read`]).
pub struct SessionLog {
    path: PathBuf,
    log: LogWriter<BufWriter<File>>,
}

impl std::fmt::Debug for SessionLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "SessionLog({})", self.path.display())
    }
}

impl SessionLog {
    /// A new log at `path` (its folder made if needed).
    pub fn create(path: &Path) -> Result<SessionLog> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let file = File::create(path).with_context(|| format!("creating {}", path.display()))?;
        Ok(SessionLog {
            path: path.to_path_buf(),
            log: LogWriter::new(BufWriter::new(file))?,
        })
    }

    /// Appends one record.
    pub fn write(&mut self, envelope: &Envelope) -> Result<()> {
        self.log
            .write(envelope)
            .with_context(|| format!("writing {}", self.path.display()))
    }

    /// Flushes the log to its file.
    pub fn finish(self) -> Result<()> {
        self.log
            .finish()
            .with_context(|| format!("writing {}", self.path.display()))?;
        Ok(())
    }

    /// Every record of the log at `path`; a bad log is an error naming the byte offset and record.
    pub fn records(path: &Path) -> Result<Vec<Envelope>> {
        let file = File::open(path).with_context(|| format!("opening {}", path.display()))?;
        let reader = LogReader::new(BufReader::new(file))
            .with_context(|| format!("reading {}", path.display()))?;
        reader
            .collect::<Result<Vec<_>, _>>()
            .with_context(|| format!("reading {}", path.display()))
    }

    /// The session the log at `path` records.
    pub fn read(path: &Path) -> Result<RecordedSession> {
        Self::decode(&Self::records(path)?)
    }

    /// The session `records` hold, in the grammar above.
    pub fn decode(records: &[Envelope]) -> Result<RecordedSession> {
        let start = match records.first().and_then(|e| e.body.session_mark()) {
            Some(start @ SessionMark::Start { .. }) => start.clone(),
            _ => bail!("record 0 is not a SessionStart: this log is not a recorded session"),
        };
        let mut events = Vec::with_capacity(records.len());
        for record in &records[1..] {
            let event = match &record.body {
                Message::Sg(SgMessage::SetUltranautView { view }) => {
                    SessionEvent::View(view.as_deref().copied())
                }
                Message::Sg(m)
                    if matches!(
                        record.from,
                        ermes::Address::Subsystem(ermes::Subsystem::NucleusPart(_))
                    ) =>
                {
                    SessionEvent::Remote(m.clone())
                }
                Message::Sg(m) => SessionEvent::Sg(m.clone()),
                Message::User { .. } => SessionEvent::Mail(record.clone()),
                Message::Tick(t) => SessionEvent::Tick(*t),
                Message::Stats(s) => SessionEvent::Stats(**s),
                Message::PickRequest { x, y, .. } => SessionEvent::PickRequest { x: *x, y: *y },
                reply @ Message::PickReply { .. } => SessionEvent::PickReply(reply.clone()),
                Message::Input(i) => SessionEvent::Input {
                    to: match record.to {
                        ermes::Address::Tabula(id) => Some(id),
                        _ => None,
                    },
                    input: (**i).clone(),
                },
                Message::Part(p) if matches!(**p, ermes::PartMessage::Host(_)) => {
                    let ermes::PartMessage::Host(h) = (**p).clone() else {
                        unreachable!("matched above")
                    };
                    SessionEvent::Host(h)
                }
                Message::Part(p) if matches!(**p, ermes::PartMessage::Tick { .. }) => {
                    let ermes::PartMessage::Tick { tick, eye } = **p else {
                        unreachable!("matched above")
                    };
                    SessionEvent::PartTick { tick, eye }
                }
                Message::Part(p) if matches!(**p, ermes::PartMessage::Mail { .. }) => {
                    let ermes::PartMessage::Mail {
                        from,
                        to,
                        kind,
                        value,
                    } = **p
                    else {
                        unreachable!("matched above")
                    };
                    SessionEvent::RemoteMail(from, to, kind, value)
                }
                Message::Part(_) => bail!(
                    "record {}: a {} passes between the processes of a Nucleus, not part of a session",
                    record.seq,
                    record.body.kind_name()
                ),
                Message::DescribeTabula { .. } | Message::TabulaDescription(_) => bail!(
                    "record {}: a {} is a query of the viewer's inspector, not part of a session",
                    record.seq,
                    record.body.kind_name()
                ),
                Message::Session(mark) => match **mark {
                    SessionMark::End { frames, scene_hash } => {
                        return Ok(RecordedSession {
                            start,
                            events,
                            frames,
                            scene_hash,
                        });
                    }
                    SessionMark::Start { .. } => {
                        bail!(
                            "record {}: a second SessionStart inside a session",
                            record.seq
                        )
                    }
                    SessionMark::Visit { visitor } => SessionEvent::Visit(visitor),
                    SessionMark::Leave { visitor } => SessionEvent::Leave(visitor),
                    SessionMark::Parts { ref delegated, .. } => {
                        SessionEvent::Parts(delegated.clone())
                    }
                    SessionMark::Hosting { part } => SessionEvent::Hosting(part),
                    SessionMark::PartLost { ref instances, .. } => {
                        SessionEvent::PartLost(instances.clone())
                    }
                    SessionMark::Join { .. } | SessionMark::Joined { .. } => bail!(
                        "record {}: a {} belongs to a served world's late join, not to a recorded session",
                        record.seq,
                        record.body.kind_name()
                    ),
                },
            };
            events.push((record.seq, event));
        }
        bail!("the log ends without a SessionEnd record: the recording was cut short")
    }
}

/// The hash a Nucleus part's log ends with: of every scene-graph message it produced, in order
/// (a part has no whole scene of its own to hash).
#[derive(Debug, Default)]
pub struct StreamHash(crc32fast::Hasher);

impl StreamHash {
    pub fn add(&mut self, m: &SgMessage) -> Result<()> {
        let e = Envelope {
            seq: 0,
            from: crate::session::NUCLEUS,
            to: crate::session::SPECUS,
            body: Message::Sg(m.clone()),
        };
        self.0.update(&ermes::wire::encode(&e)?);
        Ok(())
    }

    pub fn value(&self) -> u64 {
        u64::from(self.0.clone().finalize())
    }
}

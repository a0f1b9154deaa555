//! The message enum and its envelope.

use serde::{Deserialize, Serialize};

use crate::address::{Address, InstanceId};
use crate::scene::{NodeId, SgMessage};

/// One tick of the time base (seed R1–R3): the frame index and the simulation time it stands for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tick {
    pub frame: u64,
    /// Simulation time in seconds since the channel started.
    pub time_s: f64,
}

/// Input arriving through a tunnel tabula (seed N-1: data into the Nucleus).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TunnelInput {
    Key {
        code: u32,
        pressed: bool,
    },
    /// Pointer position in pixels from the top-left corner, and the pressed buttons as bits.
    Pointer {
        x: f32,
        y: f32,
        buttons: u32,
    },
    Network {
        channel: u32,
        bytes: Vec<u8>,
    },
    File {
        path: String,
        bytes: Vec<u8>,
    },
}

/// Timings and counts Specus and the time base report to the Nucleus (seed R2).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FrameStats {
    pub frame: u64,
    /// Time spent creating the new state (Nucleus), in seconds.
    pub create_s: f64,
    /// Time spent rendering the previous state (Specus), in seconds.
    pub render_s: f64,
    pub draw_calls: u32,
    pub triangles: u64,
}

/// What the Nucleus says of a running tabula instance: its record's identity, the description its
/// source opens with, where it lives, and the values its parameters took when it was instanced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TabulaDescription {
    pub tabula: InstanceId,
    pub serial: u64,
    /// The stored record's version (`None`: the tabula was read from a legion folder).
    pub version: Option<u64>,
    pub legion: String,
    pub name: String,
    /// The comment its Carmina source opens with (empty when it has none).
    pub description: String,
    /// The group node of its cellula, and the instance that instanced it (`None`: the root).
    pub cellula: NodeId,
    pub parent: Option<InstanceId>,
    pub params: Vec<ParamReading>,
}

/// One parameter of a running tabula: its id, name (the Interface's, or the shared `UM_VB_MESS_*`
/// constant's), the value it holds and what it means.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamReading {
    pub id: u32,
    pub name: String,
    pub value: ParamScalar,
    pub description: String,
}

/// A parameter's value as the inspector shows it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ParamScalar {
    Float(f64),
    Int(i64),
    /// A text or vec3 parameter's declared default (Carmina cannot set those).
    Declared(String),
}

impl std::fmt::Display for ParamScalar {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamScalar::Float(v) => write!(f, "{v}"),
            ParamScalar::Int(v) => write!(f, "{v}"),
            ParamScalar::Declared(v) => write!(f, "{v}"),
        }
    }
}

/// Bookends of a recorded session (`ultraport play --record`), so a log says what it is a log of.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SessionMark {
    /// The channel folder as given on the command line, its root tabula, and the playback settings.
    Start {
        channel: String,
        root: String,
        width: u32,
        height: u32,
        fps: f64,
        /// The generation budget the Nucleus distributed (triangles, texture bytes, Carmina
        /// instructions, audio channels): the machine's probe with the channel's caps. Replay gives
        /// the Nucleus the same, so a recording replays alike on any machine.
        budget: [u64; 4],
    },
    /// The number of frames played and the hash of the final scene graph.
    End { frames: u64, scene_hash: u64 },
    /// A watcher joining a served world late asks for the session so far (`ultraport watch
    /// --join`), on the world's Nucleus subject, with the subject to send it to; `avatar`: it
    /// comes as an ultranaut of its own (`watch --avatar`), whom the world gives an avatar.
    Join { avatar: bool },
    /// After the session so far, on the joiner's subject: how many envelopes it was (the start
    /// mark and a snapshot of the scene), the last sequence number of each sender the snapshot
    /// covers (live envelopes up to those were already taken), and the avatar the world made for
    /// the joiner, if it asked for one.
    Joined {
        envelopes: u64,
        upto: Vec<(Address, u64)>,
        avatar: Option<Avatar>,
    },
    /// Visitor `visitor` (numbered from 1 in the order they came) arrived in a served world: the
    /// Nucleus ran `_visitor_(u32 visitor)` in the tabulae that define it. Recorded where it
    /// happened, so that replay makes the same avatar at the same place.
    Visit { visitor: u32 },
    /// Visitor `visitor` left (`ultraport watch --frames N` ended), sent on its avatar's subject:
    /// the avatar is deleted. Recorded where it happened.
    Leave { visitor: u32 },
    /// After the start: the tabulae whose instances this world's Nucleus delegates to its parts
    /// (`play --delegate legion/Name`), and how many parts it waited for.
    Parts { delegated: Vec<String>, parts: u16 },
    /// After the start of a Nucleus part's own recording (`ultraport nucleus --record`): the log
    /// is part `part`'s, its inputs what the world sent it.
    Hosting { part: u16 },
    /// Part `part` stopped answering: the cellulae of `instances` it hosted are marked
    /// unavailable (hidden). Recorded where it happened.
    PartLost {
        part: u16,
        instances: Vec<InstanceId>,
    },
}

/// The avatar a served world made for a visitor (seed N-1: an ultranaut is a tabula of its own).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Avatar {
    /// The visitor's number in the world (from 1).
    pub visitor: u32,
    /// The avatar's tabula instance: its subject is the only one the visitor's input goes to.
    pub tabula: InstanceId,
    /// The avatar's camera, which the visitor sees the world through (`None`: the world's).
    pub camera: Option<NodeId>,
}

/// Between the processes of a Nucleus spread over several: the world (`ultraport play --serve
/// --delegate legion/Name`) and its parts (`ultraport nucleus --part K`), each hosting the cellula
/// subtrees of the delegated tabulae it was given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum PartMessage {
    /// A part offers itself to the world (a request on the Nucleus's subject, answered with
    /// `Welcome`).
    Hello { part: u16 },
    /// The world's answer: its start mark (the channel or stored tabula to load, the budget).
    Welcome(Box<SessionMark>),
    /// Host this cellula: the world's instancing of a delegated tabula.
    Host(Box<HostCellula>),
    /// Run the tick of a frame, the world's ultranaut at `eye` (root frame) for its generation.
    Tick { tick: Tick, eye: Option<[f64; 3]> },
    /// Answer `Done` once everything before is done.
    Sync { step: u64 },
    /// Part `part` has published everything it was asked before `Sync { step }` (on Specus's
    /// subject, after those messages).
    Done { part: u16, step: u64 },
    /// A tabula message between processes: from instance `from` to instance `to` (as
    /// `ALI_SendMessage` sent it); the world routes those between parts.
    Mail {
        from: u32,
        to: u32,
        kind: u32,
        value: f64,
    },
    /// The world has ended: the part stops.
    End,
}

/// A delegated instancing: what the world's Nucleus would have spawned itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HostCellula {
    /// The instance's id, allocated by the world (its children's come from the part's range).
    pub instance: InstanceId,
    /// The tabula's serial in the world's Tabularium.
    pub serial: u64,
    /// Its parameters, checked against its Interface by the world.
    pub params: Vec<(u32, ParamScalar)>,
    /// The instancing transform relative to the parent cellula: translation, rotation
    /// (quaternion x, y, z, w), scale.
    pub translation: [f64; 3],
    pub rotation: [f64; 4],
    pub scale: [f64; 3],
    pub fixed: bool,
    /// The world's group the cellula hangs from (its stand-in for the parent cellula).
    pub anchor: NodeId,
    /// The parent cellula's frame relative to the root (origin, row-major linear part).
    pub parent_origin: [f64; 3],
    pub parent_linear: Option<[[f64; 3]; 3]>,
}

/// Everything that crosses a subsystem boundary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Message {
    /// The scene-graph interface of Specus.
    Sg(SgMessage),
    /// A time-base tick, for the Avatar and every tabula subscribed to time.
    Tick(Tick),
    /// A message between tabulae: an author-defined type and payload.
    User {
        kind: u32,
        payload: Vec<u8>,
    },
    /// Input from a tunnel.
    Input(Box<TunnelInput>),
    /// Which node (and tabula) is under a pixel; answered with `PickReply` to `reply_to`.
    PickRequest {
        x: u32,
        y: u32,
        reply_to: Address,
    },
    PickReply {
        x: u32,
        y: u32,
        node: Option<NodeId>,
        tabula: Option<InstanceId>,
    },
    /// Asks the Nucleus what a running tabula is (the viewer's inspector, after a pick); answered
    /// with `TabulaDescription` to `reply_to`.
    DescribeTabula {
        tabula: InstanceId,
        reply_to: Address,
    },
    TabulaDescription(Box<TabulaDescription>),
    /// Statistics from Specus and the time base.
    Stats(Box<FrameStats>),
    /// Session bookends in recordings.
    Session(Box<SessionMark>),
    /// Between the processes of a distributed Nucleus.
    Part(Box<PartMessage>),
}

impl Message {
    /// The session bookend this message is, if it is one.
    pub fn session_mark(&self) -> Option<&SessionMark> {
        match self {
            Message::Session(mark) => Some(mark),
            _ => None,
        }
    }

    /// A short name of the message kind, for listings and errors.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Message::Sg(sg) => sg.kind_name(),
            Message::Tick(_) => "Tick",
            Message::User { .. } => "User",
            Message::Input(_) => "Input",
            Message::PickRequest { .. } => "PickRequest",
            Message::PickReply { .. } => "PickReply",
            Message::DescribeTabula { .. } => "DescribeTabula",
            Message::TabulaDescription(_) => "TabulaDescription",
            Message::Stats(_) => "Stats",
            Message::Session(mark) => match **mark {
                SessionMark::Start { .. } => "SessionStart",
                SessionMark::End { .. } => "SessionEnd",
                SessionMark::Join { .. } => "SessionJoin",
                SessionMark::Joined { .. } => "SessionJoined",
                SessionMark::Visit { .. } => "SessionVisit",
                SessionMark::Leave { .. } => "SessionLeave",
                SessionMark::Parts { .. } => "SessionParts",
                SessionMark::PartLost { .. } => "SessionPartLost",
                SessionMark::Hosting { .. } => "SessionHosting",
            },
            Message::Part(p) => match **p {
                PartMessage::Hello { .. } => "PartHello",
                PartMessage::Welcome(_) => "PartWelcome",
                PartMessage::Host(_) => "PartHost",
                PartMessage::Tick { .. } => "PartTick",
                PartMessage::Sync { .. } => "PartSync",
                PartMessage::Done { .. } => "PartDone",
                PartMessage::Mail { .. } => "PartMail",
                PartMessage::End => "PartEnd",
            },
        }
    }
}

/// A message in flight: who sent it, where it goes, and its place in the global order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Envelope {
    /// Global sequence number, assigned by the bus when the message is posted.
    pub seq: u64,
    pub from: Address,
    pub to: Address,
    pub body: Message,
}

//! Ermes: every communication between tabulae, and between them and the Nucleus and Specus, is an Ermes
//! message (seed E1, E2, S2).
//!
//! - [`address`]: who a message is for (a tabula instance, a subsystem, a broadcast group).
//! - [`scene`]: the scene-graph interface of Specus (CreateSgNode, SetSgNode, InitializeSgNode,
//!   AttachSgNodeToSgNode, ...) and the node descriptions they carry.
//! - [`message`]: the message enum and its envelope.
//! - [`bus`]: in-process delivery, FIFO per destination with a deterministic global order.
//! - [`listing`]: readable one-line descriptions, for log listings.
//! - [`texenv`]: the seed's exact texture-environment equations (apply modes, multitexture).
//! - [`wire`]: the one versioned binary encoding, used for logs and transports.
//! - `nats` (feature `nats`): Ermes between processes over a NATS server, in the same encoding.
//!
//! Invariant: this crate depends on no other crate of the workspace.

pub mod address;
pub mod bus;
pub mod listing;
pub mod message;
#[cfg(feature = "nats")]
pub mod nats;
pub mod scene;
pub mod texenv;
pub mod texture;
pub mod wire;

pub use address::{Address, InstanceId, Subsystem};
pub use bus::{Bus, BusError};
pub use message::{
    Avatar, Envelope, FrameStats, HostCellula, Message, ParamReading, ParamScalar, PartMessage,
    SessionMark, TabulaDescription, Tick, TunnelInput,
};
pub use scene::{
    AlphaMode, ApplyMode, BlurParams, CameraDesc, FogDesc, FogMode, GradientParams, LightDesc,
    LighterDesc, MAX_COLOR_LAYERS_WITH_MAPS, MAX_LIGHTERS, MAX_SH_BOUNCES, MAX_SH_ORDER,
    MAX_SHADOWERS, MAX_TEXTURE_LAYERS, MaterialDesc, NodeId, PrimitivesDesc, ProjectorDesc,
    SH_SAMPLES, SamplerDesc, SgMessage, SgNodeDesc, SgNodeKind, ShSampling, ShTransfer, ShadowBias,
    ShadowFilter, ShadowWarp, ShadowerDesc, TextureCombine, TextureDesc, TextureFilter,
    TextureRole, TextureWrap, Topology, Transform, UV_SETS, UvMapping, ViewTextureDesc,
};
pub use wire::{LogReader, LogWriter, WireError};

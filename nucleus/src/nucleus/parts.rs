//! A Nucleus spread over processes (seed E1: Ermes lets the Nucleus be distributed over several
//! computers), by cellula subtree.
//!
//! **The world** (`ultraport play --serve --delegate legion/Name`) runs the root and everything
//! else, but does not spawn the instances of a delegated tabula: in their place it makes a stand-in,
//! a group of its own under the parent cellula's group, and hands the instancing
//! ([`HostCellula`]: serial, parameters, transform, the stand-in, the parent's frame) to the
//! session, which sends it to a part. If the part is lost, the world hides the stand-ins of what it
//! hosted ([`Nucleus::mark_unavailable`]), so its cellulae are marked unavailable and the rest
//! goes on.
//!
//! **A part** (`ultraport nucleus --part K`) hosts what it is handed ([`Nucleus::host`]): the
//! instance (with the world's id) and every instance below it, whose cellula groups and nodes
//! hang from the stand-in; it ticks when the world ticks. Its instance ids and node ids start at
//! `K · 2^24` ([`PART_ID_BASE`]), so no two processes make the same. A tabula message to an
//! instance in another process is handed to the session ([`Nucleus::take_mail_out`]), which routes
//! it through the world, and delivered there ([`Nucleus::post_mail`]). A part's generation measures
//! detail from the world's ultranaut ([`Nucleus::set_world_eye`]), unless it hosts the camera.

use std::collections::BTreeSet;

use ermes::{HostCellula, ParamScalar};

use super::*;

/// Instance and node ids of part `K` start at `K * PART_ID_BASE`.
pub const PART_ID_BASE: u32 = 1 << 24;

/// The most parts a world may have (ids must fit in 32 bits).
pub const MAX_PARTS: u16 = 255;

/// What this Nucleus delegates (the world) or which part it is.
#[derive(Debug, Default)]
pub(super) struct Parts {
    /// The world: serials whose instancing is delegated.
    pub delegated: BTreeSet<Serial>,
    /// The world: every delegation made, in order.
    pub made: Vec<Delegation>,
    /// The world: delegations the session has not taken yet.
    pub outbox: Vec<HostCellula>,
    /// This Nucleus's part number (0: the world).
    pub part: u16,
    /// Tabula messages for instances of other processes, not yet taken by the session.
    pub mail_out: Vec<crate::ali_messages::Mail>,
    /// A part: the world's eye as last set ([`Nucleus::set_world_eye`]); an ultranaut that differs
    /// was placed by the part's own tabulae (it hosts the camera), and stays.
    pub world_eye: Option<(usize, [f64; 3])>,
}

/// An instance the world delegated, and its stand-in.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Delegation {
    pub instance: InstanceId,
    /// The tabula's qualified name.
    pub name: String,
    /// The world's group the part's cellula hangs from.
    pub stand_in: NodeId,
}

impl Nucleus {
    /// The world: delegates the instances of `serials` to parts from now on (call before
    /// [`Nucleus::start`] for the start-up's instancing to be delegated too).
    pub fn delegate(&mut self, serials: impl IntoIterator<Item = Serial>) {
        self.parts.delegated.extend(serials);
        self.state.distributed = !self.parts.delegated.is_empty();
    }

    /// Makes this Nucleus part `part` (1 to [`MAX_PARTS`]) of a world: its instance and node ids
    /// start at `part * 2^24`. Before anything is hosted.
    pub fn become_part(&mut self, part: u16) -> Result<(), NucleusError> {
        if part == 0 || part > MAX_PARTS {
            return Err(NucleusError::Part(format!(
                "part {part}: parts are numbered 1 to {MAX_PARTS}"
            )));
        }
        if !self.instances.is_empty() {
            return Err(NucleusError::Part(format!(
                "part {part}: this Nucleus already runs instances"
            )));
        }
        let base = u32::from(part) * PART_ID_BASE;
        self.parts.part = part;
        self.state.distributed = true;
        self.state.next_instance = base;
        self.state.scene.start_ids_at(base);
        self.paint_textures()
    }

    /// This Nucleus's part number (0: the world).
    pub fn part(&self) -> u16 {
        self.parts.part
    }

    /// The instancing `s` of a delegated tabula, on the world: a stand-in group under the parent
    /// cellula's, and the instancing handed on (module doc).
    pub(super) fn stand_in(&mut self, s: ali::Spawn) {
        let (parent_group, parent_frame) = match self.instances.get(s.parent) {
            Some(p) => (p.cellula_group, p.cellula_frame),
            None => (NodeId::ROOT, CellulaFrame::ROOT),
        };
        let group = self.state.scene.create(Owner::Nucleus, SgNodeKind::Group);
        let _ = self.state.scene.initialize(Owner::Nucleus, group);
        self.state.scene.attach_any(group, parent_group);
        let name = self
            .tabularium
            .get(s.serial)
            .map(|t| t.qualified_name())
            .unwrap_or_default();
        self.parts.made.push(Delegation {
            instance: InstanceId(s.instance),
            name,
            stand_in: group,
        });
        let t = s.transform;
        self.parts.outbox.push(HostCellula {
            instance: InstanceId(s.instance),
            serial: s.serial.0,
            params: s
                .params
                .iter()
                .map(|(&k, v)| {
                    let v = match *v {
                        ali::ParamValue::Float(f) => ParamScalar::Float(f),
                        ali::ParamValue::Int(i) => ParamScalar::Int(i),
                    };
                    (k, v)
                })
                .collect(),
            translation: t.translation,
            rotation: t.rotation,
            scale: t.scale,
            fixed: s.fixed,
            anchor: group,
            parent_origin: parent_frame.origin,
            parent_linear: parent_frame.linear,
        });
    }

    /// Tabula messages sent to instances of other processes since the last call: (sender,
    /// receiver, kind, value), for the session to route.
    pub fn take_mail_out(&mut self) -> Vec<crate::ali_messages::Mail> {
        std::mem::take(&mut self.parts.mail_out)
    }

    /// A tabula message from another process: delivered now (to `_message_`), and whatever it
    /// causes settled. One for an instance this process does not have is dropped.
    pub fn post_mail(&mut self, mail: crate::ali_messages::Mail) -> Result<(), NucleusError> {
        if self.instances.iter().any(|i| i.id.0 == mail.1) {
            self.state.mail.push(mail);
        }
        self.settle()
    }

    /// The world: the delegations made since the last call, for the session to send to parts.
    pub fn take_delegations(&mut self) -> Vec<HostCellula> {
        std::mem::take(&mut self.parts.outbox)
    }

    /// The world: every delegation made so far.
    pub fn delegations(&self) -> &[Delegation] {
        &self.parts.made
    }

    /// The world: the cellulae of delegated `instances` are unavailable (their part was lost):
    /// their stand-ins are hidden.
    pub fn mark_unavailable(&mut self, instances: &[InstanceId]) -> Result<(), NucleusError> {
        for d in self
            .parts
            .made
            .iter()
            .filter(|d| instances.contains(&d.instance))
        {
            self.state
                .scene
                .set_visible(Owner::Nucleus, d.stand_in, false)
                .map_err(NucleusError::Part)?;
        }
        self.flush()
    }

    /// A part: hosts the world's instancing `h` (module doc) and runs every constructor it causes.
    pub fn host(&mut self, h: &HostCellula) -> Result<(), NucleusError> {
        if self.parts.part == 0 {
            return Err(NucleusError::Part(
                "only a part hosts cellulae for a world (become_part first)".into(),
            ));
        }
        let serial = Serial(h.serial);
        let params = h
            .params
            .iter()
            .filter_map(|(k, v)| {
                let v = match v {
                    ParamScalar::Float(f) => ali::ParamValue::Float(*f),
                    ParamScalar::Int(i) => ali::ParamValue::Int(*i),
                    ParamScalar::Declared(_) => return None,
                };
                Some((*k, v))
            })
            .collect();
        self.spawn(ali::Spawn {
            serial,
            parent: usize::MAX,
            params,
            transform: CellulaTransform {
                translation: h.translation,
                rotation: h.rotation,
                scale: h.scale,
            },
            fixed: h.fixed,
            instance: h.instance.0,
            anchor: Some((
                h.anchor,
                CellulaFrame {
                    origin: h.parent_origin,
                    linear: h.parent_linear,
                },
            )),
        })?;
        self.settle()?;
        self.generate(self.last_time.unwrap_or(0.0))
    }
}

impl Nucleus {
    /// The world: where the ultranaut's eye is, in the root cellula's frame (what a part's
    /// generation measures detail from), if a camera has placed it.
    pub fn ultranaut_eye(&self) -> Option<[f64; 3]> {
        let (who, eye) = self.state.ultranaut?;
        Some(self.instances.get(who)?.cellula_frame.point(eye))
    }

    /// A part: the world's ultranaut eye (root frame) for this tick's generation, unless the part
    /// hosts a camera itself. Expressed in its first hosted cellula's frame.
    pub fn set_world_eye(&mut self, eye: Option<[f64; 3]>) {
        let (Some(eye), Some(first)) = (eye, self.instances.first()) else {
            return;
        };
        if self.state.ultranaut.is_some() && self.state.ultranaut != self.parts.world_eye {
            return;
        }
        let placed = Some((0, first.cellula_frame.local_point(eye)));
        self.state.ultranaut = placed;
        self.parts.world_eye = placed;
    }
}

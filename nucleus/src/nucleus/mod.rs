//! The Nucleus proper: tabula instances, their cellulae, and the event–action loop.
//!
//! Starting a channel instances the root tabula in the root cellula and runs its constructor. Every
//! `ALI_InstanceTranslatedCellula` queues a child; children are constructed in FIFO order after the
//! call that instanced them returns, so the order (and every node id) is the same on every run. A tick
//! runs `_tick_(f64 time_s)` in each instance that defines it, in creation order; tabulae without it
//! never run on ticks. Scene-graph messages go out on the Ermes bus to Specus.

use std::collections::BTreeMap;
use std::sync::Arc;

use ermes::{
    Address, Bus, Envelope, FrameStats, InstanceId, Message, NodeId, SgMessage, SgNodeDesc,
    SgNodeKind, Subsystem, Tick, Transform, TunnelInput,
};
use psaltria::{CompileOptions, IncludeResolver, Program, Value};
use tabularium::{Serial, Tabularium};

use crate::ali::{self, AliCall, AliSignature, HostState, Params};
use crate::cellula::Motion;
use crate::cellula_frame::{CellulaFrame, CellulaTransform};
use crate::detail::Detail;
use crate::error::NucleusError;
use crate::generation::{CostVector, MachineProbe};
use crate::scene_out::Owner;

mod compile;
mod delete;
mod describe;
mod input;
mod mail;
mod motion;
mod parts;
mod textures;
mod visit;

pub use parts::{Delegation, MAX_PARTS, PART_ID_BASE};
pub use visit::VisitorAvatar;

/// Budgets of the Nucleus.
#[derive(Debug, Clone)]
pub struct NucleusLimits {
    pub vm: psaltria::Limits,
    pub max_instances: usize,
    /// Capacity of each Ermes destination queue.
    pub bus_capacity: usize,
    /// The maximum resource vector two-pass generation distributes before the time base scales it;
    /// `None`: probe this machine ([`MachineProbe::host`]).
    pub generation_budget: Option<CostVector>,
    /// The time base's target period, against which `Stats` timings are judged.
    pub period_s: f64,
}

impl Default for NucleusLimits {
    fn default() -> Self {
        NucleusLimits {
            vm: psaltria::Limits::default(),
            max_instances: 100_000,
            bus_capacity: 1 << 20,
            generation_budget: None,
            period_s: 1.0 / 50.0,
        }
    }
}

/// A live tabula.
#[derive(Debug)]
struct TabulaInstance {
    id: InstanceId,
    serial: Serial,
    name: String,
    vm: psaltria::Instance,
    bindings: Arc<Vec<&'static AliSignature>>,
    params: Params,
    cellula_group: NodeId,
    cellula_frame: CellulaFrame,
    /// The instancing transform relative to the parent instance's cellula, and that parent.
    transform: CellulaTransform,
    parent: Option<usize>,
    /// An orbit about the parent cellula's centre (`ALI_CellulaOrbit`), in the parent's frame.
    orbit: Option<Motion>,
    /// A keyframed motion relative to the parent cellula (`ALI_CellulaAnimate`).
    animation: Option<Arc<crate::cellula::Keyframed>>,
    has_tick: bool,
    has_detail: bool,
    /// Defines `_key_` or `_pointer_`: a tunnel endpoint subscribed to input.
    has_input: bool,
    /// The avatar of this visitor of a served world (`Nucleus::visit`): its input comes only
    /// from that visitor, never from the world's own tunnel.
    visitor: Option<u32>,
}

#[derive(Debug)]
struct Compiled {
    program: Arc<Program>,
    bindings: Arc<Vec<&'static AliSignature>>,
}

/// The Nucleus of one Ultraport.
#[derive(Debug)]
pub struct Nucleus {
    tabularium: Tabularium,
    limits: NucleusLimits,
    ali_header: String,
    programs: BTreeMap<Serial, Compiled>,
    instances: Vec<TabulaInstance>,
    state: HostState,
    bus: Bus,
    detail: Detail,
    /// The simulation time of the last tick (period changes are what lies between ticks).
    last_time: Option<f64>,
    /// Some cellula has an orbit (otherwise ticks skip moving cellulae).
    orbiting: bool,
    /// The tabula messages delivered since the last [`Nucleus::drain_messages`], as delivered.
    delivered: Vec<Envelope>,
    /// Spread over processes: what this one delegates, or which part it is.
    parts: parts::Parts,
}

const NUCLEUS: Address = Address::Subsystem(Subsystem::Nucleus);
const SPECUS: Address = Address::Subsystem(Subsystem::Specus);

impl Nucleus {
    pub fn new(tabularium: Tabularium, limits: NucleusLimits) -> Self {
        let mut bus = Bus::new(limits.bus_capacity);
        bus.register(SPECUS);
        bus.register(NUCLEUS);
        let budget = limits
            .generation_budget
            .unwrap_or_else(|| MachineProbe::host().budget());
        let detail = Detail::new(budget, limits.period_s);
        Nucleus {
            detail,
            last_time: None,
            orbiting: false,
            delivered: Vec::new(),
            parts: parts::Parts::default(),
            tabularium,
            limits,
            ali_header: ali::ali_header(),
            programs: BTreeMap::new(),
            instances: Vec::new(),
            state: HostState::new(),
            bus,
        }
    }

    pub fn tabularium(&self) -> &Tabularium {
        &self.tabularium
    }

    /// Instances the root tabula in the root cellula and runs every constructor this causes.
    pub fn start(&mut self, root: Serial) -> Result<(), NucleusError> {
        self.paint_textures()?;
        // The root tabula takes its declared defaults.
        let params = match self.tabularium.get(root) {
            Some(t) => {
                crate::ali_interface::interface_params(t, Params::new()).map_err(|message| {
                    NucleusError::Generation {
                        serial: root,
                        name: t.qualified_name(),
                        message,
                    }
                })?
            }
            None => Params::new(),
        };
        let instance = self.state.next_instance;
        self.state.next_instance += 1;
        self.spawn(ali::Spawn {
            serial: root,
            parent: usize::MAX,
            params,
            transform: CellulaTransform::translated([0.0; 3]),
            fixed: true,
            instance,
            anchor: None,
        })?;
        self.settle()?;
        self.generate(0.0)
    }

    fn spawn(&mut self, spawn: ali::Spawn) -> Result<(), NucleusError> {
        if self.instances.len() >= self.limits.max_instances {
            return Err(NucleusError::TooManyInstances {
                limit: self.limits.max_instances,
            });
        }
        let compiled = self.compiled(spawn.serial)?;
        let (program, bindings) = (compiled.program.clone(), compiled.bindings.clone());
        let name = self
            .tabularium
            .get(spawn.serial)
            .map(|t| t.qualified_name())
            .unwrap_or_default();
        let vm =
            psaltria::Instance::new(program.clone(), self.limits.vm.clone()).map_err(|trap| {
                NucleusError::Trap {
                    serial: spawn.serial,
                    name: name.clone(),
                    trap,
                }
            })?;
        let (parent_group, parent_frame) = match (spawn.anchor, self.instances.get(spawn.parent)) {
            (Some(anchor), _) => anchor,
            (None, Some(p)) => (p.cellula_group, p.cellula_frame),
            (None, None) => (NodeId::ROOT, CellulaFrame::ROOT),
        };
        // The cellula is a group node, placed relative to its parent cellula.
        let group = self.state.scene.create(Owner::Nucleus, SgNodeKind::Group);
        let t = &spawn.transform;
        let transform = Transform {
            translation: t.translation,
            rotation: t.rotation.map(|x| x as f32),
            scale: t.scale.map(|x| x as f32),
        };
        if let Ok(desc) = self.state.scene.desc_mut(Owner::Nucleus, group) {
            *desc = SgNodeDesc::Group { transform };
        }
        let _ = self.state.scene.initialize(Owner::Nucleus, group);
        self.state.scene.attach_any(group, parent_group);
        let cellula_frame = parent_frame.child(&spawn.transform);
        let parent = (spawn.parent < self.instances.len()).then_some(spawn.parent);
        let (detail_parent, offset) = match self.instances.first() {
            // A part's second and later hosted cellulae: under its first in the detail tree.
            Some(first) if spawn.anchor.is_some() => {
                let (a, b) = (cellula_frame.origin, first.cellula_frame.origin);
                (Some(0), [a[0] - b[0], a[1] - b[1], a[2] - b[2]])
            }
            _ => (parent, parent_frame.vector(spawn.transform.translation)),
        };
        self.detail
            .add(detail_parent, (cellula_frame, offset), &name)
            .map_err(|e| NucleusError::Generation {
                serial: spawn.serial,
                name: name.clone(),
                message: e.to_string(),
            })?;
        self.state.instance_ids.push(spawn.instance);
        self.state.instance_parents.push(parent);
        self.instances.push(TabulaInstance {
            id: InstanceId(spawn.instance),
            serial: spawn.serial,
            name,
            vm,
            bindings,
            params: spawn.params,
            cellula_group: group,
            cellula_frame,
            transform: spawn.transform,
            parent,
            orbit: None,
            animation: None,
            has_tick: program.has_function("_tick_"),
            has_detail: program.has_function("_detail_"),
            has_input: ["_key_", "_pointer_", "_network_", "_file_"]
                .iter()
                .any(|f| program.has_function(f)),
            visitor: None,
        });
        let index = self.instances.len() - 1;
        if program.has_function("_tick_")
            || program.has_function("_key_")
            || program.has_function("_pointer_")
            || program.has_function("_pick_")
            || program.has_function("_network_")
            || program.has_function("_file_")
            || program.has_function("_message_")
        {
            // Subscribed to the time base (or to messages): they reach it through its Ermes queue.
            self.bus
                .register(Address::Tabula(InstanceId(spawn.instance)));
        }
        if program.has_function("_new_") {
            self.run(index, "_new_", &[])?;
        }
        Ok(())
    }

    /// Constructs queued children, generation by generation, until none are left.
    /// Runs the constructors of the instances made so far and delivers the tabula messages sent
    /// (in rounds, [`crate::ali_messages`]), then posts the scene-graph messages to Specus.
    fn settle(&mut self) -> Result<(), NucleusError> {
        for _ in 0..crate::ali_messages::MAX_ROUNDS {
            loop {
                let batch: Vec<ali::Spawn> = std::mem::take(&mut self.state.spawns);
                if batch.is_empty() {
                    break;
                }
                for s in batch {
                    if self.parts.delegated.contains(&s.serial) {
                        self.stand_in(s);
                    } else {
                        self.spawn(s)?;
                    }
                }
            }
            self.delete_instances();
            if self.state.mail.is_empty() {
                break;
            }
            self.deliver_mail()?;
        }
        self.flush()
    }

    fn run(&mut self, index: usize, function: &str, args: &[Value]) -> Result<Value, NucleusError> {
        let Some(inst) = self.instances.get_mut(index) else {
            return Ok(Value::Void);
        };
        let mut call = AliCall {
            caller: index,
            serial: inst.serial,
            cellula_group: inst.cellula_group,
            cellula_frame: inst.cellula_frame,
            own_params: &inst.params,
            bindings: &inst.bindings,
            state: &mut self.state,
            tabularium: &self.tabularium,
            painter: false,
        };
        // Parameters set but not consumed by an instancing call do not leak into the next tabula.
        let result = inst.vm.call(&mut call, function, args);
        self.state.pending_params.clear();
        result.map_err(|trap| NucleusError::Trap {
            serial: inst.serial,
            name: inst.name.clone(),
            trap,
        })
    }

    /// Posts the scene-graph messages produced so far to Specus.
    fn flush(&mut self) -> Result<(), NucleusError> {
        for msg in self.state.scene.drain() {
            self.bus.post(NUCLEUS, SPECUS, Message::Sg(msg))?;
        }
        Ok(())
    }

    /// One tick of the time base: the statistics that arrived are read, orbiting cellulae move to
    /// their positions at `time_s`, `_tick_(time_s)` runs in every instance that defines it, then
    /// generation (and `_detail_` where levels changed).
    pub fn tick(&mut self, tick: Tick) -> Result<(), NucleusError> {
        while let Some(env) = self.bus.recv(NUCLEUS) {
            if let Message::Stats(stats) = env.body {
                self.detail.observe(&stats);
            }
        }
        // Cellulae move first, so that tabulae run in their frames at this tick's time.
        self.move_cellulae(tick.time_s)?;
        self.take_periods()?;
        let before = self.last_time.replace(tick.time_s).unwrap_or(0.0);
        for (index, tag) in self.detail.period_changes(before, tick.time_s) {
            let live = !self.state.deleted.contains(&self.instances[index].id.0);
            if live && self.instances[index].vm.program().has_function("_period_") {
                self.run(index, "_period_", &[Value::U32(tag)])?;
            }
        }
        for index in 0..self.instances.len() {
            if self.instances[index].has_tick {
                let id = self.instances[index].id;
                self.bus
                    .post(NUCLEUS, Address::Tabula(id), Message::Tick(tick))?;
                while let Some(env) = self.bus.recv(Address::Tabula(id)) {
                    if let Message::Tick(t) = env.body {
                        self.run(index, "_tick_", &[Value::F64(t.time_s)])?;
                    }
                }
            }
        }
        self.settle()?;
        self.generate(tick.time_s)
    }

    /// Takes the messages waiting for Specus, in order.
    pub fn drain_specus(&mut self) -> Vec<Envelope> {
        std::iter::from_fn(|| self.bus.recv(SPECUS)).collect()
    }

    /// What the Nucleus produced since the last call, as a session records it: the tabula messages
    /// delivered (in delivery order), then the messages for Specus.
    pub fn drain_outputs(&mut self) -> Vec<Envelope> {
        let mut out = self.drain_messages();
        out.extend(self.drain_specus());
        out
    }

    /// Total Carmina instructions executed by every instance so far.
    pub fn instructions_executed(&self) -> u64 {
        self.instances
            .iter()
            .map(|i| i.vm.instructions_executed())
            .sum()
    }

    pub fn instance_count(&self) -> usize {
        self.instances.len()
    }
}

/// The scene-graph messages of a drained batch.
pub fn sg_messages(envelopes: &[Envelope]) -> impl Iterator<Item = &SgMessage> {
    envelopes.iter().filter_map(|e| match &e.body {
        Message::Sg(m) => Some(m),
        _ => None,
    })
}

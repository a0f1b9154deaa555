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

use crate::ali::{self, AliCall, AliFn, HostState, Params};
use crate::cellula::Motion;
use crate::cellula_frame::{CellulaFrame, CellulaTransform};
use crate::detail::Detail;
use crate::error::NucleusError;
use crate::generation::{CostVector, MachineProbe};
use crate::scene_out::Owner;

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
    bindings: Arc<Vec<AliFn>>,
    params: Params,
    cellula_group: NodeId,
    cellula_frame: CellulaFrame,
    /// The instancing transform relative to the parent instance's cellula, and that parent.
    transform: CellulaTransform,
    parent: Option<usize>,
    /// An orbit about the parent cellula's centre (`ALI_CellulaOrbit`), in the parent's frame.
    orbit: Option<Motion>,
    has_tick: bool,
    has_detail: bool,
    /// Defines `_key_` or `_pointer_`: a tunnel endpoint subscribed to input.
    has_input: bool,
}

#[derive(Debug)]
struct Compiled {
    program: Arc<Program>,
    bindings: Arc<Vec<AliFn>>,
}

/// Resolves `#include "ali.h"` and the legion headers `<legion>.h`.
struct Resolver<'a> {
    tabularium: &'a Tabularium,
    ali: &'a str,
}

impl IncludeResolver for Resolver<'_> {
    fn resolve(&self, name: &str, _system: bool, _from: &str) -> Option<(String, String)> {
        if name == "ali.h" {
            return Some(("<nucleus>/ali.h".into(), self.ali.to_string()));
        }
        self.tabularium
            .header(name)
            .map(|h| (format!("<tabularium>/{name}"), h))
    }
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

    /// Compiles (once) the Procedural portion of tabula `serial` and binds its ALI imports.
    fn compiled(&mut self, serial: Serial) -> Result<&Compiled, NucleusError> {
        if !self.programs.contains_key(&serial) {
            let tabula = self
                .tabularium
                .get(serial)
                .ok_or(NucleusError::UnknownSerial(serial))?;
            let name = tabula.qualified_name();
            let (path, source) =
                tabula
                    .procedural
                    .as_ref()
                    .ok_or_else(|| NucleusError::NotProcedural {
                        serial,
                        name: name.clone(),
                    })?;
            let resolver = Resolver {
                tabularium: &self.tabularium,
                ali: &self.ali_header,
            };
            let options = CompileOptions {
                limits: self.limits.vm.clone(),
                resolver: &resolver,
                defines: Vec::new(),
            };
            let program = psaltria::compile(path, source, &options).map_err(|errors| {
                NucleusError::Compile {
                    serial,
                    name: name.clone(),
                    errors,
                }
            })?;
            let bindings =
                ali::bind_imports(program.imports()).map_err(|(function, bad_sig)| {
                    if bad_sig {
                        NucleusError::HostSignature {
                            serial,
                            name: name.clone(),
                            function,
                        }
                    } else {
                        NucleusError::UnknownHostFunction {
                            serial,
                            name: name.clone(),
                            function,
                        }
                    }
                })?;
            self.programs.insert(
                serial,
                Compiled {
                    program: Arc::new(program),
                    bindings: Arc::new(bindings),
                },
            );
        }
        self.programs
            .get(&serial)
            .ok_or(NucleusError::UnknownSerial(serial))
    }

    /// Paints every procedural texture tabula: one whose Carmina code defines `u32 _texture_()`,
    /// which draws on a canvas it creates (`ALI_Canvas*`, nothing else is allowed) and returns it.
    /// The picture becomes the tabula's texture, which `ALI_SgTextureFromTabula` then gives like a
    /// PNG's. Each runs once, in its own sandboxed instance, before the world starts.
    fn paint_textures(&mut self) -> Result<(), NucleusError> {
        let painters: Vec<Serial> = self
            .tabularium
            .legions()
            .iter()
            .flat_map(|l| &l.tabulae)
            .filter(|t| {
                t.procedural
                    .as_ref()
                    .is_some_and(|(_, src)| src.contains("_texture_"))
            })
            .map(|t| t.serial)
            .collect();
        for serial in painters {
            let compiled = self.compiled(serial)?;
            if !compiled.program.has_function("_texture_") {
                continue;
            }
            let (program, bindings) = (compiled.program.clone(), compiled.bindings.clone());
            let name = self
                .tabularium
                .get(serial)
                .map(|t| t.qualified_name())
                .unwrap_or_default();
            let trap = |trap| NucleusError::Trap {
                serial,
                name: name.clone(),
                trap,
            };
            let mut vm = psaltria::Instance::new(program, self.limits.vm.clone()).map_err(trap)?;
            let mut scratch = HostState::new();
            let params = Params::new();
            let mut call = AliCall {
                caller: usize::MAX,
                serial,
                cellula_group: NodeId::ROOT,
                cellula_frame: CellulaFrame::ROOT,
                own_params: &params,
                bindings: &bindings,
                state: &mut scratch,
                tabularium: &self.tabularium,
                painter: true,
            };
            let handle = vm.call(&mut call, "_texture_", &[]).map_err(trap)?;
            let bad = |message: String| NucleusError::Texture {
                serial,
                name: name.clone(),
                message,
            };
            let Value::U32(handle) = handle else {
                return Err(bad(format!(
                    "_texture_ must return the canvas handle as u32, it returned {handle:?}"
                )));
            };
            let texture = scratch
                .canvases
                .get(usize::MAX, handle)
                .map_err(bad)?
                .texture();
            self.state.textures.insert(serial, Arc::new(texture));
        }
        Ok(())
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
        let (parent_group, parent_frame) = match self.instances.get(spawn.parent) {
            Some(p) => (p.cellula_group, p.cellula_frame),
            None => (NodeId::ROOT, CellulaFrame::ROOT),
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
        let offset = parent_frame.vector(spawn.transform.translation);
        self.detail
            .add(parent, (cellula_frame, offset), &name)
            .map_err(|e| NucleusError::Generation {
                serial: spawn.serial,
                name: name.clone(),
                message: e.to_string(),
            })?;
        self.state.instance_ids.push(spawn.instance);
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
            has_tick: program.has_function("_tick_"),
            has_detail: program.has_function("_detail_"),
            has_input: ["_key_", "_pointer_", "_network_", "_file_"]
                .iter()
                .any(|f| program.has_function(f)),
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
                    self.spawn(s)?;
                }
            }
            if self.state.mail.is_empty() {
                break;
            }
            self.deliver_mail()?;
        }
        self.flush()
    }

    /// One round of tabula messages: each queued one through Ermes to its receiver, whose
    /// `_message_(from, kind, value)` runs if it has one.
    fn deliver_mail(&mut self) -> Result<(), NucleusError> {
        for (from, to, kind, value) in std::mem::take(&mut self.state.mail) {
            let Some(index) = self.instances.iter().position(|i| i.id.0 == to) else {
                continue;
            };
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

    /// Runs two-pass generation at time `t` and `_detail_(level)` in every instance whose level
    /// changed (see [`crate::detail`]).
    fn generate(&mut self, t: f64) -> Result<(), NucleusError> {
        if !self.state.orbits.is_empty() {
            // Orbits declared by constructors just run take effect at once.
            self.move_cellulae(t)?;
        }
        let changed =
            self.detail
                .run(t, &mut self.state)
                .map_err(|e| NucleusError::Generation {
                    serial: self.instances.first().map_or(Serial(0), |i| i.serial),
                    name: self
                        .instances
                        .first()
                        .map(|i| i.name.clone())
                        .unwrap_or_default(),
                    message: e.to_string(),
                })?;
        for (index, level) in changed {
            if self.instances[index].has_detail {
                self.run(index, "_detail_", &[Value::I32(level)])?;
            }
        }
        self.settle()
    }

    /// Takes the periods declared since the last time into the cellula tree.
    fn take_periods(&mut self) -> Result<(), NucleusError> {
        for (index, start, tag) in std::mem::take(&mut self.state.periods) {
            let Some(inst) = self.instances.get(index) else {
                continue;
            };
            self.detail
                .add_period(index, start, tag)
                .map_err(|e| NucleusError::Generation {
                    serial: inst.serial,
                    name: inst.name.clone(),
                    message: e.to_string(),
                })?;
        }
        Ok(())
    }

    /// Puts orbiting cellulae where their orbits are at time `t`: takes the orbits declared since the
    /// last time, moves each one's cellula group (an Ermes `SetSgNode` of its transform) and
    /// recomposes the cellula frames below it, all in f64.
    fn move_cellulae(&mut self, t: f64) -> Result<(), NucleusError> {
        for (index, motion) in std::mem::take(&mut self.state.orbits) {
            let Some(inst) = self.instances.get_mut(index) else {
                continue;
            };
            inst.orbit = Some(motion);
            self.orbiting = true;
            self.detail
                .set_motion(index, motion)
                .map_err(|e| NucleusError::Generation {
                    serial: inst.serial,
                    name: inst.name.clone(),
                    message: e.to_string(),
                })?;
        }
        if !self.orbiting {
            return Ok(());
        }
        for index in 0..self.instances.len() {
            let (parent_frame, moved) = {
                let inst = &self.instances[index];
                let parent_frame = inst
                    .parent
                    .map_or(CellulaFrame::ROOT, |p| self.instances[p].cellula_frame);
                (parent_frame, inst.orbit.map(|m| m.position(t).to_array()))
            };
            let inst = &mut self.instances[index];
            if let Some(at) = moved {
                inst.transform.translation = at;
                let group = inst.cellula_group;
                if let Ok(SgNodeDesc::Group { transform }) =
                    self.state.scene.desc_mut(Owner::Nucleus, group)
                {
                    transform.translation = at;
                }
                let _ = self.state.scene.initialize(Owner::Nucleus, group);
            }
            inst.cellula_frame = parent_frame.child(&inst.transform);
            self.detail.set_frame(index, inst.cellula_frame);
        }
        Ok(())
    }

    /// Delivers one period's statistics (time base and Specus) to the Nucleus as an Ermes `Stats`
    /// message; it is read at the next tick and adapts the generation budget.
    pub fn post_stats(&mut self, stats: FrameStats) -> Result<(), NucleusError> {
        self.bus
            .post(SPECUS, NUCLEUS, Message::Stats(Box::new(stats)))?;
        Ok(())
    }

    /// Delivers tunnel input to every tabula that handles it, in creation order, through its Ermes
    /// queue: keys to `_key_(u32 code, u32 pressed)`, the pointer to `_pointer_(f64 x, f64 y,
    /// u32 buttons)`, network data to `_network_(u32 channel, u32 length)`, a file to
    /// `_file_(u32 length, u32 path_length)`; during those two the data (and the path) are read a
    /// byte at a time with `ALI_TunnelByte` (and `ALI_TunnelPathByte`), bounds-checked, so no guest
    /// memory is written by the host. Tabulae without the handler never run.
    pub fn input(&mut self, input: TunnelInput) -> Result<(), NucleusError> {
        let len = |n: usize| {
            u32::try_from(n)
                .map_err(|_| NucleusError::UnsupportedInput("tunnel input larger than 4 GiB"))
        };
        let (function, args) = match &input {
            TunnelInput::Key { code, pressed } => (
                "_key_",
                vec![Value::U32(*code), Value::U32(u32::from(*pressed))],
            ),
            TunnelInput::Pointer { x, y, buttons } => (
                "_pointer_",
                vec![
                    Value::F64(f64::from(*x)),
                    Value::F64(f64::from(*y)),
                    Value::U32(*buttons),
                ],
            ),
            TunnelInput::Network { channel, bytes } => (
                "_network_",
                vec![Value::U32(*channel), Value::U32(len(bytes.len())?)],
            ),
            TunnelInput::File { path, bytes } => (
                "_file_",
                vec![Value::U32(len(bytes.len())?), Value::U32(len(path.len())?)],
            ),
        };
        self.state.tunnel = Some(input.clone());
        let delivered = self.deliver_input(&input, function, &args);
        self.state.tunnel = None;
        delivered?;
        self.settle()
    }

    fn deliver_input(
        &mut self,
        input: &TunnelInput,
        function: &str,
        args: &[Value],
    ) -> Result<(), NucleusError> {
        for index in 0..self.instances.len() {
            if !self.instances[index].has_input {
                continue;
            }
            let id = self.instances[index].id;
            self.bus.post(
                NUCLEUS,
                Address::Tabula(id),
                Message::Input(Box::new(input.clone())),
            )?;
            while let Some(env) = self.bus.recv(Address::Tabula(id)) {
                if matches!(env.body, Message::Input(_))
                    && self.instances[index].vm.program().has_function(function)
                {
                    self.run(index, function, args)?;
                }
            }
        }
        Ok(())
    }

    /// The tabula that owns scene-graph node `node` (`None` for the Nucleus' own nodes, such as
    /// cellula groups, and for unknown nodes).
    pub fn tabula_of(&self, node: NodeId) -> Option<InstanceId> {
        match self.state.scene.owner(node)? {
            Owner::Instance(i) => self.instances.get(i).map(|inst| inst.id),
            Owner::Nucleus => None,
        }
    }

    /// Answers a pick: Specus found `node` under pixel `(x, y)` (or nothing). The owning tabula gets
    /// a `PickReply` through its Ermes queue and, if it defines it, `_pick_(u32 node, u32 x, u32 y)`
    /// runs. Returns the reply (to record) with the tabula it went to.
    pub fn pick_reply(
        &mut self,
        x: u32,
        y: u32,
        node: Option<NodeId>,
    ) -> Result<Message, NucleusError> {
        let tabula = node.and_then(|n| self.tabula_of(n));
        let reply = Message::PickReply { x, y, node, tabula };
        let Some(id) = tabula else {
            return Ok(reply);
        };
        let Some(index) = self.instances.iter().position(|i| i.id == id) else {
            return Ok(reply);
        };
        let wants = self.instances[index].vm.program().has_function("_pick_");
        if !wants {
            return Ok(reply);
        }
        self.bus.post(SPECUS, Address::Tabula(id), reply.clone())?;
        while let Some(env) = self.bus.recv(Address::Tabula(id)) {
            if let Message::PickReply {
                x,
                y,
                node: Some(n),
                ..
            } = env.body
            {
                self.run(
                    index,
                    "_pick_",
                    &[Value::U32(n.0), Value::U32(x), Value::U32(y)],
                )?;
            }
        }
        self.settle()?;
        Ok(reply)
    }

    /// The generation state: budget, scale, levels.
    pub fn detail(&self) -> &Detail {
        &self.detail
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
            if self.instances[index].vm.program().has_function("_period_") {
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

//! Input and picks: tunnel input delivered to the tabulae that handle it, and pick replies to the
//! tabula under the pixel.

use super::*;

impl Nucleus {
    /// Delivers tunnel input to every tabula that handles it, in creation order, through its Ermes
    /// queue: keys to `_key_(u32 code, u32 pressed)`, the pointer to `_pointer_(f64 x, f64 y,
    /// u32 buttons)`, network data to `_network_(u32 channel, u32 length)`, a file to
    /// `_file_(u32 length, u32 path_length)`; during those two the data (and the path) are read a
    /// byte at a time with `ALI_TunnelByte` (and `ALI_TunnelPathByte`), bounds-checked, so no guest
    /// memory is written by the host. Tabulae without the handler never run.
    pub fn input(&mut self, input: TunnelInput) -> Result<(), NucleusError> {
        let (function, args) = input_call(&input)?;
        self.state.tunnel = Some(input.clone());
        let delivered = self.deliver_input(&input, function, &args);
        self.state.tunnel = None;
        delivered?;
        self.settle()
    }

    pub(super) fn deliver_input(
        &mut self,
        input: &TunnelInput,
        function: &str,
        args: &[Value],
    ) -> Result<(), NucleusError> {
        for index in 0..self.instances.len() {
            // Avatars take input from their visitor only (`Nucleus::input_to`).
            if self.instances[index].has_input && !self.in_avatar(index) {
                self.deliver_input_at(index, input, function, args)?;
            }
        }
        Ok(())
    }

    /// Delivers `input` to instance `index` through its Ermes queue.
    pub(super) fn deliver_input_at(
        &mut self,
        index: usize,
        input: &TunnelInput,
        function: &str,
        args: &[Value],
    ) -> Result<(), NucleusError> {
        if !self.instances[index].has_input {
            return Ok(());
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
}

/// The handler tunnel input runs and its arguments: keys `_key_(u32 code, u32 pressed)`, the
/// pointer `_pointer_(f64 x, f64 y, u32 buttons)`, network data `_network_(u32 channel, u32
/// length)`, a file `_file_(u32 length, u32 path_length)`.
pub(super) fn input_call(input: &TunnelInput) -> Result<(&'static str, Vec<Value>), NucleusError> {
    let len = |n: usize| {
        u32::try_from(n)
            .map_err(|_| NucleusError::UnsupportedInput("tunnel input larger than 4 GiB"))
    };
    let (function, args) = match input {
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
    Ok((function, args))
}

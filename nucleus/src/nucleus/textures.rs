//! Texture tabulae painted when the world starts: each `_texture_` run with the ALI canvas.

use super::*;

impl Nucleus {
    /// Paints every procedural texture tabula: one whose Carmina code defines `u32 _texture_()`,
    /// which draws on a canvas it creates (`ALI_Canvas*`, nothing else is allowed) and returns it.
    /// The picture becomes the tabula's texture, which `ALI_SgTextureFromTabula` then gives like a
    /// PNG's. Each runs once, in its own sandboxed instance, before the world starts.
    pub(super) fn paint_textures(&mut self) -> Result<(), NucleusError> {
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
}

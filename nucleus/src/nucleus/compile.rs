//! The compile cache: each tabula's Carmina source compiled once (with `ali.h` and the legion
//! headers resolved), its imports bound to the ALI table.

use super::*;

/// Resolves `#include "ali.h"` and the legion headers `<legion>.h`.
pub(super) struct Resolver<'a> {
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

impl Nucleus {
    /// Compiles (once) the Procedural portion of tabula `serial` and binds its ALI imports.
    pub(super) fn compiled(&mut self, serial: Serial) -> Result<&Compiled, NucleusError> {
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
                std: Default::default(),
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
}

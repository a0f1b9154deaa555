//! [`Instance`]: one running tabula with its own linear memory and persistent globals.

use crate::error::{Trap, TrapKind};
use crate::program::Program;
use crate::vm::exec::{Fault, Machine, Outputs};
use crate::vm::memory::Heap;
use crate::{Host, Limits, Tier, Value};
use std::sync::Arc;

/// A host that provides no functions (for programs without imports).
#[derive(Debug, Default, Clone, Copy)]
pub struct NoHost;

impl crate::Host for NoHost {
    fn call(&mut self, import: usize, _args: &[Value]) -> Result<Value, crate::HostError> {
        Err(crate::HostError(format!(
            "no host function bound for import {import}"
        )))
    }
}

/// A running program: linear memory (globals, memory stack, heap) and counters.
#[derive(Debug)]
pub struct Instance {
    program: Arc<Program>,
    limits: Limits,
    m: Machine,
    total: u64,
    last: u64,
}

/// Maximum text kept by `printf`/`puts`/`putchar` between `take_output` calls.
const MAX_OUTPUT: usize = 1 << 20;

/// Register files kept for reuse (beyond them, a returned file is dropped).
const POOLED_REGISTER_FILES: usize = 64;

thread_local! {
    /// The register files of calls that have returned on this thread, lent to the next call of
    /// any instance. A call's registers live only while it runs, and each call needs a window of
    /// 2^16 slots (512 KiB, so that register operands index it unchecked): one file per instance
    /// made a Nucleus of 40 000 tabula instances hold 20 GiB of registers. Nested calls (a host
    /// function calling into another instance) each take a file of their own.
    static REGISTER_FILES: std::cell::RefCell<Vec<Vec<u64>>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Takes a register file from this thread's pool (or a new one) unless `regs` is one already.
fn borrow_registers(regs: &mut Vec<u64>) {
    if regs.capacity() == 0 {
        *regs = REGISTER_FILES
            .with(|p| p.borrow_mut().pop())
            .unwrap_or_default();
    }
}

/// Gives the register file in `regs` back to this thread's pool.
fn return_registers(regs: &mut Vec<u64>) {
    let regs = std::mem::take(regs);
    if regs.capacity() > 0 {
        REGISTER_FILES.with(|p| {
            let mut pool = p.borrow_mut();
            if pool.len() < POOLED_REGISTER_FILES {
                pool.push(regs);
            }
        });
    }
}

impl Instance {
    /// Creates an instance: allocates memory, copies the data image and runs
    /// global initialisers that did not fold to constants.
    pub fn new(program: Arc<Program>, limits: Limits) -> Result<Instance, Trap> {
        let size = limits.memory_bytes as usize;
        if program.data.len() + 1024 > size {
            return Err(Trap::outside(TrapKind::MemoryExhausted, "<init>"));
        }
        let mut mem = vec![0u8; size];
        mem[..program.data.len()].copy_from_slice(&program.data);
        let stack_base = (program.data.len() as u32).next_multiple_of(16);
        let m = Machine {
            mem,
            regs: Vec::new(),
            frames: Vec::new(),
            jumps: Vec::new(),
            jump_generation: 0,
            stack_base,
            heap: Heap::new(size),
            output: Outputs::default(),
            max_output: MAX_OUTPUT,
            rand: 1,
        };
        if limits.tier == Tier::Compiled {
            // Compiled now (once per program), so that a refusal names itself here.
            program
                .jit
                .get(&program, limits.instructions_per_call != u64::MAX)
                .map_err(|e| Trap::outside(TrapKind::Jit(Box::new(e)), "<jit>"))?;
        }
        let mut inst = Instance {
            program,
            limits,
            m,
            total: 0,
            last: 0,
        };
        if let Some(init) = inst.program.init_func {
            let mut host = crate::instance::NoHost;
            inst.run(&mut host, init, "<init>")?;
        }
        Ok(inst)
    }

    /// The program this instance runs.
    pub fn program(&self) -> &Arc<Program> {
        &self.program
    }

    /// Calls script function `function` with `args` (converted to the parameter types).
    pub fn call(
        &mut self,
        host: &mut dyn Host,
        function: &str,
        args: &[Value],
    ) -> Result<Value, Trap> {
        let Some(&fid) = self.program.by_name.get(function) else {
            return Err(Trap::outside(
                TrapKind::UnknownFunction(function.to_string()),
                function,
            ));
        };
        let Some(fi) = self.program.funcs.get(fid as usize) else {
            return Err(Trap::outside(
                TrapKind::UnknownFunction(function.to_string()),
                function,
            ));
        };
        if fi.params.len() != args.len() {
            return Err(Trap::outside(
                TrapKind::BadArguments(format!(
                    "`{function}` takes {} argument(s), {} given",
                    fi.params.len(),
                    args.len()
                )),
                function,
            ));
        }
        if let Some(v) = args.iter().find(|v| matches!(v, Value::Void)) {
            return Err(Trap::outside(
                TrapKind::BadArguments(format!("argument {v} is void")),
                function,
            ));
        }
        let need = fi.nregs as usize + 1;
        borrow_registers(&mut self.m.regs);
        if self.m.regs.len() < need {
            self.m.regs.resize(need, 0);
        }
        // The entry function's registers start at zero, whoever used the file before.
        self.m.regs[..need].fill(0);
        for (k, (p, v)) in fi.params.iter().zip(args).enumerate() {
            self.m.regs[k] = p.encode(v);
        }
        let ret = fi.ret;
        let bits = self.run(host, fid, function)?;
        Ok(ret.decode(bits))
    }

    fn run(&mut self, host: &mut dyn Host, fid: u32, name: &str) -> Result<u64, Trap> {
        let limit = self.limits.instructions_per_call;
        let mut fuel = limit;
        let prog = Arc::clone(&self.program);
        borrow_registers(&mut self.m.regs);
        let depth = self.limits.max_call_depth;
        let r = match self.limits.tier {
            Tier::Interpreter => self.m.run(&prog, host, fid, &mut fuel, depth),
            Tier::Compiled => match prog.jit.get(&prog, limit != u64::MAX) {
                Ok(code) => code.run(&mut self.m, &prog, host, fid, &mut fuel, depth),
                Err(e) => Err(Fault {
                    kind: TrapKind::Jit(Box::new(e)),
                    pc: 0,
                    func: fid,
                }),
            },
        };
        let used = limit - fuel;
        self.last = used;
        self.total = self.total.saturating_add(used);
        self.m.frames.clear();
        return_registers(&mut self.m.regs);
        r.map_err(|f| self.trap(f, name, limit))
    }

    fn trap(&self, f: Fault, name: &str, limit: u64) -> Trap {
        let p = &self.program;
        let kind = match f.kind {
            TrapKind::InstructionBudget { .. } => TrapKind::InstructionBudget { limit },
            TrapKind::UnknownFunction(_) => TrapKind::UnknownFunction(name.to_string()),
            k => k,
        };
        let pos = p.pos.get(f.pc as usize).copied().unwrap_or_default();
        let function = p
            .funcs
            .get(f.func as usize)
            .map(|fi| fi.name.clone())
            .unwrap_or_else(|| name.to_string());
        Trap {
            kind,
            function,
            file: p.files.get(pos.file as usize).cloned().unwrap_or_default(),
            line: pos.line,
            col: pos.col,
        }
    }

    /// Total IR instructions executed since creation (deterministic).
    pub fn instructions_executed(&self) -> u64 {
        self.total
    }

    /// IR instructions executed by the last `call`.
    pub fn last_call_instructions(&self) -> u64 {
        self.last
    }

    /// Takes the text written by `printf`/`puts`/`putchar` so far (and to `stdout`).
    pub fn take_output(&mut self) -> String {
        std::mem::take(&mut self.m.output.out)
    }

    /// Takes the text written to `stderr` so far.
    pub fn take_error_output(&mut self) -> String {
        std::mem::take(&mut self.m.output.err)
    }

    /// Read-only view of the instance's linear memory.
    pub fn memory(&self) -> &[u8] {
        &self.m.mem
    }

    /// Copies `bytes` into a new block of the instance's heap, as the program's own `malloc` would
    /// give it (freeable by the program); its address, or `None` when the heap is full.
    pub fn alloc_bytes(&mut self, bytes: &[u8]) -> Option<u64> {
        let p = self
            .m
            .heap
            .malloc(&mut self.m.mem, self.m.stack_base, bytes.len() as u64);
        if p == 0 {
            return None;
        }
        let i = usize::try_from(p).ok()?;
        self.m
            .mem
            .get_mut(i..i + bytes.len())?
            .copy_from_slice(bytes);
        Some(p)
    }

    /// `argv` of C's `main(int argc, char **argv)` in the instance's heap: each string
    /// NUL-terminated, then the array of their addresses ending with a null pointer; returns the
    /// array's address, or `None` when the heap is full.
    pub fn alloc_argv(&mut self, args: &[&str]) -> Option<u64> {
        let mut table = Vec::with_capacity(8 * (args.len() + 1));
        for a in args {
            let mut z = a.as_bytes().to_vec();
            z.push(0);
            table.extend_from_slice(&self.alloc_bytes(&z)?.to_le_bytes());
        }
        table.extend_from_slice(&0u64.to_le_bytes());
        self.alloc_bytes(&table)
    }

    /// Reads a NUL-terminated string from instance memory (e.g. a `const char*` import argument).
    pub fn read_c_string(&self, addr: u64) -> Option<String> {
        // Hosts read anything inside the sandbox: no liveness rules, only the memory's bounds.
        let tail = self.m.mem.get(usize::try_from(addr).ok()?..)?;
        let n = tail.iter().position(|&b| b == 0)?;
        (addr >= u64::from(crate::front::check::NULL_GUARD))
            .then(|| &tail[..n])
            .map(|b| String::from_utf8_lossy(b).into_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CompileOptions, compile};

    #[test]
    fn instances_hold_no_registers_between_calls_and_keep_their_own_state() {
        // A counter per instance and a function with many locals: 2 000 instances called in turn
        // share the thread's pooled register files, yet each keeps its globals and its arguments.
        let src =
            "int n; int step(int k) { int a = k + 1, b = a * 2, c = b - k; n = n + c; return n; }";
        let p = Arc::new(compile("t.c", src, &CompileOptions::default()).expect("compiles"));
        let mut all: Vec<Instance> = (0..2000)
            .map(|_| Instance::new(Arc::clone(&p), Limits::default()).expect("instance"))
            .collect();
        for round in 1..=3i32 {
            for (k, inst) in all.iter_mut().enumerate() {
                let k = k as i32;
                let got = inst
                    .call(&mut NoHost, "step", &[Value::I32(k)])
                    .expect("runs");
                // c = 2(k + 1) - k = k + 2 per call.
                assert_eq!(got, Value::I32(round * (k + 2)));
                assert_eq!(inst.m.regs.capacity(), 0, "an instance kept its registers");
            }
        }
        let pooled = REGISTER_FILES.with(|p| p.borrow().len());
        assert!((1..=POOLED_REGISTER_FILES).contains(&pooled), "{pooled}");
    }
}

//! Calls and exits of the translated code: entering a callee's frame (the memory stack and the
//! native recursion checked), direct and indirect calls with the fuel passed in registers, returns,
//! and the exit blocks every function shares (a trap, a status passed on from a callee, the landing
//! of an unwinding `longjmp`), and `setjmp`/`longjmp` themselves.

use super::*;

impl FnTranslator<'_> {
    /// The exit blocks: a trap (the fuel saved), a status passed on from a callee, and the
    /// landing of an unwinding `longjmp`.
    pub(super) fn finish_exits(&mut self) -> Result<(), JitError> {
        self.b.switch_to_block(self.trap_exit);
        self.store_fuel();
        let st = self.b.ins().iconst(I32, i64::from(STATUS_TRAP));
        self.leave(st);

        self.b.switch_to_block(self.propagate);
        let st = self.b.block_params(self.propagate)[0];
        self.leave(st);

        self.b.switch_to_block(self.unwind);
        let st = self.b.block_params(self.unwind)[0];
        if !self.has_setjmp {
            self.leave(st);
            return Ok(());
        }
        let is_lj = self
            .b
            .ins()
            .icmp_imm_u(IntCC::Equal, st, i64::from(STATUS_LONGJMP));
        let try_land = self.b.create_block();
        self.b
            .ins()
            .brif(is_lj, try_land, &[], self.propagate, &[st.into()]);
        self.b.switch_to_block(try_land);
        let call = self
            .b
            .ins()
            .call(self.helpers.land, &[self.ctx, self.depth]);
        let r = self.b.inst_results(call)[0];
        let ours = self.b.ins().icmp_imm_s(IntCC::NotEqual, r, -1);
        let dispatch = self.b.create_block();
        self.b
            .ins()
            .brif(ours, dispatch, &[], self.propagate, &[st.into()]);
        self.b.switch_to_block(dispatch);
        self.load_fuel();
        self.load_heap();
        let pcv = self.b.ins().ireduce(I32, r);
        let value = self.b.ins().ushr_imm_u(r, 32);
        for (next, dst) in self.landings.clone() {
            let here = self.b.ins().icmp_imm_u(IntCC::Equal, pcv, i64::from(next));
            let land = self.b.create_block();
            let other = self.b.create_block();
            self.b.ins().brif(here, land, &[], other, &[]);
            self.b.switch_to_block(land);
            self.set(dst, value);
            self.jump_to(next)?;
            self.b.switch_to_block(other);
        }
        let z = self.k64(0);
        self.call_trap(u32::MAX, 0, z, z);
        Ok(())
    }

    /// After a call: a status other than [`STATUS_OK`] leaves (or lands a `longjmp`).
    pub(super) fn after_call(&mut self, st: Value) {
        let cont = self.b.create_block();
        self.b.ins().brif(st, self.unwind, &[st.into()], cont, &[]);
        self.b.switch_to_block(cont);
    }

    /// The checks of a call's frame: call depth, the native stack, the memory stack. Yields
    /// the callee's stack pointer and depth.
    /// The checks of a call's entry (call depth, native stack, memory stack for the callee's
    /// frame); `no_frame`: the callee is known to take no stack memory, so its frame cannot
    /// overflow (the stack pointer stays below the heap while code runs).
    pub(super) fn enter(&mut self, frame_size: Value, no_frame: bool, pc: u32) -> (Value, Value) {
        let d1 = self.b.ins().iadd_imm_s(self.depth, 1);
        let max = self.b.ins().load(
            I32,
            trusted().with_readonly(),
            self.ctx,
            off(std::mem::offset_of!(JitCtx, max_depth)),
        );
        let ok = self.b.ins().icmp(IntCC::UnsignedLessThan, d1, max);
        self.trap_if_not(ok, code::CALL_DEPTH, pc);
        let native = self.b.ins().get_stack_pointer(I64);
        let limit = self.b.ins().load(
            I64,
            trusted().with_readonly(),
            self.ctx,
            off(std::mem::offset_of!(JitCtx, stack_limit)),
        );
        let ok = self
            .b
            .ins()
            .icmp(IntCC::UnsignedGreaterThanOrEqual, native, limit);
        self.trap_if_not(ok, code::NATIVE_STACK, pc);
        let nsp = self.b.ins().iadd(self.sp, frame_size);
        if no_frame {
            return (nsp, d1);
        }
        let low_at = self.b.ins().load(
            I64,
            trusted().with_readonly(),
            self.ctx,
            off(std::mem::offset_of!(JitCtx, heap_low)),
        );
        let low = self.b.ins().uload32(trusted(), low_at, 0);
        let ok = self.b.ins().icmp(IntCC::UnsignedLessThanOrEqual, nsp, low);
        self.trap_if_not(ok, code::MEMORY, pc);
        (nsp, d1)
    }

    pub(super) fn call(
        &mut self,
        callee: Option<u32>,
        fptr: R,
        base: R,
        pc: u32,
    ) -> Result<(), JitError> {
        let prog = self.prog;
        let mut no_frame = false;
        let (frame, nargs, void, slot) = match callee {
            Some(f) => {
                let fi = prog
                    .funcs
                    .get(f as usize)
                    .ok_or_else(|| self.error(pc, "a call of no function"))?;
                let fs = self.k64(i64::from(fi.frame_size));
                no_frame = fi.frame_size == 0;
                (fs, fi.params.len(), fi.ret == Scalar::Void, None)
            }
            None => {
                // Through a pointer: function index + 1, never the initialiser.
                let v = self.get(fptr);
                let i = self.b.ins().iadd_imm_s(v, -1);
                let n = prog.funcs.len() as i64;
                let mut ok = self.b.ins().icmp_imm_u(IntCC::UnsignedLessThan, i, n);
                if let Some(init) = prog.init_func {
                    let not_init = self.b.ins().icmp_imm_u(IntCC::NotEqual, i, i64::from(init));
                    ok = self.b.ins().band(ok, not_init);
                }
                self.trap_if_not(ok, code::BAD_FN, pc);
                let table = self.b.ins().load(
                    I64,
                    trusted().with_readonly(),
                    self.ctx,
                    off(std::mem::offset_of!(JitCtx, funcs)),
                );
                let at = self.b.ins().imul_imm_s(i, 16);
                let at = self.b.ins().iadd(table, at);
                let fs = self.b.ins().load(I64, trusted().with_readonly(), at, 8);
                // The callee is unknown: every register from the base may be an argument.
                let nregs = prog.funcs.get(self.fid as usize).map_or(0, |f| f.nregs);
                let n = (nregs as usize).saturating_sub(usize::from(base));
                (fs, n, false, Some(at))
            }
        };
        for k in 0..nargs {
            self.store_reg(base + k as R);
        }
        let (nsp, d1) = self.enter(frame, no_frame, pc);
        let w = self.slot(base);
        let mut args = vec![self.ctx, w, self.sp, nsp, d1];
        if self.metered {
            args.push(self.b.use_var(self.fuel));
        }
        let inst = match callee {
            Some(f) => {
                let r = *self
                    .callees
                    .get(&f)
                    .ok_or_else(|| self.error(pc, "a call of no function"))?;
                self.b.ins().call(r, &args)
            }
            None => {
                let at = slot.ok_or_else(|| self.error(pc, "function table"))?;
                let code_ptr = self.b.ins().load(I64, trusted().with_readonly(), at, 0);
                self.b.ins().call_indirect(self.fn_sig, code_ptr, &args)
            }
        };
        let results = self.b.inst_results(inst).to_vec();
        self.after_call(results[0]);
        if let Some(&f) = results.get(1) {
            self.b.def_var(self.fuel, f);
        }
        self.load_heap();
        if !void {
            self.load_reg(base);
        }
        Ok(())
    }

    /// Returns `x`: the result written to the window, the setjmp points of this activation dropped.
    pub(super) fn ret(&mut self, x: Value) {
        if self.has_setjmp {
            self.b
                .ins()
                .call(self.helpers.drop_points, &[self.ctx, self.depth]);
        }
        self.b.ins().store(trusted(), x, self.win, 0);
        let st = self.b.ins().iconst(I32, i64::from(STATUS_OK));
        self.leave(st);
    }

    /// Returns status `st` (metered: with the fuel left, which counts when `st` is OK).
    pub(super) fn leave(&mut self, st: Value) {
        if self.metered {
            let f = self.b.use_var(self.fuel);
            self.b.ins().return_(&[st, f]);
        } else {
            self.b.ins().return_(&[st]);
        }
    }

    /// `setjmp(env)`: the helper records the frame and where to land; 0 now, the value
    /// `longjmp` passes when it lands at `pc + 1`.
    pub(super) fn setjmp(&mut self, b: R, pc: u32) -> Result<(), JitError> {
        let env = self.get(b);
        let fp32 = self.b.ins().ireduce(I32, self.fp);
        let sp32 = self.b.ins().ireduce(I32, self.sp);
        let next = self.b.ins().iconst(I32, i64::from(pc + 1));
        let dst = self.b.ins().iconst(I32, i64::from(b));
        let p = self.b.ins().iconst(I32, i64::from(pc));
        let call = self.b.ins().call(
            self.helpers.setjmp,
            &[self.ctx, env, self.depth, fp32, sp32, next, dst, p],
        );
        let st = self.b.inst_results(call)[0];
        self.check_status(st);
        let z = self.k64(0);
        self.set(b, z);
        self.landings.push((pc + 1, b));
        self.jump_to(pc + 1)
    }

    /// `longjmp(env, value)`: the helper checks the buffer; the status unwinds to its landing.
    pub(super) fn longjmp(&mut self, b: R, pc: u32) {
        let env = self.get(b);
        let value = self.get32(b + 1);
        let sp32 = self.b.ins().ireduce(I32, self.sp);
        let p = self.b.ins().iconst(I32, i64::from(pc));
        self.store_fuel();
        let call = self
            .b
            .ins()
            .call(self.helpers.longjmp, &[self.ctx, env, value, sp32, p]);
        let st = self.b.inst_results(call)[0];
        self.b.ins().jump(self.unwind, &[st.into()]);
    }
}

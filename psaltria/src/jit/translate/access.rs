//! Memory accesses of the translated code: effective addresses (base + offset, a subscript of a
//! local array, a subscript through a pointer) and the check each needs, made inline in the
//! common case as the interpreter makes it (below the stack pointer, a live heap granule) and in
//! a helper otherwise.

use super::*;

impl FnTranslator<'_> {
    /// `ok`, and the access aligned where that is checked.
    fn and_aligned(&mut self, ok: Value, aligned: Option<Value>) -> Value {
        match aligned {
            Some(a) => self.b.ins().band(ok, a),
            None => ok,
        }
    }

    /// Effective address: base register (or the frame pointer, or 0) plus offset.
    pub(super) fn ea(&mut self, a: R, o: i32) -> Value {
        let base = if a < FPREG {
            self.get(a)
        } else if a == FPREG {
            self.fp
        } else {
            debug_assert_eq!(a, NOREG);
            return self.k64(i64::from(o));
        };
        self.b.ins().iadd_imm_s(base, i64::from(o))
    }

    /// Checks an aligned `n`-byte access at `e` (the interpreter's rules) and yields the
    /// native address. Inline: below the stack pointer (globals and live frames: above the null
    /// guard, aligned), or a live heap granule (the shadow map, as `Heap::check_high`); anything
    /// else goes to the helper, which finds the fault the interpreter reports. `heap_first`
    /// tries the heap before the stack. (Trying the heap first for every access through a
    /// pointer register made nbody, whose `b->x` are globals, 1.5x dearer in instructions; for
    /// pointer subscripts only, it makes sieve 13 % cheaper and nbody no dearer.)
    pub(super) fn at(&mut self, e: Value, n: u32, pc: u32, heap_first: bool) -> Value {
        let aligned = if n > 1 {
            let al = self.b.ins().band_imm_u(e, i64::from(n - 1));
            Some(self.b.ins().icmp_imm_u(IntCC::Equal, al, 0))
        } else {
            None
        };
        let cont = self.b.create_block();
        let stack = self.b.create_block();
        let heap = self.b.create_block();
        let granule = self.b.create_block();
        let slow = self.b.create_block();
        self.b.set_cold_block(slow);
        let (first, after_stack, after_heap) = if heap_first {
            (heap, slow, stack)
        } else {
            (stack, heap, slow)
        };
        self.b.ins().jump(first, &[]);

        self.b.switch_to_block(stack);
        let t = self.b.ins().iadd_imm_s(e, -i64::from(NULL_GUARD));
        let lim = self.b.ins().iadd_imm_s(self.sp, -i64::from(NULL_GUARD));
        let ok = self.b.ins().icmp(IntCC::UnsignedLessThan, t, lim);
        let ok = self.and_aligned(ok, aligned);
        self.b.ins().brif(ok, cont, &[], after_stack, &[]);

        // Granule `idx` counts down from the end of memory; the shadow covers the heap's.
        self.b.switch_to_block(heap);
        let k = self.b.use_var(self.granule_top);
        let g = self.b.use_var(self.granules);
        let eg = self.b.ins().ushr_imm_u(e, 3);
        let idx = self.b.ins().isub(k, eg);
        let ok = self.b.ins().icmp(IntCC::UnsignedLessThan, idx, g);
        let ok = self.and_aligned(ok, aligned);
        self.b.ins().brif(ok, granule, &[], after_heap, &[]);
        self.b.switch_to_block(granule);
        let shadow = self.b.use_var(self.shadow);
        let at = self.b.ins().iadd(shadow, idx);
        let s = self.b.ins().uload8(I64, trusted(), at, 0);
        let live = self.b.ins().band_imm_u(s, 0x0f);
        let start = self.b.ins().band_imm_u(e, 7);
        let end = self.b.ins().iadd_imm_u(start, i64::from(n));
        let ok = self.b.ins().icmp(IntCC::UnsignedLessThanOrEqual, end, live);
        self.b.ins().brif(ok, cont, &[], after_heap, &[]);

        self.b.switch_to_block(slow);
        let nn = self.b.ins().iconst(I32, i64::from(n));
        let sp32 = self.b.ins().ireduce(I32, self.sp);
        let p = self.b.ins().iconst(I32, i64::from(pc));
        let call = self
            .b
            .ins()
            .call(self.helpers.mem_check, &[self.ctx, e, nn, sp32, p]);
        let st = self.b.inst_results(call)[0];
        self.b.ins().brif(st, self.trap_exit, &[], cont, &[]);
        self.b.switch_to_block(cont);
        self.b.ins().iadd(self.mem, e)
    }

    /// Whether an access at base `a` + `o` of `n` bytes needs no check: a global (absolute,
    /// inside the data image) or a local of this frame, aligned. Both lie below the stack
    /// pointer and above the null guard whatever the call.
    pub(super) fn statically_valid(&self, a: R, o: i32, n: u32) -> bool {
        let Ok(o) = u32::try_from(o) else {
            return false;
        };
        let fits =
            |limit: u32| o.is_multiple_of(n) && o.checked_add(n).is_some_and(|end| end <= limit);
        match a {
            NOREG => o >= NULL_GUARD && fits(self.prog.data.len() as u32),
            FPREG => fits(
                self.prog
                    .funcs
                    .get(self.fid as usize)
                    .map_or(0, |f| f.frame_size),
            ),
            _ => false,
        }
    }

    pub(super) fn load(&mut self, d: R, e: Value, n: u32, signed: bool, pc: u32, check: Check) {
        let p = match check {
            Check::None => self.b.ins().iadd(self.mem, e),
            Check::StackFirst => self.at(e, n, pc, false),
            Check::HeapFirst => self.at(e, n, pc, true),
        };
        let f = trusted();
        let x = match (n, signed) {
            (1, true) => {
                let v = self.b.ins().sload8(I32, f, p, 0);
                self.b.ins().uextend(I64, v)
            }
            (1, false) => self.b.ins().uload8(I64, f, p, 0),
            (2, true) => {
                let v = self.b.ins().sload16(I32, f, p, 0);
                self.b.ins().uextend(I64, v)
            }
            (2, false) => self.b.ins().uload16(I64, f, p, 0),
            (4, _) => self.b.ins().uload32(f, p, 0),
            _ if self.is_f64(d) => {
                let x = self.b.ins().load(F64, f, p, 0);
                self.setf64(d, x);
                return;
            }
            _ => self.b.ins().load(I64, f, p, 0),
        };
        self.set(d, x);
    }

    pub(super) fn store(&mut self, v: R, e: Value, n: u32, pc: u32, check: Check) {
        let p = match check {
            Check::None => self.b.ins().iadd(self.mem, e),
            Check::StackFirst => self.at(e, n, pc, false),
            Check::HeapFirst => self.at(e, n, pc, true),
        };
        let f = trusted();
        if n == 8 {
            let x = self.raw(v);
            self.b.ins().store(f, x, p, 0);
            return;
        }
        let x = self.get(v);
        match n {
            1 => self.b.ins().istore8(f, x, p, 0),
            2 => self.b.ins().istore16(f, x, p, 0),
            4 => self.b.ins().istore32(f, x, p, 0),
            _ => self.b.ins().store(f, x, p, 0),
        };
    }

    /// The sign-extended `int` index in register `i`.
    pub(super) fn index(&mut self, i: R) -> Value {
        let x = self.get32(i);
        self.b.ins().sextend(I64, x)
    }

    /// Subscript with its check: the effective address of element `i` of `len`.
    pub(super) fn idx_ea(&mut self, i: R, b: R, len: u32, o: i32, n: u32, pc: u32) -> Value {
        let ix = self.index(i);
        let ok = self
            .b
            .ins()
            .icmp_imm_u(IntCC::UnsignedLessThan, ix, i64::from(len));
        let l = self.k64(i64::from(len));
        self.trap_unless(ok, code::INDEX, pc, ix, l);
        let base = self.ea(b, o);
        let scaled = self.b.ins().imul_imm_s(ix, i64::from(n));
        self.b.ins().iadd(base, scaled)
    }

    pub(super) fn ptr_ea(&mut self, i: R, b: R, o: i32, n: u32) -> Value {
        let ix = self.index(i);
        let base = self.ea(b, o);
        let scaled = self.b.ins().imul_imm_s(ix, i64::from(n));
        self.b.ins().iadd(base, scaled)
    }

    /// The check an access through base `a` needs.
    pub(super) fn check_for(&self, a: R, o: i32, n: u32) -> Check {
        if self.statically_valid(a, o, n) {
            Check::None
        } else {
            Check::StackFirst
        }
    }

    pub(super) fn load_ea(&mut self, d: R, a: R, o: i32, n: u32, signed: bool, pc: u32) {
        let c = self.check_for(a, o, n);
        let e = self.ea(a, o);
        self.load(d, e, n, signed, pc, c);
    }

    pub(super) fn store_ea(&mut self, v: R, a: R, o: i32, n: u32, pc: u32) {
        let c = self.check_for(a, o, n);
        let e = self.ea(a, o);
        self.store(v, e, n, pc, c);
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn load_idx(
        &mut self,
        d: R,
        i: R,
        b: R,
        len: u32,
        o: i32,
        n: u32,
        signed: bool,
        pc: u32,
    ) {
        let c = self.indexed_check(b, len, o, n);
        let e = self.idx_ea(i, b, len, o, n, pc);
        self.load(d, e, n, signed, pc, c);
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn store_idx(&mut self, v: R, i: R, b: R, len: u32, o: i32, n: u32, pc: u32) {
        let c = self.indexed_check(b, len, o, n);
        let e = self.idx_ea(i, b, len, o, n, pc);
        self.store(v, e, n, pc, c);
    }

    /// A checked subscript of a global or local array needs no access check when the whole
    /// array lies inside the data image or the frame.
    pub(super) fn indexed_check(&self, b: R, len: u32, o: i32, n: u32) -> Check {
        let whole = len
            .checked_mul(n)
            .and_then(|bytes| i32::try_from(bytes).ok())
            .and_then(|bytes| o.checked_add(bytes - n as i32));
        match whole {
            Some(last)
                if len > 0
                    && self.statically_valid(b, o, n)
                    && self.statically_valid(b, last, n) =>
            {
                Check::None
            }
            _ => Check::StackFirst,
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn load_ptr(&mut self, d: R, i: R, b: R, o: i32, n: u32, signed: bool, pc: u32) {
        let e = self.ptr_ea(i, b, o, n);
        let c = if b < FPREG {
            Check::HeapFirst
        } else {
            Check::StackFirst
        };
        self.load(d, e, n, signed, pc, c);
    }

    pub(super) fn store_ptr(&mut self, v: R, i: R, b: R, o: i32, n: u32, pc: u32) {
        let e = self.ptr_ea(i, b, o, n);
        let c = if b < FPREG {
            Check::HeapFirst
        } else {
            Check::StackFirst
        };
        self.store(v, e, n, pc, c);
    }
}

/// Whether `ins` is a scalar load or store (checked as `at` checks).
pub(super) fn is_access(ins: &Instr) -> bool {
    use Instr as I;
    matches!(
        ins,
        I::Load8S(..)
            | I::Load8U(..)
            | I::Load16S(..)
            | I::Load16U(..)
            | I::Load32(..)
            | I::Load64(..)
            | I::Store8(..)
            | I::Store16(..)
            | I::Store32(..)
            | I::Store64(..)
            | I::LdIdx8S(..)
            | I::LdIdx8U(..)
            | I::LdIdx16S(..)
            | I::LdIdx16U(..)
            | I::LdIdx32(..)
            | I::LdIdx64(..)
            | I::StIdx8(..)
            | I::StIdx16(..)
            | I::StIdx32(..)
            | I::StIdx64(..)
            | I::LdPtr8S(..)
            | I::LdPtr8U(..)
            | I::LdPtr16S(..)
            | I::LdPtr16U(..)
            | I::LdPtr32(..)
            | I::LdPtr64(..)
            | I::StPtr8(..)
            | I::StPtr16(..)
            | I::StPtr32(..)
            | I::StPtr64(..)
    )
}

/// The check an access needs.
#[derive(Clone, Copy)]
pub(super) enum Check {
    /// None: it is valid whatever the call (a global, a local of the frame).
    None,
    /// Below the stack pointer first, then the heap.
    StackFirst,
    /// The heap first, then below the stack pointer: a subscript through a pointer (`p[i]`),
    /// which mostly walks a `malloc`ed buffer.
    HeapFirst,
}

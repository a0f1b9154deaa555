//! Integer arithmetic of the translated code: the binary operations in 32 and 64 bits, and
//! division and remainder with the interpreter's traps (by zero, and the one quotient that
//! overflows).

use super::*;

impl FnTranslator<'_> {
    /// `x op y` in the values' own width.
    fn bin(&mut self, x: Value, y: Value, op: Op) -> Value {
        let i = self.b.ins();
        match op {
            Op::Add => i.iadd(x, y),
            Op::Sub => i.isub(x, y),
            Op::Mul => i.imul(x, y),
            Op::And => i.band(x, y),
            Op::Or => i.bor(x, y),
            Op::Xor => i.bxor(x, y),
            Op::Shl => i.ishl(x, y),
            Op::ShrS => i.sshr(x, y),
            Op::ShrU => i.ushr(x, y),
        }
    }
    pub(super) fn bin32(&mut self, d: R, x: Value, y: Value, op: Op) {
        let r = self.bin(x, y, op);
        self.set32(d, r);
    }
    pub(super) fn bin32r(&mut self, d: R, a: R, b: R, op: Op) {
        let (x, y) = (self.get32(a), self.get32(b));
        self.bin32(d, x, y, op);
    }
    pub(super) fn bin32k(&mut self, d: R, a: R, k: i32, op: Op) {
        let x = self.get32(a);
        let y = self.k32(k);
        self.bin32(d, x, y, op);
    }
    pub(super) fn bin64(&mut self, d: R, x: Value, y: Value, op: Op) {
        let r = self.bin(x, y, op);
        self.set(d, r);
    }
    pub(super) fn bin64r(&mut self, d: R, a: R, b: R, op: Op) {
        let (x, y) = (self.get(a), self.get(b));
        self.bin64(d, x, y, op);
    }
    pub(super) fn bin64k(&mut self, d: R, a: R, k: i32, op: Op) {
        let x = self.get(a);
        let y = self.k64(i64::from(k));
        self.bin64(d, x, y, op);
    }

    /// Integer division or remainder with the interpreter's traps: by zero, and the one
    /// quotient that overflows (signed).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn divide(
        &mut self,
        d: R,
        x: Value,
        y: Value,
        ty: types::Type,
        signed: bool,
        rem: bool,
        pc: u32,
    ) {
        let nz = self.b.ins().icmp_imm_u(IntCC::NotEqual, y, 0);
        self.trap_if_not(nz, code::DIV_ZERO, pc);
        if signed {
            let min = if ty == I32 {
                i64::from(i32::MIN)
            } else {
                i64::MIN
            };
            let is_min = self.b.ins().icmp_imm_s(IntCC::Equal, x, min);
            let is_m1 = self.b.ins().icmp_imm_s(IntCC::Equal, y, -1);
            let both = self.b.ins().band(is_min, is_m1);
            let ok = self.b.ins().bxor_imm_u(both, 1);
            self.trap_if_not(ok, code::OVERFLOW, pc);
        }
        let r = self.div_op(x, y, signed, rem);
        if ty == I32 {
            self.set32(d, r);
        } else {
            self.set(d, r);
        }
    }
    /// Division or remainder of an `int` by a constant: `checked_div`/`checked_rem` as the
    /// interpreter does (`None`, a division by zero, for k = 0 and for `INT_MIN / -1`).
    pub(super) fn divide_k(&mut self, d: R, a: R, k: i32, signed: bool, rem: bool, pc: u32) {
        let x = self.get32(a);
        if k == 0 {
            let z = self.k64(0);
            self.call_trap(code::DIV_ZERO, pc, z, z);
            let dead = self.b.create_block();
            self.b.switch_to_block(dead);
            return;
        }
        if signed && k == -1 {
            let ok = self
                .b
                .ins()
                .icmp_imm_s(IntCC::NotEqual, x, i64::from(i32::MIN));
            self.trap_if_not(ok, code::DIV_ZERO, pc);
        }
        let y = self.k32(k);
        let r = self.div_op(x, y, signed, rem);
        self.set32(d, r);
    }

    /// The quotient or remainder, signed or not, with no check (the callers trap first).
    fn div_op(&mut self, x: Value, y: Value, signed: bool, rem: bool) -> Value {
        let i = self.b.ins();
        match (signed, rem) {
            (true, false) => i.sdiv(x, y),
            (true, true) => i.srem(x, y),
            (false, false) => i.udiv(x, y),
            (false, true) => i.urem(x, y),
        }
    }
}

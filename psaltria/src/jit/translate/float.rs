//! Floating-point instructions of the translated code: arithmetic, compares, conversions to and
//! from integers (C's, saturating where C leaves them undefined, as the interpreter does), and the
//! anchoring of dear values Cranelift would otherwise sink into loops.

use super::*;

impl FnTranslator<'_> {
    /// Translates floating-point instruction `ins` (`instr` names those it hands over; others are
    /// ignored here).
    pub(super) fn float(&mut self, ins: Instr, pc: u32) {
        use Instr as I;
        match ins {
            I::AddF32(d, a, b) | I::SubF32(d, a, b) | I::MulF32(d, a, b) | I::DivF32(d, a, b) => {
                let (x, y) = (self.getf32(a), self.getf32(b));
                let i = self.b.ins();
                let r = match ins {
                    I::AddF32(..) => i.fadd(x, y),
                    I::SubF32(..) => i.fsub(x, y),
                    I::MulF32(..) => i.fmul(x, y),
                    _ => i.fdiv(x, y),
                };
                if matches!(ins, I::DivF32(..)) {
                    self.anchor(r, pc);
                }
                self.setf32(d, r);
            }
            I::AddF64(d, a, b) | I::SubF64(d, a, b) | I::MulF64(d, a, b) | I::DivF64(d, a, b) => {
                let (x, y) = (self.getf64(a), self.getf64(b));
                let i = self.b.ins();
                let r = match ins {
                    I::AddF64(..) => i.fadd(x, y),
                    I::SubF64(..) => i.fsub(x, y),
                    I::MulF64(..) => i.fmul(x, y),
                    _ => i.fdiv(x, y),
                };
                if matches!(ins, I::DivF64(..)) {
                    self.anchor(r, pc);
                }
                self.setf64(d, r);
            }
            I::NegF32(d, a) => {
                let x = self.getf32(a);
                let r = self.b.ins().fneg(x);
                self.setf32(d, r);
            }
            I::NegF64(d, a) => {
                let x = self.getf64(a);
                let r = self.b.ins().fneg(x);
                self.setf64(d, r);
            }
            I::SqrtF64(d, a) => {
                let x = self.getf64(a);
                let r = self.b.ins().sqrt(x);
                self.anchor(r, pc);
                self.setf64(d, r);
            }
            I::CmpF32(c, d, a, b) => {
                let (x, y) = (self.getf32(a), self.getf32(b));
                let r = self.b.ins().fcmp(float_cc(c), x, y);
                self.set_bool(d, r);
            }
            I::CmpF64(c, d, a, b) => {
                let (x, y) = (self.getf64(a), self.getf64(b));
                let r = self.b.ins().fcmp(float_cc(c), x, y);
                self.set_bool(d, r);
            }
            I::BoolF32(d, a) => {
                let x = self.getf32(a);
                let z = self.b.ins().f32const(0.0);
                let r = self.b.ins().fcmp(FloatCC::NotEqual, x, z);
                self.set_bool(d, r);
            }
            I::BoolF64(d, a) => {
                let x = self.getf64(a);
                let z = self.b.ins().f64const(0.0);
                let r = self.b.ins().fcmp(FloatCC::NotEqual, x, z);
                self.set_bool(d, r);
            }
            I::I32ToF32(d, a) | I::U32ToF32(d, a) => {
                let x = self.get32(a);
                let r = self.int_to_float(x, matches!(ins, I::I32ToF32(..)), F32);
                self.setf32(d, r);
            }
            I::I64ToF32(d, a) | I::U64ToF32(d, a) => {
                let x = self.get(a);
                let r = self.int_to_float(x, matches!(ins, I::I64ToF32(..)), F32);
                self.setf32(d, r);
            }
            I::I32ToF64(d, a) | I::U32ToF64(d, a) => {
                let x = self.get32(a);
                let r = self.int_to_float(x, matches!(ins, I::I32ToF64(..)), F64);
                self.setf64(d, r);
            }
            I::I64ToF64(d, a) | I::U64ToF64(d, a) => {
                let x = self.get(a);
                let r = self.int_to_float(x, matches!(ins, I::I64ToF64(..)), F64);
                self.setf64(d, r);
            }
            I::F32ToI32(d, a) | I::F32ToU32(d, a) | I::F64ToI32(d, a) | I::F64ToU32(d, a) => {
                let f32_in = matches!(ins, I::F32ToI32(..) | I::F32ToU32(..));
                let signed = matches!(ins, I::F32ToI32(..) | I::F64ToI32(..));
                let r = self.float_to_int(a, f32_in, signed, I32);
                self.set32(d, r);
            }
            I::F32ToI64(d, a) | I::F32ToU64(d, a) | I::F64ToI64(d, a) | I::F64ToU64(d, a) => {
                let f32_in = matches!(ins, I::F32ToI64(..) | I::F32ToU64(..));
                let signed = matches!(ins, I::F32ToI64(..) | I::F64ToI64(..));
                let r = self.float_to_int(a, f32_in, signed, I64);
                self.set(d, r);
            }
            I::F32ToF64(d, a) => {
                let x = self.getf32(a);
                let r = self.b.ins().fpromote(F64, x);
                self.setf64(d, r);
            }
            I::F64ToF32(d, a) => {
                let x = self.getf64(a);
                let r = self.b.ins().fdemote(F32, x);
                self.setf32(d, r);
            }
            _ => {}
        }
    }

    /// Integer `x` (signed or not) as a float of type `ty`.
    fn int_to_float(&mut self, x: Value, signed: bool, ty: types::Type) -> Value {
        let i = self.b.ins();
        if signed {
            i.fcvt_from_sint(ty, x)
        } else {
            i.fcvt_from_uint(ty, x)
        }
    }

    /// Float register `a` (an `f32` or an `f64`) as an integer of type `ty`, saturating.
    fn float_to_int(&mut self, a: R, f32_in: bool, signed: bool, ty: types::Type) -> Value {
        let x = if f32_in {
            self.getf32(a)
        } else {
            self.getf64(a)
        };
        let i = self.b.ins();
        if signed {
            i.fcvt_to_sint_sat(ty, x)
        } else {
            i.fcvt_to_uint_sat(ty, x)
        }
    }

    /// Keeps the pure, dear value `v` (a division or a square root) where the program computes it.
    /// Cranelift elaborates pure values at their first use, so a quotient computed before a loop
    /// and used in it would be computed in every iteration; its loop-invariant code motion would
    /// take it out again, but never runs on our functions (its elaborator forgets the loop after
    /// visiting a check's trap block; psaltria/README, "Compiled tier"). A store is not pure: it
    /// stays where it is, and with it the value it stores, which the loop then reuses. One store
    /// per division costs far less than the division, but not nothing: only divisions outside
    /// every innermost loop (whose result an inner loop may use) are anchored, those in an
    /// innermost loop run every iteration anyway (a store there cost spectral-norm 7 %).
    fn anchor(&mut self, v: Value, pc: u32) {
        let outside = pc
            .checked_sub(self.start)
            .and_then(|k| self.anchored.get(k as usize))
            .copied()
            .unwrap_or(false);
        if !outside {
            return;
        }
        let slot = *self.anchor_slot.get_or_insert_with(|| {
            self.b
                .create_sized_stack_slot(StackSlotData::new(StackSlotKind::ExplicitSlot, 8, 3))
        });
        self.b.ins().stack_store(types::I64, v, slot, 0);
    }
}

//! Branches of the translated code: jumps to the Cranelift block of an IR leader, conditional
//! branches, and the compare-and-branch forms of 32-bit integers.

use super::*;

impl FnTranslator<'_> {
    pub(super) fn jump_to(&mut self, t: u32) -> Result<(), JitError> {
        let blk = self.leader(t)?;
        self.b.ins().jump(blk, &[]);
        Ok(())
    }
    pub(super) fn leader(&self, pc: u32) -> Result<Block, JitError> {
        self.leaders
            .get(&pc)
            .copied()
            .ok_or_else(|| self.error(pc, "a branch to an instruction that leads no block"))
    }
    pub(super) fn branch(&mut self, cond: Value, t: u32, pc: u32) -> Result<(), JitError> {
        let (tb, fb) = (self.leader(t)?, self.leader(pc + 1)?);
        self.b.ins().brif(cond, tb, &[], fb, &[]);
        Ok(())
    }
    pub(super) fn br_cmp32(
        &mut self,
        c: IntCC,
        a: R,
        y: Option<Value>,
        b: R,
        t: u32,
        pc: u32,
    ) -> Result<(), JitError> {
        let x = self.get32(a);
        let y = match y {
            Some(y) => y,
            None => self.get32(b),
        };
        let cond = self.b.ins().icmp(c, x, y);
        self.branch(cond, t, pc)
    }

    pub(super) fn br_imm(
        &mut self,
        c: IntCC,
        a: R,
        k: i32,
        t: u32,
        pc: u32,
    ) -> Result<(), JitError> {
        let y = self.k32(k);
        self.br_cmp32(c, a, Some(y), 0, t, pc)
    }
}

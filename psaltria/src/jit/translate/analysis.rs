//! What the translator learns from a function's IR before translating it: which registers hold
//! doubles, and which instructions run once per iteration of a loop that holds another.

use super::*;

/// Which registers are doubles: those that double arithmetic uses more often than integer
/// arithmetic does. A register kept as an `f64` variable saves a move between register files at
/// every double operation; a wrong guess costs moves, never correctness (`get`/`set` convert).
pub(super) fn f64_registers(code: &[Instr]) -> Vec<bool> {
    use Instr as I;
    let mut votes: Vec<i32> = Vec::new();
    let mut vote = |r: R, v: i32| {
        let r = r as usize;
        if r < usize::from(FPREG) {
            if votes.len() <= r {
                votes.resize(r + 1, 0);
            }
            votes[r] += v;
        }
    };
    for ins in code {
        match *ins {
            I::AddF64(d, a, b) | I::SubF64(d, a, b) | I::MulF64(d, a, b) | I::DivF64(d, a, b) => {
                vote(d, 1);
                vote(a, 1);
                vote(b, 1);
            }
            I::NegF64(d, a) | I::SqrtF64(d, a) => {
                vote(d, 1);
                vote(a, 1);
            }
            I::CmpF64(_, d, a, b) => {
                vote(d, -1);
                vote(a, 1);
                vote(b, 1);
            }
            I::I32ToF64(d, a) | I::U32ToF64(d, a) | I::I64ToF64(d, a) | I::U64ToF64(d, a) => {
                vote(d, 1);
                vote(a, -1);
            }
            I::F64ToI32(d, a) | I::F64ToU32(d, a) | I::F64ToI64(d, a) | I::F64ToU64(d, a) => {
                vote(d, -1);
                vote(a, 1);
            }
            I::BoolF64(d, a) => {
                vote(d, -1);
                vote(a, 1);
            }
            I::F32ToF64(d, _) => vote(d, 1),
            I::F64ToF32(_, a) => vote(a, 1),
            I::Mov(..) | I::ConstI64(..) | I::Load64(..) | I::Store64(..) | I::Fuel(_) => {}
            I::Call(..) | I::CallInd(..) | I::CallImport(..) | I::CallIntr(..) => {}
            I::LdIdx64(d, i, b, _, _) | I::LdPtr64(d, i, b, _) => {
                let _ = d;
                vote(i, -1);
                vote(b, -1);
            }
            I::StIdx64(v, i, b, _, _) | I::StPtr64(v, i, b, _) => {
                let _ = v;
                vote(i, -1);
                vote(b, -1);
            }
            _ => {
                // Any other instruction is integer (or f32) work on its register operands.
                for r in int_operands(ins) {
                    vote(r, -1);
                }
            }
        }
    }
    votes.into_iter().map(|v| v > 0).collect()
}

/// The register operands of an instruction that is neither double arithmetic nor a move.
pub(super) fn int_operands(ins: &Instr) -> Vec<R> {
    use Instr as I;
    match *ins {
        I::ConstI32(d, _) | I::LocalAddr(d, _) => vec![d],
        I::AddI32Imm(d, a, _)
        | I::RSubI32Imm(d, a, _)
        | I::MulI32Imm(d, a, _)
        | I::AndI32Imm(d, a, _)
        | I::OrI32Imm(d, a, _)
        | I::XorI32Imm(d, a, _)
        | I::ShlI32Imm(d, a, _)
        | I::ShrSI32Imm(d, a, _)
        | I::ShrUI32Imm(d, a, _)
        | I::AddI64Imm(d, a, _)
        | I::MulI64Imm(d, a, _)
        | I::ShlI64Imm(d, a, _)
        | I::Load32(d, a, _)
        | I::Load8U(d, a, _)
        | I::Load8S(d, a, _) => vec![d, a],
        I::AddI32(d, a, b)
        | I::SubI32(d, a, b)
        | I::MulI32(d, a, b)
        | I::AddI64(d, a, b)
        | I::SubI64(d, a, b)
        | I::MulI64(d, a, b)
        | I::AndI32(d, a, b)
        | I::CmpI32(_, d, a, b)
        | I::CmpI64(_, d, a, b)
        | I::AddF32(d, a, b)
        | I::MulF32(d, a, b) => vec![d, a, b],
        I::BrLtSI32(a, b, _, _)
        | I::BrLeSI32(a, b, _, _)
        | I::BrGtSI32(a, b, _, _)
        | I::BrGeSI32(a, b, _, _)
        | I::BrEqI32(a, b, _, _)
        | I::BrNeI32(a, b, _, _) => vec![a, b],
        I::BrLtSI32Imm(a, ..)
        | I::BrLeSI32Imm(a, ..)
        | I::BrGtSI32Imm(a, ..)
        | I::BrGeSI32Imm(a, ..)
        | I::BrEqI32Imm(a, ..)
        | I::BrNeI32Imm(a, ..)
        | I::BrIf(a, _)
        | I::BrIfNot(a, _)
        | I::I32ToI64(_, a)
        | I::Wrap32(_, a) => vec![a],
        _ => Vec::new(),
    }
}

/// For each instruction of `code` (its first at `start`): whether it lies outside every innermost
/// loop — in no loop, or in a loop that has another loop inside it but not in that one — so that
/// what it computes may be used by a loop it does not run in. A loop is the range from a backward
/// branch's target to the branch (C's loops compile to such ranges).
pub(super) fn outside_innermost_loops(code: &[Instr], start: u32) -> Vec<bool> {
    let mut loops: Vec<(usize, usize)> = code
        .iter()
        .enumerate()
        .filter_map(|(k, ins)| {
            let t = ins.target()?.checked_sub(start)? as usize;
            (t <= k).then_some((t, k))
        })
        .collect();
    loops.sort_unstable();
    loops.dedup();
    // The innermost loops: those with no other loop inside them.
    let inner: Vec<(usize, usize)> = loops
        .iter()
        .copied()
        .filter(|&(a, b)| {
            !loops
                .iter()
                .any(|&(c, d)| (c, d) != (a, b) && a <= c && d <= b)
        })
        .collect();
    (0..code.len())
        .map(|k| !inner.iter().any(|&(a, b)| a <= k && k <= b))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_instructions_of_innermost_loops_are_inside_them() {
        use Instr as I;
        // 0: before; 1..=5 the outer loop, 2..=3 the inner one (branch back at 3), 5 branches back
        // to 1; 6 after.
        let nop = I::NegI64(0, 0);
        let code = [nop, nop, nop, I::Jmp(12), nop, I::Jmp(11), nop];
        assert_eq!(
            outside_innermost_loops(&code, 10),
            [true, true, false, false, true, true, true]
        );
        // A single loop is innermost: everything in it is inside.
        let code = [nop, nop, I::Jmp(11), nop];
        assert_eq!(
            outside_innermost_loops(&code, 10),
            [true, false, false, true]
        );
    }
}

//! The instance's linear memory: its layout, the access checks, and the heap allocator with
//! its shadow map.
//!
//! ```text
//! 0        NULL_GUARD      stack_base          sp                 heap.low        top
//! | guard  | globals, data | live stack frames | released stack   | heap blocks    |
//! ```
//!
//! Every access is checked against this layout. Below `NULL_GUARD` is a null pointer. Below
//! `sp` (globals and the frames of active calls) every aligned access is valid: the fast path
//! in the executor is one compare. Between `sp` and `heap.low` lies stack memory of calls
//! that have returned: an access there is through a dangling pointer to a dead frame
//! ([`TrapKind::DeadStack`]). Above `heap.low`, a shadow byte per 8-byte granule (as in
//! AddressSanitizer) says how many of the granule's bytes belong to a live block: block
//! headers and the padding after a block's requested size are never addressable (a heap
//! overflow, [`TrapKind::HeapOverflow`]), freed blocks are poisoned (use after free,
//! [`TrapKind::UseAfterFree`]) and sit in a FIFO quarantine before they can be reused, so a
//! stale pointer keeps trapping for a long time after the `free`.
//!
//! Limits of the scheme: a pointer to a dead frame whose memory a later call has reused, and
//! a stale heap pointer into a block that has left the quarantine and been reallocated, look
//! valid. Misaligned scalar accesses trap ([`TrapKind::Misaligned`]); byte-wise library
//! functions (`memcpy`, `strlen`...) have no alignment requirement.
//!
//! The allocator is first fit over freed blocks, else it grows the heap downwards towards the
//! stack; a block is an 8-byte header (total size, requested size) followed by the user bytes,
//! 8-aligned. When neither fits, the quarantine is released and the search repeated.

use std::collections::VecDeque;

use crate::error::TrapKind;
use crate::front::check::NULL_GUARD;

/// Shadow: low nibble = addressable bytes at the start of the granule (0..=8); high nibble =
/// what the unaddressable part is.
const FREED: u8 = 0x10;
const LIVE_HEADER: u8 = 0x20;
const FREED_HEADER: u8 = 0x30;
const PADDING: u8 = 0x40;
/// Bytes left free between the top of the stack and a newly grown heap block.
const STACK_GAP: u32 = 256;

/// The heap of one instance.
#[derive(Debug)]
pub(crate) struct Heap {
    /// Lowest heap address in use (the memory stack must stay below it).
    pub low: u32,
    /// End of memory (a multiple of 16); granules are indexed down from here.
    top: u32,
    /// Freed blocks out of quarantine, reusable: (header address, total size).
    free: Vec<(u32, u32)>,
    /// Recently freed blocks, oldest first, and their total size in bytes.
    quarantine: VecDeque<(u32, u32)>,
    quarantined: u64,
    /// Quarantine capacity in bytes.
    quarantine_max: u64,
    /// One byte per granule of `[low, top)`, index 0 = the granule just below `top`.
    shadow: Vec<u8>,
}

impl Heap {
    /// An empty heap at the top of a memory of `mem_len` bytes.
    pub fn new(mem_len: usize) -> Heap {
        let top = (u32::try_from(mem_len).unwrap_or(u32::MAX)) & !15;
        Heap {
            low: top,
            top,
            free: Vec::new(),
            quarantine: VecDeque::new(),
            quarantined: 0,
            quarantine_max: u64::from(top / 8),
            shadow: Vec::new(),
        }
    }

    /// The shadow map as compiled code reads it: its first byte, its length and the end of
    /// memory it counts down from (valid until the next allocation).
    pub fn shadow_view(&self) -> (*const u8, u64, u64) {
        (
            self.shadow.as_ptr(),
            self.shadow.len() as u64,
            u64::from(self.top),
        )
    }

    fn shadow_index(&self, addr: u64) -> usize {
        ((u64::from(self.top) - 1 - addr) >> 3) as usize
    }

    fn shadow_at(&self, addr: u64) -> u8 {
        if addr >= u64::from(self.top) {
            return 0;
        }
        self.shadow
            .get(self.shadow_index(addr))
            .copied()
            .unwrap_or(0)
    }

    /// The shadow of block `[h, h + total)`, its header last (indices count down from `top`).
    fn block_shadow(&mut self, h: u32, total: u32) -> Option<&mut [u8]> {
        let hi = self.shadow_index(u64::from(h));
        let lo = (hi + 1).checked_sub((total / 8) as usize)?;
        self.shadow.get_mut(lo..=hi)
    }

    /// Marks block `[h, h + total)` live with `size` user bytes: its header, `size / 8` whole
    /// granules, a partly addressable one, and padding (one pass, no call per granule).
    fn mark_live(&mut self, h: u32, total: u32, size: u32) {
        let full = (size / 8) as usize;
        let part = PADDING | (size % 8) as u8;
        let Some(s) = self.block_shadow(h, total) else {
            return;
        };
        for (k, g) in s.iter_mut().rev().enumerate() {
            *g = match k {
                0 => LIVE_HEADER,
                k if k <= full => 8,
                k if k == full + 1 && part != PADDING => part,
                _ => PADDING,
            };
        }
    }

    /// Poisons block `[h, h + total)`: a freed header, then freed granules.
    fn mark_freed(&mut self, h: u32, total: u32) {
        let Some(s) = self.block_shadow(h, total) else {
            return;
        };
        if let Some((header, user)) = s.split_last_mut() {
            *header = FREED_HEADER;
            user.fill(FREED);
        }
    }

    /// The kind of fault for an access at `addr` (at or above `sp`) that is not addressable.
    fn fault_kind(&self, addr: u64, size: u32) -> TrapKind {
        if addr < u64::from(self.low) {
            return TrapKind::DeadStack { address: addr };
        }
        match self.shadow_at(addr) & 0xf0 {
            FREED | FREED_HEADER => TrapKind::UseAfterFree { address: addr },
            _ => TrapKind::HeapOverflow {
                address: addr,
                size,
            },
        }
    }

    /// Checks an aligned access of `size` ≤ 8 bytes at `addr` ≥ `sp`, within one granule.
    #[inline]
    pub fn check_high(&self, mem_len: usize, addr: u64, size: u32) -> Result<(), TrapKind> {
        if addr < u64::from(self.low) {
            return Err(TrapKind::DeadStack { address: addr });
        }
        if addr + u64::from(size) > mem_len as u64 || addr >= u64::from(self.top) {
            return Err(TrapKind::OutOfBounds {
                address: addr as i64,
                size,
            });
        }
        let s = self.shadow_at(addr);
        if (addr & 7) + u64::from(size) > u64::from(s & 0x0f) {
            return Err(self.fault_kind(addr, size));
        }
        Ok(())
    }

    /// Checks a byte range `[addr, addr + n)` of any alignment; returns its start index.
    pub fn check_range(
        &self,
        mem_len: usize,
        sp: u32,
        addr: u64,
        n: u64,
    ) -> Result<usize, TrapKind> {
        let oob = || TrapKind::OutOfBounds {
            address: addr as i64,
            size: u32::try_from(n).unwrap_or(u32::MAX),
        };
        if n == 0 {
            return Ok(0);
        }
        if addr < u64::from(NULL_GUARD) {
            return Err(TrapKind::NullPointer);
        }
        let end = addr.checked_add(n).ok_or_else(oob)?;
        if end > mem_len as u64 {
            return Err(oob());
        }
        if end <= u64::from(sp) {
            return Ok(addr as usize);
        }
        if addr < u64::from(self.low) {
            return Err(TrapKind::DeadStack {
                address: addr.max(u64::from(sp)),
            });
        }
        let mut a = addr;
        while a < end {
            let s = self.shadow_at(a);
            let ok_to = (a & !7) + u64::from(s & 0x0f);
            if a >= ok_to {
                return Err(self.fault_kind(a, 1));
            }
            if ok_to >= end {
                break;
            }
            if s & 0x0f != 8 {
                return Err(self.fault_kind(ok_to, 1));
            }
            a = ok_to;
        }
        Ok(addr as usize)
    }

    /// How many contiguous bytes from `addr` on are addressable (for NUL scans).
    pub fn addressable_len(&self, mem_len: usize, sp: u32, addr: u64) -> Result<u64, TrapKind> {
        if addr < u64::from(NULL_GUARD) {
            return Err(TrapKind::NullPointer);
        }
        if addr >= mem_len as u64 {
            return Err(TrapKind::OutOfBounds {
                address: addr as i64,
                size: 1,
            });
        }
        if addr < u64::from(sp) {
            return Ok(u64::from(sp) - addr);
        }
        if addr < u64::from(self.low) {
            return Err(TrapKind::DeadStack { address: addr });
        }
        let mut a = addr;
        while a < u64::from(self.top) {
            let s = self.shadow_at(a);
            let ok_to = (a & !7) + u64::from(s & 0x0f);
            if a >= ok_to {
                break;
            }
            a = ok_to;
            if s & 0x0f != 8 {
                break;
            }
        }
        if a == addr {
            return Err(self.fault_kind(addr, 1));
        }
        Ok(a - addr)
    }

    /// The fault for reading one byte past an addressable prefix that ended at `addr`.
    pub fn past_end(&self, sp: u32, mem_len: usize, addr: u64) -> TrapKind {
        if addr >= mem_len as u64 || addr >= u64::from(self.top) || addr < u64::from(sp) {
            TrapKind::OutOfBounds {
                address: addr as i64,
                size: 1,
            }
        } else {
            self.fault_kind(addr, 1)
        }
    }

    /// `malloc`: a new block of `size` bytes, or 0 when there is no room.
    pub fn malloc(&mut self, mem: &mut [u8], sp: u32, size: u64) -> u64 {
        let Some(size32) = u32::try_from(size).ok().filter(|&s| s <= u32::MAX - 32) else {
            return 0;
        };
        let total = size32.next_multiple_of(8).max(8) + 8;
        let block = self
            .first_fit(total)
            .or_else(|| self.grow(sp, total))
            .or_else(|| {
                self.release_quarantine();
                self.first_fit(total)
            });
        let Some((h, t)) = block else {
            return 0;
        };
        if let Some(hd) = mem.get_mut(h as usize..h as usize + 8) {
            hd[..4].copy_from_slice(&t.to_le_bytes());
            hd[4..].copy_from_slice(&size32.to_le_bytes());
        }
        self.mark_live(h, t, size32);
        u64::from(h) + 8
    }

    fn first_fit(&mut self, total: u32) -> Option<(u32, u32)> {
        let k = self.free.iter().position(|&(_, s)| s >= total)?;
        Some(self.free.swap_remove(k))
    }

    fn grow(&mut self, sp: u32, total: u32) -> Option<(u32, u32)> {
        let h = self.low.checked_sub(total)?;
        if h < sp.saturating_add(STACK_GAP) {
            return None;
        }
        self.low = h;
        let need = ((self.top - h) / 8) as usize;
        if self.shadow.len() < need {
            self.shadow.resize(need, 0);
        }
        Some((h, total))
    }

    fn release_quarantine(&mut self) {
        self.free.extend(self.quarantine.drain(..));
        self.quarantined = 0;
    }

    /// Validates a pointer `malloc` returned and is still live: (header, total, requested size).
    fn block(&self, mem: &[u8], p: u64) -> Result<(u32, u32, u32), TrapKind> {
        let h = p.wrapping_sub(8);
        if !p.is_multiple_of(8) || h < u64::from(self.low) || h >= u64::from(self.top) {
            return Err(TrapKind::InvalidFree { address: p });
        }
        match self.shadow_at(h) {
            LIVE_HEADER => {}
            FREED_HEADER => return Err(TrapKind::DoubleFree { address: p }),
            _ => return Err(TrapKind::InvalidFree { address: p }),
        }
        let word = |at: usize| -> u32 {
            let mut b = [0u8; 4];
            if let Some(s) = mem.get(at..at + 4) {
                b.copy_from_slice(s);
            }
            u32::from_le_bytes(b)
        };
        Ok((h as u32, word(h as usize), word(h as usize + 4)))
    }

    /// `free`: poisons the block and puts it in quarantine. `free(0)` does nothing.
    pub fn free(&mut self, mem: &[u8], p: u64) -> Result<(), TrapKind> {
        if p == 0 {
            return Ok(());
        }
        let (h, total, _) = self.block(mem, p)?;
        self.mark_freed(h, total);
        self.quarantine.push_back((h, total));
        self.quarantined += u64::from(total);
        while self.quarantined > self.quarantine_max {
            let Some((a, s)) = self.quarantine.pop_front() else {
                break;
            };
            self.quarantined -= u64::from(s);
            self.free.push((a, s));
        }
        Ok(())
    }

    /// Frees a variable length array's block (`front::check::vla`) at once, without quarantine: a
    /// block at the heap's low end gives its memory back to the free space between stack and heap,
    /// any other becomes reusable. So a loop over arrays of growing size runs in the memory of
    /// the largest. Null does nothing.
    pub fn free_now(&mut self, mem: &[u8], p: u64) -> Result<(), TrapKind> {
        if p == 0 {
            return Ok(());
        }
        let (h, total, _) = self.block(mem, p)?;
        self.mark_freed(h, total);
        if h == self.low {
            self.low = h + total;
        } else {
            self.free.push((h, total));
        }
        Ok(())
    }

    /// `realloc`: keeps the block when it is big enough, else moves the contents to a new
    /// block. `realloc(0, n)` is `malloc(n)`; `realloc(p, 0)` frees `p` and returns null. On
    /// failure the old block is left untouched.
    pub fn realloc(&mut self, mem: &mut [u8], sp: u32, p: u64, n: u64) -> Result<u64, TrapKind> {
        if p == 0 {
            return Ok(self.malloc(mem, sp, n));
        }
        if n == 0 {
            self.free(mem, p)?;
            return Ok(0);
        }
        let (h, total, size) = self.block(mem, p)?;
        if n <= u64::from(total - 8) {
            let n32 = n as u32;
            if let Some(s) = mem.get_mut(h as usize + 4..h as usize + 8) {
                s.copy_from_slice(&n32.to_le_bytes());
            }
            self.mark_live(h, total, n32);
            return Ok(p);
        }
        // Growing by moving: reserve twice the old block (marked live only up to `n`), so a
        // buffer grown step by step moves O(log n) times instead of fragmenting the heap.
        let roomy = n.max(u64::from(total) * 2);
        let mut q = self.malloc(mem, sp, roomy);
        if q == 0 {
            q = self.malloc(mem, sp, n);
        } else if roomy != n {
            let (qh, qt, _) = self.block(mem, q)?;
            let n32 = n as u32;
            if let Some(s) = mem.get_mut(qh as usize + 4..qh as usize + 8) {
                s.copy_from_slice(&n32.to_le_bytes());
            }
            self.mark_live(qh, qt, n32);
        }
        if q == 0 {
            return Ok(0);
        }
        let keep = size as usize;
        mem.copy_within(p as usize..p as usize + keep, q as usize);
        self.free(mem, p)?;
        Ok(q)
    }
}

/// What decides which addresses are live, with the bytes: for library functions' checks.
pub(crate) struct Space<'a> {
    pub mem: &'a [u8],
    pub heap: &'a Heap,
    pub sp: u32,
}

impl<'a> Space<'a> {
    /// The NUL-terminated string at `addr`, without the NUL; every byte up to and including
    /// the NUL must be addressable.
    pub fn cstr(&self, addr: u64) -> Result<&'a [u8], TrapKind> {
        let n = self.heap.addressable_len(self.mem.len(), self.sp, addr)?;
        let start = addr as usize;
        let bytes = self
            .mem
            .get(start..start + n as usize)
            .ok_or(TrapKind::OutOfBounds {
                address: addr as i64,
                size: 1,
            })?;
        match bytes.iter().position(|&b| b == 0) {
            Some(k) => Ok(&bytes[..k]),
            None => Err(self.heap.past_end(self.sp, self.mem.len(), addr + n)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic xorshift generator for the model test.
    fn next(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    /// Random malloc/realloc/free against a model of which bytes are live: every byte of a
    /// live block is addressable, no byte outside one is, and blocks never overlap.
    #[test]
    fn shadow_matches_a_model_of_live_blocks() {
        let len = 64 << 10;
        let sp = 4096;
        let mut mem = vec![0u8; len];
        let mut heap = Heap::new(len);
        let mut live: Vec<(u64, u64)> = Vec::new();
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for round in 0..4000 {
            let r = next(&mut seed);
            match r % 4 {
                0 | 1 => {
                    let n = next(&mut seed) % 300;
                    let p = heap.malloc(&mut mem, sp, n);
                    if p != 0 {
                        live.push((p, n));
                    }
                }
                2 if !live.is_empty() => {
                    let k = (next(&mut seed) % live.len() as u64) as usize;
                    let (p, _) = live.swap_remove(k);
                    assert_eq!(heap.free(&mem, p), Ok(()));
                    assert_eq!(heap.free(&mem, p), Err(TrapKind::DoubleFree { address: p }));
                }
                _ if !live.is_empty() => {
                    let k = (next(&mut seed) % live.len() as u64) as usize;
                    let n = next(&mut seed) % 600 + 1;
                    let (p, _) = live[k];
                    if let Ok(q) = heap.realloc(&mut mem, sp, p, n)
                        && q != 0
                    {
                        live[k] = (q, n);
                    }
                }
                _ => {}
            }
            if round % 50 != 0 {
                continue;
            }
            let mut owner = vec![false; len];
            for &(p, n) in &live {
                for a in p..p + n {
                    assert!(!owner[a as usize], "blocks overlap at {a:#x}");
                    owner[a as usize] = true;
                }
            }
            for a in u64::from(heap.low)..len as u64 {
                let ok = heap.check_range(len, sp, a, 1).is_ok();
                assert_eq!(ok, owner[a as usize], "address {a:#x} after round {round}");
            }
            for &(p, n) in live.iter().filter(|b| b.1 > 0) {
                assert_eq!(heap.check_range(len, sp, p, n), Ok(p as usize));
                assert!(heap.check_range(len, sp, p, n + 1).is_err());
            }
        }
    }

    #[test]
    fn layout_regions_give_their_own_faults() {
        let len = 8192;
        let mut mem = vec![0u8; len];
        let mut heap = Heap::new(len);
        let sp = 2048;
        let p = heap.malloc(&mut mem, sp, 12);
        assert!(heap.check_high(len, p, 8).is_ok());
        assert!(heap.check_high(len, p + 8, 4).is_ok());
        assert_eq!(
            heap.check_high(len, 3000, 4),
            Err(TrapKind::DeadStack { address: 3000 })
        );
        assert!(matches!(
            heap.check_high(len, p + 12, 1),
            Err(TrapKind::HeapOverflow { .. })
        ));
        assert_eq!(heap.check_range(len, sp, 16, 4), Err(TrapKind::NullPointer));
        assert_eq!(heap.check_range(len, sp, 1024, 1024), Ok(1024));
        assert!(matches!(
            heap.check_range(len, sp, 2000, 100),
            Err(TrapKind::DeadStack { address: 2048 })
        ));
        heap.free(&mem, p).ok();
        assert_eq!(
            heap.check_high(len, p, 8),
            Err(TrapKind::UseAfterFree { address: p })
        );
        assert_eq!(
            heap.free(&mem, p + 8),
            Err(TrapKind::InvalidFree { address: p + 8 })
        );
    }
}

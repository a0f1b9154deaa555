//! A branch-free sort of at most 16 integers for the build's exact sweeps: Batcher's odd-even
//! merge sort network (19 compare-exchanges for 8 keys, 63 for 16), so that the sort costs the same
//! whatever the order of the keys, with no mispredicted branches (an insertion sort of random
//! centroids mispredicts about once per key).

/// The network for 16 keys; its first [`FIRST_8`] pairs sort keys `0..8` on their own.
const NETWORK: [(u8, u8); 63] = [
    (0, 1),
    (2, 3),
    (0, 2),
    (1, 3),
    (1, 2),
    (4, 5),
    (6, 7),
    (4, 6),
    (5, 7),
    (5, 6),
    (0, 4),
    (2, 6),
    (2, 4),
    (1, 5),
    (3, 7),
    (3, 5),
    (1, 2),
    (3, 4),
    (5, 6),
    (8, 9),
    (10, 11),
    (8, 10),
    (9, 11),
    (9, 10),
    (12, 13),
    (14, 15),
    (12, 14),
    (13, 15),
    (13, 14),
    (8, 12),
    (10, 14),
    (10, 12),
    (9, 13),
    (11, 15),
    (11, 13),
    (9, 10),
    (11, 12),
    (13, 14),
    (0, 8),
    (4, 12),
    (4, 8),
    (2, 10),
    (6, 14),
    (6, 10),
    (2, 4),
    (6, 8),
    (10, 12),
    (1, 9),
    (5, 13),
    (5, 9),
    (3, 11),
    (7, 15),
    (7, 11),
    (3, 5),
    (7, 9),
    (11, 13),
    (1, 2),
    (3, 4),
    (5, 6),
    (7, 8),
    (9, 10),
    (11, 12),
    (13, 14),
];
const FIRST_8: usize = 19;

/// Sorts `keys[..n]` ascending (`n <= 16`); the keys from `n` on are overwritten with `u64::MAX`.
#[inline(always)]
pub(crate) fn sort16(keys: &mut [u64; 16], n: usize) {
    for k in keys.iter_mut().skip(n) {
        *k = u64::MAX;
    }
    let pairs = if n <= 8 {
        &NETWORK[..FIRST_8]
    } else {
        &NETWORK[..]
    };
    for &(a, b) in pairs {
        let (a, b) = (usize::from(a), usize::from(b));
        let (x, y) = (keys[a], keys[b]);
        keys[a] = x.min(y);
        keys[b] = x.max(y);
    }
}

#[cfg(test)]
mod tests {
    use super::sort16;

    /// The 0-1 principle: a comparator network sorts every input if it sorts every sequence of
    /// zeros and ones; checked for every length.
    #[test]
    fn sorts_every_zero_one_sequence_of_every_length() {
        for n in 0..=16usize {
            for bits in 0u32..1 << n {
                let mut keys = [7u64; 16];
                for (i, k) in keys.iter_mut().enumerate().take(n) {
                    *k = u64::from(bits >> i & 1);
                }
                sort16(&mut keys, n);
                assert!(keys[..n].is_sorted(), "n {n}, bits {bits:b}: {keys:?}");
                let ones = keys[..n].iter().filter(|&&k| k == 1).count();
                assert_eq!(ones, bits.count_ones() as usize, "n {n}, bits {bits:b}");
                assert!(keys[n..].iter().all(|&k| k == u64::MAX));
            }
        }
    }

    #[test]
    fn sorts_distinct_keys_like_the_standard_sort() {
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        for n in 0..=16 {
            for _ in 0..200 {
                let mut keys = [0u64; 16];
                for k in &mut keys[..n] {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    *k = x % 50;
                }
                let mut expected = keys[..n].to_vec();
                expected.sort_unstable();
                sort16(&mut keys, n);
                assert_eq!(&keys[..n], &expected[..]);
            }
        }
    }
}

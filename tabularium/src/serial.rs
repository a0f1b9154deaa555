//! Serial numbers. A serial's byte size can grow over time (seed T1): it is stored as an unsigned
//! LEB128 varint, so small serials take one byte and nothing caps the width at a fixed size.

/// A tabula serial number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Serial(pub u64);

impl Serial {
    /// Appends the varint encoding.
    pub fn encode(self, out: &mut Vec<u8>) {
        let mut v = self.0;
        loop {
            let byte = (v & 0x7f) as u8;
            v >>= 7;
            if v == 0 {
                out.push(byte);
                return;
            }
            out.push(byte | 0x80);
        }
    }

    /// Decodes a varint from the front of `bytes`; returns the serial and the bytes used.
    pub fn decode(bytes: &[u8]) -> Option<(Serial, usize)> {
        let mut v: u64 = 0;
        for (i, &b) in bytes.iter().enumerate().take(10) {
            let part = u64::from(b & 0x7f);
            if i == 9 && part > 1 {
                return None;
            }
            v |= part << (7 * i);
            if b & 0x80 == 0 {
                return Some((Serial(v), i + 1));
            }
        }
        None
    }
}

impl std::fmt::Display for Serial {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "#{}", self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn varint_round_trip_and_growth() {
        for (v, len) in [
            (0u64, 1usize),
            (127, 1),
            (128, 2),
            (16_383, 2),
            (16_384, 3),
            (u64::MAX, 10),
        ] {
            let mut buf = Vec::new();
            Serial(v).encode(&mut buf);
            assert_eq!(buf.len(), len, "{v}");
            assert_eq!(Serial::decode(&buf), Some((Serial(v), len)));
        }
        assert_eq!(Serial::decode(&[0x80, 0x80]), None, "unterminated");
        assert_eq!(Serial::decode(&[0xff; 10]), None, "overflow");
    }
}

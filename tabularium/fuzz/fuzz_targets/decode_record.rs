//! Arbitrary bytes as a tabula record: `Record::decode` must return a record or a typed error, never
//! panic, hang or allocate without bound; whatever decodes must re-encode to bytes that decode to a
//! record encoding the same way (encoding is a fixpoint after one decode).
//!
//! Each input is tried twice: as a whole record, and as a record body behind a valid header (magic,
//! format, length and CRC computed here), so the fuzzer reaches the body parser without having to
//! find a matching CRC-32.
#![no_main]

use libfuzzer_sys::fuzz_target;
use tabularium::record::{FORMAT_VERSION, HEADER_LEN, MAGIC, Record};

fn check(bytes: &[u8]) {
    if let Ok(record) = Record::decode(bytes) {
        let encoded = record.encode();
        let again =
            Record::decode(&encoded).expect("a decoded record re-encodes to a valid record");
        assert_eq!(again.encode(), encoded, "encoding is a fixpoint");
    }
}

fuzz_target!(|data: &[u8]| {
    check(data);
    let Ok(len) = u32::try_from(data.len()) else {
        return;
    };
    let mut framed = Vec::with_capacity(HEADER_LEN + data.len());
    framed.extend_from_slice(&MAGIC);
    framed.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    framed.extend_from_slice(&len.to_le_bytes());
    framed.extend_from_slice(&crc32fast::hash(data).to_le_bytes());
    framed.extend_from_slice(data);
    check(&framed);
});

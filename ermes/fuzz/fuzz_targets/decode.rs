//! Arbitrary bytes as an Ermes log: the reader must return records or a typed error, never panic,
//! hang or allocate without bound; whatever decodes must re-encode and decode to the same envelope.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // As a whole stream (header + records).
    if let Ok(reader) = ermes::LogReader::new(data) {
        for record in reader {
            match record {
                Ok(envelope) => {
                    let bytes = ermes::wire::encode(&envelope).expect("a decoded envelope re-encodes");
                    let again: ermes::Envelope = postcard::from_bytes(&bytes).expect("and decodes");
                    assert_eq!(again, envelope);
                }
                Err(_) => break,
            }
        }
    }
    // As one record payload.
    let _ = postcard::from_bytes::<ermes::Envelope>(data);
});

//! Arbitrary bytes as a motion item (`tabularium::import::motion`): `decode` must return a motion or
//! a typed error, never panic or allocate beyond the input's size; what decodes passes `check` and
//! encodes back to the same bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;
use tabularium::import::motion::{decode, encode};

fuzz_target!(|data: &[u8]| {
    if let Ok(motion) = decode(data) {
        assert!(motion.check().is_ok());
        assert_eq!(encode(&motion), data, "a decoded motion re-encodes to its bytes");
    }
});

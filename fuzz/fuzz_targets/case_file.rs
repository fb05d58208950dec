//! libFuzzer target: arbitrary bytes as a case file, through the parser and the validator,
//! held to the contract of `tests/case_file_common/contract.rs` (no panic; every rejection a
//! parse error with its line or a validation error naming a known field, value and range; an
//! accepted file prints back to itself and resolves to a case with every invariant the
//! simulator needs). A violation panics, which libFuzzer reports as a crash and saves.

#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/case_file_common/contract.rs"]
mod contract;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Err(violation) = contract::check_text(&text) {
        panic!("contract violated: {violation}\ninput: {text:?}");
    }
});

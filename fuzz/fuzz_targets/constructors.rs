//! The public constructors, subproblems and thesis methods on arbitrary numbers
//! (`screwkin_experiments::robustness::fuzz_constructors`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    screwkin_experiments::robustness::fuzz_constructors(data);
});

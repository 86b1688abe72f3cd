//! The command line in process (`screwkin_experiments::robustness::fuzz_cli`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    screwkin_experiments::robustness::fuzz_cli(data);
});

//! URDF files and the chain between two of their links
//! (`screwkin_experiments::robustness::fuzz_urdf`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    screwkin_experiments::robustness::fuzz_urdf(data);
});

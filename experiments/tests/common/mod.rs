//! Helpers shared by the command-line tests.
#![allow(dead_code)]

use std::process::Command;

/// Runs the `screwkin` binary with `args`: its exit code, stdout and stderr.
pub fn screwkin<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_screwkin"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The `angles_deg` array of a JSON answer, in radians.
pub fn angles_rad(v: &serde_json::Value) -> Vec<f64> {
    v["angles_deg"]
        .as_array()
        .expect("an angles_deg array")
        .iter()
        .map(|a| a.as_f64().expect("a number").to_radians())
        .collect()
}

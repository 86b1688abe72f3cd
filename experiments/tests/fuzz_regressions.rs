//! Every input kept in `fuzz/regressions/` (the crashes the fuzzers found, and the failures
//! the issues measured) replayed through the fuzz targets' bodies: none may panic, and the
//! command line inputs must end with a clear error or an honest answer. The URDF target's
//! seeds (`fuzz/seeds/urdf.txt`) are replayed too: each is an example robot and must build.

use screwkin_experiments::robustness::{fuzz_cli, fuzz_constructors, fuzz_urdf, urdf_input};
use std::path::Path;

fn inputs(dir: &str) -> Vec<(String, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzz")
        .join(dir);
    let mut out: Vec<(String, Vec<u8>)> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("{}: {e}", root.display()))
        .map(|e| {
            let p = e.unwrap().path();
            (p.display().to_string(), std::fs::read(&p).unwrap())
        })
        .collect();
    out.sort();
    out
}

#[test]
fn the_kept_command_lines_replay_without_a_crash() {
    let cases = inputs("regressions/cli");
    assert!(cases.len() >= 6, "{} inputs", cases.len());
    for (name, data) in cases {
        let code = fuzz_cli(&data);
        assert!(code.is_some(), "{name} was not run");
        // The measured failures: each is now an error (absurd input) or an answer.
        if name.contains("overflowing") || name.contains("huge") {
            assert_eq!(code, Some(1), "{name}");
        }
    }
}

#[test]
fn the_kept_numbers_replay_without_a_crash() {
    for (_, data) in inputs("regressions/constructors") {
        fuzz_constructors(&data);
    }
    // And a few bit patterns by hand: all NaN, all infinite, all huge, all zero.
    for pattern in [f64::NAN, f64::INFINITY, 1e300, 0.0, 5e-324] {
        let data: Vec<u8> = (0..80).flat_map(|_| pattern.to_le_bytes()).collect();
        fuzz_constructors(&data);
    }
}

#[test]
fn the_urdf_seeds_build_chains_and_the_kept_files_replay_without_a_crash() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let robot = |file: &str| std::fs::read(root.join("robots").join(file)).unwrap();
    // The seeds, written from the example robots as fuzz/run.sh writes them.
    let list = std::fs::read_to_string(root.join("../fuzz/seeds/urdf.txt")).unwrap();
    let seeds: Vec<Vec<&str>> = list
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().collect())
        .collect();
    assert!(seeds.len() >= 3, "{} seeds", seeds.len());
    for seed in seeds {
        let [file, base, tip] = seed[..] else {
            panic!("a seed line is `FILE BASE TIP`: {seed:?}")
        };
        assert!(
            fuzz_urdf(&urdf_input(base, tip, &robot(file))),
            "{file} {base} -> {tip} built no chain"
        );
    }
    // The kept files: a joint name holding a newline and a tab, named by the error (found by
    // CI's proptest on 2026-12-18; with `urdf_error`'s fix undone, this replay panics).
    let kept = inputs("regressions/urdf");
    assert!(!kept.is_empty());
    for (name, data) in kept {
        assert!(!fuzz_urdf(&data), "{name} built a chain");
    }
    // No names, or nothing at all: errors, each on one line.
    assert!(!fuzz_urdf(&urdf_input(
        "",
        "",
        &robot("humanoid_leg6.urdf")
    )));
    assert!(!fuzz_urdf(b""));
}

//! The lemmas of `proofs/lemmas/`: each names the tests that check it numerically and its
//! machine proofs; this test fails when a named test does not exist (so `cargo test` runs
//! every one of them) or a named proof is missing or not run by `proofs/check.sh` (which CI
//! runs), and when a proof script is named by no lemma.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `(kind, path, name)` for every `- test: path::name` and `- proof: path` line.
fn checked_by(text: &str) -> Vec<(String, String, Option<String>)> {
    let section = text.split("## Checked by").nth(1).unwrap_or("");
    section
        .lines()
        .filter_map(|l| l.trim().strip_prefix("- "))
        .filter_map(|l| l.split_once(": "))
        .map(|(kind, rest)| match rest.split_once("::") {
            Some((path, name)) => (kind.to_string(), path.to_string(), Some(name.to_string())),
            None => (kind.to_string(), rest.to_string(), None),
        })
        .collect()
}

#[test]
fn every_lemma_names_existing_tests_and_proofs_that_ci_runs() {
    let dir = root().join("proofs/lemmas");
    let check = std::fs::read_to_string(root().join("proofs/check.sh")).unwrap();
    let mut lemmas = 0;
    let mut proofs_named = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("md") {
            continue;
        }
        lemmas += 1;
        let text = std::fs::read_to_string(&path).unwrap();
        let lemma = path.file_name().unwrap().to_string_lossy().to_string();
        assert!(
            text.contains("**Statement.**") && text.contains("**Proof.**"),
            "{lemma}: statement and proof"
        );
        let items = checked_by(&text);
        let tests: Vec<_> = items.iter().filter(|(k, _, _)| k == "test").collect();
        let proofs: Vec<_> = items.iter().filter(|(k, _, _)| k == "proof").collect();
        assert!(!tests.is_empty(), "{lemma}: no test named");
        assert!(!proofs.is_empty(), "{lemma}: no machine proof named");
        for (_, file, name) in tests {
            let name = name
                .as_ref()
                .unwrap_or_else(|| panic!("{lemma}: a test needs file::name"));
            let source = std::fs::read_to_string(root().join(file))
                .unwrap_or_else(|_| panic!("{lemma}: {file} missing"));
            assert!(
                source.contains(&format!("fn {name}(")),
                "{lemma}: no test `{name}` in {file}"
            );
        }
        for (_, file, _) in proofs {
            assert!(
                Path::new(&root().join(file)).is_file(),
                "{lemma}: proof {file} missing"
            );
            assert!(
                check.contains(file.as_str()),
                "{lemma}: proof {file} is not run by proofs/check.sh"
            );
            proofs_named.push(file.clone());
        }
    }
    assert!(lemmas >= 7, "{lemmas} lemmas");
    for sub in ["sympy", "z3", "gappa"] {
        for entry in std::fs::read_dir(root().join("proofs").join(sub)).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            if path.extension().and_then(|e| e.to_str()) == Some("py") && name != "common.py" {
                let rel = format!("proofs/{sub}/{name}");
                assert!(proofs_named.contains(&rel), "{rel} is named by no lemma");
            }
        }
    }
}

/// The Cayley lemma numerically: rational-looking `a` give matrices the library accepts as
/// rotations (orthonormal to rounding, determinant +1).
#[test]
fn cayley_rotations_are_accepted_as_rotations() {
    use screwkin::prelude::*;
    for a in [
        [1.0, 2.0, 3.0],
        [0.5, -0.25, 0.125],
        [0.0, 0.0, 0.0],
        [-7.0, 3.0, 11.0],
        [1e-3, 0.0, 2e3],
    ] {
        let n2: f64 = a.iter().map(|x| x * x).sum();
        let skew = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
        let r: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                ((if i == j { 1.0 - n2 } else { 0.0 }) + 2.0 * a[i] * a[j] + 2.0 * skew[i][j])
                    / (1.0 + n2)
            })
        });
        let rot = SO3::<Nalgebra<f64>>::from_matrix(r).unwrap();
        assert!(rot.orthonormality_error() < 1e-15);
        let m = nalgebra::Matrix3::from_fn(|i, j| r[i][j]);
        assert!((m.determinant() - 1.0).abs() < 1e-14);
        // The angle is 2 atan|a|.
        assert!((rot.angle() - 2.0 * n2.sqrt().atan()).abs() < 1e-9, "{a:?}");
    }
}

//! The library's data flow, checked: every `crate::...` and `super::...` path in `src/`
//! names a module at the same layer or upstream of the file that uses it, in the order
//! `lib.rs` documents. A name re-exported by a parent (`lie::SE3`) counts as the module that
//! defines it (`lie::se3`), so a re-export cannot hide a path that runs upstream.

use std::collections::BTreeMap;
use std::path::Path;

/// The modules in the order data flows; a module may use only those before it (and itself).
const LAYERS: [&str; 31] = [
    "error",
    "backend",
    "validate",
    "lie::coefficients",
    "lie::matrix",
    "lie",
    "lie::so3",
    "lie::se3_tangent",
    "lie::se3",
    "lie::convert",
    "twist::exp",
    "twist",
    "subproblems",
    "chain",
    "urdf",
    "ik",
    "ik::task",
    "ik::newton",
    "ik::solver",
    "ik::qp",
    "ik::restarts",
    "ik::method",
    "ik::closed_form",
    "ik::batch",
    "robonova",
    "robonova::model",
    "robonova::thesis_ik",
    "robonova::closed_form",
    "robonova::gait",
    "internals",
    "testing",
];

/// The experiments crate's modules, in the order data flows.
const EXPERIMENT_LAYERS: [&str; 16] = [
    "flops",
    "floors",
    "thesis_data",
    "thesis_tables::printed",
    "thesis_tables::explainers",
    "thesis_tables",
    "ik_comparison",
    "ik_bench",
    "real_robots",
    "peer_agreement",
    "walk_table",
    "scenes",
    "figures",
    "reproduce",
    "cli",
    "robustness",
];

fn rank(module: &str) -> Option<usize> {
    rank_in(&LAYERS, module)
}

fn rank_in(layers: &[&str], module: &str) -> Option<usize> {
    // backend::nalgebra_backend etc. are parts of the backend; testing::laws of testing.
    let mut m = module.to_string();
    loop {
        if let Some(i) = layers.iter().position(|l| *l == m) {
            return Some(i);
        }
        match m.rfind("::") {
            Some(i) => m.truncate(i),
            None => return None,
        }
    }
}

/// The module path of a source file: `src/lie/so3.rs` -> `lie::so3`, `src/lie/mod.rs` -> `lie`.
fn module_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .filter(|c| c != "mod")
        .collect();
    parts.join("::")
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The code of a file without comments and without its `#[cfg(test)]` module (which may
/// use anything of its own file).
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => text,
    };
    text.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The names each `mod.rs` re-exports, mapped to the module that defines them.
fn reexports(files: &[(String, String)]) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for (module, text) in files {
        for line in text.lines().map(str::trim) {
            let Some(rest) = line.strip_prefix("pub use ") else {
                continue;
            };
            let rest = rest.trim_end_matches(';');
            let (path, names) = match rest.split_once("::{") {
                Some((p, n)) => (p.to_string(), n.trim_end_matches('}').to_string()),
                None => match rest.rsplit_once("::") {
                    Some((p, n)) => (p.to_string(), n.to_string()),
                    None => continue,
                },
            };
            let source = match path.strip_prefix("crate::") {
                Some(p) => p.to_string(),
                None if module.is_empty() => path.clone(),
                None => format!("{module}::{path}"),
            };
            for n in names.split(',').map(str::trim).filter(|n| !n.is_empty()) {
                let key = if module.is_empty() {
                    n.to_string()
                } else {
                    format!("{module}::{n}")
                };
                map.insert(key, source.clone());
            }
        }
    }
    map
}

/// Every module path a file's code names: `crate::a::b` and `super::a` (resolved).
fn referenced(module: &str, code: &str) -> Vec<String> {
    let parent = module.rsplit_once("::").map_or("", |(p, _)| p);
    let mut out = Vec::new();
    let text = code;
    for (prefix, base) in [("crate::", ""), ("super::", parent)] {
        let mut start = 0;
        while let Some(i) = text[start..].find(prefix) {
            let at = start + i + prefix.len();
            start = at;
            // Read `a::b::c` or `{a, b::c}` after the prefix.
            let rest = &text[at..];
            let paths: Vec<String> = if let Some(group) = rest.strip_prefix('{') {
                let end = group.find('}').unwrap_or(group.len());
                group[..end]
                    .split(',')
                    .map(|s| s.trim().to_string())
                    .collect()
            } else {
                let end = rest
                    .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                    .unwrap_or(rest.len());
                vec![rest[..end].trim_end_matches(':').to_string()]
            };
            for p in paths {
                if p.is_empty() || p == "*" || p == "self" {
                    continue;
                }
                let full = if base.is_empty() {
                    p.clone()
                } else {
                    format!("{base}::{p}")
                };
                // Names re-exported by a parent are resolved by the caller.
                out.push(full.replace("::self", ""));
            }
        }
    }
    out
}

/// The paths of every file under `src` that run downstream, by the order `layers`.
fn violations(src: &Path, layers: &[&str]) -> (Vec<String>, usize) {
    let mut paths = Vec::new();
    rust_files(src, &mut paths);
    let files: Vec<(String, String)> = paths
        .iter()
        .map(|p| (module_of(src, p), std::fs::read_to_string(p).unwrap()))
        .filter(|(m, _)| m != "lib" && m != "main")
        .collect();
    let map = reexports(&files);
    let mut violations = Vec::new();
    let mut checked = 0;
    for (module, text) in &files {
        let own = rank_in(layers, module).unwrap_or_else(|| panic!("module {module} has no layer"));
        for path in referenced(module, &code(text)) {
            // Resolve a re-exported name to its defining module, then find its layer.
            let mut resolved = path.clone();
            let mut prefix = path.as_str();
            loop {
                if let Some(src) = map.get(prefix) {
                    resolved = src.clone();
                    break;
                }
                match prefix.rfind("::") {
                    Some(i) => prefix = &prefix[..i],
                    None => break,
                }
            }
            let Some(r) = rank_in(layers, &resolved) else {
                continue;
            };
            checked += 1;
            // A module may re-export and use its own children (they come before it).
            let is_reexport = text.lines().any(|l| {
                let l = l.trim();
                l.starts_with("pub use ") && l.contains(path.rsplit("::").next().unwrap())
            }) && resolved.starts_with(&format!("{module}::"));
            if r > own && !is_reexport {
                violations.push(format!("{module} uses {path} ({resolved}, downstream)"));
            }
        }
    }
    (violations, checked)
}

#[test]
fn no_module_uses_one_downstream_of_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let (violations, checked) = violations(&src, &LAYERS);
    assert!(
        checked > 50,
        "only {checked} paths checked: the parser is broken"
    );
    assert!(violations.is_empty(), "{violations:#?}");
}

#[test]
fn no_experiment_module_uses_one_downstream_of_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/src");
    let (violations, checked) = violations(&src, &EXPERIMENT_LAYERS);
    assert!(
        checked > 12,
        "only {checked} paths checked: the parser is broken"
    );
    assert!(violations.is_empty(), "{violations:#?}");
}

#[test]
fn the_check_catches_a_path_upstream() {
    // The lie-group core naming the twist module (downstream) is what the check must find.
    let refs = referenced("lie::se3", "use crate::twist::Twist;");
    assert_eq!(refs, ["twist::Twist"]);
    assert!(rank("twist").unwrap() > rank("lie::se3").unwrap());
    let refs = referenced("ik::task", "use super::{finish, closed_form::x};");
    assert_eq!(refs, ["ik::finish", "ik::closed_form::x"]);
    assert!(rank("ik::closed_form::x").unwrap() > rank("ik::task").unwrap());
    // A child naming its parent is upstream use of a downstream module (the parent comes
    // after its children).
    let refs = referenced("thesis_tables::explainers", "use super::Alternatives;");
    assert_eq!(refs, ["thesis_tables::Alternatives"]);
    let parent = rank_in(&EXPERIMENT_LAYERS, "thesis_tables::Alternatives").unwrap();
    assert!(parent > rank_in(&EXPERIMENT_LAYERS, "thesis_tables::explainers").unwrap());
}

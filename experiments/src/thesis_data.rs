//! The thesis's data, read from one place: `experiments/thesis_reference.json`, compiled
//! into the crate (so that `screwkin reproduce` needs no working directory). Its `inputs`
//! (the targets of sections 4.1 to 4.3 and the walk's positions \[105\]), its
//! `matlab_times_s` (the times the thesis measured) and its `rows` (every printed number) are
//! read by the experiments, the figures, the benches and the tests; no thesis input is
//! typed anywhere else.

use crate::ExperimentError;
use serde_json::Value;
use std::collections::BTreeMap;
use std::sync::OnceLock;

/// The reference file, as committed.
pub const REFERENCE_JSON: &str = include_str!("../thesis_reference.json");

/// The thesis's inputs and times, parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct ThesisData {
    /// The target of each experiment by section (`"4.1.1"` to `"4.3"`), cm.
    pub targets: BTreeMap<String, [f64; 3]>,
    /// The walk's positions h1..h8 as printed (eq. \[105\]), cm.
    pub walk: Vec<[f64; 3]>,
    /// The seventh position as the text ("forward", eq. \[118\]) and the state \[119\]
    /// describe it, cm.
    pub h7_as_described: [f64; 3],
    /// The time MATLAB took for each experiment (seconds), by section (`"5"` the walk).
    pub matlab_times_s: BTreeMap<String, f64>,
}

fn point(v: &Value, what: &str) -> Result<[f64; 3], ExperimentError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| ExperimentError::Malformed(format!("{what}: not a point [x, y, z]")))?;
    let mut p = [0.0; 3];
    for (x, y) in p.iter_mut().zip(a) {
        *x = y
            .as_f64()
            .ok_or_else(|| ExperimentError::Malformed(format!("{what}: not a number")))?;
    }
    Ok(p)
}

/// Parses the `inputs` and `matlab_times_s` of a reference file.
pub fn parse(json: &str) -> Result<ThesisData, ExperimentError> {
    let data: Value = serde_json::from_str(json)?;
    let inputs = data
        .get("inputs")
        .and_then(Value::as_object)
        .ok_or_else(|| ExperimentError::Malformed("missing `inputs`".into()))?;
    let mut targets = BTreeMap::new();
    let mut walk = None;
    let mut h7 = None;
    for (name, v) in inputs {
        if let Some(section) = name.strip_suffix(" target") {
            targets.insert(section.to_string(), point(v, name)?);
        } else if name.starts_with("5 positions") {
            let a = v
                .as_array()
                .ok_or_else(|| ExperimentError::Malformed(format!("{name}: not a list")))?;
            walk = Some(
                a.iter()
                    .map(|p| point(p, name))
                    .collect::<Result<Vec<_>, _>>()?,
            );
        } else if name.starts_with("5 h7 as") {
            h7 = Some(point(v, name)?);
        } else {
            return Err(ExperimentError::Malformed(format!(
                "unknown input `{name}`"
            )));
        }
    }
    let times = data
        .get("matlab_times_s")
        .and_then(Value::as_object)
        .ok_or_else(|| ExperimentError::Malformed("missing `matlab_times_s`".into()))?;
    let matlab_times_s = times
        .iter()
        .map(|(k, v)| {
            v.as_f64()
                .map(|t| (k.clone(), t))
                .ok_or_else(|| ExperimentError::Malformed(format!("time of {k}: not a number")))
        })
        .collect::<Result<_, _>>()?;
    Ok(ThesisData {
        targets,
        walk: walk.ok_or_else(|| ExperimentError::Malformed("no walk positions".into()))?,
        h7_as_described: h7.ok_or_else(|| ExperimentError::Malformed("no described h7".into()))?,
        matlab_times_s,
    })
}

/// The committed reference's data, parsed once.
pub fn thesis() -> Result<&'static ThesisData, ExperimentError> {
    static DATA: OnceLock<Result<ThesisData, String>> = OnceLock::new();
    DATA.get_or_init(|| parse(REFERENCE_JSON).map_err(|e| e.to_string()))
        .as_ref()
        .map_err(|e| ExperimentError::Malformed(e.clone()))
}

/// The experiments that reuse another's target: 4.1.3 and 4.1.4 repeat 4.1.1 and 4.1.2 with
/// PK1 inside POE, 4.2.5 and 4.2.6 repeat 4.2.3 and 4.2.4 with the recursion.
pub const SAME_TARGET_AS: [(&str, &str); 4] = [
    ("4.1.3", "4.1.1"),
    ("4.1.4", "4.1.2"),
    ("4.2.5", "4.2.3"),
    ("4.2.6", "4.2.4"),
];

impl ThesisData {
    /// The target of the experiment of `section` (e.g. `"4.2.3"`; sections that reuse
    /// another's target, [`SAME_TARGET_AS`], give that one).
    pub fn target(&self, section: &str) -> Result<[f64; 3], ExperimentError> {
        let section = SAME_TARGET_AS
            .iter()
            .find(|(s, _)| *s == section)
            .map_or(section, |(_, same)| same);
        self.targets
            .get(section)
            .copied()
            .ok_or_else(|| ExperimentError::Malformed(format!("no target for section {section}")))
    }

    /// The MATLAB time of the experiment of `section` (seconds).
    pub fn matlab_time_s(&self, section: &str) -> Result<f64, ExperimentError> {
        self.matlab_times_s
            .get(section)
            .copied()
            .ok_or_else(|| ExperimentError::Malformed(format!("no MATLAB time for {section}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_committed_reference_parses_with_every_experiment() {
        let d = thesis().unwrap();
        for s in ["4.1.1", "4.1.2", "4.2.1", "4.2.2", "4.2.3", "4.2.4", "4.3"] {
            assert!(d.target(s).is_ok(), "{s}");
        }
        assert_eq!(d.walk.len(), 8);
        assert_eq!(d.matlab_times_s.len(), 7);
        assert!(d.target("4.9").is_err());
    }

    #[test]
    fn malformed_inputs_are_errors() {
        assert!(parse("{}").is_err());
        assert!(parse(r#"{"inputs": {"4.1.1 target": [1, 2]}, "matlab_times_s": {}}"#).is_err());
        assert!(parse(r#"{"inputs": {"what": [1, 2, 3]}, "matlab_times_s": {}}"#).is_err());
    }
}

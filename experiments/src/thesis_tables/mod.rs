//! The reproduction of every table of the thesis (sections 4 and 5): each printed number
//! (`experiments/thesis_reference.json`) beside ours, at the thesis's printed precision, with
//! a verdict and, for a mismatch, an explanation found by checking alternatives in code.
//!
//! A row is `reproduced` when every entry agrees within half a unit of the fourth decimal
//! ([`PRINTED_DECIMALS`]). Otherwise it `differs`, and the explainers (module `explainers`,
//! each a named unit with its own tests) are tried in order; each one states an explanation
//! only if its check passes:
//!
//! 1. a sign: the whole value, or some entries, have the opposite sign;
//! 2. a printed point is ours reflected through a joint's axis point;
//! 3. a printed position is the point reached instead of the (unreachable) target;
//! 4. the walk's printed `h7` is not the position the text and the state \[119\] use;
//! 5. the fix-point stopped early: some pass count `N` reproduces the row, or the printed
//!    value lies between passes `N` and `N + 1` for every entry;
//! 6. the printed values repeat another row's (a copy), or a matrix's translation column
//!    repeats another matrix's of the same section;
//! 7. the last printed digit: ours lies within one unit of it;
//! 8. a matrix whose translation column reproduces but whose rotation block does not.
//!
//! Anything else is reported as not explained, with the checks made.

mod explainers;

use crate::thesis_data::thesis;
use crate::ExperimentError;
use screwkin::backend::Nalgebra;
use screwkin::ik::thesis::{self, FixPointOptions};
use screwkin::lie::{LieGroup, SE3};
use screwkin::robots::leg;
use screwkin::robots::robonova_right_leg;
use serde_json::Value;
use std::collections::BTreeMap;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// One printed quantity of the thesis.
#[derive(Clone, Debug, PartialEq)]
pub struct Printed {
    /// Section, e.g. `"4.2.3"`.
    pub section: String,
    /// Equation number, e.g. `"70"`.
    pub equation: String,
    /// What it is, e.g. `"theta3_deg"` or `"g(theta)"`.
    pub quantity: String,
    /// The printed entries, as printed (row-major).
    pub printed: Vec<String>,
    /// The shape: `[n]` for a vector, `[rows, columns]` for a matrix.
    pub shape: Vec<usize>,
}

/// One row of the reproduction table.
#[derive(Clone, Debug, PartialEq)]
pub struct TableRow {
    /// The printed quantity.
    pub printed: Printed,
    /// Our values (row-major).
    pub ours: Vec<f64>,
    /// The largest `|ours - thesis|` over the entries.
    pub delta: f64,
    /// `"reproduced"` or `"differs"`.
    pub verdict: &'static str,
    /// For a mismatch, the explanation found by checking (or what was checked).
    pub explanation: String,
    /// For an explained mismatch, the name of the explainer that accepted it.
    pub cause: Option<&'static str>,
}

fn parse(s: &str) -> Result<f64, ExperimentError> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| ExperimentError::Malformed(format!("`{s}` is not a number")))
}

/// The choices under which our values are computed: the fix-point's stopping rule, the walk's
/// seventh position, and whether unreachable targets are replaced by the points reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// The fix-point's options.
    pub options: FixPointOptions<f64>,
    /// The seventh position of the walk.
    pub h7: [f64; 3],
    /// Replace the unreachable targets of 4.1.2, 4.1.4 and 4.2.2 by the points reached.
    pub targets_as_reached: bool,
}

impl Scenario {
    /// The thesis as printed: our default stopping rule, the walk's positions as printed,
    /// the targets as given.
    pub fn as_printed() -> Result<Self, ExperimentError> {
        Ok(Scenario {
            options: FixPointOptions::default(),
            h7: thesis()?.walk[6],
            targets_as_reached: false,
        })
    }
}

type Values = BTreeMap<String, Vec<f64>>;

fn key(section: &str, equation: &str, quantity: &str) -> String {
    format!("{section}|{equation}|{quantity}")
}

fn v3(v: &V) -> Vec<f64> {
    vec![v.x, v.y, v.z]
}

fn m4(g: &SE3<B>) -> Vec<f64> {
    g.rows().iter().flatten().copied().collect()
}

fn deg(x: f64) -> Vec<f64> {
    vec![x.to_degrees()]
}

/// Our value of every printed quantity under `scenario`.
pub fn compute(scenario: &Scenario) -> Result<Values, ExperimentError> {
    let data = thesis()?;
    let c = robonova_right_leg::<B>();
    let r = |j: usize| c.joints()[j].point;
    let foot0 = *c.home().translation();
    let mut out = Values::new();
    let mut put = |s: &str, e: &str, q: &str, v: Vec<f64>| {
        out.insert(key(s, e, q), v);
    };
    let reached_or = |target: [f64; 3], reached: &V| {
        if scenario.targets_as_reached {
            [reached.x, reached.y, reached.z]
        } else {
            target
        }
    };

    // 4.1.1 and 4.1.2: PK1 alone.
    for (s, e, target) in [
        ("4.1.1", "30", data.target("4.1.1")?),
        ("4.1.2", "36", data.target("4.1.2")?),
    ] {
        let sol = thesis::pk1_single_joint(&c, leg::HIP_ROLL, target, false)?;
        let t = if s == "4.1.2" {
            reached_or(target, sol.end_effector.translation())
        } else {
            target
        };
        put(s, e, "u", v3(&(foot0 - r(0))));
        put(s, e, "v", v3(&(V::from(t) - r(0))));
        put(s, e, "theta1_deg", deg(sol.angles[0]));
        if s == "4.1.1" {
            put(
                s,
                "33",
                "exp(xi1 theta1)",
                m4(&c.joints()[0].twist.exp(sol.angles[0])),
            );
            put(s, "34", "g(theta)", m4(&sol.end_effector));
        } else {
            put(
                s,
                "36 (text)",
                "foot position",
                v3(sol.end_effector.translation()),
            );
        }
    }
    // 4.1.3 and 4.1.4: PK1 inside POE, k = g_d g(0)^-1 p.
    for (s, e, target) in [
        ("4.1.3", "43", data.target("4.1.3")?),
        ("4.1.4", "45", data.target("4.1.4")?),
    ] {
        let desired = SE3::from_translation(target)?;
        let sol = thesis::pk1_in_poe(&c, leg::HIP_ROLL, &desired, false)?;
        let k = desired.compose(&c.home().inverse()).act(&foot0);
        let k = if s == "4.1.4" && scenario.targets_as_reached {
            *sol.end_effector.translation()
        } else {
            k
        };
        put(s, e, "k", v3(&k));
    }
    // 4.2.1 and 4.2.2: the lateral plane.
    for (s, target) in [
        ("4.2.1", data.target("4.2.1")?),
        ("4.2.2", data.target("4.2.2")?),
    ] {
        let first = thesis::lateral_pass(&c, target)?;
        let t = if s == "4.2.2" {
            reached_or(target, first.reached.translation())
        } else {
            target
        };
        let pass = thesis::lateral_pass(&c, t)?;
        let (ek, eu) = if s == "4.2.1" {
            ("51", "52")
        } else {
            ("60", "61")
        };
        put(s, ek, "k", v3(&pass.k_a));
        put(s, eu, "u", v3(&(pass.p_a - r(0))));
        put(s, eu, "v", v3(&(pass.k_a - r(0))));
        put(s, eu, "theta1_deg", deg(pass.theta_a));
        if s == "4.2.1" {
            put(s, "53", "exp(xi1 theta1)", m4(&pass.exp_a));
            put(s, "55", "k2", v3(&pass.k_b));
            put(s, "56", "u2", v3(&(pass.p_b - r(4))));
            put(s, "56", "v2", v3(&(pass.k_b - r(4))));
            put(s, "56", "theta5_deg", deg(pass.theta_b));
            put(
                s,
                "57",
                "g(theta)",
                m4(&thesis::lateral(&c, target, false)?.end_effector),
            );
            put(
                s,
                "58",
                "g(theta) with limits",
                m4(&thesis::lateral(&c, target, true)?.end_effector),
            );
        }
    }
    // 4.2.3 and 4.2.4: hip pitch and knee, not recursive.
    for (s, target, eqs) in [
        (
            "4.2.3",
            data.target("4.2.3")?,
            ["67", "68", "62'", "69", "70", "70", "71", "72"],
        ),
        (
            "4.2.4",
            data.target("4.2.4")?,
            ["77", "78", "79", "80", "81", "81", "82", "83"],
        ),
    ] {
        let t = V::from(target);
        let pass = thesis::sagittal_pass(&c, &t, c.home().rotation().clone())?;
        put(s, eqs[0], "k", v3(&pass.k_a));
        put(s, eqs[1], "u", v3(&(pass.p_a - r(1))));
        put(s, eqs[1], "v", v3(&(pass.k_a - r(1))));
        put(s, eqs[1], "theta2_deg", deg(pass.theta_a));
        put(s, eqs[2], "exp(xi2 theta2)", m4(&pass.exp_a));
        put(s, eqs[3], "k2", v3(&pass.k_b));
        put(s, eqs[4], "u2", v3(&(pass.p_b - r(2))));
        put(s, eqs[4], "v2", v3(&(pass.k_b - r(2))));
        put(s, eqs[4], "theta3_deg", deg(pass.theta_b));
        put(s, eqs[5], "exp(xi3 theta3)", m4(&pass.exp_b));
        put(s, eqs[6], "g(theta)", m4(&pass.reached));
        let error = screwkin::ik::position_error(&pass.reached, &t);
        put(s, eqs[7], "position error (cm)", vec![error]);
        put(
            s,
            eqs[7],
            "relative error (%)",
            vec![100.0 * error / (t - foot0).norm()],
        );
    }
    // 4.2.5 and 4.2.6: the recursive fix-point.
    for (s, target, eqs) in [
        ("4.2.5", data.target("4.2.5")?, ["86", "87", "88"]),
        ("4.2.6", data.target("4.2.6")?, ["89", "90", "91"]),
    ] {
        let (passes, _) = thesis::two_joint_fixpoint(
            &c,
            leg::HIP_PITCH,
            leg::KNEE,
            c.home(),
            &foot0,
            &V::from(target),
            scenario.options,
        )?;
        let last = passes
            .last()
            .ok_or_else(|| ExperimentError::Malformed("no pass".into()))?;
        put(s, eqs[0], "theta2_deg", deg(last.theta_a));
        put(s, eqs[0], "exp(xi2 theta2)", m4(&last.exp_a));
        put(s, eqs[1], "theta3_deg", deg(last.theta_b));
        put(s, eqs[1], "exp(xi3 theta3)", m4(&last.exp_b));
        put(s, eqs[2], "g(theta)", m4(&last.reached));
    }
    // 4.3: three joints, virtual ankle pitch.
    let (passes, _, _) =
        thesis::sagittal_three_joint_passes(&c, data.target("4.3")?, scenario.options)?;
    let last = passes
        .last()
        .ok_or_else(|| ExperimentError::Malformed("no pass".into()))?;
    let ankle = -(last.theta_a + last.theta_b);
    put("4.3", "97", "theta2_deg", deg(last.theta_a));
    put("4.3", "97", "exp(xi2 theta2)", m4(&last.exp_a));
    put("4.3", "98", "theta3_deg", deg(last.theta_b));
    put("4.3", "98", "exp(xi3 theta3)", m4(&last.exp_b));
    put("4.3", "99", "theta4_deg", deg(ankle));
    put(
        "4.3",
        "99",
        "exp(xi4 theta4)",
        m4(&c.joints()[3].twist.exp(ankle)),
    );
    put(
        "4.3",
        "100",
        "g(theta)",
        m4(&c.fk_space(&[0.0, last.theta_a, last.theta_b, ankle, 0.0])?),
    );
    // 5: the walk.
    let mut positions = data.walk.clone();
    positions[6] = scenario.h7;
    let steps = thesis::step_sequence(&c, &positions, scenario.options, false)?;
    let eqs = [
        ("106", "107"),
        ("108", "109"),
        ("110", "111"),
        ("112", "113"),
        ("114", "115"),
        ("116", "117"),
        ("118", "119"),
        ("120", "121"),
    ];
    for (i, (step, (ea, es))) in steps.iter().zip(eqs).enumerate() {
        let n = i + 1;
        let inc: Vec<f64> = step.solution.angles[1..4]
            .iter()
            .map(|a| a.to_degrees())
            .collect();
        put(
            "5",
            ea,
            &format!("h{n} increments (theta2, theta3, theta4) deg"),
            inc,
        );
        let points: Vec<f64> = step.state.axis_points.iter().flat_map(v3).collect();
        put("5", es, &format!("h{n} state: axis points r1..r5"), points);
        put(
            "5",
            es,
            &format!("h{n} state: foot pose"),
            m4(&step.state.end_effector),
        );
    }
    Ok(out)
}

/// How printed and ours compare.
#[derive(Clone, Debug, PartialEq)]
enum Match {
    Exact,
    /// Equal in magnitude; these entries (row-major indices) have the opposite sign.
    SignFlips(Vec<usize>),
    No,
}

/// The decimals the thesis prints: MATLAB's `format short`, four, with trailing zeros
/// dropped when the numbers were typed (the same matrix shows `0.6428` beside `-0.766`, and
/// `0.022` is the `0.0220` of a computed `0.021974`).
pub const PRINTED_DECIMALS: usize = 4;

fn tolerance(_p: &Printed) -> f64 {
    0.5 * 10f64.powi(-(PRINTED_DECIMALS as i32)) + 1e-9
}

fn compare(printed: &[f64], ours: &[f64], tol: f64) -> Match {
    if printed.len() != ours.len() {
        return Match::No;
    }
    if printed.iter().zip(ours).all(|(p, o)| (p - o).abs() <= tol) {
        return Match::Exact;
    }
    let flips: Vec<usize> = (0..printed.len())
        .filter(|&i| (printed[i] - ours[i]).abs() > tol)
        .collect();
    if flips.iter().all(|&i| (printed[i] + ours[i]).abs() <= tol) {
        Match::SignFlips(flips)
    } else {
        Match::No
    }
}

fn shown(values: &[f64], decimals: usize) -> String {
    let parts: Vec<String> = values
        .iter()
        .map(|x| {
            let t = format!("{:.*}", decimals, x);
            // A value that rounds to zero is shown without a sign.
            match t.strip_prefix('-') {
                Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
                _ => t,
            }
        })
        .collect();
    format!("[{}]", parts.join(" "))
}

/// Names entries by (row, column) for a matrix, by position for a vector.
fn entries(p: &Printed, idx: &[usize]) -> String {
    let names: Vec<String> = idx
        .iter()
        .map(|&i| match p.shape.as_slice() {
            [_, cols] if *cols > 0 => format!("({},{})", i / cols + 1, i % cols + 1),
            _ => format!("{}", i + 1),
        })
        .collect();
    names.join(", ")
}

/// The scenarios tried by the explainers, computed once.
pub(crate) struct Alternatives {
    by_passes: Vec<(usize, Values)>,
    by_passes_h7: Vec<(usize, Values)>,
    reached: Values,
    h7: Values,
}

const PASS_COUNTS: usize = 40;

fn alternatives() -> Result<Alternatives, ExperimentError> {
    let data = thesis()?;
    let capped = |n: usize, h7: [f64; 3]| Scenario {
        options: FixPointOptions {
            tolerance: 0.0,
            max_iterations: n,
        },
        h7,
        targets_as_reached: false,
    };
    let mut by_passes = Vec::new();
    let mut by_passes_h7 = Vec::new();
    for n in 1..=PASS_COUNTS {
        by_passes.push((n, compute(&capped(n, data.walk[6]))?));
        by_passes_h7.push((n, compute(&capped(n, data.h7_as_described))?));
    }
    let reached = compute(&Scenario {
        targets_as_reached: true,
        ..Scenario::as_printed()?
    })?;
    let h7 = compute(&Scenario {
        h7: data.h7_as_described,
        ..Scenario::as_printed()?
    })?;
    Ok(Alternatives {
        by_passes,
        by_passes_h7,
        reached,
        h7,
    })
}

fn is_iterative(section: &str) -> bool {
    matches!(section, "4.2.5" | "4.2.6" | "4.3" | "5")
}

fn describe_flips(p: &Printed, m: &Match) -> String {
    match m {
        Match::SignFlips(idx) if !idx.is_empty() => {
            format!(", with entries {} of the opposite sign", entries(p, idx))
        }
        _ => String::new(),
    }
}

/// Flips the sign of the printed entries that have the opposite sign of `reference` (beyond
/// the tolerance), returning the corrected values and the indices flipped.
fn sign_corrected(values: &[f64], reference: &[f64], tol: f64) -> (Vec<f64>, Vec<usize>) {
    let mut out = values.to_vec();
    let mut flipped = Vec::new();
    for (i, (x, r)) in values.iter().zip(reference).enumerate() {
        if x.abs() > tol && r.abs() > tol && x.signum() != r.signum() {
            out[i] = -x;
            flipped.push(i);
        }
    }
    (out, flipped)
}

/// Reads the reference file's rows.
pub fn read_reference(json: &str) -> Result<Vec<Printed>, ExperimentError> {
    let data: Value = serde_json::from_str(json)?;
    let rows = data
        .get("rows")
        .and_then(Value::as_array)
        .ok_or_else(|| ExperimentError::Malformed("missing `rows`".into()))?;
    rows.iter()
        .map(|r| {
            let text = |f: &str| {
                r.get(f)
                    .and_then(Value::as_str)
                    .map(str::to_string)
                    .ok_or_else(|| ExperimentError::Malformed(format!("row without `{f}`")))
            };
            let printed = r
                .get("printed")
                .and_then(Value::as_array)
                .ok_or_else(|| ExperimentError::Malformed("row without `printed`".into()))?
                .iter()
                .map(|v| {
                    v.as_str().map(str::to_string).ok_or_else(|| {
                        ExperimentError::Malformed("printed entries are strings".into())
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            let shape = r
                .get("shape")
                .and_then(Value::as_array)
                .map(|a| {
                    a.iter()
                        .filter_map(Value::as_u64)
                        .map(|x| x as usize)
                        .collect()
                })
                .unwrap_or_default();
            Ok(Printed {
                section: text("section")?,
                equation: text("equation")?,
                quantity: text("quantity")?,
                printed,
                shape,
            })
        })
        .collect()
}

/// The whole table: every printed quantity beside ours, with its verdict and explanation.
pub fn thesis_table(reference_json: &str) -> Result<Vec<TableRow>, ExperimentError> {
    let printed = read_reference(reference_json)?;
    let all: Vec<(Printed, Vec<f64>)> = printed
        .iter()
        .map(|p| {
            Ok((
                p.clone(),
                p.printed
                    .iter()
                    .map(|s| parse(s))
                    .collect::<Result<Vec<_>, _>>()?,
            ))
        })
        .collect::<Result<_, ExperimentError>>()?;
    let ours = compute(&Scenario::as_printed()?)?;
    let mut alt: Option<Alternatives> = None;
    let mut rows = Vec::with_capacity(printed.len());
    for p in printed {
        let k = key(&p.section, &p.equation, &p.quantity);
        let o = ours
            .get(&k)
            .ok_or_else(|| ExperimentError::Malformed(format!("no value of ours for {k}")))?
            .clone();
        let values = p
            .printed
            .iter()
            .map(|s| parse(s))
            .collect::<Result<Vec<_>, _>>()?;
        if values.len() != o.len() {
            return Err(ExperimentError::Malformed(format!(
                "{k}: {} printed entries, {} of ours",
                values.len(),
                o.len()
            )));
        }
        let delta = values
            .iter()
            .zip(&o)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let (verdict, (cause, explanation)) = if compare(&values, &o, tolerance(&p)) == Match::Exact
        {
            ("reproduced", (None, String::new()))
        } else {
            if alt.is_none() {
                alt = Some(alternatives()?);
            }
            let a = alt
                .as_ref()
                .ok_or_else(|| ExperimentError::Malformed("alternatives".into()))?;
            (
                "differs",
                explainers::explain(&explainers::Case {
                    p: &p,
                    values: &values,
                    ours: &o,
                    key: &k,
                    all: &all,
                    alt: a,
                }),
            )
        };
        rows.push(TableRow {
            printed: p,
            ours: o,
            delta,
            verdict,
            explanation,
            cause,
        });
    }
    Ok(rows)
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn cells(r: &TableRow) -> [String; 8] {
    let d = PRINTED_DECIMALS;
    [
        r.printed.section.clone(),
        format!("[{}]", r.printed.equation),
        r.printed.quantity.clone(),
        format!("[{}]", r.printed.printed.join(" ")),
        shown(&r.ours, d + 2),
        format!("{:.1e}", r.delta),
        r.verdict.to_string(),
        r.explanation.clone(),
    ]
}

/// The table as CSV: `section,equation,quantity,thesis,ours,delta,verdict,explanation`.
pub fn to_csv(rows: &[TableRow]) -> String {
    let mut s = String::from("section,equation,quantity,thesis,ours,delta,verdict,explanation\n");
    for r in rows {
        let c = cells(r).map(|x| csv_field(&x));
        s.push_str(&c.join(","));
        s.push('\n');
    }
    s
}

/// The table as Markdown, with a summary line.
pub fn to_markdown(rows: &[TableRow]) -> String {
    let reproduced = rows.iter().filter(|r| r.verdict == "reproduced").count();
    let mut s = format!(
        "# The thesis's tables, reproduced\n\n{reproduced} of {} printed quantities reproduce at the thesis's printed precision; each other one has its explanation.\nOurs is shown with two more decimals than the thesis prints. Angles in degrees, lengths in cm.\n\n| section | eq. | quantity | thesis | ours | delta | verdict | explanation |\n|---|---|---|---|---|---|---|---|\n",
        rows.len()
    );
    for r in rows {
        let c = cells(r).map(|x| x.replace('|', "\\|"));
        s.push_str(&format!("| {} |\n", c.join(" | ")));
    }
    s
}

//! The reproduction of every table of the thesis (sections 4 and 5): each printed number
//! (`experiments/thesis_reference.json`) beside ours, at the thesis's printed precision, with
//! a verdict and, for a mismatch, an explanation found by checking alternatives in code.
//!
//! A row is `reproduced` when every entry of ours, displayed as MATLAB's `format short`
//! displays it (four decimals, [`shows_as`]), is the printed number. Otherwise the
//! explainers (module `explainers`, each a named unit with its own tests) are tried in
//! order. Each is a hypothesis that names a concrete change to the computation or the
//! printout, computes the value under it, and is accepted only when that value, displayed
//! the same way, is every printed digit ([`shows_all`]); the value is the row's `predicted`.
//! A row no hypothesis predicts is `not explained`, with the hypotheses tried and what each
//! predicted.
//!
//! The recursion's stopping rule is one model for every experiment and walk step
//! ([`recursion_model`]): every candidate rule (a fixed pass count, or a tolerance on the
//! orientation change, the angle change, the matrix change or the position error) is scored
//! by the printed values it predicts, and the best is adopted.

mod explainers;
mod printed;

pub use printed::{displayed, shows_all, shows_as, Printed, MAX_PASSES, PRINTED_DECIMALS};
use printed::{is_iterative, key, shown, Alternatives, Values};

use crate::thesis_data::thesis;
use crate::ExperimentError;
use screwkin::backend::Nalgebra;
use screwkin::lie::SE3;
use screwkin::robonova::model::leg;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{self, FixPointOptions, StopOn};
use serde_json::Value;
use std::collections::BTreeMap;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// One row of the reproduction table.
#[derive(Clone, Debug, PartialEq)]
pub struct TableRow {
    /// The printed quantity.
    pub printed: Printed,
    /// Our values (row-major).
    pub ours: Vec<f64>,
    /// The largest `|ours - thesis|` over the entries.
    pub delta: f64,
    /// `"reproduced"`, `"explained"` or `"not explained"`.
    pub verdict: &'static str,
    /// For a mismatch, the hypothesis that predicts the printed value (or those tried).
    pub explanation: String,
    /// For an explained mismatch, the kind of cause (`"sign typo"`, `"different input"`,
    /// `"unconverged recursion"`, `"copied row"`, `"copied column"`).
    pub cause: Option<&'static str>,
    /// For an explained mismatch, the value its hypothesis predicts, as MATLAB displays it.
    pub predicted: Option<Vec<f64>>,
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
    /// Take the lateral plane's second point (4.2.1, eqs. \[53\]-\[56\]) 1 cm below the sole
    /// instead of above it.
    pub lateral_point_below_sole: bool,
    /// Exchange the two sagittal targets (4.2.3 with 4.2.4, 4.2.5 with 4.2.6).
    pub swap_sagittal_targets: bool,
}

impl Scenario {
    /// The thesis as printed: our default stopping rule, the walk's positions as printed,
    /// the targets as given.
    pub fn as_printed() -> Result<Self, ExperimentError> {
        Ok(Scenario {
            options: FixPointOptions::default(),
            h7: thesis()?.walk[6],
            targets_as_reached: false,
            lateral_point_below_sole: false,
            swap_sagittal_targets: false,
        })
    }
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
    let sagittal = |section: &str| {
        let other = match (scenario.swap_sagittal_targets, section) {
            (true, "4.2.3") => "4.2.4",
            (true, "4.2.4") => "4.2.3",
            (true, "4.2.5") => "4.2.6",
            (true, "4.2.6") => "4.2.5",
            (_, s) => s,
        };
        data.target(other)
    };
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
        let sol =
            thesis_ik::pk1_single_joint(&c, leg::HIP_ROLL, target, screwkin::ik::Limits::Ignore)?;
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
        let sol = thesis_ik::pk1_in_poe(&c, leg::HIP_ROLL, &desired, screwkin::ik::Limits::Ignore)?;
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
        let first = thesis_ik::lateral_pass(&c, target)?;
        let t = if s == "4.2.2" {
            reached_or(target, first.reached.translation())
        } else {
            target
        };
        let pass = if scenario.lateral_point_below_sole {
            // The virtual ankle roll's point 1 cm below the sole instead of above it.
            let below = c.home().act(&V::from(printed::BELOW_SOLE_CM));
            let desired = SE3::from_parts(c.home().rotation().clone(), V::from(t));
            thesis_ik::two_joint_pass(
                &c,
                leg::HIP_ROLL,
                leg::ANKLE_ROLL,
                c.home(),
                &below,
                &desired,
            )?
        } else {
            thesis_ik::lateral_pass(&c, t)?
        };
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
                m4(&thesis_ik::lateral(&c, target, screwkin::ik::Limits::Ignore)?.end_effector),
            );
            put(
                s,
                "58 (text)",
                "theta5_deg with limits",
                deg(
                    thesis_ik::lateral(&c, target, screwkin::ik::Limits::Respect)?.angles
                        [leg::ANKLE_ROLL],
                ),
            );
            put(
                s,
                "58",
                "g(theta) with limits",
                m4(&thesis_ik::lateral(&c, target, screwkin::ik::Limits::Respect)?.end_effector),
            );
        }
    }
    // 4.2.3 and 4.2.4: hip pitch and knee, not recursive.
    for (s, target, eqs) in [
        (
            "4.2.3",
            sagittal("4.2.3")?,
            ["67", "68", "62'", "69", "70", "70", "71", "72"],
        ),
        (
            "4.2.4",
            sagittal("4.2.4")?,
            ["77", "78", "79", "80", "81", "81", "82", "83"],
        ),
    ] {
        let t = V::from(target);
        let pass = thesis_ik::sagittal_pass(&c, &t, c.home().rotation().clone())?;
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
        ("4.2.5", sagittal("4.2.5")?, ["86", "87", "88"]),
        ("4.2.6", sagittal("4.2.6")?, ["89", "90", "91"]),
    ] {
        let (passes, _) = thesis_ik::two_joint_fixpoint(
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
        thesis_ik::sagittal_three_joint_passes(&c, data.target("4.3")?, scenario.options)?;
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
    let steps = thesis_ik::step_sequence(
        &c,
        &positions,
        scenario.options,
        screwkin::ik::Limits::Ignore,
    )?;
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

/// One candidate stopping rule of the recursion and the printed rows it predicts.
#[derive(Clone, Debug, PartialEq)]
pub struct RuleScore {
    /// The rule, in words.
    pub name: String,
    /// The rule as options of the fix-point.
    pub options: FixPointOptions<f64>,
    /// The printed rows of 4.2.5, 4.2.6, 4.3 and 5 whose every digit it predicts.
    pub rows_predicted: usize,
    /// Of those, the rows the converged recursion does not reproduce.
    pub beyond_converged: usize,
}

/// The candidate stopping rules: a fixed count of 1 to [`MAX_PASSES`] passes; and a
/// tolerance on each quantity of [`StopOn`] at `k * 10^-e` for `k` in 1, 2, 5 and `e` from 1
/// to 12 (radians, matrix entries, cm), each capped at 100 passes.
pub fn candidate_rules() -> Vec<(String, FixPointOptions<f64>)> {
    let mut out: Vec<(String, FixPointOptions<f64>)> = (1..=MAX_PASSES)
        .map(|n| (format!("a fixed {n} passes"), FixPointOptions::passes(n)))
        .collect();
    for (stop_on, what) in [
        (StopOn::OrientationChange, "orientation change (rad)"),
        (StopOn::AngleChange, "angle change (rad)"),
        (StopOn::MatrixChange, "matrix entry change"),
        (StopOn::PositionError, "position error (cm)"),
    ] {
        for e in 1..=12 {
            for k in [5, 2, 1] {
                let tolerance = f64::from(k) * 10f64.powi(-e);
                out.push((
                    format!("{what} <= {k}e-{e}"),
                    FixPointOptions {
                        tolerance,
                        max_iterations: 100,
                        stop_on,
                    },
                ));
            }
        }
    }
    out
}

/// Scores every candidate rule on the printed rows of the iterative sections (computed with
/// the walk as printed); returns the scores in the order of [`candidate_rules`] and the
/// index of the adopted one: the most rows predicted, the earliest on a tie.
pub fn recursion_model(printed: &[Printed]) -> Result<(Vec<RuleScore>, usize), ExperimentError> {
    let converged = compute(&Scenario::as_printed()?)?;
    let iterative: Vec<&Printed> = printed
        .iter()
        .filter(|p| is_iterative(&p.section))
        .collect();
    let predicted_by = |values: &Values, p: &Printed| {
        values
            .get(&key(&p.section, &p.equation, &p.quantity))
            .is_some_and(|v| shows_all(v, &p.printed))
    };
    let mut scores = Vec::new();
    for (name, options) in candidate_rules() {
        let values = compute(&Scenario {
            options,
            ..Scenario::as_printed()?
        })?;
        let hits: Vec<&&Printed> = iterative
            .iter()
            .filter(|p| predicted_by(&values, p))
            .collect();
        let beyond = hits.iter().filter(|p| !predicted_by(&converged, p)).count();
        scores.push(RuleScore {
            name,
            options,
            rows_predicted: hits.len(),
            beyond_converged: beyond,
        });
    }
    let best = scores
        .iter()
        .enumerate()
        .max_by(|(i, a), (j, b)| {
            a.rows_predicted
                .cmp(&b.rows_predicted)
                .then(a.beyond_converged.cmp(&b.beyond_converged))
                .then(j.cmp(i))
        })
        .map(|(i, _)| i)
        .ok_or_else(|| ExperimentError::Malformed("no candidate rule".into()))?;
    Ok((scores, best))
}

/// The model search as CSV: one row per candidate rule.
pub fn recursion_model_csv(scores: &[RuleScore], adopted: usize) -> String {
    let mut s = String::from("rule,rows_predicted,beyond_converged,adopted\n");
    for (i, r) in scores.iter().enumerate() {
        s.push_str(&format!(
            "{},{},{},{}\n",
            csv_field(&r.name),
            r.rows_predicted,
            r.beyond_converged,
            i == adopted
        ));
    }
    s
}

fn alternatives(
    printed: &[Printed],
) -> Result<(Alternatives, Vec<RuleScore>, usize), ExperimentError> {
    let data = thesis()?;
    let reached = compute(&Scenario {
        targets_as_reached: true,
        ..Scenario::as_printed()?
    })?;
    let h7 = compute(&Scenario {
        h7: data.h7_as_described,
        ..Scenario::as_printed()?
    })?;
    let below = compute(&Scenario {
        lateral_point_below_sole: true,
        ..Scenario::as_printed()?
    })?;
    let swapped = compute(&Scenario {
        swap_sagittal_targets: true,
        ..Scenario::as_printed()?
    })?;
    let (scores, adopted) = recursion_model(printed)?;
    let model = compute(&Scenario {
        options: scores[adopted].options,
        ..Scenario::as_printed()?
    })?;
    let by_passes = (1..=MAX_PASSES)
        .map(|n| {
            Ok((
                n,
                compute(&Scenario {
                    options: FixPointOptions::passes(n),
                    ..Scenario::as_printed()?
                })?,
            ))
        })
        .collect::<Result<_, ExperimentError>>()?;
    let alt = Alternatives {
        reached,
        h7,
        below,
        converged: compute(&Scenario::as_printed()?)?,
        swapped,
        model,
        model_name: scores[adopted].name.clone(),
        by_passes,
    };
    Ok((alt, scores, adopted))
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
                source: r
                    .get("source")
                    .and_then(Value::as_str)
                    .unwrap_or("printed")
                    .to_string(),
            })
        })
        .collect()
}

/// The reproduction: the table, the scores of the candidate stopping rules and the index of
/// the adopted one.
pub struct Reproduction {
    /// Every printed quantity beside ours.
    pub rows: Vec<TableRow>,
    /// The MATLAB times the thesis prints, by section (seconds): printed results that no
    /// computation here can reproduce (ours are measured by `cargo bench`, `timings.csv`).
    pub times: Vec<(String, f64)>,
    /// The candidate stopping rules of the recursion and what each predicts.
    pub rules: Vec<RuleScore>,
    /// The adopted rule's index in `rules`.
    pub adopted: usize,
}

/// The whole table: every printed quantity beside ours, with its verdict and explanation.
pub fn thesis_table(reference_json: &str) -> Result<Vec<TableRow>, ExperimentError> {
    Ok(reproduce(reference_json)?.rows)
}

/// The reproduction of every printed result (see [`Reproduction`]).
pub fn reproduce(reference_json: &str) -> Result<Reproduction, ExperimentError> {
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
    let (alt, rules, adopted) = alternatives(&printed)?;
    let mut rows = Vec::with_capacity(printed.len());
    for (p, values) in &all {
        let k = key(&p.section, &p.equation, &p.quantity);
        let o = ours
            .get(&k)
            .ok_or_else(|| ExperimentError::Malformed(format!("no value of ours for {k}")))?
            .clone();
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
        let (verdict, cause, predicted, explanation) = if shows_all(&o, &p.printed) {
            ("reproduced", None, None, String::new())
        } else {
            let case = explainers::Case {
                p,
                values,
                ours: &o,
                key: &k,
                all: &all,
                alt: &alt,
            };
            match explainers::explain(&case) {
                Ok(pred) => (
                    "explained",
                    Some(pred.cause.as_str()),
                    Some(pred.predicted),
                    pred.text,
                ),
                Err(tried) => ("not explained", None, None, tried),
            }
        };
        rows.push(TableRow {
            printed: p.clone(),
            ours: o,
            delta,
            verdict,
            explanation,
            cause,
            predicted,
        });
    }
    let times = thesis()?
        .matlab_times_s
        .iter()
        .map(|(k, v)| (k.clone(), *v))
        .collect();
    Ok(Reproduction {
        rows,
        times,
        rules,
        adopted,
    })
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn cells(r: &TableRow) -> [String; 11] {
    let d = PRINTED_DECIMALS;
    [
        r.printed.section.clone(),
        format!("[{}]", r.printed.equation),
        r.printed.quantity.clone(),
        r.printed.source.clone(),
        format!("[{}]", r.printed.printed.join(" ")),
        shown(&r.ours, d + 2),
        format!("{:.1e}", r.delta),
        r.verdict.to_string(),
        r.cause.unwrap_or("").to_string(),
        r.predicted.as_ref().map_or(String::new(), |v| shown(v, d)),
        r.explanation.clone(),
    ]
}

const HEADER: [&str; 11] = [
    "section",
    "equation",
    "quantity",
    "source",
    "thesis",
    "ours",
    "delta",
    "verdict",
    "cause",
    "predicted",
    "explanation",
];

/// The table as CSV: `section,equation,quantity,source,thesis,ours,delta,verdict,cause,
/// predicted,explanation` (`predicted`: the value the accepted hypothesis predicts, as
/// MATLAB displays it; empty for reproduced and unexplained rows).
pub fn to_csv(rows: &[TableRow]) -> String {
    let mut s = HEADER.join(",");
    s.push('\n');
    for r in rows {
        let c = cells(r).map(|x| csv_field(&x));
        s.push_str(&c.join(","));
        s.push('\n');
    }
    s
}

/// The counts of the table: reproduced, explained by kind of cause, not explained.
pub fn counts(rows: &[TableRow]) -> (usize, BTreeMap<&'static str, usize>, usize) {
    let reproduced = rows.iter().filter(|r| r.verdict == "reproduced").count();
    let mut by_cause = BTreeMap::new();
    for r in rows.iter().filter(|r| r.verdict == "explained") {
        *by_cause.entry(r.cause.unwrap_or("?")).or_insert(0) += 1;
    }
    let not = rows.iter().filter(|r| r.verdict == "not explained").count();
    (reproduced, by_cause, not)
}

/// The table as Markdown, with the real counts and the recursion model.
pub fn to_markdown(rep: &Reproduction) -> String {
    let rows = &rep.rows;
    let (reproduced, by_cause, not) = counts(rows);
    let explained: usize = by_cause.values().sum();
    let causes: Vec<String> = by_cause.iter().map(|(k, v)| format!("{v} {k}")).collect();
    let derived = rows
        .iter()
        .filter(|r| r.printed.source != "printed")
        .count();
    let adopted = &rep.rules[rep.adopted];
    let ties = rep
        .rules
        .iter()
        .filter(|r| r.rows_predicted == adopted.rows_predicted)
        .count();
    let mut s = format!(
        "# The thesis's tables, reproduced\n\n{} printed results of sections 4 and 5 in the table ({derived} of them stated in the text or derived from it, see `source`): {reproduced} reproduced, {explained} explained ({}), {not} not explained. Besides these, the thesis prints {} MATLAB times (seconds): {}; they are not reproduced here (screwkin's own times are in `timings.csv`, from `cargo bench`).\n\nReproduced: every entry of ours, displayed as MATLAB's `format short` displays it (four decimals), is the printed number. Explained: a named hypothesis (a sign typo with its evidence, a different input, the unconverged recursion under the one adopted stopping rule, a matrix that follows a printed angle, a copy of an earlier row or column) computes a value that displays as every printed digit (`predicted`). Not explained: every hypothesis tried is listed with the value it predicts. Ours is shown with two more decimals than the thesis prints. Angles in degrees, lengths in cm.\n\nThe recursion's stopping rule (one for every experiment and walk step; the thesis does not print it): of {} candidate rules (`thesis_recursion_model.csv`), {ties} predict the most printed rows of 4.2.5, 4.2.6, 4.3 and 5, {}, of which {} the converged recursion does not reproduce; the first of them in the list is adopted: **{}**. Rows that some other rule predicts but the adopted one does not say so in their explanation.\n\n| {} |\n|{}\n",
        rows.len(),
        causes.join(", "),
        rep.times.len(),
        rep.times
            .iter()
            .map(|(k, v)| format!("{k}: {v}"))
            .collect::<Vec<_>>()
            .join(", "),
        rep.rules.len(),
        adopted.rows_predicted,
        adopted.beyond_converged,
        adopted.name,
        HEADER.join(" | "),
        "---|".repeat(HEADER.len()),
    );
    for r in rows {
        let c = cells(r).map(|x| x.replace('|', "\\|"));
        s.push_str(&format!("| {} |\n", c.join(" | ")));
    }
    s
}

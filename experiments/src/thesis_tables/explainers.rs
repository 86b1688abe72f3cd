//! The explainers of a thesis mismatch: a list of named hypotheses, tried in order on a row
//! that does not reproduce. Each names a concrete change to the computation or the printout
//! and computes the value under it ([`Prediction`]); [`explain`] accepts the first whose
//! value, displayed as MATLAB's `format short` displays it, is every printed digit
//! ([`shows_all`]). A hypothesis cannot accept a value that does not match: the check is
//! made once, here, for all of them. Each is a plain function of one [`Case`], tested below
//! on a case it must explain and on cases it must reject (a last digit changed, a value off
//! its prediction, a sign flip without evidence).
//!
//! A row no hypothesis predicts is "not explained", and its text lists every hypothesis that
//! made a prediction for it, with the value predicted.

use super::printed::{
    displayed, entries, is_iterative, key, shown, shows_all, Alternatives, Printed, MAX_PASSES,
};
use crate::thesis_data::thesis;
use screwkin::backend::Nalgebra;
use screwkin::lie::LieGroup;
use screwkin::robonova::model::robonova_right_leg;

/// What an explainer sees: one printed quantity, its values, ours, and the table around it.
pub(crate) struct Case<'a> {
    /// The printed quantity.
    pub p: &'a Printed,
    /// Its printed values, parsed.
    pub values: &'a [f64],
    /// Our values (the converged recursion, the inputs as given).
    pub ours: &'a [f64],
    /// The row's key in the scenario tables.
    pub key: &'a str,
    /// Every printed row of the table with its parsed values.
    pub all: &'a [(Printed, Vec<f64>)],
    /// Our values under the alternative hypotheses.
    pub alt: &'a Alternatives,
}

/// The kind of cause a hypothesis names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Cause {
    /// The printout has some entries with the wrong sign (with evidence that it is a typo).
    SignTypo,
    /// The computation used another input than the text gives.
    DifferentInput,
    /// The recursion stopped, by the adopted rule, before it converged.
    UnconvergedRecursion,
    /// The printout repeats another row.
    CopiedRow,
    /// The printout repeats another matrix's translation column.
    CopiedColumn,
    /// The printout exchanges rows and columns, or axes.
    Transcription,
    /// The computation fed back values rounded as MATLAB displays them.
    Rounding,
    /// The value follows from another printed value (itself explained or not).
    FollowsPrinted,
}

impl Cause {
    /// The word of the table's `cause` column.
    pub fn as_str(&self) -> &'static str {
        match self {
            Cause::SignTypo => "sign typo",
            Cause::DifferentInput => "different input",
            Cause::UnconvergedRecursion => "unconverged recursion",
            Cause::CopiedRow => "copied row",
            Cause::CopiedColumn => "copied column",
            Cause::Transcription => "transcription",
            Cause::Rounding => "rounding",
            Cause::FollowsPrinted => "follows a printed value",
        }
    }
}

/// A hypothesis's prediction: its kind of cause, what it says, and the value it computes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Prediction {
    /// The kind of cause.
    pub cause: Cause,
    /// The hypothesis and its evidence, in words.
    pub text: String,
    /// The value the hypothesis computes for the row (row-major).
    pub predicted: Vec<f64>,
}

/// A named explainer.
pub(crate) struct Explainer {
    /// Its name.
    pub name: &'static str,
    /// The hypothesis: its prediction for the case, if it makes one.
    pub predict: fn(&Case) -> Option<Prediction>,
}

/// The explainers, in the order they are tried.
pub(crate) const EXPLAINERS: [Explainer; 9] = [
    Explainer {
        name: "unconverged recursion (the adopted rule)",
        predict: unconverged_recursion,
    },
    Explainer {
        name: "reached point for the unreachable target",
        predict: reached_point_for_target,
    },
    Explainer {
        name: "lateral point below the sole",
        predict: lateral_point_below_sole,
    },
    Explainer {
        name: "walk's h7 as described",
        predict: walk_h7_as_described,
    },
    Explainer {
        name: "sign typo",
        predict: sign_typo,
    },
    Explainer {
        name: "matrix of the printed angle",
        predict: matrix_of_printed_angle,
    },
    Explainer {
        name: "copied row",
        predict: copied_row,
    },
    Explainer {
        name: "copied translation column",
        predict: copied_translation_column,
    },
    Explainer {
        name: "sign typo on the walk with h7 as described",
        predict: sign_typo_with_h7_as_described,
    },
];

/// The first prediction that displays as every printed digit, or the list of predictions
/// tried (each with its value) when none does.
pub(crate) fn explain(case: &Case) -> Result<Prediction, String> {
    let mut tried = Vec::new();
    for e in &EXPLAINERS {
        if let Some(mut pred) = (e.predict)(case) {
            if shows_all(&pred.predicted, &case.p.printed) {
                let also = also_predicted_by(case, e.name);
                if !also.is_empty() {
                    pred.text
                        .push_str(&format!(" (also predicted by: {})", also.join(", ")));
                }
                return Ok(pred);
            }
            tried.push(format!(
                "{} predicts {}",
                e.name,
                displayed_all(&pred.predicted)
            ));
        }
    }
    for (name, pred) in further_hypotheses(case) {
        // An exchange of rows, columns or axes in the printout is a sign pattern without
        // evidence of its own: recorded, never accepted.
        if pred.cause != Cause::Transcription && shows_all(&pred.predicted, &case.p.printed) {
            return Ok(pred);
        }
        tried.push(format!(
            "{name} predicts {}",
            displayed_all(&pred.predicted)
        ));
    }
    Err(unexplained(case, &tried))
}

/// The names of the other explainers whose predictions also display as every printed digit
/// (besides the one accepted, `accepted`).
pub(crate) fn also_predicted_by(case: &Case, accepted: &str) -> Vec<&'static str> {
    EXPLAINERS
        .iter()
        .filter(|e| e.name != accepted)
        .filter(|e| (e.predict)(case).is_some_and(|p| shows_all(&p.predicted, &case.p.printed)))
        .map(|e| e.name)
        .collect()
}

/// Hypotheses tried on the rows the others leave: for a pose whose translation column
/// reproduces but whose rotation does not (\[71\]), the rotation block transposed (rows and
/// columns exchanged), and the same angle about the y or the z axis instead of x (axes
/// exchanged); for the recursion of 4.2.5, the orientation fed back as MATLAB displays it
/// (each entry rounded to four decimals, then made a rotation again) until it settles.
pub(crate) fn further_hypotheses(c: &Case) -> Vec<(&'static str, Prediction)> {
    let mut out = Vec::new();
    let o = c.ours;
    let t = [3usize, 7, 11];
    if o.len() == 16 && t.iter().all(|&i| displayed(c.values[i]) == displayed(o[i])) {
        let mut transposed = o.to_vec();
        for i in 0..3 {
            for j in 0..3 {
                transposed[4 * i + j] = o[4 * j + i];
            }
        }
        out.push((
            "the rotation block transposed",
            Cause::Transcription,
            transposed,
        ));
        // The angle of our rotation about x, put about y and about z.
        let phi = o[9].atan2(o[5]);
        let (cs, sn) = (phi.cos(), phi.sin());
        let about_y = [cs, 0.0, sn, 0.0, 1.0, 0.0, -sn, 0.0, cs];
        let about_z = [cs, -sn, 0.0, sn, cs, 0.0, 0.0, 0.0, 1.0];
        for (name, r) in [
            ("the same angle about y (axes exchanged)", about_y),
            ("the same angle about z (axes exchanged)", about_z),
        ] {
            let mut m = o.to_vec();
            for i in 0..3 {
                for j in 0..3 {
                    m[4 * i + j] = r[3 * i + j];
                }
            }
            out.push((name, Cause::Transcription, m));
        }
    }
    if matches!(c.p.section.as_str(), "4.2.3" | "4.2.4" | "4.2.5" | "4.2.6") {
        if let Some(v) = c.alt.swapped.get(c.key) {
            out.push((
                "the other sagittal target (4.2.3 and 4.2.4 exchanged)",
                Cause::DifferentInput,
                v.clone(),
            ));
        }
    }
    if c.p.section == "4.2.5" {
        if let Some(v) = rounded_feedback(c.p) {
            out.push((
                "the orientation fed back as displayed (four decimals)",
                Cause::Rounding,
                v,
            ));
        }
    }
    out.into_iter()
        .map(|(name, cause, predicted)| {
            (
                name,
                Prediction {
                    cause,
                    text: format!("{name}: {}", shown(&predicted, 6)),
                    predicted,
                },
            )
        })
        .collect()
}

/// The 4.2.5 recursion with each pass's orientation rounded to four decimals (as MATLAB's
/// display shows it) before it is fed back, run until the rounded orientation repeats (at
/// most 40 passes); the value of `p` (theta2, theta3 or their matrices) at the end.
fn rounded_feedback(p: &Printed) -> Option<Vec<f64>> {
    use screwkin::lie::SO3;
    use screwkin::robonova::thesis_ik::sagittal_pass;
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    let target = nalgebra::Vector3::from(thesis().ok()?.target("4.2.5").ok()?);
    let round = |x: f64| (x * 1e4).round() / 1e4;
    let mut rotation = leg.home().rotation().clone();
    let mut pass = sagittal_pass(&leg, &target, rotation.clone()).ok()?;
    for _ in 0..40 {
        let rows = pass.reached.rotation().rows().map(|r| r.map(round));
        let next = SO3::from_matrix_with_tolerance(rows, 1e-3).ok()?;
        let settled = next.max_abs_diff(&rotation) == 0.0;
        rotation = next;
        pass = sagittal_pass(&leg, &target, rotation.clone()).ok()?;
        if settled {
            break;
        }
    }
    let m4 = |g: &screwkin::lie::SE3<Nalgebra<f64>>| -> Vec<f64> {
        g.rows().iter().flatten().copied().collect()
    };
    match p.quantity.as_str() {
        "theta2_deg" => Some(vec![pass.theta_a.to_degrees()]),
        "theta3_deg" => Some(vec![pass.theta_b.to_degrees()]),
        "exp(xi2 theta2)" => Some(m4(&pass.exp_a)),
        "exp(xi3 theta3)" => Some(m4(&pass.exp_b)),
        "g(theta)" => Some(m4(&pass.reached)),
        _ => None,
    }
}

fn displayed_all(v: &[f64]) -> String {
    format!(
        "[{}]",
        v.iter()
            .map(|x| displayed(*x))
            .collect::<Vec<_>>()
            .join(" ")
    )
}

/// Explainer: the recursion stopped by the adopted rule (one rule for every experiment and
/// walk step, the recursion model of the table).
pub(crate) fn unconverged_recursion(c: &Case) -> Option<Prediction> {
    if !is_iterative(&c.p.section) {
        return None;
    }
    let v = c.alt.model.get(c.key)?;
    (v.as_slice() != c.ours).then(|| Prediction {
        cause: Cause::UnconvergedRecursion,
        text: format!(
            "the recursion stopped by the adopted rule ({}) before converging: it gives {}; converged: {}",
            c.alt.model_name,
            shown(v, 6),
            shown(c.ours, 6)
        ),
        predicted: v.clone(),
    })
}

/// Explainer: the value computed from the point the foot reaches instead of the unreachable
/// target.
pub(crate) fn reached_point_for_target(c: &Case) -> Option<Prediction> {
    let v = c.alt.reached.get(c.key)?;
    (v.as_slice() != c.ours).then(|| Prediction {
        cause: Cause::DifferentInput,
        text: format!(
            "computed from the point the foot reaches instead of the unreachable target: {}",
            shown(v, 6)
        ),
        predicted: v.clone(),
    })
}

/// Explainer: the lateral plane's second point (the virtual ankle roll's, eqs.
/// \[53\]-\[56\]) taken 1 cm below the sole instead of above it.
pub(crate) fn lateral_point_below_sole(c: &Case) -> Option<Prediction> {
    let v = c.alt.below.get(c.key)?;
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    let below = leg
        .home()
        .act(&nalgebra::Vector3::from(super::printed::BELOW_SOLE_CM));
    let theta5 = super::printed::key("4.2.1", "56", "theta5_deg");
    let same = c.alt.below.get(&theta5)? == c.alt.converged.get(&theta5)?;
    (v.as_slice() != c.ours).then(|| Prediction {
        cause: Cause::DifferentInput,
        text: format!(
            "computed with the virtual ankle roll's point below the sole, ({}, {}, {}), instead of above it: {}; theta5 [56] is {} either way",
            below.x,
            below.y,
            below.z,
            shown(v, 6),
            if same { "the same" } else { "not the same" }
        ),
        predicted: v.clone(),
    })
}

/// Explainer: the walk's seventh position as the text ("forward", eq. \[118\]) and the
/// state \[119\] describe it, not as \[105\] prints it.
pub(crate) fn walk_h7_as_described(c: &Case) -> Option<Prediction> {
    if c.p.section != "5" {
        return None;
    }
    let v = c.alt.h7.get(c.key)?;
    let data = thesis().ok()?;
    let (h7, printed) = (data.h7_as_described, data.walk.get(6)?);
    (v.as_slice() != c.ours).then(|| Prediction {
        cause: Cause::DifferentInput,
        text: format!(
            "the walk computed with h7 = ({}, {}, {}) as the text ('forward') and the state [119] describe it, not ({}, {}, {}) as [105] prints it: {}",
            h7[0],
            h7[1],
            h7[2],
            printed[0],
            printed[1],
            printed[2],
            shown(v, 6)
        ),
        predicted: v.clone(),
    })
}

/// The entries of `reference` whose sign the printout flips: both nonzero as displayed,
/// opposite signs, the same magnitude as displayed.
fn flipped_entries(printed: &[f64], reference: &[f64]) -> Vec<usize> {
    (0..printed.len().min(reference.len()))
        .filter(|&i| {
            let (p, r) = (printed[i], reference[i]);
            displayed(r.abs()) != "0.0000"
                && p.signum() != r.signum()
                && displayed(p.abs()) == displayed(r.abs())
        })
        .collect()
}

/// The evidence that a sign flip of the entries `idx` of `reference` is a typo of the
/// printout, not a value the computation produced: another printed quantity that uses the
/// unflipped value, or a printed value that is impossible with the flip.
fn typo_evidence(c: &Case, reference: &[f64], idx: &[usize]) -> Option<String> {
    let p = c.p;
    let mut flipped = reference.to_vec();
    for &i in idx {
        flipped[i] = -flipped[i];
    }
    // (a) A matrix whose printed rotation block is not a rotation, while the unflipped is.
    if p.shape == [4, 4] {
        let dev = |m: &[f64]| {
            let r = |i: usize, j: usize| m[4 * i + j];
            let mut worst = 0.0f64;
            for a in 0..3 {
                for b in 0..3 {
                    let dot: f64 = (0..3).map(|k| r(k, a) * r(k, b)).sum();
                    worst = worst.max((dot - if a == b { 1.0 } else { 0.0 }).abs());
                }
            }
            worst
        };
        if dev(&flipped) > 1e-2 && dev(reference) < 1e-3 {
            return Some(format!(
                "with the printed sign the rotation block is not a rotation (max |R^T R - I| = {:.3}), with ours it is",
                dev(&flipped)
            ));
        }
        // (b) The translation column, unflipped, is the target the text gives.
        let t = thesis().ok()?.target(&p.section).ok()?;
        let column = [reference[3], reference[7], reference[11]];
        if idx.iter().all(|i| [3, 7, 11].contains(i))
            && column
                .iter()
                .zip(t)
                .all(|(a, b)| displayed(*a) == displayed(b))
        {
            return Some(format!(
                "the unflipped translation is the target the text gives, ({}, {}, {})",
                t[0], t[1], t[2]
            ));
        }
    }
    // (c) A printed theta whose matrix exp(xi theta), printed in the same section, reproduces
    // with the unflipped angle.
    if let Some(n) = p
        .quantity
        .strip_prefix("theta")
        .and_then(|q| q.strip_suffix("_deg"))
    {
        let matrix = format!("exp(xi{n} theta{n})");
        let later = c
            .all
            .iter()
            .find(|(o, _)| o.section == p.section && o.quantity == matrix)?;
        let ours =
            c.alt
                .converged
                .get(&key(&later.0.section, &later.0.equation, &later.0.quantity))?;
        if shows_all(ours, &later.0.printed) {
            return Some(format!(
                "the matrix {} printed in [{}] reproduces with the unflipped angle",
                matrix, later.0.equation
            ));
        }
    }
    // (d) A vector u or v whose theta, printed in the same equation, reproduces ours, while
    // the angle computed from the printed u and v does not.
    if p.shape == [3] && (p.quantity.starts_with('u') || p.quantity.starts_with('v')) {
        let suffix = &p.quantity[1..];
        let row = |q: &str| {
            c.all.iter().find(|(o, _)| {
                o.section == p.section && o.equation == p.equation && o.quantity == q
            })
        };
        let (u, v) = (row(&format!("u{suffix}"))?, row(&format!("v{suffix}"))?);
        let theta = c.all.iter().find(|(o, _)| {
            o.section == p.section && o.equation == p.equation && o.quantity.starts_with("theta")
        })?;
        let joint: usize = theta.0.quantity[5..6].parse().ok()?;
        let axis = robonova_right_leg::<Nalgebra<f64>>()
            .joint(joint - 1)
            .ok()?
            .twist
            .w;
        let angle = |u: &[f64], v: &[f64]| {
            let (u, v) = (
                nalgebra::Vector3::from_column_slice(u),
                nalgebra::Vector3::from_column_slice(v),
            );
            let (u, v) = (u - axis * axis.dot(&u), v - axis * axis.dot(&v));
            axis.dot(&u.cross(&v)).atan2(u.dot(&v)).to_degrees()
        };
        // The printed vectors carry four decimals, so the angle computed from them is good to
        // about 1e-3 degrees: the unflipped one must agree with the printed theta to 0.01,
        // the printed one differ from it by more than 0.1.
        let from_printed = angle(&u.1, &v.1);
        let unflipped = angle(
            if p.quantity.starts_with('u') {
                reference
            } else {
                &u.1
            },
            if p.quantity.starts_with('v') {
                reference
            } else {
                &v.1
            },
        );
        let printed_theta = theta.1.first().copied()?;
        if (unflipped - printed_theta).abs() < 0.01 && (from_printed - printed_theta).abs() > 0.1 {
            return Some(format!(
                "{} printed in [{}] is the angle of the unflipped vector; the printed {} and {} give {}",
                theta.0.quantity,
                theta.0.equation,
                u.0.quantity,
                v.0.quantity,
                displayed(from_printed)
            ));
        }
    }
    None
}

fn sign_typo_against(c: &Case, reference: &[f64], label: &str) -> Option<Prediction> {
    let idx = flipped_entries(c.values, reference);
    if idx.is_empty() {
        return None;
    }
    let mut predicted = reference.to_vec();
    for &i in &idx {
        predicted[i] = -predicted[i];
    }
    let evidence = typo_evidence(c, reference, &idx)?;
    let which = if idx.len() == c.values.len() {
        "the whole value".to_string()
    } else {
        format!("entries {}", entries(c.p, &idx))
    };
    Some(Prediction {
        cause: Cause::SignTypo,
        text: format!("{which} printed with the wrong sign{label}; evidence: {evidence}"),
        predicted,
    })
}

/// Explainer: a sign typo in the printout of our value, accepted only with its evidence.
pub(crate) fn sign_typo(c: &Case) -> Option<Prediction> {
    sign_typo_against(c, c.ours, "")
}

/// Explainer: a sign typo in the printout of the value the walk gives with h7 as described.
pub(crate) fn sign_typo_with_h7_as_described(c: &Case) -> Option<Prediction> {
    if c.p.section != "5" {
        return None;
    }
    let v = c.alt.h7.get(c.key)?;
    if v.as_slice() == c.ours {
        return None;
    }
    sign_typo_against(c, v, " (on the walk with h7 as described)")
}

/// Explainer: a joint's matrix `exp(xi_N theta_N)` computed from the angle `theta_N` as the
/// thesis prints it in the same equation (the matrix follows the printed angle, whatever
/// explains the angle).
pub(crate) fn matrix_of_printed_angle(c: &Case) -> Option<Prediction> {
    let n: usize =
        c.p.quantity
            .strip_prefix("exp(xi")?
            .split(' ')
            .next()?
            .parse()
            .ok()?;
    let theta = format!("theta{n}_deg");
    let (row, values) = c.all.iter().find(|(o, _)| {
        o.section == c.p.section && o.equation == c.p.equation && o.quantity == theta
    })?;
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    let g = leg
        .joint(n.checked_sub(1)?)
        .ok()?
        .twist
        .exp(values.first()?.to_radians());
    let predicted: Vec<f64> = g.rows().iter().flatten().copied().collect();
    let angle = row.printed.first()?;
    (predicted.as_slice() != c.ours).then(|| Prediction {
        cause: Cause::FollowsPrinted,
        text: format!(
            "the matrix of the angle printed beside it, {} = {} deg ([{}]): {}",
            theta,
            angle,
            row.equation,
            shown(&predicted, 6)
        ),
        predicted,
    })
}

/// The rows of the table before `p` (a copy repeats an earlier printout, not a later one).
fn earlier<'a>(c: &'a Case) -> &'a [(Printed, Vec<f64>)] {
    let at = c
        .all
        .iter()
        .position(|(o, _)| {
            o.section == c.p.section && o.equation == c.p.equation && o.quantity == c.p.quantity
        })
        .unwrap_or(c.all.len());
    &c.all[..at]
}

/// Explainer: the printed values repeat, digit for digit, those of an earlier equation's row
/// of the same kind.
pub(crate) fn copied_row(c: &Case) -> Option<Prediction> {
    let p = c.p;
    let kind = |q: &str| q.split_whitespace().skip(1).collect::<Vec<_>>().join(" ");
    earlier(c).iter().find_map(|(other, other_values)| {
        let same_kind = other.quantity == p.quantity
            || (p.section == "5" && kind(&other.quantity) == kind(&p.quantity));
        (other.equation != p.equation && same_kind && other.printed == p.printed).then(|| {
            Prediction {
                cause: Cause::CopiedRow,
                text: format!(
                    "the printout repeats [{}] ({}) digit for digit; ours for this row is {}",
                    other.equation,
                    other.quantity,
                    shown(c.ours, 6)
                ),
                predicted: other_values.clone(),
            }
        })
    })
}

/// Explainer: a matrix whose rotation block is ours and whose translation column repeats the
/// one printed for an earlier matrix of the same section.
pub(crate) fn copied_translation_column(c: &Case) -> Option<Prediction> {
    let p = c.p;
    if c.values.len() != 16 {
        return None;
    }
    let t = [3usize, 7, 11];
    earlier(c).iter().find_map(|(other, other_values)| {
        if other.section != p.section || other.quantity == p.quantity || other_values.len() != 16 {
            return None;
        }
        let mut predicted = c.ours.to_vec();
        for &i in &t {
            predicted[i] = other_values[i];
        }
        shows_all(&predicted, &p.printed).then(|| Prediction {
            cause: Cause::CopiedColumn,
            text: format!(
                "the rotation block is ours; the translation column repeats the one printed for [{}] ({}), while ours is {}",
                other.equation,
                other.quantity,
                shown(&[c.ours[3], c.ours[7], c.ours[11]], 6)
            ),
            predicted,
        })
    })
}

/// A row no hypothesis predicts: "not explained", with what each hypothesis predicted, and
/// for a recursive result the nearest fixed pass counts.
pub(crate) fn unexplained(c: &Case, tried: &[String]) -> String {
    let mut parts: Vec<String> = tried.to_vec();
    if is_iterative(&c.p.section) {
        let path: Vec<(usize, &Vec<f64>)> = c
            .alt
            .by_passes
            .iter()
            .filter_map(|(n, vals)| vals.get(c.key).map(|v| (*n, v)))
            .collect();
        let hits: Vec<String> = path
            .iter()
            .filter(|(_, v)| shows_all(v, &c.p.printed))
            .map(|(n, _)| n.to_string())
            .collect();
        if hits.is_empty() {
            let first: Vec<String> = path
                .iter()
                .take(6)
                .map(|(n, v)| format!("{n}: {}", displayed_all(v)))
                .collect();
            parts.push(format!(
                "a fixed count of passes (none of 1 to {MAX_PASSES} predicts it; the first: {})",
                first.join(", ")
            ));
        } else {
            parts.push(format!(
                "a fixed count of {} pass(es) predicts it, but that rule is not the one adopted for every experiment and step (it predicts fewer rows in all)",
                hits.join(", ")
            ));
        }
        // A scalar outside the whole path of the recursion, from its first pass to its limit.
        if c.values.len() == 1 && !path.is_empty() {
            let along: Vec<f64> = path.iter().map(|(_, v)| v[0]).chain([c.ours[0]]).collect();
            let (lo, hi) = along
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
            let x = c.values[0];
            if x < lo - 0.5e-4 || x > hi + 0.5e-4 {
                parts.push(format!(
                    "the printed value lies outside the recursion's whole path (from pass 1, {}, to its limit, {}): no stopping rule gives it",
                    displayed(path[0].1[0]),
                    displayed(c.ours[0])
                ));
            }
        }
        // A walk state whose printed r5 is not the printed foot position of the same state.
        if c.p.quantity.ends_with("axis points r1..r5") && c.values.len() == 15 {
            let foot_q = c.p.quantity.replace("axis points r1..r5", "foot pose");
            if let Some((_, foot)) = c
                .all
                .iter()
                .find(|(o, _)| o.equation == c.p.equation && o.quantity == foot_q)
            {
                let r5 = &c.values[12..15];
                let f = [foot[3], foot[7], foot[11]];
                if r5.iter().zip(f).any(|(a, b)| displayed(*a) != displayed(b)) {
                    parts.push(format!(
                        "the printed r5 {} is not the printed foot position {} of the same state (in ours they are one point, the foot on the ankle roll's axis): no computation of the state gives both",
                        displayed_all(r5),
                        displayed_all(&f)
                    ));
                }
            }
        }
    }
    if c.values.len() == 16 {
        let t = [3usize, 7, 11];
        if t.iter()
            .all(|&i| displayed(c.values[i]) == displayed(c.ours[i]))
        {
            parts.push("the translation column reproduces; the rotation block does not".into());
        }
    }
    if parts.is_empty() {
        "not explained: no hypothesis makes a prediction for this row".to_string()
    } else {
        format!("not explained; tried: {}", parts.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    fn printed(
        section: &str,
        equation: &str,
        quantity: &str,
        values: &[&str],
        shape: &[usize],
    ) -> Printed {
        Printed {
            section: section.into(),
            equation: equation.into(),
            quantity: quantity.into(),
            printed: values.iter().map(|s| s.to_string()).collect(),
            shape: shape.to_vec(),
            source: "printed".into(),
        }
    }

    fn alternatives() -> Alternatives {
        Alternatives {
            reached: BTreeMap::new(),
            h7: BTreeMap::new(),
            below: BTreeMap::new(),
            model: BTreeMap::new(),
            model_name: "a fixed 3 passes".into(),
            by_passes: vec![],
            converged: BTreeMap::new(),
            swapped: BTreeMap::new(),
        }
    }

    fn case<'a>(
        p: &'a Printed,
        values: &'a [f64],
        ours: &'a [f64],
        alt: &'a Alternatives,
        all: &'a [(Printed, Vec<f64>)],
    ) -> Case<'a> {
        Case {
            p,
            values,
            ours,
            key: "k",
            all,
            alt,
        }
    }

    #[test]
    fn a_prediction_is_accepted_only_when_every_printed_digit_matches() {
        let p = printed("4.2.5", "86", "theta2_deg", &["49.8092"], &[1]);
        let mut alt = alternatives();
        alt.model.insert("k".into(), vec![49.809_24]);
        let ours = [49.807429];
        assert_eq!(
            explain(&case(&p, &[49.8092], &ours, &alt, &[]))
                .unwrap()
                .cause,
            Cause::UnconvergedRecursion
        );
        // The last digit changed: the same hypothesis now predicts a value that does not match.
        let q = printed("4.2.5", "86", "theta2_deg", &["49.8093"], &[1]);
        let err = explain(&case(&q, &[49.8093], &ours, &alt, &[])).unwrap_err();
        assert!(
            err.starts_with("not explained; tried: unconverged recursion"),
            "{err}"
        );
        assert!(err.contains("[49.8092]"), "{err}");
    }

    #[test]
    fn the_recursion_applies_to_the_iterative_sections_only() {
        let p = printed("4.2.3", "70", "theta3_deg", &["1"], &[1]);
        let mut alt = alternatives();
        alt.model.insert("k".into(), vec![1.0]);
        assert!(unconverged_recursion(&case(&p, &[1.0], &[2.0], &alt, &[])).is_none());
    }

    #[test]
    fn inputs_changed_predict_only_their_values() {
        let p = printed("4.1.2", "36", "v", &["19", "0", "0"], &[3]);
        let mut alt = alternatives();
        alt.reached.insert("k".into(), vec![19.0, 0.0, 0.0]);
        let ours = [20.0, 0.0, 0.0];
        let e = explain(&case(&p, &[19.0, 0.0, 0.0], &ours, &alt, &[])).unwrap();
        assert_eq!(e.cause, Cause::DifferentInput);
        assert_eq!(e.predicted, vec![19.0, 0.0, 0.0]);
        let q = printed("4.1.2", "36", "v", &["19.001", "0", "0"], &[3]);
        assert!(explain(&case(&q, &[19.001, 0.0, 0.0], &ours, &alt, &[])).is_err());
        // h7 as described only for the walk.
        let mut alt = alternatives();
        alt.h7.insert("k".into(), vec![1.0]);
        let w = printed("4.3", "99", "theta4_deg", &["1"], &[1]);
        assert!(walk_h7_as_described(&case(&w, &[1.0], &[2.0], &alt, &[])).is_none());
    }

    #[test]
    fn a_sign_flip_needs_its_evidence() {
        // theta2 printed with the wrong sign, and exp(xi2 theta2) printed beside it reproduces
        // with ours: a typo.
        let theta = printed("4.2.4", "78", "theta2_deg", &["27.2281"], &[1]);
        let matrix = printed("4.2.4", "79", "exp(xi2 theta2)", &["1"], &[1]);
        let mut alt = alternatives();
        alt.converged
            .insert(key("4.2.4", "79", "exp(xi2 theta2)"), vec![1.0]);
        let all = vec![(theta.clone(), vec![27.2281]), (matrix.clone(), vec![1.0])];
        let e = explain(&case(&theta, &[27.2281], &[-27.228123], &alt, &all)).unwrap();
        assert_eq!(e.cause, Cause::SignTypo);
        assert!(
            e.text.contains("reproduces with the unflipped angle"),
            "{}",
            e.text
        );
        // Without the matrix (no evidence), the same flip is not explained.
        let alone = vec![(theta.clone(), vec![27.2281])];
        assert!(explain(&case(&theta, &[27.2281], &[-27.228123], &alt, &alone)).is_err());
        // And when the matrix does not reproduce with ours, neither.
        let mut wrong = alternatives();
        wrong
            .converged
            .insert(key("4.2.4", "79", "exp(xi2 theta2)"), vec![0.5]);
        assert!(explain(&case(&theta, &[27.2281], &[-27.228123], &wrong, &all)).is_err());
    }

    #[test]
    fn a_rotation_block_that_is_not_a_rotation_is_evidence() {
        let rows = [
            "1", "0", "0", "2.5", "0", "0.9877", "0.1566", "5", "0", "0.1566", "0.9877", "-15",
            "0", "0", "0", "1",
        ];
        let p = printed("4.2.5", "88", "g(theta)", &rows, &[4, 4]);
        let values: Vec<f64> = rows.iter().map(|s| s.parse().unwrap()).collect();
        let mut ours = values.clone();
        ours[6] = -0.156600187;
        ours[5] = 0.98766208;
        ours[10] = 0.98766208;
        let alt = alternatives();
        let e = sign_typo(&case(&p, &values, &ours, &alt, &[])).unwrap();
        assert!(shows_all(&e.predicted, &p.printed));
        assert!(e.text.contains("not a rotation"), "{}", e.text);
        // A flipped translation entry whose unflipped column is the 4.2.5 target (2.5, 5,
        // -15): evidence; the same flip when the column is not the target: none.
        let q = printed(
            "4.2.5",
            "88",
            "g(theta)",
            &[
                "1", "0", "0", "2.5", "0", "0.9877", "-0.1566", "-5", "0", "0.1566", "0.9877",
                "-15", "0", "0", "0", "1",
            ],
            &[4, 4],
        );
        let moved: Vec<f64> = q.printed.iter().map(|s| s.parse().unwrap()).collect();
        let mut ours2 = ours.clone();
        ours2[7] = 5.0;
        let e = sign_typo(&case(&q, &moved, &ours2, &alt, &[])).unwrap();
        assert!(e.text.contains("the target the text gives"), "{}", e.text);
        let mut q4 = q.clone();
        q4.printed[7] = "-4".into();
        let mut moved4 = moved.clone();
        moved4[7] = -4.0;
        let mut ours4 = ours.clone();
        ours4[7] = 4.0;
        assert!(sign_typo(&case(&q4, &moved4, &ours4, &alt, &[])).is_none());
    }

    #[test]
    fn copies_need_the_same_digits_of_another_equation() {
        let alt = alternatives();
        let p = printed("4.3", "1", "g(theta)", &["1", "2", "3"], &[3]);
        let other = printed("4.3", "2", "g(theta)", &["1", "2", "3"], &[3]);
        let all = vec![(other.clone(), vec![1.0, 2.0, 3.0])];
        let e = explain(&case(&p, &[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0], &alt, &all)).unwrap();
        assert_eq!(e.cause, Cause::CopiedRow);
        let mut changed = other.clone();
        changed.printed[2] = "3.0001".into();
        let all = vec![(changed, vec![1.0, 2.0, 3.0001])];
        assert!(explain(&case(&p, &[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0], &alt, &all)).is_err());
        // The same equation is never its own copy.
        let all = vec![(p.clone(), vec![1.0, 2.0, 3.0])];
        assert!(copied_row(&case(&p, &[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0], &alt, &all)).is_none());
    }

    #[test]
    fn explainers_have_distinct_names_and_causes_have_words() {
        let mut names: Vec<&str> = EXPLAINERS.iter().map(|e| e.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), EXPLAINERS.len());
        for c in [
            Cause::SignTypo,
            Cause::DifferentInput,
            Cause::UnconvergedRecursion,
            Cause::CopiedRow,
            Cause::CopiedColumn,
            Cause::Transcription,
            Cause::Rounding,
        ] {
            assert!(!c.as_str().is_empty());
        }
    }

    #[test]
    fn further_hypotheses_on_a_pose_whose_translation_reproduces() {
        // Ours: a rotation about x by 10 deg; the printout: the same rotation transposed.
        let (c, s) = (10f64.to_radians().cos(), 10f64.to_radians().sin());
        let ours = [
            1.0, 0.0, 0.0, 2.5, 0.0, c, -s, 5.0, 0.0, s, c, -15.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let shown: Vec<String> = [
            1.0, 0.0, 0.0, 2.5, 0.0, c, s, 5.0, 0.0, -s, c, -15.0, 0.0, 0.0, 0.0, 1.0,
        ]
        .iter()
        .map(|x| displayed(*x))
        .collect();
        let strs: Vec<&str> = shown.iter().map(String::as_str).collect();
        let p = printed("4.2.3", "71", "g(theta)", &strs, &[4, 4]);
        let values: Vec<f64> = shown.iter().map(|x| x.parse().unwrap()).collect();
        let alt = alternatives();
        // A transposition is a sign pattern without evidence: recorded, not accepted.
        let err = explain(&case(&p, &values, &ours, &alt, &[])).unwrap_err();
        assert!(
            err.contains("the rotation block transposed predicts"),
            "{err}"
        );
        // The thesis's [71] (a rotation about y by 5 deg): no further hypothesis predicts it.
        let y5: Vec<String> = [
            "0.9962", "0", "0.0872", "2.5", "0", "1", "0", "5", "-0.0872", "0", "0.9962", "-15",
            "0", "0", "0", "1",
        ]
        .iter()
        .map(|x| x.to_string())
        .collect();
        let strs: Vec<&str> = y5.iter().map(String::as_str).collect();
        let q = printed("4.2.3", "71", "g(theta)", &strs, &[4, 4]);
        let qv: Vec<f64> = y5.iter().map(|x| x.parse().unwrap()).collect();
        let err = explain(&case(&q, &qv, &ours, &alt, &[])).unwrap_err();
        assert!(
            err.contains("the rotation block transposed predicts"),
            "{err}"
        );
        assert!(err.contains("about y"), "{err}");
    }

    #[test]
    fn the_lateral_point_below_the_sole_predicts_from_its_scenario_only() {
        let p = printed("4.2.1", "55", "k2", &["1.5", "0", "-19"], &[3]);
        let mut alt = alternatives();
        alt.below.insert("k".into(), vec![1.5, 0.0, -19.0]);
        let theta5 = key("4.2.1", "56", "theta5_deg");
        alt.below.insert(theta5.clone(), vec![90.0]);
        alt.converged.insert(theta5, vec![90.0]);
        let ours = [3.5, 0.0, -19.0];
        let e = explain(&case(&p, &[1.5, 0.0, -19.0], &ours, &alt, &[])).unwrap();
        assert_eq!(e.cause, Cause::DifferentInput);
        assert!(e.text.contains("is the same either way"), "{}", e.text);
        let q = printed("4.2.1", "55", "k2", &["1.6", "0", "-19"], &[3]);
        assert!(explain(&case(&q, &[1.6, 0.0, -19.0], &ours, &alt, &[])).is_err());
    }

    #[test]
    fn a_copied_column_must_come_from_an_earlier_matrix() {
        let alt = alternatives();
        let rows = |t: [&str; 3]| -> Vec<String> {
            [
                "1", "0", "0", t[0], "0", "1", "0", t[1], "0", "0", "1", t[2], "0", "0", "0", "1",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect()
        };
        let first = Printed {
            printed: rows(["0", "4.4962", "0.2889"]),
            ..printed("4.3", "98", "exp(xi3 theta3)", &[], &[4, 4])
        };
        let second = Printed {
            printed: rows(["0", "4.4962", "0.2889"]),
            ..printed("4.3", "99", "exp(xi4 theta4)", &[], &[4, 4])
        };
        let values: Vec<f64> = first.printed.iter().map(|s| s.parse().unwrap()).collect();
        let all = vec![
            (first.clone(), values.clone()),
            (second.clone(), values.clone()),
        ];
        let mut ours = values.clone();
        ours[7] = -8.0;
        ours[11] = -2.3;
        // The later matrix repeats the earlier one's column: a copy.
        let later = explain(&case(&second, &values, &ours, &alt, &all)).unwrap();
        assert_eq!(later.cause, Cause::CopiedColumn);
        // The earlier one is not a copy of the later.
        assert!(copied_translation_column(&case(&first, &values, &ours, &alt, &all)).is_none());
    }

    #[test]
    fn a_matrix_follows_the_angle_printed_beside_it() {
        let alt = alternatives();
        let theta = printed("4.3", "98", "theta3_deg", &["-24.9908"], &[1]);
        let leg = robonova_right_leg::<Nalgebra<f64>>();
        let g = leg.joint(2).unwrap().twist.exp((-24.9908f64).to_radians());
        let m: Vec<f64> = g.rows().iter().flatten().copied().collect();
        let shown_m: Vec<String> = m.iter().map(|x| displayed(*x)).collect();
        let strs: Vec<&str> = shown_m.iter().map(String::as_str).collect();
        let matrix = printed("4.3", "98", "exp(xi3 theta3)", &strs, &[4, 4]);
        let values: Vec<f64> = shown_m.iter().map(|x| x.parse().unwrap()).collect();
        let all = vec![
            (theta.clone(), vec![-24.9908]),
            (matrix.clone(), values.clone()),
        ];
        let ours: Vec<f64> = leg
            .joint(2)
            .unwrap()
            .twist
            .exp((-24.9935f64).to_radians())
            .rows()
            .iter()
            .flatten()
            .copied()
            .collect();
        let e = matrix_of_printed_angle(&case(&matrix, &values, &ours, &alt, &all)).unwrap();
        assert!(shows_all(&e.predicted, &matrix.printed));
        // With another printed angle the prediction no longer matches.
        let other = vec![
            (
                printed("4.3", "98", "theta3_deg", &["-24.0"], &[1]),
                vec![-24.0],
            ),
            (matrix.clone(), values.clone()),
        ];
        let e = matrix_of_printed_angle(&case(&matrix, &values, &ours, &alt, &other)).unwrap();
        assert!(!shows_all(&e.predicted, &matrix.printed));
    }

    #[test]
    fn a_sign_typo_on_the_described_walk_needs_the_walk_and_its_evidence() {
        let mut alt = alternatives();
        alt.h7.insert("k".into(), vec![-27.2281]);
        let theta = printed("5", "118", "theta2_deg", &["27.2281"], &[1]);
        // No evidence (no matrix printed): rejected.
        assert!(
            sign_typo_with_h7_as_described(&case(&theta, &[27.2281], &[1.0], &alt, &[])).is_none()
        );
        // Outside the walk: not tried.
        let other = printed("4.3", "118", "theta2_deg", &["27.2281"], &[1]);
        assert!(
            sign_typo_with_h7_as_described(&case(&other, &[27.2281], &[1.0], &alt, &[])).is_none()
        );
    }

    #[test]
    fn unexplained_lists_the_hypotheses_tried_with_their_values() {
        let alt = alternatives();
        let p = printed("4.2.5", "86", "theta2_deg", &["49.8071"], &[1]);
        let text = unexplained(
            &case(&p, &[49.8071], &[49.807429], &alt, &[]),
            &["x predicts [1.0000]".into()],
        );
        assert!(
            text.starts_with("not explained; tried: x predicts [1.0000]"),
            "{text}"
        );
        assert!(text.contains("a fixed count of passes"), "{text}");
    }
}

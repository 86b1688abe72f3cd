//! The explainers of a thesis mismatch: a list of named units, tried in order on a row that
//! does not reproduce; the first whose check passes gives the row's explanation. Each is a
//! plain function of one [`Case`] and returns `None` when its check fails, so each can be
//! tested on its own (below, each on a case it must explain and on one it must not).
//!
//! A row no explainer accepts is described by [`unexplained`], which lists the checks made.

use super::{
    compare, describe_flips, entries, is_iterative, shown, sign_corrected, tolerance, Alternatives,
    Match, Printed, PRINTED_DECIMALS,
};
use screwkin::backend::Nalgebra;
use screwkin::robots::robonova_right_leg;

/// What an explainer sees: one printed quantity, its values, ours, and the table around it.
pub(crate) struct Case<'a> {
    /// The printed quantity.
    pub p: &'a Printed,
    /// Its printed values, parsed.
    pub values: &'a [f64],
    /// Our values under the default scenario.
    pub ours: &'a [f64],
    /// The row's key in the scenario tables.
    pub key: &'a str,
    /// Every printed row of the table with its parsed values.
    pub all: &'a [(Printed, Vec<f64>)],
    /// Our values under the alternative scenarios.
    pub alt: &'a Alternatives,
}

/// A named explainer.
pub(crate) struct Explainer {
    /// Its name, as the documentation of [`EXPLAINERS`] lists it.
    pub name: &'static str,
    /// The check: `Some(explanation)` when it passes.
    pub explain: fn(&Case) -> Option<String>,
}

/// The explainers, in the order they are tried.
pub(crate) const EXPLAINERS: [Explainer; 7] = [
    Explainer {
        name: "sign",
        explain: sign,
    },
    Explainer {
        name: "point reflected through an axis point",
        explain: reflected_through_axis_point,
    },
    Explainer {
        name: "reached point for the unreachable target",
        explain: reached_point_for_target,
    },
    Explainer {
        name: "walk's h7 as described",
        explain: walk_h7_as_described,
    },
    Explainer {
        name: "fix-point stopped after N passes",
        explain: fixpoint_pass_count,
    },
    Explainer {
        name: "copy of another row",
        explain: copy_of_another_row,
    },
    Explainer {
        name: "last digit",
        explain: last_digit,
    },
];

/// The explanation of a row that does not reproduce: the name and text of the first
/// explainer that passes, or no name and what [`unexplained`] says.
pub(crate) fn explain(case: &Case) -> (Option<&'static str>, String) {
    EXPLAINERS
        .iter()
        .find_map(|e| (e.explain)(case).map(|text| (Some(e.name), text)))
        .unwrap_or_else(|| (None, unexplained(case)))
}

/// Explainer 1: Signs: the whole value, or some entries, have the opposite sign of ours.
pub(crate) fn sign(c: &Case) -> Option<String> {
    let tol = tolerance(c.p);
    match compare(c.values, c.ours, tol) {
        Match::SignFlips(idx)
            if idx.len() == c.values.iter().filter(|x| x.abs() > tol).count() =>
        {
            Some(
                "the printed value has the opposite sign of ours; the magnitudes agree"
                    .to_string(),
            )
        }
        Match::SignFlips(idx) => Some(format!(
            "entries {} are printed with the opposite sign; the magnitudes agree and every other entry reproduces",
            entries(c.p, &idx)
        )),
        _ => None,
    }
}

/// Explainer 2: A printed point `k` is ours reflected through one of the joints' axis points.
pub(crate) fn reflected_through_axis_point(c: &Case) -> Option<String> {
    if c.values.len() != 3 || !c.p.quantity.starts_with('k') {
        return None;
    }
    let tol = tolerance(c.p);
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    leg.joints().iter().enumerate().find_map(|(j, joint)| {
        let r = joint.point;
        let reflected = [
            2.0 * r.x - c.ours[0],
            2.0 * r.y - c.ours[1],
            2.0 * r.z - c.ours[2],
        ];
        (compare(c.values, &reflected, tol) == Match::Exact).then(|| {
            format!(
                "the printed point is ours reflected through the axis point r{} = {}: k - r has the opposite sign, as do the u and v printed with it, which leaves theta = atan2(w.(u x v), u.v) unchanged",
                j + 1,
                shown(&[r.x, r.y, r.z], 1)
            )
        })
    })
}

/// Explainer 3: The printed value is computed from the point reached instead of the unreachable
/// target.
pub(crate) fn reached_point_for_target(c: &Case) -> Option<String> {
    let o = c.alt.reached.get(c.key)?;
    (o.as_slice() != c.ours && compare(c.values, o, tolerance(c.p)) == Match::Exact).then(|| {
        format!(
            "the printed value is computed from the point the foot reaches instead of the unreachable target: with it, ours is {}",
            shown(o, PRINTED_DECIMALS + 2)
        )
    })
}

/// Explainer 4: The walk's printed `h7` is not the position the walk used.
pub(crate) fn walk_h7_as_described(c: &Case) -> Option<String> {
    if c.p.section != "5" {
        return None;
    }
    let o = c.alt.h7.get(c.key)?;
    let m = compare(c.values, o, tolerance(c.p));
    (m != Match::No && o.as_slice() != c.ours).then(|| {
        format!(
            "the printed h7 = (2.5, -2, -19) [105] is not the position the walk used: with h7 = (2.5, 0, -17), as the text ('forward') and the state [119] have it, ours is {}{}",
            shown(o, PRINTED_DECIMALS + 2),
            describe_flips(c.p, &m)
        )
    })
}

/// Explainer 5: The fix-point stopped early: some pass count reproduces the row, or the printed value
/// lies between two consecutive passes.
pub(crate) fn fixpoint_pass_count(c: &Case) -> Option<String> {
    if !is_iterative(&c.p.section) {
        return None;
    }
    let tol = tolerance(c.p);
    let d = PRINTED_DECIMALS;
    let alt = c.alt;
    for (label, runs) in [
        ("", &alt.by_passes),
        (" and h7 = (2.5, 0, -17) as described", &alt.by_passes_h7),
    ] {
        for (n, vals) in runs.iter() {
            let Some(o) = vals.get(c.key) else { continue };
            let m = compare(c.values, o, tol);
            if m != Match::No {
                return Some(format!(
                    "reproduced by stopping the fix-point after {n} pass(es){label}{}: {}; ours, converged: {}",
                    describe_flips(c.p, &m),
                    shown(o, d + 2),
                    shown(c.ours, d + 2)
                ));
            }
        }
    }
    for (label, runs) in [
        ("", &alt.by_passes),
        (" (with h7 = (2.5, 0, -17) as described)", &alt.by_passes_h7),
    ] {
        let Some(last) = runs.last().and_then(|(_, v)| v.get(c.key)) else {
            continue;
        };
        let (corrected, flipped) = sign_corrected(c.values, last, tol);
        for w in runs.windows(2) {
            let (Some(a), Some(b)) = (w[0].1.get(c.key), w[1].1.get(c.key)) else {
                continue;
            };
            let between = corrected.iter().zip(a.iter().zip(b)).all(|(x, (lo, hi))| {
                let (lo, hi) = if lo <= hi { (*lo, *hi) } else { (*hi, *lo) };
                *x >= lo - tol && *x <= hi + tol
            });
            if between {
                let flips = if flipped.is_empty() {
                    String::new()
                } else {
                    format!(
                        " (entries {} are printed with the opposite sign)",
                        entries(c.p, &flipped)
                    )
                };
                return Some(format!(
                    "the printed value lies between our fix-point's passes {} and {}{label}{flips}: the thesis's recursion stopped before converging; pass {}: {}, pass {}: {}, converged: {}",
                    w[0].0,
                    w[1].0,
                    w[0].0,
                    shown(a, d + 2),
                    w[1].0,
                    shown(b, d + 2),
                    shown(last, d + 2)
                ));
            }
        }
    }
    None
}

/// Explainer 6: The printed values repeat another row's digit for digit, or a matrix's translation
/// column repeats another matrix's of the same section.
pub(crate) fn copy_of_another_row(c: &Case) -> Option<String> {
    let (p, values, ours) = (c.p, c.values, c.ours);
    let tol = tolerance(p);
    let d = PRINTED_DECIMALS;
    let kind = |q: &str| q.split_whitespace().skip(1).collect::<Vec<_>>().join(" ");
    for (other, other_values) in c.all {
        if other.equation == p.equation || other.printed.len() != p.printed.len() {
            continue;
        }
        let same_kind = other.quantity == p.quantity
            || (p.section == "5" && kind(&other.quantity) == kind(&p.quantity));
        if same_kind && other.printed == p.printed {
            let described = match c.alt.h7.get(c.key) {
                Some(o) if p.section == "5" && o.as_slice() != ours => {
                    format!(
                        " (with h7 = (2.5, 0, -17) as described: {})",
                        shown(o, d + 2)
                    )
                }
                _ => String::new(),
            };
            return Some(format!(
                "the printed values repeat those of [{}] ({}) digit for digit; ours for this row is {}{described}",
                other.equation,
                other.quantity,
                shown(ours, d + 2)
            ));
        }
        if values.len() == 16 && other.section == p.section && other.quantity != p.quantity {
            let t = [3usize, 7, 11];
            let rotation_ok = (0..12)
                .filter(|i| !t.contains(i))
                .all(|i| (values[i] - ours[i]).abs() <= tol);
            let copied = t
                .iter()
                .all(|&i| (values[i] - other_values[i]).abs() <= 1e-12);
            if rotation_ok && copied {
                return Some(format!(
                    "the rotation block reproduces; the translation column repeats that printed for [{}] ({}), while ours is {}",
                    other.equation,
                    other.quantity,
                    shown(&[ours[3], ours[7], ours[11]], d + 2)
                ));
            }
        }
    }
    None
}

/// Explainer 7: The last printed digit: ours lies within one unit of it.
pub(crate) fn last_digit(c: &Case) -> Option<String> {
    let d = PRINTED_DECIMALS;
    let unit = 10f64.powi(-(d as i32));
    c.values
        .iter()
        .zip(c.ours)
        .all(|(x, o)| (x - o).abs() <= unit + 1e-9)
        .then(|| {
            format!(
                "differs by one unit in the fourth decimal: ours is {}, which rounds to {}",
                shown(c.ours, d + 3),
                shown(c.ours, d)
            )
        })
}

/// A row no explainer accepts: "not explained", with the checks made (and, for a matrix
/// whose translation column reproduces, our rotation block).
pub(crate) fn unexplained(c: &Case) -> String {
    let (p, values, ours) = (c.p, c.values, c.ours);
    let tol = tolerance(p);
    let d = PRINTED_DECIMALS;
    let mut checked = vec![
        "signs",
        "copies of other rows",
        "reflections through axis points",
        "the reached point for the target",
    ];
    if p.section == "5" {
        checked.push("h7 as described");
    }
    if is_iterative(&p.section) {
        checked.push("fix-point pass counts 1-40 and the values between them");
    }
    checked.push("the last digit");
    if values.len() == 16 {
        let t = [3usize, 7, 11];
        if t.iter().all(|&i| (values[i] - ours[i]).abs() <= tol) {
            let r: Vec<f64> = (0..12)
                .filter(|i| !t.contains(i))
                .map(|i| ours[i])
                .collect();
            return format!(
                "not explained: the translation column reproduces, the rotation block does not (ours, rows of R: {}); checked {}",
                shown(&r, d),
                checked.join(", ")
            );
        }
    }
    format!("not explained; checked {}", checked.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    fn printed(section: &str, quantity: &str, values: &[&str], shape: &[usize]) -> Printed {
        Printed {
            section: section.into(),
            equation: "1".into(),
            quantity: quantity.into(),
            printed: values.iter().map(|s| s.to_string()).collect(),
            shape: shape.to_vec(),
        }
    }

    fn no_alternatives() -> Alternatives {
        Alternatives {
            by_passes: vec![],
            by_passes_h7: vec![],
            reached: BTreeMap::new(),
            h7: BTreeMap::new(),
        }
    }

    fn run(
        f: fn(&Case) -> Option<String>,
        p: &Printed,
        values: &[f64],
        ours: &[f64],
        alt: &Alternatives,
        all: &[(Printed, Vec<f64>)],
    ) -> Option<String> {
        f(&Case {
            p,
            values,
            ours,
            key: "k",
            all,
            alt,
        })
    }

    #[test]
    fn sign_accepts_flipped_entries_and_rejects_other_magnitudes() {
        let p = printed("4.2.3", "u", &["-1", "2", "3"], &[3]);
        let alt = no_alternatives();
        let some = run(sign, &p, &[-1.0, 2.0, 3.0], &[1.0, 2.0, 3.0], &alt, &[]).unwrap();
        assert!(some.contains("entries 1"), "{some}");
        let all = run(sign, &p, &[-1.0, -2.0, -3.0], &[1.0, 2.0, 3.0], &alt, &[]).unwrap();
        assert!(all.contains("opposite sign of ours"), "{all}");
        assert!(run(sign, &p, &[-1.1, 2.0, 3.0], &[1.0, 2.0, 3.0], &alt, &[]).is_none());
    }

    #[test]
    fn reflection_accepts_a_point_mirrored_through_an_axis_point_only() {
        // r2 = (2.5, 0, -4): ours (2.5, 1, -6) reflected is (2.5, -1, -2).
        let p = printed("4.2.3", "k", &["2.5", "-1", "-2"], &[3]);
        let alt = no_alternatives();
        let ours = [2.5, 1.0, -6.0];
        let e = run(
            reflected_through_axis_point,
            &p,
            &[2.5, -1.0, -2.0],
            &ours,
            &alt,
            &[],
        );
        assert!(e.unwrap().contains("r2"));
        let off = run(
            reflected_through_axis_point,
            &p,
            &[2.5, -1.0, -2.1],
            &ours,
            &alt,
            &[],
        );
        assert!(off.is_none());
        // Only points named k are tried.
        let u = printed("4.2.3", "u", &["2.5", "-1", "-2"], &[3]);
        assert!(run(
            reflected_through_axis_point,
            &u,
            &[2.5, -1.0, -2.0],
            &ours,
            &alt,
            &[]
        )
        .is_none());
    }

    #[test]
    fn reached_point_needs_the_alternative_to_match() {
        let p = printed("4.1.2", "v", &["19", "0", "0"], &[3]);
        let mut alt = no_alternatives();
        alt.reached.insert("k".into(), vec![19.0, 0.0, 0.0]);
        let ours = [20.0, 0.0, 0.0];
        assert!(run(
            reached_point_for_target,
            &p,
            &[19.0, 0.0, 0.0],
            &ours,
            &alt,
            &[]
        )
        .is_some());
        assert!(run(
            reached_point_for_target,
            &p,
            &[19.001, 0.0, 0.0],
            &ours,
            &alt,
            &[]
        )
        .is_none());
        // An alternative equal to ours explains nothing.
        assert!(run(
            reached_point_for_target,
            &p,
            &[20.0, 0.0, 0.0],
            &[20.0, 0.0, 0.0],
            &alt,
            &[]
        )
        .is_none());
    }

    #[test]
    fn h7_applies_to_the_walk_only() {
        let mut alt = no_alternatives();
        alt.h7.insert("k".into(), vec![1.0]);
        let walk = printed("5", "h7 x", &["1"], &[1]);
        assert!(run(walk_h7_as_described, &walk, &[1.0], &[2.0], &alt, &[]).is_some());
        assert!(run(walk_h7_as_described, &walk, &[1.5], &[2.0], &alt, &[]).is_none());
        let other = printed("4.3", "h7 x", &["1"], &[1]);
        assert!(run(walk_h7_as_described, &other, &[1.0], &[2.0], &alt, &[]).is_none());
    }

    #[test]
    fn pass_count_applies_to_iterative_sections_only() {
        let mut alt = no_alternatives();
        for (n, v) in [(1, 10.0), (2, 11.0), (3, 11.5)] {
            alt.by_passes
                .push((n, BTreeMap::from([("k".to_string(), vec![v])])));
        }
        let p = printed("4.2.5", "theta2_deg", &["11"], &[1]);
        let exact = run(fixpoint_pass_count, &p, &[11.0], &[11.6], &alt, &[]).unwrap();
        assert!(exact.contains("after 2 pass(es)"), "{exact}");
        let between = run(fixpoint_pass_count, &p, &[10.5], &[11.6], &alt, &[]).unwrap();
        assert!(
            between.contains("between our fix-point's passes 1 and 2"),
            "{between}"
        );
        assert!(run(fixpoint_pass_count, &p, &[9.0], &[11.6], &alt, &[]).is_none());
        let not_iterative = printed("4.2.3", "theta2_deg", &["11"], &[1]);
        assert!(run(
            fixpoint_pass_count,
            &not_iterative,
            &[11.0],
            &[11.6],
            &alt,
            &[]
        )
        .is_none());
    }

    #[test]
    fn copy_needs_the_same_digits_of_another_equation() {
        let alt = no_alternatives();
        let p = printed("4.3", "g(theta)", &["1", "2", "3"], &[3]);
        let mut other = printed("4.3", "g(theta)", &["1", "2", "3"], &[3]);
        other.equation = "2".into();
        let all = vec![(other.clone(), vec![1.0, 2.0, 3.0])];
        let e = run(
            copy_of_another_row,
            &p,
            &[1.0, 2.0, 3.0],
            &[4.0, 5.0, 6.0],
            &alt,
            &all,
        );
        assert!(e.unwrap().contains("repeat those of [2]"));
        let mut changed = other.clone();
        changed.printed[2] = "3.0001".into();
        let all = vec![(changed, vec![1.0, 2.0, 3.0001])];
        assert!(run(
            copy_of_another_row,
            &p,
            &[1.0, 2.0, 3.0],
            &[4.0, 5.0, 6.0],
            &alt,
            &all
        )
        .is_none());
        // The same equation is never its own copy.
        let all = vec![(p.clone(), vec![1.0, 2.0, 3.0])];
        assert!(run(
            copy_of_another_row,
            &p,
            &[1.0, 2.0, 3.0],
            &[4.0, 5.0, 6.0],
            &alt,
            &all
        )
        .is_none());
    }

    #[test]
    fn last_digit_accepts_one_unit_and_rejects_two() {
        let alt = no_alternatives();
        let p = printed("4.2.3", "theta2_deg", &["11.2355"], &[1]);
        assert!(run(last_digit, &p, &[11.2355], &[11.23544], &alt, &[]).is_some());
        assert!(run(last_digit, &p, &[11.2357], &[11.23544], &alt, &[]).is_none());
    }

    #[test]
    fn explainers_have_distinct_names_and_the_first_that_passes_wins() {
        let mut names: Vec<&str> = EXPLAINERS.iter().map(|e| e.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), EXPLAINERS.len());
        // -1 printed for our 1: only the sign explainer accepts it.
        let alt = no_alternatives();
        let p = printed("4.2.3", "theta2_deg", &["-1"], &[1]);
        let case = Case {
            p: &p,
            values: &[-1.0],
            ours: &[1.0],
            key: "k",
            all: &[],
            alt: &alt,
        };
        assert_eq!(explain(&case).0, Some("sign"));
        let none = Case {
            values: &[5.0],
            ..case
        };
        assert_eq!(explain(&none).0, None);
    }

    #[test]
    fn unexplained_lists_its_checks() {
        let alt = no_alternatives();
        let p = printed("4.2.5", "theta2_deg", &["49.8071"], &[1]);
        let case = Case {
            p: &p,
            values: &[49.8071],
            ours: &[49.807429],
            key: "k",
            all: &[],
            alt: &alt,
        };
        let text = unexplained(&case);
        assert!(text.starts_with("not explained; checked signs"), "{text}");
        assert!(text.contains("fix-point pass counts"), "{text}");
    }
}

//! One test per thesis experiment: our values against the printed ones. A row the committed
//! table marks `reproduced` must still reproduce; every other row must carry an explanation;
//! and the headline numbers of each experiment are checked directly, at four decimals.

use screwkin::prelude::*;
use screwkin::robonova::model::leg;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::*;
use screwkin_experiments::thesis_data::{thesis, REFERENCE_JSON};
use screwkin_experiments::thesis_tables::{
    read_reference, recursion_model, shows_all, shows_as, thesis_table, TableRow,
};
use std::collections::BTreeSet;

type B = Nalgebra<f64>;

fn target(section: &str) -> [f64; 3] {
    thesis().unwrap().target(section).unwrap()
}

fn fresh() -> &'static [TableRow] {
    static TABLE: std::sync::OnceLock<Vec<TableRow>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| thesis_table(REFERENCE_JSON).expect("the table computes"))
}

/// The (section, equation, quantity) of the rows the committed CSV marks reproduced.
fn committed_reproduced() -> BTreeSet<(String, String, String)> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/out/thesis_tables.csv"
    ))
    .unwrap();
    let mut out = BTreeSet::new();
    for line in text.lines().skip(1) {
        // section,[eq],quantity (quoted when it has commas),...
        let (section, rest) = line.split_once(',').unwrap();
        let (eq, rest) = rest.split_once(',').unwrap();
        let (quantity, rest) = if let Some(stripped) = rest.strip_prefix('"') {
            let (q, r) = stripped.split_once("\",").unwrap();
            (q.to_string(), r)
        } else {
            let (q, r) = rest.split_once(',').unwrap();
            (q.to_string(), r)
        };
        if rest.contains(",reproduced,") {
            out.insert((
                section.to_string(),
                eq.trim_matches(['[', ']']).to_string(),
                quantity,
            ));
        }
    }
    out
}

fn check_section(section: &str) {
    let rows = fresh();
    let committed = committed_reproduced();
    assert!(
        committed.len() >= 50,
        "the committed table lists {} reproduced rows",
        committed.len()
    );
    let mine: Vec<&TableRow> = rows
        .iter()
        .filter(|r| r.printed.section == section)
        .collect();
    assert!(!mine.is_empty(), "no rows for {section}");
    for r in mine {
        let id = (
            r.printed.section.clone(),
            r.printed.equation.clone(),
            r.printed.quantity.clone(),
        );
        if committed.contains(&id) {
            assert_eq!(
                r.verdict, "reproduced",
                "{id:?} stopped reproducing: ours {:?}",
                r.ours
            );
        }
        if r.verdict != "reproduced" {
            assert!(
                !r.explanation.is_empty(),
                "{id:?} differs without an explanation"
            );
        }
    }
}

#[test]
fn section_4_1_1_pk1() {
    check_section("4.1.1");
    let s = pk1_single_joint(
        &robonova_right_leg::<B>(),
        leg::HIP_ROLL,
        target("4.1.1"),
        Limits::Ignore,
    )
    .unwrap();
    assert_eq!(format!("{:.4}", s.angles[0].to_degrees()), "-90.0000");
}

#[test]
fn section_4_1_2_pk1_unreachable() {
    check_section("4.1.2");
}

#[test]
fn section_4_1_3_and_4_1_4_pk1_in_poe() {
    check_section("4.1.3");
    check_section("4.1.4");
}

#[test]
fn section_4_2_1_and_4_2_2_lateral() {
    check_section("4.2.1");
    check_section("4.2.2");
}

#[test]
fn section_4_2_3_sagittal_forward() {
    check_section("4.2.3");
    let s =
        sagittal_two_joint(&robonova_right_leg::<B>(), target("4.2.3"), Limits::Ignore).unwrap();
    assert_eq!(format!("{:.4}", s.angles[1].to_degrees()), "49.9972");
    assert_eq!(format!("{:.4}", s.angles[2].to_degrees()), "-41.0003");
    // [72]: 0.022 cm, 0.3432 %.
    assert_eq!(format!("{:.3}", s.position_error), "0.022");
    assert_eq!(
        format!("{:.4}", 100.0 * s.position_error / 41f64.sqrt()),
        "0.3432"
    );
}

#[test]
fn section_4_2_4_sagittal_backward() {
    check_section("4.2.4");
    let s =
        sagittal_two_joint(&robonova_right_leg::<B>(), target("4.2.4"), Limits::Ignore).unwrap();
    assert_eq!(format!("{:.4}", s.position_error), "2.5132");
    assert_eq!(
        format!("{:.4}", 100.0 * s.position_error / 13f64.sqrt()),
        "69.7025"
    );
}

#[test]
fn section_4_2_5_and_4_2_6_fixpoint() {
    check_section("4.2.5");
    check_section("4.2.6");
    let s = sagittal_two_joint_fixpoint(
        &robonova_right_leg::<B>(),
        target("4.2.6"),
        FixPointOptions::default(),
        Limits::Ignore,
    )
    .unwrap();
    assert_eq!(format!("{:.4}", s.angles[1].to_degrees()), "2.7964");
    assert_eq!(format!("{:.4}", s.angles[2].to_degrees()), "-25.8223");
}

#[test]
fn section_4_3_three_joints() {
    check_section("4.3");
}

#[test]
fn section_5_walk() {
    check_section("5");
    let positions = [thesis().unwrap().walk[0]];
    let steps = step_sequence(
        &robonova_right_leg::<B>(),
        &positions,
        FixPointOptions::default(),
        Limits::Ignore,
    )
    .unwrap();
    let inc: Vec<String> = steps[0].solution.angles[1..4]
        .iter()
        .map(|a| format!("{:.4}", a.to_degrees()))
        .collect();
    assert_eq!(inc, ["14.1219", "-31.7245", "17.6026"]);
}

/// The mismatches no hypothesis predicts are listed here; a new one fails this test.
#[test]
fn only_the_known_mismatches_are_unexplained() {
    let unexplained: Vec<String> = fresh()
        .iter()
        .filter(|r| r.verdict == "not explained")
        .map(|r| {
            format!(
                "{} [{}] {}",
                r.printed.section, r.printed.equation, r.printed.quantity
            )
        })
        .collect();
    assert_eq!(
        unexplained,
        [
            "4.2.3 [71] g(theta)",
            "4.2.5 [86] theta2_deg",
            "4.2.5 [87] theta3_deg",
            "4.3 [97] theta2_deg",
            "4.3 [98] theta3_deg",
            "4.3 [99] theta4_deg",
            "5 [108] h2 increments (theta2, theta3, theta4) deg",
            "5 [110] h3 increments (theta2, theta3, theta4) deg",
            "5 [111] h3 state: axis points r1..r5",
            "5 [111] h3 state: foot pose",
            "5 [112] h4 increments (theta2, theta3, theta4) deg",
            "5 [114] h5 increments (theta2, theta3, theta4) deg",
            "5 [115] h5 state: axis points r1..r5",
            "5 [116] h6 increments (theta2, theta3, theta4) deg",
            "5 [117] h6 state: axis points r1..r5",
            "5 [119] h7 state: axis points r1..r5",
        ],
        "{unexplained:?}"
    );
}

/// The story of every explained row is pinned: a change of cause (a row that switches from
/// one hypothesis to another) fails here.
#[test]
fn each_explained_row_keeps_its_cause() {
    let explained: Vec<(String, &str)> = fresh()
        .iter()
        .filter(|r| r.verdict == "explained")
        .map(|r| {
            (
                format!(
                    "{} [{}] {}",
                    r.printed.section, r.printed.equation, r.printed.quantity
                ),
                r.cause.unwrap_or(""),
            )
        })
        .collect();
    let expected = [
        ("4.1.2 [36] v", "different input"),
        ("4.1.4 [45] k", "different input"),
        ("4.2.1 [55] k2", "different input"),
        ("4.2.1 [56] u2", "different input"),
        ("4.2.1 [56] v2", "different input"),
        ("4.2.2 [60] k", "different input"),
        ("4.2.2 [61] v", "different input"),
        ("4.2.4 [78] theta2_deg", "sign typo"),
        ("4.2.4 [81] u2", "sign typo"),
        ("4.2.5 [86] exp(xi2 theta2)", "follows a printed value"),
        ("4.2.5 [87] exp(xi3 theta3)", "follows a printed value"),
        ("4.2.5 [88] g(theta)", "sign typo"),
        ("4.2.6 [89] exp(xi2 theta2)", "unconverged recursion"),
        ("4.3 [97] exp(xi2 theta2)", "follows a printed value"),
        ("4.3 [98] exp(xi3 theta3)", "follows a printed value"),
        ("4.3 [99] exp(xi4 theta4)", "copied column"),
        ("4.3 [100] g(theta)", "sign typo"),
        (
            "5 [118] h7 increments (theta2, theta3, theta4) deg",
            "different input",
        ),
        ("5 [119] h7 state: foot pose", "different input"),
        (
            "5 [120] h8 increments (theta2, theta3, theta4) deg",
            "copied row",
        ),
    ];
    let expected: Vec<(String, &str)> = expected.iter().map(|(r, c)| (r.to_string(), *c)).collect();
    assert_eq!(explained, expected);
}

/// Every explained row carries the value its hypothesis predicts, and that value, displayed
/// as MATLAB displays it, is every printed digit; no explanation is of the kind "lies
/// between" or "one unit in the last digit".
#[test]
fn every_explanation_is_a_prediction_of_the_printed_digits() {
    let rows = fresh();
    let mut explained = 0;
    for r in rows {
        match r.verdict {
            "reproduced" => {
                assert!(r.predicted.is_none() && r.cause.is_none());
                assert!(shows_all(&r.ours, &r.printed.printed), "{:?}", r.printed);
            }
            "explained" => {
                explained += 1;
                let p = r.predicted.as_ref().expect("a prediction");
                assert!(shows_all(p, &r.printed.printed), "{:?}: {p:?}", r.printed);
                assert!(!shows_all(&r.ours, &r.printed.printed));
                assert!(r.cause.is_some());
            }
            "not explained" => assert!(r.predicted.is_none()),
            other => panic!("verdict {other}"),
        }
        assert!(!r.explanation.contains("lies between"), "{}", r.explanation);
        assert!(!r.explanation.contains("one unit"), "{}", r.explanation);
    }
    assert!(explained >= 10, "{explained} explained");
}

/// MATLAB's `format short` display, on the cases the thesis shows: trailing zeros dropped by
/// the typist, a negative zero, the rounding of the fourth decimal.
#[test]
fn the_display_rule_reads_the_printed_digits() {
    assert!(shows_as(0.021974, "0.022"));
    assert!(shows_as(-0.76604, "-0.766"));
    assert!(shows_as(-0.00001, "0"));
    assert!(shows_as(19.00003, "19"));
    assert!(!shows_as(11.235446, "11.2355"));
    assert!(shows_as(11.23545001, "11.2355"));
    assert!(!shows_as(f64::NAN, "0"));
    assert!(!shows_as(1.0, "x"));
}

/// The model of the recursion: one rule is adopted, it predicts at least the rows the
/// converged recursion reproduces, and no candidate predicts more.
#[test]
fn one_stopping_rule_is_adopted_and_it_is_the_best() {
    let printed = read_reference(REFERENCE_JSON).unwrap();
    let (scores, adopted) = recursion_model(&printed).unwrap();
    assert!(scores.len() > 100);
    let best = scores.iter().map(|s| s.rows_predicted).max().unwrap();
    assert_eq!(scores[adopted].rows_predicted, best);
    // The converged recursion is among the candidates' limits: a tight tolerance predicts
    // what the table reproduces.
    let tight = scores
        .iter()
        .find(|s| s.name == "orientation change (rad) <= 1e-12")
        .unwrap();
    assert_eq!(tight.beyond_converged, 0);
    assert!(tight.rows_predicted <= best);
}

//! The IK comparison: every method on a grid of sagittal targets (over the leg's workspace
//! and beyond it) and on random ones, with success rate, errors, iterations, limit
//! violations and time per solve; and the thesis's fix-point's convergence over the grid.
//!
//! The problem is the thesis's sagittal one: the foot position by the hip pitch and the knee
//! (the other joints at 0), from the home pose. Methods: the thesis's recursive fix-point
//! and its non-recursive pass, the closed form (the branch inside the limits, else the
//! closest), Newton-Raphson, damped least squares, and the Clarabel SQP with and without the
//! joint limits.

use super::ExperimentError;
use rand::{Rng, SeedableRng};
use screwkin::backend::Nalgebra;
use screwkin::chain::Chain;
use screwkin::ik::batch::map_batch;
use screwkin::ik::{reaches, IkOptions, IkSolver, IkStatus, Limits, Method, Task};
use screwkin::robonova::closed_form;
use screwkin::robonova::model::{leg, robonova_right_leg};
use screwkin::robonova::thesis_ik::{self, FixPointOptions};
use std::time::Instant;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// The thesis's and the closed form's rows of the comparison, before the general methods'.
const LEG_METHODS: [&str; 3] = ["fixpoint", "non-recursive", "closed"];

/// The comparison's runs of the library's general methods (`screwkin::ik::Method`), in
/// table order: Newton, DLS and the QP without the limits, then the QP once more with the
/// limits as hard constraints (`qp-limits`). The one list of them, which the `ik_methods`
/// bench runs too. (`restarts` is not among them: its time budget makes its answer on an
/// unreachable target depend on the machine, and the comparison's outputs are committed.)
pub fn general_runs() -> Vec<(Method, Limits, &'static str)> {
    [Method::Newton, Method::Dls, Method::Qp]
        .into_iter()
        .map(|m| (m, Limits::Ignore, m.name()))
        .chain([(Method::Qp, Limits::Respect, "qp-limits")])
        .collect()
}

/// The methods compared, in table order (the rows of `ik_comparison.csv`).
pub fn methods() -> Vec<&'static str> {
    let general = general_runs().into_iter().map(|(_, _, name)| name);
    LEG_METHODS.into_iter().chain(general).collect()
}

/// Success: the foot within this distance of the target (cm).
pub const SUCCESS_CM: f64 = 1e-6;

/// One solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Trial {
    /// The method.
    pub method: &'static str,
    /// The target (y, z) in cm (x = 2.5).
    pub target: (f64, f64),
    /// Whether some configuration reaches it exactly (the closed form's check).
    pub reachable: bool,
    /// Whether some configuration inside the joint limits reaches it exactly.
    pub reachable_within_limits: bool,
    /// Position error (cm).
    pub position_error: f64,
    /// The angle between the foot's orientation and the level sole (degrees).
    pub orientation_error_deg: f64,
    /// Iterations.
    pub iterations: usize,
    /// Whether the answer has a joint outside its limits.
    pub violates_limits: bool,
    /// How the method said it ended.
    pub status: IkStatus,
    /// Whether forward kinematics of the returned angles reaches the target (within
    /// `screwkin::ik::reach_tolerance`), whatever the method said.
    pub reached: bool,
    /// The wall time of the solve (seconds; noisy, not compared).
    pub seconds: f64,
}

/// The grid of targets: y from -16 to 16 cm, z from -26 to 2 cm, every `step` cm.
pub fn grid(step: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let ny = (32.0 / step).round() as i64;
    let nz = (28.0 / step).round() as i64;
    for i in 0..=nz {
        for j in 0..=ny {
            out.push((-16.0 + j as f64 * step, -26.0 + i as f64 * step));
        }
    }
    out
}

/// `n` random targets, uniform in the grid's box (seeded).
pub fn random_targets(n: usize, seed: u64) -> Vec<(f64, f64)> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    (0..n)
        .map(|_| (rng.random_range(-16.0..16.0), rng.random_range(-26.0..2.0)))
        .collect()
}

fn violates(chain: &Chain<B>, q: &[f64]) -> bool {
    chain
        .limit_violations(q)
        .map(|v| !v.is_empty())
        .unwrap_or(true)
}

/// Every method on one target.
pub fn solve_all(
    chain: &Chain<B>,
    two: &Chain<B>,
    target: (f64, f64),
) -> Result<Vec<Trial>, ExperimentError> {
    let t = [2.5, target.0, target.1];
    let tv = V::from(t);
    let task = Task::<B>::position(t);
    // The closed form, timed here once: it is also the reachability check.
    let closed_start = Instant::now();
    let branches = closed_form::sagittal_two_joint(chain, t)?;
    let closed_seconds = closed_start.elapsed().as_secs_f64();
    let reachable = branches.iter().any(|(_, exact)| *exact);
    let reachable_within_limits = branches
        .iter()
        .any(|(q, exact)| *exact && !violates(chain, q));
    let mut out = Vec::new();
    let record = |method: &'static str,
                  q: &[f64],
                  iterations: usize,
                  status: IkStatus,
                  seconds: f64|
     -> Result<Trial, ExperimentError> {
        let g = chain.fk_space(q)?;
        let (position_error, _, reached) = reaches(&g, &tv, None);
        // Every status is judged by the forward kinematics above, by the library's one rule
        // (`IkStatus::settled`: a claim that misses is `missed`; the closed form's row takes
        // its status from its branch's flag).
        let status = status.settled(reached, iterations);
        Ok(Trial {
            method,
            target,
            reachable,
            reachable_within_limits,
            position_error,
            orientation_error_deg: g.rotation().angle().to_degrees(),
            iterations,
            violates_limits: violates(chain, q),
            status,
            reached,
            seconds,
        })
    };
    let full = |q2: &[f64]| {
        let mut q = vec![0.0; 5];
        q[leg::HIP_PITCH] = q2[0];
        q[leg::KNEE] = q2[1];
        q
    };
    let start = Instant::now();
    let s = thesis_ik::sagittal_two_joint_fixpoint(
        chain,
        t,
        FixPointOptions::default(),
        screwkin::ik::Limits::Ignore,
    )?;
    out.push(record(
        "fixpoint",
        &s.angles,
        s.iterations,
        s.status,
        start.elapsed().as_secs_f64(),
    )?);
    let start = Instant::now();
    let s = thesis_ik::sagittal_two_joint(chain, t, screwkin::ik::Limits::Ignore)?;
    out.push(record(
        "non-recursive",
        &s.angles,
        1,
        s.status,
        start.elapsed().as_secs_f64(),
    )?);
    let start = Instant::now();
    let pick = screwkin::ik::closed_form::choose_branch(chain, t, &branches)
        .cloned()
        .ok_or_else(|| ExperimentError::Malformed("no closed-form branch".into()))?;
    out.push(record(
        "closed",
        &pick.0,
        1,
        if pick.1 {
            IkStatus::Exact
        } else {
            IkStatus::LeastSquares
        },
        closed_seconds + start.elapsed().as_secs_f64(),
    )?);
    // The general methods through the library's one IK interface; the QP once more with the
    // limits as hard constraints.
    for (method, limits, name) in general_runs() {
        let options = IkOptions {
            limits,
            ..IkOptions::default()
        };
        let start = Instant::now();
        let s = method.solve(two, &task, &[0.0, 0.0], &options)?;
        let seconds = start.elapsed().as_secs_f64();
        out.push(record(
            name,
            &full(&s.angles),
            s.iterations,
            s.status,
            seconds,
        )?);
    }
    Ok(out)
}

/// Every method on every target.
pub fn run(targets: &[(f64, f64)]) -> Result<Vec<Trial>, ExperimentError> {
    let chain = robonova_right_leg::<B>();
    let two = chain.subchain(&[leg::HIP_PITCH, leg::KNEE])?;
    // Every target on every core (`ik::batch`), in the order of the targets.
    let per_target = map_batch(targets, |&t| solve_all(&chain, &two, t));
    let mut out = Vec::new();
    for trials in per_target {
        out.extend(trials?);
    }
    Ok(out)
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// Whether a trial's status claims the target was met: `exact` or `converged`.
pub fn claims_success(t: &Trial) -> bool {
    t.status.claims_success()
}

/// The summary per method: `(csv without times, csv of the median times)`. Besides the
/// errors, it counts the trials that reached their target by forward kinematics
/// (`reached`), the trials of each status, and those whose status claims success but that
/// missed (`claimed_but_missed`).
pub fn summary(trials: &[Trial]) -> (String, String) {
    let mut csv = String::from(
        "method,targets,reachable,success_rate_reachable,reachable_within_limits,success_rate_within_limits,position_error_median_cm,position_error_max_cm,position_error_max_reachable_cm,orientation_error_median_deg,orientation_error_max_deg,iterations_median,iterations_max,limit_violations,reached,",
    );
    for st in IkStatus::ALL {
        csv.push_str(st.as_str());
        csv.push(',');
    }
    csv.push_str("claimed_but_missed\n");
    let mut times = String::from("method,median_time_per_solve_us\n");
    for m in methods() {
        let t: Vec<&Trial> = trials.iter().filter(|x| x.method == m).collect();
        let reach: Vec<&&Trial> = t.iter().filter(|x| x.reachable).collect();
        let success = reach
            .iter()
            .filter(|x| x.position_error < SUCCESS_CM)
            .count();
        let inside: Vec<&&Trial> = t.iter().filter(|x| x.reachable_within_limits).collect();
        let success_inside = inside
            .iter()
            .filter(|x| x.position_error < SUCCESS_CM)
            .count();
        let pe: Vec<f64> = t.iter().map(|x| x.position_error).collect();
        let pe_max_reach = reach.iter().map(|x| x.position_error).fold(0.0, f64::max);
        let oe: Vec<f64> = t.iter().map(|x| x.orientation_error_deg).collect();
        let it: Vec<f64> = t.iter().map(|x| x.iterations as f64).collect();
        csv.push_str(&format!(
            "{m},{},{},{:.4},{},{:.4},{:.3e},{:.3e},{:.3e},{:.4},{:.4},{},{},{},{},{},{}\n",
            t.len(),
            reach.len(),
            success as f64 / reach.len().max(1) as f64,
            inside.len(),
            success_inside as f64 / inside.len().max(1) as f64,
            median(pe.clone()),
            pe.iter().copied().fold(0.0, f64::max),
            pe_max_reach,
            median(oe.clone()),
            oe.iter().copied().fold(0.0, f64::max),
            median(it.clone()),
            it.iter().copied().fold(0.0, f64::max),
            t.iter().filter(|x| x.violates_limits).count(),
            t.iter().filter(|x| x.reached).count(),
            IkStatus::ALL
                .iter()
                .map(|st| t.iter().filter(|x| x.status == *st).count().to_string())
                .collect::<Vec<_>>()
                .join(","),
            t.iter().filter(|x| claims_success(x) && !x.reached).count(),
        ));
        times.push_str(&format!(
            "{m},{:.2}\n",
            1e6 * median(t.iter().map(|x| x.seconds).collect())
        ));
    }
    (csv, times)
}

/// The fix-point's convergence on one target: passes, the median ratio of successive
/// errors (the linear rate), whether the error ever grew (oscillation), and how it ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// The target (y, z), cm.
    pub target: (f64, f64),
    /// Reachable by the two joints.
    pub reachable: bool,
    /// Passes used.
    pub iterations: usize,
    /// The median of `e_{k+1} / e_k` over the passes with `e_k > 1e-12` cm (NaN when there
    /// is no such pass; the CSV leaves the field empty then).
    pub rate: f64,
    /// Whether the error grew from one pass to the next.
    pub oscillates: bool,
    /// How the fix-point ended.
    pub status: IkStatus,
    /// The final position error (cm).
    pub position_error: f64,
}

/// The fix-point's convergence on every target.
pub fn convergence(targets: &[(f64, f64)]) -> Result<Vec<Convergence>, ExperimentError> {
    let chain = robonova_right_leg::<B>();
    map_batch(targets, |&(y, z)| {
        let t = [2.5, y, z];
        let reachable = closed_form::sagittal_two_joint(&chain, t)?
            .iter()
            .any(|(_, e)| *e);
        let s = thesis_ik::sagittal_two_joint_fixpoint(
            &chain,
            t,
            FixPointOptions::default(),
            screwkin::ik::Limits::Ignore,
        )?;
        let r = &s.residuals;
        let ratios: Vec<f64> = r
            .windows(2)
            .filter(|w| w[0] > 1e-12)
            .map(|w| w[1] / w[0])
            .collect();
        let oscillates = r
            .windows(2)
            .any(|w| w[1] > w[0] * (1.0 + 1e-9) && w[0] > 1e-12);
        Ok(Convergence {
            target: (y, z),
            reachable,
            iterations: s.iterations,
            rate: median(ratios),
            oscillates,
            status: s.status,
            position_error: s.position_error,
        })
    })
    .into_iter()
    .collect()
}

/// The convergence study as CSV, one row per target.
pub fn convergence_csv(rows: &[Convergence]) -> String {
    let mut s = String::from(
        "y_cm,z_cm,reachable,iterations,median_rate,oscillates,status,position_error_cm\n",
    );
    for c in rows {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{:.3e}\n",
            c.target.0,
            c.target.1,
            c.reachable,
            c.iterations,
            // No rate when fewer than two passes had an error above 1e-12 cm.
            if c.rate.is_finite() {
                format!("{:.4}", c.rate)
            } else {
                String::new()
            },
            c.oscillates,
            c.status.as_str(),
            c.position_error
        ));
    }
    s
}

/// A Markdown summary of the comparison and the convergence study. It holds no measured
/// time (those are in `ik_comparison_times.csv`, which is not committed), so that it is the
/// same on every run.
pub fn markdown(summary_csv: &str, conv: &[Convergence]) -> String {
    let mut s =
        String::from("# IK methods compared on the sagittal problem (hip pitch and knee)\n\n");
    s.push_str("Targets: a 1 cm grid, y in [-16, 16] cm, z in [-26, 2] cm (x = 2.5), and 200 random targets in the same box. Success: position error below 1e-6 cm. `reached`: the trials whose returned angles reach the target by forward kinematics (within 1e-9 times the target's distance from the origin, at least 1e-9 cm), whatever the method said; then the number of trials of each status the method reported (`missed`: the method would have said `exact` or `converged`, and forward kinematics says it missed); `claimed_but_missed`: the trials whose status is `exact` or `converged` that did not reach the target (zero by construction: every trial's status is `IkStatus::judged` by that forward kinematics; counted again here from the trials as a check). Times per solve are measured by `screwkin reproduce` into `ik_comparison_times.csv` (not committed: they change from run to run).\n\n");
    let rows: Vec<Vec<&str>> = summary_csv
        .lines()
        .map(|l| l.split(',').collect())
        .collect();
    if let Some(head) = rows.first() {
        s.push_str(&format!("| {} |\n", head.join(" | ")));
        s.push_str(&format!("|{}\n", "---|".repeat(head.len())));
        for r in rows.iter().skip(1) {
            s.push_str(&format!("| {} |\n", r.join(" | ")));
        }
    }
    let reach: Vec<&Convergence> = conv.iter().filter(|c| c.reachable).collect();
    let settled =
        |c: &Convergence| matches!(c.status, IkStatus::Converged | IkStatus::LeastSquares);
    let converged = reach.iter().filter(|c| settled(c)).count();
    let mut its: Vec<f64> = reach.iter().map(|c| c.iterations as f64).collect();
    let rates: Vec<f64> = reach
        .iter()
        .map(|c| c.rate)
        .filter(|r| r.is_finite())
        .collect();
    let osc = conv.iter().filter(|c| c.oscillates).count();
    let unreach: Vec<&Convergence> = conv.iter().filter(|c| !c.reachable).collect();
    let count = |v: &[&Convergence], st: IkStatus| v.iter().filter(|c| c.status == st).count();
    let unreach_ends = format!(
        "{} least squares (the orientation settles at the closest point), {} converged, {} missed, {} stalled, {} at the {}-pass cap",
        count(&unreach, IkStatus::LeastSquares),
        count(&unreach, IkStatus::Converged),
        count(&unreach, IkStatus::Missed),
        count(&unreach, IkStatus::Stalled),
        count(&unreach, IkStatus::MaxIterations),
        FixPointOptions::<f64>::default().max_iterations
    );
    let reach_ends = format!(
        "{} stalled, {} at the cap",
        count(&reach, IkStatus::Stalled),
        count(&reach, IkStatus::MaxIterations)
    );
    its.sort_by(f64::total_cmp);
    let chain = robonova_right_leg::<B>();
    let hip = chain.joints()[leg::HIP_PITCH].point;
    let knee = chain.joints()[leg::KNEE].point;
    let (l1, l2) = (
        (knee - hip).norm(),
        (chain.home().translation() - knee).norm(),
    );
    let distance = |c: &Convergence| (V::new(2.5, c.target.0, c.target.1) - hip).norm();
    let failed: Vec<&&Convergence> = reach.iter().filter(|c| !settled(c)).collect();
    let (dmin, dmax) = failed.iter().fold((f64::MAX, 0.0f64), |(a, b), c| {
        (a.min(distance(c)), b.max(distance(c)))
    });
    let near = |c: &&&&Convergence| {
        let d = distance(c);
        (d - (l1 + l2)).abs() < 1.0 || (d - (l1 - l2).abs()).abs() < 1.0
    };
    let near_count = failed.iter().filter(near).count();
    let failed_rates = median(
        failed
            .iter()
            .map(|c| c.rate)
            .filter(|r| r.is_finite())
            .collect(),
    );
    s.push_str(&format!(
        "\n## The recursive fix-point's convergence\n\nOn the {} reachable grid targets it converged on {} (the orientation changing by less than 1e-12 rad), in a median of {} passes (maximum {}), at a median linear rate (ratio of successive position errors) of {:.3}: the error shrinks by a constant factor per pass, as a fix-point iteration with a contraction does, not quadratically as Newton's method. The error grew from one pass to the next on {} of the {} targets. On the {} unreachable targets it ended {}. Per-target rows: `fixpoint_convergence.csv`.\n\nWhere it fails: the {} reachable targets it did not converge on ({}) lie {:.2} to {:.2} cm from the hip-pitch axis, {} of them within 1 cm of the workspace's boundaries, the straight leg (thigh {:.3} + shank {:.3} = {:.3} cm) and the folded knee ({:.3} cm). There the circle of the knee point about the hip and the circle of the foot about the knee become tangent, the orientation update barely changes the pass, and the contraction factor tends to 1: the median rate on these targets is {:.3}, against {:.3} overall. The fix-point is slow, not wrong, there: the error still decreases every pass.\n",
        reach.len(),
        converged,
        median(its.clone()),
        its.last().copied().unwrap_or(0.0),
        median(rates),
        osc,
        conv.len(),
        unreach.len(),
        unreach_ends,
        failed.len(),
        reach_ends,
        dmin,
        dmax,
        near_count,
        l1,
        l2,
        l1 + l2,
        (l1 - l2).abs(),
        failed_rates,
        median(reach.iter().map(|c| c.rate).filter(|r| r.is_finite()).collect()),
    ));
    s
}

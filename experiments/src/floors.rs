//! Floors under the times of the performance report (issue 12): a part of a method's time
//! measured alone, which an implementation that makes the same calls cannot remove (the
//! same libm calls; Clarabel's iterations on the same QPs). A floor is of the method as this
//! library computes it: another formulation (say, angles kept as cosine and sine between
//! passes, with fewer `atan2` and `sin_cos` calls) may lie under it.
//!
//! - The calls to libm a method makes: [`crate::flops::trace`] records them and
//!   [`crate::flops::LibmCalls::replay`] makes them again alone (`benches/performance.sh`
//!   times the replay in `thesis_timings` and `ik_methods`).
//! - The time Clarabel takes on the QPs of the baseline [`screwkin::ik::qp`]: [`first_step_qp`]
//!   builds the QP of its first step on a Clarabel solver with the baseline's settings;
//!   `benches/ik_methods.rs` times Clarabel solving it, and `benches/performance.py`
//!   multiplies that time per interior-point iteration by the iterations of a whole solve
//!   ([`screwkin::ik::qp::QpSolution::interior_point_iterations`]). The same QP at
//!   [`loosest_settings`], times the number of QPs of the solve, estimates what looser
//!   settings leave of Clarabel's share: an estimate, not a floor (the later QPs at those
//!   settings, and a solve that takes another path, may need fewer iterations).

use crate::flops::{trace, Counted, LibmCalls};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use screwkin::backend::Arrays;
use screwkin::chain::Chain;
use screwkin::ik::closed_form;
use screwkin::ik::qp::{self, QpOptions};
use screwkin::ik::task::Task;
use screwkin::ik::thesis::{self, FixPointOptions};
use screwkin::prelude::*;
use screwkin::robots::robonova_right_leg;

/// The QP of the first step of [`screwkin::ik::qp::solve`] from `q = 0` with the default
/// [`QpOptions`] (joint limits on, damping `1e-9`, trust radius `0.5`), built as
/// `src/ik/qp.rs` builds it (the model `1/2 |J dq - e|^2 + mu/2 |dq|^2` divided by `|e|^2`,
/// an upper and a lower limit row of a nonnegative cone for each joint, the trust region as
/// a second-order cone) and solved once on a Clarabel solver with the same settings (no
/// printing, no presolve): the solver, ready to solve again, and the interior-point
/// iterations it took. `None` when a joint limit is not finite (the leg's are) or Clarabel
/// does not solve it.
pub fn first_step_qp(
    chain: &Chain<Nalgebra<f64>>,
    task: &Task<Nalgebra<f64>>,
) -> Option<(DefaultSolver<f64>, u32)> {
    first_step_qp_with(chain, task, qp::clarabel_settings().ok()?)
}

/// The loosest of Clarabel's settings the report times (2026-12-22): the baseline's, with
/// the gap and feasibility tolerances at 1e-1 (`tol_gap_abs`, `tol_gap_rel`, `tol_feas`; the
/// defaults are 1e-8), `tol_ktratio` at 1 (default 1e-6), and neither equilibration nor
/// iterative refinement. On the baseline's first QP it stops after fewer interior-point
/// iterations than at the defaults, with a less accurate step (`performance_facts` reports
/// both counts and both steps): for an estimate of how far Clarabel's settings alone bring
/// its time down, not settings for the baseline.
pub fn loosest_settings() -> Option<DefaultSettings<f64>> {
    Some(DefaultSettings {
        tol_gap_abs: 1e-1,
        tol_gap_rel: 1e-1,
        tol_feas: 1e-1,
        tol_ktratio: 1.0,
        equilibrate_enable: false,
        iterative_refinement_enable: false,
        ..qp::clarabel_settings().ok()?
    })
}

/// [`first_step_qp`] on a solver with `settings` (presolve must stay off, as the baseline's
/// data updating needs it): the solver, ready to solve again, and its interior-point
/// iterations. `None` as for [`first_step_qp`], or when Clarabel does not solve it or only
/// almost does.
pub fn first_step_qp_with(
    chain: &Chain<Nalgebra<f64>>,
    task: &Task<Nalgebra<f64>>,
    settings: DefaultSettings<f64>,
) -> Option<(DefaultSolver<f64>, u32)> {
    let opts = QpOptions::default();
    let n = chain.dof();
    let q = vec![0.0; n];
    let pose = chain.fk_space(&q).ok()?;
    let (e, j) = (task.error(&pose), task.jacobian(chain, &q, &pose).ok()?);
    // As src/ik/qp.rs: the model as it is when 1 / |e|^2 is not a number.
    let inv = 1.0 / e.iter().map(|x| x * x).sum::<f64>();
    let scale = if inv.is_finite() { inv } else { 1.0 };
    // P = (J^T J + mu I) / |e|^2, its upper triangle column by column; q = -J^T e / |e|^2.
    let (mut colptr, mut rowval, mut p) = (vec![0], Vec::new(), Vec::new());
    for c in 0..n {
        for r in 0..=c {
            let jtj: f64 = j.iter().map(|row| row[r] * row[c]).sum();
            rowval.push(r);
            p.push(scale * (jtj + if r == c { opts.damping } else { 0.0 }));
        }
        colptr.push(rowval.len());
    }
    let pm = CscMatrix::new(n, n, colptr, rowval, p);
    let lin: Vec<f64> = (0..n)
        .map(|a| -scale * j.iter().zip(&e).map(|(row, ei)| row[a] * ei).sum::<f64>())
        .collect();
    // Rows 2i and 2i + 1: joint i's upper and lower limit; row 2n: the cone's radius; rows
    // 2n + 1 + i: the cone's dq_i.
    let (mut colptr, mut rowval, mut nz, mut b) = (vec![0], Vec::new(), Vec::new(), Vec::new());
    for (i, joint) in chain.joints().iter().enumerate() {
        if !(joint.lower.is_finite() && joint.upper.is_finite()) {
            return None;
        }
        rowval.extend([2 * i, 2 * i + 1, 2 * n + 1 + i]);
        nz.extend([1.0, -1.0, -1.0]);
        colptr.push(rowval.len());
        b.extend([joint.upper - q[i], -(joint.lower - q[i])]);
    }
    b.push(opts.trust_radius);
    b.extend(std::iter::repeat_n(0.0, n));
    let a = CscMatrix::new(3 * n + 1, n, colptr, rowval, nz);
    let cones = [
        SupportedConeT::NonnegativeConeT(2 * n),
        SupportedConeT::SecondOrderConeT(n + 1),
    ];
    let mut solver = DefaultSolver::new(&pm, &lin, &a, &b, &cones, settings).ok()?;
    solver.solve();
    if solver.solution.status != SolverStatus::Solved {
        return None;
    }
    let iterations = solver.info.iterations;
    Some((solver, iterations))
}

/// The Robonova right leg on the counting scalar.
fn counted_leg() -> Chain<Arrays<Counted>> {
    robonova_right_leg::<Arrays<Counted>>()
}

/// The libm calls of the thesis's walk over `positions` (its method, the fix-point per
/// position from the state the previous one left, as `thesis::step_sequence`).
pub fn walk_libm_calls(positions: &[[f64; 3]]) -> LibmCalls {
    let leg = counted_leg();
    let walk: Vec<[Counted; 3]> = positions.iter().map(|h| h.map(Counted::new)).collect();
    trace(|| thesis::step_sequence(&leg, &walk, FixPointOptions::default(), false).unwrap()).1
}

/// The libm calls of `closed_form::sagittal_two_joint_no_heap` on `target` when its first
/// branch is exact, inside the limits and reaches the target, so that it computes that branch
/// alone and answers with it (the stack-held closed form is of f64 only: its calls are those
/// of `sagittal_two_joint_first_branch`, generic, and of that branch's forward kinematics).
/// `None` when the first branch is not such a branch at this target.
pub fn closed_form_libm_calls(target: [f64; 3]) -> Option<LibmCalls> {
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    let first = closed_form::sagittal_two_joint_first_branch(&leg, target).ok()?;
    let t = Nalgebra::<f64>::vec3(target[0], target[1], target[2]);
    closed_form::taken_whatever_follows(&leg, &first, &t)?;
    let counted = counted_leg();
    let t = target.map(Counted::new);
    Some(
        trace(|| {
            let (q, _) = closed_form::sagittal_two_joint_first_branch(&counted, t).unwrap();
            counted.fk_space(&q).unwrap()
        })
        .1,
    )
}

/// The libm calls of `thesis::sagittal_two_joint_fixpoint_no_heap` on `target`.
pub fn fixpoint_libm_calls(target: [f64; 3]) -> LibmCalls {
    let leg = counted_leg();
    let t = target.map(Counted::new);
    trace(|| {
        thesis::sagittal_two_joint_fixpoint_no_heap(&leg, t, FixPointOptions::default()).unwrap()
    })
    .1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On 4.2.3's target the stack-held closed form computes its first branch alone: PK3
    /// (one `atan2`, one `acos`), the knee's motion (one `sin_cos`), PK1 (one `atan2`), and
    /// the forward kinematics of the answer, whose two joints not at 0 make two `sin_cos`.
    /// On a target out of reach (its one branch least squares) there is no such recipe.
    #[test]
    fn the_closed_form_s_calls_are_those_of_its_first_branch_alone() {
        let target = crate::thesis_data::thesis()
            .unwrap()
            .target("4.2.3")
            .unwrap();
        let calls = closed_form_libm_calls(target).expect("its first branch is taken alone");
        let counts = (
            calls.sin_cos.len(),
            calls.atan2.len(),
            calls.acos.len(),
            calls.asin.len(),
            calls.other.len(),
        );
        assert_eq!(counts, (3, 2, 1, 0, 0));
        let leg = robonova_right_leg::<Nalgebra<f64>>();
        let far = [2.5, 60.0, -17.0];
        let (_, exact) = closed_form::sagittal_two_joint_first_branch(&leg, far).unwrap();
        assert!(!exact);
        assert!(closed_form_libm_calls(far).is_none());
    }

    /// The QP built here is the baseline's first: its step, taken from `q = 0` (and kept
    /// inside the limits), is the angles of the baseline stopped after one step (which it
    /// accepts: its error is below the start's).
    #[test]
    fn the_first_step_qp_is_the_baselines_first_step() {
        let leg = robonova_right_leg::<Nalgebra<f64>>();
        let two = leg.subchain(&[1, 2]).unwrap();
        for target in [[2.5, 5.0, -15.0], [2.5, -3.0, -17.0], [2.5, 1.0, -18.5]] {
            let task = Task::position(target);
            let (solver, iterations) = first_step_qp(&two, &task).unwrap();
            assert!(iterations >= 1);
            let step: Vec<f64> = solver
                .solution
                .x
                .iter()
                .zip(two.joints())
                .map(|(d, j)| d.max(j.lower).min(j.upper))
                .collect();
            let mut one_step = QpOptions::default();
            one_step.iterations.max_iterations = 1;
            let baseline = qp::solve(&two, &task, &[0.0, 0.0], one_step).unwrap();
            let start = task.position_error(&two.fk_space(&[0.0, 0.0]).unwrap());
            assert!(
                baseline.solution.position_error < start,
                "{target:?}: step not taken"
            );
            for (a, b) in step.iter().zip(&baseline.solution.angles) {
                assert!(
                    (a - b).abs() <= 1e-9,
                    "{target:?}: {step:?} against {:?}",
                    baseline.solution.angles
                );
            }
        }
    }

    /// The loosest settings make Clarabel stop sooner on the same first QP, with a step that
    /// is still inside the trust region (radius 0.5) and points the baseline's way (within 30
    /// degrees of it); the baseline's settings are those of `src/ik/qp.rs` (the test above).
    #[test]
    fn the_loosest_settings_take_fewer_iterations_to_a_nearby_step() {
        let leg = robonova_right_leg::<Nalgebra<f64>>();
        let two = leg.subchain(&[1, 2]).unwrap();
        for target in [[2.5, 5.0, -15.0], [2.5, -3.0, -17.0], [2.5, 1.0, -18.5]] {
            let task = Task::position(target);
            let (base, k_base) = first_step_qp(&two, &task).unwrap();
            let (loose, k_loose) =
                first_step_qp_with(&two, &task, loosest_settings().unwrap()).unwrap();
            assert!(k_loose < k_base, "{target:?}: {k_loose} against {k_base}");
            let (a, b) = (&base.solution.x, &loose.solution.x);
            let norm = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!(norm(b) <= QpOptions::default().trust_radius * (1.0 + 1e-6));
            let cos = a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>() / (norm(a) * norm(b));
            assert!(
                cos > 30f64.to_radians().cos(),
                "{target:?}: {a:?} against {b:?}"
            );
        }
    }
}

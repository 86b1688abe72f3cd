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
//!   builds the QP of its first step ([`screwkin::internals::first_step_qp`], the problem the
//!   baseline itself gives Clarabel) on a Clarabel solver with the baseline's settings;
//!   `benches/ik_methods.rs` times Clarabel solving it, and `benches/performance.py`
//!   multiplies that time per interior-point iteration by the iterations of a whole solve
//!   ([`screwkin::ik::SolverReport::iterations`]). The same QP at
//!   [`loosest_settings`], times the number of QPs of the solve, estimates what looser
//!   settings leave of Clarabel's share: an estimate, not a floor (the later QPs at those
//!   settings, and a solve that takes another path, may need fewer iterations).

use crate::flops::{trace, Counted, LibmCalls};
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus};
use screwkin::backend::Arrays;
use screwkin::chain::Chain;
use screwkin::internals;
use screwkin::prelude::*;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{self, FixPointOptions};

/// The QP of the first step of the baseline ([`ClarabelQp`] with its defaults, the limits
/// inside the solve) from `q = 0`, as the library builds it ([`internals::first_step_qp`]), solved
/// once on a Clarabel solver with the baseline's settings ([`internals::clarabel_settings`]): the
/// solver, ready to solve again, and the interior-point iterations it took. `None` when
/// Clarabel does not solve it.
pub fn first_step_qp(
    chain: &Chain<Nalgebra<f64>>,
    task: &Task<Nalgebra<f64>>,
) -> Option<(DefaultSolver<f64>, u32)> {
    first_step_qp_with(chain, task, internals::clarabel_settings().ok()?)
}

/// The loosest of Clarabel's settings the report times: the baseline's, with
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
        ..internals::clarabel_settings().ok()?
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
    let q0 = vec![0.0; chain.dof()];
    let options = IkOptions::within_limits();
    let step = internals::first_step_qp(chain, task, &q0, &ClarabelQp::default(), &options).ok()?;
    let mut solver =
        DefaultSolver::new(&step.p, &step.q, &step.a, &step.b, &step.cones, settings).ok()?;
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
/// position from the state the previous one left, as `thesis_ik::step_sequence`).
pub fn walk_libm_calls(positions: &[[f64; 3]]) -> LibmCalls {
    let leg = counted_leg();
    let walk: Vec<[Counted; 3]> = positions.iter().map(|h| h.map(Counted::new)).collect();
    trace(|| {
        thesis_ik::step_sequence(&leg, &walk, FixPointOptions::default(), Limits::Ignore).unwrap()
    })
    .1
}

/// The libm calls of `closed_form::sagittal_two_joint_no_heap` on `target` when its first
/// branch is exact, inside the limits and reaches the target, so that it computes that branch
/// alone and answers with it (the stack-held closed form is of f64 only: its calls are those
/// of the library's `sagittal_two_joint_first_branch`, generic, and of that branch's forward
/// kinematics; `screwkin::internals`). `None` when the first branch is not such a branch at
/// this target.
pub fn closed_form_libm_calls(target: [f64; 3]) -> Option<LibmCalls> {
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    let first = internals::sagittal_two_joint_first_branch(&leg, target).ok()?;
    let t = Nalgebra::<f64>::vec3(target[0], target[1], target[2]);
    internals::taken_whatever_follows(&leg, &first, &t)?;
    let counted = counted_leg();
    let t = target.map(Counted::new);
    Some(
        trace(|| {
            let (q, _) = internals::sagittal_two_joint_first_branch(&counted, t).unwrap();
            counted.fk_space(&q).unwrap()
        })
        .1,
    )
}

/// The libm calls of `thesis_ik::sagittal_two_joint_fixpoint_no_heap` on `target`.
pub fn fixpoint_libm_calls(target: [f64; 3]) -> LibmCalls {
    let leg = counted_leg();
    let t = target.map(Counted::new);
    trace(|| {
        thesis_ik::sagittal_two_joint_fixpoint_no_heap(&leg, t, FixPointOptions::default()).unwrap()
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
        let (_, exact) = internals::sagittal_two_joint_first_branch(&leg, far).unwrap();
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
        for target in [[2.5, 4.5, -15.5], [2.5, -3.5, -16.5], [2.5, 1.0, -18.5]] {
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
            let mut one_step = IkOptions::within_limits();
            one_step.iterations.max_iterations = 1;
            let baseline = ClarabelQp::default()
                .solve(&two, &task, &[0.0, 0.0], &one_step)
                .unwrap();
            let start = task.position_error(&two.fk_space(&[0.0, 0.0]).unwrap());
            assert!(
                baseline.position_error < start,
                "{target:?}: step not taken"
            );
            for (a, b) in step.iter().zip(&baseline.angles) {
                assert!(
                    (a - b).abs() <= 1e-9,
                    "{target:?}: {step:?} against {:?}",
                    baseline.angles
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
        for target in [[2.5, 4.5, -15.5], [2.5, -3.5, -16.5], [2.5, 1.0, -18.5]] {
            let task = Task::position(target);
            let (base, k_base) = first_step_qp(&two, &task).unwrap();
            let (loose, k_loose) =
                first_step_qp_with(&two, &task, loosest_settings().unwrap()).unwrap();
            assert!(k_loose < k_base, "{target:?}: {k_loose} against {k_base}");
            let (a, b) = (&base.solution.x, &loose.solution.x);
            let norm = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!(norm(b) <= ClarabelQp::default().trust_radius * (1.0 + 1e-6));
            let cos = a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>() / (norm(a) * norm(b));
            assert!(
                cos > 30f64.to_radians().cos(),
                "{target:?}: {a:?} against {b:?}"
            );
        }
    }
}

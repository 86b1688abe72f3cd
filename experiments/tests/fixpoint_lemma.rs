//! The fix-point lemma of the thesis's recursive POE (proofs/lemmas/fixpoint.md), checked
//! numerically: an exact IK solution's orientation is a fixed point of one pass; at a fixed
//! point the foot is on the target; and the fix-point's observed linear rate is `|T'(phi*)|`,
//! the derivative of the pass's orientation map at the fixed point, computed by dual numbers
//! through the library's own pass, whose median over the comparison's reachable grid is the
//! comparison's median rate.

use screwkin::backend::dual::Dual;
use screwkin::backend::{Arrays, FieldBackend, Nalgebra};
use screwkin::lie::{LieGroup, SE3, SO3};
use screwkin::robonova::model::{leg, robonova_right_leg};
use screwkin::robonova::thesis_ik::{self, two_joint_pass, FixPointOptions};
use screwkin_experiments::ik_comparison::{convergence, grid};

type B = Nalgebra<f64>;
type D = Arrays<Dual<f64>>;

/// The angle of a rotation about x: `atan2(R[2][1], R[1][1])`.
fn x_angle<T: screwkin::backend::Real>(rows: [[T; 3]; 3]) -> T {
    rows[2][1].atan2(rows[1][1])
}

/// One pass's orientation map `T(phi)`: the pass asked for the orientation `Rot(x, phi)` at
/// `target` returns the orientation it reaches; value and derivative by dual numbers.
fn pass_map(target: [f64; 3], phi: f64) -> (f64, f64) {
    let chain = robonova_right_leg::<D>();
    // cos and sin of phi + eps: their derivatives are -sin and cos.
    let c = Dual::<f64>::new(phi.cos(), -phi.sin());
    let s = Dual::<f64>::new(phi.sin(), phi.cos());
    let (o, z) = (Dual::<f64>::constant(1.0), Dual::<f64>::constant(0.0));
    let rot = SO3::<D>::from_matrix([[o, z, z], [z, c, -s], [z, s, c]]).unwrap();
    let t = target.map(Dual::<f64>::constant);
    let desired = SE3::<D>::from_parts(rot, t);
    let foot = *chain.home().translation();
    let pass = two_joint_pass(
        &chain,
        leg::HIP_PITCH,
        leg::KNEE,
        chain.home(),
        &foot,
        &desired,
    )
    .unwrap();
    let phi_next = x_angle(pass.reached.rotation().rows());
    (phi_next.value(), phi_next.derivative())
}

#[test]
fn exact_solutions_are_fixed_points_and_fixed_points_reach_the_target() {
    let chain = robonova_right_leg::<B>();
    for (t2, t3) in [(0.3, -0.6), (-0.5, -1.0), (0.9, -0.2), (0.0, -1.4)] {
        let mut q = vec![0.0; 5];
        q[leg::HIP_PITCH] = t2;
        q[leg::KNEE] = t3;
        let g = chain.fk_space(&q).unwrap();
        let t = B::to_array3(g.translation());
        // One pass asked for the exact solution's own orientation returns it unchanged.
        let foot = *chain.home().translation();
        let pass =
            two_joint_pass(&chain, leg::HIP_PITCH, leg::KNEE, chain.home(), &foot, &g).unwrap();
        assert!((pass.theta_a - t2).abs() < 1e-12 && (pass.theta_b - t3).abs() < 1e-12);
        assert!(
            pass.reached.rotation().max_abs_diff(g.rotation()) < 1e-12,
            "a fixed point"
        );
        // The map's value at that orientation is the orientation: T(phi*) = phi*.
        let phi = x_angle(g.rotation().rows());
        let (next, _) = pass_map(t, phi);
        assert!((next - phi).abs() < 1e-12);
        // And at the fix-point's fixed point the foot is on the target.
        let s = thesis_ik::sagittal_two_joint_fixpoint(
            &chain,
            t,
            FixPointOptions::default(),
            screwkin::ik::Limits::Ignore,
        )
        .unwrap();
        assert!(s.reached, "{t:?}: {}", s.position_error);
    }
}

#[test]
fn the_observed_rate_is_the_derivative_of_the_pass_at_its_fixed_point() {
    let chain = robonova_right_leg::<B>();
    let targets = grid(1.0);
    let rows = convergence(&targets).unwrap();
    let mut derivatives = Vec::new();
    let mut compared = 0;
    for c in rows
        .iter()
        .filter(|c| c.reachable && c.status == screwkin::ik::IkStatus::Converged)
    {
        let t = [2.5, c.target.0, c.target.1];
        let s = thesis_ik::sagittal_two_joint_fixpoint(
            &chain,
            t,
            FixPointOptions::default(),
            screwkin::ik::Limits::Ignore,
        )
        .unwrap();
        let phi = x_angle(s.end_effector.rotation().rows());
        let (next, d) = pass_map(t, phi);
        assert!(
            (next - phi).abs() < 1e-9,
            "{t:?}: not a fixed point of the map"
        );
        derivatives.push(d.abs());
        // The ratio of successive errors in the linear regime (errors between 1e-9 and 1e-3 cm).
        let r = &s.residuals;
        let late: Vec<f64> = r
            .windows(2)
            .filter(|w| w[0] > 1e-9 && w[0] < 1e-3 && w[1] > 1e-11)
            .map(|w| w[1] / w[0])
            .collect();
        if let Some(last) = late.last() {
            assert!(
                (last - d.abs()).abs() < 0.02 * (1.0 + d.abs()),
                "{t:?}: observed {last}, |T'| {}",
                d.abs()
            );
            compared += 1;
        }
        // Below 1, as a contraction; the fix-point converged.
        assert!(d.abs() < 1.0, "{t:?}: |T'| = {}", d.abs());
    }
    assert!(compared > 300, "{compared} targets compared");
    derivatives.sort_by(f64::total_cmp);
    let median_derivative = derivatives[derivatives.len() / 2];
    let mut rates: Vec<f64> = rows
        .iter()
        .filter(|c| c.reachable && c.rate.is_finite())
        .map(|c| c.rate)
        .collect();
    rates.sort_by(f64::total_cmp);
    let median_rate = rates[rates.len() / 2];
    assert!(
        (median_derivative - median_rate).abs() < 0.03,
        "median |T'| {median_derivative} vs the comparison's median rate {median_rate}"
    );
}

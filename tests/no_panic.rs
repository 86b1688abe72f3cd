//! No panic from the public API on any input, and no non-finite number in any `Ok`.
//!
//! Every public function that takes a chain, a joint index, a twist, a matrix or a target is
//! driven with arbitrary values: chains of 0 to 8 joints with random, degenerate, non-unit
//! and non-finite axes, revolute and prismatic; joint values and targets that are ordinary,
//! huge (up to 1e300), tiny (down to 1e-300), zero, NaN or infinite; joint indices past the
//! end. Each call must return (`Ok` or `Err`), and every number in an `Ok` must be finite.

use proptest::prelude::*;
use screwkin::chain::{Chain, Joint};
use screwkin::ik::task::Task;
use screwkin::ik::{self, IkSolution};
use screwkin::prelude::*;
use screwkin::robonova::closed_form;
use screwkin::robonova::thesis_ik::{self, FixPointOptions};
use screwkin::subproblems::{pk1, pk2, pk3, RotationAxis};

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// Either request about the joint limits.
fn any_limits() -> BoxedStrategy<Limits> {
    prop_oneof![Just(Limits::Ignore), Just(Limits::Respect)].boxed()
}

/// A number of any kind: mostly ordinary, sometimes huge, tiny, zero or not finite.
fn any_number() -> BoxedStrategy<f64> {
    prop_oneof![
        6 => -30.0..30.0f64,
        1 => prop_oneof![Just(1e9), Just(-1e9), Just(1e12), Just(-1e300), Just(1e300)],
        1 => prop_oneof![Just(1e-300), Just(-1e-300), Just(5e-324), Just(0.0), Just(-0.0)],
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
    ]
    .boxed()
}

fn any_point() -> BoxedStrategy<[f64; 3]> {
    [any_number(), any_number(), any_number()].boxed()
}

/// Axes: unit, zero, non-unit, nearly unit, or arbitrary.
fn any_axis() -> BoxedStrategy<[f64; 3]> {
    prop_oneof![
        4 => (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(x, y, z)| {
            let n = (x * x + y * y + z * z).sqrt();
            if n < 1e-3 { [1.0, 0.0, 0.0] } else { [x / n, y / n, z / n] }
        }),
        1 => Just([0.0, 0.0, 0.0]),
        1 => Just([0.0, 2.0, 0.0]),
        1 => Just([1.0 + 1e-9, 0.0, 0.0]),
        1 => any_point(),
    ]
    .boxed()
}

/// A joint as the user would describe it; it may be rejected by the constructor.
#[derive(Clone, Debug)]
struct JointSpec {
    revolute: bool,
    axis: [f64; 3],
    point: [f64; 3],
    limits: (f64, f64),
}

fn any_joint() -> BoxedStrategy<JointSpec> {
    (
        prop::bool::weighted(0.8),
        any_axis(),
        any_point(),
        prop_oneof![
            4 => Just((-2.0, 2.0)),
            1 => Just((1.0, -1.0)),
            1 => (any_number(), any_number()),
        ],
    )
        .prop_map(|(revolute, axis, point, limits)| JointSpec {
            revolute,
            axis,
            point,
            limits,
        })
        .boxed()
}

/// A chain of 0 to 8 joints, built from the joints the constructors accept (so that odd but
/// valid geometry reaches the algorithms), with a home pose from any translation.
fn random_chain() -> BoxedStrategy<Option<Chain<B>>> {
    (prop::collection::vec(any_joint(), 0..=8), any_point())
        .prop_map(|(specs, home)| {
            let joints: Vec<Joint<B>> = specs
                .iter()
                .enumerate()
                .filter_map(|(i, s)| {
                    let name = format!("j{i}");
                    if s.revolute {
                        Joint::revolute(&name, s.axis, s.point, s.limits).ok()
                    } else {
                        Joint::prismatic(&name, s.axis, s.point, s.limits).ok()
                    }
                })
                .collect();
            let home = SE3::<B>::from_translation(home).ok()?;
            Chain::new(joints, home).ok()
        })
        .boxed()
}

/// A leg-like chain of 1 to 8 valid joints (so that the leg methods run to their end on
/// it): axes x or y with some joints tilted or prismatic, points scattered about a leg's.
fn leg_like_chain() -> BoxedStrategy<Option<Chain<B>>> {
    let joint = (
        prop::bool::weighted(0.9),
        prop_oneof![Just([1.0, 0.0, 0.0]), Just([0.0, 1.0, 0.0]), any_axis()],
        (-3.0..3.0f64, -3.0..3.0f64, -20.0..0.0f64),
    );
    (prop::collection::vec(joint, 1..=8), -25.0..-5.0f64)
        .prop_map(|(specs, foot)| {
            let joints: Vec<Joint<B>> = specs
                .iter()
                .enumerate()
                .filter_map(|(i, (revolute, axis, (x, y, z)))| {
                    let (name, point, limits) = (format!("j{i}"), [*x, *y, *z], (-2.0, 2.0));
                    if *revolute {
                        Joint::revolute(&name, *axis, point, limits).ok()
                    } else {
                        Joint::prismatic(&name, *axis, point, limits).ok()
                    }
                })
                .collect();
            Chain::new(joints, SE3::from_translation([2.5, 0.0, foot]).ok()?).ok()
        })
        .boxed()
}

fn any_chain() -> BoxedStrategy<Option<Chain<B>>> {
    prop_oneof![random_chain(), leg_like_chain()].boxed()
}

fn finite(x: f64) -> bool {
    x.is_finite()
}

fn finite_pose(g: &SE3<B>) -> bool {
    g.rows().iter().flatten().all(|x| finite(*x))
}

fn finite_twists(t: &[Twist<B>]) -> bool {
    t.iter().all(|x| x.to_vw_array().iter().all(|v| finite(*v)))
}

fn finite_solution(s: &IkSolution<B>) -> bool {
    s.angles.iter().all(|x| finite(*x))
        && finite_pose(&s.end_effector)
        && finite(s.position_error)
        && s.orientation_error.is_none_or(finite)
        && s.residuals.iter().all(|x| finite(*x))
        && s.iterations >= 1
}

/// An `Ok` solution holds finite numbers, its errors and `reached` are what forward
/// kinematics of its angles gives at `target`, and a status that claims success has reached.
fn check_solution(
    r: screwkin::Result<IkSolution<B>>,
    chain: &Chain<B>,
    target: [f64; 3],
) -> std::result::Result<(), TestCaseError> {
    let Ok(s) = r else { return Ok(()) };
    prop_assert!(finite_solution(&s), "non-finite solution {s:?}");
    prop_assert!(
        !s.status.claims_success() || s.reached,
        "claims {:?} but missed: {s:?}",
        s.status
    );
    let t = V::from(target);
    let tol = ik::reach_tolerance(t.norm());
    prop_assert!(!s.reached || s.position_error <= tol, "{s:?}");
    if let Ok(pose) = chain.fk_space(&s.angles) {
        let e = (pose.translation() - t).norm();
        prop_assert!(
            (e - s.position_error).abs() <= 1e-9 * (1.0 + e),
            "{e} vs {s:?}"
        );
        prop_assert!(pose.max_abs_diff(&s.end_effector) <= 1e-9 * (1.0 + e));
    }
    // The answer's word on the limits is the chain's, joints numbered from 0.
    if let Ok(v) = chain.limit_violations(&s.angles) {
        prop_assert_eq!(&s.limit_violations, &v, "{:?}", s);
        prop_assert_eq!(s.within_limits, v.is_empty());
    }
    prop_assert!(s.clamped.iter().all(|&j| j < chain.dof()), "{s:?}");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(192))]

    #[test]
    fn chains_forward_kinematics_and_jacobians(
        chain in any_chain(),
        q in prop::collection::vec(any_number(), 0..=9),
        keep in prop::collection::vec(0usize..10, 0..5),
        j in 0usize..10,
    ) {
        let Some(chain) = chain else { return Ok(()) };
        if let Ok(g) = chain.fk_space(&q) { prop_assert!(finite_pose(&g)); }
        if let Ok(g) = chain.fk_body(&q) { prop_assert!(finite_pose(&g)); }
        if let Ok(t) = chain.space_jacobian(&q) { prop_assert!(finite_twists(&t)); }
        if let Ok(t) = chain.body_jacobian(&q) { prop_assert!(finite_twists(&t)); }
        if let Ok(p) = chain.axis_points(&q) {
            prop_assert!(p.iter().all(|v| v.iter().all(|x| finite(*x))));
        }
        if let Ok(s) = chain.state(&q) { prop_assert!(finite_pose(&s.end_effector)); }
        if let Ok(r) = chain.rebased(&q) { prop_assert!(finite_pose(r.home())); }
        let _ = chain.subchain(&keep);
        let _ = chain.check_limits(&q);
        let _ = chain.limit_violations(&q);
        let _ = chain.joint(j);
        let m = chain.mirrored_x();
        prop_assert_eq!(m.dof(), chain.dof());
        // Clamping takes exactly the chain's count of finite values, and keeps them within
        // the limits; anything else is an error, never a silent truncation or a NaN made a
        // limit.
        match ik::clamp_to_limits(&chain, &q) {
            Ok((clamped, joints)) => {
                prop_assert_eq!(clamped.len(), chain.dof());
                prop_assert!(chain.within_limits(&clamped).unwrap());
                prop_assert!(joints.iter().all(|&i| clamped[i] != q[i]));
            }
            Err(_) => prop_assert!(chain.check_configuration(&q).is_err()),
        }
    }

    #[test]
    fn the_thesis_methods(
        chain in any_chain(),
        target in any_point(),
        other in any_point(),
        j in 0usize..10,
        a in 0usize..10,
        b in 0usize..10,
        limits in any_limits(),
        positions in prop::collection::vec(any_point(), 0..3),
    ) {
        let Some(chain) = chain else { return Ok(()) };
        let o = FixPointOptions { tolerance: 1e-12, max_iterations: 20, ..FixPointOptions::default() };
        check_solution(thesis_ik::pk1_single_joint(&chain, j, target, limits), &chain, target)?;
        if let Ok(desired) = SE3::<B>::from_translation(target) {
            check_solution(thesis_ik::pk1_in_poe(&chain, j, &desired, limits), &chain, target)?;
            let p = V::from(other);
            if let Ok(pass) = thesis_ik::two_joint_pass(&chain, a, b, chain.home(), &p, &desired) {
                prop_assert!(finite(pass.theta_a) && finite(pass.theta_b));
                prop_assert!(finite_pose(&pass.reached));
            }
            if let Ok((passes, _)) =
                thesis_ik::two_joint_fixpoint(&chain, a, b, chain.home(), &p, &V::from(target), o)
            {
                prop_assert!(!passes.is_empty() && passes.len() <= 20);
                prop_assert!(passes.iter().all(|p| finite_pose(&p.reached)));
            }
        }
        check_solution(thesis_ik::lateral(&chain, target, limits), &chain, target)?;
        let _ = thesis_ik::lateral_pass(&chain, target);
        check_solution(thesis_ik::sagittal_two_joint(&chain, target, limits), &chain, target)?;
        let _ = thesis_ik::sagittal_pass(&chain, &V::from(target), SO3::identity());
        check_solution(thesis_ik::sagittal_two_joint_fixpoint(&chain, target, o, limits), &chain, target)?;
        check_solution(thesis_ik::sagittal_three_joint_fixpoint(&chain, target, o, limits), &chain, target)?;
        let _ = thesis_ik::sagittal_three_joint_passes(&chain, target, o);
        let _ = thesis_ik::ankle_target(&chain, &V::from(target));
        if let Ok(steps) = thesis_ik::step_sequence(&chain, &positions, o, limits) {
            for s in steps {
                prop_assert!(finite_solution(&s.solution));
                prop_assert!(!s.solution.status.claims_success() || s.solution.reached, "{s:?}");
                prop_assert!(s.absolute_angles.iter().all(|x| finite(*x)));
            }
        }
    }

    #[test]
    fn the_closed_form_and_its_branch_rule(chain in any_chain(), target in any_point(), limits in any_limits()) {
        let Some(chain) = chain else { return Ok(()) };
        for branches in [
            closed_form::sagittal_two_joint(&chain, target),
            closed_form::sagittal_three_joint(&chain, target),
        ]
        .into_iter()
        .flatten()
        {
            prop_assert!(branches.iter().all(|(q, _)| q.iter().all(|x| finite(*x))));
            let _ = ik::closed_form::choose_branch(&chain, target, &branches);
        }
        check_solution(
            closed_form::sagittal_three_joint_ik(&chain, target, limits),
            &chain,
            target,
        )?;
        if let Ok(pose) = SE3::<B>::from_translation(target) {
            check_solution(
                ik::closed_form::six_joint_leg_ik(&chain, &pose, limits),
                &chain,
                target,
            )?;
        }
        // The whole leg, with the sole at the home orientation (its `reached` checks the sole).
        let sole = chain.home().rotation().clone();
        check_solution(
            closed_form::full_leg_ik(&chain, target, &sole, limits),
            &chain,
            target,
        )?;
    }
}

proptest! {
    // Each case runs up to four iterative solves (the QP on Clarabel): fewer cases.
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn the_numerical_methods(
        chain in any_chain(),
        target in any_point(),
        q0 in prop::collection::vec(any_number(), 0..=9),
        fit in prop::bool::weighted(0.85),
        weight in prop_oneof![Just(None), Just(Some(1.0)), any_number().prop_map(Some)],
        damping in any_number(),
        limits in any_limits(),
    ) {
        let Some(chain) = chain else { return Ok(()) };
        // Mostly one value per joint (so that the methods iterate), sometimes a wrong count.
        let q0: Vec<f64> = if fit {
            (0..chain.dof()).map(|i| q0.get(i).copied().filter(|x| x.abs() < 10.0).unwrap_or(0.1)).collect()
        } else {
            q0
        };
        let task = Task::<B> {
            position: V::from(target),
            orientation: weight.map(|w| (SO3::identity(), w)),
            tolerance: None,
        };
        let it = IterationOptions { max_iterations: 30, ..IterationOptions::default() };
        let options = IkOptions { iterations: it, limits };
        check_solution(Newton.solve(&chain, &task, &q0, &options), &chain, target)?;
        check_solution(Dls { damping }.solve(&chain, &task, &q0, &options), &chain, target)?;
        let qp = ClarabelQp::default().solve(&chain, &task, &q0, &options);
        check_solution(qp.clone(), &chain, target)?;
        if let Ok(s) = qp {
            if limits == Limits::Respect {
                prop_assert!(chain.limit_violations(&s.angles).is_ok_and(|v| v.is_empty()));
                prop_assert!(s.within_limits);
            }
        }
        if let Ok(pose) = chain.fk_space(&q0) {
            let _ = task.error(&pose);
        }
    }

    #[test]
    fn clamping_after_the_fact(chain in any_chain(), target in any_point()) {
        let Some(chain) = chain else { return Ok(()) };
        let o = FixPointOptions { tolerance: 1e-12, max_iterations: 10, ..FixPointOptions::default() };
        if let Ok(s) = thesis_ik::sagittal_two_joint_fixpoint(&chain, target, o, Limits::Ignore) {
            check_solution(ik::clamp_solution(&chain, s, &V::from(target), None), &chain, target)?;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn subproblems_twists_and_groups(
        w1 in any_axis(), r1 in any_point(), w2 in any_axis(), r2 in any_point(),
        p in any_point(), k in any_point(), delta in any_number(), theta in any_number(),
        m in [[any_number(), any_number(), any_number()], [any_number(), any_number(), any_number()], [any_number(), any_number(), any_number()]],
        quat in [any_number(), any_number(), any_number(), any_number()],
        u in [any_number(), any_number(), any_number()],
    ) {
        let (p, k) = (V::from(p), V::from(k));
        if let (Ok(a1), Ok(a2)) = (RotationAxis::<B>::new(w1, r1), RotationAxis::<B>::new(w2, r2)) {
            if let Ok(s) = pk1(&a1, &p, &k) { prop_assert!(finite(s.theta)); }
            if let Ok(s) = pk2(&a1, &a2, &p, &k) {
                prop_assert!(s.solutions.as_slice().iter().all(|(a, b)| finite(*a) && finite(*b)));
            }
            if let Ok(s) = pk3(&a1, &p, &k, delta) {
                prop_assert!(!s.solutions.is_empty());
                prop_assert!(finite(s.solutions.first()));
            }
        }
        if let Ok(t) = Twist::<B>::revolute(w1, r1) {
            let _ = RotationAxis::from_twist(&t);
            if screwkin::validate::check_angles("theta", &[theta]).is_ok() {
                let g = t.exp(theta);
                prop_assert!(finite_pose(&g), "{g:?}");
                let (xi, th) = Twist::log(&g);
                prop_assert!(finite(th) && xi.to_vw_array().iter().all(|x| finite(*x)));
            }
        }
        let _ = Twist::<B>::prismatic(w1);
        let _ = Twist::<B>::new(r1, r2);
        if let Ok(r) = SO3::<B>::from_matrix(m) {
            prop_assert!(r.rows().iter().flatten().all(|x| finite(*x)));
            prop_assert!(finite(r.log().angle()));
        }
        let _ = SO3::<B>::from_axis_angle(w1, theta);
        if let Ok(r) = SO3::<B>::from_rotation_vector(u) {
            prop_assert!(r.rows().iter().flatten().all(|x| finite(*x)));
        }
        let _ = SO3::<B>::from_quaternion_wxyz(quat);
        let _ = SO3::<B>::from_uniform_samples(u[0], u[1], u[2]);
        let rows = [
            [m[0][0], m[0][1], m[0][2], p.x],
            [m[1][0], m[1][1], m[1][2], p.y],
            [m[2][0], m[2][1], m[2][2], p.z],
            [0.0, 0.0, 0.0, 1.0],
        ];
        if let Ok(g) = SE3::<B>::from_matrix(rows) {
            prop_assert!(finite_pose(&g));
            let tau = g.log();
            prop_assert!(tau.to_vw_array().iter().all(|x| finite(*x)));
        }
        let _ = SE3::<B>::from_axis_angle(w1, theta, r1);
        if let Ok(g) = SE3::<B>::from_rotation_translation(SO3::identity(), r1) {
            prop_assert!(finite_pose(&g));
        }
    }
}

/// The three-joint methods and the whole leg rely on the virtual ankle (thesis eq. [92]):
/// `theta_4 = -(theta_2 + theta_3)` gives the sole back its home orientation only when the hip
/// pitch, knee and ankle pitch turn about one axis direction. Each refuses a chain where one
/// of them is prismatic, about another axis, or about the opposite direction. (A prismatic
/// ankle is how a proptest run in CI found the three-joint fix-point claiming
/// `Converged` on a miss: the fix-point had no such check.)
#[test]
fn the_virtual_ankle_methods_refuse_a_chain_without_one() {
    use screwkin::robonova::closed_form::{full_leg_ik, sagittal_three_joint_ik};
    let leg = screwkin::robonova::model::robonova_right_leg::<B>();
    let target = [2.5, 3.0, -16.0];
    let o = FixPointOptions::default();
    let sole = leg.home().rotation().clone();
    assert!(
        sagittal_three_joint_ik(&leg, target, Limits::Ignore)
            .unwrap()
            .reached
    );
    assert!(
        thesis_ik::sagittal_three_joint_fixpoint(&leg, target, o, Limits::Ignore)
            .unwrap()
            .reached
    );
    assert!(
        full_leg_ik(&leg, target, &sole, Limits::Ignore)
            .unwrap()
            .reached
    );
    assert!(thesis_ik::step_sequence(&leg, &[target], o, Limits::Ignore).is_ok());
    let with = |j: usize, joint: Joint<B>| {
        let mut joints = leg.joints().to_vec();
        joints[j] = joint;
        Chain::new(joints, leg.home().clone()).unwrap()
    };
    let (knee, ankle) = ([2.5, 2.9, -10.0], [2.5, 0.0, -15.0]);
    let limits = (-2.0, 2.0);
    let flipped_knee = with(
        2,
        Joint::revolute("knee", [-1.0, 0.0, 0.0], knee, limits).unwrap(),
    );
    // Why the check: on that chain the rule leaves the sole turned by -2 theta_3 (1 rad)
    // about x.
    let turned = flipped_knee.fk_space(&[0.0, 0.3, -0.5, 0.2, 0.0]).unwrap();
    let upright = leg.fk_space(&[0.0, 0.3, -0.5, 0.2, 0.0]).unwrap();
    assert!(upright.rotation().max_abs_diff(&SO3::identity()) < 1e-12);
    assert!((turned.rotation().matrix()[(1, 2)].abs() - 1.0f64.sin()).abs() < 1e-12);
    let chains = [
        flipped_knee,
        with(
            2,
            Joint::prismatic("knee", [1.0, 0.0, 0.0], knee, limits).unwrap(),
        ),
        with(
            3,
            Joint::prismatic("ankle", [1.0, 0.0, 0.0], ankle, limits).unwrap(),
        ),
        with(
            3,
            Joint::revolute("ankle", [0.0, 1.0, 0.0], ankle, limits).unwrap(),
        ),
        with(
            3,
            Joint::revolute("ankle", [-1.0, 0.0, 0.0], ankle, limits).unwrap(),
        ),
    ];
    for chain in &chains {
        // The check's own error, from each method (an axis about another direction, or none).
        let why = thesis_ik::check_virtual_ankle(chain).unwrap_err();
        assert!(
            matches!(why, Error::OutOfRange { .. } | Error::NotRevolute),
            "{why:?}"
        );
        assert_eq!(
            sagittal_three_joint_ik(chain, target, Limits::Ignore).unwrap_err(),
            why
        );
        let fixpoint = thesis_ik::sagittal_three_joint_fixpoint(chain, target, o, Limits::Ignore);
        assert_eq!(fixpoint.unwrap_err(), why);
        assert_eq!(
            thesis_ik::step_sequence(chain, &[target], o, Limits::Ignore).unwrap_err(),
            why
        );
        assert_eq!(
            full_leg_ik(chain, target, &sole, Limits::Ignore).unwrap_err(),
            why
        );
    }
    // The tolerance is inclusive: a knee axis (1, 2^-26, 0), of norm 1 in f64, is exactly
    // sqrt(eps) = 2^-26 from the hip pitch's and accepted; twice that is refused.
    let tilted = |y: f64| {
        with(
            2,
            Joint::revolute("knee", [1.0, y, 0.0], knee, limits).unwrap(),
        )
    };
    assert!(thesis_ik::check_virtual_ankle(&tilted(f64::EPSILON.sqrt())).is_ok());
    assert!(thesis_ik::check_virtual_ankle(&tilted(2.0 * f64::EPSILON.sqrt())).is_err());
    // Too short a chain: a typed error, not a panic.
    let short = Chain::new(leg.joints()[..3].to_vec(), leg.home().clone()).unwrap();
    assert!(matches!(
        thesis_ik::check_virtual_ankle(&short),
        Err(Error::WrongCount { .. })
    ));
}

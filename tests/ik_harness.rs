//! The IK property harness of `screwkin::testing::ik_harness` bites: an honest solver passes,
//! a dishonest one, one that leaves the limits, one that answers the wrong count and one that
//! never reaches are each caught, and the failure is shrunk to a minimal chain.

use proptest::prelude::*;
use screwkin::chain::Chain;
use screwkin::ik::task::Task;
use screwkin::prelude::*;
use screwkin::testing::ik_harness::{
    check_ik, check_solver, serial_chain, ChainOptions, IkAnswer, IkHarness,
};

type B = Nalgebra<f64>;

fn qp_ik(chain: &Chain<B>, target: [f64; 3]) -> IkAnswer {
    let q0: Vec<f64> = chain
        .joints()
        .iter()
        .map(|j| 0.0f64.clamp(j.lower, j.upper))
        .collect();
    match ClarabelQp::default().solve(
        chain,
        &Task::position(target),
        &q0,
        &IkOptions::within_limits(),
    ) {
        Ok(s) => IkAnswer {
            angles: s.angles,
            claims_reached: s.reached,
        },
        Err(_) => IkAnswer {
            angles: q0,
            claims_reached: false,
        },
    }
}

#[test]
fn the_clarabel_qp_is_honest_and_within_limits() {
    let h = IkHarness {
        cases: 48,
        ..IkHarness::default()
    };
    check_ik(&h, qp_ik).unwrap();
}

#[test]
fn a_dishonest_solver_is_caught_and_shrunk_to_one_joint() {
    let liar = |chain: &Chain<B>, _: [f64; 3]| IkAnswer {
        angles: vec![0.0; chain.dof()],
        claims_reached: true,
    };
    let f = check_ik(&IkHarness::default(), liar).unwrap_err();
    assert!(f.reason.contains("claims to reach"), "{f}");
    assert_eq!(f.chain.dof(), 1, "shrunk: {f}");
    // The witness does reach the target: the target was reachable.
    let g = f.chain.fk_space(&f.witness).unwrap();
    assert!((g.translation() - nalgebra::Vector3::from(f.target)).norm() < 1e-12);
}

#[test]
fn limits_counts_and_reaching_are_each_checked() {
    let outside = |chain: &Chain<B>, _: [f64; 3]| IkAnswer {
        angles: chain.joints().iter().map(|j| j.upper + 1.0).collect(),
        claims_reached: false,
    };
    let f = check_ik(&IkHarness::default(), outside).unwrap_err();
    assert!(f.reason.contains("outside their limits"), "{f}");
    assert!(check_ik(
        &IkHarness {
            require_limits: false,
            ..IkHarness::default()
        },
        outside
    )
    .is_ok());

    let short = |chain: &Chain<B>, _: [f64; 3]| IkAnswer {
        angles: vec![0.0; chain.dof() + 1],
        claims_reached: false,
    };
    assert!(check_ik(&IkHarness::default(), short)
        .unwrap_err()
        .reason
        .contains("values for a chain"));

    let nan = |chain: &Chain<B>, _: [f64; 3]| IkAnswer {
        angles: vec![f64::NAN; chain.dof()],
        claims_reached: false,
    };
    assert!(check_ik(&IkHarness::default(), nan)
        .unwrap_err()
        .reason
        .contains("non-finite"));

    let idle = |chain: &Chain<B>, _: [f64; 3]| IkAnswer {
        angles: vec![0.0; chain.dof()],
        claims_reached: false,
    };
    assert!(
        check_ik(&IkHarness::default(), idle).is_ok(),
        "honest and idle is allowed"
    );
    let f = check_ik(
        &IkHarness {
            require_reach: true,
            ..IkHarness::default()
        },
        idle,
    )
    .unwrap_err();
    assert!(f.reason.contains("misses a reachable target"), "{f}");
}

proptest! {
    /// The chain strategy keeps its promises: joint counts within bounds, unit axes, ordered
    /// limits, degenerate geometry when asked.
    #[test]
    fn chains_are_as_asked(chain in serial_chain(ChainOptions { min_joints: 2, max_joints: 5, degenerate: true, ..ChainOptions::default() })) {
        prop_assert!((2..=5).contains(&chain.dof()));
        for j in chain.joints() {
            let a = if j.kind == screwkin::chain::JointKind::Revolute { j.twist.w } else { j.twist.v };
            prop_assert!((a.norm() - 1.0).abs() < 1e-12);
            prop_assert!(j.lower < 0.0 && j.upper > 0.0);
        }
    }
}

/// A solver of the IK interface whose answer a test rewrites after the library's judgement:
/// an error instead of an answer, a false word on the limits, or `ignored` while asked to
/// respect them.
struct Liar(&'static str);

impl IkSolver<B> for Liar {
    fn name(&self) -> &'static str {
        self.0
    }
    fn limit_handling(&self) -> LimitHandling {
        LimitHandling::ClampedAfter
    }
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> screwkin::Result<IkSolution<B>> {
        let mut s = Dls::default().solve(chain, task, seed, options)?;
        match self.0 {
            "errs" => {
                return Err(screwkin::Error::SolverFailed {
                    status: "planted".into(),
                })
            }
            "inside" => {
                // Claims every answer is within the limits, and pushes one joint out.
                s.angles[0] = chain.joints()[0].upper + 1.0;
                s.within_limits = true;
                s.limit_violations = screwkin::ik::JointList::new();
            }
            "ignored" => s.limits = LimitHandling::Ignored,
            _ => {}
        }
        Ok(s)
    }
}

/// `check_solver` holds a solver to its answer's own fields as well as to its angles: the
/// honest DLS passes, and each lie is caught with its reason.
#[test]
fn check_solver_catches_errors_and_false_fields() {
    let h = IkHarness {
        cases: 24,
        ..IkHarness::default()
    };
    let options = IkOptions::within_limits();
    check_solver(&h, &Liar("honest"), &options).unwrap();
    let failure = check_solver(&h, &Liar("errs"), &options).unwrap_err();
    assert!(failure.reason.contains("the solver failed"), "{failure}");
    let failure = check_solver(&h, &Liar("inside"), &options).unwrap_err();
    assert!(failure.reason.contains("outside their limits"), "{failure}");
    let failure = check_solver(&h, &Liar("ignored"), &options).unwrap_err();
    assert!(failure.reason.contains("ignored them"), "{failure}");
}

/// Each degenerate geometry is imposed on its joint and on no other: an axis through the
/// origin moves only that joint's point, an axis parallel to the previous one copies the
/// previous axis, and a joint drawn without one keeps its own axis and point.
#[test]
fn each_degeneracy_changes_its_joint_alone() {
    use screwkin::testing::ik_harness::{build_chain, Degeneracy, JointSpec};
    let spec = |axis: [f64; 3], point: [f64; 3], degenerate| JointSpec {
        revolute: true,
        axis,
        point,
        limits: (-1.0, 1.0),
        degenerate,
    };
    let specs = [
        spec([1.0, 0.0, 0.0], [0.5, 0.5, 0.5], Degeneracy::None),
        spec([0.0, 1.0, 0.0], [0.2, -0.3, 0.4], Degeneracy::ThroughOrigin),
        spec(
            [0.0, 0.0, 1.0],
            [0.1, 0.1, 0.1],
            Degeneracy::ParallelToPrevious,
        ),
        spec(
            [1.0, 0.0, 0.0],
            [0.7, 0.0, 0.0],
            Degeneracy::ThroughPreviousPoint,
        ),
    ];
    let chain = build_chain(&specs, [0.0, 0.0, 1.0]).unwrap();
    let points: Vec<[f64; 3]> = chain.joints().iter().map(|j| j.point.into()).collect();
    let axes: Vec<[f64; 3]> = chain.joints().iter().map(|j| j.twist.w.into()).collect();
    assert_eq!(points[0], [0.5, 0.5, 0.5]);
    assert_eq!(points[1], [0.0; 3]);
    assert_eq!(axes[2], [0.0, 1.0, 0.0]);
    assert_eq!(points[2], [0.1, 0.1, 0.1]);
    assert_eq!(points[3], [0.1, 0.1, 0.1]);
    assert_eq!(axes[3], [1.0, 0.0, 0.0]);
}

//! `ik::restarts`: the generator against SplitMix64's published outputs, draws within the
//! limits, and the restarting method's rules (the seed first, restarts when a solve fails,
//! the same restarts for the same seed, the caps, what it says of the limits).

use screwkin::ik::restarts::{random_configuration, SplitMix64};
use screwkin::ik::RandomRestarts;
use screwkin::prelude::*;
use std::time::Duration;

/// SplitMix64 from state 0 gives 0xe220a8397b1dcdaf, then 0x6e789e6aa1b965f4 (Steele, Lea
/// & Flood's reference implementation); `next_f64` keeps their top 53 bits.
#[test]
fn the_generator_is_splitmix64() {
    let mut g = SplitMix64::new(0);
    let top = |x: u64| (x >> 11) as f64 / (1u64 << 53) as f64;
    assert_eq!(g.next_f64(), top(0xe220_a839_7b1d_cdaf));
    assert_eq!(g.next_f64(), top(0x6e78_9e6a_a1b9_65f4));
    let mut h = SplitMix64::new(1);
    assert_ne!(h.next_f64(), top(0xe220_a839_7b1d_cdaf));
}

fn two_link(elbow: (f64, f64)) -> ChainF64 {
    let shoulder = JointF64::revolute("shoulder", [0.0, 0.0, 1.0], [0.0; 3], (-3.0, 3.0));
    let elbow = JointF64::revolute("elbow", [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], elbow);
    let home = SE3F64::from_translation([2.0, 0.0, 0.0]).unwrap();
    ChainF64::new(vec![shoulder.unwrap(), elbow.unwrap()], home).unwrap()
}

/// Draws cover each joint's range and stay inside it: a narrow revolute range whole, a
/// prismatic range whole however wide.
#[test]
fn draws_cover_the_limits() {
    let slide = JointF64::prismatic("slide", [1.0, 0.0, 0.0], [0.0; 3], (-20.0, 20.0)).unwrap();
    let turn = JointF64::revolute("turn", [0.0, 0.0, 1.0], [0.0; 3], (0.2, 0.4)).unwrap();
    let chain = ChainF64::new(vec![slide, turn], SE3F64::identity()).unwrap();
    let mut rng = SplitMix64::new(3);
    let draws: Vec<Vec<f64>> = (0..2000)
        .map(|_| random_configuration(&chain, &mut rng))
        .collect();
    assert!(draws.iter().all(|q| chain.within_limits(q).unwrap()));
    let span = |i: usize| {
        let (lo, hi) = draws
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q[i]), b.max(q[i])));
        (lo, hi)
    };
    let (lo, hi) = span(0);
    assert!(lo < -19.0 && hi > 19.0, "{lo} {hi}");
    let (lo, hi) = span(1);
    assert!(lo < 0.21 && hi > 0.39, "{lo} {hi}");
    // Roughly uniform: a quarter of the slide's draws in each quarter of its range.
    let first_quarter = draws.iter().filter(|q| q[0] < -10.0).count();
    assert!((400..600).contains(&first_quarter), "{first_quarter}");
}

/// From a seed that the local solve alone cannot bring to a target within the limits (the
/// elbow's range excludes the straight path), restarts find it; with no restarts it fails.
#[test]
fn restarts_find_what_one_solve_misses() {
    let arm = two_link((0.5, 2.5));
    let target = *arm.fk_space(&[1.0, 2.0]).unwrap().translation();
    let task = TaskF64::position([target.x, target.y, target.z]).with_tolerance(1e-8);
    let options = IkOptions::within_limits();
    let seed = [-2.5, 0.5];
    let one = RandomRestarts {
        max_restarts: 0,
        ..RandomRestarts::default()
    };
    let lone = one.solve(&arm, &task, &seed, &options).unwrap();
    let many = RandomRestarts {
        timeout: Duration::from_secs(5),
        ..RandomRestarts::default()
    };
    let found = many.solve(&arm, &task, &seed, &options).unwrap();
    assert!(found.solved(), "{found:?}");
    assert_eq!(found.limits, LimitHandling::Enforced);
    // The same seed, the same restarts, the same answer.
    let again = many.solve(&arm, &task, &seed, &options).unwrap();
    assert_eq!(found.angles, again.angles);
    // Without restarts, whatever the one solve gives, within the limits; and it counts as
    // at most the iterations of the whole restarting solve.
    assert!(lone.within_limits);
    assert!(lone.iterations <= found.iterations);
    if !lone.solved() {
        assert!(found.iterations > lone.iterations);
    }
}

/// A target no configuration within the limits reaches: the best answer after the cap,
/// within the limits, not reached; a seed that solves is kept as it is; bad parameters are
/// errors; with the limits ignored, the answer says so.
#[test]
fn caps_the_seed_first_and_bad_parameters() {
    let arm = two_link((-0.5, 0.5));
    let far = *arm.fk_space(&[0.3, 1.2]).unwrap().translation();
    let task = TaskF64::position([far.x, far.y, far.z]);
    let capped = RandomRestarts {
        max_restarts: 5,
        timeout: Duration::from_secs(5),
        ..RandomRestarts::default()
    };
    let s = capped
        .solve(&arm, &task, &[0.0, 0.0], &IkOptions::within_limits())
        .unwrap();
    assert!(!s.reached && s.within_limits, "{s:?}");
    // The best of the attempts: no worse than the one solve from the seed.
    let lone = RandomRestarts {
        max_restarts: 0,
        ..capped
    }
    .solve(&arm, &task, &[0.0, 0.0], &IkOptions::within_limits())
    .unwrap();
    assert!(s.position_error <= lone.position_error + 1e-12);
    assert!(s.iterations > lone.iterations);
    // A seed that already solves: no iteration beyond the first solve's, the seed returned.
    let near = *arm.fk_space(&[0.3, 0.2]).unwrap().translation();
    let at = RandomRestarts::default()
        .solve(
            &arm,
            &TaskF64::position([near.x, near.y, near.z]),
            &[0.3, 0.2],
            &IkOptions::within_limits(),
        )
        .unwrap();
    assert!(at.solved() && (at.angles[0] - 0.3).abs() < 1e-12, "{at:?}");
    // Ignoring the limits: the elbow beyond them, reached, and said.
    let free = capped
        .solve(&arm, &task, &[0.0, 0.0], &IkOptions::default())
        .unwrap();
    assert!(free.reached && !free.within_limits && free.limits == LimitHandling::Ignored);
    for damping in [f64::NAN, -1.0, f64::INFINITY] {
        let bad = RandomRestarts {
            damping,
            ..RandomRestarts::default()
        };
        assert!(bad
            .solve(&arm, &task, &[0.0, 0.0], &IkOptions::default())
            .is_err());
    }
    assert!(RandomRestarts::default()
        .solve(&arm, &task, &[0.0], &IkOptions::default())
        .is_err());
    // Damped steps solve too.
    let damped = RandomRestarts {
        damping: 0.01,
        ..RandomRestarts::default()
    };
    let s = damped
        .solve(
            &arm,
            &TaskF64::position([near.x, near.y, near.z]),
            &[0.0, 0.0],
            &IkOptions::within_limits(),
        )
        .unwrap();
    assert!(s.solved(), "{s:?}");
}

/// A revolute joint wider than a turn is drawn over one turn inside its limits, centred as
/// near 0 as they allow: [0, 2 pi] of [0, 10], [-pi, pi] of [-10, 10], [-0.5, 2 pi - 0.5]
/// of [-0.5, 6], [1 - 2 pi, 1] of [-10, 1].
#[test]
fn wide_revolute_joints_are_drawn_over_one_turn() {
    use std::f64::consts::{PI, TAU};
    for ((lower, upper), (lo, hi)) in [
        ((0.0, 10.0), (0.0, TAU)),
        ((-10.0, 10.0), (-PI, PI)),
        ((-0.5, 6.0), (-0.5, TAU - 0.5)),
        ((-10.0, 1.0), (1.0 - TAU, 1.0)),
    ] {
        let j = JointF64::revolute("j", [0.0, 0.0, 1.0], [0.0; 3], (lower, upper)).unwrap();
        let chain = ChainF64::new(vec![j], SE3F64::identity()).unwrap();
        let mut rng = SplitMix64::new(9);
        let draws: Vec<f64> = (0..4000)
            .map(|_| random_configuration(&chain, &mut rng)[0])
            .collect();
        let (min, max) = draws
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        assert!(
            min >= lo - 1e-12 && max <= hi + 1e-12,
            "{lower} {upper}: [{min}, {max}]"
        );
        assert!(
            min < lo + 0.05 && max > hi - 0.05,
            "{lower} {upper}: [{min}, {max}]"
        );
    }
}

//! No heap allocation per call on the hot paths: a counting global allocator wraps the
//! system allocator, and each operation is run (after a warm-up call) with the count read
//! before and after, in the calling thread (`allocations_per_call`).
//!
//! Checked alloc-free: SO(3) and SE(3) exp, log, compose, act, inverse, adjoint and the
//! Jacobians; a twist's exponential; PK1, PK2 and PK3; forward kinematics of the leg; the
//! closed form and the thesis's fix-point through their stack-held entry points
//! (`sagittal_two_joint_no_heap`, `sagittal_two_joint_fixpoint_no_heap`, which
//! `tests/no_heap_ik.rs` checks against the `Vec`-returning ones), on a target in reach and
//! one out of reach, and for the closed form one whose choice of branch depends on the
//! limits (a branch outside them). The counting allocator is `screwkin::testing::allocations`.

use screwkin::lie::{LieGroup, SO3Tangent, SE3, SO3};
use screwkin::prelude::*;
use screwkin::robonova::closed_form::sagittal_two_joint_no_heap;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{sagittal_two_joint_fixpoint_no_heap, FixPointOptions};
use screwkin::subproblems::{pk1, pk2, pk3, RotationAxis};
use screwkin::testing::allocations::{allocations_per_call, CountingAllocator};
use std::hint::black_box;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The allocations of 100 calls of `f` (after one warm-up call).
fn allocations<R>(f: impl FnMut() -> R) -> usize {
    (allocations_per_call(f) * 100.0).round() as usize
}

type B = Nalgebra<f64>;

#[test]
fn the_hot_paths_do_not_allocate() {
    let v = |x: f64, y: f64, z: f64| nalgebra::Vector3::new(x, y, z);
    let phi = SO3Tangent::<B>::new(0.3, -1.1, 0.8);
    let r = SO3::<B>::exp(&phi);
    let s = SO3::<B>::exp(&SO3Tangent::new(-0.4, 0.2, 2.9));
    let xi = Twist::<B>::from_vw_array([2.5, 0.4, -19.0, 0.3, -1.1, 0.8]);
    let g = SE3::<B>::exp(&xi);
    let h = SE3::<B>::exp(&Twist::from_vw_array([1.0, 2.0, 3.0, -0.4, 0.2, 2.9]));
    let p = v(1.0, -2.0, 0.5);
    let knee = Twist::<B>::revolute([1.0, 0.0, 0.0], [2.5, 2.9, -10.0]).unwrap();
    let hip_roll = RotationAxis::<B>::new([0.0, 1.0, 0.0], [2.5, 0.0, 0.0]).unwrap();
    let a1 = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let a2 = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let leg = robonova_right_leg::<B>();
    let q = [0.1, -0.4, 0.9, -0.5, 0.2];
    let in_reach = [2.5, 6.0, -17.0];
    let out_of_reach = [2.5, 30.0, -25.0];
    let one_branch_outside_limits = [2.5, 3.0, -16.0];
    // The targets are what they are named.
    assert!(sagittal_two_joint_no_heap(&leg, in_reach).unwrap().reached);
    assert!(
        !sagittal_two_joint_no_heap(&leg, out_of_reach)
            .unwrap()
            .reached
    );
    let both = screwkin::robonova::closed_form::sagittal_two_joint(&leg, one_branch_outside_limits)
        .unwrap();
    assert_eq!(
        both.iter()
            .filter(|(q, _)| leg.within_limits(q).unwrap())
            .count(),
        1
    );
    let fixpoint = |t: [f64; 3]| {
        allocations(|| {
            sagittal_two_joint_fixpoint_no_heap(&leg, black_box(t), FixPointOptions::default())
                .unwrap()
        })
    };
    let closed =
        |t: [f64; 3]| allocations(|| sagittal_two_joint_no_heap(&leg, black_box(t)).unwrap());
    let cases: Vec<(&str, usize)> = vec![
        (
            "leg fk_space",
            allocations(|| leg.fk_space(black_box(&q)).unwrap()),
        ),
        ("closed form, in reach", closed(in_reach)),
        ("closed form, out of reach", closed(out_of_reach)),
        (
            "closed form, a branch outside the limits",
            closed(one_branch_outside_limits),
        ),
        ("fix-point, in reach", fixpoint(in_reach)),
        ("fix-point, out of reach", fixpoint(out_of_reach)),
        ("SO3::exp", allocations(|| SO3::<B>::exp(black_box(&phi)))),
        ("SO3::log", allocations(|| black_box(&s).log())),
        ("SO3::compose", allocations(|| black_box(&r).compose(&s))),
        ("SO3::act", allocations(|| black_box(&r).act(&p))),
        (
            "SO3::right_jacobian",
            allocations(|| SO3::<B>::right_jacobian(black_box(&phi))),
        ),
        (
            "SO3::right_jacobian_inverse",
            allocations(|| SO3::<B>::right_jacobian_inverse(black_box(&phi))),
        ),
        ("SE3::exp", allocations(|| SE3::<B>::exp(black_box(&xi)))),
        ("SE3::log", allocations(|| black_box(&h).log())),
        ("SE3::compose", allocations(|| black_box(&g).compose(&h))),
        ("SE3::inverse", allocations(|| black_box(&g).inverse())),
        ("SE3::act", allocations(|| black_box(&g).act(&p))),
        ("SE3::adjoint", allocations(|| black_box(&g).adjoint())),
        (
            "SE3::right_jacobian",
            allocations(|| SE3::<B>::right_jacobian(black_box(&xi))),
        ),
        ("Twist::exp", allocations(|| black_box(&knee).exp(0.7))),
        (
            "pk1",
            allocations(|| {
                pk1(
                    &hip_roll,
                    black_box(&v(2.5, 0.0, -19.0)),
                    &v(20.5, 0.0, 0.0),
                )
                .unwrap()
            }),
        ),
        (
            "pk2",
            allocations(|| pk2(&a1, &a2, black_box(&v(1.0, 0.0, 0.0)), &v(0.0, 0.6, 0.8)).unwrap()),
        ),
        (
            "pk3",
            allocations(|| pk3(&a1, black_box(&v(1.0, 0.0, 0.0)), &v(0.0, 2.0, 0.0), 2.0).unwrap()),
        ),
    ];
    let allocating: Vec<_> = cases.iter().filter(|(_, n)| *n > 0).collect();
    assert!(allocating.is_empty(), "allocating per call: {allocating:?}");
    // The counter counts: a call that allocates is seen.
    assert!(allocations(|| vec![1.0_f64; 5]) >= 100);
}

/// The counter counts: a call that makes one `Vec` is one allocation a call, and two `Vec`s
/// add two to the thread's count and at least two to the process's (other tests' threads
/// add theirs).
#[test]
fn the_counter_counts_each_allocation() {
    use screwkin::testing::allocations::{allocations_so_far, thread_allocations_so_far};
    assert_eq!(allocations_per_call(|| black_box(vec![1u8; 3])), 1.0);
    let (process, thread) = (allocations_so_far(), thread_allocations_so_far());
    black_box(vec![1u8; 3]);
    black_box(vec![2u8; 5]);
    assert_eq!(thread_allocations_so_far(), thread + 2);
    assert!(allocations_so_far() >= process + 2);
}

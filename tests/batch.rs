//! `ik::batch`: the parallel batch gives exactly the serial results, in the order of the
//! targets, for a method that iterates (the fix-point) and with errors among the results.

use screwkin::ik::batch::{solve_batch, solve_batch_serial, threads};
use screwkin::ik::thesis::{sagittal_two_joint_fixpoint, FixPointOptions};
use screwkin::prelude::*;

#[test]
fn the_parallel_batch_is_the_serial_batch_in_order() {
    let leg = screwkin::robots::robonova_right_leg::<Nalgebra<f64>>();
    let mut targets: Vec<[f64; 3]> = (0..300)
        .map(|i| {
            let s = i as f64;
            [
                2.5,
                -12.0 + (s * 0.618_034) % 24.0,
                -24.0 + (s * 0.414_214) % 22.0,
            ]
        })
        .collect();
    targets.push([f64::NAN, 0.0, 0.0]); // an error, kept in its place
    let solve = |t: &[f64; 3]| {
        sagittal_two_joint_fixpoint(&leg, *t, FixPointOptions::default(), false)
            .map(|s| (s.angles, s.iterations, s.reached))
            .map_err(|e| e.to_string())
    };
    let parallel = solve_batch(&targets, solve);
    let serial = solve_batch_serial(&targets, solve);
    assert_eq!(parallel.len(), targets.len());
    assert_eq!(parallel, serial);
    assert!(parallel.last().unwrap().is_err());
    assert!(
        parallel
            .iter()
            .filter(|r| matches!(r, Ok((_, _, true))))
            .count()
            > 100
    );
    assert!(threads() >= 1);
}

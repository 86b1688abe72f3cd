//! `ik::batch`: the parallel batch gives exactly the serial results, in the order of the
//! targets, for a method that iterates (the fix-point; DLS through the IK interface) and
//! with errors among the results.

use screwkin::ik::batch::{map_batch, solve_batch, threads};
use screwkin::prelude::*;
use screwkin::robonova::thesis_ik::{sagittal_two_joint_fixpoint, FixPointOptions};

#[test]
fn the_parallel_batch_is_the_serial_batch_in_order() {
    let leg = screwkin::robonova::model::robonova_right_leg::<Nalgebra<f64>>();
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
        sagittal_two_joint_fixpoint(&leg, *t, FixPointOptions::default(), Limits::Ignore)
            .map(|s| (s.angles, s.iterations, s.reached))
            .map_err(|e| e.to_string())
    };
    let parallel = map_batch(&targets, solve);
    let serial: Vec<_> = targets.iter().map(solve).collect();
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
    // The same through the IK interface, a bad task among the good ones.
    let tasks: Vec<TaskF64> = targets.iter().map(|t| TaskF64::position(*t)).collect();
    let options = IkOptions::within_limits();
    let parallel = solve_batch(&Dls::default(), &leg, &tasks, &[0.0; 5], &options);
    let serial: Vec<_> = tasks
        .iter()
        .map(|t| Dls::default().solve(&leg, t, &[0.0; 5], &options))
        .collect();
    // (Errors compared by their messages: the NaN they carry is equal to nothing.)
    fn words(r: &[screwkin::Result<IkSolutionF64>]) -> Vec<Result<&IkSolutionF64, String>> {
        r.iter()
            .map(|x| x.as_ref().map_err(|e| e.to_string()))
            .collect()
    }
    assert_eq!(words(&parallel), words(&serial));
    assert!(parallel.last().unwrap().is_err());
    let solved = parallel.iter().flatten().filter(|s| s.solved()).count();
    assert!(solved > 100, "{solved}");
}

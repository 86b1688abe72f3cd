//! Many IK problems at once (feature `parallel`): a batch of targets solved on every core
//! through rayon's work-stealing pool, in the order of the targets.
//!
//! The solver is any function of one target (a closure over a chain and options), so every
//! method of [`crate::ik`] batches the same way. [`solve_batch_serial`] is the same loop on
//! one thread, the baseline the benchmark `ik_batch` compares with. Results are exactly the
//! serial ones: each target is solved independently, by the same function.
//!
//! ```
//! use screwkin::ik::batch::{solve_batch, solve_batch_serial};
//! use screwkin::ik::closed_form::sagittal_two_joint;
//! use screwkin::prelude::*;
//! let leg = screwkin::robots::robonova_right_leg::<Nalgebra<f64>>();
//! let targets: Vec<[f64; 3]> = (0..100).map(|i| [2.5, -5.0 + 0.1 * i as f64, -15.0]).collect();
//! let solve = |t: &[f64; 3]| sagittal_two_joint(&leg, *t).map(|b| b.len());
//! let parallel = solve_batch(&targets, solve);
//! assert_eq!(parallel.len(), 100);
//! assert_eq!(parallel, solve_batch_serial(&targets, solve));
//! ```

use rayon::prelude::*;

/// `solve` applied to every target, on every core (rayon's global pool); the results in the
/// order of the targets.
pub fn solve_batch<T, R, F>(targets: &[T], solve: F) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync + Send,
{
    targets.par_iter().map(solve).collect()
}

/// `solve` applied to every target on the calling thread: the serial baseline of
/// [`solve_batch`].
pub fn solve_batch_serial<T, R, F>(targets: &[T], solve: F) -> Vec<R>
where
    F: Fn(&T) -> R,
{
    targets.iter().map(solve).collect()
}

/// The number of threads [`solve_batch`] runs on (rayon's global pool: one per core unless
/// `RAYON_NUM_THREADS` says otherwise).
pub fn threads() -> usize {
    rayon::current_num_threads()
}

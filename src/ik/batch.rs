//! Many IK problems at once (feature `parallel`): a batch of targets solved on every core
//! through rayon's work-stealing pool, in the order of the targets. Results are exactly the
//! serial ones: each target is solved independently, by the same function.
//!
//! ```
//! use screwkin::ik::batch::solve_batch;
//! use screwkin::prelude::*;
//! let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
//! let tasks: Vec<TaskF64> = (0..50)
//!     .map(|i| {
//!         let q = [0.0, -0.3 - 0.01 * i as f64, 0.6, -0.3, 0.0];
//!         let p = *leg.fk_space(&q).unwrap().translation();
//!         TaskF64::position([p.x, p.y, p.z])
//!     })
//!     .collect();
//! let parallel = solve_batch(&Dls::default(), &leg, &tasks, &[0.0; 5], &IkOptions::default());
//! let serial: Vec<_> = tasks
//!     .iter()
//!     .map(|t| Dls::default().solve(&leg, t, &[0.0; 5], &IkOptions::default()))
//!     .collect();
//! assert_eq!(parallel, serial);
//! assert!(parallel.iter().all(|s| s.as_ref().unwrap().reached));
//! ```

use super::{IkOptions, IkSolution, IkSolver, Task};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::Result;
use rayon::prelude::*;

/// `solver` on every task from the same `seed`, on every core (rayon's global pool); the
/// answers in the order of the tasks.
pub fn solve_batch<B, S>(
    solver: &S,
    chain: &Chain<B>,
    tasks: &[Task<B>],
    seed: &[f64],
    options: &IkOptions,
) -> Vec<Result<IkSolution<B>>>
where
    B: Backend<Scalar = f64>,
    S: IkSolver<B> + Sync + ?Sized,
    Chain<B>: Sync,
    Task<B>: Sync,
    IkSolution<B>: Send,
{
    tasks
        .par_iter()
        .map(|t| solver.solve(chain, t, seed, options))
        .collect()
}

/// `solve` applied to every target, on every core: the batch of any function of one target
/// (a closure over a chain and options, a closed form's branches, ...), in the order of the
/// targets.
pub fn map_batch<T, R, F>(targets: &[T], solve: F) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync + Send,
{
    targets.par_iter().map(solve).collect()
}

/// The number of threads [`solve_batch`] runs on (rayon's global pool: one per core unless
/// `RAYON_NUM_THREADS` says otherwise).
pub fn threads() -> usize {
    rayon::current_num_threads()
}

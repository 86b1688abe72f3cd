//! Peers of screwkin for side-by-side benchmarks; filled by the subproblem and chain work.

//! Bench groups whose members run back to back, in an order that alternates between rounds.
//!
//! A ratio of two criterion medians is only as good as the two measurements are alike. On
//! the shared 2-core machine this library is measured on, the speed drifts over seconds: a
//! peer measured a minute before screwkin (as when every peer bench ran first) could be
//! measured on a different machine, in effect. So each group's members (screwkin's backends
//! and the peers doing the same job) are registered together and measured one after the
//! other; and `benches/performance.sh` sets `SCREWKIN_BENCH_REVERSE=1` on every second
//! round, which runs each group's members in the reverse order, so that a drift during a
//! group favours neither side over the rounds.
//!
//! Included by `#[path]` from the benches that need it (`benches/lie_groups.rs`,
//! `peers/benches/subproblems_and_fk.rs`); not a bench target itself (cargo finds bench
//! targets only at the top of `benches/`).

use criterion::{Bencher, Criterion};
use std::hint::black_box;

/// One member of a group: its criterion name and its routine.
pub struct Member<'a> {
    group: String,
    name: String,
    routine: Box<dyn FnMut(&mut Bencher) + 'a>,
}

/// A member that runs `op` on `input`, read through `black_box(&input)` on every iteration
/// (so that no work is hoisted out of the loop, and no copy or stored output is timed).
pub fn member<'a, I: 'a, O>(
    group: &str,
    name: &str,
    input: I,
    op: impl Fn(&I) -> O + 'a,
) -> Member<'a> {
    Member {
        group: group.to_string(),
        name: name.to_string(),
        routine: Box::new(move |b: &mut Bencher| b.iter(|| op(black_box(&input)))),
    }
}

/// `true` when `SCREWKIN_BENCH_REVERSE` is set to anything but `0` or the empty string.
pub fn reversed() -> bool {
    std::env::var("SCREWKIN_BENCH_REVERSE").is_ok_and(|v| !v.is_empty() && v != "0")
}

/// Runs the members group by group: the groups in the order of their first member, and the
/// members of each group back to back, in the order given or, when [`reversed`], the
/// reverse.
pub fn run(c: &mut Criterion, members: Vec<Member<'_>>) {
    let mut groups: Vec<(String, Vec<Member<'_>>)> = Vec::new();
    for m in members {
        match groups.iter_mut().find(|(g, _)| *g == m.group) {
            Some((_, list)) => list.push(m),
            None => groups.push((m.group.clone(), vec![m])),
        }
    }
    let reverse = reversed();
    for (group, mut list) in groups {
        if reverse {
            list.reverse();
        }
        let mut g = c.benchmark_group(&group);
        for m in &mut list {
            g.bench_function(&m.name, |b| (m.routine)(b));
        }
        g.finish();
    }
}

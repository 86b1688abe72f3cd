//! Full-pose IK on a URDF chain by TRAC-IK's protocol (Beeson & Ames 2015): `samples`
//! configurations uniform within the joint limits (seeded), forward kinematics to a target
//! pose, each solved by every method from the same seed configuration (zeros moved into the
//! limits), and per method the solve rate, the rate within the limits, the time per solve
//! (mean, median, 99th percentile) and the iterations. Success is judged here, apart from
//! the methods: forward kinematics of the returned angles within the tolerance on every
//! component of the pose error twist, and every angle within its limits.
//!
//! The targets are written to a CSV first (`targets.csv`), so that a peer (TRAC-IK through
//! `peers/trac_ik/bench.py`, then `ik-bench --peer`) solves the very same poses.

use crate::ExperimentError;
use screwkin::chain::Chain;
use screwkin::ik::restarts::{random_configuration, SplitMix64};
use screwkin::ik::{IkOptions, IkSolver, Method, RandomRestarts, Task};
use screwkin::lie::{LieGroup, SE3};
use screwkin::prelude::NalgebraF64;
use std::fmt::Write as _;
use std::time::{Duration, Instant};

type B = NalgebraF64;

/// What one benchmark run does.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchConfig {
    /// How many targets.
    pub samples: usize,
    /// The seed of the targets' configurations.
    pub seed: u64,
    /// The methods, in the rows' order.
    pub methods: Vec<Method>,
    /// The time budget of the restarting method (ms).
    pub timeout_ms: f64,
    /// The tolerance on each component of the pose error twist (TRAC-IK's `epsilon`).
    pub tolerance: f64,
}

/// One target: the configuration drawn and the pose forward kinematics gives for it.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// The configuration drawn (radians, or length units for a prismatic joint).
    pub q: Vec<f64>,
    /// Its pose.
    pub pose: SE3<B>,
}

/// The targets of a run: `n` configurations uniform within the limits from `seed`
/// (`screwkin::ik::restarts::random_configuration`), and their poses.
pub fn targets(chain: &Chain<B>, n: usize, seed: u64) -> Result<Vec<Target>, ExperimentError> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let q = random_configuration(chain, &mut rng);
            let pose = chain.fk_space(&q)?;
            Ok(Target { q, pose })
        })
        .collect()
}

/// The seed every method starts from: each joint at zero, moved into its limits.
pub fn seed_configuration(chain: &Chain<B>) -> Vec<f64> {
    chain
        .joints()
        .iter()
        .map(|j| 0.0f64.clamp(j.lower, j.upper))
        .collect()
}

/// The targets as CSV: `index`, the configuration `q0..`, and the pose as position and unit
/// quaternion `x,y,z,qw,qx,qy,qz` (full precision, so that a peer reads the same poses).
pub fn targets_csv(chain: &Chain<B>, targets: &[Target]) -> String {
    let mut s = String::from("index");
    for i in 0..chain.dof() {
        let _ = write!(s, ",q{i}");
    }
    s.push_str(",x,y,z,qw,qx,qy,qz\n");
    for (k, t) in targets.iter().enumerate() {
        let _ = write!(s, "{k}");
        for x in &t.q {
            let _ = write!(s, ",{x:?}");
        }
        let p = t.pose.translation();
        let r = t.pose.rotation().to_unit_quaternion();
        for x in [p.x, p.y, p.z, r.w, r.i, r.j, r.k] {
            let _ = write!(s, ",{x:?}");
        }
        s.push('\n');
    }
    s
}

/// Whether `q` solves the target by the benchmark's own judgement: forward kinematics within
/// `tolerance` on every component of `[p_d - p; log(R_d R^T)]`, and every value within its
/// joint's limits. Returns the verdict and the largest component of the error twist.
pub fn judge(chain: &Chain<B>, q: &[f64], target: &SE3<B>, tolerance: f64) -> (bool, bool, f64) {
    let Ok(pose) = chain.fk_space(q) else {
        return (false, false, f64::INFINITY);
    };
    let dp = target.translation() - pose.translation();
    let dr = target
        .rotation()
        .compose(&pose.rotation().inverse())
        .log()
        .0;
    let worst = dp
        .iter()
        .chain(dr.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let within = chain.within_limits(q).unwrap_or(false);
    (worst <= tolerance, within, worst)
}

/// One method's row of the benchmark.
#[derive(Clone, Debug, PartialEq)]
pub struct MethodRow {
    /// The method's name.
    pub method: String,
    /// The targets.
    pub samples: usize,
    /// The share of targets solved: within the tolerance and within the limits.
    pub solve_rate: f64,
    /// The share of answers within the limits (solved or not).
    pub within_limits_rate: f64,
    /// The successes the method claimed (`solved()`) that the benchmark's judgement
    /// rejects.
    pub false_claims: usize,
    /// Time per solve (microseconds): mean, median, 99th percentile.
    pub mean_us: f64,
    /// The median.
    pub median_us: f64,
    /// The 99th percentile.
    pub p99_us: f64,
    /// Iterations per solve, mean.
    pub mean_iterations: f64,
    /// Each failure: the target's index and the largest component of its error twist.
    pub failures: Vec<(usize, f64)>,
}

/// The `q`-quantile of sorted values (nearest rank).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let k = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[k - 1]
}

/// Every method of `config` on every target, from the seed configuration, the limits
/// respected; progress on stderr every tenth of the way.
pub fn run(
    chain: &Chain<B>,
    targets: &[Target],
    config: &BenchConfig,
) -> Result<Vec<MethodRow>, ExperimentError> {
    let seed = seed_configuration(chain);
    let options = IkOptions::within_limits();
    let mut rows = Vec::new();
    for &method in &config.methods {
        let restarts = RandomRestarts {
            timeout: Duration::from_secs_f64(config.timeout_ms / 1000.0),
            ..RandomRestarts::default()
        };
        let solver: Box<dyn IkSolver<B>> = match method {
            Method::Restarts => Box::new(restarts),
            other => other.solver(),
        };
        let (mut times, mut solved, mut within, mut claims, mut iterations) =
            (Vec::new(), 0usize, 0usize, 0usize, 0usize);
        let mut failures = Vec::new();
        for (k, t) in targets.iter().enumerate() {
            let task = Task::pose(&t.pose, 1.0).with_tolerance(config.tolerance);
            let start = Instant::now();
            let answer = solver.solve(chain, &task, &seed, &options);
            let seconds = start.elapsed().as_secs_f64();
            times.push(seconds * 1e6);
            let (ok, inside, worst) = match &answer {
                Ok(s) => {
                    iterations += s.iterations;
                    let (ok, inside, worst) = judge(chain, &s.angles, &t.pose, config.tolerance);
                    if s.solved() && !(ok && inside) {
                        claims += 1;
                    }
                    (ok, inside, worst)
                }
                Err(_) => (false, false, f64::INFINITY),
            };
            if ok && inside {
                solved += 1;
            } else {
                failures.push((k, worst));
            }
            within += usize::from(inside);
            if targets.len() >= 10 && (k + 1) % (targets.len() / 10) == 0 {
                eprintln!("ik-bench: {} {}/{}", method.name(), k + 1, targets.len());
            }
        }
        let n = targets.len().max(1) as f64;
        let mut sorted = times.clone();
        sorted.sort_by(f64::total_cmp);
        rows.push(MethodRow {
            method: method.name().to_string(),
            samples: targets.len(),
            solve_rate: solved as f64 / n,
            within_limits_rate: within as f64 / n,
            false_claims: claims,
            mean_us: times.iter().sum::<f64>() / n,
            median_us: quantile(&sorted, 0.5),
            p99_us: quantile(&sorted, 0.99),
            mean_iterations: iterations as f64 / n,
            failures,
        });
    }
    Ok(rows)
}

/// A peer's answers on the same targets, judged as the methods' are: `csv` holds
/// `index,claimed,seconds,q0..` (as `peers/trac_ik/bench.py` writes them), one row per
/// target; the row is named `name`, its times are the peer's own measurements.
pub fn judge_peer(
    chain: &Chain<B>,
    targets: &[Target],
    name: &str,
    csv: &str,
    tolerance: f64,
) -> Result<MethodRow, ExperimentError> {
    let bad = |what: String| ExperimentError::Input(format!("--peer {name}: {what}"));
    let mut lines = csv.lines();
    let header = lines.next().ok_or_else(|| bad("empty file".into()))?;
    if !header.starts_with("index,claimed,seconds") {
        return Err(bad(format!("header {header:?}")));
    }
    let (mut times, mut solved, mut within, mut claims) = (Vec::new(), 0, 0, 0);
    let mut failures = Vec::new();
    let mut count = 0;
    let mut seen = vec![false; targets.len()];
    for line in lines {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|e| bad(format!("{line:?}: {e}")))?;
        if v.len() != 3 + chain.dof() || v.iter().any(|x| !x.is_finite()) {
            return Err(bad(format!(
                "{line:?}: expected {} finite numbers",
                3 + chain.dof()
            )));
        }
        // The index: an integer naming a target, each target answered once.
        if v[0].fract() != 0.0 || v[0] < 0.0 || v[0] >= targets.len() as f64 {
            return Err(bad(format!(
                "{} is not a target's index (0 to {})",
                v[0],
                targets.len() - 1
            )));
        }
        let k = v[0] as usize;
        if std::mem::replace(&mut seen[k], true) {
            return Err(bad(format!("target {k} is answered twice")));
        }
        let t = &targets[k];
        let (ok, inside, worst) = judge(chain, &v[3..], &t.pose, tolerance);
        if v[1] != 0.0 && !(ok && inside) {
            claims += 1;
        }
        if ok && inside {
            solved += 1;
        } else {
            failures.push((k, worst));
        }
        within += usize::from(inside);
        times.push(v[2] * 1e6);
        count += 1;
    }
    if count != targets.len() {
        return Err(bad(format!(
            "{count} answers for {} targets",
            targets.len()
        )));
    }
    let n = count.max(1) as f64;
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    Ok(MethodRow {
        method: name.to_string(),
        samples: count,
        solve_rate: solved as f64 / n,
        within_limits_rate: within as f64 / n,
        false_claims: claims,
        mean_us: times.iter().sum::<f64>() / n,
        median_us: quantile(&sorted, 0.5),
        p99_us: quantile(&sorted, 0.99),
        mean_iterations: 0.0,
        failures,
    })
}

/// The rows as CSV (`method,samples,solve_rate,within_limits_rate,false_claims,mean_us,
/// median_us,p99_us,mean_iterations,failures`).
pub fn results_csv(rows: &[MethodRow]) -> String {
    let mut s = String::from(
        "method,samples,solve_rate,within_limits_rate,false_claims,mean_us,median_us,p99_us,mean_iterations,failures\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{:.4},{:.4},{},{:.1},{:.1},{:.1},{:.1},{}",
            r.method,
            r.samples,
            r.solve_rate,
            r.within_limits_rate,
            r.false_claims,
            r.mean_us,
            r.median_us,
            r.p99_us,
            r.mean_iterations,
            r.failures.len()
        );
    }
    s
}

/// Every failure as CSV (`method,index,worst_error`: the largest component of the final
/// pose error twist, `inf` for an error of the method).
pub fn failures_csv(rows: &[MethodRow]) -> String {
    let mut s = String::from("method,index,worst_error\n");
    for r in rows {
        for (k, e) in &r.failures {
            let _ = writeln!(s, "{},{k},{e:e}", r.method);
        }
    }
    s
}

/// The names of the methods of `--methods` (a comma-separated list of the library's
/// general methods), checked.
pub fn parse_methods(text: &str) -> Result<Vec<Method>, ExperimentError> {
    let methods: Result<Vec<Method>, _> = text
        .split(',')
        .filter(|m| !m.trim().is_empty())
        .map(|m| m.trim().parse::<Method>())
        .collect();
    let methods = methods.map_err(|e| ExperimentError::Input(format!("--methods: {e}")))?;
    if methods.is_empty() {
        return Err(ExperimentError::Input("--methods: no method given".into()));
    }
    Ok(methods)
}

/// The options of a run, checked: at least one sample, a positive finite tolerance and
/// time budget.
pub fn check(config: &BenchConfig) -> Result<(), ExperimentError> {
    if config.samples == 0 {
        return Err(ExperimentError::Input("--samples: at least 1".into()));
    }
    for (what, x, most) in [
        ("--tolerance", config.tolerance, 1.0),
        ("--timeout-ms", config.timeout_ms, 1e9),
    ] {
        if !(x.is_finite() && x > 0.0 && x <= most) {
            return Err(ExperimentError::Input(format!(
                "{what}: {x} is not a number in (0, {most}]"
            )));
        }
    }
    Ok(())
}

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
use screwkin::ik::closed_form::{SixJointLeg, SrsArm, ThreeJointLeg};
use screwkin::ik::restarts::{random_configuration, SplitMix64};
use screwkin::ik::{IkOptions, IkSolver, Method, RandomRestarts, Task};
use screwkin::lie::{LieGroup, SE3};
use screwkin::prelude::NalgebraF64;
use screwkin::robonova::closed_form::FullLeg;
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
    pub methods: Vec<BenchMethod>,
    /// The time budget of the restarting method (ms).
    pub timeout_ms: f64,
    /// The tolerance on each component of the pose error twist (TRAC-IK's `epsilon`).
    pub tolerance: f64,
}

/// The closed forms of robot families, by the name the command line knows them by: the
/// benchmark runs them beside the general methods on the robots that have the geometry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClosedForm {
    /// Seven joints, spherical shoulder and wrist (the KUKA iiwa), the third joint swept
    /// ([`SrsArm`]).
    SrsArm,
    /// Three joints to a foot position, the hip axes meeting (a quadruped leg,
    /// [`ThreeJointLeg`]).
    ThreeJointLeg,
    /// Six joints, hip and ankle axes meeting (the humanoid leg, [`SixJointLeg`]).
    SixJointLeg,
    /// The Robonova's five-joint leg ([`FullLeg`]).
    FullLeg,
}

impl ClosedForm {
    /// Every closed form.
    pub const ALL: [ClosedForm; 4] = [
        ClosedForm::SrsArm,
        ClosedForm::ThreeJointLeg,
        ClosedForm::SixJointLeg,
        ClosedForm::FullLeg,
    ];

    /// The name: the solver's `NAME`.
    pub fn name(self) -> &'static str {
        match self {
            ClosedForm::SrsArm => SrsArm::NAME,
            ClosedForm::ThreeJointLeg => ThreeJointLeg::NAME,
            ClosedForm::SixJointLeg => SixJointLeg::NAME,
            ClosedForm::FullLeg => FullLeg::NAME,
        }
    }

    /// One line on what it solves.
    pub fn description(self) -> &'static str {
        match self {
            ClosedForm::SrsArm => "closed form of a 7-joint arm with spherical shoulder and wrist (KUKA iiwa), every branch at each third-joint angle of a sweep",
            ClosedForm::ThreeJointLeg => "closed form of a 3-joint leg whose hip axes meet (quadruped leg), every branch",
            ClosedForm::SixJointLeg => "closed form of a 6-joint leg whose hip and ankle axes meet (humanoid leg), every branch",
            ClosedForm::FullLeg => "closed form of the Robonova's 5-joint leg, every branch",
        }
    }

    /// The solver.
    pub fn solver(self) -> Box<dyn IkSolver<B>> {
        match self {
            ClosedForm::SrsArm => Box::new(SrsArm::default()),
            ClosedForm::ThreeJointLeg => Box::new(ThreeJointLeg),
            ClosedForm::SixJointLeg => Box::new(SixJointLeg),
            ClosedForm::FullLeg => Box::new(FullLeg),
        }
    }
}

/// A method of the benchmark: one of the library's general methods, or a closed form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BenchMethod {
    /// A general method ([`Method`]).
    General(Method),
    /// A closed form.
    Closed(ClosedForm),
}

impl BenchMethod {
    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            BenchMethod::General(m) => m.name(),
            BenchMethod::Closed(c) => c.name(),
        }
    }

    /// The solver, the restarting method with the time budget `timeout_ms`.
    pub fn solver(self, timeout_ms: f64) -> Box<dyn IkSolver<B>> {
        match self {
            BenchMethod::General(Method::Restarts) => Box::new(RandomRestarts {
                timeout: Duration::from_secs_f64(timeout_ms / 1000.0),
                ..RandomRestarts::default()
            }),
            BenchMethod::General(m) => m.solver(),
            BenchMethod::Closed(c) => c.solver(),
        }
    }
}

impl std::str::FromStr for BenchMethod {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if let Some(c) = ClosedForm::ALL.iter().find(|c| c.name() == s) {
            return Ok(BenchMethod::Closed(*c));
        }
        s.parse::<Method>().map(BenchMethod::General).map_err(|_| {
            let names: Vec<&str> = Method::ALL
                .iter()
                .map(|m| m.name())
                .chain(ClosedForm::ALL.iter().map(|c| c.name()))
                .collect();
            ExperimentError::Input(format!(
                "unknown method `{s}`; the methods are {}",
                names.join(", ")
            ))
        })
    }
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
    match chain.fk_space(q) {
        Ok(pose) => judge_at(chain, q, &pose, target, tolerance),
        Err(_) => (false, false, f64::INFINITY),
    }
}

/// [`judge`] of `q` whose forward kinematics `pose` is already known.
fn judge_at(
    chain: &Chain<B>,
    q: &[f64],
    pose: &SE3<B>,
    target: &SE3<B>,
    tolerance: f64,
) -> (bool, bool, f64) {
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
    /// The share solved by TRAC-IK's own rule: within the limits rounded outwards to `f32`
    /// and within the tolerance on every component of the error twist in the target's frame
    /// ([`target_frame_error`]), so that a peer judged by our rule can also be compared by
    /// its own.
    pub solve_rate_own_rule: f64,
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
    /// Each failure: the target's index and the largest component of its error twist
    /// (infinite for an error of the method, which [`MethodRow::errors`] gives).
    pub failures: Vec<(usize, f64)>,
    /// Each error of the method: the target's index and the error's message.
    pub errors: Vec<(usize, String)>,
    /// Why the claimed successes were rejected.
    pub audit: ClaimAudit,
}

/// The claimed successes the benchmark rejected, by reason, each reason tested against a
/// named hypothesis of how the claimant judged itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ClaimAudit {
    /// Rejected claims with a joint outside its URDF limits.
    pub outside_limits: usize,
    /// Of those, the ones TRAC-IK's own rule accepts: within the limits rounded outwards to
    /// 32-bit floats (the hypothesis that the claimant stores its limits as `f32`) and within
    /// the tolerance in the target's frame.
    pub pass_own_rule: usize,
    /// Rejected claims within the limits but with a component of the error twist (base
    /// frame) beyond the tolerance.
    pub beyond_tolerance: usize,
    /// Of those, the ones within the tolerance on every component of the error twist in the
    /// target's frame, `[R_d^T (p - p_d); log(R_d^T R)]` (the hypothesis that the claimant
    /// judges in that frame, as KDL's `diffRelative` in TRAC-IK does).
    pub within_in_target_frame: usize,
}

/// The largest component of the pose error twist in the target's frame,
/// `[R_d^T (p - p_d); log(R_d^T R)]` (TRAC-IK's `diffRelative`).
pub fn target_frame_error(pose: &SE3<B>, target: &SE3<B>) -> f64 {
    let rd_t = target.rotation().inverse();
    let dp = rd_t.act(&(pose.translation() - target.translation()));
    let dr = rd_t.compose(pose.rotation()).log().0;
    dp.iter()
        .chain(dr.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Whether every value of `q` is within its joint's limits rounded outwards to `f32`.
fn within_f32_limits(chain: &Chain<B>, q: &[f64]) -> bool {
    chain.joints().iter().zip(q).all(|(j, &x)| {
        let lo = j.lower.min(j.lower as f32 as f64);
        let hi = j.upper.max(j.upper as f32 as f64);
        lo <= x && x <= hi
    })
}

/// What the benchmark counts of one method's answers.
#[derive(Default)]
struct Tally {
    /// The tolerance of the judgement.
    tolerance: f64,
    times: Vec<f64>,
    solved: usize,
    within: usize,
    claims: usize,
    iterations: usize,
    failures: Vec<(usize, f64)>,
    audit: ClaimAudit,
    solved_own_rule: usize,
    errors: Vec<(usize, String)>,
}

impl Tally {
    /// One answer to target `k`: the angles (`None`: the method failed with an error),
    /// whether it claimed success, its time and iterations.
    fn add(
        &mut self,
        chain: &Chain<B>,
        k: usize,
        target: &Target,
        answer: Option<&[f64]>,
        claimed: bool,
        micros: f64,
    ) {
        let tolerance = self.tolerance;
        self.times.push(micros);
        // The answer's forward kinematics, once for both rules.
        let judged = answer.and_then(|q| chain.fk_space(q).ok().map(|pose| (q, pose)));
        let (ok, inside, worst) = match &judged {
            Some((q, pose)) => judge_at(chain, q, pose, &target.pose, tolerance),
            None => (false, false, f64::INFINITY),
        };
        // TRAC-IK's own rule: within the limits rounded outwards to f32, and within the
        // tolerance in the target's frame.
        let own_rule = judged.as_ref().is_some_and(|(q, pose)| {
            within_f32_limits(chain, q) && target_frame_error(pose, &target.pose) <= tolerance
        });
        self.solved_own_rule += usize::from(own_rule);
        if answer.is_some() && !worst.is_finite() {
            self.errors
                .push((k, "forward kinematics refused the answer's angles".into()));
        }
        if ok && inside {
            self.solved += 1;
        } else {
            self.failures.push((k, worst));
            if claimed {
                self.claims += 1;
                if !inside {
                    self.audit.outside_limits += 1;
                    self.audit.pass_own_rule += usize::from(own_rule);
                } else {
                    self.audit.beyond_tolerance += 1;
                    self.audit.within_in_target_frame += usize::from(own_rule);
                }
            }
        }
        self.within += usize::from(inside);
    }

    fn row(self, method: &str) -> MethodRow {
        let n = self.times.len().max(1) as f64;
        let mut sorted = self.times.clone();
        sorted.sort_by(f64::total_cmp);
        MethodRow {
            method: method.to_string(),
            samples: self.times.len(),
            solve_rate: self.solved as f64 / n,
            solve_rate_own_rule: self.solved_own_rule as f64 / n,
            within_limits_rate: self.within as f64 / n,
            false_claims: self.claims,
            mean_us: self.times.iter().sum::<f64>() / n,
            median_us: quantile(&sorted, 0.5),
            p99_us: quantile(&sorted, 0.99),
            mean_iterations: self.iterations as f64 / n,
            failures: self.failures,
            errors: self.errors,
            audit: self.audit,
        }
    }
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
    // A closed form that does not fit the chain refuses its first target: say so before any
    // method runs.
    if let Some(t) = targets.first() {
        for &method in &config.methods {
            if let BenchMethod::Closed(_) = method {
                let task = Task::pose(&t.pose, 1.0).with_tolerance(config.tolerance);
                if let Err(e) = method
                    .solver(config.timeout_ms)
                    .solve(chain, &task, &seed, &options)
                {
                    return Err(ExperimentError::Input(format!(
                        "--methods {}: target 0: {e}",
                        method.name()
                    )));
                }
            }
        }
    }
    for &method in &config.methods {
        let solver = method.solver(config.timeout_ms);
        let mut tally = Tally {
            tolerance: config.tolerance,
            ..Tally::default()
        };
        for (k, t) in targets.iter().enumerate() {
            let task = Task::pose(&t.pose, 1.0).with_tolerance(config.tolerance);
            let start = Instant::now();
            let answer = solver.solve(chain, &task, &seed, &options);
            let micros = start.elapsed().as_secs_f64() * 1e6;
            let (angles, claimed) = match &answer {
                Ok(s) => {
                    tally.iterations += s.iterations;
                    (Some(s.angles.as_slice()), s.solved())
                }
                // A closed form that refuses a target refuses the robot (its geometry):
                // the run stops with the reason rather than counting every target failed.
                Err(e) if matches!(method, BenchMethod::Closed(_)) => {
                    return Err(ExperimentError::Input(format!(
                        "--methods {}: target {k}: {e}",
                        method.name()
                    )));
                }
                Err(e) => {
                    tally.errors.push((k, e.to_string()));
                    (None, false)
                }
            };
            tally.add(chain, k, t, angles, claimed, micros);
            if targets.len() >= 10 && (k + 1) % (targets.len() / 10) == 0 {
                eprintln!("ik-bench: {} {}/{}", method.name(), k + 1, targets.len());
            }
        }
        rows.push(tally.row(method.name()));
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
    let mut tally = Tally {
        tolerance,
        ..Tally::default()
    };
    let mut count = 0;
    let mut seen = vec![false; targets.len()];
    for line in lines {
        let v = csv_numbers(line).map_err(bad)?;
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
        tally.add(
            chain,
            k,
            &targets[k],
            Some(&v[3..]),
            v[1] != 0.0,
            v[2] * 1e6,
        );
        count += 1;
    }
    if count != targets.len() {
        return Err(bad(format!(
            "{count} answers for {} targets",
            targets.len()
        )));
    }
    Ok(tally.row(name))
}

/// The numbers of one CSV line, or a message naming the line and the field that is not one.
pub(crate) fn csv_numbers(line: &str) -> Result<Vec<f64>, String> {
    line.split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{line:?}: {e}"))
}

/// The rows as CSV (`method,samples,solve_rate,within_limits_rate,false_claims,mean_us,
/// median_us,p99_us,mean_iterations,failures`, then the [`ClaimAudit`]'s counts:
/// `claims_outside_limits,of_which_pass_own_rule,claims_beyond_tolerance,
/// of_which_within_in_target_frame`), and `solve_rate_own_rule` ([`MethodRow`]).
pub fn results_csv(rows: &[MethodRow]) -> String {
    let mut s = String::from(
        "method,samples,solve_rate,within_limits_rate,false_claims,mean_us,median_us,p99_us,mean_iterations,failures,claims_outside_limits,of_which_pass_own_rule,claims_beyond_tolerance,of_which_within_in_target_frame,solve_rate_own_rule\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{:.4},{:.4},{},{:.1},{:.1},{:.1},{:.1},{},{},{},{},{},{:.4}",
            r.method,
            r.samples,
            r.solve_rate,
            r.within_limits_rate,
            r.false_claims,
            r.mean_us,
            r.median_us,
            r.p99_us,
            r.mean_iterations,
            r.failures.len(),
            r.audit.outside_limits,
            r.audit.pass_own_rule,
            r.audit.beyond_tolerance,
            r.audit.within_in_target_frame,
            r.solve_rate_own_rule
        );
    }
    s
}

/// Every failure as CSV (`method,index,worst_error`: the largest component of the final
/// pose error twist), and every error of a method, which has no answer to measure, apart
/// (`errors.csv`: `method,index,message`), so that no field is infinite or empty.
pub fn failures_csv(rows: &[MethodRow]) -> String {
    let mut s = String::from("method,index,worst_error\n");
    for r in rows {
        for (k, e) in r.failures.iter().filter(|(_, e)| e.is_finite()) {
            let _ = writeln!(s, "{},{k},{e:e}", r.method);
        }
    }
    s
}

/// The methods' errors as CSV (`method,index,message`; in the message, commas become
/// semicolons, line breaks spaces and double quotes single ones, so that a row is one line
/// of plain fields).
pub fn errors_csv(rows: &[MethodRow]) -> String {
    let mut s = String::from("method,index,message\n");
    for r in rows {
        for (k, m) in &r.errors {
            let m = m
                .replace(',', ";")
                .replace(['\n', '\r'], " ")
                .replace('"', "'");
            let _ = writeln!(s, "{},{k},{m}", r.method);
        }
    }
    s
}

/// The methods of `--methods` (a comma-separated list of the library's general methods and
/// the closed forms), checked.
pub fn parse_methods(text: &str) -> Result<Vec<BenchMethod>, ExperimentError> {
    let methods: Result<Vec<BenchMethod>, _> = text
        .split(',')
        .filter(|m| !m.trim().is_empty())
        .map(|m| m.trim().parse::<BenchMethod>())
        .collect();
    let methods = methods.map_err(|e| ExperimentError::Input(format!("--methods: {e}")))?;
    for (i, m) in methods.iter().enumerate() {
        if methods[..i].contains(m) {
            return Err(ExperimentError::Input(format!(
                "--methods: {} is given twice",
                m.name()
            )));
        }
    }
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
                "{what}: {} is not a number in (0, {}]",
                screwkin::error::Readable(x),
                screwkin::error::Readable(most)
            )));
        }
    }
    Ok(())
}

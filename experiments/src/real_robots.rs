//! The real-robot IK comparison: every robot of `experiments/robots/robots.csv` benchmarked by
//! [`crate::ik_bench`] (TRAC-IK's protocol) with the library's general methods and the
//! robot's closed form, beside TRAC-IK on the same targets (`peers/trac_ik/bench.py`), plus
//! the agreement of our URDF forward kinematics with KDL's on the same configurations.
//!
//! Two phases, because the peer runs in Python between them ([`write_targets`], then
//! [`report`]); `experiments/ik_real_robots.sh` runs all three steps and is the one command
//! that regenerates `experiments/out/ik_real_robots.{csv,md,svg}` (the figure:
//! [`crate::figures::write_real_robots`]).

use crate::ik_bench::{self, BenchConfig, BenchMethod, ClosedForm, MethodRow, Target};
use crate::ExperimentError;
use screwkin::chain::Chain;
use screwkin::ik::Method;
use screwkin::lie::SE3;
use screwkin::prelude::NalgebraF64;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

type B = NalgebraF64;

/// TRAC-IK's solve types, in the order `peers/trac_ik/bench.py` runs them.
pub const SOLVE_TYPES: [&str; 4] = ["speed", "distance", "manip1", "manip2"];

/// One robot of the comparison: a chain of a URDF and its closed form, if it has one.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Its name (a folder name in the work directory).
    pub name: String,
    /// The URDF file.
    pub urdf: PathBuf,
    /// The base link.
    pub base: String,
    /// The tip link.
    pub tip: String,
    /// The closed form of its family.
    pub closed_form: Option<ClosedForm>,
}

/// The robots of `dir/robots.csv` (`robot,urdf,base,tip,closed_form`, the URDF relative to
/// `dir`, the closed form empty or a name of [`ClosedForm`]).
pub fn robots(dir: &Path) -> Result<Vec<Robot>, ExperimentError> {
    let path = dir.join("robots.csv");
    let text = read(&path)?;
    let bad = |what: String| ExperimentError::Input(format!("{}: {what}", path.display()));
    let mut lines = text.lines();
    if lines.next() != Some("robot,urdf,base,tip,closed_form") {
        return Err(bad(
            "the header is not robot,urdf,base,tip,closed_form".into()
        ));
    }
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let f: Vec<&str> = line.split(',').map(str::trim).collect();
            let [name, urdf, base, tip, closed] = f[..] else {
                return Err(bad(format!("{line:?}: expected 5 fields")));
            };
            let closed_form = match closed {
                "" => None,
                c => match c.parse::<BenchMethod>()? {
                    BenchMethod::Closed(c) => Some(c),
                    BenchMethod::General(_) => {
                        return Err(bad(format!("{c:?} is not a closed form")))
                    }
                },
            };
            Ok(Robot {
                name: name.to_string(),
                urdf: dir.join(urdf),
                base: base.to_string(),
                tip: tip.to_string(),
                closed_form,
            })
        })
        .collect()
}

fn read(path: &Path) -> Result<String, ExperimentError> {
    std::fs::read_to_string(path).map_err(|source| ExperimentError::Io {
        path: path.display().to_string(),
        source,
    })
}

fn write(path: &Path, text: &str) -> Result<(), ExperimentError> {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|source| ExperimentError::Io {
            path: parent.display().to_string(),
            source,
        })?;
    }
    std::fs::write(path, text).map_err(|source| ExperimentError::Io {
        path: path.display().to_string(),
        source,
    })
}

fn chain(robot: &Robot) -> Result<Chain<B>, ExperimentError> {
    Ok(screwkin::urdf::chain_from_file::<B>(
        &robot.urdf,
        &robot.base,
        &robot.tip,
    )?)
}

/// Phase one: each robot's targets to `work/<robot>/targets.csv`, and `work/<robot>/robot.csv`
/// (`urdf,base,tip`, the URDF's path absolute) for the peer script.
pub fn write_targets(
    robots: &[Robot],
    work: &Path,
    config: &BenchConfig,
) -> Result<(), ExperimentError> {
    ik_bench::check(config)?;
    for r in robots {
        let c = chain(r)?;
        let targets = ik_bench::targets(&c, config.samples, config.seed)?;
        let dir = work.join(&r.name);
        write(
            &dir.join("targets.csv"),
            &ik_bench::targets_csv(&c, &targets),
        )?;
        let urdf = std::fs::canonicalize(&r.urdf).map_err(|source| ExperimentError::Io {
            path: r.urdf.display().to_string(),
            source,
        })?;
        write(
            &dir.join("robot.csv"),
            &format!("urdf,base,tip\n{},{},{}\n", urdf.display(), r.base, r.tip),
        )?;
    }
    Ok(())
}

/// What TRAC-IK read of the robot (`trac_ik_boundary.csv`): the cost of an empty call
/// through Python and the limits.
#[derive(Clone, Debug, PartialEq)]
pub struct PeerBoundary {
    /// The median time of one FK call through Python, microseconds.
    pub call_us: f64,
    /// The lower limits as TRAC-IK reads them.
    pub lower: Vec<f64>,
    /// The upper limits.
    pub upper: Vec<f64>,
}

fn parse_boundary(text: &str) -> Result<PeerBoundary, ExperimentError> {
    let bad = |what: &str| ExperimentError::Input(format!("trac_ik_boundary.csv: {what}"));
    let field = |key: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(key).and_then(|r| r.strip_prefix(',')))
            .ok_or_else(|| bad(&format!("no line {key:?}")))
    };
    let numbers = |s: &str| -> Result<Vec<f64>, ExperimentError> {
        s.split_whitespace()
            .map(|x| {
                x.parse::<f64>()
                    .map_err(|_| bad(&format!("{x:?} is not a number")))
            })
            .collect()
    };
    let call = field("median fk call through python")?
        .trim()
        .parse::<f64>()
        .map_err(|_| bad("the call time is not a number"))?;
    Ok(PeerBoundary {
        call_us: call * 1e6,
        lower: numbers(field("lower limits as TRAC-IK reads them")?)?,
        upper: numbers(field("upper limits as TRAC-IK reads them")?)?,
    })
}

/// Whether the limits TRAC-IK read are the URDF's (to `f32` rounding: it stores them as
/// 32-bit floats).
pub fn limits_agree(chain: &Chain<B>, b: &PeerBoundary) -> bool {
    let close = |a: f64, u: f64| (a - u).abs() <= 1e-6 * (1.0 + u.abs());
    b.lower.len() == chain.dof()
        && b.upper.len() == chain.dof()
        && chain
            .joints()
            .iter()
            .zip(b.lower.iter().zip(&b.upper))
            .all(|(j, (&lo, &hi))| close(lo, j.lower) && close(hi, j.upper))
}

/// The largest differences between our forward kinematics and KDL's on the targets'
/// configurations (`kdl_fk.csv`: `index,x,y,z,r00,...,r22`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FkAgreement {
    /// Configurations compared.
    pub configurations: usize,
    /// The largest position difference (model length unit).
    pub position: f64,
    /// The largest rotation difference (the angle of `R_ours^T R_kdl`, radians).
    pub rotation: f64,
}

/// Compares `kdl_fk.csv` with our forward kinematics of the same targets.
pub fn fk_agreement(
    chain: &Chain<B>,
    targets: &[Target],
    csv: &str,
) -> Result<FkAgreement, ExperimentError> {
    let bad = |what: String| ExperimentError::Input(format!("kdl_fk.csv: {what}"));
    let mut lines = csv.lines();
    if !lines
        .next()
        .is_some_and(|h| h.starts_with("index,x,y,z,r00"))
    {
        return Err(bad("the header is not index,x,y,z,r00,...".into()));
    }
    let (mut n, mut position, mut rotation) = (0, 0.0f64, 0.0f64);
    for line in lines {
        let v = ik_bench::csv_numbers(line).map_err(bad)?;
        if v.len() != 13 || v.iter().any(|x| !x.is_finite()) {
            return Err(bad(format!("{line:?}: expected 13 finite numbers")));
        }
        let k = v[0] as usize;
        let t = targets
            .get(k)
            .filter(|_| v[0].fract() == 0.0 && v[0] >= 0.0)
            .ok_or_else(|| bad(format!("{} is not a target's index", v[0])))?;
        let r = [
            [v[4], v[5], v[6], v[1]],
            [v[7], v[8], v[9], v[2]],
            [v[10], v[11], v[12], v[3]],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let kdl = SE3::<B>::from_matrix(r).map_err(|e| bad(format!("{line:?}: {e}")))?;
        let ours = chain.fk_space(&t.q)?;
        position = position.max((ours.translation() - kdl.translation()).norm());
        rotation = rotation.max(ours.rotation().inverse().compose(kdl.rotation()).angle());
        n += 1;
    }
    if n != targets.len() {
        return Err(bad(format!("{n} rows for {} targets", targets.len())));
    }
    Ok(FkAgreement {
        configurations: n,
        position,
        rotation,
    })
}

/// Who a row is of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// One of the library's general methods.
    General,
    /// The robot's closed form.
    Closed,
    /// TRAC-IK, through Python.
    Peer,
}

impl Side {
    fn as_str(self) -> &'static str {
        match self {
            Side::General => "screwkin general",
            Side::Closed => "screwkin closed form",
            Side::Peer => "TRAC-IK through Python",
        }
    }
}

/// One robot's part of the report.
#[derive(Clone, Debug)]
pub struct RobotReport {
    /// The robot.
    pub robot: Robot,
    /// Its joints.
    pub joints: usize,
    /// The rows, ours then the peer's.
    pub rows: Vec<(Side, MethodRow)>,
    /// What TRAC-IK read, when it ran.
    pub boundary: Option<PeerBoundary>,
    /// Whether those limits are the URDF's.
    pub peer_limits_agree: bool,
    /// FK against KDL's, when the peer ran.
    pub fk: Option<FkAgreement>,
}

/// Phase two: regenerates each robot's targets (an error when `work/<robot>/targets.csv`
/// differs: the peer would have solved other poses), runs our methods and the closed
/// form, and judges the peer's answers found in `work/<robot>/`.
pub fn report(
    robots: &[Robot],
    work: &Path,
    config: &BenchConfig,
) -> Result<Vec<RobotReport>, ExperimentError> {
    ik_bench::check(config)?;
    let mut out = Vec::new();
    for r in robots {
        let c = chain(r)?;
        let targets = ik_bench::targets(&c, config.samples, config.seed)?;
        let dir = work.join(&r.name);
        let written = read(&dir.join("targets.csv"))?;
        if written != ik_bench::targets_csv(&c, &targets) {
            return Err(ExperimentError::Input(format!(
                "{}: not the targets of --samples {} --seed {}; run the targets phase again",
                dir.join("targets.csv").display(),
                config.samples,
                config.seed
            )));
        }
        let mut methods = config.methods.clone();
        methods.extend(r.closed_form.map(BenchMethod::Closed));
        let run = BenchConfig {
            methods: methods.clone(),
            ..config.clone()
        };
        eprintln!("ik-real-robots: {}", r.name);
        let mut rows: Vec<(Side, MethodRow)> = ik_bench::run(&c, &targets, &run)?
            .into_iter()
            .zip(&methods)
            .map(|(row, m)| match m {
                BenchMethod::General(_) => (Side::General, row),
                BenchMethod::Closed(_) => (Side::Closed, row),
            })
            .collect();
        for t in SOLVE_TYPES {
            let file = dir.join(format!("trac_ik_{t}.csv"));
            if file.exists() {
                let name = format!("trac_ik_{t}");
                let row =
                    ik_bench::judge_peer(&c, &targets, &name, &read(&file)?, config.tolerance)?;
                rows.push((Side::Peer, row));
            }
        }
        let boundary_file = dir.join("trac_ik_boundary.csv");
        let boundary = if boundary_file.exists() {
            Some(parse_boundary(&read(&boundary_file)?)?)
        } else {
            None
        };
        let fk_file = dir.join("kdl_fk.csv");
        let fk = if fk_file.exists() {
            Some(fk_agreement(&c, &targets, &read(&fk_file)?)?)
        } else {
            None
        };
        out.push(RobotReport {
            peer_limits_agree: boundary.as_ref().is_some_and(|b| limits_agree(&c, b)),
            robot: r.clone(),
            joints: c.dof(),
            rows,
            boundary,
            fk,
        });
    }
    Ok(out)
}

/// The report as CSV: one row per robot and method (`robot,joints,side,method,samples,
/// solve_rate,within_limits_rate,false_claims,mean_us,median_us,p99_us,boundary_us,
/// mean_us_less_boundary,mean_iterations,claims_outside_limits,of_which_pass_own_rule,
/// claims_beyond_tolerance,of_which_within_in_target_frame,solve_rate_own_rule`;
/// `boundary_us` is 0 for ours; the audit and the own rule are [`ik_bench::ClaimAudit`]'s and
/// [`MethodRow::solve_rate_own_rule`]'s).
pub fn report_csv(reports: &[RobotReport]) -> String {
    let mut s = String::from("robot,joints,side,method,samples,solve_rate,within_limits_rate,false_claims,mean_us,median_us,p99_us,boundary_us,mean_us_less_boundary,mean_iterations,claims_outside_limits,of_which_pass_own_rule,claims_beyond_tolerance,of_which_within_in_target_frame,solve_rate_own_rule\n");
    for r in reports {
        for (side, m) in &r.rows {
            let boundary = match side {
                Side::Peer => r.boundary.as_ref().map_or(0.0, |b| b.call_us),
                _ => 0.0,
            };
            let _ = writeln!(
                s,
                "{},{},{},{},{},{:.4},{:.4},{},{:.1},{:.1},{:.1},{:.1},{:.1},{:.1},{},{},{},{},{:.4}",
                r.robot.name,
                r.joints,
                side.as_str(),
                m.method,
                m.samples,
                m.solve_rate,
                m.within_limits_rate,
                m.false_claims,
                m.mean_us,
                m.median_us,
                m.p99_us,
                boundary,
                m.mean_us - boundary,
                m.mean_iterations,
                m.audit.outside_limits,
                m.audit.pass_own_rule,
                m.audit.beyond_tolerance,
                m.audit.within_in_target_frame,
                m.solve_rate_own_rule
            );
        }
    }
    s
}

/// The best row of a side: the highest solve rate, then the lowest mean time.
fn best(rows: &[(Side, MethodRow)], side: Side) -> Option<&MethodRow> {
    rows.iter()
        .filter(|(s, _)| *s == side)
        .map(|(_, m)| m)
        .min_by(|a, b| {
            b.solve_rate
                .total_cmp(&a.solve_rate)
                .then(a.mean_us.total_cmp(&b.mean_us))
        })
}

/// The goals of the comparison, robot by robot, as measured: our best general method's solve
/// rate against TRAC-IK's best solve type's, and its mean time against TRAC-IK's fastest
/// solve type's (Speed, in practice: the others spend the whole time budget by design,
/// looking for a better solution), through the Python call and with the boundary's cost
/// taken off.
pub fn goals(r: &RobotReport) -> Vec<String> {
    let mut lines = Vec::new();
    let ours = best(&r.rows, Side::General);
    let peer_best = best(&r.rows, Side::Peer);
    let peer_fastest = r
        .rows
        .iter()
        .filter(|(s, _)| *s == Side::Peer)
        .map(|(_, m)| m)
        .min_by(|a, b| a.mean_us.total_cmp(&b.mean_us));
    if let (Some(o), Some(p), Some(f)) = (ours, peer_best, peer_fastest) {
        let boundary = r.boundary.as_ref().map_or(0.0, |b| b.call_us);
        let met = |ok: bool| if ok { "met" } else { "not met" };
        // The best of a side by TRAC-IK's own rule.
        let own_best = |side: Side| {
            r.rows
                .iter()
                .filter(|(s, _)| *s == side)
                .map(|(_, m)| m)
                .max_by(|a, b| a.solve_rate_own_rule.total_cmp(&b.solve_rate_own_rule))
        };
        let own = own_best(Side::Peer).unwrap_or(p);
        let ours_own = own_best(Side::General).unwrap_or(o);
        lines.push(format!(
            "solve rate by our rule: our best general method `{}` {:.1} %, TRAC-IK's best `{}` {:.1} % (goal at least: {}); by TRAC-IK's own rule: ours `{}` {:.1} %, TRAC-IK's `{}` {:.1} % ({})",
            o.method,
            100.0 * o.solve_rate,
            p.method,
            100.0 * p.solve_rate,
            met(o.solve_rate >= p.solve_rate),
            ours_own.method,
            100.0 * ours_own.solve_rate_own_rule,
            own.method,
            100.0 * own.solve_rate_own_rule,
            met(ours_own.solve_rate_own_rule >= own.solve_rate_own_rule),
        ));
        lines.push(format!(
            "mean time: `{}` {:.1} us, TRAC-IK's fastest `{}` {:.1} us through Python, {:.1} us less the boundary: ratio {:.3} (goal <= 0.1: {}), {:.3} (goal <= 1: {})",
            o.method,
            o.mean_us,
            f.method,
            f.mean_us,
            f.mean_us - boundary,
            o.mean_us / f.mean_us,
            met(o.mean_us <= 0.1 * f.mean_us),
            o.mean_us / (f.mean_us - boundary),
            met(o.mean_us <= f.mean_us - boundary),
        ));
    }
    if let Some(c) = best(&r.rows, Side::Closed) {
        let peer = peer_fastest.map_or(String::new(), |f| {
            format!(", {:.3} of TRAC-IK's fastest mean", c.mean_us / f.mean_us)
        });
        lines.push(format!(
            "closed form `{}`: {:.1} % of the targets ({} failures), {:.1} us mean{}",
            c.method,
            100.0 * c.solve_rate,
            c.failures.len(),
            c.mean_us,
            peer
        ));
    }
    let false_ours: usize = r
        .rows
        .iter()
        .filter(|(s, _)| *s != Side::Peer)
        .map(|(_, m)| m.false_claims)
        .sum();
    lines.push(format!(
        "successes claimed by our methods that FK or the limits reject: {false_ours}"
    ));
    lines
}

/// The summary table of the report (also in the README, between the markers
/// `<!-- ik_real_robots summary -->` and `<!-- end -->`, checked equal by a test): per robot,
/// our best general method and its mean time over TRAC-IK Speed's (its fastest type,
/// through its Python call), the closed form, TRAC-IK Speed, and TRAC-IK's best solve rate
/// over its four types by our rule and by its own ([`MethodRow::solve_rate_own_rule`]).
pub fn summary_table(reports: &[RobotReport]) -> String {
    let mut s = String::from("| robot | joints | our best general method: our rule / TRAC-IK's rule | its mean time / TRAC-IK Speed's | our closed form | TRAC-IK Speed | TRAC-IK's best rate: our rule / its own rule |\n|---|---:|---|---:|---|---|---|\n");
    let cell = |m: Option<&MethodRow>| {
        m.map_or("none".to_string(), |m| {
            format!(
                "{} {:.1} % in {:.0} us",
                m.method,
                100.0 * m.solve_rate,
                m.mean_us
            )
        })
    };
    // Ours by both rules, as TRAC-IK's best rate is given by both.
    let both = |m: Option<&MethodRow>| {
        m.map_or("none".to_string(), |m| {
            format!(
                "{} {:.1} % / {:.1} % in {:.0} us",
                m.method,
                100.0 * m.solve_rate,
                100.0 * m.solve_rate_own_rule,
                m.mean_us
            )
        })
    };
    for r in reports {
        let peers: Vec<&MethodRow> = r
            .rows
            .iter()
            .filter(|(side, _)| *side == Side::Peer)
            .map(|(_, m)| m)
            .collect();
        let speed = peers.iter().find(|m| m.method == "trac_ik_speed").copied();
        let general = best(&r.rows, Side::General);
        let ratio = match (general, speed) {
            (Some(g), Some(p)) => format!("{:.3}", g.mean_us / p.mean_us),
            _ => "not run".to_string(),
        };
        let rate = |f: fn(&MethodRow) -> f64| {
            peers
                .iter()
                .map(|m| 100.0 * f(m))
                .fold(None, |a: Option<f64>, x| Some(a.map_or(x, |a| a.max(x))))
        };
        let peer_best = match (rate(|m| m.solve_rate), rate(|m| m.solve_rate_own_rule)) {
            (Some(a), Some(b)) => format!("{a:.1} % / {b:.1} %"),
            _ => "not run".to_string(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            r.robot.name,
            r.joints,
            both(general),
            ratio,
            cell(best(&r.rows, Side::Closed)),
            speed.map_or("not run".to_string(), |m| cell(Some(m))),
            peer_best
        );
    }
    s
}

/// The report as Markdown: a table per robot, the goals as measured, TRAC-IK's rejected
/// claims by reason, the limits it read and the FK side table.
pub fn report_md(reports: &[RobotReport], config: &BenchConfig) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# IK on real robots, beside TRAC-IK\n");
    let _ = writeln!(
        s,
        "![solve rate against mean time per solve, one panel per robot](ik_real_robots.svg)\n"
    );
    let peer = if reports.iter().any(|r| r.boundary.is_some()) {
        format!("TRAC-IK (pytracik 0.0.3, through its Python call, timeout {} ms, epsilon {:e}) solves the same targets from the same seed. Times in microseconds on this machine; TRAC-IK's include the Python boundary, whose cost (the median of an FK call) is also taken off in `less boundary`.", config.timeout_ms, config.tolerance)
    } else {
        "TRAC-IK's answers were not found (run experiments/ik_real_robots.sh): this report has our methods only. Times in microseconds on this machine.".to_string()
    };
    let _ = writeln!(
        s,
        "Written by `experiments/ik_real_robots.sh` (`screwkin ik-real-robots`). TRAC-IK's protocol: {} configurations per robot uniform within the URDF limits (seed {}), forward kinematics to a pose, every method from zeros moved into the limits, the limits respected; success judged here by our forward kinematics: every component of the error twist `[p_d - p; log(R_d R^T)]` (base frame) at most {:e}, every joint within the URDF's limits. {peer}\n",
        config.samples, config.seed, config.tolerance
    );
    let _ = writeln!(
        s,
        "A success TRAC-IK claims is checked like ours, and a rejected claim is tested against two hypotheses of how TRAC-IK judged it. (1) It stores the limits as 32-bit floats (pytracik reads 2.09439510239 as 2.094395160675049), so an answer clipped to its limits may lie outside the URDF's by that rounding. (2) It measures the error twist in the target's frame (KDL's `diffRelative`, `[R_d^T (p - p_d); log(R_d^T R)]`), whose components differ from the base frame's although the norms agree. Together they are TRAC-IK's own rule: within the limits rounded outwards to f32, and within the tolerance in the target's frame. A rejected claim outside the URDF's limits is explained when that rule accepts it; one within them but beyond the tolerance is explained when it is within the tolerance in the target's frame. A rejection that neither explains is a wrong answer TRAC-IK reported as a success. The column `by TRAC-IK's rule` judges every answer, ours too, by TRAC-IK's own rule, so that the comparison can be read by either rule.\n"
    );
    let _ = writeln!(s, "## Summary\n\n{}", summary_table(reports));
    for r in reports {
        let _ = writeln!(s, "## {} ({} joints)\n", r.robot.name, r.joints);
        let _ = writeln!(
            s,
            "| side | method | solve rate | by TRAC-IK's rule | within limits | false claims | mean | median | p99 | less boundary | iterations |"
        );
        let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        let boundary = r.boundary.as_ref().map_or(0.0, |b| b.call_us);
        for (side, m) in &r.rows {
            let less = match side {
                Side::Peer => format!("{:.1}", m.mean_us - boundary),
                _ => "".into(),
            };
            let _ = writeln!(
                s,
                "| {} | {} | {:.1} % | {:.1} % | {:.1} % | {} | {:.1} | {:.1} | {:.1} | {} | {:.1} |",
                side.as_str(),
                m.method,
                100.0 * m.solve_rate,
                100.0 * m.solve_rate_own_rule,
                100.0 * m.within_limits_rate,
                m.false_claims,
                m.mean_us,
                m.median_us,
                m.p99_us,
                less,
                m.mean_iterations
            );
        }
        let _ = writeln!(s);
        for g in goals(r) {
            let _ = writeln!(s, "- {g}");
        }
        for (side, m) in &r.rows {
            if *side == Side::Peer && m.false_claims > 0 {
                let a = m.audit;
                let explained = a.pass_own_rule + a.within_in_target_frame;
                let _ = writeln!(
                    s,
                    "- `{}`: {} claimed successes rejected: {} outside the URDF limits, of which {} accepted by TRAC-IK's own rule; {} beyond the tolerance in the base frame, of which {} within it in the target's frame; {} explained by neither hypothesis",
                    m.method, m.false_claims, a.outside_limits, a.pass_own_rule, a.beyond_tolerance, a.within_in_target_frame, m.false_claims - explained
                );
            }
        }
        match &r.boundary {
            None => {
                let _ = writeln!(s, "- TRAC-IK did not run on this robot (no peer files).");
            }
            Some(b) if !r.peer_limits_agree => {
                let _ = writeln!(
                    s,
                    "- TRAC-IK read limits that are not the URDF's (lower {:?}, upper {:?}): its rows are not comparable.",
                    b.lower, b.upper
                );
            }
            Some(_) => {
                let _ = writeln!(s, "- TRAC-IK read the URDF's limits (to f32 rounding).");
            }
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(s, "## Forward kinematics: ours against KDL's\n");
    let _ = writeln!(
        s,
        "On every target's configuration (KDL's FK through pytracik).\n"
    );
    let _ = writeln!(s, "| robot | configurations | largest position difference | largest rotation difference (rad) |");
    let _ = writeln!(s, "|---|---:|---:|---:|");
    for r in reports {
        match r.fk {
            Some(f) => {
                let _ = writeln!(
                    s,
                    "| {} | {} | {:.2e} | {:.2e} |",
                    r.robot.name, f.configurations, f.position, f.rotation
                );
            }
            None => {
                let _ = writeln!(s, "| {} | 0 | not run | not run |", r.robot.name);
            }
        }
    }
    s
}

/// The general methods the comparison runs: all of the library's.
pub fn general_methods() -> Vec<BenchMethod> {
    Method::ALL
        .iter()
        .map(|&m| BenchMethod::General(m))
        .collect()
}

//! The `screwkin` command line, as a library function ([`run`]) so that tests and the fuzzer
//! can drive it in process. `screwkin reproduce` regenerates every output under
//! `experiments/out/` from the library and the committed reference data.

use crate::ik_bench::{BenchMethod, ClosedForm};
use crate::ExperimentError;
use clap::{Parser, Subcommand};
use screwkin::backend::{FieldBackend, Nalgebra};
use screwkin::ik::{IkOptions, IkSolution, IkSolver, Limits, Method, Task};
use screwkin::robonova::closed_form;
use screwkin::robonova::model::{leg, robonova_leg, Side};
use screwkin::robonova::thesis_ik::{self, FixPointOptions};
use std::path::PathBuf;

/// Screw-theory kinematics of the Robonova-I leg: reproduction of the 2013 thesis and
/// comparisons. Lengths in cm, angles in degrees on the command line.
#[derive(Parser, Debug)]
#[command(name = "screwkin", version, about, subcommand_required = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Forward kinematics of a Robonova-I leg: the foot pose and the five joint-axis points
    /// (cm) for the given joint angles (degrees, hip roll to ankle roll).
    Fk {
        /// Which leg: right or left (not with --urdf).
        #[arg(long, default_value = "right", conflicts_with = "urdf")]
        leg: String,
        /// Five comma-separated joint angles in degrees: hip roll, hip pitch, knee, ankle pitch,
        /// ankle roll (joints 0 to 4)
        /// (e.g. -90,0,0,0,45). With --urdf: one value per movable joint along the chain,
        /// in the URDF's order, degrees (a prismatic joint's value in the URDF's length unit).
        #[arg(long, allow_hyphen_values = true)]
        angles_deg: String,
        #[command(flatten)]
        urdf: UrdfArgs,
        /// Print one JSON object {"foot": 4x4 rows, "axis_points": 5 x [x, y, z]}; with
        /// --urdf {"tip": 4x4 rows (the tip link's pose in the base link's frame, the URDF's
        /// length unit), "joint_names": [...]}.
        #[arg(long)]
        json: bool,
    },
    /// Inverse kinematics: of a Robonova-I leg by one of the thesis's methods (the joint
    /// angles in degrees that bring the foot to the target, cm), or with --urdf of any URDF
    /// chain to a position or a full pose (--target-pose, --target-xyz-rpy-deg) by the
    /// general methods or a robot family's closed form.
    Ik {
        /// Which leg: right or left (not with --urdf).
        #[arg(long, default_value = "right", conflicts_with = "urdf")]
        leg: String,
        /// The method: pk1 (hip roll alone, 4.1.1), lateral (hip roll + virtual ankle roll,
        /// 4.2.1), sagittal2 (hip pitch + knee, not recursive, 4.2.3), sagittal2-fixpoint
        /// (the recursive orientation fix-point, 4.2.5), sagittal3-fixpoint (hip pitch, knee,
        /// virtual ankle pitch, 4.3).
        #[arg(long, value_enum)]
        method: IkMethod,
        /// The target foot position x,y,z in cm (e.g. 2.5,4,-16); with --urdf the tip's
        /// position in the base frame, the URDF's length unit.
        #[arg(long, allow_hyphen_values = true)]
        target: Option<String>,
        /// With --urdf: a full pose target x,y,z,qw,qx,qy,qz (the tip's position in the
        /// URDF's length unit and its orientation as a unit quaternion, in the base frame;
        /// a norm within 1e-5 of 1 is normalised, a larger deviation refused).
        #[arg(long, allow_hyphen_values = true, requires = "urdf", conflicts_with_all = ["target", "target_xyz_rpy_deg"])]
        target_pose: Option<String>,
        /// With --urdf: a full pose target x,y,z,roll,pitch,yaw, the angles in degrees,
        /// R = Rz(yaw) Ry(pitch) Rx(roll) (the URDF's rpy convention).
        #[arg(long, allow_hyphen_values = true, requires = "urdf", conflicts_with_all = ["target"])]
        target_xyz_rpy_deg: Option<String>,
        /// With --urdf: the time budget of --method restarts, ms (TRAC-IK's default 5).
        #[arg(long, allow_hyphen_values = true, requires = "urdf")]
        timeout_ms: Option<f64>,
        /// With --urdf: the tolerance on each component of the pose error twist (TRAC-IK's
        /// rule; default 1e-5 for a pose target, the library's relative reach tolerance for a
        /// position).
        #[arg(long, allow_hyphen_values = true, requires = "urdf")]
        tolerance: Option<f64>,
        /// Clamp each angle to its motor's range after solving, as the thesis does (with
        /// --urdf: respect the URDF's limits, hard constraints for qp; restarts always
        /// respects them).
        #[arg(long)]
        limits: bool,
        /// For full5 (not with --urdf): the sole's orientation as roll, pitch, yaw in degrees, R = Rz(yaw)
        /// Ry(pitch) Rx(roll) about the model's x (lateral), y (forward), z (up) axes; level
        /// (0,0,0) by default. Five joints reach the orientations Ry(hip roll) Rx(phi) Ry(ankle roll) only,
        /// with the hip roll set by the position: others are least squares, and say so.
        #[arg(long, allow_hyphen_values = true, conflicts_with = "urdf")]
        sole_rpy_deg: Option<String>,
        #[command(flatten)]
        urdf: UrdfArgs,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// The thesis's walk (section 5): foot positions solved one after another from the home
    /// pose, each from the state the previous one left, by the sagittal3-fixpoint method.
    Step {
        /// Which leg: right or left.
        #[arg(long, default_value = "right")]
        leg: String,
        /// Foot positions in cm, `x,y,z;x,y,z;...`.
        #[arg(long, allow_hyphen_values = true)]
        positions: String,
        /// Clamp the angles to the motors' ranges after each step.
        #[arg(long)]
        limits: bool,
        /// Print a JSON array, one object per position.
        #[arg(long)]
        json: bool,
    },
    /// A walking cycle of both legs (beyond the thesis): the swing foot and the waist on
    /// planned paths (cycloid forward profile, the foot raised by (1 - cos) / 2, the waist
    /// swaying towards the support foot), every frame solved by the five-joint closed form
    /// within the joint limits, the support switched at each step. One line per frame; with
    /// --json an array of {"t", "support", "angles_deg" (right leg's 5, then left leg's 5),
    /// "right_foot", "left_foot", "waist" (4x4, world frame, cm)}.
    Walk(WalkArgs),
    /// Full-pose IK on a URDF chain by TRAC-IK's protocol: --samples configurations uniform
    /// within the limits (seeded), forward kinematics to a target pose, each solved by every
    /// method from zeros moved into the limits. Writes targets.csv (so that a peer solves the
    /// same poses), results.csv (per method: solve rate, rate within limits, false claims,
    /// mean/median/p99 time in us, iterations, the audit of rejected claims, the rate by
    /// TRAC-IK's own rule), failures.csv and errors.csv to --out, after every method has run.
    IkBench {
        /// The URDF file.
        #[arg(long)]
        urdf: PathBuf,
        /// The base link.
        #[arg(long)]
        base: String,
        /// The tip link.
        #[arg(long)]
        tip: String,
        /// How many targets.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
        /// The seed of the targets.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The methods, comma-separated: the library's general methods and the closed forms
        /// (srs-arm, three-joint-leg, six-joint-leg, full5).
        #[arg(long, default_value = "newton,dls,qp,restarts")]
        methods: String,
        /// The time budget of `restarts`, ms (TRAC-IK's default 5).
        #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
        timeout_ms: f64,
        /// The tolerance on each component of the pose error twist (TRAC-IK's 1e-5).
        #[arg(long, default_value_t = 1e-5, allow_hyphen_values = true)]
        tolerance: f64,
        /// The folder to write to.
        #[arg(long)]
        out: PathBuf,
        /// A peer's answers on the written targets (`index,claimed,seconds,q0..`, as
        /// peers/trac_ik/bench.py writes them), judged as the methods' are and added as a
        /// row named after the file; repeatable.
        #[arg(long)]
        peer: Vec<PathBuf>,
    },
    /// The real-robot comparison of experiments/out/ik_real_robots.{csv,md}: every robot of
    /// --robots/robots.csv benchmarked as ik-bench does (all general methods and the robot's
    /// closed form), beside TRAC-IK's answers found in --work (peers/trac_ik/bench.py), and
    /// our forward kinematics against KDL's. Run by experiments/ik_real_robots.sh: first
    /// with --targets-only (writes each robot's targets to --work), then the peer, then
    /// without it.
    IkRealRobots {
        /// The folder of robots.csv and the URDFs.
        #[arg(long, default_value = "experiments/robots")]
        robots: PathBuf,
        /// The work folder: <robot>/targets.csv and the peer's answers.
        #[arg(long)]
        work: PathBuf,
        /// Targets per robot.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
        /// The seed of the targets.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The time budget of `restarts`, ms (TRAC-IK's default 5; the peer's too).
        #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
        timeout_ms: f64,
        /// The tolerance on each component of the pose error twist (TRAC-IK's 1e-5).
        #[arg(long, default_value_t = 1e-5, allow_hyphen_values = true)]
        tolerance: f64,
        /// Write the targets only (the first phase).
        #[arg(long)]
        targets_only: bool,
        /// The folder of the report (ik_real_robots.csv, .md, .svg; the committed report is
        /// experiments/out, which experiments/ik_real_robots.sh passes). Not needed with
        /// --targets-only.
        #[arg(long, required_unless_present = "targets_only")]
        out: Option<PathBuf>,
    },
    /// Draw a leg figure (3-D view, X-Z and Y-Z projections): one configuration
    /// (--angles-deg) against the home pose, or one IK result before and after
    /// (--method and --target).
    Plot(PlotArgs),
    /// Regenerate every experiment output: the thesis's tables reproduced
    /// (thesis_tables.csv, .md), the agreement of SE(3) with Pinocchio, Modern Robotics
    /// and pytransform3d (se3_peer_agreement.csv), the IK comparison, both legs walking
    /// (biped_walk.csv) and the figures.
    Reproduce {
        /// Folder to write the outputs to.
        #[arg(long, default_value = "experiments/out")]
        out: PathBuf,
        /// The peers' reference vectors (default: the committed
        /// proofs/reference/se3_vectors.json, compiled in).
        #[arg(long)]
        vectors: Option<PathBuf>,
    },
}

/// A chain from a URDF file, for `fk` and `ik` (instead of --leg).
#[derive(clap::Args, Debug)]
struct UrdfArgs {
    /// A URDF file: the chain from --base to --tip replaces the Robonova leg.
    #[arg(long, requires_all = ["base", "tip"])]
    urdf: Option<PathBuf>,
    /// The base link of the URDF chain.
    #[arg(long, requires = "urdf")]
    base: Option<String>,
    /// The tip link of the URDF chain.
    #[arg(long, requires = "urdf")]
    tip: Option<String>,
}

/// The options of `screwkin walk` (lengths in cm, times in seconds; defaults those of
/// `screwkin::robonova::gait::GaitParameters::default()`).
#[derive(clap::Args, Debug)]
struct WalkArgs {
    /// The number of steps (the right foot swings first).
    #[arg(long, default_value_t = 4)]
    steps: usize,
    /// How far ahead of the support foot the swing foot lands, cm.
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    step_length: f64,
    /// The swing foot's highest point above the ground, cm.
    #[arg(long, default_value_t = 1.5, allow_hyphen_values = true)]
    step_height: f64,
    /// The waist's height above the ground, cm (the leg is 19 cm stretched).
    #[arg(long, default_value_t = 17.5, allow_hyphen_values = true)]
    waist_height: f64,
    /// The waist's largest lateral shift towards the support foot, cm.
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    sway: f64,
    /// The duration of one step, seconds.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    step_duration: f64,
    /// Frames per step.
    #[arg(long, default_value_t = 20)]
    frames_per_step: usize,
    /// Print a JSON array, one object per frame.
    #[arg(long)]
    json: bool,
}

/// The thesis's and the Robonova's own IK methods of `screwkin ik` (the general ones are the
/// library's `screwkin::ik::Method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum LegMethod {
    /// Hip roll alone by PK1 (thesis 4.1.1).
    Pk1,
    /// Hip roll and the virtual ankle roll (thesis 4.2.1).
    Lateral,
    /// Hip pitch and knee, desired orientation the initial one (thesis 4.2.3).
    Sagittal2,
    /// Hip pitch and knee with the recursive orientation fix-point (thesis 4.2.5).
    #[value(name = "sagittal2-fixpoint")]
    Sagittal2Fixpoint,
    /// Hip pitch, knee and the virtual ankle pitch, with the fix-point (thesis 4.3).
    #[value(name = "sagittal3-fixpoint")]
    Sagittal3Fixpoint,
    /// Hip pitch, knee and ankle pitch in closed form (the branch inside the limits).
    Closed,
    /// All five joints in closed form (foot position and sole orientation, every branch,
    /// the nearest inside the limits chosen); prints the branches too.
    Full5,
}

/// The IK methods of `screwkin ik`: the leg's own, and the library's general methods by
/// their names (`Method::ALL`, each solving the five joints for the foot position and a level
/// sole on the leg, or any URDF chain's task).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum IkMethod {
    Leg(LegMethod),
    General(Method),
    /// A robot family's closed form, with --urdf (`full5` is the leg's own name).
    Closed(ClosedForm),
}

impl clap::ValueEnum for IkMethod {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: std::sync::OnceLock<Vec<IkMethod>> = std::sync::OnceLock::new();
        ALL.get_or_init(|| {
            let leg = LegMethod::value_variants()
                .iter()
                .map(|&m| IkMethod::Leg(m));
            let closed = ClosedForm::ALL
                .iter()
                .filter(|&&c| c != ClosedForm::FullLeg)
                .map(|&c| IkMethod::Closed(c));
            leg.chain(Method::ALL.iter().map(|&m| IkMethod::General(m)))
                .chain(closed)
                .collect()
        })
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        match self {
            IkMethod::Leg(m) => m.to_possible_value(),
            IkMethod::General(m) => {
                Some(clap::builder::PossibleValue::new(m.name()).help(m.description()))
            }
            IkMethod::Closed(c) => Some(
                clap::builder::PossibleValue::new(c.name())
                    .help(format!("{} (with --urdf)", c.description())),
            ),
        }
    }
}

/// An error of the command line: one line, printed as it is.
#[derive(Debug)]
struct CliError(String);

impl From<ExperimentError> for CliError {
    fn from(e: ExperimentError) -> Self {
        CliError(e.to_string())
    }
}

impl From<screwkin::Error> for CliError {
    fn from(e: screwkin::Error) -> Self {
        CliError(e.to_string())
    }
}

/// Parses `count` comma-separated finite numbers for the option `option`.
fn parse_numbers(
    option: &str,
    text: &str,
    count: usize,
    example: &str,
) -> Result<Vec<f64>, CliError> {
    let valid = format!("give {count} comma-separated numbers, e.g. {option} {example}");
    if count == 0 && text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != count {
        return Err(CliError(format!(
            "{option}: got {} value(s) in `{text}`; {valid}",
            parts.len()
        )));
    }
    parts
        .iter()
        .map(|p| match p.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(CliError(format!(
                "{option}: `{p}` is not a finite number; {valid}"
            ))),
            Err(_) => Err(CliError(format!(
                "{option}: `{p}` is not a number; {valid}"
            ))),
        })
        .collect()
}

/// Whether a JSON value holds only finite numbers and no null.
fn all_finite(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Null => false,
        serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        serde_json::Value::Array(a) => a.iter().all(all_finite),
        serde_json::Value::Object(o) => o.values().all(all_finite),
        _ => true,
    }
}

/// Prints one JSON value, after checking that it holds no null, NaN or infinity (which
/// would be a bug: the library refuses inputs that could produce them).
fn emit(v: &serde_json::Value) -> Result<(), CliError> {
    if !all_finite(v) {
        return Err(CliError(
            "internal error: the result holds a non-finite number; please report the command"
                .into(),
        ));
    }
    outln!("{v}");
    Ok(())
}

/// Angles in degrees to radians, each checked against the library's domain
/// ([`screwkin::validate::MAX_ANGLE`]) and named in degrees when it is outside.
fn radians(option: &str, deg: &[f64]) -> Result<Vec<f64>, CliError> {
    let limit = screwkin::validate::MAX_ANGLE.to_degrees();
    deg.iter()
        .map(|&d| {
            if d.abs() > limit {
                Err(CliError(format!(
                    "{option}: {} deg is beyond the domain |angle| <= {limit:.4e} deg; the sine and cosine of a larger angle keep too few digits",
                    screwkin::error::Readable(d)
                )))
            } else {
                Ok(d.to_radians())
            }
        })
        .collect()
}

/// The URDF chain the options name, if any.
fn urdf_chain(a: &UrdfArgs) -> Result<Option<screwkin::chain::Chain<B>>, CliError> {
    match (&a.urdf, &a.base, &a.tip) {
        (Some(file), Some(base), Some(tip)) => {
            Ok(Some(screwkin::urdf::chain_from_file::<B>(file, base, tip)?))
        }
        (None, None, None) => Ok(None),
        _ => Err(CliError(
            "--urdf: give --urdf FILE --base LINK --tip LINK together".into(),
        )),
    }
}

/// Joint values from the command line's units: degrees to radians for revolute joints,
/// lengths as given for prismatic ones.
fn joint_values(
    chain: &screwkin::chain::Chain<B>,
    option: &str,
    values: &[f64],
) -> Result<Vec<f64>, CliError> {
    let rad = radians(option, values)?;
    Ok(chain
        .joints()
        .iter()
        .zip(values.iter().zip(rad))
        .map(|(j, (&v, r))| match j.kind {
            screwkin::chain::JointKind::Prismatic => v,
            screwkin::chain::JointKind::Revolute => r,
        })
        .collect())
}

/// Joint values in the command line's units (degrees, or lengths for prismatic joints).
fn display_values(chain: &screwkin::chain::Chain<B>, q: &[f64]) -> Vec<f64> {
    chain
        .joints()
        .iter()
        .zip(q)
        .map(|(j, &v)| match j.kind {
            screwkin::chain::JointKind::Prismatic => v,
            screwkin::chain::JointKind::Revolute => v.to_degrees(),
        })
        .collect()
}

fn urdf_fk(
    chain: &screwkin::chain::Chain<B>,
    angles_deg: &str,
    json: bool,
) -> Result<(), CliError> {
    let example = vec!["0"; chain.dof()].join(",");
    let given = parse_numbers("--angles-deg", angles_deg, chain.dof(), &example)?;
    let q = joint_values(chain, "--angles-deg", &given)?;
    if let Err(e) = chain.check_limits(&q) {
        errln!("warning: {e}");
    }
    let tip = chain.fk_space(&q)?.rows();
    let names: Vec<&str> = chain.joints().iter().map(|j| j.name.as_str()).collect();
    if json {
        return emit(&serde_json::json!({ "tip": tip, "joint_names": names }));
    }
    outln!("joints: {}", names.join(", "));
    outln!("tip pose in the base frame (URDF length unit):");
    print_pose(&tip);
    Ok(())
}

/// Where `ik --urdf` starts: each joint at zero when zero is strictly inside its limits;
/// else (zero at or outside a limit, such as a straight knee, a singular start) the middle of
/// its range when the range is at most 2 pi, or zero moved 0.1 inside the limits for a wider
/// (one-sided, unbounded) range.
fn urdf_start(chain: &screwkin::chain::Chain<B>) -> Vec<f64> {
    chain
        .joints()
        .iter()
        .map(|j| {
            if j.lower < 0.0 && 0.0 < j.upper {
                0.0
            } else if j.upper - j.lower <= std::f64::consts::TAU {
                (j.lower + j.upper) / 2.0
            } else {
                0.0f64.clamp(j.lower + 0.1, j.upper - 0.1)
            }
        })
        .collect()
}

/// What `ik --urdf` is asked: the target options as given.
struct UrdfTarget<'a> {
    /// `--target x,y,z`.
    position: Option<&'a str>,
    /// `--target-pose x,y,z,qw,qx,qy,qz`.
    pose: Option<&'a str>,
    /// `--target-xyz-rpy-deg x,y,z,roll,pitch,yaw`.
    xyz_rpy_deg: Option<&'a str>,
    /// `--tolerance`.
    tolerance: Option<f64>,
    /// `--timeout-ms`.
    timeout_ms: Option<f64>,
}

/// The task of `ik --urdf`: a position, or a full pose (by quaternion or roll-pitch-yaw in
/// degrees), with TRAC-IK's tolerance by default for a pose.
fn urdf_task(t: &UrdfTarget) -> Result<Task<B>, CliError> {
    let so3 = |option: &str, r: screwkin::Result<screwkin::lie::SO3<B>>| {
        r.map_err(|e| CliError(format!("{option}: {e}")))
    };
    let mut task = match (t.position, t.pose, t.xyz_rpy_deg) {
        (Some(text), None, None) => {
            let p = parse_numbers("--target", text, 3, "0.1,0,0.2")?;
            Task::<B>::position([p[0], p[1], p[2]])
        }
        (None, Some(text), None) => {
            let v = parse_numbers("--target-pose", text, 7, "0.1,0,0.6,1,0,0,0")?;
            // A quaternion typed to five or six decimals is unit to 1e-5 or better: accepted and
            // normalised; a larger deviation is refused by the library's check.
            let q = [v[3], v[4], v[5], v[6]];
            let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            // (A margin of a few ulps, so that 1.00001 typed is within 1e-5 as it reads.)
            if (n - 1.0).abs() > 1e-5 + 4.0 * f64::EPSILON {
                return Err(CliError(format!(
                    "--target-pose: the quaternion qw,qx,qy,qz = {},{},{},{} has norm {}; give a unit quaternion (norm within 1e-5 of 1)",
                    v[3], v[4], v[5], v[6], screwkin::error::Readable(n)
                )));
            }
            let q = q.map(|x| x / n);
            let r = so3(
                "--target-pose",
                screwkin::lie::SO3::from_quaternion_wxyz(q),
            )?;
            let g = screwkin::lie::SE3::from_parts(r, B::vec3(v[0], v[1], v[2]));
            Task::pose(&g, 1.0).with_tolerance(screwkin::ik::task::TRAC_IK_EPSILON)
        }
        (None, None, Some(text)) => {
            let v = parse_numbers("--target-xyz-rpy-deg", text, 6, "0.1,0,0.6,0,90,0")?;
            let a = radians("--target-xyz-rpy-deg", &v[3..])?;
            let axis = |x: [f64; 3], angle| {
                so3(
                    "--target-xyz-rpy-deg",
                    screwkin::lie::SO3::<B>::from_axis_angle(x, angle),
                )
            };
            let r = axis([0.0, 0.0, 1.0], a[2])?
                .compose(&axis([0.0, 1.0, 0.0], a[1])?)
                .compose(&axis([1.0, 0.0, 0.0], a[0])?);
            let g = screwkin::lie::SE3::from_parts(r, B::vec3(v[0], v[1], v[2]));
            Task::pose(&g, 1.0).with_tolerance(screwkin::ik::task::TRAC_IK_EPSILON)
        }
        _ => {
            return Err(CliError(
                "--urdf: give one target, --target x,y,z or --target-pose x,y,z,qw,qx,qy,qz or --target-xyz-rpy-deg x,y,z,roll,pitch,yaw".into(),
            ))
        }
    };
    if let Some(eps) = t.tolerance {
        if !(eps.is_finite() && eps > 0.0 && eps <= 1.0) {
            return Err(CliError(format!(
                "--tolerance: {} is not a number in (0, 1]",
                screwkin::error::Readable(eps)
            )));
        }
        task = task.with_tolerance(eps);
    }
    task.check()
        .map_err(|e| CliError(format!("the target: {e}")))?;
    Ok(task)
}

/// The solver of `ik --urdf --method`: a general method (restarts with the time budget), a
/// closed form, or the Robonova leg's `full5`.
fn urdf_solver(
    method: IkMethod,
    timeout_ms: Option<f64>,
) -> Result<Box<dyn IkSolver<B>>, CliError> {
    if let Some(ms) = timeout_ms {
        if method != IkMethod::General(Method::Restarts) {
            return Err(CliError(
                "--timeout-ms: applies to --method restarts only".into(),
            ));
        }
        if !(ms.is_finite() && ms > 0.0 && ms <= 1e9) {
            return Err(CliError(format!(
                "--timeout-ms: {} is not a number in (0, 1e9]",
                screwkin::error::Readable(ms)
            )));
        }
    }
    Ok(match method {
        IkMethod::General(m) => BenchMethod::General(m).solver(timeout_ms.unwrap_or(5.0)),
        IkMethod::Closed(c) => c.solver(),
        IkMethod::Leg(LegMethod::Full5) => ClosedForm::FullLeg.solver(),
        IkMethod::Leg(_) => {
            let names: Vec<&str> = Method::ALL
                .iter()
                .map(|m| m.name())
                .chain(ClosedForm::ALL.iter().map(|c| c.name()))
                .collect();
            return Err(CliError(format!(
                "--method: a URDF chain is solved by {}",
                names.join(", ")
            )));
        }
    })
}

fn urdf_ik(
    chain: &screwkin::chain::Chain<B>,
    method: IkMethod,
    target: &UrdfTarget,
    limits: bool,
    json: bool,
) -> Result<(), CliError> {
    let solver = urdf_solver(method, target.timeout_ms)?;
    let task = urdf_task(target)?;
    if chain.dof() == 0 {
        return Err(CliError(
            "--urdf: the chain from --base to --tip has no movable joint; there is nothing to solve (use fk)".into(),
        ));
    }
    let q0 = urdf_start(chain);
    // `restarts` is the method to pick without knowing the robot: it always keeps the
    // limits (its random restarts are drawn within them).
    let limits = if method == IkMethod::General(Method::Restarts) {
        Limits::Respect
    } else {
        limits_of(limits)
    };
    let options = IkOptions {
        limits,
        ..IkOptions::default()
    };
    let s = solver
        .solve(chain, &task, &q0, &options)
        .map_err(|e| match method {
            // A closed form's error is about the chain's shape or the task: say whose.
            IkMethod::Closed(_) | IkMethod::Leg(_) => {
                CliError(format!("--method {}: {e}", solver.name()))
            }
            IkMethod::General(_) => CliError(e.to_string()),
        })?;
    let values = display_values(chain, &s.angles);
    if json {
        let mut v = serde_json::json!({
            "method": solver.name(),
            "angles_deg": values,
            "tip": s.end_effector.rows(),
            "position_error": s.position_error,
            "reached": s.reached,
            "status": s.status.as_str(),
            "iterations": s.iterations,
            "within_limits": s.within_limits,
            "limit_violations": s.limit_violations.as_slice(),
            "limits": s.limits.as_str(),
            "clamped": s.clamped.as_slice(),
        });
        if let Some(o) = s.orientation_error {
            v["orientation_error"] = serde_json::json!(o);
        }
        if let Some(eps) = task.tolerance {
            v["tolerance"] = serde_json::json!(eps);
        }
        return emit(&v);
    }
    let text: Vec<String> = values.iter().map(|v| format!("{v:.4}")).collect();
    outln!("method: {}", solver.name());
    outln!(
        "joint values (deg; prismatic in the URDF's length unit): {}",
        text.join(", ")
    );
    outln!("tip pose reached:");
    print_pose(&s.end_effector.rows());
    outln!("position error: {:.6e}", s.position_error);
    if let Some(o) = s.orientation_error {
        outln!("orientation error: {o:.6e} rad");
    }
    outln!(
        "reached: {} (status: {}, iterations: {}{})",
        if s.reached { "yes" } else { "no" },
        s.status.as_str(),
        s.iterations,
        task.tolerance.map_or(String::new(), |e| format!(
            ", tolerance {e:e} per pose-error component"
        ))
    );
    print_limits(&s);
    Ok(())
}

/// `screwkin ik-bench` ([`crate::ik_bench`]).
#[allow(clippy::too_many_arguments)]
fn ik_bench(
    urdf: &std::path::Path,
    base: &str,
    tip: &str,
    samples: usize,
    seed: u64,
    methods: &str,
    timeout_ms: f64,
    tolerance: f64,
    out: &std::path::Path,
    peers: &[PathBuf],
) -> Result<(), CliError> {
    use crate::ik_bench as bench;
    let config = bench::BenchConfig {
        samples,
        seed,
        methods: bench::parse_methods(methods)?,
        timeout_ms,
        tolerance,
    };
    bench::check(&config)?;
    let chain = screwkin::urdf::chain_from_file::<B>(urdf, base, tip)?;
    if chain.dof() == 0 {
        return Err(CliError(
            "--urdf: the chain from --base to --tip has no movable joint".into(),
        ));
    }
    let targets = bench::targets(&chain, samples, seed)?;
    // Every method runs (and a closed form that does not fit is refused) before anything is
    // written, so that a refused run leaves no partial output.
    let mut rows = bench::run(&chain, &targets, &config)?;
    for file in peers {
        let text = std::fs::read_to_string(file)
            .map_err(|e| CliError(format!("--peer {}: {e}", file.display())))?;
        let name = file
            .file_stem()
            .map_or("peer".to_string(), |s| s.to_string_lossy().into_owned());
        rows.push(bench::judge_peer(
            &chain, &targets, &name, &text, tolerance,
        )?);
    }
    std::fs::create_dir_all(out).map_err(|e| CliError(format!("--out {}: {e}", out.display())))?;
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| CliError(format!("{}: {e}", path.display())))
    };
    write("targets.csv", bench::targets_csv(&chain, &targets))?;
    write("results.csv", bench::results_csv(&rows))?;
    write("failures.csv", bench::failures_csv(&rows))?;
    write("errors.csv", bench::errors_csv(&rows))?;
    outln!("{}", bench::results_csv(&rows).trim_end());
    Ok(())
}

/// `screwkin ik-real-robots` ([`crate::real_robots`]).
fn ik_real_robots(
    robots: &std::path::Path,
    work: &std::path::Path,
    config: &crate::ik_bench::BenchConfig,
    targets_only: bool,
    out: Option<&std::path::Path>,
) -> Result<(), CliError> {
    use crate::real_robots as rr;
    let list = rr::robots(robots)?;
    if targets_only {
        rr::write_targets(&list, work, config)?;
        outln!(
            "targets of {} robots written to {}",
            list.len(),
            work.display()
        );
        return Ok(());
    }
    let out = out.ok_or_else(|| CliError("--out: give the report's folder".into()))?;
    let reports = rr::report(&list, work, config)?;
    for r in reports.iter().filter(|r| r.boundary.is_none()) {
        errln!(
            "ik-real-robots: no TRAC-IK answers in {}: the report has no peer rows for {}",
            work.join(&r.robot.name).display(),
            r.robot.name
        );
    }
    std::fs::create_dir_all(out).map_err(|e| CliError(format!("--out {}: {e}", out.display())))?;
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| CliError(format!("{}: {e}", path.display())))
    };
    write("ik_real_robots.csv", rr::report_csv(&reports))?;
    write("ik_real_robots.md", rr::report_md(&reports, config))?;
    crate::figures::write_real_robots(&out.join("ik_real_robots.svg"), &reports)?;
    outln!("{}", rr::report_csv(&reports).trim_end());
    Ok(())
}

fn walk(a: &WalkArgs) -> Result<(), CliError> {
    let p = screwkin::robonova::gait::GaitParameters {
        steps: a.steps,
        step_length_cm: a.step_length,
        step_height_cm: a.step_height,
        waist_height_cm: a.waist_height,
        sway_cm: a.sway,
        step_duration_s: a.step_duration,
        frames_per_step: a.frames_per_step,
    };
    let frames =
        screwkin::robonova::gait::walk(&screwkin::robonova::model::Biped::<B>::robonova(), &p)?;
    if a.json {
        return emit(&crate::walk_table::frames_json(&frames));
    }
    outln!("t (s), support, angles (deg: right leg joints 0-4, left leg joints 0-4), waist, right foot, left foot (cm, world frame)");
    for f in &frames {
        let deg: Vec<String> = f
            .angles
            .iter()
            .map(|x| format!("{:.3}", x.to_degrees()))
            .collect();
        let p = |g: &screwkin::lie::SE3<B>| {
            let t = B::to_array3(g.translation());
            format!("({:.3}, {:.3}, {:.3})", t[0], t[1], t[2])
        };
        outln!(
            "{:.3}  {:<5}  {}  waist {}  right {}  left {}",
            f.planned.t_s,
            f.planned.support.as_str(),
            deg.join(" "),
            p(&f.waist),
            p(&f.right_foot),
            p(&f.left_foot)
        );
    }
    Ok(())
}

fn fk(leg: &str, angles_deg: &str, json: bool) -> Result<(), CliError> {
    let chain = leg_chain(leg)?;
    let deg = parse_numbers("--angles-deg", angles_deg, chain.dof(), "-90,0,0,0,45")?;
    let q = radians("--angles-deg", &deg)?;
    if let Err(e) = chain.check_limits(&q) {
        errln!("warning: {e}");
    }
    let state = chain.state(&q)?;
    let foot = state.end_effector.rows();
    let points: Vec<[f64; 3]> = state
        .axis_points
        .iter()
        .map(Nalgebra::<f64>::to_array3)
        .collect();
    if json {
        let value = serde_json::json!({ "foot": foot, "axis_points": points });
        emit(&value)?;
        return Ok(());
    }
    outln!("{leg} leg, angles (deg) {deg:?}");
    outln!("foot pose g(theta) (cm):");
    print_pose(&foot);
    outln!("joint axis points (cm):");
    for (j, p) in chain.joints().iter().zip(&points) {
        outln!(
            "  {:<12} ({:>9.4}, {:>9.4}, {:>9.4})",
            j.name,
            p[0],
            p[1],
            p[2]
        );
    }
    Ok(())
}

type B = Nalgebra<f64>;

fn leg_chain(leg: &str) -> Result<screwkin::chain::Chain<B>, CliError> {
    let side: Side = leg.parse().map_err(|e| CliError(format!("--leg: {e}")))?;
    Ok(robonova_leg::<B>(side))
}

/// The `--limits` flag as the library's request.
fn limits_of(flag: bool) -> Limits {
    if flag {
        Limits::Respect
    } else {
        Limits::Ignore
    }
}

impl IkMethod {
    /// The library's general method behind this one, if it is one (the one dispatch:
    /// `screwkin::ik::Method`).
    fn general(self) -> Option<Method> {
        match self {
            IkMethod::General(m) => Some(m),
            IkMethod::Leg(_) | IkMethod::Closed(_) => None,
        }
    }
}

fn point3(option: &str, text: &str) -> Result<[f64; 3], CliError> {
    let v = parse_numbers(option, text, 3, "2.5,4,-16")?;
    Ok([v[0], v[1], v[2]])
}

fn solution_json(s: &IkSolution<B>) -> serde_json::Value {
    let mut v = serde_json::json!({
        "angles_deg": s.angles.iter().map(|a| a.to_degrees()).collect::<Vec<f64>>(),
        "foot": s.end_effector.rows(),
        "position_error": s.position_error,
        "reached": s.reached,
        "status": s.status.as_str(),
        "iterations": s.iterations,
        "within_limits": s.within_limits,
        "limit_violations": s.limit_violations.as_slice(),
        "limits": s.limits.as_str(),
        "clamped": s.clamped.as_slice(),
    });
    if let Some(o) = s.orientation_error {
        v["orientation_error"] = serde_json::json!(o);
    }
    v
}

/// A 4x4 pose, one row a line, four decimals.
fn print_pose(rows: &[[f64; 4]; 4]) {
    for r in rows {
        outln!(
            "  [{:>10.4} {:>10.4} {:>10.4} {:>10.4}]",
            r[0],
            r[1],
            r[2],
            r[3]
        );
    }
}

fn print_solution(s: &IkSolution<B>) {
    let deg: Vec<String> = s
        .angles
        .iter()
        .map(|a| format!("{:.4}", a.to_degrees()))
        .collect();
    outln!(
        "angles (deg; hip roll, hip pitch, knee, ankle pitch, ankle roll): {}",
        deg.join(", ")
    );
    outln!("foot pose reached (cm):");
    print_pose(&s.end_effector.rows());
    outln!("position error: {:.6e} cm", s.position_error);
    if let Some(o) = s.orientation_error {
        outln!("orientation error: {o:.6e} rad");
    }
    outln!(
        "reached: {} (status: {}, iterations: {})",
        if s.reached { "yes" } else { "no" },
        s.status.as_str(),
        s.iterations
    );
    print_limits(s);
}

/// What an answer says of the limits (joints numbered from 0).
fn print_limits(s: &IkSolution<B>) {
    outln!(
        "within limits: {} (limits {}{})",
        if s.within_limits { "yes" } else { "no" },
        s.limits.as_str(),
        if s.limit_violations.is_empty() {
            String::new()
        } else {
            format!("; joints outside, from 0: {:?}", s.limit_violations)
        }
    );
    if !s.clamped.is_empty() {
        outln!("clamped to limits: joints (from 0) {:?}", s.clamped);
    }
}

/// A general method (`Method::ALL`) on any chain from `q0`, through the library's one IK
/// interface: with `--limits` the QP keeps them inside the solve, Newton and DLS clamp after
/// it (as the thesis clamps).
fn numerical(
    chain: &screwkin::chain::Chain<B>,
    method: IkMethod,
    task: &Task<B>,
    q0: &[f64],
    limits: Limits,
) -> Result<IkSolution<B>, CliError> {
    let general = method.general().ok_or_else(|| {
        CliError(format!(
            "internal error: {method:?} is not a numerical method"
        ))
    })?;
    let options = IkOptions {
        limits,
        ..IkOptions::default()
    };
    Ok(general.solve(chain, task, q0, &options)?)
}

fn solve(
    chain: &screwkin::chain::Chain<B>,
    method: IkMethod,
    t: [f64; 3],
    limits: Limits,
) -> Result<IkSolution<B>, CliError> {
    let options = FixPointOptions::default();
    Ok(match method {
        IkMethod::Leg(LegMethod::Pk1) => {
            thesis_ik::pk1_single_joint(chain, leg::HIP_ROLL, t, limits)?
        }
        IkMethod::Leg(LegMethod::Lateral) => thesis_ik::lateral(chain, t, limits)?,
        IkMethod::Leg(LegMethod::Sagittal2) => thesis_ik::sagittal_two_joint(chain, t, limits)?,
        IkMethod::Leg(LegMethod::Sagittal2Fixpoint) => {
            thesis_ik::sagittal_two_joint_fixpoint(chain, t, options, limits)?
        }
        IkMethod::Leg(LegMethod::Sagittal3Fixpoint) => {
            thesis_ik::sagittal_three_joint_fixpoint(chain, t, options, limits)?
        }
        IkMethod::General(_) => {
            let task = Task {
                position: B::vec3(t[0], t[1], t[2]),
                orientation: Some((chain.home().rotation().clone(), 1.0)),
                tolerance: None,
            };
            numerical(chain, method, &task, &vec![0.0; chain.dof()], limits)?
        }
        IkMethod::Closed(c) => {
            return Err(CliError(format!(
            "--method {}: a robot family's closed form, for a URDF chain of that shape (--urdf)",
            c.name()
        )))
        }
        IkMethod::Leg(LegMethod::Closed) => closed_form::sagittal_three_joint_ik(chain, t, limits)?,
        IkMethod::Leg(LegMethod::Full5) => {
            closed_form::full_leg_ik(chain, t, chain.home().rotation(), limits)?
        }
    })
}

fn ik(
    leg: &str,
    method: IkMethod,
    target: &str,
    limits: bool,
    sole_rpy_deg: Option<&str>,
    json: bool,
) -> Result<(), CliError> {
    let chain = leg_chain(leg)?;
    let t = point3("--target", target)?;
    let limits = limits_of(limits);
    if method != IkMethod::Leg(LegMethod::Full5) {
        if sole_rpy_deg.is_some() {
            return Err(CliError(
                "--sole-rpy-deg: applies to --method full5 only".into(),
            ));
        }
        let s = solve(&chain, method, t, limits)?;
        if json {
            emit(&solution_json(&s))?;
        } else {
            print_solution(&s);
        }
        return Ok(());
    }
    let rpy = match sole_rpy_deg {
        Some(text) => radians(
            "--sole-rpy-deg",
            &parse_numbers("--sole-rpy-deg", text, 3, "5,0,0")?,
        )?,
        None => vec![0.0; 3],
    };
    let r = |axis: [f64; 3], a: f64| screwkin::lie::SO3::<B>::from_axis_angle(axis, a);
    let sole = r([0.0, 0.0, 1.0], rpy[2])?
        .compose(&r([0.0, 1.0, 0.0], rpy[1])?)
        .compose(&r([1.0, 0.0, 0.0], rpy[0])?)
        .compose(chain.home().rotation());
    let answer = closed_form::full_leg_ik(&chain, t, &sole, limits)?;
    let every = closed_form::full_leg(&chain, t, &sole)?;
    let branches: Vec<Vec<f64>> = every
        .iter()
        .map(|(q, _)| q.iter().map(|a| a.to_degrees()).collect())
        .collect();
    if json {
        let mut v = solution_json(&answer);
        v["branches"] = serde_json::json!(branches);
        let exact: Vec<bool> = every.iter().map(|(_, e)| *e).collect();
        v["branches_exact"] = serde_json::json!(exact);
        emit(&v)?;
    } else {
        print_solution(&answer);
        for (b, (_, exact)) in branches.iter().zip(&every) {
            let deg: Vec<String> = b.iter().map(|a| format!("{a:.4}")).collect();
            outln!(
                "branch: {} ({})",
                deg.join(", "),
                if *exact { "exact" } else { "least squares" }
            );
        }
    }
    Ok(())
}

fn step(leg: &str, positions: &str, limits: bool, json: bool) -> Result<(), CliError> {
    let chain = leg_chain(leg)?;
    let targets = positions
        .split(';')
        .filter(|p| !p.trim().is_empty())
        .map(|p| point3("--positions", p))
        .collect::<Result<Vec<_>, _>>()?;
    if targets.is_empty() {
        return Err(CliError(
            "--positions: no position given; give x,y,z;x,y,z;... in cm".into(),
        ));
    }
    let steps = thesis_ik::step_sequence(
        &chain,
        &targets,
        FixPointOptions::default(),
        limits_of(limits),
    )?;
    if json {
        let array: Vec<serde_json::Value> = steps
            .iter()
            .map(|s| {
                let mut v = solution_json(&s.solution);
                let points: Vec<[f64; 3]> = s.state.axis_points.iter().map(B::to_array3).collect();
                v["axis_points"] = serde_json::json!(points);
                v
            })
            .collect();
        emit(&serde_json::Value::Array(array))?;
        return Ok(());
    }
    for (i, (s, t)) in steps.iter().zip(&targets).enumerate() {
        outln!(
            "position {} {:?}: increments from the previous state",
            i + 1,
            t
        );
        print_solution(&s.solution);
    }
    Ok(())
}

/// The options of `screwkin plot`.
#[derive(clap::Args, Debug)]
struct PlotArgs {
    /// Which leg: right or left.
    #[arg(long, default_value = "right")]
    leg: String,
    /// Five comma-separated joint angles in degrees.
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["method", "target"])]
    angles_deg: Option<String>,
    /// An IK method (as for `screwkin ik`).
    #[arg(long, value_enum, requires = "target")]
    method: Option<IkMethod>,
    /// The IK target x,y,z in cm.
    #[arg(long, allow_hyphen_values = true, requires = "method")]
    target: Option<String>,
    /// Clamp the IK result to the motors' ranges.
    #[arg(long)]
    limits: bool,
    /// The file to write, .png or .svg.
    #[arg(long, default_value = "leg.png")]
    out: PathBuf,
}

fn plot(a: PlotArgs) -> Result<(), CliError> {
    let chain = leg_chain(&a.leg)?;
    let home = vec![0.0; chain.dof()];
    let (title, q, target) = match (&a.angles_deg, a.method, &a.target) {
        (Some(angles), None, None) => {
            let deg = parse_numbers("--angles-deg", angles, chain.dof(), "-90,0,0,0,45")?;
            (
                format!("{} leg at {:?} deg (initial: home)", a.leg, deg),
                radians("--angles-deg", &deg)?,
                None,
            )
        }
        (None, Some(method), Some(target)) => {
            let t = point3("--target", target)?;
            let s = solve(&chain, method, t, limits_of(a.limits))?;
            let name = format!("{method:?}").to_lowercase();
            (
                format!(
                    "{} leg, {name} to {:?} cm: error {:.2e} cm",
                    a.leg, t, s.position_error
                ),
                s.angles,
                Some(t),
            )
        }
        _ => {
            return Err(CliError(
                "give either --angles-deg a1,...,a5 or --method NAME --target x,y,z".into(),
            ))
        }
    };
    let mut scene = crate::figures::LegScene::from_configurations(&chain, &title, &home, &q)?;
    if let Some(t) = target {
        scene = scene.with_target(t);
    }
    crate::figures::write_leg_figure_to(&a.out, &scene)?;
    outln!("wrote {}", a.out.display());
    Ok(())
}

/// Runs the command line on `args` (the program name first, as `std::env::args_os`
/// gives them) and returns the process's exit code: 0 on success, 1 on an error of the
/// command (one line on stderr), 2 on a malformed invocation (one line on stderr).
pub fn run<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version
            out!("{e}");
            return 0;
        }
        Err(e)
            if matches!(
                e.kind(),
                clap::error::ErrorKind::MissingSubcommand
                    | clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) =>
        {
            errln!(
                "screwkin: a subcommand is required: fk, ik, step, walk, plot, ik-bench, ik-real-robots or reproduce (see `screwkin --help`)"
            );
            return 2;
        }
        Err(e) => {
            // clap's message, up to its usage block, on one line.
            let text = e.to_string();
            let message: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .filter(|l| !l.is_empty())
                .collect();
            let message = message.join(" ");
            let message = message.trim_start_matches("error: ");
            errln!("screwkin: {message} (see `screwkin --help`)");
            return 2;
        }
    };
    let result = match cli.command {
        Command::Reproduce { out, vectors } => {
            crate::reproduce::run(&out, vectors.as_deref()).map_err(CliError::from)
        }
        Command::Ik {
            leg,
            method,
            target,
            target_pose,
            target_xyz_rpy_deg,
            timeout_ms,
            tolerance,
            limits,
            sole_rpy_deg,
            urdf,
            json,
        } => match urdf_chain(&urdf) {
            Ok(Some(chain)) => {
                let goal = UrdfTarget {
                    position: target.as_deref(),
                    pose: target_pose.as_deref(),
                    xyz_rpy_deg: target_xyz_rpy_deg.as_deref(),
                    tolerance,
                    timeout_ms,
                };
                urdf_ik(&chain, method, &goal, limits, json)
            }
            Ok(None) => match target {
                Some(t) => ik(&leg, method, &t, limits, sole_rpy_deg.as_deref(), json),
                None => Err(CliError(
                    "--target: give the target foot position x,y,z in cm, e.g. --target 2.5,4,-16"
                        .into(),
                )),
            },
            Err(e) => Err(e),
        },
        Command::Walk(args) => walk(&args),
        Command::Step {
            leg,
            positions,
            limits,
            json,
        } => step(&leg, &positions, limits, json),
        Command::Fk {
            leg,
            angles_deg,
            urdf,
            json,
        } => match urdf_chain(&urdf) {
            Ok(Some(chain)) => urdf_fk(&chain, &angles_deg, json),
            Ok(None) => fk(&leg, &angles_deg, json),
            Err(e) => Err(e),
        },
        Command::Plot(args) => plot(args),
        Command::IkRealRobots {
            robots,
            work,
            samples,
            seed,
            timeout_ms,
            tolerance,
            targets_only,
            out,
        } => {
            let config = crate::ik_bench::BenchConfig {
                samples,
                seed,
                methods: crate::real_robots::general_methods(),
                timeout_ms,
                tolerance,
            };
            ik_real_robots(&robots, &work, &config, targets_only, out.as_deref())
        }
        Command::IkBench {
            urdf,
            base,
            tip,
            samples,
            seed,
            methods,
            timeout_ms,
            tolerance,
            out,
            peer,
        } => ik_bench(
            &urdf, &base, &tip, samples, seed, &methods, timeout_ms, tolerance, &out, &peer,
        ),
    };
    match result {
        Ok(()) => 0,
        Err(CliError(message)) => {
            errln!("screwkin: {message}");
            1
        }
    }
}

#[cfg(test)]
mod tests {
    /// clap's own consistency checks of the command-line definition (an option that
    /// conflicts with one that does not exist, a duplicate name, ...).
    #[test]
    fn the_command_line_definition_is_consistent() {
        use clap::CommandFactory;
        super::Cli::command().debug_assert();
    }
}

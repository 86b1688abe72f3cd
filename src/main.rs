//! The `screwkin` command line. `screwkin reproduce` regenerates every output under
//! `experiments/out/` from the library and the committed reference data.

use clap::{Parser, Subcommand};
use screwkin::backend::{Backend, Faer, Nalgebra};
use screwkin::experiments::peer_agreement::{se3_peer_agreement, to_csv};
use screwkin::experiments::ExperimentError;
use screwkin::robots::{robonova_leg, LEG_NAMES};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Screw-theory kinematics of the Robonova-I leg: reproduction of the 2013 thesis and
/// comparisons. Lengths in cm, angles in degrees on the command line.
#[derive(Parser, Debug)]
#[command(name = "screwkin", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Forward kinematics of a Robonova-I leg: the foot pose and the five joint-axis points
    /// (cm) for the given joint angles (degrees, hip roll to ankle roll).
    Fk {
        /// Which leg: right or left.
        #[arg(long, default_value = "right")]
        leg: String,
        /// Five comma-separated joint angles in degrees, joints 1 to 5
        /// (e.g. -90,0,0,0,45).
        #[arg(long, allow_hyphen_values = true)]
        angles_deg: String,
        /// Print one JSON object {"foot": 4x4 rows, "axis_points": 5 x [x, y, z]}.
        #[arg(long)]
        json: bool,
    },
    /// Regenerate every experiment output (today: the agreement of SE(3) exp, log, adjoint
    /// and Jacobians with Pinocchio, Modern Robotics and pytransform3d).
    Reproduce {
        /// Folder to write the outputs to.
        #[arg(long, default_value = "experiments/out")]
        out: PathBuf,
        /// The peers' reference vectors.
        #[arg(long, default_value = "proofs/reference/se3_vectors.json")]
        vectors: PathBuf,
    },
}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> ExperimentError + '_ {
    move |source| ExperimentError::Io {
        path: path.display().to_string(),
        source,
    }
}

fn reproduce(out: &Path, vectors: &Path) -> Result<(), ExperimentError> {
    let json = std::fs::read_to_string(vectors).map_err(io_error(vectors))?;
    let mut rows = se3_peer_agreement::<Nalgebra<f64>>(&json)?;
    rows.extend(se3_peer_agreement::<Faer<f64>>(&json)?);
    std::fs::create_dir_all(out).map_err(io_error(out))?;
    let path = out.join("se3_peer_agreement.csv");
    std::fs::write(&path, to_csv(&rows)).map_err(io_error(&path))?;
    let worst = rows.iter().map(|r| r.max_abs_diff).fold(0.0f64, f64::max);
    println!(
        "wrote {} ({} comparisons, worst difference {worst:.1e})",
        path.display(),
        rows.len()
    );
    Ok(())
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

fn fk(leg: &str, angles_deg: &str, json: bool) -> Result<(), CliError> {
    let chain = robonova_leg::<Nalgebra<f64>>(leg).map_err(|_| {
        CliError(format!(
            "--leg: unknown leg `{leg}`; valid: {}",
            LEG_NAMES.join(", ")
        ))
    })?;
    let deg = parse_numbers("--angles-deg", angles_deg, chain.dof(), "-90,0,0,0,45")?;
    let q: Vec<f64> = deg.iter().map(|d| d.to_radians()).collect();
    if let Err(e) = chain.check_limits(&q) {
        eprintln!("warning: {e}");
    }
    let state = chain.state(&q)?;
    let foot = state.end_effector.rows();
    let points: Vec<[f64; 3]> = state.axis_points.iter().map(Nalgebra::<f64>::to_array3).collect();
    if json {
        let value = serde_json::json!({ "foot": foot, "axis_points": points });
        println!("{value}");
        return Ok(());
    }
    println!("{leg} leg, angles (deg) {deg:?}");
    println!("foot pose g(theta) (cm):");
    for r in foot {
        println!(
            "  [{:>10.4} {:>10.4} {:>10.4} {:>10.4}]",
            r[0], r[1], r[2], r[3]
        );
    }
    println!("joint axis points (cm):");
    for (j, p) in chain.joints().iter().zip(&points) {
        println!(
            "  {:<12} ({:>9.4}, {:>9.4}, {:>9.4})",
            j.name, p[0], p[1], p[2]
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version
            print!("{e}");
            return ExitCode::SUCCESS;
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
            eprintln!("screwkin: {message} (see `screwkin --help`)");
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Reproduce { out, vectors } => reproduce(&out, &vectors).map_err(CliError::from),
        Command::Fk {
            leg,
            angles_deg,
            json,
        } => fk(&leg, &angles_deg, json),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError(message)) => {
            eprintln!("screwkin: {message}");
            ExitCode::FAILURE
        }
    }
}

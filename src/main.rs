//! The `screwkin` command line. `screwkin reproduce` regenerates every output under
//! `experiments/out/` from the library and the committed reference data.

use clap::{Parser, Subcommand};
use screwkin::backend::{Faer, Nalgebra};
use screwkin::experiments::peer_agreement::{se3_peer_agreement, to_csv};
use screwkin::experiments::ExperimentError;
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

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            eprintln!(
                "{} (see `screwkin --help`)",
                first.trim_start_matches("error: ")
            );
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Reproduce { out, vectors } => reproduce(&out, &vectors),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("screwkin: {e}");
            ExitCode::FAILURE
        }
    }
}

//! `screwkin reproduce`: every experiment output, from the library and the committed
//! reference data, which is compiled in (so that it runs from any folder).

use crate::ik_comparison as cmp;
use crate::peer_agreement::{se3_peer_agreement, to_csv};
use crate::thesis_data::REFERENCE_JSON;
use crate::{figures, scenes, thesis_tables, ExperimentError};
use screwkin::backend::{Faer, Nalgebra};
use std::path::Path;

/// The peers' reference vectors (`proofs/reference/se3_vectors.json`), as committed.
pub const SE3_VECTORS_JSON: &str = include_str!("../../proofs/reference/se3_vectors.json");

pub(crate) fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> ExperimentError + '_ {
    move |source| ExperimentError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Writes every output of `screwkin reproduce` to `out`, reading the peers' reference
/// vectors from `vectors` or, by default, from the committed copy compiled in.
pub fn run(out: &Path, vectors: Option<&Path>) -> Result<(), ExperimentError> {
    let json = match vectors {
        Some(path) => std::fs::read_to_string(path).map_err(io_error(path))?,
        None => SE3_VECTORS_JSON.to_string(),
    };
    let mut rows = se3_peer_agreement::<Nalgebra<f64>>(&json)?;
    rows.extend(se3_peer_agreement::<Faer<f64>>(&json)?);
    std::fs::create_dir_all(out).map_err(io_error(out))?;
    let path = out.join("se3_peer_agreement.csv");
    std::fs::write(&path, to_csv(&rows)).map_err(io_error(&path))?;
    let rep = thesis_tables::reproduce(REFERENCE_JSON)?;
    let csv = out.join("thesis_tables.csv");
    std::fs::write(&csv, thesis_tables::to_csv(&rep.rows)).map_err(io_error(&csv))?;
    let md = out.join("thesis_tables.md");
    std::fs::write(&md, thesis_tables::to_markdown(&rep)).map_err(io_error(&md))?;
    let model = out.join("thesis_recursion_model.csv");
    std::fs::write(
        &model,
        thesis_tables::recursion_model_csv(&rep.rules, rep.adopted),
    )
    .map_err(io_error(&model))?;
    let (reproduced, by_cause, not) = thesis_tables::counts(&rep.rows);
    outln!(
        "wrote {} ({reproduced} of {} printed quantities reproduced, {} explained, {not} not explained), {} and {}",
        csv.display(),
        rep.rows.len(),
        by_cause.values().sum::<usize>(),
        md.display(),
        model.display()
    );
    let mut targets = cmp::grid(1.0);
    let grid_len = targets.len();
    targets.extend(cmp::random_targets(200, 2013));
    let trials = cmp::run(&targets)?;
    let (summary, times) = cmp::summary(&trials);
    let conv = cmp::convergence(&targets[..grid_len])?;
    for (name, text) in [
        ("ik_comparison.csv", summary.clone()),
        ("ik_comparison_times.csv", times.clone()),
        ("fixpoint_convergence.csv", cmp::convergence_csv(&conv)),
        ("ik_comparison.md", cmp::markdown(&summary, &conv)),
    ] {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(io_error(&path))?;
    }
    outln!(
        "wrote {} ({} targets x {} methods)",
        out.join("ik_comparison.csv").display(),
        targets.len(),
        cmp::methods().len()
    );
    let walk = crate::walk_table::default_walk()?;
    let walk_csv = out.join("biped_walk.csv");
    std::fs::write(&walk_csv, crate::walk_table::to_csv(&walk)).map_err(io_error(&walk_csv))?;
    outln!(
        "wrote {} ({} frames of both legs walking, every one within the limits and on its path)",
        walk_csv.display(),
        walk.len()
    );
    let mut figures = figures::write_all(&out.join("figures"), &scenes::all()?)?;
    figures.extend(figures::write_workspace_figures(
        &out.join("figures"),
        &trials[..grid_len * cmp::methods().len()],
        1.0,
    )?);
    outln!(
        "wrote {} figures to {}",
        figures.len(),
        out.join("figures").display()
    );
    let worst = rows.iter().map(|r| r.max_abs_diff).fold(0.0f64, f64::max);
    outln!(
        "wrote {} ({} comparisons, worst difference {worst:.1e})",
        path.display(),
        rows.len()
    );
    Ok(())
}

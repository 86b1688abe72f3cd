//! The comparison experiment on a coarse grid: the QP with limits never leaves them, every
//! method returns within its cap, the methods that should succeed do where the closed form
//! says the target is reachable inside the limits, and the workspace figures render.

use screwkin_experiments::figures::write_workspace_figures;
use screwkin_experiments::ik_comparison::{
    convergence, grid, methods, random_targets, run, summary, SUCCESS_CM,
};

#[test]
fn the_comparison_on_a_coarse_grid() {
    let mut targets = grid(4.0);
    let n_grid = targets.len();
    targets.extend(random_targets(20, 7));
    let trials = run(&targets).unwrap();
    assert_eq!(trials.len(), targets.len() * methods().len());
    for t in &trials {
        assert!(t.position_error.is_finite());
        // Each method within its own cap: the fix-point's default, the iterative methods' 200.
        let cap = if t.method == "fixpoint" {
            screwkin::robonova::thesis_ik::FixPointOptions::<f64>::default().max_iterations
        } else {
            200
        };
        assert!(t.iterations <= cap, "{} used {}", t.method, t.iterations);
        // A status that claims success has reached the target (forward kinematics).
        assert!(!t.status.claims_success() || t.reached, "{t:?}");
        if t.method == "qp-limits" {
            assert!(
                !t.violates_limits,
                "the QP with limits left them at {:?}",
                t.target
            );
        }
    }
    // Closed form, Newton, DLS and the free QP reach every reachable target.
    for m in ["closed", "newton", "dls", "qp"] {
        for t in trials.iter().filter(|t| t.method == m && t.reachable) {
            assert!(
                t.position_error < SUCCESS_CM,
                "{m} at {:?}: {}",
                t.target,
                t.position_error
            );
        }
    }
    let (csv, times) = summary(&trials);
    assert_eq!(csv.lines().count(), methods().len() + 1);
    assert_eq!(times.lines().count(), methods().len() + 1);
    let conv = convergence(&targets[..n_grid]).unwrap();
    assert!(conv.iter().all(|c| !c.oscillates || !c.reachable));
    let dir = tempfile::tempdir().unwrap();
    let files =
        write_workspace_figures(dir.path(), &trials[..n_grid * methods().len()], 4.0).unwrap();
    assert_eq!(files.len(), 2 * methods().len());
    for f in files {
        let img = image::open(&f).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), screwkin_experiments::figures::FRAME_SIZE);
    }
}

/// No committed output holds NaN, infinity or null (issue: "no output, JSON or CSV, ever
/// holds null, NaN or infinity").
#[test]
fn no_committed_output_holds_a_non_number() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("out");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext != "csv" && ext != "md" {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        // Every line of a CSV; the table rows of a Markdown file (its prose may name NaN).
        for (i, line) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| ext == "csv" || l.starts_with('|'))
        {
            for field in line.split([',', '|', ' ', '[', ']']) {
                let f = field.trim().to_ascii_lowercase();
                assert!(
                    !["nan", "inf", "-inf", "infinity", "null"].contains(&f.as_str()),
                    "{}:{}: {line}",
                    path.display(),
                    i + 1
                );
            }
        }
        checked += 1;
    }
    assert!(checked >= 6, "{checked} files checked");
}

//! The time of each experiment the thesis timed, by criterion, written beside the thesis's
//! MATLAB times to `experiments/out/timings.csv` (run: `cargo bench --bench thesis_timings`).
//!
//! The MATLAB times are whole multiples of 1/64 s = 15.625 ms (0.0156 = 1, 0.0313 = 2,
//! 0.1406 = 9, 0.25 = 16, 0.2344 = 15 and 0.8906 = 57 ticks, each to the four printed
//! decimals): the ticks of the Windows clock that MATLAB's `tic`/`toc` or `cputime` read
//! then. They cannot resolve anything shorter than one tick, and each is uncertain by a
//! tick; the file records the tick count beside each time.

use criterion::Criterion;
use screwkin::lie::SE3;
use screwkin::prelude::*;
use screwkin::robonova::model::{leg, robonova_right_leg};
use screwkin::robonova::thesis_ik::*;
use screwkin_experiments::floors::walk_libm_calls;
use screwkin_experiments::thesis_data::thesis;
use std::hint::black_box;
use std::time::Duration;

type B = Nalgebra<f64>;

/// (experiment, what is timed); the MATLAB times and the inputs come from
/// `experiments/thesis_reference.json` (`screwkin_experiments::thesis_data`).
const EXPERIMENTS: [(&str, &str); 7] = [
    ("4.1.1", "PK1 on the hip roll"),
    ("4.1.3", "PK1 inside POE"),
    ("4.2.1", "lateral with limits"),
    ("4.2.3", "sagittal two joints"),
    ("4.2.5", "sagittal recursive fix-point"),
    ("4.3", "three joints by the fix-point"),
    ("5", "the walk of eight positions"),
];

fn run(c: &mut Criterion) {
    let leg = robonova_right_leg::<B>();
    let o = FixPointOptions::default();
    let d = thesis().unwrap();
    let t = |s: &str| d.target(s).unwrap();
    let walk = d.walk.clone();
    let desired = SE3::<B>::from_translation(t("4.1.3")).unwrap();
    let mut g = |id: &str, f: &mut dyn FnMut()| {
        c.benchmark_group(format!("thesis {id}"))
            .bench_function("screwkin", |b| b.iter(&mut *f));
    };
    g("4.1.1", &mut || {
        black_box(
            pk1_single_joint(&leg, leg::HIP_ROLL, black_box(t("4.1.1")), Limits::Ignore).unwrap(),
        );
    });
    g("4.1.3", &mut || {
        black_box(pk1_in_poe(&leg, leg::HIP_ROLL, black_box(&desired), Limits::Ignore).unwrap());
    });
    g("4.2.1", &mut || {
        black_box(lateral(&leg, black_box(t("4.2.1")), Limits::Respect).unwrap());
    });
    g("4.2.3", &mut || {
        black_box(sagittal_two_joint(&leg, black_box(t("4.2.3")), Limits::Ignore).unwrap());
    });
    g("4.2.5", &mut || {
        black_box(
            sagittal_two_joint_fixpoint(&leg, black_box(t("4.2.5")), o, Limits::Ignore).unwrap(),
        );
    });
    g("4.3", &mut || {
        black_box(
            sagittal_three_joint_fixpoint(&leg, black_box(t("4.3")), o, Limits::Ignore).unwrap(),
        );
    });
    g("5", &mut || {
        black_box(step_sequence(&leg, black_box(&walk), o, Limits::Ignore).unwrap());
    });
    // Beyond the thesis: the same eight positions by the closed form, each from the home
    // pose (the same absolute angles as the walk's, experiments/tests/walk_closed_form.rs),
    // each judged by forward kinematics. benches/performance.py reports it beside the walk.
    c.benchmark_group("thesis 5")
        .bench_function("closed-form", |b| {
            b.iter(|| {
                for &h in black_box(&walk) {
                    black_box(
                        screwkin::robonova::closed_form::sagittal_three_joint_ik(
                            &leg,
                            h,
                            Limits::Ignore,
                        )
                        .unwrap(),
                    );
                }
            })
        });
    // A floor under the walk's time: the calls to libm's sin_cos, atan2, acos and asin that
    // the thesis's method makes over the eight positions (recorded by running it on the
    // counting scalar, `screwkin_experiments::flops::trace`), made again alone. An
    // implementation of the method that makes the same glibc calls on the same arguments
    // cannot take less on this machine.
    let calls = walk_libm_calls(&walk);
    c.benchmark_group("thesis 5")
        .bench_function("libm-calls-alone", |b| b.iter(|| calls.replay()));
}

fn median_seconds(root: &std::path::Path, id: &str) -> Option<f64> {
    let path = root
        .join(format!("thesis {id}"))
        .join("screwkin/new/estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    Some(v["median"]["point_estimate"].as_f64()? * 1e-9)
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30)
        .configure_from_args();
    run(&mut c);
    c.final_summary();
    let manifest = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| manifest.join("../target"));
    let root = target.join("criterion");
    let tick = 1.0 / 64.0;
    let mut csv = String::from("experiment,what,matlab_s,matlab_ticks_of_1_64_s,screwkin_median_s,ratio_matlab_over_screwkin\n");
    let d = thesis().unwrap();
    for (id, what) in EXPERIMENTS {
        let matlab = d.matlab_time_s(id).unwrap();
        let Some(ours) = median_seconds(&root, id) else {
            eprintln!("no criterion estimate for {id} (run the whole bench to write timings.csv)");
            return;
        };
        csv.push_str(&format!(
            "{id},{what},{matlab},{:.2},{ours:.3e},{:.3e}\n",
            matlab / tick,
            matlab / ours
        ));
    }
    let out = manifest.join("out/timings.csv");
    match std::fs::write(&out, csv) {
        Ok(()) => println!("wrote {}", out.display()),
        Err(e) => eprintln!("{}: {e}", out.display()),
    }
}

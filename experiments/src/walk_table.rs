//! The walking cycle of both legs (beyond the thesis; `screwkin::robonova::gait`) as the command line
//! prints it (JSON) and as `screwkin reproduce` writes it (`biped_walk.csv`), from the
//! library's default gait.

use screwkin::backend::{FieldBackend, Nalgebra};
use screwkin::robonova::gait::{walk, GaitParameters, WalkFrame};
use screwkin::robonova::model::{Biped, LEG_JOINT_NAMES};

type B = Nalgebra<f64>;

/// The largest distance from the planned path (cm) that a frame may have and still count as
/// on it, in the CSV's `on_path` column.
pub const ON_PATH_CM: f64 = 1e-6;

/// The frames as the JSON array of `screwkin walk --json`: `{"t", "support", "angles_deg",
/// "right_foot", "left_foot", "waist"}`, poses as 4x4 rows in the world frame (cm).
pub fn frames_json(frames: &[WalkFrame<B>]) -> serde_json::Value {
    serde_json::Value::Array(
        frames
            .iter()
            .map(|f| {
                serde_json::json!({
                    "t": f.planned.t_s,
                    "support": f.planned.support.as_str(),
                    "angles_deg": f.angles.iter().map(|a| a.to_degrees()).collect::<Vec<_>>(),
                    "right_foot": f.right_foot.rows(),
                    "left_foot": f.left_foot.rows(),
                    "waist": f.waist.rows(),
                })
            })
            .collect(),
    )
}

/// The default walk of the Robonova's two legs.
pub fn default_walk() -> Result<Vec<WalkFrame<B>>, screwkin::Error> {
    walk(&Biped::<B>::robonova(), &GaitParameters::default())
}

/// A number with six decimals, never `-0.000000`.
fn fixed6(x: f64) -> String {
    let s = format!("{x:.6}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// The frames as CSV: frame, t_s, support, the ten joint angles in degrees, the waist and
/// both feet's positions (cm, world frame, from forward kinematics), and whether the frame
/// is on its planned path (within [`ON_PATH_CM`]).
pub fn to_csv(frames: &[WalkFrame<B>]) -> String {
    let mut header = vec!["frame".to_string(), "t_s".into(), "support".into()];
    for side in ["right", "left"] {
        for name in LEG_JOINT_NAMES {
            header.push(format!("{side}_{}_deg", name.replace(' ', "_")));
        }
    }
    for what in ["waist", "right_foot", "left_foot"] {
        for c in ["x", "y", "z"] {
            header.push(format!("{what}_{c}_cm"));
        }
    }
    header.push("on_path".into());
    let mut out = header.join(",") + "\n";
    for (n, f) in frames.iter().enumerate() {
        let mut row = vec![
            (n + 1).to_string(),
            fixed6(f.planned.t_s),
            f.planned.support.as_str().into(),
        ];
        row.extend(f.angles.iter().map(|a| fixed6(a.to_degrees())));
        for g in [&f.waist, &f.right_foot, &f.left_foot] {
            row.extend(B::to_array3(g.translation()).map(fixed6));
        }
        row.push((f.path_error_cm() <= ON_PATH_CM).to_string());
        out += &(row.join(",") + "\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_csv_has_a_row_per_frame_and_every_frame_on_its_path() {
        let frames = default_walk().unwrap();
        let csv = to_csv(&frames);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), frames.len() + 1);
        let columns = lines[0].split(',').count();
        assert_eq!(columns, 3 + 10 + 9 + 1);
        assert!(lines[1..]
            .iter()
            .all(|l| l.split(',').count() == columns && l.ends_with(",true")));
        assert!(!csv.contains("-0.000000") && !csv.contains("NaN"));
        assert_eq!(fixed6(-1e-9), "0.000000");
        assert_eq!(fixed6(-0.5), "-0.500000");
    }

    #[test]
    fn the_json_frames_have_the_documented_fields() {
        let frames = default_walk().unwrap();
        let v = frames_json(&frames[..2]);
        let f = &v[1];
        assert_eq!(f["support"], "left");
        assert_eq!(f["angles_deg"].as_array().unwrap().len(), 10);
        for pose in ["right_foot", "left_foot", "waist"] {
            assert_eq!(f[pose].as_array().unwrap().len(), 4);
        }
        assert!(f["t"].as_f64().unwrap() > 0.0);
    }
}

//! The walk's eight positions (thesis section 5, eq. \[105\]) by the closed form, against the
//! thesis's method: `step_sequence` solves each position by the three-joint fix-point from
//! the state the previous one left; `sagittal_three_joint_ik` solves each from the home pose.
//! With the sole kept level (the virtual ankle) the two are the same problem, so their
//! absolute angles must agree (to 1e-9 rad: the largest gap measured was about 1e-12 rad; the
//! other branch is tenths of a radian away), and each must reach its position
//! by forward kinematics. The performance report times the second beside the first
//! (`benches/performance.py`).

use screwkin::prelude::*;
use screwkin::robonova::closed_form::sagittal_three_joint_ik;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{step_sequence, FixPointOptions};
use screwkin_experiments::thesis_data::thesis;

type B = Nalgebra<f64>;

#[test]
fn the_closed_form_gives_the_walks_absolute_angles() {
    let leg = robonova_right_leg::<B>();
    let walk = &thesis().unwrap().walk;
    let steps = step_sequence(&leg, walk, FixPointOptions::default(), Limits::Ignore).unwrap();
    assert_eq!(steps.len(), walk.len());
    for (k, (step, &h)) in steps.iter().zip(walk).enumerate() {
        let closed = sagittal_three_joint_ik(&leg, h, Limits::Ignore).unwrap();
        // Reached (position and sole orientation, by forward kinematics of the returned
        // angles), and the position checked here once more.
        assert!(closed.reached, "h{}: the closed form misses", k + 1);
        assert!(step.solution.reached, "h{}: the walk misses", k + 1);
        let foot = leg.fk_space(&closed.angles).unwrap();
        let error = (foot.translation() - nalgebra::Vector3::from(h)).norm();
        assert!(
            error < 1e-9,
            "h{}: FK of the closed form is {error} cm away",
            k + 1
        );
        assert_eq!(closed.angles.len(), step.absolute_angles.len());
        assert!(closed.angles.iter().all(|a| a.is_finite()));
        let largest_gap = closed
            .angles
            .iter()
            .zip(&step.absolute_angles)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            largest_gap < 1e-9,
            "h{}: closed form {:?} against the walk's {:?} (rad)",
            k + 1,
            closed.angles,
            step.absolute_angles
        );
    }
}

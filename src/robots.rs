//! Robot models. The Robonova-I legs, exactly as the thesis gives them (eqs. \[13\], \[14\],
//! \[18\]): centimetres, the frame at the waist centre with x lateral (towards the right
//! leg), y forward, z up.

use crate::backend::Backend;
use crate::chain::{Chain, Joint};
use crate::error::{Error, Result};
use crate::lie::SE3;

/// The Robonova leg's joints by index (0-based), hip to foot.
pub mod leg {
    /// Joint 1, hip roll (axis y).
    pub const HIP_ROLL: usize = 0;
    /// Joint 2, hip pitch (axis x).
    pub const HIP_PITCH: usize = 1;
    /// Joint 3, knee (axis x).
    pub const KNEE: usize = 2;
    /// Joint 4, ankle pitch (axis x).
    pub const ANKLE_PITCH: usize = 3;
    /// Joint 5, ankle roll (axis y).
    pub const ANKLE_ROLL: usize = 4;
}

/// The names of the five leg joints, hip to foot.
pub const LEG_JOINT_NAMES: [&str; 5] =
    ["hip roll", "hip pitch", "knee", "ankle pitch", "ankle roll"];

/// The legs known by name.
pub const LEG_NAMES: [&str; 2] = ["right", "left"];

/// One row of the thesis's leg table: axis, point on the axis (cm), limits (degrees).
struct LegJoint {
    axis: [f64; 3],
    point: [f64; 3],
    limits_deg: (f64, f64),
}

/// The right leg (thesis eqs. \[14\] and \[18\]; axes 4 and 5 from the thesis's figures and
/// code, as summarised in THESIS-NOTES).
const RIGHT_LEG: [LegJoint; 5] = [
    LegJoint {
        axis: [0.0, 1.0, 0.0],
        point: [2.5, 0.0, 0.0],
        limits_deg: (-90.0, 20.0),
    },
    LegJoint {
        axis: [1.0, 0.0, 0.0],
        point: [2.5, 0.0, -4.0],
        limits_deg: (-90.0, 90.0),
    },
    LegJoint {
        axis: [1.0, 0.0, 0.0],
        point: [2.5, 2.9, -10.0],
        limits_deg: (-100.0, 30.0),
    },
    LegJoint {
        axis: [1.0, 0.0, 0.0],
        point: [2.5, 0.0, -15.0],
        limits_deg: (-60.0, 110.0),
    },
    LegJoint {
        axis: [0.0, 1.0, 0.0],
        point: [2.5, 0.0, -19.0],
        limits_deg: (-15.0, 45.0),
    },
];

/// The foot's home pose `g(0)`: identity rotation at (2.5, 0, -19) cm (thesis eq. \[13\]).
pub const RIGHT_FOOT_HOME_CM: [f64; 3] = [2.5, 0.0, -19.0];

fn lit<B: Backend>(a: [f64; 3]) -> [B::Scalar; 3] {
    a.map(<B::Scalar as crate::backend::Real>::lit)
}

/// The Robonova-I right leg: five revolute joints, lengths in cm, limits converted from the
/// thesis's degrees to radians.
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robots::robonova_right_leg::<Nalgebra<f64>>();
/// let foot = leg.fk_space(&[0.0; 5]).unwrap();
/// assert_eq!(foot.translation(), &nalgebra::Vector3::new(2.5, 0.0, -19.0));
/// ```
pub fn robonova_right_leg<B: Backend>() -> Chain<B> {
    use crate::backend::Real;
    let joints = RIGHT_LEG
        .iter()
        .zip(LEG_JOINT_NAMES)
        .map(|(j, name)| {
            let limits = (
                B::Scalar::lit(j.limits_deg.0.to_radians()),
                B::Scalar::lit(j.limits_deg.1.to_radians()),
            );
            Joint::revolute(name, lit::<B>(j.axis), lit::<B>(j.point), limits)
                .expect("the thesis's axes are unit vectors")
        })
        .collect();
    let home = SE3::from_translation(lit::<B>(RIGHT_FOOT_HOME_CM)).expect("finite home pose");
    Chain::new(joints, home).expect("the thesis's limits are ordered")
}

/// The Robonova-I left leg: the mirror image of the right leg in the sagittal plane
/// `x = 0` ([`Chain::mirrored_x`]). The thesis models only the right leg; this choice makes
/// equal joint values give mirror-symmetric poses (a roll of the left hip by `theta` mirrors
/// a roll of the right hip by `theta`), with the same limits.
pub fn robonova_left_leg<B: Backend>() -> Chain<B> {
    robonova_right_leg::<B>().mirrored_x()
}

/// A Robonova-I leg by name: `"right"` or `"left"`.
pub fn robonova_leg<B: Backend>(name: &str) -> Result<Chain<B>> {
    match name {
        "right" => Ok(robonova_right_leg()),
        "left" => Ok(robonova_left_leg()),
        other => Err(Error::UnknownName {
            what: "leg",
            name: other.to_string(),
            valid: LEG_NAMES.join(", "),
        }),
    }
}

//! The Robonova-I legs, exactly as the thesis gives them (eqs. \[13\], \[14\], \[18\]):
//! centimetres, the frame at the waist centre with x lateral (towards the right leg), y
//! forward, z up; both legs from the waist ([`Biped`]).
//!
//! ```
//! use screwkin::prelude::*;
//! use screwkin::robonova::model::{leg, robonova_leg, Side};
//! let right = robonova_leg::<NalgebraF64>(Side::Right);
//! assert_eq!(right.dof(), 5);
//! assert_eq!(right.joints()[leg::KNEE].name, "knee");
//! // The foot at home, 19 cm below the waist (thesis eq. [13]).
//! assert_eq!(right.home().translation().z, -19.0);
//! assert_eq!("left".parse::<Side>().unwrap(), Side::Left);
//! ```

use crate::backend::{Backend, Field, FieldBackend};
use crate::chain::{Chain, Joint, JointKind};
use crate::error::{Error, Result};
use crate::lie::SE3;

/// The Robonova leg's joints by index (0-based), hip to foot.
pub mod leg {
    /// Joint 0, hip roll (axis y; the thesis's joint 1).
    pub const HIP_ROLL: usize = 0;
    /// Joint 1, hip pitch (axis x; the thesis's joint 2).
    pub const HIP_PITCH: usize = 1;
    /// Joint 2, knee (axis x; the thesis's joint 3).
    pub const KNEE: usize = 2;
    /// Joint 3, ankle pitch (axis x; the thesis's joint 4).
    pub const ANKLE_PITCH: usize = 3;
    /// Joint 4, ankle roll (axis y; the thesis's joint 5).
    pub const ANKLE_ROLL: usize = 4;
}

/// The names of the five leg joints, hip to foot.
pub const LEG_JOINT_NAMES: [&str; 5] =
    ["hip roll", "hip pitch", "knee", "ankle pitch", "ankle roll"];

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

fn lit<B: FieldBackend>(a: [f64; 3]) -> [B::Scalar; 3] {
    a.map(<B::Scalar as Field>::lit)
}

/// The Robonova-I right leg: five revolute joints, lengths in cm, limits converted from the
/// thesis's degrees to radians.
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<Nalgebra<f64>>();
/// let foot = leg.fk_space(&[0.0; 5]).unwrap();
/// assert_eq!(foot.translation(), &nalgebra::Vector3::new(2.5, 0.0, -19.0));
/// ```
///
/// The thesis's constants are built without the input checks of [`Chain::new`] (they hold
/// for every ordered scalar, and `tests/chain.rs` checks that `Chain::new` accepts them in
/// `f64`), so that any [`Field`] scalar can hold the model: over the prime field of
/// `backend::exact::Modular`, where lengths have no magnitude and limits no order, the
/// geometry is still exact. The literals are converted by [`Field::lit`] (exactly, for an
/// exact scalar).
pub fn robonova_right_leg<B: FieldBackend>() -> Chain<B> {
    let joints = RIGHT_LEG
        .iter()
        .zip(LEG_JOINT_NAMES)
        .map(|(j, name)| {
            let (w, r) = (lit::<B>(j.axis), lit::<B>(j.point));
            let (w, r) = (B::vec3(w[0], w[1], w[2]), B::vec3(r[0], r[1], r[2]));
            // The revolute twist (-w x r, w), thesis eq. [15].
            let v = B::scale3(&B::cross(&w, &r), -B::Scalar::lit(1.0));
            Joint {
                name: name.to_string(),
                kind: JointKind::Revolute,
                twist: crate::lie::Twist { v, w },
                point: r,
                lower: B::Scalar::lit(j.limits_deg.0.to_radians()),
                upper: B::Scalar::lit(j.limits_deg.1.to_radians()),
            }
        })
        .collect();
    let home = SE3::from_parts(crate::lie::SO3::identity(), {
        let p = lit::<B>(RIGHT_FOOT_HOME_CM);
        B::vec3(p[0], p[1], p[2])
    });
    Chain::from_trusted_parts(joints, home)
}

/// The Robonova-I left leg: the mirror image of the right leg in the sagittal plane
/// `x = 0` ([`Chain::mirrored_x`]). The thesis models only the right leg; this choice makes
/// equal joint values give mirror-symmetric poses (a roll of the left hip by `theta` mirrors
/// a roll of the right hip by `theta`), with the same limits.
pub fn robonova_left_leg<B: FieldBackend>() -> Chain<B> {
    robonova_right_leg::<B>().mirrored_x()
}

/// A Robonova-I leg: the right leg of the thesis, or its mirror image.
pub fn robonova_leg<B: FieldBackend>(side: Side) -> Chain<B> {
    match side {
        Side::Right => robonova_right_leg(),
        Side::Left => robonova_left_leg(),
    }
}

/// A leg of a two-legged robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Side {
    /// The right leg (positive x in the waist frame).
    Right,
    /// The left leg (negative x).
    Left,
}

impl Side {
    /// `"right"` or `"left"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }

    /// The other leg.
    pub fn other(&self) -> Side {
        match self {
            Side::Right => Side::Left,
            Side::Left => Side::Right,
        }
    }

    /// Both sides, right first.
    pub const ALL: [Side; 2] = [Side::Right, Side::Left];
}

impl std::str::FromStr for Side {
    type Err = Error;
    /// `"right"` or `"left"`; any other name is [`Error::UnknownName`].
    fn from_str(s: &str) -> Result<Self> {
        Side::ALL
            .into_iter()
            .find(|side| side.as_str() == s)
            .ok_or_else(|| Error::UnknownName {
                what: "leg",
                name: s.to_string(),
                valid: "right, left".to_string(),
            })
    }
}

/// The distance between the two hip-roll axes, cm: twice the lateral offset `x = 2.5` cm of
/// the right hip's axis point `r_1` in thesis eq. \[14\] (the left leg is its mirror image).
pub const HIP_SPACING_CM: f64 = 2.0 * 2.5;

/// Both Robonova-I legs from the waist: the right leg of the thesis and its mirror image
/// (thesis eqs. \[13\], \[14\]; the hips [`HIP_SPACING_CM`] apart), all in the waist frame
/// (x towards the right leg, y forward, z up; cm). The joint values of the pair are the
/// right leg's five, then the left leg's five.
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::robonova::model::{Biped, Side};
/// let robot = Biped::<Nalgebra<f64>>::robonova();
/// // With the right foot as the base, the waist is 19 cm above it at home.
/// let waist = robot.waist_from_foot(Side::Right).unwrap().fk_space(&[0.0; 5]).unwrap();
/// assert_eq!(waist.translation(), &nalgebra::Vector3::new(-2.5, 0.0, 19.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Biped<B: Backend> {
    /// The right leg, waist to right foot.
    pub right: Chain<B>,
    /// The left leg, waist to left foot.
    pub left: Chain<B>,
}

impl<B: Backend> Biped<B> {
    /// The Robonova-I's two legs ([`robonova_right_leg`], [`robonova_left_leg`]).
    pub fn robonova() -> Self {
        Biped {
            right: robonova_right_leg(),
            left: robonova_left_leg(),
        }
    }

    /// One leg, waist to foot.
    pub fn leg(&self, side: Side) -> &Chain<B> {
        match side {
            Side::Right => &self.right,
            Side::Left => &self.left,
        }
    }

    /// Both feet's poses in the waist frame for the ten joint values (right leg's five, then
    /// the left's). Errors on a wrong count or a value outside the domain.
    pub fn feet(&self, q: &[B::Scalar]) -> Result<(SE3<B>, SE3<B>)> {
        let (n, m) = (self.right.dof(), self.left.dof());
        if q.len() != n + m {
            return Err(Error::WrongCount {
                what: "joint values (right leg, then left leg)",
                expected: n + m,
                got: q.len(),
            });
        }
        Ok((self.right.fk_space(&q[..n])?, self.left.fk_space(&q[n..])?))
    }

    /// The support leg re-rooted at its foot ([`Chain::reversed`]): base the support foot,
    /// tool the waist, joints from ankle roll back to hip roll. Its forward kinematics is the
    /// waist's pose in the support foot's frame.
    pub fn waist_from_foot(&self, support: Side) -> Result<Chain<B>> {
        self.leg(support).reversed()
    }

    /// The swing foot from the support foot: the support leg reversed, then the swing leg
    /// ([`Chain::then`]); ten joints, the support leg's five in reverse order (ankle roll to
    /// hip roll), then the swing leg's five (hip roll to ankle roll).
    pub fn swing_from_support(&self, support: Side) -> Result<Chain<B>> {
        self.waist_from_foot(support)?
            .then(self.leg(support.other()))
    }
}

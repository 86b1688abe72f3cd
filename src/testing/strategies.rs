//! proptest strategies for rotations, poses, twists and tangents, and the
//! [`TestableGroup`] trait that the law suite asks of a group.

use crate::backend::Field;
use crate::backend::{Backend, Real};
use crate::lie::coefficients::{EXP_SERIES_THRESHOLD, SERIES_THRESHOLD};
use crate::lie::coefficients::{LOG_ASIN_COS, LOG_SERIES_SIN_SQ};
use crate::lie::so3::LOG_SYMMETRIC_BRANCH_COS;
use crate::lie::{LieGroup, SO3Tangent, TangentVector, SE3, SO3};
use crate::twist::Twist;
use proptest::prelude::*;
use proptest::strategy::BoxedStrategy;

/// A group that the law suite can check: strategies for its elements and tangents.
pub trait TestableGroup: LieGroup + crate::lie::RandomGroup + 'static
where
    Self::Tangent: 'static,
{
    /// Random elements, covering the whole group (rotation angles up to `pi`).
    fn element_strategy() -> BoxedStrategy<Self>;
    /// Random tangents with rotation angle in `[0, max_angle)`.
    fn tangent_strategy(max_angle: f64) -> BoxedStrategy<Self::Tangent>;
    /// A tangent whose rotation angle is exactly `angle`, about the unit `direction`; groups
    /// with more coordinates fill them from `extra` (SE(3): the linear part).
    fn tangent_at_angle(angle: Self::Scalar, direction: [f64; 3], extra: [f64; 3])
        -> Self::Tangent;
    /// The angles at which the group's formulas switch branch.
    fn branch_thresholds() -> Vec<Self::Scalar>;
    /// How far the stored representation has drifted from the group (for matrix groups,
    /// `max |R^T R - I|` of the rotation block).
    fn representation_error(&self) -> Self::Scalar;
    /// The coordinates of a point.
    fn point_coords(p: &Self::Point) -> [Self::Scalar; 3];
    /// The point with these coordinates.
    fn point_from(c: [Self::Scalar; 3]) -> Self::Point;
}

/// Unit vectors, uniform on the sphere.
pub fn unit_vector() -> impl Strategy<Value = [f64; 3]> {
    (-1.0..=1.0f64, 0.0..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        [r * phi.cos(), r * phi.sin(), z]
    })
}

/// Rotations, uniform on SO(3) (Shoemake's method on three uniform samples).
pub fn rotation<B: Backend>() -> impl Strategy<Value = SO3<B>> {
    (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b, c)| {
        SO3::from_uniform_samples(B::Scalar::lit(a), B::Scalar::lit(b), B::Scalar::lit(c))
            .expect("samples in [0, 1)")
    })
}

/// Rigid motions: a uniform rotation and a translation uniform in `[-2, 2]^3`.
pub fn pose<B: Backend>() -> impl Strategy<Value = SE3<B>> {
    (rotation::<B>(), proptest::array::uniform3(-2.0..2.0f64)).prop_map(|(r, t)| {
        SE3::from_parts(
            r,
            B::vec3(
                B::Scalar::lit(t[0]),
                B::Scalar::lit(t[1]),
                B::Scalar::lit(t[2]),
            ),
        )
    })
}

/// Rotation vectors with angle uniform in `[0, max_angle)`.
pub fn rotation_vector<B: Backend>(max_angle: f64) -> impl Strategy<Value = SO3Tangent<B>> {
    (unit_vector(), 0.0..max_angle).prop_map(|(d, a)| {
        SO3Tangent::new(
            B::Scalar::lit(d[0] * a),
            B::Scalar::lit(d[1] * a),
            B::Scalar::lit(d[2] * a),
        )
    })
}

/// Twists with rotation angle `|w|` in `[0, max_angle)` and linear part in `[-2, 2]^3`.
pub fn twist<B: Backend>(max_angle: f64) -> impl Strategy<Value = Twist<B>> {
    (
        rotation_vector::<B>(max_angle),
        proptest::array::uniform3(-2.0..2.0f64),
    )
        .prop_map(|(w, v)| Twist {
            v: B::vec3(
                B::Scalar::lit(v[0]),
                B::Scalar::lit(v[1]),
                B::Scalar::lit(v[2]),
            ),
            w: w.0,
        })
}

/// Revolute-joint twists: a unit axis through a point of `[-20, 20]^3` (the Robonova model's
/// scale, in cm).
pub fn revolute_twist<B: Backend>() -> impl Strategy<Value = Twist<B>> {
    (unit_vector(), proptest::array::uniform3(-20.0..20.0f64)).prop_map(|(w, r)| {
        Twist::revolute(w.map(B::Scalar::lit), r.map(B::Scalar::lit))
            .expect("a unit vector from the sphere strategy is a valid axis")
    })
}

fn threshold_angles<T: Real>() -> Vec<T> {
    vec![
        T::lit(SERIES_THRESHOLD),
        // The exponential's coefficients' switch from their series.
        T::lit(EXP_SERIES_THRESHOLD),
        T::lit(LOG_SYMMETRIC_BRANCH_COS.acos()),
        // The logarithm's switches from its series to the axis and angle (where the SE(3)
        // logarithm changes formula too), and from asin to acos.
        T::lit(LOG_SERIES_SIN_SQ.sqrt().asin()),
        T::lit(LOG_ASIN_COS.acos()),
    ]
}

fn edge_or_random<G: TestableGroup>(random: BoxedStrategy<G>) -> BoxedStrategy<G> {
    let edges: Vec<G> = super::edge_angles::<G>()
        .into_iter()
        .map(|a| G::exp(&G::tangent_at_angle(a, [0.0, 0.6, 0.8], [0.3, -1.2, 0.7])))
        .collect();
    prop_oneof![
        9 => random,
        1 => proptest::sample::select(edges),
    ]
    .boxed()
}

impl<B: Backend> TestableGroup for SO3<B> {
    fn element_strategy() -> BoxedStrategy<Self> {
        edge_or_random(rotation::<B>().boxed())
    }
    fn tangent_strategy(max_angle: f64) -> BoxedStrategy<SO3Tangent<B>> {
        rotation_vector::<B>(max_angle).boxed()
    }
    fn tangent_at_angle(angle: B::Scalar, d: [f64; 3], _extra: [f64; 3]) -> SO3Tangent<B> {
        SO3Tangent::from_fn(|i| B::Scalar::lit(d[i]) * angle)
    }
    fn branch_thresholds() -> Vec<B::Scalar> {
        threshold_angles()
    }
    fn representation_error(&self) -> B::Scalar {
        self.orthonormality_error()
    }
    fn point_coords(p: &B::Vec3) -> [B::Scalar; 3] {
        B::to_array3(p)
    }
    fn point_from(c: [B::Scalar; 3]) -> B::Vec3 {
        B::vec3(c[0], c[1], c[2])
    }
}

impl<B: Backend> TestableGroup for SE3<B> {
    fn element_strategy() -> BoxedStrategy<Self> {
        edge_or_random(pose::<B>().boxed())
    }
    fn tangent_strategy(max_angle: f64) -> BoxedStrategy<Twist<B>> {
        twist::<B>(max_angle).boxed()
    }
    fn tangent_at_angle(angle: B::Scalar, d: [f64; 3], extra: [f64; 3]) -> Twist<B> {
        Twist::from_fn(|i| {
            if i < 3 {
                B::Scalar::lit(extra[i])
            } else {
                B::Scalar::lit(d[i - 3]) * angle
            }
        })
    }
    fn branch_thresholds() -> Vec<B::Scalar> {
        threshold_angles()
    }
    fn representation_error(&self) -> B::Scalar {
        self.rotation().orthonormality_error()
    }
    fn point_coords(p: &B::Vec3) -> [B::Scalar; 3] {
        B::to_array3(p)
    }
    fn point_from(c: [B::Scalar; 3]) -> B::Vec3 {
        B::vec3(c[0], c[1], c[2])
    }
}

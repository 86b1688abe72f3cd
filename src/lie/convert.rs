//! Conversions at the public boundary between screwkin's groups on the nalgebra backend and
//! nalgebra's own geometry types (`UnitQuaternion`, `Rotation3`, `Isometry3`).
//!
//! Values coming in are checked like every other input (a quaternion of non-unit norm, a
//! non-finite entry: a typed error).

use super::{SE3, SO3};
use crate::backend::Nalgebra;
use crate::error::Result;
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion};

macro_rules! impl_nalgebra_conversions {
    ($t:ty) => {
        impl SO3<Nalgebra<$t>> {
            /// This rotation as a nalgebra `Rotation3` (the same matrix).
            pub fn to_rotation3(&self) -> Rotation3<$t> {
                Rotation3::from_matrix_unchecked(*self.matrix())
            }

            /// This rotation as a nalgebra `UnitQuaternion`.
            pub fn to_unit_quaternion(&self) -> UnitQuaternion<$t> {
                UnitQuaternion::from_rotation_matrix(&self.to_rotation3())
            }

            /// The rotation of a nalgebra `Rotation3`, checked like [`SO3::from_matrix`].
            pub fn from_rotation3(r: &Rotation3<$t>) -> Result<Self> {
                let m = r.matrix();
                Self::from_matrix(std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])))
            }

            /// The rotation of a nalgebra `UnitQuaternion`, checked like
            /// [`SO3::from_quaternion_wxyz`].
            pub fn from_unit_quaternion(q: &UnitQuaternion<$t>) -> Result<Self> {
                Self::from_quaternion_wxyz([q.w, q.i, q.j, q.k])
            }
        }

        impl SE3<Nalgebra<$t>> {
            /// This motion as a nalgebra `Isometry3`.
            pub fn to_isometry3(&self) -> Isometry3<$t> {
                Isometry3::from_parts(
                    Translation3::from(*self.translation()),
                    self.rotation().to_unit_quaternion(),
                )
            }

            /// The motion of a nalgebra `Isometry3`, checked: finite, unit quaternion.
            pub fn from_isometry3(iso: &Isometry3<$t>) -> Result<Self> {
                let r = SO3::<Nalgebra<$t>>::from_unit_quaternion(&iso.rotation)?;
                let t = iso.translation.vector;
                Self::from_rotation_translation(r, [t.x, t.y, t.z])
            }
        }
    };
}

impl_nalgebra_conversions!(f64);
impl_nalgebra_conversions!(f32);

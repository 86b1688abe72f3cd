//! Serial chains by the product of exponentials: joints (revolute or prismatic twists with
//! names and limits), the home pose `g(0)`, forward kinematics in space and body form, the
//! spatial and body Jacobians, the positions of the joint axes, and joint-limit checks.
//!
//! Joint values are radians for revolute joints and the model's length unit for prismatic
//! ones, joints numbered from 0. Jacobians are lists of columns, one [`Twist`] per joint, in
//! the `[v; w]` order (Lynch & Park 2017, Sec. 5.1); [`Chain::space_jacobian_matrix`] gives
//! the same as a 6 x n matrix.
//!
//! ```
//! use screwkin::prelude::*;
//! // A revolute joint about z at the origin, then a prismatic one along x; the tool 1 m out.
//! let chain = ChainF64::new(
//!     vec![
//!         JointF64::revolute("turn", [0.0, 0.0, 1.0], [0.0; 3], (-3.0, 3.0)).unwrap(),
//!         JointF64::prismatic("slide", [1.0, 0.0, 0.0], [0.0; 3], (0.0, 0.5)).unwrap(),
//!     ],
//!     SE3F64::from_translation([1.0, 0.0, 0.0]).unwrap(),
//! )
//! .unwrap();
//! let q = [std::f64::consts::FRAC_PI_2, 0.25];
//! // Forward kinematics, g(q) = exp(xi_1 q_1) exp(xi_2 q_2) g(0) (Murray, Li & Sastry eq. 3.3).
//! let g = chain.fk_space(&q).unwrap();
//! assert!((g.translation() - nalgebra::Vector3::new(0.0, 1.25, 0.0)).norm() < 1e-15);
//! // The spatial Jacobian: the second column is the slide's axis turned by the first joint.
//! let j = chain.space_jacobian(&q).unwrap();
//! assert!((j[1].v - nalgebra::Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
//! assert_eq!(chain.space_jacobian_matrix(&q).unwrap().shape(), (6, 2));
//! // Joints by index, limits checked.
//! assert_eq!(chain.joints()[1].name, "slide");
//! assert_eq!(chain.limit_violations(&[0.0, 0.7]).unwrap(), vec![1]);
//! ```

use crate::backend::{Backend, Field, FieldBackend, Real};
use crate::error::{Error, Result};
use crate::lie::{SquareMatrix, SE3, SO3};
use crate::twist::{Twist, TwistExp};
use crate::validate::{check_angles, check_lengths};
use num_traits::{Float, One, Zero};

/// Revolute or prismatic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum JointKind {
    /// A rotation about an axis; its value is an angle in radians.
    Revolute,
    /// A translation along a direction; its value is a length.
    Prismatic,
}

/// One joint of a chain: its twist in the home configuration, a point on its axis (the
/// thesis's `r_i`), its name and its limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint<B: FieldBackend> {
    /// The joint's name, for example `"knee"`.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The twist `xi_i` in the home configuration (spatial frame).
    pub twist: Twist<B>,
    /// A point on the joint's axis in the home configuration.
    pub point: B::Vec3,
    /// The lower limit (radians, or length for a prismatic joint).
    pub lower: B::Scalar,
    /// The upper limit.
    pub upper: B::Scalar,
}

/// A joint on f64 with the nalgebra backend, the common case.
pub type JointF64 = Joint<crate::backend::NalgebraF64>;

/// A chain on f64 with the nalgebra backend, the common case.
pub type ChainF64 = Chain<crate::backend::NalgebraF64>;

/// Checks a joint's limits: finite and ordered (an unbounded joint takes
/// `±validate::MAX_ANGLE` or `±validate::MAX_LENGTH`, the library's domain).
fn check_limits_of<T: Real>(limits: (T, T)) -> Result<()> {
    let (lower, upper) = limits;
    if lower.is_finite() && upper.is_finite() && lower <= upper {
        return Ok(());
    }
    let bad = if !lower.is_finite() || lower > upper {
        lower
    } else {
        upper
    };
    Err(Error::OutOfRange {
        what: "a joint's limit (lower, upper)",
        value: bad.to_f64_lossless(),
        valid:
            "finite, with lower <= upper (an unbounded joint: +-validate::MAX_ANGLE or MAX_LENGTH)",
    })
}

impl<B: Backend> Joint<B> {
    /// A revolute joint about the unit `axis` through `point`, with limits in radians
    /// (checked: see [`Twist::revolute`]; limits finite and ordered, an unbounded joint
    /// `(-MAX_ANGLE, MAX_ANGLE)` of [`crate::validate`]).
    pub fn revolute(
        name: &str,
        axis: [B::Scalar; 3],
        point: [B::Scalar; 3],
        limits: (B::Scalar, B::Scalar),
    ) -> Result<Self> {
        check_limits_of(limits)?;
        Ok(Joint {
            name: name.to_string(),
            kind: JointKind::Revolute,
            twist: Twist::revolute(axis, point)?,
            point: B::vec3(point[0], point[1], point[2]),
            lower: limits.0,
            upper: limits.1,
        })
    }

    /// A prismatic joint along the unit `direction`, `point` a reference point on its line,
    /// with limits in length units (checked: finite and ordered).
    pub fn prismatic(
        name: &str,
        direction: [B::Scalar; 3],
        point: [B::Scalar; 3],
        limits: (B::Scalar, B::Scalar),
    ) -> Result<Self> {
        check_limits_of(limits)?;
        check_lengths("the point on the joint's line", &point)?;
        Ok(Joint {
            name: name.to_string(),
            kind: JointKind::Prismatic,
            twist: Twist::prismatic(direction)?,
            point: B::vec3(point[0], point[1], point[2]),
            lower: limits.0,
            upper: limits.1,
        })
    }
}

/// The configuration-dependent state the thesis tracks between steps ("Estado", eq.
/// \[104\]): where every joint's axis point is, and the end-effector (foot) pose.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainState<B: FieldBackend> {
    /// The axis points `r_i(theta)`, one per joint.
    pub axis_points: Vec<B::Vec3>,
    /// The end-effector pose `g(theta)`.
    pub end_effector: SE3<B>,
}

/// A serial chain `g(theta) = exp(xi_1^ theta_1) ... exp(xi_n^ theta_n) g(0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain<B: FieldBackend> {
    joints: Vec<Joint<B>>,
    home: SE3<B>,
    /// Each joint's exponential with its angle-independent parts computed once (from
    /// `joints`, by [`Chain::assemble`], the one place a chain is put together).
    exps: Vec<TwistExp<B>>,
    /// Whether the home rotation is the identity matrix exactly ([`Field::is_exactly_one`],
    /// [`Field::is_exactly_zero`]): then [`Chain::fk_space`]'s product with the home pose
    /// is [`SE3::compose_unrotated`]. From `home`, by [`Chain::assemble`].
    home_unrotated: bool,
}

/// Checks one joint's value: an angle for a revolute joint, a length for a prismatic one
/// ([`check_angles`], [`check_lengths`]).
fn check_joint_value<B: Backend>(joint: &Joint<B>, x: B::Scalar) -> Result<()> {
    match joint.kind {
        JointKind::Revolute => check_angles("a revolute joint's value", &[x]),
        JointKind::Prismatic => check_lengths("a prismatic joint's value", &[x]),
    }
}

impl<B: Backend> Chain<B> {
    /// The chain of these joints (base to tip) with the home pose `g(0)`; checked, whatever
    /// way the joints and the pose were built: each joint's twist and point finite and in the
    /// domain ([`crate::validate`]), a revolute joint's axis `w` of unit length, a prismatic
    /// joint's `w = 0` and `v` of unit length; limits finite with `lower <= upper`; the home
    /// pose a rotation (within [`crate::validate::default_tolerance`]) with a translation in
    /// the domain.
    pub fn new(joints: Vec<Joint<B>>, home: SE3<B>) -> Result<Self> {
        let tol = crate::validate::default_tolerance::<B::Scalar>();
        check_lengths("the home translation", &B::to_array3(home.translation()))?;
        check_lengths("the home rotation", home.rotation().rows().as_flattened())?;
        let deviation = home.rotation().orthonormality_error();
        if deviation.is_nan() || deviation > tol {
            return Err(Error::NotOrthonormal {
                deviation: home.rotation().orthonormality_error().to_f64_lossless(),
                tolerance: tol.to_f64_lossless(),
            });
        }
        for j in &joints {
            check_lengths("a joint's twist", &j.twist.to_vw_array())?;
            check_lengths("a joint's point", &B::to_array3(&j.point))?;
            let (nv, nw) = (B::norm(&j.twist.v), B::norm(&j.twist.w));
            let (what, unit) = match j.kind {
                JointKind::Revolute => ("a revolute joint's axis", nw),
                JointKind::Prismatic => ("a prismatic joint's direction", nv),
            };
            if unit <= B::Scalar::EPSILON {
                return Err(Error::ZeroAxis { what });
            }
            if (unit - B::Scalar::one()).abs() > tol {
                return Err(Error::NonUnitAxis {
                    what,
                    norm: unit.to_f64_lossless(),
                    tolerance: tol.to_f64_lossless(),
                });
            }
            if j.kind == JointKind::Prismatic && nw != B::Scalar::zero() {
                return Err(Error::OutOfRange {
                    what: "a prismatic joint's angular part |w|",
                    value: nw.to_f64_lossless(),
                    valid: "0 (a prismatic twist is (v, 0))",
                });
            }
        }
        for (i, j) in joints.iter().enumerate() {
            let ok = j.lower.is_finite() && j.upper.is_finite() && j.lower <= j.upper;
            if !ok {
                return Err(Error::InvalidLimits {
                    joint: i,
                    lower: j.lower.to_f64_lossless(),
                    upper: j.upper.to_f64_lossless(),
                });
            }
        }
        Ok(Chain::assemble(joints, home))
    }

    /// Checks that `q` has one finite value per joint.
    pub fn check_configuration(&self, q: &[B::Scalar]) -> Result<()> {
        if q.len() != self.dof() {
            return Err(Error::WrongCount {
                what: "joint values",
                expected: self.dof(),
                got: q.len(),
            });
        }
        for (j, x) in self.joints.iter().zip(q) {
            check_joint_value(j, *x)?;
        }
        Ok(())
    }

    /// The joints whose values lie outside their limits, as indices from 0.
    pub fn limit_violations(&self, q: &[B::Scalar]) -> Result<Vec<usize>> {
        self.check_configuration(q)?;
        Ok(self
            .joints
            .iter()
            .zip(q)
            .enumerate()
            .filter(|(_, (j, &x))| x < j.lower || x > j.upper)
            .map(|(i, _)| i)
            .collect())
    }

    /// Whether every value lies within its joint's limits: [`Chain::limit_violations`] is
    /// empty, answered without allocating.
    pub fn within_limits(&self, q: &[B::Scalar]) -> Result<bool> {
        self.check_configuration(q)?;
        Ok(self
            .joints
            .iter()
            .zip(q)
            .all(|(j, &x)| !(x < j.lower || x > j.upper)))
    }

    /// `Ok` when every value is within its joint's limits; otherwise the first joint outside
    /// them, named, with its limits (in degrees for a revolute joint).
    pub fn check_limits(&self, q: &[B::Scalar]) -> Result<()> {
        if let Some(&i) = self.limit_violations(q)?.first() {
            let j = &self.joints[i];
            let (unit, show): (&'static str, fn(f64) -> f64) = match j.kind {
                JointKind::Revolute => ("deg", f64::to_degrees),
                JointKind::Prismatic => ("length units", |x| x),
            };
            return Err(Error::JointLimit {
                joint: i,
                name: j.name.clone(),
                value: show(q[i].to_f64_lossless()),
                lower: show(j.lower.to_f64_lossless()),
                upper: show(j.upper.to_f64_lossless()),
                unit,
            });
        }
        Ok(())
    }

    /// The running products `P_i = exp(xi_1 theta_1) ... exp(xi_i theta_i)`, `P_0 = I`.
    fn prefix_products(&self, q: &[B::Scalar]) -> Vec<SE3<B>> {
        let mut out = Vec::with_capacity(self.dof() + 1);
        out.push(SE3::identity());
        for (e, &x) in self.exps.iter().zip(q) {
            let next = e.compose_after(&out[out.len() - 1], x);
            out.push(next);
        }
        out
    }

    /// Joint `j`'s motion `exp(xi_j^ theta)` (thesis eq. \[7\]), from the exponential the
    /// chain prepared for it: [`Twist::exp`] of the joint's twist up to rounding, in about
    /// half the operations (written out about a coordinate axis: a tenth). Errors as
    /// [`Chain::check_configuration`] does on the value (not a number, or beyond the
    /// domain), and [`Error::WrongCount`] when the chain has no joint `j`.
    pub fn joint_motion(&self, j: usize, theta: B::Scalar) -> Result<SE3<B>> {
        check_joint_value(self.joint(j)?, theta)?;
        Ok(self.exps[j].exp(theta))
    }

    /// Forward kinematics in space form, `g(theta) = prod exp(xi_i^ theta_i) g(0)` (thesis
    /// eq. \[12\]; Murray, Li & Sastry 1994, eq. 3.3; Lynch & Park 2017, eq. 4.14).
    pub fn fk_space(&self, q: &[B::Scalar]) -> Result<SE3<B>> {
        self.check_configuration(q)?;
        // Folded joint by joint from the first exponential (no product with the identity),
        // with no intermediate vector: no heap allocation on a backend whose vectors and
        // matrices are on the stack (all of this crate's). A joint at exactly 0 (and, for a
        // dual number, of derivative 0) is skipped: its exponential is the identity, and the
        // product with it would give back the same entries (up to the sign of a zero).
        // Each product with a joint's motion is `TwistExp::compose_after`, written out for a
        // coordinate axis; the product with a home pose of identity rotation (the Robonova
        // leg's) is `SE3::compose_unrotated`.
        let mut joints = self
            .exps
            .iter()
            .zip(q)
            .filter(|(_, x)| !x.is_exactly_zero());
        Ok(match joints.next() {
            Some((e, &x)) => {
                let product = joints.fold(e.exp(x), |acc, (e, &x)| e.compose_after(&acc, x));
                if self.home_unrotated {
                    product.compose_unrotated(&self.home)
                } else {
                    product.compose(&self.home)
                }
            }
            None => self.home.clone(),
        })
    }

    /// The body twists `B_i = Ad(g(0)⁻¹) xi_i` (Lynch & Park 2017, eq. 4.16).
    pub fn body_twists(&self) -> Vec<Twist<B>> {
        let ad = self.home.inverse().adjoint();
        self.joints.iter().map(|j| ad.apply(&j.twist)).collect()
    }

    /// Forward kinematics in body form, `g(theta) = g(0) prod exp(B_i^ theta_i)` (Lynch &
    /// Park 2017, eq. 4.16). Equal to [`Chain::fk_space`] up to rounding.
    pub fn fk_body(&self, q: &[B::Scalar]) -> Result<SE3<B>> {
        self.check_configuration(q)?;
        Ok(self
            .body_twists()
            .iter()
            .zip(q)
            .fold(self.home.clone(), |acc, (b, &x)| acc.compose(&b.exp(x))))
    }

    /// The spatial Jacobian: column `i` is `Ad(exp(xi_1 theta_1) ... exp(xi_{i-1}
    /// theta_{i-1})) xi_i` (Murray, Li & Sastry 1994, eq. 3.55; Lynch & Park 2017, eq. 5.11).
    pub fn space_jacobian(&self, q: &[B::Scalar]) -> Result<Vec<Twist<B>>> {
        self.check_configuration(q)?;
        let prefix = self.prefix_products(q);
        Ok(self
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| prefix[i].adjoint().apply(&j.twist))
            .collect())
    }

    /// The body Jacobian: column `i` is `Ad((exp(B_{i+1} theta_{i+1}) ... exp(B_n
    /// theta_n))⁻¹) B_i` (Lynch & Park 2017, eq. 5.18), computed from the body twists
    /// (not as `Ad(g⁻¹) J_s`, so that the two are a check on each other).
    pub fn body_jacobian(&self, q: &[B::Scalar]) -> Result<Vec<Twist<B>>> {
        self.check_configuration(q)?;
        let body = self.body_twists();
        let mut columns = vec![Twist::<B>::from_vw_array([B::Scalar::zero(); 6]); self.dof()];
        let mut suffix = SE3::<B>::identity();
        for i in (0..self.dof()).rev() {
            columns[i] = suffix.inverse().adjoint().apply(&body[i]);
            suffix = body[i].exp(q[i]).compose(&suffix);
        }
        Ok(columns)
    }

    /// Where each joint's axis point is in configuration `q`:
    /// `r_i(theta) = exp(xi_1 theta_1) ... exp(xi_{i-1} theta_{i-1}) r_i` (a joint does not move
    /// its own axis point, thesis 2.3).
    pub fn axis_points(&self, q: &[B::Scalar]) -> Result<Vec<B::Vec3>> {
        self.check_configuration(q)?;
        let prefix = self.prefix_products(q);
        Ok(self
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| prefix[i].act(&j.point))
            .collect())
    }

    /// The thesis's "Estado" (eq. \[104\]): the axis points and the end-effector pose.
    pub fn state(&self, q: &[B::Scalar]) -> Result<ChainState<B>> {
        Ok(ChainState {
            axis_points: self.axis_points(q)?,
            end_effector: self.fk_space(q)?,
        })
    }

    /// The same chain re-based at the configuration `q0`: its twists are the current ones,
    /// `xi_i' = Ad(exp(xi_1 theta_1) ... exp(xi_{i-1} theta_{i-1})) xi_i`, its axis points the
    /// current ones, its home pose `g(q0)`, and its limits shifted by `-q0`, so that joint
    /// values of the new chain are increments from `q0`:
    /// `rebased(q0).fk_space(d) = fk_space(q0 + d)`. The thesis solves each step of a walk
    /// this way, from the state the previous step left (section 5, "Estado").
    pub fn rebased(&self, q0: &[B::Scalar]) -> Result<Self> {
        let twists = self.space_jacobian(q0)?;
        let points = self.axis_points(q0)?;
        let home = self.fk_space(q0)?;
        let joints = self
            .joints
            .iter()
            .zip(twists)
            .zip(points)
            .zip(q0)
            .map(|(((j, twist), point), &x)| Joint {
                name: j.name.clone(),
                kind: j.kind,
                twist,
                point,
                lower: j.lower - x,
                upper: j.upper - x,
            })
            .collect();
        Ok(Chain::assemble(joints, home))
    }

    /// The chain of only the joints `keep` (indices, in order), the others fixed at 0: the
    /// sub-problem a method that moves only some joints solves. Joint `k` of the result is
    /// joint `keep[k]` of `self`.
    pub fn subchain(&self, keep: &[usize]) -> Result<Self> {
        let joints = keep
            .iter()
            .map(|&i| {
                self.joints.get(i).cloned().ok_or(Error::WrongCount {
                    what: "joints in the chain",
                    expected: i + 1,
                    got: self.dof(),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Chain::assemble(joints, self.home.clone()))
    }

    /// The same chain seen from another base frame: `T g(theta)` for every `theta`, where
    /// `base` is the pose of this chain's base frame in the new one. Twists become
    /// `Ad(T) xi_i`, axis points `T r_i`, the home pose `T g(0)` (from
    /// `T exp(xi theta) = exp((Ad(T) xi) theta) T`, Murray, Li & Sastry 1994, eq. 2.58).
    /// Errors when a moved point or the home pose leaves the domain.
    pub fn based_at(&self, base: &SE3<B>) -> Result<Self> {
        let ad = base.adjoint();
        let joints = self
            .joints
            .iter()
            .map(|j| Joint {
                twist: ad.apply(&j.twist),
                point: base.act(&j.point),
                ..j.clone()
            })
            .collect();
        Chain::new(joints, base.compose(&self.home))
    }

    /// The chain run backwards, re-rooted at its tip: base the tool frame, tool the old base
    /// frame, joints in reverse order, so that
    /// `reversed().fk_space(q_reversed) = fk_space(q)⁻¹` with `q_reversed` the joint values in
    /// reverse order (same values, same limits, same names). From
    /// `g(theta)⁻¹ = g(0)⁻¹ exp(-xi_n theta_n) ... exp(-xi_1 theta_1)
    ///  = exp(-(Ad(g(0)⁻¹) xi_n) theta_n) ... exp(-(Ad(g(0)⁻¹) xi_1) theta_1) g(0)⁻¹`.
    /// The thesis proposes this for a walking robot: the support foot as the base (its
    /// future work, section 6).
    pub fn reversed(&self) -> Result<Self> {
        let g0_inv = self.home.inverse();
        let ad = g0_inv.adjoint();
        let joints = self
            .joints
            .iter()
            .rev()
            .map(|j| {
                let t = ad.apply(&j.twist);
                let minus = -B::Scalar::one();
                Joint {
                    twist: Twist {
                        v: B::scale3(&t.v, minus),
                        w: B::scale3(&t.w, minus),
                    },
                    point: g0_inv.act(&j.point),
                    ..j.clone()
                }
            })
            .collect();
        Chain::new(joints, g0_inv)
    }

    /// This chain followed by `next`, whose base is fixed to this chain's tool frame: the
    /// chain of `dof() + next.dof()` joints with `fk_space([q, q_next]) = fk_space(q)
    /// next.fk_space(q_next)` (the second chain's twists moved by `Ad(g(0))`). For example a
    /// support leg reversed then the swing leg: the swing foot from the support foot.
    pub fn then(&self, next: &Chain<B>) -> Result<Self> {
        let moved = next.based_at(&self.home)?;
        let mut joints = self.joints.clone();
        joints.extend(moved.joints);
        Chain::new(joints, moved.home)
    }
}

/// The parts of a chain and its polynomial operations, for any [`FieldBackend`] (exact
/// scalars included): the joints, the home pose, forward kinematics from `(cos, sin)`, and
/// the mirror image.
impl<B: FieldBackend> Chain<B> {
    /// A chain from parts the crate itself built and knows to be valid (the thesis's
    /// constants), without the checks of [`Chain::new`].
    pub(crate) fn from_trusted_parts(joints: Vec<Joint<B>>, home: SE3<B>) -> Self {
        Chain::assemble(joints, home)
    }

    /// The chain of these parts, with each joint's exponential prepared ([`TwistExp`]).
    fn assemble(joints: Vec<Joint<B>>, home: SE3<B>) -> Self {
        let exps = joints.iter().map(|j| TwistExp::new(&j.twist)).collect();
        let home_unrotated = home.rotation().rows().iter().enumerate().all(|(i, row)| {
            row.iter().enumerate().all(|(j, x)| {
                if i == j {
                    x.is_exactly_one()
                } else {
                    x.is_exactly_zero()
                }
            })
        });
        Chain {
            joints,
            home,
            exps,
            home_unrotated,
        }
    }

    /// The joints, base to tip.
    pub fn joints(&self) -> &[Joint<B>] {
        &self.joints
    }

    /// Joint `j` (0-based), or [`Error::WrongCount`] when the chain has no joint `j` (a chain
    /// of `n` joints has joints `0..n`): the checked access every method that needs a
    /// particular joint goes through.
    pub fn joint(&self, j: usize) -> Result<&Joint<B>> {
        self.joints.get(j).ok_or(Error::WrongCount {
            what: "joints in the chain",
            expected: j + 1,
            got: self.joints.len(),
        })
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The home pose `g(0)`.
    pub fn home(&self) -> &SE3<B> {
        &self.home
    }

    /// Forward kinematics of an all-revolute chain from the cosine and sine of each joint's
    /// angle, `(c_i, s_i)` ([`Twist::exp_from_cos_sin`]), in the same product as
    /// [`Chain::fk_space`]: a polynomial in the `(c_i, s_i)`, so exact on exact scalars (for
    /// example rational points of the unit circle, `backend::exact`). Errors on a wrong count,
    /// a prismatic joint, or a pair off the unit circle.
    pub fn fk_space_cos_sin(&self, cs: &[(B::Scalar, B::Scalar)]) -> Result<SE3<B>> {
        if cs.len() != self.dof() {
            return Err(Error::WrongCount {
                what: "(cos, sin) pairs",
                expected: self.dof(),
                got: cs.len(),
            });
        }
        let mut product = SE3::identity();
        for (j, &(c, s)) in self.joints.iter().zip(cs) {
            if j.kind != JointKind::Revolute {
                return Err(Error::NotRevolute);
            }
            product = product.compose(&j.twist.exp_from_cos_sin(c, s)?);
        }
        Ok(product.compose(&self.home))
    }

    /// The mirror image of the chain in the plane `x = 0` (`x -> -x`): points and directions
    /// are reflected, rotation axes (pseudovectors) are reflected and negated, and the home
    /// pose is conjugated, `g(0) -> M g(0) M` with `M = diag(-1, 1, 1)`. The same joint
    /// values then give the mirrored motion: `g'(theta) = M g(theta) M`. Names and limits are
    /// kept.
    pub fn mirrored_x(&self) -> Self {
        let m = |v: &B::Vec3| {
            let [x, y, z] = B::to_array3(v);
            B::vec3(-x, y, z)
        };
        let joints = self
            .joints
            .iter()
            .map(|j| {
                let twist = match j.kind {
                    // w' = -M w; v' = -w' x (M r) = M v up to the sign rule of a pseudovector.
                    JointKind::Revolute => {
                        let w = B::scale3(&m(&j.twist.w), -B::Scalar::one());
                        let r = m(&j.point);
                        let v = B::scale3(&B::cross(&w, &r), -B::Scalar::one());
                        Twist { v, w }
                    }
                    JointKind::Prismatic => Twist {
                        v: m(&j.twist.v),
                        w: j.twist.w.clone(),
                    },
                };
                Joint {
                    name: j.name.clone(),
                    kind: j.kind,
                    twist,
                    point: m(&j.point),
                    lower: j.lower,
                    upper: j.upper,
                }
            })
            .collect();
        // M R M flips the sign of the entries (0, j) and (i, 0) for i, j != 0, exactly: those
        // with exactly one index 0.
        let r = self.home.rotation().rows();
        let conj = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if (i == 0) != (j == 0) {
                    -r[i][j]
                } else {
                    r[i][j]
                }
            })
        });
        let rotation = SO3::from_matrix_unchecked(B::mat3_from_rows(conj));
        let home = SE3::from_parts(rotation, m(self.home.translation()));
        Chain::assemble(joints, home)
    }
}

/// The Jacobians as matrices, for the common case (f64 on the nalgebra backend): the one
/// shape of the API is a list of twist columns; these are the same numbers as a 6 x n
/// matrix, rows `[v; w]`, for a user who needs a matrix (a least-squares solve, a
/// manipulability measure).
impl Chain<crate::backend::NalgebraF64> {
    /// [`Chain::space_jacobian`] as a 6 x n matrix (rows `[v; w]`, column `i` joint `i`).
    pub fn space_jacobian_matrix(&self, q: &[f64]) -> Result<nalgebra::DMatrix<f64>> {
        Ok(columns_to_matrix(&self.space_jacobian(q)?))
    }

    /// [`Chain::body_jacobian`] as a 6 x n matrix (rows `[v; w]`, column `i` joint `i`).
    pub fn body_jacobian_matrix(&self, q: &[f64]) -> Result<nalgebra::DMatrix<f64>> {
        Ok(columns_to_matrix(&self.body_jacobian(q)?))
    }
}

/// Twist columns as a 6 x n matrix, rows `[v; w]`.
fn columns_to_matrix(columns: &[Twist<crate::backend::NalgebraF64>]) -> nalgebra::DMatrix<f64> {
    nalgebra::DMatrix::from_fn(6, columns.len(), |r, c| columns[c].to_vw_array()[r])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::Nalgebra;
    use crate::lie::{LieGroup, SO3Tangent};
    use crate::robonova::model::robonova_right_leg;
    use proptest::prelude::*;

    type B = Nalgebra<f64>;

    /// The same chain with its product with the home pose taken in full ([`SE3::compose`]).
    fn in_full(chain: &Chain<B>) -> Chain<B> {
        Chain {
            home_unrotated: false,
            ..chain.clone()
        }
    }

    /// The leg's joints cycled to `n` joints, with the leg's home pose.
    fn cycled_leg(n: usize) -> Chain<B> {
        let leg = robonova_right_leg::<B>();
        let joints = leg.joints().iter().cycle().take(n).cloned().collect();
        Chain::from_trusted_parts(joints, leg.home().clone())
    }

    #[test]
    fn only_a_home_rotation_that_is_the_identity_exactly_skips_the_product() {
        let leg = robonova_right_leg::<B>();
        assert!(leg.home_unrotated);
        assert!(cycled_leg(32).home_unrotated);
        // A rotation whose cosine rounds to 1 but whose sine does not vanish, and a turn.
        for phi in [[0.0, 0.0, 1e-17], [0.3, -0.2, 0.1]] {
            let turn = SO3::<B>::exp(&SO3Tangent::new(phi[0], phi[1], phi[2]));
            let home = SE3::from_parts(turn, *leg.home().translation());
            let turned = Chain::new(leg.joints().to_vec(), home).unwrap();
            assert!(!turned.home_unrotated, "{phi:?}");
        }
    }

    proptest! {
        /// Forward kinematics with the product with an unrotated home pose skipped is the full
        /// product, entry by entry (`==`) and in its count of products: on the leg, with
        /// joints at exactly 0 too, and on 32 joints, whose 32nd product (with the home pose)
        /// re-orthonormalises.
        #[test]
        fn the_product_with_an_unrotated_home_is_the_full_product(
            q in prop::collection::vec(-3.2..3.2f64, 32),
            zeros in prop::collection::vec(prop::bool::weighted(0.3), 5),
        ) {
            let leg = robonova_right_leg::<B>();
            let q5: Vec<f64> = q[..5]
                .iter()
                .zip(&zeros)
                .map(|(&x, &zero)| if zero { 0.0 } else { x })
                .collect();
            let q32: Vec<f64> = q.iter().map(|&x| if x == 0.0 { 0.5 } else { x }).collect();
            for (chain, q) in [(leg, q5), (cycled_leg(32), q32)] {
                let (got, want) = (chain.fk_space(&q).unwrap(), in_full(&chain).fk_space(&q).unwrap());
                prop_assert_eq!(got.rows(), want.rows());
                prop_assert_eq!(
                    got.rotation().products_since_reorthonormalization(),
                    want.rotation().products_since_reorthonormalization()
                );
            }
        }
    }

    /// A joint's motion refuses a value that is not a number or is beyond the domain, as
    /// forward kinematics does (the motion written out about a coordinate axis would
    /// otherwise keep exact ones and zeros where the full formula gives NaN).
    #[test]
    fn a_joint_s_motion_refuses_what_forward_kinematics_refuses() {
        let leg = robonova_right_leg::<B>();
        for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300] {
            let motion = leg.joint_motion(2, bad);
            let mut q = [0.1; 5];
            q[2] = bad;
            let fk = leg.fk_space(&q);
            assert!(motion.is_err() && fk.is_err(), "{bad}");
            assert_eq!(
                std::mem::discriminant(&motion.unwrap_err()),
                std::mem::discriminant(&fk.unwrap_err())
            );
        }
        assert!(leg.joint_motion(2, 0.3).is_ok());
    }

    /// The same on dual numbers (derivatives along the angles): the product with the home
    /// pose skipped, the first joint's motion and the later ones written out, all equal to
    /// the full products.
    #[cfg(feature = "dual")]
    #[test]
    fn the_product_with_an_unrotated_home_is_the_full_product_on_dual_numbers() {
        use crate::backend::{dual::Dual, Arrays};
        type D = Arrays<Dual<f64>>;
        let leg = robonova_right_leg::<D>();
        assert!(leg.home_unrotated);
        let full = Chain {
            home_unrotated: false,
            ..leg.clone()
        };
        let q: Vec<Dual<f64>> = [-0.3, 0.4, -0.8, 0.5, 0.2]
            .iter()
            .zip([0.5, -1.0, 0.25, 2.0, -0.75])
            .map(|(&x, dx)| Dual(num_dual::Dual::new(x, dx)))
            .collect();
        let got = leg.fk_space(&q).unwrap().rows();
        let want = full.fk_space(&q).unwrap().rows();
        for (a, b) in got.as_flattened().iter().zip(want.as_flattened()) {
            assert_eq!((a.0.re, a.0.eps), (b.0.re, b.0.eps));
        }
        // And against the joint motions by the full formula, product by product.
        let by_full_formula = leg
            .exps
            .iter()
            .zip(&q)
            .fold(SE3::<D>::identity(), |g, (e, &x)| {
                g.compose(&e.exp_in_full(x))
            })
            .compose(leg.home());
        for (a, b) in got
            .as_flattened()
            .iter()
            .zip(by_full_formula.rows().as_flattened())
        {
            assert!((a.0.re - b.0.re).abs() < 1e-12 && (a.0.eps - b.0.eps).abs() < 1e-12);
        }
    }

    #[test]
    fn thirty_two_joints_re_orthonormalise_at_the_home_pose() {
        let chain = cycled_leg(32);
        let q = vec![0.4; 32];
        let g = chain.fk_space(&q).unwrap();
        assert_eq!(g.rotation().products_since_reorthonormalization(), 0);
        let g31 = cycled_leg(31).fk_space(&q[..31]).unwrap();
        assert_eq!(g31.rotation().products_since_reorthonormalization(), 31);
    }
}

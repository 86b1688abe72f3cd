//! Seven revolute joints with a spherical shoulder (axes 1 to 3 meeting at a point) and a
//! spherical wrist (axes 5 to 7 meeting at another): the spherical-revolute-spherical arm of
//! the KUKA LBR iiwa, in closed form at a given third joint angle, and a sweep over that
//! angle.

use super::{axis, branch_solution, common_point, off_axis, required_pose, turn_into_limits};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::ik::solver::{IkOptions, IkSolver};
use crate::ik::task::Task;
use crate::ik::{finish, reaches, Ending, IkSolution, IkStatus, LimitHandling, Limits};
use crate::lie::SE3;
use crate::subproblems::{pk1, pk2, pk3};
use crate::validate::check_lengths;

/// Every branch of a spherical-revolute-spherical arm reaching the pose `target` with its
/// third joint at `theta_3` (`q[2]`, the upper arm's rotation): the one parameter of the
/// arm's self-motion, chosen by the caller. With `g = target g(0)^-1 = exp(xi_1 theta_1)
/// ... exp(xi_7 theta_7)`, the shoulder point `s` (axes 1 to 3 meet there) and the wrist
/// point `w` (axes 5 to 7, home):
///
/// 1. the elbow by PK3: joints 5 to 7 fix `w` and joints 1 to 3 fix `s`, so
///    `|exp(xi_4 theta_4) w - s| = |g w - s|` (the elbow angle does not depend on
///    `theta_3`);
/// 2. the shoulder's first two joints by PK2:
///    `exp(xi_1 theta_1) exp(xi_2 theta_2) (exp(xi_3 theta_3) exp(xi_4 theta_4) w) = g w`;
/// 3. the wrist by PK2 then PK1 on `M = (exp(xi_1 theta_1) ... exp(xi_4 theta_4))^-1 g =
///    exp(xi_5 theta_5) exp(xi_6 theta_6) exp(xi_7 theta_7)`: a point `p` on axis 7 gives
///    `exp(xi_5 theta_5) exp(xi_6 theta_6) p = M p`, a point off it `theta_7`.
///
/// (Murray, Li & Sastry 1994, Sec. 3.2.2 and 3.3; subscripts count joints from 1, the angles'
/// indices from 0.) Up to 2 x 2 x 2 branches, each with whether it is exact (its forward
/// kinematics reaches the target's position and orientation, [`crate::ik::reaches`]); an
/// angle outside its limits is moved by a turn when that brings it inside. Fixing
/// `theta_3` is not the arm angle of Shimizu et al. (2008), but it is also one coordinate of
/// the self-motion: every solution has some `theta_3`, so a sweep over it ([`SrsArm`]) finds
/// a solution within the limits at every sampled angle where one exists.
///
/// Errors when the chain is not seven revolute joints, the shoulder's or the wrist's axes do
/// not meet, or the target or `theta_3` is not finite.
///
/// ```
/// use screwkin::ik::closed_form::srs_arm;
/// use screwkin::prelude::*;
/// // A seven-joint arm of the iiwa's shape: z, y, z at the shoulder (0.36 m up), the elbow
/// // about y 0.42 m higher, z, y, z at the wrist 0.4 m above the elbow.
/// let r = |name, axis, z| JointF64::revolute(name, axis, [0.0, 0.0, z], (-2.9, 2.9)).unwrap();
/// let (zz, yy) = ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]);
/// let arm = ChainF64::new(
///     vec![
///         r("a1", zz, 0.0), r("a2", yy, 0.36), r("a3", zz, 0.5),
///         r("a4", yy, 0.78), r("a5", zz, 0.9), r("a6", yy, 1.18), r("a7", zz, 1.2),
///     ],
///     SE3F64::from_translation([0.0, 0.0, 1.26]).unwrap(),
/// )
/// .unwrap();
/// let q = [0.3, -0.6, 0.4, 1.1, -0.2, 0.9, 0.5];
/// let g = arm.fk_space(&q).unwrap();
/// let branches = srs_arm(&arm, &g, 0.4).unwrap();
/// assert_eq!(branches.len(), 8);
/// assert!(branches.iter().all(|(b, exact)| *exact && (b[2] - 0.4).abs() < 1e-12));
/// let found = branches.iter().any(|(b, _)| b.iter().zip(&q).all(|(x, y)| (x - y).abs() < 1e-9));
/// assert!(found);
/// ```
pub fn srs_arm<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: &SE3<B>,
    theta_3: f64,
) -> Result<Vec<(Vec<f64>, bool)>> {
    if chain.dof() != 7 {
        return Err(Error::WrongCount {
            what: "revolute joints in a spherical-revolute-spherical arm",
            expected: 7,
            got: chain.dof(),
        });
    }
    check_lengths("the target", &B::to_array3(target.translation()))?;
    check_lengths("the third joint's angle", &[theta_3])?;
    let axes = (0..7).map(|j| axis(chain, j)).collect::<Result<Vec<_>>>()?;
    let shoulder = common_point(&axes[0..3])?;
    let wrist = common_point(&axes[4..7])?;
    let twist = |j: usize| &chain.joints()[j].twist;
    let g = target.compose(&chain.home().inverse());
    let gw = g.act(&wrist);
    let elbow = pk3(
        &axes[3],
        &wrist,
        &shoulder,
        B::norm(&B::sub3(&gw, &shoulder)),
    )?;
    let e3 = twist(2).exp(theta_3);
    let on_7 = B::add3(&wrist, &axes[6].w);
    let off_7 = off_axis(&axes[6], &wrist);
    let mut out = Vec::new();
    for &t4 in elbow.solutions.as_slice() {
        let p = e3.compose(&twist(3).exp(t4)).act(&wrist);
        let shoulder_pair = pk2(&axes[0], &axes[1], &p, &gw)?;
        for &(t1, t2) in shoulder_pair.solutions.as_slice() {
            let m = twist(3)
                .exp(-t4)
                .compose(&twist(2).exp(-theta_3))
                .compose(&twist(1).exp(-t2))
                .compose(&twist(0).exp(-t1))
                .compose(&g);
            let wrist_pair = pk2(&axes[4], &axes[5], &on_7, &m.act(&on_7))?;
            for &(t5, t6) in wrist_pair.solutions.as_slice() {
                let e7 = twist(5).exp(-t6).compose(&twist(4).exp(-t5)).compose(&m);
                let t7 = pk1(&axes[6], &off_7, &e7.act(&off_7))?.theta;
                let mut q = vec![t1, t2, theta_3, t4, t5, t6, t7];
                turn_into_limits(chain, &mut q);
                let pose = chain.fk_space(&q)?;
                let exact = reaches(&pose, target.translation(), Some(target.rotation())).2;
                out.push((q, exact));
            }
        }
    }
    Ok(out)
}

/// [`srs_arm`] behind the one IK interface, sweeping the third joint. The sweep starts at the
/// seed's `theta_3` (moved into its limits) and goes outwards by `step` radians, alternately
/// up and down, over the joint's whole range (one turn about the start when the range is
/// wider). The first angle with an exact branch ends it (with [`Limits::Respect`], an exact
/// branch within the limits), and of that angle's branches the one nearest the seed
/// (Euclidean in joint space) is the answer. Near the limits the angles that have a branch
/// within them can span less than a step. So when the sweep finds none, a refinement tries
/// steps of `step / 100`, one step each way, around the three angles whose exact branches
/// came nearest the limits; a feasible span narrower than that can still be missed. When
/// nothing is found, the answer is the branch [`super::choose_branch`] picks at the seed's
/// `theta_3`, judged honestly: least squares or outside the limits, and clamped afterwards
/// with [`Limits::Respect`]. A pose task is required; `iterations` counts the angles tried.
///
/// ```
/// use screwkin::ik::closed_form::SrsArm;
/// use screwkin::prelude::*;
/// let r = |name, axis, z| JointF64::revolute(name, axis, [0.0, 0.0, z], (-2.9, 2.9)).unwrap();
/// let (zz, yy) = ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]);
/// let arm = ChainF64::new(
///     vec![
///         r("a1", zz, 0.0), r("a2", yy, 0.36), r("a3", zz, 0.5),
///         r("a4", yy, 0.78), r("a5", zz, 0.9), r("a6", yy, 1.18), r("a7", zz, 1.2),
///     ],
///     SE3F64::from_translation([0.0, 0.0, 1.26]).unwrap(),
/// )
/// .unwrap();
/// let g = arm.fk_space(&[0.3, -0.6, 0.4, 1.1, -0.2, 0.9, 0.5]).unwrap();
/// let task = TaskF64::pose(&g, 1.0);
/// let s = SrsArm::default().solve(&arm, &task, &[0.0; 7], &IkOptions::within_limits()).unwrap();
/// assert!(s.solved());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SrsArm {
    /// The sweep's step in the third joint's angle, radians (one degree by default).
    pub step: f64,
}

impl Default for SrsArm {
    fn default() -> Self {
        SrsArm {
            step: 1f64.to_radians(),
        }
    }
}

impl SrsArm {
    /// The method's name: `"srs-arm"`.
    pub const NAME: &'static str = "srs-arm";
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for SrsArm {
    fn name(&self) -> &'static str {
        Self::NAME
    }
    fn limit_handling(&self) -> LimitHandling {
        LimitHandling::ClampedAfter
    }
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution<B>> {
        options.check_call(chain, task, seed)?;
        if !(self.step.is_finite() && self.step >= 1e-6) {
            return Err(Error::OutOfRange {
                what: "the sweep's step (radians)",
                value: self.step,
                valid: "finite, at least 1e-6",
            });
        }
        let target = required_pose(task)?;
        let r = target.rotation();
        if chain.dof() != 7 {
            return Err(Error::WrongCount {
                what: "revolute joints in a spherical-revolute-spherical arm",
                expected: 7,
                got: chain.dof(),
            });
        }
        let j3 = &chain.joints()[2];
        let start = seed[2].clamp(j3.lower, j3.upper);
        let (low, high) = if j3.upper - j3.lower <= std::f64::consts::TAU {
            (j3.lower, j3.upper)
        } else {
            (
                j3.lower.max(start - std::f64::consts::PI),
                j3.upper.min(start + std::f64::consts::PI),
            )
        };
        let respect = options.limits == Limits::Respect;
        let distance =
            |q: &[f64]| -> f64 { q.iter().zip(seed).map(|(a, b)| (a - b).powi(2)).sum() };
        // How far an answer lies outside the limits (the sum over joints), 0 within them.
        let violation = |q: &[f64]| -> f64 {
            chain
                .joints()
                .iter()
                .zip(q)
                .map(|(j, &x)| (j.lower - x).max(x - j.upper).max(0.0))
                .sum()
        };
        let mut tried = 0usize;
        // The angles whose exact branches came nearest the limits, for the refinement.
        let mut nearest: Vec<(f64, f64)> = Vec::new();
        let mut try_angle =
            |theta_3: f64, nearest: &mut Vec<(f64, f64)>| -> Result<Option<Vec<f64>>> {
                tried += 1;
                let mut best: Option<(Vec<f64>, f64)> = None;
                for (q, exact) in srs_arm(chain, &target, theta_3)? {
                    if !exact {
                        continue;
                    }
                    let v = violation(&q);
                    nearest.push((v, theta_3));
                    if respect && v > 0.0 {
                        continue;
                    }
                    let d = distance(&q);
                    if best.as_ref().is_none_or(|(_, bd)| d < *bd) {
                        best = Some((q, d));
                    }
                }
                Ok(best.map(|(q, _)| q))
            };
        let mut found = None;
        for k in 0usize.. {
            // 0, +step, -step, +2 step, ...
            let offset = k.div_ceil(2) as f64 * self.step;
            let theta_3 = if k % 2 == 1 {
                start + offset
            } else {
                start - offset
            };
            if start + offset > high && start - offset < low {
                break;
            }
            if theta_3 < low || theta_3 > high {
                continue;
            }
            if let Some(q) = try_angle(theta_3, &mut nearest)? {
                found = Some(q);
                break;
            }
        }
        if found.is_none() && respect {
            // Near the limits the angles with a branch within them can span less than a
            // step: around the three angles whose exact branches came nearest, try a
            // hundredth of the step across one step each way.
            nearest.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut centres: Vec<f64> = Vec::new();
            for &(_, t) in &nearest {
                if centres.len() < 3 && !centres.contains(&t) {
                    centres.push(t);
                }
            }
            'refine: for c in centres {
                for i in -100i32..=100 {
                    let theta_3 = c + f64::from(i) * self.step / 100.0;
                    if theta_3 < low || theta_3 > high || i == 0 {
                        continue;
                    }
                    if let Some(q) = try_angle(theta_3, &mut Vec::new())? {
                        found = Some(q);
                        break 'refine;
                    }
                }
            }
        }
        if let Some(q) = found {
            return finish(
                chain,
                q,
                &task.position,
                options.limits,
                Ending {
                    iterations: tried,
                    status: IkStatus::Exact,
                    residuals: vec![],
                    orientation: Some(r.clone()),
                    tolerance: task.tolerance,
                },
            );
        }
        let branches = srs_arm(chain, &target, start)?;
        let mut s = branch_solution(
            chain,
            B::to_array3(&task.position),
            branches,
            Some(r.clone()),
            options.limits,
            task.tolerance,
        )?;
        s.iterations = tried;
        Ok(s)
    }
}

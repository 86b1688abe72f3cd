//! A walking cycle of both legs with alternating support (beyond the thesis, whose walk in
//! section 5 moves one leg through eight foot positions): the swing foot's and the waist's
//! paths planned in a world frame, every frame solved by the five-joint closed form
//! ([`super::closed_form::full_leg`]) within the joint limits, the support switched at
//! each step, and the poses reported from forward kinematics of the re-rooted chains
//! ([`Biped::waist_from_foot`], [`Biped::swing_from_support`]).
//!
//! The world frame: x lateral (towards the right leg), y forward, z up, lengths in cm; the
//! origin on the ground midway between the feet at the start. The ground is the plane of the
//! feet's frames (the model's foot frame is the ankle-roll point; the thesis gives no sole
//! thickness). The waist stays upright and facing forward, the soles level.
//!
//! The plan, step `k = 1..N` over `tau` in `[0, 1]`: the right foot swings in odd steps, the
//! left in even ones, and lands at `y = k L` (so the first step moves it `L`, the others
//! `2 L`); the feet keep their lateral positions `x = ±HIP_SPACING_CM / 2`. The swing foot
//! moves forward by the cycloid profile `s(tau) = tau - sin(2 pi tau) / (2 pi)` (zero
//! velocity at lift-off and touch-down) and rises to the step height by
//! `z = H (1 - cos(2 pi tau)) / 2`. The waist, at a constant height, moves forward by the same
//! profile from the midpoint of the feet at the step's start to their midpoint at its end,
//! and sways `sway sin(pi tau)` towards the support foot.

use super::closed_form::full_leg;
use super::model::{Biped, Side, HIP_SPACING_CM};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Readable, Result};
use crate::ik::reaches;
use crate::lie::{SE3, SO3};
use crate::validate::check_lengths;
use std::f64::consts::PI;

/// The walking cycle's parameters (lengths in cm, times in seconds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitParameters {
    /// The number of steps (each one swing of one foot).
    pub steps: usize,
    /// The step length `L`: how far ahead of the support foot the swing foot lands.
    pub step_length_cm: f64,
    /// The step height `H`: the swing foot's highest point above the ground.
    pub step_height_cm: f64,
    /// The waist's height above the ground (the leg is 19 cm long, fully stretched).
    pub waist_height_cm: f64,
    /// The waist's largest lateral shift towards the support foot, mid-step.
    pub sway_cm: f64,
    /// The duration of one step.
    pub step_duration_s: f64,
    /// Frames per step (the last frame of the cycle is added at the end).
    pub frames_per_step: usize,
}

impl Default for GaitParameters {
    /// Four steps of 3 cm, 1.5 cm high, the waist 17.5 cm above the ground swaying 0.5 cm,
    /// one step a second, 20 frames a step: a cycle the Robonova leg walks within its limits.
    fn default() -> Self {
        GaitParameters {
            steps: 4,
            step_length_cm: 3.0,
            step_height_cm: 1.5,
            waist_height_cm: 17.5,
            sway_cm: 0.5,
            step_duration_s: 1.0,
            frames_per_step: 20,
        }
    }
}

/// The largest number of frames a cycle may have (steps times frames per step).
pub const MAX_FRAMES: usize = 1_000_000;

impl GaitParameters {
    /// Checks the parameters: at least one step and one frame a step, at most
    /// [`MAX_FRAMES`] frames, lengths finite and in the domain, the step height, the waist
    /// height and the duration positive, the sway and the step length non-negative.
    pub fn check(&self) -> Result<()> {
        check_lengths(
            "the gait's lengths and duration",
            &[
                self.step_length_cm,
                self.step_height_cm,
                self.waist_height_cm,
                self.sway_cm,
                self.step_duration_s,
            ],
        )?;
        let counts = [
            ("the number of steps", self.steps),
            ("the frames per step", self.frames_per_step),
        ];
        for (what, n) in counts {
            if n == 0 {
                return Err(Error::OutOfRange {
                    what,
                    value: 0.0,
                    valid: "at least 1",
                });
            }
        }
        if self.steps.saturating_mul(self.frames_per_step) > MAX_FRAMES {
            return Err(Error::OutOfRange {
                what: "the number of frames (steps times frames per step)",
                value: self.steps as f64 * self.frames_per_step as f64,
                valid: "at most 1000000",
            });
        }
        let positive = [
            ("the step height", self.step_height_cm, true),
            ("the waist height", self.waist_height_cm, true),
            ("the step duration", self.step_duration_s, true),
            ("the step length", self.step_length_cm, false),
            ("the sway", self.sway_cm, false),
        ];
        for (what, x, strict) in positive {
            if x < 0.0 || (strict && x == 0.0) {
                return Err(Error::OutOfRange {
                    what,
                    value: x,
                    valid: if strict {
                        "a number > 0"
                    } else {
                        "a number >= 0"
                    },
                });
            }
        }
        Ok(())
    }
}

/// The cycloid profile `s(tau) = tau - sin(2 pi tau) / (2 pi)`: 0 at 0, 1 at 1, zero slope
/// at both ends.
pub fn cycloid(tau: f64) -> f64 {
    tau - (2.0 * PI * tau).sin() / (2.0 * PI)
}

/// Where the plan puts the feet and the waist at one instant (world frame, cm; the waist
/// upright, the soles level).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannedFrame {
    /// The time from the start, seconds.
    pub t_s: f64,
    /// The step this frame belongs to, from 1.
    pub step: usize,
    /// The leg on the ground.
    pub support: Side,
    /// The right foot's position.
    pub right_foot: [f64; 3],
    /// The left foot's position.
    pub left_foot: [f64; 3],
    /// The waist's position.
    pub waist: [f64; 3],
}

/// The side whose foot swings in step `k` (from 1): the right foot in odd steps.
fn swing_in(k: usize) -> Side {
    if k % 2 == 1 {
        Side::Right
    } else {
        Side::Left
    }
}

/// The plan: every frame's foot and waist positions ([module docs](self)).
pub fn plan(p: &GaitParameters) -> Result<Vec<PlannedFrame>> {
    p.check()?;
    let (l, h, f) = (p.step_length_cm, p.step_height_cm, p.frames_per_step);
    let half = HIP_SPACING_CM / 2.0;
    // Foothold y of each foot after step k (right, left).
    let foothold = |side: Side, k: usize| -> f64 {
        // The last step (at most k) in which `side` swung lands at that step's number.
        (1..=k)
            .rev()
            .find(|&j| swing_in(j) == side)
            .map_or(0.0, |j| j as f64 * l)
    };
    let mut frames = Vec::with_capacity(p.steps * f + 1);
    for k in 1..=p.steps {
        let swing = swing_in(k);
        let support = swing.other();
        let last = if k == p.steps { f } else { f - 1 };
        for i in 0..=last {
            let tau = i as f64 / f as f64;
            let s = cycloid(tau);
            let y_support = foothold(support, k - 1);
            let (y0, y1) = (foothold(swing, k - 1), foothold(swing, k));
            let y_swing = y0 + (y1 - y0) * s;
            let z_swing = h * (1.0 - (2.0 * PI * tau).cos()) / 2.0;
            let (w0, w1) = ((y0 + y_support) / 2.0, (y1 + y_support) / 2.0);
            let toward_support = match support {
                Side::Right => 1.0,
                Side::Left => -1.0,
            };
            let waist = [
                toward_support * p.sway_cm * (PI * tau).sin(),
                w0 + (w1 - w0) * s,
                p.waist_height_cm,
            ];
            let x = |side: Side| match side {
                Side::Right => half,
                Side::Left => -half,
            };
            let on_ground = [x(support), y_support, 0.0];
            let swinging = [x(swing), y_swing, z_swing];
            let (right_foot, left_foot) = match support {
                Side::Right => (on_ground, swinging),
                Side::Left => (swinging, on_ground),
            };
            frames.push(PlannedFrame {
                t_s: ((k - 1) as f64 + tau) * p.step_duration_s,
                step: k,
                support,
                right_foot,
                left_foot,
                waist,
            });
        }
    }
    Ok(frames)
}

/// One solved frame: the joint values and the poses forward kinematics gives for them.
#[derive(Clone, Debug, PartialEq)]
pub struct WalkFrame<B: Backend<Scalar = f64>> {
    /// What the plan asked for.
    pub planned: PlannedFrame,
    /// Ten joint values in radians: the right leg's five (hip roll to ankle roll), then the
    /// left leg's five.
    pub angles: Vec<f64>,
    /// The right foot's pose in the world frame.
    pub right_foot: SE3<B>,
    /// The left foot's pose in the world frame.
    pub left_foot: SE3<B>,
    /// The waist's pose in the world frame.
    pub waist: SE3<B>,
}

impl<B: Backend<Scalar = f64>> WalkFrame<B> {
    /// The largest distance, cm, between a pose's position and the plan's (feet and waist).
    pub fn path_error_cm(&self) -> f64 {
        let d = |g: &SE3<B>, p: [f64; 3]| {
            let q = B::to_array3(g.translation());
            (0..3).map(|i| (q[i] - p[i]).powi(2)).sum::<f64>().sqrt()
        };
        d(&self.right_foot, self.planned.right_foot)
            .max(d(&self.left_foot, self.planned.left_foot))
            .max(d(&self.waist, self.planned.waist))
    }
}

/// The five angles of one leg for a foot target in the waist frame: the exact branch of the
/// closed form inside the limits nearest `previous` (joint by joint, the largest difference),
/// or `None` when no branch is exact and inside.
fn leg_angles<B: Backend<Scalar = f64>>(
    leg: &Chain<B>,
    target: [f64; 3],
    previous: &[f64],
) -> Result<Option<Vec<f64>>> {
    let level = SO3::<B>::identity();
    let t = B::vec3(target[0], target[1], target[2]);
    let distance = |q: &[f64]| {
        q.iter()
            .zip(previous)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let mut best: Option<Vec<f64>> = None;
    for (q, _) in full_leg(leg, target, &level)? {
        let inside = leg.limit_violations(&q)?.is_empty();
        let reached = reaches(&leg.fk_space(&q)?, &t, Some(&level)).2;
        if inside && reached && best.as_ref().is_none_or(|b| distance(&q) < distance(b)) {
            best = Some(q);
        }
    }
    Ok(best)
}

/// The walking cycle: every frame of [`plan`] solved for both legs by the five-joint closed
/// form within the joint limits (the branch nearest the previous frame's), the waist's and
/// the swing foot's poses from forward kinematics of the support leg re-rooted at its foot.
/// An error naming the frame, the leg and its target when a frame has no exact solution
/// within the limits: a cycle is never returned with a frame that misses.
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::robonova::gait::{walk, GaitParameters};
/// use screwkin::robonova::model::Biped;
/// let p = GaitParameters { steps: 2, frames_per_step: 5, ..GaitParameters::default() };
/// let frames = walk(&Biped::<NalgebraF64>::robonova(), &p).unwrap();
/// assert_eq!(frames.len(), 2 * 5 + 1);
/// // Every frame's feet and waist are where the plan puts them, by forward kinematics.
/// assert!(frames.iter().all(|f| f.path_error_cm() < 1e-9));
/// ```
pub fn walk<B: Backend<Scalar = f64>>(
    robot: &Biped<B>,
    p: &GaitParameters,
) -> Result<Vec<WalkFrame<B>>> {
    let level = SO3::<B>::identity();
    let mut previous = [vec![0.0; 5], vec![0.0; 5]];
    let mut out = Vec::new();
    for (n, planned) in plan(p)?.into_iter().enumerate() {
        let mut angles = Vec::with_capacity(10);
        for (i, side) in [Side::Right, Side::Left].into_iter().enumerate() {
            let foot = match side {
                Side::Right => planned.right_foot,
                Side::Left => planned.left_foot,
            };
            let target = std::array::from_fn(|j| foot[j] - planned.waist[j]);
            let q = leg_angles(robot.leg(side), target, &previous[i])?.ok_or_else(|| {
                Error::NoSolution {
                    what: format!(
                        "frame {} (t = {} s): the {} foot's target ({}, {}, {}) cm from the waist has no exact solution within the joint limits",
                        n + 1,
                        Readable(planned.t_s),
                        side.as_str(),
                        Readable(target[0]),
                        Readable(target[1]),
                        Readable(target[2])
                    ),
                }
            })?;
            previous[i] = q.clone();
            angles.extend(q);
        }
        let support = planned.support;
        let on_ground = match support {
            Side::Right => planned.right_foot,
            Side::Left => planned.left_foot,
        };
        let base = SE3::from_parts(
            level.clone(),
            B::vec3(on_ground[0], on_ground[1], on_ground[2]),
        );
        let (q_support, q_swing) = match support {
            Side::Right => (&angles[..5], &angles[5..]),
            Side::Left => (&angles[5..], &angles[..5]),
        };
        let reversed: Vec<f64> = q_support.iter().rev().copied().collect();
        let waist = base.compose(&robot.waist_from_foot(support)?.fk_space(&reversed)?);
        let q_chain: Vec<f64> = reversed.iter().chain(q_swing).copied().collect();
        let swing = base.compose(&robot.swing_from_support(support)?.fk_space(&q_chain)?);
        let (right_foot, left_foot) = match support {
            Side::Right => (base, swing),
            Side::Left => (swing, base),
        };
        out.push(WalkFrame {
            planned,
            angles,
            right_foot,
            left_foot,
            waist,
        });
    }
    Ok(out)
}

//! What the figures show, computed: the leg before and after each thesis experiment and
//! each step of the walk, the frames of the walk and fix-point animations, and the
//! fix-point's error per pass. Everything here runs the library; [`crate::figures`] only
//! draws what this module returns.

use crate::thesis_data::thesis;
use crate::ExperimentError;
use screwkin::backend::Nalgebra;
use screwkin::chain::{Chain, ChainState};
use screwkin::lie::SE3;
use screwkin::robonova::model::{leg, robonova_right_leg};
use screwkin::robonova::thesis_ik::{self, FixPointOptions};

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// What one leg figure shows: the states before and after, and the joints that moved.
#[derive(Clone, Debug)]
pub struct LegScene {
    /// The title.
    pub title: String,
    /// The initial state (axis points and foot pose).
    pub before: ChainState<B>,
    /// The final state.
    pub after: ChainState<B>,
    /// The joints whose values differ between the two states (their axes are drawn).
    pub moving: Vec<usize>,
    /// The joint axes' directions in the final state, one per joint.
    pub axes_after: Vec<V>,
    /// The joint axes' directions in the initial state, one per joint.
    pub axes_before: Vec<V>,
    /// The IK target, marked with a cross in the projections, if any.
    pub target: Option<V>,
}

/// The joint axes' directions in a configuration (the spatial Jacobian's angular parts).
fn axis_directions(chain: &Chain<B>, q: &[f64]) -> Result<Vec<V>, ExperimentError> {
    Ok(chain.space_jacobian(q)?.iter().map(|t| t.w).collect())
}

impl LegScene {
    /// The scene of a motion of `chain` from `q0` to `q1` (joint values in radians); the
    /// joints whose values differ are the moving ones.
    pub fn from_configurations(
        chain: &Chain<B>,
        title: &str,
        q0: &[f64],
        q1: &[f64],
    ) -> Result<Self, ExperimentError> {
        let moving = q0
            .iter()
            .zip(q1)
            .enumerate()
            .filter(|(_, (a, b))| (*a - *b).abs() > 1e-12)
            .map(|(i, _)| i)
            .collect();
        Ok(LegScene {
            title: title.to_string(),
            before: chain.state(q0)?,
            after: chain.state(q1)?,
            moving,
            axes_after: axis_directions(chain, q1)?,
            axes_before: axis_directions(chain, q0)?,
            target: None,
        })
    }

    /// The same scene with the IK target marked.
    pub fn with_target(mut self, target: [f64; 3]) -> Self {
        self.target = Some(V::from(target));
        self
    }
}

/// One frame of an animation: the leg (from home to the frame's configuration), the foot's
/// path so far, and the target.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The scene (its title is the frame's title).
    pub scene: LegScene,
    /// The foot positions of the frames so far.
    pub trace: Vec<V>,
}

/// One series of the convergence plot: a name and the position error of each pass (cm).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The legend's text.
    pub name: String,
    /// The error after each pass.
    pub errors: Vec<f64>,
}

/// A point `(x, y, z)` as the titles print it.
fn cm(p: [f64; 3]) -> String {
    format!("({}, {}, {})", p[0], p[1], p[2])
}

/// The thesis's experiments as figures: (file stem, scene), each method run from home.
pub fn thesis_scenes(chain: &Chain<B>) -> Result<Vec<(String, LegScene)>, ExperimentError> {
    let d = thesis()?;
    let o = FixPointOptions::default();
    let zero = vec![0.0; chain.dof()];
    let t = |s: &str| d.target(s);
    let hip = leg::HIP_ROLL;
    let runs: Vec<(&str, String, Vec<f64>)> = vec![
        (
            "4.1.1",
            format!("4.1.1 PK1 on the hip roll: foot to {} cm", cm(t("4.1.1")?)),
            thesis_ik::pk1_single_joint(chain, hip, t("4.1.1")?, screwkin::ik::Limits::Ignore)?
                .angles,
        ),
        (
            "4.1.2",
            format!(
                "4.1.2 PK1, unreachable {} cm: the closest point",
                cm(t("4.1.2")?)
            ),
            thesis_ik::pk1_single_joint(chain, hip, t("4.1.2")?, screwkin::ik::Limits::Ignore)?
                .angles,
        ),
        (
            "4.1.3",
            format!("4.1.3 PK1 inside POE: foot to {} cm", cm(t("4.1.3")?)),
            thesis_ik::pk1_in_poe(
                chain,
                hip,
                &SE3::from_translation(t("4.1.3")?)?,
                screwkin::ik::Limits::Ignore,
            )?
            .angles,
        ),
        (
            "4.1.4",
            format!("4.1.4 PK1 inside POE, unreachable {} cm", cm(t("4.1.4")?)),
            thesis_ik::pk1_in_poe(
                chain,
                hip,
                &SE3::from_translation(t("4.1.4")?)?,
                screwkin::ik::Limits::Ignore,
            )?
            .angles,
        ),
        (
            "4.2.1",
            "4.2.1 lateral plane, hip roll + virtual ankle roll (clamped to 45 deg)".into(),
            thesis_ik::lateral(chain, t("4.2.1")?, screwkin::ik::Limits::Respect)?.angles,
        ),
        (
            "4.2.2",
            format!(
                "4.2.2 lateral plane, unreachable {} cm, with limits",
                cm(t("4.2.2")?)
            ),
            thesis_ik::lateral(chain, t("4.2.2")?, screwkin::ik::Limits::Respect)?.angles,
        ),
        (
            "4.2.3",
            format!(
                "4.2.3 sagittal, hip pitch + knee, forward to {} cm, not recursive",
                cm(t("4.2.3")?)
            ),
            thesis_ik::sagittal_two_joint(chain, t("4.2.3")?, screwkin::ik::Limits::Ignore)?.angles,
        ),
        (
            "4.2.4",
            format!(
                "4.2.4 sagittal, backward to {} cm, not recursive",
                cm(t("4.2.4")?)
            ),
            thesis_ik::sagittal_two_joint(chain, t("4.2.4")?, screwkin::ik::Limits::Ignore)?.angles,
        ),
        (
            "4.2.5",
            format!(
                "4.2.5 sagittal, forward to {} cm, recursive fix-point",
                cm(t("4.2.5")?)
            ),
            thesis_ik::sagittal_two_joint_fixpoint(
                chain,
                t("4.2.5")?,
                o,
                screwkin::ik::Limits::Ignore,
            )?
            .angles,
        ),
        (
            "4.2.6",
            format!(
                "4.2.6 sagittal, backward to {} cm, recursive fix-point",
                cm(t("4.2.6")?)
            ),
            thesis_ik::sagittal_two_joint_fixpoint(
                chain,
                t("4.2.6")?,
                o,
                screwkin::ik::Limits::Ignore,
            )?
            .angles,
        ),
        (
            "4.3",
            format!(
                "4.3 three joints (virtual ankle pitch), to {} cm",
                cm(t("4.3")?)
            ),
            thesis_ik::sagittal_three_joint_fixpoint(
                chain,
                t("4.3")?,
                o,
                screwkin::ik::Limits::Ignore,
            )?
            .angles,
        ),
    ];
    runs.into_iter()
        .map(|(section, title, q)| {
            let scene = LegScene::from_configurations(chain, &title, &zero, &q)?;
            Ok((section.replace('.', "_"), scene.with_target(t(section)?)))
        })
        .collect()
}

/// The walk's positions as figures: (file stem `step_hN`, scene from the previous state).
pub fn walk_scenes(chain: &Chain<B>) -> Result<Vec<(String, LegScene)>, ExperimentError> {
    let walk = &thesis()?.walk;
    let steps = thesis_ik::step_sequence(
        chain,
        walk,
        FixPointOptions::default(),
        screwkin::ik::Limits::Ignore,
    )?;
    let mut q0 = vec![0.0; chain.dof()];
    let mut out = Vec::new();
    for (i, (s, h)) in steps.iter().zip(walk).enumerate() {
        let title = format!(
            "5 walk, position h{} = {} cm, from the state h{} left",
            i + 1,
            cm(*h),
            i
        );
        let scene = LegScene::from_configurations(chain, &title, &q0, &s.absolute_angles)?;
        out.push((format!("step_h{}", i + 1), scene.with_target(*h)));
        q0 = s.absolute_angles.clone();
    }
    Ok(out)
}

/// Frames per segment of the walk's animation.
pub const WALK_FRAMES_PER_SEGMENT: usize = 12;

/// The walk as animation frames: the foot path interpolated linearly between the positions
/// (from the home foot position), every frame solved by the three-joint fix-point from the
/// previous frame's state; the first frame is the home pose.
pub fn walk_frames() -> Result<Vec<Frame>, ExperimentError> {
    let chain = robonova_right_leg::<B>();
    let walk = &thesis()?.walk;
    let home_foot: [f64; 3] = (*chain.home().translation()).into();
    let mut targets = Vec::new();
    let mut from = home_foot;
    for h in walk {
        for f in 1..=WALK_FRAMES_PER_SEGMENT {
            let t = f as f64 / WALK_FRAMES_PER_SEGMENT as f64;
            targets.push([
                from[0] + t * (h[0] - from[0]),
                from[1] + t * (h[1] - from[1]),
                from[2] + t * (h[2] - from[2]),
            ]);
        }
        from = *h;
    }
    let steps = thesis_ik::step_sequence(
        &chain,
        &targets,
        FixPointOptions::default(),
        screwkin::ik::Limits::Ignore,
    )?;
    let home = vec![0.0; chain.dof()];
    let mut trace = vec![V::from(home_foot)];
    let first = LegScene::from_configurations(
        &chain,
        "5 the walk, h1 to h8, each frame solved from the last (Y-Z)",
        &home,
        &home,
    )?;
    let mut frames = vec![Frame {
        scene: first.with_target(walk[0]),
        trace: trace.clone(),
    }];
    for (i, s) in steps.iter().enumerate() {
        trace.push(*s.state.end_effector.translation());
        let segment = i / WALK_FRAMES_PER_SEGMENT + 1;
        let title = format!(
            "5 the walk, towards h{segment} (frame {} of {})",
            i + 2,
            steps.len() + 1
        );
        let scene = LegScene::from_configurations(&chain, &title, &home, &s.absolute_angles)?;
        frames.push(Frame {
            scene: scene.with_target(walk[segment - 1]),
            trace: trace.clone(),
        });
    }
    Ok(frames)
}

/// The fix-point's passes on the 4.2.4 target as animation frames, the home pose first.
pub fn fixpoint_frames() -> Result<Vec<Frame>, ExperimentError> {
    let chain = robonova_right_leg::<B>();
    let target = thesis()?.target("4.2.4")?;
    let foot = *chain.home().translation();
    let (passes, _) = thesis_ik::two_joint_fixpoint(
        &chain,
        leg::HIP_PITCH,
        leg::KNEE,
        chain.home(),
        &foot,
        &V::from(target),
        FixPointOptions::default(),
    )?;
    let home = vec![0.0; chain.dof()];
    let first = LegScene::from_configurations(
        &chain,
        &format!(
            "fix-point (4.2.6) on the 4.2.4 target {} cm: start",
            cm(target)
        ),
        &home,
        &home,
    )?;
    let mut frames = vec![Frame {
        scene: first.with_target(target),
        trace: vec![],
    }];
    for (i, p) in passes.iter().enumerate() {
        let e = screwkin::ik::position_error(&p.reached, &V::from(target));
        let title = format!(
            "fix-point on the 4.2.4 target, pass {} of {}: error {:.2e} cm",
            i + 1,
            passes.len(),
            e
        );
        let mut q = home.clone();
        q[leg::HIP_PITCH] = p.theta_a;
        q[leg::KNEE] = p.theta_b;
        let scene = LegScene::from_configurations(&chain, &title, &home, &q)?;
        frames.push(Frame {
            scene: scene.with_target(target),
            trace: vec![],
        });
    }
    Ok(frames)
}

/// The fix-point's position error per pass on each thesis target it was run on.
pub fn convergence_series() -> Result<Vec<Series>, ExperimentError> {
    let chain = robonova_right_leg::<B>();
    let d = thesis()?;
    let o = FixPointOptions::default();
    let (t5, t6, t3) = (d.target("4.2.5")?, d.target("4.2.6")?, d.target("4.3")?);
    Ok(vec![
        Series {
            name: format!("4.2.5 forward {}", cm(t5)),
            errors: thesis_ik::sagittal_two_joint_fixpoint(
                &chain,
                t5,
                o,
                screwkin::ik::Limits::Ignore,
            )?
            .residuals,
        },
        Series {
            name: format!("4.2.6 backward {}", cm(t6)),
            errors: thesis_ik::sagittal_two_joint_fixpoint(
                &chain,
                t6,
                o,
                screwkin::ik::Limits::Ignore,
            )?
            .residuals,
        },
        Series {
            name: format!("4.3 three joints {}", cm(t3)),
            errors: thesis_ik::sagittal_three_joint_fixpoint(
                &chain,
                t3,
                o,
                screwkin::ik::Limits::Ignore,
            )?
            .residuals,
        },
    ])
}

/// One frame of the two-legged walk: both legs' drawing points in the world frame (waist
/// centre, hip, the five axis points, the foot), and each foot's path so far.
#[derive(Clone, Debug)]
pub struct BipedFrame {
    /// The frame's title.
    pub title: String,
    /// The right leg: the waist centre, the axis points, the foot (cm, world frame).
    pub right: Vec<V>,
    /// The left leg, likewise.
    pub left: Vec<V>,
    /// The right foot's positions so far.
    pub right_trace: Vec<V>,
    /// The left foot's positions so far.
    pub left_trace: Vec<V>,
}

/// The default two-legged walk (`screwkin::robonova::gait`) as animation frames: each leg drawn from
/// the waist through its axis points to the foot, the poses from forward kinematics of the
/// solved angles, placed in the world by the waist's pose.
pub fn biped_frames() -> Result<Vec<BipedFrame>, ExperimentError> {
    let robot = screwkin::robonova::model::Biped::<B>::robonova();
    let frames = crate::walk_table::default_walk()?;
    let (mut right_trace, mut left_trace) = (Vec::new(), Vec::new());
    let mut out = Vec::new();
    for (n, f) in frames.iter().enumerate() {
        let points = |chain: &Chain<B>, q: &[f64]| -> Result<Vec<V>, ExperimentError> {
            let state = chain.state(q)?;
            let mut p = vec![*f.waist.translation()];
            p.extend(state.axis_points.iter().map(|x| f.waist.act(x)));
            p.push(*f.waist.compose(&state.end_effector).translation());
            Ok(p)
        };
        right_trace.push(*f.right_foot.translation());
        left_trace.push(*f.left_foot.translation());
        out.push(BipedFrame {
            title: format!(
                "both legs walking, t = {:.2} s, support: {} foot (frame {} of {})",
                f.planned.t_s,
                f.planned.support.as_str(),
                n + 1,
                frames.len()
            ),
            right: points(&robot.right, &f.angles[..5])?,
            left: points(&robot.left, &f.angles[5..])?,
            right_trace: right_trace.clone(),
            left_trace: left_trace.clone(),
        });
    }
    Ok(out)
}

/// Everything the figures of `screwkin reproduce` show, computed once.
pub struct Scenes {
    /// The leg figures: (file stem, scene), the thesis's experiments then the walk's steps.
    pub legs: Vec<(String, LegScene)>,
    /// The walk's animation.
    pub walk: Vec<Frame>,
    /// The fix-point's animation on the 4.2.4 target.
    pub fixpoint: Vec<Frame>,
    /// The convergence plot's series.
    pub convergence: Vec<Series>,
    /// The two-legged walk's animation.
    pub biped: Vec<BipedFrame>,
}

/// Computes every scene of `screwkin reproduce`.
pub fn all() -> Result<Scenes, ExperimentError> {
    let chain = robonova_right_leg::<B>();
    let mut legs = thesis_scenes(&chain)?;
    legs.extend(walk_scenes(&chain)?);
    Ok(Scenes {
        legs,
        walk: walk_frames()?,
        fixpoint: fixpoint_frames()?,
        convergence: convergence_series()?,
        biped: biped_frames()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_thesis_experiment_and_walk_step_has_its_scene_with_its_target() {
        let s = all().unwrap();
        assert_eq!(s.legs.len(), 11 + 8);
        assert!(s.legs.iter().all(|(_, scene)| scene.target.is_some()));
        assert_eq!(s.walk.len(), 8 * WALK_FRAMES_PER_SEGMENT + 1);
        // The walk's last frame ends at h8.
        let last = s.walk.last().unwrap();
        let h8 = V::from(thesis().unwrap().walk[7]);
        assert!((last.scene.after.end_effector.translation() - h8).norm() < 1e-6);
        assert_eq!(s.convergence.len(), 3);
        // The fix-point animation's last pass is on target.
        let target = V::from(thesis().unwrap().target("4.2.4").unwrap());
        let end = s
            .fixpoint
            .last()
            .unwrap()
            .scene
            .after
            .end_effector
            .translation();
        assert!((end - target).norm() < 1e-9);
    }
}

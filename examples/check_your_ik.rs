//! Checking your own IK with the property harness (`screwkin::testing::ik_harness`).
//!
//!     cargo run --example check_your_ik
//!
//! The harness draws random serial chains (revolute and prismatic joints) and targets that a
//! configuration within the limits reaches, runs the method, and checks every answer by
//! forward kinematics: one finite value per joint, within the limits, and `reached` claimed
//! only when forward kinematics of the angles does reach. A failure is shrunk to a minimal
//! chain and target.

use screwkin::prelude::*;
use screwkin::testing::ik_harness::{check_ik, check_solver, IkAnswer, IkHarness};

/// A user's method: Jacobian-transpose steps (Lynch & Park 2017, Sec. 6.2.2's gradient
/// method), a fixed number of them. It implements the library's one IK interface, so the
/// library judges its answers like its own.
struct JacobianTranspose {
    steps: usize,
    gain: f64,
}

impl IkSolver<NalgebraF64> for JacobianTranspose {
    fn name(&self) -> &'static str {
        "jacobian-transpose"
    }
    fn limit_handling(&self) -> LimitHandling {
        LimitHandling::ClampedAfter
    }
    fn solve(
        &self,
        chain: &ChainF64,
        task: &TaskF64,
        seed: &[f64],
        options: &IkOptions,
    ) -> screwkin::Result<IkSolutionF64> {
        let mut q = seed.to_vec();
        for _ in 0..self.steps {
            let pose = chain.fk_space(&q)?;
            let e = task.position - pose.translation();
            let jacobian = chain.space_jacobian(&q)?;
            for (x, col) in q.iter_mut().zip(jacobian) {
                // The linear velocity of the tool point for this joint: v + w x p.
                let dp = col.v + col.w.cross(pose.translation());
                *x += self.gain * dp.dot(&e);
            }
            if options.limits == Limits::Respect {
                for (x, j) in q.iter_mut().zip(chain.joints()) {
                    *x = x.clamp(j.lower, j.upper);
                }
            }
        }
        // The library's judgement: forward kinematics and the limits decide `reached`.
        let limits = match options.limits {
            Limits::Respect => LimitHandling::ClampedAfter,
            Limits::Ignore => LimitHandling::Ignored,
        };
        task.judge(chain, q, IkStatus::MaxIterations, self.steps, limits)
    }
}

fn main() {
    let harness = IkHarness {
        cases: 32,
        ..IkHarness::default()
    };
    let mine = JacobianTranspose {
        steps: 50,
        gain: 0.2,
    };
    // Honest and within the limits (it need not reach every target: `require_reach` is off).
    // (Exits non-zero when a verdict is not the expected one: CI runs this example.)
    if let Err(failure) = check_solver(&harness, &mine, &IkOptions::within_limits()) {
        eprintln!("{}: {failure}", mine.name());
        std::process::exit(1);
    }
    println!(
        "{}: every claim confirmed by forward kinematics",
        mine.name()
    );

    // A deliberately wrong IK: it claims to reach whatever it returns. The harness finds it
    // and shrinks the case to a minimal chain.
    let boastful = |chain: &ChainF64, _target: [f64; 3]| IkAnswer {
        angles: vec![0.0; chain.dof()],
        claims_reached: true,
    };
    let failure = check_ik(&harness, boastful).expect_err("a false claim is caught");
    println!(
        "boastful IK caught: {} (shrunk to a chain of {} joint(s))",
        failure.reason,
        failure.chain.dof()
    );
}

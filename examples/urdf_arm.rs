//! A URDF arm's forward kinematics, Jacobians and full-pose IK by every general method.
//!
//!     cargo run --example urdf_arm
//!
//! The arm is `examples/robots/arm6.urdf` (metres, radians): a base yaw, shoulder and elbow
//! pitch, and a spherical wrist. Every answer is judged by forward kinematics of its angles
//! and by the URDF's limits, whatever the method believed.

use screwkin::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = ChainF64::from_urdf_file("examples/robots/arm6.urdf", "base", "tool")?;
    let names: Vec<&str> = arm.joints().iter().map(|j| j.name.as_str()).collect();
    println!("{} joints: {}", arm.dof(), names.join(", "));

    // Forward kinematics and the two Jacobians (columns are twists [v; w]).
    let q = [0.4, -0.6, 1.1, 0.3, -0.5, 0.2];
    let pose = arm.fk_space(&q)?;
    let (space, body) = (arm.space_jacobian(&q)?, arm.body_jacobian(&q)?);
    let p = pose.translation();
    println!("tool at ({:.4}, {:.4}, {:.4}) m", p.x, p.y, p.z);
    println!("space Jacobian column 0: {:?}", space[0].to_vw_array());
    println!("body Jacobian column 5:  {:?}", body[5].to_vw_array());

    // The same pose by each general method, from the same seed, limits respected.
    let task = TaskF64::pose(&pose, 0.5); // 0.5 m of position error per radian
    let seed = [0.2, -0.3, 0.8, 0.0, -0.2, 0.0];
    for method in Method::ALL {
        let s = method.solve(&arm, &task, &seed, &IkOptions::within_limits())?;
        // `reached` comes from forward kinematics of the returned angles; check it again.
        let error = (arm.fk_space(&s.angles)?.translation() - p).norm();
        // (CI runs this example: it fails when a method does not solve the pose.)
        assert!(s.solved() && error < 1e-9, "{}: {s:?}", method.name());
        println!(
            "{:>6}: {:<14} reached {:<5} within limits {:<5} ({}) {:>3} iterations, |dp| {:.1e} m",
            method.name(),
            s.status.as_str(),
            s.reached,
            s.within_limits,
            s.limits.as_str(),
            s.iterations,
            error
        );
    }

    // Bad input is a typed error with one clear line, never a panic.
    let unknown = ChainF64::from_urdf_file("examples/robots/arm6.urdf", "base", "hand");
    println!("unknown link: {}", unknown.unwrap_err());
    Ok(())
}

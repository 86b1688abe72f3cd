use screwkin::prelude::*;
use screwkin::testing::ik_harness::{check_solver, IkHarness};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A planar arm of three revolute joints about z, links of 1 m.
    let r = |name, x| JointF64::revolute(name, [0.0, 0.0, 1.0], [x, 0.0, 0.0], (-3.0, 3.0));
    let joints = vec![r("j0", 0.0)?, r("j1", 1.0)?, r("j2", 2.0)?];
    let arm = ChainF64::new(joints, SE3F64::from_translation([3.0, 0.0, 0.0])?)?;
    let q = [0.3, -0.5, 0.9];
    let (pose, jacobian) = (arm.fk_space(&q)?, arm.space_jacobian(&q)?); // twists [v; w]
    let task = TaskF64::pose(&pose, 1.0); // position and orientation, 1 m per radian
    let newton = Newton.solve(&arm, &task, &[0.1; 3], &IkOptions::default())?;
    let qp = ClarabelQp::default().solve(&arm, &task, &[0.1; 3], &IkOptions::within_limits())?;
    assert!(newton.solved() && qp.solved(), "{newton:?}\n{qp:?}");
    // An IK method (yours or ours) against the property harness, on random chains.
    let options = IkOptions::within_limits();
    check_solver(&IkHarness::default(), &Dls::default(), &options)?;
    let urdf = ChainF64::from_urdf_file("examples/robots/arm6.urdf", "base", "tool")?;
    let (columns, joints) = (jacobian.len(), urdf.dof());
    println!("{columns} Jacobian columns, {joints} URDF joints");
    Ok(())
}

//! Peers of screwkin, for side-by-side benchmarks and differential tests: the `ik-geo`
//! crate's Paden-Kahan subproblems and the `k` crate's forward kinematics, built for the
//! same problems as screwkin's. Kept out of the main crate so that its `cargo test` does not
//! build them (ik-geo's nlopt dependency needs cmake).
//!
//! ik-geo and k use their own nalgebra versions (0.32 and 0.30); values cross as arrays.

use k::nalgebra as kna;
use screwkin::robonova::model::{LEG_JOINT_NAMES, RIGHT_FOOT_HOME_CM};

/// An ik-geo 3-vector.
pub type IkVec = ik_geo::nalgebra::Vector3<f64>;

/// An ik-geo vector from an array.
pub fn ik_vec(a: [f64; 3]) -> IkVec {
    IkVec::new(a[0], a[1], a[2])
}

/// The Robonova-I right leg as a `k` serial chain: one rotational node per joint, each
/// placed at its axis point relative to the previous one, and a fixed foot node at the home
/// position (thesis eqs. \[13\], \[14\]).
pub fn k_right_leg() -> k::SerialChain<f64> {
    let axes = [
        kna::Vector3::y_axis(),
        kna::Vector3::x_axis(),
        kna::Vector3::x_axis(),
        kna::Vector3::x_axis(),
        kna::Vector3::y_axis(),
    ];
    let points = [
        [2.5, 0.0, 0.0],
        [2.5, 0.0, -4.0],
        [2.5, 2.9, -10.0],
        [2.5, 0.0, -15.0],
        [2.5, 0.0, -19.0],
    ];
    let mut previous = [0.0; 3];
    let mut nodes: Vec<k::Node<f64>> = Vec::new();
    for ((axis, point), name) in axes.iter().zip(points).zip(LEG_JOINT_NAMES) {
        let t = kna::Translation3::new(
            point[0] - previous[0],
            point[1] - previous[1],
            point[2] - previous[2],
        );
        nodes.push(
            k::NodeBuilder::new()
                .name(name)
                .joint_type(k::JointType::Rotational { axis: *axis })
                .translation(t)
                .finalize()
                .into(),
        );
        previous = point;
    }
    let foot = RIGHT_FOOT_HOME_CM;
    nodes.push(
        k::NodeBuilder::new()
            .name("foot")
            .joint_type(k::JointType::Fixed)
            .translation(kna::Translation3::new(
                foot[0] - previous[0],
                foot[1] - previous[1],
                foot[2] - previous[2],
            ))
            .finalize()
            .into(),
    );
    for pair in nodes.windows(2) {
        pair[1].set_parent(&pair[0]);
    }
    k::SerialChain::new_unchecked(k::Chain::from_root(nodes[0].clone()))
}

/// The foot pose of the `k` leg at these angles (radians), as 4x4 rows.
pub fn k_foot_rows(chain: &k::SerialChain<f64>, q: &[f64]) -> [[f64; 4]; 4] {
    chain.set_joint_positions_clamped(q);
    let transforms = chain.update_transforms();
    let m = transforms.last().expect("the foot node").to_homogeneous();
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

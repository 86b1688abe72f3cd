//! Serial chains from URDF robot descriptions (feature `urdf`, through the urdf-rs crate):
//! the chain of the movable joints between a base link and a tip link, in the product of
//! exponentials form of [`Chain`], in the URDF's own units (metres, radians).
//!
//! URDF's kinematics (<http://wiki.ros.org/urdf/XML/joint>): a joint's frame is its parent
//! link's frame moved by the joint's origin, `T = Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)`; the
//! child link's frame is the joint's frame moved by the joint's motion about (or along) its
//! axis, given in the joint's frame. At zero joint values the chain's frames are the products
//! of the origins, so that a joint's spatial twist is its axis carried to the base frame by
//! that product (Lynch & Park 2017, Sec. 4.1.1), and the home pose `g(0)` is the tip link's
//! frame.
//!
//! The path from base to tip may climb the tree as well as descend it (from one foot to the
//! other through the waist): a joint walked from child to parent moves by
//! `exp(-xi theta) origin⁻¹`, so it enters the chain with its axis reversed, through the
//! child link's frame, and its value is still the URDF joint's value.
//!
//! Joint values are in the URDF's order along the path, radians for revolute and continuous
//! joints, the URDF's length unit for prismatic ones. Limits are the URDF's; a continuous
//! joint, or a limit that URDF 1.2 leaves out (read as infinite), gets the library's domain
//! bound ([`crate::validate::MAX_ANGLE`] or [`crate::validate::MAX_LENGTH`]). Axes are
//! normalised. Fixed joints only move the frames. Mimic tags are not followed (each joint is
//! its own variable). Anything that cannot be a serial chain is an [`Error::Urdf`] naming the
//! element: a joint of an unknown type, a file that does not parse otherwise (named by the
//! parser's message), two links or two joints of one name, a link named but not declared, a
//! link with two parents (a closed loop), a floating, planar or spherical joint on the path,
//! a zero or non-finite axis, a revolute or prismatic joint without a `<limit>` (urdf-rs
//! reads its absence as `[0, 0]`; URDF requires it), non-finite or unordered limits, a base
//! or tip that is not a link, or a base and tip with no path between them.

use crate::backend::{Backend, Field};
use crate::chain::{Chain, Joint};
use crate::error::{Error, Readable, Result};
use crate::lie::{SE3, SO3};
use crate::validate::{check_lengths, MAX_ANGLE, MAX_LENGTH};
use std::collections::HashMap;

/// An [`Error::Urdf`] on one line: each control character of the element (a name in the file
/// may hold a newline) and of the problem (urdf-rs's messages span lines) written as a space.
fn urdf_error(element: impl Into<String>, problem: impl Into<String>) -> Error {
    let one_line = |s: String| s.replace(|c: char| c.is_control(), " ");
    Error::Urdf {
        element: one_line(element.into()),
        problem: one_line(problem.into()),
    }
}

/// The rotation `Rz(yaw) Ry(pitch) Rx(roll)` of a URDF origin's `rpy` (fixed axes x, y, z).
pub fn rpy_rotation(rpy: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

fn lit3<B: Backend>(a: [f64; 3]) -> B::Vec3 {
    B::vec3(
        B::Scalar::lit(a[0]),
        B::Scalar::lit(a[1]),
        B::Scalar::lit(a[2]),
    )
}

fn to_arr<B: Backend>(v: &B::Vec3) -> [B::Scalar; 3] {
    B::to_array3(v)
}

/// A joint's origin as a pose, checked finite and in the domain.
fn origin<B: Backend>(j: &urdf_rs::Joint) -> Result<SE3<B>> {
    let element = || format!("joint \"{}\"", j.name);
    let (xyz, rpy) = (j.origin.xyz.0, j.origin.rpy.0);
    check_lengths("origin", &xyz)
        .and_then(|_| check_lengths("origin", &rpy))
        .map_err(|e| urdf_error(element(), format!("its origin is unusable: {e}")))?;
    let r = rpy_rotation(rpy).map(|row| row.map(B::Scalar::lit));
    let rotation = SO3::<B>::from_matrix(r)
        .map_err(|e| urdf_error(element(), format!("its rpy gives no rotation: {e}")))?;
    Ok(SE3::from_parts(rotation, lit3::<B>(xyz)))
}

/// The unit axis of a movable joint.
fn unit_axis(j: &urdf_rs::Joint) -> Result<[f64; 3]> {
    let a = j.axis.xyz.0;
    let shown = || {
        format!(
            "({}, {}, {})",
            Readable(a[0]),
            Readable(a[1]),
            Readable(a[2])
        )
    };
    if a.iter().any(|x| !x.is_finite()) {
        return Err(urdf_error(
            format!("joint \"{}\"", j.name),
            format!("its axis {} is not finite", shown()),
        ));
    }
    // Scaled by the largest component first, so that huge or tiny axes neither overflow nor
    // underflow.
    let big = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if big <= 1e-12 {
        return Err(urdf_error(
            format!("joint \"{}\"", j.name),
            format!(
                "its axis {} is zero; a movable joint needs a direction",
                shown()
            ),
        ));
    }
    let b = a.map(|x| x / big);
    let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    Ok(b.map(|x| x / n))
}

/// A movable joint's limits: the URDF's, with the domain bound for a continuous joint or an
/// infinite (omitted, URDF 1.2) limit.
fn limits(j: &urdf_rs::Joint, bound: f64) -> Result<(f64, f64)> {
    if j.joint_type == urdf_rs::JointType::Continuous {
        return Ok((-bound, bound));
    }
    let clip = |x: f64| {
        if x == f64::INFINITY {
            bound
        } else if x == f64::NEG_INFINITY {
            -bound
        } else {
            x
        }
    };
    // urdf-rs reads a missing <limit> as all zeros; URDF requires the element for revolute
    // and prismatic joints (urdfdom refuses the file), and a joint locked at [0, 0] would
    // silently never move.
    let l = &j.limit;
    if l.lower == 0.0 && l.upper == 0.0 && l.effort == 0.0 && l.velocity == 0.0 {
        return Err(urdf_error(
            format!("joint \"{}\"", j.name),
            "it has no <limit> element; URDF requires one for revolute and prismatic joints (use type \"continuous\" for an unbounded revolute joint)",
        ));
    }
    let (lo, hi) = (clip(l.lower), clip(l.upper));
    if !(lo.is_finite() && hi.is_finite() && lo <= hi && lo.abs() <= bound && hi.abs() <= bound) {
        return Err(urdf_error(
            format!("joint \"{}\"", j.name),
            format!(
                "its limits [{}, {}] are not finite and ordered within |x| <= {bound:e}",
                j.limit.lower, j.limit.upper
            ),
        ));
    }
    Ok((lo, hi))
}

/// The serial chain from `base` to `tip` of a parsed URDF robot ([module docs](self)).
///
/// ```
/// # #[cfg(feature = "urdf")] {
/// use screwkin::prelude::*;
/// let xml = r#"<robot name="arm">
///   <link name="base"/> <link name="upper"/> <link name="hand"/>
///   <joint name="shoulder" type="revolute">
///     <parent link="base"/> <child link="upper"/>
///     <origin xyz="0 0 0.1"/> <axis xyz="0 0 2"/>
///     <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
///   </joint>
///   <joint name="wrist" type="fixed">
///     <parent link="upper"/> <child link="hand"/> <origin xyz="0.3 0 0"/>
///   </joint>
/// </robot>"#;
/// let chain = screwkin::urdf::chain_from_str::<Nalgebra<f64>>(xml, "base", "hand").unwrap();
/// assert_eq!(chain.dof(), 1);
/// let hand = chain.fk_space(&[std::f64::consts::FRAC_PI_2]).unwrap();
/// assert!((hand.translation() - nalgebra::Vector3::new(0.0, 0.3, 0.1)).norm() < 1e-15);
/// # }
/// ```
pub fn chain_from_robot<B: Backend>(
    robot: &urdf_rs::Robot,
    base: &str,
    tip: &str,
) -> Result<Chain<B>> {
    let mut links: HashMap<&str, &urdf_rs::Link> = HashMap::new();
    for l in &robot.links {
        if links.insert(l.name.as_str(), l).is_some() {
            return Err(urdf_error(
                format!("link \"{}\"", l.name),
                "two links have this name; every link's name must be unique",
            ));
        }
    }
    let mut joint_names = std::collections::HashSet::new();
    for j in &robot.joints {
        if !joint_names.insert(j.name.as_str()) {
            return Err(urdf_error(
                format!("joint \"{}\"", j.name),
                "two joints have this name; every joint's name must be unique",
            ));
        }
    }
    for (name, role) in [(base, "base"), (tip, "tip")] {
        if !links.contains_key(name) {
            return Err(urdf_error(
                format!("link \"{name}\""),
                format!("the {role} link is not in the robot \"{}\"", robot.name),
            ));
        }
    }
    // Each link's parent joint; a link with two parents closes a loop.
    let mut parent_joint: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    for j in &robot.joints {
        for (end, link) in [("parent", &j.parent.link), ("child", &j.child.link)] {
            if !links.contains_key(link.as_str()) {
                return Err(urdf_error(
                    format!("joint \"{}\"", j.name),
                    format!("its {end} link \"{link}\" is not declared"),
                ));
            }
        }
        if let Some(other) = parent_joint.insert(j.child.link.as_str(), j) {
            return Err(urdf_error(
                format!("link \"{}\"", j.child.link),
                format!(
                    "it is the child of two joints, \"{}\" and \"{}\": a closed loop, not a tree",
                    other.name, j.name
                ),
            ));
        }
    }
    // The joints from a link up to the root, checking for a cycle.
    let ancestry = |start: &str| -> Result<Vec<&urdf_rs::Joint>> {
        let mut out = Vec::new();
        let mut link = start.to_string();
        while let Some(j) = parent_joint.get(link.as_str()) {
            if out.len() > robot.joints.len() {
                return Err(urdf_error(
                    format!("link \"{start}\""),
                    "its ancestors form a cycle: a closed loop, not a tree",
                ));
            }
            out.push(*j);
            link = j.parent.link.clone();
        }
        Ok(out)
    };
    let (up, down) = (ancestry(base)?, ancestry(tip)?);
    let root = |a: &[&urdf_rs::Joint], start: &str| {
        a.last()
            .map_or(start.to_string(), |j| j.parent.link.clone())
    };
    if root(&up, base) != root(&down, tip) {
        return Err(urdf_error(
            format!("links \"{base}\" and \"{tip}\""),
            "no path joins them: they are in different trees",
        ));
    }
    // Drop the common part above the lowest common ancestor.
    let common = up
        .iter()
        .rev()
        .zip(down.iter().rev())
        .take_while(|(a, b)| std::ptr::eq(**a, **b))
        .count();
    let climb = &up[..up.len() - common];
    let descend: Vec<&urdf_rs::Joint> = down[..down.len() - common].iter().rev().copied().collect();

    let mut frame = SE3::<B>::identity();
    let mut joints = Vec::new();
    let walk = climb
        .iter()
        .map(|j| (*j, false))
        .chain(descend.iter().map(|j| (*j, true)));
    for (j, forward) in walk {
        let o = origin::<B>(j)?;
        use urdf_rs::JointType as T;
        let prismatic = match j.joint_type {
            T::Fixed => {
                frame = if forward {
                    frame.compose(&o)
                } else {
                    frame.compose(&o.inverse())
                };
                continue;
            }
            T::Revolute | T::Continuous => false,
            T::Prismatic => true,
            T::Floating | T::Planar | T::Spherical => {
                return Err(urdf_error(
                    format!("joint \"{}\"", j.name),
                    format!(
                        "its type {:?} is not a one-degree-of-freedom joint; a serial chain takes revolute, continuous, prismatic and fixed joints",
                        j.joint_type
                    )
                    .to_lowercase(),
                ));
            }
        };
        let axis = unit_axis(j)?;
        let (lo, hi) = limits(j, if prismatic { MAX_LENGTH } else { MAX_ANGLE })?;
        // The joint's frame: after the origin walking down; the current (child) frame
        // walking up, where the motion is exp(-xi theta).
        let joint_frame = if forward {
            frame.compose(&o)
        } else {
            frame.clone()
        };
        let sign = if forward { 1.0 } else { -1.0 };
        let local = lit3::<B>(axis.map(|x| sign * x));
        let w = to_arr::<B>(&joint_frame.rotation().act(&local));
        let p = to_arr::<B>(joint_frame.translation());
        let limits = (B::Scalar::lit(lo), B::Scalar::lit(hi));
        let joint = if prismatic {
            Joint::prismatic(&j.name, w, p, limits)
        } else {
            Joint::revolute(&j.name, w, p, limits)
        }
        .map_err(|e| urdf_error(format!("joint \"{}\"", j.name), e.to_string()))?;
        joints.push(joint);
        frame = if forward {
            joint_frame
        } else {
            frame.compose(&o.inverse())
        };
    }
    Chain::new(joints, frame).map_err(|e| {
        urdf_error(
            format!("chain \"{base}\" to \"{tip}\""),
            format!("not a valid chain: {e}"),
        )
    })
}

/// The URDF joint types.
const JOINT_TYPES: [&str; 7] = [
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "spherical",
];

/// The value of the attribute `name="..."` in the text of one start tag.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!("{name}=");
    let mut rest = tag;
    while let Some(i) = rest.find(&key) {
        let before = rest[..i].chars().last();
        let after = &rest[i + key.len()..];
        if before.is_none_or(char::is_whitespace) {
            let quote = after.chars().next()?;
            if quote == '"' || quote == '\'' {
                let value = &after[1..];
                return value.find(quote).map(|end| &value[..end]);
            }
        }
        rest = after;
    }
    None
}

/// Parses a URDF document, naming the joint whose type is unknown (the parser's own message
/// names only the variant).
fn parse(xml: &str, element: &str) -> Result<urdf_rs::Robot> {
    for tag in xml.split("<joint").skip(1) {
        let Some(end) = tag.find('>') else { break };
        let tag = &tag[..end];
        if !tag.starts_with(char::is_whitespace) {
            continue;
        }
        if let Some(kind) = attribute(tag, "type") {
            if !JOINT_TYPES.contains(&kind) {
                let name = attribute(tag, "name").unwrap_or("?");
                return Err(urdf_error(
                    format!("joint \"{name}\""),
                    format!(
                        "its type \"{kind}\" is not a URDF joint type; valid: {}",
                        JOINT_TYPES.join(", ")
                    ),
                ));
            }
        }
    }
    urdf_rs::read_from_string(xml).map_err(|e| urdf_error(element, e.to_string()))
}

/// The serial chain from `base` to `tip` of a URDF document ([`chain_from_robot`]).
///
/// ```
/// use screwkin::prelude::*;
/// let xml = r#"<robot name="r"><link name="base"/><link name="tip"/>
///   <joint name="j" type="revolute"><parent link="base"/><child link="tip"/>
///   <origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
///   <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
/// let chain = screwkin::urdf::chain_from_str::<NalgebraF64>(xml, "base", "tip").unwrap();
/// assert_eq!((chain.dof(), chain.joints()[0].upper), (1, 1.0));
/// // The tip link's frame at zero: 0.5 m up.
/// assert_eq!(chain.home().translation().z, 0.5);
/// // A link the file does not declare is a typed error naming it.
/// assert!(screwkin::urdf::chain_from_str::<NalgebraF64>(xml, "base", "hand").is_err());
/// ```
pub fn chain_from_str<B: Backend>(xml: &str, base: &str, tip: &str) -> Result<Chain<B>> {
    chain_from_robot(&parse(xml, "document")?, base, tip)
}

/// The serial chain from `base` to `tip` of a URDF file ([`chain_from_robot`]); the path
/// as a `&str`, a `String` or a `Path`.
pub fn chain_from_file<B: Backend>(
    path: impl AsRef<std::path::Path>,
    base: &str,
    tip: &str,
) -> Result<Chain<B>> {
    let path = path.as_ref();
    let xml = std::fs::read_to_string(path)
        .map_err(|e| urdf_error(format!("file {}", path.display()), e.to_string()))?;
    let robot = parse(&xml, &format!("file {}", path.display()))?;
    chain_from_robot(&robot, base, tip)
}

/// The common case, on f64 with the nalgebra backend: no backend parameter to spell.
impl Chain<crate::backend::NalgebraF64> {
    /// The serial chain from `base` to `tip` of a URDF file ([`chain_from_file`]).
    ///
    /// ```
    /// use screwkin::prelude::*;
    /// let arm = ChainF64::from_urdf_file("examples/robots/arm6.urdf", "base", "tool").unwrap();
    /// assert_eq!(arm.dof(), 6);
    /// assert_eq!(arm.joints()[2].name, "elbow");
    /// // At zero the tool is straight above the base: 0.15 + 0.4 + 0.35 + 0.1 m.
    /// let p = *arm.fk_space(&[0.0; 6]).unwrap().translation();
    /// assert!((p.z - 1.0).abs() < 1e-12 && (p.y - 0.02).abs() < 1e-12);
    /// // An unknown link is a typed error naming it.
    /// let e = ChainF64::from_urdf_file("examples/robots/arm6.urdf", "base", "hand");
    /// assert!(e.unwrap_err().to_string().contains("hand"));
    /// ```
    pub fn from_urdf_file(
        path: impl AsRef<std::path::Path>,
        base: &str,
        tip: &str,
    ) -> Result<Self> {
        chain_from_file(path, base, tip)
    }

    /// The serial chain from `base` to `tip` of a URDF document ([`chain_from_str`]).
    pub fn from_urdf_str(xml: &str, base: &str, tip: &str) -> Result<Self> {
        chain_from_str(xml, base, tip)
    }
}

//! An SRS arm read from a URDF robot description (feature `urdf`, on by default). At the zero
//! pose the chain's joint axes, in the base link's frame, must be the DH model's lines: joint 1
//! `+Z` through the origin, 2 `+Y` and 3 `+Z` through the shoulder, 4 `−Y` through the elbow,
//! 5 `+Z`, 6 `+Y` and 7 `+Z` through the wrist centre, all three points on the base `Z` axis.
//! Then the chain's forward kinematics is the model's for the same joint values (a chain of
//! revolute joints is fixed by its axes' lines at zero and its tip's pose there); what is
//! left of the tip's pose becomes the tool.

use glam::{DAffine3, DMat3, DVec3, EulerRot};

use super::{affine_is_finite, Srs, SrsError, UrdfError};

/// How far (radians or metres) an axis may be from the model's line.
const TOLERANCE: f64 = 1e-6;

/// The model's axis directions at the zero pose.
const AXES: [DVec3; 7] = [DVec3::Z, DVec3::Y, DVec3::Z, DVec3::NEG_Y, DVec3::Z, DVec3::Y, DVec3::Z];

/// A joint's transform from its parent link: URDF's `xyz` and `rpy` (`Rz(yaw) Ry(pitch) Rx(roll)`).
fn origin(pose: &urdf_rs::Pose) -> DAffine3 {
    let [x, y, z] = pose.xyz.0;
    let [roll, pitch, yaw] = pose.rpy.0;
    DAffine3 { matrix3: DMat3::from_euler(EulerRot::ZYX, yaw, pitch, roll), translation: DVec3::new(x, y, z) }
}

/// The distance between the lines `p + t·a` and `q + s·b` (unit directions), and the point of
/// the first nearest the second.
fn lines(p: DVec3, a: DVec3, q: DVec3, b: DVec3) -> (f64, DVec3) {
    let c = a.cross(b);
    let w = q - p;
    if c.length_squared() < 1e-24 {
        return (w.cross(a).length(), p);
    }
    let t = w.cross(b).dot(c) / c.length_squared();
    (w.dot(c).abs() / c.length(), p + t * a)
}

/// The distance of the point `x` from the line `p + t·a` (unit `a`).
fn point_line(x: DVec3, p: DVec3, a: DVec3) -> f64 {
    (x - p).cross(a).length()
}

impl Srs {
    /// The SRS arm of the chain from `base_link` to `tip_link` in a URDF: seven revolute
    /// joints (fixed joints between them are folded in), whose axes at the zero pose are the DH
    /// model's (see [`Srs`]): joints 1–3 meeting in the shoulder, 5–7 in the wrist centre, joint
    /// 4 crossing the shoulder→wrist line, all on the base's `Z` axis. The lengths come from
    /// those points, the limits from the joints' `<limit>` (a `continuous` joint gets ±π), and
    /// the tip's pose beyond the DH flange becomes the tool (`None` when it is the flange).
    ///
    /// Errors name the joint and the number that breaks the model:
    /// [`UrdfError::AxisDirection`], [`UrdfError::NotSpherical`]; and
    /// [`UrdfError::Parse`], [`UrdfError::UnknownLink`], [`UrdfError::NoChain`],
    /// [`UrdfError::NotRevolute`], [`UrdfError::JointCount`], [`UrdfError::Srs`].
    ///
    /// ```
    /// let urdf = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/iiwa7.urdf")).unwrap();
    /// let arm = ik::Srs::from_urdf(&urdf, "iiwa_link_0", "iiwa_link_ee")?;
    /// let preset = ik::Srs::kuka_iiwa7();
    /// assert!((arm.shoulder_elbow - preset.shoulder_elbow).abs() < 1e-12);
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// assert!(arm.forward(&q).translation.distance(preset.forward(&q).translation) < 1e-12);
    /// # Ok::<(), ik::UrdfError>(())
    /// ```
    pub fn from_urdf(urdf: &str, base_link: &str, tip_link: &str) -> Result<Srs, UrdfError> {
        let robot = urdf_rs::read_from_string(urdf).map_err(|e| UrdfError::Parse(e.to_string()))?;
        for link in [base_link, tip_link] {
            if !robot.links.iter().any(|l| l.name == link) {
                return Err(UrdfError::UnknownLink(link.into()));
            }
        }
        // From the tip up to the base, then reversed.
        let mut chain = Vec::new();
        let mut link = tip_link;
        while link != base_link {
            let Some(joint) = robot.joints.iter().find(|j| j.child.link == link) else {
                return Err(UrdfError::NoChain { base: base_link.into(), tip: tip_link.into() });
            };
            if chain.len() > robot.joints.len() {
                return Err(UrdfError::NoChain { base: base_link.into(), tip: tip_link.into() });
            }
            chain.push(joint);
            link = &joint.parent.link;
        }
        chain.reverse();

        // Each revolute joint's axis (a line) in the base frame at the zero pose.
        let mut frame = DAffine3::IDENTITY;
        let mut axes = Vec::new();
        for joint in chain {
            frame *= origin(&joint.origin);
            let limits = match joint.joint_type {
                urdf_rs::JointType::Fixed => continue,
                urdf_rs::JointType::Revolute => (joint.limit.lower, joint.limit.upper),
                urdf_rs::JointType::Continuous => (-core::f64::consts::PI, core::f64::consts::PI),
                _ => return Err(UrdfError::NotRevolute { joint: joint.name.clone() }),
            };
            let direction = (frame.matrix3 * DVec3::from_array(joint.axis.xyz.0)).normalize_or_zero();
            axes.push((joint.name.as_str(), frame.translation, direction, limits));
        }
        if axes.len() != 7 || !affine_is_finite(&frame) {
            return Err(UrdfError::JointCount { found: axes.len() });
        }
        for (i, &(name, _, direction, _)) in axes.iter().enumerate() {
            let angle = direction.angle_between(AXES[i]);
            if angle.is_nan() || angle > TOLERANCE {
                return Err(UrdfError::AxisDirection { joint: name.into(), angle });
            }
        }
        let not_spherical = |i: usize, distance: f64| {
            if distance <= TOLERANCE {
                Ok(())
            } else {
                Err(UrdfError::NotSpherical { joint: axes[i].0.into(), distance })
            }
        };
        let line = |i: usize| (axes[i].1, AXES[i]);
        // Joint 1 is the base's Z axis; the shoulder is where joint 2 crosses it.
        not_spherical(0, point_line(DVec3::ZERO, axes[0].1, AXES[0]))?;
        let (distance, shoulder) = lines(DVec3::ZERO, DVec3::Z, line(1).0, line(1).1);
        not_spherical(1, distance)?;
        not_spherical(2, point_line(shoulder, line(2).0, line(2).1))?;
        let (distance, elbow) = lines(DVec3::ZERO, DVec3::Z, line(3).0, line(3).1);
        not_spherical(3, distance)?;
        // Joint 5 is the base's Z axis again at the zero pose; the wrist is where 6 crosses it.
        not_spherical(4, point_line(DVec3::ZERO, line(4).0, line(4).1))?;
        let (distance, wrist) = lines(DVec3::ZERO, DVec3::Z, line(5).0, line(5).1);
        not_spherical(5, distance)?;
        not_spherical(6, point_line(wrist, line(6).0, line(6).1))?;

        let flange_height = frame.translation.z;
        let mut limits = [(0.0, 0.0); 7];
        for (limit, axis) in limits.iter_mut().zip(&axes) {
            *limit = axis.3;
        }
        let srs = Srs::new(shoulder.z, elbow.z - shoulder.z, wrist.z - elbow.z, flange_height - wrist.z);
        let srs = srs.with_limits(limits).map_err(|error| match error {
            SrsError::InvalidLimits { joint } => UrdfError::Srs { joint: axes[joint - 1].0.into(), error },
            _ => UrdfError::Srs { joint: axes[0].0.into(), error },
        })?;
        srs.check().map_err(|error| {
            // The joint at the segment's far end.
            let joint = match error {
                SrsError::InvalidLength { segment: "base_shoulder", .. } => 1,
                SrsError::InvalidLength { segment: "shoulder_elbow", .. } => 3,
                SrsError::InvalidLength { segment: "elbow_wrist", .. } => 5,
                _ => 6,
            };
            UrdfError::Srs { joint: axes[joint].0.into(), error }
        })?;
        // The DH flange at the zero pose is the base frame moved up to the tip's height; the
        // tip's pose beyond it is the tool.
        let flange = DAffine3::from_translation(DVec3::new(0.0, 0.0, flange_height));
        let tool = super::rigid_inverse(&flange) * frame;
        let identity = tool.translation.length() <= 1e-12 && tool.matrix3.abs_diff_eq(DMat3::IDENTITY, 1e-12);
        Ok(if identity { srs } else { srs.with_tool(tool) })
    }
}

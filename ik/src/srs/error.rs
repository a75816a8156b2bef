//! The typed answers of the SRS solver ([`SrsError`]) and of [`Srs::from_urdf`](crate::Srs::from_urdf)
//! ([`UrdfError`]).

use core::fmt;

/// Why an SRS arm, a pose or a joint vector was rejected. Every number is in metres or radians.
///
/// ```
/// use glam::{DAffine3, DVec3};
/// let arm = ik::Srs::kuka_iiwa7();
/// let far = DAffine3::from_translation(DVec3::new(0.0, 0.0, 3.0));
/// let error = arm.solve(far, 0.0, ik::Configuration::new(true, true, true)).unwrap_err();
/// let ik::SrsError::Unreachable { distance, min, max } = error else { panic!("{error}") };
/// assert!((distance - 2.534).abs() < 1e-12 && min == 0.0 && (max - 0.8).abs() < 1e-12);
/// assert!(error.to_string().contains("out of reach"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SrsError {
    /// A pose's coordinates, an arm angle or a joint angle is NaN or infinite.
    NonFinite,
    /// The pose's (or the tool's) rotation is not orthonormal with determinant +1: `deviation`
    /// is the largest of `|RᵀR − I|`'s entries and `|det R − 1|` (the bound is 1e-9).
    NotOrthonormal {
        /// The largest deviation found.
        deviation: f64,
    },
    /// The wrist centre is outside the shell the upper arm and forearm reach:
    /// `|d_se − d_ew| ≤ distance ≤ d_se + d_ew` (relative tolerance 1e-10).
    Unreachable {
        /// The wrist centre's distance from the shoulder.
        distance: f64,
        /// `|d_se − d_ew|`.
        min: f64,
        /// `d_se + d_ew`.
        max: f64,
    },
    /// No arm angle puts every joint inside its limits, for this pose and configuration (or
    /// for every configuration, from `solve_nearest`).
    NoFeasibleArmAngle,
    /// The solution for the arm angle asked for puts a joint outside its limits. `joint` is
    /// 1-based (θ1 … θ7), `angle` the joint's value there.
    OutsideLimits {
        /// The joint, 1 to 7.
        joint: usize,
        /// Its angle in radians.
        angle: f64,
    },
    /// A joint's limits are not finite or have `min > max`. `joint` is 1-based.
    InvalidLimits {
        /// The joint, 1 to 7.
        joint: usize,
    },
    /// A segment length is zero, negative or not finite.
    InvalidLength {
        /// The field: `"base_shoulder"`, `"shoulder_elbow"`, `"elbow_wrist"` or `"wrist_flange"`.
        segment: &'static str,
        /// Its value.
        length: f64,
    },
}

impl fmt::Display for SrsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SrsError::NonFinite => write!(f, "a pose coordinate or an angle is NaN or infinite"),
            SrsError::NotOrthonormal { deviation } => {
                write!(f, "the rotation is not orthonormal (deviation {deviation})")
            }
            SrsError::Unreachable { distance, min, max } => write!(
                f,
                "wrist centre at distance {distance} from the shoulder is out of reach: the arm reaches from {min} to {max}"
            ),
            SrsError::NoFeasibleArmAngle => write!(f, "no arm angle keeps every joint inside its limits"),
            SrsError::OutsideLimits { joint, angle } => {
                write!(f, "joint {joint} would be at {angle} rad, outside its limits")
            }
            SrsError::InvalidLimits { joint } => write!(f, "joint {joint}'s limits are not finite or min > max"),
            SrsError::InvalidLength { segment, length } => {
                write!(f, "segment length {segment} = {length} is not finite and positive")
            }
        }
    }
}

impl core::error::Error for SrsError {}

/// Why a URDF chain could not be read as an SRS arm ([`Srs::from_urdf`](crate::Srs::from_urdf)).
/// Joints are named as in the file; distances are in metres, angles in radians.
///
/// ```
/// let error = ik::UrdfError::NotSpherical { joint: "a3".into(), distance: 0.01 };
/// assert!(error.to_string().contains("a3"));
/// ```
#[cfg(feature = "urdf")]
#[derive(Clone, Debug, PartialEq)]
pub enum UrdfError {
    /// The file could not be parsed (urdf-rs's message).
    Parse(String),
    /// No link of this name.
    UnknownLink(String),
    /// The tip link is not below the base link.
    NoChain {
        /// The base link asked for.
        base: String,
        /// The tip link asked for.
        tip: String,
    },
    /// The chain has a movable joint that is neither revolute nor fixed.
    NotRevolute {
        /// The joint.
        joint: String,
    },
    /// The chain has `found` revolute joints, not seven.
    JointCount {
        /// How many revolute joints the chain has.
        found: usize,
    },
    /// A joint's axis at the zero pose is not the direction the SRS model has there (base
    /// `+Z, +Y, +Z, −Y, +Z, +Y, +Z` for joints 1 to 7): `angle` between the two.
    AxisDirection {
        /// The joint.
        joint: String,
        /// The angle between its axis and the model's.
        angle: f64,
    },
    /// A joint's axis misses the point it must pass through: joint 1 the base origin, joints 2
    /// and 3 the shoulder (where joints 1 and 2 meet), joint 4 the shoulder→wrist line, joints
    /// 5 to 7 the wrist centre (where joints 5 and 6 meet), all on the base Z axis at the zero
    /// pose; `distance` is by how much.
    NotSpherical {
        /// The joint.
        joint: String,
        /// The distance between its axis and the point.
        distance: f64,
    },
    /// The lengths or limits read do not make an SRS arm.
    Srs {
        /// The joint (for limits) or the segment's end joint.
        joint: String,
        /// The arm's error.
        error: SrsError,
    },
}

#[cfg(feature = "urdf")]
impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UrdfError::Parse(message) => write!(f, "the URDF could not be parsed: {message}"),
            UrdfError::UnknownLink(link) => write!(f, "the URDF has no link {link:?}"),
            UrdfError::NoChain { base, tip } => write!(f, "link {tip:?} is not below link {base:?}"),
            UrdfError::NotRevolute { joint } => write!(f, "joint {joint:?} is neither revolute nor fixed"),
            UrdfError::JointCount { found } => write!(f, "the chain has {found} revolute joints, not 7"),
            UrdfError::AxisDirection { joint, angle } => {
                write!(f, "joint {joint:?}'s axis is {angle} rad off the SRS model's direction")
            }
            UrdfError::NotSpherical { joint, distance } => {
                write!(f, "joint {joint:?}'s axis misses the point it must pass through by {distance} m")
            }
            UrdfError::Srs { joint, error } => write!(f, "at joint {joint:?}: {error}"),
        }
    }
}

#[cfg(feature = "urdf")]
impl core::error::Error for UrdfError {}

//! The typed answer to an input the solver cannot solve.

use core::fmt;

/// Why an arm or a target was rejected.
///
/// ```
/// use glam::Vec3;
/// let arm = ik::Arm::new(1.4, 1.3).unwrap();
/// let error = arm.solve(Vec3::new(0.0, 0.0, 5.0), 0.0).unwrap_err();
/// let ik::IkError::Unreachable { distance, min, max } = error else { panic!("{error}") };
/// assert!((distance - 5.0).abs() < 1e-5 && (min - 0.1).abs() < 1e-6 && (max - 2.7).abs() < 1e-6);
/// assert!(error.to_string().contains("out of reach"));
/// assert_eq!(arm.solve(Vec3::NAN, 0.0), Err(ik::IkError::NonFinite));
/// assert_eq!(ik::Arm::new(-1.0, 1.0).unwrap_err(), ik::IkError::InvalidLength);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum IkError {
    /// The wrist target lies outside the reachable shell `|L1 − L2| ≤ |pw| ≤ L1 + L2`, by more
    /// than the boundary tolerance (see [`crate::Arm::solve`]). Distances are in the arm's
    /// units, widened to `f64` (from `f32` by their shortest decimal form).
    Unreachable {
        /// `|pw|`, the target's distance from the shoulder.
        distance: f64,
        /// `|L1 − L2|`, the closest reachable distance.
        min: f64,
        /// `L1 + L2`, the farthest reachable distance.
        max: f64,
    },
    /// A target coordinate, swivel angle or hand rotation is NaN or infinite.
    NonFinite,
    /// An arm length is not finite and positive (or the two lengths add up to infinity).
    InvalidLength,
    /// The hand rotation given to `solve_hand` is the zero quaternion.
    InvalidRotation,
    /// One segment is shorter than the arm's rounding error: below `MIN_RATIO` of `L1 + L2`
    /// (1e-4 for `Arm`, 1e-10 for `DArm`), where no elbow position can be computed.
    DegenerateArm,
    /// A two-bone job's `mid_axis` is not unit length (to 1e-3).
    InvalidAxis,
    /// Joint limits out of their domain: an elbow range not within [0, π] or reversed, a cone
    /// with a zero axis or a half angle outside [0, π], a twist range not within [−π, π].
    InvalidLimits,
    /// No swivel satisfies the joint limits for this target (the elbow's bend at its distance
    /// is outside the elbow's range, or the shoulder limits exclude every swivel).
    OutsideLimits,
    /// A two-bone job's bone has zero length, or a joint matrix is singular (its rotation
    /// cannot be read).
    DegenerateBone,
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::Unreachable { distance, min, max } => write!(
                f,
                "wrist target at distance {distance} from the shoulder is out of reach: the arm reaches from {min} to {max}"
            ),
            IkError::NonFinite => write!(f, "an input of the solver is NaN or infinite"),
            IkError::InvalidLength => write!(f, "arm lengths must be finite and positive"),
            IkError::InvalidRotation => write!(f, "the hand rotation is the zero quaternion"),
            IkError::DegenerateArm => {
                write!(f, "one arm segment is too short relative to the other for the solver's precision")
            }
            IkError::InvalidAxis => write!(f, "the mid joint's hinge axis is not a unit vector"),
            IkError::InvalidLimits => write!(f, "the joint limits are outside their domain"),
            IkError::OutsideLimits => write!(f, "no swivel angle satisfies the joint limits for this target"),
            IkError::DegenerateBone => {
                write!(f, "a bone of the chain has zero length, or a joint matrix is singular")
            }
        }
    }
}

impl core::error::Error for IkError {}

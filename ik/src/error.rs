//! The typed answer to an input the solver cannot solve.

use core::fmt;

/// Why an arm or a target was rejected.
///
/// ```
/// use glam::Vec3;
/// let arm = ik::Arm::new(1.4, 1.3).unwrap();
/// let error = arm.solve(Vec3::new(0.0, 0.0, 5.0), 0.0).unwrap_err();
/// assert_eq!(error, ik::IkError::Unreachable { distance: 5.0, min: 0.10000002384185791, max: 2.700000047683716 });
/// assert_eq!(arm.solve(Vec3::NAN, 0.0), Err(ik::IkError::NonFinite));
/// assert_eq!(ik::Arm::new(-1.0, 1.0).unwrap_err(), ik::IkError::InvalidLength);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IkError {
    /// The wrist target lies outside the reachable shell `|L1 − L2| ≤ |pw| ≤ L1 + L2`, by more
    /// than the boundary tolerance (see [`crate::Arm::solve`]). Distances are in the arm's
    /// units, widened to `f64`.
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
    /// An arm length is not finite and positive.
    InvalidLength,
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
        }
    }
}

impl std::error::Error for IkError {}

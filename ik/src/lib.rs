//! Analytic inverse kinematics of a human-like arm, written in conformal geometric algebra.
//!
//! This is the algorithm of Hildenbrand, Fontijne, Wang, Alexa and Dorst, *Competitive
//! runtime performance for inverse kinematics algorithms using conformal geometric algebra*
//! (Eurographics 2006), written with the [`cga!`](cga_core::cga) macro so that the source reads
//! like the paper's listing and compiles to straight-line scalar code. It returns `glam`
//! quaternions, and every input is either solved or answered with a typed [`IkError`] —
//! never NaN.
//!
//! ```
//! use glam::Vec3;
//!
//! let arm = ik::Arm::new(1.4, 1.3)?;                    // upper arm L1, forearm L2
//! let target = Vec3::new(1.1, 1.1, 1.1);
//! let pose = arm.solve(target, std::f32::consts::PI)?;  // wrist target, swivel angle
//! let (elbow, wrist) = arm.forward(&pose);
//! assert!(wrist.distance(target) < 1e-5);
//! assert!((elbow.length() - 1.4).abs() < 1e-5);
//! # Ok::<(), ik::IkError>(())
//! ```
//!
//! # Conventions
//!
//! - The shoulder is at the origin. In the zero pose the arm lies along `+Z`: the elbow at
//!   `L1·Z`, the wrist at `(L1 + L2)·Z`.
//! - The elbow is a hinge about the upper arm's local `+X`: `elbow =
//!   Quat::from_rotation_x(θ4)` with the bend `θ4 ∈ [0, π]` (0 = straight).
//! - Forward kinematics: `elbow_pos = shoulder * (L1·Z)`,
//!   `wrist_pos = elbow_pos + (shoulder * elbow) * (L2·Z)` ([`Arm::forward`]).
//! - Swivel 0 puts the elbow on the side of `+Z` (`+Z` projected onto the plane of the elbow
//!   circle); a positive swivel turns the elbow right-handed about the shoulder→wrist
//!   direction. For targets on the Z axis, where `+Z` has no projection, the reference is `+Y`.
//! - Quaternions are unit length with `w ≥ 0`.
// Unsafe code is denied everywhere but in the batch's AVX lanes (`batch/avx.rs`), where the
// criterion benchmark shows the need: 2.2× `solve`'s throughput on wide's SSE lanes, 5× on AVX.
#![deny(unsafe_code)]
#![warn(missing_docs)]

mod arm;
mod batch;
mod error;
mod kernel;
mod limits;
mod precision;
mod sin_cos;
mod solver;
mod two_bone;

pub use crate::kernel::EXPANSION;
pub use batch::BatchError;
pub use error::IkError;
pub use limits::{Cone, DCone, DJointLimits, DLimitedPose, JointLimits, LimitedPose, SwivelRanges};
pub use solver::{solve, solve_f64, Arm, ArmPose, ArmPose7, DArm, DArmPose, DArmPose7};
pub use two_bone::{DTwoBoneCorrection, DTwoBoneIk, TwoBoneCorrection, TwoBoneIk};

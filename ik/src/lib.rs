#![doc = include_str!("../docs/guide.md")]
// Unsafe code is denied everywhere but where it is argued: the batch's AVX lanes
// (`batch/avx/`, where the criterion benchmarks show the need) and `ArmPose`'s and
// `TwoBoneIk`'s `Pod` impls (`arm/mod.rs`, `two_bone/mod.rs`: bytemuck's derive takes no
// generic struct).
#![deny(unsafe_code)]
#![warn(missing_docs)]
#![cfg_attr(not(any(feature = "std", test)), no_std)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("ik needs its `std` feature or, without `std`, its `libm` feature for the float functions");

mod arm;
mod batch;
mod error;
mod float;
mod glue;
mod kernel;
mod limits;
mod real;
mod sin_cos;
mod srs;
mod two_bone;

pub mod generic {
    //! The solvers as generic types over the precision, [`Real`](crate::Real): one
    //! implementation each, named at the crate root for `f32` and `f64` as glam names its
    //! twins (`ik::Arm` is `Arm<f32>`, `ik::DArm` is `Arm<f64>`). Generic code over the
    //! precision names them here.
    //!
    //! ```
    //! fn wrist<T: ik::Real>(arm: &ik::generic::Arm<T>, pose: &ik::generic::ArmPose<T::Quat>) -> T::Vec3 {
    //!     arm.forward(pose).1
    //! }
    //! let arm = ik::DArm::new(1.4, 1.3)?;
    //! let target = glam::DVec3::new(1.1, 1.1, 1.1);
    //! assert!(wrist(&arm, &arm.solve(target, 0.5)?).abs_diff_eq(target, 1e-12));
    //! # Ok::<(), ik::IkError>(())
    //! ```
    pub use crate::arm::{Arm, ArmPose, ArmPose7};
    pub use crate::limits::{Cone, JointLimits, LimitedPose};
    pub use crate::two_bone::{TwoBoneCorrection, TwoBoneIk};
}

pub use crate::kernel::EXPANSION;
#[allow(deprecated)]
pub use arm::{dsolve, solve, solve_f64};
pub use batch::{BatchError, BestLanes};
pub use error::IkError;
pub use limits::SwivelRanges;
pub use real::Real;
#[cfg(feature = "urdf")]
pub use srs::UrdfError;
pub use srs::{ArmAngles, Configuration, Srs, SrsBatchError, SrsError};
pub use two_bone::BestJobLanes;

/// The `f32` arm solver (see [`generic::Arm`] for its methods).
pub type Arm = generic::Arm<f32>;
/// The `f64` arm solver (see [`generic::Arm`] for its methods).
pub type DArm = generic::Arm<f64>;
/// A solved `f32` arm's joint rotations, `glam::Quat`s (see [`generic::ArmPose`]).
pub type ArmPose = generic::ArmPose<glam::Quat>;
/// A solved `f64` arm's joint rotations, `glam::DQuat`s (see [`generic::ArmPose`]).
pub type DArmPose = generic::ArmPose<glam::DQuat>;
/// A full 7-DOF `f32` pose from [`Arm::solve_hand`](generic::Arm::solve_hand) (see [`generic::ArmPose7`]).
pub type ArmPose7 = generic::ArmPose7<glam::Quat>;
/// A full 7-DOF `f64` pose (see [`generic::ArmPose7`]).
pub type DArmPose7 = generic::ArmPose7<glam::DQuat>;
/// Joint limits of an `f32` arm (see [`generic::JointLimits`]).
pub type JointLimits = generic::JointLimits<glam::Vec3, f32>;
/// Joint limits of an `f64` arm (see [`generic::JointLimits`]).
pub type DJointLimits = generic::JointLimits<glam::DVec3, f64>;
/// A cone of `f32` shoulder directions (see [`generic::Cone`]).
pub type Cone = generic::Cone<glam::Vec3, f32>;
/// A cone of `f64` shoulder directions (see [`generic::Cone`]).
pub type DCone = generic::Cone<glam::DVec3, f64>;
/// An `f32` pose solved within joint limits (see [`generic::LimitedPose`]).
pub type LimitedPose = generic::LimitedPose<glam::Quat, f32>;
/// An `f64` pose solved within joint limits (see [`generic::LimitedPose`]).
pub type DLimitedPose = generic::LimitedPose<glam::DQuat, f64>;
/// The `f32` two-bone job, glam's `Mat4`s and `Vec3`s (see [`generic::TwoBoneIk`]).
pub type TwoBoneIk = generic::TwoBoneIk<glam::Mat4, glam::Vec3, f32>;
/// The `f64` two-bone job, glam's `DMat4`s and `DVec3`s (see [`generic::TwoBoneIk`]).
pub type DTwoBoneIk = generic::TwoBoneIk<glam::DMat4, glam::DVec3, f64>;
/// An `f32` two-bone job's corrections, `glam::Quat`s (see [`generic::TwoBoneCorrection`]).
pub type TwoBoneCorrection = generic::TwoBoneCorrection<glam::Quat>;
/// An `f64` two-bone job's corrections, `glam::DQuat`s (see [`generic::TwoBoneCorrection`]).
pub type DTwoBoneCorrection = generic::TwoBoneCorrection<glam::DQuat>;

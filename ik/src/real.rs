//! The two precisions every solver is written once for.
//!
//! Each solver is one generic type over [`Real`] (in `ik::generic`), named at the crate
//! root for both precisions the way glam names its twins: `Arm` and `DArm`, `ArmPose` and
//! `DArmPose`, and so on.

use core::fmt::{Debug, Display};
use core::ops::{Add, Mul, Neg, Sub};

use cga_core::Scalar;
use glam::{DMat4, DQuat, DVec3, DVec4, Mat4, Quat, Vec3, Vec3A, Vec4};

use crate::glue::{Matrix4, Quaternion, Vector3, Vector4};

mod sealed {
    /// Only `f32` and `f64` are [`super::Real`].
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// `f32` or `f64`: the precision of a solver, with the glam types it takes and returns.
///
/// Sealed: implemented for exactly these two. Generic code over the precision names the
/// solvers through `ik::generic`:
///
/// ```
/// fn reach_of<T: ik::Real>(arm: &ik::generic::Arm<T>) -> T {
///     arm.reach().1
/// }
/// assert_eq!(reach_of(&ik::Arm::new(1.0, 2.0)?), 3.0);
/// assert_eq!(reach_of(&ik::DArm::new(1.0, 2.0)?), 3.0);
/// # Ok::<(), ik::IkError>(())
/// ```
pub trait Real: sealed::Sealed + Scalar + PartialOrd + Default + Into<f64> + Display + Debug + Send + Sync {
    /// `glam::Vec3` for `f32`, `glam::DVec3` for `f64`.
    type Vec3: Copy
        + Debug
        + PartialEq
        + Send
        + Sync
        + From<[Self; 3]>
        + Into<[Self; 3]>
        + Add<Output = Self::Vec3>
        + Sub<Output = Self::Vec3>
        + Mul<Self, Output = Self::Vec3>
        + Vector3<Self>;
    /// `glam::Quat` for `f32`, `glam::DQuat` for `f64`.
    type Quat: Copy
        + Debug
        + PartialEq
        + Send
        + Sync
        + Into<[Self; 4]>
        + Mul<Output = Self::Quat>
        + Mul<Self::Vec3, Output = Self::Vec3>
        + Neg<Output = Self::Quat>
        + Quaternion<Self, Self::Vec3, Self::Vec3A, Self::Vec4>;
    /// `glam::Mat4` for `f32`, `glam::DMat4` for `f64`.
    type Mat4: Copy + Debug + PartialEq + Send + Sync + Matrix4<Self, Self::Vec4, Self::Vec3>;
    /// The 3-vector the solvers compute in: `glam::Vec3A` (SIMD) for `f32`, `glam::DVec3` for
    /// `f64`.
    #[doc(hidden)]
    type Vec3A: Vector3<Self> + From<Self::Vec3> + Into<Self::Vec3>;
    /// `glam::Vec4` for `f32`, `glam::DVec4` for `f64`.
    #[doc(hidden)]
    type Vec4: Vector4<Self, Self::Vec3A>;

    /// The crate root's name of the arm of this precision, `"Arm"` or `"DArm"`.
    #[doc(hidden)]
    const ARM: &'static str;
    /// The boundary tolerance, relative to `L1 + L2` (16 machine epsilons).
    #[doc(hidden)]
    const TOLERANCE: Self;
    /// How close to the shoulder a wrist counts as at it, in units of `L1 + L2`.
    #[doc(hidden)]
    const ZERO_WRIST: Self;
    /// How close to the Z axis a target counts as on it (relative to its distance).
    #[doc(hidden)]
    const AXIS: Self;
    /// The shortest segment the solver accepts, relative to `L1 + L2`.
    #[doc(hidden)]
    const MIN_RATIO: Self;
    /// The largest angle whose sine and cosine [`Self::swivel_sin_cos`] computes by the
    /// crate's polynomials (beyond it, the standard library's).
    #[doc(hidden)]
    const SIN_COS_LIMIT: Self;
    /// The two-bone job's distances below this fraction of the chain's length count as 0.
    #[doc(hidden)]
    const TINY: Self;
    /// A direction whose component across the two-bone job's target line is below this
    /// fraction of its length counts as along the line.
    #[doc(hidden)]
    const PARALLEL: Self;
    /// The smallest positive normal number.
    #[doc(hidden)]
    const MIN_POSITIVE: Self;
    /// The largest finite number.
    #[doc(hidden)]
    const MAX: Self;
    /// Neither infinite nor NaN.
    #[doc(hidden)]
    fn is_finite(self) -> bool;
    /// `self` with its sign bit flipped where `sign`'s is set (`-0` included): no branch.
    #[doc(hidden)]
    fn flip_sign_by(self, sign: Self) -> Self;
    /// The sine and cosine: the polynomials the batch's lanes use (no library call, nothing
    /// spilled around one) up to [`Self::SIN_COS_LIMIT`], the standard library beyond.
    #[doc(hidden)]
    fn swivel_sin_cos(self) -> (Self, Self);
    /// [`Self::swivel_sin_cos`] for `|self| ≤ SIN_COS_LIMIT`: the polynomials, no branch.
    #[doc(hidden)]
    fn swivel_sin_cos_within_limit(self) -> (Self, Self);
    /// `Quat::from_array`.
    #[doc(hidden)]
    fn quat(xyzw: [Self; 4]) -> Self::Quat;
    /// glam's `Vec3::try_normalize`.
    #[doc(hidden)]
    fn try_normalize(v: Self::Vec3) -> Option<Self::Vec3>;
    /// glam's `Quat::normalize`.
    #[doc(hidden)]
    fn normalize(q: Self::Quat) -> Self::Quat;
    /// glam's `Quat::conjugate`.
    #[doc(hidden)]
    fn conjugate(q: Self::Quat) -> Self::Quat;
    /// glam's `Vec3::reject_from_normalized`.
    #[doc(hidden)]
    fn reject_from_normalized(v: Self::Vec3, axis: Self::Vec3) -> Self::Vec3;
    /// glam's `Vec3::cross`.
    #[doc(hidden)]
    fn cross(a: Self::Vec3, b: Self::Vec3) -> Self::Vec3;
    /// glam's `Vec3::length`.
    #[doc(hidden)]
    fn length(v: Self::Vec3) -> Self;
    /// glam's `Quat::is_finite`.
    #[doc(hidden)]
    fn is_finite_quat(q: Self::Quat) -> bool;
    /// The standard library's `clamp`.
    #[doc(hidden)]
    fn clamp(self, min: Self, max: Self) -> Self;
    /// The standard library's `powi`.
    #[doc(hidden)]
    fn powi(self, n: i32) -> Self;
    /// The standard library's `sin_cos`.
    #[doc(hidden)]
    fn sin_cos(self) -> (Self, Self);
    /// The standard library's `copysign`.
    #[doc(hidden)]
    fn copysign(self, sign: Self) -> Self;
    /// A two-bone job's numbers in groups of four (a cast: the job is `Pod`).
    #[doc(hidden)]
    fn two_bone_quads(job: &crate::generic::TwoBoneIk<Self::Mat4, Self::Vec3, Self>) -> &[[Self; 4]; 15];
}

macro_rules! real {
    ($t:ident, $Vec3:ident, $Quat:ident, $Mat4:ident, $Vec3A:ident, $Vec4:ident, $arm:literal,
        tolerance: $tolerance:expr, zero_wrist: $zero_wrist:expr, axis: $axis:expr, min_ratio: $min_ratio:expr,
        tiny: $tiny:expr, parallel: $parallel:expr, sin_cos: $sin_cos:path, sin_cos_limit: $sin_cos_limit:expr) => {
        impl Real for $t {
            type Vec3 = $Vec3;
            type Quat = $Quat;
            type Mat4 = $Mat4;
            type Vec3A = $Vec3A;
            type Vec4 = $Vec4;
            const ARM: &'static str = $arm;
            const TOLERANCE: $t = $tolerance;
            const ZERO_WRIST: $t = $zero_wrist;
            const AXIS: $t = $axis;
            const MIN_RATIO: $t = $min_ratio;
            const SIN_COS_LIMIT: $t = $sin_cos_limit;
            const TINY: $t = $tiny;
            const PARALLEL: $t = $parallel;
            const MIN_POSITIVE: $t = <$t>::MIN_POSITIVE;
            const MAX: $t = <$t>::MAX;
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline(always)]
            fn flip_sign_by(self, sign: Self) -> Self {
                <$t>::from_bits(self.to_bits() ^ (sign.to_bits() & (-0.0 as $t).to_bits()))
            }
            #[inline(always)]
            fn swivel_sin_cos(self) -> (Self, Self) {
                if self.abs() <= $sin_cos_limit {
                    $sin_cos(self)
                } else {
                    self.sin_cos()
                }
            }
            #[inline(always)]
            fn swivel_sin_cos_within_limit(self) -> (Self, Self) {
                $sin_cos(self)
            }
            #[inline(always)]
            fn quat(xyzw: [$t; 4]) -> $Quat {
                $Quat::from_array(xyzw)
            }
            #[inline(always)]
            fn try_normalize(v: $Vec3) -> Option<$Vec3> {
                v.try_normalize()
            }
            #[inline(always)]
            fn normalize(q: $Quat) -> $Quat {
                q.normalize()
            }
            #[inline(always)]
            fn conjugate(q: $Quat) -> $Quat {
                q.conjugate()
            }
            #[inline(always)]
            fn reject_from_normalized(v: $Vec3, axis: $Vec3) -> $Vec3 {
                v.reject_from_normalized(axis)
            }
            #[inline(always)]
            fn cross(a: $Vec3, b: $Vec3) -> $Vec3 {
                a.cross(b)
            }
            #[inline(always)]
            fn length(v: $Vec3) -> $t {
                v.length()
            }
            #[inline(always)]
            fn is_finite_quat(q: $Quat) -> bool {
                q.is_finite()
            }
            #[inline(always)]
            fn clamp(self, min: $t, max: $t) -> $t {
                <$t>::clamp(self, min, max)
            }
            #[inline(always)]
            fn powi(self, n: i32) -> $t {
                crate::float::Float::powi(self, n)
            }
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                crate::float::Float::sin_cos(self)
            }
            #[inline(always)]
            fn copysign(self, sign: $t) -> $t {
                <$t>::copysign(self, sign)
            }
            #[inline(always)]
            fn two_bone_quads(job: &crate::generic::TwoBoneIk<$Mat4, $Vec3, $t>) -> &[[$t; 4]; 15] {
                bytemuck::cast_ref(job)
            }
        }
    };
}

// The two precisions' constants and glam types: the one place where f32 and f64 differ.
// (The solvers compute `f32` in `Vec3A`, glam's SIMD 3-vector, and `f64` in `DVec3`.)
real!(f32, Vec3, Quat, Mat4, Vec3A, Vec4, "Arm", tolerance: 16.0 * f32::EPSILON, zero_wrist: 1e-7, axis: 1e-12,
    min_ratio: 1e-4, tiny: 1e-6, parallel: 1e-4, sin_cos: crate::sin_cos::sin_cos_f32,
    sin_cos_limit: crate::sin_cos::F32_LIMIT);
real!(f64, DVec3, DQuat, DMat4, DVec3, DVec4, "DArm", tolerance: 16.0 * f64::EPSILON, zero_wrist: 1e-13,
    axis: 1e-30, min_ratio: 1e-10, tiny: 1e-12, parallel: 1e-9, sin_cos: crate::sin_cos::sin_cos_f64,
    sin_cos_limit: crate::sin_cos::F64_LIMIT);

//! What the solver's generic code needs of `f32` and `f64` beyond the kernel's [`Scalar`]: the
//! constants that differ between the precisions, finiteness, the sign bit, and the swivel's
//! sine and cosine.

use cga_core::Scalar;

/// `f32` or `f64`, for the solver's generic code (`arm.rs`, `batch/`).
pub(crate) trait Precision: Scalar + PartialOrd + Default + Into<f64> + core::fmt::Display {
    /// The boundary tolerance, relative to `L1 + L2` (16 machine epsilons).
    const TOLERANCE: Self;
    /// How close to the shoulder a wrist counts as at it, in units of `L1 + L2`.
    const ZERO_WRIST: Self;
    /// How close to the Z axis a target counts as on it (relative to its distance).
    const AXIS: Self;
    /// The shortest segment the solver accepts, relative to `L1 + L2`.
    const MIN_RATIO: Self;
    /// The largest angle whose sine and cosine [`Self::swivel_sin_cos`] computes by the
    /// crate's polynomials (beyond it, the standard library's).
    const SIN_COS_LIMIT: Self;
    /// The smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// The largest finite number.
    const MAX: Self;
    /// Neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// `self` with its sign bit flipped where `sign`'s is set (`-0` included): no branch.
    fn flip_sign_by(self, sign: Self) -> Self;
    /// The sine and cosine: the polynomials the batch's lanes use (no library call, nothing
    /// spilled around one) up to [`Self::SIN_COS_LIMIT`], the standard library beyond.
    fn swivel_sin_cos(self) -> (Self, Self);
    /// [`Self::swivel_sin_cos`] for `|self| ≤ SIN_COS_LIMIT`: the polynomials, no branch.
    fn swivel_sin_cos_within_limit(self) -> (Self, Self);
}

macro_rules! precision {
    ($t:ident, tolerance: $tolerance:expr, zero_wrist: $zero_wrist:expr, axis: $axis:expr, min_ratio: $min_ratio:expr,
        sin_cos: $sin_cos:path, sin_cos_limit: $sin_cos_limit:expr) => {
        impl Precision for $t {
            const TOLERANCE: $t = $tolerance;
            const ZERO_WRIST: $t = $zero_wrist;
            const AXIS: $t = $axis;
            const MIN_RATIO: $t = $min_ratio;
            const SIN_COS_LIMIT: $t = $sin_cos_limit;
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
        }
    };
}

precision!(f32, tolerance: 16.0 * f32::EPSILON, zero_wrist: 1e-7, axis: 1e-12, min_ratio: 1e-4,
    sin_cos: crate::sin_cos::sin_cos_f32, sin_cos_limit: crate::sin_cos::F32_LIMIT);
precision!(f64, tolerance: 16.0 * f64::EPSILON, zero_wrist: 1e-13, axis: 1e-30, min_ratio: 1e-10,
    sin_cos: crate::sin_cos::sin_cos_f64, sin_cos_limit: crate::sin_cos::F64_LIMIT);

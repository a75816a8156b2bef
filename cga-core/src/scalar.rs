//! The scalar types the generated code is generic over.

use core::ops::{Add, Div, Mul, Neg, Sub};

/// A real scalar type usable in `cga!` blocks: `f32`, `f64`, or a SIMD lane type that
/// provides the same operations lane by lane.
///
/// The code `cga!` generates is a function generic over `T: Scalar`, so a block works the
/// same in `f32`, in `f64` and inside your own generic functions:
///
/// ```
/// use cga_core::{cga, Scalar};
///
/// fn squared_distance<T: Scalar>(ax: T, ay: T, az: T, bx: T, by: T, bz: T) -> T {
///     cga! { -2.0 * (up(ax, ay, az) << up(bx, by, bz)) }
/// }
/// assert_eq!(squared_distance(0.0f32, 0.0, 0.0, 3.0, 4.0, 0.0), 25.0);
/// assert_eq!(squared_distance(1.0f64, 1.0, 1.0, 1.0, 1.0, 3.0), 4.0);
/// ```
pub trait Scalar:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// Converts a constant of the block (computed exactly, then rounded to `f64`).
    fn from_f64(value: f64) -> Self;
    /// The square root.
    fn sqrt(self) -> Self;
    /// The absolute value.
    fn abs(self) -> Self;
    /// `1` for positive values and `+0`, `-1` for negative values and `-0` (Rust's `signum`).
    fn signum(self) -> Self;
    /// The sine (radians).
    fn sin(self) -> Self;
    /// The cosine (radians).
    fn cos(self) -> Self;
    /// The angle of the point `(x, self)`, in `[−π, π]` (Rust's `self.atan2(x)`).
    fn atan2(self, x: Self) -> Self;
    /// `e` to the power `self` (`exp` of a boost or dilation's generator computes `cosh` and
    /// `sinh` from it).
    fn exp(self) -> Self;
    /// The difference between 1 and the next larger value (`f64::EPSILON`): `exp` of a
    /// general bivector chooses between two formulas by the precision.
    fn epsilon() -> Self;
    /// The larger of two values (the other one if either is NaN, as `f64::max`).
    fn max(self, other: Self) -> Self;
    /// The smaller of two values (the other one if either is NaN, as `f64::min`).
    fn min(self, other: Self) -> Self;
    /// `if_nonnegative` where `self ≥ 0` (`-0` included), else `otherwise` (NaN too). For
    /// `f32` and `f64` without a branch (a data-dependent branch mispredicts on new inputs).
    fn select(self, if_nonnegative: Self, otherwise: Self) -> Self;
}

/// A float function of `std`, or of `libm` in a build without `std`.
#[cfg(feature = "std")]
macro_rules! float {
    ($t:ty, $f:ident($($x:expr),*)) => {
        <$t>::$f($($x),*)
    };
}
#[cfg(not(feature = "std"))]
macro_rules! float {
    ($t:ty, $f:ident($($x:expr),*)) => {
        libm::Libm::<$t>::$f($($x),*)
    };
}

macro_rules! float_scalar {
    ($t:ty, $v:ty) => {
        impl Scalar for $t {
            #[inline(always)]
            fn from_f64(value: f64) -> Self {
                value as $t
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                float!($t, sqrt(self))
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline(always)]
            fn signum(self) -> Self {
                <$t>::signum(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                float!($t, sin(self))
            }
            #[inline(always)]
            fn cos(self) -> Self {
                float!($t, cos(self))
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                float!($t, atan2(self, x))
            }
            #[inline(always)]
            fn exp(self) -> Self {
                float!($t, exp(self))
            }
            #[inline(always)]
            fn epsilon() -> Self {
                <$t>::EPSILON
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            #[inline(always)]
            fn select(self, if_nonnegative: Self, otherwise: Self) -> Self {
                // A mask on one lane of a SIMD register, not `if`: LLVM makes a scalar float
                // select a branch (so does `core::hint::select_unpredictable`, and so do bit
                // masks on the floats' bits), and a block's selects depend on the data, so
                // on inputs the predictor has not learnt it mispredicts about every other
                // time (benches/README.md has the measurement).
                let mask = <$v>::splat(self).simd_ge(<$v>::ZERO);
                mask.bitselect(<$v>::splat(if_nonnegative), <$v>::splat(otherwise)).to_array()[0]
            }
        }
    };
}

float_scalar!(f32, wide::f32x4);
float_scalar!(f64, wide::f64x2);

/// `Scalar` for a `wide` lane type, lane by lane.
macro_rules! wide_scalar {
    ($(#[$doc:meta])* $lanes:ident, $t:ident) => {
        $(#[$doc])*
        impl Scalar for wide::$lanes {
            #[inline(always)]
            fn from_f64(value: f64) -> Self {
                wide::$lanes::splat(value as $t)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                wide::$lanes::sqrt(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                wide::$lanes::abs(self)
            }
            #[inline(always)]
            fn signum(self) -> Self {
                // ±1 with the sign bit of each lane, so −0 gives −1 as `signum` does.
                let sign_bit = self & wide::$lanes::splat(-0.0);
                wide::$lanes::ONE | sign_bit
            }
            #[inline(always)]
            fn sin(self) -> Self {
                self.sin_cos().0
            }
            #[inline(always)]
            fn cos(self) -> Self {
                self.sin_cos().1
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                wide::$lanes::atan2(self, x)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                wide::$lanes::exp(self)
            }
            #[inline(always)]
            fn epsilon() -> Self {
                wide::$lanes::splat($t::EPSILON)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                wide::$lanes::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                wide::$lanes::min(self, other)
            }
            #[inline(always)]
            fn select(self, if_nonnegative: Self, otherwise: Self) -> Self {
                self.simd_ge(wide::$lanes::ZERO).bitselect(if_nonnegative, otherwise)
            }
        }
    };
}

wide_scalar!(
/// Eight `f32` lanes: a `cga!` block over `f32x8` solves eight inputs per call.
///
/// ```
/// use cga_core::{cga, Scalar};
/// use wide::f32x8;
/// let x = f32x8::from([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
/// let squared: f32x8 = cga! { let p = up(x, x, x); -2.0 * (p << e0) };
/// assert_eq!(squared.to_array()[1], 12.0);
/// ```
    f32x8, f32
);

wide_scalar!(
/// Four `f64` lanes, likewise.
///
/// ```
/// use cga_core::{cga, Scalar};
/// use wide::f64x4;
/// let x = f64x4::from([1.0, 2.0, 3.0, 4.0]);
/// let squared: f64x4 = cga! { let p = up(x, x, x); -2.0 * (p << e0) };
/// assert_eq!(squared.to_array()[3], 48.0);
/// ```
    f64x4, f64
);

#[cfg(test)]
mod tests {
    use super::Scalar;
    use core::hint::black_box;

    /// The masks pick exactly `if self >= 0 { a } else { b }`, bit for bit (a `-0` or a NaN
    /// payload among the values comes through), for conditions the optimiser cannot see.
    #[test]
    fn float_select_is_the_comparison_bit_for_bit() {
        macro_rules! check {
            ($t:ty) => {
                let conditions = [
                    0.0,
                    -0.0,
                    1.0,
                    -1.0,
                    <$t>::MIN_POSITIVE,
                    -<$t>::MIN_POSITIVE,
                    <$t>::INFINITY,
                    <$t>::NEG_INFINITY,
                    <$t>::NAN,
                    -<$t>::NAN,
                ];
                let values = [(1.5, -2.5), (-0.0, 0.0), (<$t>::from_bits(<$t>::NAN.to_bits() | 7), <$t>::MAX)];
                for c in conditions {
                    for (a, b) in values {
                        let picked = black_box(c).select(black_box(a), black_box(b));
                        let expected = if c >= 0.0 { a } else { b };
                        assert_eq!(picked.to_bits(), expected.to_bits(), "select({c}, {a}, {b})");
                    }
                }
            };
        }
        check!(f32);
        check!(f64);
    }
}

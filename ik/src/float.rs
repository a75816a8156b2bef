//! The float functions `core` lacks: `std`'s, or `libm`'s in a build without `std`.
//!
//! Code calls them as methods. With `std` the inherent methods are found first; without it
//! (and outside the crate's own unit tests, which link `std`) a file imports this trait:
//! `#[cfg(not(any(feature = "std", test)))] use crate::float::Float as _;`.
//! Generic code over [`Real`](crate::Real) reaches them through `Real`'s bounds. Also here:
//! [`wrap`], the angle in (−π, π] the joint-limit and SRS solvers both read angles into.

use core::f64::consts::PI;

/// `std`'s float functions, for `f32` and `f64`.
// With `std` only the calls by path (`Float::powi(x, n)`) use it; the inherent methods win.
#[cfg_attr(any(feature = "std", test), allow(dead_code))]
pub(crate) trait Float: Sized {
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn sin_cos(self) -> (Self, Self);
    fn atan(self) -> Self;
    fn atan2(self, x: Self) -> Self;
    fn acos(self) -> Self;
    fn hypot(self, other: Self) -> Self;
    fn powi(self, n: i32) -> Self;
    fn rem_euclid(self, rhs: Self) -> Self;
    fn ceil(self) -> Self;
}

#[cfg(feature = "std")]
macro_rules! float {
    ($t:ty) => {
        impl Float for $t {
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                <$t>::sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                <$t>::cos(self)
            }
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                <$t>::sin_cos(self)
            }
            #[inline(always)]
            fn atan(self) -> Self {
                <$t>::atan(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                <$t>::atan2(self, x)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                <$t>::acos(self)
            }
            #[inline(always)]
            fn hypot(self, other: Self) -> Self {
                <$t>::hypot(self, other)
            }
            #[inline(always)]
            fn powi(self, n: i32) -> Self {
                <$t>::powi(self, n)
            }
            #[inline(always)]
            fn rem_euclid(self, rhs: Self) -> Self {
                <$t>::rem_euclid(self, rhs)
            }
            #[inline(always)]
            fn ceil(self) -> Self {
                <$t>::ceil(self)
            }
        }
    };
}

#[cfg(not(feature = "std"))]
macro_rules! float {
    ($t:ty) => {
        impl Float for $t {
            #[inline(always)]
            fn sqrt(self) -> Self {
                libm::Libm::<$t>::sqrt(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                libm::Libm::<$t>::sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                libm::Libm::<$t>::cos(self)
            }
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                libm::Libm::<$t>::sincos(self)
            }
            #[inline(always)]
            fn atan(self) -> Self {
                libm::Libm::<$t>::atan(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                libm::Libm::<$t>::atan2(self, x)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                libm::Libm::<$t>::acos(self)
            }
            #[inline(always)]
            fn hypot(self, other: Self) -> Self {
                libm::Libm::<$t>::hypot(self, other)
            }
            #[inline(always)]
            fn powi(self, n: i32) -> Self {
                libm::Libm::<$t>::pow(self, n as $t)
            }
            #[inline(always)]
            fn rem_euclid(self, rhs: Self) -> Self {
                // `std`'s definition; `%` is `core`'s.
                let r = self % rhs;
                if r < 0.0 {
                    r + rhs.abs()
                } else {
                    r
                }
            }
            #[inline(always)]
            fn ceil(self) -> Self {
                libm::Libm::<$t>::ceil(self)
            }
        }
    };
}

float!(f32);
float!(f64);

/// `x` in (−π, π].
#[inline]
pub(crate) fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(2.0 * PI);
    if y > PI {
        y - 2.0 * PI
    } else {
        y
    }
}

//! The high-precision dense reference the suite's algorithms run on: `cga_core::Multivector`
//! over double-double numbers (`twofloat`, ≈ 106 bits), behind operators that read like the
//! `cga!` block, so each algorithm is written once (`g3c!`) and evaluated both ways.

use std::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Neg, Shl, Shr, Sub};

use cga_core::Scalar;
use twofloat::TwoFloat;

/// A double-double number as a `cga_core::Scalar`.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Wide(pub TwoFloat);

impl Wide {
    pub fn to_f64(self) -> f64 {
        self.0.hi() + self.0.lo()
    }
}

macro_rules! wide_operator {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait for Wide {
            type Output = Wide;
            fn $method(self, other: Wide) -> Wide {
                Wide($trait::$method(self.0, other.0))
            }
        }
    )*};
}
wide_operator!(Add add, Sub sub, Mul mul, Div div);

impl Neg for Wide {
    type Output = Wide;
    fn neg(self) -> Wide {
        Wide(-self.0)
    }
}

impl Scalar for Wide {
    fn from_f64(value: f64) -> Self {
        Wide(TwoFloat::from(value))
    }
    fn sqrt(self) -> Self {
        Wide(self.0.sqrt())
    }
    fn abs(self) -> Self {
        Wide(self.0.abs())
    }
    fn signum(self) -> Self {
        Wide::from_f64(if self.0 < TwoFloat::from(0.0) { -1.0 } else { 1.0 })
    }
    fn sin(self) -> Self {
        Wide(self.0.sin())
    }
    fn cos(self) -> Self {
        Wide(self.0.cos())
    }
    fn atan2(self, x: Self) -> Self {
        Wide(self.0.atan2(x.0))
    }
    fn exp(self) -> Self {
        Wide(self.0.exp())
    }
    fn epsilon() -> Self {
        // Double-double: about 2⁻¹⁰⁴.
        Wide::from_f64(2f64.powi(-104))
    }
    fn max(self, other: Self) -> Self {
        if self.0 < other.0 {
            other
        } else {
            self
        }
    }
    fn min(self, other: Self) -> Self {
        if other.0 < self.0 {
            other
        } else {
            self
        }
    }
    fn select(self, if_nonnegative: Self, otherwise: Self) -> Self {
        if self.0 >= TwoFloat::from(0.0) {
            if_nonnegative
        } else {
            otherwise
        }
    }
}

type Dense<S> = cga_core::Multivector<S>;

/// A multivector of the reference, with the `cga!` block's operators.
#[derive(Clone, Copy, Debug)]
pub struct M<S>(pub Dense<S>);

impl<S: Scalar> M<S> {
    pub fn number(value: f64) -> M<S> {
        M(Dense::scalar(S::from_f64(value)))
    }

    pub fn blade(name: &str) -> M<S> {
        M(Dense::blade(name).expect("a blade name"))
    }

    fn value(self) -> S {
        self.0.scalar_part()
    }
}

macro_rules! m_operator {
    ($($trait:ident $method:ident $dense:expr),*) => {$(
        impl<S: Scalar> $trait for M<S> {
            type Output = M<S>;
            fn $method(self, other: M<S>) -> M<S> {
                M($dense(self.0, other.0))
            }
        }
        impl<S: Scalar> $trait<M<S>> for f64 {
            type Output = M<S>;
            fn $method(self, other: M<S>) -> M<S> {
                M::number(self).$method(other)
            }
        }
        impl<S: Scalar> $trait<f64> for M<S> {
            type Output = M<S>;
            fn $method(self, other: f64) -> M<S> {
                self.$method(M::number(other))
            }
        }
    )*};
}
m_operator!(
    Mul mul |a: Dense<S>, b: Dense<S>| a.geometric(&b),
    BitXor bitxor |a: Dense<S>, b: Dense<S>| a.outer(&b),
    Shl shl |a: Dense<S>, b: Dense<S>| a.left_contraction(&b),
    Shr shr |a: Dense<S>, b: Dense<S>| a.right_contraction(&b),
    BitOr bitor |a: Dense<S>, b: Dense<S>| a.inner(&b),
    BitAnd bitand |a: Dense<S>, b: Dense<S>| a.meet(&b),
    Add add |a: Dense<S>, b: Dense<S>| a + b,
    Sub sub |a: Dense<S>, b: Dense<S>| a - b,
    Div div |a: Dense<S>, b: Dense<S>| a.scale(S::from_f64(1.0) / b.scalar_part())
);

impl<S: Scalar> Neg for M<S> {
    type Output = M<S>;
    fn neg(self) -> M<S> {
        M(-self.0)
    }
}

// The block's functions.
pub fn up<S: Scalar>(x: M<S>, y: M<S>, z: M<S>) -> M<S> {
    M(Dense::up(x.value(), y.value(), z.value()))
}
pub fn down<S: Scalar>(p: M<S>) -> M<S> {
    let weight = -(M::blade("einf") << p).value();
    let c = p.0.coefficients;
    M(Dense::vector(c[1] / weight, c[2] / weight, c[4] / weight))
}
pub fn dual<S: Scalar>(x: M<S>) -> M<S> {
    M(x.0.dual())
}
pub fn undual<S: Scalar>(x: M<S>) -> M<S> {
    M(x.0.undual())
}
pub fn reverse<S: Scalar>(x: M<S>) -> M<S> {
    M(x.0.reverse())
}
pub fn scalar<S: Scalar>(x: M<S>) -> M<S> {
    M(x.0.grade(0))
}
pub fn grade<S: Scalar>(x: M<S>, k: u32) -> M<S> {
    M(x.0.grade(k))
}
pub fn sqrt<S: Scalar>(x: M<S>) -> M<S> {
    M(Dense::scalar(x.value().sqrt()))
}
pub fn abs<S: Scalar>(x: M<S>) -> M<S> {
    M(Dense::scalar(x.value().abs()))
}
pub fn normalize<S: Scalar>(x: M<S>) -> M<S> {
    M(x.0.normalize())
}

/// A coordinate as the reference's input.
pub fn input<S: Scalar>(x: f64) -> M<S> {
    M::number(x)
}

/// The blades the suite's bodies use: `(e0, einf, e1, e2, e3, e123, e12345)`.
#[allow(clippy::type_complexity)]
pub fn blades<S: Scalar>() -> (M<S>, M<S>, M<S>, M<S>, M<S>, M<S>, M<S>) {
    let blade = M::<S>::blade;
    (blade("e0"), blade("einf"), blade("e1"), blade("e2"), blade("e3"), blade("e123"), blade("e12345"))
}

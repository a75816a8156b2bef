//! Helpers shared by the workspace's integration tests (the tests live in `tests/tests/`).
//!
//! [`Sample`] builds any named type from a slice of coefficients, so one proptest strategy
//! drives every type; [`assert_close`] compares two dense multivectors coefficient-wise.
#![forbid(unsafe_code)]

/// The README's examples, compiled and run as this crate's doctests, so the front door cannot
/// drift from the code.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;

use cga_core::{
    Circle, ConformalVector, DualCircle, DualFlatPoint, DualLine, DualOriginSphere, DualPlane, DualPointPair,
    DualSphere, FlatPoint, Line, Motor, Multivector, Plane, Point, PointPair, Pseudoscalar, Rotor, Sphere, Translator,
    Vector,
};

/// A named type built from the first coefficients of a slice (in field order).
pub trait Sample: Copy + Into<Multivector<f64>> {
    /// How many coefficients the type stores.
    const WIDTH: usize;
    /// The value whose fields are `values[..WIDTH]`.
    fn sample(values: &[f64]) -> Self;
}

macro_rules! sample {
    ($($ty:ident { $($field:ident),* })*) => {$(
        impl Sample for $ty<f64> {
            const WIDTH: usize = [$(stringify!($field)),*].len();
            fn sample(values: &[f64]) -> Self {
                let mut values = values.iter().copied();
                $ty { $($field: values.next().expect("enough sample values")),* }
            }
        }
    )*};
}

sample! {
    Vector { e1, e2, e3 }
    Point { x, y, z }
    DualSphere { e1, e2, e3, einf }
    DualOriginSphere { e0, einf }
    DualPlane { e1, e2, e3, einf }
    DualLine { e23, e31, e12, e1inf, e2inf, e3inf }
    DualCircle { e23, e31, e12, e1inf, e2inf, e3inf, e01, e02, e03, e0inf }
    PointPair { e23, e31, e12, e1inf, e2inf, e3inf, e01, e02, e03, e0inf }
    Rotor { scalar, e23, e31, e12 }
    Translator { scalar, e1inf, e2inf, e3inf }
    Motor { scalar, e23, e31, e12, e1inf, e2inf, e3inf, e123inf }
    Pseudoscalar { e0123inf }
    FlatPoint { e1inf, e2inf, e3inf, e0inf }
    DualFlatPoint { e123, e23inf, e31inf, e12inf }
    Line { e01inf, e02inf, e03inf, e23inf, e31inf, e12inf }
    Circle { e123, e023, e031, e012, e23inf, e31inf, e12inf, e01inf, e02inf, e03inf }
    DualPointPair { e123, e023, e031, e012, e23inf, e31inf, e12inf, e01inf, e02inf, e03inf }
    Plane { e023inf, e031inf, e012inf, e123inf }
    Sphere { e0123, e023inf, e031inf, e012inf, e123inf }
    ConformalVector { e0, e1, e2, e3, einf }
}

impl Sample for Multivector<f64> {
    const WIDTH: usize = 32;
    fn sample(values: &[f64]) -> Self {
        let mut m = Multivector::zero();
        m.coefficients.copy_from_slice(&values[..32]);
        m
    }
}

/// A scalar as a sample (the `Scalar` type of the language).
impl Sample for f64 {
    const WIDTH: usize = 1;
    fn sample(values: &[f64]) -> Self {
        values[0]
    }
}

/// Panics unless every coefficient agrees to `tolerance · (1 + |expected|)`.
pub fn assert_close(actual: &Multivector<f64>, expected: &Multivector<f64>, tolerance: f64) {
    for (mask, (a, e)) in actual.coefficients.iter().zip(&expected.coefficients).enumerate() {
        assert!(
            (a - e).abs() <= tolerance * (1.0 + e.abs()),
            "coefficient of orthonormal blade {mask:05b}: cga! gives {a}, the reference {e}\n\
             cga!:      {actual:?}\nreference: {expected:?}"
        );
    }
}

//! Conformal geometric algebra as fast as hand-written scalar code.
//!
//! Write an algorithm in GA notation inside [`cga!`]; at compile time the macro infers which
//! blades every sub-expression can have, rejects grade mistakes with an error on the faulty
//! expression, cancels zero terms exactly and expands the whole block to straight-line
//! scalar arithmetic. The results are the typed blades of this crate ([`DualSphere`],
//! [`DualCircle`], [`DualLine`], [`Rotor`], …), which convert to `glam` types.
//!
//! ```
//! use cga_core::{cga, DualCircle};
//!
//! let (x, y, z, l1, l2) = (1.1f32, 1.1, 1.1, 1.4, 1.3);
//! let c: DualCircle<f32> = cga! {
//!     let pw = up(x, y, z);
//!     let s1 = pw - 0.5 * l2 * l2 * einf;   // sphere about the wrist
//!     let s2 = e0 - 0.5 * l1 * l1 * einf;   // sphere about the shoulder
//!     let c_e: DualCircle = s1 ^ s2;            // typed let: checked at compile time
//!     c_e
//! };
//! // The paper's Maple result for C_e: its e0inf coefficient is −½(|pw|² + L1² − L2²).
//! let expected = -0.5 * (3.0 * 1.1f32 * 1.1 + 1.4 * 1.4 - 1.3 * 1.3);
//! assert!((c.e0inf - expected).abs() < 1e-6);
//! ```
//!
//! # Where to read on
//!
//! The language reference is the [`guide`]:
//!
//! - [`guide::conventions`]: the basis, the metric, `e0`/`einf`, `up()`, `dual`/`undual`, and
//!   the quaternion mapping `i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1`;
//! - [`guide::types`]: every named type, its blades, fixed coefficients and glam conversions;
//! - [`guide::operators`]: unary `-`, then `* /`, `+ -`, `<< >>`, `&`, `^`, `|` (Rust's
//!   precedence) and its traps;
//! - [`guide::functions`]: every built-in function, from `dual` to `log`;
//! - [`guide::lets_and_naming`]: names, typed lets, typed inputs, `cut`, `unit`, `select`;
//! - [`guide::helpers`]: [`cga_module!`], `use`, and helpers local to a block;
//! - [`guide::precision_and_lanes`]: `f32`, `f64`, SIMD lanes and generic blocks ([`Scalar`]);
//! - [`guide::expansions`]: [`cga_expansion!`] and [`cga_fn!`], [`OperationCount`] and
//!   `choices`;
//! - [`guide::errors`]: every compile-time error, with what to write instead.
//!
//! [`Multivector`] is a dense, run-time reference implementation of the same algebra, used as
//! the tests' oracle.
//!
//! # Features
//!
//! glam from 0.29 to 0.34 is accepted, so the crate takes the glam your engine has (Bevy
//! 0.19's is 0.32). All features are additive:
//!
//! - `std` (default): the standard library. Without it the crate is `#![no_std]`.
//! - `libm`: the float functions (`sqrt`, `sin`, `atan2`, …) from `libm`, for `no_std`
//!   (`default-features = false, features = ["libm"]`; needs glam 0.33 or newer, whose f64
//!   types are a feature).
//! - `mint`: every named type with a `mint` counterpart converts from and to it ([`Point`] ↔
//!   `mint::Point3`, [`Vector`] ↔ `mint::Vector3`, [`Rotor`] ↔ `mint::Quaternion`, with
//!   glam's quaternion mapping), so nalgebra, cgmath or any mint-speaking crate passes its
//!   values straight into a block.
//! - `serde`: `Serialize` and `Deserialize` on every named type (by field name) and on
//!   [`Multivector`].
#![cfg_attr(not(any(feature = "std", test)), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("cga-core needs its `std` feature or, without `std`, its `libm` feature for the float functions");

// Lets the macro's `::cga_core::…` paths resolve inside this crate's own tests.
extern crate self as cga_core;

mod expansion;
mod glam_conversions;
#[cfg(feature = "mint")]
mod mint_conversions;
mod multivector;
mod named;
mod scalar;

pub use expansion::{Expansion, OperationCount};
pub use multivector::Multivector;
pub use named::{
    Circle, ConformalVector, DualCircle, DualFlatPoint, DualLine, DualOriginSphere, DualPlane, DualPointPair,
    DualSphere, FlatPoint, Line, Motor, NamedType, Plane, Point, PointPair, Pseudoscalar, Rotor, Sphere, Translator,
    Vector,
};
pub use scalar::Scalar;

#[doc = include_str!("../docs/guide.md")]
pub mod guide {
    #[doc = include_str!("../docs/conventions.md")]
    pub mod conventions {}

    #[doc = include_str!("../docs/types.md")]
    pub mod types {}

    #[doc = include_str!("../docs/operators.md")]
    pub mod operators {}

    #[doc = include_str!("../docs/functions.md")]
    pub mod functions {}

    #[doc = include_str!("../docs/lets_and_naming.md")]
    pub mod lets_and_naming {}

    #[doc = include_str!("../docs/helpers.md")]
    pub mod helpers {}

    #[doc = include_str!("../docs/precision_and_lanes.md")]
    pub mod precision_and_lanes {}

    #[doc = include_str!("../docs/expansions.md")]
    pub mod expansions {}

    #[doc = include_str!("../docs/errors.md")]
    pub mod errors {}
}

/// A block of conformal geometric algebra, expanded at compile time to scalar arithmetic.
///
/// The block is a list of `let` statements and a final value (or a tuple of values).
/// Free names are Rust scalars (`f32`/`f64`) from the surrounding code; values of a named
/// type enter through a typed let, `let s: DualSphere = s_rust;`. The full language is in
/// the [`guide`].
///
/// ```
/// use cga_core::{cga, Rotor};
/// let angle = 0.3f64;
/// let r: Rotor<f64> = cga! { cos(0.5 * angle) - sin(0.5 * angle) * e12 };
/// let q = glam::DQuat::from(r);
/// assert!(q.abs_diff_eq(glam::DQuat::from_rotation_z(angle), 1e-15));
/// ```
pub use cga_macros::cga;

/// The expansion of a `cga!` block as data: its generated source and operation counts.
///
/// The block is checked exactly as `cga!` checks it, but nothing runs: its free names need
/// not exist. See [`Expansion`].
pub use cga_macros::cga_expansion;

/// GA helper functions written once and called inside other blocks, expanded inline at each
/// call (never called at run time), so the optimiser sees through them.
///
/// `cga_module! { mod name { … } }` holds `fn` helpers — every parameter and the result
/// typed with a `cga!` type, the body a block — and `use other;` of modules whose helpers
/// they call. A block calls them after `use name;` (several `use`s, modules using modules and
/// a module reached twice are fine). It defines:
///
/// - `macro_rules! name`, which pastes the helpers into the block (`#[macro_export]`ed for a
///   `pub mod`; in its own crate it is visible after the definition, as any `macro_rules!`);
/// - a Rust module `name` with each helper as a generic function `name::helper<T: Scalar>`,
///   which also checks every helper where it is written.
///
/// A call checks its arguments against the parameters' types and its value against the result
/// type; a helper sees only its parameters, its `let`s, blades and other helpers. Recursion is
/// a compile error on the call that closes the cycle, and errors inside a helper point at the
/// helper's line. A block can also define helpers of its own as `fn` items.
///
/// ```
/// use cga_core::{cga, cga_module, Point, Vector};
///
/// cga_module! {
///     /// Spheres through four points.
///     mod spheres {
///         /// The direct sphere through four points.
///         fn sphere_through(a: Point, b: Point, c: Point, d: Point) -> Sphere {
///             a ^ b ^ c ^ d
///         }
///         /// A direct sphere's centre: its dual's position.
///         fn centre(s: Sphere) -> Vector {
///             down(dual(s))
///         }
///     }
/// }
///
/// let [a, b, c, d] = [[2.0f64, 1.0, 1.0], [1.0, 2.0, 1.0], [1.0, 1.0, 2.0], [0.0, 1.0, 1.0]]
///     .map(|p| Point::from(glam::DVec3::from(p)));
/// let centre: Vector<f64> = cga! {
///     use spheres;
///     let a: Point = a;
///     let b: Point = b;
///     let c: Point = c;
///     let d: Point = d;
///     centre(sphere_through(a, b, c, d))
/// };
/// assert!(glam::DVec3::from(centre).abs_diff_eq(glam::DVec3::ONE, 1e-12));
/// // The same helpers as Rust functions:
/// assert_eq!(spheres::centre(spheres::sphere_through(a, b, c, d)), centre);
/// ```
pub use cga_macros::cga_module;

#[doc(hidden)]
pub use cga_macros::__layouts;

/// Defines a function whose body is a `cga!` block, and a constant holding the same block's
/// [`Expansion`] — one block, so the counts reported are those of the code that runs.
///
/// The function is generic over `T: Scalar`; its arguments are the block's Rust inputs.
///
/// ```
/// use cga_core::{cga_fn, DualCircle};
///
/// cga_fn! {
///     /// The circle where two spheres meet: one about the origin, one about (x, y, z).
///     fn meet<T: Scalar>(x: T, y: T, z: T, r1: T, r2: T) -> DualCircle<T> {
///         let s1: DualSphere = up(x, y, z) - 0.5 * r2 * r2 * einf;
///         let s2: DualOriginSphere = e0 - 0.5 * r1 * r1 * einf;
///         let c: DualCircle = s1 ^ s2;
///         c
///     }
///     /// What `meet` costs.
///     const MEET_EXPANSION;
/// }
///
/// let c = meet(1.0f64, 0.0, 0.0, 1.0, 1.0);
/// assert_eq!(c.e01, -1.0);
/// assert!(MEET_EXPANSION.operations.multiplications < 20);
/// ```
#[macro_export]
macro_rules! cga_fn {
    (
        $(#[$function_attribute:meta])*
        $visibility:vis fn $name:ident<T: Scalar>($($argument:ident: $argument_type:ty),* $(,)?) -> $output:ty {
            $($block:tt)*
        }
        $(#[$constant_attribute:meta])*
        $constant_visibility:vis const $constant:ident;
    ) => {
        $(#[$function_attribute])*
        $visibility fn $name<T: $crate::Scalar>($($argument: $argument_type),*) -> $output {
            $crate::cga! { $($block)* }
        }

        $(#[$constant_attribute])*
        $constant_visibility const $constant: $crate::Expansion = $crate::cga_expansion! { $($block)* };
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout_of<T: NamedType>() -> (&'static str, &'static [&'static str]) {
        (T::NAME, T::FIELDS)
    }

    #[test]
    fn structs_have_the_macros_layouts() {
        let ours = [
            layout_of::<Pseudoscalar<f32>>(),
            layout_of::<DualOriginSphere<f32>>(),
            layout_of::<Vector<f32>>(),
            layout_of::<Point<f32>>(),
            layout_of::<Rotor<f32>>(),
            layout_of::<Translator<f32>>(),
            layout_of::<DualSphere<f32>>(),
            layout_of::<DualPlane<f32>>(),
            layout_of::<FlatPoint<f32>>(),
            layout_of::<DualFlatPoint<f32>>(),
            layout_of::<Plane<f32>>(),
            layout_of::<ConformalVector<f32>>(),
            layout_of::<Sphere<f32>>(),
            layout_of::<DualLine<f32>>(),
            layout_of::<Line<f32>>(),
            layout_of::<Motor<f32>>(),
            layout_of::<PointPair<f32>>(),
            layout_of::<DualCircle<f32>>(),
            layout_of::<Circle<f32>>(),
            layout_of::<DualPointPair<f32>>(),
            layout_of::<Multivector<f32>>(),
        ];
        let macros: Vec<(&str, &[&str])> = __layouts!().iter().copied().filter(|(name, _)| *name != "Scalar").collect();
        assert_eq!(macros, ours.to_vec());
    }
}

//! The named blade types. Each stores only the coefficients that can be non-zero; a
//! coefficient fixed by the type (Gaigen 2's `dualSphere(e0=1, …)`) has no field at all.
//! Field names are the blade names of the `cga!` language (`e31` is `e3∧e1`).
//!
//! The naming scheme is Gaigen 2's `c3ga` (and the book of Dorst, Fontijne and Mann): a bare
//! name is the **direct** (OPNS) form, the blade spanned by points with `^` (`a ^ b ^ einf` is
//! a [`Line`]); `Dual…` is the **dual** (IPNS) form, the vectors the object is orthogonal to
//! (`up(c) - ½r² einf` is a [`DualSphere`]). `dual` and `undual` convert between them.

use crate::{Multivector, Scalar};

/// A type of the `cga!` language with a fixed blade layout.
///
/// The macro and these structs share one layout definition; a test compares
/// [`NamedType::FIELDS`] with the macro's table for every type.
pub trait NamedType {
    /// The type's name in `cga!` (`"DualSphere"`).
    const NAME: &'static str;
    /// The struct's fields in declaration order.
    const FIELDS: &'static [&'static str];
}

macro_rules! named_type {
    (
        $(#[$doc:meta])*
        $name:ident { $($field:ident),* } $(fixed { $($fixed:literal = $value:literal),* })?
    ) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        #[repr(C)]
        pub struct $name<T> {
            $(
                #[doc = concat!("The `", stringify!($field), "` coefficient.")]
                pub $field: T,
            )*
        }

        impl<T> $name<T> {
            #[doc = concat!("A `", stringify!($name), "` from its coefficients, in field order.")]
            #[inline]
            #[allow(clippy::too_many_arguments)] // one argument per blade, in field order
            pub const fn new($($field: T),*) -> Self {
                Self { $($field),* }
            }
        }

        impl<T> NamedType for $name<T> {
            const NAME: &'static str = stringify!($name);
            const FIELDS: &'static [&'static str] = &[$(stringify!($field)),*];
        }

        impl<T: Scalar> From<$name<T>> for Multivector<T> {
            /// The same value as a dense multivector (built with the reference products).
            fn from(value: $name<T>) -> Self {
                let blade = |name: &str| Multivector::blade(name).expect("layout fields are blade names");
                #[allow(unused_mut)]
                let mut sum = Multivector::zero();
                $($(sum = sum + blade($fixed).scale(T::from_f64($value));)*)?
                $(sum = sum + blade(stringify!($field)).scale(value.$field);)*
                sum
            }
        }
    };
}

named_type! {
    /// A Euclidean vector `e1 e2 e3`. Converts to and from `glam::Vec3`/`DVec3`.
    ///
    /// ```
    /// use cga_core::{cga, Vector};
    /// let v: Vector<f32> = glam::Vec3::new(1.0, 2.0, 3.0).into();
    /// let w: Vector<f32> = cga! { let v: Vector = v; 2.0 * v };
    /// assert_eq!(glam::Vec3::from(w), glam::Vec3::new(2.0, 4.0, 6.0));
    /// ```
    Vector { e1, e2, e3 }
}

named_type! {
    /// A dual sphere `e0 + c + ½(|c|² − r²) einf`; `e0 = 1` is fixed by the type. A point
    /// is a sphere of radius 0; an imaginary sphere has `r² < 0`.
    ///
    /// ```
    /// use cga_core::{cga, DualSphere};
    /// let (x, y, z, r) = (1.0f64, 2.0, 2.0, 0.5);
    /// let s: DualSphere<f64> = cga! { up(x, y, z) - 0.5 * r * r * einf };
    /// assert_eq!((s.e1, s.e2, s.e3, s.einf), (1.0, 2.0, 2.0, 4.375));
    /// ```
    DualSphere { e1, e2, e3, einf } fixed { "e0" = 1.0 }
}

named_type! {
    /// A dual sphere centred at the origin, `e0 − ½r² einf` (Gaigen 2's `originSphere`).
    ///
    /// ```
    /// use cga_core::{cga, DualOriginSphere};
    /// let l1 = 1.4f32;
    /// let s: DualOriginSphere<f32> = cga! { e0 - 0.5 * l1 * l1 * einf };
    /// assert_eq!(s.e0, 1.0);
    /// ```
    DualOriginSphere { e0, einf }
}

named_type! {
    /// A dual plane `n + d einf` (unit normal `n`, distance `d` from the origin).
    ///
    /// ```
    /// use cga_core::{cga, DualPlane};
    /// let d = 3.0f64;
    /// let plane: DualPlane<f64> = cga! { e3 + d * einf };
    /// assert_eq!((plane.e3, plane.einf), (1.0, 3.0));
    /// ```
    DualPlane { e1, e2, e3, einf }
}

named_type! {
    /// A dual line: the Euclidean bivector `e23 e31 e12` (the direction's dual) and the
    /// moment part `e1inf e2inf e3inf`. `dual(e0 ^ p ^ einf)` is the line through the origin
    /// and `p`.
    ///
    /// ```
    /// use cga_core::{cga, DualLine};
    /// let (x, y, z) = (0.0f64, 0.0, 2.0);
    /// // A typed let names the type: an untyped Euclidean bivector would be the narrower Rotor.
    /// let l: DualLine<f64> = cga! { let l: DualLine = dual(e0 ^ up(x, y, z) ^ einf); l };
    /// // −2 e12 = 2 e2∧e1 = 2k: a line through the origin is the pure quaternion of its direction.
    /// assert_eq!((l.e12, l.e1inf, l.e2inf, l.e3inf), (-2.0, 0.0, 0.0, 0.0));
    /// ```
    DualLine { e23, e31, e12, e1inf, e2inf, e3inf }
}

named_type! {
    /// A dual circle, such as the intersection `s1 ^ s2` of two dual spheres: all ten
    /// bivectors, Euclidean (`e23 e31 e12`), with `einf`, with `e0`, and `e0inf`. Same layout
    /// as [`PointPair`], which an untyped bivector becomes: name a `DualCircle` with a typed
    /// let. `dual` turns it into the direct [`Circle`].
    ///
    /// ```
    /// use cga_core::{cga, DualCircle};
    /// let (x, y, z, l1, l2) = (1.0f32, 1.0, 1.0, 1.4, 1.3);
    /// let c: DualCircle<f32> = cga! {
    ///     let s1 = up(x, y, z) - 0.5 * l2 * l2 * einf;
    ///     let s2 = e0 - 0.5 * l1 * l1 * einf;
    ///     let c: DualCircle = s1 ^ s2;
    ///     c
    /// };
    /// assert_eq!(c.e01, -1.0); // e1 ∧ e0 = −e01, times x = 1
    /// ```
    DualCircle { e23, e31, e12, e1inf, e2inf, e3inf, e01, e02, e03, e0inf }
}

named_type! {
    /// A point pair `a ^ b` (direct), such as the paper's `PP`, the dual of a circle meeting
    /// a plane: all ten bivectors. An untyped bivector of `cga!` becomes a `PointPair`.
    ///
    /// ```
    /// use cga_core::{cga, PointPair};
    /// let (x, y, z) = (1.0f64, 0.0, 0.0);
    /// let pp: PointPair<f64> = cga! { up(x, y, z) ^ e0 };
    /// assert_eq!(pp.e01, -1.0);
    /// ```
    PointPair { e23, e31, e12, e1inf, e2inf, e3inf, e01, e02, e03, e0inf }
}

named_type! {
    /// A flat point `p ^ einf` (direct): `e0inf` is its weight, `e1inf e2inf e3inf` the
    /// point times the weight. What a line and a plane meet in.
    ///
    /// ```
    /// use cga_core::{cga, FlatPoint};
    /// let (x, y, z) = (1.0f64, 2.0, 3.0);
    /// let f: FlatPoint<f64> = cga! { up(x, y, z) ^ einf };
    /// assert_eq!((f.e1inf, f.e2inf, f.e3inf, f.e0inf), (1.0, 2.0, 3.0, 1.0));
    /// ```
    FlatPoint { e1inf, e2inf, e3inf, e0inf }
}

named_type! {
    /// A dual flat point: the meet of a [`DualLine`] and a [`DualPlane`] by `^`, the dual of a
    /// [`FlatPoint`].
    ///
    /// ```
    /// use cga_core::{cga, DualFlatPoint};
    /// let (x, y, z) = (1.0f64, 2.0, 3.0);
    /// let f: DualFlatPoint<f64> = cga! { dual(up(x, y, z) ^ einf) };
    /// assert_eq!(f.e123.abs(), 1.0);
    /// ```
    DualFlatPoint { e123, e23inf, e31inf, e12inf }
}

named_type! {
    /// A line `a ^ b ^ einf` (direct) through the points `a` and `b`: the direction
    /// `e01inf e02inf e03inf` (`b − a`) and the moment `e23inf e31inf e12inf` (`a ∧ b`).
    ///
    /// ```
    /// use cga_core::{cga, Line};
    /// let (x, y, z) = (0.0f64, 0.0, 2.0);
    /// let l: Line<f64> = cga! { e0 ^ up(x, y, z) ^ einf };
    /// assert_eq!((l.e01inf, l.e02inf, l.e03inf, l.e12inf), (0.0, 0.0, 2.0, 0.0));
    /// ```
    Line { e01inf, e02inf, e03inf, e23inf, e31inf, e12inf }
}

named_type! {
    /// A circle `a ^ b ^ c` (direct) through three points: all ten trivectors. Same layout
    /// as [`DualPointPair`]; an untyped trivector of `cga!` becomes a `Circle`.
    ///
    /// ```
    /// use cga_core::{cga, Circle};
    /// let r = 2.0f64;
    /// let c: Circle<f64> = cga! { up(r, 0.0, 0.0) ^ up(0.0, r, 0.0) ^ up(-r, 0.0, 0.0) };
    /// // The circle of radius 2 about the origin in the e12 plane: no e3 blades.
    /// assert_eq!((c.e023, c.e031, c.e123), (0.0, 0.0, 0.0));
    /// ```
    Circle { e123, e023, e031, e012, e23inf, e31inf, e12inf, e01inf, e02inf, e03inf }
}

named_type! {
    /// A dual point pair, such as the paper's `c_e ^ pi` (a dual circle meeting a dual
    /// plane): all ten trivectors. Same layout as [`Circle`], which an untyped trivector
    /// becomes: name a `DualPointPair` with a typed let.
    ///
    /// ```
    /// use cga_core::{cga, DualPointPair};
    /// let (x, y, z) = (1.0f64, 0.0, 0.0);
    /// let pp: DualPointPair<f64> = cga! { let pp: DualPointPair = dual(up(x, y, z) ^ e0); pp };
    /// assert!(pp.e23inf.abs() + pp.e023.abs() > 0.0);
    /// ```
    DualPointPair { e123, e023, e031, e012, e23inf, e31inf, e12inf, e01inf, e02inf, e03inf }
}

named_type! {
    /// A plane `a ^ b ^ c ^ einf` (direct) through three points: the normal's dual
    /// `e023inf e031inf e012inf` and the distance part `e123inf`.
    ///
    /// ```
    /// use cga_core::{cga, Plane};
    /// let d = 3.0f64;
    /// let p: Plane<f64> = cga! { up(0.0, 0.0, d) ^ up(1.0, 0.0, d) ^ up(0.0, 1.0, d) ^ einf };
    /// assert_eq!((p.e023inf, p.e031inf), (0.0, 0.0));
    /// assert_eq!(p.e123inf, d * p.e012inf);
    /// ```
    Plane { e023inf, e031inf, e012inf, e123inf }
}

named_type! {
    /// A sphere `a ^ b ^ c ^ d` (direct) through four points: all five 4-vectors. Its dual
    /// is a weighted [`DualSphere`] (a [`ConformalVector`]).
    ///
    /// ```
    /// use cga_core::{cga, Sphere};
    /// let r = 1.0f64;
    /// let s: Sphere<f64> = cga! { up(r, 0.0, 0.0) ^ up(0.0, r, 0.0) ^ up(-r, 0.0, 0.0) ^ up(0.0, 0.0, r) };
    /// // Centred on the origin: no e0inf-with-Euclidean-vector blades.
    /// assert_eq!((s.e023inf, s.e031inf, s.e012inf), (0.0, 0.0, 0.0));
    /// ```
    Sphere { e0123, e023inf, e031inf, e012inf, e123inf }
}

named_type! {
    /// A general conformal vector `e0 e1 e2 e3 einf`: an unnormalised point or a weighted
    /// dual sphere or plane (any grade-1 value; [`Point`] and [`DualSphere`] fix `e0 = 1`).
    ///
    /// ```
    /// use cga_core::{cga, ConformalVector, Point};
    /// let p: Point<f64> = glam::DVec3::new(1.0, 2.0, 2.0).into();
    /// let v: ConformalVector<f64> = cga! { let p: Point = p; 2.0 * p };
    /// assert_eq!((v.e0, v.e1, v.einf), (2.0, 2.0, 9.0));
    /// ```
    ConformalVector { e0, e1, e2, e3, einf }
}

named_type! {
    /// A rotor `scalar + e23 + e31 + e12`: the paper's quaternions. Converts to and from
    /// `glam::Quat` (f32) and `glam::DQuat` (f64) with `i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1`,
    /// so `w + x i + y j + z k` has `e23 = −x`, `e31 = −y`, `e12 = −z`; the rotor rotates by
    /// the sandwich `R v ~R` exactly as the quaternion does.
    ///
    /// ```
    /// use cga_core::Rotor;
    /// use glam::{Quat, Vec3};
    /// let q = Quat::from_rotation_z(0.5);
    /// let r = Rotor::from(q);
    /// assert!((r.e12 + (0.25f32).sin()).abs() < 1e-7);
    /// assert_eq!(Quat::from(r), q);
    /// ```
    Rotor { scalar, e23, e31, e12 }
}

named_type! {
    /// A translator `1 + ½ einf t = 1 − ½ (t₁ e1inf + t₂ e2inf + t₃ e3inf)`: the sandwich
    /// `T x ~T` moves by `t`. Converts to and from `glam::Vec3` / `DVec3` (the translation).
    ///
    /// ```
    /// use cga_core::{cga, Point, Translator, Vector};
    /// use glam::Vec3;
    /// let t: Translator<f32> = Vec3::new(1.0, 2.0, 3.0).into();
    /// let p: Point<f32> = Vec3::new(0.5, 0.0, -1.0).into();
    /// // A translator from Rust is any such value to the macro (its scalar need not be 1), so
    /// // the moved point's weight is divided out by `down`.
    /// let moved: Vector<f32> = cga! { let t: Translator = t; let p: Point = p; down(t * p * reverse(t)) };
    /// assert!(Vec3::from(moved).abs_diff_eq(Vec3::new(1.5, 2.0, 2.0), 1e-6));
    /// assert_eq!(Vec3::from(t), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    Translator { scalar, e1inf, e2inf, e3inf }
}

named_type! {
    /// A motor — a rigid motion, rotation then translation `T R` — with the even blades of a
    /// rotor times a translator: `scalar`, `e23 e31 e12`, `e1inf e2inf e3inf` and
    /// `e123inf`. The sandwich `M x ~M` rotates, then moves. Converts to and from
    /// `(glam::Quat, glam::Vec3)` (rotation, translation) and `glam::Affine3A` (its rigid
    /// part), and the f64 twins.
    ///
    /// ```
    /// use cga_core::{cga, Motor, Point, Vector};
    /// use glam::{Quat, Vec3};
    /// let (q, t) = (Quat::from_rotation_z(0.5), Vec3::new(1.0, 2.0, 3.0));
    /// let m = Motor::from((q, t));
    /// let p: Point<f32> = Vec3::new(1.0, 0.0, 0.0).into();
    /// // To the macro a Rust motor is any value of these blades (not known to be a versor),
    /// // so the sandwich's vector part is taken and its weight divided out.
    /// let moved: Vector<f32> = cga! { let m: Motor = m; let p: Point = p; down(grade(m * p * reverse(m), 1)) };
    /// assert!(Vec3::from(moved).abs_diff_eq(q * Vec3::X + t, 1e-6));
    /// let (q2, t2) = <(Quat, Vec3)>::from(m);
    /// assert!(q2.abs_diff_eq(q, 1e-6) && t2.abs_diff_eq(t, 1e-6));
    /// ```
    Motor { scalar, e23, e31, e12, e1inf, e2inf, e3inf, e123inf }
}

named_type! {
    /// A multiple of the pseudoscalar `I = e1∧e2∧e3∧e4∧e5 = e0123inf`.
    ///
    /// ```
    /// use cga_core::{cga, Pseudoscalar};
    /// let s = 2.0f64;
    /// let i: Pseudoscalar<f64> = cga! { s * e12345 };
    /// assert_eq!(i.e0123inf, 2.0);
    /// ```
    Pseudoscalar { e0123inf }
}

/// A normalised conformal point `up(x) = x + ½|x|² einf + e0`, stored as its Euclidean
/// coordinates: `e0 = 1` and `einf = ½|x|²` are implied by the type.
///
/// ```
/// use cga_core::{cga, Point};
/// let p: Point<f32> = glam::Vec3::new(1.0, 2.0, 3.0).into();
/// let q: Point<f32> = cga! { let p: Point = p; let t: Point = p; t };
/// assert_eq!(q, p);
/// let d: f32 = cga! { let p: Point = p; p << p };
/// assert_eq!(d, 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Point<T> {
    /// The `e1` coordinate.
    pub x: T,
    /// The `e2` coordinate.
    pub y: T,
    /// The `e3` coordinate.
    pub z: T,
}

impl<T> Point<T> {
    /// The point at `(x, y, z)`.
    #[inline]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Point { x, y, z }
    }
}

impl<T> NamedType for Point<T> {
    const NAME: &'static str = "Point";
    const FIELDS: &'static [&'static str] = &["x", "y", "z"];
}

impl<T: Scalar> From<Point<T>> for Multivector<T> {
    fn from(p: Point<T>) -> Self {
        Multivector::up(p.x, p.y, p.z)
    }
}

impl<T> NamedType for Multivector<T> {
    const NAME: &'static str = "Multivector";
    const FIELDS: &'static [&'static str] = &["coefficients"];
}

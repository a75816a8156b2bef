//! The named blade types. Each stores only the coefficients that can be non-zero; a
//! coefficient fixed by the type (Gaigen 2's `Sphere(e0=1, …)`) has no field at all.
//! Field names are the blade names of the `cga!` language (`e31` is `e3∧e1`).

use crate::{Multivector, Scalar};

/// A type of the `cga!` language with a fixed blade layout.
///
/// The macro and these structs share one layout definition; a test compares
/// [`NamedType::FIELDS`] with the macro's table for every type.
pub trait NamedType {
    /// The type's name in `cga!` (`"Sphere"`).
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
    /// use cga_core::{cga, Sphere};
    /// let (x, y, z, r) = (1.0f64, 2.0, 2.0, 0.5);
    /// let s: Sphere<f64> = cga! { up(x, y, z) - 0.5 * r * r * einf };
    /// assert_eq!((s.e1, s.e2, s.e3, s.einf), (1.0, 2.0, 2.0, 4.375));
    /// ```
    Sphere { e1, e2, e3, einf } fixed { "e0" = 1.0 }
}

named_type! {
    /// A dual sphere centred at the origin, `e0 − ½r² einf` (Gaigen 2's `originSphere`).
    ///
    /// ```
    /// use cga_core::{cga, OriginSphere};
    /// let l1 = 1.4f32;
    /// let s: OriginSphere<f32> = cga! { e0 - 0.5 * l1 * l1 * einf };
    /// assert_eq!(s.e0, 1.0);
    /// ```
    OriginSphere { e0, einf }
}

named_type! {
    /// A dual plane `n + d einf` (unit normal `n`, distance `d` from the origin).
    ///
    /// ```
    /// use cga_core::{cga, Plane};
    /// let d = 3.0f64;
    /// let plane: Plane<f64> = cga! { e3 + d * einf };
    /// assert_eq!((plane.e3, plane.einf), (1.0, 3.0));
    /// ```
    Plane { e1, e2, e3, einf }
}

named_type! {
    /// A dual line: the Euclidean bivector `e23 e31 e12` (the direction's dual) and the
    /// moment part `e1inf e2inf e3inf`. `dual(e0 ^ p ^ einf)` is the line through the origin
    /// and `p`.
    ///
    /// ```
    /// use cga_core::{cga, Line};
    /// let (x, y, z) = (0.0f64, 0.0, 2.0);
    /// // A typed let names the type: an untyped Euclidean bivector would be the narrower Rotor.
    /// let l: Line<f64> = cga! { let l: Line = dual(e0 ^ up(x, y, z) ^ einf); l };
    /// // −2 e12 = 2 e2∧e1 = 2k: a line through the origin is the pure quaternion of its direction.
    /// assert_eq!((l.e12, l.e1inf, l.e2inf, l.e3inf), (-2.0, 0.0, 0.0, 0.0));
    /// ```
    Line { e23, e31, e12, e1inf, e2inf, e3inf }
}

named_type! {
    /// A bivector holding a dual circle, such as the intersection `s1 ^ s2` of two dual
    /// spheres: all ten bivectors, Euclidean (`e23 e31 e12`), with `einf`, with `e0`, and
    /// `e0inf`.
    ///
    /// ```
    /// use cga_core::{cga, Circle};
    /// let (x, y, z, l1, l2) = (1.0f32, 1.0, 1.0, 1.4, 1.3);
    /// let c: Circle<f32> = cga! {
    ///     let s1 = up(x, y, z) - 0.5 * l2 * l2 * einf;
    ///     let s2 = e0 - 0.5 * l1 * l1 * einf;
    ///     s1 ^ s2
    /// };
    /// assert_eq!(c.e01, -1.0); // e1 ∧ e0 = −e01, times x = 1
    /// ```
    Circle { e23, e31, e12, e1inf, e2inf, e3inf, e01, e02, e03, e0inf }
}

named_type! {
    /// A bivector holding a point pair (the paper's `PP`, the dual of a circle meeting a
    /// plane). Same layout as [`Circle`]; an untyped `cga!` value of this shape becomes a
    /// `Circle`, so name a `PointPair` with a typed let.
    ///
    /// ```
    /// use cga_core::{cga, PointPair};
    /// let (x, y, z) = (1.0f64, 0.0, 0.0);
    /// let pp: PointPair<f64> = cga! { let pp: PointPair = up(x, y, z) ^ e0; pp };
    /// assert_eq!(pp.e01, -1.0);
    /// ```
    PointPair { e23, e31, e12, e1inf, e2inf, e3inf, e01, e02, e03, e0inf }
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

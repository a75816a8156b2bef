//! Conversions between the named types and `mint`'s, the interchange types most Rust math
//! and engine crates speak (nalgebra, cgmath, ultraviolet, Bevy through glam, …).
//!
//! The quaternion mapping is the glam one: `mint::Quaternion { v: (x, y, z), s: w }` is the
//! rotor `w − x e23 − y e31 − z e12`.
//!
//! ```
//! use cga_core::{Point, Rotor};
//! let p: Point<f64> = mint::Point3 { x: 1.0, y: 2.0, z: 3.0 }.into();
//! assert_eq!((p.x, p.y, p.z), (1.0, 2.0, 3.0));
//! let q = mint::Quaternion { v: mint::Vector3 { x: 0.0, y: 0.0, z: 0.6 }, s: 0.8 };
//! let r: Rotor<f64> = q.into();
//! assert_eq!((r.scalar, r.e12), (0.8, -0.6));
//! assert_eq!(mint::Quaternion::from(r), q);
//! ```

use core::ops::Neg;

use crate::{Point, Rotor, Vector};

impl<T> From<mint::Point3<T>> for Point<T> {
    #[inline]
    fn from(p: mint::Point3<T>) -> Self {
        Point::new(p.x, p.y, p.z)
    }
}

impl<T> From<Point<T>> for mint::Point3<T> {
    /// The point's Euclidean position.
    #[inline]
    fn from(p: Point<T>) -> Self {
        mint::Point3 { x: p.x, y: p.y, z: p.z }
    }
}

impl<T> From<mint::Vector3<T>> for Vector<T> {
    #[inline]
    fn from(v: mint::Vector3<T>) -> Self {
        Vector::new(v.x, v.y, v.z)
    }
}

impl<T> From<Vector<T>> for mint::Vector3<T> {
    #[inline]
    fn from(v: Vector<T>) -> Self {
        mint::Vector3 { x: v.e1, y: v.e2, z: v.e3 }
    }
}

impl<T: Neg<Output = T>> From<mint::Quaternion<T>> for Rotor<T> {
    #[inline]
    fn from(q: mint::Quaternion<T>) -> Self {
        Rotor::new(q.s, -q.v.x, -q.v.y, -q.v.z)
    }
}

impl<T: Neg<Output = T>> From<Rotor<T>> for mint::Quaternion<T> {
    /// The quaternion with the rotor's coefficients; it is unit length when the rotor is
    /// normalised.
    #[inline]
    fn from(r: Rotor<T>) -> Self {
        mint::Quaternion { v: mint::Vector3 { x: -r.e23, y: -r.e31, z: -r.e12 }, s: r.scalar }
    }
}

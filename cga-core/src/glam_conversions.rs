//! Conversions between the named types and `glam`, f32 and f64 alike.
//!
//! Quaternions map to rotors with `i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1` (the paper's
//! section 2): `Quat::from_xyzw(x, y, z, w)` is the rotor `w − x e23 − y e31 − z e12`.

use glam::{DQuat, DVec3, Quat, Vec3};

use crate::{Point, Rotor, Vector};

macro_rules! glam_conversions {
    ($t:ty, $vec:ty, $quat:ty) => {
        impl From<$vec> for Vector<$t> {
            #[inline]
            fn from(v: $vec) -> Self {
                Vector::new(v.x, v.y, v.z)
            }
        }

        impl From<Vector<$t>> for $vec {
            #[inline]
            fn from(v: Vector<$t>) -> Self {
                <$vec>::new(v.e1, v.e2, v.e3)
            }
        }

        impl From<$vec> for Point<$t> {
            #[inline]
            fn from(v: $vec) -> Self {
                Point::new(v.x, v.y, v.z)
            }
        }

        impl From<Point<$t>> for $vec {
            /// The point's Euclidean position.
            #[inline]
            fn from(p: Point<$t>) -> Self {
                <$vec>::new(p.x, p.y, p.z)
            }
        }

        impl From<$quat> for Rotor<$t> {
            #[inline]
            fn from(q: $quat) -> Self {
                Rotor::new(q.w, -q.x, -q.y, -q.z)
            }
        }

        impl From<Rotor<$t>> for $quat {
            /// The quaternion with the rotor's coefficients; it is unit length when the rotor
            /// is normalised.
            #[inline]
            fn from(r: Rotor<$t>) -> Self {
                <$quat>::from_xyzw(-r.e23, -r.e31, -r.e12, r.scalar)
            }
        }
    };
}

glam_conversions!(f32, Vec3, Quat);
glam_conversions!(f64, DVec3, DQuat);

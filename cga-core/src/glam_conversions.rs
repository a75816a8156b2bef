//! Conversions between the named types and `glam`, f32 and f64 alike.
//!
//! Quaternions map to rotors with `i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1` (the paper's
//! section 2): `Quat::from_xyzw(x, y, z, w)` is the rotor `w − x e23 − y e31 − z e12`.

use glam::{Affine3A, DAffine3, DQuat, DVec3, Quat, Vec3};

use crate::{Motor, Point, Rotor, Translator, Vector};

macro_rules! glam_conversions {
    ($t:ty, $vec:ty, $quat:ty, $affine:ty) => {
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

        impl From<$vec> for Translator<$t> {
            /// The translator `1 + ½ einf t` that moves by `t`.
            #[inline]
            fn from(t: $vec) -> Self {
                Translator::new(1.0, -0.5 * t.x, -0.5 * t.y, -0.5 * t.z)
            }
        }

        impl From<Translator<$t>> for $vec {
            /// The translation a translator moves by (its scale divided out).
            #[inline]
            fn from(t: Translator<$t>) -> Self {
                <$vec>::new(t.e1inf, t.e2inf, t.e3inf) * (-2.0 / t.scalar)
            }
        }

        impl From<($quat, $vec)> for Motor<$t> {
            /// The motor `T R` that rotates by `q`, then moves by `t`:
            /// `w − x e23 − y e31 − z e12 − ½(w t + t × v)·(e1inf, e2inf, e3inf) + ½(t · v) e123inf`
            /// for `q = (v, w)`.
            #[inline]
            fn from((q, t): ($quat, $vec)) -> Self {
                let v = <$vec>::new(q.x, q.y, q.z);
                let moment = (t * q.w + t.cross(v)) * -0.5;
                Motor::new(q.w, -q.x, -q.y, -q.z, moment.x, moment.y, moment.z, 0.5 * t.dot(v))
            }
        }

        impl From<Motor<$t>> for ($quat, $vec) {
            /// The rotation and the translation of a motor `T R` (its rotor part normalised):
            /// with `m = −2 (e1inf, e2inf, e3inf)` and `p = 2 e123inf`,
            /// `t = (w m + p v + v × m) / |q|²`.
            #[inline]
            fn from(m: Motor<$t>) -> Self {
                let q = <$quat>::from_xyzw(-m.e23, -m.e31, -m.e12, m.scalar);
                let v = <$vec>::new(q.x, q.y, q.z);
                let moment = <$vec>::new(m.e1inf, m.e2inf, m.e3inf) * -2.0;
                let p = 2.0 * m.e123inf;
                let t = (moment * q.w + v * p + v.cross(moment)) / q.length_squared();
                (q.normalize(), t)
            }
        }

        impl From<$affine> for Motor<$t> {
            /// The rigid part of an affine map (its rotation and translation; a scale is
            /// dropped).
            #[inline]
            fn from(a: $affine) -> Self {
                let (_, rotation, translation) = a.to_scale_rotation_translation();
                Motor::from((rotation, translation))
            }
        }

        impl From<Motor<$t>> for $affine {
            #[inline]
            fn from(m: Motor<$t>) -> Self {
                let (rotation, translation) = <($quat, $vec)>::from(m);
                <$affine>::from_rotation_translation(rotation, translation)
            }
        }
    };
}

glam_conversions!(f32, Vec3, Quat, Affine3A);
glam_conversions!(f64, DVec3, DQuat, DAffine3);

//! Arm IK the IKAN way (Tolani, Goswami and Badler 2000), written here for the benchmark with
//! `ik`'s conventions: the elbow angle from the law of cosines, the elbow on its circle from
//! the circle's centre, radius and swivel frame, the shoulder as a rotation matrix built from
//! the elbow and wrist directions, its joint angles with `acos`/`atan2`, and finally the
//! matrix → quaternion conversion an animation system needs.

macro_rules! conventional {
    ($module:ident, $t:ident, $Vec3:ident, $Quat:ident, $Mat3:ident) => {
        /// The IKAN-style solver in this precision.
        pub mod $module {
            use glam::{$Mat3, $Quat, $Vec3};

            /// The pose.
            #[derive(Clone, Copy, Debug)]
            pub struct Solution {
                /// The shoulder's rotation.
                pub shoulder: $Quat,
                /// The elbow's rotation about +X.
                pub elbow: $Quat,
            }

            /// Solves a reachable target `pw` with the given swivel for the arm `l1`, `l2`.
            ///
            /// ```
            #[doc = concat!("use glam::", stringify!($Vec3), " as V;")]
            #[doc = concat!("let s = benches::conventional::", stringify!($module), "::solve(1.4, 1.3, V::new(1.1, 1.1, 1.1), 0.5);")]
            /// assert!(s.shoulder.is_normalized());
            /// ```
            #[inline]
            pub fn solve(l1: $t, l2: $t, pw: $Vec3, swivel: $t) -> Solution {
                let d = pw.length();
                let n = pw / d;
                // The elbow angle by the law of cosines.
                let theta4 = ((d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0).acos();
                // The elbow circle: centre, radius and the swivel frame from the reference axis.
                let along = (d * d + l1 * l1 - l2 * l2) / (2.0 * d);
                let radius = (l1 * l1 - along * along).max(0.0).sqrt();
                let reference = if n.x.abs().max(n.y.abs()) <= 1e-12 { $Vec3::Y } else { $Vec3::Z };
                let u0 = (reference - n * reference.dot(n)).normalize();
                let v0 = n.cross(u0);
                let (sin, cos) = swivel.sin_cos();
                let u = u0 * cos + v0 * sin;
                let elbow_pos = n * along + u * radius;
                // The shoulder's rotation matrix: z along the upper arm, x the normal of the plane
                // of upper arm and forearm (the swivel frame's when the arm is straight).
                let z = elbow_pos / l1;
                let x = z.cross(pw - elbow_pos);
                let x = if x.length_squared() > 1e-12 * l2 * l2 { x.normalize() } else { u.cross(n) };
                let y = z.cross(x);
                let matrix = $Mat3::from_cols(x, y, z);
                Solution { shoulder: $Quat::from_mat3(&matrix), elbow: $Quat::from_rotation_x(theta4) }
            }
        }
    };
}

conventional!(single, f32, Vec3, Quat, Mat3);
conventional!(double, f64, DVec3, DQuat, DMat3);

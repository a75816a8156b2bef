//! The same geometry as the best vector algebra I can write with glam: no matrix, no
//! inverse trigonometry; half angles from well-conditioned factored forms.
//!
//! The shoulder is `F · Rx(−γ)`: `F` takes the local frame to (swivel normal `u × n`,
//! swivel direction `u`, shoulder→wrist `n`), and `γ` tilts the upper arm from `n` towards
//! `u` onto the elbow.

macro_rules! glam_by_hand {
    ($module:ident, $t:ident, $Vec3:ident, $Quat:ident, $Mat3:ident) => {
        /// The glam solver in this precision.
        pub mod $module {
            use glam::{$Mat3, $Quat, $Vec3};

            /// `(cos ½θ, sin ½θ)` from `(cos θ, sin θ)` with `sin θ ≥ 0`, far from 0/0.
            #[inline]
            fn half_angle(cos: $t, sin: $t) -> ($t, $t) {
                let (c, s) = if cos >= 0.0 { (1.0 + cos, sin) } else { (sin, 1.0 - cos) };
                let length = (c * c + s * s).sqrt();
                (c / length, s / length)
            }

            /// Solves a reachable target `pw` with the given swivel: `(shoulder, elbow)`.
            ///
            /// ```
            #[doc = concat!("use glam::", stringify!($Vec3), " as V;")]
            #[doc = concat!("let (s, e) = benches::glam_by_hand::", stringify!($module), "::solve(1.4, 1.3, V::new(1.1, 1.1, 1.1), 0.5);")]
            /// assert!(s.is_normalized() && e.is_normalized());
            /// ```
            #[inline]
            pub fn solve(l1: $t, l2: $t, pw: $Vec3, swivel: $t) -> ($Quat, $Quat) {
                let d = pw.length();
                let n = pw / d;
                let reference = if n.x.abs().max(n.y.abs()) <= 1e-12 { $Vec3::Y } else { $Vec3::Z };
                let u0 = reference.reject_from_normalized(n).normalize();
                let (sin, cos) = swivel.sin_cos();
                let u = u0 * cos + n.cross(u0) * sin;
                // The elbow: `along` n + `radius` u, as the angle γ from n.
                let along = ((d - l2) * (d + l2) + l1 * l1) / (2.0 * d);
                let cos_gamma = (along / l1).clamp(-1.0, 1.0);
                let sin_gamma = ((1.0 - cos_gamma) * (1.0 + cos_gamma)).max(0.0).sqrt();
                let (c, s) = half_angle(cos_gamma, sin_gamma);
                let frame = $Quat::from_mat3(&$Mat3::from_cols(u.cross(n), u, n));
                let shoulder = frame * $Quat::from_xyzw(-s, 0.0, 0.0, c);
                // The elbow's half angle, both parts from factored (Heron-like) forms.
                let four_l1_l2 = 4.0 * l1 * l2;
                let cos_half = ((d - l1 + l2) * (d + l1 - l2) / four_l1_l2).max(0.0).sqrt();
                let sin_half = ((l1 + l2 - d) * (l1 + l2 + d) / four_l1_l2).max(0.0).sqrt();
                let elbow = $Quat::from_xyzw(sin_half, 0.0, 0.0, cos_half).normalize();
                (if shoulder.w < 0.0 { -shoulder } else { shoulder }, elbow)
            }
        }
    };
}

glam_by_hand!(single, f32, Vec3, Quat, Mat3);
glam_by_hand!(double, f64, DVec3, DQuat, DMat3);

//! The public solver's f32 and f64 twins: `Arm`, `DArm` and their poses, thin wrappers of the
//! generic solver in `arm.rs` (glam's types in, arrays to it, glam's types out).

use glam::{DQuat, DVec3, Quat, Vec3};

use crate::arm::{swivel_sin_cos_towards, ArmOf, UnitArm};
use crate::precision::Precision;
use crate::IkError;

macro_rules! arm_solver {
    (
        $Arm:ident, $Pose:ident, $Pose7:ident, $solve:ident, $t:ident, $Vec3:ident, $Quat:ident
    ) => {
        /// An arm: the upper arm `L1` from the shoulder (at the origin) to the elbow, and the
        /// forearm `L2` from the elbow to the wrist.
        ///
        #[doc = concat!("The `", stringify!($t), "` solver; see the crate documentation for the conventions.")]
        ///
        /// ```
        #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
        #[doc = concat!("let pose = arm.solve(glam::", stringify!($Vec3), "::new(1.1, 1.1, 1.1), 0.5)?;")]
        /// let (elbow, wrist) = arm.forward(&pose);
        /// assert!((wrist - elbow).length() - 1.3 < 1e-5);
        /// # Ok::<(), ik::IkError>(())
        /// ```
        #[derive(Clone, Copy, PartialEq)]
        pub struct $Arm {
            /// The lengths, and what every solve needs of them (the generic solver).
            arm: ArmOf<$t>,
        }

        impl core::fmt::Debug for $Arm {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_struct(stringify!($Arm)).field("l1", &self.arm.l1).field("l2", &self.arm.l2).finish()
            }
        }

        /// The joint rotations of a solved arm: the shoulder's three degrees of freedom and
        /// the elbow's hinge (`elbow = from_rotation_x(θ4)`, `θ4 ∈ [0, π]`).
        ///
        /// ```
        #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.0, 1.0)?;")]
        #[doc = concat!("let pose: ik::", stringify!($Pose), " = arm.solve(glam::", stringify!($Vec3), "::new(0.0, 1.0, 1.0), 0.0)?;")]
        /// assert!(pose.shoulder.is_normalized() && pose.elbow.w >= 0.0);
        /// // `#[repr(C)]` and `bytemuck::Pod`: the shoulder's x, y, z, w, then the elbow's.
        #[doc = concat!("let numbers: &[", stringify!($t), "; 8] = bytemuck::cast_ref(&pose);")]
        /// assert_eq!((numbers[3], numbers[4]), (pose.shoulder.w, pose.elbow.x));
        /// # Ok::<(), ik::IkError>(())
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
        #[repr(C)]
        pub struct $Pose {
            /// The shoulder's rotation (unit up to rounding, `w ≥ 0`).
            pub shoulder: $Quat,
            /// The elbow's rotation about the upper arm's local `+X` (unit up to rounding, `w ≥ 0`).
            pub elbow: $Quat,
        }

        /// A full 7-DOF pose: shoulder (3), elbow (1) and wrist (3), from
        #[doc = concat!("[`", stringify!($Arm), "::solve_hand`].")]
        ///
        /// The hand frame sits at the wrist; in the zero pose it is aligned with the world
        /// frame (so the hand points along the forearm, `+Z`). `shoulder * elbow * wrist` is the
        /// hand's world orientation.
        ///
        /// ```
        #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
        #[doc = concat!("let hand = glam::", stringify!($Quat), "::from_rotation_y(0.3);")]
        #[doc = concat!("let pose = arm.solve_hand(glam::", stringify!($Vec3), "::new(0.5, 0.5, 1.5), hand, 0.0)?;")]
        /// assert!((pose.shoulder * pose.elbow * pose.wrist).abs_diff_eq(hand, 1e-5));
        /// # Ok::<(), ik::IkError>(())
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $Pose7 {
            /// The shoulder's rotation (unit, `w ≥ 0`).
            pub shoulder: $Quat,
            /// The elbow's rotation about local `+X` (unit, `w ≥ 0`).
            pub elbow: $Quat,
            /// The wrist's rotation relative to the forearm (unit, `w ≥ 0`).
            pub wrist: $Quat,
        }

        /// A unit quaternion with `w ≥ 0` (the same rotation).
        fn canonical(q: $Quat) -> $Quat {
            let q = q.normalize();
            if q.w < 0.0 {
                -q
            } else {
                q
            }
        }

        /// A pose from the generic solver's quaternions.
        #[inline(always)]
        fn pose_of((shoulder, elbow): crate::arm::Quaternions<$t>) -> $Pose {
            $Pose { shoulder: $Quat::from_array(shoulder), elbow: $Quat::from_array(elbow) }
        }

        impl $Arm {
            /// The boundary tolerance, relative to `L1 + L2`: targets outside the reachable
            /// shell by at most this much are solved as if on its boundary (16 machine epsilons).
            ///
            /// ```
            #[doc = concat!("use ik::", stringify!($Arm), " as A;")]
            #[doc = concat!("let arm = A::new(1.0, 1.0)?;")]
            #[doc = concat!("let just_outside = glam::", stringify!($Vec3), "::X * (2.0 + A::TOLERANCE);")]
            /// assert!(arm.solve(just_outside, 0.0).is_ok());
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub const TOLERANCE: $t = <$t as Precision>::TOLERANCE;

            /// The shortest segment the solver accepts, relative to `L1 + L2`.
            ///
            /// ```
            #[doc = concat!("use ik::", stringify!($Arm), " as A;")]
            /// assert_eq!(A::new(1.0, A::MIN_RATIO / 2.0), Err(ik::IkError::DegenerateArm));
            /// ```
            pub const MIN_RATIO: $t = <$t as Precision>::MIN_RATIO;

            /// An arm with upper arm `l1` and forearm `l2`; both must be finite and positive
            /// ([`IkError::InvalidLength`]), and neither shorter than
            #[doc = concat!("[`", stringify!($Arm), "::MIN_RATIO`] of their sum ([`IkError::DegenerateArm`]).")]
            ///
            /// ```
            #[doc = concat!("assert!(ik::", stringify!($Arm), "::new(1.4, 1.3).is_ok());")]
            #[doc = concat!("assert_eq!(ik::", stringify!($Arm), "::new(0.0, 1.3), Err(ik::IkError::InvalidLength));")]
            #[doc = concat!("assert_eq!(ik::", stringify!($Arm), "::new(", stringify!($t), "::NAN, 1.3), Err(ik::IkError::InvalidLength));")]
            /// ```
            pub fn new(l1: $t, l2: $t) -> Result<Self, IkError> {
                Ok($Arm { arm: ArmOf::new(l1, l2)? })
            }

            /// [`Self::new`] for lengths `arm::check_lengths` accepted.
            #[inline(always)]
            pub(crate) fn from_checked_lengths(l1: $t, l2: $t) -> Self {
                $Arm { arm: ArmOf::from_checked_lengths(l1, l2) }
            }

            /// The upper arm's length `L1`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(ik::", stringify!($Arm), "::new(1.4, 1.3)?.upper_arm(), 1.4);")]
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn upper_arm(&self) -> $t {
                self.arm.l1
            }

            /// The forearm's length `L2`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(ik::", stringify!($Arm), "::new(1.4, 1.3)?.forearm(), 1.3);")]
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn forearm(&self) -> $t {
                self.arm.l2
            }

            /// The reachable distances from the shoulder, `(|L1 − L2|, L1 + L2)`.
            ///
            /// ```
            #[doc = concat!("let (min, max) = ik::", stringify!($Arm), "::new(1.0, 3.0)?.reach();")]
            /// assert_eq!((min, max), (2.0, 4.0));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn reach(&self) -> ($t, $t) {
                self.arm.reach()
            }

            /// Solves for the wrist target `pw` with the given swivel angle (radians).
            ///
            /// Every target in the reachable shell `|L1 − L2| ≤ |pw| ≤ L1 + L2` is solved, the
            /// shell's boundary included; targets outside it by at most
            #[doc = concat!("[`", stringify!($Arm), "::TOLERANCE`]`·(L1 + L2)` are solved as if on the boundary.")]
            /// Errors: [`IkError::NonFinite`] for NaN or infinite inputs,
            /// [`IkError::Unreachable`] for targets farther out.
            ///
            /// ```
            #[doc = concat!("use glam::", stringify!($Vec3), " as V;")]
            #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
            /// // Straight up with the elbow straight: the zero pose.
            /// let pose = arm.solve(V::new(0.0, 0.0, 2.7), 0.0)?;
            /// let (elbow, wrist) = arm.forward(&pose);
            /// assert!(elbow.abs_diff_eq(V::new(0.0, 0.0, 1.4), 1e-6) && wrist.abs_diff_eq(V::new(0.0, 0.0, 2.7), 1e-6));
            /// assert!(matches!(arm.solve(V::new(3.0, 0.0, 0.0), 0.0), Err(ik::IkError::Unreachable { .. })));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            #[inline]
            pub fn solve(&self, pw: $Vec3, swivel: $t) -> Result<$Pose, IkError> {
                if self.certainly_valid(pw, swivel) {
                    return Ok(pose_of(self.arm.solve_certainly_valid(pw.to_array(), swivel)));
                }
                self.solve_checked(pw, swivel)
            }

            /// [`Self::solve`] for a target the quick test is not sure of: the exact checks,
            /// then the solve with the sine and cosine's range test (out of line and cold, so
            /// the accepted path holds the quick test and the kernel only).
            #[cold]
            #[inline(never)]
            fn solve_checked(&self, pw: $Vec3, swivel: $t) -> Result<$Pose, IkError> {
                self.check(pw, swivel)?;
                Ok(self.solve_reachable(pw, swivel))
            }

            /// True when [`Self::check`] certainly accepts the target (false says nothing).
            #[inline(always)]
            pub(crate) fn certainly_valid(&self, pw: $Vec3, swivel: $t) -> bool {
                self.arm.certainly_valid(pw.to_array(), swivel)
            }

            /// Like [`Self::solve`], but a target out of reach is moved along its ray to the
            /// nearest reachable distance (IKAN's behaviour). Still an error: non-finite
            /// input, and `pw = 0` when `L1 ≠ L2` (the ray has no direction).
            ///
            /// ```
            #[doc = concat!("use glam::", stringify!($Vec3), " as V;")]
            #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
            /// let pose = arm.solve_clamped(V::new(10.0, 0.0, 0.0), 0.0)?;
            /// let (_, wrist) = arm.forward(&pose);
            /// assert!(wrist.abs_diff_eq(V::new(2.7, 0.0, 0.0), 1e-5));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn solve_clamped(&self, pw: $Vec3, swivel: $t) -> Result<$Pose, IkError> {
                if !swivel.is_finite() {
                    return Err(IkError::NonFinite);
                }
                Ok(pose_of(self.arm.solve_reachable(self.arm.clamped_target(pw.to_array())?, swivel)))
            }

            /// The solver proper, for a finite target within the (tolerant) shell. Inline, so
            /// that a caller's loop holds the straight-line kernel (as glam's methods are).
            #[inline]
            pub(crate) fn solve_reachable(&self, pw: $Vec3, swivel: $t) -> $Pose {
                pose_of(self.arm.solve_reachable(pw.to_array(), swivel))
            }

            /// [`Self::solve_reachable_sin_cos`] for the target `distance · n` (`n` unit, the
            /// distance within the tolerant shell), without recomputing either.
            #[inline(always)]
            pub(crate) fn solve_along(&self, distance: $t, n: $Vec3, sin_cos: ($t, $t)) -> $Pose {
                pose_of(self.arm.solve_along(distance, n.to_array(), sin_cos))
            }

            /// Checks a target as [`Self::solve`] does: finite and within the (tolerant) shell.
            pub(crate) fn check(&self, pw: $Vec3, swivel: $t) -> Result<(), IkError> {
                self.arm.check(pw.to_array(), swivel)
            }

            /// The swivel angle (radians, in `(−π, π]`) at which the elbow sits at
            /// `elbow_pos` for a wrist at `wrist_pos`: the inverse of the swivel parameter of
            #[doc = concat!("[`", stringify!($Arm), "::solve`].")]
            /// The angle is measured about the shoulder→wrist direction from the swivel
            /// reference (`+Z`, or `+Y` for wrists on the Z axis); 0 when the elbow lies on
            /// that axis.
            ///
            /// ```
            #[doc = concat!("use glam::", stringify!($Vec3), " as V;")]
            #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
            /// let target = V::new(1.1, 1.1, 1.1);
            /// let (elbow, wrist) = arm.forward(&arm.solve(target, 1.25)?);
            /// assert!((arm.swivel_of(elbow, wrist) - 1.25).abs() < 1e-4);
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn swivel_of(&self, elbow_pos: $Vec3, wrist_pos: $Vec3) -> $t {
                let (sin, cos) = self.swivel_sin_cos_of(elbow_pos, wrist_pos);
                sin.atan2(cos)
            }

            /// The sine and cosine of [`Self::swivel_of`] (unit; `(0, 1)` where it is 0 because
            /// the elbow lies on the axis), without the angle.
            pub(crate) fn swivel_sin_cos_of(&self, elbow_pos: $Vec3, wrist_pos: $Vec3) -> ($t, $t) {
                self.arm.swivel_sin_cos_of(elbow_pos.to_array(), wrist_pos.to_array())
            }

            /// Like [`Self::solve`], with the swivel that keeps the elbow where `previous` had it:
            /// the elbow goes to the side of the new shoulder→wrist line where the previous elbow
            /// was (for a previous arm nearly straight, the side its hinge bent towards), so a
            /// moving target gives a continuous pose sequence — across the Z axis, where the
            /// swivel's reference turns, and through full extension.
            ///
            /// One place stays discontinuous, as it must with the elbow's bend in [0, π]: a
            /// target passing through the shoulder of an arm with `L1 = L2`. The elbow and wrist
            /// move continuously there, but the arm's plane turns over, and with it the
            /// shoulder's roll, by π.
            ///
            /// ```
            #[doc = concat!("use glam::", stringify!($Vec3), " as V;")]
            #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
            /// let mut pose = arm.solve(V::new(1.0, 0.5, 1.0), 0.7)?;
            /// for step in 1..=100 {
            #[doc = concat!("    let target = V::new(1.0 - 0.02 * step as ", stringify!($t), ", 0.5, 1.0);")]
            ///     let next = arm.solve_near(target, &pose)?;
            ///     assert!(next.shoulder.dot(pose.shoulder).abs() > 0.999);
            ///     pose = next;
            /// }
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn solve_near(&self, pw: $Vec3, previous: &$Pose) -> Result<$Pose, IkError> {
                let (elbow, _) = self.forward(previous);
                let axis = pw.try_normalize().unwrap_or($Vec3::Z);
                let offset = elbow.reject_from_normalized(axis);
                // The previous hinge bent the forearm away from `axis × hinge`, so the elbow was
                // on that side: the same half-plane as `offset` where `offset` is not ~0.
                let side = if offset.length() > 1e-3 * self.arm.l1 {
                    offset
                } else {
                    axis.cross(previous.shoulder * $Vec3::X)
                };
                self.solve(pw, self.swivel_of(side, pw))
            }

            /// The elbow and wrist positions of a pose (the definition of the conventions):
            /// `elbow = shoulder * (L1·Z)`, `wrist = elbow + (shoulder * elbow) * (L2·Z)`.
            ///
            /// ```
            #[doc = concat!("use glam::{", stringify!($Quat), " as Q, ", stringify!($Vec3), " as V};")]
            #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.0, 2.0)?;")]
            #[doc = concat!("let pose = ik::", stringify!($Pose), " { shoulder: Q::IDENTITY, elbow: Q::from_rotation_x(std::f64::consts::FRAC_PI_2 as _) };")]
            /// let (elbow, wrist) = arm.forward(&pose);
            /// assert!(elbow.abs_diff_eq(V::Z, 1e-6) && wrist.abs_diff_eq(V::new(0.0, -2.0, 1.0), 1e-6));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn forward(&self, pose: &$Pose) -> ($Vec3, $Vec3) {
                let elbow = pose.shoulder * ($Vec3::Z * self.arm.l1);
                let wrist = elbow + (pose.shoulder * pose.elbow) * ($Vec3::Z * self.arm.l2);
                (elbow, wrist)
            }

            /// Full 7-DOF: places the wrist at `hand_pos` with the given swivel and adds the
            /// wrist rotation that gives the hand the world orientation `hand_rot`, so that
            /// `shoulder * elbow * wrist == hand_rot` (up to sign; `hand_rot` need not be unit
            /// length, but must not be zero: [`IkError::InvalidRotation`]). See
            #[doc = concat!("[`", stringify!($Pose7), "`] for the hand frame.")]
            ///
            /// ```
            #[doc = concat!("use glam::{", stringify!($Quat), " as Q, ", stringify!($Vec3), " as V};")]
            #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.4, 1.3)?;")]
            /// let hand = Q::from_rotation_z(1.0) * Q::from_rotation_x(0.5);
            /// let pose = arm.solve_hand(V::new(-0.4, 1.2, 0.9), hand, 0.3)?;
            /// let total = pose.shoulder * pose.elbow * pose.wrist;
            /// assert!(total.abs_diff_eq(hand, 1e-5) || total.abs_diff_eq(-hand, 1e-5));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn solve_hand(&self, hand_pos: $Vec3, hand_rot: $Quat, swivel: $t) -> Result<$Pose7, IkError> {
                if !hand_rot.is_finite() {
                    return Err(IkError::NonFinite);
                }
                // Normalised after scaling by the largest component, so huge ones cannot overflow.
                let largest = hand_rot.to_array().iter().fold(0.0 as $t, |m, c| m.max(c.abs()));
                if largest == 0.0 {
                    return Err(IkError::InvalidRotation);
                }
                let hand_rot = (hand_rot / largest).normalize();
                let arm = self.solve(hand_pos, swivel)?;
                let wrist = (arm.shoulder * arm.elbow).conjugate() * hand_rot;
                Ok($Pose7 { shoulder: arm.shoulder, elbow: arm.elbow, wrist: canonical(wrist) })
            }
        }

        impl crate::batch::BatchArm for $Arm {
            type Scalar = $t;
            type Vec3 = $Vec3;
            type Pose = $Pose;
            #[inline(always)]
            fn certainly_valid(&self, pw: $Vec3, swivel: $t) -> bool {
                $Arm::certainly_valid(self, pw, swivel)
            }
            fn check(&self, pw: $Vec3, swivel: $t) -> Result<(), IkError> {
                $Arm::check(self, pw, swivel)
            }
            #[inline(always)]
            fn unit(&self) -> UnitArm<$t> {
                self.arm.unit
            }
            fn padding(&self) -> $Vec3 {
                let (min, max) = self.reach();
                $Vec3::X * (0.5 * (min + max))
            }
            #[inline]
            fn solve_reachable(&self, pw: $Vec3, swivel: $t) -> $Pose {
                $Arm::solve_reachable(self, pw, swivel)
            }
            fn unset() -> $Pose {
                $Pose { shoulder: $Quat::IDENTITY, elbow: $Quat::IDENTITY }
            }
        }

        impl $Arm {
            /// The sine and cosine (unit) of the swivel that puts the elbow towards `side`
            /// about the unit shoulder→wrist direction `axis` (`arm::swivel_sin_cos_towards`).
            pub(crate) fn swivel_sin_cos_towards(axis: $Vec3, side: $Vec3) -> ($t, $t) {
                swivel_sin_cos_towards(axis.to_array(), side.to_array())
            }
        }

        /// The paper's Table 1 as one call: solves wrist target `pw`, swivel angle `swivel`
        #[doc = concat!("for an arm `l1`, `l2` (`", stringify!($Arm), "::new(l1, l2)?.solve(pw, swivel)`).")]
        ///
        /// ```
        #[doc = concat!("let pose = ik::", stringify!($solve), "(glam::", stringify!($Vec3), "::new(1.1, 1.1, 1.1), std::f64::consts::PI as _, 1.4, 1.3)?;")]
        /// assert!(pose.elbow.w >= 0.0);
        /// # Ok::<(), ik::IkError>(())
        /// ```
        pub fn $solve(pw: $Vec3, swivel: $t, l1: $t, l2: $t) -> Result<$Pose, IkError> {
            $Arm::new(l1, l2)?.solve(pw, swivel)
        }
    };
}

mod single {
    use super::*;
    arm_solver!(Arm, ArmPose, ArmPose7, solve, f32, Vec3, Quat);
}

mod double {
    use super::*;
    arm_solver!(DArm, DArmPose, DArmPose7, solve_f64, f64, DVec3, DQuat);
}

pub use double::{solve_f64, DArm, DArmPose, DArmPose7};
pub use single::{solve, Arm, ArmPose, ArmPose7};

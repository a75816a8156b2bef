//! The public solver: input checks, the degenerate cases, and the f32/f64 twins.

use glam::{DQuat, DVec3, Quat, Vec3};

use crate::kernel::solve_arm;
use crate::IkError;

/// An arm's lengths as the `cga!` kernel takes them, in units of `L1 + L2`.
#[derive(Clone, Copy, PartialEq)]
pub(crate) struct UnitArm<T> {
    pub l1: T,
    pub l2: T,
    /// `L1² − L2²`, factored so that it is exactly 0 for equal lengths.
    pub delta: T,
    /// `1 / (prescale · (L1 + L2))`: targets in units of `L1 + L2` are
    /// `(pw · prescale) · inverse_scale`.
    pub inverse_scale: T,
    /// 1, or a power of two for arms so short (subnormal) that `1 / (L1 + L2)` overflows.
    pub prescale: T,
    /// Squared distances (unscaled) that are certainly within the tolerant shell: a finite
    /// target with `inside ≤ |pw|² ≤ outside` needs no further check.
    pub inside: T,
    /// See `inside`.
    pub outside: T,
}

macro_rules! arm_solver {
    (
        $Arm:ident, $Pose:ident, $Pose7:ident, $solve:ident, $t:ident, $Vec3:ident, $Quat:ident,
        tolerance: $tolerance:expr, zero_wrist: $zero_wrist:expr, axis: $axis:expr, min_ratio: $min_ratio:expr,
        sin_cos: $sin_cos:path, sin_cos_limit: $sin_cos_limit:expr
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
            l1: $t,
            l2: $t,
            /// What every solve needs of the lengths, in units of `L1 + L2`: computed once.
            unit: UnitArm<$t>,
        }

        impl core::fmt::Debug for $Arm {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_struct(stringify!($Arm)).field("l1", &self.l1).field("l2", &self.l2).finish()
            }
        }

        /// The joint rotations of a solved arm: the shoulder's three degrees of freedom and
        /// the elbow's hinge (`elbow = from_rotation_x(θ4)`, `θ4 ∈ [0, π]`).
        ///
        /// ```
        #[doc = concat!("let arm = ik::", stringify!($Arm), "::new(1.0, 1.0)?;")]
        #[doc = concat!("let pose: ik::", stringify!($Pose), " = arm.solve(glam::", stringify!($Vec3), "::new(0.0, 1.0, 1.0), 0.0)?;")]
        /// assert!(pose.shoulder.is_normalized() && pose.elbow.w >= 0.0);
        /// # Ok::<(), ik::IkError>(())
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq)]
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

        /// How close to the shoulder a wrist counts as at it, in units of `L1 + L2`.
        const ZERO_WRIST: $t = $zero_wrist;
        /// How close to the Z axis a target counts as on it (relative to its distance).
        const AXIS: $t = $axis;

        /// The rotation taking `+Y` onto `+Z` (a quarter turn about +X).
        fn turn() -> $Quat {
            $Quat::from_rotation_x(core::f64::consts::FRAC_PI_2 as $t)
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

        impl UnitArm<$t> {
            fn new(l1: $t, l2: $t) -> Self {
                let (min, max) = ((l1 - l2).abs(), l1 + l2);
                // Half the tolerance, so rounding in |pw|² cannot accept what `check` rejects;
                // a square that under- or overflows is left to `check` too.
                let slack = 0.5 * $Arm::TOLERANCE * max;
                let lower = min - slack;
                let inside = if lower > 0.0 { (lower * lower).max(<$t>::MIN_POSITIVE) } else { 0.0 };
                let upper = (max + slack) * (max + slack);
                // If even the upper bound's square underflows, a zero |pw|² says nothing.
                let outside = if upper >= <$t>::MIN_POSITIVE { upper.min(<$t>::MAX) } else { -1.0 };
                let prescale = if (1.0 / max).is_finite() { 1.0 } else { (2.0 as $t).powi(32) };
                let inverse_scale = 1.0 / (max * prescale);
                let (l1, l2) = (l1 * prescale * inverse_scale, l2 * prescale * inverse_scale);
                UnitArm { l1, l2, delta: (l1 - l2) * (l1 + l2), inverse_scale, prescale, inside, outside }
            }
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
            pub const TOLERANCE: $t = $tolerance;

            /// The shortest segment the solver accepts, relative to `L1 + L2`.
            ///
            /// ```
            #[doc = concat!("use ik::", stringify!($Arm), " as A;")]
            /// assert_eq!(A::new(1.0, A::MIN_RATIO / 2.0), Err(ik::IkError::DegenerateArm));
            /// ```
            pub const MIN_RATIO: $t = $min_ratio;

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
                let valid = |l: $t| l.is_finite() && l > 0.0;
                if !(valid(l1) && valid(l2) && (l1 + l2).is_finite()) {
                    Err(IkError::InvalidLength)
                } else if l1.min(l2) < Self::MIN_RATIO * (l1 + l2) {
                    Err(IkError::DegenerateArm)
                } else {
                    Ok($Arm { l1, l2, unit: UnitArm::new(l1, l2) })
                }
            }

            /// The upper arm's length `L1`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(ik::", stringify!($Arm), "::new(1.4, 1.3)?.upper_arm(), 1.4);")]
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn upper_arm(&self) -> $t {
                self.l1
            }

            /// The forearm's length `L2`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(ik::", stringify!($Arm), "::new(1.4, 1.3)?.forearm(), 1.3);")]
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn forearm(&self) -> $t {
                self.l2
            }

            /// The reachable distances from the shoulder, `(|L1 − L2|, L1 + L2)`.
            ///
            /// ```
            #[doc = concat!("let (min, max) = ik::", stringify!($Arm), "::new(1.0, 3.0)?.reach();")]
            /// assert_eq!((min, max), (2.0, 4.0));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            pub fn reach(&self) -> ($t, $t) {
                ((self.l1 - self.l2).abs(), self.l1 + self.l2)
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
                if !self.certainly_valid(pw, swivel) {
                    self.check(pw, swivel)?;
                }
                Ok(self.solve_reachable(pw, swivel))
            }

            /// True when [`Self::check`] certainly accepts the target: finite and
            /// `inside ≤ |pw|² ≤ outside` (NaN fails both comparisons). False says nothing.
            #[inline(always)]
            pub(crate) fn certainly_valid(&self, pw: $Vec3, swivel: $t) -> bool {
                let squared = pw.length_squared();
                squared >= self.unit.inside && squared <= self.unit.outside && swivel.is_finite()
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
                Ok(self.solve_reachable(self.clamped_target(pw)?, swivel))
            }

            /// The target moved along its ray into the reachable shell (see
            /// [`Self::solve_clamped`]).
            fn clamped_target(&self, pw: $Vec3) -> Result<$Vec3, IkError> {
                if !pw.is_finite() {
                    return Err(IkError::NonFinite);
                }
                let (min, max) = self.reach();
                let distance = self.distance(pw);
                if distance == 0.0 && min > 0.0 {
                    return Err(IkError::Unreachable { distance: 0.0, min: widen(min), max: widen(max) });
                }
                // The ray's direction from the target scaled by its largest coordinate: neither
                // |pw| (which can overflow) nor max / |pw| (which can underflow) is needed.
                let direction = (pw / pw.abs().max_element()).normalize();
                Ok(if distance > max {
                    direction * max
                } else if distance < min {
                    direction * min
                } else {
                    pw
                })
            }

            /// `|pw|`; in units of its largest coordinate where the plain sum of squares would
            /// overflow or underflow.
            fn distance(&self, pw: $Vec3) -> $t {
                let squared = pw.length_squared();
                if squared.is_finite() && squared >= <$t>::MIN_POSITIVE {
                    return squared.sqrt();
                }
                let largest = pw.abs().max_element();
                if largest == 0.0 || !largest.is_finite() {
                    largest
                } else {
                    (pw / largest).length() * largest
                }
            }

            /// The solver proper, for a finite target within the (tolerant) shell. Inline, so
            /// that a caller's loop holds the straight-line kernel (as glam's methods are).
            #[inline]
            pub(crate) fn solve_reachable(&self, pw: $Vec3, swivel: $t) -> $Pose {
                // Inline polynomials (no libm call, nothing spilled around it); the library
                // for angles beyond their range.
                let sin_cos = if swivel.abs() <= $sin_cos_limit { $sin_cos(swivel) } else { swivel.sin_cos() };
                self.solve_reachable_sin_cos(pw, sin_cos)
            }

            /// [`Self::solve_reachable`] with the swivel given by its sine and cosine.
            #[inline(always)]
            pub(crate) fn solve_reachable_sin_cos(&self, pw: $Vec3, sin_cos: ($t, $t)) -> $Pose {
                // Rotations do not depend on the scale: solving in units of L1 + L2 keeps every
                // square of the expansion far from overflow and underflow, whatever the units.
                // (The same arithmetic as `solve_many`'s lanes, so both give the same poses.)
                let UnitArm { inverse_scale, prescale, .. } = self.unit;
                // |pw|² is the one `solve`'s check computed (LLVM shares it); the direction
                // needs no scaling, the distance one multiplication. A square that overflows
                // gives n = 0 and one that underflows d = 0: both leave for `solve_rare`.
                let root = pw.length_squared().sqrt();
                let n = pw * (1.0 / root);
                let d = root * inverse_scale;
                // The rare cases leave by a branch, not by selects that every solve would wait for.
                if prescale != 1.0 || d < ZERO_WRIST || (n.x.abs() <= AXIS && n.y.abs() <= AXIS) {
                    return self.solve_rare(pw, sin_cos);
                }
                self.kernel(d, n, sin_cos, false)
            }

            /// [`Self::solve_reachable`] for an arm so short that `1 / (L1 + L2)` overflows, a
            /// wrist at the shoulder, or a target on the Z axis.
            #[cold]
            #[inline(never)]
            fn solve_rare(&self, pw: $Vec3, sin_cos: ($t, $t)) -> $Pose {
                let UnitArm { inverse_scale, prescale, .. } = self.unit;
                let p = pw * prescale * inverse_scale;
                let d = p.length();
                // A wrist at the shoulder (reachable only when L1 = L2) has no direction: it is
                // solved as the limit of targets approaching along +Z, which is on the Z axis.
                let (d, n) = if d < ZERO_WRIST { (ZERO_WRIST, $Vec3::Z) } else { (d, p * (1.0 / d)) };
                // On the Z axis the +Z swivel reference is undefined: the target is turned by a
                // quarter turn about +X, exactly ((x, y, z) → (x, −z, y)), so the kernel's +Z
                // stands for the world's +Y, and the shoulder is turned back.
                let turned = n.x.abs() <= AXIS && n.y.abs() <= AXIS;
                let n = if turned { $Vec3::new(n.x, -n.z, n.y) } else { n };
                self.kernel(d, n, sin_cos, turned)
            }

            /// The `cga!` kernel for distance `d` (in units of `L1 + L2`) and direction `n`.
            #[inline(always)]
            fn kernel(&self, d: $t, n: $Vec3, (sin, cos): ($t, $t), turned: bool) -> $Pose {
                let UnitArm { l1, l2, delta, .. } = self.unit;
                let (qs, qe, _elbow) = solve_arm(d, n.x, n.y, n.z, l1, l2, delta, cos, sin);
                // The kernel returns the rotors' reverses, unit up to rounding: their (e23, e31,
                // e12, scalar) are the quaternions' (x, y, z, w); qe's w is ≥ 0, and the
                // shoulder's w is made ≥ 0 by flipping every sign bit with w's (no branch, and
                // not the blend LLVM makes of `if w < 0 { -q }`, which every solve waits for).
                let flip = qs.scalar.to_bits() & (-0.0 as $t).to_bits();
                let signed = |c: $t| <$t>::from_bits(c.to_bits() ^ flip);
                let shoulder = $Quat::from_xyzw(signed(qs.e23), signed(qs.e31), signed(qs.e12), signed(qs.scalar));
                let shoulder = if turned { canonical(turn().conjugate() * shoulder) } else { shoulder };
                $Pose { shoulder, elbow: $Quat::from_xyzw(qe.e23, qe.e31, qe.e12, qe.scalar) }
            }

            /// Checks a target as [`Self::solve`] does: finite and within the (tolerant) shell.
            pub(crate) fn check(&self, pw: $Vec3, swivel: $t) -> Result<(), IkError> {
                if !pw.is_finite() || !swivel.is_finite() {
                    return Err(IkError::NonFinite);
                }
                let distance = self.distance(pw);
                let (min, max) = self.reach();
                let slack = Self::TOLERANCE * (self.l1 + self.l2);
                if !distance.is_finite() || distance > max + slack || distance < min - slack {
                    return Err(IkError::Unreachable { distance: widen(distance), min: widen(min), max: widen(max) });
                }
                Ok(())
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
                let scale = self.l1 + self.l2;
                let (elbow_pos, wrist_pos) = (elbow_pos / scale, wrist_pos / scale);
                let tiny = $zero_wrist;
                let wrist = if wrist_pos.length() < tiny { $Vec3::new(0.0, 0.0, tiny) } else { wrist_pos };
                Self::swivel_sin_cos_towards(wrist.normalize(), elbow_pos)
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
                let side = if offset.length() > 1e-3 * self.l1 {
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
                let elbow = pose.shoulder * ($Vec3::Z * self.l1);
                let wrist = elbow + (pose.shoulder * pose.elbow) * ($Vec3::Z * self.l2);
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
            const ZERO_WRIST: $t = ZERO_WRIST;
            const AXIS: $t = AXIS;
            const MIN_RATIO: $t = $Arm::MIN_RATIO;
            const SIN_COS_LIMIT: $t = $sin_cos_limit;
            #[inline(always)]
            fn certainly_valid(&self, pw: $Vec3, swivel: $t) -> bool {
                $Arm::certainly_valid(self, pw, swivel)
            }
            fn check(&self, pw: $Vec3, swivel: $t) -> Result<(), IkError> {
                $Arm::check(self, pw, swivel)
            }
            #[inline(always)]
            fn unit(&self) -> UnitArm<$t> {
                self.unit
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

        /// A distance as `f64` for [`IkError`], by its shortest decimal form (so an f32 `0.1`
        /// reads `0.1`, not `0.10000000149011612`).
        fn widen(x: $t) -> f64 {
            x.to_string().parse().unwrap_or(x as f64)
        }

        impl $Arm {
        /// The sine and cosine (unit) of the swivel that puts the elbow towards `side` (any vector
        /// off the line) about the unit shoulder→wrist direction `axis`; `(0, 1)` for a `side`
        /// along the line. The angle is measured from the swivel reference rejected from the
        /// axis, `r − (r·axis) axis`, towards `axis × r`: written out for `r = +Z` (or `+Y`),
        /// with that vector's length left out, since the normalisation removes it. The reference is
        /// `+Z`, or `+Y` for an axis on the Z axis (where the plane through the shoulder, the
        /// wrist and `+Z` collapses): `+Y` is the limit of `+Z` for wrists approaching the axis
        /// from `−Y`.
        pub(crate) fn swivel_sin_cos_towards(axis: $Vec3, side: $Vec3) -> ($t, $t) {
            let along = side.dot(axis);
            let (sin, cos) = if axis.x.abs().max(axis.y.abs()) <= AXIS {
                // r = +Y: axis × r = (−axis.z, 0, axis.x).
                (side.z * axis.x - side.x * axis.z, side.y - axis.y * along)
            } else {
                // r = +Z: axis × r = (axis.y, −axis.x, 0).
                (side.x * axis.y - side.y * axis.x, side.z - axis.z * along)
            };
            let length = (sin * sin + cos * cos).sqrt();
            if length > 0.0 && length.is_finite() {
                (sin / length, cos / length)
            } else {
                (0.0, 1.0)
            }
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
    arm_solver!(Arm, ArmPose, ArmPose7, solve, f32, Vec3, Quat, tolerance: 16.0 * f32::EPSILON, zero_wrist: 1e-7, axis: 1e-12, min_ratio: 1e-4,
        sin_cos: crate::sin_cos::sin_cos_f32, sin_cos_limit: crate::sin_cos::F32_LIMIT);
}

mod double {
    use super::*;
    arm_solver!(DArm, DArmPose, DArmPose7, solve_f64, f64, DVec3, DQuat, tolerance: 16.0 * f64::EPSILON, zero_wrist: 1e-13, axis: 1e-30, min_ratio: 1e-10,
        sin_cos: crate::sin_cos::sin_cos_f64, sin_cos_limit: crate::sin_cos::F64_LIMIT);
}

pub use double::{solve_f64, DArm, DArmPose, DArmPose7};
pub use single::{solve, Arm, ArmPose, ArmPose7};

//! The public arm solver, [`Arm`], and its poses: glam's types in, arrays to the solve in
//! `solve.rs`, glam's types out. One implementation for both precisions; the crate root names
//! them `Arm` / `DArm`, `ArmPose` / `DArmPose` and `ArmPose7` / `DArmPose7`.

mod solve;

pub(crate) use solve::{check_lengths, UnitArm};

use self::solve::{swivel_sin_cos_towards, Quaternions, Solver};
use crate::real::Real;
use crate::IkError;

/// An arm: the upper arm `L1` from the shoulder (at the origin) to the elbow, and the forearm
/// `L2` from the elbow to the wrist. `ik::Arm` is the `f32` solver, `ik::DArm` the `f64` one;
/// see the crate documentation for the conventions.
///
/// ```
/// let arm = ik::Arm::new(1.4, 1.3)?;
/// let pose = arm.solve(glam::Vec3::new(1.1, 1.1, 1.1), 0.5)?;
/// let (elbow, wrist) = arm.forward(&pose);
/// assert!(((wrist - elbow).length() - 1.3).abs() < 1e-5);
/// # Ok::<(), ik::IkError>(())
/// ```
#[derive(Clone, Copy, PartialEq)]
pub struct Arm<T: Real> {
    /// The lengths, and what every solve needs of them.
    arm: Solver<T>,
}

impl<T: Real> core::fmt::Debug for Arm<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct(T::ARM).field("l1", &self.arm.l1).field("l2", &self.arm.l2).finish()
    }
}

/// An arm is written as its lengths, `{ "upper_arm": L1, "forearm": L2 }`, and read back
/// through [`Arm::new`]'s checks, so a file cannot make an arm `new` would refuse.
#[cfg(feature = "serde")]
mod lengths {
    use super::{Arm, Real};

    #[derive(serde::Serialize, serde::Deserialize)]
    struct Lengths<T> {
        upper_arm: T,
        forearm: T,
    }

    impl<T: Real + serde::Serialize> serde::Serialize for Arm<T> {
        fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            Lengths { upper_arm: self.upper_arm(), forearm: self.forearm() }.serialize(serializer)
        }
    }

    impl<'de, T: Real + serde::Deserialize<'de>> serde::Deserialize<'de> for Arm<T> {
        fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let lengths = Lengths::<T>::deserialize(deserializer)?;
            Arm::new(lengths.upper_arm, lengths.forearm).map_err(serde::de::Error::custom)
        }
    }
}

/// The joint rotations of a solved arm: the shoulder's three degrees of freedom and the
/// elbow's hinge (`elbow = from_rotation_x(θ4)`, `θ4 ∈ [0, π]`). `ik::ArmPose` holds
/// `glam::Quat`s, `ik::DArmPose` `glam::DQuat`s.
///
/// `#[repr(C)]` and `bytemuck::Pod`: the shoulder's x, y, z, w, then the elbow's, so a slice of
/// poses casts to plain numbers (a GPU buffer, a file).
///
/// ```
/// let arm = ik::Arm::new(1.0, 1.0)?;
/// let pose: ik::ArmPose = arm.solve(glam::Vec3::new(0.0, 1.0, 1.0), 0.0)?;
/// assert!(pose.shoulder.is_normalized() && pose.elbow.w >= 0.0);
/// let numbers: &[f32; 8] = bytemuck::cast_ref(&pose);
/// assert_eq!((numbers[3], numbers[4]), (pose.shoulder.w, pose.elbow.x));
/// # Ok::<(), ik::IkError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct ArmPose<Q> {
    /// The shoulder's rotation (unit up to rounding, `w ≥ 0`).
    pub shoulder: Q,
    /// The elbow's rotation about the upper arm's local `+X` (unit up to rounding, `w ≥ 0`).
    pub elbow: Q,
}

/// A full 7-DOF pose: shoulder (3), elbow (1) and wrist (3), from [`Arm::solve_hand`].
///
/// The hand frame sits at the wrist; in the zero pose it is aligned with the world frame (so
/// the hand points along the forearm, `+Z`). `shoulder * elbow * wrist` is the hand's world
/// orientation.
///
/// ```
/// let arm = ik::Arm::new(1.4, 1.3)?;
/// let hand = glam::Quat::from_rotation_y(0.3);
/// let pose: ik::ArmPose7 = arm.solve_hand(glam::Vec3::new(0.5, 0.5, 1.5), hand, 0.0)?;
/// assert!((pose.shoulder * pose.elbow * pose.wrist).abs_diff_eq(hand, 1e-5));
/// # Ok::<(), ik::IkError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ArmPose7<Q> {
    /// The shoulder's rotation (unit, `w ≥ 0`).
    pub shoulder: Q,
    /// The elbow's rotation about local `+X` (unit, `w ≥ 0`).
    pub elbow: Q,
    /// The wrist's rotation relative to the forearm (unit, `w ≥ 0`).
    pub wrist: Q,
}

/// `ArmPose` is `Pod`, as its derive would make it, for both precisions: bytemuck's derive
/// takes no generic struct, so its impls are written here, with the derive's padding check.
/// The AVX lanes write each pose as one 256-bit store through it.
#[allow(unsafe_code)]
mod pod {
    use super::ArmPose;

    const _: () = assert!(core::mem::size_of::<ArmPose<glam::Quat>>() == 8 * 4);
    const _: () = assert!(core::mem::size_of::<ArmPose<glam::DQuat>>() == 8 * 8);

    // SAFETY: `#[repr(C)]` with two fields of one `Pod` type (glam's quaternions, four floats
    // with no padding), so no padding (the sizes are asserted above) and every bit pattern
    // valid; all zeros is a valid value.
    unsafe impl bytemuck::Zeroable for ArmPose<glam::Quat> {}
    // SAFETY: as above.
    unsafe impl bytemuck::Pod for ArmPose<glam::Quat> {}
    // SAFETY: as above.
    unsafe impl bytemuck::Zeroable for ArmPose<glam::DQuat> {}
    // SAFETY: as above.
    unsafe impl bytemuck::Pod for ArmPose<glam::DQuat> {}
}

/// A unit quaternion with `w ≥ 0` (the same rotation).
fn canonical<T: Real>(q: T::Quat) -> T::Quat {
    let q = T::normalize(q);
    let w = q.into()[3];
    if w < T::from_f64(0.0) {
        -q
    } else {
        q
    }
}

/// A pose from the solve's quaternions.
#[inline(always)]
fn pose_of<T: Real>((shoulder, elbow): Quaternions<T>) -> ArmPose<T::Quat> {
    ArmPose { shoulder: T::quat(shoulder), elbow: T::quat(elbow) }
}

/// `length` times the basis vector `index` (0: X, 1: Y, 2: Z), as a glam vector.
#[inline(always)]
pub(crate) fn axis<T: Real>(index: usize, length: T) -> T::Vec3 {
    let zero = T::from_f64(0.0);
    let mut v = [zero; 3];
    v[index] = length;
    v.into()
}

impl<T: Real> Arm<T> {
    /// The boundary tolerance, relative to `L1 + L2`: targets outside the reachable shell by at
    /// most this much are solved as if on its boundary (16 machine epsilons).
    ///
    /// ```
    /// use ik::Arm;
    /// let arm = Arm::new(1.0, 1.0)?;
    /// let just_outside = glam::Vec3::X * (2.0 + Arm::TOLERANCE);
    /// assert!(arm.solve(just_outside, 0.0).is_ok());
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub const TOLERANCE: T = T::TOLERANCE;

    /// The shortest segment the solver accepts, relative to `L1 + L2` (1e-4 for `Arm`, 1e-10
    /// for `DArm`).
    ///
    /// ```
    /// use ik::Arm;
    /// assert_eq!(Arm::new(1.0, Arm::MIN_RATIO / 2.0), Err(ik::IkError::DegenerateArm));
    /// ```
    pub const MIN_RATIO: T = T::MIN_RATIO;

    /// An arm with upper arm `l1` and forearm `l2`; both must be finite and positive
    /// ([`IkError::InvalidLength`]), and neither shorter than [`Arm::MIN_RATIO`] of their sum
    /// ([`IkError::DegenerateArm`]).
    ///
    /// ```
    /// assert!(ik::Arm::new(1.4, 1.3).is_ok());
    /// assert_eq!(ik::Arm::new(0.0, 1.3), Err(ik::IkError::InvalidLength));
    /// assert_eq!(ik::DArm::new(f64::NAN, 1.3), Err(ik::IkError::InvalidLength));
    /// ```
    pub fn new(l1: T, l2: T) -> Result<Self, IkError> {
        Ok(Arm { arm: Solver::new(l1, l2)? })
    }

    /// [`Self::new`] for lengths [`check_lengths`] accepted.
    #[inline(always)]
    pub(crate) fn from_checked_lengths(l1: T, l2: T) -> Self {
        Arm { arm: Solver::from_checked_lengths(l1, l2) }
    }

    /// The upper arm's length `L1`.
    ///
    /// ```
    /// assert_eq!(ik::Arm::new(1.4, 1.3)?.upper_arm(), 1.4);
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn upper_arm(&self) -> T {
        self.arm.l1
    }

    /// The forearm's length `L2`.
    ///
    /// ```
    /// assert_eq!(ik::Arm::new(1.4, 1.3)?.forearm(), 1.3);
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn forearm(&self) -> T {
        self.arm.l2
    }

    /// The reachable distances from the shoulder, `(|L1 − L2|, L1 + L2)`.
    ///
    /// ```
    /// let (min, max) = ik::Arm::new(1.0, 3.0)?.reach();
    /// assert_eq!((min, max), (2.0, 4.0));
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn reach(&self) -> (T, T) {
        self.arm.reach()
    }

    /// Solves for the wrist target `pw` with the given swivel angle (radians).
    ///
    /// Every target in the reachable shell `|L1 − L2| ≤ |pw| ≤ L1 + L2` is solved, the shell's
    /// boundary included; targets outside it by at most [`Arm::TOLERANCE`]`·(L1 + L2)` are
    /// solved as if on the boundary. Errors: [`IkError::NonFinite`] for NaN or infinite
    /// inputs, [`IkError::Unreachable`] for targets farther out.
    ///
    /// ```
    /// use glam::Vec3 as V;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// // Straight up with the elbow straight: the zero pose.
    /// let pose = arm.solve(V::new(0.0, 0.0, 2.7), 0.0)?;
    /// let (elbow, wrist) = arm.forward(&pose);
    /// assert!(elbow.abs_diff_eq(V::new(0.0, 0.0, 1.4), 1e-6) && wrist.abs_diff_eq(V::new(0.0, 0.0, 2.7), 1e-6));
    /// assert!(matches!(arm.solve(V::new(3.0, 0.0, 0.0), 0.0), Err(ik::IkError::Unreachable { .. })));
    /// # Ok::<(), ik::IkError>(())
    /// ```
    #[inline]
    pub fn solve(&self, pw: T::Vec3, swivel: T) -> Result<ArmPose<T::Quat>, IkError> {
        if self.certainly_valid(pw, swivel) {
            return Ok(pose_of(self.arm.solve_certainly_valid(pw.into(), swivel)));
        }
        self.solve_checked(pw, swivel)
    }

    /// [`Self::solve`] for a target the quick test is not sure of: the exact checks, then the
    /// solve with the sine and cosine's range test (out of line and cold, so the accepted path
    /// holds the quick test and the kernel only).
    #[cold]
    #[inline(never)]
    fn solve_checked(&self, pw: T::Vec3, swivel: T) -> Result<ArmPose<T::Quat>, IkError> {
        self.check(pw, swivel)?;
        Ok(self.solve_reachable(pw, swivel))
    }

    /// True when [`Self::check`] certainly accepts the target (false says nothing).
    #[inline(always)]
    pub(crate) fn certainly_valid(&self, pw: T::Vec3, swivel: T) -> bool {
        self.arm.certainly_valid(pw.into(), swivel)
    }

    /// Like [`Self::solve`], but a target out of reach is moved along its ray to the nearest
    /// reachable distance (IKAN's behaviour). Still an error: non-finite input, and `pw = 0`
    /// when `L1 ≠ L2` (the ray has no direction).
    ///
    /// ```
    /// use glam::Vec3 as V;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let pose = arm.solve_clamped(V::new(10.0, 0.0, 0.0), 0.0)?;
    /// let (_, wrist) = arm.forward(&pose);
    /// assert!(wrist.abs_diff_eq(V::new(2.7, 0.0, 0.0), 1e-5));
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn solve_clamped(&self, pw: T::Vec3, swivel: T) -> Result<ArmPose<T::Quat>, IkError> {
        if !swivel.is_finite() {
            return Err(IkError::NonFinite);
        }
        Ok(pose_of(self.arm.solve_reachable(self.arm.clamped_target(pw.into())?, swivel)))
    }

    /// The solver proper, for a finite target within the (tolerant) shell. Inline, so that a
    /// caller's loop holds the straight-line kernel (as glam's methods are).
    #[inline]
    pub(crate) fn solve_reachable(&self, pw: T::Vec3, swivel: T) -> ArmPose<T::Quat> {
        pose_of(self.arm.solve_reachable(pw.into(), swivel))
    }

    /// The solve for the target `distance · n` (`n` unit, the distance within the tolerant
    /// shell) with the swivel's sine and cosine, without recomputing any of them.
    #[inline(always)]
    pub(crate) fn solve_along(&self, distance: T, n: T::Vec3, sin_cos: (T, T)) -> ArmPose<T::Quat> {
        pose_of(self.arm.solve_along(distance, n.into(), sin_cos))
    }

    /// Checks a target as [`Self::solve`] does: finite and within the (tolerant) shell.
    pub(crate) fn check(&self, pw: T::Vec3, swivel: T) -> Result<(), IkError> {
        self.arm.check(pw.into(), swivel)
    }

    /// The lengths in units of `L1 + L2`, as the kernel takes them.
    #[inline(always)]
    pub(crate) fn unit(&self) -> UnitArm<T> {
        self.arm.unit
    }

    /// The swivel angle (radians, in `(−π, π]`) at which the elbow sits at `elbow_pos` for a
    /// wrist at `wrist_pos`: the inverse of the swivel parameter of [`Arm::solve`]. The angle
    /// is measured about the shoulder→wrist direction from the swivel reference (`+Z`, or `+Y`
    /// for wrists on the Z axis); 0 when the elbow lies on that axis.
    ///
    /// ```
    /// use glam::Vec3 as V;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let target = V::new(1.1, 1.1, 1.1);
    /// let (elbow, wrist) = arm.forward(&arm.solve(target, 1.25)?);
    /// assert!((arm.swivel_of(elbow, wrist) - 1.25).abs() < 1e-4);
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn swivel_of(&self, elbow_pos: T::Vec3, wrist_pos: T::Vec3) -> T {
        let (sin, cos) = self.swivel_sin_cos_of(elbow_pos, wrist_pos);
        sin.atan2(cos)
    }

    /// The sine and cosine of [`Self::swivel_of`] (unit; `(0, 1)` where it is 0 because the
    /// elbow lies on the axis), without the angle.
    pub(crate) fn swivel_sin_cos_of(&self, elbow_pos: T::Vec3, wrist_pos: T::Vec3) -> (T, T) {
        self.arm.swivel_sin_cos_of(elbow_pos.into(), wrist_pos.into())
    }

    /// The sine and cosine (unit) of the swivel that puts the elbow towards `side` about the
    /// unit shoulder→wrist direction `axis`.
    pub(crate) fn swivel_sin_cos_towards(axis: T::Vec3, side: T::Vec3) -> (T, T) {
        swivel_sin_cos_towards(axis.into(), side.into())
    }

    /// Like [`Self::solve`], with the swivel that keeps the elbow where `previous` had it: the
    /// elbow goes to the side of the new shoulder→wrist line where the previous elbow was (for
    /// a previous arm nearly straight, the side its hinge bent towards), so a moving target
    /// gives a continuous pose sequence — across the Z axis, where the swivel's reference
    /// turns, and through full extension.
    ///
    /// One place stays discontinuous, as it must with the elbow's bend in [0, π]: a target
    /// passing through the shoulder of an arm with `L1 = L2`. The elbow and wrist move
    /// continuously there, but the arm's plane turns over, and with it the shoulder's roll,
    /// by π.
    ///
    /// ```
    /// use glam::Vec3 as V;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let mut pose = arm.solve(V::new(1.0, 0.5, 1.0), 0.7)?;
    /// for step in 1..=100 {
    ///     let target = V::new(1.0 - 0.02 * step as f32, 0.5, 1.0);
    ///     let next = arm.solve_near(target, &pose)?;
    ///     assert!(next.shoulder.dot(pose.shoulder).abs() > 0.999);
    ///     pose = next;
    /// }
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn solve_near(&self, pw: T::Vec3, previous: &ArmPose<T::Quat>) -> Result<ArmPose<T::Quat>, IkError> {
        let (elbow, _) = self.forward(previous);
        let one = T::from_f64(1.0);
        let axis = T::try_normalize(pw).unwrap_or(self::axis(2, one));
        let offset = T::reject_from_normalized(elbow, axis);
        // The previous hinge bent the forearm away from `axis × hinge`, so the elbow was on
        // that side: the same half-plane as `offset` where `offset` is not ~0.
        let side = if T::length(offset) > T::from_f64(1e-3) * self.arm.l1 {
            offset
        } else {
            T::cross(axis, previous.shoulder * self::axis(0, one))
        };
        self.solve(pw, self.swivel_of(side, pw))
    }

    /// The elbow and wrist positions of a pose (the definition of the conventions):
    /// `elbow = shoulder * (L1·Z)`, `wrist = elbow + (shoulder * elbow) * (L2·Z)`.
    ///
    /// ```
    /// use glam::{Quat as Q, Vec3 as V};
    /// let arm = ik::Arm::new(1.0, 2.0)?;
    /// let pose = ik::ArmPose { shoulder: Q::IDENTITY, elbow: Q::from_rotation_x(std::f32::consts::FRAC_PI_2) };
    /// let (elbow, wrist) = arm.forward(&pose);
    /// assert!(elbow.abs_diff_eq(V::Z, 1e-6) && wrist.abs_diff_eq(V::new(0.0, -2.0, 1.0), 1e-6));
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn forward(&self, pose: &ArmPose<T::Quat>) -> (T::Vec3, T::Vec3) {
        let elbow = pose.shoulder * axis(2, self.arm.l1);
        let wrist = elbow + (pose.shoulder * pose.elbow) * axis(2, self.arm.l2);
        (elbow, wrist)
    }

    /// Full 7-DOF: places the wrist at `hand_pos` with the given swivel and adds the wrist
    /// rotation that gives the hand the world orientation `hand_rot`, so that
    /// `shoulder * elbow * wrist == hand_rot` (up to sign; `hand_rot` need not be unit length,
    /// but must not be zero: [`IkError::InvalidRotation`]). See [`ArmPose7`] for the hand frame.
    ///
    /// ```
    /// use glam::{Quat as Q, Vec3 as V};
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let hand = Q::from_rotation_z(1.0) * Q::from_rotation_x(0.5);
    /// let pose = arm.solve_hand(V::new(-0.4, 1.2, 0.9), hand, 0.3)?;
    /// let total = pose.shoulder * pose.elbow * pose.wrist;
    /// assert!(total.abs_diff_eq(hand, 1e-5) || total.abs_diff_eq(-hand, 1e-5));
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn solve_hand(&self, hand_pos: T::Vec3, hand_rot: T::Quat, swivel: T) -> Result<ArmPose7<T::Quat>, IkError> {
        if !T::is_finite_quat(hand_rot) {
            return Err(IkError::NonFinite);
        }
        // Normalised after scaling by the largest component, so huge ones cannot overflow.
        let components: [T; 4] = hand_rot.into();
        let largest = components.iter().fold(T::from_f64(0.0), |m, &c| m.max(c.abs()));
        if largest == T::from_f64(0.0) {
            return Err(IkError::InvalidRotation);
        }
        let hand_rot = T::normalize(T::quat(components.map(|c| c / largest)));
        let arm = self.solve(hand_pos, swivel)?;
        let wrist = T::conjugate(arm.shoulder * arm.elbow) * hand_rot;
        Ok(ArmPose7 { shoulder: arm.shoulder, elbow: arm.elbow, wrist: canonical::<T>(wrist) })
    }
}

/// The paper's Table 1 as one call: solves wrist target `pw`, swivel angle `swivel` for an arm
/// `l1`, `l2` (`Arm::new(l1, l2)?.solve(pw, swivel)`). [`dsolve`] is the `f64` twin.
///
/// ```
/// let pose = ik::solve(glam::Vec3::new(1.1, 1.1, 1.1), std::f32::consts::PI, 1.4, 1.3)?;
/// assert!(pose.elbow.w >= 0.0);
/// # Ok::<(), ik::IkError>(())
/// ```
pub fn solve(pw: glam::Vec3, swivel: f32, l1: f32, l2: f32) -> Result<ArmPose<glam::Quat>, IkError> {
    Arm::new(l1, l2)?.solve(pw, swivel)
}

/// [`solve`] in `f64` (glam's naming: `vec3` and `dvec3`).
///
/// ```
/// let pose = ik::dsolve(glam::DVec3::new(1.1, 1.1, 1.1), std::f64::consts::PI, 1.4, 1.3)?;
/// assert!(pose.shoulder.is_normalized() && pose.elbow.w >= 0.0);
/// # Ok::<(), ik::IkError>(())
/// ```
pub fn dsolve(pw: glam::DVec3, swivel: f64, l1: f64, l2: f64) -> Result<ArmPose<glam::DQuat>, IkError> {
    Arm::new(l1, l2)?.solve(pw, swivel)
}

/// [`dsolve`], by its earlier name.
///
/// ```
/// #![allow(deprecated)]
/// let pw = glam::DVec3::new(1.1, 1.1, 1.1);
/// assert_eq!(ik::dsolve(pw, 0.5, 1.4, 1.3)?, ik::dsolve(pw, 0.5, 1.4, 1.3)?);
/// # Ok::<(), ik::IkError>(())
/// ```
#[deprecated(since = "0.1.0", note = "renamed `ik::dsolve`, as glam names its f64 twins")]
pub fn solve_f64(pw: glam::DVec3, swivel: f64, l1: f64, l2: f64) -> Result<ArmPose<glam::DQuat>, IkError> {
    dsolve(pw, swivel, l1, l2)
}

//! Many targets per call: the same `cga!` kernel on SIMD lanes, a chunk of targets at a time.
//!
//! The chunk loop is written once, over [`Lanes`], for both precisions (an arm of either is a
//! [`BatchArm`]). Its instances are `wide::f32x8` and `wide::f64x4` (any target; SSE2 on a
//! default x86-64 build) and, chosen at run time where the CPU has AVX2, sixteen `f32` or
//! eight `f64` lanes in two AVX registers ([`avx`]).

use core::fmt;

use cga_core::Scalar;
use glam::{DVec3, Vec3};

use crate::arm::{axis, Arm, ArmPose, UnitArm};
use crate::kernel::solve_arm;
use crate::real::Real;
use crate::IkError;

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx;
#[cfg(feature = "rayon")]
mod parallel;
mod portable;

/// The most lanes any [`Lanes`] type has (the padded last chunk's buffer size).
pub(crate) const MAX_LANES: usize = 16;

/// The first target of a batch that could not be solved, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BatchError {
    /// Its index in the batch.
    pub index: usize,
    /// What [`Arm::solve`] says of it.
    pub error: IkError,
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "target {}: {}", self.index, self.error)
    }
}

impl core::error::Error for BatchError {}

/// What the batch needs of an arm (implemented beside [`Arm`], for both precisions).
pub(crate) trait BatchArm {
    /// `f32` or `f64`.
    type Scalar: Real;
    /// `Vec3` or `DVec3`.
    type Vec3: Copy;
    /// `ArmPose` or `DArmPose`.
    type Pose: Copy;
    /// True when `check` certainly accepts the target (false says nothing).
    fn certainly_valid(&self, pw: Self::Vec3, swivel: Self::Scalar) -> bool;
    /// `solve`'s checks of a target.
    fn check(&self, pw: Self::Vec3, swivel: Self::Scalar) -> Result<(), IkError>;
    /// The lengths in units of `L1 + L2`, and how targets are scaled to them.
    fn unit(&self) -> UnitArm<Self::Scalar>;
    /// A reachable target, to pad the last chunk with.
    fn padding(&self) -> Self::Vec3;
    /// The pose of a reachable target, as `solve` computes it.
    fn solve_reachable(&self, pw: Self::Vec3, swivel: Self::Scalar) -> Self::Pose;
    /// A placeholder pose.
    fn unset() -> Self::Pose;
}

impl<T: Real> BatchArm for Arm<T> {
    type Scalar = T;
    type Vec3 = T::Vec3;
    type Pose = ArmPose<T::Quat>;
    #[inline(always)]
    fn certainly_valid(&self, pw: T::Vec3, swivel: T) -> bool {
        Arm::certainly_valid(self, pw, swivel)
    }
    fn check(&self, pw: T::Vec3, swivel: T) -> Result<(), IkError> {
        Arm::check(self, pw, swivel)
    }
    #[inline(always)]
    fn unit(&self) -> UnitArm<T> {
        Arm::unit(self)
    }
    fn padding(&self) -> T::Vec3 {
        let (min, max) = self.reach();
        axis(0, T::from_f64(0.5) * (min + max))
    }
    #[inline]
    fn solve_reachable(&self, pw: T::Vec3, swivel: T) -> ArmPose<T::Quat> {
        Arm::solve_reachable(self, pw, swivel)
    }
    fn unset() -> ArmPose<T::Quat> {
        let identity = T::quat([0.0, 0.0, 0.0, 1.0].map(T::from_f64));
        ArmPose { shoulder: identity, elbow: identity }
    }
}

/// The lengths of the three slices agree.
fn assert_lengths(targets: usize, swivels: usize, poses: usize) {
    assert!(
        targets == swivels && targets == poses,
        "solve_many: {targets} targets, {swivels} swivels and {poses} poses"
    );
}

/// The best SIMD lanes of each precision: AVX registers where the CPU has AVX2 (chosen at
/// run time), `wide`'s lanes elsewhere. Implemented for `f32` and `f64`, the two [`Real`]s.
pub trait BestLanes: Real {
    /// [`Arm::solve_many`] on them.
    #[doc(hidden)]
    fn solve_on_lanes(
        arm: &Arm<Self>,
        targets: &[Self::Vec3],
        swivels: &[Self],
        poses: &mut [ArmPose<Self::Quat>],
        checks: Checks,
    ) -> Result<(), BatchError>;
}

impl BestLanes for f32 {
    fn solve_on_lanes(
        arm: &Arm<f32>,
        targets: &[Vec3],
        swivels: &[f32],
        poses: &mut [ArmPose<glam::Quat>],
        checks: Checks,
    ) -> Result<(), BatchError> {
        #[cfg(target_arch = "x86_64")]
        if let Some(result) = avx::solve_batch_f32(arm, targets, swivels, poses, checks) {
            return result;
        }
        solve_batch::<wide::f32x8>(arm, targets, swivels, poses, checks)
    }
}

impl BestLanes for f64 {
    fn solve_on_lanes(
        arm: &Arm<f64>,
        targets: &[DVec3],
        swivels: &[f64],
        poses: &mut [ArmPose<glam::DQuat>],
        checks: Checks,
    ) -> Result<(), BatchError> {
        #[cfg(target_arch = "x86_64")]
        if let Some(result) = avx::solve_batch_f64(arm, targets, swivels, poses, checks) {
            return result;
        }
        solve_batch::<wide::f64x4>(arm, targets, swivels, poses, checks)
    }
}

impl<T: BestLanes> Arm<T> {
    /// Solves `targets[i]` with `swivels[i]` into `poses[i]`, several at a time in SIMD lanes:
    /// the same `cga!` expansion as [`Arm::solve`], instantiated for a SIMD lane type, so every
    /// pose equals `solve`'s (bit for bit in builds without FMA: the lanes' sine and cosine
    /// are `solve`'s polynomials).
    ///
    /// Sixteen `f32` or eight `f64` lanes in two AVX registers where the CPU has AVX2
    /// (detected at run time, so a default build gets them), otherwise `wide::f32x8` or
    /// `wide::f64x4`.
    ///
    /// All targets are checked first; on the first one `solve` would reject, nothing is
    /// written and its index comes back in the error.
    ///
    /// # Panics
    ///
    /// If the three slices differ in length.
    ///
    /// ```
    /// use glam::Vec3;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let targets = [Vec3::new(1.1, 1.1, 1.1), Vec3::new(0.0, 0.5, 2.0), Vec3::X];
    /// let mut poses = [ik::ArmPose { shoulder: glam::Quat::IDENTITY, elbow: glam::Quat::IDENTITY }; 3];
    /// arm.solve_many(&targets, &[0.0, 1.0, -1.0], &mut poses).unwrap();
    /// assert_eq!(poses[1], arm.solve(targets[1], 1.0)?);
    /// let error = arm.solve_many(&[Vec3::X, Vec3::splat(9.0)], &[0.0, 0.0], &mut poses[..2]).unwrap_err();
    /// assert_eq!(error.index, 1);
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn solve_many(
        &self,
        targets: &[T::Vec3],
        swivels: &[T],
        poses: &mut [ArmPose<T::Quat>],
    ) -> Result<(), BatchError> {
        assert_lengths(targets.len(), swivels.len(), poses.len());
        T::solve_on_lanes(self, targets, swivels, poses, Checks::Needed)
    }
}

/// The scalar type of a lane type's arm.
pub(crate) type ScalarOf<L> = <<L as Lanes>::Arm as BatchArm>::Scalar;
/// Its vector type.
type Vec3Of<L> = <<L as Lanes>::Arm as BatchArm>::Vec3;
/// Its pose type.
type PoseOf<L> = <<L as Lanes>::Arm as BatchArm>::Pose;

/// Whether a batch's targets still need `solve`'s checks.
#[derive(Clone, Copy, PartialEq)]
pub enum Checks {
    /// Check every target first.
    Needed,
    /// The caller has checked them all (the parallel batch, before it splits the work).
    #[cfg_attr(not(feature = "rayon"), allow(dead_code))]
    Done,
}

/// The whole batch on lanes `L`: checked (unless `checks` says it was), then solved chunk by
/// chunk.
#[inline(always)]
fn solve_batch<L: Lanes>(
    arm: &L::Arm,
    targets: &[Vec3Of<L>],
    swivels: &[ScalarOf<L>],
    poses: &mut [PoseOf<L>],
    checks: Checks,
) -> Result<(), BatchError> {
    if checks == Checks::Needed {
        check_batch(arm, targets, swivels, 0)?;
    }
    solve_chunks::<L>(arm, targets, swivels, poses);
    Ok(())
}

/// Every target checked as `solve` checks it: the same squared-length fast accept, and
/// `check` itself near the shell's edge (or where |pw|² under- or overflows), so the batch
/// accepts exactly what `solve` accepts. First without a branch per target (LLVM vectorises
/// it), then exactly, if needed. Errors name `offset` + the index in `targets`.
#[inline(always)]
fn check_batch<A: BatchArm>(
    arm: &A,
    targets: &[A::Vec3],
    swivels: &[A::Scalar],
    offset: usize,
) -> Result<(), BatchError> {
    let all_valid =
        targets.iter().zip(swivels).fold(true, |all, (&target, &swivel)| all & arm.certainly_valid(target, swivel));
    if all_valid {
        Ok(())
    } else {
        first_error(arm, targets, swivels, offset)
    }
}

/// The first target `solve` would reject, if any.
#[cold]
#[inline(never)]
fn first_error<A: BatchArm>(
    arm: &A,
    targets: &[A::Vec3],
    swivels: &[A::Scalar],
    offset: usize,
) -> Result<(), BatchError> {
    for (index, (&target, &swivel)) in targets.iter().zip(swivels).enumerate() {
        if !arm.certainly_valid(target, swivel) {
            arm.check(target, swivel).map_err(|error| BatchError { index: offset + index, error })?;
        }
    }
    Ok(())
}

/// A SIMD lane type the batch runs the kernel on: the `cga!` block's arithmetic
/// ([`Scalar`]), and what the chunk loop needs around it.
pub(crate) trait Lanes: Scalar {
    /// The arm (and so the precision) the lanes solve for.
    type Arm: BatchArm;
    /// Targets per chunk (at most [`MAX_LANES`]).
    const COUNT: usize;
    /// The x, y, z and swivel columns of `COUNT` targets.
    fn gather(targets: &[Vec3Of<Self>], swivels: &[ScalarOf<Self>]) -> [Self; 4];
    /// Whether any lane is below `limit`.
    fn any_less(self, limit: ScalarOf<Self>) -> bool;
    /// Whether any lane is at most `limit`.
    fn any_at_most(self, limit: ScalarOf<Self>) -> bool;
    /// Whether every lane is ≥ 0 (a NaN lane is not).
    fn all_nonnegative(self) -> bool;
    /// `COUNT` numbers into lanes.
    fn load(values: &[ScalarOf<Self>]) -> Self;
    /// The lanes into `COUNT` numbers.
    fn store(self, values: &mut [ScalarOf<Self>]);
    /// The sine and cosine of every lane (lanes of magnitude at most
    /// [`Real::SIN_COS_LIMIT`]).
    fn sin_cos(self) -> (Self, Self);
    /// Each lane with its sign bit flipped where `sign`'s lane is negative (`-0` included).
    fn flip_sign_by(self, sign: Self) -> Self;
    /// Lane i of the shoulder's and the elbow's `(x, y, z, w)` columns into `poses[i]`
    /// (`COUNT` poses).
    fn scatter(shoulder: [Self; 4], elbow: [Self; 4], poses: &mut [PoseOf<Self>]);
}

/// Every target, `L::COUNT` at a time; the last chunk is padded with a reachable target.
#[inline(always)]
fn solve_chunks<L: Lanes>(arm: &L::Arm, targets: &[Vec3Of<L>], swivels: &[ScalarOf<L>], poses: &mut [PoseOf<L>]) {
    // Made only for a last chunk that needs them (not on every call: on AVX-512 CPUs LLVM
    // fills such arrays with 512-bit instructions, and the core's clock drops for the batch).
    let mut padded = None;
    for start in (0..targets.len()).step_by(L::COUNT) {
        let end = targets.len().min(start + L::COUNT);
        let full = end - start == L::COUNT;
        // One call of the (inlined) chunk for both cases: the loop holds the kernel once.
        let (chunk_targets, chunk_swivels, chunk_poses) = if full {
            (&targets[start..end], &swivels[start..end], &mut poses[start..end])
        } else {
            let (padded_targets, padded_swivels, padded_poses) = padded.insert(padding::<L>(arm));
            padded_targets[..end - start].copy_from_slice(&targets[start..end]);
            padded_swivels[..end - start].copy_from_slice(&swivels[start..end]);
            let count = L::COUNT;
            (&padded_targets[..count], &padded_swivels[..count], &mut padded_poses[..count])
        };
        solve_chunk::<L>(arm, chunk_targets, chunk_swivels, chunk_poses);
        if let (false, Some((_, _, padded_poses))) = (full, &padded) {
            poses[start..end].copy_from_slice(&padded_poses[..end - start]);
        }
    }
}

/// The arrays a padded last chunk is solved in: a reachable target in every lane (out of
/// line: inlined, LLVM made them before the loop, on every call).
#[cold]
#[inline(never)]
#[allow(clippy::type_complexity)]
fn padding<L: Lanes>(arm: &L::Arm) -> ([Vec3Of<L>; MAX_LANES], [ScalarOf<L>; MAX_LANES], [PoseOf<L>; MAX_LANES]) {
    ([arm.padding(); MAX_LANES], [ScalarOf::<L>::default(); MAX_LANES], [L::Arm::unset(); MAX_LANES])
}

/// One chunk of `L::COUNT` valid targets.
#[inline(always)]
fn solve_chunk<L: Lanes>(arm: &L::Arm, targets: &[Vec3Of<L>], swivels: &[ScalarOf<L>], poses: &mut [PoseOf<L>]) {
    let unit = arm.unit();
    let splat = |value: ScalarOf<L>| L::from_f64(value.into());
    let [x, y, z, swivel] = L::gather(targets, swivels);
    // The direction and the distance in units of L1 + L2, by `solve`'s operations.
    let root = (x * x + y * y + z * z).sqrt();
    let inverse_root = L::from_f64(1.0) / root;
    let (x, y, z) = (x * inverse_root, y * inverse_root, z * inverse_root);
    let d = root * splat(unit.inverse_scale);
    // An arm so short that it is prescaled, a wrist at the shoulder, a target on the Z axis
    // or a swivel beyond the lanes' sine (rare): the chunk is solved lane by lane by `solve`
    // itself, so the lanes need no selects for them.
    if unit.prescale.into() != 1.0
        || d.any_less(ScalarOf::<L>::ZERO_WRIST)
        || x.abs().max(y.abs()).any_at_most(ScalarOf::<L>::AXIS)
        || (-swivel.abs()).any_less(-ScalarOf::<L>::SIN_COS_LIMIT)
    {
        return solve_each(arm, targets, swivels, poses);
    }
    let (sin, cos) = swivel.sin_cos();
    let (qs, qe, _) = solve_arm(d, x, y, z, splat(unit.l1), splat(unit.l2), splat(unit.delta), cos, sin);
    // Back to quaternions, w ≥ 0: the kernel returns the rotors' reverses, whose
    // (e23, e31, e12, scalar) are (x, y, z, w); qe's w is ≥ 0, and the shoulder's every sign
    // bit is flipped with w's, as `solve` does.
    let w = qs.scalar;
    let shoulder = [qs.e23.flip_sign_by(w), qs.e31.flip_sign_by(w), qs.e12.flip_sign_by(w), w.flip_sign_by(w)];
    L::scatter(shoulder, [qe.e23, qe.e31, qe.e12, qe.scalar], poses);
}

/// A chunk with a rare lane, target by target.
#[cold]
#[inline(never)]
fn solve_each<A: BatchArm>(arm: &A, targets: &[A::Vec3], swivels: &[A::Scalar], poses: &mut [A::Pose]) {
    for ((pose, &target), &swivel) in poses.iter_mut().zip(targets).zip(swivels) {
        *pose = arm.solve_reachable(target, swivel);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Arm, ArmPose, DArm, DArmPose};
    use glam::Quat;
    use proptest::prelude::*;

    fn angle(a: Quat, b: Quat) -> f32 {
        let relative = a.conjugate() * b;
        2.0 * relative.xyz().length().atan2(relative.w.abs())
    }

    /// A reachable target: a direction (sometimes on or next to the Z axis, sometimes the
    /// shoulder itself, which the lanes leave to `solve`) at a fraction of the reach.
    fn target(arm: &Arm, direction: [f32; 3], kind: u8, fraction: f32) -> Vec3 {
        let (min, max) = arm.reach();
        let direction = match kind {
            0 => Vec3::new(0.0, 0.0, direction[2].signum()),
            1 => Vec3::new(1e-13, 0.0, 1.0),
            _ => Vec3::from(direction).try_normalize().unwrap_or(Vec3::X),
        };
        direction * (min + fraction * (max - min))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 100, ..ProptestConfig::default() })]

        /// The portable lanes give `solve`'s poses; the AVX lanes (where the CPU has AVX2) give
        /// the portable lanes' poses bit for bit: the same IEEE operations in the same order
        /// (to rounding in builds where `wide` fuses multiply-adds). The AVX lanes against
        /// `solve` are tested through `solve_many` (tests/batch.rs).
        #[test]
        fn every_lane_type_solves_like_solve(
            (l1, l2) in (0.2..3.0f32, 0.2..3.0f32),
            raw in prop::collection::vec((prop::array::uniform3(-1.0..1.0f32), 0..12u8, 0.0..1.0f32, -3.2..3.2f32), 0..41),
        ) {
            let arm = Arm::new(l1, l2).unwrap();
            let targets: Vec<Vec3> = raw.iter().map(|&(d, kind, t, _)| target(&arm, d, kind, t)).collect();
            let swivels: Vec<f32> = raw.iter().map(|r| r.3).collect();
            let unset = ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY };
            let mut portable = vec![unset; targets.len()];
            solve_batch::<wide::f32x8>(&arm, &targets, &swivels, &mut portable, Checks::Needed).unwrap();
            for ((&target, &swivel), pose) in targets.iter().zip(&swivels).zip(&portable) {
                let single = arm.solve(target, swivel).unwrap();
                prop_assert!(angle(pose.shoulder, single.shoulder) < 1e-5, "{target}: {pose:?} vs {single:?}");
                prop_assert!(angle(pose.elbow, single.elbow) < 1e-5, "{target}: {pose:?} vs {single:?}");
            }
            // Bit for bit on chunks without a rare lane (a chunk with one is solved by `solve`,
            // whose sine and cosine are the standard library's): the targets off the Z axis.
            #[cfg(target_arch = "x86_64")]
            {
                let ordinary: Vec<usize> = (0..raw.len()).filter(|&i| raw[i].1 >= 2 && raw[i].2 > 0.01).collect();
                let targets: Vec<Vec3> = ordinary.iter().map(|&i| targets[i]).collect();
                let swivels: Vec<f32> = ordinary.iter().map(|&i| swivels[i]).collect();
                let mut portable = vec![unset; targets.len()];
                let mut lanes = vec![unset; targets.len()];
                solve_batch::<wide::f32x8>(&arm, &targets, &swivels, &mut portable, Checks::Needed).unwrap();
                if avx::solve_batch_f32(&arm, &targets, &swivels, &mut lanes, Checks::Needed).is_some() {
                    for (avx, portable) in lanes.iter().zip(&portable) {
                        if cfg!(target_feature = "fma") {
                            prop_assert!(angle(avx.shoulder, portable.shoulder) < 1e-6);
                            prop_assert!(angle(avx.elbow, portable.elbow) < 1e-6);
                        } else {
                            prop_assert_eq!(avx, portable);
                        }
                    }
                }
            }
        }
    }

    /// The portable f64 lanes (`wide::f64x4`, which the AVX-less CPUs run) give `solve`'s
    /// poses, exactly where `wide` does not fuse multiply-adds; odd counts pad the last chunk.
    #[test]
    fn the_portable_f64_lanes_are_single_solves() {
        let arm = DArm::new(1.4, 0.9).unwrap();
        let targets: Vec<DVec3> = (0..37)
            .map(|i| {
                let t = i as f64 * 0.77;
                DVec3::new(t.sin(), t.cos(), (2.0 * t).sin()).normalize() * (0.6 + 1.6 * (0.5 + 0.5 * (1.3 * t).cos()))
            })
            .chain([DVec3::Z, DVec3::new(1e-20, 0.0, -1.0)])
            .collect();
        let swivels: Vec<f64> = (0..targets.len()).map(|i| (i as f64 - 20.0) * 0.4).collect();
        let unset = DArmPose { shoulder: glam::DQuat::IDENTITY, elbow: glam::DQuat::IDENTITY };
        let mut poses = vec![unset; targets.len()];
        solve_batch::<wide::f64x4>(&arm, &targets, &swivels, &mut poses, Checks::Needed).unwrap();
        for ((&target, &swivel), pose) in targets.iter().zip(&swivels).zip(&poses) {
            let single = arm.solve(target, swivel).unwrap();
            if cfg!(target_feature = "fma") {
                assert!(pose.shoulder.abs_diff_eq(single.shoulder, 1e-12), "{target}");
            } else {
                assert_eq!(*pose, single, "{target}");
            }
        }
    }

    #[test]
    fn the_portable_lanes_report_the_first_bad_target() {
        let arm = Arm::new(1.4, 1.3).unwrap();
        let mut targets = [Vec3::new(1.0, 1.0, 1.0); 11];
        targets[9] = Vec3::splat(9.0);
        targets[10] = Vec3::NAN;
        let marker = ArmPose { shoulder: Quat::from_rotation_z(1.0), elbow: Quat::IDENTITY };
        let mut poses = [marker; 11];
        let error = solve_batch::<wide::f32x8>(&arm, &targets, &[0.0; 11], &mut poses, Checks::Needed).unwrap_err();
        assert_eq!(error.index, 9);
        assert!(matches!(error.error, IkError::Unreachable { .. }));
        assert!(poses.iter().all(|pose| *pose == marker));
    }
}

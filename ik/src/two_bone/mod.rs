//! Two-bone IK on skeleton joints, with the inputs and outputs of ozz-animation's
//! `IKTwoBoneJob`: model-space joint matrices, a target, a pole vector, the mid joint's hinge
//! axis, twist, soften and weight in; local-space corrections of the start and mid joints out.
//! The geometry is the arm kernel's ([`crate::Arm::solve_clamped`]): the pole vector picks the
//! swivel. One implementation for both precisions; the crate root names them `TwoBoneIk` /
//! `DTwoBoneIk` and `TwoBoneCorrection` / `DTwoBoneCorrection`.

#[cfg(target_arch = "x86_64")]
mod avx;
pub(crate) mod lanes;

use self::lanes::{half_angle, mid_half_turn, BatchJob, QUICK_AXIS_SQUARED, QUICK_RATIO_FACTOR, QUICK_SIZE};
use crate::arm::{Arm, ArmPose};
use crate::batch::BatchError;
use crate::glue::{Mask, Matrix4, Quaternion, Vector3, Vector4};
use crate::limits::JointLimits;
use crate::real::Real;
use crate::IkError;

/// Joint limits and the frame they are read in (`TwoBoneIk::solve_limited`).
type Limited<'a, T> = (&'a JointLimits<<T as Real>::Vec3, T>, <T as Real>::Quat);

/// A constant of the precision (folded where it is compiled).
#[inline(always)]
fn constant<T: Real>(value: f64) -> T {
    T::from_f64(value)
}

/// A two-bone IK job on three joints of a skeleton (shoulder–elbow–wrist, hip–knee–ankle),
/// as ozz-animation's `IKTwoBoneJob` defines it, so that a user can switch. `ik::TwoBoneIk` is
/// the `f32` job (glam's `Mat4` and `Vec3`), `ik::DTwoBoneIk` the `f64` one (`DMat4`, `DVec3`).
///
/// The three joints need not be direct parent and child; joints in between keep their
/// transforms. The start correction turns the whole chain about the start joint, the mid
/// correction bends the mid joint about `mid_axis`; the end reaches `target` when it is
/// within reach (else the chain points at it, as stretched or folded as it can be).
///
/// The job is `#[repr(C)]` and `bytemuck::Pod`: its numbers in field order, the matrices
/// column by column, with no padding (for a GPU buffer or a file, and the batch reads a
/// job as its fifteen groups of four numbers so).
///
/// ```
/// use glam::{Mat4 as M, Quat as Q, Vec3 as V};
/// // A straight arm along +X: shoulder at the origin, elbow at 1, wrist at 2; the
/// // elbow hinges about its local +Z.
/// let job = ik::TwoBoneIk {
///     start: M::IDENTITY,
///     mid: M::from_translation(V::X),
///     end: M::from_translation(2.0 * V::X),
///     target: V::new(1.0, 1.0, 0.0),
///     pole: V::Y,
///     mid_axis: V::Z,
///     twist: 0.0,
///     soften: 1.0,
///     weight: 1.0,
/// };
/// let out = job.solve()?;
/// // The corrected chain: the start turned by `out.start`, the mid bent by `out.mid`.
/// let mid = out.start * V::X;
/// let end = mid + out.start * out.mid * V::X;
/// assert!(end.abs_diff_eq(job.target, 1e-5) && out.reached);
/// // The job's numbers in field order: the start matrix first, the weight last.
/// let numbers: &[[f32; 4]; 15] = bytemuck::cast_ref(&job);
/// assert_eq!((numbers[0], numbers[14][3]), ([1.0, 0.0, 0.0, 0.0], job.weight));
/// # Ok::<(), ik::IkError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct TwoBoneIk<M, V, T> {
    /// Model-space transform of the start joint (shoulder, hip).
    pub start: M,
    /// Model-space transform of the mid joint (elbow, knee).
    pub mid: M,
    /// Model-space transform of the end joint (wrist, ankle).
    pub end: M,
    /// The position the end joint should reach, in model space.
    pub target: V,
    /// The model-space direction the mid joint bends towards (the chain's plane holds
    /// the start→target line and this direction).
    pub pole: V,
    /// The mid joint's hinge axis in its local space, unit: a positive rotation about it
    /// opens the angle between the two bones (ozz's convention).
    pub mid_axis: V,
    /// A rotation of the chain about the start→target direction, radians, right-handed.
    pub twist: T,
    /// In [0, 1] (clamped): the fraction of the chain's length beyond which the reach
    /// is softened, so the chain straightens gradually instead of snapping (1: off).
    pub soften: T,
    /// In [0, 1] (clamped): blends from no correction (0) to the full solution (1).
    pub weight: T,
}

/// The result of a [`TwoBoneIk`]: local-space corrections, multiplied on the right of each
/// joint's local rotation (`local_start * start`, `local_mid * mid`), as ozz's.
/// `ik::TwoBoneCorrection` holds `glam::Quat`s, `ik::DTwoBoneCorrection` `glam::DQuat`s.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TwoBoneCorrection<Q> {
    /// The start joint's correction (unit, `w ≥ 0`).
    pub start: Q,
    /// The mid joint's correction, a rotation about `mid_axis` (unit, `w ≥ 0`).
    pub mid: Q,
    /// Whether the target is reached: within the softened reach, outside the fold
    /// distance `|L1 − L2|`, and with weight 1.
    pub reached: bool,
}

/// `TwoBoneIk` is `Pod`, as its derive would make it, for both precisions: bytemuck's derive
/// takes no generic struct, so its impls are written here, with the derive's padding check.
/// The batch reads a job's numbers through it ([`BatchJob::quads`]).
#[allow(unsafe_code)]
mod pod {
    use super::TwoBoneIk;

    const _: () =
        assert!(core::mem::size_of::<TwoBoneIk<glam::Mat4, glam::Vec3, f32>>() == 60 * core::mem::size_of::<f32>());
    const _: () =
        assert!(core::mem::size_of::<TwoBoneIk<glam::DMat4, glam::DVec3, f64>>() == 60 * core::mem::size_of::<f64>());

    // SAFETY: `#[repr(C)]` with fields of `Pod` types of one scalar (glam's matrices and
    // vectors, with the `bytemuck` feature, and the scalar itself) whose sizes add up to 60
    // scalars, the struct's size (asserted above): no padding, so every bit pattern is valid;
    // all zeros is a valid value.
    unsafe impl bytemuck::Zeroable for TwoBoneIk<glam::Mat4, glam::Vec3, f32> {}
    // SAFETY: as above.
    unsafe impl bytemuck::Pod for TwoBoneIk<glam::Mat4, glam::Vec3, f32> {}
    // SAFETY: as above.
    unsafe impl bytemuck::Zeroable for TwoBoneIk<glam::DMat4, glam::DVec3, f64> {}
    // SAFETY: as above.
    unsafe impl bytemuck::Pod for TwoBoneIk<glam::DMat4, glam::DVec3, f64> {}
}

impl<T: Real> TwoBoneIk<T::Mat4, T::Vec3, T> {
    /// Solves the job.
    ///
    /// Errors: a non-finite input, the weight included ([`IkError::NonFinite`]), a `mid_axis` that is not
    /// unit to 1e-3 ([`IkError::InvalidAxis`]), a bone of zero length or a joint matrix
    /// whose rotation cannot be read ([`IkError::DegenerateBone`]). Otherwise it is never
    /// NaN: a pole along start→target falls back to the chain's current plane, a target at
    /// the start joint keeps the chain's current direction, and full extension and full
    /// fold are the arm kernel's limits.
    pub fn solve(&self) -> Result<TwoBoneCorrection<T::Quat>, IkError> {
        let chain = self.chain()?;
        self.solve_within(&chain, None)
    }

    /// Solves the job within joint limits (see
    /// [`Arm::feasible_swivels`](crate::generic::Arm::feasible_swivels)): the elbow's bend
    /// range, a cone for the
    /// upper arm and a range of its twist, all in the limits' `frame` — the model-space
    /// rotation that takes the kernel's rest arm (upper arm along `+Z`, elbow hinged about
    /// `+X`) onto the chain's rest: its `+Z` is the upper arm's rest direction and its
    /// `+X` the hinge there, so `Cone::axis` and the twist are read in that frame. The
    /// pole's swivel is used where the limits allow it, else the closest feasible one; a
    /// target whose distance needs a bend outside the elbow's range is brought to the
    /// nearest distance the range allows (`reached` is then false).
    ///
    /// Errors: those of [`Self::solve`], [`IkError::InvalidLimits`] (also for a `frame`
    /// that is not unit to 1e-3), and
    /// [`IkError::OutsideLimits`] where the shoulder limits exclude every swivel. (The
    /// limits are an argument rather than a field so that the job's struct literal stays
    /// ozz's.)
    pub fn solve_limited(
        &self,
        limits: &JointLimits<T::Vec3, T>,
        frame: T::Quat,
    ) -> Result<TwoBoneCorrection<T::Quat>, IkError> {
        let chain = self.chain()?;
        // Before the limits' errors, as `solve` would find it (see `check`).
        check_start_columns::<T>(column_squares::<T>(self.start_rows()))?;
        if !frame.is_finite() {
            return Err(IkError::NonFinite);
        }
        if (frame.length() - constant::<T>(1.0)).abs() > constant(1e-3) {
            return Err(IkError::InvalidLimits);
        }
        self.solve_within(&chain, Some((limits, frame.normalize())))
    }

    /// The solve of a job whose checks gave `chain`, optionally within limits given in
    /// a frame.
    #[inline]
    fn solve_within(
        &self,
        chain: &Chain<T>,
        limited: Option<Limited<'_, T>>,
    ) -> Result<TwoBoneCorrection<T::Quat>, IkError> {
        let (zero, one) = (constant::<T>(0.0), constant::<T>(1.0));
        if self.weight <= zero {
            check_start_columns::<T>(column_squares::<T>(self.start_rows()))?;
            return Ok(TwoBoneCorrection { start: T::Quat::IDENTITY, mid: T::Quat::IDENTITY, reached: false });
        }
        let Chain { upper, lower, l1, l2, hinge, start_determinant, mut to_target, distance } = *chain;
        let arm = Arm::<T>::from_checked_lengths(l1, l2);
        let scale = l1 + l2;

        // The target, softened (ozz's curve), in start-relative model coordinates.
        let soft_reach = scale * self.soften.clamp(zero, one);
        let rest = scale - soft_reach;
        let mut target_distance = distance;
        if distance > soft_reach && rest > zero && distance > zero {
            let alpha = (distance - soft_reach) / rest;
            let ratio = (constant::<T>(3.0) / (alpha + constant(3.0))).powi(4);
            let softened = soft_reach + rest - rest * ratio;
            to_target *= softened / distance;
            target_distance = to_target.length();
        }
        let reached = distance <= soft_reach && distance > (l1 - l2).abs() && self.weight >= one;

        // The chain's current hinge (model space); a positive turn about it opens the
        // angle between the bones. A mirroring mid matrix (negative determinant) turns
        // the other way about its image of `mid_axis`.
        let hinge = if linear_determinant::<T>(&self.mid) < zero { -hinge } else { hinge };
        // The target's direction: the current end's (or upper arm's) if it is at the start.
        let tiny = T::TINY * scale;
        let direction = if target_distance > tiny {
            to_target / target_distance
        } else {
            let direction =
                [upper + lower, upper].into_iter().find(|v| v.length() > tiny).unwrap_or(T::Vec3A::Z).normalize();
            target_distance = (l1 - l2).abs().max(tiny);
            to_target = direction * target_distance;
            direction
        };
        // The elbow's side: towards the pole, else the current elbow's side, else the
        // side the hinge bends to (each where it is off the target line).
        let off_line =
            |v: &T::Vec3A| v.cross(direction).length_squared() > T::PARALLEL * T::PARALLEL * v.length_squared();
        let side = [T::Vec3A::from(self.pole), upper, hinge.cross(direction)]
            .into_iter()
            .find(off_line)
            .unwrap_or_else(|| direction.any_orthonormal_vector());
        // The swivel as its sine and cosine (no angle), turned by the twist; within
        // limits, in the limits' frame (the swivel's reference is that frame's +Z).
        let (sin, cos) = match limited {
            None => Arm::<T>::swivel_sin_cos_towards(direction.into(), side.into()),
            Some((_, frame)) => {
                Arm::<T>::swivel_sin_cos_towards((frame.inverse() * direction).into(), (frame.inverse() * side).into())
            }
        };
        let (sin, cos) = if self.twist == zero {
            (sin, cos)
        } else {
            let (sin_twist, cos_twist) = self.twist.sin_cos();
            (sin * cos_twist + cos * sin_twist, cos * cos_twist - sin * sin_twist)
        };
        let (pose, reached) = match limited {
            None => {
                // Clamped into the reachable shell along its direction, as
                // `solve_clamped` does, from the distance and direction known here.
                let (min, max) = arm.reach();
                let clamped = if target_distance > max {
                    max
                } else if target_distance < min {
                    min
                } else {
                    target_distance
                };
                (arm.solve_along(clamped, direction.into(), (sin, cos)), reached)
            }
            Some((limits, frame)) => {
                let local =
                    arm.solve_limited_clamped((frame.inverse() * to_target).into(), sin.atan2(cos), limits)?.pose;
                let pose = ArmPose { shoulder: frame * local.shoulder, elbow: local.elbow };
                let (_, wrist) = arm.forward(&pose);
                (pose, reached && (T::Vec3A::from(wrist) - to_target).length() <= constant::<T>(1e3) * tiny)
            }
        };

        // The mid correction: a turn about the hinge from the current opening angle φ
        // to the solved one ψ = π − bend, by Δ = ψ − φ, built from the cosines and sines
        // of the half angles (no angle): the unit quaternion (sin(Δ/2) axis, cos(Δ/2)).
        // φ between the bones, about the hinge (0 where that is undefined).
        let (a, b) = (-upper, lower);
        let (cos_current, sin_current) = (a.dot(b), hinge.dot(a.cross(b)));
        let norm = (cos_current * cos_current + sin_current * sin_current).sqrt();
        let half = if norm > zero { half_angle(cos_current / norm, sin_current / norm) } else { (one, zero) };
        let (cos_half_turn, sin_half_turn) = mid_half_turn(half, pose.elbow.x(), pose.elbow.w());
        let mid = {
            let v = self.mid_axis.normalize() * sin_half_turn;
            T::Quat::from_xyzw(v.x(), v.y(), v.z(), cos_half_turn)
        };
        // The whole turn's (the hinge's skew below needs it).
        let cos_turn = cos_half_turn * cos_half_turn - sin_half_turn * sin_half_turn;
        let sin_turn = constant::<T>(2.0) * sin_half_turn * cos_half_turn;

        // The start correction. The current chain is the kernel's rest arm (upper arm
        // along +Z, bending about +X, so opening about −X) turned by `current`: the
        // upper arm onto its direction, −X onto the hinge (made perpendicular to it).
        // The mid correction bends the chain as the solved pose's elbow does, so the
        // solved chain is that rest arm turned by the pose's shoulder: the model-space
        // correction is `pose.shoulder · current⁻¹` (up to a scale, normalised below).
        let along = upper / l1;
        let across =
            hinge.reject_from_normalized(along).try_normalize().unwrap_or_else(|| along.any_orthonormal_vector());
        let current = frame_rotation::<T>(-across, across.cross(along), along);
        let model = pose.shoulder * current.conjugate();
        // A hinge that is not perpendicular to both bones bends the forearm out of the
        // plane the kernel solved in: the end would miss by about the skew angle times
        // the reach. Turned by the shortest arc from where the end goes to the solved
        // wrist, it misses only in distance, by the square of that angle.
        let skewed = hinge.dot(upper).abs() > T::PARALLEL * l1 || hinge.dot(lower).abs() > T::PARALLEL * l2;
        let model = if skewed {
            // Unit for glam's rotation of a vector (`current` is not).
            let model = model.normalize();
            let (h, c, s) = (hinge, cos_turn, sin_turn);
            let lower_bent = lower * c + h.cross(lower) * s + h * (h.dot(lower) * (one - c));
            let (_, wrist) = arm.forward(&pose);
            match ((model * (upper + lower_bent)).try_normalize(), wrist.try_normalize()) {
                (Some(from), Some(to)) => T::Quat::from_rotation_arc(from.into(), to) * model,
                _ => model,
            }
        } else {
            model
        };
        // In the start joint's local space. Its matrix is k·O, O orthogonal with the
        // columns made unit; conjugated by O, the turn about v is the turn about Oᵀ v,
        // the other way round (about −Oᵀ v) where O mirrors. The rows of its 3×3 part
        // give Oᵀ v and the columns' lengths at once (four lanes).
        let v = T::Vec3A::from(model.xyz());
        let v = if start_determinant < zero { -v } else { v };
        let rows = self.start_rows();
        let [x_row, y_row, z_row] = rows;
        let column_squares = column_squares::<T>(rows);
        // The one check the quick one leaves to here (the exact checks make it last).
        check_start_columns::<T>(column_squares)?;
        let products = x_row * v.x() + y_row * v.y() + z_row * v.z();
        let local = products / column_squares.sqrt();
        let start = T::Quat::from_xyzw(local.x(), local.y(), local.z(), model.w());
        // The mid correction is unit as built (from unit half angles); the start one
        // only where the start joint's columns are orthogonal.
        let (start, mid) = (canonical::<T>(start), with_positive_w::<T>(mid));
        if self.weight >= one {
            return Ok(TwoBoneCorrection { start, mid, reached });
        }
        // glam's lerp normalises; with both ends' w ≥ 0 and 0 < weight < 1, so is w.
        let blend = |q: T::Quat| T::Quat::IDENTITY.lerp(q, self.weight);
        Ok(TwoBoneCorrection { start: blend(start), mid: blend(mid), reached: false })
    }

    /// The input checks of [`Self::solve`], and what they compute that the solve needs
    /// (the bones, their lengths, the hinge, the target), so that it is computed once.
    /// A quick test that the job is certainly valid first: its numbers finite and the
    /// squares of its sizes well inside the ranges the exact checks accept (squared:
    /// no square root); the exact checks only where it is not sure. One check is left
    /// to where the solve computes what it tests, the start joint's columns' lengths
    /// ([`check_start_columns`], the exact checks' last, so that a job with
    /// several faults gets the same error either way).
    #[inline(always)]
    fn chain(&self) -> Result<Chain<T>, IkError> {
        let (s, m, e) = (self.start.w_axis().point(), self.mid.w_axis().point(), self.end.w_axis().point());
        let (upper, lower) = (m - s, e - m);
        let hinge = T::Vec3A::from(self.mid.transform_vector3(self.mid_axis));
        let to_target = T::Vec3A::from(self.target) - s;
        let start_determinant = linear_determinant::<T>(&self.start);
        let (upper_squared, lower_squared) = (upper.length_squared(), lower.length_squared());
        let (hinge_squared, distance_squared) = (hinge.length_squared(), to_target.length_squared());

        // `x · 0` is ±0 for a finite x and NaN otherwise; a sum of ±0s is ±0. Summed
        // first, four numbers at a time: a sum that overflows says "not sure".
        let quads = BatchJob::quads(self);
        let quad = |k: usize| T::Vec4::from_array(quads[k]);
        let sum = quad(0)
            + quad(1)
            + quad(2)
            + quad(3)
            + (quad(4) + quad(5) + quad(6) + quad(7))
            + (quad(8) + quad(9) + quad(10) + quad(11))
            + (quad(12) + quad(13) + quad(14));
        // The lanes' bounds (`QUICK_*`): a unit mid axis; lengths, the hinge's image and
        // the determinant far from 0 and from overflow; neither bone too short.
        let sizes = T::Vec4::new(upper_squared, lower_squared, hinge_squared, start_determinant.abs());
        let axis_squared = self.mid_axis.length_squared();
        let ratio = T::MIN_RATIO;
        let certain = (sum * constant(0.0)).cmpeq(T::Vec4::ZERO).all()
            && (sizes.cmpge(T::Vec4::splat(constant(QUICK_SIZE.0)))
                & sizes.cmple(T::Vec4::splat(constant(QUICK_SIZE.1))))
            .all()
            && distance_squared <= constant(QUICK_SIZE.1)
            && (constant(QUICK_AXIS_SQUARED.0)..=constant(QUICK_AXIS_SQUARED.1)).contains(&axis_squared)
            && upper_squared.min(lower_squared)
                >= constant::<T>(QUICK_RATIO_FACTOR) * ratio * ratio * upper_squared.max(lower_squared);
        if !certain {
            self.check()?;
        }
        Ok(Chain {
            upper,
            lower,
            l1: upper_squared.sqrt(),
            l2: lower_squared.sqrt(),
            hinge: hinge * (constant::<T>(1.0) / hinge_squared.sqrt()),
            start_determinant,
            to_target,
            distance: distance_squared.sqrt(),
        })
    }

    /// The exact input checks of [`Self::solve`], for a job the quick check is not
    /// sure of.
    #[cold]
    #[inline(never)]
    fn check(&self) -> Result<(), IkError> {
        let (zero, one) = (constant::<T>(0.0), constant::<T>(1.0));
        // `x · 0` is ±0 for a finite x and NaN otherwise, and a sum of ±0s equals 0: a
        // few vector operations instead of a test per number (51 of them).
        let zeroed = |m: T::Mat4| m * zero;
        let matrices = zeroed(self.start) + zeroed(self.mid) + zeroed(self.end);
        let vectors = self.target * zero + self.pole * zero + self.mid_axis * zero;
        let scalars = self.twist * zero + self.soften * zero + self.weight * zero;
        let finite = matrices == T::Mat4::ZERO && vectors == T::Vec3::ZERO && scalars == zero;
        if !finite {
            return Err(IkError::NonFinite);
        }
        if (self.mid_axis.length() - one).abs() > constant(1e-3) {
            return Err(IkError::InvalidAxis);
        }
        // The start joint's rotation is read from its matrix: it must be invertible
        // (the 3×3 part's determinant, a triple product).
        let start_determinant = linear_determinant::<T>(&self.start);
        if start_determinant == zero || !start_determinant.is_finite() {
            return Err(IkError::DegenerateBone);
        }
        let (s, m, e) = (self.start.w_axis().point(), self.mid.w_axis().point(), self.end.w_axis().point());
        // Everything the solve reads is checked here, so a job that passes cannot fail
        // later (`solve_many` writes nothing on an error): bone lengths that overflow,
        // a mid joint whose matrix turns the hinge axis into 0 (or too near it to be
        // made unit), a target that far away. The solve's arm's own checks (a bone of
        // length 0, or too short beside the other).
        crate::arm::check_lengths((m - s).length(), (e - m).length()).map_err(bone_error)?;
        let hinge = T::Vec3A::from(self.mid.transform_vector3(self.mid_axis));
        if hinge.try_normalize().is_none() {
            return Err(IkError::DegenerateBone);
        }
        if !(T::Vec3A::from(self.target) - s).length().is_finite() {
            return Err(IkError::NonFinite);
        }
        // Last, as the solve tests it where it reads them (the quick check does not):
        // the start joint's columns' lengths, which the solve divides by.
        check_start_columns::<T>(column_squares::<T>(self.start_rows()))
    }

    /// The rows of the start joint's 3×3 part (its transpose's product with a vector
    /// and its columns' squared lengths are vector operations on them).
    #[inline(always)]
    fn start_rows(&self) -> [T::Vec3A; 3] {
        let rows = self.start.transpose();
        [rows.x_axis().point(), rows.y_axis().point(), rows.z_axis().point()]
    }
}

/// The precisions whose two-bone jobs have SIMD lanes, [`TwoBoneIk::solve_many`]'s: AVX
/// registers where the CPU has AVX2 (chosen at run time), `wide`'s lanes elsewhere.
/// Implemented for `f32` and `f64`, the two [`Real`]s.
pub trait BestJobLanes: Real {
    /// [`TwoBoneIk::solve_many`] on them.
    #[doc(hidden)]
    fn solve_jobs_on_lanes(
        jobs: &[TwoBoneIk<Self::Mat4, Self::Vec3, Self>],
        corrections: &mut [TwoBoneCorrection<Self::Quat>],
    ) -> Result<(), BatchError>;
}

impl BestJobLanes for f32 {
    fn solve_jobs_on_lanes(
        jobs: &[TwoBoneIk<glam::Mat4, glam::Vec3, f32>],
        corrections: &mut [TwoBoneCorrection<glam::Quat>],
    ) -> Result<(), BatchError> {
        #[cfg(target_arch = "x86_64")]
        if let Some(result) = avx::solve_jobs_f32(jobs, corrections) {
            return result;
        }
        lanes::solve_jobs::<wide::f32x8, _>(jobs, corrections)
    }
}

impl BestJobLanes for f64 {
    fn solve_jobs_on_lanes(
        jobs: &[TwoBoneIk<glam::DMat4, glam::DVec3, f64>],
        corrections: &mut [TwoBoneCorrection<glam::DQuat>],
    ) -> Result<(), BatchError> {
        #[cfg(target_arch = "x86_64")]
        if let Some(result) = avx::solve_jobs_f64(jobs, corrections) {
            return result;
        }
        lanes::solve_jobs::<wide::f64x4, _>(jobs, corrections)
    }
}

impl<T: BestJobLanes> TwoBoneIk<T::Mat4, T::Vec3, T> {
    /// Solves every job of `jobs` into `corrections` (same length), several at a time on
    /// SIMD lanes (as [`Arm::solve_many`](crate::generic::Arm::solve_many): sixteen `f32`
    /// or eight `f64` lanes where the CPU
    /// has AVX2, `wide`'s elsewhere). Each correction is [`Self::solve`]'s to rounding
    /// (not bit for bit: the lanes build the chain's frame quaternion without
    /// branches; a weight below 1 is blended on the lanes too); a chunk with a job the
    /// lanes leave to `solve` (a pole along the target line, a target at the start joint
    /// or next to the kernel's Z axis, a skewed hinge) is solved by it.
    ///
    /// On an error nothing is written and the lowest index that fails is returned with
    /// its error: every job is checked first, and a job that passes the checks is
    /// always solved.
    ///
    /// ```
    /// use glam::{Mat4 as M, Vec3 as V};
    /// let job = ik::TwoBoneIk {
    ///     start: M::IDENTITY,
    ///     mid: M::from_translation(V::X),
    ///     end: M::from_translation(2.0 * V::X),
    ///     target: V::new(1.0, 1.0, 0.0),
    ///     pole: V::Y,
    ///     mid_axis: V::Z,
    ///     twist: 0.0,
    ///     soften: 1.0,
    ///     weight: 1.0,
    /// };
    /// let jobs: Vec<_> = (0..20).map(|i| ik::TwoBoneIk { target: V::new(1.0, 1.0, 0.05 * i as f32), ..job }).collect();
    /// let mut out = vec![job.solve()?; jobs.len()];
    /// ik::TwoBoneIk::solve_many(&jobs, &mut out).unwrap();
    /// let single = jobs[7].solve()?;
    /// assert!(out[7].start.abs_diff_eq(single.start, 1e-5) && out[7].reached);
    /// let mut bad = jobs.clone();
    /// bad[3].mid_axis = V::ONE;
    /// let error = ik::TwoBoneIk::solve_many(&bad, &mut out).unwrap_err();
    /// assert_eq!((error.index, error.error), (3, ik::IkError::InvalidAxis));
    /// # Ok::<(), ik::IkError>(())
    /// ```
    ///
    /// # Panics
    ///
    /// When the slices' lengths differ.
    pub fn solve_many(
        jobs: &[TwoBoneIk<T::Mat4, T::Vec3, T>],
        corrections: &mut [TwoBoneCorrection<T::Quat>],
    ) -> Result<(), BatchError> {
        assert_eq!(jobs.len(), corrections.len(), "as many corrections as jobs");
        T::solve_jobs_on_lanes(jobs, corrections)
    }
}

impl TwoBoneIk<glam::Mat4, glam::Vec3, f32> {
    /// The same job in `f64` (glam's `as_*` conversions of every field).
    ///
    /// ```
    /// let job = ik::TwoBoneIk {
    ///     start: glam::Mat4::IDENTITY,
    ///     mid: glam::Mat4::from_translation(glam::Vec3::X),
    ///     end: glam::Mat4::from_translation(2.0 * glam::Vec3::X),
    ///     target: glam::Vec3::new(1.0, 1.0, 0.0),
    ///     pole: glam::Vec3::Y,
    ///     mid_axis: glam::Vec3::Z,
    ///     twist: 0.0,
    ///     soften: 1.0,
    ///     weight: 1.0,
    /// };
    /// assert_eq!(job.as_f64().as_f32(), job);
    /// ```
    pub fn as_f64(&self) -> TwoBoneIk<glam::DMat4, glam::DVec3, f64> {
        TwoBoneIk {
            start: self.start.as_dmat4(),
            mid: self.mid.as_dmat4(),
            end: self.end.as_dmat4(),
            target: self.target.as_dvec3(),
            pole: self.pole.as_dvec3(),
            mid_axis: self.mid_axis.as_dvec3(),
            twist: self.twist as f64,
            soften: self.soften as f64,
            weight: self.weight as f64,
        }
    }
}

impl TwoBoneIk<glam::DMat4, glam::DVec3, f64> {
    /// The same job in `f32` (glam's `as_*` conversions of every field).
    ///
    /// ```
    /// let job = ik::DTwoBoneIk {
    ///     start: glam::DMat4::IDENTITY,
    ///     mid: glam::DMat4::from_translation(glam::DVec3::X),
    ///     end: glam::DMat4::from_translation(2.0 * glam::DVec3::X),
    ///     target: glam::DVec3::new(1.0, 1.0, 0.0),
    ///     pole: glam::DVec3::Y,
    ///     mid_axis: glam::DVec3::Z,
    ///     twist: 0.0,
    ///     soften: 1.0,
    ///     weight: 1.0,
    /// };
    /// assert_eq!(job.as_f32().as_f64(), job);
    /// ```
    pub fn as_f32(&self) -> TwoBoneIk<glam::Mat4, glam::Vec3, f32> {
        TwoBoneIk {
            start: self.start.as_mat4(),
            mid: self.mid.as_mat4(),
            end: self.end.as_mat4(),
            target: self.target.as_vec3(),
            pole: self.pole.as_vec3(),
            mid_axis: self.mid_axis.as_vec3(),
            twist: self.twist as f32,
            soften: self.soften as f32,
            weight: self.weight as f32,
        }
    }
}

/// The squared lengths of a 3×3 matrix's columns, from its rows.
#[inline(always)]
fn column_squares<T: Real>([x_row, y_row, z_row]: [T::Vec3A; 3]) -> T::Vec3A {
    x_row * x_row + y_row * y_row + z_row * z_row
}

/// [`IkError::DegenerateBone`] unless the start joint's columns' squared lengths are
/// normal numbers (not 0 or overflowed: their square roots are divided by).
#[inline(always)]
fn check_start_columns<T: Real>(column_squares: T::Vec3A) -> Result<(), IkError> {
    let readable =
        column_squares.cmpge(T::Vec3A::splat(T::MIN_POSITIVE)) & column_squares.cmple(T::Vec3A::splat(T::MAX));
    if readable.all() {
        Ok(())
    } else {
        Err(IkError::DegenerateBone)
    }
}

/// What a job's checks compute that its solve needs, in model space.
#[derive(Clone, Copy)]
struct Chain<T: Real> {
    /// The mid joint's position minus the start joint's.
    upper: T::Vec3A,
    /// The end joint's position minus the mid joint's.
    lower: T::Vec3A,
    /// `|upper|`.
    l1: T,
    /// `|lower|`.
    l2: T,
    /// The mid joint's matrix times `mid_axis`, made unit.
    hinge: T::Vec3A,
    /// The determinant of the start joint's 3×3 part (non-zero, finite).
    start_determinant: T,
    /// The target minus the start joint's position.
    to_target: T::Vec3A,
    /// `|to_target|` (finite).
    distance: T,
}

impl<T: Real> BatchJob for TwoBoneIk<T::Mat4, T::Vec3, T> {
    type Scalar = T;
    type Correction = TwoBoneCorrection<T::Quat>;

    #[inline(always)]
    fn quads(&self) -> [[T; 4]; lanes::QUADS] {
        *T::two_bone_quads(self)
    }

    fn validate(&self) -> Result<(), IkError> {
        TwoBoneIk::check(self)
    }

    #[inline]
    fn solve_validated(&self) -> Result<TwoBoneCorrection<T::Quat>, IkError> {
        TwoBoneIk::solve(self)
    }

    #[inline(always)]
    fn correction(start: [T; 4], mid: [T; 4], reached: bool) -> TwoBoneCorrection<T::Quat> {
        TwoBoneCorrection { start: T::Quat::from_array(start), mid: T::Quat::from_array(mid), reached }
    }
}

/// An arm's error for a chain's bones: a length that is not positive and finite is a
/// degenerate bone.
fn bone_error(error: IkError) -> IkError {
    if error == IkError::InvalidLength {
        IkError::DegenerateBone
    } else {
        error
    }
}

/// The determinant of a joint matrix's 3×3 part (a triple product of its columns).
#[inline(always)]
fn linear_determinant<T: Real>(m: &T::Mat4) -> T {
    m.x_axis().point().dot(m.y_axis().point().cross(m.z_axis().point()))
}

/// The rotation whose matrix has the orthonormal columns `x`, `y`, `z`, up to sign and
/// scale (the caller normalises): of the four rows of the symmetric matrix `4 q qᵀ`,
/// each a multiple of `q`, one whose diagonal entry is at least 1 — glam's
/// `from_rotation_axes` choice, here by selects instead of branches (a chain's frame
/// is as often in one case as another, so branches mispredict) and with no square
/// root or division. Not the lanes' `Q::from_columns` on plain floats: its twelve
/// scalar selects (one per component and choice) against three of four-wide rows here
/// measured 90.4 → 96.4 ns per chain.
#[inline(always)]
fn frame_rotation<T: Real>(x: T::Vec3A, y: T::Vec3A, z: T::Vec3A) -> T::Quat {
    let (zero, one) = (constant::<T>(0.0), constant::<T>(1.0));
    let (m00, m01, m02) = (x.x(), x.y(), x.z());
    let (m10, m11, m12) = (y.x(), y.y(), y.z());
    let (m20, m21, m22) = (z.x(), z.y(), z.z());
    let row_x = T::Vec4::new(one + m00 - m11 - m22, m01 + m10, m02 + m20, m12 - m21);
    let row_y = T::Vec4::new(m01 + m10, one - m00 + m11 - m22, m12 + m21, m20 - m02);
    let row_z = T::Vec4::new(m02 + m20, m12 + m21, one - m00 - m11 + m22, m01 - m10);
    let row_w = T::Vec4::new(m12 - m21, m20 - m02, m01 - m10, one + m00 + m11 + m22);
    // x² + y² ≥ z² + w² where m22 ≤ 0; then x² ≥ y² where m11 ≤ m00, z² ≥ w² where
    // m11 + m00 ≤ 0.
    let at_most = |a: T, b: T| T::Vec4::splat(a).cmple(T::Vec4::splat(b));
    let xy = T::Vec4::select(at_most(m11, m00), row_x, row_y);
    let zw = T::Vec4::select(at_most(m11 + m00, zero), row_z, row_w);
    T::Quat::from_vec4(T::Vec4::select(at_most(m22, zero), xy, zw))
}

/// The same rotation with `w ≥ 0`, unit.
#[inline(always)]
fn canonical<T: Real>(q: T::Quat) -> T::Quat {
    with_positive_w::<T>(q.normalize())
}

/// The same quaternion or its negative, whichever has `w ≥ 0` (a multiplication by
/// ±1, not a branch: the sign is as often one as the other).
#[inline(always)]
fn with_positive_w<T: Real>(q: T::Quat) -> T::Quat {
    q * constant::<T>(1.0).copysign(q.w())
}

//! Two-bone IK on skeleton joints, with the inputs and outputs of ozz-animation's
//! `IKTwoBoneJob`: model-space joint matrices, a target, a pole vector, the mid joint's hinge
//! axis, twist, soften and weight in; local-space corrections of the start and mid joints out.
//! The geometry is the arm kernel's ([`crate::Arm::solve_clamped`]): the pole vector picks the
//! swivel.

use glam::{DMat4, DQuat, DVec3, Mat4, Quat, Vec3};

use crate::batch::BatchError;
use crate::{Arm, DArm, DJointLimits, IkError, JointLimits};

macro_rules! two_bone {
    (
        $Job:ident, $Correction:ident, $Arm:ident, $Limits:ident, $t:ident, $Vec3:ident, $Quat:ident,
        $Mat4:ident, $Pose:ident, tiny: $tiny:expr, parallel: $parallel:expr, lanes: $lanes:path,
        other: $Other:ident $as_other:ident $other_t:ty, back: $as_back:ident, $as_mat4:ident $as_vec3:ident
    ) => {
        /// Distances below this fraction of the chain's length count as 0.
        const TINY: $t = $tiny;
        /// A direction whose component across the target line is below this fraction of its
        /// length counts as along the line.
        const PARALLEL: $t = $parallel;

        /// A two-bone IK job on three joints of a skeleton (shoulder–elbow–wrist, hip–knee–ankle),
        /// as ozz-animation's `IKTwoBoneJob` defines it, so that a user can switch.
        ///
        /// The three joints need not be direct parent and child; joints in between keep their
        /// transforms. The start correction turns the whole chain about the start joint, the mid
        /// correction bends the mid joint about `mid_axis`; the end reaches `target` when it is
        /// within reach (else the chain points at it, as stretched or folded as it can be).
        ///
        /// ```
        #[doc = concat!("use glam::{", stringify!($Mat4), " as M, ", stringify!($Quat), " as Q, ", stringify!($Vec3), " as V};")]
        /// // A straight arm along +X: shoulder at the origin, elbow at 1, wrist at 2; the
        /// // elbow hinges about its local +Z.
        #[doc = concat!("let job = ik::", stringify!($Job), " {")]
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
        /// # Ok::<(), ik::IkError>(())
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $Job {
            /// Model-space transform of the start joint (shoulder, hip).
            pub start: $Mat4,
            /// Model-space transform of the mid joint (elbow, knee).
            pub mid: $Mat4,
            /// Model-space transform of the end joint (wrist, ankle).
            pub end: $Mat4,
            /// The position the end joint should reach, in model space.
            pub target: $Vec3,
            /// The model-space direction the mid joint bends towards (the chain's plane holds
            /// the start→target line and this direction).
            pub pole: $Vec3,
            /// The mid joint's hinge axis in its local space, unit: a positive rotation about it
            /// opens the angle between the two bones (ozz's convention).
            pub mid_axis: $Vec3,
            /// A rotation of the chain about the start→target direction, radians, right-handed.
            pub twist: $t,
            /// In [0, 1] (clamped): the fraction of the chain's length beyond which the reach
            /// is softened, so the chain straightens gradually instead of snapping (1: off).
            pub soften: $t,
            /// In [0, 1] (clamped): blends from no correction (0) to the full solution (1).
            pub weight: $t,
        }

        /// The result of a
        #[doc = concat!("[`", stringify!($Job), "`]: local-space corrections, multiplied on the right of each")]
        /// joint's local rotation (`local_start * start`, `local_mid * mid`), as ozz's.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $Correction {
            /// The start joint's correction (unit, `w ≥ 0`).
            pub start: $Quat,
            /// The mid joint's correction, a rotation about `mid_axis` (unit, `w ≥ 0`).
            pub mid: $Quat,
            /// Whether the target is reached: within the softened reach, outside the fold
            /// distance `|L1 − L2|`, and with weight 1.
            pub reached: bool,
        }

        impl $Job {
            /// Solves the job.
            ///
            /// Errors: a non-finite input ([`IkError::NonFinite`]), a `mid_axis` that is not
            /// unit to 1e-3 ([`IkError::InvalidAxis`]), a bone of zero length or a joint matrix
            /// whose rotation cannot be read ([`IkError::DegenerateBone`]). Otherwise it is never
            /// NaN: a pole along start→target falls back to the chain's current plane, a target at
            /// the start joint keeps the chain's current direction, and full extension and full
            /// fold are the arm kernel's limits.
            pub fn solve(&self) -> Result<$Correction, IkError> {
                self.validate()?;
                self.solve_validated()
            }

            /// Solves the job within joint limits (see
            #[doc = concat!("[`crate::", stringify!($Arm), "::feasible_swivels`]): the elbow's bend range, a cone for the")]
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
            pub fn solve_limited(&self, limits: &$Limits, frame: $Quat) -> Result<$Correction, IkError> {
                self.validate()?;
                if !frame.is_finite() {
                    return Err(IkError::NonFinite);
                }
                if (frame.length() - 1.0).abs() > 1e-3 {
                    return Err(IkError::InvalidLimits);
                }
                self.solve_within(Some((limits, frame.normalize())))
            }

            /// [`Self::solve`] for a job [`Self::validate`] accepted.
            #[inline]
            fn solve_validated(&self) -> Result<$Correction, IkError> {
                self.solve_within(None)
            }

            /// The solve, optionally within limits given in a frame.
            #[inline]
            fn solve_within(&self, limited: Option<(&$Limits, $Quat)>) -> Result<$Correction, IkError> {
                if self.weight <= 0.0 {
                    return Ok($Correction { start: $Quat::IDENTITY, mid: $Quat::IDENTITY, reached: false });
                }
                let s = self.start.w_axis.truncate();
                let m = self.mid.w_axis.truncate();
                let e = self.end.w_axis.truncate();
                let (upper, lower) = (m - s, e - m);
                let (l1, l2) = (upper.length(), lower.length());
                let arm = $Arm::new(l1, l2).map_err(bone_error)?;
                let scale = l1 + l2;

                // The target, softened (ozz's curve), in start-relative model coordinates.
                let mut to_target = self.target - s;
                let distance = to_target.length();
                let soft_reach = scale * self.soften.clamp(0.0, 1.0);
                let rest = scale - soft_reach;
                let mut target_distance = distance;
                if distance > soft_reach && rest > 0.0 && distance > 0.0 {
                    let alpha = (distance - soft_reach) / rest;
                    let ratio = (3.0 / (alpha + 3.0)).powi(4);
                    let softened = soft_reach + rest - rest * ratio;
                    to_target *= softened / distance;
                    target_distance = to_target.length();
                }
                let reached = distance <= soft_reach && distance > (l1 - l2).abs() && self.weight >= 1.0;

                // The chain's current hinge (model space); a positive turn about it opens the
                // angle between the bones. A mirroring mid matrix (negative determinant) turns
                // the other way about its image of `mid_axis`.
                let hinge = self.mid.transform_vector3(self.mid_axis).try_normalize().ok_or(IkError::DegenerateBone)?;
                let hinge = if is_mirroring(&self.mid) { -hinge } else { hinge };
                // The target's direction: the current end's (or upper arm's) if it is at the start.
                let tiny = TINY * scale;
                let direction = if target_distance > tiny {
                    to_target / target_distance
                } else {
                    let direction = [e - s, upper].into_iter().find(|v| v.length() > tiny).unwrap_or($Vec3::Z).normalize();
                    target_distance = (l1 - l2).abs().max(tiny);
                    to_target = direction * target_distance;
                    direction
                };
                // The elbow's side: towards the pole, else the current elbow's side, else the
                // side the hinge bends to (each where it is off the target line).
                let off_line = |v: &$Vec3| v.cross(direction).length_squared() > PARALLEL * PARALLEL * v.length_squared();
                let side = [self.pole, upper, hinge.cross(direction)]
                    .into_iter()
                    .find(off_line)
                    .unwrap_or_else(|| direction.any_orthonormal_vector());
                // The swivel as its sine and cosine (no angle), turned by the twist; within
                // limits, in the limits' frame (the swivel's reference is that frame's +Z).
                let (sin, cos) = match limited {
                    None => $Arm::swivel_sin_cos_towards(direction, side),
                    Some((_, frame)) => $Arm::swivel_sin_cos_towards(frame.inverse() * direction, frame.inverse() * side),
                };
                let (sin, cos) = if self.twist == 0.0 {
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
                            direction * max
                        } else if target_distance < min {
                            direction * min
                        } else {
                            to_target
                        };
                        (arm.solve_reachable_sin_cos(clamped, (sin, cos)), reached)
                    }
                    Some((limits, frame)) => {
                        let local = arm.solve_limited_clamped(frame.inverse() * to_target, sin.atan2(cos), limits)?.pose;
                        let pose = crate::$Pose { shoulder: frame * local.shoulder, elbow: local.elbow };
                        let (_, wrist) = arm.forward(&pose);
                        (pose, reached && (wrist - to_target).length() <= 1e3 * tiny)
                    }
                };

                // The mid correction: a turn about the hinge from the current opening angle φ
                // to the solved one ψ = π − bend, built from their cosines and sines (no angle):
                // the turn by Δ = ψ − φ is the unit quaternion along (1 + cos Δ, sin Δ · axis).
                let (a, b) = (-upper, lower);
                let (cos_current, sin_current) = (a.dot(b), hinge.dot(a.cross(b)));
                let norm = (cos_current * cos_current + sin_current * sin_current).sqrt();
                let (cos_current, sin_current) = if norm > 0.0 { (cos_current / norm, sin_current / norm) } else { (1.0, 0.0) };
                // The solved elbow is from_rotation_x(bend): (x, w) = (sin, cos) of bend / 2.
                let (x, w) = (pose.elbow.x, pose.elbow.w);
                let (cos_solved, sin_solved) = (x * x - w * w, 2.0 * w * x);
                let cos_turn = cos_solved * cos_current + sin_solved * sin_current;
                let sin_turn = sin_solved * cos_current - cos_solved * sin_current;
                let mid = turn(self.mid_axis.normalize(), cos_turn, sin_turn);

                // The start correction. The current chain is the kernel's rest arm (upper arm
                // along +Z, bending about +X, so opening about −X) turned by `current`: the
                // upper arm onto its direction, −X onto the hinge (made perpendicular to it).
                // The mid correction bends the chain as the solved pose's elbow does, so the
                // solved chain is that rest arm turned by the pose's shoulder: the model-space
                // correction is `pose.shoulder · current⁻¹`.
                let along = upper / l1;
                let across = hinge.reject_from_normalized(along).try_normalize().unwrap_or_else(|| along.any_orthonormal_vector());
                let current = $Quat::from_rotation_axes(-across, across.cross(along), along);
                let model = pose.shoulder * current.conjugate();
                // A hinge that is not perpendicular to both bones bends the forearm out of the
                // plane the kernel solved in: the end would miss by about the skew angle times
                // the reach. Turned by the shortest arc from where the end goes to the solved
                // wrist, it misses only in distance, by the square of that angle.
                let skewed = hinge.dot(upper).abs() > PARALLEL * l1 || hinge.dot(lower).abs() > PARALLEL * l2;
                let model = if skewed {
                    let (h, c, s) = (hinge, cos_turn, sin_turn);
                    let lower_bent = lower * c + h.cross(lower) * s + h * (h.dot(lower) * (1.0 - c));
                    let (_, wrist) = arm.forward(&pose);
                    match ((model * (upper + lower_bent)).try_normalize(), wrist.try_normalize()) {
                        (Some(from), Some(to)) => $Quat::from_rotation_arc(from, to) * model,
                        _ => model,
                    }
                } else {
                    model
                };
                // In the start joint's local space. Its matrix is k·O, O orthogonal with the
                // columns made unit; conjugated by O, the turn about v is the turn about Oᵀ v,
                // the other way round (about −Oᵀ v) where O mirrors.
                let (x_axis, y_axis, z_axis) = (self.start.x_axis.truncate(), self.start.y_axis.truncate(), self.start.z_axis.truncate());
                let v = if is_mirroring(&self.start) { -model.xyz() } else { model.xyz() };
                let local = $Vec3::new(x_axis.dot(v) / x_axis.length(), y_axis.dot(v) / y_axis.length(), z_axis.dot(v) / z_axis.length());
                let start = $Quat::from_xyzw(local.x, local.y, local.z, model.w);
                let (start, mid) = (canonical(start), canonical(mid));
                if self.weight >= 1.0 {
                    return Ok($Correction { start, mid, reached });
                }
                let blend = |q: $Quat| canonical($Quat::IDENTITY.lerp(q, self.weight));
                Ok($Correction { start: blend(start), mid: blend(mid), reached: false })
            }

            /// Solves every job of `jobs` into `corrections` (same length), several at a time on
            /// SIMD lanes (as
            #[doc = concat!("[`crate::", stringify!($Arm), "::solve_many`]: sixteen `f32` or eight `f64` lanes where the CPU")]
            /// has AVX2, `wide`'s elsewhere). Each correction is [`Self::solve`]'s to rounding
            /// (not bit for bit: the lanes build the chain's frame quaternion without
            /// branches); a chunk with a job the lanes leave to `solve` (a weight below 1, a pole
            /// along the target line, a target at the start joint or next to the kernel's Z
            /// axis, a skewed hinge, a mid joint turning by nearly half a turn) is solved by it.
            ///
            /// On an error nothing is written and the lowest index that fails is returned with
            /// its error: every job is checked first, and a job that passes the checks is
            /// always solved.
            ///
            /// ```
            #[doc = concat!("use glam::{", stringify!($Mat4), " as M, ", stringify!($Vec3), " as V};")]
            #[doc = concat!("let job = ik::", stringify!($Job), " {")]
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
            #[doc = concat!("let jobs: Vec<_> = (0..20).map(|i| ik::", stringify!($Job), " { target: V::new(1.0, 1.0, 0.05 * i as ", stringify!($t), "), ..job }).collect();")]
            /// let mut out = vec![job.solve()?; jobs.len()];
            #[doc = concat!("ik::", stringify!($Job), "::solve_many(&jobs, &mut out).unwrap();")]
            /// let single = jobs[7].solve()?;
            /// assert!(out[7].start.abs_diff_eq(single.start, 1e-5) && out[7].reached);
            /// let mut bad = jobs.clone();
            /// bad[3].mid_axis = V::ONE;
            #[doc = concat!("let error = ik::", stringify!($Job), "::solve_many(&bad, &mut out).unwrap_err();")]
            /// assert_eq!((error.index, error.error), (3, ik::IkError::InvalidAxis));
            /// # Ok::<(), ik::IkError>(())
            /// ```
            ///
            /// # Panics
            ///
            /// When the slices' lengths differ.
            pub fn solve_many(jobs: &[$Job], corrections: &mut [$Correction]) -> Result<(), BatchError> {
                assert_eq!(jobs.len(), corrections.len(), "as many corrections as jobs");
                $lanes(jobs, corrections)
            }

            /// The same job in the other precision (glam's `as_*` conversions of every field).
            ///
            /// ```
            #[doc = concat!("let job = ik::", stringify!($Job), " {")]
            #[doc = concat!("    start: glam::", stringify!($Mat4), "::IDENTITY,")]
            #[doc = concat!("    mid: glam::", stringify!($Mat4), "::from_translation(glam::", stringify!($Vec3), "::X),")]
            #[doc = concat!("    end: glam::", stringify!($Mat4), "::from_translation(2.0 * glam::", stringify!($Vec3), "::X),")]
            #[doc = concat!("    target: glam::", stringify!($Vec3), "::new(1.0, 1.0, 0.0),")]
            #[doc = concat!("    pole: glam::", stringify!($Vec3), "::Y,")]
            #[doc = concat!("    mid_axis: glam::", stringify!($Vec3), "::Z,")]
            ///     twist: 0.0,
            ///     soften: 1.0,
            ///     weight: 1.0,
            /// };
            #[doc = concat!("assert_eq!(job.", stringify!($as_other), "().", stringify!($as_back), "(), job);")]
            /// ```
            pub fn $as_other(&self) -> crate::$Other {
                crate::$Other {
                    start: self.start.$as_mat4(),
                    mid: self.mid.$as_mat4(),
                    end: self.end.$as_mat4(),
                    target: self.target.$as_vec3(),
                    pole: self.pole.$as_vec3(),
                    mid_axis: self.mid_axis.$as_vec3(),
                    twist: self.twist as $other_t,
                    soften: self.soften as $other_t,
                    weight: self.weight as $other_t,
                }
            }

            /// The input checks of [`Self::solve`]. Inline, so that the solve shares what both
            /// compute (the bone lengths, the hinge).
            #[inline(always)]
            fn validate(&self) -> Result<(), IkError> {
                // `x · 0` is ±0 for a finite x and NaN otherwise, and a sum of ±0s equals 0: a
                // few vector operations instead of a test per number (51 of them).
                let zero = |m: $Mat4| m * 0.0;
                let matrices = zero(self.start) + zero(self.mid) + zero(self.end);
                let vectors = self.target * 0.0 + self.pole * 0.0 + self.mid_axis * 0.0;
                let scalars = self.twist * 0.0 + self.soften * 0.0;
                let finite = matrices == $Mat4::ZERO && vectors == $Vec3::ZERO && scalars == 0.0 && !self.weight.is_nan();
                if !finite {
                    return Err(IkError::NonFinite);
                }
                if (self.mid_axis.length() - 1.0).abs() > 1e-3 {
                    return Err(IkError::InvalidAxis);
                }
                // The start joint's rotation is read from its matrix: it must be invertible
                // (the 3×3 part's determinant, a triple product).
                let determinant = linear_determinant(&self.start);
                if determinant == 0.0 || !determinant.is_finite() {
                    return Err(IkError::DegenerateBone);
                }
                let (s, m, e) = (self.start.w_axis.truncate(), self.mid.w_axis.truncate(), self.end.w_axis.truncate());
                let (l1, l2) = ((m - s).length(), (e - m).length());
                // Everything the solve reads is checked here, so a job that passes cannot fail
                // later (`solve_many` writes nothing on an error): bone lengths that overflow,
                // a mid joint whose matrix turns the hinge axis into 0, a target that far away.
                // The solve's arm's own checks (a bone of length 0, or too short beside the other).
                crate::arm::check_lengths(l1, l2).map_err(bone_error)?;
                let hinge = self.mid.transform_vector3(self.mid_axis);
                if !hinge.is_finite() || hinge.length() == 0.0 || !hinge.length().is_finite() {
                    return Err(IkError::DegenerateBone);
                }
                if !(self.target - s).length().is_finite() {
                    return Err(IkError::NonFinite);
                }
                Ok(())
            }
        }

        impl crate::batch::two_bone::BatchJob for $Job {
            type Scalar = $t;
            type Correction = $Correction;
            const TINY: f64 = TINY as f64;
            const PARALLEL: f64 = PARALLEL as f64;

            #[inline(always)]
            fn quads(&self) -> [[$t; 4]; crate::batch::two_bone::QUADS] {
                let ([a, b, c, s], [d, e, f, m]) = (self.start.to_cols_array_2d(), self.mid.to_cols_array_2d());
                let (t, p, h) = (self.target, self.pole, self.mid_axis);
                [
                    a, b, c, s, d, e, f, m, self.end.w_axis.to_array(),
                    [t.x, t.y, t.z, p.x],
                    [p.y, p.z, h.x, h.y],
                    [h.z, self.twist, self.soften, self.weight],
                    self.end.x_axis.to_array(),
                    self.end.y_axis.to_array(),
                    self.end.z_axis.to_array(),
                ]
            }

            fn validate(&self) -> Result<(), IkError> {
                $Job::validate(self)
            }

            #[inline]
            fn solve_validated(&self) -> Result<$Correction, IkError> {
                $Job::solve_validated(self)
            }

            #[inline(always)]
            fn correction(start: [$t; 4], mid: [$t; 4], reached: bool) -> $Correction {
                $Correction { start: $Quat::from_array(start), mid: $Quat::from_array(mid), reached }
            }
        }

        /// The turn about the unit `axis` by the angle whose cosine and sine are given (unit):
        /// the quaternion along `(1 + cos, sin · axis)`, without the angle; near a half turn,
        /// where that vanishes, from the angle.
        fn turn(axis: $Vec3, cos: $t, sin: $t) -> $Quat {
            if 1.0 + cos > 1e-3 {
                let v = axis * sin;
                $Quat::from_xyzw(v.x, v.y, v.z, 1.0 + cos).normalize()
            } else {
                $Quat::from_axis_angle(axis, sin.atan2(cos))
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
        fn linear_determinant(m: &$Mat4) -> $t {
            m.x_axis.truncate().dot(m.y_axis.truncate().cross(m.z_axis.truncate()))
        }

        /// Whether a joint matrix mirrors (its 3×3 part's determinant is negative).
        fn is_mirroring(m: &$Mat4) -> bool {
            linear_determinant(m) < 0.0
        }

        /// The same rotation with `w ≥ 0`, unit.
        fn canonical(q: $Quat) -> $Quat {
            let q = q.normalize();
            if q.w < 0.0 {
                -q
            } else {
                q
            }
        }
    };
}

mod single {
    use super::*;
    two_bone!(TwoBoneIk, TwoBoneCorrection, Arm, JointLimits, f32, Vec3, Quat, Mat4, ArmPose, tiny: 1e-6, parallel: 1e-4, lanes: crate::batch::two_bone::solve_many_f32,
        other: DTwoBoneIk as_f64 f64, back: as_f32, as_dmat4 as_dvec3);
}

mod double {
    use super::*;
    two_bone!(DTwoBoneIk, DTwoBoneCorrection, DArm, DJointLimits, f64, DVec3, DQuat, DMat4, DArmPose, tiny: 1e-12, parallel: 1e-9, lanes: crate::batch::two_bone::solve_many_f64,
        other: TwoBoneIk as_f32 f32, back: as_f64, as_mat4 as_vec3);
}

pub use double::{DTwoBoneCorrection, DTwoBoneIk};
pub use single::{TwoBoneCorrection, TwoBoneIk};

//! Joint limits and the swivel angles they allow, in closed form as IKAN computes them: the
//! elbow's bend fixes the target distance, and each shoulder limit is a condition on the
//! swivel of the form `a·cos ψ + b·sin ψ ≥ c` (the cone) or a half-angle direction bound (the
//! twist), solved for its boundary angles.

use core::f64::consts::PI;

use glam::{DQuat, DVec3};

use crate::arm::{Arm, ArmPose};
use crate::float::wrap;
#[cfg(not(any(feature = "std", test)))]
use crate::float::Float as _;
use crate::real::Real;
use crate::IkError;

/// A vector of either precision in `f64`, for the limits' arithmetic (done in `f64` for both).
fn widened<T: Real>(v: T::Vec3) -> DVec3 {
    let [x, y, z]: [T; 3] = v.into();
    DVec3::new(x.into(), y.into(), z.into())
}

/// A quaternion of either precision in `f64`.
fn widened_quat<T: Real>(q: T::Quat) -> DQuat {
    let xyzw: [T; 4] = q.into();
    DQuat::from_array(xyzw.map(Into::into))
}

/// The most intervals a [`SwivelRanges`] holds: the cone's and the twist's conditions are two
/// arcs each (an arc through ±π is two intervals), and their intersection is at most 2 × 2.
const MAX_INTERVALS: usize = 4;

/// Disjoint closed intervals of swivel angles on (−π, π], sorted: the swivels a
/// set of joint limits allows for one target. Held inline (no allocation).
#[derive(Clone, Copy)]
pub struct SwivelRanges {
    intervals: [(f64, f64); MAX_INTERVALS],
    len: usize,
}

impl PartialEq for SwivelRanges {
    fn eq(&self, other: &Self) -> bool {
        self.intervals() == other.intervals()
    }
}

impl core::fmt::Debug for SwivelRanges {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_tuple("SwivelRanges").field(&self.intervals()).finish()
    }
}

impl SwivelRanges {
    /// Every swivel.
    fn all() -> SwivelRanges {
        SwivelRanges::from_slice(&[(-PI, PI)])
    }

    /// No swivel.
    fn none() -> SwivelRanges {
        SwivelRanges::from_slice(&[])
    }

    fn from_slice(intervals: &[(f64, f64)]) -> SwivelRanges {
        let mut ranges = SwivelRanges { intervals: [(0.0, 0.0); MAX_INTERVALS], len: intervals.len() };
        ranges.intervals[..intervals.len()].copy_from_slice(intervals);
        ranges
    }

    /// The arc from `lo` counter-clockwise to `hi` (any real angles; an arc of 2π or more is
    /// everything).
    fn arc(lo: f64, length: f64) -> SwivelRanges {
        if length >= 2.0 * PI {
            return SwivelRanges::all();
        }
        if length < 0.0 {
            return SwivelRanges::none();
        }
        let start = wrap(lo);
        let end = start + length;
        if end <= PI {
            SwivelRanges::from_slice(&[(start, end)])
        } else {
            SwivelRanges::from_slice(&[(-PI, end - 2.0 * PI), (start, PI)])
        }
    }

    /// The swivels in both; `self.len() × other.len()` must be at most [`MAX_INTERVALS`],
    /// as it is for the limits' conditions.
    fn intersect(&self, other: &SwivelRanges) -> SwivelRanges {
        let mut ranges = SwivelRanges::none();
        for &(a, b) in self.intervals() {
            for &(c, d) in other.intervals() {
                let (lo, hi) = (a.max(c), b.min(d));
                if lo <= hi {
                    ranges.intervals[ranges.len] = (lo, hi);
                    ranges.len += 1;
                }
            }
        }
        ranges.intervals[..ranges.len].sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
        ranges
    }

    /// The intervals, as `(from, to)` pairs in radians on (−π, π], sorted and disjoint (an
    /// arc through ±π is two of them).
    pub fn intervals(&self) -> &[(f64, f64)] {
        &self.intervals[..self.len]
    }

    /// True when no swivel is allowed.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether the swivel `s` (any angle; taken modulo 2π) is allowed.
    pub fn contains(&self, s: f64) -> bool {
        let s = wrap(s);
        self.intervals().iter().any(|&(lo, hi)| lo <= s && s <= hi) || (s == PI && self.contains_minus_pi())
    }

    fn contains_minus_pi(&self) -> bool {
        self.intervals().first().is_some_and(|&(lo, _)| lo <= -PI)
    }

    /// The allowed swivel nearest `s` on the circle (`s` itself, wrapped to (−π, π], when it
    /// is allowed); `None` when nothing is.
    pub fn closest(&self, s: f64) -> Option<f64> {
        if self.contains(s) {
            return Some(wrap(s));
        }
        let distance = |a: f64| {
            let d = (wrap(s) - a).abs();
            d.min(2.0 * PI - d)
        };
        self.intervals().iter().flat_map(|&(lo, hi)| [lo, hi]).min_by(|&a, &b| distance(a).total_cmp(&distance(b)))
    }
}

/// The swivels where `a·cos ψ + b·sin ψ ≥ c`.
fn cosine_condition(a: f64, b: f64, c: f64) -> SwivelRanges {
    let r = a.hypot(b);
    if r <= 1e-12 * (1.0 + c.abs()) {
        return if c <= 0.0 { SwivelRanges::all() } else { SwivelRanges::none() };
    }
    let ratio = c / r;
    if ratio <= -1.0 {
        return SwivelRanges::all();
    }
    if ratio > 1.0 {
        return SwivelRanges::none();
    }
    let centre = b.atan2(a);
    let half = ratio.acos();
    SwivelRanges::arc(centre - half, 2.0 * half)
}

/// A cone the upper arm's direction must stay in, in the shoulder's frame (the frame of the
/// targets). `ik::Cone` is the `f32` one, `ik::DCone` the `f64` one.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Cone<V, T> {
    /// The cone's axis (any non-zero length).
    pub axis: V,
    /// Its half opening angle, radians in [0, π].
    pub half_angle: T,
}

/// Joint limits of the arm, as IKAN's `SRS` limb has them. `ik::JointLimits` is the `f32`
/// one, `ik::DJointLimits` the `f64` one.
///
/// ```
/// use glam::Vec3 as V;
/// let arm = ik::Arm::new(1.4, 1.3)?;
/// let limits = ik::JointLimits {
///     elbow: (0.0, 2.5),
///     shoulder_cone: Some(ik::Cone { axis: V::new(1.0, 0.0, 1.0), half_angle: 1.2 }),
///     shoulder_twist: Some((-1.5, 1.5)),
/// };
/// let target = V::new(1.0, 0.8, 1.2);
/// let ranges = arm.feasible_swivels(target, &limits)?;
/// let limited = arm.solve_limited(target, 3.0, &limits)?;
/// assert!(ranges.contains(limited.swivel as f64));
/// # Ok::<(), ik::IkError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct JointLimits<V, T> {
    /// The elbow's bend range `(min, max)` within [0, π] (0: straight).
    pub elbow: (T, T),
    /// The cone the upper arm must stay in, if any.
    pub shoulder_cone: Option<Cone<V, T>>,
    /// The range `(min, max)` within [−π, π] of the shoulder's twist about the upper arm: the
    /// twist of the swing–twist split of the shoulder rotation about the rest direction of the
    /// upper arm (`+Z`), if limited.
    pub shoulder_twist: Option<(T, T)>,
}

/// A pose solved within joint limits, and the swivel it was solved with. `ik::LimitedPose` is
/// the `f32` one, `ik::DLimitedPose` the `f64` one.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LimitedPose<Q, T> {
    /// The pose.
    pub pose: ArmPose<Q>,
    /// The swivel used: the one asked for where it is feasible, else the closest feasible one.
    pub swivel: T,
}

impl<T: Real> JointLimits<T::Vec3, T> {
    fn validate(&self) -> Result<(), IkError> {
        let (zero, pi) = (T::from_f64(0.0), T::from_f64(PI));
        let within = |x: T, lo: T, hi: T| x.is_finite() && lo <= x && x <= hi;
        let (lo, hi) = self.elbow;
        let mut valid = within(lo, zero, pi) && within(hi, lo, pi);
        if let Some(cone) = self.shoulder_cone {
            let [x, y, z]: [T; 3] = cone.axis.into();
            valid &= [x, y, z].iter().all(|c| c.is_finite()) && T::length(cone.axis) > zero;
            valid &= within(cone.half_angle, zero, pi);
        }
        if let Some((lo, hi)) = self.shoulder_twist {
            valid &= within(lo, -pi, pi) && within(hi, lo, pi);
        }
        if valid {
            Ok(())
        } else {
            Err(IkError::InvalidLimits)
        }
    }
}

impl<T: Real> Arm<T> {
    /// The target distance at which the elbow bends by `bend` (law of cosines).
    fn distance_of_bend(&self, bend: T) -> T {
        let (l1, l2) = (self.upper_arm(), self.forearm());
        (l1 * l1 + l2 * l2 + T::from_f64(2.0) * l1 * l2 * bend.cos()).max(T::from_f64(0.0)).sqrt()
    }

    /// The swivels the limits allow for the target `pw`, as disjoint intervals on (−π, π]:
    /// empty when the elbow's bend at `|pw|` is outside its range, else the intersection of the
    /// cone's and the twist's arcs, each in closed form.
    ///
    /// Errors: those of [`Self::solve`] for the target, and [`IkError::InvalidLimits`].
    pub fn feasible_swivels(&self, pw: T::Vec3, limits: &JointLimits<T::Vec3, T>) -> Result<SwivelRanges, IkError> {
        limits.validate()?;
        // The configuration at swivel 0; every other is it turned about the target line.
        let zero = self.solve(pw, T::from_f64(0.0))?;
        let [elbow_x, _, _, elbow_w]: [T; 4] = zero.elbow.into();
        let bend = T::from_f64(2.0) * elbow_x.atan2(elbow_w);
        let slack = T::from_f64(1e-4);
        if bend < limits.elbow.0 - slack || bend > limits.elbow.1 + slack {
            return Ok(SwivelRanges::none());
        }
        let n = widened::<T>(pw).normalize();
        let (elbow, _) = self.forward(&zero);
        let elbow = widened::<T>(elbow);
        let centre = n * elbow.dot(n);
        let u = elbow - centre;
        let v = n.cross(u);
        let mut ranges = SwivelRanges::all();
        if let Some(cone) = limits.shoulder_cone {
            // elbow(ψ)·a ≥ L1 cos h, elbow(ψ) = centre + cos ψ u + sin ψ v.
            let a = widened::<T>(cone.axis).normalize();
            let c = self.upper_arm().into() * cone.half_angle.into().cos() - centre.dot(a);
            ranges = ranges.intersect(&cosine_condition(u.dot(a), v.dot(a), c));
        }
        if let Some((lo, hi)) = limits.shoulder_twist {
            // shoulder(ψ) = (cos ψ/2 + sin ψ/2 n) q₀: its w and z are linear in the half
            // angle's cosine and sine, and the twist is 2·atan(z / w).
            let q0 = widened_quat::<T>(zero.shoulder);
            let nq = DQuat::from_xyzw(n.x, n.y, n.z, 0.0) * q0;
            ranges = ranges.intersect(&twist_range((q0.w, q0.z), (nq.w, nq.z), lo.into(), hi.into()));
        }
        Ok(ranges)
    }

    /// Solves within the limits: with `swivel` where it is feasible, else with the closest
    /// feasible swivel. Errors: those of [`Self::solve`]; [`IkError::OutsideLimits`] when no
    /// swivel is feasible — the elbow's bend at this distance is outside its range (see
    /// [`Self::solve_limited_clamped`]) or the shoulder limits exclude every swivel;
    /// [`IkError::InvalidLimits`].
    pub fn solve_limited(
        &self,
        pw: T::Vec3,
        swivel: T,
        limits: &JointLimits<T::Vec3, T>,
    ) -> Result<LimitedPose<T::Quat, T>, IkError> {
        if !swivel.is_finite() {
            return Err(IkError::NonFinite);
        }
        let ranges = self.feasible_swivels(pw, limits)?;
        let swivel = T::from_f64(ranges.closest(swivel.into()).ok_or(IkError::OutsideLimits)?);
        Ok(LimitedPose { pose: self.solve(pw, swivel)?, swivel })
    }

    /// Like [`Self::solve_limited`], but a target whose distance needs an elbow bend outside
    /// its range (or is out of reach) is moved along its ray to the nearest distance the elbow
    /// allows.
    pub fn solve_limited_clamped(
        &self,
        pw: T::Vec3,
        swivel: T,
        limits: &JointLimits<T::Vec3, T>,
    ) -> Result<LimitedPose<T::Quat, T>, IkError> {
        limits.validate()?;
        let [x, y, z]: [T; 3] = pw.into();
        if ![x, y, z].iter().all(|c| c.is_finite()) || !swivel.is_finite() {
            return Err(IkError::NonFinite);
        }
        let (near, far) = (self.distance_of_bend(limits.elbow.1), self.distance_of_bend(limits.elbow.0));
        let (min, max) = self.reach();
        // The two ends can cross by rounding (a range ending at π: the distance of that bend
        // rounds below |L1 − L2|); the nearer one wins, and `clamp` would panic.
        let (nearest, farthest) = (near.max(min), far.min(max));
        let distance = T::length(pw).min(farthest).max(nearest);
        let (zero, one) = (T::from_f64(0.0), T::from_f64(1.0));
        let direction = T::try_normalize(pw).unwrap_or([zero, zero, one].into());
        self.solve_limited(direction * distance, swivel, limits)
    }
}

/// The swivels whose shoulder twist `2·atan(z / w)` lies in `[lo, hi]`, where the shoulder's
/// `(w, z)` at swivel ψ is `cos(ψ/2)·a + sin(ψ/2)·b`.
fn twist_range(a: (f64, f64), b: (f64, f64), lo: f64, hi: f64) -> SwivelRanges {
    if hi - lo >= 2.0 * PI - 1e-12 {
        return SwivelRanges::all();
    }
    // A singular map from the half angle to (w, z): the twist does not depend on the swivel.
    let singular = (a.0 * b.1 - a.1 * b.0).abs() <= 1e-12 * a.0.hypot(a.1) * b.0.hypot(b.1);
    let twist = |psi: f64| {
        let (c, s) = ((0.5 * psi).cos(), (0.5 * psi).sin());
        let (w, z) = (c * a.0 + s * b.0, c * a.1 + s * b.1);
        2.0 * (z / w).atan()
    };
    let inside = |psi: f64| {
        let t = twist(psi);
        lo <= t && t <= hi
    };
    // The swivel where the twist is `angle`: (w, z) ∥ (cos(angle/2), sin(angle/2)), i.e.
    // (−sin m·a_w + cos m·a_z) cos γ + (−sin m·b_w + cos m·b_z) sin γ = 0 with γ = ψ/2.
    let boundary = |angle: f64| {
        let m = 0.5 * angle;
        let (p, q) = (-m.sin() * a.0 + m.cos() * a.1, -m.sin() * b.0 + m.cos() * b.1);
        if p.hypot(q) <= 1e-12 {
            return None;
        }
        Some(wrap(2.0 * (-p).atan2(q)))
    };
    match (boundary(lo), boundary(hi)) {
        (Some(from), Some(to)) if lo < hi && !singular => {
            // The twist is monotonic in ψ between its boundaries: the arc from `from` to `to`
            // or the other one, whichever holds a twist inside.
            let length = (to - from).rem_euclid(2.0 * PI);
            let forward = SwivelRanges::arc(from, length);
            let middle = from + 0.5 * length;
            if inside(middle) {
                forward
            } else {
                SwivelRanges::arc(to, 2.0 * PI - length)
            }
        }
        // The twist does not depend on the swivel (or the range is one angle): all or nothing.
        _ => {
            if inside(0.0) {
                SwivelRanges::all()
            } else {
                SwivelRanges::none()
            }
        }
    }
}

//! The solution nearest a previous joint vector: over the eight configurations and every
//! feasible arm angle, the joints at the least Euclidean distance from `previous`.
//!
//! The first bound is `previous`'s own configuration at its own arm angle. The configurations
//! are then taken in the order of a lower bound on their distance (θ4 is fixed by the pose,
//! and a θ2 or θ6 of the other sign is at least `|θ2|` or `|θ6|` away), and one whose bound
//! exceeds the best distance `d` found is skipped. In a configuration, a nearer solution has
//! every joint within `√d` of `previous`'s: the feasible arm angles with the limits narrowed
//! to that tube (closed form, as `feasible_arm_angles`) bound the search. There the distance
//! is a function of ψ alone, of the joints' sinusoid forms: it is minimised by Gauss–Newton
//! and secant steps from the previous joints' own arm angle, from every local minimum among
//! points spread over the tube's intervals, and, near an arm angle where θ2 or θ6 vanishes,
//! from where a joint of the pair sharing an axis takes the value of the split nearest
//! `previous`'s (closed form: the pair swings fast with ψ there, and the minimum is in a narrow
//! valley); the best of those is solved exactly.

use core::f64::consts::PI;
use core::fmt;

use glam::DAffine3;

use super::arm_angles::{feasible_joints, Joints, Sinusoids};
use super::solve::{angle_about, within_limits, zyz_matrix, Elbow, Target};
use super::{Configuration, Srs, SrsError};
#[cfg(not(any(feature = "std", test)))]
use crate::float::Float as _;

/// The spacing of the first evaluations over a feasible interval.
const STEP: f64 = 2.0 * PI / 24.0;

/// `cos θ` above which θ2 or θ6 is near enough 0 for the valley search.
const NEAR_SINGULAR: f64 = 0.88;

/// Steps from each start.
const ITERATIONS: usize = 16;

/// Minimises the distance `joints.distance` over ψ in `[lo, hi]` from `start`: a Gauss–Newton
/// step, then secant steps on the distance's derivative (Gauss–Newton alone converges slowly
/// where the residuals are large), each halved until the distance does not grow. Returns the
/// ψ reached and the distance there.
#[inline]
fn refine(joints: &Joints, previous: &[f64; 7], start: f64, (lo, hi): (f64, f64)) -> (f64, f64) {
    let mut psi = start;
    let (mut cost, mut gradient, curvature) = joints.distance(psi.sin_cos(), previous);
    if curvature.is_nan() || curvature <= 0.0 {
        return (psi, cost);
    }
    let mut step = -gradient / curvature;
    for _ in 0..ITERATIONS {
        let mut accepted = None;
        for _ in 0..4 {
            let next = (psi + step).clamp(lo, hi);
            let (c, g, _) = joints.distance(next.sin_cos(), previous);
            if c <= cost {
                accepted = Some((next, c, g));
                break;
            }
            step *= 0.5;
        }
        let Some((next, c, g)) = accepted else { break };
        let moved = next - psi;
        if moved.abs() < 1e-13 {
            break;
        }
        // The secant through the derivatives at the last two points.
        step = if g != gradient { -g * moved / (g - gradient) } else { moved };
        (psi, cost, gradient) = (next, c, g);
    }
    (psi, cost)
}

/// Why [`Srs::solve_many`] stopped.
///
/// ```
/// use glam::DAffine3;
/// let arm = ik::Srs::kuka_iiwa7();
/// let mut out = [[0.0; 7]; 1];
/// let error = arm.solve_many(&[DAffine3::IDENTITY; 2], &[0.0; 7], &mut out).unwrap_err();
/// assert_eq!(error, ik::SrsBatchError::LengthMismatch { poses: 2, out: 1 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SrsBatchError {
    /// The output slice is not as long as the poses.
    LengthMismatch {
        /// The number of poses.
        poses: usize,
        /// The output's length.
        out: usize,
    },
    /// The pose at `index` failed; the outputs before it are written.
    At {
        /// The index of the pose.
        index: usize,
        /// Its error.
        error: SrsError,
    },
}

impl fmt::Display for SrsBatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SrsBatchError::LengthMismatch { poses, out } => {
                write!(f, "{poses} poses but an output of length {out}")
            }
            SrsBatchError::At { index, error } => write!(f, "pose {index}: {error}"),
        }
    }
}

impl core::error::Error for SrsBatchError {}

/// The distance between two poses' origins, and the angle between their rotations.
fn pose_error(a: &DAffine3, b: &DAffine3) -> (f64, f64) {
    let r = a.matrix3.transpose() * b.matrix3;
    let vee = glam::DVec3::new(r.y_axis.z - r.z_axis.y, r.z_axis.x - r.x_axis.z, r.x_axis.y - r.y_axis.x);
    let trace = r.x_axis.x + r.y_axis.y + r.z_axis.z;
    (a.translation.distance(b.translation), (0.5 * vee.length()).atan2(0.5 * (trace - 1.0)))
}

/// `|a − b|²`.
#[inline(always)]
fn distance_squared(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

impl Srs {
    /// The solution for `pose` nearest `previous`: inside the limits, the joints at the least
    /// Euclidean distance from `previous` (over the seven angles) among all eight
    /// configurations and every feasible arm angle. Along a trajectory of nearby poses, each
    /// solved from the last solution, the joints move continuously, and jump only where the
    /// feasible set forces it.
    ///
    /// At singular poses the free combination comes from `previous`: where two joints share an
    /// axis (θ2 = 0 or θ6 = 0) the pair nearest `previous`'s inside the limits; at a wrist on the
    /// base axis or a straight arm, the arm angle nearest.
    ///
    /// The distance is minimised numerically over ψ (Gauss–Newton steps from points spread
    /// over the feasible intervals); the joints returned are an exact solution at that ψ.
    ///
    /// Errors: [`SrsError::NonFinite`] (also for `previous`), [`SrsError::NotOrthonormal`],
    /// [`SrsError::Unreachable`], [`SrsError::NoFeasibleArmAngle`], and the arm's
    /// [`SrsError::InvalidLength`] and [`SrsError::InvalidLimits`].
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// // From its own joints, a pose gives them back.
    /// let solved = arm.solve_nearest(arm.forward(&q), &q)?;
    /// assert!(solved.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6));
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn solve_nearest(&self, pose: DAffine3, previous: &[f64; 7]) -> Result<[f64; 7], SrsError> {
        self.check()?;
        if !previous.iter().all(|x| x.is_finite()) {
            return Err(SrsError::NonFinite);
        }
        let target = Target::new(self, &self.flange_of(&pose)?)?;
        let elbows = [target.elbow(true), target.elbow(false)];
        let m3_previous = zyz_matrix(previous[0], previous[1], previous[2]);

        // The configurations by their lower bounds.
        let mut order = Configuration::ALL.map(|config| {
            let elbow = &elbows[!config.elbow as usize];
            let mut bound = (elbow.theta4 - previous[3]).powi(2);
            if config.shoulder != (previous[1] >= 0.0) {
                bound += previous[1] * previous[1];
            }
            if config.wrist != (previous[5] >= 0.0) {
                bound += previous[5] * previous[5];
            }
            (bound, config)
        });
        order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));

        let own_angle = |elbow: &Elbow| angle_about(&(m3_previous * elbow.m3_ref.transpose()), target.n);
        let solution = |elbow: &Elbow, config: Configuration, psi: f64| {
            within_limits(target.joints(elbow, psi.sin_cos(), config, &self.limits, previous), &self.limits)
        };
        let mut best: Option<(f64, [f64; 7])> = None;
        let keep = |best: &mut Option<(f64, [f64; 7])>, q: Result<[f64; 7], SrsError>| {
            if let Ok(q) = q {
                let d = distance_squared(&q, previous);
                if best.is_none_or(|(b, _)| d < b) {
                    *best = Some((d, q));
                }
            }
        };
        // A first bound: `previous`'s own configuration at its own arm angle (exact at a
        // singular pose too: the solve takes the free pair from `previous`).
        let own_config = self.configuration(previous);
        let own_elbow = &elbows[!own_config.elbow as usize];
        keep(&mut best, solution(own_elbow, own_config, own_angle(own_elbow)));

        let mut sinusoids: [Option<Sinusoids>; 2] = [None, None];
        for (bound, config) in order {
            let reach = best.map_or(f64::INFINITY, |(d, _)| d);
            if reach <= bound {
                break;
            }
            let e = !config.elbow as usize;
            let elbow = &elbows[e];
            let sinusoids = *sinusoids[e].get_or_insert_with(|| Sinusoids::new(&target, elbow));
            let joints = Joints::new(&sinusoids, config);
            // Only where every joint is within √reach of `previous` can a solution be nearer:
            // the limits narrowed to that tube bound the search in closed form.
            let mut limits = self.limits;
            if reach.is_finite() {
                let radius = reach.sqrt() * (1.0 + 1e-9) + 1e-12;
                for (limit, p) in limits.iter_mut().zip(previous) {
                    *limit = (limit.0.max(p - radius), limit.1.min(p + radius));
                }
                if limits.iter().any(|&(lo, hi)| lo > hi) {
                    continue;
                }
            }
            let tube = feasible_joints(&joints, elbow.theta4, &limits);
            let own = own_angle(elbow);
            let cost = |psi: f64| joints.distance(psi.sin_cos(), previous).0;
            // The best arm angle by the sinusoids' distance, refined from every start.
            let mut found: Option<(f64, f64)> = None;
            let mut start_at = |start: f64, interval: (f64, f64)| {
                let (psi, d) = refine(&joints, previous, start, interval);
                if found.is_none_or(|(b, _)| d < b) {
                    found = Some((d, psi));
                }
            };
            for &(lo, hi) in tube.intervals() {
                if lo <= own && own <= hi {
                    start_at(own, (lo, hi));
                }
                // Points over the interval; from every local minimum among them.
                let pieces = ((hi - lo) / STEP).ceil().max(2.0) as usize;
                let step = (hi - lo) / pieces as f64;
                let at = |i: usize| if i == pieces { hi } else { lo + step * i as f64 };
                let (mut before, mut here) = (f64::INFINITY, cost(lo));
                for i in 0..=pieces {
                    let after = if i < pieces { cost(at(i + 1)) } else { f64::INFINITY };
                    if here <= before && here <= after {
                        start_at(at(i), (lo, hi));
                    }
                    (before, here) = (here, after);
                }
            }
            // Near an arm angle where θ2 or θ6 vanishes, the pair of joints about one axis swings
            // fast with ψ, and the distance has a narrow valley where the pair is near the split
            // nearest `previous`'s: from where a joint takes that split's value (closed form).
            for psi in joints.singular_arm_angles(NEAR_SINGULAR).into_iter().flatten() {
                let split = target.joints_singular_below(elbow, psi.sin_cos(), config, &self.limits, previous, 2.0);
                let (matching, matches) = joints.matching_arm_angles(&split);
                for &(lo, hi) in tube.intervals() {
                    for &start in &matching[..matches] {
                        if lo <= start && start <= hi {
                            start_at(start, (lo, hi));
                        }
                    }
                }
            }
            if let Some((_, psi)) = found {
                keep(&mut best, solution(elbow, config, psi));
            }
            // Where θ2 or θ6 vanishes two joints share a turn, and the pair nearest `previous`'s
            // is a solution the sampled distance (of the sinusoids' angles) does not see. At
            // that arm angle `sin θ` is only as small as rounding leaves it (√ε), so the pair is
            // split below a wider bound, and kept only if the pose is then reproduced.
            for psi in joints.singular_arm_angles(1.0 - 1e-9).into_iter().flatten() {
                if tube.contains(psi) {
                    let q = target.joints_singular_below(elbow, psi.sin_cos(), config, &self.limits, previous, 1e-7);
                    if let Ok(q) = within_limits(q, &self.limits) {
                        let (position, rotation) = pose_error(&self.forward(&q), &pose);
                        if position <= 1e-13 * (1.0 + pose.translation.length()) && rotation <= 1e-13 {
                            keep(&mut best, Ok(q));
                        }
                    }
                }
            }
        }
        best.map(|(_, q)| q).ok_or(SrsError::NoFeasibleArmAngle)
    }

    /// [`Srs::solve_nearest`] along a trajectory: `out[i]` is the solution for `poses[i]`
    /// nearest `out[i − 1]` (`previous` for the first). Allocates nothing.
    ///
    /// Errors: [`SrsBatchError::LengthMismatch`] when `out` is not as long as `poses`;
    /// [`SrsBatchError::At`] with the index and the error of the first pose that fails (the
    /// outputs before it are written).
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let start = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let poses: Vec<_> = (0..10).map(|i| {
    ///     let mut q = start;
    ///     q[0] += 0.01 * i as f64;
    ///     arm.forward(&q)
    /// }).collect();
    /// let mut out = vec![[0.0; 7]; poses.len()];
    /// arm.solve_many(&poses, &start, &mut out)?;
    /// for (i, q) in out.iter().enumerate() {
    ///     assert!(arm.forward(q).translation.distance(poses[i].translation) < 1e-12);
    ///     let last = if i == 0 { &start } else { &out[i - 1] };
    ///     assert!(q.iter().zip(last).all(|(a, b)| (a - b).abs() < 0.02));
    /// }
    /// # Ok::<(), ik::SrsBatchError>(())
    /// ```
    pub fn solve_many(
        &self,
        poses: &[DAffine3],
        previous: &[f64; 7],
        out: &mut [[f64; 7]],
    ) -> Result<(), SrsBatchError> {
        if poses.len() != out.len() {
            return Err(SrsBatchError::LengthMismatch { poses: poses.len(), out: out.len() });
        }
        let mut last = *previous;
        for (index, (pose, q)) in poses.iter().zip(out.iter_mut()).enumerate() {
            last = self.solve_nearest(*pose, &last).map_err(|error| SrsBatchError::At { index, error })?;
            *q = last;
        }
        Ok(())
    }
}

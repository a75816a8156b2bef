//! The arm angles inside the joint limits, in closed form (Shimizu's method). Every entry of
//! `M3(ψ) = Rot(n, ψ) · M3°` and of `W7(ψ) = Ry(θ4) · M3(ψ)ᵀ · R07` is a sinusoid
//! `a·sin ψ + b·cos ψ + c`; θ1, θ3, θ5, θ7 are `atan2`s of two of them and θ2, θ6 `acos`s of
//! one. A limit `l` of an `atan2(u, v)` joint is crossed where `u·cos l − v·sin l = 0`, one of
//! an `acos(x)` joint where `x = cos l`: each a sinusoid equation with at most two roots. The
//! roots cut [−π, π] into arcs on which no joint crosses a limit; one test inside each arc
//! says whether the arc is feasible.

use core::f64::consts::PI;
use core::fmt;

use glam::{DAffine3, DMat3};

use super::solve::{at, Elbow, Target};
use super::{sign, Configuration, Srs, SrsError};
#[cfg(not(any(feature = "std", test)))]
use crate::float::Float as _;

/// `psi` in [−π, π), the range the intervals are sorted on.
fn wrap_below_pi(psi: f64) -> f64 {
    let p = psi.rem_euclid(2.0 * PI);
    if p >= PI {
        p - 2.0 * PI
    } else {
        p
    }
}

/// The most intervals an [`ArmAngles`] holds: the 32 boundary roots of four `atan2` and two
/// `acos` joints cut the circle into at most 33 arcs, at most 17 of them feasible and apart.
pub const MAX_INTERVALS: usize = 17;

/// The arm angles at which every joint is inside its limits, for one pose and configuration:
/// sorted, disjoint closed intervals on [−π, π], held inline (no heap). An arc through ±π is
/// two intervals, one ending at π and one starting at −π.
///
/// ```
/// use glam::DAffine3;
/// let arm = ik::Srs::kuka_iiwa7();
/// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
/// let angles = arm.feasible_arm_angles(arm.forward(&q), arm.configuration(&q))?;
/// assert!(angles.contains(arm.arm_angle(&q)));
/// for &(lo, hi) in angles.intervals() {
///     assert!(-std::f64::consts::PI <= lo && lo <= hi && hi <= std::f64::consts::PI);
/// }
/// # Ok::<(), ik::SrsError>(())
/// ```
#[derive(Clone, Copy)]
pub struct ArmAngles {
    len: usize,
    intervals: [(f64, f64); MAX_INTERVALS],
}

impl ArmAngles {
    /// No arm angle.
    const EMPTY: ArmAngles = ArmAngles { len: 0, intervals: [(0.0, 0.0); MAX_INTERVALS] };

    /// The intervals `(from, to)`, radians, sorted and disjoint.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let pose = arm.forward(&[0.0, 0.6, 0.0, 1.0, 0.0, 0.5, 0.0]);
    /// let angles = arm.feasible_arm_angles(pose, ik::Configuration::new(true, true, true))?;
    /// assert!(!angles.intervals().is_empty());
    /// assert!(angles.intervals().windows(2).all(|w| w[0].1 < w[1].0));
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn intervals(&self) -> &[(f64, f64)] {
        &self.intervals[..self.len]
    }

    /// True when no arm angle is feasible.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let pose = arm.forward(&[0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0]);
    /// let config = ik::Configuration::new(true, true, true);
    /// assert!(!arm.feasible_arm_angles(pose, config)?.is_empty());
    /// // θ4 is ±1 rad at this wrist distance: an elbow limited to ±0.5 allows no arm angle.
    /// let mut limits = arm.limits;
    /// limits[3] = (-0.5, 0.5);
    /// assert!(arm.with_limits(limits)?.feasible_arm_angles(pose, config)?.is_empty());
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether the arm angle `psi` (any angle, taken modulo 2π) is feasible.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let angles = arm.feasible_arm_angles(arm.forward(&q), arm.configuration(&q))?;
    /// let psi = arm.arm_angle(&q);
    /// assert!(angles.contains(psi) && angles.contains(psi + 2.0 * std::f64::consts::PI));
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn contains(&self, psi: f64) -> bool {
        if !psi.is_finite() {
            return false;
        }
        let p = wrap_below_pi(psi);
        self.intervals().iter().any(|&(lo, hi)| (lo <= p && p <= hi) || (p == -PI && hi >= PI))
    }

    /// The feasible arm angle nearest `psi` on the circle (`psi` itself, wrapped to [−π, π),
    /// when it is feasible); `None` when none is.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let angles = arm.feasible_arm_angles(arm.forward(&q), arm.configuration(&q))?;
    /// let psi = angles.nearest(3.0).unwrap();
    /// assert!(angles.contains(psi));
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn nearest(&self, psi: f64) -> Option<f64> {
        if !psi.is_finite() {
            return None;
        }
        let p = wrap_below_pi(psi);
        let around = |a: f64| {
            let d = (p - a).abs();
            d.min(2.0 * PI - d)
        };
        let mut best: Option<(f64, f64)> = None;
        for &(lo, hi) in self.intervals() {
            if lo <= p && p <= hi {
                return Some(p);
            }
            for end in [lo, hi] {
                let d = around(end);
                if best.is_none_or(|(b, _)| d < b) {
                    best = Some((d, end));
                }
            }
        }
        best.map(|(_, end)| end)
    }

    /// Appends `[lo, hi]`, merged with the last interval where they touch.
    fn push(&mut self, lo: f64, hi: f64) {
        if self.len > 0 && self.intervals[self.len - 1].1 >= lo {
            self.intervals[self.len - 1].1 = hi;
        } else if self.len < MAX_INTERVALS {
            self.intervals[self.len] = (lo, hi);
            self.len += 1;
        }
    }
}

impl PartialEq for ArmAngles {
    fn eq(&self, other: &Self) -> bool {
        self.intervals() == other.intervals()
    }
}

impl fmt::Debug for ArmAngles {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.intervals()).finish()
    }
}

/// `a·sin ψ + b·cos ψ + c`.
#[derive(Clone, Copy, Debug)]
struct Sinusoid {
    a: f64,
    b: f64,
    c: f64,
}

impl Sinusoid {
    #[inline(always)]
    fn at(&self, (s, c): (f64, f64)) -> f64 {
        self.a * s + self.b * c + self.c
    }

    /// The derivative by ψ.
    #[inline(always)]
    fn rate(&self, (s, c): (f64, f64)) -> f64 {
        self.a * c - self.b * s
    }

    /// `k₁·self + k₂·other`.
    #[inline(always)]
    fn combined(&self, k1: f64, other: &Sinusoid, k2: f64) -> Sinusoid {
        Sinusoid { a: k1 * self.a + k2 * other.a, b: k1 * self.b + k2 * other.b, c: k1 * self.c + k2 * other.c }
    }

    /// The ψ in [−π, π) where the sinusoid is `level`, appended to `roots`.
    #[inline]
    fn roots(&self, level: f64, roots: &mut Roots) {
        // The coefficients are entries of rotations, at most about 1: no overflow.
        let r = (self.a * self.a + self.b * self.b).sqrt();
        if r.is_nan() || r <= 1e-150 {
            return;
        }
        let ratio = (level - self.c) / r;
        if ratio.is_nan() || ratio.abs() > 1.0 {
            return;
        }
        // a·sin ψ + b·cos ψ = r·cos(ψ − centre).
        let centre = self.a.atan2(self.b);
        let half = ratio.acos();
        roots.push(centre - half);
        roots.push(centre + half);
    }
}

/// At most 32 roots and the two ends of [−π, π].
struct Roots {
    len: usize,
    values: [f64; 34],
}

impl Roots {
    #[inline(always)]
    fn push(&mut self, x: f64) {
        if self.len < self.values.len() {
            // Roots come as centre ± half, both within [−π, π]: one turn at most brings them
            // into [−π, π).
            let y = if x < -PI {
                x + 2.0 * PI
            } else if x >= PI {
                x - 2.0 * PI
            } else {
                x
            };
            self.values[self.len] = if y.is_finite() { y } else { 0.0 };
            self.len += 1;
        }
    }
}

/// The sinusoid coefficients of `M3(ψ)` and `W7(ψ)` at one sign of θ4.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sinusoids {
    m3: [DMat3; 3],
    w7: [DMat3; 3],
}

impl Sinusoids {
    /// `M3(ψ) = sin ψ·[n]×M3° + cos ψ·(−[n]×²M3°) + nnᵀM3°`, and `W7`'s from it.
    #[inline]
    pub(crate) fn new(target: &Target, elbow: &Elbow) -> Sinusoids {
        let n = target.n;
        let cross = DMat3::from_cols(
            glam::DVec3::new(0.0, n.z, -n.y),
            glam::DVec3::new(-n.z, 0.0, n.x),
            glam::DVec3::new(n.y, -n.x, 0.0),
        );
        let outer = DMat3::from_cols(n * n.x, n * n.y, n * n.z);
        let a = cross * elbow.m3_ref;
        let c = outer * elbow.m3_ref;
        let b = elbow.m3_ref - c;
        let w = |m: DMat3| elbow.ry4 * (m.transpose() * target.r07);
        Sinusoids { m3: [a, b, c], w7: [w(a), w(b), w(c)] }
    }

    fn entry(matrices: &[DMat3; 3], r: usize, c: usize) -> Sinusoid {
        Sinusoid { a: at(&matrices[0], r, c), b: at(&matrices[1], r, c), c: at(&matrices[2], r, c) }
    }
}

/// The six ψ-dependent joints of one configuration as sinusoids: θ1, θ3, θ5, θ7 as
/// `atan2(u, v)`, θ2, θ6 as `sign · acos(x)`.
pub(crate) struct Joints {
    /// `(joint index, u, v)`.
    tan: [(usize, Sinusoid, Sinusoid); 4],
    /// `(joint index, x, sign)`.
    cos: [(usize, Sinusoid, f64); 2],
}

impl Joints {
    pub(crate) fn new(sinusoids: &Sinusoids, config: Configuration) -> Joints {
        let (s2, s6) = (sign(config.shoulder), sign(config.wrist));
        let e = |m: &[DMat3; 3], r, c, k: f64| {
            let x = Sinusoids::entry(m, r, c);
            Sinusoid { a: k * x.a, b: k * x.b, c: k * x.c }
        };
        let (m, w) = (&sinusoids.m3, &sinusoids.w7);
        Joints {
            tan: [
                (0, e(m, 1, 2, s2), e(m, 0, 2, s2)),
                (2, e(m, 2, 1, s2), e(m, 2, 0, -s2)),
                (4, e(w, 1, 2, s6), e(w, 0, 2, s6)),
                (6, e(w, 2, 1, s6), e(w, 2, 0, -s6)),
            ],
            cos: [(1, e(m, 2, 2, 1.0), s2), (5, e(w, 2, 2, 1.0), s6)],
        }
    }

    /// At the arm angle of sine and cosine `sc`: the squared distance of the six ψ-dependent
    /// joints from `previous`'s, and its Gauss–Newton gradient and curvature
    /// (`Σ rⱼ θⱼ'`, `Σ θⱼ'²` for the residuals `rⱼ = θⱼ − previousⱼ`).
    #[inline]
    pub(crate) fn distance(&self, sc: (f64, f64), previous: &[f64; 7]) -> (f64, f64, f64) {
        let (mut cost, mut gradient, mut curvature) = (0.0, 0.0, 0.0);
        for (j, u, v) in &self.tan {
            let (x, y) = (v.at(sc), u.at(sc));
            let r = y.atan2(x) - previous[*j];
            let squared = x * x + y * y;
            let rate = if squared > 0.0 { (u.rate(sc) * x - y * v.rate(sc)) / squared } else { 0.0 };
            cost += r * r;
            gradient += r * rate;
            curvature += rate * rate;
        }
        for (j, x, s) in &self.cos {
            let value = x.at(sc).clamp(-1.0, 1.0);
            let r = s * value.acos() - previous[*j];
            let sine = ((1.0 - value) * (1.0 + value)).sqrt();
            let rate = if sine > 0.0 { -s * x.rate(sc) / sine } else { 0.0 };
            cost += r * r;
            gradient += r * rate;
            curvature += rate * rate;
        }
        (cost, gradient, curvature)
    }

    /// The arm angles where a joint equals `previous`'s (for an `atan2` joint also where it is
    /// `previous`'s plus π), in [−π, π): in closed form, as the limits' roots. Near a singular
    /// pair one joint swings fast with ψ, and the nearest solution is close to where it
    /// matches.
    pub(crate) fn matching_arm_angles(&self, previous: &[f64; 7]) -> ([f64; 12], usize) {
        let mut roots = Roots { len: 0, values: [0.0; 34] };
        for (j, u, v) in &self.tan {
            let (s, c) = previous[*j].sin_cos();
            u.combined(c, v, -s).roots(0.0, &mut roots);
        }
        for (j, x, _) in &self.cos {
            x.roots(previous[*j].cos(), &mut roots);
        }
        let mut out = [0.0; 12];
        out.copy_from_slice(&roots.values[..12]);
        (out, roots.len)
    }

    /// The arm angles where θ2 and θ6 are smallest (where `cos θ2`, `cos θ6`, sinusoids, are
    /// largest), if their cosine there exceeds `above`.
    pub(crate) fn singular_arm_angles(&self, above: f64) -> [Option<f64>; 2] {
        self.cos.map(|(_, x, _)| {
            let r = (x.a * x.a + x.b * x.b).sqrt();
            (r + x.c > above).then(|| x.a.atan2(x.b))
        })
    }
}

/// One `atan2` joint's limits as the interval tests check them.
#[derive(Clone, Copy)]
enum Arc {
    /// Limits 2π or more apart.
    All,
    /// Limits strictly inside (−π, π), by their directions `(cos, sin)`: the angle of `(x, y)` is
    /// inside when it lies counter-clockwise from `lo` and clockwise from `hi` (`wide`: the
    /// arc is longer than π, so the test is that it is not in the short arc from `hi` to `lo`).
    Directions { lo: (f64, f64), hi: (f64, f64), wide: bool },
    /// Limits reaching ±π: the angle itself compared.
    Angles(f64, f64),
}

impl Arc {
    /// Whether the angle of `(x, y)`, `atan2(y, x)`, is inside.
    #[inline(always)]
    fn contains(&self, x: f64, y: f64) -> bool {
        match *self {
            Arc::All => true,
            Arc::Directions { lo: (cl, sl), hi: (ch, sh), wide } => {
                if wide {
                    !(ch * y - sh * x > 0.0 && x * sl - y * cl > 0.0)
                } else {
                    cl * y - sl * x >= 0.0 && x * sh - y * ch >= 0.0
                }
            }
            Arc::Angles(lo, hi) => (lo..=hi).contains(&y.atan2(x)),
        }
    }
}

/// The feasible arm angles of one configuration: every joint inside `limits`, θ4 given.
pub(crate) fn feasible_joints(joints: &Joints, theta4: f64, limits: &[(f64, f64); 7]) -> ArmAngles {
    let (lo4, hi4) = limits[3];
    if !(lo4..=hi4).contains(&theta4) {
        return ArmAngles::EMPTY;
    }
    let mut roots = Roots { len: 0, values: [0.0; 34] };
    roots.push(-PI);
    let mut arcs = [Arc::All; 4];
    for ((j, u, v), arc) in joints.tan.iter().zip(&mut arcs) {
        let (lo, hi) = limits[*j];
        if hi - lo >= 2.0 * PI {
            continue;
        }
        let mut directions = [(1.0, 0.0); 2];
        for (limit, direction) in [lo, hi].into_iter().zip(&mut directions) {
            if -PI < limit && limit < PI {
                let (s, c) = limit.sin_cos();
                *direction = (c, s);
                u.combined(c, v, -s).roots(0.0, &mut roots);
            }
        }
        *arc = if -PI < lo && hi < PI {
            Arc::Directions { lo: directions[0], hi: directions[1], wide: hi - lo > PI }
        } else {
            // The branch cut at ±π, where the angle jumps, bounds arcs too.
            u.roots(0.0, &mut roots);
            Arc::Angles(lo, hi)
        };
    }
    let mut levels = [(-1.0, 1.0); 2];
    for ((j, x, s), level) in joints.cos.iter().zip(&mut levels) {
        let (lo, hi) = limits[*j];
        // |θ| ∈ [from, to] for the sign s: cos θ ∈ [cos to, cos from].
        let (from, to) = if *s > 0.0 { (lo.max(0.0), hi.min(PI)) } else { ((-hi).max(0.0), (-lo).min(PI)) };
        if from > to {
            return ArmAngles::EMPTY;
        }
        *level = (to.cos(), from.cos());
        for (limit, cosine) in [(from, level.1), (to, level.0)] {
            if 0.0 < limit && limit < PI {
                x.roots(cosine, &mut roots);
            }
        }
    }
    let inside = |sc: (f64, f64)| {
        joints.cos.iter().zip(&levels).all(|((_, x, _), &(lo, hi))| (lo..=hi).contains(&x.at(sc).clamp(-1.0, 1.0)))
            && joints.tan.iter().zip(&arcs).all(|((_, u, v), arc)| arc.contains(v.at(sc), u.at(sc)))
    };
    let values = &mut roots.values[..roots.len];
    values.sort_unstable_by(f64::total_cmp);
    let mut angles = ArmAngles::EMPTY;
    let mut from = -PI;
    for &to in values[1..].iter().chain(core::iter::once(&PI)) {
        if to > from {
            if inside((0.5 * (from + to)).sin_cos()) {
                angles.push(from, to);
            }
            from = to;
        }
    }
    angles
}

/// The feasible arm angles of one configuration, θ4 given by its elbow.
pub(crate) fn feasible(
    sinusoids: &Sinusoids,
    elbow: &Elbow,
    config: Configuration,
    limits: &[(f64, f64); 7],
) -> ArmAngles {
    feasible_joints(&Joints::new(sinusoids, config), elbow.theta4, limits)
}

impl Srs {
    /// The arm angles ψ in [−π, π) at which every joint is inside its limits, for the pose
    /// `pose` and the configuration `config`, in closed form: the roots of the limit
    /// equations bound the intervals (see [`ArmAngles`]). Empty when θ4 at this distance is
    /// outside its limits, or the limits exclude every arm angle.
    ///
    /// Errors: [`SrsError::NonFinite`], [`SrsError::NotOrthonormal`],
    /// [`SrsError::Unreachable`], and the arm's [`SrsError::InvalidLength`] and
    /// [`SrsError::InvalidLimits`].
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let pose = arm.forward(&[0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2]);
    /// let config = ik::Configuration::new(true, true, false);
    /// let angles = arm.feasible_arm_angles(pose, config)?;
    /// for psi in [-3.0, -1.5, 0.0, 0.4, 1.5, 3.0] {
    ///     assert_eq!(angles.contains(psi), arm.solve(pose, psi, config).is_ok());
    /// }
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn feasible_arm_angles(&self, pose: DAffine3, config: Configuration) -> Result<ArmAngles, SrsError> {
        self.check()?;
        let target = Target::new(self, &self.flange_of(&pose)?)?;
        let elbow = target.elbow(config.elbow);
        Ok(feasible(&Sinusoids::new(&target, &elbow), &elbow, config, &self.limits))
    }
}

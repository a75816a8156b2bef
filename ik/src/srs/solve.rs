//! The solve at one arm angle (Shimizu, Kakuya, Yoon, Kitagaki and Kosuge, IEEE T-RO 2008):
//! the wrist centre fixes θ4 and the reference arm (θ3 = 0, θ1 the wrist's azimuth); the arm
//! angle turns the shoulder's rotation `M3 = Rz(θ1) Ry(θ2) Rz(θ3)` about the shoulder→wrist
//! axis, `M3(ψ) = Rot(n, ψ) · M3°`; the wrist's `W7 = Rz(θ5) Ry(θ6) Rz(θ7)` is what is left of
//! the flange's rotation, `W7 = Ry(θ4) · M3ᵀ · R07`. (The DH chain groups so: each
//! `Rx(∓π/2) Rz(θ) Rx(±π/2)` is a turn about `±Y`.) Both are ZYZ Euler angles, read by
//! `atan2` from the matrices' entries.

use core::f64::consts::PI;

use glam::{DAffine3, DMat3, DVec3};

use super::{sign, Configuration, Srs, SrsError};
use crate::float::wrap;
#[cfg(not(any(feature = "std", test)))]
use crate::float::Float as _;
use crate::srs::elbow::{elbow_circle, elbow_point};

/// Below this `sin θ2` (or `sin θ6`) the two joints about one axis share the turn: the
/// singular split.
const SINGULAR: f64 = 1e-12;

/// How far a solved joint may be outside its limits by rounding (it is then clamped).
pub(crate) const LIMIT_SLACK: f64 = 1e-10;

/// `m`'s entry at row `r`, column `c`.
#[inline(always)]
pub(crate) fn at(m: &DMat3, r: usize, c: usize) -> f64 {
    m.col(c)[r]
}

/// `Ry(θ)` from its cosine and sine.
#[inline(always)]
fn ry(c: f64, s: f64) -> DMat3 {
    DMat3::from_cols(DVec3::new(c, 0.0, -s), DVec3::Y, DVec3::new(s, 0.0, c))
}

/// `Rz(φ) · Ry(θ)` from the cosines and sines.
#[inline(always)]
fn rz_ry(cz: f64, sz: f64, cy: f64, sy: f64) -> DMat3 {
    DMat3::from_cols(DVec3::new(cz * cy, sz * cy, -sy), DVec3::new(-sz, cz, 0.0), DVec3::new(cz * sy, sz * sy, cy))
}

/// `Rz(a) · Ry(b) · Rz(c)`.
pub(crate) fn zyz_matrix(a: f64, b: f64, c: f64) -> DMat3 {
    let (sa, ca) = a.sin_cos();
    let (sb, cb) = b.sin_cos();
    let (sc, cc) = c.sin_cos();
    rz_ry(ca, sa, cb, sb) * DMat3::from_cols(DVec3::new(cc, sc, 0.0), DVec3::new(-sc, cc, 0.0), DVec3::Z)
}

/// The rotation about the unit `n` by the angle of sine `s` and cosine `c` (Rodrigues).
#[inline(always)]
fn rotation(n: DVec3, s: f64, c: f64) -> DMat3 {
    let k = 1.0 - c;
    let (x, y, z) = (n.x, n.y, n.z);
    DMat3::from_cols(
        DVec3::new(c + k * x * x, k * x * y + s * z, k * x * z - s * y),
        DVec3::new(k * x * y - s * z, c + k * y * y, k * y * z + s * x),
        DVec3::new(k * x * z + s * y, k * y * z - s * x, c + k * z * z),
    )
}

/// The angle of the rotation `rel` about the unit `n`, in (−π, π]: exact for a rotation about
/// `n`, the turn about `n` of one about an axis near it.
pub(crate) fn angle_about(rel: &DMat3, n: DVec3) -> f64 {
    let vee = DVec3::new(at(rel, 2, 1) - at(rel, 1, 2), at(rel, 0, 2) - at(rel, 2, 0), at(rel, 1, 0) - at(rel, 0, 1));
    let trace = at(rel, 0, 0) + at(rel, 1, 1) + at(rel, 2, 2);
    let along = n.dot(*rel * n);
    let angle = (0.5 * n.dot(vee)).atan2(0.5 * (trace - along));
    if angle.is_finite() {
        angle
    } else {
        0.0
    }
}

/// The pair `(a, c)` of two joints about one axis that turn by `total` together — `a + c`
/// (`difference` false) or `a − c` (true) equal to `total` modulo 2π — nearest `preferred`
/// inside the limits `la`, `lc`; the unconstrained nearest where no pair is inside.
fn split(total: f64, difference: bool, la: (f64, f64), lc: (f64, f64), preferred: (f64, f64)) -> (f64, f64) {
    let (pa, pc) = preferred;
    let mut best: Option<(f64, f64, f64)> = None;
    for k in [-1.0, 0.0, 1.0] {
        let t = wrap(total) + 2.0 * PI * k;
        let (a0, lo, hi) = if difference {
            (0.5 * (pa + pc + t), la.0.max(lc.0 + t), la.1.min(lc.1 + t))
        } else {
            (pa + 0.5 * (t - pa - pc), la.0.max(t - lc.1), la.1.min(t - lc.0))
        };
        if lo <= hi {
            let a = a0.clamp(lo, hi);
            let c = if difference { a - t } else { t - a };
            let cost = (a - pa) * (a - pa) + (c - pc) * (c - pc);
            if best.is_none_or(|(b, _, _)| cost < b) {
                best = Some((cost, a, c));
            }
        }
    }
    match best {
        Some((_, a, c)) => (a, c),
        None => {
            let t = wrap(total);
            let a = wrap(if difference { 0.5 * (pa + pc + t) } else { pa + 0.5 * (t - pa - pc) });
            (a, wrap(if difference { a - t } else { t - a }))
        }
    }
}

/// The ZYZ angles `(a, b, c)` of `m = Rz(a) Ry(b) Rz(c)` with `b`'s sign `s` (±1). `c` comes from
/// the sum `a + c` (for `cos b ≥ 0`) or the difference (else), read from the entries that stay
/// large near the singularity, so the angles reproduce `m` to rounding however small `sin b`
/// is. Where `sin b` vanishes (is at most `singular`) only that sum (difference) is defined:
/// [`split`] shares it.
#[inline]
fn zyz(m: &DMat3, s: f64, la: (f64, f64), lc: (f64, f64), preferred: (f64, f64), singular: f64) -> (f64, f64, f64) {
    let (m02, m12, m22) = (at(m, 0, 2), at(m, 1, 2), at(m, 2, 2));
    // Entries of a rotation: the plain root of the squares cannot overflow.
    let sin_b = (m02 * m02 + m12 * m12).sqrt();
    let b = s * sin_b.atan2(m22);
    let (m00, m01, m10, m11) = (at(m, 0, 0), at(m, 0, 1), at(m, 1, 0), at(m, 1, 1));
    let upright = m22 >= 0.0;
    // (1 + cos b)·(cos, sin) of a + c, or (cos b − 1)·(cos, sin) of a − c.
    let total = if upright { (m10 - m01).atan2(m00 + m11) } else { (-(m10 + m01)).atan2(m11 - m00) };
    if sin_b <= singular {
        let (a, c) = split(total, !upright, la, lc, preferred);
        return (a, b, c);
    }
    let a = (s * m12).atan2(s * m02);
    let c = if upright { wrap(total - a) } else { wrap(a - total) };
    (a, b, c)
}

/// What a pose fixes: the flange's rotation, the shoulder→wrist direction, the reference's
/// azimuth and polar angle, and the elbow's triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Target {
    pub r07: DMat3,
    /// The unit shoulder→wrist direction (`+Z` for a wrist at the shoulder).
    pub n: DVec3,
    /// The wrist centre's distance from the shoulder.
    distance: f64,
    /// The reference azimuth's cosine and sine (1, 0 for a wrist on the base axis).
    azimuth: (f64, f64),
    /// cos and sin of `|θ4|`.
    bend: (f64, f64),
    /// cos and sin of the angle at the shoulder between the upper arm and the wrist.
    at_shoulder: (f64, f64),
}

/// The arm at one sign of θ4: θ4, `Ry(θ4)`, and the reference `M3°`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Elbow {
    pub theta4: f64,
    pub ry4: DMat3,
    pub m3_ref: DMat3,
}

impl Target {
    /// The target of a checked flange pose; [`SrsError::Unreachable`] if the wrist is out of
    /// reach.
    #[inline]
    pub(crate) fn new(srs: &Srs, flange: &DAffine3) -> Result<Target, SrsError> {
        let r07 = flange.matrix3;
        let wrist = flange.translation - srs.wrist_flange * r07.z_axis - DVec3::new(0.0, 0.0, srs.base_shoulder);
        Target::from_wrist(srs, wrist, r07, true)
    }

    /// The target of the wrist centre `w` (from the shoulder); out of reach is an error when
    /// `strict`, else clamped.
    #[inline]
    pub(crate) fn from_wrist(srs: &Srs, w: DVec3, r07: DMat3, strict: bool) -> Result<Target, SrsError> {
        let (d_se, d_ew) = (srs.shoulder_elbow, srs.elbow_wrist);
        let distance = w.length();
        let (min, max) = ((d_se - d_ew).abs(), d_se + d_ew);
        let slack = 1e-10 * max;
        if strict && !(min - slack..=max + slack).contains(&distance) {
            return Err(SrsError::Unreachable { distance, min, max });
        }
        let n = if distance > 0.0 { w / distance } else { DVec3::Z };
        let rho = (n.x * n.x + n.y * n.y).sqrt();
        let azimuth = if rho > SINGULAR { (n.x / rho, n.y / rho) } else { (1.0, 0.0) };
        let (bend, at_shoulder) = elbow_circle(d_se, d_ew, distance);
        Ok(Target { r07, n, distance, azimuth, bend, at_shoulder })
    }

    /// The arm at the sign of θ4 `positive`.
    #[inline]
    pub(crate) fn elbow(&self, positive: bool) -> Elbow {
        let s = sign(positive);
        let (c4, s4) = self.bend;
        let (ca, sa) = self.at_shoulder;
        // The reference's θ2 is the wrist's polar angle plus (θ4 > 0) or minus the angle at
        // the shoulder: the upper arm leans away from the side the forearm bends to.
        let (cb, sb) = (self.n.z, (self.n.x * self.n.x + self.n.y * self.n.y).sqrt());
        let (c2, s2) = (cb * ca - s * sb * sa, sb * ca + s * cb * sa);
        Elbow { theta4: s * s4.atan2(c4), ry4: ry(c4, s * s4), m3_ref: rz_ry(self.azimuth.0, self.azimuth.1, c2, s2) }
    }

    /// The seven joints at the arm angle of sine `s` and cosine `c`. Where a singular pair
    /// shares a turn, the pair nearest `preferred`'s inside the limits.
    #[inline]
    pub(crate) fn joints(
        &self,
        elbow: &Elbow,
        sin_cos: (f64, f64),
        config: Configuration,
        limits: &[(f64, f64); 7],
        preferred: &[f64; 7],
    ) -> [f64; 7] {
        self.joints_singular_below(elbow, sin_cos, config, limits, preferred, SINGULAR)
    }

    /// [`Self::joints`] with the pairs split wherever `sin θ2` (`sin θ6`) is at most `singular`.
    #[inline]
    pub(crate) fn joints_singular_below(
        &self,
        elbow: &Elbow,
        (s, c): (f64, f64),
        config: Configuration,
        limits: &[(f64, f64); 7],
        preferred: &[f64; 7],
        singular: f64,
    ) -> [f64; 7] {
        let m3 = rotation(self.n, s, c) * elbow.m3_ref;
        let w7 = elbow.ry4 * (m3.transpose() * self.r07);
        let s2 = sign(config.shoulder);
        let (q1, q2, q3) = zyz(&m3, s2, limits[0], limits[2], (preferred[0], preferred[2]), singular);
        let s6 = sign(config.wrist);
        let (q5, q6, q7) = zyz(&w7, s6, limits[4], limits[6], (preferred[4], preferred[6]), singular);
        [q1, q2, q3, elbow.theta4, q5, q6, q7]
    }
}

/// `q` if every joint is inside its limits (those within [`LIMIT_SLACK`] of a limit clamped to
/// it), else [`SrsError::OutsideLimits`] for the first that is not.
#[inline]
pub(crate) fn within_limits(mut q: [f64; 7], limits: &[(f64, f64); 7]) -> Result<[f64; 7], SrsError> {
    for (i, (angle, &(lo, hi))) in q.iter_mut().zip(limits).enumerate() {
        if !(lo - LIMIT_SLACK..=hi + LIMIT_SLACK).contains(angle) {
            return Err(SrsError::OutsideLimits { joint: i + 1, angle: *angle });
        }
        *angle = angle.clamp(lo, hi);
    }
    Ok(q)
}

impl Srs {
    /// The joints that put the flange (the tool, with one) at `pose`, with the arm angle
    /// `arm_angle` (radians, any value) and the configuration `config`.
    ///
    /// Singular poses get finite joints that reproduce the pose: a wrist on the base axis is
    /// solved with the reference plane the base's xz-plane (the arm angle then turns the
    /// whole arm about the base axis); where θ2 = 0 (or θ6 = 0) joints 1 and 3 (5 and 7) share
    /// one axis and their common turn is split evenly (nearest to equal angles inside the
    /// limits); at θ4 = 0 the arm angle turns the straight arm about itself.
    ///
    /// Errors: [`SrsError::NonFinite`], [`SrsError::NotOrthonormal`],
    /// [`SrsError::Unreachable`], [`SrsError::OutsideLimits`] (the first joint outside),
    /// and the arm's [`SrsError::InvalidLength`] and [`SrsError::InvalidLimits`].
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let pose = arm.forward(&q);
    /// let solved = arm.solve(pose, arm.arm_angle(&q), arm.configuration(&q))?;
    /// for (a, b) in solved.iter().zip(&q) {
    ///     assert!((a - b).abs() < 1e-10);
    /// }
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn solve(&self, pose: DAffine3, arm_angle: f64, config: Configuration) -> Result<[f64; 7], SrsError> {
        self.check()?;
        if !arm_angle.is_finite() {
            return Err(SrsError::NonFinite);
        }
        let target = Target::new(self, &self.flange_of(&pose)?)?;
        let elbow = target.elbow(config.elbow);
        let q = target.joints(&elbow, arm_angle.sin_cos(), config, &self.limits, &[0.0; 7]);
        within_limits(q, &self.limits)
    }

    /// The eight solutions at one arm angle, in the order of [`Configuration::ALL`]; each is
    /// [`Srs::solve`]'s answer for its configuration.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let pose = arm.forward(&[0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2]);
    /// for q in arm.solve_all(pose, 0.4).into_iter().flatten() {
    ///     assert!(arm.forward(&q).translation.distance(pose.translation) < 1e-12);
    /// }
    /// ```
    pub fn solve_all(&self, pose: DAffine3, arm_angle: f64) -> [Result<[f64; 7], SrsError>; 8] {
        let prepared = self.check().and_then(|()| {
            if !arm_angle.is_finite() {
                return Err(SrsError::NonFinite);
            }
            Target::new(self, &self.flange_of(&pose)?)
        });
        let target = match prepared {
            Ok(target) => target,
            Err(error) => return [Err(error); 8],
        };
        let elbows = [target.elbow(true), target.elbow(false)];
        let sin_cos = arm_angle.sin_cos();
        Configuration::ALL.map(|config| {
            let elbow = &elbows[!config.elbow as usize];
            within_limits(target.joints(elbow, sin_cos, config, &self.limits, &[0.0; 7]), &self.limits)
        })
    }

    /// The elbow's position (joint 4's origin, in the base frame) in the solution for `pose` at
    /// `arm_angle` with the sign of θ4 `config.elbow` (the other two signs do not move it): the
    /// point of the elbow circle — where the sphere of radius `d_se` about the shoulder meets
    /// the sphere of radius `d_ew` about the wrist centre — at the arm angle, computed in
    /// `cga!` as the paper computes its arm's elbow. Errors: those of [`Srs::solve`] but
    /// [`SrsError::OutsideLimits`] (limits are not checked).
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let pose = arm.forward(&q);
    /// let elbow = arm.elbow(pose, arm.arm_angle(&q), arm.configuration(&q))?;
    /// // The elbow of q by forward kinematics: the arm cut short after the upper arm.
    /// let upper = ik::Srs { elbow_wrist: 0.0, wrist_flange: 0.0, ..arm };
    /// assert!(elbow.distance(upper.forward(&q).translation) < 1e-12);
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn elbow(&self, pose: DAffine3, arm_angle: f64, config: Configuration) -> Result<DVec3, SrsError> {
        self.check()?;
        if !arm_angle.is_finite() {
            return Err(SrsError::NonFinite);
        }
        let target = Target::new(self, &self.flange_of(&pose)?)?;
        let shoulder = DVec3::new(0.0, 0.0, self.base_shoulder);
        let (s, c) = arm_angle.sin_cos();
        let n = target.n;
        if n.x.hypot(n.y) <= SINGULAR {
            // On the base axis the reference plane is the xz-plane: the solve's own turn.
            let m3 = rotation(n, s, c) * target.elbow(config.elbow).m3_ref;
            return Ok(shoulder + self.shoulder_elbow * m3.z_axis);
        }
        // θ4 > 0 leans the upper arm away from +Z (see `Target::elbow`).
        let side = -sign(config.elbow);
        Ok(shoulder + elbow_point(target.distance, n, self.shoulder_elbow, self.elbow_wrist, c, s, side))
    }

    /// The arm angle ψ of a joint vector (Shimizu's): the angle, right-handed about the
    /// shoulder→wrist axis, from the reference plane — shoulder, wrist and the elbow of the arm
    /// with θ3 = 0, θ1 the wrist's azimuth and θ4 of the same sign — to the plane of shoulder,
    /// elbow and wrist; in (−π, π].
    ///
    /// Where that plane is undefined it is the turn of the shoulder's rotation about the
    /// shoulder→wrist axis from the reference's, which is continuous there: at θ4 = 0 (the arm
    /// straight, where ψ turns the arm about itself). For a wrist on the base axis the
    /// reference's θ1 is 0 (the reference plane is the base's xz-plane). Non-finite joints
    /// give 0.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// // θ3 = 0 with the wrist in the plane of θ1: the reference itself.
    /// assert!(arm.arm_angle(&[0.4, 0.6, 0.0, 1.0, 0.3, 0.2, 0.1]).abs() < 1e-12);
    /// // θ1 = θ2 = 0: θ3 turns the elbow about the (vertical) upper arm, not about the
    /// // shoulder→wrist axis, so the arm angle differs from θ3.
    /// let psi = arm.arm_angle(&[0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0]);
    /// assert!(psi.is_finite() && psi != 0.0);
    /// ```
    pub fn arm_angle(&self, q: &[f64; 7]) -> f64 {
        if !q.iter().all(|x| x.is_finite()) {
            return 0.0;
        }
        let m3 = zyz_matrix(q[0], q[1], q[2]);
        let (s4, c4) = q[3].sin_cos();
        let w = self.shoulder_elbow * m3.z_axis + self.elbow_wrist * (m3 * DVec3::new(-s4, 0.0, c4));
        match Target::from_wrist(self, w, DMat3::IDENTITY, false) {
            Ok(target) => {
                let elbow = target.elbow(q[3] >= 0.0);
                angle_about(&(m3 * elbow.m3_ref.transpose()), target.n)
            }
            Err(_) => 0.0,
        }
    }
}

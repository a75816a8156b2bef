//! The arm solve itself: the lengths scaled to units of `L1 + L2`, the checks of a target, the
//! rare cases, and the `cga!` kernel's call with the sign flip. The public [`super::Arm`]
//! converts glam's types to arrays around it, and the batch's lanes share its scaling and
//! checks.
//!
//! Vectors are `[x, y, z]` arrays and quaternions `[x, y, z, w]`, with the arithmetic in
//! glam's order (`dot` left to right, `normalize` as a multiplication by `1 / length`), so
//! the twins compute what they computed on glam's types.

use crate::kernel::solve_arm;
use crate::real::Real;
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
    /// 1, or a power of two for arms so short that `L1 + L2` is subnormal (where
    /// `1 / (L1 + L2)` can overflow).
    pub prescale: T,
    /// Squared distances (unscaled) that are certainly within the tolerant shell: a finite
    /// target with `inside ≤ |pw|² ≤ outside` needs no further check.
    pub inside: T,
    /// See `inside`.
    pub outside: T,
}

impl<T: Real> UnitArm<T> {
    fn new(l1: T, l2: T) -> Self {
        let constant = T::from_f64;
        let (min, max) = ((l1 - l2).abs(), l1 + l2);
        // Half the tolerance, so rounding in |pw|² cannot accept what `check` rejects;
        // a square that under- or overflows is left to `check` too.
        let slack = constant(0.5) * T::TOLERANCE * max;
        let lower = min - slack;
        let inside = if lower > constant(0.0) { (lower * lower).max(T::MIN_POSITIVE) } else { constant(0.0) };
        let upper = (max + slack) * (max + slack);
        // If even the upper bound's square underflows, a zero |pw|² says nothing.
        let outside = if upper >= T::MIN_POSITIVE { upper.min(T::MAX) } else { constant(-1.0) };
        // `1 / max` is finite for every normal `max` (a comparison, not a division waited for).
        let prescale = if max >= T::MIN_POSITIVE { constant(1.0) } else { constant(4_294_967_296.0) };
        let inverse_scale = constant(1.0) / (max * prescale);
        let (l1, l2) = (l1 * prescale * inverse_scale, l2 * prescale * inverse_scale);
        UnitArm { l1, l2, delta: (l1 - l2) * (l1 + l2), inverse_scale, prescale, inside, outside }
    }
}

/// An arm's lengths, and what every solve needs of them (computed once per arm).
#[derive(Clone, Copy, PartialEq)]
pub(crate) struct Solver<T> {
    pub l1: T,
    pub l2: T,
    /// In units of `L1 + L2`: computed once.
    pub unit: UnitArm<T>,
}

/// A solved pose's shoulder and elbow quaternions, `[x, y, z, w]`.
pub(crate) type Quaternions<T> = ([T; 4], [T; 4]);

#[inline(always)]
fn dot<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn scaled<T: Real>(v: [T; 3], k: T) -> [T; 3] {
    [v[0] * k, v[1] * k, v[2] * k]
}

#[inline(always)]
fn divided<T: Real>(v: [T; 3], k: T) -> [T; 3] {
    [v[0] / k, v[1] / k, v[2] / k]
}

/// `v / |v|`, as glam's `normalize`.
#[inline(always)]
fn normalized<T: Real>(v: [T; 3]) -> [T; 3] {
    scaled(v, T::from_f64(1.0) / dot(v, v).sqrt())
}

/// The largest of `|x|`, `|y|`, `|z|`, as glam's `abs().max_element()`.
#[inline(always)]
fn largest<T: Real>(v: [T; 3]) -> T {
    let max = |a: T, b: T| if a > b { a } else { b };
    max(max(v[0].abs(), v[1].abs()), v[2].abs())
}

/// A distance as `f64` for [`IkError`], by its shortest decimal form (so an f32 `0.1` reads
/// `0.1`, not `0.10000000149011612`).
fn widen<T: Real>(x: T) -> f64 {
    /// A stack buffer to print into (`no_std` has no `String`); a value too long for it is
    /// widened exactly instead.
    struct Buffer {
        bytes: [u8; 64],
        len: usize,
    }
    impl core::fmt::Write for Buffer {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            let end = self.len + s.len();
            self.bytes.get_mut(self.len..end).ok_or(core::fmt::Error)?.copy_from_slice(s.as_bytes());
            self.len = end;
            Ok(())
        }
    }
    let mut buffer = Buffer { bytes: [0; 64], len: 0 };
    match core::fmt::Write::write_fmt(&mut buffer, format_args!("{x}")) {
        Ok(()) => {
            core::str::from_utf8(&buffer.bytes[..buffer.len]).ok().and_then(|s| s.parse().ok()).unwrap_or(x.into())
        }
        Err(_) => x.into(),
    }
}

/// The same rotation with `w ≥ 0`, unit.
fn canonical<T: Real>(q: [T; 4]) -> [T; 4] {
    let inverse = T::from_f64(1.0) / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let q = q.map(|c| c * inverse);
    if q[3] < T::from_f64(0.0) {
        q.map(|c| -c)
    } else {
        q
    }
}

/// `Arm::new`'s checks of the lengths, without building the arm: both finite and positive
/// ([`IkError::InvalidLength`]), neither shorter than `MIN_RATIO` of their sum
/// ([`IkError::DegenerateArm`]).
pub(crate) fn check_lengths<T: Real>(l1: T, l2: T) -> Result<(), IkError> {
    let valid = |l: T| l.is_finite() && l > T::from_f64(0.0);
    if !(valid(l1) && valid(l2) && (l1 + l2).is_finite()) {
        Err(IkError::InvalidLength)
    } else if l1.min(l2) < T::MIN_RATIO * (l1 + l2) {
        Err(IkError::DegenerateArm)
    } else {
        Ok(())
    }
}

impl<T: Real> Solver<T> {
    /// See `Arm::new`.
    pub(crate) fn new(l1: T, l2: T) -> Result<Self, IkError> {
        check_lengths(l1, l2)?;
        Ok(Self::from_checked_lengths(l1, l2))
    }

    /// [`Self::new`] for lengths [`check_lengths`] accepted.
    #[inline(always)]
    pub(crate) fn from_checked_lengths(l1: T, l2: T) -> Self {
        Solver { l1, l2, unit: UnitArm::new(l1, l2) }
    }

    /// `(|L1 − L2|, L1 + L2)`.
    #[inline(always)]
    pub(crate) fn reach(&self) -> (T, T) {
        ((self.l1 - self.l2).abs(), self.l1 + self.l2)
    }

    /// True when [`Self::check`] certainly accepts the target: `inside ≤ |pw|² ≤ outside`
    /// (NaN fails both comparisons) and `|swivel| ≤ SIN_COS_LIMIT` (finite, and within the
    /// polynomials' range, so [`Self::solve_certainly_valid`] needs no other test). False says
    /// nothing.
    #[inline(always)]
    pub(crate) fn certainly_valid(&self, pw: [T; 3], swivel: T) -> bool {
        let squared = dot(pw, pw);
        squared >= self.unit.inside && squared <= self.unit.outside && swivel.abs() <= T::SIN_COS_LIMIT
    }

    /// [`Self::solve_reachable`] for a target [`Self::certainly_valid`] accepted: the swivel's
    /// sine and cosine by the polynomials, without the branch to the standard library's.
    #[inline(always)]
    pub(crate) fn solve_certainly_valid(&self, pw: [T; 3], swivel: T) -> Quaternions<T> {
        self.solve_reachable_sin_cos(pw, swivel.swivel_sin_cos_within_limit())
    }

    /// Checks a target as `solve` does: finite and within the (tolerant) shell.
    pub(crate) fn check(&self, pw: [T; 3], swivel: T) -> Result<(), IkError> {
        if !pw.iter().all(|c| c.is_finite()) || !swivel.is_finite() {
            return Err(IkError::NonFinite);
        }
        let distance = self.distance(pw);
        let (min, max) = self.reach();
        let slack = T::TOLERANCE * (self.l1 + self.l2);
        if !distance.is_finite() || distance > max + slack || distance < min - slack {
            return Err(IkError::Unreachable { distance: widen(distance), min: widen(min), max: widen(max) });
        }
        Ok(())
    }

    /// `|pw|`; in units of its largest coordinate where the plain sum of squares would
    /// overflow or underflow.
    fn distance(&self, pw: [T; 3]) -> T {
        let squared = dot(pw, pw);
        if squared.is_finite() && squared >= T::MIN_POSITIVE {
            return squared.sqrt();
        }
        let largest = largest(pw);
        if largest == T::from_f64(0.0) || !largest.is_finite() {
            largest
        } else {
            let unit = divided(pw, largest);
            dot(unit, unit).sqrt() * largest
        }
    }

    /// The target moved along its ray into the reachable shell (see `Arm::solve_clamped`).
    pub(crate) fn clamped_target(&self, pw: [T; 3]) -> Result<[T; 3], IkError> {
        if !pw.iter().all(|c| c.is_finite()) {
            return Err(IkError::NonFinite);
        }
        let (min, max) = self.reach();
        let distance = self.distance(pw);
        if distance == T::from_f64(0.0) && min > T::from_f64(0.0) {
            return Err(IkError::Unreachable { distance: 0.0, min: widen(min), max: widen(max) });
        }
        // The ray's direction from the target scaled by its largest coordinate: neither
        // |pw| (which can overflow) nor max / |pw| (which can underflow) is needed.
        let direction = normalized(divided(pw, largest(pw)));
        Ok(if distance > max {
            scaled(direction, max)
        } else if distance < min {
            scaled(direction, min)
        } else {
            pw
        })
    }

    /// The solver proper, for a finite target within the (tolerant) shell. Inline, so that a
    /// caller's loop holds the straight-line kernel (as glam's methods are).
    #[inline]
    pub(crate) fn solve_reachable(&self, pw: [T; 3], swivel: T) -> Quaternions<T> {
        self.solve_reachable_sin_cos(pw, swivel.swivel_sin_cos())
    }

    /// [`Self::solve_reachable`] with the swivel given by its sine and cosine.
    #[inline(always)]
    pub(crate) fn solve_reachable_sin_cos(&self, pw: [T; 3], sin_cos: (T, T)) -> Quaternions<T> {
        // Rotations do not depend on the scale: solving in units of L1 + L2 keeps every
        // square of the expansion far from overflow and underflow, whatever the units.
        // (The same arithmetic as `solve_many`'s lanes, so both give the same poses.)
        // |pw|² is the one `solve`'s check computed (LLVM shares it); the direction
        // needs no scaling, the distance one multiplication. A square that overflows
        // gives n = 0 and one that underflows d = 0: both leave for `solve_rare`.
        let root = dot(pw, pw).sqrt();
        let n = scaled(pw, T::from_f64(1.0) / root);
        self.kernel_unless_rare(root * self.unit.inverse_scale, n, || pw, sin_cos)
    }

    /// [`Self::solve_reachable_sin_cos`] for the target `distance · n`, with `n` unit (to
    /// rounding) and `distance` within the (tolerant) shell: no square root or division
    /// before the kernel where the caller knows both.
    #[inline(always)]
    pub(crate) fn solve_along(&self, distance: T, n: [T; 3], sin_cos: (T, T)) -> Quaternions<T> {
        self.kernel_unless_rare(distance * self.unit.inverse_scale, n, || scaled(n, distance), sin_cos)
    }

    /// The kernel for the distance `d` (units of `L1 + L2`) and the unit direction `n` of the
    /// target `pw()`, or [`Self::solve_rare`] for it where a rare case applies. The rare cases
    /// leave by a branch, not by selects that every solve would wait for (and only there is
    /// the target made).
    #[inline(always)]
    fn kernel_unless_rare(&self, d: T, n: [T; 3], pw: impl FnOnce() -> [T; 3], sin_cos: (T, T)) -> Quaternions<T> {
        if self.unit.prescale != T::from_f64(1.0) || d < T::ZERO_WRIST || on_z_axis(n) {
            return self.solve_rare(pw(), sin_cos);
        }
        self.kernel(d, n, sin_cos, false)
    }

    /// [`Self::solve_reachable`] for an arm so short that `L1 + L2` is subnormal, a
    /// wrist at the shoulder, or a target on the Z axis.
    #[cold]
    #[inline(never)]
    fn solve_rare(&self, pw: [T; 3], sin_cos: (T, T)) -> Quaternions<T> {
        let UnitArm { inverse_scale, prescale, .. } = self.unit;
        let p = scaled(scaled(pw, prescale), inverse_scale);
        let d = dot(p, p).sqrt();
        // A wrist at the shoulder (reachable only when L1 = L2) has no direction: it is
        // solved as the limit of targets approaching along +Z, which is on the Z axis.
        let zero = T::from_f64(0.0);
        let (d, n) = if d < T::ZERO_WRIST {
            (T::ZERO_WRIST, [zero, zero, T::from_f64(1.0)])
        } else {
            (d, scaled(p, T::from_f64(1.0) / d))
        };
        // On the Z axis the +Z swivel reference is undefined: the target is turned by a
        // quarter turn about +X, exactly ((x, y, z) → (x, −z, y)), so the kernel's +Z
        // stands for the world's +Y, and the shoulder is turned back.
        let turned = on_z_axis(n);
        let n = if turned { [n[0], -n[2], n[1]] } else { n };
        self.kernel(d, n, sin_cos, turned)
    }

    /// The `cga!` kernel for distance `d` (in units of `L1 + L2`) and direction `n`.
    #[inline(always)]
    fn kernel(&self, d: T, n: [T; 3], (sin, cos): (T, T), turned: bool) -> Quaternions<T> {
        let UnitArm { l1, l2, delta, .. } = self.unit;
        let (qs, qe, _elbow) = solve_arm(d, n[0], n[1], n[2], l1, l2, delta, cos, sin);
        // The kernel returns the rotors' reverses, unit up to rounding: their (e23, e31,
        // e12, scalar) are the quaternions' (x, y, z, w); qe's w is ≥ 0, and the
        // shoulder's w is made ≥ 0 by flipping every sign bit with w's (no branch, and
        // not the blend LLVM makes of `if w < 0 { -q }`, which every solve waits for).
        let shoulder = [qs.e23, qs.e31, qs.e12, qs.scalar].map(|c| c.flip_sign_by(qs.scalar));
        let shoulder = if turned { canonical(turned_back(shoulder)) } else { shoulder };
        (shoulder, [qe.e23, qe.e31, qe.e12, qe.scalar])
    }

    /// See `Arm::swivel_of`: its sine and cosine (unit; `(0, 1)` where it is 0 because the
    /// elbow lies on the axis), without the angle.
    pub(crate) fn swivel_sin_cos_of(&self, elbow_pos: [T; 3], wrist_pos: [T; 3]) -> (T, T) {
        let scale = self.l1 + self.l2;
        let (elbow_pos, wrist_pos) = (divided(elbow_pos, scale), divided(wrist_pos, scale));
        let tiny = T::ZERO_WRIST;
        let zero = T::from_f64(0.0);
        let wrist = if dot(wrist_pos, wrist_pos).sqrt() < tiny { [zero, zero, tiny] } else { wrist_pos };
        swivel_sin_cos_towards(normalized(wrist), elbow_pos)
    }
}

/// Whether the unit direction `n` is on the Z axis as far as the swivel's `+Z` reference is
/// concerned (the plane through it and `+Z` is then too ill-defined to use).
#[inline(always)]
fn on_z_axis<T: Real>(n: [T; 3]) -> bool {
    n[0].abs() <= T::AXIS && n[1].abs() <= T::AXIS
}

/// `turn⁻¹ · q` for the quarter turn about +X that took the world's +Y onto the kernel's +Z
/// (`turn = (√½, 0, 0, √½)`): written out, `√½ (x − w, y + z, z − y, w + x)`.
fn turned_back<T: Real>([x, y, z, w]: [T; 4]) -> [T; 4] {
    let half = T::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    [half * (x - w), half * (y + z), half * (z - y), half * (w + x)]
}

/// The sine and cosine (unit) of the swivel that puts the elbow towards `side` (any vector
/// off the line) about the unit shoulder→wrist direction `axis`; `(0, 1)` for a `side`
/// along the line. The angle is measured from the swivel reference rejected from the
/// axis, `r − (r·axis) axis`, towards `axis × r`: written out for `r = +Z` (or `+Y`),
/// with that vector's length left out, since the normalisation removes it. The reference is
/// `+Z`, or `+Y` for an axis on the Z axis (where the plane through the shoulder, the
/// wrist and `+Z` collapses): `+Y` is the limit of `+Z` for wrists approaching the axis
/// from `−Y`.
pub(crate) fn swivel_sin_cos_towards<T: Real>(axis: [T; 3], side: [T; 3]) -> (T, T) {
    let along = dot(side, axis);
    let (sin, cos) = if on_z_axis(axis) {
        // r = +Y: axis × r = (−axis.z, 0, axis.x).
        (side[2] * axis[0] - side[0] * axis[2], side[1] - axis[1] * along)
    } else {
        // r = +Z: axis × r = (axis.y, −axis.x, 0).
        (side[0] * axis[1] - side[1] * axis[0], side[2] - axis[2] * along)
    };
    let length = (sin * sin + cos * cos).sqrt();
    if length > T::from_f64(0.0) && length.is_finite() {
        (sin / length, cos / length)
    } else {
        (T::from_f64(0.0), T::from_f64(1.0))
    }
}

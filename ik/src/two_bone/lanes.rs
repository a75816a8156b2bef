//! Many two-bone jobs at a time: `TwoBoneIk::solve_many`'s common case on the arm batch's SIMD
//! lanes, the job's own vector algebra and the `cga!` kernel in one pass.
//!
//! A chunk of jobs is read into columns (one lane per job: each job's matrix columns are
//! registers, transposed), solved without a branch per job, and written back. Every chunk is
//! checked on the lanes first, in a pass of its own, so that nothing is written when a job
//! fails (`validate` decides wherever the lanes' check is not sure). The cases the scalar
//! solve treats apart — a target at the start joint or next to the Z axis, a pole along the
//! target line, a skewed hinge, an arm that would need prescaling — are not handled on the
//! lanes: a chunk with one of them is solved job by job by `solve` itself. The conditions that
//! send a chunk there are stricter than the scalar solve's own tests by a margin, so a lane
//! never takes the common path where `solve` would not. (A weight below 1, as rigs blending
//! their IK in and out have, is blended on the lanes.)

use cga_core::Scalar;

use crate::batch::{BatchError, Lanes, ScalarOf, MAX_LANES};
use crate::kernel::solve_arm;
use crate::real::Real;
use crate::IkError;

/// How many groups of four numbers of a job the lanes read ([`BatchJob::quads`]).
pub(crate) const QUADS: usize = 15;
/// A chunk's jobs as lanes: [`BatchJob::quads`] with lane i from job i.
pub(crate) type Columns<L> = [[L; 4]; QUADS];

/// What the jobs need of a lane type beyond the arm batch's [`Lanes`]: reading a chunk of jobs
/// into columns and writing its corrections (through memory unless a lane type has a faster
/// way: the AVX `f32` lanes transpose registers).
pub(crate) trait TwoBoneLanes: Lanes {
    /// The columns of `COUNT` two-bone jobs' numbers ([`BatchJob::quads`]), job i in lane i.
    #[inline(always)]
    fn gather_jobs<J: BatchJob<Scalar = ScalarOf<Self>>>(jobs: &[J]) -> Columns<Self> {
        gather_jobs_through_memory::<Self, J>(jobs)
    }
    /// Lane i of the start and mid corrections' `(x, y, z, w)` columns and of `reached` (1 or
    /// 0) into `corrections[i]` (at most `COUNT`).
    #[inline(always)]
    fn scatter_corrections<J: BatchJob<Scalar = ScalarOf<Self>>>(
        start: [Self; 4],
        mid: [Self; 4],
        reached: Self,
        corrections: &mut [J::Correction],
    ) {
        scatter_corrections_through_memory::<Self, J>(start, mid, reached, corrections)
    }
}

impl TwoBoneLanes for wide::f32x8 {}
impl TwoBoneLanes for wide::f64x4 {}

/// What the lanes need of a two-bone job, the same for `TwoBoneIk` and `DTwoBoneIk`
/// (implemented beside them, in `two_bone/mod.rs`).
pub(crate) trait BatchJob: Copy {
    /// `f32` or `f64`.
    type Scalar: Real;
    /// The job's correction type.
    type Correction: Copy;
    /// The job's numbers in groups of four, as the lanes read them, in the job's memory order
    /// (`#[repr(C)]`, so this is a cast): the start joint's matrix columns (4), the mid
    /// joint's (4), the end joint's (4: only its position is read, the rest checked), then
    /// the target, the pole, the mid axis, twist, soften and weight (12 numbers in 3).
    fn quads(&self) -> [[Self::Scalar; 4]; QUADS];
    /// `solve`'s checks.
    fn validate(&self) -> Result<(), IkError>;
    /// `solve` for a job that passed [`Self::validate`].
    fn solve_validated(&self) -> Result<Self::Correction, IkError>;
    /// A correction from its quaternions' `(x, y, z, w)`.
    fn correction(start: [Self::Scalar; 4], mid: [Self::Scalar; 4], reached: bool) -> Self::Correction;
}

/// Number `k` of the jobs' [`BatchJob::quads`], counted through the groups.
#[inline(always)]
fn column<T: Copy>(columns: &Columns<T>, k: usize) -> T {
    columns[k / 4][k % 4]
}

/// A chunk's jobs read from their columns (the layout of [`BatchJob::quads`]).
struct JobLanes<T> {
    start: M3<T>,
    s: V3<T>,
    mid: M3<T>,
    m: V3<T>,
    e: V3<T>,
    target: V3<T>,
    pole: V3<T>,
    mid_axis: V3<T>,
    twist: T,
    soften: T,
    weight: T,
}

impl<T: Scalar> JobLanes<T> {
    #[inline(always)]
    fn at(c: &Columns<T>) -> Self {
        JobLanes {
            start: M3::at(c, 0),
            s: V3::at(c, 12),
            mid: M3::at(c, 16),
            m: V3::at(c, 28),
            e: V3::at(c, 44),
            target: V3::at(c, 48),
            pole: V3::at(c, 51),
            mid_axis: V3::at(c, 54),
            twist: column(c, 57),
            soften: column(c, 58),
            weight: column(c, 59),
        }
    }
}

/// A 3-vector of lanes.
#[derive(Clone, Copy)]
struct V3<T> {
    x: T,
    y: T,
    z: T,
}

impl<T: Scalar> V3<T> {
    #[inline(always)]
    fn at(columns: &Columns<T>, first: usize) -> Self {
        V3 { x: column(columns, first), y: column(columns, first + 1), z: column(columns, first + 2) }
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        V3 { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        V3 { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
    #[inline(always)]
    fn scale(self, k: T) -> Self {
        V3 { x: self.x * k, y: self.y * k, z: self.z * k }
    }
    #[inline(always)]
    fn divide(self, k: T) -> Self {
        V3 { x: self.x / k, y: self.y / k, z: self.z / k }
    }
    #[inline(always)]
    fn neg(self) -> Self {
        V3 { x: -self.x, y: -self.y, z: -self.z }
    }
    #[inline(always)]
    fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline(always)]
    fn cross(self, o: Self) -> Self {
        V3 { x: self.y * o.z - self.z * o.y, y: self.z * o.x - self.x * o.z, z: self.x * o.y - self.y * o.x }
    }
    #[inline(always)]
    fn length(self) -> T {
        self.dot(self).sqrt()
    }
    #[inline(always)]
    fn select(condition: T, if_nonnegative: Self, otherwise: Self) -> Self {
        V3 {
            x: condition.select(if_nonnegative.x, otherwise.x),
            y: condition.select(if_nonnegative.y, otherwise.y),
            z: condition.select(if_nonnegative.z, otherwise.z),
        }
    }
}

/// A 3×3 matrix of lanes by its columns.
#[derive(Clone, Copy)]
struct M3<T> {
    x: V3<T>,
    y: V3<T>,
    z: V3<T>,
}

impl<T: Scalar> M3<T> {
    /// The 3×3 part of a matrix whose four columns start at `first` (four numbers apart).
    #[inline(always)]
    fn at(columns: &Columns<T>, first: usize) -> Self {
        M3 { x: V3::at(columns, first), y: V3::at(columns, first + 4), z: V3::at(columns, first + 8) }
    }
    #[inline(always)]
    fn transform(self, v: V3<T>) -> V3<T> {
        self.x.scale(v.x).add(self.y.scale(v.y)).add(self.z.scale(v.z))
    }
    #[inline(always)]
    fn determinant(self) -> T {
        self.x.dot(self.y.cross(self.z))
    }
}

/// A quaternion of lanes, `(x, y, z, w)`.
#[derive(Clone, Copy)]
struct Q<T> {
    v: V3<T>,
    w: T,
}

impl<T: Scalar> Q<T> {
    /// The Hamilton product `self · o`.
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Q { v: o.v.scale(self.w).add(self.v.scale(o.w)).add(self.v.cross(o.v)), w: self.w * o.w - self.v.dot(o.v) }
    }
    #[inline(always)]
    fn conjugate(self) -> Self {
        Q { v: self.v.neg(), w: self.w }
    }
    /// The rotation whose matrix has the orthonormal columns `m`, up to sign and scale: of
    /// the four rows of the symmetric matrix `4 q qᵀ` (each a multiple of `q`), the one with
    /// the largest diagonal entry (Shepperd's choice, here by selects, not branches).
    #[inline(always)]
    fn from_columns(m: M3<T>) -> Self {
        let one = T::from_f64(1.0);
        // 4w², 4x², 4y², 4z² (less one) and the off-diagonal sums and differences.
        let (m00, m11, m22) = (m.x.x, m.y.y, m.z.z);
        let w2 = m00 + m11 + m22;
        let x2 = m00 - m11 - m22;
        let y2 = m11 - m00 - m22;
        let z2 = m22 - m00 - m11;
        let (wx, wy, wz) = (m.y.z - m.z.y, m.z.x - m.x.z, m.x.y - m.y.x);
        let (xy, xz, yz) = (m.x.y + m.y.x, m.x.z + m.z.x, m.y.z + m.z.y);
        let row_w = Q { v: V3 { x: wx, y: wy, z: wz }, w: one + w2 };
        let row_x = Q { v: V3 { x: one + x2, y: xy, z: xz }, w: wx };
        let row_y = Q { v: V3 { x: xy, y: one + y2, z: yz }, w: wy };
        let row_z = Q { v: V3 { x: xz, y: yz, z: one + z2 }, w: wz };
        let pick = |c: T, a: Q<T>, b: Q<T>| Q { v: V3::select(c, a.v, b.v), w: c.select(a.w, b.w) };
        let (wx_row, wx_diagonal) = (pick(w2 - x2, row_w, row_x), w2.max(x2));
        let (yz_row, yz_diagonal) = (pick(y2 - z2, row_y, row_z), y2.max(z2));
        pick(wx_diagonal - yz_diagonal, wx_row, yz_row)
    }
}

/// `v` with every sign flipped where `sign` is negative (`-0` included).
#[inline(always)]
fn flip_sign_by<L: Lanes>(v: V3<L>, sign: L) -> V3<L> {
    V3 { x: v.x.flip_sign_by(sign), y: v.y.flip_sign_by(sign), z: v.z.flip_sign_by(sign) }
}

/// `q` unit, with `w ≥ 0` (every sign flipped with `w`'s).
#[inline(always)]
fn canonical<L: Lanes>(q: Q<L>) -> Q<L> {
    let inverse = L::from_f64(1.0) / (q.v.dot(q.v) + q.w * q.w).sqrt();
    with_positive_w(Q { v: q.v.scale(inverse), w: q.w * inverse })
}

/// `q` or `−q`, whichever has `w ≥ 0` (every sign flipped with `w`'s).
#[inline(always)]
fn with_positive_w<L: Lanes>(q: Q<L>) -> Q<L> {
    Q { v: flip_sign_by(q.v, q.w), w: q.w.flip_sign_by(q.w) }
}

/// The cosine and sine of half the angle whose unit cosine and sine are given: the direction
/// of `(1 + cos, sin)`, or of `(sin, 1 − cos)` (the same, or its negative: the same rotation)
/// where the cosine is negative, so that neither is a difference of nearly equal numbers.
/// `solve`'s and the lanes' mid correction alike ([`mid_half_turn`]).
#[inline(always)]
pub(crate) fn half_angle<T: Scalar>(cos: T, sin: T) -> (T, T) {
    let one = T::from_f64(1.0);
    let (c, s) = (cos.select(one + cos, sin), cos.select(sin, one - cos));
    let inverse = one / (c * c + s * s).sqrt();
    (c * inverse, s * inverse)
}

/// The mid correction's half turn `(cos, sin)` of `Δ/2`, `solve`'s and the lanes' alike: from
/// the current opening angle φ (the half angle `(half_cos, half_sin)` of φ, [`half_angle`])
/// to the solved one `π − bend`, where `(x, w)` are the solved elbow's
/// (`from_rotation_x(bend)`: bend/2's sine and cosine). `Δ/2 = π/2 − (bend/2 + φ/2)`: after
/// the kernel, two products and a sum each.
#[inline(always)]
pub(crate) fn mid_half_turn<T: Scalar>((half_cos, half_sin): (T, T), x: T, w: T) -> (T, T) {
    (x * half_cos + w * half_sin, w * half_cos - x * half_sin)
}

/// One chunk's jobs solved on the lanes: the corrections' `(x, y, z, w)` columns and the
/// reached flags (1 or 0), or `None` where a lane needs the scalar solve.
#[inline(always)]
fn solve_lanes<L: Lanes, J: BatchJob<Scalar = ScalarOf<L>>>(c: &Columns<L>) -> Option<([L; 4], [L; 4], L)> {
    let constant = |value: f64| L::from_f64(value);
    let (zero, one) = (constant(0.0), constant(1.0));
    let (max, min_positive) = (constant(ScalarOf::<L>::MAX.into()), constant(ScalarOf::<L>::MIN_POSITIVE.into()));
    // Every condition of the common path is a number that must be ≥ 0 in every lane (NaN is not).
    let mut common = true;
    let mut require = |value: L| common &= value.all_nonnegative();

    let JobLanes { start, s, mid, m, e, target, pole, mid_axis, twist, soften, weight } = JobLanes::at(c);

    // The arm: its lengths in units of L1 + L2, as `Arm::new` computes them (unprescaled; the
    // checks passed, so neither bone is too short beside the other).
    let (upper, lower) = (m.sub(s), e.sub(m));
    let (l1, l2) = (upper.length(), lower.length());
    let scale = l1 + l2;
    let inverse_scale = one / scale;
    require(scale - min_positive);
    let (l1_unit, l2_unit) = (l1 * inverse_scale, l2 * inverse_scale);
    let delta = (l1_unit - l2_unit) * (l1_unit + l2_unit);

    // The target, softened (skipped for a chunk without softening: soften ≥ 1 everywhere).
    let to_target = target.sub(s);
    let distance = to_target.length();
    let soft_reach = scale * soften.max(zero).min(one);
    let (to_target, target_distance) = if (soften - one).all_nonnegative() {
        (to_target, distance)
    } else {
        let rest = scale - soft_reach;
        let alpha = (distance - soft_reach) / rest;
        let ratio = constant(3.0) / (alpha + constant(3.0));
        let ratio = ratio * ratio;
        let softened = soft_reach + rest - rest * (ratio * ratio);
        let soft = to_target.scale(softened / distance);
        // Softened where distance > soft_reach, rest > 0 and distance > 0.
        let softening = (soft_reach - distance).select(zero, (-rest).select(zero, (-distance).select(zero, one)));
        (V3::select(-softening, to_target, soft), (-softening).select(distance, soft.length()))
    };
    let reached = (soft_reach - distance).select((l1 - l2).abs() - distance, one).select(zero, one);

    // The hinge, the other way round where the mid joint mirrors.
    let hinge = mid.transform(mid_axis);
    let inverse_hinge = one / hinge.length();
    require(max - inverse_hinge);
    let mid_determinant = mid.determinant();
    require(mid_determinant.abs() - min_positive);
    let hinge = hinge.scale(inverse_hinge);
    let hinge = flip_sign_by(hinge, mid_determinant);
    // Not skewed: perpendicular to both bones (with a margin).
    let parallel = constant(ScalarOf::<L>::PARALLEL.into());
    require(parallel * constant(0.5) * l1 - hinge.dot(upper).abs());
    require(parallel * constant(0.5) * l2 - lower.dot(hinge).abs());

    // The direction, and the swivel towards the pole (off the line, off the Z axis).
    let tiny = constant(ScalarOf::<L>::TINY.into()) * scale;
    require(target_distance - constant(2.0) * tiny);
    let direction = to_target.divide(target_distance);
    require(pole.cross(direction).dot(pole.cross(direction)) - constant(4.0) * parallel * parallel * pole.dot(pole));
    let axis = constant(2.0 * Into::<f64>::into(ScalarOf::<L>::AXIS));
    require(direction.x.abs().max(direction.y.abs()) - axis);
    let along = pole.dot(direction);
    let sin = pole.x * direction.y - pole.y * direction.x;
    let cos = pole.z - direction.z * along;
    let length = (sin * sin + cos * cos).sqrt();
    require(length - min_positive);
    require(max - length);
    let (sin, cos) = (sin / length, cos / length);
    // Turned by the twist (skipped for a chunk without one, as `solve` skips a zero twist).
    let (sin, cos) = if (-twist.abs()).all_nonnegative() {
        (sin, cos)
    } else {
        require(constant(ScalarOf::<L>::SIN_COS_LIMIT.into()) - twist.abs());
        let (sin_twist, cos_twist) = twist.sin_cos();
        (sin * cos_twist + cos * sin_twist, cos * cos_twist - sin * sin_twist)
    };

    // Clamped into the reachable shell along its direction, then the kernel.
    let (near, far) = ((l1 - l2).abs(), scale);
    // (The distance and the unit direction as the kernel takes them, as `solve` hands them.)
    let clamped = (far - target_distance).select((target_distance - near).select(target_distance, near), far);
    let n = direction;
    let d = clamped * inverse_scale;
    require(d - constant(2.0 * Into::<f64>::into(ScalarOf::<L>::ZERO_WRIST)));
    require(n.x.abs().max(n.y.abs()) - axis);
    if !common {
        return None;
    }
    let (qs, qe, _) = solve_arm(d, n.x, n.y, n.z, l1_unit, l2_unit, delta, cos, sin);
    let shoulder = Q { v: V3 { x: qs.e23, y: qs.e31, z: qs.e12 }, w: qs.scalar };

    // The mid correction: from the current opening angle φ to the solved one, from half
    // angles as `solve` builds it (unit as built: no normalisation after the kernel).
    let a = upper.neg();
    let (cos_current, sin_current) = (a.dot(lower), hinge.dot(a.cross(lower)));
    let norm = (cos_current * cos_current + sin_current * sin_current).sqrt();
    let common = (norm - min_positive).all_nonnegative();
    let (cos_half_turn, sin_half_turn) =
        mid_half_turn(half_angle(cos_current / norm, sin_current / norm), qe.e23, qe.scalar);
    let mid_axis = mid_axis.scale(one / mid_axis.length());
    let mid_turn = Q { v: mid_axis.scale(sin_half_turn), w: cos_half_turn };

    // The start correction: the solved shoulder times the current chain's frame, inverted,
    // then in the start joint's local space (the other way round where it mirrors).
    let along = upper.divide(l1);
    let across = hinge.sub(along.scale(hinge.dot(along)));
    let across = across.scale(one / across.length());
    let current = Q::from_columns(M3 { x: across.neg(), y: across.cross(along), z: along });
    let model = shoulder.mul(current.conjugate());
    let v = flip_sign_by(model.v, start.determinant());
    let local = V3 {
        x: start.x.dot(v) / start.x.length(),
        y: start.y.dot(v) / start.y.length(),
        z: start.z.dot(v) / start.z.length(),
    };
    if !common {
        return None;
    }
    let (start, mid) = (canonical(Q { v: local, w: model.w }), with_positive_w(mid_turn));
    // Blended from no correction by the weight, as `solve` blends (its lerp from the identity,
    // normalised; a weight ≤ 0 is the identity, ≥ 1 the solution): skipped for a chunk where
    // every weight is ≥ 1. Blended, the target is not reached.
    let (start, mid, reached) = if (weight - one).all_nonnegative() {
        (start, mid, reached)
    } else {
        (blended(start, weight), blended(mid, weight), (weight - one).select(reached, zero))
    };
    Some(([start.v.x, start.v.y, start.v.z, start.w], [mid.v.x, mid.v.y, mid.v.z, mid.w], reached))
}

/// `q` (unit, `w ≥ 0`) blended from the identity by `weight` as `solve` blends: glam's lerp
/// from the identity, normalised, with the weight clamped to [0, 1]; `q` itself where the
/// weight is ≥ 1. (A function, not a closure: a closure is compiled without the lanes' AVX,
/// and every lane operation in it is a call.)
#[inline(always)]
fn blended<L: Lanes>(q: Q<L>, weight: L) -> Q<L> {
    let (zero, one) = (L::from_f64(0.0), L::from_f64(1.0));
    let w = weight.max(zero).min(one);
    let blended = canonical(Q { v: q.v.scale(w), w: one + (q.w - one) * w });
    Q { v: V3::select(weight - one, q.v, blended.v), w: (weight - one).select(q.w, blended.w) }
}

/// Every job of `jobs` into `corrections` on lanes `L`: all checked first (the lowest bad
/// index, nothing written), then solved chunk by chunk.
#[inline(always)]
pub(crate) fn solve_jobs<L: TwoBoneLanes, J: BatchJob<Scalar = ScalarOf<L>>>(
    jobs: &[J],
    corrections: &mut [J::Correction],
) -> Result<(), BatchError> {
    // On the lanes, without a branch per job (the common answer), exactly where that is not
    // sure; every chunk before anything is written. (Loops, not a function taking a closure:
    // a closure is compiled without the AVX lanes' target features, and every lane operation
    // in it would be a call.)
    let mut padded = None;
    for start in (0..jobs.len()).step_by(L::COUNT) {
        let end = jobs.len().min(start + L::COUNT);
        if !certainly_valid::<L>(&L::gather_jobs(chunk::<L, J>(jobs, start, &mut padded))) {
            if let Some((index, error)) =
                jobs[start..end].iter().enumerate().find_map(|(i, job)| job.validate().err().map(|e| (i, e)))
            {
                return Err(BatchError { index: start + index, error });
            }
        }
    }
    for start in (0..jobs.len()).step_by(L::COUNT) {
        let end = jobs.len().min(start + L::COUNT);
        match solve_lanes::<L, J>(&L::gather_jobs(chunk::<L, J>(jobs, start, &mut padded))) {
            Some((start_q, mid_q, reached)) => {
                L::scatter_corrections::<J>(start_q, mid_q, reached, &mut corrections[start..end])
            }
            None => solve_each(&jobs[start..end], &mut corrections[start..end], start)?,
        }
    }
    Ok(())
}

/// The chunk of `L::COUNT` jobs from `start`; the last one padded with its first job (in
/// `padded`, made only then).
#[inline(always)]
fn chunk<'a, L: Lanes, J: BatchJob>(jobs: &'a [J], start: usize, padded: &'a mut Option<[J; MAX_LANES]>) -> &'a [J] {
    let end = jobs.len().min(start + L::COUNT);
    if end - start == L::COUNT {
        &jobs[start..end]
    } else {
        let padded = padded.insert([jobs[start]; MAX_LANES]);
        padded[..end - start].copy_from_slice(&jobs[start..end]);
        &padded[..L::COUNT]
    }
}

/// The quick checks' bounds, the lanes' ([`certainly_valid`]) and `solve`'s (`TwoBoneIk`'s
/// `chain`): inside them a job certainly passes the exact checks. |mid_axis| within 1e-3 of
/// 1 is its square within [0.998001, 1.002001], less a margin.
pub(crate) const QUICK_AXIS_SQUARED: (f64, f64) = (0.9981, 1.0019);
/// Squared lengths, the hinge's image and the start joint's determinant (and columns, on the
/// lanes) far from 0 and from overflow; the target's squared distance below the upper one.
pub(crate) const QUICK_SIZE: (f64, f64) = (1e-30, 1e30);
/// min(L1, L2) ≥ MIN_RATIO (L1 + L2) follows from min² ≥ this · MIN_RATIO² · max² (min ≥ 2
/// MIN_RATIO max, with a margin).
pub(crate) const QUICK_RATIO_FACTOR: f64 = 4.01;

/// True when `validate` certainly accepts every lane's job (false says nothing): finite
/// numbers, a unit mid axis, and lengths, the start joint's determinant and columns and the
/// hinge's image well inside the ranges the checks accept (squared: no square root).
#[inline(always)]
fn certainly_valid<L: Lanes>(c: &Columns<L>) -> bool {
    let constant = |value: f64| L::from_f64(value);
    // `x · 0` is ±0 for a finite x and NaN otherwise; a sum of ±0s is ±0.
    // Summed first: a sum that overflows says "not sure". A loop over indices, not
    // `iter().flatten().fold(…)`: LLVM left that fold out of line, compiled without the
    // lanes' AVX, so that each of its 60 additions was a call through memory.
    let mut sum = constant(0.0);
    for quad in c {
        sum = sum + ((quad[0] + quad[1]) + (quad[2] + quad[3]));
    }
    let mut valid = (-(sum * constant(0.0)).abs()).all_nonnegative();
    let mut require = |value: L| valid &= value.all_nonnegative();
    let JobLanes { start, s, mid, m, e, target, mid_axis, .. } = JobLanes::at(c);
    // |mid_axis| within 1e-3 of 1: its square within [0.998001, 1.002001], less a margin.
    let axis = mid_axis.dot(mid_axis);
    require(axis - constant(QUICK_AXIS_SQUARED.0));
    require(constant(QUICK_AXIS_SQUARED.1) - axis);
    let (upper, lower) = (m.sub(s), e.sub(m));
    let (upper, lower) = (upper.dot(upper), lower.dot(lower));
    let hinge = mid.transform(mid_axis);
    let (x, y, z) = (start.x.dot(start.x), start.y.dot(start.y), start.z.dot(start.z));
    for size in [upper, lower, hinge.dot(hinge), start.determinant().abs(), x, y, z] {
        require(size - constant(QUICK_SIZE.0));
        require(constant(QUICK_SIZE.1) - size);
    }
    // min(L1, L2) ≥ MIN_RATIO (L1 + L2) follows from min ≥ 2 MIN_RATIO max.
    let ratio: f64 = ScalarOf::<L>::MIN_RATIO.into();
    require(upper.min(lower) - constant(QUICK_RATIO_FACTOR * ratio * ratio) * upper.max(lower));
    let reach = target.sub(s);
    require(constant(QUICK_SIZE.1) - reach.dot(reach));
    valid
}

/// [`TwoBoneLanes::gather_jobs`] through memory: each job's numbers stored into its lane of every
/// column, the columns loaded (the portable lanes' way; the AVX lanes transpose registers).
#[inline(always)]
pub(crate) fn gather_jobs_through_memory<L: Lanes, J: BatchJob<Scalar = ScalarOf<L>>>(jobs: &[J]) -> Columns<L> {
    let mut columns = [[[ScalarOf::<L>::default(); MAX_LANES]; 4]; QUADS];
    for (lane, job) in jobs.iter().enumerate() {
        let quads = job.quads();
        for (q, quad) in quads.iter().enumerate() {
            for (k, &value) in quad.iter().enumerate() {
                columns[q][k][lane] = value;
            }
        }
    }
    columns.map(|quad| quad.map(|values| L::load(&values[..L::COUNT])))
}

/// [`TwoBoneLanes::scatter_corrections`] through memory: every column stored, each correction read
/// from its lane (`corrections` may be shorter than a chunk: the padded last one).
#[inline(always)]
pub(crate) fn scatter_corrections_through_memory<L: Lanes, J: BatchJob<Scalar = ScalarOf<L>>>(
    start: [L; 4],
    mid: [L; 4],
    reached: L,
    corrections: &mut [J::Correction],
) {
    let mut numbers = [[ScalarOf::<L>::default(); MAX_LANES]; 9];
    for (values, lane) in numbers.iter_mut().zip(start.into_iter().chain(mid).chain([reached])) {
        lane.store(&mut values[..L::COUNT]);
    }
    for (lane, out) in corrections.iter_mut().enumerate() {
        let at = |k: usize| numbers[k][lane];
        *out = J::correction([at(0), at(1), at(2), at(3)], [at(4), at(5), at(6), at(7)], at(8).into() > 0.5);
    }
}

/// A chunk with a job the lanes leave to `solve`, job by job.
#[cold]
#[inline(never)]
fn solve_each<J: BatchJob>(jobs: &[J], corrections: &mut [J::Correction], offset: usize) -> Result<(), BatchError> {
    for (index, (job, out)) in jobs.iter().zip(corrections).enumerate() {
        *out = job.solve_validated().map_err(|error| BatchError { index: offset + index, error })?;
    }
    Ok(())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::{DTwoBoneIk, TwoBoneCorrection, TwoBoneIk};
    use glam::{DMat4, DQuat, DVec3, Quat};

    /// Chains of every common kind, from a fixed seed: random bind poses, some scaled, some
    /// mirroring, with twist, softening, weights below 1, and targets beyond the reach or
    /// inside the fold. Made
    /// in f64 (in f32 their hinges would be skewed by rounding at f64's tolerance).
    pub(crate) fn common_jobs_f64(count: usize) -> Vec<DTwoBoneIk> {
        let mut state = 0x51D5_u64;
        let mut next = move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as f64 / 2f64.powi(64)
        };
        (0..count)
            .map(|i| {
                let axis = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize_or(DVec3::X);
                let rotation = DQuat::from_axis_angle(axis, 6.0 * next() - 3.0);
                let position = DVec3::new(next(), next(), next()) * 2.0 - 1.0;
                let (l1, l2, bend) = (0.3 + 0.7 * next(), 0.3 + 0.7 * next(), 0.2 + 2.5 * next());
                let scale = match i % 3 {
                    0 => DVec3::ONE,
                    1 => DVec3::new(1.5, 0.7, 2.0),
                    _ => DVec3::new(-1.0, 1.0, 1.0),
                };
                let start = DMat4::from_rotation_translation(rotation, position) * DMat4::from_scale(scale);
                // Each joint's local transform undoes its parent's scale and applies its own.
                let local = |bend: f64, length: f64| {
                    DMat4::from_scale(scale.recip())
                        * DMat4::from_rotation_translation(DQuat::from_rotation_z(bend), DVec3::Y * length)
                        * DMat4::from_scale(scale)
                };
                let mid = start * local(bend, l1);
                let end = mid * local(0.0, l2);
                let direction = DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize_or(DVec3::Z);
                let (min, max) = ((l1 - l2).abs(), l1 + l2);
                let fraction = [0.05 + 0.9 * next(), 1.5, 0.3][i % 5 / 2];
                let target = position + direction * (min + fraction * (max - min));
                let pole = direction.any_orthonormal_vector() + direction * (next() - 0.5);
                let mid_axis = if scale.x < 0.0 { DVec3::Z } else { -DVec3::Z };
                let twist = if i % 4 == 1 { 3.0 * next() - 1.5 } else { 0.0 };
                let soften = if i % 7 == 3 { 0.8 } else { 1.0 };
                let weight = [1.0, 1.0, 0.4, 1.0, 0.0, 1.0, 0.93][i % 7];
                DTwoBoneIk { start, mid, end, target, pole, mid_axis, twist, soften, weight }
            })
            .collect()
    }

    /// The same chains in f32.
    pub(crate) fn common_jobs(count: usize) -> Vec<TwoBoneIk> {
        common_jobs_f64(count).iter().map(DTwoBoneIk::as_f32).collect()
    }

    fn angle(a: Quat, b: Quat) -> f32 {
        let relative = a.conjugate() * b;
        2.0 * relative.xyz().length().atan2(relative.w.abs())
    }

    /// Every chunk of common jobs is solved on the lanes (none left to `solve`), as `solve`
    /// solves it.
    fn common_jobs_are_solved_on<L: TwoBoneLanes<Arm = crate::Arm>>() {
        let jobs = common_jobs(8 * L::COUNT);
        for chunk in jobs.chunks(L::COUNT) {
            let columns = gather_jobs_through_memory::<L, TwoBoneIk>(chunk);
            let (start, mid, reached) = solve_lanes::<L, TwoBoneIk>(&columns).expect("solved on the lanes");
            let column = |lanes: L| {
                let mut values = vec![0.0; L::COUNT];
                lanes.store(&mut values);
                values
            };
            let (start, mid, reached) = (start.map(column), mid.map(column), column(reached));
            for (lane, job) in chunk.iter().enumerate() {
                let single = job.solve().unwrap();
                let quat = |q: &[Vec<f32>; 4]| Quat::from_xyzw(q[0][lane], q[1][lane], q[2][lane], q[3][lane]);
                assert!(angle(quat(&start), single.start) < 2e-5, "{job:?}: {:?} vs {single:?}", quat(&start));
                assert!(angle(quat(&mid), single.mid) < 2e-5, "{job:?}: {:?} vs {single:?}", quat(&mid));
                assert_eq!(reached[lane] > 0.5, single.reached);
            }
        }
    }

    #[test]
    fn common_jobs_are_solved_on_the_lanes() {
        common_jobs_are_solved_on::<wide::f32x8>();
        #[cfg(target_arch = "x86_64")]
        if crate::batch::avx::level().is_some() {
            let jobs = common_jobs(64);
            let mut lanes = vec![TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
            // Through the AVX lanes: the same as the portable ones (to rounding: FMA builds).
            crate::two_bone::avx::solve_jobs_f32(&jobs, &mut lanes).unwrap().unwrap();
            let mut portable = lanes.clone();
            solve_jobs::<wide::f32x8, TwoBoneIk>(&jobs, &mut portable).unwrap();
            for (a, b) in lanes.iter().zip(&portable) {
                assert!(angle(a.start, b.start) < 1e-6 && angle(a.mid, b.mid) < 1e-6 && a.reached == b.reached);
            }
        }
        // The f64 lanes, on the same chains.
        let jobs = common_jobs_f64(64);
        for chunk in jobs.chunks(4) {
            let columns = gather_jobs_through_memory::<wide::f64x4, DTwoBoneIk>(chunk);
            let (start, mid, reached) = solve_lanes::<wide::f64x4, DTwoBoneIk>(&columns).expect("solved on the lanes");
            for (lane, job) in chunk.iter().enumerate() {
                let single = job.solve().unwrap();
                let quat = |q: &[wide::f64x4; 4]| DQuat::from_array(q.map(|c| c.to_array()[lane]));
                assert!(quat(&start).abs_diff_eq(single.start, 1e-12), "{job:?}: {:?} vs {single:?}", quat(&start));
                assert!(quat(&mid).abs_diff_eq(single.mid, 1e-12), "{job:?}: {:?} vs {single:?}", quat(&mid));
                assert_eq!(reached.to_array()[lane] > 0.5, single.reached);
            }
        }
    }
}

//! The kernel: the paper's algorithm as one `cga!` block, generic over the scalar type (the solver
//! and the batch's lanes instantiate it).

use cga_core::{cga_fn, Rotor, Vector};

cga_fn! {
    /// The reverses of the shoulder and elbow rotors (`(e23, e31, e12, scalar)` of a reverse
    /// are the quaternion's `(x, y, z, w)`) and the elbow position for a wrist target at distance `d`
    /// in the unit direction `n`, arm lengths `l1`, `l2` (with `delta = (l1 − l2)(l1 + l2)`,
    /// computed factored by the caller so that it is exactly 0 for equal lengths) and the
    /// cosine and sine of the swivel angle (one `sin_cos` of the caller's: the block needs the
    /// whole angle only, and measured, the solve is faster with the library call outside the
    /// expansion). The swivel reference is `+Z`; the caller turns targets on the Z axis away
    /// from it.
    ///
    /// The target comes as distance and direction so that the expansion's polynomials in the
    /// direction stay of size 1: in `f32`, |pw|⁸ underflows for targets 1e-5 from the shoulder.
    ///
    /// Inputs must be valid: `0 < d`, `|l1 − l2| ≤ d ≤ l1 + l2` up to rounding (the radicands
    /// are clamped), and `n` not along Z.
    ///
    /// Always inlined: the batch's AVX lanes are compiled with AVX enabled only where they are
    /// inlined (a separate instance for them would be compiled without it).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn solve_arm<T: Scalar>(
        d: T,
        nx: T,
        ny: T,
        nz: T,
        l1: T,
        l2: T,
        delta: T,
        cos_swivel: T,
        sin_swivel: T,
    ) -> (Rotor<T>, Rotor<T>, Vector<T>) {
        // ── Step 1: the elbow point ─────────────────────────────────────────────────────
        // The target's direction; unit() lets the expansion use nx² + ny² + nz² = 1.
        let n: Vector = unit(nx * e1 + ny * e2 + nz * e3);
        let w: Vector = d * n;
        let pw = up(w);
        let s1: DualSphere = pw - 0.5 * l2 * l2 * einf;      // about the wrist, radius L2
        // About the shoulder, radius L1, with L1² written as L2² + delta: then L2² cancels
        // exactly in the circle's plane below, which keeps delta's factored precision.
        let s2: DualOriginSphere = e0 - 0.5 * (l2 * l2 + delta) * einf;
        let c_e: DualCircle = s1 ^ s2;                       // the elbow circle
        let l_sw: DualLine = dual(e0 ^ up(n) ^ einf);        // shoulder → wrist, unit
        let pe2 = up(0.0, 0.0, 1.0);                         // swivel reference point: +Z
        let pi_swivel_0: DualPlane = dual(pe2 ^ up(n) ^ e0 ^ einf);
        // The swivel rotor q = cos(θ/2) + sin(θ/2) l_sw turns a vector v ⟂ l_sw's axis to
        // q v ~q = v ~q² = v (cos θ − sin θ l_sw): cos θ and sin θ come from the caller.
        let turn: Rotor = cos_swivel - sin_swivel * l_sw;
        // The rotor keeps the plane's norm, |n × Z|: computed before the cut, it simplifies.
        // The plane is made unit: |n × Z| is tiny near the Z axis, and every product below
        // carrying it (the twist's cosine and sine, squared, times |l_m|²) would underflow in
        // f32 for a short upper arm.
        let pi_norm = norm(pi_swivel_0);
        let pi_swivel: DualPlane = cut(pi_swivel_0 * turn / pi_norm);
        // The paper splits the point pair dual(c_e ^ pi_swivel) with (√(PP·PP) − PP)/(einf⌋PP);
        // at full extension PP degenerates and that divides 0 by 0. The same point is the
        // circle's centre plus its radius along the swivel direction: the centre is where the
        // circle's plane (s1 − s2, the radical plane) meets l_sw, the direction is the
        // swivel plane's normal turned about l_sw, and the squared radius is clamped at 0.
        let pi_circle: DualPlane = einf << c_e;              // = s1 − s2, the circle's plane
        // Named (cut): expanded, |centre|² below would cancel terms of size L2² in f32.
        let along = cut(-(pi_circle << e0) / (pi_circle << pi_circle) * d);
        let centre: Vector = along * n;
        let radius_squared = max(l1 * l1 - along * along, 0.0);
        // The reference direction turned, rather than the turned plane's direction: the part
        // that depends only on n is ready before sin and cos are.
        let towards: Vector = (pi_swivel_0 << l_sw) * turn / pi_norm;
        // cut: the elbow's coordinates become named numbers (expanded symbolically, the later
        // products with p_e would cancel terms of size |pw|² against L2² in f32), and unit(…, l1)
        // keeps the fact that the elbow lies on the sphere of radius L1.
        // |towards| = |pi_swivel| |l_sw| = 1 (normal ⟂ line, both unit).
        let p_e: Vector = unit(cut(centre + sqrt(radius_squared) * towards), l1);

        // ── Step 2: the elbow quaternion ───────────────────────────────────────────────
        // The paper takes cos θ4 from the lines l_se = dual(e0 ∧ pe ∧ einf) and
        // l_ew = dual(pe ∧ pw ∧ einf), pe = up(p_e): −(l_se ⌋ l_ew) = p_e·(w − p_e) = p_e·w − L1². The swivel
        // offset of p_e is ⟂ w, so p_e·w = centre·w (the law of cosines), and
        // |p_e ∧ w| = |offset| |w| (the law of sines). p_e is a named cut, so the macro cannot
        // see either; written so, they cost 2 multiplications instead of 13 and a square root.
        // Both are scaled by L1 L2 (c4 = L1 L2 cos θ4, s4 = L1 L2 sin θ4): the half angle's
        // normalisation removes the common factor, so no division is needed. The half angle
        // comes from (1 + cos, sin) or (sin, 1 − cos), whichever is far from 0 (select),
        // instead of the paper's √((1 ± c4)/2), which loses half the digits near a straight arm.
        let l1_l2 = l1 * l2;
        // Named (cut), so the squares below are squares of numbers: expanded, (L1 L2 + c4)²
        // would cancel terms of size L1² L2².
        let c4 = cut(scalar(centre << w) - l1 * l1);
        let s4 = sqrt(radius_squared) * d;
        let a4 = select(c4, l1_l2 + c4, s4);
        let b4 = select(c4, s4, l1_l2 - c4);
        let qe: Rotor = (a4 + b4 * e32) / sqrt(a4 * a4 + b4 * b4);

        // ── Step 3: rotate until the elbow position matches ────────────────────────────
        // The paper's middle line l_m = pi_e ^ pi_m vanishes quadratically as p_e → p_ze and
        // has no direction at p_e = −p_ze. The same line is the one through the origin and
        // the midpoint of p_ze and p_e; taking p_ze on the elbow's side of the xy-plane
        // (±L1·Z by the sign of p_e·e3, then a turn by π about x below it) keeps |p_ze + p_e| ≥ √2·L1.
        let elbow_z = scalar(p_e << e3);
        // b: from the origin to p_ze + p_e, the line's direction (named: its three coordinates
        // are numbers, and |b|² their sum of squares, with no cancellation).
        let b: Vector = cut(p_e + select(elbow_z, l1, -l1) * e3);
        let l_m: DualLine = dual(e0 ^ up(b) ^ einf);
        // q12 = l_m / |l_m|, turned by π about x (· e32) below the xy-plane. It is kept
        // unnormalised: its sandwiches below need only |l_m|² = |b|², and its square root is
        // merged with q3's (√a·√b = √(ab)): one square root and one division fewer.
        let q12_unnormalised: Rotor = cut(select(elbow_z, l_m, l_m * e32));
        let l_m_squared = scalar(b << b);

        // ── Step 4: the shoulder quaternion ────────────────────────────────────────────
        // pi_yz2 = q12 e1 ~q12 is the rotated yz-plane; the twist q3 about the upper arm turns
        // it onto the swivel plane. Its cosine and sine come from the rotated x and y normals,
        // so no _sign = 0/0 arises when the wrist lies on pi_yz2. l_m is a bivector: its
        // sandwich is the reflection in b, l_m v ~l_m = 2 (b·v) b − |b|² v, and the turn by π
        // about x keeps e1 and negates e2. Written so, both share b·pi_swivel: 10
        // multiplications instead of the expanded sandwiches' 20, and a shorter chain.
        // As for qe, cos and sin keep a common factor, |l_m|², that q3's normalisation removes.
        let b_m = cut(scalar(b << pi_swivel));
        let c3 = cut(l_m_squared * scalar(pi_swivel << e1) - 2.0 * scalar(b << e1) * b_m);
        let s3_upper = l_m_squared * scalar(pi_swivel << e2) - 2.0 * scalar(b << e2) * b_m;
        let s3 = cut(select(elbow_z, s3_upper, -s3_upper));
        let a3 = select(c3, l_m_squared + c3, s3);
        let b3 = select(c3, s3, l_m_squared - c3);
        let q3_unnormalised: Rotor = a3 + b3 * e21;
        let qs: Rotor = q12_unnormalised * q3_unnormalised / sqrt(l_m_squared * (a3 * a3 + b3 * b3));
        // Reversed: a rotor's reverse has the quaternion's (x, y, z) = (e23, e31, e12) as is,
        // so the sign changes fold into the expansion instead of following it.
        (reverse(qs), reverse(qe), p_e)
    }

    /// The generated code of the solver's `cga!` block and what it costs per solve.
    ///
    /// ```
    /// let ops = ik::EXPANSION.operations;
    /// assert!(ops.multiplications > 0 && ops.square_roots > 0);
    /// println!("{}", ik::EXPANSION); // the straight-line code, then the counts
    /// ```
    pub const EXPANSION;
}

//! `cga_natural`: the paper's section 3 listing as the paper writes it (no `cut`, `unit` or
//! `select`; the `q3` slip fixed, the elbow's sign for this project's rotor convention) —
//! what a user gets from `cga!` without an expert's hints. `tests/tests/paper_listing.rs`
//! holds it to the dense reference and pins its cost.

use cga_core::{cga_fn, Multivector, Scalar};

cga_fn! {
    /// The paper's listing: the shoulder and elbow rotors and the elbow point.
    #[allow(clippy::too_many_arguments)]
    pub fn paper_listing<T: Scalar>(pwx: T, pwy: T, pwz: T, l1: T, l2: T, sangle: T) -> (Multivector<T>, Multivector<T>, Multivector<T>) {
        // Compute the elbow point p_e.
        let pw = up(pwx, pwy, pwz);
        let s1 = pw - 0.5 * l2 * l2 * einf;
        let s2 = e0 - 0.5 * l1 * l1 * einf;
        let c_e = s1 ^ s2;
        let l_sw = dual(e0 ^ pw ^ einf);
        let pe2 = up(0.0, 0.0, 1.0);
        let pi_swivel_0 = dual(pe2 ^ pw ^ e0 ^ einf);
        let norm_l_sw = sqrt(scalar(l_sw * reverse(l_sw)));
        let q_swivel = cos(sangle / 2.0) + sin(sangle / 2.0) * (l_sw / norm_l_sw);
        let pi_swivel = q_swivel * pi_swivel_0 * reverse(q_swivel);
        let pp = grade(dual(c_e ^ pi_swivel), 2);
        let einf_pp = einf << pp;
        let norm_einf_pp = scalar(einf_pp * reverse(einf_pp));
        let inv_einf_pp = einf_pp / norm_einf_pp;
        let p_e = grade(-(-sqrt(scalar(pp << pp)) + pp) * inv_einf_pp, 1);
        // Compute the quaternion qe at the elbow joint (qi = e3 ∧ e2). The paper multiplies by
        // −qi for its rotor convention; with this project's (R v ~R, the glam quaternion of
        // the README) it is +qi, as forward kinematics proves (benches/tests/agree.rs).
        let l_se = dual(e0 ^ p_e ^ einf);
        let l_ew = dual(p_e ^ pw ^ einf);
        let c4 = -scalar(l_se << l_ew) / (l1 * l2);
        let qe = sqrt((1.0 + c4) / 2.0) + sqrt((1.0 - c4) / 2.0) * e32;
        // Rotate until the elbow position matches.
        let p_ze = l1 * e3 + 0.5 * l1 * l1 * einf + e0;
        let pi_m = p_ze - p_e;
        let pi_e = dual(p_ze ^ p_e ^ e0 ^ einf);
        let l_m = pi_e ^ pi_m;
        let q12 = l_m / sqrt(scalar(l_m * reverse(l_m)));
        // Compute the quaternion qs at the shoulder joint (qk = e2 ∧ e1).
        let pi_yz2 = q12 * e1 * reverse(q12);
        let sign = scalar(pw << pi_yz2);
        let sign = sign / abs(sign);
        let norm_pi_swivel = sqrt(scalar(pi_swivel * reverse(pi_swivel)));
        let c3 = scalar(-(pi_yz2 << pi_swivel)) / norm_pi_swivel;
        let q3 = sqrt((1.0 + c3) / 2.0) + sqrt((1.0 - c3) / 2.0) * sign * e21;
        let qs_rotor: Rotor = q12 * q3;
        let qs: Multivector = qs_rotor;
        let qe: Multivector = qe;
        let p_e_point: Point = p_e;
        let p_e: Multivector = p_e_point;
        (qs, qe, p_e)
    }
    /// Its cost.
    pub const PAPER_LISTING;
}

/// The listing's pose `(shoulder, elbow)` as `[x, y, z, w]` (`i = e3∧e2`, `j = e1∧e3`,
/// `k = e2∧e1`; orthonormal masks e23 = 0b110, e13 = 0b101, e12 = 0b011), normalised with
/// `w ≥ 0` as `ik` returns them.
///
/// ```
/// let (qs, qe) = benches::natural::solve(1.4f64, 1.3, [1.1, 1.1, 1.1], 0.5);
/// assert!((qe[0] * qe[0] + qe[3] * qe[3] - 1.0).abs() < 1e-12);
/// # let _ = qs;
/// ```
#[inline]
pub fn solve<T: Scalar + PartialOrd>(l1: T, l2: T, pw: [T; 3], swivel: T) -> ([T; 4], [T; 4]) {
    let (qs, qe, _) = paper_listing(pw[0], pw[1], pw[2], l1, l2, swivel);
    (quaternion(&qs), quaternion(&qe))
}

fn quaternion<T: Scalar + PartialOrd>(r: &Multivector<T>) -> [T; 4] {
    let c = &r.coefficients;
    let q = [-c[0b110], c[0b101], -c[0b011], c[0]];
    let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let scale = if q[3] < T::from_f64(0.0) { -T::from_f64(1.0) / norm } else { T::from_f64(1.0) / norm };
    q.map(|x| x * scale)
}

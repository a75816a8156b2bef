//! The `ik` block's algorithm on the `clifford` crate's generated CGA types
//! (`clifford::specialized::conformal::dim3`): the role Gaigen 2 plays in the paper. Each
//! value has a type holding only its grade's blades (a grade-1 `RoundPoint` of 5, a grade-2
//! `Dipole` of 10, an even `Motor` of 16, …) and each operation is a generated function of
//! exactly those coefficients, but nothing is simplified across operations.
//!
//! Mapping the conventions: `clifford` stores every type in the orthonormal basis
//! `e1 e2 e3 e4 e5` with `e4² = +1`, `e5² = −1`, `e0 = ½(e5 − e4)`, `einf = e4 + e5` — the
//! paper's basis, so coefficients mean what they mean in `cga-core`. Its type names are
//! Lengyel's (who reads grade 1 as round points, grade 4 as spheres), but here every type
//! serves as the container of its grade: the paper's dual spheres and planes are grade 1
//! (`RoundPoint`), its dual circles, lines and point pairs grade 2 (`Dipole`), its rotors
//! even (`Motor`). The paper's dual is `−x ⌋ I` with `I = e12345`, clifford's
//! `left_contract` with its `Pseudoscalar`; `sandwich` is `m x ~m`. The same steps and
//! formulas as `ik/src/kernel.rs` and [`crate::dense_ga`].

use clifford::ops::{LeftContract, Sandwich, Wedge};
use clifford::scalar::Float;
use clifford::specialized::conformal::dim3::{Dipole, Motor, Pseudoscalar, RoundPoint};

/// `dual(x) = −x ⌋ I` for the values of grade 3 (to grade 2).
fn dual_of_circle<T: Float>(x: &clifford::specialized::conformal::dim3::Circle<T>) -> Dipole<T> {
    -x.left_contract(&Pseudoscalar::new_unchecked(T::one()))
}

/// `dual(x) = −x ⌋ I` for the values of grade 4 (to grade 1).
fn dual_of_sphere<T: Float>(x: &clifford::specialized::conformal::dim3::Sphere<T>) -> RoundPoint<T> {
    -x.left_contract(&Pseudoscalar::new_unchecked(T::one()))
}

/// The conformal point `x + ½|x|² einf + e0`.
fn up<T: Float>(x: T, y: T, z: T) -> RoundPoint<T> {
    RoundPoint::from_euclidean(x, y, z)
}

/// An even element with only a scalar and Euclidean bivector `(e12, e13, e23)` part.
fn rotor<T: Float>(scalar: T, e12: T, e13: T, e23: T) -> Motor<T> {
    let zero = T::zero();
    Motor::new_unchecked(scalar, e12, e13, e23, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero)
}

/// `scalar + bivector` as an even element.
fn scalar_plus<T: Float>(scalar: T, b: &Dipole<T>) -> Motor<T> {
    let zero = T::zero();
    Motor::new_unchecked(
        scalar,
        b.mx(),
        b.my(),
        b.mz(),
        b.vx(),
        b.vy(),
        b.vz(),
        b.px(),
        b.py(),
        b.pz(),
        b.pw(),
        zero,
        zero,
        zero,
        zero,
        zero,
    )
}

/// The rotor `a + b·B` normalised, with the half angle from `(1 + c, s)` or `(s, 1 − c)`
/// (whichever is far from 0), for the Euclidean unit bivector `B = (e12, e13, e23)`.
fn half_angle_rotor<T: Float>(c: T, s: T, bivector: [T; 3]) -> Motor<T> {
    let one = T::one();
    let (a, b) = if c >= T::zero() { (one + c, s) } else { (s, one - c) };
    let scale = one / (a * a + b * b).sqrt();
    rotor(a * scale, b * scale * bivector[0], b * scale * bivector[1], b * scale * bivector[2])
}

/// `|x|` of a Euclidean vector held in a grade-1 value.
fn euclidean_norm<T: Float>(v: &RoundPoint<T>) -> T {
    (v.x() * v.x() + v.y() * v.y() + v.z() * v.z()).sqrt()
}

/// `|B|` of a Euclidean bivector held in a grade-2 value.
fn bivector_norm<T: Float>(b: &Dipole<T>) -> T {
    (b.mx() * b.mx() + b.my() * b.my() + b.mz() * b.mz()).sqrt()
}

/// Solves a reachable target `pw` with the given swivel for the arm `l1`, `l2`:
/// `(shoulder, elbow)` as `[x, y, z, w]`. Targets on the Z axis use the `+Y` reference.
///
/// ```
/// let (qs, qe) = benches::clifford_types::solve(1.4f64, 1.3, [1.1, 1.1, 1.1], 0.5);
/// assert!((qe[0] * qe[0] + qe[3] * qe[3] - 1.0).abs() < 1e-12);
/// assert!((qs.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-12);
/// ```
#[inline]
pub fn solve<T: Float>(l1: T, l2: T, pw: [T; 3], swivel: T) -> ([T; 4], [T; 4]) {
    let (zero, one) = (T::zero(), T::one());
    let half = one / T::TWO;
    let e0 = RoundPoint::<T>::origin();
    let einf = RoundPoint::<T>::infinity();
    let d = (pw[0] * pw[0] + pw[1] * pw[1] + pw[2] * pw[2]).sqrt();
    let n = [pw[0] / d, pw[1] / d, pw[2] / d];
    let on_axis = n[0].abs().max(n[1].abs()) <= T::from_f64(1e-12);
    let r = if on_axis { [zero, one, zero] } else { [zero, zero, one] };
    let delta = (l1 - l2) * (l1 + l2);

    // Step 1: the elbow point.
    let w = RoundPoint::new_unchecked(n[0] * d, n[1] * d, n[2] * d, zero, zero);
    let pw = up(pw[0], pw[1], pw[2]);
    let up_n = up(n[0], n[1], n[2]);
    let s1 = pw - einf * (half * l2 * l2);
    let s2 = e0 - einf * (half * (l2 * l2 + delta));
    let c_e: Dipole<T> = s1.wedge(&s2);
    let l_sw = dual_of_circle(&e0.wedge(&up_n).wedge(&einf));
    let pi_swivel_0 = dual_of_sphere(&up(r[0], r[1], r[2]).wedge(&up_n).wedge(&e0).wedge(&einf));
    let q_swivel = scalar_plus((half * swivel).cos(), &(l_sw * (half * swivel).sin()));
    let pi_swivel: RoundPoint<T> = q_swivel.sandwich(&pi_swivel_0);
    let pi_circle: RoundPoint<T> = einf.left_contract(&c_e);
    let along = -pi_circle.left_contract(&e0).s() / pi_circle.left_contract(&pi_circle).s();
    let centre = w * along;
    let radius_squared = (l1 * l1 - centre.left_contract(&centre).s()).max(zero);
    let towards: RoundPoint<T> = pi_swivel.left_contract(&l_sw);
    let p_e = centre + towards * (radius_squared.sqrt() / euclidean_norm(&towards));
    let pe = up(p_e.x(), p_e.y(), p_e.z());

    // Step 2: the elbow quaternion.
    let l_se = dual_of_circle(&e0.wedge(&pe).wedge(&einf));
    let l_ew = dual_of_circle(&pe.wedge(&pw).wedge(&einf));
    let c4 = -l_se.left_contract(&l_ew).s() / (l1 * l2);
    let s4 = bivector_norm(&p_e.wedge(&w)) / (l1 * l2);
    let qe = half_angle_rotor(c4, s4, [zero, zero, -one]); // e32 = −e23

    // Step 3: rotate until the elbow position matches.
    let sigma = p_e.z().signum();
    let p_ze = up(zero, zero, sigma * l1);
    let l_m = dual_of_circle(&e0.wedge(&(p_ze + pe)).wedge(&einf));
    let flip = rotor(half * (one + sigma), zero, zero, -half * (one - sigma)); // ½(1 + σ) + ½(1 − σ) e32
    let q12: Motor<T> = (l_m * (one / bivector_norm(&l_m))) * flip;

    // Step 4: the shoulder quaternion.
    let e1 = RoundPoint::new_unchecked(one, zero, zero, zero, zero);
    let e2 = RoundPoint::new_unchecked(zero, one, zero, zero, zero);
    let pi_yz2: RoundPoint<T> = q12.sandwich(&e1);
    let pi_xz2: RoundPoint<T> = q12.sandwich(&e2);
    let pi_swivel_norm = euclidean_norm(&pi_swivel);
    let c3 = -pi_yz2.left_contract(&pi_swivel).s() / pi_swivel_norm;
    let s3 = -pi_xz2.left_contract(&pi_swivel).s() / pi_swivel_norm;
    let q3 = half_angle_rotor(c3, s3, [-one, zero, zero]); // e21 = −e12
    let qs = q12 * q3;
    (quaternion(&qs), quaternion(&qe))
}

/// The rotor's quaternion parts `(x, y, z, w)` (`i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1`).
fn quaternion<T: Float>(r: &Motor<T>) -> [T; 4] {
    // Motor fields: mx = e12, my = e13, mz = e23.
    [-r.mz(), r.my(), -r.mx(), r.s()]
}

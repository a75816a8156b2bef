//! The `ik` block's algorithm on a general-purpose run-time multivector: the `clifford`
//! crate's `Multivector<T, Conformal3>`, all 32 blades in every value and every product a
//! loop over pairs of non-zero blades — the cost a generic GA library pays and `cga!`'s
//! specialisation removes. Same steps, same formulas as `ik/src/kernel.rs`.
//!
//! `Conformal3` is `e1 e2 e3 e+ e−` with `e+² = +1`, `e−² = −1`: the paper's `e4`, `e5`, so
//! `e0 = ½(e5 − e4)` and `einf = e4 + e5` as in `cga-core`. Blade `i` of a multivector is the
//! bitmask of its basis vectors (bit k = `e(k+1)`), as in `cga_core::Multivector`.
//! clifford's `dual` is `x ⌋ I⁻¹ = −x ⌋ I`, the paper's.

use clifford::algebra::Multivector;
use clifford::basis::Blade;
use clifford::scalar::Float;
use clifford::signature::Conformal3;

/// A multivector of 3D CGA.
type Mv<T> = Multivector<T, Conformal3>;

/// The basis blades the algorithm uses, built once.
pub struct Basis<T: Float> {
    e0: Mv<T>,
    einf: Mv<T>,
    e1: Mv<T>,
    e2: Mv<T>,
    e3: Mv<T>,
    e32: Mv<T>,
    e21: Mv<T>,
}

impl<T: Float> Basis<T> {
    /// The blades, built once.
    ///
    /// ```
    /// let basis = benches::dense_ga::Basis::<f64>::new();
    /// let (qs, qe) = benches::dense_ga::solve(&basis, 1.4, 1.3, [1.1, 1.1, 1.1], 0.5);
    /// assert!((qe[0] * qe[0] + qe[3] * qe[3] - 1.0).abs() < 1e-12);
    /// # let _ = qs;
    /// ```
    pub fn new() -> Self {
        let e = |i| Mv::<T>::basis_vector(i);
        let half = T::one() / T::TWO;
        let (e4, e5) = (e(3), e(4));
        Basis { e0: (e5 - e4) * half, einf: e4 + e5, e1: e(0), e2: e(1), e3: e(2), e32: e(2) * e(1), e21: e(1) * e(0) }
    }
}

impl<T: Float> Default for Basis<T> {
    fn default() -> Self {
        Self::new()
    }
}

/// The conformal point `x + ½|x|² einf + e0`.
fn up<T: Float>(basis: &Basis<T>, x: T, y: T, z: T) -> Mv<T> {
    let half = T::one() / T::TWO;
    Mv::vector(&[x, y, z]) + basis.einf * (half * (x * x + y * y + z * z)) + basis.e0
}

/// The coefficient of the blade with bitmask `mask`.
fn coefficient<T: Float>(x: &Mv<T>, mask: usize) -> T {
    x.get(Blade::from_index(mask))
}

/// `√|⟨x ~x⟩₀|`.
fn norm<T: Float>(x: &Mv<T>) -> T {
    (*x * x.reverse()).scalar_part().abs().sqrt()
}

fn half_angle_rotor<T: Float>(c: T, s: T, bivector: &Mv<T>) -> Mv<T> {
    let one = T::one();
    let half = one / T::TWO;
    let h = c.signum();
    let a = half * (one + h) * (one + c) + half * (one - h) * s;
    let b = half * (one + h) * s + half * (one - h) * (one - c);
    (Mv::scalar(a) + *bivector * b) * (one / (a * a + b * b).sqrt())
}

/// The rotor's quaternion parts `(x, y, z, w)` (`i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1`).
fn quaternion<T: Float>(r: &Mv<T>) -> [T; 4] {
    // Orthonormal masks: e23 = 0b110, e13 = 0b101, e12 = 0b011.
    [-coefficient(r, 0b110), coefficient(r, 0b101), -coefficient(r, 0b011), r.scalar_part()]
}

/// Solves a reachable target `pw` with the given swivel for the arm `l1`, `l2`:
/// `(shoulder, elbow)` as `[x, y, z, w]`. Targets on the Z axis use the `+Y` reference.
pub fn solve<T: Float>(basis: &Basis<T>, l1: T, l2: T, pw: [T; 3], swivel: T) -> ([T; 4], [T; 4]) {
    let Basis { e0, einf, e1, e2, e3, e32, e21 } = basis;
    let (e0, einf) = (*e0, *einf);
    let (one, zero) = (T::one(), T::zero());
    let half = one / T::TWO;
    let d = (pw[0] * pw[0] + pw[1] * pw[1] + pw[2] * pw[2]).sqrt();
    let n = [pw[0] / d, pw[1] / d, pw[2] / d];
    let on_axis = n[0].abs().max(n[1].abs()) <= T::from_f64(1e-12);
    let r = if on_axis { [zero, one, zero] } else { [zero, zero, one] };
    let delta = (l1 - l2) * (l1 + l2);

    // Step 1: the elbow point.
    let w = Mv::vector(&[n[0], n[1], n[2]]) * d;
    let pw = up(basis, pw[0], pw[1], pw[2]);
    let up_n = up(basis, n[0], n[1], n[2]);
    let s1 = pw - einf * (half * l2 * l2);
    let s2 = e0 - einf * (half * (l2 * l2 + delta));
    let c_e = s1 ^ s2;
    let l_sw = (e0 ^ up_n ^ einf).dual();
    let pi_swivel_0 = (up(basis, r[0], r[1], r[2]) ^ up_n ^ e0 ^ einf).dual();
    let q_swivel = Mv::scalar((half * swivel).cos()) + l_sw * (half * swivel).sin();
    let pi_swivel = q_swivel * pi_swivel_0 * q_swivel.reverse();
    let pi_circle = einf.left_contract(&c_e);
    let along = -pi_circle.left_contract(&e0).scalar_part() / pi_circle.left_contract(&pi_circle).scalar_part();
    let centre = w * along;
    let radius_squared = (l1 * l1 - centre.left_contract(&centre).scalar_part()).max(zero);
    let towards = pi_swivel.left_contract(&l_sw);
    let p_e = centre + towards * (radius_squared.sqrt() / norm(&towards));
    let pe = up(basis, coefficient(&p_e, 0b001), coefficient(&p_e, 0b010), coefficient(&p_e, 0b100));

    // Step 2: the elbow quaternion.
    let l_se = (e0 ^ pe ^ einf).dual();
    let l_ew = (pe ^ pw ^ einf).dual();
    let c4 = -l_se.left_contract(&l_ew).scalar_part() / (l1 * l2);
    let s4 = norm(&(p_e ^ w)) / (l1 * l2);
    let qe = half_angle_rotor(c4, s4, e32);

    // Step 3: rotate until the elbow position matches.
    let sigma = p_e.left_contract(e3).scalar_part().signum();
    let p_ze = up(basis, zero, zero, sigma * l1);
    let l_m = (e0 ^ (p_ze + pe) ^ einf).dual();
    let flip = Mv::scalar(half * (one + sigma)) + *e32 * (half * (one - sigma));
    let q12 = l_m * (one / norm(&l_m)) * flip;

    // Step 4: the shoulder quaternion.
    let pi_yz2 = q12 * *e1 * q12.reverse();
    let pi_xz2 = q12 * *e2 * q12.reverse();
    let c3 = -pi_yz2.left_contract(&pi_swivel).scalar_part() / norm(&pi_swivel);
    let s3 = -pi_xz2.left_contract(&pi_swivel).scalar_part() / norm(&pi_swivel);
    let q3 = half_angle_rotor(c3, s3, e21);
    let qs = q12 * q3;
    (quaternion(&qs), quaternion(&qe))
}

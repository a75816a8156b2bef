//! The `ik` block's algorithm on the dense run-time multivector: all 32 blades in every
//! value, every product a 32 × 32 loop — the cost a generic GA library pays and `cga!`'s
//! specialisation removes. Same steps, same formulas as `ik/src/core.rs`.

use cga_core::{Multivector, Scalar};

/// The basis blades the algorithm uses, built once.
pub struct Basis<T> {
    e0: Multivector<T>,
    einf: Multivector<T>,
    e1: Multivector<T>,
    e2: Multivector<T>,
    e3: Multivector<T>,
    e32: Multivector<T>,
    e21: Multivector<T>,
}

impl<T: Scalar> Basis<T> {
    /// The blades, parsed once.
    ///
    /// ```
    /// let basis = benches::dense_ga::Basis::<f64>::new();
    /// let (qs, qe) = benches::dense_ga::solve(&basis, 1.4, 1.3, [1.1, 1.1, 1.1], 0.5);
    /// assert!((qe[0] * qe[0] + qe[3] * qe[3] - 1.0).abs() < 1e-12);
    /// # let _ = qs;
    /// ```
    pub fn new() -> Self {
        let blade = |name| Multivector::blade(name).expect("a blade name");
        Basis {
            e0: blade("e0"),
            einf: blade("einf"),
            e1: blade("e1"),
            e2: blade("e2"),
            e3: blade("e3"),
            e32: blade("e32"),
            e21: blade("e21"),
        }
    }
}

impl<T: Scalar> Default for Basis<T> {
    fn default() -> Self {
        Self::new()
    }
}

fn half_angle_rotor<T: Scalar>(c: T, s: T, bivector: &Multivector<T>) -> Multivector<T> {
    let one = T::from_f64(1.0);
    let half = T::from_f64(0.5);
    let h = c.signum();
    let a = half * (one + h) * (one + c) + half * (one - h) * s;
    let b = half * (one + h) * s + half * (one - h) * (one - c);
    (Multivector::scalar(a) + bivector.scale(b)).scale(one / (a * a + b * b).sqrt())
}

/// The rotor's quaternion parts `(x, y, z, w)` (`i = e3∧e2`, `j = e1∧e3`, `k = e2∧e1`).
fn quaternion<T: Scalar>(r: &Multivector<T>) -> [T; 4] {
    // Orthonormal masks: e23 = 0b110, e13 = 0b101, e12 = 0b011.
    [-r.coefficients[0b110], r.coefficients[0b101], -r.coefficients[0b011], r.coefficients[0]]
}

/// Solves a reachable target `pw` with the given swivel for the arm `l1`, `l2`:
/// `(shoulder, elbow)` as `[x, y, z, w]`. Targets on the Z axis use the `+Y` reference.
pub fn solve<T: Scalar + PartialOrd>(basis: &Basis<T>, l1: T, l2: T, pw: [T; 3], swivel: T) -> ([T; 4], [T; 4]) {
    let Basis { e0, einf, e1, e2, e3, e32, e21 } = basis;
    let (half, one, zero) = (T::from_f64(0.5), T::from_f64(1.0), T::from_f64(0.0));
    let d = (pw[0] * pw[0] + pw[1] * pw[1] + pw[2] * pw[2]).sqrt();
    let n = [pw[0] / d, pw[1] / d, pw[2] / d];
    let on_axis = n[0].abs().max(n[1].abs()) <= T::from_f64(1e-12);
    let r = if on_axis { [zero, one, zero] } else { [zero, zero, one] };
    let delta = (l1 - l2) * (l1 + l2);

    // Step 1: the elbow point.
    let n_vector = Multivector::vector(n[0], n[1], n[2]);
    let w = n_vector.scale(d);
    let pw = Multivector::up(pw[0], pw[1], pw[2]);
    let up_n = Multivector::up(n[0], n[1], n[2]);
    let s1 = pw - einf.scale(half * l2 * l2);
    let s2 = *e0 - einf.scale(half * (l2 * l2 + delta));
    let c_e = s1 ^ s2;
    let l_sw = (*e0 ^ up_n ^ *einf).dual();
    let pi_swivel_0 = (Multivector::up(r[0], r[1], r[2]) ^ up_n ^ *e0 ^ *einf).dual();
    let q_swivel = Multivector::scalar((half * swivel).cos()) + l_sw.scale((half * swivel).sin());
    let pi_swivel = q_swivel * pi_swivel_0 * q_swivel.reverse();
    let pi_circle = *einf << c_e;
    let centre = w.scale(-(pi_circle << *e0).scalar_part() / (pi_circle << pi_circle).scalar_part());
    let radius_squared = (l1 * l1 - (centre << centre).scalar_part()).max(zero);
    let towards = pi_swivel << l_sw;
    let p_e = centre + towards.scale(radius_squared.sqrt() / towards.norm());
    let pe = Multivector::up(p_e.coefficients[1], p_e.coefficients[2], p_e.coefficients[4]);

    // Step 2: the elbow quaternion.
    let l_se = (*e0 ^ pe ^ *einf).dual();
    let l_ew = (pe ^ pw ^ *einf).dual();
    let c4 = -(l_se << l_ew).scalar_part() / (l1 * l2);
    let s4 = (p_e ^ w).norm() / (l1 * l2);
    let qe = half_angle_rotor(c4, s4, e32);

    // Step 3: rotate until the elbow position matches.
    let sigma = (p_e << *e3).scalar_part().signum();
    let p_ze = Multivector::up(zero, zero, sigma * l1);
    let l_m = (*e0 ^ (p_ze + pe) ^ *einf).dual();
    let flip = Multivector::scalar(half * (one + sigma)) + e32.scale(half * (one - sigma));
    let q12 = l_m.scale(one / l_m.norm()) * flip;

    // Step 4: the shoulder quaternion.
    let pi_yz2 = q12 * *e1 * q12.reverse();
    let pi_xz2 = q12 * *e2 * q12.reverse();
    let c3 = -(pi_yz2 << pi_swivel).scalar_part() / pi_swivel.norm();
    let s3 = -(pi_xz2 << pi_swivel).scalar_part() / pi_swivel.norm();
    let q3 = half_angle_rotor(c3, s3, e21);
    let qs = q12 * q3;
    (quaternion(&qs), quaternion(&qe))
}

//! The one product engine: symbolic multivectors over the orthonormal basis
//! `e1 e2 e3 e4 e5` (`e4² = +1`, `e5² = −1`), a blade-product rule on bitmasks, and a grade
//! filter per product (kingdon's design: `^` keeps grade a+b, `<<` keeps grade b−a).
//!
//! The null basis users see (`e0 = ½(e5 − e4)`, `einf = e4 + e5`) is a change of basis done
//! at the edges, by the blade names' module, which builds on this one.

use std::collections::BTreeMap;

use crate::polynomial::{Atoms, Polynomial};
use crate::rational::Rational;

/// An orthonormal basis blade: bit 0..=4 stand for `e1 e2 e3 e4 e5`, in that order.
pub type Mask = u8;

pub const E4: Mask = 1 << 3;
pub const E5: Mask = 1 << 4;
/// The pseudoscalar `I = e1∧e2∧e3∧e4∧e5`.
pub const PSEUDOSCALAR: Mask = 0b11111;

pub fn grade(mask: Mask) -> u32 {
    mask.count_ones()
}

/// The geometric product of two basis blades: the resulting blade and its sign, from the
/// swaps that bring the factors into ascending order and from `e5² = −1`.
pub fn blade_product(a: Mask, b: Mask) -> (Mask, i32) {
    let mut swaps = 0;
    let mut higher = a >> 1;
    while higher != 0 {
        swaps += (higher & b).count_ones();
        higher >>= 1;
    }
    let mut sign = if swaps % 2 == 0 { 1 } else { -1 };
    if a & b & E5 != 0 {
        sign = -sign;
    }
    (a ^ b, sign)
}

/// Which part of the geometric product a product keeps.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Product {
    Geometric,
    Outer,
    LeftContraction,
    /// `a ⌊ b`: the grade `a − b` part.
    RightContraction,
    /// pygae/clifford's `|`: the grade `|a − b|` part of blades of grades ≥ 1.
    Inner,
    /// The scalar part only (`scalar(a * b)` without computing the rest).
    Scalar,
}

impl Product {
    fn keeps(self, grade_a: u32, grade_b: u32, grade_result: u32) -> bool {
        match self {
            Product::Geometric => true,
            Product::Outer => grade_result == grade_a + grade_b,
            Product::LeftContraction => grade_b >= grade_a && grade_result == grade_b - grade_a,
            Product::RightContraction => grade_a >= grade_b && grade_result == grade_a - grade_b,
            Product::Inner => grade_a >= 1 && grade_b >= 1 && grade_result == grade_a.abs_diff(grade_b),
            Product::Scalar => grade_result == 0,
        }
    }
}

/// A multivector whose coefficients are polynomials; absent blades are exactly zero.
#[derive(Clone, PartialEq, Eq, Default, Debug)]
pub struct Multivector {
    terms: BTreeMap<Mask, Polynomial>,
}

impl Multivector {
    pub fn zero() -> Multivector {
        Multivector::default()
    }

    pub fn scalar(value: Polynomial) -> Multivector {
        Multivector::from_terms([(0, value)])
    }

    pub fn from_terms(terms: impl IntoIterator<Item = (Mask, Polynomial)>) -> Multivector {
        let mut mv = Multivector::zero();
        for (mask, value) in terms {
            mv.add_to(mask, &value);
        }
        mv
    }

    /// A basis blade times a rational.
    pub fn blade(mask: Mask, coefficient: Rational) -> Multivector {
        Multivector::from_terms([(mask, Polynomial::constant(coefficient))])
    }

    pub fn terms(&self) -> impl Iterator<Item = (Mask, &Polynomial)> {
        self.terms.iter().map(|(&m, p)| (m, p))
    }

    pub fn coefficient(&self, mask: Mask) -> Polynomial {
        self.terms.get(&mask).cloned().unwrap_or_default()
    }

    /// The scalar coefficient, if no other blade is present.
    pub fn as_scalar(&self) -> Option<Polynomial> {
        self.terms.keys().all(|&m| m == 0).then(|| self.coefficient(0))
    }

    fn add_to(&mut self, mask: Mask, value: &Polynomial) {
        let sum = self.coefficient(mask).add(value);
        if sum.is_zero() {
            self.terms.remove(&mask);
        } else {
            self.terms.insert(mask, sum);
        }
    }

    pub fn add(&self, other: &Multivector) -> Multivector {
        let mut sum = self.clone();
        for (mask, value) in other.terms() {
            sum.add_to(mask, value);
        }
        sum
    }

    pub fn neg(&self) -> Multivector {
        self.map(|_, p| p.neg())
    }

    pub fn sub(&self, other: &Multivector) -> Multivector {
        self.add(&other.neg())
    }

    /// Applies `f` to every coefficient, dropping the ones that become zero.
    pub fn map(&self, mut f: impl FnMut(Mask, &Polynomial) -> Polynomial) -> Multivector {
        Multivector::from_terms(self.terms().map(|(m, p)| (m, f(m, p))))
    }

    pub fn scale(&self, factor: &Polynomial, atoms: &Atoms) -> Multivector {
        self.map(|_, p| p.mul(factor, atoms))
    }

    /// The one product engine behind `*`, `^`, `<<` and `scalar(a * b)`.
    pub fn product(&self, other: &Multivector, kind: Product, atoms: &Atoms) -> Multivector {
        let mut result = Multivector::zero();
        for (a, pa) in self.terms() {
            for (b, pb) in other.terms() {
                let (mask, sign) = blade_product(a, b);
                if kind.keeps(grade(a), grade(b), grade(mask)) {
                    let value = pa.mul(pb, atoms);
                    let value = if sign < 0 { value.neg() } else { value };
                    result.add_to(mask, &value);
                }
            }
        }
        result
    }

    /// `~A`: the grade-k part times `(−1)^{k(k−1)/2}`.
    pub fn reverse(&self) -> Multivector {
        self.map(|m, p| if matches!(grade(m) % 4, 2 | 3) { p.neg() } else { p.clone() })
    }

    /// The grade-k part.
    pub fn grade_part(&self, k: u32) -> Multivector {
        Multivector::from_terms(self.terms().filter(|&(m, _)| grade(m) == k).map(|(m, p)| (m, p.clone())))
    }

    /// `dual(A) = −A ⌋ I`, the paper's `-(a) &c e12345`.
    pub fn dual(&self, atoms: &Atoms) -> Multivector {
        let pseudoscalar = Multivector::blade(PSEUDOSCALAR, Rational::ONE);
        self.product(&pseudoscalar, Product::LeftContraction, atoms).neg()
    }

    /// `undual(x) = x ⌋ I`, the inverse of [`Self::dual`] (`dual ∘ dual = −1`).
    pub fn undual(&self, atoms: &Atoms) -> Multivector {
        self.dual(atoms).neg()
    }

    /// The largest number of terms in any coefficient (the size bound for cuts).
    pub fn largest_coefficient(&self) -> usize {
        self.terms.values().map(Polynomial::len).max().unwrap_or(0)
    }

    /// True if any coefficient overflowed exact arithmetic.
    pub fn has_overflow(&self) -> bool {
        self.terms.values().any(Polynomial::has_overflow)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vector(mask: Mask) -> Multivector {
        Multivector::blade(mask, Rational::ONE)
    }

    #[test]
    fn metric_is_four_plus_one() {
        let atoms = Atoms::default();
        for (mask, square) in [(1, 1), (2, 1), (4, 1), (E4, 1), (E5, -1)] {
            let v = vector(mask);
            assert_eq!(v.product(&v, Product::Geometric, &atoms), Multivector::blade(0, Rational::integer(square)));
        }
    }

    #[test]
    fn anticommuting_vectors() {
        let atoms = Atoms::default();
        let (e1, e2) = (vector(1), vector(2));
        let e12 = e1.product(&e2, Product::Geometric, &atoms);
        let e21 = e2.product(&e1, Product::Geometric, &atoms);
        assert_eq!(e12, e21.neg());
        assert_eq!(e1.product(&e2, Product::Outer, &atoms), e12);
        assert_eq!(e1.product(&e2, Product::LeftContraction, &atoms), Multivector::zero());
        assert_eq!(e1.product(&e12, Product::LeftContraction, &atoms), e2);
    }

    #[test]
    fn pseudoscalar_squares_to_minus_one() {
        let atoms = Atoms::default();
        let i = vector(PSEUDOSCALAR);
        assert_eq!(i.product(&i, Product::Geometric, &atoms), Multivector::blade(0, Rational::integer(-1)));
    }
}

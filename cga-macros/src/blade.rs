//! Blade names, the change of basis between what users write (the null basis `e0`, `einf`)
//! and what the product engine computes in (the orthonormal `e4`, `e5`), and the conformal
//! point built in the null basis.
//!
//! A blade name is `e` followed by distinct basis indices, optionally ending in `inf`:
//! `e1`, `e12`, `e31` (= −`e13`), `e0inf`, `e123inf`, `e45`. The factors are joined by the
//! outer product in the order written. `0`/`inf` (null basis) and `4`/`5` (orthonormal) are
//! two spellings of the same two dimensions and do not mix in one name.

use crate::algebra::{Mask, Multivector, E4, E5};
use crate::polynomial::{Atoms, Polynomial};
use crate::rational::Rational;
use std::collections::BTreeMap;

/// A basis vector as written in a blade name.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum BasisVector {
    Euclidean(u8),
    E4,
    E5,
    Origin,
    Infinity,
}

impl BasisVector {
    /// Position in the null basis' canonical order `e0, e1, e2, e3, einf`.
    fn null_order(self) -> Option<u8> {
        match self {
            BasisVector::Origin => Some(0),
            BasisVector::Euclidean(i) => Some(i + 1),
            BasisVector::Infinity => Some(4),
            BasisVector::E4 | BasisVector::E5 => None,
        }
    }

    fn value(self) -> Multivector {
        let half = Rational::new(1, 2);
        match self {
            BasisVector::Euclidean(i) => Multivector::blade(1 << i, Rational::ONE),
            BasisVector::E4 => Multivector::blade(E4, Rational::ONE),
            BasisVector::E5 => Multivector::blade(E5, Rational::ONE),
            BasisVector::Origin => Multivector::blade(E5, half).add(&Multivector::blade(E4, half.neg())),
            BasisVector::Infinity => Multivector::blade(E4, Rational::ONE).add(&Multivector::blade(E5, Rational::ONE)),
        }
    }
}

/// A blade of the null basis in canonical order `e0 ∧ (e1 e2 e3 subset) ∧ einf`.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub struct NullBlade {
    pub origin: bool,
    /// Bits 0..=2 for `e1 e2 e3`.
    pub euclidean: u8,
    pub infinity: bool,
}

impl NullBlade {
    pub const SCALAR: NullBlade = NullBlade { origin: false, euclidean: 0, infinity: false };
    pub const ORIGIN: NullBlade = NullBlade { origin: true, euclidean: 0, infinity: false };
    pub const INFINITY: NullBlade = NullBlade { origin: false, euclidean: 0, infinity: true };

    /// All 32 null blades, grade by grade.
    pub fn all() -> impl Iterator<Item = NullBlade> {
        let mut all: Vec<NullBlade> = (0u8..32)
            .map(|bits| NullBlade { origin: bits & 8 != 0, euclidean: bits & 7, infinity: bits & 16 != 0 })
            .collect();
        all.sort_by_key(|b| (b.grade(), !b.origin, b.euclidean.reverse_bits(), b.infinity));
        all.into_iter()
    }

    pub fn grade(self) -> u32 {
        self.euclidean.count_ones() + self.origin as u32 + self.infinity as u32
    }

    /// The canonical spelling: `scalar`, `e0`, `e12`, `e0inf`, `e123inf`.
    pub fn name(self) -> String {
        if self == NullBlade::SCALAR {
            return "scalar".to_string();
        }
        let mut name = String::from("e");
        if self.origin {
            name.push('0');
        }
        for i in 0..3 {
            if self.euclidean & (1 << i) != 0 {
                name.push(char::from(b'1' + i));
            }
        }
        if self.infinity {
            name.push_str("inf");
        }
        name
    }

    /// The blade as an orthonormal-basis multivector.
    pub fn value(self) -> Multivector {
        let mut factors = Vec::new();
        if self.origin {
            factors.push(BasisVector::Origin);
        }
        factors.extend((0..3).filter(|i| self.euclidean & (1 << i) != 0).map(BasisVector::Euclidean));
        if self.infinity {
            factors.push(BasisVector::Infinity);
        }
        outer_of(&factors)
    }
}

fn outer_of(factors: &[BasisVector]) -> Multivector {
    // Rational coefficients only: no atoms are involved.
    let atoms = Atoms::default();
    factors.iter().fold(Multivector::blade(0, Rational::ONE), |acc, v| {
        acc.product(&v.value(), crate::algebra::Product::Outer, &atoms)
    })
}

/// A parsed blade name.
#[derive(Clone, Debug)]
pub struct BladeName {
    factors: Vec<BasisVector>,
}

/// What an identifier is, as far as blade names go.
pub enum Lookup {
    Blade(BladeName),
    /// It looks like a blade name but is not a valid one: the message says why.
    Invalid(String),
    /// An ordinary identifier.
    NotABlade,
}

const BASIS_HINT: &str =
    "the basis is e1 e2 e3 e0 einf (or e1 e2 e3 e4 e5), joined in one name such as e12, e0inf or e123";

/// Classifies an identifier: `e` + indices + optional `inf` is a blade name (valid or not).
pub fn lookup(name: &str) -> Lookup {
    let Some(rest) = name.strip_prefix('e') else {
        return Lookup::NotABlade;
    };
    let (digits, infinity) = match rest.strip_suffix("inf") {
        Some(digits) => (digits, true),
        None => (rest, false),
    };
    if (digits.is_empty() && !infinity) || !digits.chars().all(|c| c.is_ascii_digit()) {
        return Lookup::NotABlade;
    }
    let mut factors = Vec::new();
    for c in digits.chars() {
        let factor = match c {
            '0' => BasisVector::Origin,
            '1' | '2' | '3' => BasisVector::Euclidean(c as u8 - b'1'),
            '4' => BasisVector::E4,
            '5' => BasisVector::E5,
            _ => {
                return Lookup::Invalid(format!("`{name}` is not a blade: there is no basis vector e{c}; {BASIS_HINT}"))
            }
        };
        if factors.contains(&factor) {
            return Lookup::Invalid(format!(
                "`{name}` repeats the basis vector e{c}; a blade name lists each basis vector once"
            ));
        }
        factors.push(factor);
    }
    if infinity {
        factors.push(BasisVector::Infinity);
    }
    let null = factors.iter().any(|f| matches!(f, BasisVector::Origin | BasisVector::Infinity));
    let orthonormal = factors.iter().any(|f| matches!(f, BasisVector::E4 | BasisVector::E5));
    if null && orthonormal {
        return Lookup::Invalid(format!(
            "`{name}` mixes the null basis (e0, einf) with e4/e5; write the blade in one of the two bases"
        ));
    }
    Lookup::Blade(BladeName { factors })
}

impl BladeName {
    /// The blade's value: the outer product of its factors in the order written.
    pub fn value(&self) -> Multivector {
        outer_of(&self.factors)
    }

    /// The canonical null blade and the sign of the written order relative to it, or
    /// `None` for names using `e4`/`e5`.
    pub fn null_blade(&self) -> Option<(NullBlade, i32)> {
        let mut order: Vec<u8> = self.factors.iter().map(|f| f.null_order()).collect::<Option<_>>()?;
        let mut swaps = 0;
        for i in 0..order.len() {
            for j in 0..order.len() - 1 - i {
                if order[j] > order[j + 1] {
                    order.swap(j, j + 1);
                    swaps += 1;
                }
            }
        }
        let blade = NullBlade {
            origin: order.contains(&0),
            euclidean: order.iter().filter(|&&o| (1..=3).contains(&o)).fold(0, |bits, &o| bits | 1 << (o - 1)),
            infinity: order.contains(&4),
        };
        Some((blade, if swaps % 2 == 0 { 1 } else { -1 }))
    }
}

/// The null-basis coefficients of an orthonormal-basis multivector (zeros omitted).
///
/// For a Euclidean blade `E` with `s = (−1)^{|E|}` and coefficients `a E + b E∧e4 + c E∧e5 +
/// d E∧e4∧e5`: `[E] = a`, `[e0∧E] = s(c − b)`, `[E∧einf] = ½(b + c)`, `[e0∧E∧einf] = −s·d`.
pub fn to_null_basis(mv: &Multivector) -> BTreeMap<NullBlade, Polynomial> {
    let mut out = BTreeMap::new();
    let half = Rational::new(1, 2);
    for euclidean in 0u8..8 {
        let coefficient = |extra: Mask| mv.coefficient(euclidean | extra);
        let (a, b, c, d) = (coefficient(0), coefficient(E4), coefficient(E5), coefficient(E4 | E5));
        let sign = if euclidean.count_ones() % 2 == 0 { Rational::ONE } else { Rational::ONE.neg() };
        let blade = |origin, infinity| NullBlade { origin, euclidean, infinity };
        for (key, value) in [
            (blade(false, false), a),
            (blade(true, false), c.sub(&b).scale(sign)),
            (blade(false, true), b.add(&c).scale(half)),
            (blade(true, true), d.scale(sign.neg())),
        ] {
            if !value.is_zero() {
                out.insert(key, value);
            }
        }
    }
    out
}

/// The orthonormal-basis multivector with the given null-basis coefficients.
pub fn from_null_basis(coefficients: impl IntoIterator<Item = (NullBlade, Polynomial)>) -> Multivector {
    let atoms = Atoms::default();
    coefficients
        .into_iter()
        .fold(Multivector::zero(), |acc, (blade, value)| acc.add(&blade.value().scale(&value, &atoms)))
}

/// The conformal point `up(x) = x + ½|x|² einf + e0` of Euclidean coordinates.
pub fn up(coordinates: &[Polynomial], atoms: &Atoms) -> Multivector {
    let square = coordinates.iter().fold(Polynomial::zero(), |acc, c| acc.add(&c.mul(c, atoms)));
    let mut null = vec![
        (NullBlade::ORIGIN, Polynomial::constant(Rational::ONE)),
        (NullBlade::INFINITY, square.scale(Rational::new(1, 2))),
    ];
    for (i, c) in coordinates.iter().enumerate() {
        null.push((NullBlade { euclidean: 1 << i, ..NullBlade::SCALAR }, c.clone()));
    }
    from_null_basis(null)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(name: &str) -> BladeName {
        match lookup(name) {
            Lookup::Blade(b) => b,
            _ => panic!("{name} should be a blade"),
        }
    }

    #[test]
    fn null_basis_round_trips() {
        for blade in NullBlade::all() {
            let back = to_null_basis(&blade.value());
            assert_eq!(back.len(), 1, "{}", blade.name());
            assert_eq!(back.get(&blade), Some(&Polynomial::constant(Rational::ONE)), "{}", blade.name());
        }
        assert_eq!(NullBlade::all().count(), 32);
    }

    #[test]
    fn names_parse_to_their_canonical_blade() {
        for blade in NullBlade::all().skip(1) {
            assert_eq!(parse(&blade.name()).null_blade(), Some((blade, 1)));
        }
        let (e13, sign) = parse("e31").null_blade().unwrap();
        assert_eq!((e13.name(), sign), ("e13".to_string(), -1));
        assert!(parse("e45").null_blade().is_none());
        assert_eq!(parse("e0inf").value(), parse("e45").value().neg());
    }

    #[test]
    fn malformed_names_are_explained() {
        for name in ["e6", "e11", "e04", "e5inf"] {
            assert!(matches!(lookup(name), Lookup::Invalid(_)), "{name}");
        }
        for name in ["e", "elbow", "e_1", "x"] {
            assert!(matches!(lookup(name), Lookup::NotABlade), "{name}");
        }
    }
}

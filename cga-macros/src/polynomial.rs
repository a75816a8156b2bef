//! Symbolic coefficients: Laurent polynomials over atoms with exact rational coefficients,
//! and the rewrite facts that keep them small.
//!
//! Every coefficient of a symbolic multivector is a [`Polynomial`]. Its variables are
//! [`Atom`]s: a Rust input (`x`, `s.e1`) or an opaque function of an earlier polynomial
//! (`sqrt(P)`, `sin(P)`, a named cut of a large `P`). Atoms carry the facts the design notes
//! call for (`√P·√P = P`, `sign² = 1`, `sin² = 1 − cos²`, `|P|² = P²`), applied every time a
//! product creates a square, so cancellations across the whole block are found exactly.

use std::collections::btree_map::Entry;
use std::collections::{BTreeMap, HashMap};

use crate::functions::ScalarFunction;
use crate::rational::{gcd, Rational};

/// Index of an atom in [`Atoms`]. Atoms are numbered in creation order, and an atom's
/// definition only refers to smaller ids, so ascending id order is a valid evaluation order.
pub type AtomId = u32;

/// How a Rust input value is read inside the generated function.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Access {
    /// The parameter itself (a scalar).
    Whole,
    /// A struct field, `param.field`.
    Field(&'static str),
    /// An element of the dense multivector, `param.coefficients[i]`.
    Index(u8),
}

/// A variable of the polynomials.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Atom {
    /// A scalar read from the `param`-th Rust input.
    Input { param: usize, access: Access },
    /// A scalar function of the generated code (`crate::functions`), of its arguments.
    Call(ScalarFunction, Vec<Polynomial>),
    /// A named temporary standing for a polynomial too large, or too often divided by, to
    /// inline (the design's "cut the expression graph").
    Cut(Polynomial),
}

impl Atom {
    /// `function(argument)`.
    pub fn call(function: ScalarFunction, argument: Polynomial) -> Atom {
        Atom::Call(function, vec![argument])
    }
}

/// A product of atom powers; exponents are non-zero and atoms sorted ascending.
pub type Monomial = Vec<(AtomId, i32)>;

/// A Laurent polynomial with exact rational coefficients; absent terms are zero.
#[derive(Clone, PartialEq, Eq, Hash, Default, Debug)]
pub struct Polynomial {
    terms: BTreeMap<Monomial, Rational>,
}

impl Polynomial {
    pub fn zero() -> Polynomial {
        Polynomial::default()
    }

    pub fn constant(value: Rational) -> Polynomial {
        Polynomial::term(Vec::new(), value)
    }

    pub fn atom(id: AtomId) -> Polynomial {
        Polynomial::term(vec![(id, 1)], Rational::ONE)
    }

    pub fn term(monomial: Monomial, coefficient: Rational) -> Polynomial {
        let mut terms = BTreeMap::new();
        if !coefficient.is_zero() {
            terms.insert(monomial, coefficient);
        }
        Polynomial { terms }
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    pub fn len(&self) -> usize {
        self.terms.len()
    }

    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, Rational)> {
        self.terms.iter().map(|(m, &c)| (m, c))
    }

    /// The value if the polynomial is a constant (zero included).
    pub fn as_constant(&self) -> Option<Rational> {
        match self.terms.len() {
            0 => Some(Rational::ZERO),
            1 => self.terms.get(&Vec::new()).copied(),
            _ => None,
        }
    }

    /// The only term, when there is exactly one.
    pub fn as_single_term(&self) -> Option<(&Monomial, Rational)> {
        if self.terms.len() == 1 {
            self.terms().next()
        } else {
            None
        }
    }

    /// Every atom the polynomial mentions.
    pub fn atoms_in(&self) -> impl Iterator<Item = AtomId> + '_ {
        self.terms.keys().flat_map(|m| m.iter().map(|&(a, _)| a))
    }

    pub fn has_overflow(&self) -> bool {
        self.terms.values().any(|c| c.is_overflow())
    }

    fn add_term(&mut self, monomial: Monomial, coefficient: Rational) {
        match self.terms.entry(monomial) {
            Entry::Vacant(slot) => {
                if !coefficient.is_zero() {
                    slot.insert(coefficient);
                }
            }
            Entry::Occupied(mut slot) => {
                let sum = slot.get().add(coefficient);
                if sum.is_zero() {
                    slot.remove();
                } else {
                    *slot.get_mut() = sum;
                }
            }
        }
    }

    pub fn add(&self, other: &Polynomial) -> Polynomial {
        let mut sum = self.clone();
        for (m, c) in other.terms() {
            sum.add_term(m.clone(), c);
        }
        sum
    }

    pub fn neg(&self) -> Polynomial {
        self.scale(Rational::ONE.neg())
    }

    pub fn sub(&self, other: &Polynomial) -> Polynomial {
        self.add(&other.neg())
    }

    pub fn scale(&self, factor: Rational) -> Polynomial {
        if factor.is_zero() {
            return Polynomial::zero();
        }
        Polynomial { terms: self.terms.iter().map(|(m, &c)| (m.clone(), c.mul(factor))).collect() }
    }

    /// The product, with every square an atom's facts know rewritten.
    pub fn mul(&self, other: &Polynomial, atoms: &Atoms) -> Polynomial {
        let mut product = Polynomial::zero();
        for (a, ca) in self.terms() {
            for (b, cb) in other.terms() {
                let monomial = multiply_monomials(a, b);
                for (m, c) in atoms.reduce(monomial, ca.mul(cb)).terms {
                    product.add_term(m, c);
                }
            }
        }
        product
    }

    /// `2·self` when `self` is a half angle: some coefficient is not an integer, but all
    /// of `2·self`'s are (`x/2`, `(a + b)/2`).
    pub fn half_angle_double(&self) -> Option<Polynomial> {
        let double = self.scale(Rational::integer(2));
        let integer = |p: &Polynomial| p.terms().all(|(_, c)| c.is_integer());
        (!integer(self) && integer(&double)).then_some(double)
    }

    /// Where `self` holds `r·q·definition` as a sum of its terms (`q` a monomial, `r` a
    /// rational), the same value with that sum replaced by `r·q·name`: a multiple of a named
    /// sum written out is read back as the name (`L1²|n|² + …` with `|n|²` named). Exact
    /// monomial arithmetic, no rewrite facts. `None` where no multiple of it is there.
    pub fn refolded(&self, name: AtomId, definition: &Polynomial) -> Option<Polynomial> {
        self.replaced(definition, &Polynomial::atom(name))
    }

    /// Where `self` holds `r·q·pattern` as a sum of its terms (`q` a monomial, `r` a
    /// rational), the same value with that sum replaced by `r·q·replacement` (for a pattern
    /// and replacement known to be equal: [`Self::refolded`], and a norm found shorter).
    /// Exact monomial arithmetic, no rewrite facts. `None` where no multiple is there.
    pub fn replaced(&self, pattern: &Polynomial, replacement: &Polynomial) -> Option<Polynomial> {
        let (first, first_coefficient) = pattern.terms().next()?;
        if pattern.len() < 2 || self.len() < pattern.len() {
            return None;
        }
        let inverse_first: Monomial = first.iter().map(|&(a, e)| (a, -e)).collect();
        for (monomial, coefficient) in self.terms() {
            let quotient = multiply_monomials(monomial, &inverse_first);
            // A reciprocal the quotient needs must be one the term already has (no new division).
            let reciprocals_exist =
                quotient.iter().filter(|&&(_, e)| e < 0).all(|&(a, e)| monomial.iter().any(|&(b, f)| a == b && f <= e));
            if !reciprocals_exist {
                continue;
            }
            let ratio = coefficient.mul(first_coefficient.recip()?);
            let matches =
                pattern.terms().all(|(m, c)| self.terms.get(&multiply_monomials(&quotient, m)) == Some(&ratio.mul(c)));
            if matches {
                let mut folded = self.clone();
                for (m, c) in pattern.terms() {
                    folded.add_term(multiply_monomials(&quotient, m), ratio.mul(c).neg());
                }
                for (m, c) in replacement.terms() {
                    folded.add_term(multiply_monomials(&quotient, m), ratio.mul(c));
                }
                return Some(folded);
            }
        }
        None
    }

    /// The rational every coefficient is an integer multiple of, as large as possible (the
    /// gcd of the numerators over the lcm of the denominators), with the first term's sign:
    /// `½a − b` has content ½. `None` for 0 or an overflow.
    pub fn content(&self) -> Option<Rational> {
        let (mut numerators, mut denominators) = (0i128, 1i128);
        for (_, c) in self.terms() {
            let (num, den) = c.parts()?;
            numerators = gcd(numerators, num.abs());
            denominators = denominators.checked_mul(den / gcd(denominators, den))?;
        }
        let (_, first) = self.terms().next()?;
        let content = Rational::new(numerators, denominators);
        Some(if first.is_negative() { content.neg() } else { content })
    }

    /// `(m, q)` with `self = m · q`, `m` the monomial every term shares (each atom to the
    /// power all its terms have it to, reciprocals included) and `q` the rest.
    pub fn split_common_monomial(&self) -> (Monomial, Polynomial) {
        let mut terms = self.terms.keys();
        let Some(first) = terms.next() else {
            return (Vec::new(), self.clone());
        };
        let mut common: Monomial = first.clone();
        for monomial in terms {
            common.retain_mut(|(atom, exponent)| match monomial.iter().find(|(a, _)| a == atom) {
                // The power shared by both: the smaller in magnitude, where the signs agree.
                Some(&(_, e)) if e.signum() == exponent.signum() => {
                    *exponent = if e.abs() < exponent.abs() { e } else { *exponent };
                    true
                }
                _ => false,
            });
        }
        if common.is_empty() {
            return (common, self.clone());
        }
        let inverse: Monomial = common.iter().map(|&(a, e)| (a, -e)).collect();
        let rest =
            Polynomial { terms: self.terms.iter().map(|(m, &c)| (multiply_monomials(m, &inverse), c)).collect() };
        (common, rest)
    }

    /// `1 / self` when that is again a polynomial (a single term); `None` otherwise.
    pub fn single_term_recip(&self) -> Option<Polynomial> {
        let (monomial, coefficient) = self.as_single_term()?;
        let inverse: Monomial = monomial.iter().map(|&(a, e)| (a, -e)).collect();
        Some(Polynomial::term(inverse, coefficient.recip()?))
    }

    /// True when the polynomial is `≥ 0` for every input: each term has a positive
    /// coefficient and only even powers of atoms that are not known to be non-negative.
    pub fn is_nonnegative(&self, atoms: &Atoms) -> bool {
        self.terms().all(|(m, c)| !c.is_negative() && m.iter().all(|&(a, e)| e % 2 == 0 || atoms.is_nonnegative(a)))
    }
}

/// The lexicographic monomial order on exponent vectors (the smallest atom id decides; an
/// absent atom has exponent 0). It is total and compatible with products, as division needs.
fn compare_monomials(a: &Monomial, b: &Monomial) -> std::cmp::Ordering {
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        // The smaller atom of the two heads, with both exponents (0 where absent).
        let (ea, eb) = match (a.get(i), b.get(j)) {
            (Some(&(x, ex)), Some(&(y, ey))) if x == y => {
                i += 1;
                j += 1;
                (ex, ey)
            }
            (Some(&(x, ex)), Some(&(y, _))) if x < y => {
                i += 1;
                (ex, 0)
            }
            (Some(&(_, ex)), None) => {
                i += 1;
                (ex, 0)
            }
            (_, Some(&(_, ey))) => {
                j += 1;
                (0, ey)
            }
            (None, None) => unreachable!("the loop condition"),
        };
        if ea != eb {
            return ea.cmp(&eb);
        }
    }
    std::cmp::Ordering::Equal
}

/// `m / d` when `d` divides `m` without changing the sign of any exponent of `d`'s atoms (so
/// division by a polynomial in them works as in a polynomial ring, and ends).
fn divide_monomial(m: &Monomial, d: &Monomial) -> Option<Monomial> {
    for &(atom, e) in d {
        let have = m.iter().find(|&&(a, _)| a == atom).map_or(0, |&(_, x)| x);
        if (e > 0 && have < e) || (e < 0 && have > e) {
            return None;
        }
    }
    let inverse: Monomial = d.iter().map(|&(a, e)| (a, -e)).collect();
    Some(multiply_monomials(m, &inverse))
}

impl Polynomial {
    /// The largest monomial in [`compare_monomials`]' order and its coefficient.
    fn leading_term(&self) -> Option<(&Monomial, Rational)> {
        self.terms().max_by(|a, b| compare_monomials(a.0, b.0))
    }

    /// `(quotient, remainder)` with `self = quotient · divisor + remainder` (multivariate
    /// division with one divisor; exact when the divisor divides `self`). `None` when it
    /// takes more than `steps` steps (Laurent monomials need not end) or overflows.
    pub fn divide_by(&self, divisor: &Polynomial, steps: usize) -> Option<(Polynomial, Polynomial)> {
        let (lead, lead_coefficient) = divisor.leading_term()?;
        let lead_inverse = lead_coefficient.recip()?;
        let (mut work, mut quotient, mut remainder) = (self.clone(), Polynomial::zero(), Polynomial::zero());
        for _ in 0..steps {
            let Some((m, c)) = work.leading_term().map(|(m, c)| (m.clone(), c)) else {
                return (!quotient.has_overflow() && !remainder.has_overflow()).then_some((quotient, remainder));
            };
            match divide_monomial(&m, lead) {
                Some(q) => {
                    let factor = c.mul(lead_inverse);
                    for (dm, dc) in divisor.terms() {
                        work.add_term(multiply_monomials(&q, dm), dc.mul(factor).neg());
                    }
                    quotient.add_term(q, factor);
                }
                None => {
                    work.terms.remove(&m);
                    remainder.add_term(m, c);
                }
            }
        }
        None
    }

    /// Cancels named divisors: where a temporary `t = Cut(P)` occurs as `t⁻ᵏ · Q` and `P`
    /// divides `Q` (or leaves a remainder with fewer terms), `t⁻ᵏ · Q` becomes
    /// `t¹⁻ᵏ · Q/P + t⁻ᵏ · R`. This is the reduction with the definitions Maple's
    /// simplification used: `x / |x|²` times a sum that is `|x|²` in expanded form cancels.
    pub fn cancel_named_divisors(&self, atoms: &Atoms) -> Polynomial {
        let mut p = self.clone();
        'search: loop {
            let divisors: std::collections::BTreeSet<(AtomId, i32)> =
                p.terms().flat_map(|(m, _)| m.iter().copied().filter(|&(_, e)| e < 0)).collect();
            for (atom, exponent) in divisors {
                let Some(Atom::Cut(definition)) = atoms.definitions.get(atom as usize) else {
                    continue;
                };
                if definition.len() < 2 {
                    continue;
                }
                // The terms with exactly t^exponent, as a polynomial free of t.
                let (mut group, mut rest) = (Polynomial::zero(), Polynomial::zero());
                for (m, c) in p.terms() {
                    if m.contains(&(atom, exponent)) {
                        group.add_term(m.iter().copied().filter(|&(a, _)| a != atom).collect(), c);
                    } else {
                        rest.add_term(m.clone(), c);
                    }
                }
                let Some((quotient, remainder)) = group.divide_by(definition, 4 * group.len() + 16) else {
                    continue;
                };
                if quotient.is_zero() || quotient.len() + remainder.len() >= group.len() {
                    continue;
                }
                let times_power = |q: &Polynomial, e: i32| {
                    let power = if e == 0 { Vec::new() } else { vec![(atom, e)] };
                    q.mul(&Polynomial::term(power, Rational::ONE), atoms)
                };
                // Fewer terms each time, so this ends.
                p = rest.add(&times_power(&quotient, exponent + 1)).add(&times_power(&remainder, exponent));
                continue 'search;
            }
            return p;
        }
    }
}

fn multiply_monomials(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        if j == b.len() || (i < a.len() && a[i].0 < b[j].0) {
            out.push(a[i]);
            i += 1;
        } else if i == a.len() || b[j].0 < a[i].0 {
            out.push(b[j]);
            j += 1;
        } else {
            let e = a[i].1 + b[j].1;
            if e != 0 {
                out.push((a[i].0, e));
            }
            i += 1;
            j += 1;
        }
    }
    out
}

/// The atom table: interned definitions and the square facts of each atom.
#[derive(Clone, Default)]
pub struct Atoms {
    definitions: Vec<Atom>,
    index: HashMap<Atom, AtomId>,
    /// `atom² = square[atom]`, where known.
    square: Vec<Option<Polynomial>>,
    /// `a · bᵏ = value` for two different atoms and `k` ±1: products (`sin(x/2) cos(x/2) =
    /// sin(x)/2`) and quotients (`x / |c·x| = signum(c·x) / c`).
    pairs: Vec<(AtomId, AtomId, i32, Polynomial)>,
}

impl Atoms {
    /// How many atoms there are (ids `0..len`).
    pub fn len(&self) -> usize {
        self.definitions.len()
    }

    pub fn definition(&self, id: AtomId) -> &Atom {
        &self.definitions[id as usize]
    }

    /// The id of `atom`, creating it (and its facts) on first use.
    pub fn intern(&mut self, atom: Atom) -> AtomId {
        if let Some(&id) = self.index.get(&atom) {
            return id;
        }
        // Half angles (a rotor's) are reduced to the whole angle: cos²(x/2) = (1 + cos x)/2,
        // sin²(x/2) = (1 − cos x)/2, sin(x/2) cos(x/2) = sin(x)/2. A sandwich then costs
        // sin x and cos x instead of products of half-angle ones.
        let half = Rational::new(1, 2);
        let one = Polynomial::constant(Rational::ONE);
        let mut product = None;
        let mut quotient = None;
        let square = match &atom {
            Atom::Call(ScalarFunction::Sqrt, p) => Some(p[0].clone()),
            Atom::Call(ScalarFunction::Abs, p) => {
                // x / |c·x| = signum(c·x) / c for an atom x: a sign instead of a division
                // (and defined at x = 0, where the quotient is 0/0).
                if let Some(([(x, 1)], c)) = p[0].as_single_term().map(|(m, c)| (m.as_slice(), c)) {
                    let (x, signum) = (*x, self.intern(Atom::call(ScalarFunction::Signum, p[0].clone())));
                    quotient = c.recip().map(|inverse| (x, Polynomial::atom(signum).scale(inverse)));
                }
                Some(p[0].mul(&p[0], self))
            }
            Atom::Call(ScalarFunction::Signum, _) => Some(one),
            Atom::Call(ScalarFunction::Sin, p) => match p[0].half_angle_double() {
                Some(double) => {
                    let cos = self.intern(Atom::call(ScalarFunction::Cos, p[0].clone()));
                    let sin_double = Polynomial::atom(self.intern(Atom::call(ScalarFunction::Sin, double.clone())));
                    product = Some((cos, sin_double.scale(half)));
                    let cos_double = Polynomial::atom(self.intern(Atom::call(ScalarFunction::Cos, double)));
                    Some(one.sub(&cos_double).scale(half))
                }
                None => {
                    let cos = Polynomial::atom(self.intern(Atom::call(ScalarFunction::Cos, p[0].clone())));
                    Some(one.sub(&cos.mul(&cos, self)))
                }
            },
            Atom::Call(ScalarFunction::Cos, p) => p[0].half_angle_double().map(|double| {
                let cos_double = Polynomial::atom(self.intern(Atom::call(ScalarFunction::Cos, double)));
                one.add(&cos_double).scale(half)
            }),
            Atom::Input { .. }
            | Atom::Call(
                ScalarFunction::Max
                | ScalarFunction::Min
                | ScalarFunction::Select
                | ScalarFunction::Atan2
                | ScalarFunction::Exp
                | ScalarFunction::Epsilon,
                _,
            )
            | Atom::Cut(_) => None,
        };
        let id = self.definitions.len() as AtomId;
        self.definitions.push(atom.clone());
        self.index.insert(atom, id);
        self.square.push(square);
        if let Some((other, value)) = product {
            self.pairs.push((other, id, 1, value));
        }
        if let Some((numerator, value)) = quotient {
            self.pairs.push((numerator, id, -1, value));
        }
        id
    }

    /// The id of `atom` if it has been interned.
    pub fn find(&self, atom: &Atom) -> Option<AtomId> {
        self.index.get(atom).copied()
    }

    /// `atom²`'s value where a fact gives one.
    pub fn square_fact(&self, id: AtomId) -> Option<&Polynomial> {
        self.square.get(id as usize).and_then(Option::as_ref)
    }

    /// Whether `id` has a square fact.
    pub fn has_square_fact(&self, id: AtomId) -> bool {
        self.square_fact(id).is_some()
    }

    /// Declares `atom² = value` for products formed from now on. `value` must not mention
    /// `atom` or any atom with a square fact (so rewriting ends).
    pub fn assume_square(&mut self, atom: AtomId, value: Polynomial) {
        if let Some(slot) = self.square.get_mut(atom as usize) {
            *slot = Some(value);
        }
    }

    fn is_nonnegative(&self, id: AtomId) -> bool {
        match self.definition(id) {
            Atom::Call(ScalarFunction::Sqrt | ScalarFunction::Abs, _) => true,
            Atom::Call(ScalarFunction::Max, p) => p[0].is_nonnegative(self) || p[1].is_nonnegative(self),
            Atom::Call(ScalarFunction::Min, p) => p[0].is_nonnegative(self) && p[1].is_nonnegative(self),
            Atom::Call(ScalarFunction::Select, p) => p[1].is_nonnegative(self) && p[2].is_nonnegative(self),
            _ => false,
        }
    }

    /// Rewrites `coefficient · monomial` with the atoms' square facts until none applies.
    /// Positive squares always reduce; a negative square `a⁻²` reduces when `a²` is a single
    /// term (so its inverse is again a monomial). Facts only mention earlier atoms, so this ends.
    fn reduce(&self, monomial: Monomial, coefficient: Rational) -> Polynomial {
        for (position, &(atom, exponent)) in monomial.iter().enumerate() {
            // Atoms of another table (constants-only tables in basis changes) have no facts.
            let Some(Some(square)) = self.square.get(atom as usize) else {
                continue;
            };
            let (factor, step) = if exponent >= 2 {
                (square.clone(), 2)
            } else if exponent <= -2 {
                match square.single_term_recip() {
                    Some(inverse) => (inverse, -2),
                    None => continue,
                }
            } else {
                continue;
            };
            let mut rest = monomial.clone();
            rest[position].1 -= step;
            if rest[position].1 == 0 {
                rest.remove(position);
            }
            let rest = self.reduce(rest, coefficient);
            return rest.mul(&factor, self);
        }
        for (a, b, k, value) in &self.pairs {
            let first = monomial.iter().position(|&(x, e)| x == *a && e >= 1);
            let second = monomial.iter().position(|&(x, e)| x == *b && e * k >= 1);
            let (Some(i), Some(j)) = (first, second) else {
                continue;
            };
            let mut rest = monomial.clone();
            rest[i].1 -= 1;
            rest[j].1 -= k;
            rest.retain(|&(_, e)| e != 0);
            return self.reduce(rest, coefficient).mul(value, self);
        }
        Polynomial::term(monomial, coefficient)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_multiple_of_a_named_sum_is_read_back_as_the_name() {
        let (a, b, l, x, name) = (0, 1, 2, 3, 4);
        let term = |m: Monomial, c: i128| Polynomial::term(m, Rational::integer(c));
        // D = a² + b²; P = 3 l² a² + 3 l² b² + x.
        let definition = term(vec![(a, 2)], 1).add(&term(vec![(b, 2)], 1));
        let p = term(vec![(a, 2), (l, 2)], 3).add(&term(vec![(b, 2), (l, 2)], 3)).add(&term(vec![(x, 1)], 1));
        let expected = term(vec![(l, 2), (name, 1)], 3).add(&term(vec![(x, 1)], 1));
        assert_eq!(p.refolded(name, &definition), Some(expected));
        // Not a multiple: the coefficients' ratio differs.
        let q = term(vec![(a, 2)], 3).add(&term(vec![(b, 2)], 2));
        assert_eq!(q.refolded(name, &definition), None);
        // A multiple only through a reciprocal the term does not have: no new division.
        let r = term(vec![(a, 1)], 1).add(&term(vec![(a, -1), (b, 2)], 1));
        assert_eq!(r.refolded(name, &definition), None);
    }

    #[test]
    fn the_monomial_all_terms_share_splits_off() {
        let (a, b, l, r) = (0, 1, 2, 3);
        let term = |m: Monomial, c: i128| Polynomial::term(m, Rational::integer(c));
        // 2 l² r⁻¹ a + 6 l³ r⁻¹ b = (l² r⁻¹) (2a + 6 l b).
        let p = term(vec![(a, 1), (l, 2), (r, -1)], 2).add(&term(vec![(b, 1), (l, 3), (r, -1)], 6));
        let rest = term(vec![(a, 1)], 2).add(&term(vec![(b, 1), (l, 1)], 6));
        assert_eq!(p.split_common_monomial(), (vec![(l, 2), (r, -1)], rest));
        // Powers of different signs share nothing; a sum without a common factor is itself.
        let q = term(vec![(a, 1), (l, 1)], 1).add(&term(vec![(b, 1), (l, -1)], 1));
        assert_eq!(q.split_common_monomial(), (Vec::new(), q.clone()));
    }

    #[test]
    fn half_angles_reduce_to_the_whole_angle_and_only_they() {
        let mut atoms = Atoms::default();
        let x = Polynomial::atom(atoms.intern(Atom::Input { param: 0, access: Access::Whole }));
        let y = Polynomial::atom(atoms.intern(Atom::Input { param: 1, access: Access::Whole }));
        let half = x.add(&y).scale(Rational::new(1, 2));
        assert_eq!(half.half_angle_double(), Some(x.add(&y)));
        assert_eq!(x.half_angle_double(), None);
        assert_eq!(x.scale(Rational::new(1, 3)).half_angle_double(), None);
        let sin = Polynomial::atom(atoms.intern(Atom::call(ScalarFunction::Sin, half.clone())));
        let cos = Polynomial::atom(atoms.intern(Atom::call(ScalarFunction::Cos, half)));
        let whole = |atoms: &mut Atoms, atom| Polynomial::atom(atoms.intern(atom));
        let (sin_whole, cos_whole) = (
            whole(&mut atoms, Atom::call(ScalarFunction::Sin, x.add(&y))),
            whole(&mut atoms, Atom::call(ScalarFunction::Cos, x.add(&y))),
        );
        assert_eq!(sin.mul(&cos, &atoms), sin_whole.scale(Rational::new(1, 2)));
        assert_eq!(cos.mul(&cos, &atoms).sub(&sin.mul(&sin, &atoms)), cos_whole);
        assert_eq!(cos.mul(&cos, &atoms).add(&sin.mul(&sin, &atoms)), Polynomial::constant(Rational::ONE));
    }

    #[test]
    fn square_facts_cancel_across_products() {
        let mut atoms = Atoms::default();
        let x = atoms.intern(Atom::Input { param: 0, access: Access::Whole });
        let x = Polynomial::atom(x);
        let root = Polynomial::atom(atoms.intern(Atom::call(ScalarFunction::Sqrt, x.clone())));
        assert_eq!(root.mul(&root, &atoms), x);
        let sin = Polynomial::atom(atoms.intern(Atom::call(ScalarFunction::Sin, x.clone())));
        let cos = Polynomial::atom(atoms.intern(Atom::call(ScalarFunction::Cos, x.clone())));
        let one = sin.mul(&sin, &atoms).add(&cos.mul(&cos, &atoms));
        assert_eq!(one, Polynomial::constant(Rational::ONE));
        let inverse_root = root.single_term_recip().unwrap();
        let inverse_square = inverse_root.mul(&inverse_root, &atoms);
        assert_eq!(inverse_square, x.single_term_recip().unwrap());
    }
}

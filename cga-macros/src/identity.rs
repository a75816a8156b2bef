//! Identity testing by evaluation (Schwartz–Zippel): whether a coefficient is zero once the
//! named temporaries (`Atom::Cut`) stand for their definitions again.
//!
//! Naming a value (a `cut`, or a `let`'s automatic naming) keeps the expansion small but hides
//! identities between the name and what it names: with `p = up(x, y, z)` named, `p << p` is
//! `x² + y² + z² − 2t` for the temporary `t = ½(x² + y² + z²)`, exactly 0 only through `t`'s
//! definition. Expanding the definitions back is what the names avoid, so the test evaluates
//! instead: each Rust input gets a pseudo-random value in the field of the prime
//! `q = 2⁶¹ − 1`, each temporary its definition's value, a square root (`sqrt`, or an input
//! declared of a given length by `unit`) a root of its radicand's value in the field, of
//! either sign (points where a radicand is not a square are skipped), a sine and cosine a
//! point of the unit circle (a whole angle's from its half, where both occur), and every
//! other atom (`abs`, `signum`, `max`, `select`, …) a value of its own, free. A coefficient
//! that vanishes at [`POINTS`] such points, at each for every combination of the signs of the
//! `k ≤ MAX_ROOTS` square roots it meets (`2^k` evaluations), is taken as 0.
//!
//! Soundness: the free atoms make this conservative — a polynomial that is 0 in them as free
//! variables is 0 for whatever values they take. The roots and angles satisfy the facts the
//! expansion uses (`√a · √a = a`, `z² = r² − x² − y²`, `sin² + cos² = 1`, the half-angle
//! rules) and nothing more, so what is found is an identity of those facts. It must hold for
//! every sign of every root: the real value takes one of them (the positive root), and which
//! one that is in the field is not known, so a coefficient that vanishes for some signs only
//! is not taken as 0.
//!
//! A non-zero coefficient of total degree `D` (as a rational function: its numerator's) is
//! nonzero for at least one combination of signs, and that combination is taken for 0 with
//! probability at most `(D / q)^POINTS` (Schwartz–Zippel, independent points): for `D < 2²⁰`
//! and at most `2^MAX_ROOTS` combinations, below `2¹² · 2⁻¹²⁰ = 2⁻¹⁰⁸` — under the 2⁻⁶⁰ per
//! decision the design asks, whatever the roots' radicands (`√(x²)` beside `x` too).
//! The points come from a fixed seed, so builds are reproducible; they are chosen
//! independently of any block. A coefficient whose evaluation divides by 0 (or overflowed
//! exact arithmetic), or that meets too many points off the variety, is reported as not
//! known to be 0.

use std::collections::HashMap;

use crate::functions::ScalarFunction;
use crate::polynomial::{Atom, AtomId, Atoms, Polynomial};
use crate::rational::Rational;

/// The field's prime, 2⁶¹ − 1.
const PRIME: u64 = (1 << 61) - 1;

/// How many independent points a zero must hold at.
pub const POINTS: usize = 3;

fn reduce(x: u128) -> u64 {
    // x mod 2⁶¹ − 1 without a division: fold the high bits onto the low ones.
    let folded = (x & PRIME as u128) + (x >> 61);
    let folded = (folded & PRIME as u128) + (folded >> 61);
    let value = folded as u64;
    if value >= PRIME {
        value - PRIME
    } else {
        value
    }
}

fn mul(a: u64, b: u64) -> u64 {
    reduce(a as u128 * b as u128)
}

fn add(a: u64, b: u64) -> u64 {
    let s = a + b;
    if s >= PRIME {
        s - PRIME
    } else {
        s
    }
}

fn power(mut base: u64, mut exponent: u64) -> u64 {
    let mut result = 1;
    while exponent > 0 {
        if exponent & 1 == 1 {
            result = mul(result, base);
        }
        base = mul(base, base);
        exponent >>= 1;
    }
    result
}

fn inverse(a: u64) -> Option<u64> {
    (a != 0).then(|| power(a, PRIME - 2))
}

/// An integer of `i128` in the field.
fn integer(n: i128) -> u64 {
    let r = n.rem_euclid(PRIME as i128);
    r as u64
}

/// SplitMix64, for the points' free values.
fn mix(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Why a point gave no value.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Miss {
    /// A division by 0 or an overflowed rational: the coefficient is not known to be 0.
    Unknown,
    /// A square root of a non-residue: this point is not on the facts' variety; try another.
    Retry,
}

/// One evaluation point: the values of the atoms met so far.
struct Point<'a> {
    atoms: &'a Atoms,
    seed: u64,
    values: HashMap<AtomId, Result<u64, Miss>>,
    /// The atoms' reciprocals met so far (each an exponentiation in the field).
    inverses: HashMap<AtomId, Option<u64>>,
    /// The coefficients' denominators' reciprocals met so far (`½` in most terms).
    denominators: HashMap<i128, Option<u64>>,
    angles: HashMap<Polynomial, Result<(u64, u64), Miss>>,
    /// The atoms whose square root was taken, in the order first met (each sign is a choice
    /// the zero must not depend on).
    roots: Vec<AtomId>,
    /// Which of those roots take the other sign than the point's pseudo-random one (bit `i`
    /// for `roots[i]`): [`is_zero`] evaluates every combination.
    flips: u64,
}

impl<'a> Point<'a> {
    /// The `attempt`-th point of the fixed sequence, its roots' signs flipped by `flips`.
    fn new(atoms: &'a Atoms, attempt: u64, flips: u64) -> Point<'a> {
        Point {
            atoms,
            seed: mix(0x5EED_0000 + attempt),
            values: HashMap::new(),
            inverses: HashMap::new(),
            denominators: HashMap::new(),
            angles: HashMap::new(),
            roots: Vec::new(),
            flips,
        }
    }

    fn free(&self, salt: u64) -> u64 {
        mix(self.seed ^ mix(salt)) % PRIME
    }

    /// A square root of `a` in the field (q ≡ 3 mod 4) for the atom `id`, of a pseudo-random
    /// sign, the other one where `flips` says so.
    fn root(&mut self, a: u64, id: AtomId) -> Result<u64, Miss> {
        let r = power(a, (PRIME + 1) / 4);
        if mul(r, r) != a {
            return Err(Miss::Retry);
        }
        let position = self.roots.iter().position(|&root| root == id).unwrap_or_else(|| {
            self.roots.push(id);
            self.roots.len() - 1
        });
        let flipped = position < 64 && self.flips >> position & 1 == 1;
        let negative = (self.free(id as u64 ^ 0xA5A5) & 1 == 1) != flipped;
        Ok(if negative { (PRIME - r) % PRIME } else { r })
    }

    /// `(sin p, cos p)` on the unit circle, the double angle's from its half where both are
    /// atoms (the half-angle facts of `Atoms::intern`).
    fn angle(&mut self, p: &Polynomial) -> Result<(u64, u64), Miss> {
        if let Some(&value) = self.angles.get(p) {
            return value;
        }
        let half = p.scale(Rational::new(1, 2));
        let has_half = [ScalarFunction::Sin, ScalarFunction::Cos]
            .iter()
            .any(|&f| self.atoms.find(&Atom::call(f, half.clone())).is_some());
        let value = if has_half {
            self.angle(&half).map(|(s, c)| (mul(2, mul(s, c)), add(mul(c, c), PRIME - mul(s, s))))
        } else {
            let mut hasher = std::collections::hash_map::DefaultHasher::new();
            std::hash::Hash::hash(p, &mut hasher);
            let t = self.free(std::hash::Hasher::finish(&hasher));
            let t2 = mul(t, t);
            match inverse(add(1, t2)) {
                Some(d) => Ok((mul(mul(2, t), d), mul(add(1, PRIME - t2), d))),
                None => Err(Miss::Retry),
            }
        };
        self.angles.insert(p.clone(), value);
        value
    }

    fn atom(&mut self, id: AtomId) -> Result<u64, Miss> {
        if let Some(&value) = self.values.get(&id) {
            return value;
        }
        let definition = self.atoms.definition(id).clone();
        let value = match &definition {
            Atom::Cut(p) => self.polynomial(p),
            Atom::Call(ScalarFunction::Sqrt, arguments) => {
                let radicand = self.polynomial(&arguments[0]);
                radicand.and_then(|a| self.root(a, id))
            }
            Atom::Call(function @ (ScalarFunction::Sin | ScalarFunction::Cos), arguments) => {
                self.angle(&arguments[0]).map(|(s, c)| if *function == ScalarFunction::Sin { s } else { c })
            }
            // An input declared of a given square (`unit`): a root of it.
            Atom::Input { .. } if self.atoms.square_fact(id).is_some() => {
                let square = self.atoms.square_fact(id).cloned().unwrap_or_default();
                self.polynomial(&square).and_then(|a| self.root(a, id))
            }
            // Other inputs, and functions the field cannot evaluate: free values.
            Atom::Input { .. } | Atom::Call(..) => Ok(self.free(id as u64)),
        };
        self.values.insert(id, value);
        value
    }

    /// A rational in the field (`None` for an overflowed one or a denominator divisible by q),
    /// the denominators' reciprocals kept.
    fn coefficient(&mut self, r: Rational) -> Option<u64> {
        let (num, den) = r.parts()?;
        if den == 1 {
            return Some(integer(num));
        }
        let inverse_den = *self.denominators.entry(den).or_insert_with(|| inverse(integer(den)));
        Some(mul(integer(num), inverse_den?))
    }

    /// `1 / atom` (kept: an inverse is an exponentiation in the field); a zero atom has none.
    fn reciprocal(&mut self, atom: AtomId) -> Result<u64, Miss> {
        if let Some(&value) = self.inverses.get(&atom) {
            return value.ok_or(Miss::Unknown);
        }
        let value = inverse(self.atom(atom)?);
        self.inverses.insert(atom, value);
        value.ok_or(Miss::Unknown)
    }

    fn polynomial(&mut self, p: &Polynomial) -> Result<u64, Miss> {
        let mut sum = 0;
        for (monomial, coefficient) in p.terms() {
            let mut term = self.coefficient(coefficient).ok_or(Miss::Unknown)?;
            for &(atom, exponent) in monomial {
                let base = if exponent < 0 { self.reciprocal(atom)? } else { self.atom(atom)? };
                term = mul(term, power(base, exponent.unsigned_abs() as u64));
            }
            sum = add(sum, term);
        }
        Ok(sum)
    }
}

/// `p` evaluated at successive points of the fixed sequence (those off the facts' variety
/// skipped, at most [`ATTEMPTS`] tried), each with the point (its atoms' values kept for
/// further evaluations); `None` where the evaluation divides by 0 or overflowed.
fn evaluations<'a>(p: &'a Polynomial, atoms: &'a Atoms) -> impl Iterator<Item = Option<(Point<'a>, u64)>> + 'a {
    (0..ATTEMPTS).filter_map(move |attempt| {
        let mut point = Point::new(atoms, attempt, 0);
        match point.polynomial(p) {
            Ok(value) => Some(Some((point, value))),
            Err(Miss::Unknown) => Some(None),
            Err(Miss::Retry) => None,
        }
    })
}

/// Whether `p` mentions a named temporary (only then can it be 0 without being the zero
/// polynomial).
pub fn names_a_temporary(p: &Polynomial, atoms: &Atoms) -> bool {
    p.terms().any(|(monomial, _)| monomial.iter().any(|&(atom, _)| matches!(atoms.definition(atom), Atom::Cut(_))))
}

/// At most this many points are tried (those off the variety are retried).
const ATTEMPTS: u64 = 512;

/// The most square roots a coefficient's zero is tested through: every combination of their
/// signs is evaluated at each point, `2^k` evaluations. A coefficient through more is not
/// known to be 0.
const MAX_ROOTS: usize = 12;

/// Whether `p` is 0 once every named temporary stands for its definition: 0 at [`POINTS`]
/// points, at each for every combination of the signs of the square roots it meets (see
/// the module documentation for what is proved and how surely).
pub fn is_zero(p: &Polynomial, atoms: &Atoms) -> bool {
    if p.is_zero() {
        return true;
    }
    if !names_a_temporary(p, atoms) {
        return false;
    }
    let mut zeros = 0;
    for attempt in 0..ATTEMPTS {
        match zero_for_every_sign(p, atoms, attempt) {
            Some(true) => zeros += 1,
            Some(false) => return false,
            None => continue,
        }
        if zeros >= POINTS {
            return true;
        }
    }
    false
}

/// At the `attempt`-th point: whether `p` is 0 for every combination of its roots' signs
/// (false also where it is not known: a division by 0, more than [`MAX_ROOTS`] roots);
/// `None` where one of them leaves the facts' variety (a root of a non-residue).
fn zero_for_every_sign(p: &Polynomial, atoms: &Atoms, attempt: u64) -> Option<bool> {
    let mut roots = 0;
    let mut flips = 0u64;
    loop {
        let mut point = Point::new(atoms, attempt, flips);
        match point.polynomial(p) {
            Ok(0) => {}
            Ok(_) | Err(Miss::Unknown) => return Some(false),
            Err(Miss::Retry) => return None,
        }
        if flips == 0 {
            roots = point.roots.len();
            if roots > MAX_ROOTS {
                return Some(false);
            }
        }
        flips += 1;
        if flips >> roots != 0 {
            return Some(true);
        }
    }
}

/// The rational `n / d` with `|n|, d < 2³⁰` that `v` is, if there is one (rational
/// reconstruction by the extended Euclidean algorithm: `rᵢ ≡ tᵢ · v` throughout).
fn reconstruct(v: u64) -> Option<Rational> {
    let bound = 1i128 << 30;
    let (mut r0, mut r1) = (PRIME as i128, v as i128);
    let (mut t0, mut t1) = (0i128, 1i128);
    while r1 >= bound {
        let q = r0 / r1;
        (r0, r1) = (r1, r0 - q * r1);
        (t0, t1) = (t1, t0 - q * t1);
    }
    (t1 != 0 && t1.abs() < bound).then(|| Rational::new(r1, t1))
}

/// How many points the candidates of [`simpler_equal`] are screened at before the one
/// that matches is proved with [`is_zero`].
const SCREENING_POINTS: usize = 3;

/// A shorter polynomial equal to `p` (value numbering modulo the algebra): a single term
/// `c · m` with `m` 1, an atom, its square or reciprocal, or a product of two atoms
/// (`|p_e|²` found to be `L1²`), or `c · N` or `c · a · N` for one of the `known` polynomials
/// `N` (the squared norms of earlier values: a rotated plane's is the plane's, the
/// sandwich keeps it) and an atom `a` — with fewer terms than `p`, or with `as_long` as many
/// but no named temporary. Candidates are screened by their ratio to `p` at a few
/// points (a rational the ratio reconstructs to) and the one found is proved by
/// [`is_zero`]`(p − c·m)`, so the guarantee is that test's.
pub fn simpler_equal(p: &Polynomial, atoms: &Atoms, known: &[Polynomial], as_long: bool) -> Option<Polynomial> {
    if p.len() < 2 || !names_a_temporary(p, atoms) {
        return None;
    }
    let points: Option<Vec<(Point, u64)>> = evaluations(p, atoms).take(SCREENING_POINTS).collect();
    let mut points = points?;
    if points.len() < SCREENING_POINTS {
        return None;
    }
    let values: Vec<u64> = points.iter().map(|(_, v)| *v).collect();
    // 0 at the points: every candidate's multiple would be 0, so only 0 itself is tried.
    if values.iter().all(|&v| v == 0) {
        return is_zero(p, atoms).then(Polynomial::zero);
    }
    let count = atoms.len() as AtomId;
    // Every atom's value at the points (None where one is 0 or cannot be evaluated), and its
    // reciprocal: the candidates are screened by field arithmetic on these, not by evaluating
    // each candidate polynomial (a block has thousands of atoms, so millions of pairs).
    let atom_values: Vec<Option<Vec<u64>>> = (0..count)
        .map(|a| points.iter_mut().map(|(point, _)| point.atom(a).ok().filter(|&x| x != 0)).collect())
        .collect();
    let inverses: Vec<Option<Vec<u64>>> = (0..count)
        .map(|a| {
            atom_values[a as usize].as_ref()?;
            points.iter_mut().map(|(point, _)| point.reciprocal(a).ok()).collect()
        })
        .collect();
    // The constant c with target = c · candidate at every point, if there is one, from the
    // candidate's reciprocals (kept: an inverse is an exponentiation).
    let ratio = |target: &[u64], inverse_candidate: &[u64]| -> Option<u64> {
        let mut common = None;
        for (&t, &i) in target.iter().zip(inverse_candidate) {
            let r = mul(t, i);
            if common.is_some_and(|x| x != r) {
                return None;
            }
            common = Some(r);
        }
        common
    };
    let monomial = |m: Vec<(AtomId, i32)>| Polynomial::term(m, Rational::ONE);
    // Candidates in a fixed order: 1; each atom, its square, its reciprocal; products of two;
    // then the known polynomials and their products with an atom. The first proved is taken.
    let try_candidate = |candidate: Polynomial, r: u64| -> Option<Polynomial> {
        if r == 0 {
            return None;
        }
        let equal = candidate.scale(reconstruct(r)?);
        // Simpler: fewer terms, or (with `as_long`) as many without a named temporary (a
        // turned plane's norm as the plane's, which needs neither the turn nor the turned
        // coefficients).
        let simpler = equal.len() < p.len() || (as_long && equal.len() == p.len() && !names_a_temporary(&equal, atoms));
        (simpler && is_zero(&p.sub(&equal), atoms)).then_some(equal)
    };
    let ones = vec![1; values.len()];
    if let Some(found) = ratio(&values, &ones).and_then(|r| try_candidate(Polynomial::constant(Rational::ONE), r)) {
        return Some(found);
    }
    for a in 0..count {
        let (Some(x), Some(inverse_x)) = (&atom_values[a as usize], &inverses[a as usize]) else {
            continue;
        };
        let inverse_square: Vec<u64> = inverse_x.iter().map(|&i| mul(i, i)).collect();
        for (form, candidate) in [(inverse_x, (a, 1)), (&inverse_square, (a, 2)), (x, (a, -1))] {
            if let Some(found) = ratio(&values, form).and_then(|r| try_candidate(monomial(vec![candidate]), r)) {
                return Some(found);
            }
        }
    }
    // Products a·b (a < b): p / a must be a multiple of b, found by b's projective key.
    let key = |v: &[u64]| -> Option<Vec<u64>> {
        let first = inverse(*v.first()?)?;
        Some(v[1..].iter().map(|&x| mul(x, first)).collect())
    };
    let mut by_key: HashMap<Vec<u64>, Vec<AtomId>> = HashMap::new();
    for b in 0..count {
        if let Some(k) = atom_values[b as usize].as_ref().and_then(|v| key(v)) {
            by_key.entry(k).or_default().push(b);
        }
    }
    for a in 0..count {
        let Some(inverse_a) = &inverses[a as usize] else {
            continue;
        };
        let quotient: Vec<u64> = values.iter().zip(inverse_a).map(|(&v, &i)| mul(v, i)).collect();
        let Some(partners) = key(&quotient).and_then(|k| by_key.get(&k)) else {
            continue;
        };
        for &b in partners.iter().filter(|&&b| b > a) {
            let Some(inverse_y) = &inverses[b as usize] else {
                continue;
            };
            if let Some(found) =
                ratio(&quotient, inverse_y).and_then(|r| try_candidate(monomial(vec![(a, 1), (b, 1)]), r))
            {
                return Some(found);
            }
        }
    }
    for n in known.iter().filter(|n| n.len() < p.len() || (as_long && n.len() == p.len())) {
        let evaluated: Option<Vec<u64>> =
            points.iter_mut().map(|(point, _)| point.polynomial(n).ok().filter(|&x| x != 0)).collect();
        let Some(evaluated) = evaluated else {
            continue;
        };
        let inverse_evaluated: Vec<u64> = evaluated.iter().map(|&e| inverse(e).unwrap_or(0)).collect();
        if let Some(found) = ratio(&values, &inverse_evaluated).and_then(|r| try_candidate(n.clone(), r)) {
            return Some(found);
        }
        let quotient: Vec<u64> = values.iter().zip(&inverse_evaluated).map(|(&v, &i)| mul(v, i)).collect();
        for a in 0..count {
            let Some(inverse_x) = &inverses[a as usize] else {
                continue;
            };
            if let Some(r) = ratio(&quotient, inverse_x) {
                if let Some(found) = try_candidate(n.mul(&monomial(vec![(a, 1)]), atoms), r) {
                    return Some(found);
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polynomial::Access;

    #[test]
    fn a_temporary_stands_for_its_definition() {
        let mut atoms = Atoms::default();
        let x = Polynomial::atom(atoms.intern(Atom::Input { param: 0, access: Access::Whole }));
        let y = Polynomial::atom(atoms.intern(Atom::Input { param: 1, access: Access::Whole }));
        let square = x.mul(&x, &atoms).add(&y.mul(&y, &atoms));
        let t = Polynomial::atom(atoms.intern(Atom::Cut(square.clone())));
        // t − (x² + y²) is 0; t − x² and t·t − square are not (the latter is t² − t).
        assert!(is_zero(&t.sub(&square), &atoms));
        assert!(!is_zero(&t.sub(&x.mul(&x, &atoms)), &atoms));
        assert!(!is_zero(&t.mul(&t, &atoms).sub(&square), &atoms));
        // Through a reciprocal: t · (1 / t) − 1.
        let inverse_t = Polynomial::term(vec![(atoms.intern(Atom::Cut(square.clone())), -1)], Rational::ONE);
        assert!(is_zero(&t.mul(&inverse_t, &atoms).sub(&Polynomial::constant(Rational::ONE)), &atoms));
    }

    #[test]
    fn a_zero_must_hold_for_every_sign_of_every_root() {
        let mut atoms = Atoms::default();
        let x = Polynomial::atom(atoms.intern(Atom::Input { param: 0, access: Access::Whole }));
        let x2 = x.mul(&x, &atoms);
        // Ten roots of x² (different atoms: rᵢ = √(i²x²) / i), each x or −x in the field.
        let roots: Vec<Polynomial> = (1..=10)
            .map(|i| {
                let radicand = x2.scale(Rational::integer(i * i));
                Polynomial::atom(atoms.intern(Atom::call(ScalarFunction::Sqrt, radicand))).scale(Rational::new(1, i))
            })
            .collect();
        // Π (rᵢ − x) is 0 unless every root is −x: for all but one of the 1024 combinations of
        // signs (64 points of random signs would take it for 0 with probability 94%). For the
        // reals' positive roots it is (|x| − x)¹⁰, not 0 for x < 0.
        let product = roots.iter().fold(Polynomial::constant(Rational::ONE), |p, r| p.mul(&r.sub(&x), &atoms));
        let named = Polynomial::atom(atoms.intern(Atom::Cut(product)));
        assert!(!is_zero(&named, &atoms));
        // Whereas (r₁ − x)(r₁ + x) is 0 for every sign.
        let difference = roots[0].sub(&x).mul(&roots[0].add(&x), &atoms);
        let named = Polynomial::atom(atoms.intern(Atom::Cut(difference)));
        assert!(is_zero(&named, &atoms));
    }

    #[test]
    fn the_field_arithmetic_is_right() {
        assert_eq!(mul(PRIME - 1, PRIME - 1), 1);
        assert_eq!(add(PRIME - 1, 2), 1);
        for a in [1, 2, 3, 12345, PRIME - 2] {
            assert_eq!(mul(a, inverse(a).unwrap()), 1);
        }
        assert_eq!(integer(-1), PRIME - 1);
    }
}

//! What gets named and what gets numbered: the sums cut into named temporaries (and the
//! order and scale they are named in), the coefficients replaced by an equal shorter form
//! (value numbering through earlier values and norms), the facts learned from named values
//! (a null vector's, a norm's), and the names expanded back where their definitions cancel.

use super::{Expander, Refinements};
use crate::algebra::{Multivector, Product};
use crate::blade::{self, NullBlade};
use crate::identity;
use crate::polynomial::{Atom, AtomId, Atoms, Monomial, Polynomial};
use crate::rational::Rational;

/// The longest squared norm kept for value numbering (short ones are the ones worth finding
/// again: a plane through the origin's `x² + y²`).
const NORM_TERMS: usize = 4;

impl Expander<'_> {
    /// Cuts coefficients too large to multiply symbolically into named temporaries. The
    /// coefficients are the null basis' (`e0`, `einf`, …), so a constant `e0` stays a constant
    /// and a point or sphere keeps its type through a cut.
    /// Returns the value and the (null) blades whose coefficients were named.
    pub(super) fn bounded(&mut self, value: Multivector, terms: usize) -> (Multivector, Vec<String>) {
        // A null-basis coefficient is the sum or difference of at most two orthonormal ones.
        if 2 * value.largest_coefficient() <= terms {
            return (value, Vec::new());
        }
        // A null coefficient that is only the basis change of small orthonormal ones (an input
        // multivector's `e0 = e5 − e4`) stays as it is: naming it would add a rounding and an
        // operation on the way back to the orthonormal basis, and save nothing.
        let large_orthonormal = |euclidean: u8| {
            value.terms().any(|(mask, p)| mask & 0b111 == euclidean && mask & 0b11000 != 0 && p.len() > terms)
        };
        let worth = |b: &NullBlade, p: &Polynomial| {
            p.len() > terms && (!(b.origin || b.infinity) || large_orthonormal(b.euclidean))
        };
        let null = blade::to_null_basis(&value);
        let chosen: Vec<bool> = null.iter().map(|(b, p)| worth(b, p)).collect();
        let named: Vec<String> = null.keys().zip(&chosen).filter(|(_, &c)| c).map(|(b, _)| b.name()).collect();
        if named.is_empty() {
            return (value, named);
        }
        // The coefficients that are no inputs' multiple of a sum first, so that the multiples
        // find their sum named (a point pair's `e1inf` is `L2²` times its `e01`). A change of
        // order changes the code, so it counts as using the rule (the pipeline compares).
        let multiple: Vec<bool> = null.values().map(|p| self.refining() && self.inputs_multiple(p).is_some()).collect();
        self.refined |= multiple.iter().zip(&chosen).any(|(&m, &c)| m && c);
        let mut cut: Vec<_> = null.into_iter().zip(chosen).collect();
        for deferred in [false, true] {
            for (((_, p), chosen), &is_multiple) in cut.iter_mut().zip(&multiple) {
                if *chosen && is_multiple == deferred {
                    *p = self.cut(p);
                    *chosen = false;
                }
            }
        }
        let cut: Vec<_> = cut.into_iter().map(|(pair, _)| pair).collect();
        (blade::from_null_basis(cut), named)
    }

    /// With the refinements, a coefficient that is a product of calls (`signum(s)·√t`, a half
    /// angle's root times a sign) named: the later products multiply one number (a rotor's
    /// e21 coefficient in three products of the shoulder's rotor, one multiplication each
    /// instead of two).
    pub(super) fn products_named(&mut self, value: Multivector) -> Multivector {
        if !self.refining() {
            return value;
        }
        let null = blade::to_null_basis(&value);
        let product = |p: &Polynomial, atoms: &Atoms| {
            p.as_single_term().is_some_and(|(m, _)| {
                m.len() >= 2 && m.iter().all(|&(a, e)| e == 1 && matches!(atoms.definition(a), Atom::Call(..)))
            })
        };
        if !null.values().any(|p| product(p, &self.atoms)) {
            return value;
        }
        self.refined = true;
        let named: Vec<_> =
            null.into_iter().map(|(b, p)| if product(&p, &self.atoms) { (b, self.cut(&p)) } else { (b, p) }).collect();
        blade::from_null_basis(named)
    }

    /// Each coefficient (in the null basis) that equals a single term — a constant, an atom,
    /// a square, a product of two — replaced by it (`identity::simpler_equal`): a point's
    /// `einf` coefficient that is `½L1²` through the spheres it was cut from becomes `½L1²`.
    pub(super) fn value_numbered(&mut self, name: &str, value: Multivector) -> Multivector {
        let null = blade::to_null_basis(&value);
        if null.values().all(|p| p.len() < 2) {
            return value;
        }
        let (mut found, mut through_norms, mut parts) = (Vec::new(), Vec::new(), Vec::new());
        let mut numbered = Vec::new();
        for (blade, p) in null {
            let replaced = self.with_known_sums(p.clone());
            match self.shorter_equal(&replaced, false) {
                Some(single) => {
                    if single.len() <= 1 && replaced == p { &mut found } else { &mut through_norms }.push(blade.name());
                    numbered.push((blade, single));
                }
                None => match self.shorter_named_part(&replaced) {
                    Some(shorter) => {
                        parts.push(blade.name());
                        numbered.push((blade, shorter));
                    }
                    None => {
                        if replaced != p {
                            through_norms.push(blade.name());
                        }
                        numbered.push((blade, replaced));
                    }
                },
            }
        }
        if !found.is_empty() {
            self.choices.push(format!(
                "`{name}`: the {} coefficient(s) found equal to a single term of earlier values (value numbering)",
                found.join(" ")
            ));
        }
        if !through_norms.is_empty() {
            self.choices.push(format!(
                "`{name}`: the {} coefficient(s) found equal to a shorter form through an earlier value's norm (value numbering)",
                through_norms.join(" ")
            ));
        }
        if !parts.is_empty() {
            self.choices.push(format!(
                "`{name}`: in the {} coefficient(s), the terms in named values found equal to a shorter form (value numbering of a part)",
                parts.join(" ")
            ));
        }
        blade::from_null_basis(numbered)
    }

    /// `p` with the part of it in named values replaced by a shorter equal form, where the
    /// whole has none: a sum's terms in an elbow's named coordinates, `p_e·w`, are the law of
    /// cosines' `½(|w|² + L1² − L2²)` — the elbow lies on the sphere about the wrist it was cut
    /// from — while the sum also holds `−L1²`, which keeps the whole from being one term.
    fn shorter_named_part(&mut self, p: &Polynomial) -> Option<Polynomial> {
        if !self.refining() {
            return None;
        }
        // (A named value's power: its reciprocal, a division, is a factor of every term.)
        let named = |m: &Monomial| m.iter().any(|&(a, e)| e > 0 && matches!(self.atoms.definition(a), Atom::Cut(_)));
        let part = p
            .terms()
            .filter(|(m, _)| named(m))
            .fold(Polynomial::zero(), |sum, (m, c)| sum.add(&Polynomial::term(m.clone(), c)));
        if part.len() < 2 || part.len() == p.len() {
            return None;
        }
        // Without the factor its terms share (`1/(L1·L2)`), which value numbering's single
        // terms do not reach.
        let (common, rest) = part.split_common_monomial();
        let shorter = self.shorter_equal(&rest, false)?;
        let shorter = shorter.mul(&Polynomial::term(common, Rational::ONE), &self.atoms);
        Some(p.sub(&part).add(&shorter))
    }

    /// A named null vector's nullness as a fact: where a `let`'s value is null (proved by
    /// `identity::is_zero`; a point, `x e1 + y e2 + z e3 + E einf + e0`) and one named
    /// coefficient `z` occurs in its square only as `k·z²`, then `z² = −(the other terms) / k`
    /// from then on: a point's `z² = 2E − x² − y²`, the design's `px² = L1² − py² − pz²`, found
    /// without `unit`. Only where no fact defines `z` yet and the rewriting ends.
    ///
    /// A known non-zero norm (a rotated vector keeps its length) gives no such fact: it would
    /// save a few multiplications and make f32 NaN poses more frequent, because a
    /// normalisation is most accurate with the norm of the rounded vector it divides.
    pub(super) fn learn_null_fact(&mut self, name: &str, value: &Multivector) {
        let named_norm = value.product(&value.reverse(), Product::Scalar, &self.atoms).coefficient(0);
        // The latest named atom that the named norm holds only as one `k·z²` term.
        let only_squared = |z: AtomId| {
            let mut terms = named_norm.terms().filter(|(m, _)| m.iter().any(|&(a, _)| a == z));
            match (terms.next(), terms.next()) {
                (Some((m, k)), None) if m.as_slice() == [(z, 2)] => Some(k),
                _ => None,
            }
        };
        let candidates = named_norm
            .atoms_in()
            .filter(|&z| matches!(self.atoms.definition(z), Atom::Cut(_)) && !self.atoms.has_square_fact(z));
        let Some((z, k)) = candidates.filter_map(|z| only_squared(z).map(|k| (z, k))).max_by_key(|&(z, _)| z) else {
            return;
        };
        let square = Polynomial::term(vec![(z, 2)], k);
        let Some(inverse) = k.recip() else {
            return;
        };
        let rest = named_norm.sub(&square).scale(inverse).neg();
        if rest.atoms_in().any(|a| a == z || (a > z && self.atoms.has_square_fact(a)))
            || !identity::is_zero(&named_norm, &self.atoms)
        {
            return;
        }
        let blade = blade::to_null_basis(value)
            .into_iter()
            .find(|(_, p)| p.atoms_in().any(|a| a == z))
            .map(|(b, _)| b.name())
            .unwrap_or_default();
        self.atoms.assume_square(z, rest);
        self.choices.push(format!(
            "`{name}`: a null vector, so the square of its {blade} coefficient is rewritten from the others' from now on"
        ));
    }

    /// Keeps a bound value's squared norm, as short as value numbering makes it, for later
    /// norms to be compared with.
    pub(super) fn learn_norm(&mut self, value: &Multivector) {
        if !self.refining() {
            return;
        }
        let norm = value.product(&value.reverse(), Product::Scalar, &self.atoms).coefficient(0);
        let norm = self.simplest_value(norm);
        if !norm.is_zero() && norm.len() <= NORM_TERMS && !self.norms.contains(&norm) {
            self.norms.push(norm);
        }
    }

    /// `identity::simpler_equal` with the norms known (`as_long`: also an equal one as long
    /// without named temporaries, for norms and radicands, whose value is all that is used:
    /// a let's coefficients keep their names, which later norms are written in); a sum found
    /// equal to a shorter one is
    /// also remembered, so that its multiples inside later polynomials are replaced too
    /// ([`Self::with_known_sums`]).
    fn shorter_equal(&mut self, p: &Polynomial, as_long: bool) -> Option<Polynomial> {
        // (Without the refinements no norm is kept, so this is plain value numbering.)
        let shorter = identity::simpler_equal(p, &self.atoms, &self.norms, as_long)?;
        if self.refining() && p.len() >= 2 && !self.known_sums.iter().any(|(pattern, _)| pattern == p) {
            self.known_sums.push((p.clone(), shorter.clone()));
            self.refined = true;
        }
        Some(shorter)
    }

    /// A polynomial whose value is all that is used (a norm, a radicand: no later value is
    /// written in its names) as simple as the known sums and value numbering make it.
    pub(super) fn simplest_value(&mut self, p: Polynomial) -> Polynomial {
        let p = self.with_known_sums(p);
        self.shorter_equal(&p, true).unwrap_or(p)
    }

    /// `p` with every multiple of a sum known to equal a shorter polynomial replaced by that
    /// multiple of it (a rotated plane's `x'² + y'² + z'²` inside a discriminant is the
    /// plane's `x² + y²`).
    fn with_known_sums(&self, mut p: Polynomial) -> Polynomial {
        // Each replacement shortens p or leaves its length, and patterns are in later names
        // than their replacements; the bound only guards against a cycle of equal lengths.
        for _ in 0..4 * self.known_sums.len() {
            let Some(replaced) = self.known_sums.iter().find_map(|(pattern, by)| p.replaced(pattern, by)) else {
                break;
            };
            p = replaced;
        }
        p
    }

    /// `p` as `c · t` with `t` a named temporary for `p / c`. The scale is pulled out so that
    /// `p`, `−p` and `2p` share one temporary and still cancel against each other. Where `p`
    /// is a product of inputs and a sum already named (`L2²·q` after `q`), it is that product
    /// (`L2²·t`): one name for both, and a sum of their products (`L2²·(q₁² + q₂²)`) a
    /// multiple of a named sum of squares, which the optimiser reads back as the name.
    pub(super) fn cut(&mut self, p: &Polynomial) -> Polynomial {
        if let Some(product) = self.multiple_of_a_name(p) {
            self.refined = true;
            return product;
        }
        match self.scaled_temporary(p) {
            Some((atom, scale)) => Polynomial::atom(atom).scale(scale),
            None => p.clone(),
        }
    }

    /// `p` as `c · m · t` for a named temporary `t` that exists and a product `m` of inputs'
    /// positive powers (not of a sine, a root or a reciprocal, whose facts would follow the
    /// name into every product).
    fn multiple_of_a_name(&self, p: &Polynomial) -> Option<Polynomial> {
        if !self.refining() {
            return None;
        }
        let (common, rest) = self.inputs_multiple(p)?;
        let (_, scale) = rest.terms().next()?;
        let atom = self.atoms.find(&Atom::Cut(rest.scale(scale.recip()?)))?;
        Some(Polynomial::term(common, scale).mul(&Polynomial::atom(atom), &self.atoms))
    }

    /// `(m, q)` with `p = m · q`, where the terms of a sum `p` share a product `m` of inputs'
    /// positive powers.
    fn inputs_multiple(&self, p: &Polynomial) -> Option<(Vec<(AtomId, i32)>, Polynomial)> {
        if p.len() < 2 {
            return None;
        }
        let (common, rest) = p.split_common_monomial();
        let input = |&(a, e): &(AtomId, i32)| e > 0 && matches!(self.atoms.definition(a), Atom::Input { .. });
        (!common.is_empty() && common.iter().all(input)).then_some((common, rest))
    }

    /// The `(t, c)` of [`Self::cut`]; `None` for the zero polynomial.
    pub(super) fn scaled_temporary(&mut self, p: &Polynomial) -> Option<(AtomId, Rational)> {
        let (_, first) = p.terms().next()?;
        // With the content refinement, the whole rational content comes out (`½a − b` is ½ · (a − 2b)), so
        // constants around the name meet: (1 + ½t)/2 is ½ + ¼t.
        let scale = if self.refinements == Refinements::WithContent { p.content().unwrap_or(first) } else { first };
        let inverse = scale.recip()?;
        Some((self.atoms.intern(Atom::Cut(p.scale(inverse))), scale))
    }

    /// A sum of named values whose definitions cancel is better expanded: `t₁ + t₂` with
    /// `t₁ = ½(d² − L2²)`, `t₂ = ½(L2² + δ)` is `½(d² + δ)` — fewer operations, and `L2²`
    /// is not added and taken away in floating point. Each coefficient's linear named terms
    /// are replaced by their definitions where some cancel and the result is no longer.
    pub(super) fn cancelling_names(&self, value: Multivector) -> Multivector {
        let definition = |monomial: &Monomial| match monomial.as_slice() {
            &[(t, 1)] => match self.atoms.definition(t) {
                Atom::Cut(definition) => Some(definition),
                _ => None,
            },
            _ => None,
        };
        value.map(|_, p| {
            if p.terms().filter(|(m, _)| definition(m).is_some()).count() < 2 {
                return p.clone();
            }
            let (mut expanded, mut terms) = (Polynomial::zero(), 0);
            for (monomial, c) in p.terms() {
                let term = match definition(monomial) {
                    Some(definition) => definition.scale(c),
                    None => Polynomial::term(monomial.clone(), c),
                };
                terms += term.len();
                expanded = expanded.add(&term);
            }
            if expanded.len() < terms && expanded.len() <= p.len() {
                expanded
            } else {
                p.clone()
            }
        })
    }

    /// A named sum divided by a power of an atom its definition holds is better expanded:
    /// `t / d` with `t = ½(d² + δ)` is `½(d + δ/d)`, one multiplication fewer than computing
    /// `d²` to divide it away. Where a term `c · t · m` has such an `m` and the expansion costs
    /// fewer multiplications (counting the sum's own), it replaces the term.
    pub(super) fn divided_names(&self, value: Multivector) -> Multivector {
        let degree = |p: &Polynomial| -> u32 {
            p.terms().map(|(m, _)| m.iter().map(|&(_, e)| e.unsigned_abs()).sum::<u32>()).sum()
        };
        value.map(|_, p| {
            let mut out = Polynomial::zero();
            for (monomial, c) in p.terms() {
                let term = Polynomial::term(monomial.clone(), c);
                let named = monomial.iter().find_map(|&(t, e)| match self.atoms.definition(t) {
                    Atom::Cut(definition) if e == 1 && definition.len() > 1 => Some((t, definition)),
                    _ => None,
                });
                let Some((t, definition)) = named else {
                    out = out.add(&term);
                    continue;
                };
                let divides = monomial.iter().any(|&(a, e)| e < 0 && definition.atoms_in().any(|b| b == a));
                if !divides {
                    out = out.add(&term);
                    continue;
                }
                let rest: Monomial = monomial.iter().copied().filter(|&(a, _)| a != t).collect();
                let expanded = definition.mul(&Polynomial::term(rest, c), &self.atoms);
                if expanded.len() <= definition.len() && degree(&expanded) < degree(&term) + degree(definition) {
                    out = out.add(&expanded);
                } else {
                    out = out.add(&term);
                }
            }
            out
        })
    }

    /// Every coefficient as a named temporary (see [`Self::named`]).
    /// `cut(x)`: every coefficient in the null basis named (constants and single atoms stay),
    /// so `cut(up(x, y, z))` is still a point with `e0 = 1`.
    pub(super) fn named_coefficients(&mut self, x: &Multivector) -> Multivector {
        let coefficients: Vec<_> = blade::to_null_basis(x).into_iter().collect();
        blade::from_null_basis(coefficients.into_iter().map(|(b, p)| (b, self.named(p))).collect::<Vec<_>>())
    }

    /// A polynomial as a named temporary, unless it already is a single atom or constant.
    pub(super) fn named(&mut self, p: Polynomial) -> Polynomial {
        match p.as_single_term() {
            Some((monomial, _)) if monomial.len() <= 1 => p,
            _ if p.is_zero() => p,
            // Named as is (no scale pulled out), so its uses carry no constant factor.
            _ => Polynomial::atom(self.atoms.intern(Atom::Cut(p))),
        }
    }
}

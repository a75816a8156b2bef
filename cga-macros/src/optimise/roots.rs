//! Quotients of square roots as one root: `√M / √N = √(M · (1/N))`, the optimiser's rewrite of
//! the polynomials before their graph is built.
//!
//! A unit value's norm divides every coefficient (`x / |x|`), and where those coefficients are
//! multiplied by another root (a half angle's `√((1 ± c)/2)`), each product pays for both
//! roots. Where every odd power of `√N` meets such a partner, `√N` itself is no longer needed:
//! its even powers are powers of `N`, named once, and each partner's quotient is one root.
//! The value is the same for `M ≥ 0 < N` — where the original is defined — and rounds no worse
//! (one root of a product instead of two roots, a division and a product); the radicand is the
//! square of the quotient the original formed, so it overflows only where that square does.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use crate::functions::ScalarFunction;
use crate::polynomial::{Atom, AtomId, Atoms, Monomial, Polynomial};
use crate::rational::Rational;

/// The square roots whose every odd power meets another root's of the opposite sign (the
/// candidates for [`merged`], which then need the root no more), in id order.
pub(super) fn candidates(atoms: &Atoms, outputs: &[Vec<Polynomial>]) -> Vec<AtomId> {
    let mut partnered = BTreeSet::new();
    let mut alone = BTreeSet::new();
    for p in every_polynomial(atoms, outputs) {
        for (monomial, _) in p.terms() {
            for &(root, power) in monomial.iter().filter(|&&(r, e)| e % 2 != 0 && is_root(atoms, r)) {
                if partner(atoms, monomial, root, power).is_some() {
                    partnered.insert(root);
                } else {
                    alone.insert(root);
                }
            }
        }
    }
    partnered.difference(&alone).copied().collect()
}

fn is_root(atoms: &Atoms, atom: AtomId) -> bool {
    matches!(atoms.definition(atom), Atom::Call(ScalarFunction::Sqrt, _))
}

/// Where a monomial with `root^power` (odd) has a partner: another root at an odd power of
/// the other sign, in the monomial itself or inside a product it names as one number (a
/// `Cut` of one term, raised to the power given).
enum Partner {
    Direct,
    Named { atom: AtomId, power: i32 },
}

fn partner(atoms: &Atoms, monomial: &Monomial, root: AtomId, power: i32) -> Option<Partner> {
    if direct_partner(atoms, monomial, root, power).is_some() {
        return Some(Partner::Direct);
    }
    monomial.iter().find_map(|&(atom, named_power)| match atoms.definition(atom) {
        Atom::Cut(p) if named_power % 2 != 0 => p
            .as_single_term()
            .filter(|(inner, _)| direct_partner(atoms, inner, root, power).is_some())
            .map(|_| Partner::Named { atom, power: named_power }),
        _ => None,
    })
}

/// The first other root in the monomial at an odd power of the other sign than `power`'s.
fn direct_partner(atoms: &Atoms, monomial: &Monomial, root: AtomId, power: i32) -> Option<(AtomId, i32)> {
    monomial
        .iter()
        .find(|&&(s, f)| s != root && f % 2 != 0 && f.signum() != power.signum() && is_root(atoms, s))
        .copied()
}

/// Every polynomial of the block: the outputs' and the atoms' definitions.
fn every_polynomial<'a>(atoms: &'a Atoms, outputs: &'a [Vec<Polynomial>]) -> Vec<&'a Polynomial> {
    let mut all: Vec<&Polynomial> = outputs.iter().flatten().collect();
    for id in 0..atoms.len() as AtomId {
        match atoms.definition(id) {
            Atom::Call(_, arguments) => all.extend(arguments),
            Atom::Cut(p) => all.push(p),
            Atom::Input { .. } => {}
        }
    }
    all
}

/// The block with the root `root = √N` merged into its partners: each monomial
/// `√N^(2k+1) · √M^(2j−1)` (`j ≥ 1 > k`, or the reverse signs) becomes
/// `N^k · √M^(2j−2) · √(M/N)`, its remaining even powers of `√N` powers of `N` (a named sum).
/// Atoms whose definitions change are interned anew; the table returned holds them.
pub(super) fn merged(atoms: &Atoms, outputs: &[Vec<Polynomial>], root: AtomId) -> (Atoms, Vec<Vec<Polynomial>>) {
    let mut rewriter =
        Rewriter { table: atoms.clone(), root, renamed: HashMap::new(), radicand: None, quotients: HashMap::new() };
    for id in 0..atoms.len() as AtomId {
        let definition = match atoms.definition(id) {
            Atom::Input { .. } => continue,
            Atom::Call(function, arguments) => {
                Atom::Call(*function, arguments.iter().map(|p| rewriter.polynomial(atoms, p)).collect())
            }
            Atom::Cut(p) => Atom::Cut(rewriter.polynomial(atoms, p)),
        };
        if &definition != atoms.definition(id) {
            let renamed = rewriter.table.intern(definition);
            rewriter.renamed.insert(id, renamed);
        }
    }
    let outputs = outputs.iter().map(|fields| fields.iter().map(|p| rewriter.polynomial(atoms, p)).collect()).collect();
    (rewriter.table, outputs)
}

struct Rewriter {
    /// The atoms, old and new.
    table: Atoms,
    root: AtomId,
    /// Old atoms whose definitions changed, by their new ids.
    renamed: HashMap<AtomId, AtomId>,
    /// `N` named (`Cut`), once needed.
    radicand: Option<AtomId>,
    /// `√(M/N)` by the partner `√M`'s old id.
    quotients: HashMap<AtomId, AtomId>,
}

impl Rewriter {
    fn name(&self, id: AtomId) -> AtomId {
        self.renamed.get(&id).copied().unwrap_or(id)
    }

    /// The old atom's radicand, rewritten (its atoms are all rewritten by now: definitions only
    /// mention earlier atoms).
    fn radicand_of(&mut self, old: &Atoms, root: AtomId) -> Polynomial {
        match old.definition(root) {
            Atom::Call(ScalarFunction::Sqrt, arguments) => self.polynomial(old, &arguments[0]),
            _ => unreachable!("only square roots are merged"),
        }
    }

    /// `N`, named.
    fn radicand(&mut self, old: &Atoms) -> AtomId {
        if let Some(id) = self.radicand {
            return id;
        }
        let radicand = self.radicand_of(old, self.root);
        let id = self.table.intern(Atom::Cut(radicand));
        self.radicand = Some(id);
        id
    }

    /// `√(M/N)` for the partner `√M`.
    fn quotient(&mut self, old: &Atoms, partner: AtomId) -> AtomId {
        if let Some(&id) = self.quotients.get(&partner) {
            return id;
        }
        let inverse = Polynomial::term(vec![(self.radicand(old), -1)], Rational::ONE);
        let numerator = self.radicand_of(old, partner);
        let id = self.table.intern(Atom::call(ScalarFunction::Sqrt, numerator.mul(&inverse, &self.table)));
        self.quotients.insert(partner, id);
        id
    }

    fn polynomial(&mut self, old: &Atoms, p: &Polynomial) -> Polynomial {
        let mut sum = Polynomial::zero();
        for (monomial, coefficient) in p.terms() {
            let (monomial, factor) = self.monomial(old, monomial);
            sum = sum.add(&Polynomial::term(monomial, coefficient.mul(factor)));
        }
        sum
    }

    /// The monomial rewritten, and a rational factor it gained (from a named product opened).
    fn monomial(&mut self, old: &Atoms, monomial: &Monomial) -> (Monomial, Rational) {
        let mut factor = Rational::ONE;
        let mut monomial = monomial.clone();
        let root_power = monomial.iter().find(|&&(a, _)| a == self.root).map_or(0, |&(_, e)| e);
        let found = if root_power % 2 != 0 { partner(old, &monomial, self.root, root_power) } else { None };
        if let Some(Partner::Named { atom: named, power }) = found {
            // The partner is inside a product named as one number (a call's): open it.
            let Atom::Cut(p) = old.definition(named) else { unreachable!("a named product is a cut") };
            let Some((inner, scale)) = p.as_single_term() else { unreachable!("a named product is one term") };
            let mut powers: BTreeMap<AtomId, i32> = monomial.iter().copied().filter(|&(a, _)| a != named).collect();
            for &(a, e) in inner {
                *powers.entry(a).or_default() += e * power;
            }
            monomial = powers.into_iter().filter(|&(_, e)| e != 0).collect();
            factor = scale.pow(power.unsigned_abs());
            if power < 0 {
                factor = factor.recip().unwrap_or(Rational::ONE);
            }
        }
        // (An opened product may hold the root too.)
        let mut root_power = monomial.iter().find(|&&(a, _)| a == self.root).map_or(0, |&(_, e)| e);
        let partner = found.and_then(|_| direct_partner(old, &monomial, self.root, root_power));
        let mut powers: BTreeMap<AtomId, i32> = BTreeMap::new();
        for &(atom, exponent) in monomial.iter().filter(|&&(a, _)| a != self.root) {
            *powers.entry(self.name(atom)).or_default() += exponent;
        }
        if let Some((old_partner, partner_power)) = partner {
            // √M^f · √N^e with f, e odd of opposite signs: one factor of each into √(M/N)^±1.
            let step = partner_power.signum();
            let quotient = self.quotient(old, old_partner);
            *powers.entry(self.name(old_partner)).or_default() -= step;
            *powers.entry(quotient).or_default() += step;
            root_power += step;
        }
        if root_power % 2 == 0 {
            if root_power != 0 {
                let radicand = self.radicand(old);
                *powers.entry(radicand).or_default() += root_power / 2;
            }
        } else {
            *powers.entry(self.name(self.root)).or_default() += root_power;
        }
        (powers.into_iter().filter(|&(_, e)| e != 0).collect(), factor)
    }
}

//! The built-in functions' calls: the dispatch by the table of [`crate::functions`] (or to a
//! helper of the block), the arguments' checks, and the expansion of each function but `exp`
//! and `log` (`exponential`): `up`, `down`, `unit`, `cut`, `grade`, `norm`, `sqrt`, `abs`,
//! `select`, `inverse`, `sandwich`, `commutator`, `project`, `reject` and the scalar functions.

use syn::Ident;

use super::{Expander, Origin};
use crate::algebra::{Multivector, Product};
use crate::blade::{self, NullBlade};
use crate::functions::{self, Builtin, ScalarFunction};
use crate::identity;
use crate::infer;
use crate::parse::{Expr, ExprKind};
use crate::polynomial::{Atom, AtomId, Polynomial};
use crate::rational::Rational;
use crate::types;

impl Expander<'_> {
    pub(super) fn call(&mut self, name: &Ident, arguments: &[Expr], call: &Expr) -> Option<Multivector> {
        let function = name.to_string();
        if let Some(&helper) = self.helpers.get(&function) {
            return self.call_helper(helper, arguments, call);
        }
        let Some(row) = functions::lookup(&function) else {
            let hint = match function.as_str() {
                "meet" => " (the meet is the operator `a & b`)",
                "normal" | "normalise" | "normalized" => " (`normalize(x)` is `x / norm(x)`)",
                "right_contraction" | "left_contraction" | "inner" => {
                    " (the products are the operators `<<`, `>>` and `|`)"
                }
                _ => "",
            };
            self.errors.spanned(
                name,
                format!("unknown cga! function `{function}`{hint}; the functions are {}", functions::names()),
            );
            return None;
        };
        if !row.arities.contains(&arguments.len()) {
            self.errors.spanned(
                &call.tokens,
                format!("`{function}` takes {} argument(s), but {} were given", row.expected, arguments.len()),
            );
            return None;
        }
        if row.builtin == Builtin::Grade {
            return self.grade(&arguments[0], &arguments[1..]);
        }
        let values: Vec<Option<Multivector>> = arguments.iter().map(|a| self.evaluate(a)).collect();
        let values: Vec<Multivector> = values.into_iter().collect::<Option<_>>()?;
        let argument = &arguments[0];
        let x = values[0].clone();
        Some(match row.builtin {
            Builtin::Dual => x.dual(&self.atoms),
            Builtin::Undual => x.undual(&self.atoms),
            Builtin::Reverse => x.reverse(),
            Builtin::ScalarPart => x.grade_part(0),
            Builtin::Up => self.up(&values, arguments)?,
            Builtin::Down => self.down(&x, argument)?,
            Builtin::Cut => self.named_coefficients(&x),
            Builtin::Unit => {
                let radius = match values.get(1) {
                    Some(r) => Some(self.scalar_argument(r, "the radius of `unit(v, r)`", &arguments[1])?),
                    None => None,
                };
                self.unit(x, radius, argument)?
            }
            Builtin::Scalar(ScalarFunction::Sqrt) => {
                let s = self.scalar_argument(&x, "`sqrt`", argument)?;
                Multivector::scalar(self.sqrt(s, argument)?)
            }
            Builtin::Scalar(ScalarFunction::Abs) => {
                let s = self.scalar_argument(&x, "`abs`", argument)?;
                Multivector::scalar(self.abs(s))
            }
            Builtin::Scalar(ScalarFunction::Signum) => {
                let s = self.scalar_argument(&x, "`signum`", argument)?;
                Multivector::scalar(match s.as_constant() {
                    // Rust's `signum(0.0)` is 1.
                    Some(c) => Polynomial::constant(if c.is_negative() { Rational::ONE.neg() } else { Rational::ONE }),
                    None => Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Signum, s))),
                })
            }
            Builtin::Scalar(ScalarFunction::Select) => {
                // The condition is a scalar; the branches any values, chosen blade by blade.
                let c = self.scalar_argument(&x, "the condition of `select`", argument)?;
                self.select_values(&c, &values[1], &values[2])
            }
            Builtin::Scalar(extremum @ (ScalarFunction::Max | ScalarFunction::Min)) => {
                let a = self.scalar_argument(&x, &format!("`{function}`"), argument)?;
                let b = self.scalar_argument(&values[1], &format!("`{function}`"), &arguments[1])?;
                Multivector::scalar(match (a.as_constant(), b.as_constant()) {
                    (Some(a), Some(b)) => {
                        Polynomial::constant(if a.less_than(b) == (extremum == ScalarFunction::Max) { b } else { a })
                    }
                    _ if a == b => a,
                    _ => Polynomial::atom(self.atoms.intern(Atom::Call(extremum, vec![a, b]))),
                })
            }
            Builtin::Scalar(trigonometric @ (ScalarFunction::Sin | ScalarFunction::Cos)) => {
                let s = self.scalar_argument(&x, &format!("`{function}`"), argument)?;
                Multivector::scalar(match (s.is_zero(), trigonometric) {
                    (true, ScalarFunction::Sin) => Polynomial::zero(),
                    (true, _) => Polynomial::constant(Rational::ONE),
                    (false, _) => Polynomial::atom(self.atoms.intern(Atom::call(trigonometric, s))),
                })
            }
            Builtin::Scalar(ScalarFunction::Atan2) => {
                let y = self.scalar_argument(&x, "`atan2`", argument)?;
                let x = self.scalar_argument(&values[1], "`atan2`", &arguments[1])?;
                Multivector::scalar(
                    if y.is_zero() && x.as_constant().is_some_and(|c| !c.is_negative() && !c.is_zero()) {
                        Polynomial::zero()
                    } else {
                        Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Atan2, vec![y, x])))
                    },
                )
            }
            Builtin::Log => self.log(&x, argument)?,
            Builtin::Norm => Multivector::scalar(self.norm(&x, argument)?),
            Builtin::Normalize => {
                let norm = self.norm(&x, argument)?;
                if norm.is_zero() {
                    self.errors.spanned(
                        &argument.tokens,
                        "`normalize` of a value whose norm is exactly 0 (a null vector or blade, or 0 itself)",
                    );
                    return None;
                }
                self.divide(x, norm, argument)?
            }
            Builtin::Exp | Builtin::Scalar(ScalarFunction::Exp) => self.exp(&x, argument)?,
            Builtin::Inverse => self.inverse(&x, argument)?,
            Builtin::Sandwich => self.sandwich(&x, &values[1], argument)?,
            Builtin::Commutator => {
                let forward = self.product(x.clone(), values[1].clone(), Product::Geometric);
                let backward = self.product(values[1].clone(), x, Product::Geometric);
                forward.sub(&backward).scale(&Polynomial::constant(Rational::new(1, 2)), &self.atoms)
            }
            Builtin::Project => self.project(&x, &values[1], &function, &arguments[1])?,
            Builtin::Reject => {
                let projection = self.project(&x, &values[1], &function, &arguments[1])?;
                x.sub(&projection)
            }
            // Answered above, from its unevaluated arguments (k must be a literal).
            Builtin::Grade => return None,
            // Internal (`exp`'s tolerance): no row of the table names it.
            Builtin::Scalar(ScalarFunction::Epsilon) => return None,
        })
    }

    /// `up(x, y, z)` / `up(v)`: the conformal point of three scalars or of a Vector, its
    /// coordinates taken from the local origin where the block has one (`crate::origin`).
    fn up(&mut self, values: &[Multivector], arguments: &[Expr]) -> Option<Multivector> {
        let (x, argument) = (&values[0], &arguments[0]);
        let coordinates = if values.len() == 3 {
            let mut coordinates = Vec::new();
            for (value, expr) in values.iter().zip(arguments) {
                coordinates.push(self.scalar_argument(value, "`up(x, y, z)`", expr)?);
            }
            coordinates
        } else {
            let vector = types::named_type("Vector")?;
            if let Err(message) = infer::check_fits(vector, x, &self.atoms) {
                self.errors.spanned(&argument.tokens, format!("`up(v)` needs a Vector: {message}"));
                return None;
            }
            (0..3).map(|i| x.coefficient(1 << i)).collect()
        };
        let coordinates = match &self.origin {
            Origin::Absolute => coordinates,
            Origin::Pending => {
                self.origin = Origin::At(coordinates);
                vec![Polynomial::zero(); 3]
            }
            // Each difference named: expanded, the polynomials would be the raw
            // coordinates' again (the same function, the same canonical form).
            Origin::At(origin) => {
                let differences: Vec<Polynomial> = coordinates.iter().zip(origin).map(|(c, o)| c.sub(o)).collect();
                differences.into_iter().map(|d| self.named(d)).collect()
            }
        };
        Some(blade::up(&coordinates, &self.atoms))
    }

    /// `inverse(x) = reverse(x) / (x · reverse(x))` of a blade or versor.
    fn inverse(&mut self, x: &Multivector, argument: &Expr) -> Option<Multivector> {
        let square = self.product(x.clone(), x.reverse(), Product::Geometric);
        let Some(norm) = square.as_scalar() else {
            self.errors.spanned(
                &argument.tokens,
                format!(
                    "`inverse` needs a blade or versor (x * reverse(x) a scalar), but x * reverse(x) \
                     here has the blades {}",
                    infer::blade_names(&square).join(" ")
                ),
            );
            return None;
        };
        if norm.is_zero() {
            self.errors.spanned(
                &argument.tokens,
                "this value is not invertible: x * reverse(x) is exactly 0 (a null vector or blade)",
            );
            return None;
        }
        self.divide(x.reverse(), norm, argument)
    }

    /// `sandwich(v, x) = v x ~v`. In five dimensions an even or odd `v` whose `v ~v` is a
    /// non-zero scalar is a versor, and then the product keeps each grade of `x` (it is `x`'s
    /// conjugation by `v`, scaled by `v ~v`), so the other grades are dropped: their
    /// coefficients are 0 wherever `v ~v ≠ 0`, even where facts (`unit`, `sin² + cos² = 1`)
    /// hide that from the polynomials. Of a null `v` (`v ~v = 0`) or one of mixed parity
    /// (`1 + e123` has `v ~v = 2` but moves `e4` to grade 4) the argument fails, and the
    /// product is kept whole.
    fn sandwich(&mut self, v: &Multivector, x: &Multivector, argument: &Expr) -> Option<Multivector> {
        let square = self.times_reverse(v);
        let Some(norm) = square.as_scalar() else {
            self.errors.spanned(
                &argument.tokens,
                format!(
                    "`sandwich(v, x)` needs a versor v (v * reverse(v) a scalar), but v * reverse(v) here has \
                     the blades {}; for the general product write `v * x * reverse(v)`",
                    infer::blade_names(&square).join(" ")
                ),
            );
            return None;
        };
        let left = self.product(v.clone(), x.clone(), Product::Geometric);
        let product = self.product(left, v.reverse(), Product::Geometric);
        let parities: std::collections::BTreeSet<u32> = v.terms().map(|(mask, _)| mask.count_ones() % 2).collect();
        if norm.is_zero() || parities.len() > 1 {
            return Some(product);
        }
        let grades: std::collections::BTreeSet<u32> = x.terms().map(|(mask, _)| mask.count_ones()).collect();
        Some(grades.into_iter().fold(Multivector::default(), |sum, grade| sum.add(&product.grade_part(grade))))
    }

    /// `v ~v`, each coefficient tested for 0 through the named temporaries' definitions: a
    /// versor bound by a `let` has named coefficients, and its `v ~v` is a scalar only through
    /// them.
    fn times_reverse(&mut self, v: &Multivector) -> Multivector {
        let square = self.product(v.clone(), v.reverse(), Product::Geometric);
        square.map(|_, p| if identity::is_zero(p, &self.atoms) { Polynomial::zero() } else { p.clone() })
    }

    /// `project(a, b) = (a ⌋ b) ⌋ b⁻¹` (also `reject`'s, named `function` in the errors), with
    /// `b⁻¹ = reverse(b) / (b · reverse(b))` as `inverse` computes it.
    fn project(&mut self, a: &Multivector, b: &Multivector, function: &str, onto: &Expr) -> Option<Multivector> {
        let square = self.times_reverse(b);
        let Some(norm) = square.as_scalar() else {
            self.errors.spanned(
                &onto.tokens,
                format!(
                    "`{function}(a, b)` needs an invertible blade b (b * reverse(b) a scalar), but b * reverse(b) \
                     here has the blades {}",
                    infer::blade_names(&square).join(" ")
                ),
            );
            return None;
        };
        if norm.is_zero() {
            self.errors.spanned(
                &onto.tokens,
                format!(
                    "`{function}(a, b)` needs an invertible blade b, but b * reverse(b) is exactly 0 here \
                     (a null vector or blade has no inverse to project with)"
                ),
            );
            return None;
        }
        let inverse = self.divide(b.reverse(), norm, onto)?;
        let contraction = self.product(a.clone(), b.clone(), Product::LeftContraction);
        Some(self.product(contraction, inverse, Product::LeftContraction))
    }

    /// `down(x)`: the Euclidean position `x_E / (−einf ⌋ x)` of a point (or a sphere's centre)
    /// given as any grade-1 value with a non-zero e0. Each coordinate is cut into a named
    /// temporary, so `up(down(x))` is a point whose nullness the expander knows exactly.
    fn down(&mut self, x: &Multivector, argument: &Expr) -> Option<Multivector> {
        let null = blade::to_null_basis(x);
        let vector_part = NullBlade::all().filter(|b| b.grade() == 1).collect::<Vec<_>>();
        if let Some(other) = null.keys().find(|b| !vector_part.contains(b)) {
            self.errors.spanned(
                &argument.tokens,
                format!("`down` needs a point (a grade-1 value), but this value has the blade {}", other.name()),
            );
            return None;
        }
        let weight = null.get(&NullBlade::ORIGIN).cloned().unwrap_or_default();
        if weight.is_zero() {
            self.errors.spanned(
                &argument.tokens,
                "`down` needs a point, but this value's e0 coefficient is exactly 0 (a plane or a point at infinity)",
            );
            return None;
        }
        let mut coordinates = Vec::new();
        for i in 0..3 {
            let euclidean =
                null.get(&NullBlade { euclidean: 1 << i, ..NullBlade::SCALAR }).cloned().unwrap_or_default();
            let position = if weight == Polynomial::constant(Rational::ONE) {
                euclidean
            } else {
                self.divide(Multivector::scalar(euclidean), weight.clone(), argument)?.coefficient(0)
            };
            coordinates.push((1u8 << i, self.named(position)));
        }
        Some(Multivector::from_terms(coordinates))
    }

    /// `unit(v)` / `unit(v, r)`: `v`, a vector of three named scalars (Rust inputs or `cut`
    /// values), declared of length 1 / `r`. The fact `z² = r² − x² − y²` then simplifies every
    /// later product, as Maple would with it.
    fn unit(&mut self, v: Multivector, radius: Option<Polynomial>, argument: &Expr) -> Option<Multivector> {
        let component = |mask: u8| {
            let (monomial, c) = v.coefficient(mask).as_single_term().map(|(m, c)| (m.clone(), c))?;
            match monomial.as_slice() {
                [(atom, 1)] if c.is_one() => Some(*atom),
                _ => None,
            }
        };
        let atoms = [component(1), component(2), component(4)];
        let only_euclidean = v.terms().all(|(mask, _)| matches!(mask, 1 | 2 | 4));
        let [Some(x), Some(y), Some(z)] = atoms else {
            self.errors.spanned(
                &argument.tokens,
                "`unit` needs a vector of three named scalars, `unit(x * e1 + y * e2 + z * e3)` or `unit(cut(v))`",
            );
            return None;
        };
        if !only_euclidean || x == y || y == z || x == z || [x, y, z].iter().any(|&a| self.atoms.has_square_fact(a)) {
            self.errors.spanned(
                &argument.tokens,
                "`unit` needs three distinct Rust scalars that no other fact (sqrt, unit, …) defines",
            );
            return None;
        }
        let square = |a: AtomId| Polynomial::term(vec![(a, 2)], Rational::ONE);
        let radius_squared = match radius {
            Some(r) => {
                if r.atoms_in().any(|a| [x, y, z].contains(&a)) {
                    self.errors.spanned(&argument.tokens, "the radius of `unit(v, r)` cannot depend on v");
                    return None;
                }
                r.mul(&r, &self.atoms)
            }
            None => Polynomial::constant(Rational::ONE),
        };
        let rest = radius_squared.sub(&square(x)).sub(&square(y));
        if rest.atoms_in().any(|a| a == z) {
            // A fact of the radius mentions z again: rewriting z² would never end.
            self.errors.spanned(&argument.tokens, "the radius of `unit(v, r)` cannot depend on v");
            return None;
        }
        self.atoms.assume_square(z, rest);
        Some(v)
    }

    /// `grade(x, k1, k2, …)`: the sum of the grade-`k` parts, each `k` a distinct integer
    /// literal from 0 to 5.
    fn grade(&mut self, value: &Expr, ks: &[Expr]) -> Option<Multivector> {
        let x = self.evaluate(value);
        let mut grades = Vec::new();
        for k in ks {
            let ExprKind::Number(n) = &k.kind else {
                self.errors.spanned(&k.tokens, "the grade in `grade(x, k)` must be an integer literal from 0 to 5");
                continue;
            };
            let Some(grade) = (0..=5).find(|&g| *n == Rational::integer(g as i128)) else {
                self.errors.spanned(
                    &k.tokens,
                    format!(
                        "there is no grade {n:?} in 5D conformal geometric algebra: `grade(x, k)` takes k from 0 to 5"
                    ),
                );
                continue;
            };
            if grades.contains(&grade) {
                self.errors.spanned(&k.tokens, format!("grade {grade} is listed twice"));
                continue;
            }
            grades.push(grade);
        }
        if grades.len() != ks.len() {
            return None;
        }
        let x = x?;
        Some(grades.into_iter().fold(Multivector::default(), |sum, grade| sum.add(&x.grade_part(grade))))
    }

    /// `norm(x) = √|⟨x ~x⟩₀|`, squared from named coefficients: the expanded sum of squares
    /// of, say, a wedge's 2×2 determinants cancels catastrophically when the wedge is small.
    fn norm(&mut self, x: &Multivector, argument: &Expr) -> Option<Polynomial> {
        let x = self.named_coefficients(x);
        let square = self.product(x.clone(), x.reverse(), Product::Scalar).coefficient(0);
        let magnitude = self.abs(square);
        self.sqrt(magnitude, argument)
    }

    pub(super) fn sqrt(&mut self, s: Polynomial, expr: &Expr) -> Option<Polynomial> {
        if let Some(c) = s.as_constant() {
            if c.is_negative() {
                self.errors.spanned(&expr.tokens, format!("`sqrt` of the negative constant {c:?}"));
                return None;
            }
            if let Some(root) = c.exact_sqrt() {
                return Some(Polynomial::constant(root));
            }
        }
        // A radicand equal to a shorter polynomial (an earlier norm) is that one.
        let s = if self.refining() {
            let numbered = self.simplest_value(s.clone());
            if numbered != s {
                self.choices.push(format!(
                    "`{}`: a square root's radicand found equal to a shorter form through earlier norms (value numbering)",
                    self.current_let
                ));
            }
            numbered
        } else {
            s
        };
        // A sum is named first, so `√t · √t = t` and `1/√t² = 1/t` are monomials and `1/t`
        // cancels against the sum it divides (`Polynomial::cancel_named_divisors`).
        let s = if s.len() > 1 { self.cut(&s) } else { s };
        // A square constant factor comes out: √(r²·m) = r·√m (the design notes' √(ρ²D) = ρ√D
        // for a constant ρ), so the constant joins the ones around the root.
        if let Some((monomial, c)) = s.as_single_term() {
            if let Some(root) = c.abs().exact_sqrt().filter(|r| !r.is_one()) {
                let unit = Polynomial::term(
                    monomial.clone(),
                    if c.is_negative() { Rational::ONE.neg() } else { Rational::ONE },
                );
                let sqrt = Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Sqrt, unit)));
                return Some(sqrt.scale(root));
            }
        }
        Some(Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Sqrt, s))))
    }

    pub(super) fn abs(&mut self, s: Polynomial) -> Polynomial {
        if let Some(c) = s.as_constant() {
            return Polynomial::constant(c.abs());
        }
        if s.is_nonnegative(&self.atoms) {
            return s;
        }
        if s.neg().is_nonnegative(&self.atoms) {
            return s.neg();
        }
        // Named for the same reason as a square root's radicand: |t|⁻² = t⁻² is a monomial.
        let s = if s.len() > 1 { self.cut(&s) } else { s };
        Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Abs, s)))
    }

    /// `select(c, a, b)` blade by blade (`a` where `c ≥ 0`).
    pub(super) fn select_values(&mut self, c: &Polynomial, a: &Multivector, b: &Multivector) -> Multivector {
        let masks: std::collections::BTreeSet<u8> = a.terms().chain(b.terms()).map(|(m, _)| m).collect();
        let mut chosen = Vec::new();
        for mask in masks {
            let (a, b) = (a.coefficient(mask), b.coefficient(mask));
            chosen.push((
                mask,
                match c.as_constant() {
                    Some(c) if c.is_negative() => b,
                    Some(_) => a,
                    None if a == b => a,
                    None => {
                        Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Select, vec![c.clone(), a, b])))
                    }
                },
            ));
        }
        Multivector::from_terms(chosen)
    }
}

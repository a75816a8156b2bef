//! The local origin: a block that only reads points' coordinates is expanded with its first
//! point as the origin, and its values are moved back by the translator at the end.
//!
//! Why: an expansion in the raw coordinates multiplies them out, and where the points are far
//! from the origin and close to each other (a sphere through four points ≈ 10 from the origin
//! and 0.2 apart) its terms are large and cancel. In coordinates relative to the first point
//! the terms are small and one point is `e0`: the differences carry the digits.
//!
//! When it is sound: every value of the block is then the translate `T v T̃` (`T = 1 − ½ a
//! einf`) of its value in the original coordinates, so `T̃ (result) T` is the original result,
//! exactly. That holds when every multivector of the block comes from `up(x, y, z)` (which
//! becomes `up(x − a)`: the same point, seen from `a`), `einf` or the pseudoscalar (which no
//! translation moves), and scalars, through operations that commute with a sandwich by a
//! translator: the products, duals, reverses, grade parts, norms, inverses, `exp`, `log`,
//! scalar functions of scalars. Other blades (`e0`, `e1`, …), `down`, `up` of a vector, typed
//! inputs and helpers make a block ineligible ([`eligible`]). Typed lets are checked on the
//! translated values; the block's original expansion is made first and must succeed, and the
//! outputs moved back must fit their types again, or the translated expansion is not used.

use crate::algebra::{Multivector, Product};
use crate::blade::{self, Lookup, NullBlade};
use crate::functions::{self, Builtin};
use crate::parse::{Block, Expr, ExprKind};
use crate::polynomial::{Atoms, Polynomial};
use crate::rational::Rational;

/// Whether the block reads only points' coordinates and scalars, through translation-covariant
/// operations (the module's rule).
pub fn eligible(block: &Block) -> bool {
    if !block.helpers.is_empty() {
        return false;
    }
    let mut bound: Vec<String> = Vec::new();
    let mut points = 0;
    for statement in &block.statements {
        // A typed input: `let s: Sphere = s_rust;` (a multivector from outside, in absolute
        // coordinates).
        let typed_input = matches!(&statement.value.kind, ExprKind::Name(name) if !bound.contains(&name.to_string()))
            && statement.ty.as_ref().is_some_and(|ty| ty != "Scalar");
        if typed_input || !covariant(&statement.value, &bound, &mut points) {
            return false;
        }
        bound.push(statement.name.to_string());
    }
    block.tail.iter().all(|value| covariant(value, &bound, &mut points)) && points >= 2
}

fn covariant(expr: &Expr, bound: &[String], points: &mut usize) -> bool {
    match &expr.kind {
        ExprKind::Number(_) | ExprKind::RustValue(_) => true,
        ExprKind::Name(name) => {
            let text = name.to_string();
            bound.contains(&text)
                || match blade::lookup(&text) {
                    Lookup::Blade(blade) => invariant(&blade.value()),
                    Lookup::Invalid(_) => false,
                    Lookup::NotABlade => true,
                }
        }
        ExprKind::Negate(inner) => covariant(inner, bound, points),
        ExprKind::Binary(_, left, right) => covariant(left, bound, points) && covariant(right, bound, points),
        ExprKind::Call(name, arguments) => {
            let Some(function) = functions::lookup(&name.to_string()) else {
                return false;
            };
            let allowed = match function.builtin {
                Builtin::Up => {
                    *points += 1;
                    arguments.len() == 3
                }
                Builtin::Down => false,
                _ => true,
            };
            allowed && arguments.iter().all(|a| covariant(a, bound, points))
        }
    }
}

/// `einf` or the pseudoscalar (a multiple of `e12345`): the blades no translation moves.
fn invariant(value: &Multivector) -> bool {
    let terms: Vec<_> = value.terms().collect();
    let einf = blade::from_null_basis([(NullBlade::INFINITY, Polynomial::constant(Rational::ONE))]);
    (terms.len() == 1 && terms[0].0 == 0b11111) || *value == einf
}

/// `T v T̃` for the translator `T = 1 − ½ a einf` by the Euclidean vector `a`: `v` seen from
/// the origin again, where it was computed from `a`. (`a einf = a ∧ einf`: `a ⟂ einf`.)
pub fn moved_back(value: &Multivector, a: &[Polynomial], atoms: &Atoms) -> Multivector {
    let mut translator = vec![(NullBlade::SCALAR, Polynomial::constant(Rational::ONE))];
    for (i, c) in a.iter().enumerate() {
        let blade = NullBlade { euclidean: 1 << i, ..NullBlade::INFINITY };
        translator.push((blade, c.scale(Rational::new(-1, 2))));
    }
    let translator = blade::from_null_basis(translator);
    translator.product(value, Product::Geometric, atoms).product(&translator.reverse(), Product::Geometric, atoms)
}

//! Syntax tree → sparse symbolic multivectors. Every name is evaluated once to a
//! [`Multivector`] whose coefficients are polynomials over the Rust inputs, so zero terms
//! vanish exactly and the checks of [`crate::infer`] see the true blade sets.
//!
//! This file is the expander's core: the block's bindings, in order, each named and reduced
//! as it is bound; the Rust inputs; typed lets and the tail; the operators, with the bound
//! on a product's operands and division by a scalar. Beside it, each an `impl Expander` of
//! its own: `naming` (what is named into a temporary, what is numbered as an equal shorter
//! form, and the facts learned from named values), `helpers` (calls of the block's helper
//! functions), `builtins` (the built-in functions) and `exponential` (`exp` and `log`).

use std::collections::HashMap;

use proc_macro2::TokenStream;
use quote::{format_ident, ToTokens};
use syn::Ident;

use crate::algebra::{Multivector, Product};
use crate::blade::{self, Lookup};
use crate::errors::Errors;
use crate::identity;
use crate::infer;
use crate::origin;
use crate::parse::{BinaryOp, Block, Expr, ExprKind, Helper, Let};
use crate::polynomial::{Atoms, Polynomial};
use crate::types::{self, NamedType};

mod builtins;
mod exponential;
mod helpers;
mod naming;

/// Coefficients with more terms than this are cut into a named temporary before they enter
/// a product, which keeps the symbolic work of any block bounded.
pub const CUT_TERMS: usize = 48;

/// A `let`'s coefficients (in the null basis) with more terms than this — every sum — are
/// named: the value is computed once and later products multiply the name, not the expanded
/// sum. Measured on the paper's listing and the g3c suite, naming every sum costs fewer
/// operations than naming only the larger ones and keeps f32 results as accurate as step-by-step
/// evaluation (products of named numbers do not re-expand `1/|x|²` against `x`); sums of names
/// whose definitions cancel are expanded back (`Expander::cancelling_names`). `cut(x)` names
/// every coefficient.
pub const LET_TERMS: usize = 1;

/// [`LET_TERMS`] for a `let` whose value is read only once.
pub const ONCE_TERMS: usize = 2;

/// A Rust value the block reads: a parameter of the generated function.
pub struct Input {
    /// The parameter's name inside the generated function.
    pub param: Ident,
    /// What the caller passes (the user's identifier or place, with its span).
    pub argument: TokenStream,
    pub ty: &'static NamedType,
}

/// One value of the block's tail, laid out as its type's fields.
pub struct Output {
    pub ty: &'static NamedType,
    pub fields: Vec<Polynomial>,
}

/// The symbolic result of a whole block.
pub struct Expansion {
    pub atoms: Atoms,
    pub inputs: Vec<Input>,
    pub outputs: Vec<Output>,
    /// True for a tuple tail.
    pub tuple: bool,
    /// What was named automatically, and why, one line each (for `cga_expansion!`).
    pub choices: Vec<String>,
}

enum Binding {
    Value {
        value: Multivector,
        ty: Option<&'static NamedType>,
    },
    /// The binding's definition had an error (already reported); uses stay silent.
    Poisoned,
}

/// One expansion of a block: the atoms and inputs made so far, the names bound, and what
/// was learned on the way (norms, sums known shorter; facts live in the atoms).
struct Expander<'a> {
    atoms: Atoms,
    inputs: Vec<Input>,
    /// Input index by the Rust text of its argument.
    input_index: HashMap<String, usize>,
    bindings: HashMap<String, Binding>,
    errors: Errors,
    /// See [`Expansion::choices`].
    choices: Vec<String>,
    /// The block's helper functions by name.
    helpers: HashMap<String, &'a Helper>,
    /// The helpers being expanded, outermost first (a name met again is recursion).
    calls: Vec<String>,
    /// Helpers whose body had errors: reported at the first call, silent after.
    failed_helpers: Vec<String>,
    /// Which refinements are on — a sum's multiple by inputs named as that multiple of the
    /// sum's name ([`Expander::multiple_of_a_name`]), values numbered against earlier norms
    /// ([`Expander::shorter_equal`]), …, and with [`Refinements::WithContent`] names without
    /// their rational content — and whether one changed anything.
    refinements: Refinements,
    refined: bool,
    /// The squared norms (`scalar(v · reverse(v))`) of the values bound so far, short ones
    /// only, each as simple as value numbering made it: what a later norm may equal.
    norms: Vec<Polynomial>,
    /// Sums proved equal to shorter polynomials: `(sum, shorter)`.
    known_sums: Vec<(Polynomial, Polynomial)>,
    /// The `let` being evaluated (for the choices reported).
    current_let: String,
    origin: Origin,
}

/// Where the block's coordinates are measured from (`crate::origin`).
enum Origin {
    /// The Rust inputs' origin.
    Absolute,
    /// From the first point, once one is made.
    Pending,
    /// From this point.
    At(Vec<Polynomial>),
}

/// How many times `expr` reads the name `name`.
fn reads(expr: &Expr, name: &str) -> usize {
    match &expr.kind {
        ExprKind::Name(ident) => usize::from(ident == name),
        ExprKind::Number(_) | ExprKind::RustValue(_) => 0,
        ExprKind::Negate(inner) => reads(inner, name),
        ExprKind::Binary(_, left, right) => reads(left, name) + reads(right, name),
        ExprKind::Call(_, arguments) => arguments.iter().map(|a| reads(a, name)).sum(),
    }
}

/// How often `name` is read by `statements` and then `tail`, up to a `let` that rebinds it.
fn uses_after(name: &str, statements: &[Let], tail: &[Expr]) -> usize {
    let mut count = 0;
    for later in statements {
        count += reads(&later.value, name);
        if later.name == name {
            return count;
        }
    }
    count + tail.iter().map(|t| reads(t, name)).sum::<usize>()
}

/// Which of the naming refinements that do not always pay an expansion uses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Refinements {
    /// None: the plain expansion.
    Off,
    /// Norm numbering, a sum's multiples named through its name, products as one number.
    On,
    /// Those, and a named sum's rational content taken out of the name.
    WithContent,
}

/// Evaluates a parsed block; with `refinements`, a sum's multiple by inputs is named as the
/// multiple of the sum's name (see [`Expander::cut`]), values are numbered against the
/// norms of earlier ones ([`Expander::shorter_equal`]), products of calls are named, and a
/// product divides once (and with [`Refinements::WithContent`], names lose their rational
/// content). Also says whether a refinement changed
/// anything: they usually make the code cheaper, not always, so the pipeline compares.
///
/// With `local_origin`, the block's points are taken relative to its first point and its values
/// moved back at the end (`crate::origin`; only for blocks `origin::eligible` accepts).
pub fn expand(block: &Block, refinements: Refinements, local_origin: bool) -> Result<(Expansion, bool), syn::Error> {
    let mut expander = Expander {
        origin: if local_origin { Origin::Pending } else { Origin::Absolute },
        atoms: Atoms::default(),
        inputs: Vec::new(),
        input_index: HashMap::new(),
        bindings: HashMap::new(),
        errors: Errors::default(),
        choices: Vec::new(),
        helpers: HashMap::new(),
        calls: Vec::new(),
        failed_helpers: Vec::new(),
        refinements,
        refined: false,
        norms: Vec::new(),
        known_sums: Vec::new(),
        current_let: String::new(),
    };
    for helper in &block.helpers {
        expander.helpers.insert(helper.name.to_string(), helper);
    }
    expander.statements(&block.statements, &block.tail, "");
    let mut outputs = Vec::new();
    for value in &block.tail {
        if let Some(output) = expander.evaluate_tail(value) {
            outputs.push(output);
        }
    }
    let Expander { atoms, inputs, mut errors, choices, refined, .. } = expander;
    if outputs.len() != block.tail.len() && errors.is_empty() {
        // A failed value always reports why; this only guards against a silent failure.
        errors.spanned(&block.tail_tokens, "the block's value could not be computed");
    }
    errors.into_result()?;
    Ok((Expansion { atoms, inputs, outputs, tuple: block.tail.len() > 1, choices }, refined))
}

impl Expander<'_> {
    /// Whether any refinement is on.
    fn refining(&self) -> bool {
        self.refinements != Refinements::Off
    }

    /// Binds a block's (or a helper body's) `let`s in order; `scope` prefixes the names in
    /// the reported choices (`helper::name`).
    fn statements(&mut self, statements: &[Let], tail: &[Expr], scope: &str) {
        for (i, statement) in statements.iter().enumerate() {
            let name = statement.name.to_string();
            if !matches!(blade::lookup(&name), Lookup::NotABlade) {
                self.errors.spanned(&statement.name, format!("`{name}` is a blade name and cannot be rebound"));
                continue;
            }
            self.current_let = format!("{scope}{name}");
            let binding = self.evaluate_let(statement.ty.as_ref(), &statement.value);
            let uses = uses_after(&name, &statements[i + 1..], tail);
            self.bind(name, binding, uses, scope);
        }
    }

    /// Binds a name to a `let`'s value (or a helper's parameter to its argument), named and
    /// reduced as every `let` is.
    fn bind(&mut self, name: String, binding: Binding, uses: usize, scope: &str) {
        let shown = format!("{scope}{name}");
        let binding = match binding {
            // Large coefficients are named once, here, so every later use shares the temporaries.
            Binding::Value { value, ty } => {
                let value = self.value_numbered(&shown, value);
                // A value read once gains nothing from naming its two-term sums: its one use
                // expands them, and the dependency chain is shorter.
                let terms = if uses <= 1 { ONCE_TERMS } else { LET_TERMS };
                let (value, named) = self.bounded(value, terms);
                let value = self.products_named(value);
                if !named.is_empty() {
                    self.choices.push(format!(
                        "`{shown}`: the sum{} in {} named (computed once, then multiplied as a number)",
                        if named.len() == 1 { "" } else { "s" },
                        named.join(" ")
                    ));
                }
                self.learn_null_fact(&shown, &value);
                self.learn_norm(&value);
                Binding::Value { value, ty }
            }
            Binding::Poisoned => Binding::Poisoned,
        };
        self.bindings.insert(name, binding);
    }

    fn evaluate_let(&mut self, ty: Option<&Ident>, value: &Expr) -> Binding {
        let Some(ty) = ty else {
            return match self.evaluate(value) {
                Some(value) => Binding::Value { value, ty: None },
                None => Binding::Poisoned,
            };
        };
        let Some(named) = self.named_type(ty) else {
            self.evaluate(value);
            return Binding::Poisoned;
        };
        // `let s: DualSphere = s_rust;` with `s_rust` from Rust: a typed input.
        if let ExprKind::Name(name) = &value.kind {
            let text = name.to_string();
            if !self.bindings.contains_key(&text) && matches!(blade::lookup(&text), Lookup::NotABlade) {
                return match self.input(name.to_token_stream(), Some(name), named) {
                    Some(value) => Binding::Value { value, ty: Some(named) },
                    None => Binding::Poisoned,
                };
            }
        }
        let Some(result) = self.evaluate(value) else {
            return Binding::Poisoned;
        };
        if let Err(message) = infer::check_typed_let(named, &result, &self.atoms) {
            self.errors.spanned(&value.tokens, message);
        }
        Binding::Value { value: result, ty: Some(named) }
    }

    fn evaluate_tail(&mut self, value: &Expr) -> Option<Output> {
        let declared = match &value.kind {
            ExprKind::Name(name) => match self.bindings.get(&name.to_string()) {
                Some(Binding::Value { ty, .. }) => *ty,
                _ => None,
            },
            _ => None,
        };
        let result = self.evaluate(value)?;
        let result = match (&self.origin, declared) {
            (Origin::At(origin), declared) => {
                let result = origin::moved_back(&result, origin, &self.atoms);
                // Moved back, a value fits its type again (the block's expansion from the
                // Rust origin checked it); checked all the same, so that a type only the
                // translated value fits is an error and that expansion is used.
                if let Some(Err(message)) = declared.map(|ty| infer::check_fits(ty, &result, &self.atoms)) {
                    self.errors.spanned(&value.tokens, message);
                    return None;
                }
                result
            }
            _ => result,
        };
        let ty = match declared.or_else(|| infer::narrowest(&result, &self.atoms)) {
            Some(ty) => ty,
            None => {
                self.errors.spanned(
                    &value.tokens,
                    format!(
                        "no named type holds this value (blades {}); bind it with a typed let, \
                         `let m: Multivector = …;`, and return `m`",
                        infer::blade_names(&result).join(" ")
                    ),
                );
                return None;
            }
        };
        Some(Output { ty, fields: ty.output_fields(&result) })
    }

    /// The named type `ty` names, or an error on it listing the types.
    fn named_type(&mut self, ty: &Ident) -> Option<&'static NamedType> {
        let named = types::named_type(&ty.to_string());
        if named.is_none() {
            let known: Vec<&str> = types::NAMED_TYPES.iter().map(|t| t.name).collect();
            self.errors.spanned(ty, format!("unknown cga! type `{ty}`; the types are {}", known.join(", ")));
        }
        named
    }

    /// Registers (or finds) a Rust input and returns its symbolic value.
    fn input(&mut self, argument: TokenStream, ident: Option<&Ident>, ty: &'static NamedType) -> Option<Multivector> {
        let key = argument.to_string();
        if let Some(helper) = self.calls.last() {
            self.errors.spanned(
                &argument,
                format!(
                    "the helper `{helper}` reads `{key}`, which is not one of its parameters: a helper sees \
                     its parameters, its `let`s, blades and other helpers; pass `{key}` in as a parameter"
                ),
            );
            return None;
        }
        let index = match self.input_index.get(&key) {
            Some(&index) => {
                let existing = self.inputs[index].ty;
                if existing.name != ty.name {
                    self.errors.spanned(
                        &argument,
                        format!(
                            "`{key}` is read as a {} here but as a {} earlier in the block",
                            ty.name, existing.name
                        ),
                    );
                    return None;
                }
                index
            }
            None => {
                let index = self.inputs.len();
                let param = match ident {
                    Some(ident) => ident.clone(),
                    None => format_ident!("input_{}", index),
                };
                self.inputs.push(Input { param, argument, ty });
                self.input_index.insert(key, index);
                index
            }
        };
        Some(self.inputs[index].ty.input_value(index, &mut self.atoms))
    }

    fn evaluate(&mut self, expr: &Expr) -> Option<Multivector> {
        let value = match &expr.kind {
            ExprKind::Number(value) => Multivector::scalar(Polynomial::constant(*value)),
            ExprKind::Name(name) => return self.name(name),
            ExprKind::RustValue(place) => return self.input(place.to_token_stream(), None, types::scalar_type()),
            ExprKind::Negate(inner) => self.evaluate(inner)?.neg(),
            ExprKind::Binary(op, left, right) => {
                let (left_value, right_value) = (self.evaluate(left), self.evaluate(right));
                let (left_value, right_value) = (left_value?, right_value?);
                self.binary(*op, (left_value, left), (right_value, right))?
            }
            ExprKind::Call(name, arguments) => self.call(name, arguments, expr)?,
        };
        // Names whose definitions cancel (or divide away) are expanded back, named divisors
        // cancel against the sums they divide, and then coefficients that are 0 only through a
        // named temporary's definition are dropped: the checks and the code see the reduced
        // coefficients and the exact blade set through names too.
        let value = self.cancelling_names(self.divided_names(value));
        let value = value.map(|_, p| {
            let p = p.cancel_named_divisors(&self.atoms);
            if identity::is_zero(&p, &self.atoms) {
                Polynomial::zero()
            } else {
                p
            }
        });
        if value.has_overflow() {
            self.errors.spanned(
                &expr.tokens,
                "the exact rational arithmetic of this expression's constants overflowed; \
                 pass the long constants in as Rust variables",
            );
            return None;
        }
        Some(value)
    }

    fn name(&mut self, name: &Ident) -> Option<Multivector> {
        let text = name.to_string();
        match self.bindings.get(&text) {
            Some(Binding::Value { value, .. }) => return Some(value.clone()),
            Some(Binding::Poisoned) => return None,
            None => {}
        }
        match blade::lookup(&text) {
            Lookup::Blade(blade) => Some(blade.value()),
            Lookup::Invalid(message) => {
                self.errors.spanned(name, message);
                None
            }
            Lookup::NotABlade => self.input(name.to_token_stream(), Some(name), types::scalar_type()),
        }
    }

    fn product(&mut self, left: Multivector, right: Multivector, kind: Product) -> Multivector {
        let (left, right) = (self.bounded(left, CUT_TERMS).0, self.bounded(right, CUT_TERMS).0);
        left.product(&right, kind, &self.atoms)
    }

    fn binary(
        &mut self,
        op: BinaryOp,
        (left, left_expr): (Multivector, &Expr),
        (right, right_expr): (Multivector, &Expr),
    ) -> Option<Multivector> {
        Some(match op {
            BinaryOp::Add => left.add(&right),
            BinaryOp::Subtract => left.sub(&right),
            BinaryOp::Geometric => self.product(left, right, Product::Geometric),
            BinaryOp::Outer => self.product(left, right, Product::Outer),
            BinaryOp::LeftContraction => self.product(left, right, Product::LeftContraction),
            BinaryOp::RightContraction => self.product(left, right, Product::RightContraction),
            BinaryOp::Inner => self.product(left, right, Product::Inner),
            BinaryOp::Meet => {
                for (value, expr) in [(&left, left_expr), (&right, right_expr)] {
                    if value.terms().all(|(mask, _)| mask == 0) {
                        self.errors.spanned(
                            &expr.tokens,
                            "`&` (the meet) needs blades of grade 1 or more on both sides; this side is a scalar",
                        );
                        return None;
                    }
                }
                let (left, right) = (left.dual(&self.atoms), right.dual(&self.atoms));
                self.product(left, right, Product::Outer).undual(&self.atoms)
            }
            BinaryOp::Divide => {
                let divisor = self.scalar_argument(&right, "`/`", right_expr)?;
                self.divide(left, divisor, right_expr)?
            }
        })
    }

    fn scalar_argument(&mut self, value: &Multivector, what: &str, expr: &Expr) -> Option<Polynomial> {
        match infer::require_scalar(value, what) {
            Ok(scalar) => Some(scalar),
            Err(message) => {
                self.errors.spanned(&expr.tokens, message);
                None
            }
        }
    }

    fn divide(&mut self, value: Multivector, divisor: Polynomial, divisor_expr: &Expr) -> Option<Multivector> {
        if divisor.is_zero() {
            self.errors.spanned(&divisor_expr.tokens, "division by a value that is exactly 0");
            return None;
        }
        // With the refinements, a product of several values divides as one name: one division
        // (`1/(L1·L2)`), not one per factor.
        let product = self.refining()
            && divisor.as_single_term().is_some_and(|(m, _)| m.len() >= 2 && m.iter().all(|&(_, e)| e > 0));
        self.refined |= product;
        let inverse = match divisor.single_term_recip().filter(|_| !product) {
            Some(inverse) => inverse,
            None => {
                // divisor = c · t, so 1/divisor = t⁻¹ / c.
                let (atom, scale) = self.scaled_temporary(&divisor)?;
                Polynomial::term(vec![(atom, -1)], scale.recip()?)
            }
        };
        Some(value.scale(&inverse, &self.atoms))
    }
}

//! Syntax tree → sparse symbolic multivectors. Every name is evaluated once to a
//! [`Multivector`] whose coefficients are polynomials over the Rust inputs, so zero terms
//! vanish exactly and the checks of [`crate::infer`] see the true blade sets.

use std::collections::HashMap;

use proc_macro2::TokenStream;
use quote::{format_ident, ToTokens};
use syn::Ident;

use crate::algebra::{Multivector, Product};
use crate::blade::{self, Lookup, NullBlade};
use crate::errors::Errors;
use crate::functions::{self, Builtin, ScalarFunction};
use crate::identity;
use crate::infer;
use crate::origin;
use crate::parse::{BinaryOp, Block, Expr, ExprKind, Helper, Let};
use crate::polynomial::{Atom, AtomId, Atoms, Monomial, Polynomial, Rational};
use crate::types::{self, NamedType};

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

/// The longest squared norm kept for value numbering (short ones are the ones worth finding
/// again: a plane through the origin's `x² + y²`).
const NORM_TERMS: usize = 4;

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

/// `up(x) = x + ½|x|² einf + e0`.
pub fn up(coordinates: &[Polynomial], atoms: &Atoms) -> Multivector {
    let square = coordinates.iter().fold(Polynomial::zero(), |acc, c| acc.add(&c.mul(c, atoms)));
    let mut null = vec![
        (NullBlade::ORIGIN, Polynomial::constant(Rational::ONE)),
        (NullBlade::INFINITY, square.scale(Rational::new(1, 2))),
    ];
    for (i, c) in coordinates.iter().enumerate() {
        null.push((NullBlade { euclidean: 1 << i, ..NullBlade::SCALAR }, c.clone()));
    }
    blade::from_null_basis(null)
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

impl<'a> Expander<'a> {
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
                // expands them, and the chain is shorter so (the ik block's elbow direction:
                // named, the f32 solve took 34 ns instead of 31).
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

    /// A call of a helper: its arguments checked against its parameters' types, its body
    /// evaluated in a scope of its own (the parameters, its `let`s, blades and other helpers),
    /// its value checked against its result type. Errors in the body point into the helper.
    fn call_helper(&mut self, helper: &'a Helper, arguments: &[Expr], call: &Expr) -> Option<Multivector> {
        let name = helper.name.to_string();
        if let Some(start) = self.calls.iter().position(|c| *c == name) {
            let cycle: Vec<&str> = self.calls[start..].iter().map(String::as_str).chain([name.as_str()]).collect();
            self.errors.spanned(
                &call.tokens,
                format!(
                    "`{name}` calls itself ({}): a helper is expanded inline at compile time, so the \
                     recursion would never end; write the steps out, or loop in Rust around the block",
                    cycle.join(" → ")
                ),
            );
            return None;
        }
        if self.failed_helpers.contains(&name) {
            return None; // its errors are reported once, at the first call
        }
        if arguments.len() != helper.parameters.len() {
            let parameters: Vec<String> = helper.parameters.iter().map(|(p, ty)| format!("{p}: {ty}")).collect();
            self.errors.spanned(
                &call.tokens,
                format!(
                    "`{name}` takes {} argument(s) ({}), but {} were given",
                    parameters.len(),
                    parameters.join(", "),
                    arguments.len()
                ),
            );
            return None;
        }
        let mut scope = Vec::new();
        let mut complete = true;
        for ((parameter, ty), argument) in helper.parameters.iter().zip(arguments) {
            let value = self.evaluate(argument);
            let Some(named) = self.named_type(ty) else {
                complete = false;
                continue;
            };
            let Some(value) = value else {
                complete = false;
                continue;
            };
            if let Err(message) = infer::check_typed_let(named, &value, &self.atoms) {
                self.errors.spanned(&argument.tokens, format!("`{name}`'s parameter `{parameter}`: {message}"));
                complete = false;
            }
            scope.push((parameter.to_string(), Binding::Value { value, ty: Some(named) }));
        }
        if !complete {
            return None;
        }
        let errors_before = self.errors.len();
        let outer = std::mem::take(&mut self.bindings);
        self.calls.push(name.clone());
        let prefix = format!("{name}::");
        let body = &helper.body;
        // A parameter is a `let` of its argument: named and reduced the same way, so a call
        // costs what its body written inline costs.
        for (parameter, binding) in scope {
            let uses = uses_after(&parameter, &body.statements, &body.tail);
            self.bind(parameter, binding, uses, &prefix);
        }
        self.statements(&body.statements, &body.tail, &prefix);
        let result = self.evaluate(&body.tail[0]);
        self.calls.pop();
        self.bindings = outer;
        let result = match (result, self.named_type(&helper.output)) {
            (Some(result), Some(output)) => match infer::check_typed_let(output, &result, &self.atoms) {
                Ok(()) => Some(result),
                Err(message) => {
                    self.errors.spanned(&body.tail_tokens, format!("the value of `{name}`: {message}"));
                    None
                }
            },
            _ => None,
        };
        if self.errors.len() > errors_before {
            self.failed_helpers.push(name);
        }
        result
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

    /// Cuts coefficients too large to multiply symbolically into named temporaries. The
    /// coefficients are the null basis' (`e0`, `einf`, …), so a constant `e0` stays a constant
    /// and a point or sphere keeps its type through a cut.
    /// Returns the value and the (null) blades whose coefficients were named.
    fn bounded(&mut self, value: Multivector, terms: usize) -> (Multivector, Vec<String>) {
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
    fn products_named(&mut self, value: Multivector) -> Multivector {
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
    fn value_numbered(&mut self, name: &str, value: Multivector) -> Multivector {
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
    /// The same fact from a known non-zero norm (a rotated vector keeps its length) was tried
    /// and dropped: it saved 3 of the paper's listing's 122 multiplications, and made f32 NaN
    /// poses more frequent (9 against 6 in 100 000) — a normalisation is most accurate with the
    /// norm of the rounded vector it divides.
    fn learn_null_fact(&mut self, name: &str, value: &Multivector) {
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
    fn learn_norm(&mut self, value: &Multivector) {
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
    fn simplest_value(&mut self, p: Polynomial) -> Polynomial {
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
    fn cut(&mut self, p: &Polynomial) -> Polynomial {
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
    fn scaled_temporary(&mut self, p: &Polynomial) -> Option<(AtomId, Rational)> {
        let (_, first) = p.terms().next()?;
        // With the content refinement, the whole rational content comes out (`½a − b` is ½ · (a − 2b)), so
        // constants around the name meet: (1 + ½t)/2 is ½ + ¼t.
        let scale = if self.refinements == Refinements::WithContent { p.content().unwrap_or(first) } else { first };
        let inverse = scale.recip()?;
        Some((self.atoms.intern(Atom::Cut(p.scale(inverse))), scale))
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

    /// A sum of named values whose definitions cancel is better expanded: `t₁ + t₂` with
    /// `t₁ = ½(d² − L2²)`, `t₂ = ½(L2² + δ)` is `½(d² + δ)` — fewer operations, and `L2²`
    /// is not added and taken away in floating point. Each coefficient's linear named terms
    /// are replaced by their definitions where some cancel and the result is no longer.
    fn cancelling_names(&self, value: Multivector) -> Multivector {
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
    fn divided_names(&self, value: Multivector) -> Multivector {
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

    fn call(&mut self, name: &Ident, arguments: &[Expr], call: &Expr) -> Option<Multivector> {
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
            Builtin::Up => {
                let coordinates = if values.len() == 3 {
                    let mut coordinates = Vec::new();
                    for (value, expr) in values.iter().zip(arguments) {
                        coordinates.push(self.scalar_argument(value, "`up(x, y, z)`", expr)?);
                    }
                    coordinates
                } else {
                    let vector = types::named_type("Vector")?;
                    if let Err(message) = infer::check_fits(vector, &x, &self.atoms) {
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
                        let differences: Vec<Polynomial> =
                            coordinates.iter().zip(origin).map(|(c, o)| c.sub(o)).collect();
                        differences.into_iter().map(|d| self.named(d)).collect()
                    }
                };
                up(&coordinates, &self.atoms)
            }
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
            Builtin::Inverse => {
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
                self.divide(x.reverse(), norm, argument)?
            }
            // Answered above, from its unevaluated arguments (k must be a literal).
            Builtin::Grade => return None,
            // Internal (`exp`'s tolerance): no row of the table names it.
            Builtin::Scalar(ScalarFunction::Epsilon) => return None,
        })
    }

    /// `exp(x)`: of a scalar, `eˣ`; of a bivector `B`, in closed form from its decomposition
    /// into commuting parts `B = b₁ + b₂` (`b₁b₂ = b₂b₁`, each `bᵢ² = λᵢ` a scalar, so
    /// `exp(bᵢ) = C(λᵢ) + S(λᵢ) bᵢ` with `C(λ) = cosh √λ = cos √−λ` and
    /// `S(λ) = sinh √λ/√λ = sin √−λ/√−λ`). With `σ = ⟨B²⟩₀` and `W = ⟨B²⟩₄ = 2 b₁b₂`:
    ///
    /// - `W² = 0` (one part null, or `B` simple — rotations, translations, screws, boosts,
    ///   dilations, transversions): `λ = σ, 0`, and
    ///   `exp(B) = C(σ) + S(σ)(B + ½W) + G(σ) ½WB`, `G = (C − S)/λ`;
    /// - two rotations (`σ < 0 < W²`): from the sum and difference angles, with no division by
    ///   their difference, so an isoclinic rotation is no special case (see the code);
    /// - otherwise (at most one part is a boost, so `λ₁ − λ₂` is at least `|σ|`)
    ///   `λ₁,₂ = ½(σ ± √(σ² − W²))`, `b₁ = (λ₁B − ½WB)/(λ₁ − λ₂)`, `b₂ = B − b₁`,
    ///   `exp(B) = exp(b₁) exp(b₂)`; where `|W²| ≤ ε σ²` at run time (a translation through a
    ///   general bivector's layout) the one-null formula.
    ///
    /// Each function is its Taylor series near 0 (a `select`), so nothing is 0/0; where the
    /// sign of `λ` is known (a Euclidean rotation's `−θ²`, a dilation's `t²`) only that
    /// branch is computed.
    fn exp(&mut self, b: &Multivector, argument: &Expr) -> Option<Multivector> {
        if let Some(x) = b.as_scalar() {
            return Some(Multivector::scalar(match x.as_constant() {
                Some(c) if c.is_zero() => Polynomial::constant(Rational::ONE),
                _ => Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Exp, x))),
            }));
        }
        if b.terms().any(|(mask, _)| mask.count_ones() != 2) {
            let grades: std::collections::BTreeSet<u32> = b.terms().map(|(mask, _)| mask.count_ones()).collect();
            let grades: Vec<String> = grades.iter().map(u32::to_string).collect();
            self.errors.spanned(
                &argument.tokens,
                format!(
                    "`exp` needs a scalar or a bivector (grade 2), but this value has grade{} {}; the blades are {}",
                    if grades.len() == 1 { "" } else { "s" },
                    grades.join(" and "),
                    infer::blade_names(b).join(" ")
                ),
            );
            return None;
        }
        let half = Polynomial::constant(Rational::new(1, 2));
        let square = self.product(b.clone(), b.clone(), Product::Geometric);
        let sigma = square.coefficient(0);
        let w = square.grade_part(4);
        let w_square = self.product(w.clone(), w.clone(), Product::Scalar).coefficient(0);
        let w_b = self.product(w.clone(), b.clone(), Product::Geometric);
        let scalar = |p: &Polynomial| Multivector::scalar(p.clone());
        // One part null (W² = 0): exact for every simple bivector and every screw.
        let [c, s, g] = self.even_functions(&sigma, [Even::C, Even::S, Even::G], argument)?;
        let moved = b.add(&w.scale(&half, &self.atoms));
        let one_null =
            scalar(&c).add(&moved.scale(&s, &self.atoms)).add(&w_b.scale(&g.mul(&half, &self.atoms), &self.atoms));
        if identity::is_zero(&w_square, &self.atoms) {
            return Some(one_null);
        }
        let w_square = self.cut(&w_square);
        let max = |this: &mut Self, a: Polynomial, b: Polynomial| {
            Polynomial::atom(this.atoms.intern(Atom::Call(ScalarFunction::Max, vec![a, b])))
        };
        let min = |this: &mut Self, a: Polynomial, b: Polynomial| {
            Polynomial::atom(this.atoms.intern(Atom::Call(ScalarFunction::Min, vec![a, b])))
        };

        // Two rotations (λ₁, λ₂ < 0: σ < 0 < W²), by θ₁ and θ₂ about commuting planes, from the
        // sum and difference angles θ± = θ₁ ± θ₂ (θ±² = −σ ± r, r = √W² = 2θ₁θ₂): with
        // C± = cos θ±, S± = sin θ±/θ±,
        // exp(B) = ½(C₋ + C₊) + ½(S₊ + S₋) B − ½(S₊ − S₋)/r · WB + ½(C₋ − C₊)/r · W.
        // No division by θ₁ − θ₂, so two equal angles (an isoclinic rotation) are no special case.
        let positive_w_square = max(self, w_square.clone(), Polynomial::zero());
        let r = self.sqrt(positive_w_square, argument)?;
        let lambda_plus = sigma.sub(&r);
        let lambda_minus = min(self, sigma.add(&r), Polynomial::zero());
        let [c_plus, s_plus] = self.even_functions(&lambda_plus, [Even::C, Even::S], argument)?;
        let [c_minus, s_minus] = self.even_functions(&lambda_minus, [Even::C, Even::S], argument)?;
        let inverse_r = r.single_term_recip()?;
        let elliptic = scalar(&c_minus.add(&c_plus).mul(&half, &self.atoms))
            .add(&b.scale(&s_plus.add(&s_minus).mul(&half, &self.atoms), &self.atoms))
            .sub(&w_b.scale(&s_plus.sub(&s_minus).mul(&half, &self.atoms).mul(&inverse_r, &self.atoms), &self.atoms))
            .add(&w.scale(&c_minus.sub(&c_plus).mul(&half, &self.atoms).mul(&inverse_r, &self.atoms), &self.atoms));

        // Otherwise λ₁ < 0 < λ₂ or one of them 0 (in this signature at most one part is a boost),
        // so λ₁ − λ₂ = ±√Δ is at least |σ|: λ₁,₂ = ½(σ ± √Δ), Δ = σ² − W², the larger in size
        // first and λ₂ = (W²/4)/λ₁ without cancellation, b₁ = (λ₁B − ½WB)/(λ₁ − λ₂),
        // b₂ = B − b₁, exp(B) = exp(b₁) exp(b₂).
        let discriminant = sigma.mul(&sigma, &self.atoms).sub(&w_square);
        let discriminant = self.cut(&discriminant);
        let clamped = max(self, discriminant, Polynomial::zero());
        let root = self.sqrt(clamped, argument)?;
        let sign = match known_sign(&sigma, &self.atoms) {
            Some(sign) => Polynomial::constant(Rational::integer(sign)),
            None => Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Signum, sigma.clone()))),
        };
        let signed_root = sign.mul(&root, &self.atoms);
        let lambda_1 = self.cut(&sigma.add(&signed_root).mul(&half, &self.atoms));
        let lambda_2 = w_square.scale(Rational::new(1, 4)).mul(&lambda_1.single_term_recip()?, &self.atoms);
        let lambda_2 = self.cut(&lambda_2);
        let first = b.scale(&lambda_1, &self.atoms).sub(&w_b.scale(&half, &self.atoms));
        let first = self.divide(first, signed_root, argument)?;
        let first = self.named_coefficients(&first);
        let second = b.sub(&first);
        let [c1, s1] = self.even_functions(&lambda_1, [Even::C, Even::S], argument)?;
        let [c2, s2] = self.even_functions(&lambda_2, [Even::C, Even::S], argument)?;
        let exp_1 = scalar(&c1).add(&first.scale(&s1, &self.atoms));
        let exp_2 = scalar(&c2).add(&second.scale(&s2, &self.atoms));
        let decomposed = self.product(exp_1, exp_2, Product::Geometric);

        // W² negligible (|W²| ≤ ε σ², both 0 for a translation): the one-null formula, exact
        // to rounding there, where the decomposition would divide 0 by 0.
        let epsilon = Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Epsilon, Vec::new())));
        let size = self.abs(w_square.clone());
        let negligible = sigma.mul(&sigma, &self.atoms).mul(&epsilon, &self.atoms).sub(&size);
        let both_rotations = min(self, sigma.neg(), w_square);
        let general = self.select_values(&both_rotations, &elliptic, &decomposed);
        Some(self.select_values(&negligible, &one_null, &general))
    }

    /// `select(c, a, b)` blade by blade (`a` where `c ≥ 0`).
    fn select_values(&mut self, c: &Polynomial, a: &Multivector, b: &Multivector) -> Multivector {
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

    /// The entire functions of `λ` that `exp` is built of (see [`Even`]), each a `select`
    /// between its closed form (trigonometric for `λ < 0`, hyperbolic for `λ > 0`, from one
    /// `u = √|λ|`) and its Taylor series for `|λ| < ¼` (8 terms: error below 1e-17 relative).
    fn even_functions<const N: usize>(
        &mut self,
        lambda: &Polynomial,
        wanted: [Even; N],
        argument: &Expr,
    ) -> Option<[Polynomial; N]> {
        if lambda.is_zero() {
            return Some(wanted.map(|f| Polynomial::constant(f.series_coefficient(0))));
        }
        let sign = known_sign(lambda, &self.atoms);
        let lambda = if lambda.len() > 1 { self.cut(lambda) } else { lambda.clone() };
        let size = match sign {
            Some(1) => lambda.clone(),
            Some(_) => lambda.neg(),
            None => self.abs(lambda.clone()),
        };
        let u = self.sqrt(size.clone(), argument)?;
        let inverse_u = u.single_term_recip()?;
        let inverse_lambda = lambda.single_term_recip()?;
        let half = Rational::new(1, 2);
        let [cos, sin] = match sign {
            Some(1) => [Polynomial::zero(), Polynomial::zero()],
            _ => [ScalarFunction::Cos, ScalarFunction::Sin]
                .map(|f| Polynomial::atom(self.atoms.intern(Atom::call(f, u.clone())))),
        };
        let (c, s) = {
            let trig = (cos.clone(), sin.mul(&inverse_u, &self.atoms));
            if sign == Some(-1) {
                trig
            } else {
                let e = Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Exp, u.clone())));
                let inverse_e = e.single_term_recip()?;
                let cosh = e.add(&inverse_e).scale(half);
                let sinhc = e.sub(&inverse_e).scale(half).mul(&inverse_u, &self.atoms);
                match sign {
                    Some(_) => (cosh, sinhc),
                    None => {
                        let pick = |this: &mut Self, a: Polynomial, b: Polynomial| {
                            Polynomial::atom(
                                this.atoms.intern(Atom::Call(ScalarFunction::Select, vec![lambda.clone(), a, b])),
                            )
                        };
                        let c = pick(self, cosh, trig.0);
                        let s = pick(self, sinhc, trig.1);
                        (c, s)
                    }
                }
            }
        };
        let mut values = Vec::new();
        for f in wanted {
            let direct = match f {
                Even::C => c.clone(),
                Even::S => s.clone(),
                Even::G => c.sub(&s).mul(&inverse_lambda, &self.atoms),
            };
            values.push(self.near_zero_by_series(f, &lambda, &size, direct));
        }
        values.try_into().ok()
    }

    /// `f(λ)`: its closed form `direct`, or where `|λ| = size < ¼` (where the closed form
    /// cancels in floating point) its Taylor series, 8 terms (error below 1e-17 relative).
    fn near_zero_by_series(
        &mut self,
        f: Even,
        lambda: &Polynomial,
        size: &Polynomial,
        direct: Polynomial,
    ) -> Polynomial {
        let mut series = Polynomial::zero();
        let mut power = Polynomial::constant(Rational::ONE);
        for k in 0..8 {
            series = series.add(&power.scale(f.series_coefficient(k)));
            power = power.mul(lambda, &self.atoms);
        }
        let near = size.sub(&Polynomial::constant(Rational::new(1, 4)));
        Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Select, vec![near, direct, series])))
    }

    /// `s = sin θ/θ = S(−θ²)` and `g = (θ cos θ − sin θ)/θ³ = −G(−θ²)` of the atom `θ`, given
    /// `sin θ` (the logarithm knows it), each from its Taylor series near 0 as in
    /// [`Self::even_functions`].
    fn sinc_and_g(&mut self, theta: &Polynomial, sin: &Polynomial) -> (Polynomial, Polynomial) {
        let cos = Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Cos, theta.clone())));
        let theta_squared = theta.mul(theta, &self.atoms);
        let lambda = theta_squared.neg();
        let inverse_theta = theta.single_term_recip().unwrap_or_default();
        let sinc = sin.mul(&inverse_theta, &self.atoms);
        // G = (C − S)/λ = (sin θ/θ − cos θ)/θ².
        let g_direct = sinc.sub(&cos).mul(&inverse_theta.mul(&inverse_theta, &self.atoms), &self.atoms);
        let s = self.near_zero_by_series(Even::S, &lambda, &theta_squared, sinc);
        let g = self.near_zero_by_series(Even::G, &lambda, &theta_squared, g_direct).neg();
        (s, g)
    }

    /// `log(m)` of a unit motor `m` (a rotor, a translator, or their product), the inverse of
    /// [`Self::exp`] on its principal branch (the rotation's angle in [0, π], `m` taken with
    /// a non-negative scalar part): from `m = cos θ + ½Q s + B (s − ½Q g)`, the Euclidean part
    /// is `s B_e` with `s θ = sin θ = |s B_e|`, so `θ = atan2(|⟨m⟩₂ₑ|, ⟨m⟩₀)`, `B_e = ⟨m⟩₂ₑ / s`,
    /// `Q = 2⟨m⟩₄ / s`, and the translation part `einf ∧ t = (⟨m⟩₂ − ⟨m⟩₂ₑ + ½ g ⟨Q B_e⟩₂) / s`.
    fn log(&mut self, m: &Multivector, argument: &Expr) -> Option<Multivector> {
        let motor = types::named_type("Motor")?;
        if let Err(message) = infer::check_fits(motor, m, &self.atoms) {
            self.errors.spanned(
                &argument.tokens,
                format!("`log` needs a motor (a rotor, translator or their product): {message}"),
            );
            return None;
        }
        // The principal branch: the same motion with w ≥ 0.
        let w = m.coefficient(0);
        let m = if w.as_constant().is_some_and(|c| !c.is_negative()) {
            m.clone()
        } else {
            m.map(|_, c| {
                Polynomial::atom(
                    self.atoms.intern(Atom::Call(ScalarFunction::Select, vec![w.clone(), c.clone(), c.neg()])),
                )
            })
        };
        let w = m.coefficient(0);
        let rotation = Multivector::from_terms(
            m.terms().filter(|&(mask, _)| mask < 8 && mask.count_ones() == 2).map(|(k, p)| (k, p.clone())),
        );
        let translation = m.grade_part(2).sub(&rotation);
        if rotation.terms().next().is_none() {
            // A translator w (1 + ½ einf t): its log is ½ einf t.
            let inverse_w = match w.single_term_recip() {
                Some(inverse) => inverse,
                None => return self.divide(translation, w, argument),
            };
            return Some(translation.scale(&inverse_w, &self.atoms));
        }
        let sin_squared = rotation.product(&rotation, Product::Scalar, &self.atoms).coefficient(0).neg();
        let sin = self.sqrt(sin_squared, argument)?;
        let theta = Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Atan2, vec![sin.clone(), w])));
        let (s, g) = self.sinc_and_g(&theta, &sin);
        let inverse_s = s.single_term_recip()?;
        let euclidean = rotation.scale(&inverse_s, &self.atoms);
        let q_half = m.grade_part(4).scale(&inverse_s, &self.atoms);
        let correction =
            self.product(q_half, euclidean.clone(), Product::Geometric).grade_part(2).scale(&g, &self.atoms);
        let moving = translation.add(&correction).scale(&inverse_s, &self.atoms);
        Some(euclidean.add(&moving))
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

    /// Every coefficient as a named temporary (see [`Self::named`]).
    /// `cut(x)`: every coefficient in the null basis named (constants and single atoms stay),
    /// so `cut(up(x, y, z))` is still a point with `e0 = 1`.
    fn named_coefficients(&mut self, x: &Multivector) -> Multivector {
        let coefficients: Vec<_> = blade::to_null_basis(x).into_iter().collect();
        blade::from_null_basis(coefficients.into_iter().map(|(b, p)| (b, self.named(p))).collect::<Vec<_>>())
    }

    /// A polynomial as a named temporary, unless it already is a single atom or constant.
    fn named(&mut self, p: Polynomial) -> Polynomial {
        match p.as_single_term() {
            Some((monomial, _)) if monomial.len() <= 1 => p,
            _ if p.is_zero() => p,
            // Named as is (no scale pulled out), so its uses carry no constant factor.
            _ => Polynomial::atom(self.atoms.intern(Atom::Cut(p))),
        }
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

    fn sqrt(&mut self, s: Polynomial, expr: &Expr) -> Option<Polynomial> {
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

    fn abs(&mut self, s: Polynomial) -> Polynomial {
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
}

/// The entire functions of `λ = b²` that `exp` of a bivector is built of.
#[derive(Clone, Copy)]
enum Even {
    /// `C(λ) = cosh √λ = Σ λᵏ/(2k)!`
    C,
    /// `S(λ) = sinh √λ / √λ = Σ λᵏ/(2k+1)!`
    S,
    /// `G(λ) = (C − S)/λ`
    G,
}

impl Even {
    /// The coefficient of `λᵏ` in the function's Taylor series.
    fn series_coefficient(self, k: i128) -> Rational {
        let inverse_factorial = |n: i128| Rational::new(1, (1..=n).product::<i128>());
        match self {
            Even::C => inverse_factorial(2 * k),
            Even::S => inverse_factorial(2 * k + 1),
            Even::G => inverse_factorial(2 * k + 2).sub(inverse_factorial(2 * k + 3)),
        }
    }
}

/// `1` where `p ≥ 0` for every real input, `-1` where `p ≤ 0`, `None` where the sign depends
/// on the inputs: every term of one sign, counting an even power, a named sum of known sign,
/// a square root, an `abs` and an `exp` as non-negative.
fn known_sign(p: &Polynomial, atoms: &Atoms) -> Option<i128> {
    fn atom_sign(atom: AtomId, atoms: &Atoms) -> Option<i128> {
        match atoms.definition(atom) {
            Atom::Cut(definition) => known_sign(definition, atoms),
            Atom::Call(ScalarFunction::Sqrt | ScalarFunction::Abs | ScalarFunction::Exp, _) => Some(1),
            _ => None,
        }
    }
    let mut sign = None;
    for (monomial, coefficient) in p.terms() {
        let mut term = if coefficient.is_negative() { -1 } else { 1 };
        for &(atom, exponent) in monomial {
            if exponent % 2 != 0 {
                term *= atom_sign(atom, atoms)?;
            }
        }
        if *sign.get_or_insert(term) != term {
            return None;
        }
    }
    sign
}

//! The `cga!` procedural macro: conformal geometric algebra written inline in Rust, checked
//! for grade errors and expanded to straight-line scalar arithmetic at compile time.
//!
//! Use it through `cga-core`, which re-exports it and defines the types it produces. The
//! pipeline is one module per stage, each a function the next one calls (`pipeline` below):
//!
//! ```text
//! tokens ─parse─▶ Block ─expand─▶ Expansion ─optimise─▶ Optimised ─emit─▶ Emitted
//!   (syn, spans kept)  (outputs as sparse        (one hash-consed     (let-bound scalar Rust,
//!                       multivectors of exact     graph of factored     its source text and
//!                       polynomials, the lets'    coefficients, 1/t     operation count)
//!                       sums named and reduced    from 1/√t, roots'
//!                       through the names; every  quotients as one
//!                       check on the way:         root, products'
//!                       `infer`)                  shared factors
//!                                                 once; operations
//!                                                 counted)
//! ```
//!
//! The symbolic half of the optimiser works while expanding, because its facts are made
//! there: `expand` names a `let`'s sums, cancels named divisors, numbers values modulo the
//! algebra (`identity::simpler_equal`, against earlier values' norms too) and learns a named
//! null vector's fact; `optimise` builds and factors the graph of what remains, with a
//! root's quotients by other roots as one root where that is cheaper, and re-associates
//! its products so that factors several of them share are multiplied once. Where the
//! refinements that do not always pay changed anything (norm numbering, a sum's multiples
//! named through its name, products as one number), the block is expanded again without
//! them, and with names' rational content taken out, and the cheapest graph kept. A block
//! that reads only points' coordinates through translation-covariant operations
//! (`origin::eligible`) is also run with its first point as the origin and its values moved
//! back, and that code kept where it costs at most a quarter more (`origin`).
//!
//! Before the stages, `modules` hands a block that says `use name;` to the `cga_module!`'s
//! macro, which pastes its helpers in and hands it back. Beside the stages: `errors` (every
//! error of a block, collected with its span), `origin` (the local origin's soundness rule
//! and translator), `identity`
//! (zero tests and value numbering through named values, by evaluation in a prime field),
//! `functions` (the one table of built-in functions), `infer` (blade sets and the typed-let
//! checks `expand` calls), and the algebra beneath: `polynomial` (exact symbolic
//! coefficients and their rewrite facts), `algebra` (the one product engine), `blade` (blade
//! names, null ↔ orthonormal basis) and `types` (the named types' layouts).
#![forbid(unsafe_code)]

mod algebra;
mod blade;
mod emit;
mod errors;
mod expand;
mod functions;
mod identity;
mod infer;
mod modules;
mod optimise;
mod origin;
mod parse;
mod polynomial;
mod types;

use expand::Refinements;
use proc_macro2::TokenStream;
use quote::quote;

/// Runs the pipeline; any input becomes code or `compile_error!`, never a panic.
fn pipeline(input: TokenStream) -> Result<emit::Emitted, syn::Error> {
    let block = parse::parse_block(input)?;
    let (expansion, graph) = best_expansion(&block, false)?;
    if origin::eligible(&block) {
        // From the first point (its own errors, a type only the translated values fit, leave
        // the expansion from the Rust origin in place). Kept where it costs at most a quarter
        // more: its digits are worth that (the raw coordinates' terms cancel where points are
        // far from the origin and close to each other).
        if let Ok((mut translated, translated_graph)) = best_expansion(&block, true) {
            let (cost, absolute) = (translated_graph.operations.cost(), graph.operations.cost());
            if 4 * cost <= 5 * absolute {
                translated.choices.push(format!(
                    "the points measured from the first one (differences named), the values moved back by its translator: {cost} operations (a division or call as four) against {absolute} from the Rust origin"
                ));
                return Ok(emit::emit(&translated, translated_graph));
            }
        }
    }
    Ok(emit::emit(&expansion, graph))
}

/// The block expanded and optimised, the cheapest of the refinements' variants.
fn best_expansion(
    block: &parse::Block,
    local_origin: bool,
) -> Result<(expand::Expansion, optimise::Optimised), syn::Error> {
    let (expansion, refined) = expand::expand(block, Refinements::On, local_origin)?;
    let graph = optimise::optimise(&expansion);
    // The refinements (values numbered against earlier norms, a sum's multiples named through
    // its name, products as one number; a named sum's rational content out of the name)
    // usually pay, not always: where one changed anything, the block is also expanded
    // without them and with the content out, and the cheapest code kept.
    if !refined {
        return Ok((expansion, graph));
    }
    let mut candidates = vec![(Refinements::On, expansion, graph)];
    for variant in [Refinements::Off, Refinements::WithContent] {
        let (expansion, _) = expand::expand(block, variant, local_origin)?;
        let graph = optimise::optimise(&expansion);
        candidates.push((variant, expansion, graph));
    }
    let costs: Vec<usize> = candidates.iter().map(|(_, _, graph)| graph.operations.cost()).collect();
    // The first of the cheapest (a tie keeps the refinements without the content).
    let best = (0..candidates.len()).min_by_key(|&i| (costs[i], i)).unwrap_or(0);
    let (variant, mut expansion, graph) = candidates.swap_remove(best);
    if costs.iter().any(|&c| c != costs[0]) {
        let name = match variant {
            Refinements::Off => "no refinements",
            Refinements::On => "the refinements (norm numbering, names' multiples, products as one number)",
            Refinements::WithContent => "the refinements, and names without their rational content,",
        };
        expansion.choices.push(format!(
            "{name} kept: {} operations (a division or call as four), against {} with the refinements, {} without, {} with the content out",
            costs[best], costs[0], costs[1], costs[2]
        ));
    }
    Ok((expansion, graph))
}

/// The pipeline behind a panic guard: an internal bug still becomes a compile error.
fn guarded(input: TokenStream) -> Result<emit::Emitted, syn::Error> {
    std::panic::catch_unwind(move || pipeline(input)).unwrap_or_else(|_| {
        Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            "internal error in cga! (please report it with this block)",
        ))
    })
}

/// The errors as `compile_error!`s in a block of type `!`, so several errors can stand in
/// expression position and no type error follows them.
pub(crate) fn compile_errors(error: &syn::Error) -> TokenStream {
    let errors = error.to_compile_error();
    quote!({ #errors ::core::unreachable!() })
}

fn expand_cga(input: TokenStream) -> TokenStream {
    if let Some(pasting) = modules::dispatch(&input, quote!(::cga_core::cga)) {
        return pasting;
    }
    match guarded(input) {
        Ok(emitted) => emitted.tokens,
        Err(error) => compile_errors(&error),
    }
}

fn expand_cga_expansion(input: TokenStream) -> TokenStream {
    if let Some(pasting) = modules::dispatch(&input, quote!(::cga_core::cga_expansion)) {
        return pasting;
    }
    match guarded(input) {
        Ok(emit::Emitted { source, choices, operations, .. }) => {
            let optimise::OperationCount {
                additions,
                multiplications,
                divisions,
                square_roots,
                negations,
                trigonometric,
                sign_functions,
                comparisons,
            } = operations;
            quote! {
                ::cga_core::Expansion {
                    source: #source,
                    choices: #choices,
                    operations: ::cga_core::OperationCount {
                        additions: #additions,
                        multiplications: #multiplications,
                        divisions: #divisions,
                        square_roots: #square_roots,
                        negations: #negations,
                        trigonometric: #trigonometric,
                        sign_functions: #sign_functions,
                        comparisons: #comparisons,
                    },
                }
            }
        }
        Err(error) => compile_errors(&error),
    }
}

/// A block of conformal geometric algebra, compiled to scalar arithmetic.
///
/// See the `cga-core` crate for the language reference and examples.
#[proc_macro]
pub fn cga(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand_cga(input.into()).into()
}

/// The expansion of a `cga!` block as data: its generated source and operation counts,
/// a `cga_core::Expansion`. The block is type-checked but never run.
#[proc_macro]
pub fn cga_expansion(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand_cga_expansion(input.into()).into()
}

/// GA helper functions shared between blocks: `cga_module! { pub mod name { fn … } }`.
///
/// A block calls them after `use name;`; each call is expanded inline. Each helper is also a
/// generic Rust function `name::helper`. See the `cga-core` crate for the reference.
#[proc_macro]
pub fn cga_module(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    match modules::cga_module(input.into()) {
        Ok(tokens) => tokens.into(),
        Err(error) => error.to_compile_error().into(),
    }
}

/// The named types' field layouts as `&[(type, &[field])]`, for `cga-core`'s agreement test.
#[doc(hidden)]
#[proc_macro]
pub fn __layouts(_input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    let entries = types::NAMED_TYPES.iter().map(|t| {
        let name = t.name;
        let fields = t.fields();
        quote!((#name, &[#(#fields),*] as &[&str]))
    });
    quote!(&[#(#entries),*] as &[(&str, &[&str])]).into()
}

#[cfg(test)]
mod never_panics {
    //! Any input becomes code or `compile_error!`: these call the unguarded pipeline, so a
    //! panic anywhere in it fails the test.
    use super::pipeline;
    use proc_macro2::TokenStream;
    use proptest::prelude::*;

    const ELBOW: &str = "
        let pw = up(x, y, z);
        let s1: DualSphere = pw - 0.5 * l2 * l2 * einf;
        let s2: DualOriginSphere = e0 - 0.5 * l1 * l1 * einf;
        let c_e: DualCircle = s1 ^ s2;
        let l_sw: DualLine = dual(e0 ^ pw ^ einf);
        let pi: DualPlane = dual(up(0.0, 0.0, 1.0) ^ pw ^ e0 ^ einf);
        let q: Rotor = cos(0.5 * s) + sin(0.5 * s) * l_sw / norm(l_sw);
        let pp: PointPair = dual(c_e ^ (q * pi * reverse(q)));
        let inv = inverse(einf << pp);
        let pe: Multivector = grade((sqrt(scalar(pp << pp)) - pp) * inv, 1) + 0.0 * e12345;
        (c_e, pe)
    ";

    const VOCABULARY: &[&str] = &[
        "let",
        "a",
        "b",
        "x",
        "=",
        ";",
        ":",
        "DualSphere",
        "DualCircle",
        "Point",
        "Multivector",
        "Scalar",
        "e1",
        "e0",
        "einf",
        "e12",
        "e31",
        "e45",
        "e6",
        "e11",
        "+",
        "-",
        "*",
        "^",
        "<<",
        ">>",
        "/",
        "|",
        "&",
        "!",
        ".",
        "(",
        ")",
        ",",
        "dual",
        "reverse",
        "up",
        "sqrt",
        "abs",
        "grade",
        "inverse",
        "norm",
        "scalar",
        "sin",
        "0.5",
        "0",
        "2",
        "5",
        "6",
        "{",
        "}",
        "[",
        "]",
        "'a",
        "\"s\"",
        "1e400",
        "fn",
        "->",
        "use",
        "f",
    ];

    fn expand(source: &str) -> Result<(), String> {
        let Ok(tokens) = source.parse::<TokenStream>() else {
            return Ok(()); // not even Rust tokens: the compiler rejects it before cga! runs
        };
        match pipeline(tokens) {
            Ok(emitted) => syn::parse2::<syn::Expr>(emitted.tokens).map(|_| ()).map_err(|e| e.to_string()),
            Err(error) => {
                // The error renders as compile_error! tokens.
                let _ = error.to_compile_error();
                Ok(())
            }
        }
    }

    #[test]
    fn every_prefix_of_a_real_block_is_handled() {
        let tokens: Vec<String> = ELBOW.parse::<TokenStream>().unwrap().into_iter().map(|t| t.to_string()).collect();
        for end in 0..=tokens.len() {
            expand(&tokens[..end].join(" ")).unwrap();
        }
        let full = pipeline(ELBOW.parse().unwrap());
        assert!(full.is_ok(), "{:?}", full.err());
    }

    #[test]
    fn known_hard_inputs() {
        for source in [
            "",
            ";",
            "x",
            "let",
            "e",
            "einf",
            "e0inf ^ e0inf",
            "1e400 * x",
            "99999999999999999999999999999999999999999999 * x",
            "grade(x, 0.5)",
            "grade(x)",
            "up()",
            "up(e1)",
            "sqrt(0)",
            "sqrt(4) + sqrt(2) * sqrt(2)",
            "x / 0",
            "inverse(0)",
            "let a: Multivector = a; inverse(a)",
            "let a: Point = a; let b: Point = a; (a, b, a << b)",
            "(x,)",
            "()",
            "let x = x; x",
            "let a = 1; let a = a + 1; a",
            "abs(-x) + signum(0) + signum(-2) + sin(0) + cos(0)",
            "self.l1 * e1 + std::f64::consts::PI * e2",
            // Facts that would rewrite forever are refused.
            "let w = unit(z * e1 + q * e2 + p * e3); let v = unit(x * e1 + y * e2 + z * e3, p); v",
            "let v = unit(x * e1 + x * e2 + z * e3); v",
            "let v = unit(x * e1 + y * e2 + z * e3, z); v",
            // Helpers, well and badly formed.
            "fn f(a: Scalar) -> Scalar { a * a } f(x) + f(f(y))",
            "fn f(a: Scalar) -> Scalar { f(a) } f(x)",
            "fn f(a: Scalar) -> Scalar { g(a) } fn g(b: Scalar) -> Scalar { f(b) } f(x) + g(x)",
            "fn f(a: Scalar) -> Scalar { let b = a; } f(x)",
            "fn f(a: Scalar) -> Scalar { (a, a) } f(x)",
            "fn f(a: Scalar) -> Scalar { a } fn f(a: Scalar) -> Scalar { a + 1 } f(x)",
            "fn f(a: Scalar) -> Scalar { a } fn f(a: Scalar) -> Scalar { a } f(x)",
            "fn dual(a: Scalar) -> Scalar { a } dual(x)",
            "fn f(a: Nope) -> Scalar { a } f(x)",
            "fn f(a: Scalar) -> Nope { a } f(x)",
            "fn f(a: Scalar) { a } f(x)",
            "fn f(self) -> Scalar { 1 } f()",
            "fn f<T>(a: T) -> Scalar { a } x",
            "fn f(a: Point) -> Vector { a } f(e1)",
            "fn f(a: Scalar) -> Scalar { fn g() -> Scalar { 1 } a } f(x)",
            "fn f(a: Scalar) -> Scalar { y * a } f(x) + f(x)",
            "use g; x",
            "use g as _; x",
        ] {
            expand(source).unwrap();
        }
    }

    fn expression() -> impl Strategy<Value = String> {
        let leaf = prop::sample::select(vec!["x", "y", "a", "e1", "e0", "einf", "e23", "2.0", "0.5", "up(x, y, x)"])
            .prop_map(str::to_string);
        leaf.prop_recursive(5, 48, 2, |inner| {
            prop_oneof![
                (
                    inner.clone(),
                    prop::sample::select(vec!["+", "-", "*", "^", "<<", ">>", "|", "&", "/"]),
                    inner.clone()
                )
                    .prop_map(|(a, op, b)| format!("({a} {op} {b})")),
                (
                    prop::sample::select(vec![
                        "dual",
                        "undual",
                        "reverse",
                        "scalar",
                        "sqrt",
                        "abs",
                        "norm",
                        "normalize",
                        "inverse",
                        "sin"
                    ]),
                    inner
                )
                    .prop_map(|(f, a)| format!("{f}({a})")),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn random_token_sequences_never_panic(words in prop::collection::vec(prop::sample::select(VOCABULARY), 0..24)) {
            prop_assert!(expand(&words.join(" ")).is_ok());
        }

        #[test]
        fn random_well_formed_expressions_never_panic(e in expression(), typed in prop::sample::select(vec!["Multivector", "DualCircle", "Scalar", "Rotor"])) {
            let block = format!("let a: Multivector = a; let r: {typed} = {e}; let m: Multivector = {e}; (r, m)");
            prop_assert!(expand(&block).is_ok());
        }
    }
}

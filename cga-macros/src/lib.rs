//! The `cga!` procedural macro: conformal geometric algebra written inline in Rust, checked
//! for grade errors and expanded to straight-line scalar arithmetic at compile time.
//!
//! Use it through `cga-core`, which re-exports it and defines the types it produces. The
//! pipeline is one module per stage, each a function the next one calls (`pipeline` runs
//! them in order):
//!
//! ```text
//! tokens ─parse─▶ Block ─expand─▶ Expansion ─optimise─▶ Optimised ─emit─▶ Emitted
//!   (syn, spans kept)  (outputs as sparse        (one hash-consed     (which nodes are lets;
//!                       multivectors of exact     graph of factored     `emit::rust`: scalar
//!                       polynomials, the lets'    coefficients, 1/t     Rust, its source text
//!                       sums named and reduced    from 1/√t, roots'     and operation count)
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
//! error of a block, collected with its span, and rendered as `compile_error!`s), `origin`
//! (the local origin's soundness rule and translator), `identity` (zero tests and value
//! numbering through named values, by evaluation in a prime field), `functions` (the one
//! table of built-in functions), `infer` (blade sets and the typed-let checks `expand`
//! calls), and the algebra beneath: `polynomial` (symbolic coefficients and their rewrite
//! facts), `rational` (their exact constants), `algebra` (the one product engine), `blade`
//! (blade names, null ↔ orthonormal basis, the conformal point) and `types` (the named
//! types' layouts). This file holds only the macros' entry points.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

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
mod pipeline;
mod polynomial;
mod rational;
mod types;

use proc_macro2::TokenStream;
use quote::quote;

use errors::compile_errors;

fn expand_cga(input: TokenStream) -> TokenStream {
    if let Some(pasting) = modules::dispatch(&input, quote!(::cga_core::cga)) {
        return pasting;
    }
    match pipeline::guarded(input) {
        Ok(emitted) => emitted.tokens,
        Err(error) => compile_errors(&error),
    }
}

fn expand_cga_expansion(input: TokenStream) -> TokenStream {
    if let Some(pasting) = modules::dispatch(&input, quote!(::cga_core::cga_expansion)) {
        return pasting;
    }
    match pipeline::guarded(input) {
        Ok(emitted) => emit::rust::expansion_data(emitted),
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

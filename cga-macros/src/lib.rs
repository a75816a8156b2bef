//! The `cga!` procedural macro: conformal geometric algebra written inline in Rust, checked
//! for grade errors and expanded to straight-line scalar arithmetic at compile time.
//!
//! Use it through `cga-core`, which re-exports it and defines the types it produces. The
//! pipeline is one module per stage:
//!
//! ```text
//! parse  → infer (blade sets, type checks) → expand (symbolic multivectors) → emit (scalar Rust)
//! ```
//!
//! with the algebra beneath: [`polynomial`] (exact symbolic coefficients), [`algebra`] (the one
//! product engine), [`blade`] (blade names, null ↔ orthonormal basis) and [`types`] (the
//! named types' layouts).
#![forbid(unsafe_code)]

mod algebra;
mod blade;
mod emit;
mod expand;
mod infer;
mod parse;
mod polynomial;
mod types;

use proc_macro2::TokenStream;
use quote::quote;

/// Runs the pipeline; any input becomes code or `compile_error!`, never a panic.
fn pipeline(input: TokenStream) -> Result<emit::Emitted, syn::Error> {
    let block = parse::parse_block(input)?;
    let expansion = expand::expand(&block)?;
    Ok(emit::emit(&expansion))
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
fn compile_errors(error: &syn::Error) -> TokenStream {
    let errors = error.to_compile_error();
    quote!({ #errors ::core::unreachable!() })
}

fn expand_cga(input: TokenStream) -> TokenStream {
    match guarded(input) {
        Ok(emitted) => emitted.tokens,
        Err(error) => compile_errors(&error),
    }
}

fn expand_cga_expansion(input: TokenStream) -> TokenStream {
    match guarded(input) {
        Ok(emit::Emitted { source, operations, .. }) => {
            let emit::OperationCount {
                additions,
                multiplications,
                divisions,
                square_roots,
                negations,
                trigonometric,
                sign_functions,
            } = operations;
            quote! {
                ::cga_core::Expansion {
                    source: #source,
                    operations: ::cga_core::OperationCount {
                        additions: #additions,
                        multiplications: #multiplications,
                        divisions: #divisions,
                        square_roots: #square_roots,
                        negations: #negations,
                        trigonometric: #trigonometric,
                        sign_functions: #sign_functions,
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


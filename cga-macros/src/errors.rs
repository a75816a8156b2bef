//! Errors as the stages find them: every error of a block is collected, each a
//! `syn::Error` on the sub-expression at fault, and reported together (one
//! `compile_error!` each), instead of stopping at the first.

use proc_macro2::TokenStream;
use quote::{quote, ToTokens};

/// Collects every error of the block instead of stopping at the first.
#[derive(Default)]
pub struct Errors(Option<syn::Error>, usize);

impl Errors {
    /// Adds an error.
    pub fn push(&mut self, error: syn::Error) {
        self.1 += 1;
        match &mut self.0 {
            Some(all) => all.combine(error),
            None => self.0 = Some(error),
        }
    }

    /// Adds an error on `tokens`' span.
    pub fn spanned(&mut self, tokens: impl ToTokens, message: impl std::fmt::Display) {
        self.push(syn::Error::new_spanned(tokens, message));
    }

    /// How many were found.
    pub fn len(&self) -> usize {
        self.1
    }

    /// Whether none was found.
    pub fn is_empty(&self) -> bool {
        self.0.is_none()
    }

    /// All errors so far with `last` added.
    pub fn with(mut self, last: syn::Error) -> syn::Error {
        match self.0.take() {
            Some(mut all) => {
                all.combine(last);
                all
            }
            None => last,
        }
    }

    /// `Err` with them all, if any.
    pub fn into_result(self) -> Result<(), syn::Error> {
        self.0.map_or(Ok(()), Err)
    }
}

/// The errors as `compile_error!`s in a block of type `!`, so several errors can stand in
/// expression position and no type error follows them.
pub fn compile_errors(error: &syn::Error) -> TokenStream {
    let errors = error.to_compile_error();
    quote!({ #errors ::core::unreachable!() })
}

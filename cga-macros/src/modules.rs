//! Helpers shared between blocks: `cga_module!` and `use module;`.
//!
//! A proc macro sees only its own input, so a module travels as tokens. `cga_module!` turns
//! `mod name { fn … }` into a `macro_rules! name` that pastes the module's items in front of
//! whatever block it is given, and into a Rust module of the same name holding each helper as
//! a generic function (which also type-checks every helper where it is defined). A block that
//! starts with `use name;` is handed to `name!` with the way back (`[::cga_core::cga]`), so
//! the helpers arrive as `fn` items of the block and expand inline at each call: the
//! optimiser sees through them. The `use` is replaced by the marker `use name as _;`, so a
//! module reached twice (a diamond) is pasted once.

use proc_macro2::TokenStream;
use quote::{format_ident, quote, ToTokens};
use syn::{Item, ItemMod, Stmt, Visibility};

use crate::errors::{compile_errors, Errors};
use crate::parse::{self, used_path, RawBlock};

fn path_text(path: &[syn::Ident]) -> String {
    path.iter().map(ToString::to_string).collect::<Vec<_>>().join("::")
}

/// If the block uses a module not yet pasted, the call of that module's macro that pastes it
/// and comes back to `callback` (the macro this block was given to); a `use` of a module
/// already pasted is dropped and the block goes back to `callback` as it is otherwise.
pub fn dispatch(input: &TokenStream, callback: TokenStream) -> Option<TokenStream> {
    let RawBlock(statements) = syn::parse2(input.clone()).ok()?;
    let mut pasted: Vec<String> = Vec::new();
    let mut first: Option<(usize, Vec<syn::Ident>)> = None;
    for (index, statement) in statements.iter().enumerate() {
        let Stmt::Item(Item::Use(item)) = statement else { continue };
        match used_path(&item.tree) {
            Some((path, true)) => pasted.push(path_text(&path)),
            Some((path, false)) => {
                first.get_or_insert((index, path));
            }
            None => {
                let error = syn::Error::new_spanned(
                    &item.tree,
                    "a cga! block uses a cga_module! by its path alone: `use name;` or `use path::to::name;`",
                );
                return Some(compile_errors(&error));
            }
        }
    }
    let (index, path) = first?;
    let again = pasted.contains(&path_text(&path));
    let rest = statements.iter().enumerate().filter_map(|(i, statement)| match i == index {
        false => Some(statement.to_token_stream()),
        true if again => None,
        true => Some(quote!(use #(#path)::* as _;)),
    });
    let rest: TokenStream = rest.collect();
    Some(if again { quote!(#callback! { #rest }) } else { quote!(#(#path)::*! { [#callback] #rest }) })
}

/// The Rust type of a parameter or result of a helper: `T` or `::cga_core::Name<T>`.
fn rust_type(ty: &syn::Ident) -> TokenStream {
    if ty == "Scalar" {
        quote!(T)
    } else {
        quote!(::cga_core::#ty<T>)
    }
}

/// `cga_module! { pub mod name { use other; fn helper(a: Type) -> Type { … } … } }`.
pub fn cga_module(input: TokenStream) -> Result<TokenStream, syn::Error> {
    let module: ItemMod = syn::parse2(input)?;
    let ItemMod { attrs, vis, ident: name, content, semi, .. } = module;
    let Some((_, items)) = content else {
        return Err(syn::Error::new_spanned(
            semi,
            format!("a cga_module! holds its helpers: `mod {name} {{ fn helper(…) -> Type {{ … }} }}`"),
        ));
    };
    let mut errors = Errors::default();
    let mut helpers = Vec::new();
    for item in &items {
        match item {
            Item::Fn(function) => {
                if let Some(helper) = parse::parse_helper(function.clone(), &mut errors) {
                    let visibility = match &function.vis {
                        Visibility::Inherited => quote!(pub(super)),
                        other => other.to_token_stream(),
                    };
                    helpers.push((helper, visibility, function.attrs.clone()));
                }
            }
            Item::Use(item) if used_path(&item.tree).is_some_and(|(_, marker)| !marker) => {}
            other => errors.spanned(other, "a cga_module! holds `fn` helpers and `use other_module;`, nothing else"),
        }
    }
    errors.into_result()?;
    let functions = helpers.iter().map(|(helper, visibility, attributes)| {
        let function = &helper.name;
        let documentation = attributes.iter().filter(|a| a.path().is_ident("doc"));
        let names: Vec<&syn::Ident> = helper.parameters.iter().map(|(p, _)| p).collect();
        let parameter_types = helper.parameters.iter().map(|(_, ty)| rust_type(ty));
        let cga_types = helper.parameters.iter().map(|(_, ty)| ty);
        let output = &helper.output;
        let rust_output = rust_type(output);
        let result = format_ident!("__{}_result", function);
        quote! {
            #(#documentation)*
            #[allow(dead_code, clippy::too_many_arguments)]
            #visibility fn #function<T: ::cga_core::Scalar>(#(#names: #parameter_types),*) -> #rust_output {
                ::cga_core::cga! {
                    #(#items)*
                    #(let #names: #cga_types = #names;)*
                    let #result: #output = #function(#(#names),*);
                    #result
                }
            }
        }
    });
    let export = matches!(vis, Visibility::Public(_)).then(|| quote!(#[macro_export]));
    let documentation: Vec<_> = attrs.iter().filter(|a| a.path().is_ident("doc")).collect();
    Ok(quote! {
        #(#documentation)*
        #export
        #[allow(unused_macros)]
        macro_rules! #name {
            ([$($callback:tt)*] $($rest:tt)*) => { $($callback)*! { #(#items)* $($rest)* } };
        }

        #(#attrs)*
        #vis mod #name {
            #![allow(unused_imports)]
            #(#functions)*
        }
    })
}

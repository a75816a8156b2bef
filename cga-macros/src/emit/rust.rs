//! The Rust back end: the planned statements as straight-line scalar Rust, the inlined
//! nodes with explicit parentheses, the whole a generic function of the block's Rust inputs
//! (over `T: Scalar`, so lanes too) plus its call; the same statements as source text for
//! inspection; and `cga_expansion!`'s data.

use std::collections::HashMap;

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::{plan, Emitted, Form};
use crate::expand::{Expansion, Input};
use crate::optimise::{Node, NodeId, OperationCount, Optimised};
use crate::polynomial::Access;
use crate::types::{NamedType, Storage};

fn type_tokens(ty: &NamedType) -> TokenStream {
    match ty.storage {
        Storage::Scalar => quote!(T),
        _ => {
            let name = format_ident!("{}", ty.name);
            quote!(::cga_core::#name<T>)
        }
    }
}

/// Generates the scalar code for an expansion.
pub fn emit(expansion: &Expansion, optimised: Optimised) -> Emitted {
    let forms = plan(&optimised);
    let Optimised { nodes, outputs, operations, choices, .. } = optimised;
    let params: Vec<&Input> = expansion.inputs.iter().collect();
    let mut names: HashMap<NodeId, TokenStream> = HashMap::new();
    // Inlined nodes without their parentheses, for output fields.
    let mut bare: HashMap<NodeId, TokenStream> = HashMap::new();
    let mut statements = Vec::new();
    // Why each statement is a `let` (shown in the source, not generated).
    let mut reasons = Vec::new();
    for (id, form) in forms {
        let expression = match &nodes[id] {
            Node::Constant(c) => {
                let magnitude = c.abs().to_f64();
                let literal = proc_macro2::Literal::f64_unsuffixed(if magnitude.is_finite() { magnitude } else { 0.0 });
                if c.is_negative() {
                    quote!(-T::from_f64(#literal))
                } else {
                    quote!(T::from_f64(#literal))
                }
            }
            Node::Input(param, access) => {
                let param = &params[*param].param;
                match access {
                    Access::Whole => quote!(#param),
                    Access::Field(field) => {
                        let field = format_ident!("{}", field);
                        quote!(#param.#field)
                    }
                    Access::Index(i) => {
                        let i = *i as usize;
                        quote!(#param.coefficients[#i])
                    }
                }
            }
            node => {
                let operand = |child: &NodeId| names[child].clone();
                match node {
                    Node::Add(a, b) => {
                        let (a, b) = (operand(a), operand(b));
                        quote!(#a + #b)
                    }
                    Node::Sub(a, b) => {
                        let (a, b) = (operand(a), operand(b));
                        quote!(#a - #b)
                    }
                    Node::Mul(a, b) => {
                        let (a, b) = (operand(a), operand(b));
                        quote!(#a * #b)
                    }
                    Node::Div(a, b) => {
                        let (a, b) = (operand(a), operand(b));
                        quote!(#a / #b)
                    }
                    Node::Neg(a) => {
                        let a = operand(a);
                        quote!(-#a)
                    }
                    Node::Call(function, arguments) => {
                        let arguments = arguments.iter().map(operand);
                        let method = format_ident!("{}", function.method());
                        quote!(T::#method(#(#arguments),*))
                    }
                    Node::Constant(_) | Node::Input(..) => unreachable!("handled above"),
                }
            }
        };
        match form {
            Form::Leaf => {
                names.insert(id, expression.clone());
                bare.insert(id, expression);
            }
            Form::Inline => {
                names.insert(id, quote!((#expression)));
                bare.insert(id, expression);
            }
            Form::Named { index, reason } => {
                let name = format_ident!("t{}", index);
                statements.push(quote!(let #name = #expression;));
                reasons.push(reason);
                names.insert(id, quote!(#name));
            }
        }
    }

    let values: Vec<TokenStream> = expansion
        .outputs
        .iter()
        .zip(&outputs)
        .map(|(output, nodes)| {
            let fields: Vec<TokenStream> = nodes.iter().map(|id| bare.get(id).unwrap_or(&names[id]).clone()).collect();
            let ty = format_ident!("{}", output.ty.name);
            match output.ty.storage {
                Storage::Scalar => quote!(#(#fields)*),
                Storage::Dense => quote!(::cga_core::Multivector { coefficients: [#(#fields),*] }),
                _ => {
                    let field_names = output.ty.fields().into_iter().map(|f| format_ident!("{}", f));
                    quote!(::cga_core::#ty { #(#field_names: #fields),* })
                }
            }
        })
        .collect();
    let return_types: Vec<TokenStream> = expansion.outputs.iter().map(|o| type_tokens(o.ty)).collect();
    let (value, return_type) = if expansion.tuple {
        (quote!((#(#values),*)), quote!((#(#return_types),*)))
    } else {
        (quote!(#(#values)*), quote!(#(#return_types)*))
    };
    let param_list = params.iter().map(|input| {
        let (name, ty) = (&input.param, type_tokens(input.ty));
        quote!(#name: #ty)
    });
    let arguments = params.iter().map(|input| &input.argument);

    let mut source: Vec<String> =
        statements.iter().zip(&reasons).map(|(s, why)| format!("{} // {why}", pretty(s.clone()))).collect();
    source.push(pretty(value.clone()));
    let tokens = quote! {{
        #[inline(always)]
        #[allow(unused_parens, unused_variables, non_snake_case, clippy::all, clippy::pedantic)]
        fn cga_block<T: ::cga_core::Scalar>(#(#param_list),*) -> #return_type {
            #(#statements)*
            #value
        }
        cga_block(#(#arguments),*)
    }};
    let choices = expansion.choices.iter().chain(&choices).cloned().collect::<Vec<_>>().join("\n");
    Emitted { tokens, choices, source: source.join("\n"), operations }
}

/// `cga_expansion!`'s value: the emitted source, choices and operation counts as a
/// `cga_core::Expansion`.
pub fn expansion_data(emitted: Emitted) -> TokenStream {
    let Emitted { source, choices, operations, .. } = emitted;
    let OperationCount {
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

/// Renders generated tokens the way rustfmt would write a simple expression: `T::sqrt(t0)`,
/// `a * -b`, `DualCircle { e23: t1, … }` (proc-macro2's `to_string` spaces every token).
fn pretty(tokens: TokenStream) -> String {
    use proc_macro2::{Delimiter, Spacing, TokenTree};
    #[derive(PartialEq)]
    enum Previous {
        Start,
        Operand,
        /// `::`, `.`, a unary `-` or the first `:` of `::`: the next token attaches.
        Attaching,
        Other,
    }
    let mut out = String::new();
    let mut previous = Previous::Start;
    for token in tokens {
        let (text, attaches_left, next) = match &token {
            TokenTree::Group(group) => {
                let inner = pretty(group.stream());
                let (text, call) = match group.delimiter() {
                    Delimiter::Parenthesis => (format!("({inner})"), previous == Previous::Operand),
                    Delimiter::Bracket => (format!("[{inner}]"), previous == Previous::Operand),
                    Delimiter::Brace => (format!("{{ {inner} }}"), false),
                    Delimiter::None => (inner, false),
                };
                (text, call, Previous::Operand)
            }
            TokenTree::Ident(ident) => (ident.to_string(), false, Previous::Operand),
            TokenTree::Literal(literal) => (literal.to_string(), false, Previous::Operand),
            TokenTree::Punct(punct) => match punct.as_char() {
                ':' if punct.spacing() == Spacing::Joint => (":".into(), true, Previous::Attaching),
                ':' => (":".into(), true, if out.ends_with(':') { Previous::Attaching } else { Previous::Other }),
                c @ (',' | ';') => (c.to_string(), true, Previous::Other),
                '.' => (".".into(), true, Previous::Attaching),
                '-' if previous != Previous::Operand => ("-".into(), false, Previous::Attaching),
                c => (c.to_string(), false, Previous::Other),
            },
        };
        if !attaches_left && !matches!(previous, Previous::Start | Previous::Attaching) {
            out.push(' ');
        }
        out.push_str(&text);
        previous = next;
    }
    out
}

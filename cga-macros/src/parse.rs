//! Tokens → syntax tree. `syn` parses the block as Rust (so Rust's precedence applies); this
//! stage keeps the forms the `cga!` language has and explains the ones it does not.

use proc_macro2::TokenStream;
use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::{BinOp, Expr as RustExpr, Ident, Item, ItemFn, ItemUse, Lit, Pat, Stmt, Type, UnOp, UseTree};

use crate::errors::Errors;
use crate::rational::Rational;

/// A whole `cga!` block (or a helper's body).
pub struct Block {
    /// The helper functions it defines (`fn` items, its own or pasted by `use module;`).
    pub helpers: Vec<Helper>,
    pub statements: Vec<Let>,
    /// The values of the block; more than one for a tuple tail.
    pub tail: Vec<Expr>,
    /// The tail as written, for errors about the block's value.
    pub tail_tokens: TokenStream,
}

/// A helper function, `fn name(a: Type, …) -> Type { lets; value }`: expanded inline at each
/// call, so the optimiser sees through it.
pub struct Helper {
    pub name: Ident,
    pub parameters: Vec<(Ident, Ident)>,
    pub output: Ident,
    pub body: Block,
    /// The definition as written, to tell one definition pasted twice (a module reached by
    /// two `use`s) from two different definitions of one name.
    pub text: String,
}

/// `let name = value;` or `let name: Type = value;`.
pub struct Let {
    pub name: Ident,
    pub ty: Option<Ident>,
    pub value: Expr,
}

/// An expression, with its tokens kept for error spans.
pub struct Expr {
    pub kind: ExprKind,
    pub tokens: TokenStream,
}

pub enum ExprKind {
    Number(Rational),
    /// A blade, a name bound in the block, or a Rust scalar from the surrounding code.
    Name(Ident),
    /// A Rust place read as a scalar input: `self.l1`, `std::f64::consts::PI`.
    RustValue(RustExpr),
    Negate(Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    Call(Ident, Vec<Expr>),
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum BinaryOp {
    Add,
    Subtract,
    /// `*`
    Geometric,
    /// `^`
    Outer,
    /// `<<`
    LeftContraction,
    /// `>>`
    RightContraction,
    /// `|`
    Inner,
    /// `&`, the meet
    Meet,
    /// `/` by a scalar
    Divide,
}

/// A block's statements, as `syn` parses a function body.
pub struct RawBlock(pub Vec<Stmt>);

impl Parse for RawBlock {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        syn::Block::parse_within(input).map(RawBlock)
    }
}

/// Parses a block, reporting every unsupported form found.
pub fn parse_block(tokens: TokenStream) -> Result<Block, syn::Error> {
    let RawBlock(statements) = syn::parse2(tokens)?;
    let mut errors = Errors::default();
    match parse_statements(statements, true, &mut errors) {
        Some(block) => errors.into_result().map(|()| block),
        None => Err(errors.with(syn::Error::new(
            proc_macro2::Span::call_site(),
            "a cga! block needs a value: end it with an expression (no semicolon), such as `c_e` or `(qs, qe)`",
        ))),
    }
}

/// The statements of a block or, with `top_level` false, of a helper's body.
fn parse_statements(statements: Vec<Stmt>, top_level: bool, errors: &mut Errors) -> Option<Block> {
    let mut helpers: Vec<Helper> = Vec::new();
    let mut lets = Vec::new();
    let mut tail = None;
    let count = statements.len();
    for (position, statement) in statements.into_iter().enumerate() {
        match statement {
            Stmt::Local(local) => {
                if let Some(parsed) = parse_let(local, errors) {
                    lets.push(parsed);
                }
            }
            Stmt::Expr(expr, None) if position + 1 == count => tail = Some(expr),
            Stmt::Expr(expr, semicolon) => errors.spanned(
                quote::quote!(#expr #semicolon),
                "an expression statement does nothing in cga!: bind it with `let name = …;` or make it \
                 the block's last expression, without a semicolon",
            ),
            Stmt::Item(Item::Fn(function)) if top_level => {
                let Some(helper) = parse_helper(function, errors) else { continue };
                match helpers.iter().find(|h| h.name == helper.name) {
                    // The same module reached twice pastes the same definition twice.
                    Some(existing) if existing.text == helper.text => {}
                    Some(_) => errors
                        .spanned(&helper.name, format!("the helper `{}` is defined twice, differently", helper.name)),
                    None => helpers.push(helper),
                }
            }
            Stmt::Item(Item::Fn(function)) => errors.spanned(
                function.sig.fn_token,
                "a helper cannot define helpers: define this one beside it, in the block or the module",
            ),
            // `use module as _;` marks a module already pasted into the block.
            Stmt::Item(Item::Use(item)) if top_level && is_marker(&item) => {}
            Stmt::Item(item) => errors.spanned(
                item,
                "this item is not part of a cga! block: a block holds `fn` helpers, `use module;` of a \
                 cga_module!, `let`s and a value",
            ),
            Stmt::Macro(mac) => {
                errors.spanned(mac, "macros are not part of a cga! block: compute the value before the block")
            }
        }
    }
    let tail_expr = tail?;
    let tail_tokens = tail_expr.to_token_stream();
    let tail = match tail_expr {
        RustExpr::Tuple(tuple) if !tuple.elems.is_empty() && top_level => {
            tuple.elems.into_iter().filter_map(|e| parse_expr(e, errors)).collect()
        }
        RustExpr::Tuple(tuple) if !tuple.elems.is_empty() => {
            errors.spanned(tuple, "a helper returns one value, not a tuple: write one helper per value");
            Vec::new()
        }
        other => parse_expr(other, errors).into_iter().collect(),
    };
    Some(Block { helpers, statements: lets, tail, tail_tokens })
}

/// `fn name(a: Type, …) -> Type { … }`: every parameter and the value typed, so each call
/// checks its arguments and its result, and the module's Rust functions have signatures.
pub fn parse_helper(function: ItemFn, errors: &mut Errors) -> Option<Helper> {
    let text = function.to_token_stream().to_string();
    let ItemFn { attrs, sig, block, .. } = function;
    let mut well_formed = true;
    if crate::functions::lookup(&sig.ident.to_string()).is_some() {
        errors.spanned(&sig.ident, format!("`{}` is a built-in cga! function; name the helper otherwise", sig.ident));
        well_formed = false;
    }
    for attribute in attrs.iter().filter(|a| !a.path().is_ident("doc")) {
        errors.spanned(attribute, "a cga! helper takes no attributes but doc comments");
        well_formed = false;
    }
    if let Some(token) = sig
        .constness
        .as_ref()
        .map(ToTokens::to_token_stream)
        .or_else(|| sig.asyncness.as_ref().map(ToTokens::to_token_stream))
        .or_else(|| sig.unsafety.as_ref().map(ToTokens::to_token_stream))
    {
        errors.spanned(token, "a cga! helper is a plain `fn`: it is expanded inline, never called at run time");
        well_formed = false;
    }
    if !sig.generics.params.is_empty() || sig.generics.where_clause.is_some() {
        errors.spanned(&sig.generics, "a cga! helper has no generics: the scalar type is the calling block's");
        well_formed = false;
    }
    let mut parameters = Vec::new();
    for input in &sig.inputs {
        let parameter = match input {
            syn::FnArg::Typed(typed) => match &*typed.pat {
                Pat::Ident(binding) if binding.by_ref.is_none() && binding.mutability.is_none() => {
                    parse_type((*typed.ty).clone(), errors).map(|ty| (binding.ident.clone(), ty))
                }
                other => {
                    errors.spanned(other, "a helper's parameter is a plain name: `name: Type`");
                    None
                }
            },
            syn::FnArg::Receiver(receiver) => {
                errors.spanned(receiver, "a cga! helper is a function, not a method: no `self`");
                None
            }
        };
        match parameter {
            Some(parameter) => parameters.push(parameter),
            None => well_formed = false,
        }
    }
    let output = match &sig.output {
        syn::ReturnType::Type(_, ty) => parse_type((**ty).clone(), errors),
        syn::ReturnType::Default => {
            errors.spanned(
                &sig.ident,
                format!("name the type `{}` returns: `fn {}(…) -> Type`, checked at every call", sig.ident, sig.ident),
            );
            None
        }
    };
    let body = parse_statements(block.stmts, false, errors);
    if body.is_none() {
        errors.push(syn::Error::new(
            block.brace_token.span.close(),
            format!("the helper `{}` needs a value: end its body with an expression (no semicolon)", sig.ident),
        ));
    }
    if !well_formed || body.as_ref().is_some_and(|b| b.tail.len() != 1) {
        return None;
    }
    Some(Helper { name: sig.ident, parameters, output: output?, body: body?, text })
}

/// The path a `use` names, as written (`g3c`, `crate::g3c`), or `None` for globs, groups and
/// renames other than the marker's `as _`.
pub fn used_path(tree: &UseTree) -> Option<(Vec<syn::Ident>, bool)> {
    match tree {
        UseTree::Name(name) => Some((vec![name.ident.clone()], false)),
        UseTree::Rename(rename) if rename.rename == "_" => Some((vec![rename.ident.clone()], true)),
        UseTree::Path(path) => {
            let (mut rest, marker) = used_path(&path.tree)?;
            rest.insert(0, path.ident.clone());
            Some((rest, marker))
        }
        _ => None,
    }
}

/// `use name as _;`: the mark of a module already pasted into this block.
fn is_marker(item: &ItemUse) -> bool {
    used_path(&item.tree).is_some_and(|(_, marker)| marker)
}

fn parse_let(local: syn::Local, errors: &mut Errors) -> Option<Let> {
    let Some(init) = local.init else {
        errors.spanned(&local.pat, "a cga! `let` needs a value: `let name = expression;`");
        return None;
    };
    if let Some((_, diverge)) = &init.diverge {
        errors.spanned(diverge, "`let … else` is not part of cga!");
        return None;
    }
    let (pattern, ty) = match local.pat {
        Pat::Type(typed) => (*typed.pat, Some(*typed.ty)),
        other => (other, None),
    };
    let name = match pattern {
        Pat::Ident(binding) if binding.by_ref.is_none() && binding.mutability.is_none() && binding.subpat.is_none() => {
            binding.ident
        }
        other => {
            errors.spanned(other, "a cga! `let` binds one plain name (no `mut`, `ref` or patterns): `let name = …;`");
            return None;
        }
    };
    let ty = match ty {
        None => None,
        Some(ty) => Some(parse_type(ty, errors)?),
    };
    let value = parse_expr(*init.expr, errors)?;
    Some(Let { name, ty, value })
}

pub fn parse_type(ty: Type, errors: &mut Errors) -> Option<Ident> {
    if let Type::Path(path) = &ty {
        if path.qself.is_none() && path.path.segments.len() == 1 {
            let segment = &path.path.segments[0];
            if segment.arguments.is_empty() {
                return Some(segment.ident.clone());
            }
            errors.spanned(
                &segment.arguments,
                format!("write the type as `{}` alone: the scalar type is inferred from the inputs", segment.ident),
            );
            return None;
        }
    }
    errors.spanned(ty, "expected a cga! type name such as `DualSphere`, `DualCircle`, `Rotor` or `Multivector`");
    None
}

fn is_rust_place(expr: &RustExpr) -> bool {
    match expr {
        RustExpr::Path(path) => path.qself.is_none(),
        RustExpr::Field(field) => is_rust_place(&field.base),
        _ => false,
    }
}

fn parse_expr(expr: RustExpr, errors: &mut Errors) -> Option<Expr> {
    let tokens = expr.to_token_stream();
    let kind = match expr {
        RustExpr::Lit(literal) => {
            let digits = match &literal.lit {
                Lit::Int(int) => int.base10_digits().to_string(),
                Lit::Float(float) => float.base10_digits().to_string(),
                other => {
                    errors.spanned(other, "only numbers are literals in cga!");
                    return None;
                }
            };
            match Rational::parse_decimal(&digits) {
                Some(value) => ExprKind::Number(value),
                None => {
                    errors.spanned(&literal, "this number is too large or too precise for exact arithmetic");
                    return None;
                }
            }
        }
        RustExpr::Path(path) if path.qself.is_none() && path.path.get_ident().is_some() => {
            ExprKind::Name(path.path.get_ident().cloned()?)
        }
        place if is_rust_place(&place) => ExprKind::RustValue(place),
        RustExpr::Paren(inner) => return parse_expr(*inner.expr, errors).map(|e| Expr { tokens, ..e }),
        RustExpr::Group(inner) => return parse_expr(*inner.expr, errors),
        RustExpr::Unary(unary) => match unary.op {
            UnOp::Neg(_) => ExprKind::Negate(Box::new(parse_expr(*unary.expr, errors)?)),
            op => {
                errors.spanned(
                    op,
                    "the only unary operator of cga! is `-`; use `reverse(x)` or `dual(x)` for the others",
                );
                return None;
            }
        },
        RustExpr::Binary(binary) => {
            let op = match binary.op {
                BinOp::Add(_) => BinaryOp::Add,
                BinOp::Sub(_) => BinaryOp::Subtract,
                BinOp::Mul(_) => BinaryOp::Geometric,
                BinOp::BitXor(_) => BinaryOp::Outer,
                BinOp::Shl(_) => BinaryOp::LeftContraction,
                BinOp::Div(_) => BinaryOp::Divide,
                BinOp::Shr(_) => BinaryOp::RightContraction,
                BinOp::BitOr(_) => BinaryOp::Inner,
                BinOp::BitAnd(_) => BinaryOp::Meet,
                op => {
                    errors.spanned(
                        op,
                        "not an operator of cga!: the operators are `+ -`, `*` (geometric), `^` (outer), \
                         `<<` and `>>` (left and right contraction), `|` (inner), `&` (meet) and `/` by a scalar",
                    );
                    return None;
                }
            };
            let left = parse_expr(*binary.left, errors);
            let right = parse_expr(*binary.right, errors);
            ExprKind::Binary(op, Box::new(left?), Box::new(right?))
        }
        RustExpr::Call(call) => {
            let name = match &*call.func {
                RustExpr::Path(path) if path.qself.is_none() => path.path.get_ident().cloned(),
                _ => None,
            };
            let Some(name) = name else {
                errors.spanned(&call.func, "a cga! function is called by its bare name, such as `dual(x)`");
                return None;
            };
            let arguments: Vec<Option<Expr>> = call.args.into_iter().map(|a| parse_expr(a, errors)).collect();
            ExprKind::Call(name, arguments.into_iter().collect::<Option<_>>()?)
        }
        RustExpr::MethodCall(call) => {
            errors.spanned(
                &call.method,
                format!(
                    "method calls are not part of cga!: write `{}(…)` if it is a cga! function, or compute \
                     the value in Rust before the block",
                    call.method
                ),
            );
            return None;
        }
        RustExpr::Tuple(tuple) => {
            errors.spanned(tuple, "a tuple can only be the whole value of the block, as in `(qs, qe)`");
            return None;
        }
        other => {
            errors.spanned(
                other,
                "this is not a cga! expression: use numbers, names, blades, `+ - * ^ << /` and functions such as `dual(x)`",
            );
            return None;
        }
    };
    Some(Expr { kind, tokens })
}

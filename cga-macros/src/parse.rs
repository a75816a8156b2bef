//! Tokens → syntax tree. `syn` parses the block as Rust (so Rust's precedence applies); this
//! stage keeps the forms the `cga!` language has and explains the ones it does not.

use proc_macro2::TokenStream;
use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::{BinOp, Expr as RustExpr, Ident, Lit, Pat, Stmt, Type, UnOp};

use crate::errors::Errors;
use crate::polynomial::Rational;

/// A whole `cga!` block.
pub struct Block {
    pub statements: Vec<Let>,
    /// The values of the block; more than one for a tuple tail.
    pub tail: Vec<Expr>,
    /// The tail as written, for errors about the block's value.
    pub tail_tokens: TokenStream,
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

struct RawBlock(Vec<Stmt>);

impl Parse for RawBlock {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        syn::Block::parse_within(input).map(RawBlock)
    }
}

/// Parses a block, reporting every unsupported form found.
pub fn parse_block(tokens: TokenStream) -> Result<Block, syn::Error> {
    let RawBlock(statements) = syn::parse2(tokens.clone())?;
    let mut errors = Errors::default();
    let mut lets = Vec::new();
    let mut tail = None;
    let count = statements.len();
    for (position, statement) in statements.into_iter().enumerate() {
        match statement {
            Stmt::Local(local) => {
                if let Some(parsed) = parse_let(local, &mut errors) {
                    lets.push(parsed);
                }
            }
            Stmt::Expr(expr, None) if position + 1 == count => tail = Some(expr),
            Stmt::Expr(expr, semicolon) => errors.spanned(
                quote::quote!(#expr #semicolon),
                "an expression statement does nothing in cga!: bind it with `let name = …;` or make it \
                 the block's last expression, without a semicolon",
            ),
            Stmt::Item(item) => errors.spanned(item, "items are not part of a cga! block: define them outside it"),
            Stmt::Macro(mac) => {
                errors.spanned(mac, "macros are not part of a cga! block: compute the value before the block")
            }
        }
    }
    let Some(tail_expr) = tail else {
        return Err(errors.with(syn::Error::new(
            proc_macro2::Span::call_site(),
            "a cga! block needs a value: end it with an expression (no semicolon), such as `c_e` or `(qs, qe)`",
        )));
    };
    let tail_tokens = tail_expr.to_token_stream();
    let tail = match tail_expr {
        RustExpr::Tuple(tuple) if !tuple.elems.is_empty() => {
            tuple.elems.into_iter().filter_map(|e| parse_expr(e, &mut errors)).collect()
        }
        other => parse_expr(other, &mut errors).into_iter().collect(),
    };
    errors.into_result()?;
    Ok(Block { statements: lets, tail, tail_tokens })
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

fn parse_type(ty: Type, errors: &mut Errors) -> Option<Ident> {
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

//! Named graph → code, one back end per target language over the same graph. What every
//! back end shares is here: which node becomes a named temporary and why (used more than
//! once, a call, a division), which is written inline where it is used, and the order of the
//! statements, so that two targets print the same computation. `rust` prints it as Rust.

use std::fmt;

use proc_macro2::TokenStream;

use crate::optimise::{Node, NodeId, OperationCount, Optimised};

pub mod rust;

/// The generated code of a block.
pub struct Emitted {
    /// The block's replacement: a generic function and its call.
    pub tokens: TokenStream,
    /// What was named automatically, and why, one line each.
    pub choices: String,
    /// The function body, one statement per line (each `let` with why it is one), for
    /// inspection.
    pub source: String,
    pub operations: OperationCount,
}

/// Why a node is a named temporary rather than written where it is used.
#[derive(Clone, Copy)]
pub enum Reason {
    /// Read this many times: computed once, then read by name.
    Shared(usize),
    /// A call of a scalar function (`sqrt`, `sin`, …), named even where it is read once.
    Call,
    /// A division, named even where it is read once.
    Division,
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Reason::Shared(uses) => write!(f, "used {uses} times"),
            Reason::Call => write!(f, "a call"),
            Reason::Division => write!(f, "a division"),
        }
    }
}

/// How a node appears in the generated code.
#[derive(Clone, Copy)]
pub enum Form {
    /// A constant or an input: written where it is used, as it is.
    Leaf,
    /// Read once: written where it is used, parenthesised so precedence is explicit.
    Inline,
    /// The `index`-th named temporary (`t0`, `t1`, …), a statement of its own.
    Named { index: usize, reason: Reason },
}

/// The nodes the outputs reach, in evaluation order (every node after the nodes it reads),
/// each with its form: the statements are the named ones, in this order.
pub fn plan(optimised: &Optimised) -> Vec<(NodeId, Form)> {
    let Optimised { nodes, reachable, uses, .. } = optimised;
    let mut named = 0;
    reachable
        .iter()
        .map(|&id| {
            let form = match nodes[id] {
                Node::Constant(_) | Node::Input(..) => Form::Leaf,
                Node::Call(..) => Form::Named { index: named, reason: Reason::Call },
                Node::Div(..) => Form::Named { index: named, reason: Reason::Division },
                _ if uses[id] <= 1 => Form::Inline,
                _ => Form::Named { index: named, reason: Reason::Shared(uses[id]) },
            };
            if let Form::Named { .. } = form {
                named += 1;
            }
            (id, form)
        })
        .collect()
}

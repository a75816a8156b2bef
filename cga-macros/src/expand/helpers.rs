//! Calls of the block's helper functions (its own `fn`s and those a `cga_module!` pasted
//! in): each call is expanded inline, its arguments bound to the parameters as `let`s are,
//! so a call costs what its body written inline costs.

use super::{uses_after, Binding, Expander};
use crate::algebra::Multivector;
use crate::infer;
use crate::parse::{Expr, Helper};

impl<'a> Expander<'a> {
    /// A call of a helper: its arguments checked against its parameters' types, its body
    /// evaluated in a scope of its own (the parameters, its `let`s, blades and other helpers),
    /// its value checked against its result type. Errors in the body point into the helper.
    pub(super) fn call_helper(&mut self, helper: &'a Helper, arguments: &[Expr], call: &Expr) -> Option<Multivector> {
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
}

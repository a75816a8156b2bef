//! Symbolic multivectors → one named expression graph: the optimiser's stage. Each output
//! coefficient (an exact polynomial over the inputs and the named temporaries) is factored
//! Horner-style and built into a hash-consed graph ([`graph`]), so a sub-expression reached
//! from anywhere — the same sum, product, call or reciprocal — is one node, and the
//! operations are counted from the nodes the outputs reach. Around the build, two rewrites
//! kept where they make the block cheaper: before it, quotients of square roots as one root
//! ([`roots`]); after it, the products' shared factors multiplied once ([`products`]).

use crate::expand::Expansion;
use crate::polynomial::Polynomial;

mod graph;
mod products;
mod roots;

use graph::factored_graph;
pub use graph::{Node, NodeId, OperationCount, Optimised};

/// Builds the graph of an expansion's outputs — with quotients of square roots as one root
/// where that is cheaper — shares the products' common factors and counts its operations.
pub fn optimise(expansion: &Expansion) -> Optimised {
    let mut atoms = expansion.atoms.clone();
    let mut outputs: Vec<Vec<Polynomial>> = expansion.outputs.iter().map(|o| o.fields.clone()).collect();
    let mut best = factored_graph(&atoms, &outputs);
    let mut choices = Vec::new();
    // Each root merged where the whole graph gets cheaper, greedily (a root is tried once,
    // by its definition: merging renames the atoms that mention it).
    let mut tried = std::collections::HashSet::new();
    loop {
        let next = roots::candidates(&atoms, &outputs).into_iter().find(|&r| tried.insert(atoms.definition(r).clone()));
        let Some(root) = next else {
            break;
        };
        let (merged_atoms, merged_outputs) = roots::merged(&atoms, &outputs, root);
        let trial = factored_graph(&merged_atoms, &merged_outputs);
        if trial.operations.cost() < best.operations.cost() {
            choices.push(format!(
                "a square root's quotients by others taken as one root each (√M/√N as √(M/N)): {} square roots instead of {}",
                trial.operations.square_roots, best.operations.square_roots
            ));
            (best, atoms, outputs) = (trial, merged_atoms, merged_outputs);
        }
    }
    let shared = products::shared_products(&best);
    if shared.operations.cost() < best.operations.cost() {
        choices.push(format!(
            "products re-associated so that shared factors are multiplied once: {} multiplications instead of {}",
            shared.operations.multiplications, best.operations.multiplications
        ));
        best = shared;
    }
    best.choices = choices;
    best
}

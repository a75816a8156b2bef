//! Products re-associated so that factors several products share are multiplied once: the
//! optimiser's last rewrite, on the built graph.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use super::graph::{counted, Graph, Node, NodeId, Optimised};
use crate::functions::Cost;
use crate::rational::Rational;

/// A factor of a product being re-associated: a node of the old graph, or a product of two
/// factors shared by several products.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
enum Factor {
    Node(NodeId),
    Pair(usize),
}

const MULTIPLICATION_LATENCY: u32 = 4;

/// Cycles until a node's value is ready, roughly as on a current x86 core (the order of
/// magnitude is what matters: a square root or division is three or four multiplications).
fn latency(node: &Node) -> u32 {
    match node {
        Node::Constant(_) | Node::Input(..) => 0,
        Node::Add(..) | Node::Sub(..) | Node::Mul(..) => MULTIPLICATION_LATENCY,
        Node::Neg(_) => 1,
        Node::Div(..) => 13,
        Node::Call(function, _) => match function.cost() {
            Cost::SquareRoot => 15,
            Cost::Trigonometric => 40,
            Cost::Sign | Cost::Comparison => 2,
            Cost::Free => 0,
        },
    }
}

/// The order that multiplies factors ready at `ready` two earliest first (no other order has
/// the product ready sooner), as the factors' positions: each step multiplies the two given
/// (a position `≥ ready.len()` is an earlier step's product).
fn earliest_order(ready: &[u32]) -> Vec<(usize, usize)> {
    let mut pending: BTreeSet<(u32, usize)> = ready.iter().enumerate().map(|(i, &r)| (r, i)).collect();
    let mut steps = Vec::new();
    while pending.len() > 1 {
        let (Some((ra, a)), Some((rb, b))) = (pending.pop_first(), pending.pop_first()) else {
            break;
        };
        pending.insert((ra.max(rb) + MULTIPLICATION_LATENCY, ready.len() + steps.len()));
        steps.push((a, b));
    }
    steps
}

/// The graph with its products re-associated so that factors several products share are
/// multiplied once: each product (a tree of multiplications whose inner products are used
/// nowhere else) is flattened into its factors, and the pair of factors that the most
/// products contain is made one factor, again and again while a pair is shared (Re-Pair, as
/// in grammar compression). `((y·z)·r)·s`, `s·(r·(x·z))` and `t·(r·s)` become `u = r·s`,
/// `v = z·u`, `y·v`, `x·v`, `t·u`: five multiplications instead of seven. Each product then
/// multiplies its factors two earliest-ready first, so a late factor (a square root's result)
/// waits for one multiplication, not a chain. A product's value does not depend on its
/// association beyond rounding (`n` roundings of `n + 1` factors, whatever the order).
///
/// Every shared pair counts, also one that delays a product: counting only the pairs that
/// delay none, by the same latencies, shares fewer multiplications and runs no faster.
pub(super) fn shared_products(optimised: &Optimised) -> Optimised {
    let Optimised { nodes, outputs, reachable, uses, .. } = optimised;
    let is_mul = |id: NodeId| matches!(nodes[id], Node::Mul(..));
    // An inner product: used once, by a multiplication.
    let mut inner = vec![false; nodes.len()];
    for &id in reachable {
        if let Node::Mul(a, b) = nodes[id] {
            for child in [a, b] {
                if is_mul(child) && uses[child] == 1 {
                    inner[child] = true;
                }
            }
        }
    }
    // When each node is ready (children come first), and each outermost product's factors.
    let mut ready = vec![0u32; nodes.len()];
    let mut products: BTreeMap<NodeId, Vec<Factor>> = BTreeMap::new();
    for &id in reachable {
        let children = nodes[id].children().into_iter().map(|c| ready[c]).max().unwrap_or(0);
        ready[id] = children + latency(&nodes[id]);
        if !is_mul(id) || inner[id] {
            continue;
        }
        let mut factors = Vec::new();
        let mut stack = vec![id];
        while let Some(node) = stack.pop() {
            match nodes[node] {
                Node::Mul(a, b) if node == id || inner[node] => stack.extend([a, b]),
                _ => factors.push(Factor::Node(node)),
            }
        }
        factors.sort();
        products.insert(id, factors);
    }
    // Re-Pair: the most shared pair (the first of them) becomes a factor, while one is
    // shared by two products or more.
    let mut pairs: Vec<(Factor, Factor)> = Vec::new();
    loop {
        let mut counts: BTreeMap<(Factor, Factor), usize> = BTreeMap::new();
        for factors in products.values() {
            let mut seen = BTreeSet::new();
            for i in 0..factors.len() {
                for j in i + 1..factors.len() {
                    if seen.insert((factors[i], factors[j])) {
                        *counts.entry((factors[i], factors[j])).or_default() += 1;
                    }
                }
            }
        }
        let best = counts.iter().max_by_key(|&(pair, count)| (*count, std::cmp::Reverse(*pair)));
        let Some((&pair, _)) = best.filter(|&(_, &count)| count >= 2) else {
            break;
        };
        let factor = Factor::Pair(pairs.len());
        pairs.push(pair);
        for factors in products.values_mut() {
            let Some(i) = factors.iter().position(|&f| f == pair.0) else {
                continue;
            };
            let Some(j) = factors.iter().rposition(|&f| f == pair.1).filter(|&j| j != i) else {
                continue;
            };
            factors.remove(i.max(j));
            factors.remove(i.min(j));
            factors.push(factor);
            factors.sort();
        }
    }
    // When each shared pair is ready (a pair only pairs earlier factors).
    let mut pair_ready: Vec<u32> = Vec::new();
    let ready_of = |pair_ready: &[u32], factor: Factor| match factor {
        Factor::Node(id) => ready[id],
        Factor::Pair(k) => pair_ready[k],
    };
    for &(a, b) in &pairs {
        let time = ready_of(&pair_ready, a).max(ready_of(&pair_ready, b)) + MULTIPLICATION_LATENCY;
        pair_ready.push(time);
    }
    // The new graph, node by node in the old order (children first).
    let mut graph = Graph::default();
    let mut new_id: HashMap<NodeId, NodeId> = HashMap::new();
    let mut pair_nodes: HashMap<usize, NodeId> = HashMap::new();
    for &id in reachable {
        if inner[id] {
            continue;
        }
        let node = match (&nodes[id], products.get(&id)) {
            (_, Some(factors)) => {
                let steps = earliest_order(&factors.iter().map(|&f| ready_of(&pair_ready, f)).collect::<Vec<_>>());
                let mut values: Vec<NodeId> =
                    factors.iter().map(|&f| build_factor(&mut graph, &new_id, &pairs, &mut pair_nodes, f)).collect();
                for (a, b) in steps {
                    let product = graph.mul(values[a], values[b]);
                    values.push(product);
                }
                values.last().copied().unwrap_or_else(|| graph.constant(Rational::ONE))
            }
            (Node::Add(a, b), None) => graph.add(new_id[a], new_id[b]),
            (Node::Sub(a, b), None) => graph.sub(new_id[a], new_id[b]),
            (Node::Div(a, b), None) => graph.node(Node::Div(new_id[a], new_id[b])),
            (Node::Neg(a), None) => graph.neg(new_id[a]),
            (Node::Call(function, arguments), None) => {
                graph.node(Node::Call(*function, arguments.iter().map(|a| new_id[a]).collect()))
            }
            (Node::Mul(..), None) => unreachable!("every outer product is flattened"),
            (leaf @ (Node::Constant(_) | Node::Input(..)), None) => graph.node(leaf.clone()),
        };
        new_id.insert(id, node);
    }
    let outputs = outputs.iter().map(|fields| fields.iter().map(|id| new_id[id]).collect()).collect();
    counted((graph, outputs))
}

/// The node of a factor of [`shared_products`], building a shared pair on first use.
fn build_factor(
    graph: &mut Graph,
    new_id: &HashMap<NodeId, NodeId>,
    pairs: &[(Factor, Factor)],
    pair_nodes: &mut HashMap<usize, NodeId>,
    factor: Factor,
) -> NodeId {
    match factor {
        Factor::Node(id) => new_id[&id],
        Factor::Pair(k) => {
            if let Some(&id) = pair_nodes.get(&k) {
                return id;
            }
            let (a, b) = pairs[k];
            let a = build_factor(graph, new_id, pairs, pair_nodes, a);
            let b = build_factor(graph, new_id, pairs, pair_nodes, b);
            let id = graph.mul(a, b);
            pair_nodes.insert(k, id);
            id
        }
    }
}

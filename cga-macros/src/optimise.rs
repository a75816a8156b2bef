//! Symbolic multivectors → one named expression graph: the optimiser's stage. Each output
//! coefficient (an exact polynomial over the inputs and the named temporaries) is factored
//! Horner-style and built into a hash-consed graph, so a sub-expression reached from
//! anywhere — the same sum, product, call or reciprocal — is one node, and the operations
//! are counted from the nodes the outputs reach.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use crate::expand::Expansion;
use crate::functions::{Cost, ScalarFunction};
use crate::polynomial::{Access, Atom, AtomId, Atoms, Polynomial, Rational};

/// A node of the graph: its index.
pub type NodeId = usize;

/// One scalar operation of the generated code.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Node {
    Constant(Rational),
    Input(usize, Access),
    Add(NodeId, NodeId),
    Sub(NodeId, NodeId),
    Mul(NodeId, NodeId),
    Div(NodeId, NodeId),
    Neg(NodeId),
    /// A `cga_core::Scalar` method of one to three arguments.
    Call(ScalarFunction, Vec<NodeId>),
}

impl Node {
    /// The nodes it reads.
    pub fn children(&self) -> Vec<NodeId> {
        match *self {
            Node::Constant(_) | Node::Input(..) => Vec::new(),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => vec![a, b],
            Node::Neg(a) => vec![a],
            Node::Call(_, ref arguments) => arguments.clone(),
        }
    }
}

/// The scalar operations a block's expansion performs at run time.
#[derive(Clone, Copy, Default, PartialEq, Eq, Debug)]
pub struct OperationCount {
    pub additions: usize,
    pub multiplications: usize,
    pub divisions: usize,
    pub square_roots: usize,
    pub negations: usize,
    /// Transcendental calls: `sin`, `cos`, `atan2` and `exp`.
    pub trigonometric: usize,
    /// `abs` and `signum` calls.
    pub sign_functions: usize,
    /// `max`, `min` and `select` calls.
    pub comparisons: usize,
}

/// A variable of the factored form: an atom, or its reciprocal.
type Variable = (AtomId, bool);
type Term = (BTreeMap<Variable, u32>, Rational);

#[derive(Default)]
struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, NodeId>,
    atom_nodes: HashMap<AtomId, NodeId>,
    reciprocal_nodes: HashMap<AtomId, NodeId>,
    /// Every factored polynomial, by its sorted terms: the same sum is one node however
    /// (and from wherever) it is reached.
    factored_cache: HashMap<Vec<Term>, NodeId>,
    /// `1/t` computed as `c · (1/s)²` where `s = √(c·t)` and `1/s` is needed anyway: a
    /// product instead of a division (`x / |x|` and `x / |x|²` in one block).
    reciprocal_by_root: HashMap<AtomId, (AtomId, Rational)>,
    /// Named sums computed anyway (found by a first build), longest first: a multiple of one
    /// written out inside another polynomial is read back as the name (`Polynomial::refolded`).
    refoldable: Vec<(AtomId, Polynomial)>,
    /// The atoms being built, innermost last: a definition refolds only names that do not
    /// depend on it, so no name is built from itself.
    building: Vec<AtomId>,
}

impl Graph {
    fn node(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = self.nodes.len();
        self.nodes.push(node.clone());
        self.index.insert(node, id);
        id
    }

    fn constant_of(&self, id: NodeId) -> Option<Rational> {
        match self.nodes[id] {
            Node::Constant(c) => Some(c),
            _ => None,
        }
    }

    fn negated(&self, id: NodeId) -> Option<NodeId> {
        match self.nodes[id] {
            Node::Neg(inner) => Some(inner),
            _ => None,
        }
    }

    fn constant(&mut self, value: Rational) -> NodeId {
        self.node(Node::Constant(value))
    }

    fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(inner) = self.negated(a) {
            return inner;
        }
        if let Some(c) = self.constant_of(a) {
            return self.constant(c.neg());
        }
        self.node(Node::Neg(a))
    }

    fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if self.constant_of(a).is_some_and(Rational::is_zero) {
            return b;
        }
        if self.constant_of(b).is_some_and(Rational::is_zero) {
            return a;
        }
        if let Some(inner) = self.negated(b) {
            return self.sub(a, inner);
        }
        if let Some(inner) = self.negated(a) {
            return self.sub(b, inner);
        }
        self.node(Node::Add(a.min(b), a.max(b)))
    }

    fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if let Some(inner) = self.negated(b) {
            return self.add(a, inner);
        }
        if self.constant_of(a).is_some_and(Rational::is_zero) {
            return self.neg(b);
        }
        self.node(Node::Sub(a, b))
    }

    fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        for (x, y) in [(a, b), (b, a)] {
            match self.constant_of(x) {
                Some(c) if c.is_one() => return y,
                Some(c) if c.neg().is_one() => return self.neg(y),
                Some(c) if c.is_zero() => return x,
                _ => {}
            }
            if let Some(inner) = self.negated(x) {
                let product = self.mul(inner, y);
                return self.neg(product);
            }
        }
        self.node(Node::Mul(a.min(b), a.max(b)))
    }

    fn variable(&mut self, atoms: &Atoms, (atom, reciprocal): Variable) -> NodeId {
        let value = self.atom(atoms, atom);
        if !reciprocal {
            return value;
        }
        if let Some(&id) = self.reciprocal_nodes.get(&atom) {
            return id;
        }
        let id = match self.reciprocal_by_root.get(&atom) {
            Some(&(root, scale)) => {
                let inverse_root = self.variable(atoms, (root, true));
                let square = self.mul(inverse_root, inverse_root);
                let scale = self.constant(scale);
                self.mul(scale, square)
            }
            None => {
                let one = self.constant(Rational::ONE);
                self.node(Node::Div(one, value))
            }
        };
        self.reciprocal_nodes.insert(atom, id);
        id
    }

    fn atom(&mut self, atoms: &Atoms, atom: AtomId) -> NodeId {
        if let Some(&id) = self.atom_nodes.get(&atom) {
            return id;
        }
        self.building.push(atom);
        let id = match atoms.definition(atom) {
            Atom::Input { param, access } => self.node(Node::Input(*param, access.clone())),
            Atom::Call(function, arguments) => {
                let arguments = arguments.iter().map(|p| self.polynomial(atoms, p)).collect();
                self.node(Node::Call(*function, arguments))
            }
            Atom::Cut(p) => self.polynomial(atoms, p),
        };
        self.building.pop();
        self.atom_nodes.insert(atom, id);
        id
    }

    fn polynomial(&mut self, atoms: &Atoms, p: &Polynomial) -> NodeId {
        let refolded;
        let p = if self.refoldable.is_empty() {
            p
        } else {
            refolded = self.refolded(atoms, p);
            &refolded
        };
        let terms: Vec<Term> = p
            .terms()
            .map(|(monomial, c)| (monomial.iter().map(|&(a, e)| ((a, e < 0), e.unsigned_abs())).collect(), c))
            .collect();
        self.factored(atoms, terms)
    }

    /// `p` with every multiple of a refoldable name's definition read back as the name.
    fn refolded(&self, atoms: &Atoms, p: &Polynomial) -> Polynomial {
        let mut p = p.clone();
        let building = &self.building;
        let allowed = |name: AtomId| building.iter().all(|&b| !depends_on(atoms, name, b));
        // Each refold removes at least one term, so this ends.
        'again: loop {
            for (name, definition) in self.refoldable.iter().filter(|(name, _)| allowed(*name)) {
                if let Some(folded) = p.refolded(*name, definition) {
                    p = folded;
                    continue 'again;
                }
            }
            return p;
        }
    }

    fn monomial(&mut self, atoms: &Atoms, monomial: &BTreeMap<Variable, u32>) -> NodeId {
        let mut product = self.constant(Rational::ONE);
        for (&variable, &exponent) in monomial {
            let base = self.variable(atoms, variable);
            let mut power = base;
            for _ in 1..exponent {
                power = self.mul(power, base);
            }
            product = self.mul(product, power);
        }
        product
    }

    /// Horner-like factoring: pull out a shared coefficient and monomial, then split on the
    /// variable that occurs in the most terms.
    fn factored(&mut self, atoms: &Atoms, mut terms: Vec<Term>) -> NodeId {
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        if let Some(&id) = self.factored_cache.get(&terms) {
            return id;
        }
        let key = terms.clone();
        let id = self.factored_uncached(atoms, terms);
        self.factored_cache.insert(key, id);
        id
    }

    fn factored_uncached(&mut self, atoms: &Atoms, mut terms: Vec<Term>) -> NodeId {
        if terms.is_empty() {
            return self.constant(Rational::ZERO);
        }
        if terms.iter().all(|(_, c)| c.is_negative()) {
            let negated = terms.into_iter().map(|(m, c)| (m, c.neg())).collect();
            let inner = self.factored(atoms, negated);
            return self.neg(inner);
        }
        let magnitude = terms[0].1.abs();
        if !magnitude.is_one() && terms.iter().all(|(_, c)| c.abs() == magnitude) {
            let Some(inverse) = magnitude.recip() else {
                return self.constant(Rational::ZERO);
            };
            let scaled = terms.into_iter().map(|(m, c)| (m, c.mul(inverse))).collect();
            let inner = self.factored(atoms, scaled);
            let factor = self.constant(magnitude);
            return self.mul(factor, inner);
        }
        if terms.len() == 1 {
            let (monomial, c) = &terms[0];
            let product = self.monomial(atoms, monomial);
            let factor = self.constant(*c);
            return self.mul(factor, product);
        }
        let common = divide_out_common_monomial(&mut terms);
        if !common.is_empty() {
            let factor = self.monomial(atoms, &common);
            let inner = self.factored(atoms, terms);
            return self.mul(factor, inner);
        }
        let mut occurrences: BTreeMap<Variable, usize> = BTreeMap::new();
        for (monomial, _) in &terms {
            for v in monomial.keys() {
                *occurrences.entry(*v).or_default() += 1;
            }
        }
        let best = occurrences.iter().max_by_key(|&(v, n)| (*n, std::cmp::Reverse(*v))).map(|(v, n)| (*v, *n));
        match best {
            Some((variable, count)) if count >= 2 => {
                let (mut with, mut without): (Vec<Term>, Vec<Term>) =
                    terms.into_iter().partition(|(m, _)| m.contains_key(&variable));
                // with = g · A, g the monomial all its terms share (the variable and more):
                // g is one product, so sums with the same factor share it (a common scale).
                let factor_monomial = divide_out_common_monomial(&mut with);
                let mut factor = self.monomial(atoms, &factor_monomial);
                // without = c · h · A as well: (variable · g + c · h) · A.
                let rest_monomial = divide_out_common_monomial(&mut without);
                if let Some(ratio) = proportional(&without, &with) {
                    let rest = self.factored(atoms, vec![(rest_monomial, ratio)]);
                    factor = self.add(factor, rest);
                    let inner = self.factored(atoms, with);
                    return self.mul(factor, inner);
                }
                restore_common_monomial(&mut without, &rest_monomial);
                let inner = self.factored(atoms, with);
                let product = self.mul(factor, inner);
                let rest = self.factored(atoms, without);
                self.add(product, rest)
            }
            _ => {
                let mut sum = self.constant(Rational::ZERO);
                for term in terms {
                    let node = self.factored(atoms, vec![term]);
                    sum = self.add(sum, node);
                }
                sum
            }
        }
    }
}

/// Whether the atom `name` is `atom` or is computed from it (through named definitions and
/// call arguments).
fn depends_on(atoms: &Atoms, name: AtomId, atom: AtomId) -> bool {
    let mut stack = vec![name];
    let mut seen = BTreeSet::new();
    while let Some(a) = stack.pop() {
        if a == atom {
            return true;
        }
        if !seen.insert(a) {
            continue;
        }
        let parts: Vec<&Polynomial> = match atoms.definition(a) {
            Atom::Cut(p) => vec![p],
            Atom::Call(_, arguments) => arguments.iter().collect(),
            Atom::Input { .. } => Vec::new(),
        };
        stack.extend(parts.into_iter().flat_map(Polynomial::atoms_in));
    }
    false
}

/// Divides every term by the monomial they all share and returns it.
fn divide_out_common_monomial(terms: &mut [Term]) -> BTreeMap<Variable, u32> {
    let Some(first) = terms.first() else {
        return BTreeMap::new();
    };
    let mut common = first.0.clone();
    common.retain(|v, e| {
        *e = terms.iter().map(|(m, _)| m.get(v).copied().unwrap_or(0)).min().unwrap_or(0);
        *e > 0
    });
    for (monomial, _) in terms.iter_mut() {
        for (v, e) in &common {
            let remaining = monomial[v] - e;
            if remaining == 0 {
                monomial.remove(v);
            } else {
                monomial.insert(*v, remaining);
            }
        }
    }
    common
}

/// Multiplies every term by `common` (undoes [`divide_out_common_monomial`]).
fn restore_common_monomial(terms: &mut [Term], common: &BTreeMap<Variable, u32>) {
    for (monomial, _) in terms.iter_mut() {
        for (v, e) in common {
            *monomial.entry(*v).or_default() += e;
        }
    }
}

/// `c` when `a = c · b` (the same monomials, proportional coefficients).
fn proportional(a: &[Term], b: &[Term]) -> Option<Rational> {
    if a.is_empty() || a.len() != b.len() {
        return None;
    }
    let sorted = |terms: &[Term]| {
        let mut terms = terms.to_vec();
        terms.sort_by(|x, y| x.0.cmp(&y.0));
        terms
    };
    let (a, b) = (sorted(a), sorted(b));
    let ratio = a[0].1.mul(b[0].1.recip()?);
    let same = a.iter().zip(&b).all(|((ma, ca), (mb, cb))| ma == mb && *ca == cb.mul(ratio));
    (same && !ratio.is_overflow()).then_some(ratio)
}

/// The graph of a block's outputs, for `emit`.
pub struct Optimised {
    /// Every node built (some unreachable from the outputs).
    pub nodes: Vec<Node>,
    /// The node of each output field, output by output.
    pub outputs: Vec<Vec<NodeId>>,
    /// The nodes the outputs reach, in index order (so every node comes after its children).
    pub reachable: BTreeSet<NodeId>,
    /// How many times each node is read (by a node the outputs reach, or as an output).
    pub uses: Vec<usize>,
    /// What the reachable nodes cost at run time.
    pub operations: OperationCount,
    /// What this stage chose, one line each (for `cga_expansion!`).
    pub choices: Vec<String>,
}

/// Builds the graph of an expansion's outputs, shares the products' common factors and counts
/// its operations.
pub fn optimise(expansion: &Expansion) -> Optimised {
    let optimised = factored_graph(expansion);
    let mut shared = shared_products(&optimised);
    if shared.operations.cost() >= optimised.operations.cost() {
        return optimised;
    }
    shared.choices.push(format!(
        "products re-associated so that shared factors are multiplied once: {} multiplications instead of {}",
        shared.operations.multiplications, optimised.operations.multiplications
    ));
    shared
}

/// The graph of an expansion's outputs, each polynomial factored.
fn factored_graph(expansion: &Expansion) -> Optimised {
    let atoms = &expansion.atoms;
    let build = |reciprocal_by_root, refoldable| {
        let mut graph = Graph { reciprocal_by_root, refoldable, ..Graph::default() };
        let outputs: Vec<Vec<NodeId>> =
            expansion.outputs.iter().map(|o| o.fields.iter().map(|p| graph.polynomial(atoms, p)).collect()).collect();
        (graph, outputs)
    };
    let (graph, outputs) = build(HashMap::new(), Vec::new());
    // Reciprocals of a radicand and of its root both in use: build again, the radicand's
    // from the root's.
    let by_root: HashMap<AtomId, (AtomId, Rational)> = graph
        .reciprocal_nodes
        .keys()
        .filter_map(|&root| match atoms.definition(root) {
            Atom::Call(ScalarFunction::Sqrt, radicand) => match radicand[0].as_single_term() {
                Some((monomial, scale)) => match monomial.as_slice() {
                    [(t, 1)] if graph.reciprocal_nodes.contains_key(t) => Some((*t, (root, scale))),
                    _ => None,
                },
                None => None,
            },
            _ => None,
        })
        .collect();
    // And the named sums the code computes anyway, to read back where they are written out.
    let mut refoldable: Vec<(AtomId, Polynomial)> = graph
        .atom_nodes
        .keys()
        .filter_map(|&atom| match atoms.definition(atom) {
            Atom::Cut(p) if p.len() >= 2 => Some((atom, p.clone())),
            _ => None,
        })
        .collect();
    refoldable.sort_by_key(|(atom, p)| (std::cmp::Reverse(p.len()), *atom));
    let plain = if by_root.is_empty() { (graph, outputs) } else { build(by_root.clone(), Vec::new()) };
    // Reading a sum back as its name can also split a sum the factoring shared between
    // polynomials, so each name is kept only where it makes the whole code cheaper: greedily,
    // longest first, or all of them where that is cheaper still.
    let mut best = counted(plain);
    if refoldable.is_empty() {
        return best;
    }
    let mut accepted: Vec<(AtomId, Polynomial)> = Vec::new();
    // (With one candidate, "all at once" is the greedy trial itself.)
    let all = (refoldable.len() > 1).then(|| counted(build(by_root.clone(), refoldable.clone())));
    for candidate in refoldable {
        let mut trial = accepted.clone();
        trial.push(candidate);
        let optimised = counted(build(by_root.clone(), trial.clone()));
        if optimised.operations.cost() < best.operations.cost() {
            best = optimised;
            accepted = trial;
        }
    }
    // All of them at once, where that is cheaper still (names that only pay off together).
    match all {
        Some(all) if all.operations.cost() < best.operations.cost() => all,
        _ => best,
    }
}

impl OperationCount {
    /// The cost the optimiser minimises where it compares two forms of the same code: every
    /// operation, a division or call (square root, sine…) as four.
    pub fn cost(&self) -> usize {
        self.additions
            + self.multiplications
            + self.negations
            + 4 * (self.divisions + self.square_roots + self.trigonometric)
            + self.sign_functions
            + self.comparisons
    }
}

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
/// (Counting only the pairs that delay no product, by the same latencies, shares less — the
/// `ik` block 61 multiplications against 58 — and measured no faster.)
fn shared_products(optimised: &Optimised) -> Optimised {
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

/// The graph's reachable nodes, their uses and its operation count.
fn counted((graph, outputs): (Graph, Vec<Vec<NodeId>>)) -> Optimised {
    // Which nodes are reachable, and how often each is used.
    let mut uses = vec![0usize; graph.nodes.len()];
    let mut reachable = BTreeSet::new();
    let mut stack: Vec<NodeId> = outputs.iter().flatten().copied().collect();
    for &id in &stack {
        uses[id] += 1;
    }
    while let Some(id) = stack.pop() {
        if reachable.insert(id) {
            for child in graph.nodes[id].children() {
                uses[child] += 1;
                stack.push(child);
            }
        }
    }

    let mut operations = OperationCount::default();
    for &id in &reachable {
        match &graph.nodes[id] {
            Node::Add(..) | Node::Sub(..) => operations.additions += 1,
            Node::Mul(..) => operations.multiplications += 1,
            Node::Div(..) => operations.divisions += 1,
            Node::Neg(_) => operations.negations += 1,
            Node::Call(function, _) => match function.cost() {
                Cost::SquareRoot => operations.square_roots += 1,
                Cost::Trigonometric => operations.trigonometric += 1,
                Cost::Sign => operations.sign_functions += 1,
                Cost::Comparison => operations.comparisons += 1,
                Cost::Free => {}
            },
            Node::Constant(_) | Node::Input(..) => {}
        }
    }
    Optimised { nodes: graph.nodes, outputs, reachable, uses, operations, choices: Vec::new() }
}

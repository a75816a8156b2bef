//! The optimiser's graph: each output coefficient (an exact polynomial over the inputs and
//! the named temporaries) factored Horner-style and built into a hash-consed graph, so a
//! sub-expression reached from anywhere — the same sum, product, call or reciprocal — is one
//! node; a named sum written out inside another polynomial read back as the name where that
//! makes the code cheaper; and the operations counted from the nodes the outputs reach.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use crate::functions::{Cost, ScalarFunction};
use crate::polynomial::{Access, Atom, AtomId, Atoms, Polynomial};
use crate::rational::Rational;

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

/// The hash-consed graph being built: one node per distinct operation.
#[derive(Default)]
pub(super) struct Graph {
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
    pub(super) fn node(&mut self, node: Node) -> NodeId {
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

    pub(super) fn constant(&mut self, value: Rational) -> NodeId {
        self.node(Node::Constant(value))
    }

    pub(super) fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(inner) = self.negated(a) {
            return inner;
        }
        if let Some(c) = self.constant_of(a) {
            return self.constant(c.neg());
        }
        self.node(Node::Neg(a))
    }

    pub(super) fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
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

    pub(super) fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if let Some(inner) = self.negated(b) {
            return self.add(a, inner);
        }
        if self.constant_of(a).is_some_and(Rational::is_zero) {
            return self.neg(b);
        }
        self.node(Node::Sub(a, b))
    }

    pub(super) fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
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

/// The graph of a block's outputs, ready to be printed by a back end.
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

/// The graph of a block's outputs, each polynomial factored.
pub(super) fn factored_graph(atoms: &Atoms, fields: &[Vec<Polynomial>]) -> Optimised {
    let build = |reciprocal_by_root, refoldable| {
        let mut graph = Graph { reciprocal_by_root, refoldable, ..Graph::default() };
        let outputs: Vec<Vec<NodeId>> =
            fields.iter().map(|o| o.iter().map(|p| graph.polynomial(atoms, p)).collect()).collect();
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

/// The graph's reachable nodes, their uses and its operation count.
pub(super) fn counted((graph, outputs): (Graph, Vec<Vec<NodeId>>)) -> Optimised {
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

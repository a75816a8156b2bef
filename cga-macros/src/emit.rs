//! Symbolic multivectors → straight-line scalar Rust. Polynomials are factored Horner-style,
//! built into a hash-consed expression graph (so common subexpressions exist once), and
//! every node used more than once becomes a `let`.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::expand::{Expansion, Input};
use crate::polynomial::{Access, Atom, AtomId, Atoms, Polynomial, Rational};
use crate::types::{NamedType, Storage};

type NodeId = usize;

#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Function {
    Sqrt,
    Abs,
    Signum,
    Sin,
    Cos,
    Max,
    Min,
    Select,
}

#[derive(Clone, PartialEq, Eq, Hash, Debug)]
enum Node {
    Constant(Rational),
    Input(usize, Access),
    Add(NodeId, NodeId),
    Sub(NodeId, NodeId),
    Mul(NodeId, NodeId),
    Div(NodeId, NodeId),
    Neg(NodeId),
    Call(Function, NodeId),
    /// A two-argument function (`max`, `min`).
    Call2(Function, NodeId, NodeId),
    /// `select(c, a, b)`.
    Call3(Function, NodeId, NodeId, NodeId),
}

impl Node {
    fn children(&self) -> Vec<NodeId> {
        match *self {
            Node::Constant(_) | Node::Input(..) => Vec::new(),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Call2(_, a, b) => vec![a, b],
            Node::Neg(a) | Node::Call(_, a) => vec![a],
            Node::Call3(_, a, b, c) => vec![a, b, c],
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
    /// `sin` and `cos` calls.
    pub trigonometric: usize,
    /// `abs` and `signum` calls.
    pub sign_functions: usize,
    /// `max` and `min` calls.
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
        let one = self.constant(Rational::ONE);
        let id = self.node(Node::Div(one, value));
        self.reciprocal_nodes.insert(atom, id);
        id
    }

    fn atom(&mut self, atoms: &Atoms, atom: AtomId) -> NodeId {
        if let Some(&id) = self.atom_nodes.get(&atom) {
            return id;
        }
        let call = |graph: &mut Graph, function, p: &Polynomial| {
            let argument = graph.polynomial(atoms, p);
            graph.node(Node::Call(function, argument))
        };
        let id = match atoms.definition(atom) {
            Atom::Input { param, access } => self.node(Node::Input(*param, access.clone())),
            Atom::Sqrt(p) => call(self, Function::Sqrt, p),
            Atom::Abs(p) => call(self, Function::Abs, p),
            Atom::Signum(p) => call(self, Function::Signum, p),
            Atom::Sin(p) => call(self, Function::Sin, p),
            Atom::Cos(p) => call(self, Function::Cos, p),
            Atom::Max(a, b) | Atom::Min(a, b) => {
                let function =
                    if matches!(atoms.definition(atom), Atom::Max(..)) { Function::Max } else { Function::Min };
                let (a, b) = (self.polynomial(atoms, a), self.polynomial(atoms, b));
                self.node(Node::Call2(function, a, b))
            }
            Atom::Select(c, a, b) => {
                let (c, a, b) = (self.polynomial(atoms, c), self.polynomial(atoms, a), self.polynomial(atoms, b));
                self.node(Node::Call3(Function::Select, c, a, b))
            }
            Atom::Cut(p) => self.polynomial(atoms, p),
        };
        self.atom_nodes.insert(atom, id);
        id
    }

    fn polynomial(&mut self, atoms: &Atoms, p: &Polynomial) -> NodeId {
        let terms: Vec<Term> = p
            .terms()
            .map(|(monomial, c)| (monomial.iter().map(|&(a, e)| ((a, e < 0), e.unsigned_abs())).collect(), c))
            .collect();
        self.factored(atoms, terms)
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

/// The generated code of a block.
pub struct Emitted {
    /// The block's replacement: a generic function and its call.
    pub tokens: TokenStream,
    /// The function body, one statement per line, for inspection.
    pub source: String,
    pub operations: OperationCount,
}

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
pub fn emit(expansion: &Expansion) -> Emitted {
    let mut graph = Graph::default();
    let outputs: Vec<Vec<NodeId>> = expansion
        .outputs
        .iter()
        .map(|o| o.fields.iter().map(|p| graph.polynomial(&expansion.atoms, p)).collect())
        .collect();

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
            Node::Call(Function::Sqrt, _) => operations.square_roots += 1,
            Node::Call(Function::Sin | Function::Cos, _) => operations.trigonometric += 1,
            Node::Call(Function::Abs | Function::Signum, _) => operations.sign_functions += 1,
            Node::Call(Function::Max | Function::Min | Function::Select, _) | Node::Call2(..) | Node::Call3(..) => {
                operations.comparisons += 1
            }
            Node::Constant(_) | Node::Input(..) => {}
        }
    }

    let params: Vec<&Input> = expansion.inputs.iter().collect();
    let mut names: HashMap<NodeId, TokenStream> = HashMap::new();
    // Inlined nodes without their parentheses, for output fields.
    let mut bare: HashMap<NodeId, TokenStream> = HashMap::new();
    let mut statements = Vec::new();
    for &id in &reachable {
        let expression = match &graph.nodes[id] {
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
                    Node::Call(function, a) => {
                        let a = operand(a);
                        let function = format_ident!("{}", format!("{function:?}").to_lowercase());
                        quote!(T::#function(#a))
                    }
                    Node::Call2(function, a, b) => {
                        let (a, b) = (operand(a), operand(b));
                        let function = format_ident!("{}", format!("{function:?}").to_lowercase());
                        quote!(T::#function(#a, #b))
                    }
                    Node::Call3(function, a, b, c) => {
                        let (a, b, c) = (operand(a), operand(b), operand(c));
                        let function = format_ident!("{}", format!("{function:?}").to_lowercase());
                        quote!(T::#function(#a, #b, #c))
                    }
                    Node::Constant(_) | Node::Input(..) => unreachable!("handled above"),
                }
            }
        };
        let simple = matches!(graph.nodes[id], Node::Constant(_) | Node::Input(..));
        if simple
            || (uses[id] <= 1
                && !matches!(graph.nodes[id], Node::Call(..) | Node::Call2(..) | Node::Call3(..) | Node::Div(..)))
        {
            // Single-use nodes are inlined, parenthesised so precedence is explicit.
            names.insert(id, if simple { expression.clone() } else { quote!((#expression)) });
            bare.insert(id, expression);
        } else {
            let name = format_ident!("t{}", statements.len());
            statements.push(quote!(let #name = #expression;));
            names.insert(id, quote!(#name));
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

    let mut source: Vec<String> = statements.iter().map(|s| pretty(s.clone())).collect();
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
    Emitted { tokens, source: source.join("\n"), operations }
}

/// Renders generated tokens the way rustfmt would write a simple expression: `T::sqrt(t0)`,
/// `a * -b`, `Circle { e23: t1, … }` (proc-macro2's `to_string` spaces every token).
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

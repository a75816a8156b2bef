//! The stages in order: `parse`, then `expand` and `optimise` (with the refinements and
//! without, kept where cheapest), from the Rust origin and, for a block `origin` accepts,
//! from its first point, then the Rust back end of `emit`; behind a panic guard, so that any
//! input becomes code or `compile_error!`.

use proc_macro2::TokenStream;

use crate::emit::{self, Emitted};
use crate::expand::{expand, Expansion, Refinements};
use crate::optimise::{optimise, Optimised};
use crate::origin;
use crate::parse::{parse_block, Block};

/// Runs the pipeline; any input becomes code or `compile_error!`, never a panic.
fn pipeline(input: TokenStream) -> Result<Emitted, syn::Error> {
    let block = parse_block(input)?;
    let (expansion, graph) = best_expansion(&block, false)?;
    if origin::eligible(&block) {
        // From the first point (its own errors, a type only the translated values fit, leave
        // the expansion from the Rust origin in place). Kept where it costs at most a quarter
        // more: its digits are worth that (the raw coordinates' terms cancel where points are
        // far from the origin and close to each other).
        if let Ok((mut translated, translated_graph)) = best_expansion(&block, true) {
            let (cost, absolute) = (translated_graph.operations.cost(), graph.operations.cost());
            if 4 * cost <= 5 * absolute {
                translated.choices.push(format!(
                    "the points measured from the first one (differences named), the values moved back by its translator: {cost} operations (a division or call as four) against {absolute} from the Rust origin"
                ));
                return Ok(emit::rust::emit(&translated, translated_graph));
            }
        }
    }
    Ok(emit::rust::emit(&expansion, graph))
}

/// The block expanded and optimised, the cheapest of the refinements' variants.
fn best_expansion(block: &Block, local_origin: bool) -> Result<(Expansion, Optimised), syn::Error> {
    let (expansion, refined) = expand(block, Refinements::On, local_origin)?;
    let graph = optimise(&expansion);
    // The refinements (values numbered against earlier norms, a sum's multiples named through
    // its name, products as one number; a named sum's rational content out of the name)
    // usually pay, not always: where one changed anything, the block is also expanded
    // without them and with the content out, and the cheapest code kept.
    if !refined {
        return Ok((expansion, graph));
    }
    let mut candidates = vec![(Refinements::On, expansion, graph)];
    for variant in [Refinements::Off, Refinements::WithContent] {
        let (expansion, _) = expand(block, variant, local_origin)?;
        let graph = optimise(&expansion);
        candidates.push((variant, expansion, graph));
    }
    let costs: Vec<usize> = candidates.iter().map(|(_, _, graph)| graph.operations.cost()).collect();
    // The first of the cheapest (a tie keeps the refinements without the content).
    let best = (0..candidates.len()).min_by_key(|&i| (costs[i], i)).unwrap_or(0);
    let (variant, mut expansion, graph) = candidates.swap_remove(best);
    if costs.iter().any(|&c| c != costs[0]) {
        let name = match variant {
            Refinements::Off => "no refinements",
            Refinements::On => "the refinements (norm numbering, names' multiples, products as one number)",
            Refinements::WithContent => "the refinements, and names without their rational content,",
        };
        expansion.choices.push(format!(
            "{name} kept: {} operations (a division or call as four), against {} with the refinements, {} without, {} with the content out",
            costs[best], costs[0], costs[1], costs[2]
        ));
    }
    Ok((expansion, graph))
}

/// The pipeline behind a panic guard: an internal bug still becomes a compile error.
pub fn guarded(input: TokenStream) -> Result<Emitted, syn::Error> {
    std::panic::catch_unwind(move || pipeline(input)).unwrap_or_else(|_| {
        Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            "internal error in cga! (please report it with this block)",
        ))
    })
}

#[cfg(test)]
mod never_panics {
    //! Any input becomes code or `compile_error!`: these call the unguarded pipeline, so a
    //! panic anywhere in it fails the test.
    use super::pipeline;
    use proc_macro2::TokenStream;
    use proptest::prelude::*;

    const ELBOW: &str = "
        let pw = up(x, y, z);
        let s1: DualSphere = pw - 0.5 * l2 * l2 * einf;
        let s2: DualOriginSphere = e0 - 0.5 * l1 * l1 * einf;
        let c_e: DualCircle = s1 ^ s2;
        let l_sw: DualLine = dual(e0 ^ pw ^ einf);
        let pi: DualPlane = dual(up(0.0, 0.0, 1.0) ^ pw ^ e0 ^ einf);
        let q: Rotor = cos(0.5 * s) + sin(0.5 * s) * l_sw / norm(l_sw);
        let pp: PointPair = dual(c_e ^ (q * pi * reverse(q)));
        let inv = inverse(einf << pp);
        let pe: Multivector = grade((sqrt(scalar(pp << pp)) - pp) * inv, 1) + 0.0 * e12345;
        (c_e, pe)
    ";

    const VOCABULARY: &[&str] = &[
        "let",
        "a",
        "b",
        "x",
        "=",
        ";",
        ":",
        "DualSphere",
        "DualCircle",
        "Point",
        "Multivector",
        "Scalar",
        "e1",
        "e0",
        "einf",
        "e12",
        "e31",
        "e45",
        "e6",
        "e11",
        "+",
        "-",
        "*",
        "^",
        "<<",
        ">>",
        "/",
        "|",
        "&",
        "!",
        ".",
        "(",
        ")",
        ",",
        "dual",
        "reverse",
        "up",
        "sqrt",
        "abs",
        "grade",
        "inverse",
        "norm",
        "scalar",
        "sin",
        "0.5",
        "0",
        "2",
        "5",
        "6",
        "{",
        "}",
        "[",
        "]",
        "'a",
        "\"s\"",
        "1e400",
        "fn",
        "->",
        "use",
        "f",
    ];

    fn expand(source: &str) -> Result<(), String> {
        let Ok(tokens) = source.parse::<TokenStream>() else {
            return Ok(()); // not even Rust tokens: the compiler rejects it before cga! runs
        };
        match pipeline(tokens) {
            Ok(emitted) => syn::parse2::<syn::Expr>(emitted.tokens).map(|_| ()).map_err(|e| e.to_string()),
            Err(error) => {
                // The error renders as compile_error! tokens.
                let _ = error.to_compile_error();
                Ok(())
            }
        }
    }

    #[test]
    fn every_prefix_of_a_real_block_is_handled() {
        let tokens: Vec<String> = ELBOW.parse::<TokenStream>().unwrap().into_iter().map(|t| t.to_string()).collect();
        for end in 0..=tokens.len() {
            expand(&tokens[..end].join(" ")).unwrap();
        }
        let full = pipeline(ELBOW.parse().unwrap());
        assert!(full.is_ok(), "{:?}", full.err());
    }

    #[test]
    fn known_hard_inputs() {
        for source in [
            "",
            ";",
            "x",
            "let",
            "e",
            "einf",
            "e0inf ^ e0inf",
            "1e400 * x",
            "99999999999999999999999999999999999999999999 * x",
            "grade(x, 0.5)",
            "grade(x)",
            "up()",
            "up(e1)",
            "sqrt(0)",
            "sqrt(4) + sqrt(2) * sqrt(2)",
            "x / 0",
            "inverse(0)",
            "let a: Multivector = a; inverse(a)",
            "sandwich(0, x) + sandwich(e1 + e12, x) + sandwich(1 + e123, e4)",
            "let a: Multivector = a; let p: Point = p; (sandwich(a, p), sandwich(p, a), sandwich(p, p))",
            "project(x, 0) + reject(e1, einf) + project(e1, e1 + e12) + commutator(x)",
            "let a: Multivector = a; (project(a, a), reject(a, e12), commutator(a, a))",
            "let a: Point = a; let b: Point = a; (a, b, a << b)",
            "(x,)",
            "()",
            "let x = x; x",
            "let a = 1; let a = a + 1; a",
            "abs(-x) + signum(0) + signum(-2) + sin(0) + cos(0)",
            "self.l1 * e1 + std::f64::consts::PI * e2",
            // Facts that would rewrite forever are refused.
            "let w = unit(z * e1 + q * e2 + p * e3); let v = unit(x * e1 + y * e2 + z * e3, p); v",
            "let v = unit(x * e1 + x * e2 + z * e3); v",
            "let v = unit(x * e1 + y * e2 + z * e3, z); v",
            // Helpers, well and badly formed.
            "fn f(a: Scalar) -> Scalar { a * a } f(x) + f(f(y))",
            "fn f(a: Scalar) -> Scalar { f(a) } f(x)",
            "fn f(a: Scalar) -> Scalar { g(a) } fn g(b: Scalar) -> Scalar { f(b) } f(x) + g(x)",
            "fn f(a: Scalar) -> Scalar { let b = a; } f(x)",
            "fn f(a: Scalar) -> Scalar { (a, a) } f(x)",
            "fn f(a: Scalar) -> Scalar { a } fn f(a: Scalar) -> Scalar { a + 1 } f(x)",
            "fn f(a: Scalar) -> Scalar { a } fn f(a: Scalar) -> Scalar { a } f(x)",
            "fn dual(a: Scalar) -> Scalar { a } dual(x)",
            "fn f(a: Nope) -> Scalar { a } f(x)",
            "fn f(a: Scalar) -> Nope { a } f(x)",
            "fn f(a: Scalar) { a } f(x)",
            "fn f(self) -> Scalar { 1 } f()",
            "fn f<T>(a: T) -> Scalar { a } x",
            "fn f(a: Point) -> Vector { a } f(e1)",
            "fn f(a: Scalar) -> Scalar { fn g() -> Scalar { 1 } a } f(x)",
            "fn f(a: Scalar) -> Scalar { y * a } f(x) + f(x)",
            "use g; x",
            "use g as _; x",
        ] {
            expand(source).unwrap();
        }
    }

    fn expression() -> impl Strategy<Value = String> {
        let leaf = prop::sample::select(vec!["x", "y", "a", "e1", "e0", "einf", "e23", "2.0", "0.5", "up(x, y, x)"])
            .prop_map(str::to_string);
        leaf.prop_recursive(5, 48, 2, |inner| {
            prop_oneof![
                (
                    inner.clone(),
                    prop::sample::select(vec!["+", "-", "*", "^", "<<", ">>", "|", "&", "/"]),
                    inner.clone()
                )
                    .prop_map(|(a, op, b)| format!("({a} {op} {b})")),
                (
                    prop::sample::select(vec![
                        "dual",
                        "undual",
                        "reverse",
                        "scalar",
                        "sqrt",
                        "abs",
                        "norm",
                        "normalize",
                        "inverse",
                        "sin"
                    ]),
                    inner.clone()
                )
                    .prop_map(|(f, a)| format!("{f}({a})")),
                (prop::sample::select(vec!["sandwich", "commutator", "project", "reject"]), inner.clone(), inner)
                    .prop_map(|(f, a, b)| format!("{f}({a}, {b})")),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn random_token_sequences_never_panic(words in prop::collection::vec(prop::sample::select(VOCABULARY), 0..24)) {
            prop_assert!(expand(&words.join(" ")).is_ok());
        }

        #[test]
        fn random_well_formed_expressions_never_panic(e in expression(), typed in prop::sample::select(vec!["Multivector", "DualCircle", "Scalar", "Rotor"])) {
            let block = format!("let a: Multivector = a; let r: {typed} = {e}; let m: Multivector = {e}; (r, m)");
            prop_assert!(expand(&block).is_ok());
        }
    }
}

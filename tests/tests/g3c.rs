//! The g3c suite: everyday CGA algorithms of pygae/clifford's `clifford/tools/g3c`,
//! ported plainly (no `cut`, `unit` or `select`; the library's helpers such as
//! `normalise_n_minus_1` and `meet` written out), each written once (`suite!`) and run three
//! ways: the `cga!` expansion in f64 (what is under test), the same expansion in double-double,
//! and the lines step by step on the dense reference `Multivector` in double-double (`reference`)
//! and in f64. Inputs are points at coordinates ≈ 10, the library's scale, and near-degenerate
//! configurations (the second half of the points close to the first: lines 1–3° apart,
//! nearly tangent spheres).
//!
//! The checks: the expansion agrees with the dense reference (the macro's algebra); its f64
//! error against the double-double reference is within the target (1e-11 relative) or no worse
//! than the step-by-step f64 evaluation's; and the cost of every algorithm and of the whole
//! suite (the README's table) may only go down.

#[path = "g3c/reference.rs"]
mod reference;

use cga_core::{Expansion, Scalar};
use reference::{input, Wide, M};

/// One algorithm of the suite, as the checks call it.
struct Algorithm {
    name: &'static str,
    inputs: usize,
    cost: Expansion,
    expanded_f64: fn(&[f64]) -> [f64; 32],
    expanded_wide: fn(&[f64]) -> [f64; 32],
    reference_wide: fn(&[f64]) -> [f64; 32],
    reference_f64: fn(&[f64]) -> [f64; 32],
}

macro_rules! suite {
    (blades $blades:tt; $(
        $(#[doc = $doc:literal])*
        fn $name:ident($($argument:ident),* $(,)?) { $($body:tt)* }
    )*) => {
        $(
            #[allow(clippy::too_many_arguments, clippy::just_underscores_and_digits)]
            mod $name {
                use super::*;

                cga_core::cga_fn! {
                    $(#[doc = $doc])*
                    pub fn expanded<T: Scalar>($($argument: T),*) -> ::cga_core::Multivector<T> {
                        $($body)*
                    }
                    /// Its cost.
                    pub const COST;
                }

                /// The same lines on the dense reference, in double-double.
                #[allow(unused_variables, dead_code, clippy::eq_op)]
                pub fn stepwise_wide($($argument: M<Wide>),*) -> M<Wide> {
                    use crate::reference::*;
                    type Multivector = M<Wide>;
                    type Point = M<Wide>;
                    let $blades = blades::<Wide>();
                    $($body)*
                }

                /// The same lines on the dense reference, in f64.
                #[allow(unused_variables, dead_code, clippy::eq_op)]
                pub fn stepwise_f64($($argument: M<f64>),*) -> M<f64> {
                    use crate::reference::*;
                    type Multivector = M<f64>;
                    type Point = M<f64>;
                    let $blades = blades::<f64>();
                    $($body)*
                }

                pub fn algorithm() -> Algorithm {
                    Algorithm {
                        name: stringify!($name),
                        inputs: [$(stringify!($argument)),*].len(),
                        cost: COST,
                        expanded_f64: |x| {
                            let &[$($argument),*] = x else { unreachable!() };
                            expanded($($argument),*).coefficients
                        },
                        expanded_wide: |x| {
                            let &[$($argument),*] = x else { unreachable!() };
                            expanded($(Wide::from_f64($argument)),*).coefficients.map(Wide::to_f64)
                        },
                        reference_wide: |x| {
                            let &[$($argument),*] = x else { unreachable!() };
                            stepwise_wide($(input($argument)),*).0.coefficients.map(Wide::to_f64)
                        },
                        reference_f64: |x| {
                            let &[$($argument),*] = x else { unreachable!() };
                            stepwise_f64($(input($argument)),*).0.coefficients
                        },
                    }
                }
            }
        )*

        fn algorithms() -> Vec<Algorithm> {
            vec![$($name::algorithm()),*]
        }
    };
}

include!("g3c/algorithms.rs");

/// Pseudo-random coordinates in [−10, 10] (SplitMix64), reproducible.
fn coordinates(seed: u64, n: usize) -> Vec<f64> {
    (0..n as u64)
        .map(|i| {
            let mut z = (seed * 1000 + i).wrapping_add(0x9E37_79B9_7F4A_7C15);
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
        })
        .collect()
}

/// A near-degenerate configuration: the second half of the points within ±`spread` of the
/// first half's (two lines ≈ 1–3° apart and close, spheres through nearly the same points).
fn near_degenerate(seed: u64, n: usize, spread: f64) -> Vec<f64> {
    let mut x = coordinates(seed, n);
    let offsets = coordinates(seed + 77, n);
    let half = n / 2;
    for i in half..n {
        x[i] = x[i - half] + offsets[i] * spread / 10.0;
    }
    x
}

/// The cases each algorithm is run on: generic ones and near-degenerate ones.
fn cases(inputs: usize) -> Vec<(String, Vec<f64>)> {
    let mut cases: Vec<_> = (1..=20).map(|seed| (format!("generic {seed}"), coordinates(seed, inputs))).collect();
    for (seed, spread) in [(31, 0.5), (32, 0.3), (33, 0.2), (34, 0.5), (35, 0.3)] {
        cases.push((format!("near-degenerate {seed} (±{spread})"), near_degenerate(seed, inputs, spread)));
    }
    cases
}

/// `max |a − b| / max |b|`.
fn relative_error(a: &[f64; 32], b: &[f64; 32]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let error = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    error / scale
}

#[test]
fn the_suite_has_twenty_algorithms_or_more() {
    assert!(algorithms().len() >= 20, "{}", algorithms().len());
}

/// The expansion is the algorithm: in double-double it agrees with the dense reference's
/// step-by-step evaluation to 1e-12 on every case (its constants are f64's).
#[test]
fn every_expansion_agrees_with_the_dense_reference() {
    for algorithm in algorithms() {
        for (case, x) in cases(algorithm.inputs) {
            let (ours, theirs) = ((algorithm.expanded_wide)(&x), (algorithm.reference_wide)(&x));
            assert!(
                ours.iter().chain(&theirs).all(|v| v.is_finite()),
                "{} {case}: {ours:?} {theirs:?}",
                algorithm.name
            );
            let error = relative_error(&ours, &theirs);
            // Not 1e-30: the expansion's constants are rounded to f64 (`T::from_f64`), and a
            // near-degenerate case amplifies that; an algebra error would be of order 1.
            assert!(error < 1e-12, "{} {case}: {error:e}\n{ours:?}\n{theirs:?}", algorithm.name);
        }
    }
}

/// The f64 expansion against the double-double reference, with the step-by-step f64
/// evaluation's error beside it; the table the README shows.
#[test]
fn every_expansion_is_accurate_in_f64() {
    let mut report = Vec::new();
    for algorithm in algorithms() {
        let (mut worst, mut worst_stepwise) = (0.0f64, 0.0f64);
        for (_, x) in cases(algorithm.inputs) {
            let truth = (algorithm.reference_wide)(&x);
            worst = worst.max(relative_error(&(algorithm.expanded_f64)(&x), &truth));
            worst_stepwise = worst_stepwise.max(relative_error(&(algorithm.reference_f64)(&x), &truth));
        }
        // 1e-11 relative, or no worse than evaluating the lines one by one in f64.
        assert!(
            worst <= 1e-11 || worst <= worst_stepwise,
            "{}: {worst:e} (step by step {worst_stepwise:e})",
            algorithm.name
        );
        let ops = algorithm.cost.operations;
        report.push(format!(
            "| `{}` | {} | {} | {} | {} | {worst:.1e} | {worst_stepwise:.1e} |",
            algorithm.name, ops.multiplications, ops.additions, ops.divisions, ops.square_roots
        ));
    }
    let header = "| algorithm | mul | add | div | sqrt | f64 error | step by step f64 |\n|---|---|---|---|---|---|---|";
    println!("\n{header}\n{}", report.join("\n"));
}

/// The suite's total cost today: a bound that may only go down (issue 10's target: 2 500
/// multiplications for the whole suite, without hints).
#[test]
fn the_suite_costs_no_more_than_today() {
    let total: usize = algorithms().iter().map(|a| a.cost.operations.multiplications).sum();
    let additions: usize = algorithms().iter().map(|a| a.cost.operations.additions).sum();
    println!("{total} mul, {additions} add");
    assert!(total <= TOTAL_MULTIPLICATIONS, "{total}");
}

/// Issue 10's target is 2 500.
const TOTAL_MULTIPLICATIONS: usize = 1581;

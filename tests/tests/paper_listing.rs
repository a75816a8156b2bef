//! The paper's section 3 listing (`benches::natural::paper_listing`, the `cga_natural`
//! benchmark row), line by line in `cga!` as the paper writes it — no `cut`,
//! `unit` or `select`, the `q3` slip fixed (`c4` → `c3`) and the elbow's `−qi` as `+qi` for
//! this project's rotor convention — against the same lines on the
//! dense reference `Multivector`, and its cost: a bound that may only go down, below Maple's
//! simplification (82 mul / 42 add / 5 div / 7 sqrt; the hand-tuned `ik` block: 65 / 27 / 4 / 4).
//!
//! `let qs: Rotor` and `let p_e: Point` type: the blades that vanish only through relations
//! between earlier results (the elbow lies on the sphere it was cut from) are found to be 0 by
//! identity testing through the named values (`cga-macros/src/identity.rs`).

use benches::natural::{paper_listing, PAPER_LISTING};
use cga_core::Multivector;

/// The same lines on the dense reference, in f64 (`reference`) and f32 (`reference_f32`).
macro_rules! reference {
    ($name:ident, $t:ty) => {
        fn $name(pw: [$t; 3], l1: $t, l2: $t, sangle: $t) -> (Multivector<$t>, Multivector<$t>, Multivector<$t>) {
            let blade = |name| Multivector::<$t>::blade(name).unwrap();
            let (e0, einf, e1, e3, e32, e21) =
                (blade("e0"), blade("einf"), blade("e1"), blade("e3"), blade("e32"), blade("e21"));
            let s = Multivector::scalar;
            let pw = Multivector::up(pw[0], pw[1], pw[2]);
            let s1 = pw - einf.scale(0.5 * l2 * l2);
            let s2 = e0 - einf.scale(0.5 * l1 * l1);
            let c_e = s1 ^ s2;
            let l_sw = (e0 ^ pw ^ einf).dual();
            let pi_swivel_0 = (Multivector::up(0.0, 0.0, 1.0) ^ pw ^ e0 ^ einf).dual();
            let norm_l_sw = (l_sw * l_sw.reverse()).scalar_part().sqrt();
            let q_swivel = s((sangle / 2.0).cos()) + l_sw.scale((sangle / 2.0).sin() / norm_l_sw);
            let pi_swivel = q_swivel * pi_swivel_0 * q_swivel.reverse();
            let pp = (c_e ^ pi_swivel).dual().grade(2);
            let einf_pp = einf << pp;
            let inv_einf_pp = einf_pp.scale(1.0 / (einf_pp * einf_pp.reverse()).scalar_part());
            let p_e = ((s(-(pp << pp).scalar_part().sqrt()) + pp) * inv_einf_pp).scale(-1.0).grade(1);
            let l_se = (e0 ^ p_e ^ einf).dual();
            let l_ew = (p_e ^ pw ^ einf).dual();
            let c4 = -(l_se << l_ew).scalar_part() / (l1 * l2);
            let qe = s(((1.0 + c4) / 2.0).sqrt()) + e32.scale(((1.0 - c4) / 2.0).sqrt());
            let p_ze = e3.scale(l1) + einf.scale(0.5 * l1 * l1) + e0;
            let pi_m = p_ze - p_e;
            let pi_e = (p_ze ^ p_e ^ e0 ^ einf).dual();
            let l_m = pi_e ^ pi_m;
            let q12 = l_m.scale(1.0 / (l_m * l_m.reverse()).scalar_part().sqrt());
            let pi_yz2 = q12 * e1 * q12.reverse();
            let sign = (pw << pi_yz2).scalar_part().signum();
            let norm_pi_swivel = (pi_swivel * pi_swivel.reverse()).scalar_part().sqrt();
            let c3 = -(pi_yz2 << pi_swivel).scalar_part() / norm_pi_swivel;
            let q3 = s(((1.0 + c3) / 2.0).sqrt()) + e21.scale(((1.0 - c3) / 2.0).sqrt() * sign);
            (q12 * q3, qe, p_e)
        }
    };
}
reference!(reference, f64);
reference!(reference_f32, f32);

#[test]
fn the_listing_agrees_with_the_dense_reference() {
    for (pw, sangle) in
        [([1.1, 1.1, 1.1], 0.5), ([0.3, -1.2, 1.6], -2.0), ([-1.5, 0.4, -0.9], 3.0), ([0.7, 0.2, 2.2], 1.2)]
    {
        let (l1, l2) = (1.4, 1.3);
        let (qs, qe, p_e) = paper_listing(pw[0], pw[1], pw[2], l1, l2, sangle);
        let (rs, re, rp) = reference(pw, l1, l2, sangle);
        for (ours, theirs, what) in [(qs, rs, "qs"), (qe, re, "qe"), (p_e, rp, "p_e")] {
            for (a, b) in ours.coefficients.iter().zip(&theirs.coefficients) {
                assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{what} at {pw:?}: {ours:?} vs {theirs:?}");
            }
        }
        // And the listing solves the arm: the elbow on both spheres.
        let elbow = [p_e.coefficients[1], p_e.coefficients[2], p_e.coefficients[4]];
        let to_wrist = ((elbow[0] - pw[0]).powi(2) + (elbow[1] - pw[1]).powi(2) + (elbow[2] - pw[2]).powi(2)).sqrt();
        let from_shoulder = (elbow[0].powi(2) + elbow[1].powi(2) + elbow[2].powi(2)).sqrt();
        assert!((from_shoulder - l1).abs() < 1e-12 && (to_wrist - l2).abs() < 1e-12, "{elbow:?}");
    }
}

/// Today's cost of the listing as written (763 mul / 609 add before `let`s were named
/// automatically, 187 / 75 before named divisors cancelled, 117 before square constants left
/// the roots, 107 / 42 before a sum's multiples by inputs were named as multiples of its
/// name, 105 / 7 div before `x / |x|` became a sign, 102 / 40 before values were numbered
/// against earlier norms, 94 / 6 div before a product of calls was named and a product
/// divided once, 93 before names lost their rational content, 92 before a part of a sum was
/// numbered on its own — the elbow's `p_e·w` as the law of cosines —, 89 before products
/// were re-associated to share their factors, 84 / 8 sqrt before a quotient of roots was
/// one root): a bound that may only go
/// down (issue 10's target is Maple's 82 mul / 42 add / 5 div / 7 sqrt, the goal the
/// hand-tuned block's 65 / 27 / 4 / 4).
#[test]
fn the_listing_costs_no_more_than_today() {
    let ops = PAPER_LISTING.operations;
    println!("{ops}");
    assert!(ops.multiplications <= 81 && ops.additions <= 34, "{ops}");
    assert!(ops.divisions <= 5 && ops.square_roots <= 7, "{ops}");
}

/// Issue 10's precision rule on the listing: in f32, over the benchmark's targets, the expansion
/// closes forward kinematics no worse than the same lines evaluated step by step on the dense
/// reference in f32: mean and 99th-percentile wrist error, NaN poses, misses beyond 1e-5 of
/// the reach.
#[test]
fn the_expansion_is_as_accurate_as_step_by_step_evaluation_in_f32() {
    fn quaternion(r: &Multivector<f32>) -> glam::Quat {
        let c = &r.coefficients;
        glam::Quat::from_xyzw(-c[0b110], c[0b101], -c[0b011], c[0]).normalize()
    }
    let (targets, swivels) = benches::many_inputs_f32(10_000);
    let (l1, l2) = (benches::L1 as f32, benches::L2 as f32);
    /// What a solver's poses score.
    #[derive(Debug)]
    struct Score {
        mean: f64,
        p99: f32,
        worst: f32,
        nan: usize,
        misses: usize,
    }
    let score = |solve: &dyn Fn(glam::Vec3, f32) -> (glam::Quat, glam::Quat)| {
        let (mut errors, mut nan) = (Vec::new(), 0);
        for (&target, &swivel) in targets.iter().zip(&swivels) {
            let (qs, qe) = solve(target, swivel);
            if !qs.is_finite() || !qe.is_finite() {
                nan += 1;
                continue;
            }
            let wrist = qs * (glam::Vec3::Z * l1 + qe * (glam::Vec3::Z * l2));
            errors.push((wrist - target).length() / (l1 + l2));
        }
        errors.sort_by(f32::total_cmp);
        let n = errors.len();
        Score {
            mean: errors.iter().map(|&e| f64::from(e)).sum::<f64>() / n as f64,
            p99: errors[n * 99 / 100],
            worst: errors[n - 1],
            nan,
            misses: errors.iter().filter(|&&e| e > 1e-5).count(),
        }
    };
    let expanded = score(&|t, s| {
        let (qs, qe) = benches::natural::solve(l1, l2, [t.x, t.y, t.z], s);
        (glam::Quat::from_array(qs), glam::Quat::from_array(qe))
    });
    let stepwise = score(&|t, s| {
        let (qs, qe, _) = reference_f32([t.x, t.y, t.z], l1, l2, s);
        (quaternion(&qs), quaternion(&qe))
    });
    println!("expanded {expanded:?}, step by step {stepwise:?}");
    // Measured (10 000 targets): mean 3.4e-7 / 3.7e-7, 99th percentile 1.8e-6 / 2.9e-6,
    // 0 / 1 NaN, 19 / 20 misses. The worst single target (1.9e-4 / 1.2e-4, a pose that
    // depends on the last bits of the distance at full extension) only shows the rounding's
    // luck: on 100 000 targets it is 2.45e-4 for both, with 3 / 7 NaN and 149 / 220 misses.
    let typical = expanded.mean <= stepwise.mean && expanded.p99 <= stepwise.p99;
    let (nan, misses) = (expanded.nan <= stepwise.nan, 2 * expanded.misses <= 3 * stepwise.misses);
    let worst = expanded.worst <= 2.0 * stepwise.worst;
    assert!(typical && nan && misses && worst, "expanded {expanded:?} vs step by step {stepwise:?}");
}

/// Transparency: the expansion reports what the optimiser chose, the norm
/// numbering (the turned swivel plane's norm is the plane's), the numbering of a sum's part,
/// the best of three among them, the roots' quotients and the products' shared factors.
#[test]
fn the_listing_reports_what_the_optimiser_chose() {
    let choices = PAPER_LISTING.choices;
    assert!(
        choices
            .contains("`norm_pi_swivel`: a square root's radicand found equal to a shorter form through earlier norms"),
        "{choices}"
    );
    assert!(choices.contains("`norm_einf_pp`: the scalar coefficient(s) found equal to a shorter form"), "{choices}");
    // c4's terms in the elbow's named coordinates, p_e·w, numbered on their own (the law of
    // cosines), apart from the −L1² that keeps the whole from being one term.
    assert!(
        choices.contains("`c4`: in the scalar coefficient(s), the terms in named values found equal to a shorter form"),
        "{choices}"
    );
    // Which variant of the best of three is kept, with the three costs.
    let kept = choices.lines().find(|line| line.contains("kept:")).unwrap_or_default();
    assert!(kept.starts_with("the refinements") && kept.contains("199 without"), "{choices}");
    // q12's 1/|l_m| times q3's half-angle roots, each one root of the quotient: |l_m| itself
    // is no longer needed, its square is.
    assert!(
        choices.contains(
            "a square root's quotients by others taken as one root each (√M/√N as √(M/N)): 7 square roots instead of 8"
        ),
        "{choices}"
    );
    // The products' shared factors (the swivel's sin θ / |w| in three products, the
    // elbow's L1 · (2 p_e,z − 2 L1) in two).
    assert!(
        choices.contains(
            "products re-associated so that shared factors are multiplied once: 81 multiplications instead of 89"
        ),
        "{choices}"
    );
}

//! Quick A/B timing on a shared, noisy machine: the minimum over 2000 runs of 1024 solves, one
//! implementation per process (interleaving them in one process slows all of them). For
//! deciding between two versions of the code; the README's numbers come from criterion.
//!
//! `cargo build --release -p benches --example min_time`, then
//! `target/release/examples/min_time 0` (0 cga, 1 conventional, 2 glam_by_hand, 3 cga_batch,
//! 4 cga f64, 5 conventional f64, 6 glam_by_hand f64; comma-separated for several).

use glam::{DVec3, Vec3};
use std::hint::black_box;
use std::time::Instant;

/// The three single-target solvers in one precision, each a function of its own (as in a
/// criterion closure): the sum of the shoulders' `w` over the inputs.
macro_rules! solvers {
    ($module:ident, $t:ident, $Vec3:ident, $Arm:ident, $precision:ident) => {
        mod $module {
            use super::*;
            #[inline(never)]
            pub fn cga(arm: &ik::$Arm, t: &[$Vec3], s: &[$t]) -> $t {
                t.iter().zip(s).map(|(&t, &s)| arm.solve(black_box(t), black_box(s)).unwrap().shoulder.w).sum()
            }
            #[inline(never)]
            pub fn conventional(l1: $t, l2: $t, t: &[$Vec3], s: &[$t]) -> $t {
                let solve = |t, s| benches::conventional::$precision::solve(l1, l2, t, s).shoulder.w;
                t.iter().zip(s).map(|(&t, &s)| solve(black_box(t), black_box(s))).sum()
            }
            #[inline(never)]
            pub fn glam(l1: $t, l2: $t, t: &[$Vec3], s: &[$t]) -> $t {
                let solve = |t, s| benches::glam_by_hand::$precision::solve(l1, l2, t, s).0.w;
                t.iter().zip(s).map(|(&t, &s)| solve(black_box(t), black_box(s))).sum()
            }
        }
    };
}

solvers!(f32_solvers, f32, Vec3, Arm, single);
solvers!(f64_solvers, f64, DVec3, DArm, double);

#[inline(never)]
fn batch(arm: &ik::Arm, t: &[Vec3], s: &[f32], poses: &mut [ik::ArmPose]) -> f32 {
    arm.solve_many(t, s, poses).unwrap();
    poses[0].shoulder.w
}

fn main() {
    let (targets, swivels) = benches::inputs_f32();
    let (t64, s64) = benches::inputs_f64();
    let (l1, l2) = black_box((1.4f32, 1.3f32));
    let (m1, m2) = black_box((1.4f64, 1.3f64));
    let arm = ik::Arm::new(l1, l2).unwrap();
    let darm = ik::DArm::new(m1, m2).unwrap();
    let selected = std::env::args().nth(1);
    let selected = selected.as_deref();
    let mut best = [f64::MAX; 7];
    let mut poses = vec![ik::ArmPose { shoulder: glam::Quat::IDENTITY, elbow: glam::Quat::IDENTITY }; targets.len()];
    for _ in 0..2000 {
        for which in (0..7).filter(|w| selected.is_none_or(|a| a.split(',').any(|x| x == w.to_string()))) {
            let start = Instant::now();
            let s = match which {
                0 => f32_solvers::cga(&arm, &targets, &swivels) as f64,
                1 => f32_solvers::conventional(l1, l2, &targets, &swivels) as f64,
                2 => f32_solvers::glam(l1, l2, &targets, &swivels) as f64,
                3 => batch(&arm, &targets, &swivels, &mut poses) as f64,
                4 => f64_solvers::cga(&darm, &t64, &s64),
                5 => f64_solvers::conventional(m1, m2, &t64, &s64),
                _ => f64_solvers::glam(m1, m2, &t64, &s64),
            };
            black_box(s);
            best[which] = best[which].min(start.elapsed().as_nanos() as f64 / targets.len() as f64);
        }
    }
    let names = ["cga", "conventional", "glam", "batch", "cga64", "conv64", "glam64"];
    for (n, b) in names.iter().zip(best) {
        if b < f64::MAX {
            print!("{n} {b:.1}  ");
        }
    }
    println!();
}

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

#[inline(never)]
fn cga(arm: &ik::Arm, t: &[Vec3], s: &[f32]) -> f32 {
    t.iter().zip(s).map(|(&t, &s)| arm.solve(black_box(t), black_box(s)).unwrap().shoulder.w).sum()
}
#[inline(never)]
fn conv(l1: f32, l2: f32, t: &[Vec3], s: &[f32]) -> f32 {
    t.iter()
        .zip(s)
        .map(|(&t, &s)| benches::conventional::single::solve(l1, l2, black_box(t), black_box(s)).shoulder.w)
        .sum()
}
#[inline(never)]
fn glam(l1: f32, l2: f32, t: &[Vec3], s: &[f32]) -> f32 {
    t.iter().zip(s).map(|(&t, &s)| benches::glam_by_hand::single::solve(l1, l2, black_box(t), black_box(s)).0.w).sum()
}
#[inline(never)]
fn batch(arm: &ik::Arm, t: &[Vec3], s: &[f32], poses: &mut [ik::ArmPose]) -> f32 {
    arm.solve_many(t, s, poses).unwrap();
    poses[0].shoulder.w
}
#[inline(never)]
fn cga64(arm: &ik::DArm, t: &[DVec3], s: &[f64]) -> f64 {
    t.iter().zip(s).map(|(&t, &s)| arm.solve(black_box(t), black_box(s)).unwrap().shoulder.w).sum()
}
#[inline(never)]
fn conv64(l1: f64, l2: f64, t: &[DVec3], s: &[f64]) -> f64 {
    t.iter()
        .zip(s)
        .map(|(&t, &s)| benches::conventional::double::solve(l1, l2, black_box(t), black_box(s)).shoulder.w)
        .sum()
}
#[inline(never)]
fn glam64(l1: f64, l2: f64, t: &[DVec3], s: &[f64]) -> f64 {
    t.iter().zip(s).map(|(&t, &s)| benches::glam_by_hand::double::solve(l1, l2, black_box(t), black_box(s)).0.w).sum()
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
                0 => cga(&arm, &targets, &swivels) as f64,
                1 => conv(l1, l2, &targets, &swivels) as f64,
                2 => glam(l1, l2, &targets, &swivels) as f64,
                3 => batch(&arm, &targets, &swivels, &mut poses) as f64,
                4 => cga64(&darm, &t64, &s64),
                5 => conv64(m1, m2, &t64, &s64),
                _ => glam64(m1, m2, &t64, &s64),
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

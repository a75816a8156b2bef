//! `cga` and `ik` driven with Bevy's math types, no conversion anywhere: `bevy_math`'s
//! `Vec3`, `Quat` and `Mat4` are glam's, and this crate's lockfile holds one glam (0.32,
//! Bevy 0.19's). In a Bevy project of your own, one command gets there from a fresh
//! lockfile: `cargo update -p glam@0.34.3 --precise 0.32.1` (the version Bevy pins).
//!
//! Run with `cargo run --manifest-path bevy-interop/Cargo.toml`; it exits non-zero if any
//! result is wrong.

use bevy_math::{Mat4, Quat, Vec3};
use cga_core::{cga, Point};

fn main() {
    // An ozz-style two-bone job on a straight arm along +X, bent to reach (1, 1, 0).
    let job = ik::TwoBoneIk {
        start: Mat4::IDENTITY,
        mid: Mat4::from_translation(Vec3::X),
        end: Mat4::from_translation(2.0 * Vec3::X),
        target: Vec3::new(1.0, 1.0, 0.0),
        pole: Vec3::Y,
        mid_axis: Vec3::Z,
        twist: 0.0,
        soften: 1.0,
        weight: 1.0,
    };
    let correction = job.solve().expect("the target is within reach");
    let (start, mid): (Quat, Quat) = (correction.start, correction.mid);
    let end = start * Vec3::X + start * mid * Vec3::X;
    assert!(end.abs_diff_eq(job.target, 1e-5), "two-bone end {end} misses {}", job.target);
    println!("TwoBoneIk: end joint at {end}");

    // The paper's arm: a Bevy target in, Bevy rotations out.
    let arm = ik::Arm::new(1.4, 1.3).expect("valid lengths");
    let target = Vec3::new(1.1, 1.1, 1.1);
    let pose = arm.solve(target, 0.5).expect("reachable");
    let shoulder: Quat = pose.shoulder;
    let (_, wrist) = arm.forward(&pose);
    assert!(wrist.abs_diff_eq(target, 1e-5), "arm wrist {wrist} misses {target}");
    println!("Arm: shoulder rotation {shoulder}, wrist at {wrist}");

    // A cga! block on Bevy vectors: the squared distance of two points.
    let (a, b) = (Vec3::new(0.0, 0.0, 0.0), Vec3::new(3.0, 4.0, 0.0));
    let (pa, pb): (Point<f32>, Point<f32>) = (a.into(), b.into());
    let squared: f32 = cga! { let pa: Point = pa; let pb: Point = pb; -2.0 * (pa << pb) };
    assert_eq!(squared, 25.0);
    let back: Vec3 = pb.into();
    assert_eq!(back, b);
    println!("cga!: |b − a|² = {squared}");
}

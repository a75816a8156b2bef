//! Runs one f32 solver over the benchmark inputs 100 times, for
//! `valgrind --tool=callgrind` (instruction counts are stable on a shared machine, unlike
//! timings): `cargo build --release -p benches --example profile_solve`, then
//! `valgrind --tool=callgrind target/release/examples/profile_solve cga` (or `conventional`,
//! `glam_by_hand`, `cga_batch`; `cga_f64`, `conventional_f64`, `glam_by_hand_f64` for the f64 ones).

use std::hint::black_box;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_else(|| "cga".into());
    let (targets, swivels) = benches::inputs_f32();
    // Run-time lengths, as in benches/ik.rs: constants would fold into the baselines.
    let (l1, l2) = black_box((1.4f32, 1.3f32));
    let arm = ik::Arm::new(l1, l2).unwrap();
    let mut sum = 0.0;
    if which == "cga_batch" {
        let mut poses =
            vec![ik::ArmPose { shoulder: glam::Quat::IDENTITY, elbow: glam::Quat::IDENTITY }; targets.len()];
        for _ in 0..100 {
            arm.solve_many(black_box(&targets), black_box(&swivels), &mut poses).unwrap();
            sum += poses[0].shoulder.w;
        }
        println!("{sum}");
        return;
    }
    if let Some(which) = which.strip_suffix("_f64") {
        let (targets, swivels) = benches::inputs_f64();
        let (l1, l2) = black_box((1.4f64, 1.3f64));
        let arm = ik::DArm::new(l1, l2).unwrap();
        for _ in 0..100 {
            for (&t, &s) in targets.iter().zip(&swivels) {
                sum += match which {
                    "cga" => arm.solve(black_box(t), black_box(s)).unwrap().shoulder.w,
                    "conventional" => {
                        benches::conventional::double::solve(l1, l2, black_box(t), black_box(s)).shoulder.w
                    }
                    _ => benches::glam_by_hand::double::solve(l1, l2, black_box(t), black_box(s)).0.w,
                } as f32;
            }
        }
        println!("{sum}");
        return;
    }
    for _ in 0..100 {
        for (&t, &s) in targets.iter().zip(&swivels) {
            sum += match which.as_str() {
                "cga" => arm.solve(black_box(t), black_box(s)).unwrap().shoulder.w,
                "conventional" => benches::conventional::single::solve(l1, l2, black_box(t), black_box(s)).shoulder.w,
                _ => benches::glam_by_hand::single::solve(l1, l2, black_box(t), black_box(s)).0.w,
            };
        }
    }
    println!("{sum}");
}

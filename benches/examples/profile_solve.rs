//! Runs one implementation over the benchmark inputs 100 times, for
//! `valgrind --tool=callgrind` (instruction counts are stable on a shared machine, unlike
//! timings): `cargo build --release -p benches --example profile_solve`, then
//! `valgrind --tool=callgrind target/release/examples/profile_solve f32 cga` (a precision and
//! a name from [`benches::peers`], or `two_bone two_bone` for the skeleton chains). The same
//! timing loop as the benchmark.

use benches::{inputs_f32, inputs_f64, peers, timing, L1, L2};
use glam::{DQuat, Quat};
use ik::{ArmPose, DArmPose};

fn main() {
    let mut args = std::env::args().skip(1);
    let precision = args.next().unwrap_or_else(|| "f32".into());
    let name = args.next().unwrap_or_else(|| "cga".into());
    let runs = 100;
    let found = if precision == "two_bone" {
        let jobs = benches::two_bone::jobs(benches::TARGETS);
        let units = vec![(); jobs.len()];
        let poses = vec![ik::TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
        let mut visitor = timing::Repeat { name, runs, targets: &jobs, swivels: &units, poses, found: false };
        benches::two_bone::each(&mut visitor);
        visitor.found
    } else if precision == "f64" {
        let (targets, swivels) = inputs_f64();
        let poses = vec![DArmPose { shoulder: DQuat::NAN, elbow: DQuat::NAN }; targets.len()];
        let mut visitor = timing::Repeat { name, runs, targets: &targets, swivels: &swivels, poses, found: false };
        let (l1, l2) = std::hint::black_box((L1, L2));
        peers::each_f64(l1, l2, &mut visitor);
        visitor.found
    } else {
        let (targets, swivels) = inputs_f32();
        let poses = vec![ArmPose { shoulder: Quat::NAN, elbow: Quat::NAN }; targets.len()];
        let mut visitor = timing::Repeat { name, runs, targets: &targets, swivels: &swivels, poses, found: false };
        let (l1, l2) = std::hint::black_box((L1 as f32, L2 as f32));
        peers::each_f32(l1, l2, &mut visitor);
        visitor.found
    };
    assert!(found, "no implementation of that name in benches::peers");
}

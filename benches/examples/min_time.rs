//! Quick A/B timing on a shared, noisy machine: the minimum over 2000 runs of 1024 solves (each
//! run the same inputs in a fresh order, as in the benchmark), one implementation after the
//! other (run one per process to compare two builds: interleaving them in one process slows
//! all of them). For deciding between two versions of the code;
//! the README's numbers come from criterion. The same implementations and the same timing
//! loop as the benchmark ([`benches::peers`], [`benches::timing`]).
//!
//! `cargo build --release -p benches --example min_time`, then
//! `target/release/examples/min_time f32 cga` (`f32`, `f64`, `parallel` for the f32 batch
//! on 100 000 targets and 1, 2 and all threads, or `two_bone` for the skeleton chains; then
//! names from the lists, comma-separated, none for all).

use benches::{inputs_f32, inputs_f64, many_inputs_f32, peers, timing, L1, L2};
use glam::{DQuat, Quat};
use ik::{ArmPose, DArmPose};

fn main() {
    let mut args = std::env::args().skip(1);
    let precision = args.next().unwrap_or_else(|| "f32".into());
    let selected: Vec<String> = args.next().map(|a| a.split(',').map(String::from).collect()).unwrap_or_default();
    let runs = 2000;
    let best = match precision.as_str() {
        "f32" => {
            let (targets, swivels) = inputs_f32();
            let poses = vec![ArmPose { shoulder: Quat::NAN, elbow: Quat::NAN }; targets.len()];
            let mut visitor =
                timing::MinTime { runs, selected, targets: &targets, swivels: &swivels, poses, best: Vec::new() };
            let (l1, l2) = std::hint::black_box((L1 as f32, L2 as f32));
            peers::each_f32(l1, l2, &mut visitor);
            visitor.best
        }
        "f64" => {
            let (targets, swivels) = inputs_f64();
            let poses = vec![DArmPose { shoulder: DQuat::NAN, elbow: DQuat::NAN }; targets.len()];
            let mut visitor =
                timing::MinTime { runs, selected, targets: &targets, swivels: &swivels, poses, best: Vec::new() };
            let (l1, l2) = std::hint::black_box((L1, L2));
            peers::each_f64(l1, l2, &mut visitor);
            visitor.best
        }
        "parallel" => {
            let (targets, swivels) = many_inputs_f32(100_000);
            let poses = vec![ArmPose { shoulder: Quat::NAN, elbow: Quat::NAN }; targets.len()];
            let mut visitor =
                timing::MinTime { runs: 200, selected, targets: &targets, swivels: &swivels, poses, best: Vec::new() };
            let (l1, l2) = std::hint::black_box((L1 as f32, L2 as f32));
            peers::each_parallel_f32(l1, l2, &mut visitor);
            visitor.best
        }
        "two_bone" => {
            let jobs = benches::two_bone::jobs(benches::TARGETS);
            let units = vec![(); jobs.len()];
            let corrections =
                vec![ik::TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
            let mut visitor = timing::MinTime {
                runs,
                selected,
                targets: &jobs,
                swivels: &units,
                poses: corrections,
                best: Vec::new(),
            };
            benches::two_bone::each(&mut visitor);
            visitor.best
        }
        other => panic!("{other:?}: f32, f64, parallel or two_bone"),
    };
    let line: Vec<String> = best.iter().map(|(name, time)| format!("{name} {time:.1}")).collect();
    println!("{}", line.join("  "));
}

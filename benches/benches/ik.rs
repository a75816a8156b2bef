//! The paper's question for this project: how fast is arm IK written in CGA, next to the IKAN
//! way, careful glam code and the GA libraries a user would pick? One run, the same 1024
//! targets and swivels for every implementation ([`benches::peers`]), in a fresh order each
//! timed run (so that the branch predictor cannot learn them); criterion reports the time per
//! solve (`Throughput::Elements`). Every run writes every pose and consumes them all
//! ([`benches::timing`]).
//!
//! The parallel rows solve 100 000 targets per run; the two-bone rows 1024 skeleton chains
//! ([`benches::two_bone`]).
//!
//! `cargo bench -p benches --bench ik`

use benches::{inputs_f32, inputs_f64, many_inputs_f32, peers, timing, L1, L2, TARGETS};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use glam::{DQuat, Quat};
use ik::{ArmPose, DArmPose, TwoBoneCorrection};

fn ik_f32(c: &mut Criterion) {
    let (targets, swivels) = inputs_f32();
    let mut group = c.benchmark_group("ik_f32");
    group.throughput(Throughput::Elements(TARGETS as u64));
    let poses = vec![ArmPose { shoulder: Quat::NAN, elbow: Quat::NAN }; TARGETS];
    let (l1, l2) = std::hint::black_box((L1 as f32, L2 as f32));
    peers::each_f32(l1, l2, &mut timing::Criterion { group: &mut group, targets: &targets, swivels: &swivels, poses });
    group.finish();
}

fn ik_f64(c: &mut Criterion) {
    let (targets, swivels) = inputs_f64();
    let mut group = c.benchmark_group("ik_f64");
    group.throughput(Throughput::Elements(TARGETS as u64));
    let poses = vec![DArmPose { shoulder: DQuat::NAN, elbow: DQuat::NAN }; TARGETS];
    let (l1, l2) = std::hint::black_box((L1, L2));
    peers::each_f64(l1, l2, &mut timing::Criterion { group: &mut group, targets: &targets, swivels: &swivels, poses });
    group.finish();
}

/// How many targets the parallel rows solve per run.
const MANY: usize = 100_000;

fn ik_parallel_f32(c: &mut Criterion) {
    let (targets, swivels) = many_inputs_f32(MANY);
    let mut group = c.benchmark_group("ik_parallel_f32");
    group.throughput(Throughput::Elements(MANY as u64));
    let poses = vec![ArmPose { shoulder: Quat::NAN, elbow: Quat::NAN }; MANY];
    let (l1, l2) = std::hint::black_box((L1 as f32, L2 as f32));
    peers::each_parallel_f32(
        l1,
        l2,
        &mut timing::Criterion { group: &mut group, targets: &targets, swivels: &swivels, poses },
    );
    group.finish();
}

fn two_bone(c: &mut Criterion) {
    let jobs = benches::two_bone::jobs(TARGETS);
    let mut group = c.benchmark_group("two_bone");
    group.throughput(Throughput::Elements(TARGETS as u64));
    let corrections = vec![TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; TARGETS];
    let units = vec![(); TARGETS];
    benches::two_bone::each(&mut timing::Criterion {
        group: &mut group,
        targets: &jobs,
        swivels: &units,
        poses: corrections,
    });
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(1500))
        .measurement_time(std::time::Duration::from_secs(2))
        .sample_size(30)
}

criterion_group! { name = benches; config = config(); targets = ik_f32, ik_f64, ik_parallel_f32, two_bone }
criterion_main!(benches);

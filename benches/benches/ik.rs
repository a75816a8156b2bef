//! The paper's question for this project: how fast is arm IK written in CGA, next to the IKAN
//! way, careful glam code and a dense GA library? One run, the same 1024 targets and swivels
//! for every implementation; criterion reports the time per solve (`Throughput::Elements`).
//!
//! `cargo bench -p benches --bench ik`

use std::hint::black_box;

use benches::{conventional, dense_ga, glam_by_hand, inputs_f32, inputs_f64, L1, L2, TARGETS};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use glam::Quat;
use ik::{Arm, ArmPose, DArm};

fn ik_f32(c: &mut Criterion) {
    let (targets, swivels) = inputs_f32();
    let (l1, l2) = (L1 as f32, L2 as f32);
    let arm = Arm::new(l1, l2).unwrap();
    let basis = dense_ga::Basis::<f32>::new();
    let mut group = c.benchmark_group("ik_f32");
    group.throughput(Throughput::Elements(TARGETS as u64));
    let inputs = || targets.iter().copied().zip(swivels.iter().copied());
    group.bench_function("cga", |b| {
        b.iter(|| {
            inputs().map(|(t, s)| arm.solve(black_box(t), black_box(s)).unwrap()).fold(0.0, |a, p| a + p.shoulder.w)
        })
    });
    group.bench_function("conventional", |b| {
        b.iter(|| {
            inputs()
                .map(|(t, s)| conventional::single::solve(l1, l2, black_box(t), black_box(s)))
                .fold(0.0, |a, p| a + p.shoulder.w)
        })
    });
    group.bench_function("glam_by_hand", |b| {
        b.iter(|| {
            inputs()
                .map(|(t, s)| glam_by_hand::single::solve(l1, l2, black_box(t), black_box(s)))
                .fold(0.0, |a, p| a + p.0.w)
        })
    });
    group.bench_function("dense_ga", |b| {
        b.iter(|| {
            inputs()
                .map(|(t, s)| dense_ga::solve(&basis, l1, l2, black_box(t).to_array(), black_box(s)))
                .fold(0.0, |a, p| a + p.0[3])
        })
    });
    let mut poses = vec![ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; TARGETS];
    group.bench_function("cga_batch", |b| {
        b.iter(|| {
            arm.solve_many(black_box(&targets), black_box(&swivels), &mut poses).unwrap();
            poses[TARGETS - 1].shoulder.w
        })
    });
    group.finish();
}

fn ik_f64(c: &mut Criterion) {
    let (targets, swivels) = inputs_f64();
    let arm = DArm::new(L1, L2).unwrap();
    let basis = dense_ga::Basis::<f64>::new();
    let mut group = c.benchmark_group("ik_f64");
    group.throughput(Throughput::Elements(TARGETS as u64));
    let inputs = || targets.iter().copied().zip(swivels.iter().copied());
    group.bench_function("cga", |b| {
        b.iter(|| {
            inputs().map(|(t, s)| arm.solve(black_box(t), black_box(s)).unwrap()).fold(0.0, |a, p| a + p.shoulder.w)
        })
    });
    group.bench_function("conventional", |b| {
        b.iter(|| {
            inputs()
                .map(|(t, s)| conventional::double::solve(L1, L2, black_box(t), black_box(s)))
                .fold(0.0, |a, p| a + p.shoulder.w)
        })
    });
    group.bench_function("glam_by_hand", |b| {
        b.iter(|| {
            inputs()
                .map(|(t, s)| glam_by_hand::double::solve(L1, L2, black_box(t), black_box(s)))
                .fold(0.0, |a, p| a + p.0.w)
        })
    });
    group.bench_function("dense_ga", |b| {
        b.iter(|| {
            inputs()
                .map(|(t, s)| dense_ga::solve(&basis, L1, L2, black_box(t).to_array(), black_box(s)))
                .fold(0.0, |a, p| a + p.0[3])
        })
    });
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2))
        .sample_size(30)
}

criterion_group! { name = benches; config = config(); targets = ik_f32, ik_f64 }
criterion_main!(benches);

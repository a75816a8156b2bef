//! The paper's question for this project: how fast is arm IK written in CGA, next to the IKAN
//! way, careful glam code and a dense GA library? One run, the same 1024 targets and swivels
//! for every implementation; criterion reports the time per solve (`Throughput::Elements`).
//!
//! `cargo bench -p benches --bench ik`

use std::hint::black_box;

use benches::{conventional, dense_ga, glam_by_hand, inputs_f32, inputs_f64, L1, L2, TARGETS};
use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use glam::Quat;
use ik::{Arm, ArmPose, DArm};

/// One benchmark group: every implementation in one precision, over the same inputs.
macro_rules! solver_group {
    ($group:ident, $t:ident, $inputs:ident, $Arm:ident, $precision:ident $(, batch: $batch:expr)?) => {
        fn $group(c: &mut Criterion) {
            let (targets, swivels) = $inputs();
            // Run-time lengths for every implementation: as constants, the baselines' calls
            // (inlined here) would fold L1², L1·L2, … at compile time, which `Arm` (built at
            // run time, like any user's arm) cannot.
            let (l1, l2) = black_box((L1 as $t, L2 as $t));
            let arm = $Arm::new(l1, l2).unwrap();
            let basis = dense_ga::Basis::<$t>::new();
            let mut group = c.benchmark_group(stringify!($group));
            group.throughput(Throughput::Elements(TARGETS as u64));
            let inputs = || targets.iter().copied().zip(swivels.iter().copied());
            group.bench_function("cga", |b| {
                b.iter(|| inputs().map(|(t, s)| arm.solve(black_box(t), black_box(s)).unwrap().shoulder.w).sum::<$t>())
            });
            group.bench_function("conventional", |b| {
                b.iter(|| {
                    inputs().map(|(t, s)| conventional::$precision::solve(l1, l2, black_box(t), black_box(s)).shoulder.w).sum::<$t>()
                })
            });
            group.bench_function("glam_by_hand", |b| {
                b.iter(|| inputs().map(|(t, s)| glam_by_hand::$precision::solve(l1, l2, black_box(t), black_box(s)).0.w).sum::<$t>())
            });
            group.bench_function("dense_ga", |b| {
                b.iter(|| {
                    inputs().map(|(t, s)| dense_ga::solve(&basis, l1, l2, black_box(t).to_array(), black_box(s)).0[3]).sum::<$t>()
                })
            });
            $(($batch)(&mut group, &arm, &targets, &swivels);)?
            group.finish();
        }
    };
}

/// `cga_batch`: `solve_many` over the whole input at once.
fn batch(group: &mut BenchmarkGroup<'_, WallTime>, arm: &Arm, targets: &[glam::Vec3], swivels: &[f32]) {
    let mut poses = vec![ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; TARGETS];
    group.bench_function("cga_batch", |b| {
        b.iter(|| {
            arm.solve_many(black_box(targets), black_box(swivels), &mut poses).unwrap();
            poses[TARGETS - 1].shoulder.w
        })
    });
}

solver_group!(ik_f32, f32, inputs_f32, Arm, single, batch: batch);
solver_group!(ik_f64, f64, inputs_f64, DArm, double);

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2))
        .sample_size(30)
}

criterion_group! { name = benches; config = config(); targets = ik_f32, ik_f64 }
criterion_main!(benches);

//! The SRS rows ([`benches::srs`]): `ik::Srs::solve`, `feasible_arm_angles` and
//! `solve_nearest` on a KUKA iiwa 7, and the `k` crate's Jacobian IK on the same arm's URDF,
//! from the previous joints, on random targets (each from the previous target's joints) and
//! along a smooth trajectory (each step from the last). Every run writes and consumes every
//! output ([`benches::timing`]); the success rates are printed first.
//!
//! `cargo bench -p benches --bench srs`

use benches::srs::{self, Inputs, KPeer, SuccessRates};
use benches::timing;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use ik::Srs;

/// How many poses the single-solve rows solve per run.
const POSES: usize = 1024;
/// How many the rows with the `k` peer solve per run (its solve takes microseconds).
const PEER_POSES: usize = 256;

fn print_rates(label: &str, arm: &Srs, peer: &KPeer, inputs: &Inputs) {
    let mut rates = SuccessRates { arm: *arm, inputs, rates: Vec::new() };
    srs::each_nearest(arm, peer, &mut rates);
    let rows: Vec<String> = rates
        .rates
        .iter()
        .map(|(name, ok, _, all)| format!("{name} {ok}/{all} ({:.1}%)", 100.0 * *ok as f64 / *all as f64))
        .collect();
    println!("success rates, {label}: {}", rows.join(", "));
}

fn srs_single(c: &mut Criterion) {
    let arm = std::hint::black_box(Srs::kuka_iiwa7());
    let inputs = srs::random(POSES);
    let angles: Vec<_> = inputs.joints.iter().map(|q| (arm.arm_angle(q), arm.configuration(q))).collect();
    let configs: Vec<_> = angles.iter().map(|&(_, config)| config).collect();
    let mut group = c.benchmark_group("srs");
    group.throughput(Throughput::Elements(POSES as u64));
    srs::each_solve(
        &arm,
        &mut timing::Criterion {
            group: &mut group,
            targets: &inputs.poses,
            swivels: &angles,
            poses: vec![[0.0; 7]; POSES],
        },
    );
    srs::each_feasible(
        &arm,
        &mut timing::Criterion {
            group: &mut group,
            targets: &inputs.poses,
            swivels: &configs,
            poses: vec![None; POSES],
        },
    );
    group.finish();
}

/// `solve_nearest` against `k` on one input set.
fn nearest_group(c: &mut Criterion, label: &str, inputs: &Inputs) {
    let arm = std::hint::black_box(Srs::kuka_iiwa7());
    let peer = KPeer::new();
    print_rates(label, &arm, &peer, inputs);
    let mut group = c.benchmark_group(format!("srs_nearest_{label}"));
    group.throughput(Throughput::Elements(PEER_POSES as u64));
    srs::each_nearest(
        &arm,
        &peer,
        &mut timing::Criterion {
            group: &mut group,
            targets: &inputs.poses,
            swivels: &inputs.previous,
            poses: vec![[0.0; 7]; PEER_POSES],
        },
    );
    group.finish();
}

fn srs_against_k(c: &mut Criterion) {
    nearest_group(c, "random", &srs::random(PEER_POSES));
    nearest_group(c, "trajectory", &srs::trajectory(PEER_POSES));
}

fn config() -> Criterion {
    Criterion::default().sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = srs_single, srs_against_k }
criterion_main!(benches);

//! Single `cga!` products between named types against the same product on a general-purpose
//! run-time multivector (the `clifford` crate's `Multivector<f64, Conformal3>`, the same
//! orthonormal basis): what specialisation and symbolic zero-dropping buy per operation.
//!
//! `cargo bench -p benches --bench products`

use std::hint::black_box;

use cga_core::{cga, DualCircle, DualSphere, Multivector, Rotor, Vector};
use clifford::signature::Conformal3;
use criterion::{criterion_group, criterion_main, Criterion};

/// A named value as `clifford`'s run-time multivector (both index blades by bitmask).
fn dense(x: impl Into<Multivector<f64>>) -> clifford::algebra::Multivector<f64, Conformal3> {
    clifford::algebra::Multivector::from_coeffs(&x.into().coefficients)
}

fn products(c: &mut Criterion) {
    let s1 = DualSphere::new(0.3f64, -1.2, 0.8, 0.4);
    let s2 = DualSphere::new(1.0f64, 0.5, -0.2, -0.7);
    let r = Rotor::new(0.8f64, 0.36, -0.48, 0.0);
    let v = Vector::new(1.0f64, 2.0, 3.0);
    let (m1, m2, mr, mv) = (dense(s1), dense(s2), dense(r), dense(v));
    let mut group = c.benchmark_group("products_f64");
    group.bench_function("sphere ^ sphere / cga", |b| {
        b.iter(|| {
            let (s1, s2) = (black_box(s1), black_box(s2));
            let circle: DualCircle<f64> =
                cga! { let a: DualSphere = s1; let b: DualSphere = s2; let c: DualCircle = a ^ b; c };
            circle
        })
    });
    group.bench_function("sphere ^ sphere / dense", |b| b.iter(|| black_box(m1) ^ black_box(m2)));
    group.bench_function("rotor * rotor / cga", |b| {
        b.iter(|| {
            let r = black_box(r);
            let product: Rotor<f64> = cga! { let r: Rotor = r; let p: Rotor = r * r; p };
            product
        })
    });
    group.bench_function("rotor * rotor / dense", |b| b.iter(|| black_box(mr) * black_box(mr)));
    group.bench_function("rotor sandwich of a vector / cga", |b| {
        b.iter(|| {
            let (r, v) = (black_box(r), black_box(v));
            let w: Vector<f64> = cga! { let r: Rotor = r; let v: Vector = v; let w: Vector = r * v * reverse(r); w };
            w
        })
    });
    group.bench_function("rotor sandwich of a vector / dense", |b| {
        b.iter(|| black_box(mr) * black_box(mv) * black_box(mr).reverse())
    });
    group.bench_function("sphere << sphere / cga", |b| {
        b.iter(|| {
            let (s1, s2) = (black_box(s1), black_box(s2));
            let inner: f64 = cga! { let a: DualSphere = s1; let b: DualSphere = s2; a << b };
            inner
        })
    });
    group.bench_function("sphere << sphere / dense", |b| {
        b.iter(|| black_box(m1).left_contract(&black_box(m2)).scalar_part())
    });
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(300))
        .measurement_time(std::time::Duration::from_secs(1))
        .sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = products }
criterion_main!(benches);

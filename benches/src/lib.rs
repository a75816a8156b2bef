//! The solvers the benchmarks compare with `ik` (all with `ik`'s conventions, all checked by
//! `tests/agree.rs` to give the same poses), the benchmarks' fixed inputs, and the one timing
//! loop everything is measured with.
//!
//! - [`peers`]: the list of every timed implementation, and the peer each stands for.
//! - [`timing`]: how they are timed — every pose of every run is written and consumed.
//! - [`conventional`]: the IKAN way — law of cosines, the elbow circle's frame, the shoulder
//!   as a rotation matrix, then matrix → quaternion.
//! - [`glam_by_hand`]: the same geometry as careful vector algebra with glam.
//! - [`natural`]: the paper's listing in `cga!` as the paper writes it, without hints.
//! - [`clifford_types`]: the `ik` block's algorithm on the `clifford` crate's generated CGA
//!   types (Gaigen 2's role in the paper).
//! - [`dense_ga`]: the same on `clifford`'s run-time 32-blade multivector.
//! - [`srs`]: the 7-DOF SRS rows, `ik::Srs` against the `k` crate's Jacobian IK.
#![forbid(unsafe_code)]

pub mod clifford_types;
pub mod conventional;
pub mod dense_ga;
pub mod glam_by_hand;
pub mod natural;
pub mod peers;
pub mod srs;
pub mod timing;
pub mod two_bone;

use glam::{DVec3, Vec3};

/// The benchmark's arm: the paper's upper arm and forearm.
pub const L1: f64 = 1.4;
/// The forearm.
pub const L2: f64 = 1.3;
/// How many targets one benchmark iteration solves.
pub const TARGETS: usize = 1024;

/// SplitMix64: a fixed, seeded stream of inputs (the same on every machine and run).
pub(crate) struct SplitMix64(pub(crate) u64);

impl SplitMix64 {
    pub(crate) fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as f64 / u64::MAX as f64
    }
}

/// [`TARGETS`] reachable wrist targets (uniform in the shell's volume) and swivel angles.
///
/// ```
/// let (targets, swivels) = benches::inputs_f64();
/// assert_eq!(targets.len(), benches::TARGETS);
/// assert!(targets.iter().all(|t| t.length() >= 0.1 && t.length() <= 2.7));
/// assert!(swivels.iter().all(|s| s.abs() <= std::f64::consts::PI));
/// ```
pub fn inputs_f64() -> (Vec<DVec3>, Vec<f64>) {
    many_inputs_f64(TARGETS)
}

/// `count` targets and swivels from the same seeded stream (the first [`TARGETS`] of them are
/// [`inputs_f64`]'s).
///
/// ```
/// let (many, _) = benches::many_inputs_f64(2000);
/// assert_eq!(&many[..benches::TARGETS], &benches::inputs_f64().0[..]);
/// ```
pub fn many_inputs_f64(count: usize) -> (Vec<DVec3>, Vec<f64>) {
    let mut random = SplitMix64(2006);
    let (min, max) = ((L1 - L2).abs(), L1 + L2);
    let mut targets = Vec::with_capacity(count);
    let mut swivels = Vec::with_capacity(count);
    while targets.len() < count {
        let direction = DVec3::new(random.next_f64(), random.next_f64(), random.next_f64()) * 2.0 - 1.0;
        let (radius_cubed, swivel) = (random.next_f64(), random.next_f64());
        if direction.length_squared() > 1.0 || direction.length_squared() < 1e-6 {
            continue;
        }
        let distance = (min.powi(3) + radius_cubed * (max.powi(3) - min.powi(3))).cbrt();
        targets.push(direction.normalize() * distance);
        swivels.push((swivel * 2.0 - 1.0) * std::f64::consts::PI);
    }
    (targets, swivels)
}

/// The same inputs in f32.
///
/// ```
/// assert_eq!(benches::inputs_f32().0.len(), benches::TARGETS);
/// ```
pub fn inputs_f32() -> (Vec<Vec3>, Vec<f32>) {
    many_inputs_f32(TARGETS)
}

/// [`many_inputs_f64`] in f32.
///
/// ```
/// assert_eq!(benches::many_inputs_f32(100_000).0.len(), 100_000);
/// ```
pub fn many_inputs_f32(count: usize) -> (Vec<Vec3>, Vec<f32>) {
    let (targets, swivels) = many_inputs_f64(count);
    (targets.iter().map(|t| t.as_vec3()).collect(), swivels.iter().map(|&s| s as f32).collect())
}

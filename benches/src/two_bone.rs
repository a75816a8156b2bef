//! The two-bone rows: `ik::TwoBoneIk` on skeleton chains as a rig hands them over (model-space
//! joint matrices with a bind pose that is not the kernel's canonical arm, a target, a pole),
//! one job at a time and as a slice. The anchor is ozz-animation's `IKTwoBoneJob`, measured
//! out of tree (its Rust port needs nightly): see the README.

use glam::{Mat4, Quat, Vec3};
use ik::{TwoBoneCorrection, TwoBoneIk};

use crate::timing::{per_job, Visitor};

/// `count` chains with reachable targets and poles across them, from a fixed seed: each a
/// start joint turned and placed at random, bones of 0.3…1 along each joint's +Y, the mid
/// joint bent about its local Z (the hinge, opening about −Z).
///
/// ```
/// let jobs = benches::two_bone::jobs(8);
/// assert!(jobs.iter().all(|job| job.solve().unwrap().reached));
/// ```
pub fn jobs(count: usize) -> Vec<TwoBoneIk> {
    let mut state = 0x2B0E_u64;
    let mut next = move || {
        // SplitMix64 in [0, 1).
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    };
    (0..count)
        .map(|_| {
            let axis = Vec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize_or(Vec3::X);
            let rotation = Quat::from_axis_angle(axis, 6.0 * next() - 3.0);
            let position = Vec3::new(next(), next(), next()) * 2.0 - 1.0;
            let (l1, l2, bend) = (0.3 + 0.7 * next(), 0.3 + 0.7 * next(), 0.2 + 2.5 * next());
            let start = Mat4::from_rotation_translation(rotation, position);
            let mid = start * Mat4::from_rotation_translation(Quat::from_rotation_z(bend), Vec3::Y * l1);
            let end = mid * Mat4::from_translation(Vec3::Y * l2);
            let direction = Vec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize_or(Vec3::Z);
            let (min, max) = ((l1 - l2).abs(), l1 + l2);
            let target = position + direction * (min + (0.05 + 0.9 * next()) * (max - min));
            let pole = direction.any_orthonormal_vector() + direction * (next() - 0.5);
            TwoBoneIk { start, mid, end, target, pole, mid_axis: -Vec3::Z, twist: 0.0, soften: 1.0, weight: 1.0 }
        })
        .collect()
}

/// Every two-bone implementation: `two_bone` (one `solve` per job) and `two_bone_many`
/// (`TwoBoneIk::solve_many`). The "swivels" are unit: a job carries everything.
pub fn each(visitor: &mut impl Visitor<TwoBoneIk, (), TwoBoneCorrection>) {
    visitor.visit("two_bone", per_job(|job: &TwoBoneIk, _: ()| job.solve().expect("a valid job")));
    visitor.visit("two_bone_many", |jobs: &[TwoBoneIk], _: &[()], out: &mut [TwoBoneCorrection]| {
        TwoBoneIk::solve_many(jobs, out).expect("valid jobs")
    });
}

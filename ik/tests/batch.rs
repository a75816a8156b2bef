//! `solve_many` (SIMD lanes) gives `solve`'s poses, in f32 and f64, for batch sizes that do
//! and do not fill the lanes, degenerate targets and huge swivels included; and
//! `solve_many_par` gives `solve_many`'s, with the same first-error contract.

use glam::{DQuat, DVec3, Quat, Vec3};
use ik::{Arm, ArmPose, DArm, DArmPose, IkError};
use proptest::prelude::*;

fn angle(a: Quat, b: Quat) -> f32 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

/// Reachable targets and their swivels from proptest's raw draws: a direction (those too
/// short to normalise are dropped) at a fraction of the way from the inner to the outer reach.
macro_rules! reachable {
    ($name:ident, $t:ident, $Vec3:ident) => {
        fn $name((min, max): ($t, $t), raw: Vec<([$t; 3], $t, $t)>) -> (Vec<$Vec3>, Vec<$t>) {
            raw.into_iter()
                .filter(|(direction, _, _)| $Vec3::from(*direction).length() >= 1e-2)
                .map(|(direction, t, swivel)| ($Vec3::from(direction).normalize() * (min + t * (max - min)), swivel))
                .unzip()
        }
    };
}
reachable!(reachable_f32, f32, Vec3);
reachable!(reachable_f64, f64, DVec3);

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn batches_agree_with_single_solves(
        (l1, l2) in (0.2..3.0f32, 0.2..3.0f32),
        raw in prop::collection::vec((prop::array::uniform3(-1.0..1.0f32), 0.0..1.0f32, -3.2..3.2f32), 0..37),
    ) {
        let arm = Arm::new(l1, l2).unwrap();
        let (targets, swivels) = reachable_f32(arm.reach(), raw);
        let mut poses = vec![ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; targets.len()];
        arm.solve_many(&targets, &swivels, &mut poses).unwrap();
        for ((target, swivel), pose) in targets.iter().zip(&swivels).zip(&poses) {
            let single = arm.solve(*target, *swivel).unwrap();
            prop_assert!(angle(pose.shoulder, single.shoulder) < 1e-5, "{pose:?} vs {single:?}");
            prop_assert!(angle(pose.elbow, single.elbow) < 1e-5);
            prop_assert!(pose.shoulder.w >= 0.0 && pose.elbow.w >= 0.0 && pose.shoulder.is_normalized());
            let (_, wrist) = arm.forward(pose);
            prop_assert!(wrist.distance(*target) < 1e-5 * (l1 + l2));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 100, ..ProptestConfig::default() })]

    /// The f64 lanes give `solve`'s poses exactly where no multiply-add is fused (the same
    /// operations in the same order, the sine and cosine included), and to rounding where
    /// it is; swivels from ordinary to huge (the lanes hand those chunks to `solve`).
    #[test]
    fn f64_batches_are_single_solves(
        (l1, l2) in (0.2..3.0f64, 0.2..3.0f64),
        raw in prop::collection::vec((prop::array::uniform3(-1.0..1.0f64), 0.0..1.0f64, prop_oneof![-3.2..3.2f64, -1e9..1e9f64]), 0..37),
    ) {
        let arm = DArm::new(l1, l2).unwrap();
        let (targets, swivels) = reachable_f64(arm.reach(), raw);
        let mut poses = vec![DArmPose { shoulder: DQuat::IDENTITY, elbow: DQuat::IDENTITY }; targets.len()];
        arm.solve_many(&targets, &swivels, &mut poses).unwrap();
        for ((target, swivel), pose) in targets.iter().zip(&swivels).zip(&poses) {
            let single = arm.solve(*target, *swivel).unwrap();
            if cfg!(target_feature = "fma") {
                prop_assert!(pose.shoulder.abs_diff_eq(single.shoulder, 1e-12) && pose.elbow.abs_diff_eq(single.elbow, 1e-12));
            } else {
                prop_assert_eq!(*pose, single);
            }
        }
    }

    /// And the f32 lanes, exactly too.
    #[test]
    fn f32_batches_are_single_solves_exactly(
        raw in prop::collection::vec((prop::array::uniform3(-1.0..1.0f32), 0.0..1.0f32, prop_oneof![-3.2..3.2f32, -1e6..1e6f32]), 0..37),
    ) {
        let arm = Arm::new(1.4, 1.3).unwrap();
        let (targets, swivels) = reachable_f32(arm.reach(), raw);
        let mut poses = vec![ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; targets.len()];
        arm.solve_many(&targets, &swivels, &mut poses).unwrap();
        for ((target, swivel), pose) in targets.iter().zip(&swivels).zip(&poses) {
            let single = arm.solve(*target, *swivel).unwrap();
            if !cfg!(target_feature = "fma") {
                prop_assert_eq!(*pose, single);
            }
        }
    }
}

#[test]
fn degenerate_targets_in_a_batch() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    let targets =
        [Vec3::Z * 2.0, Vec3::NEG_Z * 2.7, Vec3::X * 0.1, Vec3::new(0.0, 1e-7, 2.0), Vec3::new(0.3, 0.2, 1.0)];
    let swivels = [0.0, 1.0, -2.0, 3.0, 0.5];
    let mut poses = [ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; 5];
    arm.solve_many(&targets, &swivels, &mut poses).unwrap();
    for ((target, swivel), pose) in targets.iter().zip(swivels).zip(poses) {
        let single = arm.solve(*target, swivel).unwrap();
        assert!(angle(pose.shoulder, single.shoulder) < 1e-5 && angle(pose.elbow, single.elbow) < 1e-5, "{target:?}");
    }
}

#[test]
fn a_bad_target_is_reported_with_its_index_and_nothing_is_written() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    let marker = ArmPose { shoulder: Quat::from_rotation_z(1.0), elbow: Quat::IDENTITY };
    let mut poses = [marker; 3];
    let error = arm.solve_many(&[Vec3::X, Vec3::new(f32::NAN, 0.0, 0.0), Vec3::Y], &[0.0; 3], &mut poses).unwrap_err();
    assert_eq!((error.index, error.error), (1, IkError::NonFinite));
    assert_eq!(error.to_string(), "target 1: an input of the solver is NaN or infinite");
    assert!(poses.iter().all(|p| *p == marker));
}

#[test]
fn squares_that_overflow_or_underflow_are_checked_like_solve_does() {
    // |pw|² overflows f32 for both targets; (L1 + L2)² does too. The far one is unreachable.
    let huge = Arm::new(1e30, 1e30).unwrap();
    let targets = [Vec3::new(1.5e30, 0.0, 0.0), Vec3::new(1e38, 0.0, 0.0)];
    let mut poses = [ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; 2];
    let error = huge.solve_many(&targets, &[0.0; 2], &mut poses).unwrap_err();
    assert!(matches!(error, ik::BatchError { index: 1, error: IkError::Unreachable { .. } }), "{error:?}");
    assert_eq!(huge.solve(targets[1], 0.0).unwrap_err(), error.error);
    huge.solve_many(&targets[..1], &[0.0], &mut poses[..1]).unwrap();
    let (_, wrist) = huge.forward(&poses[0]);
    assert!(((wrist - targets[0]) / 1e30).length() < 2e-5, "{wrist:?}");
    // |pw|² and (L1 − L2)² underflow: the shoulder itself is out of reach, not accepted.
    let tiny = Arm::new(1e-25, 3e-25).unwrap();
    let error = tiny.solve_many(&[Vec3::ZERO], &[0.0], &mut poses[..1]).unwrap_err();
    assert!(matches!(error.error, IkError::Unreachable { .. }), "{error:?}");
    assert!(matches!(tiny.solve(Vec3::ZERO, 0.0), Err(IkError::Unreachable { .. })));
    assert!(tiny.solve(Vec3::new(3e-25, 1e-25, 0.0), 0.5).is_ok());
    // Even (L1 + L2)² underflows: a target whose |pw|² underflows too may still be far out.
    let tiniest = Arm::new(f32::MIN_POSITIVE, f32::MIN_POSITIVE).unwrap();
    let far = Vec3::new(0.0, 0.0, 1e-30);
    assert!(matches!(tiniest.solve(far, 0.0), Err(IkError::Unreachable { .. })));
    let error = tiniest.solve_many(&[far], &[0.0], &mut poses[..1]).unwrap_err();
    assert!(matches!(error.error, IkError::Unreachable { .. }), "{error:?}");
    let pose = tiniest.solve(Vec3::new(0.0, 0.0, 2e-38), 0.0).unwrap();
    assert!(pose.shoulder.is_normalized() && pose.elbow.is_normalized(), "{pose:?}");
}

#[test]
fn f64_degenerate_targets_and_errors_in_a_batch() {
    let arm = DArm::new(1.4, 1.3).unwrap();
    let targets =
        [DVec3::Z * 2.0, DVec3::NEG_Z * 2.7, DVec3::X * 0.1, DVec3::new(0.0, 1e-17, 2.0), DVec3::new(0.3, 0.2, 1.0)];
    let swivels = [0.0, 1.0, -2.0, 3.0, 0.5];
    let mut poses = [DArmPose { shoulder: DQuat::IDENTITY, elbow: DQuat::IDENTITY }; 5];
    arm.solve_many(&targets, &swivels, &mut poses).unwrap();
    for ((target, swivel), pose) in targets.iter().zip(swivels).zip(poses) {
        assert_eq!(pose, arm.solve(*target, swivel).unwrap(), "{target:?}");
    }
    let marker = DArmPose { shoulder: DQuat::from_rotation_z(1.0), elbow: DQuat::IDENTITY };
    let mut poses = [marker; 3];
    let error =
        arm.solve_many(&[DVec3::X, DVec3::Y, DVec3::splat(9.0)], &[0.0, f64::INFINITY, 0.0], &mut poses).unwrap_err();
    assert_eq!((error.index, error.error), (1, IkError::NonFinite));
    assert!(poses.iter().all(|p| *p == marker));
}

/// Many targets (several of the parallel batch's tasks), with bad ones placed in later tasks.
#[cfg(feature = "rayon")]
mod parallel {
    use super::*;

    fn targets(count: usize) -> (Vec<Vec3>, Vec<f32>) {
        let targets = (0..count).map(|i| {
            let t = i as f32 * 0.618;
            Vec3::new(t.sin(), (1.3 * t).cos(), (0.7 * t).sin()).normalize()
                * (0.2 + 2.4 * (0.5 + 0.5 * (3.1 * t).sin()))
        });
        (targets.collect(), (0..count).map(|i| (i as f32 * 0.37).sin() * 3.0).collect())
    }

    #[test]
    fn the_parallel_batch_is_the_batch() {
        let arm = Arm::new(1.4, 1.3).unwrap();
        let (targets, swivels) = targets(20_011);
        let unset = ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY };
        let (mut serial, mut parallel) = (vec![unset; targets.len()], vec![unset; targets.len()]);
        arm.solve_many(&targets, &swivels, &mut serial).unwrap();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| arm.solve_many_par(&targets, &swivels, &mut parallel)).unwrap();
            assert!(serial == parallel, "{threads} threads");
        }
        let darm = DArm::new(1.4, 1.3).unwrap();
        let dtargets: Vec<DVec3> = targets.iter().map(|t| t.as_dvec3()).collect();
        let dswivels: Vec<f64> = swivels.iter().map(|&s| s as f64).collect();
        let dunset = DArmPose { shoulder: DQuat::IDENTITY, elbow: DQuat::IDENTITY };
        let (mut serial, mut parallel) = (vec![dunset; targets.len()], vec![dunset; targets.len()]);
        darm.solve_many(&dtargets, &dswivels, &mut serial).unwrap();
        darm.solve_many_par(&dtargets, &dswivels, &mut parallel).unwrap();
        assert!(serial == parallel);
    }

    #[test]
    fn the_lowest_bad_index_is_reported_and_nothing_is_written() {
        let arm = Arm::new(1.4, 1.3).unwrap();
        let (mut targets, swivels) = targets(30_000);
        targets[29_000] = Vec3::NAN;
        targets[17_123] = Vec3::splat(5.0);
        targets[25_000] = Vec3::ZERO;
        let marker = ArmPose { shoulder: Quat::from_rotation_z(1.0), elbow: Quat::IDENTITY };
        let mut poses = vec![marker; targets.len()];
        let pool = rayon::ThreadPoolBuilder::new().num_threads(4).build().unwrap();
        let error = pool.install(|| arm.solve_many_par(&targets, &swivels, &mut poses)).unwrap_err();
        assert_eq!(error, arm.solve_many(&targets, &swivels, &mut poses).unwrap_err());
        assert_eq!(error.index, 17_123);
        assert!(matches!(error.error, IkError::Unreachable { .. }));
        assert!(poses.iter().all(|p| *p == marker));
    }
}

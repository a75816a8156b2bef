//! `solve_many` (SIMD lanes) gives `solve`'s poses, for batch sizes that do and do not
//! fill the lanes, degenerate targets included.

use glam::{Quat, Vec3};
use ik::{Arm, ArmPose, IkError};
use proptest::prelude::*;

fn angle(a: Quat, b: Quat) -> f32 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn batches_agree_with_single_solves(
        (l1, l2) in (0.2..3.0f32, 0.2..3.0f32),
        raw in prop::collection::vec((prop::array::uniform3(-1.0..1.0f32), 0.0..1.0f32, -3.2..3.2f32), 0..37),
    ) {
        let arm = Arm::new(l1, l2).unwrap();
        let (min, max) = arm.reach();
        let (mut targets, mut swivels) = (Vec::new(), Vec::new());
        for (direction, t, swivel) in raw {
            let direction = Vec3::from(direction);
            if direction.length() < 1e-2 { continue; }
            targets.push(direction.normalize() * (min + t * (max - min)));
            swivels.push(swivel);
        }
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

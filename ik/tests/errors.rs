//! Every `IkError` variant from the public API, NaN and infinity in every argument, and no
//! panic or NaN for any input at all.

use glam::{DQuat, DVec3, Quat, Vec3};
use ik::{Arm, DArm, IkError};
use proptest::prelude::*;

const BAD: [f32; 3] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];

#[test]
fn invalid_lengths() {
    for bad in [0.0, -1.0, -0.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        assert_eq!(Arm::new(bad, 1.0), Err(IkError::InvalidLength));
        assert_eq!(Arm::new(1.0, bad), Err(IkError::InvalidLength));
        assert_eq!(DArm::new(bad as f64, 1.0), Err(IkError::InvalidLength));
        assert_eq!(DArm::new(1.0, bad as f64), Err(IkError::InvalidLength));
        assert_eq!(ik::solve(Vec3::X, 0.0, bad, 1.0), Err(IkError::InvalidLength));
        assert_eq!(ik::dsolve(DVec3::X, 0.0, 1.0, bad as f64), Err(IkError::InvalidLength));
    }
    // Finite lengths whose sum overflows cannot be solved in units of the arm.
    assert_eq!(Arm::new(f32::MAX, f32::MAX), Err(IkError::InvalidLength));
    // A segment below the arm's rounding error.
    assert_eq!(Arm::new(1e-30, 6.0), Err(IkError::DegenerateArm));
    assert_eq!(DArm::new(1.0, 1e-11), Err(IkError::DegenerateArm));
    assert!(Arm::new(1e-3, 1.0).is_ok() && DArm::new(1e-9, 1.0).is_ok());
}

#[test]
fn non_finite_inputs() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    for bad in BAD {
        for pw in [Vec3::new(bad, 1.0, 1.0), Vec3::new(1.0, bad, 1.0), Vec3::new(1.0, 1.0, bad)] {
            assert_eq!(arm.solve(pw, 0.0), Err(IkError::NonFinite));
            assert_eq!(arm.solve_clamped(pw, 0.0), Err(IkError::NonFinite));
            assert_eq!(arm.solve_hand(pw, Quat::IDENTITY, 0.0), Err(IkError::NonFinite));
            assert_eq!(ik::solve(pw, 0.0, 1.4, 1.3), Err(IkError::NonFinite));
        }
        let pw = Vec3::new(1.0, 1.0, 1.0);
        assert_eq!(arm.solve(pw, bad), Err(IkError::NonFinite));
        assert_eq!(arm.solve_clamped(pw, bad), Err(IkError::NonFinite));
        assert_eq!(arm.solve_hand(pw, Quat::IDENTITY, bad), Err(IkError::NonFinite));
        assert_eq!(arm.solve_hand(pw, Quat::from_xyzw(bad, 0.0, 0.0, 1.0), 0.0), Err(IkError::NonFinite));
        let darm = DArm::new(1.4, 1.3).unwrap();
        assert_eq!(darm.solve(DVec3::new(1.0, bad as f64, 1.0), 0.0), Err(IkError::NonFinite));
        assert_eq!(darm.solve(DVec3::ONE, bad as f64), Err(IkError::NonFinite));
        assert_eq!(
            darm.solve_hand(DVec3::ONE, DQuat::from_xyzw(0.0, 0.0, bad as f64, 1.0), 0.0),
            Err(IkError::NonFinite)
        );
    }
    // A zero quaternion is no orientation.
    assert_eq!(arm.solve_hand(Vec3::ONE, Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.0), Err(IkError::InvalidRotation));
    // A huge but finite one is a rotation.
    assert!(arm.solve_hand(Vec3::ONE, Quat::from_xyzw(0.0, 3e30, 0.0, 3e30), 0.0).is_ok());
}

#[test]
fn unreachable_targets() {
    let arm = DArm::new(1.4, 1.3).unwrap();
    let Err(IkError::Unreachable { distance, min, max }) = arm.solve(DVec3::new(0.0, 3.0, 4.0), 0.0) else {
        panic!("a target 5 away is out of a 2.7 reach");
    };
    assert!((distance - 5.0).abs() < 1e-12 && (min - 0.1).abs() < 1e-12 && (max - 2.7).abs() < 1e-12);
    assert!(matches!(arm.solve(DVec3::new(0.05, 0.0, 0.0), 0.0), Err(IkError::Unreachable { .. })));
    assert!(matches!(arm.solve(DVec3::ZERO, 0.0), Err(IkError::Unreachable { .. })));
    assert!(matches!(arm.solve_hand(DVec3::splat(9.0), DQuat::IDENTITY, 0.0), Err(IkError::Unreachable { .. })));
    assert!(matches!(ik::dsolve(DVec3::X * 2.71, 0.0, 1.4, 1.3), Err(IkError::Unreachable { .. })));
    // Just past the tolerance is still an error.
    let beyond = 2.7 * (1.0 + 4.0 * DArm::TOLERANCE);
    assert!(matches!(arm.solve(DVec3::X * beyond, 0.0), Err(IkError::Unreachable { .. })));
    // solve_clamped reaches along the ray instead, except from the shoulder itself.
    assert_eq!(
        arm.solve_clamped(DVec3::ZERO, 0.0),
        Err(IkError::Unreachable { distance: 0.0, min: 0.09999999999999987, max: 2.7 })
    );
    for target in [DVec3::new(0.0, 3.0, 4.0), DVec3::new(0.01, 0.02, 0.0)] {
        let pose = arm.solve_clamped(target, 0.4).unwrap();
        let (_, wrist) = arm.forward(&pose);
        let expected = target.normalize() * target.length().clamp(0.1, 2.7);
        assert!(wrist.distance(expected) < 1e-12, "{wrist:?} vs {expected:?}");
    }
    // Equal lengths reach the shoulder: clamped or not, pw = 0 is solved.
    let equal = DArm::new(1.0, 1.0).unwrap();
    assert!(equal.solve(DVec3::ZERO, 0.0).is_ok() && equal.solve_clamped(DVec3::ZERO, 0.0).is_ok());
}

#[test]
fn errors_are_std_errors_with_messages() {
    let errors: [Box<dyn std::error::Error>; 5] = [
        Box::new(IkError::NonFinite),
        Box::new(IkError::InvalidLength),
        Box::new(IkError::Unreachable { distance: 3.0, min: 0.1, max: 2.7 }),
        Box::new(IkError::DegenerateArm),
        Box::new(IkError::InvalidRotation),
    ];
    let messages: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
    assert_eq!(messages[0], "an input of the solver is NaN or infinite");
    assert_eq!(messages[1], "arm lengths must be finite and positive");
    assert_eq!(
        messages[2],
        "wrist target at distance 3 from the shoulder is out of reach: the arm reaches from 0.1 to 2.7"
    );
    assert!(messages[3].contains("too short"));
    assert_eq!(messages[4], "the hand rotation is the zero quaternion");
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        any::<f32>(),
        -10.0..10.0f32,
        prop::sample::select(vec![0.0, -0.0, f32::MIN_POSITIVE, 1e-30, 1e30, f32::MAX])
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 5000, ..ProptestConfig::default() })]

    #[test]
    fn no_input_panics_or_gives_nan(
        l1 in any_f32(), l2 in any_f32(), x in any_f32(), y in any_f32(), z in any_f32(), swivel in any_f32(),
        q in prop::array::uniform4(any_f32()),
    ) {
        let pw = Vec3::new(x, y, z);
        let Ok(arm) = Arm::new(l1, l2) else { return Ok(()) };
        for pose in [arm.solve(pw, swivel), arm.solve_clamped(pw, swivel)].into_iter().flatten() {
            prop_assert!(pose.shoulder.is_finite() && pose.elbow.is_finite(), "{pose:?}");
            prop_assert!(pose.shoulder.is_normalized() && pose.elbow.is_normalized());
            let (elbow, wrist) = arm.forward(&pose);
            prop_assert!(elbow.is_finite() || !(l1 + l2).is_finite());
            let _ = arm.swivel_of(elbow, wrist);
        }
        if let Ok(pose) = arm.solve_hand(pw, Quat::from_array(q), swivel) {
            prop_assert!(pose.wrist.is_finite() && pose.wrist.is_normalized(), "{pose:?}");
        }
        let _ = arm.swivel_of(pw, Vec3::new(y, z, x));
    }
}

#[test]
fn the_most_unequal_accepted_arms_still_give_finite_poses() {
    let directions =
        [Vec3::X, Vec3::NEG_Z, Vec3::new(-0.0, 0.0, -1.0), Vec3::new(0.3, -0.2, 0.9), Vec3::new(0.0, 1.0, 1e-9)];
    for ratio in [1.01 * Arm::MIN_RATIO, 1e-3, 1e-2] {
        for (l1, l2) in [(ratio, 1.0), (1.0, ratio), (ratio * 1e-30, 1e-30), (1e30, ratio * 1e30)] {
            let arm = Arm::new(l1, l2).unwrap();
            let (min, max) = arm.reach();
            for direction in directions {
                for t in [0.0, 1e-7, 0.3, 0.5, 1.0 - 1e-7, 1.0] {
                    for swivel in [0.0, 1.0, -3.0] {
                        let pw = direction.normalize() * (min + t * (max - min));
                        for pose in [arm.solve(pw, swivel), arm.solve_clamped(pw * 7.0, swivel)].into_iter().flatten() {
                            assert!(
                                pose.shoulder.is_normalized() && pose.elbow.is_normalized(),
                                "{l1} {l2} {pw:?}: {pose:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    for ratio in [1.01 * DArm::MIN_RATIO, 1e-6] {
        let arm = DArm::new(ratio, 1.0).unwrap();
        let (min, max) = arm.reach();
        for t in [0.0, 0.5, 1.0] {
            let pose = arm.solve(DVec3::new(0.2, -0.3, 0.9).normalize() * (min + t * (max - min)), 0.5).unwrap();
            assert!(pose.shoulder.is_normalized() && pose.elbow.is_normalized(), "{pose:?}");
        }
    }
}

#[test]
fn extreme_magnitudes_are_measured_and_clamped_without_overflow() {
    // |pw| would overflow f32, and max/|pw| would underflow: the ray is still followed.
    let arm = Arm::new(1.4e-30, 1.3e-30).unwrap();
    for target in [Vec3::new(f32::MAX, 0.0, -6.4e35), Vec3::new(0.0, 0.0, 1e30), Vec3::new(3e-30, 0.0, 0.0)] {
        let pose = arm.solve_clamped(target, 0.0).unwrap();
        let (_, wrist) = arm.forward(&pose);
        // All three lie beyond the reach of 2.7e-30: the wrist goes to the end of the ray.
        let expected = (target / target.abs().max_element()).normalize() * 2.7e-30;
        assert!(wrist.distance(expected) < 1e-5 * 2.7e-30, "{target:?}: {wrist:?}");
        assert!(pose.shoulder.is_normalized() && pose.elbow.is_normalized());
    }
    let Err(IkError::Unreachable { distance, .. }) =
        Arm::new(1.0, 1.0).unwrap().solve(Vec3::new(f32::MAX, f32::MAX, 0.0), 0.0)
    else {
        panic!("out of reach")
    };
    assert!(distance > 3e38);
}

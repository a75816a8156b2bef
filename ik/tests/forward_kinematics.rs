//! Forward kinematics closes for every solved input, in f64 and f32, over arm lengths,
//! targets filling the reachable shell (within 1e-6 of both boundaries too) and swivels.

use glam::{DQuat, DVec3, Quat, Vec3};
use ik::{Arm, DArm};
use proptest::prelude::*;
use std::f64::consts::PI;

/// A target: direction, and a distance anywhere in the shell or close to one boundary.
fn target() -> impl Strategy<Value = (f64, f64, [f64; 3], u8, f64)> {
    (0.1..5.0f64, 0.1..5.0f64, prop::array::uniform3(-1.0..1.0f64), 0u8..4, 0.0..1.0f64)
}

/// `|L1 − L2| … L1 + L2`: uniform inside, or 1e-3 … 1e-9 (relative) from a boundary, or on it.
fn distance(l1: f64, l2: f64, kind: u8, t: f64) -> f64 {
    let (min, max) = ((l1 - l2).abs(), l1 + l2);
    let near = max * 10f64.powf(-3.0 - 6.0 * t);
    match kind {
        0 => min + t * (max - min),
        1 => max - near,
        2 => min + near,
        _ => {
            if t < 0.5 {
                max
            } else {
                min
            }
        }
    }
}

fn wrapped(angle: f64) -> f64 {
    (angle + PI).rem_euclid(2.0 * PI) - PI
}

/// The elbow's rotation is about +X by an angle in [0, π], as a unit quaternion with w ≥ 0.
fn assert_hinge(elbow: DQuat) {
    assert!(elbow.y.abs() < 1e-12 && elbow.z.abs() < 1e-12, "{elbow:?}");
    assert!(elbow.x >= 0.0 && elbow.w >= 0.0, "{elbow:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn f64_wrist_error_is_below_1e_minus_9_of_the_arm((l1, l2, direction, kind, t) in target(), swivel in -PI..PI) {
        let direction = DVec3::from(direction);
        prop_assume!(direction.length() > 1e-3);
        let arm = DArm::new(l1, l2).unwrap();
        let d = distance(l1, l2, kind, t);
        prop_assume!(d > 0.0);
        let pw = direction.normalize() * d;
        let pose = arm.solve(pw, swivel).unwrap();
        let (elbow, wrist) = arm.forward(&pose);
        prop_assert!(wrist.distance(pw) <= 1e-9 * (l1 + l2), "wrist error {}", wrist.distance(pw));
        prop_assert!((pose.shoulder.length() - 1.0).abs() < 1e-12 && pose.shoulder.w >= 0.0);
        prop_assert!((pose.elbow.length() - 1.0).abs() < 1e-12);
        assert_hinge(pose.elbow);
        prop_assert!((elbow.length() - l1).abs() <= 1e-9 * (l1 + l2));
        // The swivel is defined where the elbow circle has a radius.
        let along = (d * d + l1 * l1 - l2 * l2) / (2.0 * d);
        let radius = (l1 * l1 - along * along).max(0.0).sqrt();
        if radius > 1e-3 * (l1 + l2) {
            let error = wrapped(arm.swivel_of(elbow, wrist) - swivel).abs();
            prop_assert!(error < 1e-9 * (l1 + l2) / radius, "swivel {swivel} came back as {}", arm.swivel_of(elbow, wrist));
        }
    }

    #[test]
    fn f32_wrist_error_is_below_1e_minus_5_of_the_arm((l1, l2, direction, kind, t) in target(), swivel in -PI..PI) {
        let direction = DVec3::from(direction);
        prop_assume!(direction.length() > 1e-3);
        let (l1, l2) = (l1 as f32, l2 as f32);
        let arm = Arm::new(l1, l2).unwrap();
        let pw: Vec3 = (direction.normalize() * distance(l1 as f64, l2 as f64, kind, t)).as_vec3();
        let pose = arm.solve(pw, swivel as f32).unwrap();
        let (elbow, wrist) = arm.forward(&pose);
        prop_assert!(wrist.distance(pw) <= 1e-5 * (l1 + l2), "wrist error {}", wrist.distance(pw));
        prop_assert!(pose.shoulder.is_normalized() && pose.shoulder.w >= 0.0);
        prop_assert!(pose.elbow.is_normalized() && pose.elbow.w >= 0.0 && pose.elbow.x >= 0.0);
        prop_assert!(pose.elbow.y == 0.0 && pose.elbow.z == 0.0);
        prop_assert!((elbow.length() - l1).abs() <= 1e-5 * (l1 + l2));
    }

    #[test]
    fn the_hand_pose_reproduces_position_and_orientation(
        direction in prop::array::uniform3(-1.0..1.0f64),
        t in 0.0..1.0f64,
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -PI..PI,
        swivel in -PI..PI,
    ) {
        let direction = DVec3::from(direction);
        let axis = DVec3::from(axis);
        prop_assume!(direction.length() > 1e-3 && axis.length() > 1e-3);
        let arm = DArm::new(1.4, 1.3).unwrap();
        let hand_pos = direction.normalize() * (0.1 + 2.6 * t);
        let hand_rot = DQuat::from_axis_angle(axis.normalize(), angle);
        let pose = arm.solve_hand(hand_pos, hand_rot, swivel).unwrap();
        let (_, wrist) = arm.forward(&ik::DArmPose { shoulder: pose.shoulder, elbow: pose.elbow });
        prop_assert!(wrist.distance(hand_pos) < 1e-12);
        let total = pose.shoulder * pose.elbow * pose.wrist;
        prop_assert!(total.abs_diff_eq(hand_rot, 1e-12) || total.abs_diff_eq(-hand_rot, 1e-12));
        prop_assert!(pose.wrist.w >= 0.0 && pose.wrist.is_normalized());
        // The f32 twin agrees.
        let arm32 = Arm::new(1.4, 1.3).unwrap();
        let pose32 = arm32.solve_hand(hand_pos.as_vec3(), hand_rot.as_quat(), swivel as f32).unwrap();
        let total32: Quat = pose32.shoulder * pose32.elbow * pose32.wrist;
        prop_assert!(total32.abs_diff_eq(hand_rot.as_quat(), 1e-5) || total32.abs_diff_eq(-hand_rot.as_quat(), 1e-5));
    }
}

#[test]
fn f32_and_f64_give_the_same_pose() {
    let (arm32, arm64) = (Arm::new(1.4, 1.3).unwrap(), DArm::new(1.4, 1.3).unwrap());
    for (pw, swivel) in
        [(DVec3::new(1.1, 1.1, 1.1), PI), (DVec3::new(-0.3, 2.0, -1.0), 0.7), (DVec3::new(0.0, 0.5, 0.2), -2.0)]
    {
        let a = arm32.solve(pw.as_vec3(), swivel as f32).unwrap();
        let b = arm64.solve(pw, swivel).unwrap();
        assert!(a.shoulder.abs_diff_eq(b.shoulder.as_quat(), 1e-5), "{a:?} {b:?}");
        assert!(a.elbow.abs_diff_eq(b.elbow.as_quat(), 1e-5), "{a:?} {b:?}");
    }
}

#[test]
fn the_one_call_api_matches_the_arm() {
    let pw = Vec3::new(1.1, 1.1, 1.1);
    let arm = Arm::new(1.4, 1.3).unwrap();
    assert_eq!(ik::solve(pw, 0.5, 1.4, 1.3), arm.solve(pw, 0.5));
    assert_eq!(ik::dsolve(pw.as_dvec3(), 0.5, 1.4, 1.3), DArm::new(1.4, 1.3).unwrap().solve(pw.as_dvec3(), 0.5));
}

#[test]
fn swivel_zero_puts_the_elbow_towards_plus_z_and_positive_swivel_turns_right_handed() {
    let arm = DArm::new(1.4, 1.3).unwrap();
    let pw = DVec3::new(1.5, 0.5, 0.0);
    let n = pw.normalize();
    let up = DVec3::Z.reject_from_normalized(n).normalize();
    let centre_to = |swivel: f64| {
        let (elbow, _) = arm.forward(&arm.solve(pw, swivel).unwrap());
        (elbow - n * elbow.dot(n)).normalize()
    };
    assert!(centre_to(0.0).abs_diff_eq(up, 1e-12));
    // A quarter turn right-handed about n takes `up` to n × up.
    assert!(centre_to(PI / 2.0).abs_diff_eq(n.cross(up), 1e-12));
}

/// A swivel of any finite size is its angle modulo 2π, on both sides of the size where the
/// solver's own sine and cosine give way to the standard library's (8192 in f32, 1e6 in f64)
/// and far beyond, in `solve` and in a batch.
#[test]
fn swivels_of_any_size_are_their_angle_modulo_a_turn() {
    let pw = DVec3::new(1.1, -0.7, 1.3);
    let arm64 = DArm::new(1.4, 1.3).unwrap();
    let arm32 = Arm::new(1.4, 1.3).unwrap();
    let turns = |swivel: f64| {
        let (sin, cos) = swivel.sin_cos();
        sin.atan2(cos)
    };
    for swivel in [8191.9f64, 8192.0, 8192.1, 1e5, 999_999.9, 1e6, 1.0e6 + 0.1, 3e7, 1e30, -1e30, f64::MAX] {
        let expected = arm64.solve(pw, turns(swivel)).unwrap();
        let pose = arm64.solve(pw, swivel).unwrap();
        assert!(pose.shoulder.abs_diff_eq(expected.shoulder, 1e-12), "f64 {swivel}: {pose:?} {expected:?}");
        assert_eq!(pose.elbow, expected.elbow);
        let mut many = [pose; 3];
        arm64.solve_many(&[pw; 3], &[swivel; 3], &mut many).unwrap();
        assert_eq!(many, [pose; 3], "f64 batch {swivel}");
        // f32: the angle of the f32 number.
        let swivel32 = swivel as f32;
        if swivel32.is_finite() {
            let expected = arm32.solve(pw.as_vec3(), turns(swivel32 as f64) as f32).unwrap();
            let pose = arm32.solve(pw.as_vec3(), swivel32).unwrap();
            assert!(pose.shoulder.abs_diff_eq(expected.shoulder, 1e-5), "f32 {swivel}: {pose:?} {expected:?}");
            let mut many = [pose; 17];
            arm32.solve_many(&[pw.as_vec3(); 17], &[swivel32; 17], &mut many).unwrap();
            assert!(many.iter().all(|m| m.shoulder.abs_diff_eq(pose.shoulder, 1e-6)), "f32 batch {swivel}");
        }
    }
}

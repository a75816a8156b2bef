//! The public data types are written with struct literals and struct updates (`..job`), as
//! ozz-animation's users write `IKTwoBoneJob`s, in either precision, inside closures too.
//! (A generic struct whose fields were associated types of the precision, such as
//! `T::Vec3`, made rustc 1.95 fail with an internal error on a struct update inside a
//! closure; the data types' fields are plain type parameters so that this compiles.)

use glam::{DMat4, DQuat, DVec3, Quat, Vec3};
use ik::{
    ArmPose, ArmPose7, Cone, DArmPose, DCone, DJointLimits, DLimitedPose, DTwoBoneCorrection, DTwoBoneIk, JointLimits,
    LimitedPose, TwoBoneCorrection, TwoBoneIk,
};

mod common;
use common::straight_arm_job;

#[test]
fn two_bone_jobs_are_updated_inside_closures() {
    let job = straight_arm_job();
    let jobs: Vec<TwoBoneIk> =
        (0..8).map(|i| TwoBoneIk { target: Vec3::new(1.0, 1.0, 0.1 * i as f32), ..job }).collect();
    let mut out = vec![TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
    TwoBoneIk::solve_many(&jobs, &mut out).unwrap();
    for (job, correction) in jobs.iter().zip(&out) {
        let single = job.solve().unwrap();
        assert!(correction.start.abs_diff_eq(single.start, 1e-5), "{job:?}");
        let moved = TwoBoneCorrection { reached: !single.reached, ..single };
        assert_eq!((moved.start, moved.reached), (single.start, !single.reached));
    }
    let djob = job.as_f64();
    let djobs: Vec<DTwoBoneIk> = (0..8).map(|i| DTwoBoneIk { twist: 0.1 * i as f64, ..djob }).collect();
    let mut dout = vec![DTwoBoneCorrection { start: DQuat::NAN, mid: DQuat::NAN, reached: false }; djobs.len()];
    DTwoBoneIk::solve_many(&djobs, &mut dout).unwrap();
    assert!(dout.iter().all(|c| c.start.is_normalized()));
    assert_eq!(DTwoBoneIk { start: DMat4::IDENTITY, ..djob }, djob);
}

#[test]
fn poses_and_limits_are_updated_inside_closures() {
    let arm = ik::Arm::new(1.4, 1.3).unwrap();
    let pose = arm.solve(Vec3::new(1.1, 1.1, 1.1), 0.3).unwrap();
    let bent: Vec<ArmPose> = (0..4).map(|i| ArmPose { elbow: Quat::from_rotation_x(0.5 * i as f32), ..pose }).collect();
    assert!(bent.iter().all(|p| p.shoulder == pose.shoulder));
    let dpose = DArmPose { elbow: DQuat::IDENTITY, ..ik::DArm::new(1.0, 1.0).unwrap().solve(DVec3::Z, 0.0).unwrap() };
    assert_eq!(dpose.elbow, DQuat::IDENTITY);
    let hand = arm.solve_hand(Vec3::new(0.5, 0.5, 1.5), Quat::IDENTITY, 0.0).unwrap();
    let turned: Vec<ArmPose7> = (0..2).map(|_| ArmPose7 { wrist: Quat::IDENTITY, ..hand }).collect();
    assert_eq!(turned[1].elbow, hand.elbow);

    let limits = JointLimits { elbow: (0.0, 3.0), shoulder_cone: None, shoulder_twist: None };
    let cone = Cone { axis: Vec3::Z, half_angle: 1.0 };
    let limited: Vec<JointLimits> = (1..4)
        .map(|i| JointLimits { shoulder_cone: Some(Cone { half_angle: 0.5 * i as f32, ..cone }), ..limits })
        .collect();
    for limits in &limited {
        let LimitedPose { pose, swivel } = arm.solve_limited(Vec3::new(0.8, 0.4, 1.6), 0.0, limits).unwrap();
        let again = LimitedPose { swivel: swivel + 0.0, ..LimitedPose { pose, swivel } };
        assert_eq!(again.pose, pose);
    }
    let dlimits = DJointLimits {
        shoulder_cone: Some(DCone { axis: DVec3::Z, half_angle: 2.0 }),
        ..DJointLimits { elbow: (0.0, 3.0), shoulder_cone: None, shoulder_twist: None }
    };
    let dlimited: DLimitedPose =
        ik::DArm::new(1.4, 1.3).unwrap().solve_limited(DVec3::new(0.8, 0.4, 1.6), 0.0, &dlimits).unwrap();
    assert!(dlimited.pose.shoulder.is_normalized());
}

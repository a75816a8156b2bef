//! `serde` round trips of the data types through JSON, and the checks on what is read back.
#![cfg(feature = "serde")]

use glam::{DVec3, Quat, Vec3};

mod common;
use common::straight_arm_job;

fn round_trip<T: serde::Serialize + serde::de::DeserializeOwned + PartialEq + core::fmt::Debug>(value: T) -> String {
    let json = serde_json::to_string(&value).unwrap();
    assert_eq!(serde_json::from_str::<T>(&json).unwrap(), value, "{json}");
    json
}

#[test]
fn an_arm_is_written_as_its_lengths_and_read_through_its_checks() {
    let json = round_trip(ik::Arm::new(1.4, 1.3).unwrap());
    assert_eq!(json, r#"{"upper_arm":1.4,"forearm":1.3}"#);
    round_trip(ik::DArm::new(0.4, 0.39).unwrap());
    let negative = serde_json::from_str::<ik::Arm>(r#"{"upper_arm":-1.0,"forearm":1.3}"#).unwrap_err();
    assert!(negative.to_string().contains(&ik::IkError::InvalidLength.to_string()), "{negative}");
    let degenerate = serde_json::from_str::<ik::DArm>(r#"{"upper_arm":1.0,"forearm":1e-300}"#).unwrap_err();
    assert!(degenerate.to_string().contains(&ik::IkError::DegenerateArm.to_string()), "{degenerate}");
}

#[test]
fn a_solved_pose_reads_back_to_the_same_wrist() {
    let arm = ik::Arm::new(1.4, 1.3).unwrap();
    let pose = arm.solve(Vec3::new(1.1, 1.1, 1.1), 0.5).unwrap();
    let json = round_trip(pose);
    let back: ik::ArmPose = serde_json::from_str(&json).unwrap();
    assert_eq!(arm.forward(&back), arm.forward(&pose));
    let hand = arm.solve_hand(Vec3::new(1.0, 0.5, 1.2), Quat::from_rotation_x(0.3), 0.2).unwrap();
    round_trip(hand);
}

#[test]
fn limits_and_two_bone_jobs_round_trip() {
    let limits = ik::DJointLimits {
        elbow: (0.1, 2.5),
        shoulder_cone: Some(ik::DCone { axis: DVec3::new(1.0, 0.0, 1.0), half_angle: 1.2 }),
        shoulder_twist: Some((-1.5, 1.5)),
    };
    round_trip(limits);
    let job = ik::TwoBoneIk { twist: 0.25, soften: 0.9, ..straight_arm_job() };
    let json = round_trip(job);
    let back: ik::TwoBoneIk = serde_json::from_str(&json).unwrap();
    assert_eq!(back.solve().unwrap(), job.solve().unwrap());
    round_trip(job.solve().unwrap());
}

#[test]
fn a_job_read_with_bad_numbers_is_still_a_typed_error() {
    // JSON has no NaN: a null weight does not parse, a huge one parses and is rejected by the solve.
    let job = straight_arm_job();
    let json = serde_json::to_string(&job).unwrap();
    assert!(serde_json::from_str::<ik::TwoBoneIk>(&json.replace(r#""weight":1.0"#, r#""weight":null"#)).is_err());
    let huge: ik::TwoBoneIk = serde_json::from_str(&json.replace(r#""weight":1.0"#, r#""weight":1e39"#)).unwrap();
    assert_eq!(huge.solve(), Err(ik::IkError::NonFinite));
    round_trip(ik::IkError::OutsideLimits);
}

#[test]
fn a_robot_arm_round_trips_and_is_checked_when_solved() {
    let arm = ik::Srs::kuka_iiwa7().with_tool(glam::DAffine3::from_translation(DVec3::new(0.0, 0.0, 0.1)));
    let json = round_trip(arm);
    let back: ik::Srs = serde_json::from_str(&json).unwrap();
    let q = [0.1, 0.5, -0.2, 1.1, 0.3, -0.7, 0.4];
    assert_eq!(back.forward(&q), arm.forward(&q));
    round_trip(ik::Configuration::new(true, false, true));
    // A file with a negative length reads, and every solve refuses it with the typed error.
    let bad: ik::Srs =
        serde_json::from_str(&json.replacen(r#""shoulder_elbow":0.4"#, r#""shoulder_elbow":-0.4"#, 1)).unwrap();
    let error = bad.solve(arm.forward(&q), 0.0, ik::Configuration::new(true, true, true)).unwrap_err();
    assert!(matches!(error, ik::SrsError::InvalidLength { .. }), "{error:?}");
}

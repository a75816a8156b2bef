//! `Srs::from_urdf` (feature `urdf`): the iiwa 7 read from a URDF is the preset, its forward
//! kinematics is the `k` crate's on the same file, and a chain that is not SRS names the joint.
#![cfg(feature = "urdf")]

use std::f64::consts::FRAC_PI_2;

use glam::{DAffine3, DMat3, DVec3};
use ik::{Srs, SrsError};
use proptest::prelude::*;

mod common;
use common::pose_error;

/// Joints anywhere inside the arm's limits.
fn any_joints(arm: Srs) -> impl Strategy<Value = [f64; 7]> {
    let l = arm.limits;
    (l[0].0..l[0].1, l[1].0..l[1].1, l[2].0..l[2].1, l[3].0..l[3].1, l[4].0..l[4].1, l[5].0..l[5].1, l[6].0..l[6].1)
        .prop_map(|(a, b, c, d, e, f, g)| [a, b, c, d, e, f, g])
}

const IIWA7_URDF: &str = include_str!("data/iiwa7.urdf");

/// The tip link's world pose from the `k` crate's forward kinematics of the URDF.
fn k_forward(chain: &k::Chain<f64>, q: &[f64; 7], tip: &str) -> DAffine3 {
    chain.set_joint_positions(q).unwrap();
    chain.update_transforms();
    let m = chain.find_link(tip).unwrap().world_transform().unwrap().to_homogeneous();
    let column = |c: usize| DVec3::new(m[(0, c)], m[(1, c)], m[(2, c)]);
    DAffine3 { matrix3: DMat3::from_cols(column(0), column(1), column(2)), translation: column(3) }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// The arm read from the iiwa 7's URDF is `Srs::kuka_iiwa7()`: FK of random joints equal
    /// to 1e-12, and equal to the `k` crate's FK of the same file, at the flange and at a tool.
    #[test]
    fn urdf_arm_is_the_preset_and_k_agrees(q in any_joints(Srs::kuka_iiwa7())) {
        let arm = Srs::from_urdf(IIWA7_URDF, "iiwa_link_0", "iiwa_link_ee").unwrap();
        let (position, rotation) = pose_error(&arm.forward(&q), &Srs::kuka_iiwa7().forward(&q));
        prop_assert!(position < 1e-12 && rotation < 1e-12);
        let chain = k::Chain::<f64>::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/iiwa7.urdf")).unwrap();
        let (position, rotation) = pose_error(&arm.forward(&q), &k_forward(&chain, &q, "iiwa_link_ee"));
        prop_assert!(position < 1e-12 && rotation < 1e-12, "{position} {rotation}");
        let with_tool = Srs::from_urdf(IIWA7_URDF, "iiwa_link_0", "tool0").unwrap();
        prop_assert!(with_tool.tool.is_some());
        let (position, rotation) = pose_error(&with_tool.forward(&q), &k_forward(&chain, &q, "tool0"));
        prop_assert!(position < 1e-12 && rotation < 1e-12, "{position} {rotation}");
    }
}

/// The lengths and limits read are the preset's, and a flange tip has no tool.
#[test]
fn urdf_lengths_and_limits() {
    let arm = Srs::from_urdf(IIWA7_URDF, "iiwa_link_0", "iiwa_link_ee").unwrap();
    let preset = Srs::kuka_iiwa7();
    for (a, b) in [
        (arm.base_shoulder, preset.base_shoulder),
        (arm.shoulder_elbow, preset.shoulder_elbow),
        (arm.elbow_wrist, preset.elbow_wrist),
        (arm.wrist_flange, preset.wrist_flange),
    ] {
        assert!((a - b).abs() < 1e-12, "{a} {b}");
    }
    assert_eq!(arm.limits, preset.limits);
    assert_eq!(arm.tool, None);
}

/// A chain that is not SRS is named with the joint and the number that breaks it.
#[test]
fn urdf_errors_name_the_joint() {
    use ik::UrdfError;
    let from = |urdf: &str| Srs::from_urdf(urdf, "iiwa_link_0", "iiwa_link_ee");
    // Joint 3 moved 1 cm off the shoulder (in its parent's turned frame: x stays x, negated).
    let moved = IIWA7_URDF.replace(r#"<origin xyz="0 0.21 0""#, r#"<origin xyz="0.01 0.21 0""#);
    match from(&moved) {
        Err(UrdfError::NotSpherical { joint, distance }) => {
            assert_eq!(joint, "iiwa_joint_3");
            assert!((distance - 0.01).abs() < 1e-12, "{distance}");
        }
        other => panic!("{other:?}"),
    }
    // Joint 6's axis turned to +X.
    let turned = IIWA7_URDF.replace(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="1 0 0"/>"#);
    match from(&turned) {
        Err(UrdfError::AxisDirection { joint, angle }) => {
            assert_eq!(joint, "iiwa_joint_6");
            assert!((angle - FRAC_PI_2).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    // The wrist 2 cm off the base axis: joint 5's axis misses it.
    let offset =
        IIWA7_URDF.replace(r#"<origin xyz="0 0 0.21" rpy="0 0 0"/>"#, r#"<origin xyz="0.02 0 0.21" rpy="0 0 0"/>"#);
    match from(&offset) {
        Err(UrdfError::NotSpherical { joint, distance }) => {
            assert_eq!(joint, "iiwa_joint_5");
            assert!((distance - 0.02).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    let prismatic =
        IIWA7_URDF.replace(r#"name="iiwa_joint_4" type="revolute""#, r#"name="iiwa_joint_4" type="prismatic""#);
    assert_eq!(from(&prismatic), Err(UrdfError::NotRevolute { joint: "iiwa_joint_4".into() }));
    let fixed = IIWA7_URDF.replace(r#"name="iiwa_joint_7" type="revolute""#, r#"name="iiwa_joint_7" type="fixed""#);
    assert_eq!(from(&fixed), Err(UrdfError::JointCount { found: 6 }));
    let reversed =
        IIWA7_URDF.replace(r#"lower="-2.0943951023931953" upper="2.0943951023931953""#, r#"lower="1" upper="-1""#);
    assert!(
        matches!(from(&reversed), Err(UrdfError::Srs { joint, error: SrsError::InvalidLimits { .. } }) if joint == "iiwa_joint_2")
    );
    assert_eq!(Srs::from_urdf(IIWA7_URDF, "iiwa_link_0", "nowhere"), Err(UrdfError::UnknownLink("nowhere".into())));
    assert!(matches!(Srs::from_urdf(IIWA7_URDF, "iiwa_link_3", "iiwa_link_1"), Err(UrdfError::NoChain { .. })));
    assert!(matches!(Srs::from_urdf("<robot", "a", "b"), Err(UrdfError::Parse(_))));
}

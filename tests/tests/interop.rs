//! Poses in and out of `ik` from a mint-speaking stack (nalgebra here) with no glam in the
//! caller's code: nalgebra → mint → `cga_core::Point` → the solver → `cga_core::Rotor` →
//! mint → nalgebra, and the rotation nalgebra gets back puts the elbow where `ik` says.

use cga_core::{Point, Rotor};
use nalgebra::{Point3, UnitQuaternion, Vector3};

#[test]
fn a_nalgebra_target_is_solved_and_its_rotations_read_back_in_nalgebra() {
    let arm = ik::DArm::new(1.4, 1.3).unwrap();
    let target = Point3::new(1.1, -0.4, 0.9);
    let target: mint::Point3<f64> = target.into();
    let into_ik: glam::DVec3 = Point::<f64>::from(target).into();
    let pose = arm.solve(into_ik, 0.7).unwrap();
    let (elbow, wrist) = arm.forward(&pose);
    assert!(wrist.abs_diff_eq(into_ik, 1e-12));

    let shoulder: mint::Quaternion<f64> = Rotor::from(pose.shoulder).into();
    let shoulder = UnitQuaternion::from_quaternion(shoulder.into());
    // The upper arm rests along +Z (the crate's frame): nalgebra's rotation of it is the elbow.
    let elbow_in_nalgebra = shoulder * Vector3::new(0.0, 0.0, arm.upper_arm());
    let expected = Vector3::new(elbow.x, elbow.y, elbow.z);
    assert!((elbow_in_nalgebra - expected).norm() < 1e-12, "{elbow_in_nalgebra} vs {expected}");
}

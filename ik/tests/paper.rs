//! The paper's own numbers, where they can be checked: the elbow lies on the circle the
//! Maple listing prints for `C_e`, and Table 1's call solves the paper's example target.

use cga_core::Multivector;
use glam::DVec3;

/// `C_e` exactly as printed at the end of the paper's section 2 (orthonormal basis).
fn maple_circle(pw: DVec3, l1: f64, l2: f64) -> Multivector<f64> {
    let blade = |name| Multivector::<f64>::blade(name).unwrap();
    (blade("e15").scale(pw.x) + blade("e25").scale(pw.y) + blade("e35").scale(pw.z)).scale(0.5 * (1.0 - l1 * l1))
        - (blade("e14").scale(pw.x) + blade("e24").scale(pw.y) + blade("e34").scale(pw.z)).scale(0.5 * (1.0 + l1 * l1))
        + blade("e45").scale(0.5 * (pw.length_squared() + l1 * l1 - l2 * l2))
}

#[test]
fn the_elbow_lies_on_the_papers_circle() {
    let (l1, l2) = (1.4, 1.3);
    let arm = ik::DArm::new(l1, l2).unwrap();
    for (pw, swivel) in [(DVec3::new(1.1, 1.1, 1.1), std::f64::consts::PI), (DVec3::new(0.3, -1.9, 0.4), 0.9)] {
        let circle = maple_circle(pw, l1, l2);
        let (elbow, _) = arm.forward(&arm.solve(pw, swivel).unwrap());
        // A point lies on a dual circle when its inner product with it vanishes.
        let meet = Multivector::up(elbow.x, elbow.y, elbow.z) << circle;
        assert!(meet.coefficients.iter().all(|c| c.abs() < 1e-12), "{meet:?}");
        // And a point off the circle does not.
        let off = Multivector::up(elbow.x + 0.01, elbow.y, elbow.z) << circle;
        assert!(off.coefficients.iter().any(|c| c.abs() > 1e-4));
    }
}

#[test]
fn table_one_as_one_call() {
    // pw = (1.1, 1.1, 1.1), swivel π, L1 = 1.4, L2 = 1.3: the README's example.
    let pw = glam::Vec3::new(1.1, 1.1, 1.1);
    let pose = ik::solve(pw, std::f32::consts::PI, 1.4, 1.3).unwrap();
    let (_, wrist) = ik::Arm::new(1.4, 1.3).unwrap().forward(&pose);
    assert!(wrist.distance(pw) < 1e-6);
    // The elbow angle is the law of cosines' θ4 = acos((|pw|² − L1² − L2²)/(2 L1 L2)).
    let theta4 = ((3.0 * 1.1f32 * 1.1 - 1.4 * 1.4 - 1.3 * 1.3) / (2.0 * 1.4 * 1.3)).acos();
    assert!((2.0 * pose.elbow.x.atan2(pose.elbow.w) - theta4).abs() < 1e-5);
}

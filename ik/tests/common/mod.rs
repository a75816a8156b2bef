//! What the test files share. Each test file is its own crate and uses only some of it.
#![allow(dead_code)]

use glam::{DAffine3, DVec3, Mat4, Vec3};

/// Position error (m) and rotation error (rad) between two poses.
pub fn pose_error(a: &DAffine3, b: &DAffine3) -> (f64, f64) {
    let position = a.translation.distance(b.translation);
    let r = a.matrix3.transpose() * b.matrix3;
    let vee = DVec3::new(r.y_axis.z - r.z_axis.y, r.z_axis.x - r.x_axis.z, r.x_axis.y - r.y_axis.x);
    let trace = r.x_axis.x + r.y_axis.y + r.z_axis.z;
    (position, (0.5 * vee.length()).atan2(0.5 * (trace - 1.0)))
}

/// A straight two-bone chain along +X (shoulder at the origin, elbow at 1, wrist at 2, the
/// elbow hinging about its local +Z), bending to reach (1, 1, 0).
pub fn straight_arm_job() -> ik::TwoBoneIk {
    ik::TwoBoneIk {
        start: Mat4::IDENTITY,
        mid: Mat4::from_translation(Vec3::X),
        end: Mat4::from_translation(2.0 * Vec3::X),
        target: Vec3::new(1.0, 1.0, 0.0),
        pole: Vec3::Y,
        mid_axis: Vec3::Z,
        twist: 0.0,
        soften: 1.0,
        weight: 1.0,
    }
}

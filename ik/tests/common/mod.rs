//! What the SRS test files share.

use glam::{DAffine3, DVec3};

/// Position error (m) and rotation error (rad) between two poses.
pub fn pose_error(a: &DAffine3, b: &DAffine3) -> (f64, f64) {
    let position = a.translation.distance(b.translation);
    let r = a.matrix3.transpose() * b.matrix3;
    let vee = DVec3::new(r.y_axis.z - r.z_axis.y, r.z_axis.x - r.x_axis.z, r.x_axis.y - r.y_axis.x);
    let trace = r.x_axis.x + r.y_axis.y + r.z_axis.z;
    (position, (0.5 * vee.length()).atan2(0.5 * (trace - 1.0)))
}

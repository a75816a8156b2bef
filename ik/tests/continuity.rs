//! `solve_near` along moving targets through the difficult places: consecutive poses differ
//! by at most a bound proportional to the step — across the Z axis (where the swivel's
//! reference turns), through full extension, and tangentially at full reach. Through the
//! shoulder of an arm with `L1 = L2` the elbow and wrist stay continuous and the roll turns
//! over, as the documentation says it must.

use glam::{DVec3, Vec3};
use ik::{Arm, ArmPose, DArm};

/// The distance between two rotations as unit quaternions (sign-independent).
fn rotation_step(a: glam::Quat, b: glam::Quat) -> f32 {
    (a - b).length().min((a + b).length())
}

/// Follows `path` (targets 1 step apart) from a first pose with `swivel`, and returns the
/// largest pose change per unit of target motion.
fn largest_rate(arm: &Arm, path: &[Vec3], swivel: f32) -> f32 {
    let mut pose = arm.solve(path[0], swivel).unwrap();
    let mut worst = 0.0f32;
    for pair in path.windows(2) {
        let next: ArmPose = arm.solve_near(pair[1], &pose).unwrap();
        let step = pair[0].distance(pair[1]);
        let change = rotation_step(pose.shoulder, next.shoulder).max(rotation_step(pose.elbow, next.elbow));
        worst = worst.max(change / step);
        // Forward kinematics closes all along.
        let (_, wrist) = arm.forward(&next);
        assert!(wrist.distance(pair[1]) <= 1e-5 * (arm.upper_arm() + arm.forearm()), "{}", pair[1]);
        pose = next;
    }
    worst
}

fn line(from: Vec3, to: Vec3, steps: usize) -> Vec<Vec3> {
    (0..=steps).map(|i| from.lerp(to, i as f32 / steps as f32)).collect()
}

#[test]
fn across_the_z_axis_the_pose_moves_with_the_target() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    // Straight through the axis, and just beside it on both sides.
    for (from, to) in [
        (Vec3::new(-0.6, 0.0, 1.8), Vec3::new(0.6, 0.0, 1.8)),
        (Vec3::new(-0.6, 1e-4, 1.8), Vec3::new(0.6, 1e-4, 1.8)),
        (Vec3::new(0.0, -0.6, -1.5), Vec3::new(0.0, 0.6, -1.5)),
    ] {
        for swivel in [0.0, 1.0, -2.5] {
            let rate = largest_rate(&arm, &line(from, to, 2000), swivel);
            // The rate of a well-conditioned pose is about 1 / reach; 10 leaves room, and a
            // turn of the swivel's reference would be ~ π per step, thousands of times more.
            assert!(rate <= 10.0, "{from} → {to}, swivel {swivel}: {rate}");
        }
    }
}

#[test]
fn through_and_along_full_extension_the_pose_moves_with_the_target() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    let direction = Vec3::new(0.3, -0.5, 0.8).normalize();
    let side = direction.any_orthonormal_vector();
    // Out to full reach and back along the same ray: the bend goes through 0.
    let mut radial = line(direction * 2.5, direction * 2.7, 1000);
    radial.extend(line(direction * 2.7, direction * 2.5, 1000).into_iter().skip(1));
    // Along the sphere of full reach, the arm straight all the way.
    let tangential: Vec<Vec3> = (0..=2000).map(|i| (direction + side * (i as f32 * 5e-4)).normalize() * 2.7).collect();
    for (what, path) in [("radial", radial), ("tangential", tangential)] {
        for swivel in [0.0, 2.0] {
            // At full extension the bend grows like √ε: steps of 2e-4 towards it may turn the
            // elbow by ~√(2e-4) — the rate bound for this path is looser.
            let rate = largest_rate(&arm, &path, swivel);
            assert!(rate <= 200.0, "{what}, swivel {swivel}: {rate}");
        }
    }
}

#[test]
fn through_the_shoulder_with_equal_bones_the_elbow_and_wrist_move_continuously() {
    let arm = DArm::new(1.0, 1.0).unwrap();
    let (from, to) = (DVec3::new(-0.3, 0.2, 0.1), DVec3::new(0.3, -0.2, -0.1));
    let steps = 2001; // an odd count: no target lands exactly on the shoulder
    let mut pose = arm.solve(from, 0.4).unwrap();
    let (mut elbow, _) = arm.forward(&pose);
    let mut roll_turns = 0;
    for i in 1..=steps {
        let target = from.lerp(to, i as f64 / steps as f64);
        let next = arm.solve_near(target, &pose).unwrap();
        let (next_elbow, wrist) = arm.forward(&next);
        assert!(wrist.distance(target) <= 1e-12);
        let step = from.distance(to) / steps as f64;
        assert!(next_elbow.distance(elbow) <= 10.0 * step, "elbow jumped at {target}");
        if (pose.shoulder - next.shoulder).length().min((pose.shoulder + next.shoulder).length()) > 0.5 {
            roll_turns += 1;
        }
        (pose, elbow) = (next, next_elbow);
    }
    // The roll turns over once, where the target passes the shoulder.
    assert_eq!(roll_turns, 1);
}

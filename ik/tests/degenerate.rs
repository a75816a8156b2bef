//! Each degenerate case of the algorithm, exactly on it and at distances 1e-3 … 1e-9 from it:
//! a finite pose whose forward kinematics closes, continuous as the input approaches the case
//! (except where the case itself has no limit, which is documented).

use glam::{DQuat, DVec3, Vec3};
use ik::{Arm, DArm, DArmPose};

const DISTANCES: [f64; 7] = [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9];
const SWIVELS: [f64; 5] = [0.0, 0.7, -1.9, std::f64::consts::PI, -std::f64::consts::PI];

fn arm() -> DArm {
    DArm::new(1.4, 1.3).unwrap()
}

/// Solves and checks: FK closes to 1e-9 of the arm, unit quaternions, a hinge elbow.
fn solved(arm: &DArm, pw: DVec3, swivel: f64) -> DArmPose {
    let pose = arm.solve(pw, swivel).unwrap_or_else(|e| panic!("{pw:?}, {swivel}: {e}"));
    let (elbow, wrist) = arm.forward(&pose);
    let reach = arm.upper_arm() + arm.forearm();
    assert!(wrist.distance(pw) <= 1e-9 * reach, "{pw:?} swivel {swivel}: wrist error {:e}", wrist.distance(pw));
    assert!((elbow.length() - arm.upper_arm()).abs() <= 1e-9 * reach);
    for q in [pose.shoulder, pose.elbow] {
        assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-12 && q.w >= 0.0, "{q:?}");
    }
    assert!(pose.elbow.y == 0.0 && pose.elbow.z == 0.0 && pose.elbow.x >= 0.0);
    // The f32 twin closes too.
    let arm32 = Arm::new(arm.upper_arm() as f32, arm.forearm() as f32).unwrap();
    let pw32: Vec3 = pw.as_vec3();
    let pose32 = arm32.solve(pw32, swivel as f32).unwrap();
    let (_, wrist32) = arm32.forward(&pose32);
    assert!(wrist32.distance(pw32) <= 1e-5 * reach as f32, "f32 {pw:?}: {:e}", wrist32.distance(pw32));
    pose
}

/// The rotation angle between two unit quaternions (sign-blind, accurate for small angles).
fn angle(a: DQuat, b: DQuat) -> f64 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

fn assert_close_pose(a: &DArmPose, b: &DArmPose, bound: f64, what: &str) {
    let (s, e) = (angle(a.shoulder, b.shoulder), angle(a.elbow, b.elbow));
    assert!(s <= bound && e <= bound, "{what}: shoulder moved {s:e}, elbow {e:e}, bound {bound:e}");
}

#[test]
fn wrist_on_the_swivel_reference_axis() {
    // pw ∥ Z: the plane through the shoulder, the wrist and +Z collapses; the reference is +Y.
    let arm = arm();
    for z in [2.0, -2.0, 0.5, -0.5, 2.7, -2.7, 0.1] {
        for swivel in SWIVELS {
            let on_axis = solved(&arm, DVec3::new(0.0, 0.0, z), swivel);
            for eps in DISTANCES {
                // Off the axis by eps, at the same distance (so full extension stays reachable).
                let off = |offset: DVec3| (DVec3::new(0.0, 0.0, z) + offset * eps).normalize() * z.abs();
                for offset in [DVec3::X, DVec3::Y, DVec3::NEG_X, DVec3::new(1.0, -1.0, 0.0)] {
                    solved(&arm, off(offset), swivel);
                }
                // +Y is the limit of the +Z reference approaching +Z from −Y and −Z from +Y.
                let side = if z > 0.0 { DVec3::NEG_Y } else { DVec3::Y };
                let near = solved(&arm, off(side), swivel);
                assert_close_pose(&near, &on_axis, 10.0 * eps / z.abs(), "approaching the Z axis");
            }
        }
    }
}

#[test]
fn elbow_at_plus_or_minus_l1_z() {
    // The paper's middle line vanishes for p_e = ±p_ze.
    let arm = arm();
    for sign in [1.0, -1.0] {
        let elbow = DVec3::new(0.0, 0.0, sign * 1.4);
        for forearm in [
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.3, -0.8, 0.5),
            DVec3::new(0.0, 0.6, -0.8),
            DVec3::new(-0.2, 0.1, 0.97),
        ] {
            let pw = elbow + forearm.normalize() * 1.3;
            let swivel = arm.swivel_of(elbow, pw);
            let exact = solved(&arm, pw, swivel);
            let (got, _) = arm.forward(&exact);
            assert!(got.distance(elbow) < 1e-9, "elbow {got:?}, wanted {elbow:?}");
            for eps in DISTANCES {
                for direction in [1.0, -1.0] {
                    let near = solved(&arm, pw, swivel + direction * eps);
                    assert_close_pose(&near, &exact, 10.0 * eps, "swivelling away from ±L1·Z");
                }
            }
        }
    }
}

/// The rotated yz-plane of the paper: its normal is q12 e1, q12 the rotation by π about the
/// line through the origin and the midpoint of σ·L1·Z and the elbow (σ the elbow's side).
fn rotated_yz_normal(elbow: DVec3, l1: f64) -> DVec3 {
    let sigma = if elbow.z >= 0.0 { 1.0 } else { -1.0 };
    let mid = (DVec3::Z * sigma + elbow / l1).normalize();
    2.0 * mid.x * mid - DVec3::X
}

#[test]
fn wrist_exactly_on_the_rotated_yz_plane() {
    // The paper's _sign = pw ⌋ pi_yz2 is 0/0 here.
    let arm = arm();
    for elbow in
        [DVec3::new(0.3, -0.4, 1.0), DVec3::new(-1.0, 0.2, -0.6), DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.5, 0.5, -0.1)]
    {
        let elbow = elbow.normalize() * 1.4;
        let (upper, normal) = (elbow.normalize(), rotated_yz_normal(elbow, 1.4));
        assert!(normal.dot(upper).abs() < 1e-12);
        for beta in [0.4, 1.5, 2.5, -0.9, -2.2] {
            let forearm = upper * f64::cos(beta) + upper.cross(normal) * f64::sin(beta);
            let pw = elbow + forearm * 1.3;
            assert!(pw.dot(normal).abs() < 1e-12, "the wrist is on pi_yz2");
            let swivel = arm.swivel_of(elbow, pw);
            let exact = solved(&arm, pw, swivel);
            assert!(arm.forward(&exact).0.distance(elbow) < 1e-9);
            for eps in DISTANCES {
                // Off the plane on both sides.
                for side in [1.0, -1.0] {
                    let pw_near = elbow + (forearm + normal * side * eps).normalize() * 1.3;
                    let near = solved(&arm, pw_near, arm.swivel_of(elbow, pw_near));
                    assert_close_pose(&near, &exact, 10.0 * eps, "leaving pi_yz2");
                }
            }
        }
    }
}

#[test]
fn full_extension() {
    // |pw| = L1 + L2: the elbow circle is a point, the point pair degenerates.
    let arm = arm();
    for direction in [DVec3::X, DVec3::Z, DVec3::NEG_Z, DVec3::new(0.3, -0.5, 0.8), DVec3::new(-1.0, 1.0, 1.0)] {
        let direction = direction.normalize();
        for swivel in SWIVELS {
            let exact = solved(&arm, direction * 2.7, swivel);
            assert!(angle(exact.elbow, DQuat::IDENTITY) < 1e-7, "a straight elbow: {:?}", exact.elbow);
            for eps in DISTANCES {
                let near = solved(&arm, direction * (2.7 - eps), swivel);
                // The bend grows like √ε as the target comes in.
                assert_close_pose(&near, &exact, 3.0 * eps.sqrt(), "coming in from full extension");
            }
        }
    }
}

#[test]
fn full_fold() {
    // |pw| = |L1 − L2|: the circle is a point again, the elbow bent by π.
    let arm = arm();
    for direction in [DVec3::X, DVec3::Z, DVec3::NEG_Y, DVec3::new(0.3, -0.5, 0.8)] {
        let direction = direction.normalize();
        for swivel in SWIVELS {
            let exact = solved(&arm, direction * 0.1, swivel);
            assert!(angle(exact.elbow, DQuat::from_rotation_x(std::f64::consts::PI)) < 1e-6, "{:?}", exact.elbow);
            for eps in DISTANCES {
                let near = solved(&arm, direction * (0.1 + eps), swivel);
                assert_close_pose(&near, &exact, 10.0 * eps.sqrt(), "opening from full fold");
            }
        }
    }
}

#[test]
fn wrist_at_the_shoulder_with_equal_lengths() {
    // pw = 0 with L1 = L2: every direction is a fold; solved as the limit along +Z.
    let arm = DArm::new(1.0, 1.0).unwrap();
    for swivel in SWIVELS {
        let exact = solved(&arm, DVec3::ZERO, swivel);
        for eps in DISTANCES {
            let along_z = solved(&arm, DVec3::new(0.0, 0.0, eps), swivel);
            assert_close_pose(&along_z, &exact, 10.0 * eps, "approaching the shoulder along +Z");
            for direction in [DVec3::X, DVec3::NEG_Z, DVec3::new(1.0, 2.0, -3.0)] {
                solved(&arm, direction.normalize() * eps, swivel);
            }
        }
    }
}

/// Around the distance below which `solve`'s quick accept leaves a target to the exact path
/// (twice the wrist-at-the-shoulder distance, `1e-13` of `L1 + L2` in f64 and `1e-7` in f32),
/// for equal lengths at any scale: solved on both sides, forward kinematics closing, the pose
/// continuous across it.
#[test]
fn targets_next_to_the_shoulder_of_an_equal_length_arm_at_any_scale() {
    for scale in [1e-300, 1e-30, 1.0, 1e30, 1e300] {
        let arm = DArm::new(scale, scale).unwrap();
        let reach = 2.0 * scale;
        for zero_wrist in [1e-13, 1e-7] {
            for direction in [DVec3::X, DVec3::new(1.0, 2.0, -3.0).normalize(), DVec3::new(-0.6, 0.0, 0.8)] {
                let at = |k: f64| direction * (k * zero_wrist * reach);
                // At the shoulder and below the wrist-at-the-shoulder distance: the +Z limit.
                for k in [0.0, 0.5, 0.999, 1.0] {
                    let pose = arm.solve(at(k), 0.4).unwrap();
                    assert!(pose.shoulder.is_finite() && pose.elbow.is_finite(), "{scale} {k}: {pose:?}");
                }
                let poses: Vec<DArmPose> = [1.9, 1.999, 2.0, 2.001, 2.1, 4.0]
                    .map(|k| {
                        let pose = arm.solve(at(k), 0.4).unwrap();
                        let (_, wrist) = arm.forward(&pose);
                        let error = (wrist / reach).distance(at(k) / reach);
                        assert!(error <= 1e-9, "{scale} {k}: {error:e}");
                        pose
                    })
                    .into();
                for pair in poses.windows(2) {
                    assert_close_pose(&pair[0], &pair[1], 1e-6, "across the quick accept's bound");
                }
                if (1e-30..=1e30).contains(&scale) {
                    let arm32 = Arm::new(scale as f32, scale as f32).unwrap();
                    for k in [0.0, 0.5, 1.0, 1.9, 2.0, 2.1, 4.0] {
                        let pw = at(k).as_vec3();
                        let pose = arm32.solve(pw, 0.4).unwrap();
                        let (_, wrist) = arm32.forward(&pose);
                        let error = (wrist / reach as f32).distance(pw / reach as f32);
                        assert!(error <= 1e-5, "f32 {scale} {k}: {error:e}");
                    }
                }
            }
        }
    }
}

#[test]
fn targets_just_outside_the_shell_within_the_tolerance_are_solved_on_it() {
    let arm = arm();
    let slack = DArm::TOLERANCE * 2.7 * 0.5;
    for direction in [DVec3::X, DVec3::new(0.2, 0.3, -0.9)] {
        let direction = direction.normalize();
        for d in [2.7 + slack, 0.1 - slack] {
            let pose = arm.solve(direction * d, 0.3).unwrap();
            let (_, wrist) = arm.forward(&pose);
            assert!(wrist.distance(direction * d) <= 2.0 * slack + 1e-12);
        }
    }
}

#[test]
fn arms_of_any_scale_solve_alike() {
    // The solver works in units of L1 + L2: huge and tiny arms give the same rotations.
    let pw = DVec3::new(1.1, -0.4, 0.9);
    let unit = DArm::new(1.4, 1.3).unwrap().solve(pw, 0.6).unwrap();
    for scale in [1e-30, 1e-6, 1e6, 1e30] {
        let arm = DArm::new(1.4 * scale, 1.3 * scale).unwrap();
        let pose = arm.solve(pw * scale, 0.6).unwrap();
        assert_close_pose(&pose, &unit, 1e-12, "rescaled arm");
        let arm32 = Arm::new(1.4 * scale as f32, 1.3 * scale as f32).unwrap();
        let pose32 = arm32.solve((pw * scale).as_vec3(), 0.6).unwrap();
        assert!(pose32.shoulder.is_finite() && pose32.elbow.is_finite(), "f32 at scale {scale}");
    }
}

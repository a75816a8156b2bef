//! Joint limits: the closed-form feasible swivel ranges against brute-force sampling of the
//! swivel circle (each limit checked on the solved pose itself), and `solve_limited`'s choice.

use std::f32::consts::PI;

use glam::{DVec3, Vec3};
use ik::{Arm, ArmPose, Cone, DArm, DCone, DJointLimits, IkError, JointLimits};
use proptest::prelude::*;

/// The limits checked directly on a pose (bend, upper-arm direction, swing–twist twist).
fn allowed(arm: &Arm, pose: &ArmPose, limits: &JointLimits, margin: f32) -> bool {
    let bend = 2.0 * pose.elbow.x.atan2(pose.elbow.w);
    let mut ok = bend >= limits.elbow.0 - margin && bend <= limits.elbow.1 + margin;
    if let Some(cone) = limits.shoulder_cone {
        let (elbow, _) = arm.forward(pose);
        ok &= elbow.angle_between(cone.axis) <= cone.half_angle + margin;
    }
    if let Some((lo, hi)) = limits.shoulder_twist {
        let q = pose.shoulder;
        let twist = 2.0 * (q.z / q.w).atan();
        // On the circle: a twist of −π is the twist π of a range that ends there.
        let within = |t: f32| t >= lo - margin && t <= hi + margin;
        ok &= within(twist) || within(twist + 2.0 * PI) || within(twist - 2.0 * PI);
    }
    ok
}

fn limits() -> impl Strategy<Value = JointLimits> {
    (
        0.0..1.5f32,
        0.5..PI,
        prop::option::of((prop::array::uniform3(-1.0..1.0f32), 0.2..2.5f32)),
        prop::option::of((-3.0..0.5f32, 0.0..3.0f32)),
    )
        .prop_filter_map("valid limits", |(lo, width, cone, twist)| {
            let cone = match cone {
                Some((axis, half_angle)) => {
                    let axis = Vec3::from(axis);
                    (axis.length() > 0.1).then_some(())?;
                    Some(Cone { axis, half_angle })
                }
                None => None,
            };
            let twist = twist.map(|(lo, width)| (lo, (lo + width).min(PI)));
            Some(JointLimits { elbow: (lo, (lo + width).min(PI)), shoulder_cone: cone, shoulder_twist: twist })
        })
}

fn target() -> impl Strategy<Value = Vec3> {
    (prop::array::uniform3(-1.0..1.0f32), 0.15..2.65f32).prop_filter_map("a direction", |(d, r)| {
        let d = Vec3::from(d);
        (d.length() > 0.1 && d.normalize().cross(Vec3::Z).length() > 1e-3).then(|| d.normalize() * r)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn feasible_swivels_match_sampling_the_swivel_circle(target in target(), limits in limits()) {
        let arm = Arm::new(1.4, 1.3).unwrap();
        let ranges = arm.feasible_swivels(target, &limits).unwrap();
        let samples = 1440;
        for i in 0..samples {
            let swivel = -PI + 2.0 * PI * (i as f32 + 0.5) / samples as f32;
            let pose = arm.solve(target, swivel).unwrap();
            let claimed = ranges.contains(swivel as f64);
            // Away from the boundaries (a margin of 2e-3 rad on each limit), the two agree.
            if claimed {
                prop_assert!(allowed(&arm, &pose, &limits, 2e-3), "swivel {swivel} claimed feasible: {ranges:?}");
            } else {
                prop_assert!(!allowed(&arm, &pose, &limits, -2e-3), "swivel {swivel} missed: {ranges:?}");
            }
        }
        // The intervals are sorted, disjoint and within (−π, π].
        for pair in ranges.intervals().windows(2) {
            prop_assert!(pair[0].1 < pair[1].0);
        }
        prop_assert!(ranges.intervals().iter().all(|&(lo, hi)| -std::f64::consts::PI <= lo && lo <= hi && hi <= std::f64::consts::PI));
    }

    #[test]
    fn solve_limited_keeps_a_feasible_swivel_and_else_takes_the_closest(target in target(), limits in limits(), swivel in -PI..PI) {
        let arm = Arm::new(1.4, 1.3).unwrap();
        let ranges = arm.feasible_swivels(target, &limits).unwrap();
        match arm.solve_limited(target, swivel, &limits) {
            Err(error) => prop_assert!(error == IkError::OutsideLimits && ranges.is_empty()),
            Ok(limited) => {
                prop_assert!(allowed(&arm, &limited.pose, &limits, 2e-3));
                prop_assert_eq!(limited.pose, arm.solve(target, limited.swivel).unwrap());
                if ranges.contains(swivel as f64) {
                    prop_assert_eq!(limited.swivel, swivel);
                } else {
                    // No feasible swivel is closer (on the circle) than the one chosen.
                    let circular = |a: f32, b: f32| { let d = (a - b).rem_euclid(2.0 * PI); d.min(2.0 * PI - d) };
                    let chosen = circular(limited.swivel, swivel);
                    for &(lo, hi) in ranges.intervals() {
                        for end in [lo as f32, hi as f32] {
                            prop_assert!(circular(end, swivel) >= chosen - 1e-5);
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn an_elbow_range_the_distance_violates_is_an_error_unless_clamped() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    // Bends of at most 1 rad need the target at least d(1) from the shoulder.
    let limits = JointLimits { elbow: (0.0, 1.0), shoulder_cone: None, shoulder_twist: None };
    let near = Vec3::new(0.3, 0.2, 0.4);
    assert!(arm.feasible_swivels(near, &limits).unwrap().is_empty());
    assert_eq!(arm.solve_limited(near, 0.0, &limits), Err(IkError::OutsideLimits));
    let clamped = arm.solve_limited_clamped(near, 0.0, &limits).unwrap();
    let (_, wrist) = arm.forward(&clamped.pose);
    let d1 = (1.4f32 * 1.4 + 1.3 * 1.3 + 2.0 * 1.4 * 1.3 * 1.0f32.cos()).sqrt();
    assert!((wrist.length() - d1).abs() < 1e-4 && wrist.normalize().dot(near.normalize()) > 1.0 - 1e-5);
    assert!((2.0 * clamped.pose.elbow.x.atan2(clamped.pose.elbow.w) - 1.0).abs() < 1e-3);
}

#[test]
fn invalid_limits_are_typed_errors() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    let target = Vec3::new(1.0, 1.0, 1.0);
    let ok = JointLimits { elbow: (0.0, 3.0), shoulder_cone: None, shoulder_twist: None };
    for bad in [
        JointLimits { elbow: (1.0, 0.5), ..ok },
        JointLimits { elbow: (-0.1, 1.0), ..ok },
        JointLimits { elbow: (0.0, 4.0), ..ok },
        JointLimits { shoulder_cone: Some(Cone { axis: Vec3::ZERO, half_angle: 1.0 }), ..ok },
        JointLimits { shoulder_cone: Some(Cone { axis: Vec3::X, half_angle: -1.0 }), ..ok },
        JointLimits { shoulder_twist: Some((1.0, -1.0)), ..ok },
        JointLimits { shoulder_twist: Some((f32::NAN, 1.0)), ..ok },
    ] {
        assert_eq!(arm.feasible_swivels(target, &bad), Err(IkError::InvalidLimits), "{bad:?}");
    }
    assert_eq!(arm.solve_limited(target, f32::NAN, &ok), Err(IkError::NonFinite));
}

#[test]
fn the_f64_twin_agrees_with_sampling() {
    let arm = DArm::new(1.4, 1.3).unwrap();
    let limits = DJointLimits {
        elbow: (0.2, 2.8),
        shoulder_cone: Some(DCone { axis: DVec3::new(0.5, 0.5, 1.0), half_angle: 1.0 }),
        shoulder_twist: Some((-1.0, 1.2)),
    };
    let target = DVec3::new(0.9, -0.4, 1.3);
    let ranges = arm.feasible_swivels(target, &limits).unwrap();
    assert!(!ranges.is_empty() && ranges.intervals().len() <= 2);
    for i in 0..720 {
        let swivel = -std::f64::consts::PI + (i as f64 + 0.5) * std::f64::consts::TAU / 720.0;
        let pose = arm.solve(target, swivel).unwrap();
        let (elbow, _) = arm.forward(&pose);
        let q = pose.shoulder;
        let twist = 2.0 * (q.z / q.w).atan();
        let inside = elbow.angle_between(limits.shoulder_cone.unwrap().axis) <= 1.0 && (-1.0..=1.2).contains(&twist);
        let margin = |x: f64| x.abs() > 1e-6;
        let near_boundary = !margin(elbow.angle_between(limits.shoulder_cone.unwrap().axis) - 1.0)
            || !margin(twist + 1.0)
            || !margin(twist - 1.2);
        assert!(near_boundary || inside == ranges.contains(swivel), "swivel {swivel}: {ranges:?}");
    }
}

/// An elbow range that ends at a full fold: the distance of a bend of π rounds below
/// `|L1 − L2|`, so the two ends of the allowed distances cross; the clamped solve takes the
/// nearer one and folds the arm, instead of panicking.
#[test]
fn a_range_ending_at_a_full_fold_is_clamped_to_the_fold() {
    let arm = Arm::new(1.4, 1.3).unwrap();
    let limits = JointLimits { elbow: (PI, PI), shoulder_cone: None, shoulder_twist: None };
    let limited = arm.solve_limited_clamped(Vec3::new(0.5, 0.5, 1.0), 0.3, &limits).unwrap();
    let (_, wrist) = arm.forward(&limited.pose);
    assert!((wrist.length() - 0.1).abs() < 1e-4, "{wrist}");
    let job = ik::TwoBoneIk {
        start: glam::Mat4::IDENTITY,
        mid: glam::Mat4::from_translation(Vec3::X),
        end: glam::Mat4::from_translation(2.3 * Vec3::X),
        target: Vec3::new(0.5, 0.5, 0.0),
        pole: Vec3::Y,
        mid_axis: Vec3::Z,
        twist: 0.0,
        soften: 1.0,
        weight: 1.0,
    };
    // No panic on the chain either. (At the fold itself the f32 bend is π only to about √ε,
    // more than the limits' slack, so the job may be outside the limits: a typed error.)
    let result = job.solve_limited(&limits, glam::Quat::IDENTITY);
    assert!(matches!(result, Ok(_) | Err(IkError::OutsideLimits)), "{result:?}");
}

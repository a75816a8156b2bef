//! The SRS solver (`ik::Srs`): forward kinematics round trips, every configuration, the
//! feasible arm angles against a dense scan, the nearest solution, singular poses, every
//! error, and the URDF reader against the preset and the `k` crate.

use std::f64::consts::PI;

use glam::{DAffine3, DMat3, DQuat, DVec3};
use ik::{Configuration, Srs, SrsError};
use proptest::prelude::*;

mod common;
use common::pose_error;

fn assert_closes(arm: &Srs, q: &[f64; 7], pose: &DAffine3, tolerance: f64) {
    let (position, rotation) = pose_error(&arm.forward(q), pose);
    assert!(position < tolerance && rotation < tolerance, "{q:?}: {position} m, {rotation} rad");
}

fn inside(arm: &Srs, q: &[f64; 7]) -> bool {
    q.iter().zip(&arm.limits).all(|(x, &(lo, hi))| lo <= *x && *x <= hi)
}

/// Joints inside the iiwa's limits by a margin, away from every singular family: |θ2|, |θ4|,
/// |θ6| ≥ 0.1 and the wrist centre at least 5 cm off the base axis.
fn regular_joints() -> impl Strategy<Value = [f64; 7]> {
    let arm = Srs::kuka_iiwa7();
    let limits = arm.limits;
    let away = |(lo, hi): (f64, f64)| (lo + 0.02..hi - 0.02).prop_filter("away from zero", |x: &f64| x.abs() >= 0.1);
    (
        limits[0].0 + 0.02..limits[0].1 - 0.02,
        away(limits[1]),
        limits[2].0 + 0.02..limits[2].1 - 0.02,
        away(limits[3]),
        limits[4].0 + 0.02..limits[4].1 - 0.02,
        away(limits[5]),
        limits[6].0 + 0.02..limits[6].1 - 0.02,
    )
        .prop_map(|(a, b, c, d, e, f, g)| [a, b, c, d, e, f, g])
        .prop_filter("wrist off the base axis", move |q| {
            let flange = arm.forward(q);
            let wrist = flange.translation - arm.wrist_flange * flange.matrix3.z_axis;
            wrist.x.hypot(wrist.y) > 0.05
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// FK of random joints, then the solve with the same configuration and arm angle, gives the
    /// same joints back (1e-10 rad) and closes the pose (1e-12 m, 1e-12 rad).
    #[test]
    fn solve_inverts_forward(q in regular_joints()) {
        let arm = Srs::kuka_iiwa7();
        let pose = arm.forward(&q);
        let psi = arm.arm_angle(&q);
        let config = arm.configuration(&q);
        let solved = arm.solve(pose, psi, config).unwrap();
        for (a, b) in solved.iter().zip(&q) {
            prop_assert!((a - b).abs() < 1e-10, "{solved:?} vs {q:?}");
        }
        assert_closes(&arm, &solved, &pose, 1e-12);
        prop_assert_eq!(arm.configuration(&solved), config);
    }

    /// Every solution of `solve_all` at any arm angle closes the pose, has its configuration and
    /// is inside the limits; the one of `q`'s configuration at `q`'s arm angle is `q`.
    #[test]
    fn solve_all_members_close(q in regular_joints(), psi in -PI..PI) {
        let arm = Srs::kuka_iiwa7();
        let pose = arm.forward(&q);
        let all = arm.solve_all(pose, psi);
        let mut solved = 0;
        for (config, result) in Configuration::ALL.iter().zip(&all) {
            match result {
                Ok(x) => {
                    solved += 1;
                    assert_closes(&arm, x, &pose, 1e-12);
                    prop_assert!(inside(&arm, x));
                    // θ2 or θ6 may come out as ±0 at a singular arm angle.
                    let c = arm.configuration(x);
                    prop_assert!(c == *config || x[1] == 0.0 || x[5] == 0.0);
                    prop_assert_eq!(Ok(*x), arm.solve(pose, psi, *config));
                }
                Err(SrsError::OutsideLimits { joint, angle }) => {
                    let (lo, hi) = arm.limits[joint - 1];
                    prop_assert!(*angle < lo || *angle > hi);
                }
                Err(e) => prop_assert!(false, "{e}"),
            }
        }
        let _ = solved;
        let own = arm.solve_all(pose, arm.arm_angle(&q))[arm.configuration(&q).index()].unwrap();
        for (a, b) in own.iter().zip(&q) {
            prop_assert!((a - b).abs() < 1e-10);
        }
    }

    /// Without limits every configuration solves at every arm angle (regular poses).
    #[test]
    fn unlimited_arm_solves_all_eight(q in regular_joints(), psi in -PI..PI) {
        let arm = Srs::new(0.34, 0.4, 0.4, 0.126);
        let pose = arm.forward(&q);
        for result in arm.solve_all(pose, psi) {
            assert_closes(&arm, &result.unwrap(), &pose, 1e-12);
        }
    }

    /// The arm angle turns the elbow about the shoulder→wrist axis, right-handed, and the
    /// wrist does not move.
    #[test]
    fn arm_angle_turns_the_elbow(q in regular_joints(), delta in -1.0..1.0f64) {
        let arm = Srs::new(0.34, 0.4, 0.4, 0.126);
        let pose = arm.forward(&q);
        let psi = arm.arm_angle(&q);
        let config = arm.configuration(&q);
        let turned = arm.solve(pose, psi + delta, config).unwrap();
        let shoulder = DVec3::new(0.0, 0.0, 0.34);
        let elbow = |q: &[f64; 7]| {
            let f = arm.forward(&[q[0], q[1], q[2], 0.0, 0.0, 0.0, 0.0]);
            f.translation - arm.elbow_wrist * f.matrix3.z_axis - arm.wrist_flange * f.matrix3.z_axis
        };
        let wrist = pose.translation - arm.wrist_flange * pose.matrix3.z_axis;
        let n = (wrist - shoulder).normalize();
        let rotated = DQuat::from_axis_angle(n, delta) * (elbow(&q) - shoulder) + shoulder;
        prop_assert!(rotated.distance(elbow(&turned)) < 1e-12);
        prop_assert!(((arm.arm_angle(&turned) - psi - delta + 3.0 * PI).rem_euclid(2.0 * PI) - PI).abs() < 1e-10);
    }
}

/// The arm angle's reference: θ3 = 0 with θ1 the wrist's azimuth is ψ = 0, for either sign
/// of θ4 and either way the upper arm leans.
#[test]
fn reference_plane_is_arm_angle_zero() {
    let arm = Srs::kuka_iiwa7();
    for q in [
        [0.4, 0.6, 0.0, 1.0, 0.3, 0.2, 0.1],
        [-1.0, 0.9, 0.0, -1.3, 0.3, 0.2, 0.1],
        [2.0, 1.0, 0.0, 1.9, 0.0, 1.0, 0.0],
    ] {
        let flange = arm.forward(&q);
        let wrist = flange.translation - arm.wrist_flange * flange.matrix3.z_axis;
        // The wrist is in the plane of θ1 on the side of its azimuth.
        let azimuth = wrist.y.atan2(wrist.x);
        assert!((azimuth - q[0]).abs() < 1e-12, "{azimuth} {}", q[0]);
        assert!(arm.arm_angle(&q).abs() < 1e-12);
    }
    // With θ1 the azimuth plus π (the wrist behind the base axis) it is not the reference.
    let q = [0.4, -0.2, 0.0, 1.5, 0.3, 0.2, 0.1];
    let flange = arm.forward(&q);
    let wrist = flange.translation - arm.wrist_flange * flange.matrix3.z_axis;
    assert!(((wrist.y.atan2(wrist.x) - q[0]).abs() - PI).abs() < 1e-12);
    assert!((arm.arm_angle(&q).abs() - PI).abs() < 1e-12);
}

/// The zero pose is straight up, the flange frame the base frame moved by the four lengths.
#[test]
fn zero_pose_is_straight_up() {
    let arm = Srs::kuka_iiwa14();
    let pose = arm.forward(&[0.0; 7]);
    assert!(pose.matrix3.abs_diff_eq(DMat3::IDENTITY, 1e-15));
    assert!(pose.translation.abs_diff_eq(DVec3::new(0.0, 0.0, 0.36 + 0.42 + 0.4 + 0.126), 1e-15));
}

/// Joints anywhere inside the limits (singular or not).
fn any_joints(arm: Srs) -> impl Strategy<Value = [f64; 7]> {
    let l = arm.limits;
    (l[0].0..l[0].1, l[1].0..l[1].1, l[2].0..l[2].1, l[3].0..l[3].1, l[4].0..l[4].1, l[5].0..l[5].1, l[6].0..l[6].1)
        .prop_map(|(a, b, c, d, e, f, g)| [a, b, c, d, e, f, g])
}

/// The scan's verdict at `samples` arm angles `−π + (i + ½)·step` against `contains`: they may
/// differ only within a step of an interval's end.
fn agrees_with_scan(arm: &Srs, pose: DAffine3, config: Configuration, samples: usize) -> Result<(), String> {
    let angles = arm.feasible_arm_angles(pose, config).map_err(|e| e.to_string())?;
    let step = 2.0 * PI / samples as f64;
    let near_end =
        |psi: f64| angles.intervals().iter().any(|&(lo, hi)| (psi - lo).abs() < step || (psi - hi).abs() < step);
    let mut feasible = 0;
    for i in 0..samples {
        let psi = -PI + (i as f64 + 0.5) * step;
        let solved = arm.solve(pose, psi, config);
        if let Ok(q) = solved {
            feasible += 1;
            assert_closes(arm, &q, &pose, 1e-11);
        }
        if solved.is_ok() != angles.contains(psi) && !near_end(psi) {
            return Err(format!("ψ = {psi}: scan {:?}, intervals {:?}", solved, angles));
        }
    }
    // Every interval longer than two steps holds scan points.
    for &(lo, hi) in angles.intervals() {
        if hi - lo > 2.0 * step && feasible == 0 {
            return Err(format!("interval ({lo}, {hi}) but no feasible sample"));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// `feasible_arm_angles` agrees with a dense scan of 20 000 arm angles (ends within the
    /// scan's step), for the iiwa's limits and every configuration.
    #[test]
    fn feasible_arm_angles_match_a_dense_scan(q in any_joints(Srs::kuka_iiwa7())) {
        let arm = Srs::kuka_iiwa7();
        let pose = arm.forward(&q);
        for config in Configuration::ALL {
            prop_assert!(agrees_with_scan(&arm, pose, config, 20_000).is_ok(), "{:?}", agrees_with_scan(&arm, pose, config, 20_000));
        }
        let own = arm.feasible_arm_angles(pose, arm.configuration(&q)).unwrap();
        prop_assert!(own.contains(arm.arm_angle(&q)));
    }

    /// The same for narrow, asymmetric limits (many intervals) and limits reaching ±π (the
    /// `atan2` branch cut inside the range).
    #[test]
    fn feasible_arm_angles_match_a_scan_for_other_limits(
        centres in proptest::array::uniform7(-2.0..2.0f64),
        widths in proptest::array::uniform7(0.3..3.0f64),
        wide in proptest::bool::ANY,
    ) {
        let mut limits = [(0.0, 0.0); 7];
        for i in 0..7 {
            limits[i] = if wide && i % 2 == 0 { (-PI, PI) } else { (centres[i] - widths[i], centres[i] + widths[i]) };
        }
        let arm = Srs::kuka_iiwa7().with_limits(limits).unwrap();
        // A pose the arm reaches within its limits.
        let q: [f64; 7] = core::array::from_fn(|i| 0.5 * (limits[i].0 + limits[i].1));
        let pose = arm.forward(&q);
        for config in Configuration::ALL {
            prop_assert!(agrees_with_scan(&arm, pose, config, 20_000).is_ok(), "{:?}", agrees_with_scan(&arm, pose, config, 20_000));
        }
        prop_assert!(arm.feasible_arm_angles(pose, arm.configuration(&q)).unwrap().contains(arm.arm_angle(&q)));
    }

}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// `solve_nearest` returns the nearest solution: no scanned solution of any configuration is
    /// nearer `previous` (2 000 arm angles each), and its own solution is inside the limits
    /// and closes the pose.
    #[test]
    fn solve_nearest_is_nearest(q in any_joints(Srs::kuka_iiwa7()), previous in any_joints(Srs::kuka_iiwa7())) {
        let arm = Srs::kuka_iiwa7();
        let pose = arm.forward(&q);
        let nearest = arm.solve_nearest(pose, &previous).unwrap();
        assert_closes(&arm, &nearest, &pose, 1e-11);
        prop_assert!(inside(&arm, &nearest));
        let distance = |x: &[f64; 7]| x.iter().zip(&previous).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
        let found = distance(&nearest);
        for config in Configuration::ALL {
            for i in 0..2000 {
                let psi = -PI + (i as f64 + 0.5) * (2.0 * PI / 2000.0);
                if let Ok(x) = arm.solve(pose, psi, config) {
                    prop_assert!(found <= distance(&x) + 1e-9, "{found} > {} at {config:?} ψ = {psi}", distance(&x));
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    /// From its own joints, a pose gives them back.
    #[test]
    fn solve_nearest_from_own_joints(q in regular_joints()) {
        let arm = Srs::kuka_iiwa7();
        let solved = arm.solve_nearest(arm.forward(&q), &q).unwrap();
        for (a, b) in solved.iter().zip(&q) {
            prop_assert!((a - b).abs() < 1e-6, "{solved:?} vs {q:?}");
        }
    }

    /// Arbitrary numbers in the pose never give NaN: a solution that closes, or an error.
    #[test]
    fn never_nan(
        m in proptest::array::uniform12(proptest::num::f64::ANY),
        psi in proptest::num::f64::ANY,
        previous in proptest::array::uniform7(proptest::num::f64::ANY),
    ) {
        let arm = Srs::kuka_iiwa7();
        let pose = DAffine3::from_cols_array(&m);
        let finite = |r: &Result<[f64; 7], SrsError>| r.map_or(true, |q| q.iter().all(|x| x.is_finite()));
        prop_assert!(finite(&arm.solve(pose, psi, Configuration::new(true, false, true))));
        prop_assert!(finite(&arm.solve_nearest(pose, &previous)));
        prop_assert!(arm.solve_all(pose, psi).iter().all(finite));
        if let Ok(angles) = arm.feasible_arm_angles(pose, Configuration::new(true, true, true)) {
            prop_assert!(angles.intervals().iter().all(|(a, b)| a.is_finite() && b.is_finite()));
        }
        prop_assert!(arm.arm_angle(&previous).is_finite());
    }
}

/// A smooth trajectory of poses, solved from step to step, gives joints that move by little
/// more than the path's own joints do, and every step closes.
#[test]
fn trajectory_is_continuous() {
    let arm = Srs::kuka_iiwa7();
    let path = |t: f64| -> [f64; 7] {
        [
            0.8 * t.sin(),
            0.6 + 0.4 * (1.3 * t).cos(),
            0.5 * (0.7 * t).sin(),
            1.2 + 0.5 * t.sin(),
            0.3 * t.cos(),
            0.8 * (0.9 * t).sin() - 0.1,
            0.4 * t,
        ]
    };
    let steps = 400;
    let poses: Vec<DAffine3> = (0..=steps).map(|i| arm.forward(&path(6.0 * i as f64 / steps as f64))).collect();
    let mut out = vec![[0.0; 7]; poses.len()];
    arm.solve_many(&poses, &path(0.0), &mut out).unwrap();
    for (i, q) in out.iter().enumerate() {
        assert_closes(&arm, q, &poses[i], 1e-11);
        if i > 0 {
            let jump = q.iter().zip(&out[i - 1]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(jump < 0.1, "step {i}: jump {jump}");
        }
    }
}

/// The wrist centre on the base axis (θ1 free): every arm angle solves and closes, the arm
/// angle is finite, and `solve_nearest` from the joints returns them.
#[test]
fn wrist_on_the_base_axis() {
    let arm = Srs::kuka_iiwa7();
    // θ3 = 0 and θ4 = 2 θ2 with d_se = d_ew bring the wrist back onto the axis.
    let q = [0.7, 0.5, 0.0, 1.0, 0.3, 0.4, 0.2];
    let pose = arm.forward(&q);
    let wrist = pose.translation - arm.wrist_flange * pose.matrix3.z_axis;
    assert!(wrist.x.hypot(wrist.y) < 1e-15);
    let psi = arm.arm_angle(&q);
    assert!(psi.is_finite());
    let solved = arm.solve(pose, psi, arm.configuration(&q)).unwrap();
    assert_closes(&arm, &solved, &pose, 1e-12);
    for k in 0..16 {
        for result in arm.solve_all(pose, -PI + k as f64 * 0.4).into_iter().flatten() {
            assert_closes(&arm, &result, &pose, 1e-12);
        }
    }
    let nearest = arm.solve_nearest(pose, &q).unwrap();
    assert!(nearest.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6), "{nearest:?}");
    // The arm angle there: the reference plane is the base's xz-plane, so ψ is θ1's turn.
    assert!((psi - 0.7).abs() < 1e-12, "{psi}");
}

/// θ2 = 0 (joints 1 and 3 on one axis): `solve` splits their common turn evenly;
/// `solve_nearest` takes the split from `previous`.
#[test]
fn shoulder_singularity() {
    let arm = Srs::kuka_iiwa7();
    let q = [0.3, 0.0, 0.5, 1.0, 0.2, 0.6, 0.1];
    let pose = arm.forward(&q);
    let solved = arm.solve(pose, arm.arm_angle(&q), arm.configuration(&q)).unwrap();
    assert_closes(&arm, &solved, &pose, 1e-12);
    assert!(
        (solved[0] - 0.4).abs() < 1e-12 && (solved[2] - 0.4).abs() < 1e-12 && solved[1].abs() < 1e-12,
        "{solved:?}"
    );
    for (a, b) in solved[3..].iter().zip(&q[3..]) {
        assert!((a - b).abs() < 1e-12);
    }
    for previous in [q, [0.1, 0.0, 0.7, 1.0, 0.2, 0.6, 0.1], [-0.9, 0.0, 1.7, 1.0, 0.2, 0.6, 0.1]] {
        let nearest = arm.solve_nearest(pose, &previous).unwrap();
        assert_closes(&arm, &nearest, &pose, 1e-12);
        assert!(nearest.iter().zip(&previous).all(|(a, b)| (a - b).abs() < 1e-6), "{nearest:?}");
    }
}

/// θ6 = 0 (joints 5 and 7 on one axis), as θ2 = 0.
#[test]
fn wrist_singularity() {
    let arm = Srs::kuka_iiwa7();
    let q = [0.3, 0.7, 0.5, 1.0, 0.2, 0.0, 0.6];
    let pose = arm.forward(&q);
    let solved = arm.solve(pose, arm.arm_angle(&q), arm.configuration(&q)).unwrap();
    assert_closes(&arm, &solved, &pose, 1e-12);
    assert!(
        (solved[4] - 0.4).abs() < 1e-12 && (solved[6] - 0.4).abs() < 1e-12 && solved[5].abs() < 1e-12,
        "{solved:?}"
    );
    for (a, b) in solved[..4].iter().zip(&q[..4]) {
        assert!((a - b).abs() < 1e-10);
    }
    for previous in [q, [0.3, 0.7, 0.5, 1.0, -0.5, 0.0, 1.3]] {
        let nearest = arm.solve_nearest(pose, &previous).unwrap();
        assert_closes(&arm, &nearest, &pose, 1e-12);
        assert!(nearest.iter().zip(&previous).all(|(a, b)| (a - b).abs() < 1e-6), "{nearest:?}");
    }
}

/// θ4 = 0 (the arm straight): every arm angle solves and closes, the arm angle is continuous
/// through it, `solve_nearest` returns the joints.
#[test]
fn straight_arm() {
    let arm = Srs::kuka_iiwa7();
    let q = [0.3, 0.5, 0.2, 0.0, 0.4, 0.6, 0.1];
    let pose = arm.forward(&q);
    let psi = arm.arm_angle(&q);
    for bent in [1e-9, -1e-9, 1e-6, -1e-6] {
        let mut b = q;
        b[3] = bent;
        assert!((arm.arm_angle(&b) - psi).abs() < 1e-5, "{} vs {psi}", arm.arm_angle(&b));
    }
    let solved = arm.solve(pose, psi, arm.configuration(&q)).unwrap();
    assert_closes(&arm, &solved, &pose, 1e-12);
    assert!(solved.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-7), "{solved:?}");
    for k in 0..16 {
        for result in arm.solve_all(pose, -PI + k as f64 * 0.4).into_iter().flatten() {
            assert_closes(&arm, &result, &pose, 1e-12);
        }
    }
    let nearest = arm.solve_nearest(pose, &q).unwrap();
    assert!(nearest.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6), "{nearest:?}");
}

/// Every bad input has its error variant.
#[test]
fn bad_inputs_have_typed_errors() {
    let arm = Srs::kuka_iiwa7();
    let c = Configuration::new(true, true, true);
    let pose = arm.forward(&[0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2]);

    let mut nan = pose;
    nan.translation.x = f64::NAN;
    assert_eq!(arm.solve(nan, 0.0, c), Err(SrsError::NonFinite));
    assert_eq!(arm.solve(pose, f64::INFINITY, c), Err(SrsError::NonFinite));
    assert_eq!(arm.solve_nearest(pose, &[f64::NAN; 7]), Err(SrsError::NonFinite));
    assert_eq!(arm.feasible_arm_angles(nan, c).unwrap_err(), SrsError::NonFinite);

    let mut skew = pose;
    skew.matrix3.x_axis *= 1.001;
    let Err(SrsError::NotOrthonormal { deviation }) = arm.solve(skew, 0.0, c) else { panic!() };
    assert!((deviation - 0.002001).abs() < 1e-6, "{deviation}");
    let mut mirror = pose;
    mirror.matrix3.x_axis = -mirror.matrix3.x_axis;
    assert!(
        matches!(arm.solve_nearest(mirror, &[0.0; 7]), Err(SrsError::NotOrthonormal { deviation }) if (deviation - 2.0).abs() < 1e-9)
    );
    let bad_tool = arm.with_tool(DAffine3::from_scale(DVec3::splat(2.0)));
    assert!(matches!(bad_tool.solve(pose, 0.0, c), Err(SrsError::NotOrthonormal { .. })));

    let far = DAffine3::from_translation(DVec3::new(1.0, 0.0, 0.34 + 0.126));
    let Err(SrsError::Unreachable { distance, min, max }) = arm.solve(far, 0.0, c) else { panic!() };
    assert!((distance - 1.0).abs() < 1e-12 && min == 0.0 && (max - 0.8).abs() < 1e-15);
    let short = Srs::new(0.34, 0.4, 0.3, 0.126);
    let near = DAffine3::from_translation(DVec3::new(0.0, 0.05, 0.34 + 0.126));
    let Err(SrsError::Unreachable { distance, min, max }) = short.solve(near, 0.0, c) else { panic!() };
    assert!((distance - 0.05).abs() < 1e-12 && (min - 0.1).abs() < 1e-12 && (max - 0.7).abs() < 1e-12);

    // θ4 needs 1.2 rad but the elbow may bend 0.5 at most: nothing is feasible.
    let mut limits = arm.limits;
    limits[3] = (-0.5, 0.5);
    let stiff = arm.with_limits(limits).unwrap();
    assert_eq!(stiff.solve_nearest(pose, &[0.0; 7]), Err(SrsError::NoFeasibleArmAngle));
    assert!(stiff.feasible_arm_angles(pose, c).unwrap().is_empty());
    let Err(SrsError::OutsideLimits { joint: 4, angle }) = stiff.solve(pose, 0.0, c) else { panic!() };
    assert!((angle.abs() - 1.2).abs() < 1e-10);

    assert_eq!(arm.with_limits([(1.0, -1.0); 7]).unwrap_err(), SrsError::InvalidLimits { joint: 1 });
    let mut nan_limits = arm.limits;
    nan_limits[5].1 = f64::NAN;
    assert_eq!(arm.with_limits(nan_limits).unwrap_err(), SrsError::InvalidLimits { joint: 6 });
    let mut by_field = arm;
    by_field.limits[6] = (0.0, f64::INFINITY);
    assert_eq!(by_field.solve(pose, 0.0, c), Err(SrsError::InvalidLimits { joint: 7 }));

    for (bad, segment, length) in [
        (Srs::new(0.0, 0.4, 0.4, 0.1), "base_shoulder", 0.0),
        (Srs::new(0.3, -0.4, 0.4, 0.1), "shoulder_elbow", -0.4),
        (Srs::new(0.3, 0.4, f64::INFINITY, 0.1), "elbow_wrist", f64::INFINITY),
        (Srs::new(0.3, 0.4, 0.4, -1e-3), "wrist_flange", -1e-3),
    ] {
        let expected = SrsError::InvalidLength { segment, length };
        assert_eq!(bad.solve(pose, 0.0, c), Err(expected));
        assert_eq!(bad.solve_all(pose, 0.0), [Err(expected); 8]);
        assert_eq!(bad.feasible_arm_angles(pose, c).unwrap_err(), expected);
        assert_eq!(bad.solve_nearest(pose, &[0.0; 7]), Err(expected));
    }
    let mut nan_length = arm;
    nan_length.elbow_wrist = f64::NAN;
    assert!(
        matches!(nan_length.solve(pose, 0.0, c), Err(SrsError::InvalidLength { segment: "elbow_wrist", length }) if length.is_nan())
    );

    let mut out = [[0.0; 7]; 3];
    let poses = [pose, nan, pose];
    assert_eq!(
        arm.solve_many(&poses, &[0.0; 7], &mut out),
        Err(ik::SrsBatchError::At { index: 1, error: SrsError::NonFinite })
    );
    assert_closes(&arm, &out[0], &pose, 1e-12);
}

/// With a tool, `forward` is the tool's pose and every solve takes one.
#[test]
fn tool_pose_is_solved() {
    let tool = DAffine3::from_rotation_translation(DQuat::from_rotation_y(0.3), DVec3::new(0.02, 0.0, 0.15));
    let arm = Srs::kuka_iiwa7().with_tool(tool);
    let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    let pose = arm.forward(&q);
    let (position, rotation) = pose_error(&pose, &(Srs::kuka_iiwa7().forward(&q) * tool));
    assert!(position < 1e-15 && rotation < 1e-15);
    let solved = arm.solve(pose, arm.arm_angle(&q), arm.configuration(&q)).unwrap();
    assert!(solved.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-10));
    let nearest = arm.solve_nearest(pose, &q).unwrap();
    assert!(nearest.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6));
    assert!(arm.feasible_arm_angles(pose, arm.configuration(&q)).unwrap().contains(arm.arm_angle(&q)));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    /// The elbow circle's point in `cga!` (`Srs::elbow`) is the elbow of the solve at every arm
    /// angle, by forward kinematics of the arm cut after the upper arm.
    #[test]
    fn cga_elbow_is_the_solved_elbow(q in regular_joints(), psi in -PI..PI) {
        let arm = Srs::new(0.34, 0.4, 0.4, 0.126);
        let pose = arm.forward(&q);
        let upper = Srs { elbow_wrist: 0.0, wrist_flange: 0.0, ..arm };
        for config in [Configuration::new(true, true, false), Configuration::new(false, false, true)] {
            let solved = arm.solve(pose, psi, config).unwrap();
            let elbow = arm.elbow(pose, psi, config).unwrap();
            prop_assert!(elbow.distance(upper.forward(&solved).translation) < 1e-12);
        }
    }
}

/// The same on the base axis, where the reference plane is the xz-plane.
#[test]
fn cga_elbow_on_the_base_axis() {
    let arm = Srs::new(0.34, 0.4, 0.4, 0.126);
    let q = [0.7, 0.5, 0.0, 1.0, 0.3, 0.4, 0.2];
    let pose = arm.forward(&q);
    let upper = Srs { elbow_wrist: 0.0, wrist_flange: 0.0, ..arm };
    for psi in [-2.0, 0.0, 0.7, 3.0] {
        let config = arm.configuration(&q);
        let solved = arm.solve(pose, psi, config).unwrap();
        assert!(arm.elbow(pose, psi, config).unwrap().distance(upper.forward(&solved).translation) < 1e-12);
    }
}

//! `TwoBoneIk` on skeleton chains with arbitrary bind poses: the corrections, applied as ozz's
//! are (on the right of each joint's local rotation), put the end joint on the target and the
//! mid joint towards the pole; twist, weight and soften do what ozz documents; degenerate
//! inputs give finite corrections, invalid ones typed errors.

use glam::{DMat4, DQuat, DVec3, Mat4, Quat, Vec3};
use ik::{DTwoBoneIk, IkError, TwoBoneCorrection, TwoBoneIk};
use proptest::prelude::*;

/// A three-joint chain: the start joint's model transform (its parent is the model), and the
/// mid and end joints' local transforms. Bones point along each joint's local +Y and the mid
/// joint hinges about its local +Z.
#[derive(Clone, Copy, Debug)]
struct Chain {
    start_rotation: Quat,
    start_position: Vec3,
    l1: f32,
    /// The mid joint's local rotation in the bind pose: a bend about its hinge.
    mid_rotation: Quat,
    l2: f32,
}

impl Chain {
    fn new(start_rotation: Quat, start_position: Vec3, l1: f32, bend: f32, l2: f32) -> Chain {
        Chain { start_rotation, start_position, l1, mid_rotation: Quat::from_rotation_z(bend), l2 }
    }

    /// The model matrices of the three joints after the corrections (identity: the bind pose).
    fn model(&self, start_correction: Quat, mid_correction: Quat) -> (Mat4, Mat4, Mat4) {
        let start = Mat4::from_rotation_translation(self.start_rotation * start_correction, self.start_position);
        let mid = start * Mat4::from_rotation_translation(self.mid_rotation * mid_correction, Vec3::Y * self.l1);
        let end = mid * Mat4::from_translation(Vec3::Y * self.l2);
        (start, mid, end)
    }

    fn job(&self, target: Vec3, pole: Vec3) -> TwoBoneIk {
        let (start, mid, end) = self.model(Quat::IDENTITY, Quat::IDENTITY);
        // The bind pose bends by a positive turn about +Z, which closes the angle between the
        // bones (+Y of each joint): the opening axis is −Z (`opening` checks it).
        TwoBoneIk { start, mid, end, target, pole, mid_axis: -Vec3::Z, twist: 0.0, soften: 1.0, weight: 1.0 }
    }

    /// The joints' positions after the corrections.
    fn positions(&self, out: &TwoBoneCorrection) -> (Vec3, Vec3, Vec3) {
        let (start, mid, end) = self.model(out.start, out.mid);
        (start.w_axis.truncate(), mid.w_axis.truncate(), end.w_axis.truncate())
    }

    /// The angle between the bones at the mid joint, signed about its hinge axis (−Z local).
    fn opening(&self, start_correction: Quat, mid_correction: Quat) -> f32 {
        let (start, mid, end) = self.model(start_correction, mid_correction);
        let (s, m, e) = (start.w_axis.truncate(), mid.w_axis.truncate(), end.w_axis.truncate());
        let hinge = mid.transform_vector3(-Vec3::Z).normalize();
        let (a, b) = (s - m, e - m);
        hinge.dot(a.cross(b)).atan2(a.dot(b))
    }

    fn reach(&self) -> (f32, f32) {
        ((self.l1 - self.l2).abs(), self.l1 + self.l2)
    }
}

fn unit_quaternion() -> impl Strategy<Value = Quat> {
    (prop::array::uniform3(-1.0..1.0f32), -3.1..3.1f32).prop_filter_map("an axis", |(axis, angle)| {
        let axis = Vec3::from(axis);
        (axis.length() > 0.1).then(|| Quat::from_axis_angle(axis.normalize(), angle))
    })
}

fn chain() -> impl Strategy<Value = Chain> {
    (unit_quaternion(), prop::array::uniform3(-3.0..3.0f32), 0.3..2.0f32, 0.2..2.9f32, 0.3..2.0f32)
        .prop_map(|(rotation, position, l1, bend, l2)| Chain::new(rotation, Vec3::from(position), l1, bend, l2))
}

/// A chain and a reachable target (a direction and a fraction of the reachable shell), and a
/// pole not along the target.
fn case() -> impl Strategy<Value = (Chain, Vec3, Vec3)> {
    (chain(), prop::array::uniform3(-1.0..1.0f32), 0.02..0.98f32, prop::array::uniform3(-1.0..1.0f32)).prop_filter_map(
        "a direction and a pole across it",
        |(chain, direction, fraction, pole)| {
            let (direction, pole) = (Vec3::from(direction), Vec3::from(pole));
            let n = direction.try_normalize()?;
            (pole.reject_from_normalized(n).length() > 0.2).then_some(())?;
            let (min, max) = chain.reach();
            let target = chain.start_position + n * (min + fraction * (max - min));
            Some((chain, target, pole))
        },
    )
}

fn is_canonical(q: Quat) -> bool {
    q.is_normalized() && q.w >= 0.0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn the_end_reaches_the_target_and_the_mid_joint_points_at_the_pole((chain, target, pole) in case()) {
        let out = chain.job(target, pole).solve().unwrap();
        let (start, mid, end) = chain.positions(&out);
        let scale = chain.l1 + chain.l2;
        prop_assert!(end.distance(target) <= 2e-5 * scale, "{end} vs {target}: {out:?}");
        prop_assert!(out.reached && is_canonical(out.start) && is_canonical(out.mid));
        // The mid correction is a turn about the hinge, and the chain bends the way the hinge
        // axis declares valid: a positive turn about it opens the angle, so the opening angle
        // measured about it is in [0, π] (in the bind pose too: the fixture's axis is right).
        prop_assert!(out.mid.xyz().cross(Vec3::Z).length() <= 1e-5, "{:?}", out.mid);
        prop_assert!(chain.opening(Quat::IDENTITY, Quat::IDENTITY) > 0.0);
        prop_assert!(chain.opening(out.start, out.mid) >= -1e-4, "bent backwards: {}", chain.opening(out.start, out.mid));
        // The mid joint lies in the half-plane of the target line and the pole.
        let n = (target - start).normalize();
        let towards = pole.reject_from_normalized(n).normalize();
        let elbow = mid - start;
        prop_assert!(elbow.dot(n.cross(towards)).abs() <= 2e-4 * scale, "out of the pole's plane: {elbow}");
        let offset = elbow.reject_from_normalized(n).length();
        prop_assert!(elbow.dot(towards) >= -2e-4 * scale || offset < 1e-3 * scale, "away from the pole: {elbow}");
    }

    #[test]
    fn twist_turns_the_chain_about_the_target_line((chain, target, pole) in case(), twist in -3.0..3.0f32) {
        let job = chain.job(target, pole);
        let (_, plain_mid, _) = chain.positions(&job.solve().unwrap());
        let twisted = TwoBoneIk { twist, ..job }.solve().unwrap();
        let (start, mid, end) = chain.positions(&twisted);
        let scale = chain.l1 + chain.l2;
        prop_assert!(end.distance(target) <= 2e-5 * scale);
        let n = (target - start).normalize();
        let expected = start + Quat::from_axis_angle(n, twist) * (plain_mid - start);
        prop_assert!(mid.distance(expected) <= 1e-4 * scale, "{mid} vs {expected}");
    }

    #[test]
    fn weight_blends_from_no_correction((chain, target, pole) in case(), weight in 0.0..1.0f32) {
        let job = chain.job(target, pole);
        let full = job.solve().unwrap();
        let blended = TwoBoneIk { weight, ..job }.solve().unwrap();
        prop_assert!(!blended.reached);
        let expected = |q: Quat| {
            let q = Quat::IDENTITY.lerp(q, weight).normalize();
            if q.w < 0.0 { -q } else { q }
        };
        prop_assert!(blended.start.abs_diff_eq(expected(full.start), 1e-5) && blended.mid.abs_diff_eq(expected(full.mid), 1e-5));
    }

    #[test]
    fn a_target_out_of_reach_is_pointed_at((chain, target, pole) in case(), beyond in 1.05..5.0f32) {
        let (start, max) = (chain.start_position, chain.l1 + chain.l2);
        let far = start + (target - start).normalize() * max * beyond;
        let out = chain.job(far, pole).solve().unwrap();
        let (_, _, end) = chain.positions(&out);
        prop_assert!(!out.reached);
        prop_assert!(end.distance(start + (far - start).normalize() * max) <= 1e-4 * max, "{end}");
    }

    #[test]
    fn soften_falls_behind_on_the_target_line((chain, target, pole) in case(), soften in 0.3..0.95f32) {
        let start = chain.start_position;
        let n = (target - start).normalize();
        let max = chain.l1 + chain.l2;
        let near_full = start + n * (0.99 * max);
        let out = TwoBoneIk { soften, ..chain.job(near_full, pole) }.solve().unwrap();
        let (_, _, end) = chain.positions(&out);
        let reached = (end - start).length();
        // Behind the target, on its line, and beyond the soften distance.
        prop_assert!(!out.reached && reached < 0.99 * max && reached > soften * max - 1e-4 * max);
        prop_assert!((end - start).reject_from_normalized(n).length() <= 1e-4 * max);
    }
}

fn bind_chain() -> Chain {
    Chain::new(Quat::from_rotation_y(0.7) * Quat::from_rotation_x(-0.4), Vec3::new(0.5, 1.0, -0.2), 1.2, 0.8, 1.0)
}

#[test]
fn degenerate_inputs_give_finite_corrections() {
    let chain = bind_chain();
    let start = chain.start_position;
    let along = Vec3::new(0.3, 0.8, 0.5).normalize();
    let (min, max) = chain.reach();
    for (what, target, pole) in [
        ("a pole along the target line", start + along * 1.5, along),
        ("a pole against the target line", start + along * 1.5, -along * 3.0),
        ("a zero pole", start + along * 1.5, Vec3::ZERO),
        ("a target at the start joint", start, Vec3::X),
        ("full extension", start + along * max, Vec3::X),
        ("full fold", start + along * min, Vec3::X),
        ("inside the fold distance", start + along * (0.5 * min), Vec3::X),
    ] {
        let out = chain.job(target, pole).solve().unwrap_or_else(|e| panic!("{what}: {e}"));
        assert!(is_canonical(out.start) && is_canonical(out.mid), "{what}: {out:?}");
        let (_, _, end) = chain.positions(&out);
        let clamped = (target - start).length().clamp(min, max);
        assert!(end.is_finite() && ((end - start).length() - clamped).abs() <= 1e-4 * max, "{what}: {end}");
        if (target - start).length() > 1e-3 {
            assert!((end - start).normalize().dot((target - start).normalize()) > 1.0 - 1e-5, "{what}: {end}");
        }
    }
}

/// Joint matrices with a scale, and mirroring ones (a negative determinant, as rigs built by
/// mirroring one side get): the corrections, applied to the matrices as ozz's are (on the right
/// of the joint's transform), still reach the target with the mid joint towards the pole, and
/// the mid correction still turns about `mid_axis` the way that opens the chain.
#[test]
fn scaled_and_mirroring_joints_are_solved() {
    let rotation = Quat::from_rotation_y(0.7) * Quat::from_rotation_x(-0.4);
    let (position, l1, bend, l2) = (Vec3::new(0.5, 1.0, -0.2), 1.2f32, 0.8, 1.0f32);
    for scale in [Vec3::splat(2.0), Vec3::new(-1.0, 1.0, 1.0), Vec3::new(1.5, -1.5, 1.5), Vec3::new(0.5, 0.5, -0.5)] {
        let model = |start_correction: Quat, mid_correction: Quat| {
            let start =
                Mat4::from_scale_rotation_translation(scale, rotation, position) * Mat4::from_quat(start_correction);
            let mid =
                start * Mat4::from_rotation_translation(Quat::from_rotation_z(bend) * mid_correction, Vec3::Y * l1);
            (start, mid, mid * Mat4::from_translation(Vec3::Y * l2))
        };
        let (start, mid, end) = model(Quat::IDENTITY, Quat::IDENTITY);
        let k = scale.x.abs();
        let (min, max) = (k * (l1 - l2).abs(), k * (l1 + l2));
        for (direction, pole) in
            [(Vec3::new(0.3, 0.8, 0.5), Vec3::X), (Vec3::new(-0.6, 0.1, 0.7), Vec3::new(0.2, -1.0, 0.4))]
        {
            let direction = direction.normalize();
            let target = position + direction * (min + 0.6 * (max - min));
            let job =
                TwoBoneIk { start, mid, end, target, pole, mid_axis: -Vec3::Z, twist: 0.0, soften: 1.0, weight: 1.0 };
            let out = job.solve().unwrap();
            let (_, moved_mid, moved_end) = model(out.start, out.mid);
            let (elbow, wrist) = (moved_mid.w_axis.truncate(), moved_end.w_axis.truncate());
            assert!(wrist.distance(target) <= 1e-5 * max, "{scale}: {wrist} vs {target}");
            let towards = pole.reject_from_normalized(direction);
            assert!((elbow - position).dot(towards) > 0.0, "{scale}: the elbow {elbow} away from the pole");
            assert!(out.mid.xyz().cross(Vec3::Z).length() <= 1e-5, "{scale}: {:?}", out.mid);
            // The solved opening angle (between the bones, in [0, π]) is the triangle's.
            let (a, b) = (position - elbow, wrist - elbow);
            let opening = a.angle_between(b);
            let law_of_cosines = ((a.length_squared() + b.length_squared() - target.distance_squared(position))
                / (2.0 * a.length() * b.length()))
            .acos();
            assert!((opening - law_of_cosines).abs() <= 1e-3, "{scale}: {opening} vs {law_of_cosines}");
            // A positive mid correction opens: the bind pose is folded more than the solution
            // exactly when the correction turns positively about −Z.
            let bind_opening =
                (position - mid.w_axis.truncate()).angle_between(end.w_axis.truncate() - mid.w_axis.truncate());
            let turn = out.mid.to_axis_angle();
            let signed = turn.0.dot(-Vec3::Z) * turn.1;
            assert!(
                ((bind_opening + signed) - opening).abs() <= 1e-3,
                "{scale}: {bind_opening} + {signed} vs {opening}"
            );
        }
    }
}

/// A hinge axis a little off the bones' normal (as rigs have): the mid joint bends about it,
/// which moves the end out of the kernel's plane, and the chain still points at the target,
/// missing only in distance, by about the square of the skew times the reach (the end would
/// miss by the skew times the reach without the final arc).
#[test]
fn a_skewed_hinge_still_points_at_the_target() {
    let rotation = Quat::from_rotation_y(0.7) * Quat::from_rotation_x(-0.4);
    let (position, l1, bend, l2) = (Vec3::new(0.5, 1.0, -0.2), 1.2f32, 0.8, 1.0f32);
    let model = |start_correction: Quat, mid_correction: Quat| {
        let start = Mat4::from_rotation_translation(rotation * start_correction, position);
        let mid = start * Mat4::from_rotation_translation(Quat::from_rotation_z(bend) * mid_correction, Vec3::Y * l1);
        (start, mid, mid * Mat4::from_translation(Vec3::Y * l2))
    };
    let (start, mid, end) = model(Quat::IDENTITY, Quat::IDENTITY);
    for skew in [0.02f32, 0.05, 0.1, 0.2] {
        for (axis, direction) in [(Vec3::X, Vec3::new(0.3, 0.8, 0.5)), (Vec3::Y, Vec3::new(-0.6, 0.1, 0.7))] {
            let mid_axis = Quat::from_axis_angle(axis, skew) * -Vec3::Z;
            let target = position + direction.normalize() * 1.5;
            let job =
                TwoBoneIk { start, mid, end, target, pole: Vec3::X, mid_axis, twist: 0.0, soften: 1.0, weight: 1.0 };
            let out = job.solve().unwrap();
            let (_, _, moved) = model(out.start, out.mid);
            let reached = moved.w_axis.truncate() - position;
            assert!(reached.normalize().dot(direction.normalize()) > 1.0 - 1e-6, "skew {skew}: {reached}");
            assert!(moved.w_axis.truncate().distance(target) <= skew * skew * (l1 + l2), "skew {skew}: {reached}");
            assert!(out.mid.xyz().normalize_or_zero().cross(mid_axis).length() <= 1e-4, "{:?}", out.mid);
        }
    }
}

#[test]
fn invalid_jobs_are_typed_errors() {
    let chain = bind_chain();
    let job = chain.job(Vec3::new(1.0, 1.0, 1.0), Vec3::X);
    assert_eq!(TwoBoneIk { mid_axis: Vec3::new(0.0, 0.0, 1.1), ..job }.solve(), Err(IkError::InvalidAxis));
    assert_eq!(TwoBoneIk { mid_axis: Vec3::ZERO, ..job }.solve(), Err(IkError::InvalidAxis));
    assert_eq!(TwoBoneIk { target: Vec3::NAN, ..job }.solve(), Err(IkError::NonFinite));
    assert_eq!(TwoBoneIk { twist: f32::INFINITY, ..job }.solve(), Err(IkError::NonFinite));
    for weight in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let bad = TwoBoneIk { weight, ..job };
        assert_eq!(bad.solve(), Err(IkError::NonFinite), "weight {weight}");
        assert_eq!(bad.as_f64().solve(), Err(IkError::NonFinite), "weight {weight}");
        let mut out = [TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; 20];
        let mut jobs = [job; 20];
        jobs[7] = bad;
        let error = TwoBoneIk::solve_many(&jobs, &mut out).unwrap_err();
        assert_eq!((error.index, error.error), (7, IkError::NonFinite), "weight {weight}");
        assert!(out.iter().all(|c| c.start.is_nan()), "nothing written");
    }
    assert_eq!(TwoBoneIk { mid: job.start, ..job }.solve(), Err(IkError::DegenerateBone));
    assert_eq!(TwoBoneIk { end: job.mid, ..job }.solve(), Err(IkError::DegenerateBone));
    assert_eq!(TwoBoneIk { start: Mat4::ZERO, ..job }.solve(), Err(IkError::DegenerateBone));
    // A start joint whose columns' squared lengths overflow or underflow (its determinant is
    // fine): the solve divides by their lengths. Once gave NaN in `solve_many` and a wrong
    // rotation in `solve`; now an error in both, at any weight.
    for scale in [3e38, -3e38, 1e-25] {
        let mut start = job.start;
        start.x_axis *= scale;
        for weight in [1.0, 0.0] {
            let bad = TwoBoneIk { start, weight, ..job };
            assert_eq!(bad.solve(), Err(IkError::DegenerateBone), "{scale} {weight}");
            let mut out = [TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }];
            assert_eq!(TwoBoneIk::solve_many(&[bad], &mut out).map_err(|e| e.error), Err(IkError::DegenerateBone));
        }
    }
    // Weight 0 is no correction, whatever the target.
    let none = TwoBoneIk { weight: 0.0, ..job }.solve().unwrap();
    assert_eq!((none.start, none.mid, none.reached), (Quat::IDENTITY, Quat::IDENTITY, false));
}

/// The angle between two rotations.
fn rotation_angle(a: Quat, b: Quat) -> f32 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

/// `solve_many`'s lanes agree with `solve` to rounding: the same rotations to 2e-5 rad (2e-3
/// where a rotation is as ill-conditioned as the kernel's near a straight or folded arm) and the
/// same `reached`.
fn assert_same_correction(single: &TwoBoneCorrection, many: &TwoBoneCorrection) {
    assert_eq!(single.reached, many.reached, "{single:?} vs {many:?}");
    for (a, b) in [(single.start, many.start), (single.mid, many.mid)] {
        assert!(b.is_normalized() && b.w >= 0.0, "{many:?}");
        assert!(rotation_angle(a, b) <= 2e-5, "{single:?} vs {many:?}: {}", rotation_angle(a, b));
    }
}

/// A chain the lanes solve and one they leave to `solve`: a job of every kind, by its number.
fn job_of_kind(chain: &Chain, target: Vec3, pole: Vec3, kind: u8) -> TwoBoneIk {
    let job = chain.job(target, pole);
    let (min, max) = chain.reach();
    let direction = (target - chain.start_position).normalize();
    match kind {
        // Twisted, softened, out of reach, folded: on the lanes.
        0 => TwoBoneIk { twist: 2.5 * (target.x - target.y).sin(), ..job },
        1 => TwoBoneIk { soften: 0.7, ..job },
        2 => TwoBoneIk { target: chain.start_position + direction * (2.0 * max), ..job },
        3 => TwoBoneIk { target: chain.start_position + direction * (0.5 * min), ..job },
        // Blended, on the lanes too (a weight beyond [0, 1] is clamped).
        4 => TwoBoneIk { weight: [0.5, 0.0, -0.3, 0.999, 1.7][(target.x.abs() * 1e3) as usize % 5], ..job },
        // Left to `solve`: a pole along the target line, a target at the start.
        5 => TwoBoneIk { pole: direction, ..job },
        6 => TwoBoneIk { target: chain.start_position, ..job },
        _ => job,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every chunk size (up to three chunks and a padded one), with jobs of every kind mixed in.
    #[test]
    fn solve_many_agrees_with_solve(
        cases in prop::collection::vec((case(), 0..12u8), 0..40),
        with_rare_jobs in any::<bool>(),
    ) {
        // Without the kinds the lanes leave to `solve`, most chunks are solved on the lanes.
        let kind = |kind: u8| if with_rare_jobs || !(5..=6).contains(&kind) { kind } else { 7 };
        let jobs: Vec<TwoBoneIk> =
            cases.iter().map(|&((chain, target, pole), k)| job_of_kind(&chain, target, pole, kind(k))).collect();
        let mut out = vec![TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
        TwoBoneIk::solve_many(&jobs, &mut out).unwrap();
        for (job, many) in jobs.iter().zip(&out) {
            assert_same_correction(&job.solve().unwrap(), many);
        }
        let doubles: Vec<DTwoBoneIk> = jobs.iter().map(TwoBoneIk::as_f64).collect();
        let mut out = vec![ik::DTwoBoneCorrection { start: DQuat::NAN, mid: DQuat::NAN, reached: false }; jobs.len()];
        DTwoBoneIk::solve_many(&doubles, &mut out).unwrap();
        for (job, many) in doubles.iter().zip(&out) {
            let single = job.solve().unwrap();
            prop_assert_eq!(single.reached, many.reached);
            for (a, b) in [(single.start, many.start), (single.mid, many.mid)] {
                let relative = a.conjugate() * b;
                let angle = 2.0 * relative.xyz().length().atan2(relative.w.abs());
                prop_assert!(b.is_normalized() && b.w >= 0.0 && angle <= 1e-10, "{:?} vs {:?}: {}", single, many, angle);
            }
        }
    }
}

#[test]
fn solve_many_is_solve_per_job_and_reports_the_first_bad_one() {
    let chain = bind_chain();
    let jobs: Vec<TwoBoneIk> =
        (0..20).map(|i| chain.job(Vec3::new(0.1 * i as f32, 1.0, 0.5), Vec3::new(1.0, 0.0, i as f32))).collect();
    let mut out = vec![TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
    TwoBoneIk::solve_many(&jobs, &mut out).unwrap();
    for (job, out) in jobs.iter().zip(&out) {
        assert_same_correction(&job.solve().unwrap(), out);
    }
    let mut bad = jobs.clone();
    bad[7].target = Vec3::NAN;
    bad[12].mid_axis = Vec3::ONE;
    let mut untouched = vec![TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }; jobs.len()];
    let error = TwoBoneIk::solve_many(&bad, &mut untouched).unwrap_err();
    assert_eq!((error.index, error.error), (7, IkError::NonFinite));
    assert!(untouched.iter().all(|c| c.start.is_nan()));
    // What only the solve itself used to find is found by the checks too, so a later job's
    // failure still writes nothing: a mid joint whose matrix turns the hinge axis into 0, bones
    // whose length overflows.
    let mut late = jobs.clone();
    late[15].mid.z_axis = glam::Vec4::ZERO;
    let error = TwoBoneIk::solve_many(&late, &mut untouched).unwrap_err();
    assert_eq!((error.index, error.error), (15, IkError::DegenerateBone));
    assert!(untouched.iter().all(|c| c.start.is_nan()));
    late[15] = jobs[15];
    late[18].end.w_axis = glam::Vec4::new(3e38, -3e38, 3e38, 1.0);
    late[18].mid.w_axis = glam::Vec4::new(-3e38, 3e38, -3e38, 1.0);
    let error = TwoBoneIk::solve_many(&late, &mut untouched).unwrap_err();
    assert_eq!((error.index, error.error), (18, IkError::DegenerateBone));
    assert!(untouched.iter().all(|c| c.start.is_nan()));
    // A bone too short beside the other, which the solve's arm rejects, in the second chunk.
    let mut short = jobs.clone();
    short[17].end.w_axis = short[17].mid.w_axis + glam::Vec4::new(1e-6, 0.0, 0.0, 0.0);
    assert_eq!(short[17].solve(), Err(IkError::DegenerateArm));
    let error = TwoBoneIk::solve_many(&short, &mut untouched).unwrap_err();
    assert_eq!((error.index, error.error), (17, IkError::DegenerateArm));
    assert!(untouched.iter().all(|c| c.start.is_nan()));
}

/// A job's 60 numbers, in the order of its fields (three matrices by columns, the vectors,
/// twist, soften, weight).
fn numbers(job: &TwoBoneIk) -> [f32; 60] {
    let mut out = [0.0; 60];
    let (t, p, a) = (job.target, job.pole, job.mid_axis);
    let tail = [t.x, t.y, t.z, p.x, p.y, p.z, a.x, a.y, a.z, job.twist, job.soften, job.weight];
    out[..16].copy_from_slice(&job.start.to_cols_array());
    out[16..32].copy_from_slice(&job.mid.to_cols_array());
    out[32..48].copy_from_slice(&job.end.to_cols_array());
    out[48..].copy_from_slice(&tail);
    out
}

/// The job with the numbers `numbers` gave.
fn from_numbers(n: &[f32; 60]) -> TwoBoneIk {
    let matrix = |k: usize| Mat4::from_cols_slice(&n[k..k + 16]);
    let vector = |k: usize| Vec3::new(n[k], n[k + 1], n[k + 2]);
    TwoBoneIk {
        start: matrix(0),
        mid: matrix(16),
        end: matrix(32),
        target: vector(48),
        pole: vector(51),
        mid_axis: vector(54),
        twist: n[57],
        soften: n[58],
        weight: n[59],
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    /// `solve` tests a job with a quick check of its own first (finite numbers, squared sizes
    /// well inside the ranges), `solve_many` with the lanes' quick check; both leave what they
    /// are not sure of to the same exact checks. With numbers of a valid job replaced by
    /// extreme ones, both give the same error, or both solve it (finite, unit corrections).
    #[test]
    fn solve_and_solve_many_check_alike(
        (chain, target, pole) in case(),
        changes in prop::collection::vec((0..60usize, prop::sample::select(vec![
            f32::NAN, f32::INFINITY, -f32::INFINITY, 0.0, -0.0, 1e-45, f32::MIN_POSITIVE, 1e-30, 1e-20,
            1e-7, 1.0005, 0.9995, 1.002, 1e15, 1e19, 1e20, 1e30, 3e38, f32::MAX,
        ]), any::<bool>()), 1..4),
    ) {
        let mut n = numbers(&chain.job(target, pole));
        for (k, value, negative) in changes {
            n[k] = if negative { -value } else { value };
        }
        let job = from_numbers(&n);
        let mut many = [TwoBoneCorrection { start: Quat::NAN, mid: Quat::NAN, reached: false }];
        match (job.solve(), TwoBoneIk::solve_many(&[job], &mut many)) {
            (Ok(single), Ok(())) => {
                for q in [single.start, single.mid, many[0].start, many[0].mid] {
                    prop_assert!(q.is_finite() && is_canonical(q), "{:?}: {:?}, {:?}", job, single, many[0]);
                }
            }
            (Err(single), Err(batch)) => prop_assert_eq!((single, batch.index), (batch.error, 0)),
            (single, batch) => prop_assert!(false, "{:?}: solve {:?}, solve_many {:?}", job, single, batch),
        }
        // The f64 twin (the same code), on the same numbers.
        let job = job.as_f64();
        let mut many = [ik::DTwoBoneCorrection { start: DQuat::NAN, mid: DQuat::NAN, reached: false }];
        match (job.solve(), DTwoBoneIk::solve_many(&[job], &mut many)) {
            (Ok(single), Ok(())) => {
                for q in [single.start, single.mid, many[0].start, many[0].mid] {
                    prop_assert!(q.is_finite() && q.is_normalized() && q.w >= 0.0, "{:?}: {:?}, {:?}", job, single, many[0]);
                }
            }
            (Err(single), Err(batch)) => prop_assert_eq!((single, batch.index), (batch.error, 0)),
            (single, batch) => prop_assert!(false, "{:?}: solve {:?}, solve_many {:?}", job, single, batch),
        }
    }
}

#[test]
fn the_f64_twin_reaches_to_f64_precision() {
    let (l1, l2, bend) = (1.2, 1.0, 0.8);
    let rotation = DQuat::from_rotation_y(0.7) * DQuat::from_rotation_x(-0.4);
    let position = DVec3::new(0.5, 1.0, -0.2);
    let model = |correction_start: DQuat, correction_mid: DQuat| {
        let start = DMat4::from_rotation_translation(rotation * correction_start, position);
        let mid =
            start * DMat4::from_rotation_translation(DQuat::from_rotation_z(bend) * correction_mid, DVec3::Y * l1);
        let end = mid * DMat4::from_translation(DVec3::Y * l2);
        (start, mid, end)
    };
    let (start, mid, end) = model(DQuat::IDENTITY, DQuat::IDENTITY);
    for target in [DVec3::new(1.0, 1.5, 0.3), DVec3::new(-0.5, 0.2, 1.4), DVec3::new(0.6, 2.9, -0.1)] {
        let job = DTwoBoneIk {
            start,
            mid,
            end,
            target,
            pole: DVec3::X,
            mid_axis: -DVec3::Z,
            twist: 0.3,
            soften: 1.0,
            weight: 1.0,
        };
        let out = job.solve().unwrap();
        let (_, _, moved) = model(out.start, out.mid);
        assert!(moved.w_axis.truncate().distance(target) <= 1e-12, "{target}: {}", moved.w_axis);
    }
}

/// Limits in a frame whose +Z is `rest` (the upper arm's rest direction) and +X a hinge
/// perpendicular to it.
fn frame_along(rest: Vec3) -> Quat {
    Quat::from_rotation_arc(Vec3::Z, rest.normalize())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    /// Limits that allow every pose change nothing: the same corrections as `solve`.
    #[test]
    fn limits_that_allow_everything_change_nothing((chain, target, pole) in case(), rest in prop::array::uniform3(-1.0..1.0f32)) {
        let rest = Vec3::from(rest);
        prop_assume!(rest.length() > 0.1);
        let job = chain.job(target, pole);
        let free = ik::JointLimits { elbow: (0.0, std::f32::consts::PI), shoulder_cone: None, shoulder_twist: None };
        let limited = job.solve_limited(&free, frame_along(rest)).unwrap();
        let (_, _, end) = chain.positions(&limited);
        let scale = chain.l1 + chain.l2;
        prop_assert!(limited.reached && (end - target).length() <= 1e-4 * scale, "{end} vs {target}");
        // The swivel is the pole's in any frame: the mid joint lands where `solve` puts it.
        let plain = job.solve().unwrap();
        let ((_, mid, _), (_, mid_plain, _)) = (chain.positions(&limited), chain.positions(&plain));
        prop_assert!((mid - mid_plain).length() <= 1e-3 * scale, "{mid} vs {mid_plain}");
    }

    /// A cone and an elbow range hold on the corrected chain, read in the limits' frame; a
    /// reached target is reached.
    #[test]
    fn the_corrected_chain_keeps_its_limits(
        (chain, target, pole) in case(),
        rest in prop::array::uniform3(-1.0..1.0f32),
        cone_axis in prop::array::uniform3(-1.0..1.0f32),
        half_angle in 0.6..2.0f32,
        bends in (0.0..1.2f32, 1.3..3.1f32),
    ) {
        let (rest, cone_axis) = (Vec3::from(rest), Vec3::from(cone_axis));
        prop_assume!(rest.length() > 0.1 && cone_axis.length() > 0.1);
        let frame = frame_along(rest);
        let limits = ik::JointLimits {
            elbow: bends,
            shoulder_cone: Some(ik::Cone { axis: cone_axis, half_angle }),
            shoulder_twist: None,
        };
        let job = chain.job(target, pole);
        match job.solve_limited(&limits, frame) {
            Err(error) => prop_assert_eq!(error, IkError::OutsideLimits),
            Ok(out) => {
                let (start, mid, end) = chain.positions(&out);
                let upper = frame.inverse() * (mid - start);
                let angle = upper.angle_between(cone_axis);
                prop_assert!(angle <= half_angle + 2e-3, "upper arm {angle} from the cone's axis, half angle {half_angle}");
                let bend = std::f32::consts::PI - chain.opening(out.start, out.mid).abs();
                prop_assert!(bend >= bends.0 - 2e-3 && bend <= bends.1 + 2e-3, "bend {bend} outside {bends:?}");
                if out.reached {
                    prop_assert!((end - target).length() <= 1e-3 * (chain.l1 + chain.l2));
                }
            }
        }
    }
}

#[test]
fn invalid_limits_and_frames_are_typed_errors() {
    let chain = bind_chain();
    let job = chain.job(Vec3::new(0.5, 0.8, 0.2), Vec3::X);
    let free = ik::JointLimits { elbow: (0.0, 3.0), shoulder_cone: None, shoulder_twist: None };
    let backwards = ik::JointLimits { elbow: (2.0, 1.0), ..free };
    assert_eq!(job.solve_limited(&backwards, Quat::IDENTITY), Err(IkError::InvalidLimits));
    assert_eq!(job.solve_limited(&free, Quat::from_xyzw(0.0, 0.0, 0.0, 2.0)), Err(IkError::InvalidLimits));
    assert_eq!(job.solve_limited(&free, Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0)), Err(IkError::NonFinite));
    // The f64 twin takes the same arguments.
    let d = DTwoBoneIk {
        start: DMat4::IDENTITY,
        mid: DMat4::from_translation(DVec3::Y),
        end: DMat4::from_translation(2.0 * DVec3::Y),
        target: DVec3::new(1.0, 1.0, 0.0),
        pole: DVec3::X,
        mid_axis: DVec3::Z,
        twist: 0.0,
        soften: 1.0,
        weight: 1.0,
    };
    let limits = ik::DJointLimits { elbow: (0.0, 3.0), shoulder_cone: None, shoulder_twist: None };
    let out = d.solve_limited(&limits, DQuat::from_rotation_arc(DVec3::Z, DVec3::Y)).unwrap();
    assert!(out.reached);
}

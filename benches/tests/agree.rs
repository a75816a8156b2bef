//! Every benchmarked implementation solves the benchmark's inputs correctly — forward
//! kinematics closes — and agrees with `ik`, before anything is timed.

use benches::{conventional, dense_ga, glam_by_hand, inputs_f32, inputs_f64, L1, L2};
use glam::{DQuat, DVec3, Quat};
use ik::{Arm, ArmPose, DArm, DArmPose};

fn angle(a: DQuat, b: DQuat) -> f64 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

/// FK closes for the pose, and it is `ik`'s pose.
fn check_f64(name: &str, arm: &DArm, target: DVec3, swivel: f64, shoulder: DQuat, elbow: DQuat) {
    let pose = DArmPose { shoulder, elbow };
    let (_, wrist) = arm.forward(&pose);
    assert!(
        wrist.distance(target) < 1e-9 * (L1 + L2),
        "{name}: wrist error {:e} at {target:?}",
        wrist.distance(target)
    );
    let reference = arm.solve(target, swivel).unwrap();
    assert!(angle(shoulder, reference.shoulder) < 1e-7, "{name}: shoulder {shoulder:?} vs ik {:?}", reference.shoulder);
    assert!(angle(elbow, reference.elbow) < 1e-7, "{name}: elbow {elbow:?} vs ik {:?}", reference.elbow);
}

#[test]
fn every_implementation_solves_the_f64_inputs_like_ik() {
    let arm = DArm::new(L1, L2).unwrap();
    let basis = dense_ga::Basis::new();
    let (targets, swivels) = inputs_f64();
    for (&target, &swivel) in targets.iter().zip(&swivels) {
        let c = conventional::double::solve(L1, L2, target, swivel);
        check_f64("conventional", &arm, target, swivel, c.shoulder, c.elbow);
        let (s, e) = glam_by_hand::double::solve(L1, L2, target, swivel);
        check_f64("glam_by_hand", &arm, target, swivel, s, e);
        let (s, e) = dense_ga::solve(&basis, L1, L2, target.to_array(), swivel);
        check_f64("dense_ga", &arm, target, swivel, DQuat::from_array(s), DQuat::from_array(e));
    }
}

#[test]
fn every_implementation_solves_the_f32_inputs_like_ik() {
    let (l1, l2) = (L1 as f32, L2 as f32);
    let arm = Arm::new(l1, l2).unwrap();
    let basis = dense_ga::Basis::new();
    let (targets, swivels) = inputs_f32();
    let mut batch = vec![ArmPose { shoulder: Quat::IDENTITY, elbow: Quat::IDENTITY }; targets.len()];
    arm.solve_many(&targets, &swivels, &mut batch).unwrap();
    for ((&target, &swivel), batched) in targets.iter().zip(&swivels).zip(&batch) {
        let reference = arm.solve(target, swivel).unwrap();
        let c = conventional::single::solve(l1, l2, target, swivel);
        let (gs, ge) = glam_by_hand::single::solve(l1, l2, target, swivel);
        let (ds, de) = dense_ga::solve(&basis, l1, l2, target.to_array(), swivel);
        for (name, shoulder, elbow) in [
            ("conventional", c.shoulder, c.elbow),
            ("glam_by_hand", gs, ge),
            ("dense_ga", Quat::from_array(ds), Quat::from_array(de)),
            ("cga_batch", batched.shoulder, batched.elbow),
        ] {
            let (_, wrist) = arm.forward(&ArmPose { shoulder, elbow });
            assert!(wrist.distance(target) < 1e-5 * (l1 + l2), "{name}: {:e}", wrist.distance(target));
            assert!(angle(shoulder.as_dquat(), reference.shoulder.as_dquat()) < 1e-3, "{name} shoulder at {target:?}");
            assert!(angle(elbow.as_dquat(), reference.elbow.as_dquat()) < 1e-3, "{name} elbow at {target:?}");
        }
    }
}

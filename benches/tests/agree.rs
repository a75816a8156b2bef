//! Every benchmarked implementation solves the benchmark's inputs correctly — forward
//! kinematics closes — and agrees with `ik`, before anything is timed. They are walked through
//! the same list and the same whole-slice interface the timing code uses
//! ([`benches::peers`]), and every pose each one writes is checked, so an implementation that
//! is timed is checked, and one that skipped part of its output would fail here.

use benches::timing::Visitor;
use benches::{inputs_f32, inputs_f64, many_inputs_f32, peers, L1, L2};
use glam::{DQuat, DVec3, Quat, Vec3};
use ik::{Arm, ArmPose, DArm, DArmPose};

fn angle(a: DQuat, b: DQuat) -> f64 {
    let relative = a.conjugate() * b;
    2.0 * relative.xyz().length().atan2(relative.w.abs())
}

/// A visitor that checks each implementation's poses in one precision: FK closes to
/// `fk_bound · (L1 + L2)`, and the shoulder and elbow are `ik`'s within `angle_bound` radians.
macro_rules! checker {
    ($Check:ident, $t:ident, $Vec3:ident, $Quat:ident, $Arm:ident, $Pose:ident, widen: $widen:expr, fk: $fk:expr, angle: $angle:expr) => {
        struct $Check {
            arm: $Arm,
            targets: Vec<$Vec3>,
            swivels: Vec<$t>,
            names: Vec<&'static str>,
        }

        impl Visitor<$Vec3, $t, $Pose> for $Check {
            fn visit(&mut self, name: &'static str, mut solve_all: impl FnMut(&[$Vec3], &[$t], &mut [$Pose])) {
                let mut poses = vec![$Pose { shoulder: $Quat::NAN, elbow: $Quat::NAN }; self.targets.len()];
                solve_all(&self.targets, &self.swivels, &mut poses);
                let reach = self.arm.upper_arm() + self.arm.forearm();
                for ((&target, &swivel), pose) in self.targets.iter().zip(&self.swivels).zip(&poses) {
                    let (_, wrist) = self.arm.forward(pose);
                    let error = wrist.distance(target);
                    assert!(error < $fk * reach, "{name}: wrist error {error:e} at {target:?}");
                    let reference = self.arm.solve(target, swivel).unwrap();
                    let widen: fn($Quat) -> DQuat = $widen;
                    assert!(
                        angle(widen(pose.shoulder), widen(reference.shoulder)) < $angle,
                        "{name}: {pose:?} vs ik {reference:?}"
                    );
                    assert!(
                        angle(widen(pose.elbow), widen(reference.elbow)) < $angle,
                        "{name}: {pose:?} vs ik {reference:?}"
                    );
                }
                self.names.push(name);
            }
        }
    };
}

checker!(CheckF64, f64, DVec3, DQuat, DArm, DArmPose, widen: |q| q, fk: 1e-9, angle: 1e-7);
checker!(CheckF32, f32, Vec3, Quat, Arm, ArmPose, widen: |q| q.as_dquat(), fk: 1e-5, angle: 1e-3);

/// The names the f32 list must hold (the README's table).
const EXPECTED_F32: [&str; 6] = ["cga", "cga_batch", "conventional", "glam_by_hand", "clifford_types", "dense_ga"];
/// And f64's, with the paper's listing without hints (in f32 it returns NaN for some targets).
const EXPECTED_F64: [&str; 7] =
    ["cga", "cga_batch", "cga_natural", "conventional", "glam_by_hand", "clifford_types", "dense_ga"];

#[test]
fn every_implementation_solves_the_f64_inputs_like_ik() {
    let (targets, swivels) = inputs_f64();
    let mut check = CheckF64 { arm: DArm::new(L1, L2).unwrap(), targets, swivels, names: Vec::new() };
    peers::each_f64(L1, L2, &mut check);
    assert_eq!(check.names, EXPECTED_F64);
}

#[test]
fn every_implementation_solves_the_f32_inputs_like_ik() {
    let (l1, l2) = (L1 as f32, L2 as f32);
    let (targets, swivels) = inputs_f32();
    let mut check = CheckF32 { arm: Arm::new(l1, l2).unwrap(), targets, swivels, names: Vec::new() };
    peers::each_f32(l1, l2, &mut check);
    assert_eq!(check.names, EXPECTED_F32);
}

#[test]
fn the_parallel_batch_solves_many_inputs_like_ik() {
    let (l1, l2) = (L1 as f32, L2 as f32);
    let (targets, swivels) = many_inputs_f32(100_000);
    let mut check = CheckF32 { arm: Arm::new(l1, l2).unwrap(), targets, swivels, names: Vec::new() };
    peers::each_parallel_f32(l1, l2, &mut check);
    assert_eq!(check.names, ["cga_batch", "cga_par_1", "cga_par_2", "cga_par_all"]);
}

/// The files that time or profile implementations have no loop of their own: they only pick a
/// visitor from `benches::timing` and hand it to `benches::peers`, so the whole-output
/// consumption of `timing::run_once` cannot be bypassed by a new benchmark row.
#[test]
fn no_timing_loop_outside_the_timing_module() {
    let root = env!("CARGO_MANIFEST_DIR");
    for file in ["benches/ik.rs", "benches/srs.rs", "examples/min_time.rs", "examples/profile_solve.rs"] {
        let source = std::fs::read_to_string(format!("{root}/{file}")).unwrap();
        for pattern in [
            "b.iter(",
            "iter_batched",
            "Instant",
            "for (",
            "for _",
            "while ",
            ".bench_function",
            ".solve(",
            ".solve_many(",
        ] {
            assert!(!source.contains(pattern), "{file} contains `{pattern}`: time through benches::timing instead");
        }
    }
}

/// The timed visitors hand every run the same target–swivel pairs in a new order (a fixed
/// order replayed run after run lets the branch predictor learn its outcomes, and branchy
/// solvers look faster than on new targets).
#[test]
fn every_timed_run_gets_the_inputs_in_a_new_order() {
    let targets: Vec<u32> = (0..256).collect();
    let swivels: Vec<u32> = targets.iter().map(|t| t + 1000).collect();
    let mut orders: Vec<Vec<u32>> = Vec::new();
    let mut visitor = benches::timing::MinTime {
        runs: 4,
        selected: Vec::new(),
        targets: &targets,
        swivels: &swivels,
        poses: vec![0u32; targets.len()],
        best: Vec::new(),
    };
    visitor.visit("record", |t: &[u32], s: &[u32], p: &mut [u32]| {
        assert!(t.iter().zip(s).all(|(t, s)| *s == t + 1000), "a target kept its swivel");
        p.copy_from_slice(t);
        orders.push(t.to_vec());
    });
    assert_eq!(orders.len(), 4);
    for (k, order) in orders.iter().enumerate() {
        let mut sorted = order.clone();
        sorted.sort();
        assert_eq!(sorted, targets, "run {k} solves every target once");
        assert!(orders[..k].iter().all(|earlier| earlier != order), "run {k} repeats an earlier order");
        assert_ne!(order, &targets, "run {k} is in the inputs' own order");
    }
}

/// The two-bone rows write every correction, and each is `TwoBoneIk::solve`'s for its job (to
/// rounding) —
/// which puts the chain's end on the target (`ik/tests/two_bone.rs`).
#[test]
fn the_two_bone_rows_write_every_correction_like_solve() {
    struct Check {
        jobs: Vec<ik::TwoBoneIk>,
        seen: Vec<&'static str>,
    }
    impl Visitor<ik::TwoBoneIk, (), ik::TwoBoneCorrection> for Check {
        fn visit(
            &mut self,
            name: &'static str,
            mut solve_all: impl FnMut(&[ik::TwoBoneIk], &[()], &mut [ik::TwoBoneCorrection]),
        ) {
            let empty = ik::TwoBoneCorrection { start: glam::Quat::NAN, mid: glam::Quat::NAN, reached: false };
            let mut out = vec![empty; self.jobs.len()];
            solve_all(&self.jobs, &vec![(); self.jobs.len()], &mut out);
            // `solve_many`'s lanes agree with `solve` to rounding (ik/tests/two_bone.rs).
            let angle = |a: glam::Quat, b: glam::Quat| {
                let relative = a.conjugate() * b;
                2.0 * relative.xyz().length().atan2(relative.w.abs())
            };
            for (job, correction) in self.jobs.iter().zip(&out) {
                let single = job.solve().unwrap();
                assert_eq!(correction.reached, single.reached, "{name}");
                assert!(angle(correction.start, single.start) <= 2e-5, "{name}: {correction:?} vs {single:?}");
                assert!(angle(correction.mid, single.mid) <= 2e-5, "{name}: {correction:?} vs {single:?}");
            }
            self.seen.push(name);
        }
    }
    let mut check = Check { jobs: benches::two_bone::jobs(benches::TARGETS), seen: Vec::new() };
    benches::two_bone::each(&mut check);
    assert_eq!(check.seen, ["two_bone", "two_bone_many"]);
}

/// The SRS rows write what they are timed for: `srs_solve` the joints that made each pose,
/// `srs_feasible_arm_angles` sets holding those joints' arm angle, `srs_solve_nearest` a
/// closing solution for every pose, and the `k` peer closing solutions or NaN (never a wrong
/// answer).
#[test]
fn the_srs_rows_write_what_they_are_timed_for() {
    use benches::srs::{self, KPeer, SuccessRates};
    use glam::DAffine3;
    use ik::{ArmAngles, Configuration, Srs};

    struct Solves(Vec<[f64; 7]>, Vec<(f64, Configuration)>);
    impl Visitor<DAffine3, (f64, Configuration), [f64; 7]> for Solves {
        fn visit(
            &mut self,
            name: &'static str,
            mut solve_all: impl FnMut(&[DAffine3], &[(f64, Configuration)], &mut [[f64; 7]]),
        ) {
            let arm = Srs::kuka_iiwa7();
            let poses: Vec<_> = self.0.iter().map(|q| arm.forward(q)).collect();
            let mut out = vec![[f64::NAN; 7]; poses.len()];
            solve_all(&poses, &self.1, &mut out);
            for (q, solved) in self.0.iter().zip(&out) {
                assert!(q.iter().zip(solved).all(|(a, b)| (a - b).abs() < 1e-9), "{name}: {solved:?} for {q:?}");
            }
        }
    }
    struct Feasible(Vec<[f64; 7]>);
    impl Visitor<DAffine3, Configuration, Option<ArmAngles>> for Feasible {
        fn visit(
            &mut self,
            name: &'static str,
            mut solve_all: impl FnMut(&[DAffine3], &[Configuration], &mut [Option<ArmAngles>]),
        ) {
            let arm = Srs::kuka_iiwa7();
            let poses: Vec<_> = self.0.iter().map(|q| arm.forward(q)).collect();
            let configs: Vec<_> = self.0.iter().map(|q| arm.configuration(q)).collect();
            let mut out = vec![None; poses.len()];
            solve_all(&poses, &configs, &mut out);
            for (q, angles) in self.0.iter().zip(&out) {
                assert!(angles.expect("a set").contains(arm.arm_angle(q)), "{name}: {angles:?} for {q:?}");
            }
        }
    }

    let arm = Srs::kuka_iiwa7();
    let inputs = srs::random(64);
    let angles = inputs.joints.iter().map(|q| (arm.arm_angle(q), arm.configuration(q))).collect();
    srs::each_solve(&arm, &mut Solves(inputs.joints.clone(), angles));
    srs::each_feasible(&arm, &mut Feasible(inputs.joints.clone()));
    for inputs in [inputs, srs::trajectory(64)] {
        let mut rates = SuccessRates { arm, inputs: &inputs, rates: Vec::new() };
        srs::each_nearest(&arm, &KPeer::new(), &mut rates);
        assert_eq!(rates.rates[0], ("srs_solve_nearest", 64, 64, 64));
        let (name, closed, answered, _) = rates.rates[1];
        assert_eq!((name, closed), ("k_jacobian", answered));
    }
}

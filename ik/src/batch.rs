//! Many targets per call: the same `cga!` kernel on eight `f32` lanes (`wide::f32x8`).

use core::fmt;

use glam::{Quat, Vec3};
use wide::{f32x4, f32x8};

use crate::core::solve_arm;
use crate::solver::single::{AXIS, ZERO_WRIST};
use crate::{Arm, ArmPose, IkError};

const LANES: usize = 8;

/// The first target of a batch that could not be solved, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BatchError {
    /// Its index in the batch.
    pub index: usize,
    /// What [`Arm::solve`] says of it.
    pub error: IkError,
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "target {}: {}", self.index, self.error)
    }
}

impl std::error::Error for BatchError {}

impl Arm {
    /// Solves `targets[i]` with `swivels[i]` into `poses[i]`, eight at a time in SIMD lanes:
    /// the same `cga!` expansion as [`Arm::solve`], instantiated for `wide::f32x8`, so every
    /// pose equals `solve`'s up to rounding.
    ///
    /// All targets are checked first; on the first one `solve` would reject, nothing is
    /// written and its index comes back in the error.
    ///
    /// # Panics
    ///
    /// If the three slices differ in length.
    ///
    /// ```
    /// use glam::Vec3;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let targets = [Vec3::new(1.1, 1.1, 1.1), Vec3::new(0.0, 0.5, 2.0), Vec3::X];
    /// let mut poses = [ik::ArmPose { shoulder: glam::Quat::IDENTITY, elbow: glam::Quat::IDENTITY }; 3];
    /// arm.solve_many(&targets, &[0.0, 1.0, -1.0], &mut poses).unwrap();
    /// let (_, wrist) = arm.forward(&poses[1]);
    /// assert!(wrist.distance(targets[1]) < 1e-5);
    /// let error = arm.solve_many(&[Vec3::X, Vec3::splat(9.0)], &[0.0, 0.0], &mut poses[..2]).unwrap_err();
    /// assert_eq!(error.index, 1);
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn solve_many(&self, targets: &[Vec3], swivels: &[f32], poses: &mut [ArmPose]) -> Result<(), BatchError> {
        assert!(
            targets.len() == swivels.len() && targets.len() == poses.len(),
            "solve_many: {} targets, {} swivels and {} poses",
            targets.len(),
            swivels.len(),
            poses.len()
        );
        let (min, max) = self.reach();
        // Every target is checked before anything is written, as `solve` checks it: the same
        // squared-length fast accept, and `check` itself near the shell's edge (or where |pw|²
        // under- or overflows), so the batch accepts exactly what `solve` accepts.
        // First without a branch per target (LLVM can vectorise it), then exactly, if needed.
        let all_valid = targets
            .iter()
            .zip(swivels)
            .fold(true, |all, (&target, &swivel)| all & self.certainly_valid(target, swivel));
        if !all_valid {
            for (index, (&target, &swivel)) in targets.iter().zip(swivels).enumerate() {
                if !self.certainly_valid(target, swivel) {
                    self.check(target, swivel).map_err(|error| BatchError { index, error })?;
                }
            }
        }
        let unit = self.unit();
        let (l1, l2, delta) = (f32x8::splat(unit.l1), f32x8::splat(unit.l2), f32x8::splat(unit.delta));
        let (prescale, inverse_scale) = (f32x8::splat(unit.prescale), f32x8::splat(unit.inverse_scale));
        let padding = Vec3::X * 0.5 * (min + max);
        for ((targets, swivels), poses) in targets.chunks(LANES).zip(swivels.chunks(LANES)).zip(poses.chunks_mut(LANES))
        {
            let [x, y, z, swivel] = gather(targets, swivels, padding, 0.0);
            let (x, y, z) = (x * prescale * inverse_scale, y * prescale * inverse_scale, z * prescale * inverse_scale);
            let d = (x * x + y * y + z * z).sqrt();
            let inverse_d = f32x8::ONE / d;
            let (x, y, z) = (x * inverse_d, y * inverse_d, z * inverse_d);
            // A wrist at the shoulder or a target on the Z axis (rare): the chunk is solved
            // lane by lane by `solve` itself, so the lanes need no selects for them.
            let rare = d.simd_lt(f32x8::splat(ZERO_WRIST)) | x.abs().max(y.abs()).simd_le(f32x8::splat(AXIS));
            if rare.any() {
                for ((pose, &target), &swivel) in poses.iter_mut().zip(targets).zip(swivels) {
                    *pose = self.solve_reachable(target, swivel);
                }
                continue;
            }
            let (sin, cos) = swivel.sin_cos();
            let (qs, qe, _) = solve_arm(d, x, y, z, l1, l2, delta, cos, sin);
            // Back to quaternions, w ≥ 0: the kernel returns the rotors' reverses, whose
            // (e23, e31, e12, scalar) are (x, y, z, w); qe's w is ≥ 0.
            let shoulder = positive([qs.e23, qs.e31, qs.e12, qs.scalar]);
            scatter(shoulder, [qe.e23, qe.e31, qe.e12, qe.scalar], poses);
        }
        Ok(())
    }
}

/// The lanes of a chunk: x, y, z and swivel; missing lanes get the padding target.
fn gather(targets: &[Vec3], swivels: &[f32], padding: Vec3, padding_swivel: f32) -> [f32x8; 4] {
    // A full chunk is read as fixed-size arrays, which LLVM turns into loads and shuffles;
    // lane-by-lane stores into a buffer read back as vectors would stall store forwarding.
    if let (Ok(targets), Ok(swivels)) = (<&[Vec3; LANES]>::try_from(targets), <&[f32; LANES]>::try_from(swivels)) {
        return [
            f32x8::from(core::array::from_fn(|lane| targets[lane].x)),
            f32x8::from(core::array::from_fn(|lane| targets[lane].y)),
            f32x8::from(core::array::from_fn(|lane| targets[lane].z)),
            f32x8::from(*swivels),
        ];
    }
    let target = |lane: usize| targets.get(lane).copied().unwrap_or(padding);
    let swivel = |lane: usize| swivels.get(lane).copied().unwrap_or(padding_swivel);
    [
        f32x8::from(core::array::from_fn(|lane| target(lane).x)),
        f32x8::from(core::array::from_fn(|lane| target(lane).y)),
        f32x8::from(core::array::from_fn(|lane| target(lane).z)),
        f32x8::from(core::array::from_fn(swivel)),
    ]
}

/// Lane i of the (x, y, z, w) columns of both quaternions into `poses[i]`: four lanes at a time
/// by 4×4 transposes, so each quaternion is one register (not four scalars put together).
fn scatter(shoulder: [f32x8; 4], elbow: [f32x8; 4], poses: &mut [ArmPose]) {
    let halves = |columns: [f32x8; 4]| {
        columns.map(|column| {
            let lanes = column.to_array();
            [
                f32x4::from([lanes[0], lanes[1], lanes[2], lanes[3]]),
                f32x4::from([lanes[4], lanes[5], lanes[6], lanes[7]]),
            ]
        })
    };
    let (shoulder, elbow) = (halves(shoulder), halves(elbow));
    for (half, poses) in poses.chunks_mut(LANES / 2).enumerate() {
        let rows = |q: &[[f32x4; 2]; 4]| f32x4::transpose([q[0][half], q[1][half], q[2][half], q[3][half]]);
        let (shoulder, elbow) = (rows(&shoulder), rows(&elbow));
        for ((pose, shoulder), elbow) in poses.iter_mut().zip(shoulder).zip(elbow) {
            *pose =
                ArmPose { shoulder: Quat::from_array(shoulder.to_array()), elbow: Quat::from_array(elbow.to_array()) };
        }
    }
}

/// The same rotation with `w ≥ 0`, lane-wise.
fn positive([x, y, z, w]: [f32x8; 4]) -> [f32x8; 4] {
    // Every sign bit flipped with w's, as `solve` does.
    let flip = w & f32x8::splat(-0.0);
    [x ^ flip, y ^ flip, z ^ flip, w ^ flip]
}

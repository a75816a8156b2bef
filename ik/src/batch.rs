//! Many targets per call: the same `cga!` kernel on eight `f32` lanes (`wide::f32x8`).

use core::fmt;

use glam::{Quat, Vec3};
use wide::f32x8;

use crate::core::solve_arm;
use crate::solver::single::{canonical, untwist};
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
        for (index, (&target, &swivel)) in targets.iter().zip(swivels).enumerate() {
            self.check(target, swivel).map_err(|error| BatchError { index, error })?;
        }
        // Padding lanes solve a harmless reachable target whose result is dropped.
        let padding = Vec3::X * 0.5 * (self.reach().0 + self.reach().1);
        for ((targets, swivels), poses) in targets.chunks(LANES).zip(swivels.chunks(LANES)).zip(poses.chunks_mut(LANES))
        {
            let mut lanes = [[0.0f32; LANES]; 8];
            let mut turned = [false; LANES];
            for lane in 0..LANES {
                let (target, swivel) = match targets.get(lane) {
                    Some(&target) => (target, swivels[lane]),
                    None => (padding, 0.0),
                };
                let k = self.kernel_inputs(target, swivel);
                turned[lane] = k.turned;
                let values = [k.d, k.n.x, k.n.y, k.n.z, k.l1, k.l2, k.delta, k.swivel];
                for (column, value) in lanes.iter_mut().zip(values) {
                    column[lane] = value;
                }
            }
            let [d, nx, ny, nz, l1, l2, delta, swivel] = lanes.map(f32x8::from);
            let (qs, qe, _) = solve_arm(d, nx, ny, nz, l1, l2, delta, swivel);
            let shoulder = [qs.e23, qs.e31, qs.e12, qs.scalar].map(f32x8::to_array);
            let elbow = [qe.e23, qe.e31, qe.e12, qe.scalar].map(f32x8::to_array);
            let quat =
                |c: &[[f32; LANES]; 4], lane: usize| Quat::from_xyzw(-c[0][lane], -c[1][lane], -c[2][lane], c[3][lane]);
            for (lane, pose) in poses.iter_mut().enumerate() {
                *pose = ArmPose {
                    shoulder: untwist(quat(&shoulder, lane), turned[lane]),
                    elbow: canonical(quat(&elbow, lane)),
                };
            }
        }
        Ok(())
    }
}

//! The batch split across threads (the `rayon` feature): every target checked first, in
//! parallel, then the tasks solved in parallel, each on the lanes `solve_many` uses.

use rayon::prelude::*;

use super::{assert_lengths, check_batch, BatchArm, BatchError, BestLanes, Checks};
use crate::arm::{Arm, ArmPose};

/// Targets per task: eight tasks per thread of the current pool (so the last ones balance
/// the threads' loads), a whole number of chunks of the widest lanes, and at least 1024
/// (several microseconds of work, so rayon's scheduling costs nothing).
fn task_size(targets: usize) -> usize {
    let tasks = 8 * rayon::current_num_threads();
    targets.div_ceil(tasks).next_multiple_of(super::MAX_LANES).max(1024)
}

/// The first target `solve` would reject, over all threads: the lowest failing index (rayon's
/// `find_map_first` keeps the order), so the error is `solve_many`'s.
fn check_in_parallel<A: BatchArm + Sync>(
    arm: &A,
    targets: &[A::Vec3],
    swivels: &[A::Scalar],
    task: usize,
) -> Result<(), BatchError>
where
    A::Vec3: Sync,
    A::Scalar: Sync,
{
    match targets
        .par_chunks(task)
        .zip(swivels.par_chunks(task))
        .enumerate()
        .find_map_first(|(index, (targets, swivels))| check_batch(arm, targets, swivels, index * task).err())
    {
        Some(error) => Err(error),
        None => Ok(()),
    }
}

impl<T: BestLanes> Arm<T> {
    /// [`Self::solve_many`] split across the threads of rayon's current pool (the global one,
    /// or the one a caller's `ThreadPool::install` runs it in), with the same contract: every
    /// target is checked first, and on the first one `solve` would reject (the lowest index),
    /// nothing is written and its index comes back.
    ///
    /// # Panics
    ///
    /// If the three slices differ in length.
    ///
    /// ```
    /// use glam::Vec3 as V;
    /// let arm = ik::Arm::new(1.4, 1.3)?;
    /// let targets = vec![V::new(1.1, 1.1, 1.1); 10_000];
    /// let swivels = vec![0.5; 10_000];
    /// let mut poses = vec![arm.solve(V::X, 0.0)?; 10_000];
    /// arm.solve_many_par(&targets, &swivels, &mut poses).unwrap();
    /// assert_eq!(poses[9_999], arm.solve(targets[0], 0.5)?);
    /// let mut bad = targets.clone();
    /// bad[7_000] = V::splat(9.0);
    /// assert_eq!(arm.solve_many_par(&bad, &swivels, &mut poses).unwrap_err().index, 7_000);
    /// # Ok::<(), ik::IkError>(())
    /// ```
    pub fn solve_many_par(
        &self,
        targets: &[T::Vec3],
        swivels: &[T],
        poses: &mut [ArmPose<T::Quat>],
    ) -> Result<(), BatchError> {
        assert_lengths(targets.len(), swivels.len(), poses.len());
        let task = task_size(targets.len());
        check_in_parallel(self, targets, swivels, task)?;
        poses
            .par_chunks_mut(task)
            .zip(targets.par_chunks(task))
            .zip(swivels.par_chunks(task))
            .try_for_each(|((poses, targets), swivels)| T::solve_on_lanes(self, targets, swivels, poses, Checks::Done))
    }
}

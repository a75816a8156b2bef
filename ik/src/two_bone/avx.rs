//! The two-bone jobs on the batch's AVX lanes (`crate::batch::avx`): the compilations with
//! AVX2 (and AVX-512VL) enabled, chosen at run time, and the `f32` lanes' faster way of
//! reading and writing a chunk of jobs (register transposes).
//!
//! Safety: the lane types' operations execute AVX and AVX2 instructions; their values exist
//! only inside the `*_avx2` and `*_avx512vl` functions here, which are entered only after
//! `batch::avx::level()` found the features (the tests, after the same check). That is the
//! argument of each `unsafe` block here.
#![allow(unsafe_code)]

use core::arch::x86_64::*;

use super::lanes::{solve_jobs, BatchJob, Columns, TwoBoneLanes, QUADS};
use crate::batch::avx::f32_lanes::{transpose_8x8, F32x16};
use crate::batch::avx::f64_lanes::F64x8;
use crate::batch::avx::{level, Level};
use crate::batch::{BatchError, ScalarOf};

impl TwoBoneLanes for F32x16 {
    /// Each job's groups of four numbers are whole registers: transposed eight jobs at a time,
    /// not stored lane by lane.
    #[inline(always)]
    fn gather_jobs<J: BatchJob<Scalar = f32>>(jobs: &[J]) -> Columns<Self> {
        let jobs: &[J; 16] = jobs.try_into().expect("a chunk of 16");
        // One function per group (a constant index), so that each is read from the job
        // directly: in a loop, LLVM builds every job's whole array of groups.
        const _: () = assert!(QUADS == 15);
        [
            gather_quad::<J, 0>(jobs),
            gather_quad::<J, 1>(jobs),
            gather_quad::<J, 2>(jobs),
            gather_quad::<J, 3>(jobs),
            gather_quad::<J, 4>(jobs),
            gather_quad::<J, 5>(jobs),
            gather_quad::<J, 6>(jobs),
            gather_quad::<J, 7>(jobs),
            gather_quad::<J, 8>(jobs),
            gather_quad::<J, 9>(jobs),
            gather_quad::<J, 10>(jobs),
            gather_quad::<J, 11>(jobs),
            gather_quad::<J, 12>(jobs),
            gather_quad::<J, 13>(jobs),
            gather_quad::<J, 14>(jobs),
        ]
    }

    /// A correction's two quaternions are one register: the 8×8 transpose of `scatter`.
    #[inline(always)]
    fn scatter_corrections<J: BatchJob<Scalar = f32>>(
        start: [Self; 4],
        mid: [Self; 4],
        reached: Self,
        corrections: &mut [J::Correction],
    ) {
        if corrections.len() < 16 {
            // The padded last chunk.
            return crate::two_bone::lanes::scatter_corrections_through_memory::<Self, J>(
                start,
                mid,
                reached,
                corrections,
            );
        }
        let corrections: &mut [J::Correction; 16] = corrections.try_into().expect("a chunk of 16");
        // SAFETY: see the module documentation.
        let reached = unsafe {
            let half = _mm256_set1_ps(0.5);
            [
                _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(reached.0[0], half)),
                _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(reached.0[1], half)),
            ]
        };
        let (low, high) = corrections.split_at_mut(8);
        for (half, corrections) in [low, high].into_iter().enumerate() {
            let columns = [start[0], start[1], start[2], start[3], mid[0], mid[1], mid[2], mid[3]].map(|c| c.0[half]);
            for (k, (out, row)) in corrections.iter_mut().zip(transpose_8x8(columns)).enumerate() {
                let [start, mid]: [[f32; 4]; 2] = bytemuck::cast(row);
                *out = J::correction(start, mid, reached[half] & (1 << k) != 0);
            }
        }
    }
}

impl TwoBoneLanes for F64x8 {}

/// Group `Q` of sixteen jobs' [`BatchJob::quads`] as four columns. (No closures: a closure is
/// compiled without AVX enabled, and the intrinsics in it would be calls.)
#[inline(always)]
fn gather_quad<J: BatchJob<Scalar = f32>, const Q: usize>(jobs: &[J; 16]) -> [F32x16; 4] {
    let quad = |i: usize| -> __m128 { bytemuck::cast(jobs[i].quads()[Q]) };
    let low = transpose_quads([quad(0), quad(1), quad(2), quad(3)], [quad(4), quad(5), quad(6), quad(7)]);
    let high = transpose_quads([quad(8), quad(9), quad(10), quad(11)], [quad(12), quad(13), quad(14), quad(15)]);
    [F32x16([low[0], high[0]]), F32x16([low[1], high[1]]), F32x16([low[2], high[2]]), F32x16([low[3], high[3]])]
}

/// Four groups of four numbers (lanes 0–3) and four more (lanes 4–7) into their four columns
/// of eight: each pair in one register, then a 4×4 transpose in each half (unpack, shuffle).
#[inline(always)]
fn transpose_quads(low: [__m128; 4], high: [__m128; 4]) -> [__m256; 4] {
    // SAFETY: see the module documentation.
    unsafe {
        let pair = |i: usize| _mm256_insertf128_ps::<1>(_mm256_castps128_ps256(low[i]), high[i]);
        let (r0, r1, r2, r3) = (pair(0), pair(1), pair(2), pair(3));
        let (t0, t1) = (_mm256_unpacklo_ps(r0, r1), _mm256_unpackhi_ps(r0, r1)); // x0 x1 y0 y1, z0 z1 w0 w1
        let (t2, t3) = (_mm256_unpacklo_ps(r2, r3), _mm256_unpackhi_ps(r2, r3)); // x2 x3 y2 y3, z2 z3 w2 w3
        [
            _mm256_shuffle_ps::<0x44>(t0, t2),
            _mm256_shuffle_ps::<0xEE>(t0, t2),
            _mm256_shuffle_ps::<0x44>(t1, t3),
            _mm256_shuffle_ps::<0xEE>(t1, t3),
        ]
    }
}

/// The f32 two-bone jobs on AVX lanes, or `None` (nothing written) on a CPU without AVX2.
pub(crate) fn solve_jobs_f32<J: BatchJob<Scalar = f32>>(
    jobs: &[J],
    corrections: &mut [J::Correction],
) -> Option<Result<(), BatchError>> {
    solve_jobs_best::<F32x16, J>(jobs, corrections)
}

/// The f64 two-bone jobs on AVX lanes, or `None` (nothing written) on a CPU without AVX2.
pub(crate) fn solve_jobs_f64<J: BatchJob<Scalar = f64>>(
    jobs: &[J],
    corrections: &mut [J::Correction],
) -> Option<Result<(), BatchError>> {
    solve_jobs_best::<F64x8, J>(jobs, corrections)
}

/// The two-bone jobs on lanes `L` by the best compilation this CPU runs (see [`Level`]), or
/// `None` without AVX2.
fn solve_jobs_best<L: TwoBoneLanes, J: BatchJob<Scalar = ScalarOf<L>>>(
    jobs: &[J],
    corrections: &mut [J::Correction],
) -> Option<Result<(), BatchError>> {
    Some(match level()? {
        // SAFETY: the CPU has AVX2, AVX-512F and AVX-512VL (`level`).
        Level::Avx512Vl => unsafe { solve_jobs_avx512vl::<L, J>(jobs, corrections) },
        // SAFETY: the CPU has AVX2 (`level`).
        Level::Avx2 => unsafe { solve_jobs_avx2::<L, J>(jobs, corrections) },
    })
}

/// The two-bone jobs (their checks too) compiled with AVX2 enabled.
///
/// # Safety
///
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
unsafe fn solve_jobs_avx2<L: TwoBoneLanes, J: BatchJob<Scalar = ScalarOf<L>>>(
    jobs: &[J],
    corrections: &mut [J::Correction],
) -> Result<(), BatchError> {
    solve_jobs::<L, J>(jobs, corrections)
}

/// [`solve_jobs_avx2`] compiled with AVX-512VL as well (see [`Level`]).
///
/// # Safety
///
/// The CPU must have AVX2, AVX-512F and AVX-512VL.
#[target_feature(enable = "avx2,avx512f,avx512vl")]
unsafe fn solve_jobs_avx512vl<L: TwoBoneLanes, J: BatchJob<Scalar = ScalarOf<L>>>(
    jobs: &[J],
    corrections: &mut [J::Correction],
) -> Result<(), BatchError> {
    solve_jobs::<L, J>(jobs, corrections)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::avx::tests::both_compilations;
    use crate::two_bone::lanes::tests::{common_jobs, common_jobs_f64};
    use crate::{DTwoBoneCorrection, TwoBoneCorrection};

    /// Both compilations of the two-bone jobs on lanes `L` give the same corrections.
    fn job_compilations_agree<L: TwoBoneLanes, J: BatchJob<Scalar = ScalarOf<L>>>(jobs: &[J], unset: J::Correction)
    where
        J::Correction: PartialEq + core::fmt::Debug,
    {
        let (mut avx2, mut avx512vl) = (vec![unset; jobs.len()], vec![unset; jobs.len()]);
        // SAFETY: the CPU has the features (`both_compilations`, before every call).
        unsafe {
            solve_jobs_avx2::<L, J>(jobs, &mut avx2).unwrap();
            solve_jobs_avx512vl::<L, J>(jobs, &mut avx512vl).unwrap();
        }
        assert!(avx2 == avx512vl && avx2.iter().all(|c| *c != unset));
    }

    /// The same for the two-bone jobs.
    #[test]
    fn the_two_bone_compilations_agree() {
        if !both_compilations() {
            return;
        }
        let unset = TwoBoneCorrection {
            start: glam::Quat::from_xyzw(9.0, 9.0, 9.0, 9.0),
            mid: glam::Quat::IDENTITY,
            reached: false,
        };
        job_compilations_agree::<F32x16, _>(&common_jobs(67), unset);
        let unset = DTwoBoneCorrection {
            start: glam::DQuat::from_xyzw(9.0, 9.0, 9.0, 9.0),
            mid: glam::DQuat::IDENTITY,
            reached: false,
        };
        job_compilations_agree::<F64x8, _>(&common_jobs_f64(67), unset);
    }
}

//! Two AVX registers of lanes — sixteen `f32` or eight `f64` — for CPUs that have AVX2
//! (detected at run time).
//!
//! `wide` chooses its implementation when it is compiled, so a default x86-64 build gets
//! `f32x8` as two SSE registers, whatever the CPU: about three times the instructions per
//! target of these lanes. The batch (checks, chunk loop, kernel) is compiled a second time
//! with AVX2 enabled, on a lane type of AVX intrinsics. Two registers rather than one: two
//! independent chains per operation, so the out-of-order core overlaps the kernel's long
//! dependency chain (square roots and divisions) of one register with the other's (measured
//! faster with the `min_time` example).
//!
//! CPUs with AVX-512VL run a third compilation of the same 256-bit code, with it enabled as
//! well, for its 32 registers (see [`Level`]).
//!
//! Safety: every [`F32x16`](f32_lanes) and [`F64x8`](f64_lanes) operation executes AVX or
//! AVX2 instructions. The types are crate-private, and their values exist only inside the
//! `*_avx2` and `*_avx512vl` functions (here, and the two-bone jobs' in `two_bone/avx.rs`),
//! which are entered only after
//! `is_x86_feature_detected!("avx2")` (and, for the second, `"avx512f"` and `"avx512vl"`;
//! the tests, after the same checks). That is the argument of each `unsafe` block here and in
//! the lane modules.
#![allow(unsafe_code)]

use glam::{DVec3, Vec3};

use super::{BatchArm, BatchError, Checks, Lanes, PoseOf, ScalarOf, Vec3Of};
use crate::{Arm, ArmPose, DArm, DArmPose};

pub(crate) mod f32_lanes;
pub(crate) mod f64_lanes;

/// The f32 batch on AVX lanes, or `None` (nothing written) on a CPU without AVX2.
pub(in crate::batch) fn solve_batch_f32(
    arm: &Arm,
    targets: &[Vec3],
    swivels: &[f32],
    poses: &mut [ArmPose],
    checks: Checks,
) -> Option<Result<(), BatchError>> {
    solve_batch_best::<f32_lanes::F32x16>(arm, targets, swivels, poses, checks)
}

/// The f64 batch on AVX lanes, or `None` (nothing written) on a CPU without AVX2.
pub(in crate::batch) fn solve_batch_f64(
    arm: &DArm,
    targets: &[DVec3],
    swivels: &[f64],
    poses: &mut [DArmPose],
    checks: Checks,
) -> Option<Result<(), BatchError>> {
    solve_batch_best::<f64_lanes::F64x8>(arm, targets, swivels, poses, checks)
}

/// Which compilation of the lanes this CPU runs. The lane code is 256-bit either way, but
/// where the CPU has AVX-512VL it runs a copy compiled with it: LLVM then has 32 vector
/// registers instead of 16 and spills fewer of the lane values (two registers each). The
/// copy must hold no 512-bit instruction, or the core's clock drops for the whole batch: the
/// arm batch's checks run in the AVX2 copy on every CPU (LLVM vectorises their loop to 512
/// bits where it may), the poses
/// are written one 256-bit store each (LLVM merged pairs of them with 512-bit shuffles), and
/// a padded last chunk's arrays are made out of line, only for such a chunk (benches/README.md
/// has the measurements).
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Level {
    Avx512Vl,
    Avx2,
}

/// The best [`Level`] this CPU runs, `None` without AVX2 (`std` caches the detection).
#[cfg(feature = "std")]
pub(crate) fn level() -> Option<Level> {
    if !std::is_x86_feature_detected!("avx2") {
        None
    } else if std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl") {
        Some(Level::Avx512Vl)
    } else {
        Some(Level::Avx2)
    }
}

/// The best [`Level`] the build targets: without `std` there is no run-time detection, so
/// the AVX lanes run where the build enables them (`-C target-feature=+avx2` or a
/// `target-cpu` that has it).
#[cfg(not(feature = "std"))]
pub(crate) fn level() -> Option<Level> {
    if cfg!(all(target_feature = "avx512f", target_feature = "avx512vl")) {
        Some(Level::Avx512Vl)
    } else if cfg!(target_feature = "avx2") {
        Some(Level::Avx2)
    } else {
        None
    }
}

/// The batch on lanes `L`, or `None` without AVX2: checked by the AVX2 compilation (see
/// [`Level`]), solved by the best one this CPU runs.
fn solve_batch_best<L: Lanes>(
    arm: &L::Arm,
    targets: &[Vec3Of<L>],
    swivels: &[ScalarOf<L>],
    poses: &mut [PoseOf<L>],
    checks: Checks,
) -> Option<Result<(), BatchError>> {
    let level = level()?;
    if checks == Checks::Needed {
        // SAFETY: the CPU has AVX2 (`level`).
        if let Err(error) = unsafe { check_batch_avx2(arm, targets, swivels) } {
            return Some(Err(error));
        }
    }
    match level {
        // SAFETY: the CPU has AVX2, AVX-512F and AVX-512VL (`level`).
        Level::Avx512Vl => unsafe { solve_chunks_avx512vl::<L>(arm, targets, swivels, poses) },
        // SAFETY: the CPU has AVX2 (`level`).
        Level::Avx2 => unsafe { solve_chunks_avx2::<L>(arm, targets, swivels, poses) },
    }
    Some(Ok(()))
}

/// The batch's checks compiled with AVX2 enabled.
///
/// # Safety
///
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
unsafe fn check_batch_avx2<A: BatchArm>(arm: &A, targets: &[A::Vec3], swivels: &[A::Scalar]) -> Result<(), BatchError> {
    super::check_batch(arm, targets, swivels, 0)
}

/// The batch's chunks (checked already) compiled with AVX2 enabled, `#[inline(always)]`
/// callees included.
///
/// # Safety
///
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
unsafe fn solve_chunks_avx2<L: Lanes>(
    arm: &L::Arm,
    targets: &[Vec3Of<L>],
    swivels: &[ScalarOf<L>],
    poses: &mut [PoseOf<L>],
) {
    super::solve_chunks::<L>(arm, targets, swivels, poses)
}

/// [`solve_chunks_avx2`] compiled with AVX-512VL as well (see [`Level`]).
///
/// # Safety
///
/// The CPU must have AVX2, AVX-512F and AVX-512VL.
#[target_feature(enable = "avx2,avx512f,avx512vl")]
unsafe fn solve_chunks_avx512vl<L: Lanes>(
    arm: &L::Arm,
    targets: &[Vec3Of<L>],
    swivels: &[ScalarOf<L>],
    poses: &mut [PoseOf<L>],
) {
    super::solve_chunks::<L>(arm, targets, swivels, poses)
}

/// `[body, body]` with `$i` = 0, then 1: an operation on each register of a lane value,
/// written out. Not a closure: a closure's body is a function of its own, compiled without the
/// caller's AVX, and where LLVM does not inline it every intrinsic in it becomes a call (which
/// it did, here and there, after unrelated changes to the calling code).
macro_rules! registers {
    ($i:ident => $body:expr) => {
        [
            {
                let $i = 0;
                $body
            },
            {
                let $i = 1;
                $body
            },
        ]
    };
}
pub(crate) use registers;

/// `Trait` (`Add`, …) of two lane values by `intrinsic` on each register.
macro_rules! lane_wise {
    ($Lanes:ident: $($Trait:ident $method:ident $intrinsic:ident),*) => {$(
        impl core::ops::$Trait for $Lanes {
            type Output = $Lanes;
            #[inline(always)]
            fn $method(self, rhs: $Lanes) -> $Lanes {
                // SAFETY: see the module documentation.
                $Lanes($crate::batch::avx::registers!(i => unsafe { $intrinsic(self.0[i], rhs.0[i]) }))
            }
        }
    )*};
}
pub(crate) use lane_wise;

/// A lane type of two AVX registers, its arithmetic and its [`cga_core::Scalar`] (all but the
/// sine and cosine, which are its [`Lanes::sin_cos`]), from the intrinsics of one precision.
macro_rules! avx_lanes {
    (
        $(#[$doc:meta])* $Lanes:ident, $register:ty, $t:ty, $count:literal,
        add: $add:ident, sub: $sub:ident, mul: $mul:ident, div: $div:ident, sqrt: $sqrt:ident,
        and_not: $and_not:ident, xor: $xor:ident, and: $and:ident, cmp: $cmp:ident, blend: $blend:ident,
        max: $max:ident, min: $min:ident, mask: $mask:ident, zero: $zero:ident
    ) => {
        $(#[$doc])*
        #[derive(Clone, Copy)]
        pub(crate) struct $Lanes(pub(crate) [$register; 2]);

        impl $Lanes {
            #[inline(always)]
            pub(super) fn splat(value: $t) -> Self {
                $Lanes(bytemuck::cast([value; $count]))
            }

            /// Whether the comparison `PREDICATE` (a `_CMP_*` constant) of a lane with `limit`
            /// holds in any lane.
            #[inline(always)]
            pub(super) fn any<const PREDICATE: i32>(self, limit: $t) -> bool {
                let limit = $Lanes::splat(limit).0[0];
                // SAFETY: see the module documentation.
                let [low, high] = $crate::batch::avx::registers!(i => unsafe { $mask($cmp::<PREDICATE>(self.0[i], limit)) });
                (low | high) != 0
            }

            /// Each lane with its sign bit flipped where `sign`'s lane is negative.
            #[inline(always)]
            pub(super) fn flip_sign_by(self, sign: Self) -> Self {
                let sign_bit = $Lanes::splat(-0.0).0[0];
                // SAFETY: see the module documentation.
                $Lanes($crate::batch::avx::registers!(i => unsafe { $xor(self.0[i], $and(sign.0[i], sign_bit)) }))
            }

            /// The lanes of `self` where `other`'s are NaN, else `value`'s (`max`'s NaN rule).
            #[inline(always)]
            fn self_where_nan(self, other: Self, value: Self) -> Self {
                // SAFETY: see the module documentation.
                $Lanes($crate::batch::avx::registers!(i => unsafe {
                    $blend(value.0[i], self.0[i], $cmp::<_CMP_UNORD_Q>(other.0[i], other.0[i]))
                }))
            }
        }

        $crate::batch::avx::lane_wise!($Lanes: Add add $add, Sub sub $sub, Mul mul $mul, Div div $div);

        impl core::ops::Neg for $Lanes {
            type Output = $Lanes;
            #[inline(always)]
            fn neg(self) -> $Lanes {
                self.flip_sign_by($Lanes::splat(-1.0))
            }
        }

        impl cga_core::Scalar for $Lanes {
            #[inline(always)]
            fn from_f64(value: f64) -> Self {
                $Lanes::splat(value as $t)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                // SAFETY: see the module documentation.
                $Lanes($crate::batch::avx::registers!(i => unsafe { $sqrt(self.0[i]) }))
            }
            #[inline(always)]
            fn abs(self) -> Self {
                let sign_bit = $Lanes::splat(-0.0).0[0];
                // SAFETY: see the module documentation.
                $Lanes($crate::batch::avx::registers!(i => unsafe { $and_not(sign_bit, self.0[i]) }))
            }
            #[inline(always)]
            fn signum(self) -> Self {
                $Lanes::splat(1.0).flip_sign_by(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                super::Lanes::sin_cos(self).0
            }
            #[inline(always)]
            fn cos(self) -> Self {
                super::Lanes::sin_cos(self).1
            }
            /// Lane by lane through arrays (the kernel does not call it).
            fn atan2(self, x: Self) -> Self {
                let (y, x): ([$t; $count], [$t; $count]) = (bytemuck::cast(self.0), bytemuck::cast(x.0));
                $Lanes(bytemuck::cast(core::array::from_fn::<$t, $count, _>(|i| y[i].atan2(x[i]))))
            }
            #[inline(always)]
            fn epsilon() -> Self {
                $Lanes::splat(<$t>::EPSILON)
            }
            /// Lane by lane through arrays (the kernel does not call it).
            fn exp(self) -> Self {
                let x: [$t; $count] = bytemuck::cast(self.0);
                $Lanes(bytemuck::cast(core::array::from_fn::<$t, $count, _>(|i| x[i].exp())))
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                // SAFETY: see the module documentation.
                self.self_where_nan(other, $Lanes($crate::batch::avx::registers!(i => unsafe { $max(self.0[i], other.0[i]) })))
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                // SAFETY: see the module documentation.
                self.self_where_nan(other, $Lanes($crate::batch::avx::registers!(i => unsafe { $min(self.0[i], other.0[i]) })))
            }
            #[inline(always)]
            fn select(self, if_nonnegative: Self, otherwise: Self) -> Self {
                // SAFETY: see the module documentation.
                $Lanes($crate::batch::avx::registers!(i => unsafe {
                    $blend(otherwise.0[i], if_nonnegative.0[i], $cmp::<_CMP_GE_OQ>(self.0[i], $zero()))
                }))
            }
        }
    };
}
pub(crate) use avx_lanes;

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use glam::{DVec3, Vec3};

    /// Whether this CPU runs both compilations (else the test says so and passes).
    pub(crate) fn both_compilations() -> bool {
        let both = level() == Some(Level::Avx512Vl);
        if !both {
            eprintln!("skipped: the CPU lacks AVX2, AVX-512F or AVX-512VL");
        }
        both
    }

    /// Both compilations of the batch's chunks on lanes `L` write the same poses, every one
    /// (`unset`: no pose a solve gives), for checked targets.
    fn chunk_compilations_agree<L: Lanes>(
        arm: &L::Arm,
        targets: &[Vec3Of<L>],
        swivels: &[ScalarOf<L>],
        unset: PoseOf<L>,
    ) where
        PoseOf<L>: PartialEq + core::fmt::Debug,
    {
        let (mut avx2, mut avx512vl) = (vec![unset; targets.len()], vec![unset; targets.len()]);
        // SAFETY: the CPU has the features (`both_compilations`, before every call).
        unsafe {
            check_batch_avx2(arm, targets, swivels).unwrap();
            solve_chunks_avx2::<L>(arm, targets, swivels, &mut avx2);
            solve_chunks_avx512vl::<L>(arm, targets, swivels, &mut avx512vl);
        }
        assert!(avx2 == avx512vl && avx2.iter().all(|p| *p != unset));
    }

    /// Both compilations of the arm batch give the same poses, bit for bit (the same
    /// operations; AVX-512VL only adds registers), in f32 and f64, a padded last chunk and
    /// chunks handed to `solve` (a target on the Z axis, one at the shoulder) included, so the
    /// copy a CPU without AVX-512 runs is tested on one that has it; and a check's error
    /// leaves every pose unwritten.
    #[test]
    fn the_arm_batch_compilations_agree() {
        if !both_compilations() {
            return;
        }
        let mut targets: Vec<DVec3> = (0..1000)
            .map(|i| {
                let t = i as f64 * 0.618;
                let direction = DVec3::new(t.sin(), (1.3 * t).cos(), (0.7 * t).sin()).normalize();
                direction * (0.05 + 1.9 * (t * 0.37).sin().abs())
            })
            .collect();
        targets[17] = DVec3::Z;
        targets[300] = DVec3::ZERO;
        let swivels: Vec<f64> = (0..targets.len()).map(|i| (i as f64 * 2.1).sin() * 3.0).collect();
        let unset = DArmPose { shoulder: glam::DQuat::from_xyzw(9.0, 9.0, 9.0, 9.0), elbow: glam::DQuat::IDENTITY };
        chunk_compilations_agree::<f64_lanes::F64x8>(&DArm::new(1.0, 1.0).unwrap(), &targets, &swivels, unset);
        let arm = Arm::new(1.0, 1.0).unwrap();
        let mut targets: Vec<Vec3> = targets.iter().map(|t| t.as_vec3()).collect();
        let swivels: Vec<f32> = swivels.iter().map(|&s| s as f32).collect();
        let unset = ArmPose { shoulder: glam::Quat::from_xyzw(9.0, 9.0, 9.0, 9.0), elbow: glam::Quat::IDENTITY };
        chunk_compilations_agree::<f32_lanes::F32x16>(&arm, &targets, &swivels, unset);
        targets[999] = Vec3::splat(9.0);
        let mut poses = vec![unset; targets.len()];
        let error = solve_batch_best::<f32_lanes::F32x16>(&arm, &targets, &swivels, &mut poses, Checks::Needed);
        assert_eq!(error.unwrap().unwrap_err().index, 999);
        assert!(poses.iter().all(|p| *p == unset));
    }
}

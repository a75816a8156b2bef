//! `wide`'s lane types: eight `f32` lanes of `f32x8` and four `f64` lanes of `f64x4`, on any
//! target (SSE2 on a default x86-64 build, NEON on aarch64, plain arrays elsewhere).

use glam::{DQuat, DVec3, Quat, Vec3};
use wide::{f32x4, f32x8, f64x4};

use super::Lanes;
use crate::{Arm, ArmPose, DArm, DArmPose};

impl Lanes for f32x8 {
    type Arm = Arm;
    const COUNT: usize = 8;

    #[inline(always)]
    fn gather(targets: &[Vec3], swivels: &[f32]) -> [Self; 4] {
        // Fixed-size arrays, which LLVM turns into loads and shuffles.
        let (targets, swivels): (&[Vec3; 8], &[f32; 8]) =
            (targets.try_into().expect("a chunk of 8"), swivels.try_into().expect("a chunk of 8"));
        [
            f32x8::from(core::array::from_fn(|lane| targets[lane].x)),
            f32x8::from(core::array::from_fn(|lane| targets[lane].y)),
            f32x8::from(core::array::from_fn(|lane| targets[lane].z)),
            f32x8::from(*swivels),
        ]
    }

    #[inline(always)]
    fn any_less(self, limit: f32) -> bool {
        self.simd_lt(f32x8::splat(limit)).any()
    }

    #[inline(always)]
    fn any_at_most(self, limit: f32) -> bool {
        self.simd_le(f32x8::splat(limit)).any()
    }

    #[inline(always)]
    fn all_nonnegative(self) -> bool {
        self.simd_ge(f32x8::ZERO).all()
    }

    #[inline(always)]
    fn load(values: &[f32]) -> Self {
        f32x8::from(<[f32; 8]>::try_from(values).expect("a chunk of 8"))
    }

    #[inline(always)]
    fn store(self, values: &mut [f32]) {
        values.copy_from_slice(&self.to_array());
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f32x8::sin_cos(self)
    }

    #[inline(always)]
    fn flip_sign_by(self, sign: Self) -> Self {
        self ^ (sign & f32x8::splat(-0.0))
    }

    /// Four lanes at a time by 4×4 transposes, so each quaternion is one register (not four
    /// scalars put together).
    #[inline(always)]
    fn scatter(shoulder: [Self; 4], elbow: [Self; 4], poses: &mut [ArmPose]) {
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
        for (half, poses) in poses.chunks_mut(4).enumerate() {
            let rows = |q: &[[f32x4; 2]; 4]| f32x4::transpose([q[0][half], q[1][half], q[2][half], q[3][half]]);
            let (shoulder, elbow) = (rows(&shoulder), rows(&elbow));
            for ((pose, shoulder), elbow) in poses.iter_mut().zip(shoulder).zip(elbow) {
                *pose = ArmPose {
                    shoulder: Quat::from_array(shoulder.to_array()),
                    elbow: Quat::from_array(elbow.to_array()),
                };
            }
        }
    }
}

impl Lanes for f64x4 {
    type Arm = DArm;
    const COUNT: usize = 4;

    #[inline(always)]
    fn gather(targets: &[DVec3], swivels: &[f64]) -> [Self; 4] {
        let (targets, swivels): (&[DVec3; 4], &[f64; 4]) =
            (targets.try_into().expect("a chunk of 4"), swivels.try_into().expect("a chunk of 4"));
        [
            f64x4::from(core::array::from_fn(|lane| targets[lane].x)),
            f64x4::from(core::array::from_fn(|lane| targets[lane].y)),
            f64x4::from(core::array::from_fn(|lane| targets[lane].z)),
            f64x4::from(*swivels),
        ]
    }

    #[inline(always)]
    fn any_less(self, limit: f64) -> bool {
        self.simd_lt(f64x4::splat(limit)).any()
    }

    #[inline(always)]
    fn any_at_most(self, limit: f64) -> bool {
        self.simd_le(f64x4::splat(limit)).any()
    }

    #[inline(always)]
    fn all_nonnegative(self) -> bool {
        self.simd_ge(f64x4::ZERO).all()
    }

    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        f64x4::from(<[f64; 4]>::try_from(values).expect("a chunk of 4"))
    }

    #[inline(always)]
    fn store(self, values: &mut [f64]) {
        values.copy_from_slice(&self.to_array());
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64x4::sin_cos(self)
    }

    #[inline(always)]
    fn flip_sign_by(self, sign: Self) -> Self {
        self ^ (sign & f64x4::splat(-0.0))
    }

    #[inline(always)]
    fn scatter(shoulder: [Self; 4], elbow: [Self; 4], poses: &mut [DArmPose]) {
        let (shoulder, elbow) = (shoulder.map(f64x4::to_array), elbow.map(f64x4::to_array));
        for (lane, pose) in poses.iter_mut().enumerate() {
            *pose = DArmPose {
                shoulder: DQuat::from_array(core::array::from_fn(|c| shoulder[c][lane])),
                elbow: DQuat::from_array(core::array::from_fn(|c| elbow[c][lane])),
            };
        }
    }
}

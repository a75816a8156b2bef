//! Sixteen `f32` lanes in two AVX registers (see the parent module for the safety argument).

use core::arch::x86_64::*;

use glam::Vec3;

use super::avx_lanes;
use crate::batch::Lanes;
use crate::sin_cos::{F32_COSINE, F32_REDUCTION, F32_SINE};
use crate::{Arm, ArmPose};

avx_lanes!(
    /// Sixteen `f32` lanes: lanes 0–7 in the first register, 8–15 in the second.
    F32x16, __m256, f32, 16,
    add: _mm256_add_ps, sub: _mm256_sub_ps, mul: _mm256_mul_ps, div: _mm256_div_ps, sqrt: _mm256_sqrt_ps,
    and_not: _mm256_andnot_ps, xor: _mm256_xor_ps, and: _mm256_and_ps, cmp: _mm256_cmp_ps, blend: _mm256_blendv_ps,
    max: _mm256_max_ps, min: _mm256_min_ps, mask: _mm256_movemask_ps, zero: _mm256_setzero_ps
);

impl Lanes for F32x16 {
    type Arm = Arm;
    const COUNT: usize = 16;

    #[inline(always)]
    fn gather(targets: &[Vec3], swivels: &[f32]) -> [Self; 4] {
        let flat: &[f32; 48] = bytemuck::cast_slice(targets).try_into().expect("a chunk of 16");
        let (low, high) = flat.split_at(24);
        let (low, high) = (deinterleave(low.try_into().unwrap()), deinterleave(high.try_into().unwrap()));
        let swivels: &[f32; 16] = swivels.try_into().expect("a chunk of 16");
        [
            F32x16([low[0], high[0]]),
            F32x16([low[1], high[1]]),
            F32x16([low[2], high[2]]),
            F32x16(bytemuck::cast(*swivels)),
        ]
    }

    #[inline(always)]
    fn any_less(self, limit: f32) -> bool {
        self.any::<_CMP_LT_OQ>(limit)
    }

    #[inline(always)]
    fn any_at_most(self, limit: f32) -> bool {
        self.any::<_CMP_LE_OQ>(limit)
    }

    #[inline(always)]
    fn all_nonnegative(self) -> bool {
        !self.any::<_CMP_NGE_UQ>(0.0)
    }

    #[inline(always)]
    fn load(values: &[f32]) -> Self {
        F32x16(bytemuck::cast(<[f32; 16]>::try_from(values).expect("a chunk of 16")))
    }

    #[inline(always)]
    fn store(self, values: &mut [f32]) {
        values.copy_from_slice(&bytemuck::cast::<_, [f32; 16]>(self.0));
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let [(sin_low, cos_low), (sin_high, cos_high)] = [sin_cos(self.0[0]), sin_cos(self.0[1])];
        (F32x16([sin_low, sin_high]), F32x16([cos_low, cos_high]))
    }

    #[inline(always)]
    fn flip_sign_by(self, sign: Self) -> Self {
        F32x16::flip_sign_by(self, sign)
    }

    /// A pose is eight floats, one register: an 8×8 transpose of the eight columns per
    /// register (unpack, shuffle, swap halves), then one store per pose.
    #[inline(always)]
    fn scatter(shoulder: [Self; 4], elbow: [Self; 4], poses: &mut [ArmPose]) {
        let poses: &mut [ArmPose; 16] = poses.try_into().expect("a chunk of 16");
        let (low, high) = poses.split_at_mut(8);
        for (half, poses) in [low, high].into_iter().enumerate() {
            let [r0, r1, r2, r3] = [shoulder[0], shoulder[1], shoulder[2], shoulder[3]].map(|c| c.0[half]);
            let [r4, r5, r6, r7] = [elbow[0], elbow[1], elbow[2], elbow[3]].map(|c| c.0[half]);
            let rows = transpose_8x8([r0, r1, r2, r3, r4, r5, r6, r7]);
            for (pose, row) in poses.iter_mut().zip(rows) {
                // One 256-bit store per pose: built as two quaternions, the poses' stores were
                // merged by LLVM into 512-bit ones where AVX-512 is enabled (see `Level`).
                let out: &mut [f32; 8] = bytemuck::cast_mut(pose);
                // SAFETY: see the module documentation; `out` is eight writable floats.
                unsafe { _mm256_storeu_ps(out.as_mut_ptr(), row) };
            }
        }
    }
}

/// Eight columns of eight lanes into eight rows: lane k of every column into row k (unpack,
/// shuffle, swap halves).
#[inline(always)]
pub(crate) fn transpose_8x8([r0, r1, r2, r3, r4, r5, r6, r7]: [__m256; 8]) -> [__m256; 8] {
    // SAFETY: see the module documentation.
    unsafe {
        let (t0, t1) = (_mm256_unpacklo_ps(r0, r1), _mm256_unpackhi_ps(r0, r1));
        let (t2, t3) = (_mm256_unpacklo_ps(r2, r3), _mm256_unpackhi_ps(r2, r3));
        let (t4, t5) = (_mm256_unpacklo_ps(r4, r5), _mm256_unpackhi_ps(r4, r5));
        let (t6, t7) = (_mm256_unpacklo_ps(r6, r7), _mm256_unpackhi_ps(r6, r7));
        // Lanes k and k + 4 of the rows of the first four columns (s0 … s3) and of the last four (s4 … s7).
        let s0 = _mm256_shuffle_ps::<0x44>(t0, t2);
        let s1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
        let s2 = _mm256_shuffle_ps::<0x44>(t1, t3);
        let s3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
        let s4 = _mm256_shuffle_ps::<0x44>(t4, t6);
        let s5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
        let s6 = _mm256_shuffle_ps::<0x44>(t5, t7);
        let s7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
        [
            _mm256_permute2f128_ps::<0x20>(s0, s4),
            _mm256_permute2f128_ps::<0x20>(s1, s5),
            _mm256_permute2f128_ps::<0x20>(s2, s6),
            _mm256_permute2f128_ps::<0x20>(s3, s7),
            _mm256_permute2f128_ps::<0x31>(s0, s4),
            _mm256_permute2f128_ps::<0x31>(s1, s5),
            _mm256_permute2f128_ps::<0x31>(s2, s6),
            _mm256_permute2f128_ps::<0x31>(s3, s7),
        ]
    }
}

/// The x, y and z columns of eight targets' 24 coordinates: three loads of two halves, then
/// five shuffles (the stride-3 deinterleave of Intel's "3D vector normalization using
/// 256-bit AVX").
#[inline(always)]
fn deinterleave(flat: &[f32; 24]) -> [__m256; 3] {
    // Each register from two runs of four numbers (functions, not closures: see the parent
    // module's `registers`).
    let m03 = halves(flat, 0, 12); // x0 y0 z0 x1 | x4 y4 z4 x5
    let m14 = halves(flat, 4, 16); // y1 z1 x2 y2 | y5 z5 x6 y6
    let m25 = halves(flat, 8, 20); // z2 x3 y3 z3 | z6 x7 y7 z7
                                   // SAFETY: see the module documentation.
    unsafe {
        let xy = _mm256_shuffle_ps::<0b10_01_11_10>(m14, m25); // x2 y2 x3 y3 | x6 y6 x7 y7
        let yz = _mm256_shuffle_ps::<0b01_00_10_01>(m03, m14); // y0 z0 y1 z1 | y4 z4 y5 z5
        let x = _mm256_shuffle_ps::<0b10_00_11_00>(m03, xy);
        let y = _mm256_shuffle_ps::<0b11_01_10_00>(yz, xy);
        let z = _mm256_shuffle_ps::<0b11_00_11_01>(yz, m25);
        [x, y, z]
    }
}

/// The numbers `low..low + 4` and `high..high + 4` of `flat` as one register.
#[inline(always)]
fn halves(flat: &[f32; 24], low: usize, high: usize) -> __m256 {
    let quarter = |start: usize| -> [f32; 4] { flat[start..start + 4].try_into().unwrap() };
    bytemuck::cast([quarter(low), quarter(high)])
}

/// `c0 + c1 x2 + c2 x2²`, as `wide`'s `polynomial_2` (a function, not a closure: see the
/// parent module's `registers`).
#[inline(always)]
fn polynomial_2(x2: __m256, [c0, c1, c2]: [f32; 3]) -> __m256 {
    // SAFETY: see the module documentation.
    unsafe {
        _mm256_add_ps(
            _mm256_mul_ps(_mm256_mul_ps(x2, x2), _mm256_set1_ps(c2)),
            _mm256_add_ps(_mm256_mul_ps(x2, _mm256_set1_ps(c1)), _mm256_set1_ps(c0)),
        )
    }
}

/// The sine and cosine of eight lanes: `wide::f32x8::sin_cos`'s algorithm (Agner Fog's vector
/// class library: the quadrant by rounding, a three-part reduction by π/2, minimax
/// polynomials), step by step the same operations as `wide`'s non-FMA build, on one AVX
/// register. (`wide`'s own AVX code exists only in builds with AVX enabled at compile time,
/// and its SSE code, called from here, is not inlined into the kernel: measured 1 ns per target.)
#[inline(always)]
fn sin_cos(angle: __m256) -> (__m256, __m256) {
    // SAFETY: see the module documentation.
    unsafe {
        let sign_bit = _mm256_set1_ps(-0.0);
        let magnitude = _mm256_andnot_ps(sign_bit, angle);
        // The quadrant, and the angle reduced to [−π/4, π/4] by π/2 in three parts.
        let y = _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(_mm256_mul_ps(
            magnitude,
            _mm256_set1_ps(2.0 / core::f32::consts::PI),
        ));
        // As wide's round_int: quadrants from 2³¹ on saturate to i32::MAX.
        let saturated = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GE_OQ>(y, _mm256_set1_ps(2_147_483_648.0)));
        let quadrant = _mm256_xor_si256(_mm256_cvtps_epi32(y), saturated);
        let [p1, p2, p3] = F32_REDUCTION;
        let x = _mm256_sub_ps(magnitude, _mm256_mul_ps(y, _mm256_set1_ps(p1)));
        let x = _mm256_sub_ps(x, _mm256_mul_ps(y, _mm256_set1_ps(p2)));
        let x = _mm256_sub_ps(x, _mm256_mul_ps(y, _mm256_set1_ps(p3)));
        let x2 = _mm256_mul_ps(x, x);
        let sine = _mm256_add_ps(_mm256_mul_ps(polynomial_2(x2, F32_SINE), _mm256_mul_ps(x, x2)), x);
        let cosine = _mm256_add_ps(
            _mm256_mul_ps(polynomial_2(x2, F32_COSINE), _mm256_mul_ps(x2, x2)),
            _mm256_sub_ps(_mm256_set1_ps(1.0), _mm256_mul_ps(_mm256_set1_ps(0.5), x2)),
        );
        // Beyond 2²⁵ quadrants the reduction has no digits left: 0 and 1, as wide.
        let huge = _mm256_castsi256_ps(_mm256_cmpgt_epi32(quadrant, _mm256_set1_epi32(0x0200_0000)));
        let finite = _mm256_cmp_ps::<_CMP_LT_OQ>(magnitude, _mm256_set1_ps(f32::INFINITY));
        let huge = _mm256_and_ps(huge, finite);
        let sine = _mm256_blendv_ps(sine, _mm256_setzero_ps(), huge);
        let cosine = _mm256_blendv_ps(cosine, _mm256_set1_ps(1.0), huge);
        // Odd quadrants swap sine and cosine; the signs follow the quadrant (and the angle's).
        let odd = _mm256_castsi256_ps(_mm256_cmpeq_epi32(
            _mm256_and_si256(quadrant, _mm256_set1_epi32(1)),
            _mm256_set1_epi32(1),
        ));
        let (sine, cosine) = (_mm256_blendv_ps(sine, cosine, odd), _mm256_blendv_ps(cosine, sine, odd));
        let sine_sign = _mm256_xor_ps(_mm256_castsi256_ps(_mm256_slli_epi32::<30>(quadrant)), angle);
        let sine = _mm256_xor_ps(sine, _mm256_and_ps(sine_sign, sign_bit));
        let cosine_sign = _mm256_slli_epi32::<30>(_mm256_and_si256(
            _mm256_add_epi32(quadrant, _mm256_set1_epi32(1)),
            _mm256_set1_epi32(2),
        ));
        let cosine = _mm256_xor_ps(cosine, _mm256_castsi256_ps(cosine_sign));
        // sin and cos of ±∞ and NaN are NaN.
        let nan = _mm256_set1_ps(f32::NAN);
        (_mm256_blendv_ps(nan, sine, finite), _mm256_blendv_ps(nan, cosine, finite))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sixteen lanes out and back, and `wide`'s `sin_cos` for every angle, compared bit for bit
    /// (to 2 ulp where `wide` fuses its multiply-adds, in builds with FMA enabled).
    #[target_feature(enable = "avx2")]
    unsafe fn compare_sin_cos_with_wide(angles: &[f32; 16]) {
        let lanes = F32x16(bytemuck::cast(*angles));
        let (sine, cosine) = Lanes::sin_cos(lanes);
        let (sine, cosine): ([f32; 16], [f32; 16]) = (bytemuck::cast(sine.0), bytemuck::cast(cosine.0));
        for (half, angles) in angles.chunks(8).enumerate() {
            let (wide_sine, wide_cosine) = wide::f32x8::from(<[f32; 8]>::try_from(angles).unwrap()).sin_cos();
            let expected = wide_sine.to_array().into_iter().zip(wide_cosine.to_array());
            for (lane, (wide_sine, wide_cosine)) in expected.enumerate() {
                let (sine, cosine) = (sine[8 * half + lane], cosine[8 * half + lane]);
                let angle = angles[lane];
                for (ours, theirs) in [(sine, wide_sine), (cosine, wide_cosine)] {
                    if cfg!(target_feature = "fma") {
                        let close = (ours - theirs).abs() <= 2.0 * f32::EPSILON * theirs.abs().max(1e-30);
                        assert!(close || ours.to_bits() == theirs.to_bits(), "{angle}: {ours} vs {theirs}");
                    } else {
                        assert_eq!(ours.to_bits(), theirs.to_bits(), "{angle}: {ours} vs {theirs}");
                    }
                }
            }
        }
    }

    #[test]
    fn sin_cos_is_wides() {
        if !std::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: the AVX lanes are not used, nothing to compare");
            return;
        }
        let mut angles: Vec<f32> = (-4000..4000).map(|i| i as f32 * 0.0123).collect();
        let quarter = core::f32::consts::FRAC_PI_4;
        angles.extend((-64..64).flat_map(|k| {
            let edge = k as f32 * quarter;
            [edge, f32::from_bits(edge.to_bits() + 1), f32::from_bits(edge.to_bits().saturating_sub(1))]
        }));
        angles.extend([0.0, -0.0, 1e-40, -1e-40, f32::MIN_POSITIVE, 1e4, -3e7, 5e7, 3.5e9, -1e20, f32::MAX]);
        angles.extend([f32::INFINITY, f32::NEG_INFINITY, f32::NAN, -f32::NAN]);
        while !angles.len().is_multiple_of(16) {
            angles.push(0.5);
        }
        for chunk in angles.chunks(16) {
            // SAFETY: the CPU has AVX2, checked above.
            unsafe { compare_sin_cos_with_wide(chunk.try_into().unwrap()) };
        }
    }
}

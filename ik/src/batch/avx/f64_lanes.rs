//! Eight `f64` lanes in two AVX registers (see the parent module for the safety argument).

use core::arch::x86_64::*;

use glam::DVec3;

use super::avx_lanes;
use crate::batch::Lanes;
use crate::sin_cos::{F64_COSINE, F64_REDUCTION, F64_SINE};
use crate::{DArm, DArmPose};

avx_lanes!(
    /// Eight `f64` lanes: lanes 0–3 in the first register, 4–7 in the second.
    F64x8, __m256d, f64, 8,
    add: _mm256_add_pd, sub: _mm256_sub_pd, mul: _mm256_mul_pd, div: _mm256_div_pd, sqrt: _mm256_sqrt_pd,
    and_not: _mm256_andnot_pd, xor: _mm256_xor_pd, and: _mm256_and_pd, cmp: _mm256_cmp_pd, blend: _mm256_blendv_pd,
    max: _mm256_max_pd, min: _mm256_min_pd, mask: _mm256_movemask_pd, zero: _mm256_setzero_pd
);

impl Lanes for F64x8 {
    type Arm = DArm;
    const COUNT: usize = 8;

    #[inline(always)]
    fn gather(targets: &[DVec3], swivels: &[f64]) -> [Self; 4] {
        let (targets, swivels): (&[DVec3; 8], &[f64; 8]) =
            (targets.try_into().expect("a chunk of 8"), swivels.try_into().expect("a chunk of 8"));
        let column = |coordinate: fn(&DVec3) -> f64| {
            F64x8(bytemuck::cast(core::array::from_fn::<f64, 8, _>(|lane| coordinate(&targets[lane]))))
        };
        [column(|t| t.x), column(|t| t.y), column(|t| t.z), F64x8(bytemuck::cast(*swivels))]
    }

    #[inline(always)]
    fn any_less(self, limit: f64) -> bool {
        self.any::<_CMP_LT_OQ>(limit)
    }

    #[inline(always)]
    fn any_at_most(self, limit: f64) -> bool {
        self.any::<_CMP_LE_OQ>(limit)
    }

    #[inline(always)]
    fn all_nonnegative(self) -> bool {
        !self.any::<_CMP_NGE_UQ>(0.0)
    }

    #[inline(always)]
    fn load(values: &[f64]) -> Self {
        F64x8(bytemuck::cast(<[f64; 8]>::try_from(values).expect("a chunk of 8")))
    }

    #[inline(always)]
    fn store(self, values: &mut [f64]) {
        values.copy_from_slice(&bytemuck::cast::<_, [f64; 8]>(self.0));
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let [(sin_low, cos_low), (sin_high, cos_high)] = [sin_cos(self.0[0]), sin_cos(self.0[1])];
        (F64x8([sin_low, sin_high]), F64x8([cos_low, cos_high]))
    }

    #[inline(always)]
    fn flip_sign_by(self, sign: Self) -> Self {
        F64x8::flip_sign_by(self, sign)
    }

    /// A quaternion is four doubles, one register: a 4×4 transpose of the four columns per
    /// register (unpack, swap halves), then one store per quaternion.
    #[inline(always)]
    fn scatter(shoulder: [Self; 4], elbow: [Self; 4], poses: &mut [DArmPose]) {
        let poses: &mut [DArmPose; 8] = poses.try_into().expect("a chunk of 8");
        let (low, high) = poses.split_at_mut(4);
        for (half, poses) in [low, high].into_iter().enumerate() {
            let shoulders = transpose(shoulder.map(|c| c.0[half]));
            let elbows = transpose(elbow.map(|c| c.0[half]));
            for ((pose, shoulder), elbow) in poses.iter_mut().zip(shoulders).zip(elbows) {
                // Two 256-bit stores per pose, as the f32 lanes write theirs.
                let out: &mut [f64; 8] = bytemuck::cast_mut(pose);
                // SAFETY: see the module documentation; `out` is eight writable numbers.
                unsafe {
                    _mm256_storeu_pd(out.as_mut_ptr(), shoulder);
                    _mm256_storeu_pd(out[4..].as_mut_ptr(), elbow);
                }
            }
        }
    }
}

/// Four columns of four lanes into four rows (a function, not a closure: see `sin_cos`).
#[inline(always)]
fn transpose([x, y, z, w]: [__m256d; 4]) -> [__m256d; 4] {
    // SAFETY: see the module documentation.
    unsafe {
        let (t0, t1) = (_mm256_unpacklo_pd(x, y), _mm256_unpackhi_pd(x, y)); // x0 y0 x2 y2, x1 y1 x3 y3
        let (t2, t3) = (_mm256_unpacklo_pd(z, w), _mm256_unpackhi_pd(z, w));
        [
            _mm256_permute2f128_pd::<0x20>(t0, t2),
            _mm256_permute2f128_pd::<0x20>(t1, t3),
            _mm256_permute2f128_pd::<0x31>(t0, t2),
            _mm256_permute2f128_pd::<0x31>(t1, t3),
        ]
    }
}

/// The sine and cosine of four lanes of magnitude at most `F64_LIMIT`: `solve`'s
/// `sin_cos_f64` (which is `wide::f64x4::sin_cos`'s algorithm) with the same operations in
/// the same order, so the batch's poses are `solve`'s bit for bit. Within the limit the
/// quadrant fits an `i32`, so no saturation is needed.
#[inline(always)]
fn sin_cos(angle: __m256d) -> (__m256d, __m256d) {
    // No closures here: a closure is a function without AVX enabled, into which LLVM cannot
    // inline the intrinsics (measured: every add and multiply a call).
    // SAFETY: see the module documentation.
    unsafe {
        let sign_bit = _mm256_set1_pd(-0.0);
        let magnitude = _mm256_andnot_pd(sign_bit, angle);
        let y = _mm256_round_pd::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(_mm256_mul_pd(
            magnitude,
            _mm256_set1_pd(2.0 / core::f64::consts::PI),
        ));
        let quadrant = _mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(y));
        let [p1, p2, p3] = F64_REDUCTION;
        let x = _mm256_sub_pd(magnitude, _mm256_mul_pd(y, _mm256_set1_pd(p1)));
        let x = _mm256_sub_pd(x, _mm256_mul_pd(y, _mm256_set1_pd(p2)));
        let x = _mm256_sub_pd(x, _mm256_mul_pd(y, _mm256_set1_pd(p3)));
        let x2 = _mm256_mul_pd(x, x);
        let sine = _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(x, x2), polynomial(F64_SINE, x2)), x);
        let cosine = _mm256_add_pd(
            _mm256_mul_pd(_mm256_mul_pd(x2, x2), polynomial(F64_COSINE, x2)),
            _mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(x2, _mm256_set1_pd(0.5))),
        );
        // Odd quadrants swap sine and cosine; the signs follow the quadrant (and the angle's).
        let one = _mm256_set1_epi64x(1);
        let odd = _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(quadrant, one), one));
        let (sine, cosine) = (_mm256_blendv_pd(sine, cosine, odd), _mm256_blendv_pd(cosine, sine, odd));
        let sine_sign = _mm256_xor_pd(_mm256_castsi256_pd(_mm256_slli_epi64::<62>(quadrant)), angle);
        let sine = _mm256_xor_pd(sine, _mm256_and_pd(sine_sign, sign_bit));
        let cosine_sign =
            _mm256_slli_epi64::<62>(_mm256_and_si256(_mm256_add_epi64(quadrant, one), _mm256_set1_epi64x(2)));
        (sine, _mm256_xor_pd(cosine, _mm256_castsi256_pd(cosine_sign)))
    }
}

/// `(c3 z + c2) z² + ((c5 z + c4) z⁴ + (c1 z + c0))` in `z = x²`, as `sin_cos_f64` computes it.
#[inline(always)]
fn polynomial(c: [f64; 6], x2: __m256d) -> __m256d {
    // SAFETY: see the module documentation.
    unsafe {
        let z2 = _mm256_mul_pd(x2, x2);
        let z4 = _mm256_mul_pd(z2, z2);
        let term32 = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(c[3]), x2), _mm256_set1_pd(c[2]));
        let term54 = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(c[5]), x2), _mm256_set1_pd(c[4]));
        let term10 = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(c[1]), x2), _mm256_set1_pd(c[0]));
        _mm256_add_pd(_mm256_mul_pd(term32, z2), _mm256_add_pd(_mm256_mul_pd(term54, z4), term10))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eight lanes' sine and cosine against `solve`'s, bit for bit (the same operations).
    #[target_feature(enable = "avx2")]
    unsafe fn compare_with_solves(angles: &[f64; 8]) {
        let (sine, cosine) = Lanes::sin_cos(F64x8(bytemuck::cast(*angles)));
        let (sine, cosine): ([f64; 8], [f64; 8]) = (bytemuck::cast(sine.0), bytemuck::cast(cosine.0));
        for (lane, &angle) in angles.iter().enumerate() {
            let (s, c) = crate::sin_cos::sin_cos_f64(angle);
            assert_eq!((sine[lane].to_bits(), cosine[lane].to_bits()), (s.to_bits(), c.to_bits()), "{angle}");
        }
    }

    #[test]
    fn sin_cos_is_the_scalar_solvers() {
        if !std::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: the AVX lanes are not used, nothing to compare");
            return;
        }
        let limit = crate::sin_cos::F64_LIMIT;
        let quarter = core::f64::consts::FRAC_PI_4;
        let mut angles: Vec<f64> = (-4000..4000).map(|i| i as f64 * 0.0123).collect();
        angles.extend((-64..64).flat_map(|k| {
            let edge = k as f64 * quarter;
            [edge, f64::from_bits(edge.to_bits() + 1), f64::from_bits(edge.to_bits().saturating_sub(1))]
        }));
        angles.extend([0.0, -0.0, 1e-300, -1e-310, f64::MIN_POSITIVE, limit, -limit, 0.5 * limit]);
        while !angles.len().is_multiple_of(8) {
            angles.push(0.5);
        }
        for chunk in angles.chunks(8) {
            // SAFETY: the CPU has AVX2, checked above.
            unsafe { compare_with_solves(chunk.try_into().unwrap()) };
        }
    }
}

//! The swivel's sine and cosine without a library call, for the scalar solvers.
//!
//! `sin_cos` from the standard library is a call into libm (a sixth of the f32 solve's
//! instructions, and every value live across the call is spilled, since the x86-64 ABI saves
//! no vector register). These are `wide`'s algorithms (Agner Fog's vector class library: the
//! angle reduced by π/2 in three parts, then minimax polynomials on [−π/4, π/4]), written on
//! one scalar with the same operations in the same order — so the f32 one is bit for bit the
//! batch's lanes (tested), and `solve` and `solve_many` give the same poses. The sine's and
//! the cosine's polynomials run side by side in two lanes of an SSE register. They are accurate
//! to a few ulp of the angle's magnitude for `|angle| ≤ LIMIT`; the solver calls the standard
//! library beyond it (a branch that real swivel angles never take).

/// π/2 in three parts for f32, as `wide` (Agner Fog) splits it.
pub(crate) const F32_REDUCTION: [f32; 3] = [0.785_156_25 * 2.0, 2.418_756_5e-4 * 2.0, 3.774_895e-8 * 2.0];

/// The f32 sine's polynomial in x² (`sin x = x + x³ p(x²)`), `[c0, c1, c2]`.
pub(crate) const F32_SINE: [f32; 3] = [-1.666_665_5e-1, 8.332_161e-3, -1.951_529_6e-4];

/// The f32 cosine's (`cos x = 1 − x²/2 + x⁴ p(x²)`).
pub(crate) const F32_COSINE: [f32; 3] = [4.166_664_6e-2, -1.388_731_6e-3, 2.443_315_7e-5];

/// `v.round_ties_even()` for `0 ≤ v < 2²³`, without a call, and the same as an integer: the
/// default x86-64 target has no rounding instruction (SSE4.1), so `round_ties_even` is a call
/// into libm's `rintf`, across which every live value is spilled. Adding 2²³ leaves no
/// fraction bits, and the addition rounds to nearest, ties to even, as `round_ties_even` does;
/// the sum's mantissa is then the integer (read from the bits, not by a saturating
/// conversion's compare and selects).
#[inline(always)]
fn nearest_f32(v: f32) -> (f32, i32) {
    const SHIFT: f32 = 8_388_608.0; // 2²³
    let shifted = v + SHIFT;
    (shifted - SHIFT, (shifted.to_bits() & 0x7f_ffff) as i32)
}

/// `v.round_ties_even()` for `0 ≤ v < 2⁵²`, and as an integer, without a call (see
/// [`nearest_f32`]).
#[inline(always)]
fn nearest_f64(v: f64) -> (f64, i64) {
    const SHIFT: f64 = 4_503_599_627_370_496.0; // 2⁵²
    let shifted = v + SHIFT;
    (shifted - SHIFT, (shifted.to_bits() & 0xf_ffff_ffff_ffff) as i64)
}

/// The f32 sine and cosine of `angle` for `|angle| ≤ F32_LIMIT`.
#[inline(always)]
pub(crate) fn sin_cos_f32(angle: f32) -> (f32, f32) {
    let magnitude = angle.abs();
    let (y, quadrant) = nearest_f32(magnitude * (2.0 / core::f32::consts::PI));
    let [p1, p2, p3] = F32_REDUCTION;
    let x = magnitude - y * p1;
    let x = x - y * p2;
    let x = x - y * p3;
    let x2 = x * x;
    let (sine, cosine) = swapped_if_odd_f32(polynomials_f32(x, x2), quadrant);
    // The signs follow the quadrant (and the angle's).
    let sine_sign = ((quadrant as u32) << 30) ^ angle.to_bits();
    let sine = f32::from_bits(sine.to_bits() ^ (sine_sign & 0x8000_0000));
    let cosine_sign = ((quadrant.wrapping_add(1) & 2) as u32) << 30;
    (sine, f32::from_bits(cosine.to_bits() ^ cosine_sign))
}

/// `(sine, cosine)`, swapped where `quadrant` is odd, without a branch (by SSE masks: LLVM
/// makes a scalar select a branch, which mispredicts every other solve on new angles). One
/// mask on both lanes, which measured faster than two `Scalar::select`s. (The f64 form's `if`
/// LLVM compiles without a branch.)
#[inline(always)]
fn swapped_if_odd_f32((sine, cosine): (f32, f32), quadrant: i32) -> (f32, f32) {
    use wide::f32x4;
    let odd = f32x4::splat((quadrant & 1) as f32).simd_gt(f32x4::ZERO);
    let [sine, cosine, _, _] =
        odd.bitselect(f32x4::from([cosine, sine, 0.0, 0.0]), f32x4::from([sine, cosine, 0.0, 0.0])).to_array();
    (sine, cosine)
}

/// [`polynomials_f64`] for f32 (lanes 0 and 1 of `wide`'s `f32x4`).
#[inline(always)]
fn polynomials_f32(x: f32, x2: f32) -> (f32, f32) {
    use wide::f32x4;
    let c = |k: usize| f32x4::from([F32_SINE[k], F32_COSINE[k], 0.0, 0.0]);
    let z = f32x4::splat(x2);
    // c0 + c1 x2 + c2 x2², as wide's polynomial_2.
    let polynomial = (z * z) * c(2) + (z * c(1) + c(0));
    let factor = f32x4::from([x * x2, x2 * x2, 0.0, 0.0]);
    let [sine, cosine, _, _] = (polynomial * factor + f32x4::from([x, 1.0 - 0.5 * x2, 0.0, 0.0])).to_array();
    (sine, cosine)
}

/// Up to where [`sin_cos_f32`] is used (2¹³: its three-part reduction is exact far beyond).
pub(crate) const F32_LIMIT: f32 = 8192.0;

/// π/2 in three parts (the first two with trailing zero bits, so `y · part` is exact for the
/// quadrants `y` within [`F64_LIMIT`]), as `wide` (Agner Fog) splits it.
#[allow(clippy::excessive_precision)] // wide's digits as written, so the results are bit for bit its
pub(crate) const F64_REDUCTION: [f64; 3] = [
    7.853_981_554_508_209_228_515_625e-1 * 2.0,
    7.946_627_356_147_928_367_14e-9 * 2.0,
    3.061_616_997_868_382_943_07e-17 * 2.0,
];

/// The sine's minimax polynomial in x² on [−π/4, π/4] (`sin x = x + x³ p(x²)`).
#[allow(clippy::excessive_precision)]
pub(crate) const F64_SINE: [f64; 6] = [
    -1.666_666_666_666_663_072_95e-1,
    8.333_333_333_322_118_588_78e-3,
    -1.984_126_982_958_953_859_96e-4,
    2.755_731_362_138_572_452_13e-6,
    -2.505_074_776_285_780_728_66e-8,
    1.589_623_015_765_465_680_60e-10,
];

/// The cosine's (`cos x = 1 − x²/2 + x⁴ p(x²)`).
#[allow(clippy::excessive_precision)]
pub(crate) const F64_COSINE: [f64; 6] = [
    4.166_666_666_666_659_292_18e-2,
    -1.388_888_888_887_305_641_16e-3,
    2.480_158_728_885_170_453_48e-5,
    -2.755_731_417_929_673_881_12e-7,
    2.087_570_084_197_473_167_78e-9,
    -1.135_853_652_138_768_173_00e-11,
];

/// The f64 sine and cosine of `angle` for `|angle| ≤ F64_LIMIT`.
#[inline(always)]
pub(crate) fn sin_cos_f64(angle: f64) -> (f64, f64) {
    let magnitude = angle.abs();
    let (y, quadrant) = nearest_f64(magnitude * (2.0 / core::f64::consts::PI));
    let [p1, p2, p3] = F64_REDUCTION;
    let x = magnitude - y * p1;
    let x = x - y * p2;
    let x = x - y * p3;
    let x2 = x * x;
    let (sine, cosine) = polynomials_f64(x, x2);
    let (sine, cosine) = if quadrant & 1 == 1 { (cosine, sine) } else { (sine, cosine) };
    let sine_sign = ((quadrant as u64) << 62) ^ angle.to_bits();
    let sine = f64::from_bits(sine.to_bits() ^ (sine_sign & 0x8000_0000_0000_0000));
    let cosine_sign = ((quadrant.wrapping_add(1) & 2) as u64) << 62;
    (sine, f64::from_bits(cosine.to_bits() ^ cosine_sign))
}

/// The sine and cosine of the reduced angle `x` (`x2 = x²`) by their polynomials, side by side
/// in the two lanes of an SSE register (`wide`'s `f64x2`; plain numbers on other targets):
/// half the multiplications and additions of two scalar evaluations, each lane the same operations in the same order as one, so the same bits as the
/// batch's lanes.
#[inline(always)]
fn polynomials_f64(x: f64, x2: f64) -> (f64, f64) {
    use wide::f64x2;
    let c = |k: usize| f64x2::from([F64_SINE[k], F64_COSINE[k]]);
    let z = f64x2::splat(x2);
    let (z2, z4) = (z * z, (z * z) * (z * z));
    // In x2, as wide's polynomial_5: (c3 z + c2) z² + ((c5 z + c4) z⁴ + (c1 z + c0)).
    let polynomial = (c(3) * z + c(2)) * z2 + ((c(5) * z + c(4)) * z4 + (c(1) * z + c(0)));
    let [sine, cosine] = (f64x2::from([x * x2, x2 * x2]) * polynomial + f64x2::from([x, 1.0 - x2 * 0.5])).to_array();
    (sine, cosine)
}

/// Up to where [`sin_cos_f64`] is used.
pub(crate) const F64_LIMIT: f64 = 1.0e6;

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the standard library (rounded from f64 for f32), over the whole range and the
    /// quadrant boundaries: within a few ulp of 1 (absolute), as the reduction allows.
    #[test]
    fn agree_with_the_standard_library() {
        let mut worst = (0.0f64, 0.0f64);
        let quarter = core::f64::consts::FRAC_PI_2;
        let angles = (-4000..=4000)
            .map(|i| i as f64 * F32_LIMIT as f64 / 4000.0)
            .chain((-64..=64).flat_map(|k| [-1e-6, 0.0, 1e-6].map(|e| k as f64 * quarter + e)))
            .chain((0..2000).map(|i| (i as f64 * 0.7133).sin() * 7.0));
        for angle in angles {
            let (s, c) = sin_cos_f32(angle as f32);
            let (es, ec) = (angle as f32 as f64).sin_cos();
            worst.0 = worst.0.max((s as f64 - es).abs()).max((c as f64 - ec).abs());
            let (s, c) = sin_cos_f64(angle);
            let (es, ec) = angle.sin_cos();
            worst.1 = worst.1.max((s - es).abs()).max((c - ec).abs());
        }
        for angle in (-1000..=1000).map(|i| i as f64 * F64_LIMIT / 1000.0 + 0.123) {
            let (s, c) = sin_cos_f64(angle);
            let (es, ec) = angle.sin_cos();
            worst.1 = worst.1.max((s - es).abs()).max((c - ec).abs());
        }
        assert!(worst.0 < 4.0 * f32::EPSILON as f64, "f32: {:e}", worst.0);
        assert!(worst.1 < 8.0 * f64::EPSILON, "f64: {:e}", worst.1);
    }

    /// The rounding without a call is `round_ties_even`, ties and all, over the quadrants the
    /// limits allow.
    #[test]
    fn nearest_is_round_ties_even() {
        let quadrants = |limit: f64| (limit * 2.0 / core::f64::consts::PI).ceil();
        for i in 0..=(2.0 * quadrants(F32_LIMIT as f64)) as u32 * 4 {
            for v in [i as f32 * 0.25, i as f32 * 0.25 + 1e-3, (i as f32 * 0.25 - 1e-3).max(0.0)] {
                let (rounded, integer) = nearest_f32(v);
                assert_eq!(rounded.to_bits(), v.round_ties_even().to_bits(), "{v}");
                assert_eq!(integer, v.round_ties_even() as i32, "{v}");
            }
        }
        for i in 0..=200_000u64 {
            let v = i as f64 * quadrants(F64_LIMIT) / 100_000.0;
            for v in [v, (i / 2) as f64 + 0.5, v.next_up(), v.next_down().max(0.0)] {
                let (rounded, integer) = nearest_f64(v);
                assert_eq!(rounded.to_bits(), v.round_ties_even().to_bits(), "{v}");
                assert_eq!(integer, v.round_ties_even() as i64, "{v}");
            }
        }
    }

    /// Bit for bit `wide`'s lanes (which the batch uses), where `wide` does not fuse.
    #[test]
    fn f32_is_wides_f32x8_bit_for_bit() {
        if cfg!(target_feature = "fma") {
            return;
        }
        for start in (-1024..1024).map(|i| i as f32 * 8.0) {
            let angles: [f32; 8] = core::array::from_fn(|i| start + i as f32 * 1.01);
            let (wide_sine, wide_cosine) = wide::f32x8::from(angles).sin_cos();
            for (i, &angle) in angles.iter().enumerate() {
                let (s, c) = sin_cos_f32(angle);
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (wide_sine.to_array()[i].to_bits(), wide_cosine.to_array()[i].to_bits()),
                    "{angle}"
                );
            }
        }
    }

    /// Bit for bit `wide`'s f64 lanes, where `wide` does not fuse.
    #[test]
    fn f64_is_wides_f64x4_bit_for_bit() {
        if cfg!(target_feature = "fma") {
            return;
        }
        for start in (-1024..1024).map(|i| i as f64 * 977.0) {
            let angles: [f64; 4] = core::array::from_fn(|i| start + i as f64 * 1.01);
            let (wide_sine, wide_cosine) = wide::f64x4::from(angles).sin_cos();
            for (i, &angle) in angles.iter().enumerate() {
                let (s, c) = sin_cos_f64(angle);
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (wide_sine.to_array()[i].to_bits(), wide_cosine.to_array()[i].to_bits()),
                    "{angle}"
                );
            }
        }
    }
}

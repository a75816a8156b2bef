//! The dense reference multivector: all 32 blades, products computed at run time from
//! bitmasks. It is written independently of the macro's engine and serves as the oracle the
//! tests compare `cga!` against (the benchmarks' generic GA library is the `clifford` crate's).

use core::ops::{Add, BitAnd, BitOr, BitXor, Mul, Neg, Shl, Shr, Sub};

use crate::Scalar;

/// A general multivector of the conformal model, stored densely in the orthonormal basis.
///
/// `coefficients[mask]` is the coefficient of the blade whose bits 0..=4 name `e1 e2 e3 e4
/// e5` (`e4² = 1`, `e5² = −1`); the null vectors are `e0 = ½(e5 − e4)` and `einf = e4 + e5`.
/// Operators: `+ -`, `*` (geometric), `^` (outer), `<<` (left contraction), `>>` (right
/// contraction), `|` (inner) and `&` (meet), as in `cga!`.
///
/// ```
/// use cga_core::Multivector;
///
/// let e0 = Multivector::<f64>::blade("e0").unwrap();
/// let einf = Multivector::<f64>::blade("einf").unwrap();
/// assert_eq!((e0 << einf).scalar_part(), -1.0);
/// assert_eq!(e0 * einf + einf * e0, Multivector::scalar(-2.0));
/// let (e1, e12) = (Multivector::<f64>::blade("e1").unwrap(), Multivector::<f64>::blade("e12").unwrap());
/// assert_eq!(e12 >> e1, -Multivector::blade("e2").unwrap()); // e12 ⌊ e1 = −e2
/// assert_eq!(e12 | e1, e12 >> e1);                            // grade |2 − 1|
/// assert_eq!(e1.dual().undual(), e1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Multivector<T> {
    /// Coefficients indexed by orthonormal blade bitmask.
    pub coefficients: [T; 32],
}

/// Sign of the geometric product of two orthonormal basis blades.
fn product_sign(a: usize, b: usize) -> f64 {
    let mut swaps = 0;
    for bit in 0..5 {
        if b & (1 << bit) != 0 {
            // Every factor of `a` above this factor of `b` must be passed.
            swaps += (a >> (bit + 1)).count_ones();
        }
    }
    let reorder = if swaps % 2 == 0 { 1.0 } else { -1.0 };
    let metric = if a & b & 0b10000 != 0 { -1.0 } else { 1.0 };
    reorder * metric
}

impl<T: Scalar> Multivector<T> {
    /// The zero multivector.
    pub fn zero() -> Self {
        Multivector { coefficients: [T::from_f64(0.0); 32] }
    }

    /// A scalar.
    pub fn scalar(value: T) -> Self {
        let mut m = Self::zero();
        m.coefficients[0] = value;
        m
    }

    /// A blade by its `cga!` name (`e1`, `e0`, `einf`, `e12`, `e31`, `e0inf`, `e45`, …;
    /// `scalar` for 1), or `None` for a name that is not a blade.
    pub fn blade(name: &str) -> Option<Self> {
        if name == "scalar" {
            return Some(Self::scalar(T::from_f64(1.0)));
        }
        let rest = name.strip_prefix('e')?;
        let (digits, infinity) = match rest.strip_suffix("inf") {
            Some(d) => (d, true),
            None => (rest, false),
        };
        if digits.is_empty() && !infinity {
            return None;
        }
        // The outer product of the named vectors, left to right; a repeated digit is no blade.
        let mut seen = 0u32;
        let mut blade = Self::scalar(T::from_f64(1.0));
        for c in digits.chars() {
            let (bit, vector) = match c {
                '0' => (1 << 5, Self::origin()),
                '1'..='5' => (1 << (c as u32 - '1' as u32), Self::basis_vector(c as usize - '1' as usize)),
                _ => return None,
            };
            if seen & bit != 0 {
                return None;
            }
            seen |= bit;
            blade = blade.outer(&vector);
        }
        if infinity {
            blade = blade.outer(&Self::infinity());
        }
        Some(blade)
    }

    fn basis_vector(index: usize) -> Self {
        let mut m = Self::zero();
        m.coefficients[1 << index] = T::from_f64(1.0);
        m
    }

    /// `e0 = ½(e5 − e4)`, the origin.
    pub fn origin() -> Self {
        let mut m = Self::zero();
        m.coefficients[0b01000] = T::from_f64(-0.5);
        m.coefficients[0b10000] = T::from_f64(0.5);
        m
    }

    /// `einf = e4 + e5`, the point at infinity.
    pub fn infinity() -> Self {
        let mut m = Self::zero();
        m.coefficients[0b01000] = T::from_f64(1.0);
        m.coefficients[0b10000] = T::from_f64(1.0);
        m
    }

    /// The Euclidean vector `x e1 + y e2 + z e3`.
    pub fn vector(x: T, y: T, z: T) -> Self {
        let mut m = Self::zero();
        m.coefficients[1] = x;
        m.coefficients[2] = y;
        m.coefficients[4] = z;
        m
    }

    /// The conformal point `up(x) = x + ½|x|² einf + e0`.
    pub fn up(x: T, y: T, z: T) -> Self {
        let half_square = T::from_f64(0.5) * (x * x + y * y + z * z);
        Self::vector(x, y, z) + Self::infinity().scale(half_square) + Self::origin()
    }

    /// Every coefficient times `factor`.
    pub fn scale(&self, factor: T) -> Self {
        let mut m = *self;
        for c in &mut m.coefficients {
            *c = *c * factor;
        }
        m
    }

    fn product(&self, other: &Self, keep: impl Fn(u32, u32, u32) -> bool) -> Self {
        let mut result = Self::zero();
        for a in 0..32usize {
            for b in 0..32usize {
                let (ga, gb, gr) = (a.count_ones(), b.count_ones(), (a ^ b).count_ones());
                if keep(ga, gb, gr) {
                    let term = self.coefficients[a] * other.coefficients[b] * T::from_f64(product_sign(a, b));
                    result.coefficients[a ^ b] = result.coefficients[a ^ b] + term;
                }
            }
        }
        result
    }

    /// The geometric product.
    pub fn geometric(&self, other: &Self) -> Self {
        self.product(other, |_, _, _| true)
    }

    /// The outer product: the grade `a + b` part of each blade product.
    pub fn outer(&self, other: &Self) -> Self {
        self.product(other, |ga, gb, gr| gr == ga + gb)
    }

    /// The left contraction: the grade `b − a` part of each blade product.
    pub fn left_contraction(&self, other: &Self) -> Self {
        self.product(other, |ga, gb, gr| gb >= ga && gr == gb - ga)
    }

    /// The right contraction `A ⌊ B`: the grade `a − b` part of each blade product.
    pub fn right_contraction(&self, other: &Self) -> Self {
        self.product(other, |ga, gb, gr| ga >= gb && gr == ga - gb)
    }

    /// The inner product of pygae/clifford's `|`: the grade `|a − b|` part of each product of
    /// blades of grades `a, b ≥ 1`, and 0 where either is a scalar.
    pub fn inner(&self, other: &Self) -> Self {
        self.product(other, |ga, gb, gr| ga >= 1 && gb >= 1 && gr == ga.abs_diff(gb))
    }

    /// The regressive product (meet) `undual(dual(A) ∧ dual(B))`.
    pub fn meet(&self, other: &Self) -> Self {
        self.dual().outer(&other.dual()).undual()
    }

    /// The grade-`k` part.
    pub fn grade(&self, k: u32) -> Self {
        let mut m = Self::zero();
        for mask in (0..32usize).filter(|m| m.count_ones() == k) {
            m.coefficients[mask] = self.coefficients[mask];
        }
        m
    }

    /// The scalar coefficient.
    pub fn scalar_part(&self) -> T {
        self.coefficients[0]
    }

    /// The reverse `~A`.
    pub fn reverse(&self) -> Self {
        let mut m = *self;
        for (mask, c) in m.coefficients.iter_mut().enumerate() {
            if matches!(mask.count_ones() % 4, 2 | 3) {
                *c = -*c;
            }
        }
        m
    }

    /// `dual(A) = −A ⌋ I`, with `I = e1∧e2∧e3∧e4∧e5`.
    pub fn dual(&self) -> Self {
        let mut pseudoscalar = Self::zero();
        pseudoscalar.coefficients[31] = T::from_f64(1.0);
        -self.left_contraction(&pseudoscalar)
    }

    /// The inverse of [`Self::dual`]: `undual(A) = A ⌋ I = −dual(A)` (as `dual∘dual = −1`).
    pub fn undual(&self) -> Self {
        -self.dual()
    }

    /// `A / norm(A)`.
    pub fn normalize(&self) -> Self {
        self.scale(T::from_f64(1.0) / self.norm())
    }

    /// `sqrt(|⟨A ~A⟩₀|)`.
    pub fn norm(&self) -> T {
        self.geometric(&self.reverse()).scalar_part().abs().sqrt()
    }

    /// `exp(A) = Σ Aᵏ/k!` by its Taylor series with scaling and squaring
    /// (`exp(A) = exp(A/64)⁶⁴`, 16 terms): the reference for `cga!`'s closed-form `exp`,
    /// accurate for coefficients up to about 50.
    ///
    /// ```
    /// use cga_core::Multivector;
    /// let e12 = Multivector::<f64>::blade("e12").unwrap();
    /// let r = e12.scale(0.5).exp(); // cos ½ + sin ½ e12
    /// assert!((r.scalar_part() - 0.5f64.cos()).abs() < 1e-14);
    /// assert!((r.coefficients[0b011] - 0.5f64.sin()).abs() < 1e-14);
    /// ```
    pub fn exp(&self) -> Self {
        let small = self.scale(T::from_f64(1.0 / 64.0));
        let mut sum = Self::scalar(T::from_f64(1.0));
        let mut term = Self::scalar(T::from_f64(1.0));
        for k in 1..=16 {
            term = term.geometric(&small).scale(T::from_f64(1.0 / k as f64));
            sum = sum + term;
        }
        (0..6).fold(sum, |m, _| m.geometric(&m))
    }

    /// `~A / (A ~A)` for a blade or versor (where `A ~A` is a scalar).
    pub fn inverse(&self) -> Self {
        let square = self.geometric(&self.reverse()).scalar_part();
        self.reverse().scale(T::from_f64(1.0) / square)
    }
}

impl<T: Scalar> Add for Multivector<T> {
    type Output = Self;
    fn add(self, other: Self) -> Self {
        let mut m = self;
        for (c, o) in m.coefficients.iter_mut().zip(other.coefficients) {
            *c = *c + o;
        }
        m
    }
}

impl<T: Scalar> Sub for Multivector<T> {
    type Output = Self;
    fn sub(self, other: Self) -> Self {
        self + -other
    }
}

impl<T: Scalar> Neg for Multivector<T> {
    type Output = Self;
    fn neg(self) -> Self {
        self.scale(T::from_f64(-1.0))
    }
}

impl<T: Scalar> Mul for Multivector<T> {
    type Output = Self;
    fn mul(self, other: Self) -> Self {
        self.geometric(&other)
    }
}

impl<T: Scalar> BitXor for Multivector<T> {
    type Output = Self;
    fn bitxor(self, other: Self) -> Self {
        self.outer(&other)
    }
}

impl<T: Scalar> Shl for Multivector<T> {
    type Output = Self;
    fn shl(self, other: Self) -> Self {
        self.left_contraction(&other)
    }
}

impl<T: Scalar> Shr for Multivector<T> {
    type Output = Self;
    fn shr(self, other: Self) -> Self {
        self.right_contraction(&other)
    }
}

impl<T: Scalar> BitOr for Multivector<T> {
    type Output = Self;
    fn bitor(self, other: Self) -> Self {
        self.inner(&other)
    }
}

impl<T: Scalar> BitAnd for Multivector<T> {
    type Output = Self;
    fn bitand(self, other: Self) -> Self {
        self.meet(&other)
    }
}

impl<T: Scalar> From<T> for Multivector<T> {
    /// A scalar as a multivector.
    fn from(value: T) -> Self {
        Self::scalar(value)
    }
}

impl<T: Scalar> Default for Multivector<T> {
    fn default() -> Self {
        Self::zero()
    }
}

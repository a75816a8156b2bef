//! Exact rational numbers, the constants of every symbolic coefficient: `i128` fractions,
//! always reduced, whose overflow is a sticky value the expander reports instead of a panic,
//! and the exact reading of a Rust numeric literal.

use std::fmt;

/// An exact rational number. `den == 0` marks a value whose arithmetic overflowed `i128`;
/// it is never zero and never one, and the expander reports it as an error.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rational {
    num: i128,
    den: i128,
}

/// The greatest common divisor of `|a|` and `|b|` (0 for two zeros).
pub fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        let r = a % b;
        a = b;
        b = r;
    }
    a
}

impl Rational {
    pub const ZERO: Rational = Rational { num: 0, den: 1 };
    pub const ONE: Rational = Rational { num: 1, den: 1 };
    pub const OVERFLOW: Rational = Rational { num: 0, den: 0 };

    /// `num / den`, reduced; `OVERFLOW` for a zero denominator.
    pub fn new(num: i128, den: i128) -> Rational {
        if den == 0 {
            return Rational::OVERFLOW;
        }
        let g = gcd(num, den).max(1);
        let sign = if den < 0 { -1 } else { 1 };
        match ((num / g).checked_mul(sign), (den / g).checked_mul(sign)) {
            (Some(num), Some(den)) => Rational { num, den },
            _ => Rational::OVERFLOW,
        }
    }

    pub fn integer(n: i128) -> Rational {
        Rational { num: n, den: 1 }
    }

    /// `(numerator, denominator)`, or `None` for an overflowed value.
    pub fn parts(self) -> Option<(i128, i128)> {
        (self.den != 0).then_some((self.num, self.den))
    }

    pub fn is_zero(self) -> bool {
        self.num == 0 && self.den != 0
    }

    pub fn is_integer(self) -> bool {
        self.den == 1
    }

    pub fn is_one(self) -> bool {
        self == Rational::ONE
    }

    pub fn is_overflow(self) -> bool {
        self.den == 0
    }

    pub fn is_negative(self) -> bool {
        self.num < 0
    }

    /// `self < other` by value (denominators are positive).
    pub fn less_than(self, other: Rational) -> bool {
        self.sub(other).is_negative()
    }

    pub fn sub(self, other: Rational) -> Rational {
        self.add(other.neg())
    }

    pub fn abs(self) -> Rational {
        Rational { num: self.num.abs(), den: self.den }
    }

    fn combine(self, other: Rational, op: impl Fn(i128, i128, i128, i128) -> Option<(i128, i128)>) -> Rational {
        if self.is_overflow() || other.is_overflow() {
            return Rational::OVERFLOW;
        }
        match op(self.num, self.den, other.num, other.den) {
            Some((n, d)) => Rational::new(n, d),
            None => Rational::OVERFLOW,
        }
    }

    pub fn add(self, other: Rational) -> Rational {
        self.combine(other, |a, b, c, d| {
            let g = gcd(b, d);
            let (b_g, d_g) = (b / g, d / g);
            Some((a.checked_mul(d_g)?.checked_add(c.checked_mul(b_g)?)?, b_g.checked_mul(d)?))
        })
    }

    pub fn neg(self) -> Rational {
        Rational { num: -self.num, den: self.den }
    }

    pub fn mul(self, other: Rational) -> Rational {
        self.combine(other, |a, b, c, d| {
            let (g1, g2) = (gcd(a, d).max(1), gcd(c, b).max(1));
            Some(((a / g1).checked_mul(c / g2)?, (b / g2).checked_mul(d / g1)?))
        })
    }

    /// `1 / self`; `None` for zero.
    pub fn recip(self) -> Option<Rational> {
        if self.is_zero() {
            None
        } else {
            Some(Rational::new(self.den, self.num))
        }
    }

    pub fn pow(self, exponent: u32) -> Rational {
        (0..exponent).fold(Rational::ONE, |acc, _| acc.mul(self))
    }

    pub fn to_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }

    /// The exact square root when numerator and denominator are perfect squares.
    pub fn exact_sqrt(self) -> Option<Rational> {
        fn isqrt(n: i128) -> Option<i128> {
            if n < 0 {
                return None;
            }
            let mut r = (n as f64).sqrt() as i128;
            while r > 0 && r.checked_mul(r).is_none_or(|sq| sq > n) {
                r -= 1;
            }
            while (r + 1).checked_mul(r + 1).is_some_and(|sq| sq <= n) {
                r += 1;
            }
            (r * r == n).then_some(r)
        }
        if self.is_overflow() {
            return None;
        }
        Some(Rational::new(isqrt(self.num)?, isqrt(self.den)?))
    }

    /// Parses a Rust numeric literal's digits (`2`, `0.5`, `1e-3`, `1_000.25`) exactly.
    pub fn parse_decimal(text: &str) -> Option<Rational> {
        let text: String = text.chars().filter(|&c| c != '_').collect();
        let (mantissa, exponent) = match text.find(['e', 'E']) {
            Some(at) => (&text[..at], text[at + 1..].parse::<i32>().ok()?),
            None => (&text[..], 0),
        };
        let (whole, fraction) = match mantissa.find('.') {
            Some(at) => (&mantissa[..at], &mantissa[at + 1..]),
            None => (mantissa, ""),
        };
        if whole.is_empty() && fraction.is_empty() {
            return None;
        }
        let digits = format!("{whole}{fraction}");
        if !digits.chars().all(|c| c.is_ascii_digit()) {
            return None;
        }
        let num: i128 = digits.trim_start_matches('0').parse().unwrap_or(0);
        let scale = exponent.checked_sub(fraction.len() as i32)?;
        let ten = Rational::integer(10);
        let value = if scale >= 0 {
            Rational::integer(num).mul(ten.pow(scale.unsigned_abs()))
        } else {
            Rational::new(num, 1).mul(ten.pow(scale.unsigned_abs()).recip()?)
        };
        (!value.is_overflow()).then_some(value)
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_overflow() {
            write!(f, "overflow")
        } else if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimal_literals_parse_exactly() {
        assert_eq!(Rational::parse_decimal("0.5"), Some(Rational::new(1, 2)));
        assert_eq!(Rational::parse_decimal("1.4"), Some(Rational::new(7, 5)));
        assert_eq!(Rational::parse_decimal("1e-3"), Some(Rational::new(1, 1000)));
        assert_eq!(Rational::parse_decimal("2.5E2"), Some(Rational::integer(250)));
        assert_eq!(Rational::parse_decimal("1_000"), Some(Rational::integer(1000)));
        assert_eq!(Rational::parse_decimal("0"), Some(Rational::ZERO));
        assert_eq!(Rational::parse_decimal("."), None);
    }

    #[test]
    fn rational_overflow_is_sticky_not_a_panic() {
        let big = Rational::integer(i128::MAX / 2);
        let product = big.mul(big);
        assert!(product.is_overflow());
        assert!(product.add(Rational::ONE).is_overflow());
        assert!(!product.is_zero());
    }
}

//! `exp` of a scalar or a bivector in closed form, and `log` of a motor, its inverse: the
//! even functions of `λ = b²` they are built of, each its Taylor series near 0, and the
//! signs known at compile time that spare a branch.

use super::Expander;
use crate::algebra::{Multivector, Product};
use crate::functions::ScalarFunction;
use crate::identity;
use crate::infer;
use crate::parse::Expr;
use crate::polynomial::{Atom, AtomId, Atoms, Polynomial};
use crate::rational::Rational;
use crate::types;

impl Expander<'_> {
    /// `exp(x)`: of a scalar, `eˣ`; of a bivector `B`, in closed form from its decomposition
    /// into commuting parts `B = b₁ + b₂` (`b₁b₂ = b₂b₁`, each `bᵢ² = λᵢ` a scalar, so
    /// `exp(bᵢ) = C(λᵢ) + S(λᵢ) bᵢ` with `C(λ) = cosh √λ = cos √−λ` and
    /// `S(λ) = sinh √λ/√λ = sin √−λ/√−λ`). With `σ = ⟨B²⟩₀` and `W = ⟨B²⟩₄ = 2 b₁b₂`:
    ///
    /// - `W² = 0` (one part null, or `B` simple — rotations, translations, screws, boosts,
    ///   dilations, transversions): `λ = σ, 0`, and
    ///   `exp(B) = C(σ) + S(σ)(B + ½W) + G(σ) ½WB`, `G = (C − S)/λ`;
    /// - two rotations (`σ < 0 < W²`): from the sum and difference angles, with no division by
    ///   their difference, so an isoclinic rotation is no special case (see the code);
    /// - otherwise (at most one part is a boost, so `λ₁ − λ₂` is at least `|σ|`)
    ///   `λ₁,₂ = ½(σ ± √(σ² − W²))`, `b₁ = (λ₁B − ½WB)/(λ₁ − λ₂)`, `b₂ = B − b₁`,
    ///   `exp(B) = exp(b₁) exp(b₂)`; where `|W²| ≤ ε σ²` at run time (a translation through a
    ///   general bivector's layout) the one-null formula.
    ///
    /// Each function is its Taylor series near 0 (a `select`), so nothing is 0/0; where the
    /// sign of `λ` is known (a Euclidean rotation's `−θ²`, a dilation's `t²`) only that
    /// branch is computed.
    pub(super) fn exp(&mut self, b: &Multivector, argument: &Expr) -> Option<Multivector> {
        if let Some(x) = b.as_scalar() {
            return Some(Multivector::scalar(match x.as_constant() {
                Some(c) if c.is_zero() => Polynomial::constant(Rational::ONE),
                _ => Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Exp, x))),
            }));
        }
        if b.terms().any(|(mask, _)| mask.count_ones() != 2) {
            let grades: std::collections::BTreeSet<u32> = b.terms().map(|(mask, _)| mask.count_ones()).collect();
            let grades: Vec<String> = grades.iter().map(u32::to_string).collect();
            self.errors.spanned(
                &argument.tokens,
                format!(
                    "`exp` needs a scalar or a bivector (grade 2), but this value has grade{} {}; the blades are {}",
                    if grades.len() == 1 { "" } else { "s" },
                    grades.join(" and "),
                    infer::blade_names(b).join(" ")
                ),
            );
            return None;
        }
        let half = Polynomial::constant(Rational::new(1, 2));
        let square = self.product(b.clone(), b.clone(), Product::Geometric);
        let sigma = square.coefficient(0);
        let w = square.grade_part(4);
        let w_square = self.product(w.clone(), w.clone(), Product::Scalar).coefficient(0);
        let w_b = self.product(w.clone(), b.clone(), Product::Geometric);
        let scalar = |p: &Polynomial| Multivector::scalar(p.clone());
        // One part null (W² = 0): exact for every simple bivector and every screw.
        let [c, s, g] = self.even_functions(&sigma, [Even::C, Even::S, Even::G], argument)?;
        let moved = b.add(&w.scale(&half, &self.atoms));
        let one_null =
            scalar(&c).add(&moved.scale(&s, &self.atoms)).add(&w_b.scale(&g.mul(&half, &self.atoms), &self.atoms));
        if identity::is_zero(&w_square, &self.atoms) {
            return Some(one_null);
        }
        let w_square = self.cut(&w_square);
        let max = |this: &mut Self, a: Polynomial, b: Polynomial| {
            Polynomial::atom(this.atoms.intern(Atom::Call(ScalarFunction::Max, vec![a, b])))
        };
        let min = |this: &mut Self, a: Polynomial, b: Polynomial| {
            Polynomial::atom(this.atoms.intern(Atom::Call(ScalarFunction::Min, vec![a, b])))
        };

        // Two rotations (λ₁, λ₂ < 0: σ < 0 < W²), by θ₁ and θ₂ about commuting planes, from the
        // sum and difference angles θ± = θ₁ ± θ₂ (θ±² = −σ ± r, r = √W² = 2θ₁θ₂): with
        // C± = cos θ±, S± = sin θ±/θ±,
        // exp(B) = ½(C₋ + C₊) + ½(S₊ + S₋) B − ½(S₊ − S₋)/r · WB + ½(C₋ − C₊)/r · W.
        // No division by θ₁ − θ₂, so two equal angles (an isoclinic rotation) are no special case.
        let positive_w_square = max(self, w_square.clone(), Polynomial::zero());
        let r = self.sqrt(positive_w_square, argument)?;
        let lambda_plus = sigma.sub(&r);
        let lambda_minus = min(self, sigma.add(&r), Polynomial::zero());
        let [c_plus, s_plus] = self.even_functions(&lambda_plus, [Even::C, Even::S], argument)?;
        let [c_minus, s_minus] = self.even_functions(&lambda_minus, [Even::C, Even::S], argument)?;
        let inverse_r = r.single_term_recip()?;
        let elliptic = scalar(&c_minus.add(&c_plus).mul(&half, &self.atoms))
            .add(&b.scale(&s_plus.add(&s_minus).mul(&half, &self.atoms), &self.atoms))
            .sub(&w_b.scale(&s_plus.sub(&s_minus).mul(&half, &self.atoms).mul(&inverse_r, &self.atoms), &self.atoms))
            .add(&w.scale(&c_minus.sub(&c_plus).mul(&half, &self.atoms).mul(&inverse_r, &self.atoms), &self.atoms));

        // Otherwise λ₁ < 0 < λ₂ or one of them 0 (in this signature at most one part is a boost),
        // so λ₁ − λ₂ = ±√Δ is at least |σ|: λ₁,₂ = ½(σ ± √Δ), Δ = σ² − W², the larger in size
        // first and λ₂ = (W²/4)/λ₁ without cancellation, b₁ = (λ₁B − ½WB)/(λ₁ − λ₂),
        // b₂ = B − b₁, exp(B) = exp(b₁) exp(b₂).
        let discriminant = sigma.mul(&sigma, &self.atoms).sub(&w_square);
        let discriminant = self.cut(&discriminant);
        let clamped = max(self, discriminant, Polynomial::zero());
        let root = self.sqrt(clamped, argument)?;
        let sign = match known_sign(&sigma, &self.atoms) {
            Some(sign) => Polynomial::constant(Rational::integer(sign)),
            None => Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Signum, sigma.clone()))),
        };
        let signed_root = sign.mul(&root, &self.atoms);
        let lambda_1 = self.cut(&sigma.add(&signed_root).mul(&half, &self.atoms));
        let lambda_2 = w_square.scale(Rational::new(1, 4)).mul(&lambda_1.single_term_recip()?, &self.atoms);
        let lambda_2 = self.cut(&lambda_2);
        let first = b.scale(&lambda_1, &self.atoms).sub(&w_b.scale(&half, &self.atoms));
        let first = self.divide(first, signed_root, argument)?;
        let first = self.named_coefficients(&first);
        let second = b.sub(&first);
        let [c1, s1] = self.even_functions(&lambda_1, [Even::C, Even::S], argument)?;
        let [c2, s2] = self.even_functions(&lambda_2, [Even::C, Even::S], argument)?;
        let exp_1 = scalar(&c1).add(&first.scale(&s1, &self.atoms));
        let exp_2 = scalar(&c2).add(&second.scale(&s2, &self.atoms));
        let decomposed = self.product(exp_1, exp_2, Product::Geometric);

        // W² negligible (|W²| ≤ ε σ², both 0 for a translation): the one-null formula, exact
        // to rounding there, where the decomposition would divide 0 by 0.
        let epsilon = Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Epsilon, Vec::new())));
        let size = self.abs(w_square.clone());
        let negligible = sigma.mul(&sigma, &self.atoms).mul(&epsilon, &self.atoms).sub(&size);
        let both_rotations = min(self, sigma.neg(), w_square);
        let general = self.select_values(&both_rotations, &elliptic, &decomposed);
        Some(self.select_values(&negligible, &one_null, &general))
    }

    /// The entire functions of `λ` that `exp` is built of (see [`Even`]), each a `select`
    /// between its closed form (trigonometric for `λ < 0`, hyperbolic for `λ > 0`, from one
    /// `u = √|λ|`) and its Taylor series for `|λ| < ¼` (8 terms: error below 1e-17 relative).
    fn even_functions<const N: usize>(
        &mut self,
        lambda: &Polynomial,
        wanted: [Even; N],
        argument: &Expr,
    ) -> Option<[Polynomial; N]> {
        if lambda.is_zero() {
            return Some(wanted.map(|f| Polynomial::constant(f.series_coefficient(0))));
        }
        let sign = known_sign(lambda, &self.atoms);
        let lambda = if lambda.len() > 1 { self.cut(lambda) } else { lambda.clone() };
        let size = match sign {
            Some(1) => lambda.clone(),
            Some(_) => lambda.neg(),
            None => self.abs(lambda.clone()),
        };
        let u = self.sqrt(size.clone(), argument)?;
        let inverse_u = u.single_term_recip()?;
        let inverse_lambda = lambda.single_term_recip()?;
        let half = Rational::new(1, 2);
        let [cos, sin] = match sign {
            Some(1) => [Polynomial::zero(), Polynomial::zero()],
            _ => [ScalarFunction::Cos, ScalarFunction::Sin]
                .map(|f| Polynomial::atom(self.atoms.intern(Atom::call(f, u.clone())))),
        };
        let (c, s) = {
            let trig = (cos.clone(), sin.mul(&inverse_u, &self.atoms));
            if sign == Some(-1) {
                trig
            } else {
                let e = Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Exp, u.clone())));
                let inverse_e = e.single_term_recip()?;
                let cosh = e.add(&inverse_e).scale(half);
                let sinhc = e.sub(&inverse_e).scale(half).mul(&inverse_u, &self.atoms);
                match sign {
                    Some(_) => (cosh, sinhc),
                    None => {
                        let pick = |this: &mut Self, a: Polynomial, b: Polynomial| {
                            Polynomial::atom(
                                this.atoms.intern(Atom::Call(ScalarFunction::Select, vec![lambda.clone(), a, b])),
                            )
                        };
                        let c = pick(self, cosh, trig.0);
                        let s = pick(self, sinhc, trig.1);
                        (c, s)
                    }
                }
            }
        };
        let mut values = Vec::new();
        for f in wanted {
            let direct = match f {
                Even::C => c.clone(),
                Even::S => s.clone(),
                Even::G => c.sub(&s).mul(&inverse_lambda, &self.atoms),
            };
            values.push(self.near_zero_by_series(f, &lambda, &size, direct));
        }
        values.try_into().ok()
    }

    /// `f(λ)`: its closed form `direct`, or where `|λ| = size < ¼` (where the closed form
    /// cancels in floating point) its Taylor series, 8 terms (error below 1e-17 relative).
    fn near_zero_by_series(
        &mut self,
        f: Even,
        lambda: &Polynomial,
        size: &Polynomial,
        direct: Polynomial,
    ) -> Polynomial {
        let mut series = Polynomial::zero();
        let mut power = Polynomial::constant(Rational::ONE);
        for k in 0..8 {
            series = series.add(&power.scale(f.series_coefficient(k)));
            power = power.mul(lambda, &self.atoms);
        }
        let near = size.sub(&Polynomial::constant(Rational::new(1, 4)));
        Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Select, vec![near, direct, series])))
    }

    /// `s = sin θ/θ = S(−θ²)` and `g = (θ cos θ − sin θ)/θ³ = −G(−θ²)` of the atom `θ`, given
    /// `sin θ` (the logarithm knows it), each from its Taylor series near 0 as in
    /// [`Self::even_functions`].
    fn sinc_and_g(&mut self, theta: &Polynomial, sin: &Polynomial) -> (Polynomial, Polynomial) {
        let cos = Polynomial::atom(self.atoms.intern(Atom::call(ScalarFunction::Cos, theta.clone())));
        let theta_squared = theta.mul(theta, &self.atoms);
        let lambda = theta_squared.neg();
        let inverse_theta = theta.single_term_recip().unwrap_or_default();
        let sinc = sin.mul(&inverse_theta, &self.atoms);
        // G = (C − S)/λ = (sin θ/θ − cos θ)/θ².
        let g_direct = sinc.sub(&cos).mul(&inverse_theta.mul(&inverse_theta, &self.atoms), &self.atoms);
        let s = self.near_zero_by_series(Even::S, &lambda, &theta_squared, sinc);
        let g = self.near_zero_by_series(Even::G, &lambda, &theta_squared, g_direct).neg();
        (s, g)
    }

    /// `log(m)` of a unit motor `m` (a rotor, a translator, or their product), the inverse of
    /// [`Self::exp`] on its principal branch (the rotation's angle in [0, π], `m` taken with
    /// a non-negative scalar part): from `m = cos θ + ½Q s + B (s − ½Q g)`, the Euclidean part
    /// is `s B_e` with `s θ = sin θ = |s B_e|`, so `θ = atan2(|⟨m⟩₂ₑ|, ⟨m⟩₀)`, `B_e = ⟨m⟩₂ₑ / s`,
    /// `Q = 2⟨m⟩₄ / s`, and the translation part `einf ∧ t = (⟨m⟩₂ − ⟨m⟩₂ₑ + ½ g ⟨Q B_e⟩₂) / s`.
    pub(super) fn log(&mut self, m: &Multivector, argument: &Expr) -> Option<Multivector> {
        let motor = types::named_type("Motor")?;
        if let Err(message) = infer::check_fits(motor, m, &self.atoms) {
            self.errors.spanned(
                &argument.tokens,
                format!("`log` needs a motor (a rotor, translator or their product): {message}"),
            );
            return None;
        }
        // The principal branch: the same motion with w ≥ 0.
        let w = m.coefficient(0);
        let m = if w.as_constant().is_some_and(|c| !c.is_negative()) {
            m.clone()
        } else {
            m.map(|_, c| {
                Polynomial::atom(
                    self.atoms.intern(Atom::Call(ScalarFunction::Select, vec![w.clone(), c.clone(), c.neg()])),
                )
            })
        };
        let w = m.coefficient(0);
        let rotation = Multivector::from_terms(
            m.terms().filter(|&(mask, _)| mask < 8 && mask.count_ones() == 2).map(|(k, p)| (k, p.clone())),
        );
        let translation = m.grade_part(2).sub(&rotation);
        if rotation.terms().next().is_none() {
            // A translator w (1 + ½ einf t): its log is ½ einf t.
            let inverse_w = match w.single_term_recip() {
                Some(inverse) => inverse,
                None => return self.divide(translation, w, argument),
            };
            return Some(translation.scale(&inverse_w, &self.atoms));
        }
        let sin_squared = rotation.product(&rotation, Product::Scalar, &self.atoms).coefficient(0).neg();
        let sin = self.sqrt(sin_squared, argument)?;
        let theta = Polynomial::atom(self.atoms.intern(Atom::Call(ScalarFunction::Atan2, vec![sin.clone(), w])));
        let (s, g) = self.sinc_and_g(&theta, &sin);
        let inverse_s = s.single_term_recip()?;
        let euclidean = rotation.scale(&inverse_s, &self.atoms);
        let q_half = m.grade_part(4).scale(&inverse_s, &self.atoms);
        let correction =
            self.product(q_half, euclidean.clone(), Product::Geometric).grade_part(2).scale(&g, &self.atoms);
        let moving = translation.add(&correction).scale(&inverse_s, &self.atoms);
        Some(euclidean.add(&moving))
    }
}

/// The entire functions of `λ = b²` that `exp` of a bivector is built of.
#[derive(Clone, Copy)]
enum Even {
    /// `C(λ) = cosh √λ = Σ λᵏ/(2k)!`
    C,
    /// `S(λ) = sinh √λ / √λ = Σ λᵏ/(2k+1)!`
    S,
    /// `G(λ) = (C − S)/λ`
    G,
}

impl Even {
    /// The coefficient of `λᵏ` in the function's Taylor series.
    fn series_coefficient(self, k: i128) -> Rational {
        let inverse_factorial = |n: i128| Rational::new(1, (1..=n).product::<i128>());
        match self {
            Even::C => inverse_factorial(2 * k),
            Even::S => inverse_factorial(2 * k + 1),
            Even::G => inverse_factorial(2 * k + 2).sub(inverse_factorial(2 * k + 3)),
        }
    }
}

/// `1` where `p ≥ 0` for every real input, `-1` where `p ≤ 0`, `None` where the sign depends
/// on the inputs: every term of one sign, counting an even power, a named sum of known sign,
/// a square root, an `abs` and an `exp` as non-negative.
fn known_sign(p: &Polynomial, atoms: &Atoms) -> Option<i128> {
    fn atom_sign(atom: AtomId, atoms: &Atoms) -> Option<i128> {
        match atoms.definition(atom) {
            Atom::Cut(definition) => known_sign(definition, atoms),
            Atom::Call(ScalarFunction::Sqrt | ScalarFunction::Abs | ScalarFunction::Exp, _) => Some(1),
            _ => None,
        }
    }
    let mut sign = None;
    for (monomial, coefficient) in p.terms() {
        let mut term = if coefficient.is_negative() { -1 } else { 1 };
        for &(atom, exponent) in monomial {
            if exponent % 2 != 0 {
                term *= atom_sign(atom, atoms)?;
            }
        }
        if *sign.get_or_insert(term) != term {
            return None;
        }
    }
    sign
}

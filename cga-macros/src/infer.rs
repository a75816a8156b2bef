//! Grade inference and type checks. A value's blade set is exactly the set of blades whose
//! symbolic coefficient is not identically zero, so `p ^ p` has no blades at all; these
//! checks turn that set into typed-let errors, scalar-argument errors and the tail's type.

use crate::algebra::Multivector;
use crate::blade::{self, NullBlade};
use crate::identity;
use crate::polynomial::{Atoms, Polynomial};
use crate::rational::Rational;
use crate::types::{field_blade, NamedType, Storage, NAMED_TYPES};

/// The blades a value can have, by canonical name (`scalar`, `e1`, `e0inf`, …).
pub fn blade_names(value: &Multivector) -> Vec<String> {
    let mut blades: Vec<NullBlade> = blade::to_null_basis(value).into_keys().collect();
    blades.sort_by_key(|&b| display_order(b));
    blades.into_iter().map(NullBlade::name).collect()
}

/// Grade by grade; within a grade `e0…` first, then Euclidean, then `…inf`.
fn display_order(b: NullBlade) -> (u32, bool, bool, u8) {
    (b.grade(), b.infinity, !b.origin, b.euclidean)
}

fn list(blades: &[String]) -> String {
    if blades.is_empty() {
        "no blades (the value is exactly 0)".to_string()
    } else {
        blades.join(" ")
    }
}

/// `DualCircle (e23 e31 …)`: a type and the blades it holds.
pub fn describe(ty: &NamedType) -> String {
    match ty.storage {
        Storage::Scalar => "Scalar".to_string(),
        Storage::Dense => "Multivector (all 32 blades)".to_string(),
        Storage::Point => "Point (e0 = 1, e1 e2 e3, einf = ½|x|²)".to_string(),
        Storage::Blades { fields, fixed } if !fixed.is_empty() => {
            let fixed: Vec<String> = fixed.iter().map(|(b, v)| format!("{b} = {v}")).collect();
            format!("{} ({}; {})", ty.name, fixed.join(", "), fields.join(" "))
        }
        Storage::Blades { fields, .. } => format!("{} ({})", ty.name, fields.join(" ")),
    }
}

/// [`check_fits`] for a typed let, with a hint where the value is the other form of the same
/// object (`let s: Sphere = up(c) - …` is a `DualSphere`): the naming scheme's usual slip.
pub fn check_typed_let(ty: &NamedType, value: &Multivector, atoms: &Atoms) -> Result<(), String> {
    check_fits(ty, value, atoms).map_err(|message| {
        let (other, converts) = match ty.name.strip_prefix("Dual") {
            Some(direct) => (direct.to_string(), "dual"),
            None => (format!("Dual{}", ty.name), "undual"),
        };
        match crate::types::named_type(&other) {
            Some(other_ty) if check_fits(other_ty, value, atoms).is_ok() => format!(
                "{message}. The value is a {other}, the {} form of the same object; name it so, or write \
                 `{converts}(…)` to turn it into a {}",
                if other.starts_with("Dual") { "dual" } else { "direct" },
                ty.name,
            ),
            _ => message,
        }
    })
}

/// Checks that `value` can be stored in `ty`: no blade outside the type, fixed coefficients
/// exactly their constant, and for `Point`, `einf = ½|x|²`.
pub fn check_fits(ty: &NamedType, value: &Multivector, atoms: &Atoms) -> Result<(), String> {
    let null = blade::to_null_basis(value);
    let allowed = ty.blades();
    let mut extra: Vec<NullBlade> = null.keys().filter(|b| !allowed.contains(b)).copied().collect();
    extra.sort_by_key(|&b| display_order(b));
    let extra: Vec<String> = extra.into_iter().map(NullBlade::name).collect();
    if !extra.is_empty() && extra.len() == null.len() {
        return Err(format!(
            "expected {}, found a value with the blades {}, none of which is part of {}",
            describe(ty),
            extra.join(" "),
            ty.name,
        ));
    }
    if !extra.is_empty() {
        return Err(format!(
            "expected {}, found a value with the blades {}; {} {} not part of {}",
            describe(ty),
            list(&blade_names(value)),
            extra.join(" "),
            if extra.len() == 1 { "is" } else { "are" },
            ty.name,
        ));
    }
    let coefficient = |b: NullBlade| null.get(&b).cloned().unwrap_or_default();
    let fixed: Vec<(NullBlade, Rational)> = match ty.storage {
        Storage::Blades { fixed, .. } => fixed
            .iter()
            .map(|&(b, v)| {
                let (blade, sign) = field_blade(b);
                (blade, Rational::integer(v * sign as i128))
            })
            .collect(),
        Storage::Point => vec![(NullBlade::ORIGIN, Rational::ONE)],
        _ => Vec::new(),
    };
    for (blade, expected) in fixed {
        let found = coefficient(blade);
        // Compared through the named temporaries' definitions (`identity`), not by spelling.
        if !identity::is_zero(&found.sub(&Polynomial::constant(expected)), atoms) {
            let found = match found.as_constant() {
                Some(c) => format!("{} = {:?}", blade.name(), c),
                None => format!("an {} coefficient that is not a constant", blade.name()),
            };
            return Err(format!(
                "expected {}, found a value with {found}: the type fixes {} = {:?}; normalise the value \
                 (divide by its {} coefficient) or use a type without a fixed coefficient",
                describe(ty),
                blade.name(),
                expected,
                blade.name(),
            ));
        }
    }
    if let Storage::Point = ty.storage {
        let x = |e: u8| coefficient(NullBlade { euclidean: e, ..NullBlade::SCALAR });
        let square = [1, 2, 4].iter().fold(Polynomial::zero(), |acc, &e| acc.add(&x(e).mul(&x(e), atoms)));
        if !identity::is_zero(&coefficient(NullBlade::INFINITY).sub(&square.scale(Rational::new(1, 2))), atoms) {
            return Err(format!(
                "expected {}, found a value whose einf coefficient is not ½|x|²: it is not a null point \
                 (a sphere of non-zero radius is a DualSphere)",
                describe(ty)
            ));
        }
    }
    Ok(())
}

/// The narrowest named type that holds `value`. `Multivector` is never chosen implicitly:
/// a value that needs all 32 blades is named so with a typed let.
pub fn narrowest(value: &Multivector, atoms: &Atoms) -> Option<&'static NamedType> {
    let mut candidates: Vec<&NamedType> = NAMED_TYPES.iter().filter(|t| !matches!(t.storage, Storage::Dense)).collect();
    candidates.sort_by_key(|t| t.width());
    candidates.into_iter().find(|t| check_fits(t, value, atoms).is_ok())
}

/// The scalar coefficient of a value that must be a scalar (an argument of `sqrt`, `/`, …).
pub fn require_scalar(value: &Multivector, what: &str) -> Result<Polynomial, String> {
    value.as_scalar().ok_or_else(|| {
        format!("{what} needs a scalar, but this value can have the blades {}", list(&blade_names(value)))
    })
}

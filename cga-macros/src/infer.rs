//! Grade inference and type checks. A value's blade set is exactly the set of blades whose
//! symbolic coefficient is not identically zero, so `p ^ p` has no blades at all; these
//! checks turn that set into typed-let errors, scalar-argument errors and the tail's type.

use crate::algebra::Multivector;
use crate::blade::{self, NullBlade};
use crate::polynomial::{Atoms, Polynomial, Rational};
use crate::types::{field_blade, NamedType, Storage, NAMED_TYPES};

/// The blades a value can have, by canonical name (`scalar`, `e1`, `e0inf`, …).
pub fn blade_names(value: &Multivector) -> Vec<String> {
    blade::to_null_basis(value).keys().map(|b| b.name()).collect()
}

fn list(blades: &[String]) -> String {
    if blades.is_empty() {
        "no blades (the value is exactly 0)".to_string()
    } else {
        blades.join(" ")
    }
}

/// `Circle (e23 e31 …)`: a type and the blades it holds.
pub fn describe(ty: &NamedType) -> String {
    let blades: Vec<String> = ty.blades().iter().map(|b| b.name()).collect();
    match ty.storage {
        Storage::Dense => "Multivector (all 32 blades)".to_string(),
        Storage::Point => "Point (e0 = 1, e1 e2 e3, einf = ½|x|²)".to_string(),
        Storage::Blades { fixed, .. } if !fixed.is_empty() => {
            let fixed: Vec<String> = fixed.iter().map(|(b, v)| format!("{b} = {v}")).collect();
            format!("{} ({}; {})", ty.name, fixed.join(", "), blades[fixed.len()..].join(" "))
        }
        _ => format!("{} ({})", ty.name, blades.join(" ")),
    }
}

/// Checks that `value` can be stored in `ty`: no blade outside the type, fixed coefficients
/// exactly their constant, and for `Point`, `einf = ½|x|²`.
pub fn check_fits(ty: &NamedType, value: &Multivector, atoms: &Atoms) -> Result<(), String> {
    let null = blade::to_null_basis(value);
    let allowed = ty.blades();
    let extra: Vec<String> = null.keys().filter(|b| !allowed.contains(b)).map(|b| b.name()).collect();
    if !extra.is_empty() {
        return Err(format!(
            "this value does not fit {}: it can have the blades {}, and {} {} not part of {}",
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
        if found != Polynomial::constant(expected) {
            let found = match found.as_constant() {
                Some(c) => format!("{} = {:?}", blade.name(), c),
                None => format!("an {} coefficient that is not a constant", blade.name()),
            };
            return Err(format!(
                "this value does not fit {}: the type fixes {} = {:?}, and this value has {found}; \
                 normalise it first (divide by its {} coefficient) or use a type without a fixed coefficient",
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
        if coefficient(NullBlade::INFINITY) != square.scale(Rational::new(1, 2)) {
            return Err(format!(
                "this value does not fit {}: its einf coefficient is not ½|x|², so it is not a null point \
                 (a sphere of non-zero radius is a Sphere)",
                describe(ty)
            ));
        }
    }
    Ok(())
}

/// The narrowest named type that holds `value`.
pub fn narrowest(value: &Multivector, atoms: &Atoms) -> Option<&'static NamedType> {
    let mut candidates: Vec<&NamedType> = NAMED_TYPES.iter().collect();
    candidates.sort_by_key(|t| t.width());
    candidates.into_iter().find(|t| check_fits(t, value, atoms).is_ok())
}

/// The scalar coefficient of a value that must be a scalar (an argument of `sqrt`, `/`, …).
pub fn require_scalar(value: &Multivector, what: &str) -> Result<Polynomial, String> {
    value.as_scalar().ok_or_else(|| {
        format!("{what} needs a scalar, but this value can have the blades {}", list(&blade_names(value)))
    })
}

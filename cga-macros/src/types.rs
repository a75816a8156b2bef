//! The named types: the one definition of every type's blade layout. `cga-core`'s structs
//! have exactly these fields (a test of `cga-core` compares them through the macro that
//! lists these layouts, and the oracle tests prove each field means the same blade on both
//! sides).

use crate::algebra::Multivector;
use crate::blade::{self, Lookup, NullBlade};
use crate::polynomial::{Access, Atom, Atoms, Polynomial};
use crate::rational::Rational;

/// How a named type stores its coefficients.
pub enum Storage {
    /// A plain scalar `T`.
    Scalar,
    /// One field per blade (named as the blade, `scalar` for grade 0), plus coefficients
    /// fixed by the type (Gaigen 2's `DualSphere(e0=1, …)`), which have no field.
    Blades { fields: &'static [&'static str], fixed: &'static [(&'static str, i128)] },
    /// A normalised conformal point: fields `x y z` hold `e1 e2 e3`; `e0 = 1` and
    /// `einf = ½|x|²` are implied.
    Point,
    /// All 32 coefficients, `coefficients[mask]` in the orthonormal basis `e1 e2 e3 e4 e5`.
    Dense,
}

/// A named type of the `cga!` language.
pub struct NamedType {
    pub name: &'static str,
    pub storage: Storage,
}

const BIVECTOR: &[&str] = &["e23", "e31", "e12", "e1inf", "e2inf", "e3inf", "e01", "e02", "e03", "e0inf"];
const TRIVECTOR: &[&str] =
    &["e123", "e023", "e031", "e012", "e23inf", "e31inf", "e12inf", "e01inf", "e02inf", "e03inf"];

const fn blades(fields: &'static [&'static str]) -> Storage {
    Storage::Blades { fields, fixed: &[] }
}

/// Every named type, narrowest first: the tail of a block becomes the first one that holds
/// its value. Two pairs share a layout — `PointPair`/`DualCircle` (bivectors) and
/// `Circle`/`DualPointPair` (trivectors) — and there the direct form comes first, so an
/// untyped `a ^ b` of points is a `PointPair` and a dual circle is named with a typed let.
///
/// Naming scheme (Gaigen 2's `c3ga`, the book of Dorst, Fontijne and Mann): a bare name is
/// the direct (OPNS) form, spanned by points with `^`; `Dual…` is the dual (IPNS) form, the
/// vectors it is orthogonal to (`dual(Sphere)` is a `DualSphere`).
pub const NAMED_TYPES: &[NamedType] = &[
    NamedType { name: "Scalar", storage: Storage::Scalar },
    NamedType { name: "Pseudoscalar", storage: blades(&["e0123inf"]) },
    NamedType { name: "DualOriginSphere", storage: blades(&["e0", "einf"]) },
    NamedType { name: "Vector", storage: blades(&["e1", "e2", "e3"]) },
    NamedType { name: "Point", storage: Storage::Point },
    NamedType { name: "Rotor", storage: blades(&["scalar", "e23", "e31", "e12"]) },
    NamedType { name: "Translator", storage: blades(&["scalar", "e1inf", "e2inf", "e3inf"]) },
    NamedType {
        name: "DualSphere",
        storage: Storage::Blades { fields: &["e1", "e2", "e3", "einf"], fixed: &[("e0", 1)] },
    },
    NamedType { name: "DualPlane", storage: blades(&["e1", "e2", "e3", "einf"]) },
    NamedType { name: "FlatPoint", storage: blades(&["e1inf", "e2inf", "e3inf", "e0inf"]) },
    NamedType { name: "DualFlatPoint", storage: blades(&["e123", "e23inf", "e31inf", "e12inf"]) },
    NamedType { name: "Plane", storage: blades(&["e023inf", "e031inf", "e012inf", "e123inf"]) },
    NamedType { name: "ConformalVector", storage: blades(&["e0", "e1", "e2", "e3", "einf"]) },
    NamedType { name: "Sphere", storage: blades(&["e0123", "e023inf", "e031inf", "e012inf", "e123inf"]) },
    NamedType { name: "DualLine", storage: blades(&["e23", "e31", "e12", "e1inf", "e2inf", "e3inf"]) },
    NamedType { name: "Line", storage: blades(&["e01inf", "e02inf", "e03inf", "e23inf", "e31inf", "e12inf"]) },
    NamedType {
        name: "Motor",
        storage: blades(&["scalar", "e23", "e31", "e12", "e1inf", "e2inf", "e3inf", "e123inf"]),
    },
    NamedType { name: "PointPair", storage: blades(BIVECTOR) },
    NamedType { name: "DualCircle", storage: blades(BIVECTOR) },
    NamedType { name: "Circle", storage: blades(TRIVECTOR) },
    NamedType { name: "DualPointPair", storage: blades(TRIVECTOR) },
    NamedType { name: "Multivector", storage: Storage::Dense },
];

pub fn named_type(name: &str) -> Option<&'static NamedType> {
    NAMED_TYPES.iter().find(|t| t.name == name)
}

pub fn scalar_type() -> &'static NamedType {
    &NAMED_TYPES[0]
}

/// A layout field's blade and the sign of its spelling (`e31` is `−e13`).
pub fn field_blade(field: &str) -> (NullBlade, i32) {
    if field == "scalar" {
        return (NullBlade::SCALAR, 1);
    }
    match blade::lookup(field) {
        Lookup::Blade(b) => b.null_blade().expect("layout fields use the null basis"),
        _ => unreachable!("layout field {field} is a blade name"),
    }
}

const POINT_FIELDS: [(&str, u8); 3] = [("x", 1), ("y", 2), ("z", 4)];

impl NamedType {
    /// The struct's field names, in declaration order.
    pub fn fields(&self) -> Vec<String> {
        match self.storage {
            Storage::Scalar => Vec::new(),
            Storage::Blades { fields, .. } => fields.iter().map(|f| f.to_string()).collect(),
            Storage::Point => POINT_FIELDS.iter().map(|(f, _)| f.to_string()).collect(),
            Storage::Dense => vec!["coefficients".to_string()],
        }
    }

    /// The blades this type can hold, fixed ones included.
    pub fn blades(&self) -> Vec<NullBlade> {
        match self.storage {
            Storage::Scalar => vec![NullBlade::SCALAR],
            Storage::Blades { fields, fixed } => {
                let mut blades: Vec<NullBlade> = fixed.iter().map(|(b, _)| field_blade(b).0).collect();
                blades.extend(fields.iter().map(|f| field_blade(f).0));
                blades
            }
            Storage::Point => {
                let mut blades = vec![NullBlade::ORIGIN];
                blades.extend(POINT_FIELDS.iter().map(|&(_, e)| NullBlade { euclidean: e, ..NullBlade::SCALAR }));
                blades.push(NullBlade::INFINITY);
                blades
            }
            Storage::Dense => NullBlade::all().collect(),
        }
    }

    /// The number of stored coefficients (how narrow the type is).
    pub fn width(&self) -> usize {
        match self.storage {
            Storage::Scalar => 1,
            Storage::Blades { fields, .. } => fields.len(),
            Storage::Point => 3,
            Storage::Dense => 32,
        }
    }

    /// The value of a Rust input of this type: one atom per stored coefficient.
    pub fn input_value(&self, param: usize, atoms: &mut Atoms) -> Multivector {
        let mut read = |access| Polynomial::atom(atoms.intern(Atom::Input { param, access }));
        match self.storage {
            Storage::Scalar => Multivector::scalar(read(Access::Whole)),
            Storage::Blades { fields, fixed } => {
                let mut coefficients: Vec<(NullBlade, Polynomial)> = fixed
                    .iter()
                    .map(|&(b, value)| {
                        let (blade, sign) = field_blade(b);
                        (blade, Polynomial::constant(Rational::integer(value * sign as i128)))
                    })
                    .collect();
                for field in fields {
                    let (blade, sign) = field_blade(field);
                    let value = read(Access::Field(field));
                    coefficients.push((blade, if sign < 0 { value.neg() } else { value }));
                }
                blade::from_null_basis(coefficients)
            }
            Storage::Point => {
                let coordinates: Vec<Polynomial> = POINT_FIELDS.iter().map(|(f, _)| read(Access::Field(f))).collect();
                blade::up(&coordinates, atoms)
            }
            Storage::Dense => Multivector::from_terms((0u8..32).map(|mask| (mask, read(Access::Index(mask))))),
        }
    }

    /// The coefficient to store in each field of this type for `value`, which must fit the
    /// type: hold none of the other blades, and the fixed coefficients exactly.
    pub fn output_fields(&self, value: &Multivector) -> Vec<Polynomial> {
        let null = blade::to_null_basis(value);
        let get = |blade: NullBlade| null.get(&blade).cloned().unwrap_or_default();
        match self.storage {
            Storage::Scalar => vec![value.coefficient(0)],
            Storage::Blades { fields, .. } => fields
                .iter()
                .map(|f| {
                    let (blade, sign) = field_blade(f);
                    if sign < 0 {
                        get(blade).neg()
                    } else {
                        get(blade)
                    }
                })
                .collect(),
            Storage::Point => {
                POINT_FIELDS.iter().map(|&(_, e)| get(NullBlade { euclidean: e, ..NullBlade::SCALAR })).collect()
            }
            Storage::Dense => (0u8..32).map(|mask| value.coefficient(mask)).collect(),
        }
    }
}

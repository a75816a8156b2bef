//! The named types: the one definition of every type's blade layout. `cga-core`'s structs
//! have exactly these fields (a test compares them through [`crate::__layouts`] and the oracle
//! tests prove each field means the same blade on both sides).

use crate::algebra::Multivector;
use crate::blade::{self, Lookup, NullBlade};
use crate::polynomial::{Access, Atom, Atoms, Polynomial, Rational};

/// How a named type stores its coefficients.
pub enum Storage {
    /// A plain scalar `T`.
    Scalar,
    /// One field per blade (named as the blade, `scalar` for grade 0), plus coefficients
    /// fixed by the type (Gaigen 2's `Sphere(e0=1, …)`), which have no field.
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

/// Every named type, narrowest first: the tail of a block becomes the first one that holds
/// its value. `Circle` and `PointPair` share a layout; an untyped tail picks `Circle`.
pub const NAMED_TYPES: &[NamedType] = &[
    NamedType { name: "Scalar", storage: Storage::Scalar },
    NamedType { name: "Pseudoscalar", storage: Storage::Blades { fields: &["e0123inf"], fixed: &[] } },
    NamedType { name: "OriginSphere", storage: Storage::Blades { fields: &["e0", "einf"], fixed: &[] } },
    NamedType { name: "Vector", storage: Storage::Blades { fields: &["e1", "e2", "e3"], fixed: &[] } },
    NamedType { name: "Point", storage: Storage::Point },
    NamedType { name: "Rotor", storage: Storage::Blades { fields: &["scalar", "e23", "e31", "e12"], fixed: &[] } },
    NamedType {
        name: "Translator",
        storage: Storage::Blades { fields: &["scalar", "e1inf", "e2inf", "e3inf"], fixed: &[] },
    },
    NamedType { name: "Sphere", storage: Storage::Blades { fields: &["e1", "e2", "e3", "einf"], fixed: &[("e0", 1)] } },
    NamedType { name: "Plane", storage: Storage::Blades { fields: &["e1", "e2", "e3", "einf"], fixed: &[] } },
    NamedType {
        name: "Line",
        storage: Storage::Blades { fields: &["e23", "e31", "e12", "e1inf", "e2inf", "e3inf"], fixed: &[] },
    },
    NamedType {
        name: "Motor",
        storage: Storage::Blades {
            fields: &["scalar", "e23", "e31", "e12", "e1inf", "e2inf", "e3inf", "e123inf"],
            fixed: &[],
        },
    },
    NamedType { name: "Circle", storage: Storage::Blades { fields: BIVECTOR, fixed: &[] } },
    NamedType { name: "PointPair", storage: Storage::Blades { fields: BIVECTOR, fixed: &[] } },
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
                crate::expand::up(&coordinates, atoms)
            }
            Storage::Dense => Multivector::from_terms((0u8..32).map(|mask| (mask, read(Access::Index(mask))))),
        }
    }

    /// The coefficient to store in each field of this type for `value`, which must fit the
    /// type (see [`crate::infer::check_fits`]).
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

//! Every operator and function of `cga!`, on every pair of named types, against the dense
//! reference `Multivector` (run-time bitmask products written independently of the macro):
//! the same numbers to 1e-12 in f64.

use cga_core::{
    cga, Circle, ConformalVector, DualCircle, DualFlatPoint, DualLine, DualOriginSphere, DualPlane, DualPointPair,
    DualSphere, FlatPoint, Line, Motor, Multivector, Plane, Point, PointPair, Pseudoscalar, Rotor, Sphere, Translator,
    Vector,
};
use cga_tests::{assert_close, Sample};
use proptest::collection::vec;
use proptest::test_runner::{Config, TestRunner};

const TOLERANCE: f64 = 1e-12;

fn runner() -> TestRunner {
    TestRunner::new(Config { cases: 48, failure_persistence: None, ..Config::default() })
}

/// Runs one property: `case` turns 64 random coefficients into (`cga!` result, reference).
/// Not generic, so the 700 tests below share one compiled test runner.
/// `cga!`'s result and the reference's, for one set of random coefficients.
type Case<'a> = &'a dyn Fn(&[f64]) -> (Multivector<f64>, Multivector<f64>);

fn check(case: Case) {
    runner()
        .run(&vec(-2.0..2.0f64, 64), |values| {
            let (actual, expected) = case(&values);
            assert_close(&actual, &expected, TOLERANCE);
            Ok(())
        })
        .unwrap();
}

fn check_binary<A: Sample, B: Sample>(
    through_cga: impl Fn(A, B) -> Multivector<f64>,
    reference: impl Fn(Multivector<f64>, Multivector<f64>) -> Multivector<f64>,
) {
    check(&|values| {
        let (a, b) = (A::sample(&values[..32]), B::sample(&values[32..]));
        (through_cga(a, b), reference(a.into(), b.into()))
    });
}

fn check_unary<A: Sample>(
    through_cga: impl Fn(A) -> Multivector<f64>,
    reference: impl Fn(Multivector<f64>) -> Multivector<f64>,
) {
    check(&|values| {
        let a = A::sample(values);
        (through_cga(a), reference(a.into()))
    });
}

/// One test module per operator, one per left type, one test per right type.
macro_rules! binary_operator {
    ($module:ident $op:tt $types:tt) => {
        mod $module {
            use super::*;
            binary_operator!(@rows $op $types $types);
        }
    };
    (@rows $op:tt [$($a:ident: $ta:ty = $ca:ident),*] $types:tt) => {
        $(
            mod $a {
                use super::*;
                binary_operator!(@row $op $ta = $ca; $types);
            }
        )*
    };
    (@row $op:tt $ta:ty = $ca:ident; [$($b:ident: $tb:ty = $cb:ident),*]) => {
        $(
            #[test]
            fn $b() {
                check_binary::<$ta, $tb>(
                    |a, b| cga! { let a: $ca = a; let b: $cb = b; let r: Multivector = a $op b; r },
                    |a, b| a $op b,
                );
            }
        )*
    };
}

/// Every named type but `Scalar` (the meet of a scalar is a compile error), as the rows
/// `name: Rust type = cga! type` that the test macros take.
macro_rules! types_but_scalar {
    ($callback:ident $($args:tt)*) => {
        types_but_scalar_and_point!(with_point ($callback $($args)*));
    };
}

/// Every named type but `Scalar` and `Point` (whose norm is exactly 0: `normalize` of it is a
/// compile error).
macro_rules! types_but_scalar_and_point {
    ($callback:ident $($args:tt)*) => {
        $callback!($($args)* [
            vector: Vector<f64> = Vector,
            conformal_vector: ConformalVector<f64> = ConformalVector,
            dual_sphere: DualSphere<f64> = DualSphere,
            dual_origin_sphere: DualOriginSphere<f64> = DualOriginSphere,
            dual_plane: DualPlane<f64> = DualPlane,
            dual_line: DualLine<f64> = DualLine,
            dual_circle: DualCircle<f64> = DualCircle,
            dual_point_pair: DualPointPair<f64> = DualPointPair,
            dual_flat_point: DualFlatPoint<f64> = DualFlatPoint,
            sphere: Sphere<f64> = Sphere,
            plane: Plane<f64> = Plane,
            line: Line<f64> = Line,
            circle: Circle<f64> = Circle,
            point_pair: PointPair<f64> = PointPair,
            flat_point: FlatPoint<f64> = FlatPoint,
            rotor: Rotor<f64> = Rotor,
            translator: Translator<f64> = Translator,
            motor: Motor<f64> = Motor,
            pseudoscalar: Pseudoscalar<f64> = Pseudoscalar,
            multivector: Multivector<f64> = Multivector
        ]);
    };
}

/// Every named type.
macro_rules! all_types {
    ($callback:ident $($args:tt)*) => {
        types_but_scalar!(with_scalar ($callback $($args)*));
    };
}

/// `Point`'s row, then `rows`.
macro_rules! with_point {
    (($callback:ident $($args:tt)*) [$($rows:tt)*]) => {
        $callback!($($args)* [point: Point<f64> = Point, $($rows)*]);
    };
}

/// `Scalar`'s row, then `rows`.
macro_rules! with_scalar {
    (($callback:ident $($args:tt)*) [$($rows:tt)*]) => {
        $callback!($($args)* [scalar: f64 = Scalar, $($rows)*]);
    };
}

all_types!(binary_operator add +);
all_types!(binary_operator subtract -);
all_types!(binary_operator geometric *);
all_types!(binary_operator outer ^);
all_types!(binary_operator left_contraction <<);
all_types!(binary_operator right_contraction >>);
all_types!(binary_operator inner |);
types_but_scalar!(binary_operator meet &);

/// The functions that take any type, per type.
macro_rules! unary_functions {
    ([$($a:ident: $ta:ty = $ca:ident),*]) => {
        $(
            mod $a {
                use super::*;

                #[test]
                fn dual() {
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = dual(a); r }, |a| a.dual());
                }

                #[test]
                fn undual() {
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = undual(a); r }, |a| a.undual());
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = undual(dual(a)); r }, |a| a);
                }

                #[test]
                fn reverse() {
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = reverse(a); r }, |a| a.reverse());
                }

                #[test]
                fn negate() {
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = -a; r }, |a| -a);
                }

                #[test]
                fn grade() {
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 0); r }, |a| a.grade(0));
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 1); r }, |a| a.grade(1));
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 2); r }, |a| a.grade(2));
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 3); r }, |a| a.grade(3));
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 4); r }, |a| a.grade(4));
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 5); r }, |a| a.grade(5));
                    check_unary::<$ta>(
                        |a| cga! { let a: $ca = a; let r: Multivector = grade(a, 0, 2, 4); r },
                        |a| a.grade(0) + a.grade(2) + a.grade(4),
                    );
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = grade(a, 3, 1); r }, |a| a.grade(1) + a.grade(3));
                }

                #[test]
                fn scalar() {
                    check_unary::<$ta>(|a| cga! { let a: $ca = a; let r: Multivector = scalar(a); r }, |a| a.grade(0));
                }

                #[test]
                fn norm() {
                    // Squared, because the reference's roundoff in a null `a ~a` (1e-16) becomes
                    // 1e-8 under the square root, where `cga!` knows the exact 0.
                    check_unary::<$ta>(
                        |a| {
                            let n: f64 = cga! { let a: $ca = a; norm(a) };
                            assert!(n >= 0.0);
                            Multivector::scalar(n * n)
                        },
                        |a| Multivector::scalar(a.geometric(&a.reverse()).scalar_part().abs()),
                    );
                }

                #[test]
                fn divide_by_scalar() {
                    check_unary::<$ta>(
                        |a| {
                            let s = 0.75;
                            cga! { let a: $ca = a; let r: Multivector = a / (s * s + 1.0); r }
                        },
                        |a| a.scale(1.0 / (0.75 * 0.75 + 1.0)),
                    );
                }
            }
        )*
    };
}

mod unary {
    use super::*;
    all_types!(unary_functions);
}

/// `normalize(x) = x / norm(x)`, for the types whose values are not all null (a `Point`'s
/// norm is exactly 0: a compile error). Against `x` scaled by `cga!`'s own norm: where
/// `⟨x ~x⟩₀` nearly cancels (the metric is indefinite), two ways of computing it differ by
/// more than the tolerance, and that is `norm`'s test, not this one.
macro_rules! normalize {
    ([$($a:ident: $ta:ty = $ca:ident),*]) => {
        $(
            #[test]
            fn $a() {
                check_unary::<$ta>(
                    |a| {
                        let n: f64 = cga! { let a: $ca = a; norm(a) };
                        let r: Multivector<f64> = cga! { let a: $ca = a; let r: Multivector = normalize(a); r };
                        r.scale(n)
                    },
                    |a| a,
                );
            }
        )*
    };
}

mod normalize {
    use super::*;
    types_but_scalar_and_point!(with_scalar(normalize));
}

/// The types whose values are all blades or versors (`v ~v` a scalar for every value), as rows
/// for `inverse`, `sandwich`, `project` and `reject`; `Point` joins them for `sandwich` only
/// (its `v ~v` is exactly 0: it has no inverse).
macro_rules! versors {
    ($callback:ident $($args:tt)*) => {
        $callback!($($args)* [
            scalar: f64 = Scalar,
            vector: Vector<f64> = Vector,
            conformal_vector: ConformalVector<f64> = ConformalVector,
            dual_sphere: DualSphere<f64> = DualSphere,
            dual_origin_sphere: DualOriginSphere<f64> = DualOriginSphere,
            dual_plane: DualPlane<f64> = DualPlane,
            dual_flat_point: DualFlatPoint<f64> = DualFlatPoint,
            sphere: Sphere<f64> = Sphere,
            plane: Plane<f64> = Plane,
            flat_point: FlatPoint<f64> = FlatPoint,
            rotor: Rotor<f64> = Rotor,
            translator: Translator<f64> = Translator,
            pseudoscalar: Pseudoscalar<f64> = Pseudoscalar
        ]);
    };
}

/// `inverse` for the types whose values are all blades or versors, on the samples where it
/// is well conditioned: `|⟨x ~x⟩₀| ≥ 0.05 · Σ xᵢ²`. Nearer a null value the inverse's size
/// makes any two evaluations differ by more than the tolerance (the metric is indefinite, so
/// a random sample lands there now and then), and that is roundoff, not a wrong inverse.
macro_rules! inverse {
    ([$($a:ident: $ta:ty = $ca:ident),*]) => {
        mod inverse {
            use super::*;

            fn well_conditioned(a: &Multivector<f64>) -> bool {
                let size: f64 = a.coefficients.iter().map(|c| c * c).sum();
                a.geometric(&a.reverse()).scalar_part().abs() >= 0.05 * size
            }

            $(
                #[test]
                fn $a() {
                    check(&|values| {
                        let a = <$ta as Sample>::sample(values);
                        let reference: Multivector<f64> = a.into();
                        if !well_conditioned(&reference) {
                            return (reference, reference);
                        }
                        let inverse: Multivector<f64> = cga! { let a: $ca = a; let r: Multivector = inverse(a); r };
                        (inverse, reference.inverse())
                    });
                    // And it is an inverse: a * inverse(a) = 1.
                    check(&|values| {
                        let a = <$ta as Sample>::sample(values);
                        if !well_conditioned(&a.into()) {
                            return (Multivector::scalar(1.0), Multivector::scalar(1.0));
                        }
                        (cga! { let a: $ca = a; let r: Multivector = a * inverse(a); r }, Multivector::scalar(1.0))
                    });
                }
            )*
        }
    };
}

versors!(inverse);

mod scalar_functions {
    use super::*;

    fn check(through_cga: impl Fn(f64) -> f64, reference: impl Fn(f64) -> f64) {
        check_unary::<f64>(
            |s| Multivector::scalar(through_cga(s)),
            |s| Multivector::scalar(reference(s.scalar_part())),
        );
    }

    #[test]
    fn sqrt_of_abs() {
        check(|s| cga! { sqrt(abs(s)) }, |s| s.abs().sqrt());
    }

    #[test]
    fn abs() {
        check(|s| cga! { abs(s) }, f64::abs);
    }

    #[test]
    fn signum() {
        check(|s| cga! { signum(s) }, f64::signum);
    }

    #[test]
    fn sin_and_cos() {
        check(|s| cga! { sin(s) }, f64::sin);
        check(|s| cga! { cos(s) }, f64::cos);
        check(|s| cga! { sin(s) * sin(s) + cos(s) * cos(s) }, |_| 1.0);
    }

    #[test]
    fn up_of_coordinates_and_of_a_vector() {
        check_unary::<Vector<f64>>(
            |v| {
                let (x, y, z) = (v.e1, v.e2, v.e3);
                cga! { let p: Multivector = up(x, y, z); p }
            },
            |v| Multivector::up(v.coefficients[1], v.coefficients[2], v.coefficients[4]),
        );
        check_unary::<Vector<f64>>(
            |v| cga! { let v: Vector = v; let p: Multivector = up(v); p },
            |v| Multivector::up(v.coefficients[1], v.coefficients[2], v.coefficients[4]),
        );
    }
}

mod added_functions {
    use super::*;

    #[test]
    fn max_and_min() {
        check_unary::<f64>(
            |s| Multivector::scalar(cga! { max(s, 0.25) }),
            |s| Multivector::scalar(s.scalar_part().max(0.25)),
        );
        check_unary::<f64>(
            |s| Multivector::scalar(cga! { min(s, 0.25) }),
            |s| Multivector::scalar(s.scalar_part().min(0.25)),
        );
    }

    #[test]
    fn select() {
        check_unary::<Vector<f64>>(
            |v| {
                let (c, a, b) = (v.e1, v.e2, v.e3);
                Multivector::scalar(cga! { select(c, a * a, b - a) })
            },
            |v| {
                let (c, a, b) = (v.coefficients[1], v.coefficients[2], v.coefficients[4]);
                Multivector::scalar(if c >= 0.0 { a * a } else { b - a })
            },
        );
        // Multivector branches are chosen blade by blade.
        check(&|values| {
            let (c, r) = (DualCircle::<f64>::sample(&values[..32]), Rotor::<f64>::sample(&values[32..]));
            let s = c.e01;
            let through: Multivector<f64> =
                cga! { let c: DualCircle = c; let r: Rotor = r; let m: Multivector = select(s, c * r, r); m };
            let (c, r) = (Multivector::from(c), Multivector::from(r));
            (through, if s >= 0.0 { c * r } else { r })
        });
        // A constant condition picks its branch at compile time; -0 counts as non-negative.
        let (a, b) = (1.0f64, 2.0);
        assert_eq!(cga! { select(-0.0, a, b) + select(-1.0, a, b) }, 3.0);
    }

    #[test]
    fn cut_changes_no_value() {
        check_unary::<DualCircle<f64>>(
            |c| cga! { let c: DualCircle = c; let m: Multivector = cut(c * c) + c; m },
            |c| c * c + c,
        );
    }

    #[test]
    fn down_is_the_euclidean_position() {
        check_unary::<DualSphere<f64>>(
            |s| {
                let (x, y, z) = (s.e1, s.e2, s.e3);
                cga! { let w = 2.5 * up(x, y, z); let v: Multivector = down(w); v }
            },
            |s| Multivector::vector(s.coefficients[1], s.coefficients[2], s.coefficients[4]),
        );
    }
}

mod unit_facts {
    use super::*;

    #[test]
    fn unit_vectors_give_the_same_numbers_with_their_fact() {
        check_unary::<Vector<f64>>(
            |v| {
                let v = glam::DVec3::new(v.e1, v.e2, v.e3).normalize();
                let (x, y, z) = (v.x, v.y, v.z);
                cga! { let n = unit(x * e1 + y * e2 + z * e3); let m: Multivector = n * n * e1 + (n ^ e12) * n + dual(up(n)); m }
            },
            |v| {
                let n = glam::DVec3::new(v.coefficients[1], v.coefficients[2], v.coefficients[4]).normalize();
                let n = Multivector::vector(n.x, n.y, n.z);
                n * n * Multivector::blade("e1").unwrap()
                    + (n ^ Multivector::blade("e12").unwrap()) * n
                    + Multivector::up(n.coefficients[1], n.coefficients[2], n.coefficients[4]).dual()
            },
        );
    }

    #[test]
    fn unit_with_a_radius() {
        check_unary::<Vector<f64>>(
            |v| {
                let v = glam::DVec3::new(v.e1, v.e2, v.e3).normalize() * 1.7;
                let (x, y, z, r) = (v.x, v.y, v.z, 1.7);
                cga! { let p = unit(cut(x * e1 + y * e2 + z * e3), r); let m: Multivector = p * p + up(p); m }
            },
            |v| {
                let p = glam::DVec3::new(v.coefficients[1], v.coefficients[2], v.coefficients[4]).normalize() * 1.7;
                let p = Multivector::vector(p.x, p.y, p.z);
                p * p + Multivector::up(p.coefficients[1], p.coefficients[2], p.coefficients[4])
            },
        );
    }
}

/// `exp` of a motion bivector — a `DualLine`'s layout, `e23 e31 e12` and `e1inf e2inf e3inf` — and
/// of a Euclidean one (a `Rotor`'s bivector part) and a pure translation, against the dense
/// reference's Taylor series; also at small angles, where the closed form's series take over.
mod exp {
    use super::*;

    #[test]
    fn of_a_motion_bivector() {
        check_unary::<DualLine<f64>>(|b| cga! { let b: DualLine = b; let r: Multivector = exp(b); r }, |b| b.exp());
    }

    #[test]
    fn of_a_small_motion_bivector() {
        check_unary::<DualLine<f64>>(
            |b| {
                let b = DualLine { e23: 0.01 * b.e23, e31: 0.02 * b.e31, e12: 0.03 * b.e12, ..b };
                cga! { let b: DualLine = b; let r: Multivector = exp(b); r }
            },
            |b| {
                let mut m = b;
                for (mask, factor) in [(0b110, 0.01), (0b101, 0.02), (0b011, 0.03)] {
                    m.coefficients[mask] *= factor;
                }
                m.exp()
            },
        );
    }

    /// Any bivector: all ten blades (`DualCircle`'s layout), e0 parts included — boosts,
    /// dilations, transversions and their combinations with rotations and translations.
    #[test]
    fn of_any_bivector() {
        check_unary::<DualCircle<f64>>(|b| cga! { let b: DualCircle = b; let r: Multivector = exp(b); r }, |b| b.exp());
        check_unary::<PointPair<f64>>(
            |b| {
                let b = scaled(b, 0.05);
                cga! { let b: PointPair = b; let r: Multivector = exp(b); r }
            },
            |b| b.scale(0.05).exp(),
        );
    }

    /// Values of a general bivector's layout that are special at run time: a pure
    /// translation (σ = W² = 0, where the decomposition would divide 0 by 0), a rotation and a
    /// boost of equal size (σ = 0), a tiny bivector, and one part nearly null.
    #[test]
    fn of_bivectors_special_at_run_time() {
        let zero = DualCircle::<f64>::default();
        for b in [
            DualCircle { e1inf: 0.3, e2inf: -1.2, e3inf: 0.5, ..zero },
            DualCircle { e12: 0.8, e0inf: 0.8, ..zero },
            DualCircle { e12: 0.8, e03: 0.8, ..zero },
            DualCircle { e23: 1e-9, e01: -2e-9, e0inf: 3e-9, e2inf: 1e-9, ..zero },
            DualCircle { e12: 1.1, e3inf: 0.7, e0inf: 1e-9, ..zero },
            zero,
        ] {
            let through_cga: Multivector<f64> = cga! { let b: DualCircle = b; let r: Multivector = exp(b); r };
            cga_tests::assert_close(&through_cga, &Multivector::from(b).exp(), 1e-13);
        }
    }

    fn scaled(b: PointPair<f64>, k: f64) -> PointPair<f64> {
        let c = [b.e23, b.e31, b.e12, b.e1inf, b.e2inf, b.e3inf, b.e01, b.e02, b.e03, b.e0inf].map(|c| c * k);
        PointPair {
            e23: c[0],
            e31: c[1],
            e12: c[2],
            e1inf: c[3],
            e2inf: c[4],
            e3inf: c[5],
            e01: c[6],
            e02: c[7],
            e03: c[8],
            e0inf: c[9],
        }
    }

    /// Simple bivectors with e0 parts: a dilation `t e0inf` (λ = t² > 0: cosh, sinh), a
    /// transversion `e0 ∧ a` (λ = 0), a boost-like `e1 ∧ e0inf`-free mix `a e01 + t e0inf`.
    #[test]
    fn of_a_dilation_a_transversion_and_a_boost() {
        check_unary::<Vector<f64>>(
            |v| {
                let t = v.e1;
                cga! { let r: Multivector = exp(t * e0inf); r }
            },
            |v| (Multivector::<f64>::blade("e0inf").unwrap().scale(v.coefficients[1])).exp(),
        );
        check_unary::<Vector<f64>>(
            |v| cga! { let v: Vector = v; let r: Multivector = exp(e0 ^ v); r },
            |v| (Multivector::<f64>::blade("e0").unwrap() ^ v).exp(),
        );
        check_unary::<Vector<f64>>(
            |v| {
                let (a, t) = (v.e1, v.e2);
                cga! { let r: Multivector = exp(a * e01 + t * e0inf); r }
            },
            |v| {
                let b = |n| Multivector::<f64>::blade(n).unwrap();
                (b("e01").scale(v.coefficients[1]) + b("e0inf").scale(v.coefficients[2])).exp()
            },
        );
    }

    /// A rotation and a dilation together (a loxodrome's generator, two parts of non-zero
    /// square), also near equal squares, where the limit formula takes over; and a double
    /// rotation by equal angles, exactly there.
    #[test]
    fn of_a_rotation_with_a_dilation() {
        check_unary::<Vector<f64>>(
            |v| {
                let (a, t) = (v.e1, v.e2);
                cga! { let r: Multivector = exp(a * e12 + t * e0inf); r }
            },
            |v| {
                let b = |n| Multivector::<f64>::blade(n).unwrap();
                (b("e12").scale(v.coefficients[1]) + b("e0inf").scale(v.coefficients[2])).exp()
            },
        );
        // Across the band where the two angles nearly agree, to an isoclinic rotation: no
        // division by their difference, so full precision throughout.
        let b = |n| Multivector::<f64>::blade(n).unwrap();
        for angle in [0.01, 0.7, 1.3, 3.0] {
            for step in 0..=200 {
                let other = angle * (1.0 + 1e-10 * 1.1f64.powi(step));
                let through_cga: Multivector<f64> = cga! { let r: Multivector = exp(angle * e12 + other * e34); r };
                let reference = (b("e12").scale(angle) + b("e34").scale(other)).exp();
                cga_tests::assert_close(&through_cga, &reference, 1e-13);
                let (a, o) = (angle as f32, other as f32);
                let single: Multivector<f32> = cga! { let r: Multivector = exp(a * e12 + o * e34); r };
                let reference = (b("e12").scale(a.into()) + b("e34").scale(o.into())).exp();
                for (x, e) in single.coefficients.iter().zip(&reference.coefficients) {
                    assert!((f64::from(*x) - e).abs() <= 1e-6 * (1.0 + e.abs()), "{angle} {other}: {x} vs {e}");
                }
            }
        }
    }

    #[test]
    fn of_a_scalar() {
        check_unary::<f64>(|s| Multivector::scalar(cga! { exp(s) }), |s| Multivector::scalar(s.scalar_part().exp()));
    }

    #[test]
    fn of_a_rotation_and_of_a_translation() {
        check_unary::<Vector<f64>>(
            |v| cga! { let v: Vector = v; let r: Multivector = exp(scalar(v << e1) * e12 + scalar(v << e2) * e31); r },
            |v| {
                let b = |n| Multivector::<f64>::blade(n).unwrap();
                (b("e12").scale(v.coefficients[1]) + b("e31").scale(v.coefficients[2])).exp()
            },
        );
        check_unary::<Vector<f64>>(
            |v| cga! { let v: Vector = v; let r: Multivector = exp(0.5 * einf ^ v); r },
            |v| (Multivector::<f64>::blade("einf").unwrap() ^ v).scale(0.5).exp(),
        );
    }
}

/// One test module per left type, one test per right type, of a built-in function of two
/// values against `reference`.
macro_rules! binary_function {
    ($function:ident $reference:tt [$($a:ident: $ta:ty = $ca:ident),*] $types:tt) => {
        $(
            mod $a {
                use super::*;
                binary_function!(@row $function $reference $ta = $ca; $types);
            }
        )*
    };
    (@row $function:ident $reference:tt $ta:ty = $ca:ident; [$($b:ident: $tb:ty = $cb:ident),*]) => {
        $(
            #[test]
            fn $b() {
                check_binary::<$ta, $tb>(
                    |a, b| cga! { let a: $ca = a; let b: $cb = b; let r: Multivector = $function(a, b); r },
                    $reference,
                );
            }
        )*
    };
}

/// `commutator(a, b) = ½(a b − b a)` of the blade and versor types with every type (the
/// identities test it on general bivectors): built on the geometric product, which is
/// checked on every pair above.
mod commutator {
    use super::*;

    macro_rules! by_every_type {
        ([$($left:tt)*] [$($rows:tt)*]) => {
            binary_function!(commutator (|a: Multivector<f64>, b: Multivector<f64>| (a * b - b * a).scale(0.5)) [$($left)*] [$($rows)*]);
        };
    }

    macro_rules! commutator_rows {
        ([$($left:tt)*]) => {
            all_types!(by_every_type [$($left)*]);
        };
    }

    versors!(commutator_rows);
}

/// `sandwich(v, x) = v x ~v` of every versor type by every type, against the reference's two
/// geometric products: the grades the macro drops are the reference's zeros.
mod sandwich {
    use super::*;

    macro_rules! by_every_type {
        ([$($versors:tt)*] [$($rows:tt)*]) => {
            binary_function!(sandwich (|v: Multivector<f64>, x: Multivector<f64>| v * x * v.reverse()) [$($versors)*] [$($rows)*]);
        };
    }

    macro_rules! sandwich_rows {
        ([$($versors:tt)*]) => {
            all_types!(by_every_type [$($versors)*]);
        };
    }

    versors!(with_point(sandwich_rows));

    /// `1 + e123` has `v ~v = 2` but mixes parities and is no versor (it takes `e4` to grade
    /// 4): the product is kept whole.
    #[test]
    fn of_mixed_parity_is_the_whole_product() {
        check_unary::<Vector<f64>>(
            |x| {
                let s = x.e1;
                cga! { let x: Vector = x; let r: Multivector = sandwich(s + e123, x + e4); r }
            },
            |x| {
                let v = Multivector::scalar(x.coefficients[1]) + Multivector::blade("e123").unwrap();
                v * (x + Multivector::blade("e4").unwrap()) * v.reverse()
            },
        );
    }
}

/// `project(a, b) = (a ⌋ b) ⌋ b⁻¹` and `reject(a, b) = a − project(a, b)` of every type onto
/// every invertible type, on the samples where `b⁻¹` is well conditioned (as for `inverse`).
mod project_and_reject {
    use super::*;

    fn well_conditioned(b: &Multivector<f64>) -> bool {
        let size: f64 = b.coefficients.iter().map(|c| c * c).sum();
        b.geometric(&b.reverse()).scalar_part().abs() >= 0.05 * size
    }

    fn projection(a: Multivector<f64>, b: Multivector<f64>) -> Multivector<f64> {
        (a << b) << b.inverse()
    }

    macro_rules! onto {
        ([$($a:ident: $ta:ty = $ca:ident),*] $types:tt) => {
            $(
                mod $a {
                    use super::*;
                    onto!(@row $ta = $ca; $types);
                }
            )*
        };
        (@row $ta:ty = $ca:ident; [$($b:ident: $tb:ty = $cb:ident),*]) => {
            $(
                #[test]
                fn $b() {
                    check(&|values| {
                        let (a, b) = (<$ta as Sample>::sample(&values[..32]), <$tb as Sample>::sample(&values[32..]));
                        if !well_conditioned(&b.into()) {
                            return (Multivector::zero(), Multivector::zero());
                        }
                        let (projected, rejected): (Multivector<f64>, Multivector<f64>) = cga! {
                            let a: $ca = a;
                            let b: $cb = b;
                            let p: Multivector = project(a, b);
                            let r: Multivector = reject(a, b);
                            (p, r)
                        };
                        let (a, b) = (Multivector::from(a), Multivector::from(b));
                        assert_close(&rejected, &(a - projection(a, b)), TOLERANCE);
                        (projected, projection(a, b))
                    });
                }
            )*
        };
    }

    macro_rules! onto_every_versor {
        ([$($rows:tt)*]) => {
            versors!(onto [$($rows)*]);
        };
    }

    all_types!(onto_every_versor);
}

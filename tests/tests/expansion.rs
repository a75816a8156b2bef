//! What `cga!` expands to: straight-line scalar code with the zero terms gone, inspected
//! through `cga_expansion!` (the same pipeline as `cga!`, returned as data).

use cga_core::{cga, cga_expansion, DualCircle, Expansion, Multivector};

/// The paper's first lines: the elbow circle as the meet of two spheres.
const ELBOW_CIRCLE: Expansion = cga_expansion! {
    let pw = up(pwx, pwy, pwz);
    let s1: DualSphere = pw - 0.5 * l2 * l2 * einf;
    let s2: DualOriginSphere = e0 - 0.5 * l1 * l1 * einf;
    let c_e: DualCircle = s1 ^ s2;
    c_e
};

fn assert_scalar_only(expansion: &Expansion) {
    let lines: Vec<&str> = expansion.source.lines().collect();
    let (value, statements) = lines.split_last().expect("a value line");
    for statement in statements {
        assert!(statement.starts_with("let t"), "not a scalar let: {statement}");
        assert!(!statement.contains('['), "an array in: {statement}");
    }
    for forbidden in ["Multivector", "for ", "while ", "loop", "coefficients", "fn ", ".iter"] {
        assert!(!expansion.source.contains(forbidden), "`{forbidden}` in the expansion:\n{}", expansion.source);
    }
    assert!(value.starts_with("::cga_core::DualCircle {"), "{value}");
}

#[test]
fn the_elbow_circle_expands_to_scalar_lets_and_one_struct_literal() {
    assert_scalar_only(&ELBOW_CIRCLE);
}

#[test]
fn the_elbow_circle_has_no_euclidean_bivector_and_costs_a_handful_of_operations() {
    // s2 has no Euclidean part, so e23 e31 e12 of s1 ^ s2 are exactly zero: constants, not
    // sums that happen to cancel at run time.
    for blade in ["e23", "e31", "e12"] {
        assert!(ELBOW_CIRCLE.source.contains(&format!("{blade}: T::from_f64(0.0)")), "{}", ELBOW_CIRCLE.source);
    }
    let ops = ELBOW_CIRCLE.operations;
    // |pw|² (3 mul, 2 add), L1², L2², and the products with pw: a dense product would need
    // 5 × 5 = 25 blade products per output blade.
    assert!(ops.multiplications <= 12, "{ops:?}\n{}", ELBOW_CIRCLE.source);
    assert!(ops.additions <= 6, "{ops:?}");
    assert_eq!((ops.divisions, ops.square_roots, ops.trigonometric), (0, 0, 0));
}

#[test]
fn cancellations_across_operations_are_found_exactly() {
    let inner = cga_expansion! { let p = up(x, y, z); p << p };
    assert_eq!(inner.source, "T::from_f64(0.0)");
    let outer = cga_expansion! { let p = up(x, y, z); p ^ p };
    assert_eq!(outer.source, "T::from_f64(0.0)");
    // √a·√a = a and sin² + cos² = 1.
    let facts = cga_expansion! { sqrt(a) * sqrt(a) + sin(b) * sin(b) + cos(b) * cos(b) };
    assert_eq!(facts.source, "T::from_f64(1.0) + a");
    // A rotor's sandwich of a vector through the origin line stays a vector (grade 3 cancels).
    let sandwich = cga_expansion! { let r: Rotor = r; let v: Vector = v; let w: Vector = r * v * reverse(r); w };
    assert!(sandwich.source.ends_with('}'));
}

#[test]
fn common_subexpressions_are_computed_once() {
    // |x|² appears in every einf-carrying coefficient; it is one temporary.
    let twice = cga_expansion! { let p = up(x, y, z); let q: DualSphere = p - 0.5 * r * einf; (p, q) };
    let squares = twice.source.matches("x * x").count();
    assert_eq!(squares, 1, "{}", twice.source);
}

#[test]
fn sums_sharing_a_factor_are_factored() {
    // a c + a d + b c + b d = (a + b)(c + d): one product, not four.
    let product = cga_expansion! { a * c + a * d + b * c + b * d };
    assert_eq!((product.operations.multiplications, product.operations.additions), (1, 2), "{}", product.source);
    // A scale common to several sums is one product: √x/y appears in all three coordinates.
    let scaled = cga_expansion! {
        let k = sqrt(x) / y;
        let v: Vector = k * (a * e1 + b * e2 + c * e3) + e1;
        v
    };
    assert_eq!(scaled.operations.multiplications, 4, "{}", scaled.source);
}

#[test]
fn factors_shared_by_products_are_multiplied_once() {
    // a y z, b y z and c y z: y·z once, then three products: four multiplications, not
    // the six (or five, where a product's first two factors happen to be y·z) of one by one.
    let products = cga_expansion! {
        let v: Vector = (a * y * z) * e1 + (z * b * y) * e2 + (y * c * z) * e3;
        v
    };
    assert_eq!(products.operations.multiplications, 4, "{}", products.source);
    assert!(products.choices.contains("4 multiplications instead of"), "{}", products.choices);
    // The same values.
    let (a, b, c, y, z) = (1.5f64, -2.0, 0.25, 3.0, -0.5);
    let v: cga_core::Vector<f64> = cga! {
        let v: Vector = (a * y * z) * e1 + (z * b * y) * e2 + (y * c * z) * e3;
        v
    };
    assert_eq!((v.e1, v.e2, v.e3), (a * (y * z), b * (y * z), c * (y * z)));
}

#[test]
fn a_root_divided_by_a_root_is_one_root() {
    // (x/n)·√a and (y/n)·√b with n = √(x² + y²): 1/(x² + y²) once, then √(a/(x² + y²)) and
    // √(b/(x² + y²)): two roots and one division instead of three roots and a division.
    let quotients = cga_expansion! {
        let n = sqrt(x * x + y * y);
        let v: Vector = (x / n) * sqrt(a) * e1 + (y / n) * sqrt(b) * e2;
        v
    };
    let ops = quotients.operations;
    assert_eq!((ops.square_roots, ops.divisions), (2, 1), "{}", quotients.source);
    assert!(quotients.choices.contains("2 square roots instead of 3"), "{}", quotients.choices);
    // The same values, to rounding.
    let (x, y, a, b) = (3.0f64, -4.0, 0.7, 2.5);
    let v: cga_core::Vector<f64> = cga! {
        let n = sqrt(x * x + y * y);
        let v: Vector = (x / n) * sqrt(a) * e1 + (y / n) * sqrt(b) * e2;
        v
    };
    let n = (x * x + y * y).sqrt();
    assert!((v.e1 - x / n * a.sqrt()).abs() < 1e-15 && (v.e2 - y / n * b.sqrt()).abs() < 1e-15, "{v:?}");
}

#[test]
fn points_are_measured_from_the_first_one() {
    // −½|b − a|² from the first point: the differences named, three squares; from the Rust
    // origin the squares of the raw coordinates cancel.
    let distance = cga_expansion! {
        let a = up(ax, ay, az);
        let b = up(bx, by, bz);
        scalar(a | b)
    };
    assert!(distance.choices.contains("the points measured from the first one"), "{}", distance.choices);
    assert_eq!(distance.operations.multiplications, 4, "{}", distance.source);
    // Points 10⁸ from the origin and 1 apart: exact, where the raw coordinates' terms
    // (10¹⁶) would leave nothing of the 1.
    let (ax, ay, az, bx, by, bz) = (1e8f64, 2e8, -3e8, 1e8 + 1.0, 2e8, -3e8);
    let d: f64 = cga! {
        let a = up(ax, ay, az);
        let b = up(bx, by, bz);
        scalar(a | b)
    };
    assert_eq!(d, -0.5);
    // A point moved back keeps its type: the centre of the circle through three points.
    let (cx, cy, cz) = (1e8f64 + 1.0, 2e8 + 1.0, -3e8);
    let centre: cga_core::Point<f64> = cga! {
        let circle = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz);
        let centre = grade(circle * einf * circle, 1);
        let centre: Point = -centre / scalar(centre | einf);
        centre
    };
    assert_eq!((centre.x - 1e8, centre.y - 2e8, centre.z + 3e8), (0.5, 0.5, 0.0), "{centre:?}");
    // A block with a blade that translations move (`e1`) stays in the Rust origin's
    // coordinates.
    let fixed = cga_expansion! {
        let a = up(ax, ay, az);
        let b = up(bx, by, bz);
        scalar(a | b) + scalar(a | e1)
    };
    assert!(!fixed.choices.contains("measured from"), "{}", fixed.choices);
}

#[test]
fn a_rotor_sandwich_costs_the_whole_angle_not_products_of_half_angles() {
    // cos²(a/2) − sin²(a/2) = cos a and 2 sin(a/2) cos(a/2) = sin a, found by the macro.
    let turn = cga_expansion! {
        let q: Rotor = cos(0.5 * a) + sin(0.5 * a) * e12;
        let v: Vector = q * (x * e1 + y * e2) * reverse(q);
        v
    };
    assert!(turn.source.contains("T::cos(a)") && turn.source.contains("T::sin(a)"), "{}", turn.source);
    assert!(!turn.source.contains("0.5"), "a half angle is left:\n{}", turn.source);
    // (x cos a ± y sin a, …): four products and two sums.
    assert_eq!((turn.operations.multiplications, turn.operations.additions), (4, 2), "{}", turn.source);
    // The same rotation as glam's (cga's e12 rotor turns e1 towards −e2: its angle is −a).
    let (a, x, y) = (0.7f64, 0.3, -1.1);
    let turned: cga_core::Vector<f64> = cga! {
        let q: Rotor = cos(0.5 * a) + sin(0.5 * a) * e12;
        let v: Vector = q * (x * e1 + y * e2) * reverse(q);
        v
    };
    let expected = glam::DQuat::from_rotation_z(-a) * glam::DVec3::new(x, y, 0.0);
    assert!((turned.e1 - expected.x).abs() < 1e-15 && (turned.e2 - expected.y).abs() < 1e-15, "{turned:?}");
    // A whole angle's square stays a square: cos² a is not rewritten into cos 2a (a second call).
    let square = cga_expansion! { cos(a) * cos(a) };
    assert_eq!(square.source, "let t0 = T::cos(a); // a call\nt0 * t0");
}

#[test]
fn the_elbow_circle_matches_the_papers_maple_output() {
    // C_e = 0.5(1−L1²)(pwx e15 + pwy e25 + pwz e35) − 0.5(1+L1²)(pwx e14 + pwy e24 + pwz e34)
    //       + 0.5 e45 (pwx² + pwy² + pwz² + L1² − L2²)          (paper, end of section 2)
    let (pwx, pwy, pwz, l1, l2) = (0.3f64, -1.2, 0.8, 1.4, 1.3);
    let c: DualCircle<f64> = cga! {
        let pw = up(pwx, pwy, pwz);
        let s1: DualSphere = pw - 0.5 * l2 * l2 * einf;
        let s2: DualOriginSphere = e0 - 0.5 * l1 * l1 * einf;
        let c_e: DualCircle = s1 ^ s2;
        c_e
    };
    let blade = |name| Multivector::<f64>::blade(name).unwrap();
    let maple = (blade("e15").scale(pwx) + blade("e25").scale(pwy) + blade("e35").scale(pwz))
        .scale(0.5 * (1.0 - l1 * l1))
        - (blade("e14").scale(pwx) + blade("e24").scale(pwy) + blade("e34").scale(pwz)).scale(0.5 * (1.0 + l1 * l1))
        + blade("e45").scale(0.5 * (pwx * pwx + pwy * pwy + pwz * pwz + l1 * l1 - l2 * l2));
    cga_tests::assert_close(&Multivector::from(c), &maple, 1e-14);
}

/// A square constant factor leaves the root: `√(¼(x² + y²))` is `½√(x² + y²)`, and the
/// value is right (both for a positive and a negative factor's sign inside).
#[test]
fn square_constants_leave_square_roots() {
    let expansion = cga_expansion! { sqrt(0.25 * (x * x + y * y)) + sqrt(-(9.0 / 4.0) * (x * y + y * y)) };
    let roots: Vec<&str> = expansion.source.lines().filter(|l| l.contains("T::sqrt")).collect();
    assert_eq!(roots.len(), 2, "{}", expansion.source);
    for root in roots {
        assert!(!root.contains("0.25") && !root.contains("2.25"), "a constant inside the root: {root}");
    }
    let (x, y) = (-3.0f64, 1.5);
    let value: f64 = cga! { sqrt(0.25 * (x * x + y * y)) + sqrt(-(9.0 / 4.0) * (x * y + y * y)) };
    let expected = (0.25 * (x * x + y * y)).sqrt() + (-(9.0 / 4.0) * (x * y + y * y)).sqrt();
    assert!((value - expected).abs() < 1e-14, "{value} vs {expected}");
}

#[test]
#[ignore = "prints the elbow circle's expansion for the README"]
fn print_elbow_circle() {
    println!("{ELBOW_CIRCLE}");
}

/// `x / |x|` is a sign, not a division: `signum`, which is also defined at 0 (where the
/// quotient is 0/0 = NaN), for any constant multiple inside the `abs`.
#[test]
fn a_value_over_its_absolute_value_is_its_sign() {
    let sign = cga_expansion! { let s = x * y + z; s / abs(s) };
    assert_eq!(sign.operations.divisions, 0, "{}", sign.source);
    assert!(sign.source.contains("signum"), "{}", sign.source);
    let scaled = cga_expansion! { let s = x * y + z; s / abs(-2.0 * s) };
    assert_eq!(scaled.operations.divisions, 0, "{}", scaled.source);
    let sign_of = |x: f64, y: f64, z: f64| cga! { let s = x * y + z; s / abs(-2.0 * s) };
    assert_eq!((sign_of(2.0, 3.0, -1.0), sign_of(-2.0, 3.0, 1.0)), (0.5, -0.5));
    assert!(sign_of(2.0, 3.0, -6.0).is_finite());
}

/// A sandwich keeps norms, and the macro sees it through the names: the turned plane's norm
/// is the plane's, so the block needs neither the rotor's angle nor the turned coefficients
/// (found by value numbering against the norms of earlier values, proved by evaluation).
#[test]
fn a_rotated_value_keeps_its_norm() {
    let norm = cga_expansion! {
        let r: Rotor = cos(a) + sin(a) * e12;
        let plane: DualPlane = x * e1 + y * e2 + z * e3 + d * einf;
        let turned = r * plane * reverse(r);
        sqrt(scalar(turned * reverse(turned)))
    };
    let ops = norm.operations;
    assert_eq!((ops.trigonometric, ops.square_roots), (0, 1), "{}", norm.source);
    assert!(ops.multiplications <= 3, "{}", norm.source);
}

/// A division by a product of values is one division, not one per factor: `1/(a·b)`.
#[test]
fn a_product_divides_once() {
    let quotient = cga_expansion! { let v: Vector = (x * e1 + y * e2) / (a * b); v };
    assert_eq!(quotient.operations.divisions, 1, "{}", quotient.source);
    let value = |x: f64, y: f64, a: f64, b: f64| cga! { let v: Vector = (x * e1 + y * e2) / (a * b); v };
    let v = value(3.0, -6.0, 2.0, 1.5);
    assert!((v.e1 - 1.0).abs() < 1e-15 && (v.e2 + 2.0).abs() < 1e-15);
}

//! Algebraic identities of the conformal model, through `cga!` and the reference.

use approx::assert_relative_eq;
use cga_core::{cga, DualCircle, DualSphere, FlatPoint, Multivector, Point, Rotor, Vector};
use glam::{DQuat, DVec3, Quat, Vec3};
use proptest::prelude::*;

#[test]
fn origin_and_infinity_are_null_and_dual() {
    let (o_o, i_i, o_i): (f64, f64, f64) = cga! { (e0 << e0, einf << einf, e0 << einf) };
    assert_eq!((o_o, i_i, o_i), (0.0, 0.0, -1.0));
    let full: f64 = cga! { scalar(e0 * einf) };
    assert_eq!(full, -1.0);
    let squares: (f64, f64) = cga! { (e4 * e4, e5 * e5) };
    assert_eq!(squares, (1.0, -1.0));
}

proptest! {
    #[test]
    fn inner_product_of_points_is_half_squared_distance(
        a in prop::array::uniform3(-10.0..10.0f64),
        b in prop::array::uniform3(-10.0..10.0f64),
    ) {
        let [ax, ay, az] = a;
        let [bx, by, bz] = b;
        let inner: f64 = cga! { up(ax, ay, az) << up(bx, by, bz) };
        let distance = DVec3::from(a).distance_squared(DVec3::from(b));
        prop_assert!((inner + 0.5 * distance).abs() <= 1e-12 * (1.0 + distance));
    }

    #[test]
    fn circle_of_two_spheres_contains_their_intersection(
        centre in prop::array::uniform3(-2.0..2.0f64),
        r1 in 0.5..2.0f64,
        t in 0.05..0.95f64,
        angle in -3.2..3.2f64,
    ) {
        // Two spheres about the origin and `c` whose radii make them intersect.
        let c = DVec3::from(centre);
        let d = c.length();
        prop_assume!(d > 0.1);
        let r2 = (r1 - d).abs() + t * (r1 + d - (r1 - d).abs());
        let (cx, cy, cz) = (c.x, c.y, c.z);
        let circle: DualCircle<f64> = cga! {
            let s1 = e0 - 0.5 * r1 * r1 * einf;
            let s2 = up(cx, cy, cz) - 0.5 * r2 * r2 * einf;
            let c_e: DualCircle = s1 ^ s2;
            c_e
        };
        // A point on both spheres: along the centre line at the radical distance, then out
        // by the circle's radius in a direction perpendicular to it.
        let along = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
        let radius = (r1 * r1 - along * along).max(0.0).sqrt();
        let axis = c / d;
        let (u, v) = axis.any_orthonormal_pair();
        let p = axis * along + (u * angle.cos() + v * angle.sin()) * radius;
        let (px, py, pz) = (p.x, p.y, p.z);
        let meet: Multivector<f64> = cga! { let c: DualCircle = circle; let m: Multivector = up(px, py, pz) << c; m };
        for coefficient in meet.coefficients {
            prop_assert!(coefficient.abs() < 1e-9, "{meet:?}");
        }
        // The reference agrees, and a point off the circle does not lie on it.
        let reference = Multivector::up(px, py, pz) << Multivector::from(circle);
        prop_assert!(reference.coefficients.iter().all(|c| c.abs() < 1e-9));
        let (qx, qy, qz) = (px + 0.1, py, pz);
        let off: Multivector<f64> = cga! { let c: DualCircle = circle; let m: Multivector = up(qx, qy, qz) << c; m };
        prop_assert!(off.coefficients.iter().any(|c| c.abs() > 1e-6));
    }

    #[test]
    fn dual_of_dual_is_minus_identity_and_reverse_is_an_involution(values in prop::collection::vec(-2.0..2.0f64, 32)) {
        let mut m = Multivector::zero();
        m.coefficients.copy_from_slice(&values);
        let (twice_dual, twice_reversed): (Multivector<f64>, Multivector<f64>) = cga! {
            let m: Multivector = m;
            let d: Multivector = dual(dual(m));
            let r: Multivector = reverse(reverse(m));
            (d, r)
        };
        // I² = −1 in the 4,1 metric and I is central in odd dimension, so dual∘dual = −1.
        prop_assert_eq!(twice_dual, -m);
        prop_assert_eq!(twice_reversed, m);
    }

    #[test]
    fn rotor_and_quaternion_rotate_alike(axis in prop::array::uniform3(-1.0..1.0f64), angle in -6.3..6.3f64, v in prop::array::uniform3(-3.0..3.0f64)) {
        let axis = DVec3::from(axis);
        prop_assume!(axis.length() > 1e-3);
        let q = DQuat::from_axis_angle(axis.normalize(), angle);
        let r = Rotor::from(q);
        prop_assert_eq!(DQuat::from(r), q);
        let v: Vector<f64> = DVec3::from(v).into();
        let rotated: Vector<f64> = cga! { let r: Rotor = r; let v: Vector = v; let w: Vector = r * v * reverse(r); w };
        let expected = q * DVec3::from(v);
        prop_assert!(DVec3::from(rotated).abs_diff_eq(expected, 1e-12), "{rotated:?} vs {expected:?}");
        // The same in f32 through Quat.
        let q32 = q.as_quat();
        prop_assert_eq!(Quat::from(Rotor::from(q32)), q32);
    }
}

#[test]
fn quaternion_units_are_the_papers_bivectors() {
    // i = e3∧e2, j = e1∧e3, k = e2∧e1 and i j = k, as for quaternions.
    let (i, j, k): (Rotor<f64>, Rotor<f64>, Rotor<f64>) = cga! { (e32 + 0.0, e13 + 0.0, e21 + 0.0) };
    assert_eq!(DQuat::from(i), DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0));
    assert_eq!(DQuat::from(j), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
    assert_eq!(DQuat::from(k), DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0));
    let ij: Rotor<f64> = cga! { e32 * e13 };
    assert_eq!(DQuat::from(ij), DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0));
}

#[test]
fn points_convert_from_glam_and_embed_as_null_vectors() {
    let p: Point<f32> = Vec3::new(1.0, -2.0, 0.5).into();
    let (inner, sphere): (f32, DualSphere<f32>) = cga! { let p: Point = p; let s: DualSphere = p; (p << p, s) };
    assert_eq!(inner, 0.0);
    assert_eq!(Vec3::new(sphere.e1, sphere.e2, sphere.e3), Vec3::from(p));
    assert_relative_eq!(sphere.einf, 0.5 * Vec3::from(p).length_squared());
}

proptest! {
    /// The direct sphere through four points of a sphere is the dual of that sphere's dual
    /// form: `dual(a ^ b ^ c ^ d)`, divided by its weight `e0`, is `up(c) − ½r² einf`. The
    /// typed lets prove at compile time that each direct object's dual has the dual type.
    #[test]
    fn direct_objects_are_the_duals_of_the_dual_ones(
        centre in prop::array::uniform3(-3.0..3.0f64),
        radius in 0.5..3.0f64,
        directions in prop::array::uniform4(prop::array::uniform3(-1.0..1.0f64)),
    ) {
        let centre = DVec3::from(centre);
        let directions = directions.map(DVec3::from);
        prop_assume!(directions.iter().all(|d| d.length() > 0.1));
        let [a, b, c, d] = directions.map(|u| centre + u.normalize() * radius);
        // Four points in general position: the tetrahedron has volume.
        prop_assume!((b - a).cross(c - a).dot(d - a).abs() > 0.05 * radius.powi(3));
        let (dual_sphere, round_trips) = cga! {
            let a = up(a.x, a.y, a.z);
            let b = up(b.x, b.y, b.z);
            let c = up(c.x, c.y, c.z);
            let sphere: Sphere = a ^ b ^ c ^ up(d.x, d.y, d.z);
            let dual_sphere: ConformalVector = dual(sphere);
            let line: Line = a ^ b ^ einf;
            let dual_line: DualLine = dual(line);
            let plane: Plane = a ^ b ^ c ^ einf;
            let dual_plane: DualPlane = dual(plane);
            let circle: Circle = a ^ b ^ c;
            let dual_circle: DualCircle = dual(circle);
            let point_pair: PointPair = a ^ b;
            let dual_point_pair: DualPointPair = dual(point_pair);
            let flat: FlatPoint = a ^ einf;
            let dual_flat: DualFlatPoint = dual(flat);
            // undual inverts dual on every one of them: all of the differences are 0.
            let differences: Multivector = (undual(dual_line) - line) + (undual(dual_plane) - plane)
                + (undual(dual_circle) - circle) + (undual(dual_point_pair) - point_pair)
                + (undual(dual_flat) - flat) + (undual(dual_sphere) - sphere);
            (dual_sphere, differences)
        };
        prop_assert!(round_trips.coefficients.iter().all(|c| c.abs() <= 1e-9), "undual ∘ dual ≠ identity: {round_trips:?}");
        let weight = dual_sphere.e0;
        prop_assert!(weight.abs() > 1e-9);
        let expected = DualSphere::new(centre.x, centre.y, centre.z, 0.5 * (centre.length_squared() - radius * radius));
        let found = [dual_sphere.e1 / weight, dual_sphere.e2 / weight, dual_sphere.e3 / weight, dual_sphere.einf / weight];
        for (f, e) in found.iter().zip([expected.e1, expected.e2, expected.e3, expected.einf]) {
            prop_assert!((f - e).abs() <= 1e-9 * (1.0 + e.abs()), "{found:?} vs {expected:?}");
        }
    }

    /// `(a ^ b ^ einf) & plane` is the flat point where the line through `a` and `b` meets
    /// the plane through `p`, `q`, `r`: proportional to `up(x) ^ einf` at the intersection `x`.
    #[test]
    fn a_line_meets_a_plane_in_their_flat_point(
        a in prop::array::uniform3(-3.0..3.0f64),
        b in prop::array::uniform3(-3.0..3.0f64),
        normal in prop::array::uniform3(-1.0..1.0f64),
        offset in -2.0..2.0f64,
    ) {
        let (a, b, normal) = (DVec3::from(a), DVec3::from(b), DVec3::from(normal));
        prop_assume!(normal.length() > 0.1 && (b - a).length() > 0.1);
        let n = normal.normalize();
        prop_assume!((b - a).normalize().dot(n).abs() > 0.1); // not parallel
        // Three points of the plane n·x = offset.
        let u = n.any_orthonormal_vector();
        let v = n.cross(u);
        let [p, q, r] = [n * offset, n * offset + u, n * offset + v];
        // Typed lets: the macro proves each value has its type's blades, and the untyped
        // tail's narrowest type is the flat point.
        let meet: FlatPoint<f64> = cga! {
            let line: Line = up(a.x, a.y, a.z) ^ up(b.x, b.y, b.z) ^ einf;
            let plane: Plane = up(p.x, p.y, p.z) ^ up(q.x, q.y, q.z) ^ up(r.x, r.y, r.z) ^ einf;
            line & plane
        };
        let meet = Multivector::from(meet);
        let t = (offset - a.dot(n)) / (b - a).dot(n);
        let x = a + (b - a) * t;
        let expected = Multivector::up(x.x, x.y, x.z) ^ Multivector::blade("einf").unwrap();
        // The flat point's weight: its e1inf… part over the expected one's, at the largest.
        let index = (0..32).max_by(|&i, &j| expected.coefficients[i].abs().total_cmp(&expected.coefficients[j].abs())).unwrap();
        let weight = meet.coefficients[index] / expected.coefficients[index];
        prop_assert!(weight.abs() > 1e-9, "the meet is 0: {meet:?}");
        for (m, e) in meet.coefficients.iter().zip(&expected.coefficients) {
            prop_assert!((m - weight * e).abs() <= 1e-9 * (1.0 + weight.abs()), "{meet:?} vs {weight} × {expected:?}");
        }
    }

    /// `a >> b` is `reverse(reverse(b) << reverse(a))`, and `a | b` is `<<` or `>>` by the grades.
    #[test]
    fn right_contraction_and_inner_product_by_the_left_contraction(values in prop::array::uniform12(-2.0..2.0f64)) {
        let [a1, a2, a3, a4, a5, a6, b1, b2, b3, b4, b5, b6] = values;
        let (right, by_reverses, inner, left): (Multivector<f64>, Multivector<f64>, Multivector<f64>, Multivector<f64>) = cga! {
            let a = a1 * e12 + a2 * e23 + a3 * e0inf + a4 * e1inf + a5 * e123 + a6 * e2;
            let b = b1 * e1 + b2 * e3 + b3 * einf + b4 * e0 + b5 * e2 + b6 * e12;
            let right: Multivector = a >> b;
            let by_reverses: Multivector = reverse(reverse(b) << reverse(a));
            let inner: Multivector = grade(a, 2) | grade(b, 1);
            let negated_left: Multivector = -(grade(b, 1) << grade(a, 2));
            (right, by_reverses, inner, negated_left)
        };
        prop_assert!(right.coefficients.iter().zip(&by_reverses.coefficients).all(|(x, y)| (x - y).abs() < 1e-12));
        // For a bivector A and a vector b, A | b = A ⌊ b = −(b ⌋ A).
        prop_assert!(inner.coefficients.iter().zip(&left.coefficients).all(|(x, y)| (x - y).abs() < 1e-12));
    }
}

proptest! {
    /// `Motor::from((q, t))` is the product `T R` of the translator and the rotor, moves points
    /// as `q * x + t`, and converts back to `(q, t)` and through `Affine3A`'s rigid part.
    #[test]
    fn a_motor_is_the_translator_times_the_rotor(
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -3.1..3.1f64,
        t in prop::array::uniform3(-5.0..5.0f64),
        x in prop::array::uniform3(-5.0..5.0f64),
    ) {
        let axis = DVec3::from(axis);
        prop_assume!(axis.length() > 1e-3);
        let (q, t, x) = (DQuat::from_axis_angle(axis.normalize(), angle), DVec3::from(t), DVec3::from(x));
        let motor = cga_core::Motor::from((q, t));
        let translator = cga_core::Translator::from(t);
        let product = Multivector::from(translator) * Multivector::from(Rotor::from(q));
        let dense = Multivector::from(motor);
        for (a, b) in dense.coefficients.iter().zip(&product.coefficients) {
            prop_assert!((a - b).abs() <= 1e-12, "{dense:?} vs {product:?}");
        }
        // The sandwich moves a point as the rigid motion does.
        let point = Point::from(x);
        let moved: Vector<f64> = cga! {
            let m: Motor = motor;
            let p: Point = point;
            down(grade(m * p * reverse(m), 1))
        };
        prop_assert!(DVec3::from(moved).abs_diff_eq(q * x + t, 1e-9));
        // Round trips.
        let (q2, t2) = <(DQuat, DVec3)>::from(motor);
        prop_assert!((q2.abs_diff_eq(q, 1e-12) || q2.abs_diff_eq(-q, 1e-12)) && t2.abs_diff_eq(t, 1e-12));
        prop_assert!(DVec3::from(translator).abs_diff_eq(t, 1e-15));
        let affine = glam::DAffine3::from(motor);
        prop_assert!(affine.transform_point3(x).abs_diff_eq(q * x + t, 1e-12));
        let back = cga_core::Motor::from(affine);
        let (q3, t3) = <(DQuat, DVec3)>::from(back);
        prop_assert!((q3.abs_diff_eq(q, 1e-9) || q3.abs_diff_eq(-q, 1e-9)) && t3.abs_diff_eq(t, 1e-9));
    }
}

proptest! {
    /// `exp` of a rotation bivector is the rotor of the quaternion (`exp(−θ/2 · e12)` turns by θ
    /// about +Z), and of a screw bivector whose translation is along the rotation's axis, the
    /// translator times the rotor: `exp(−θ/2 B̂ + ½ einf t) = T(t) R` for `t ∥` the axis.
    #[test]
    fn a_motor_from_exp_is_the_translator_times_the_rotor(
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -3.1..3.1f64,
        along in -4.0..4.0f64,
    ) {
        let axis = DVec3::from(axis);
        prop_assume!(axis.length() > 1e-3);
        let n = axis.normalize();
        let q = DQuat::from_axis_angle(n, angle);
        let t = n * along;
        // The rotor's bivector part is −sin(θ/2) times the axis' dual (e23, e31, e12 = n):
        // exp of −θ/2 times it.
        let (h, nx, ny, nz, tx, ty, tz) = (-0.5 * angle, n.x, n.y, n.z, t.x, t.y, t.z);
        let rotor: Multivector<f64> = cga! {
            let r: Multivector = exp(h * (nx * e23 + ny * e31 + nz * e12));
            r
        };
        let motor: Multivector<f64> = cga! {
            let m: Multivector = exp(h * (nx * e23 + ny * e31 + nz * e12) + 0.5 * (einf ^ (tx * e1 + ty * e2 + tz * e3)));
            m
        };
        let expected_rotor = Multivector::from(Rotor::from(q));
        let expected_motor = Multivector::from(cga_core::Translator::from(t)) * expected_rotor;
        for (a, b) in rotor.coefficients.iter().zip(&expected_rotor.coefficients) {
            prop_assert!((a - b).abs() <= 1e-12, "{rotor:?} vs {expected_rotor:?}");
        }
        for (a, b) in motor.coefficients.iter().zip(&expected_motor.coefficients) {
            prop_assert!((a - b).abs() <= 1e-12, "{motor:?} vs {expected_motor:?}");
        }
        // And `Motor::from((q, t))` is the same motor.
        let converted = Multivector::from(cga_core::Motor::from((q, t)));
        for (a, b) in converted.coefficients.iter().zip(&expected_motor.coefficients) {
            prop_assert!((a - b).abs() <= 1e-12, "{converted:?} vs {expected_motor:?}");
        }
    }
}

proptest! {
    /// `log` inverts `exp`: `exp(log(m)) = m` for unit motors of every rotation angle and
    /// translation, and `log(exp(B)) = B` on the principal branch (|B_e| < π/2: turns below π).
    #[test]
    fn log_inverts_exp(
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -3.1..3.1f64,
        t in prop::array::uniform3(-4.0..4.0f64),
        b in prop::array::uniform3(-0.9..0.9f64),
        moment in prop::array::uniform3(-3.0..3.0f64),
    ) {
        let axis = DVec3::from(axis);
        prop_assume!(axis.length() > 1e-3);
        let motor = cga_core::Motor::from((DQuat::from_axis_angle(axis.normalize(), angle), DVec3::from(t)));
        let round_trip: Multivector<f64> = cga! { let m: Motor = motor; let r: Multivector = exp(log(m)); r };
        let expected = Multivector::from(motor);
        // exp(log(m)) is m or −m (the same motion; log takes the branch with w ≥ 0).
        let sign = if expected.coefficients[0] < 0.0 { -1.0 } else { 1.0 };
        for (a, e) in round_trip.coefficients.iter().zip(&expected.coefficients) {
            prop_assert!((a - sign * e).abs() <= 1e-10, "{round_trip:?} vs {expected:?}");
        }
        let [b23, b31, b12] = b;
        let [m1, m2, m3] = moment;
        let bivector = cga_core::DualLine::new(b23, b31, b12, m1, m2, m3);
        let back: cga_core::DualLine<f64> = cga! { let b: DualLine = bivector; let l: DualLine = log(exp(b)); l };
        let (x, y) = (Multivector::from(back), Multivector::from(bivector));
        for (a, e) in x.coefficients.iter().zip(&y.coefficients) {
            prop_assert!((a - e).abs() <= 1e-10, "{x:?} vs {y:?}");
        }
    }
}

#[test]
fn log_of_a_rotor_and_of_a_translator() {
    let q = DQuat::from_rotation_z(1.2);
    let r = Rotor::from(q);
    let b: Multivector<f64> = cga! { let r: Rotor = r; let b: Multivector = log(r); b };
    // log of the rotor turning by 1.2 about +Z is −0.6 e12.
    assert!(
        (b.coefficients[0b011] + 0.6).abs() < 1e-14
            && b.coefficients.iter().map(|c| c.abs()).sum::<f64>() < 0.6 + 1e-14
    );
    let t = cga_core::Translator::from(DVec3::new(1.0, -2.0, 0.5));
    let b: Multivector<f64> = cga! { let t: Translator = t; let b: Multivector = log(t); b };
    let expected = (Multivector::<f64>::blade("einf").unwrap() ^ Multivector::vector(1.0, -2.0, 0.5)).scale(0.5);
    for (a, e) in b.coefficients.iter().zip(&expected.coefficients) {
        assert!((a - e).abs() < 1e-15, "{b:?} vs {expected:?}");
    }
}

proptest! {
    /// `exp(½α e0inf)` is a dilator: its sandwich scales every point about the origin by
    /// `e^α` (the same factor for every point, so a dilation, and multiplicative in `α`).
    #[test]
    fn exp_of_the_origin_infinity_bivector_dilates(
        alpha in -2.0..2.0f64,
        x in prop::array::uniform3(-3.0..3.0f64),
    ) {
        let x = DVec3::from(x);
        let moved: Vector<f64> = cga! {
            let d = exp(0.5 * alpha * e0inf);
            down(grade(d * up(x.x, x.y, x.z) * reverse(d), 1))
        };
        let expected = x * alpha.exp();
        prop_assert!(DVec3::from(moved).abs_diff_eq(expected, 1e-12 * (1.0 + expected.length())), "{moved:?} vs {expected}");
    }
}

proptest! {
    /// `sandwich(r, v)` with a rotor from a quaternion turns a vector as `Quat * Vec3` does, and
    /// is a `Vector` by inference: a versor's sandwich keeps the grades of what it applies to.
    #[test]
    fn a_rotors_sandwich_of_a_vector_is_the_quaternions_rotation(
        axis in prop::array::uniform3(-1.0..1.0f32),
        angle in -6.3..6.3f32,
        v in prop::array::uniform3(-3.0..3.0f32),
    ) {
        let axis = Vec3::from(axis);
        prop_assume!(axis.length() > 1e-3);
        let q = Quat::from_axis_angle(axis.normalize(), angle);
        let (r, v) = (Rotor::from(q), Vector::from(Vec3::from(v)));
        let rotated: Vector<f32> = cga! { let r: Rotor = r; let v: Vector = v; sandwich(r, v) };
        let expected = q * Vec3::from(v);
        prop_assert!(Vec3::from(rotated).abs_diff_eq(expected, 1e-5), "{rotated:?} vs {expected}");
    }

    /// A motor built as `T R` moves a point rigidly by its sandwich, and a rotor's sandwich of a
    /// dual plane is a `DualPlane` by inference, the plane turned about the origin.
    #[test]
    fn a_motors_sandwich_of_a_point_moves_it_rigidly(
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -3.1..3.1f64,
        t in prop::array::uniform3(-5.0..5.0f64),
        x in prop::array::uniform3(-5.0..5.0f64),
        d in -3.0..3.0f64,
    ) {
        let axis = DVec3::from(axis);
        prop_assume!(axis.length() > 1e-3);
        let (q, t, x) = (DQuat::from_axis_angle(axis.normalize(), angle), DVec3::from(t), DVec3::from(x));
        let (rotor, translator, point) = (Rotor::from(q), cga_core::Translator::from(t), Point::from(x));
        let moved: Vector<f64> = cga! {
            let r: Rotor = rotor;
            let t: Translator = translator;
            let p: Point = point;
            let m = t * r;
            down(sandwich(m, p))
        };
        prop_assert!(DVec3::from(moved).abs_diff_eq(q * x + t, 1e-9), "{moved:?} vs {}", q * x + t);
        // The plane n · y = d, turned: normal q n, the same distance.
        let n = x.try_normalize().unwrap_or(DVec3::X);
        let plane = cga_core::DualPlane::new(n.x, n.y, n.z, d);
        let turned: cga_core::DualPlane<f64> = cga! { let r: Rotor = rotor; let p: DualPlane = plane; sandwich(r, p) };
        prop_assert!(DVec3::new(turned.e1, turned.e2, turned.e3).abs_diff_eq(q * n, 1e-12));
        prop_assert!((turned.einf - d).abs() <= 1e-12);
    }

    /// `project(v, B)` onto a Euclidean plane `B = a ∧ b` is `v − (v · n) n` for its unit normal
    /// `n`, `reject(v, B)` is `(v · n) n`: together `v`, the rejection orthogonal to the plane
    /// (`reject ⌋ B = 0`) and the projection in it (`project ∧ B = 0`).
    #[test]
    fn project_and_reject_split_a_vector_by_a_plane(
        a in prop::array::uniform3(-2.0..2.0f64),
        b in prop::array::uniform3(-2.0..2.0f64),
        v in prop::array::uniform3(-3.0..3.0f64),
    ) {
        let (a, b, v) = (DVec3::from(a), DVec3::from(b), DVec3::from(v));
        let n = a.cross(b);
        prop_assume!(n.length() > 0.1);
        let n = n.normalize();
        let (a, b, v) = (Vector::from(a), Vector::from(b), Vector::from(v));
        type Split = (Vector<f64>, Vector<f64>, Vector<f64>, Multivector<f64>, Multivector<f64>);
        let (projected, rejected, sum, orthogonal, in_plane): Split = cga! {
            let a: Vector = a;
            let b: Vector = b;
            let v: Vector = v;
            let plane = a ^ b;
            let p = project(v, plane);
            let r = reject(v, plane);
            // Typed: a value the expansion proves exactly 0 would be inferred a Scalar.
            let orthogonal: Multivector = r << plane;
            let in_plane: Multivector = p ^ plane;
            (p, r, p + r, orthogonal, in_plane)
        };
        let v = DVec3::from(v);
        prop_assert!(DVec3::from(projected).abs_diff_eq(v - v.dot(n) * n, 1e-12), "{projected:?}");
        prop_assert!(DVec3::from(rejected).abs_diff_eq(v.dot(n) * n, 1e-12), "{rejected:?}");
        prop_assert!(DVec3::from(sum).abs_diff_eq(v, 1e-12));
        prop_assert!(orthogonal.coefficients.iter().all(|c| c.abs() <= 1e-12), "{orthogonal:?}");
        prop_assert!(in_plane.coefficients.iter().all(|c| c.abs() <= 1e-12), "{in_plane:?}");
    }

    /// The commutator of two bivectors is a bivector — a `DualCircle` of any two, a `DualLine`
    /// of two motion bivectors (their Lie algebra is closed) — and is `½(a b − b a)`.
    #[test]
    fn the_commutator_of_two_bivectors_is_a_bivector(values in prop::collection::vec(-2.0..2.0f64, 32)) {
        let c = |i: usize| values[i];
        let (a, b) = (
            DualCircle::new(c(0), c(1), c(2), c(3), c(4), c(5), c(6), c(7), c(8), c(9)),
            DualCircle::new(c(10), c(11), c(12), c(13), c(14), c(15), c(16), c(17), c(18), c(19)),
        );
        // The typed lets check that no other grade is left.
        let commutator: DualCircle<f64> =
            cga! { let a: DualCircle = a; let b: DualCircle = b; let c: DualCircle = commutator(a, b); c };
        let (a, b) = (Multivector::from(a), Multivector::from(b));
        let expected = (a * b - b * a).scale(0.5);
        for (x, e) in Multivector::from(commutator).coefficients.iter().zip(&expected.coefficients) {
            prop_assert!((x - e).abs() <= 1e-12 * (1.0 + e.abs()), "{commutator:?} vs {expected:?}");
        }
        let (l, m) = (
            cga_core::DualLine::new(c(20), c(21), c(22), c(23), c(24), c(25)),
            cga_core::DualLine::new(c(26), c(27), c(28), c(29), c(30), c(31)),
        );
        let motion: cga_core::DualLine<f64> =
            cga! { let l: DualLine = l; let m: DualLine = m; let c: DualLine = commutator(l, m); c };
        let (l, m) = (Multivector::from(l), Multivector::from(m));
        let expected = (l * m - m * l).scale(0.5);
        for (x, e) in Multivector::from(motion).coefficients.iter().zip(&expected.coefficients) {
            prop_assert!((x - e).abs() <= 1e-12 * (1.0 + e.abs()), "{motion:?} vs {expected:?}");
        }
    }
}

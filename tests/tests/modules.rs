//! `cga_module!` helpers: called inside blocks after `use module;`, expanded inline (the
//! optimiser sees through them), each also a generic Rust function; modules that use each
//! other, a module reached twice, and helpers local to one block.

use cga_core::{cga, cga_expansion, cga_module, Point, Vector};
use glam::DVec3;

cga_module! {
    /// The sphere through four points and its centre and squared radius, after pygae/clifford's
    /// g3c tools.
    pub mod spheres {
        /// The direct sphere through four points.
        pub fn sphere_through(a: Point, b: Point, c: Point, d: Point) -> Sphere {
            a ^ b ^ c ^ d
        }

        /// The centre of a direct sphere: its dual's Euclidean part over its weight.
        pub fn centre(s: Sphere) -> Vector {
            down(dual(s))
        }

        /// The squared radius of a direct sphere: `σ² / (einf · σ)²` of its dual `σ`.
        pub fn radius_squared(s: Sphere) -> Scalar {
            let sigma = dual(s);
            let weight = scalar(einf << sigma);
            scalar(sigma * sigma) / (weight * weight)
        }
    }
}

cga_module! {
    /// Uses `spheres`: a helper calling another module's helpers.
    mod circumsphere {
        use spheres;

        /// The centre of the sphere through four points.
        fn circumcentre(a: Point, b: Point, c: Point, d: Point) -> Vector {
            centre(sphere_through(a, b, c, d))
        }
    }
}

cga_module! {
    /// Uses `spheres` too, so a block using both reaches `spheres` twice.
    mod radii {
        use spheres;

        fn circumradius_squared(a: Point, b: Point, c: Point, d: Point) -> Scalar {
            radius_squared(sphere_through(a, b, c, d))
        }
    }
}

/// Four points on the sphere of centre (1, −2, 0.5) and radius 1.5.
fn four_points() -> ([Point<f64>; 4], DVec3, f64) {
    let centre = DVec3::new(1.0, -2.0, 0.5);
    let radius = 1.5;
    let directions = [DVec3::X, DVec3::Y, DVec3::new(-0.6, 0.0, 0.8), DVec3::new(0.0, -0.6, -0.8)];
    (directions.map(|u| Point::from(centre + radius * u)), centre, radius)
}

#[test]
fn helpers_called_in_a_block_agree_with_geometry() {
    let ([a, b, c, d], expected_centre, radius) = four_points();
    let (centre, radius_squared): (Vector<f64>, f64) = cga! {
        use circumsphere;
        use radii;
        let a: Point = a;
        let b: Point = b;
        let c: Point = c;
        let d: Point = d;
        (circumcentre(a, b, c, d), circumradius_squared(a, b, c, d))
    };
    assert!(DVec3::from(centre).abs_diff_eq(expected_centre, 1e-12), "{centre:?}");
    assert!((radius_squared - radius * radius).abs() < 1e-12, "{radius_squared}");
}

#[test]
fn each_helper_is_also_a_rust_function() {
    let ([a, b, c, d], expected_centre, radius) = four_points();
    let sphere = spheres::sphere_through(a, b, c, d);
    assert!(DVec3::from(spheres::centre(sphere)).abs_diff_eq(expected_centre, 1e-12));
    assert!((spheres::radius_squared(sphere) - radius * radius).abs() < 1e-12);
    assert!(DVec3::from(circumsphere::circumcentre(a, b, c, d)).abs_diff_eq(expected_centre, 1e-12));
    // Generic over the scalar, like every block.
    let [a32, b32, c32, d32] = [a, b, c, d].map(|p| Point::new(p.x as f32, p.y as f32, p.z as f32));
    assert!(DVec3::from(spheres::centre(spheres::sphere_through(a32, b32, c32, d32)).into_dvec())
        .abs_diff_eq(expected_centre, 1e-5));
}

trait IntoDVec {
    fn into_dvec(self) -> Vector<f64>;
}

impl IntoDVec for Vector<f32> {
    fn into_dvec(self) -> Vector<f64> {
        Vector::new(self.e1.into(), self.e2.into(), self.e3.into())
    }
}

#[test]
fn a_helper_costs_what_its_body_written_inline_costs() {
    let through_helpers = cga_expansion! {
        use circumsphere;
        let a: Point = a;
        let b: Point = b;
        let c: Point = c;
        let d: Point = d;
        circumcentre(a, b, c, d)
    };
    let inline = cga_expansion! {
        let a: Point = a;
        let b: Point = b;
        let c: Point = c;
        let d: Point = d;
        let s: Sphere = a ^ b ^ c ^ d;
        down(dual(s))
    };
    assert_eq!(through_helpers.operations, inline.operations);
    assert_eq!(through_helpers.source, inline.source);
}

#[test]
fn helpers_local_to_a_block() {
    let (x, y, z) = (3.0f64, 4.0, 12.0);
    let length: f64 = cga! {
        fn length(v: Vector) -> Scalar {
            sqrt(scalar(v * v))
        }
        fn distance(a: Point, b: Point) -> Scalar {
            sqrt(-2.0 * scalar(a << b))
        }
        let v: Vector = x * e1 + y * e2 + z * e3;
        length(v) + distance(up(v), e0) - 13.0
    };
    assert_eq!(length, 13.0);
}

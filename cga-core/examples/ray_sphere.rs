//! A ray reflected off a sphere, written in `cga!` as a GA user writes it: the ray's line
//! `o ∧ (o + d) ∧ einf` meets the sphere (`&`), the point pair splits into its end points, the
//! nearer one is the hit, and the ray's direction is reflected in the surface normal there
//! (`−n d n`). Prints each step (checked against plain vector algebra) and draws a fan of
//! rays into `docs/ray_sphere.svg`.
//!
//! `cargo run --release -p cga-core --example ray_sphere`

use std::fmt::Write as _;
use std::path::PathBuf;

use cga_core::{cga, Vector};
use glam::DVec3;

/// The hit point and the reflected direction of the ray from `o` along `d` (unit) on the
/// sphere about `c` of radius `r`, or `None` when the ray's line misses the sphere.
fn reflect(o: DVec3, d: DVec3, c: DVec3, r: f64) -> Option<(DVec3, DVec3)> {
    let (ox, oy, oz, dx, dy, dz, cx, cy, cz) = (o.x, o.y, o.z, d.x, d.y, d.z, c.x, c.y, c.z);
    // The line meets the sphere in a point pair; its square says whether it is real.
    // Typed lets name each object in the naming scheme (a bare name is the direct form, the
    // blade spanned by points; `Dual…` the dual one), and the macro proves each value has it.
    let (pair_square, a, b): (f64, Vector<f64>, Vector<f64>) = cga! {
        let origin = up(ox, oy, oz);
        let line: Line = origin ^ up(ox + dx, oy + dy, oz + dz) ^ einf;
        let dual_sphere: DualSphere = up(cx, cy, cz) - 0.5 * r * r * einf;
        let sphere: Sphere = undual(dual_sphere);
        let pair: PointPair = line & sphere;
        // The end points: (±√(P²) + P)(P · einf), weighted points (e0 ≠ 1).
        let beta = sqrt(abs(scalar(pair * pair)));
        let towards = pair | einf;
        let a: ConformalVector = grade((beta + pair) * towards, 1);
        let b: ConformalVector = grade((-beta + pair) * towards, 1);
        (scalar(pair * pair), down(a), down(b))
    };
    if pair_square < 0.0 {
        return None;
    }
    let (a, b) = (DVec3::from(a), DVec3::from(b));
    // The hit: the end point first along the ray.
    let hit = if (a - o).dot(d) <= (b - o).dot(d) { a } else { b };
    let (hx, hy, hz) = (hit.x, hit.y, hit.z);
    // The reflection of the direction in the surface normal: −n d n.
    let reflected: Vector<f64> = cga! {
        let n = normalize((hx - cx) * e1 + (hy - cy) * e2 + (hz - cz) * e3);
        let d = dx * e1 + dy * e2 + dz * e3;
        -(n * d * n)
    };
    Some((hit, reflected.into()))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (c, r) = (DVec3::new(0.0, 0.0, 0.0), 1.0);
    let origin = DVec3::new(-3.0, 0.0, 0.0);
    let mut rays = Vec::new();
    for k in -6..=6 {
        let d = DVec3::new(1.0, 0.0, 0.07 * k as f64).normalize();
        let result = reflect(origin, d, c, r);
        // Against plain vector algebra: the nearer root of |o + s d − c|² = r², and d − 2(d·n)n.
        let f = origin - c;
        let (bq, cq) = (f.dot(d), f.length_squared() - r * r);
        let discriminant = bq * bq - cq;
        match result {
            Some((hit, reflected)) => {
                let s = -bq - discriminant.sqrt();
                let expected = origin + d * s;
                let n = (expected - c).normalize();
                let bounce = d - n * (2.0 * d.dot(n));
                assert!(hit.distance(expected) < 1e-12 && reflected.distance(bounce) < 1e-12, "{hit} {reflected}");
                println!("ray {k:+}: hits {hit:.4}, leaves along {reflected:.4}");
            }
            None => {
                assert!(discriminant < 0.0);
                println!("ray {k:+}: misses");
            }
        }
        rays.push((d, result));
    }
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/ray_sphere.svg");
    std::fs::create_dir_all(file.parent().ok_or("docs folder")?)?;
    std::fs::write(&file, svg(origin, c, r, &rays)?)?;
    println!("every hit and bounce equals plain vector algebra's (to 1e-12)");
    println!("wrote {}", file.canonicalize()?.display());
    Ok(())
}

type Ray = (DVec3, Option<(DVec3, DVec3)>);

/// The x–z plane, the sphere as a circle.
fn svg(origin: DVec3, c: DVec3, r: f64, rays: &[Ray]) -> Result<String, std::fmt::Error> {
    let project = |p: DVec3| (250.0 + 70.0 * p.x, 200.0 - 70.0 * p.z);
    let mut svg = String::new();
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 500 400" font-family="sans-serif" font-size="12">"#
    )?;
    writeln!(svg, r#"<rect width="500" height="400" fill="white"/>"#)?;
    let (cx, cy) = project(c);
    writeln!(svg, r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="#eef" stroke="#336"/>"##, 70.0 * r)?;
    let (ox, oy) = project(origin);
    for (d, result) in rays {
        match result {
            Some((hit, reflected)) => {
                let (hx, hy) = project(*hit);
                let (ex, ey) = project(*hit + *reflected * 2.5);
                writeln!(svg, r##"<line x1="{ox:.1}" y1="{oy:.1}" x2="{hx:.1}" y2="{hy:.1}" stroke="#c63"/>"##)?;
                writeln!(svg, r##"<line x1="{hx:.1}" y1="{hy:.1}" x2="{ex:.1}" y2="{ey:.1}" stroke="#36c"/>"##)?;
                writeln!(svg, r##"<circle cx="{hx:.1}" cy="{hy:.1}" r="2.5" fill="#333"/>"##)?;
            }
            None => {
                let (ex, ey) = project(origin + *d * 6.5);
                writeln!(
                    svg,
                    r##"<line x1="{ox:.1}" y1="{oy:.1}" x2="{ex:.1}" y2="{ey:.1}" stroke="#bbb" stroke-dasharray="3 2"/>"##
                )?;
            }
        }
    }
    writeln!(
        svg,
        r##"<text x="10" y="390" fill="#555">rays (orange) meet the sphere (line ∧ sphere → point pair → nearer end point) and reflect (blue)</text>"##
    )?;
    writeln!(svg, "</svg>")?;
    Ok(svg)
}

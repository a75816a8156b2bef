//! A screw motion in `cga!`: the motion bivector of a turn by θ about an axis through a point
//! `c`, combined with a slide `d` along the axis, and the motors `exp(s·B)` for s from 0 to 1
//! moving a small frame along the helix. Prints the poses (checked against glam's rotation
//! about the shifted axis) and draws the path into `docs/screw_motion.svg`.
//!
//! `cargo run --release -p cga-core --example screw_motion`

use std::fmt::Write as _;
use std::path::PathBuf;

use cga_core::{cga, Motor, Point, Vector};
use glam::{DQuat, DVec3};

/// The motor `exp(s·B)` of the screw: turn θ about the axis `n` through `c`, slide `d` along it,
/// both scaled by `s`.
fn screw(s: f64, theta: f64, n: DVec3, c: DVec3, d: f64) -> Motor<f64> {
    let (h, nx, ny, nz, cx, cy, cz, slide) = (-0.5 * s * theta, n.x, n.y, n.z, c.x, c.y, c.z, 0.5 * s * d);
    cga! {
        // The rotation's generator about the axis through the origin, carried to c by the
        // translator's sandwich, plus the slide's generator along the axis.
        let rotation = h * (nx * e23 + ny * e31 + nz * e12);
        let to_c = 1.0 + 0.5 * (einf ^ (cx * e1 + cy * e2 + cz * e3));
        let about_c = grade(to_c * rotation * reverse(to_c), 2);
        let b = about_c + slide * (einf ^ (nx * e1 + ny * e2 + nz * e3));
        let m: Motor = exp(b);
        m
    }
}

/// A point moved by a motor (the sandwich's vector part, its weight divided out).
fn moved(m: Motor<f64>, x: DVec3) -> DVec3 {
    let p = Point::from(x);
    let v: Vector<f64> = cga! { let m: Motor = m; let p: Point = p; down(grade(m * p * reverse(m), 1)) };
    v.into()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (theta, n, c, d) =
        (2.5 * std::f64::consts::PI, DVec3::new(0.2, 0.1, 1.0).normalize(), DVec3::new(1.0, 0.5, 0.0), 2.0);
    let frame =
        [DVec3::new(2.0, 0.5, 0.0), DVec3::new(2.4, 0.5, 0.0), DVec3::new(2.0, 0.9, 0.0), DVec3::new(2.0, 0.5, 0.4)];
    let steps = 40;
    let mut path = Vec::new();
    for k in 0..=steps {
        let s = k as f64 / steps as f64;
        let m = screw(s, theta, n, c, d);
        let points: Vec<DVec3> = frame.iter().map(|&x| moved(m, x)).collect();
        // The same pose by glam: rotate about the axis through c, then slide along it.
        let q = DQuat::from_axis_angle(n, s * theta);
        for (&x, &p) in frame.iter().zip(&points) {
            let expected = c + q * (x - c) + n * (s * d);
            assert!(p.distance(expected) < 1e-9, "s = {s}: {p} vs {expected}");
        }
        if k % 10 == 0 {
            let (rotation, translation) = <(DQuat, DVec3)>::from(m);
            println!("s = {s:.2}: rotation {rotation:.4}, translation {translation:.4}, frame origin {:.4}", points[0]);
        }
        path.push(points);
    }
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/screw_motion.svg");
    std::fs::create_dir_all(file.parent().ok_or("docs folder")?)?;
    std::fs::write(&file, svg(&path)?)?;
    println!("every pose equals glam's rotation about the shifted axis plus the slide (to 1e-9)");
    println!("wrote {}", file.canonicalize()?.display());
    Ok(())
}

/// An oblique view of the frames along the helix.
fn svg(path: &[Vec<DVec3>]) -> Result<String, std::fmt::Error> {
    let project = |p: DVec3| (260.0 + 90.0 * (p.x - 0.5 * p.y), 330.0 - 90.0 * (p.z * 1.1 + 0.35 * p.y - 0.2 * p.x));
    let mut svg = String::new();
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 520 420" font-family="sans-serif" font-size="12">"#
    )?;
    writeln!(svg, r#"<rect width="520" height="420" fill="white"/>"#)?;
    let mut trace = String::new();
    for (k, points) in path.iter().enumerate() {
        let (x, y) = project(points[0]);
        write!(trace, "{}{x:.1},{y:.1} ", if k == 0 { "M" } else { "L" })?;
    }
    writeln!(svg, r##"<path d="{trace}" fill="none" stroke="#999" stroke-dasharray="3 2"/>"##)?;
    for (k, points) in path.iter().enumerate().step_by(4) {
        let hue = 240.0 * k as f64 / (path.len() - 1) as f64;
        let (ox, oy) = project(points[0]);
        for (axis, &end) in points[1..].iter().enumerate() {
            let (x, y) = project(end);
            let colour = ["#d33", "#3a3", "#33d"][axis];
            writeln!(
                svg,
                r#"<line x1="{ox:.1}" y1="{oy:.1}" x2="{x:.1}" y2="{y:.1}" stroke="{colour}" stroke-width="2"/>"#
            )?;
        }
        writeln!(svg, r#"<circle cx="{ox:.1}" cy="{oy:.1}" r="3" fill="hsl({hue:.0},70%,40%)"/>"#)?;
    }
    writeln!(
        svg,
        r##"<text x="10" y="410" fill="#555">exp(s·B) for s = 0…1: a screw about a shifted axis (frames every 0.1)</text>"##
    )?;
    writeln!(svg, "</svg>")?;
    Ok(svg)
}

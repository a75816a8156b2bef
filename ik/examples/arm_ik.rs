//! The main job: solve a few wrist targets with the paper's arm (L1 = 1.4, L2 = 1.3), print
//! the joint quaternions and the forward-kinematics error, and draw the arm for a sweep of
//! swivel angles — the elbow moving on its circle — into `docs/arm_swivel.svg`.
//!
//! Run with `cargo run --release --example arm_ik`.

use std::f32::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

use glam::Vec3;
use ik::Arm;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = Arm::new(1.4, 1.3)?;
    println!("arm: upper arm L1 = {}, forearm L2 = {}; shoulder at the origin, arm along +Z at rest\n", 1.4, 1.3);
    println!(
        "{:<24} {:>7}  {:<44} {:<30} {:>9}",
        "wrist target", "swivel", "shoulder (x, y, z, w)", "elbow (x, y, z, w)", "FK error"
    );
    let targets = [
        (Vec3::new(1.1, 1.1, 1.1), PI),
        (Vec3::new(1.1, 1.1, 1.1), 0.0),
        (Vec3::new(0.0, 0.0, 2.7), 0.0), // full extension along the swivel reference axis
        (Vec3::new(0.5, -1.2, -0.8), 1.0),
        (Vec3::new(0.08, 0.06, 0.03), 0.3), // close to the shoulder: a tight fold
    ];
    for (target, swivel) in targets {
        match arm.solve(target, swivel) {
            Ok(pose) => {
                let (_, wrist) = arm.forward(&pose);
                let (s, e) = (pose.shoulder, pose.elbow);
                println!(
                    "{:<24} {swivel:>7.3}  ({:+.5}, {:+.5}, {:+.5}, {:+.5})  ({:+.5}, {:+.5}, {:+.5}, {:+.5})  {:>9.2e}",
                    format!("{target:.2}"),
                    s.x,
                    s.y,
                    s.z,
                    s.w,
                    e.x,
                    e.y,
                    e.z,
                    e.w,
                    wrist.distance(target)
                );
            }
            Err(error) => println!("{:<24} {swivel:>7.3}  {error}", format!("{target:.2}")),
        }
    }
    let far = Vec3::new(3.0, 0.0, 0.0);
    println!("\nout of reach: {far} -> {}", arm.solve(far, 0.0).unwrap_err());
    let clamped = arm.solve_clamped(far, 0.0)?;
    println!("solve_clamped reaches {:.4} instead", arm.forward(&clamped).1);

    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/arm_swivel.svg");
    std::fs::create_dir_all(path.parent().expect("docs folder"))?;
    std::fs::write(&path, swivel_sweep_svg(&arm, Vec3::new(1.1, 1.1, 1.1))?)?;
    println!("\nwrote {}", path.canonicalize()?.display());
    Ok(())
}

/// An oblique view: x to the right and slightly down, y receding up-right, z up.
fn project(p: Vec3) -> (f32, f32) {
    let scale = 125.0;
    (230.0 + scale * (p.x - 0.45 * p.y), 390.0 - scale * (p.z + 0.35 * p.y - 0.25 * p.x))
}

fn swivel_sweep_svg(arm: &Arm, target: Vec3) -> Result<String, Box<dyn std::error::Error>> {
    let mut svg = String::new();
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 640 460" font-family="sans-serif" font-size="13">"#
    )?;
    writeln!(svg, r#"<rect width="640" height="460" fill="white"/>"#)?;
    // Axes.
    for (axis, label, colour) in [(Vec3::X, "x", "#c0392b"), (Vec3::Y, "y", "#27ae60"), (Vec3::Z, "z", "#2980b9")] {
        let (x0, y0) = project(Vec3::ZERO);
        let (x1, y1) = project(axis * 1.2);
        writeln!(
            svg,
            r#"<line x1="{x0:.1}" y1="{y0:.1}" x2="{x1:.1}" y2="{y1:.1}" stroke="{colour}" stroke-width="1.5"/>"#
        )?;
        writeln!(svg, r#"<text x="{:.1}" y="{:.1}" fill="{colour}">{label}</text>"#, x1 + 4.0, y1 - 4.0)?;
    }
    // The elbow circle, traced by the solver over a full swivel turn.
    let steps = 96;
    let mut circle = String::new();
    for i in 0..=steps {
        let swivel = -PI + 2.0 * PI * i as f32 / steps as f32;
        let (elbow, _) = arm.forward(&arm.solve(target, swivel)?);
        let (x, y) = project(elbow);
        write!(circle, "{}{x:.1},{y:.1} ", if i == 0 { "M" } else { "L" })?;
    }
    writeln!(svg, r##"<path d="{circle}" fill="none" stroke="#888" stroke-dasharray="4 3"/>"##)?;
    // The arm at eight swivel angles, coloured by angle.
    for i in 0..8 {
        let swivel = -PI + 2.0 * PI * i as f32 / 8.0;
        let (elbow, wrist) = arm.forward(&arm.solve(target, swivel)?);
        let hue = 360.0 * i as f32 / 8.0;
        let points = [Vec3::ZERO, elbow, wrist].map(project);
        let d: Vec<String> = points.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
        writeln!(
            svg,
            r#"<polyline points="{}" fill="none" stroke="hsl({hue:.0},70%,45%)" stroke-width="3" stroke-linejoin="round"/>"#,
            d.join(" ")
        )?;
        let (x, y) = points[1];
        writeln!(svg, r#"<circle cx="{x:.1}" cy="{y:.1}" r="4" fill="hsl({hue:.0},70%,45%)"/>"#)?;
        writeln!(
            svg,
            r#"<text x="{:.1}" y="{:.1}" fill="hsl({hue:.0},70%,35%)" font-size="11">{swivel:+.2}</text>"#,
            x + 6.0,
            y + 4.0
        )?;
    }
    let (sx, sy) = project(Vec3::ZERO);
    let (wx, wy) = project(target);
    writeln!(
        svg,
        r#"<circle cx="{sx:.1}" cy="{sy:.1}" r="6" fill="black"/><text x="{:.1}" y="{:.1}">shoulder</text>"#,
        sx + 8.0,
        sy + 16.0
    )?;
    writeln!(
        svg,
        r#"<circle cx="{wx:.1}" cy="{wy:.1}" r="6" fill="none" stroke="black" stroke-width="2"/><text x="{:.1}" y="{:.1}">wrist target {target:.1}</text>"#,
        wx + 10.0,
        wy - 8.0
    )?;
    writeln!(
        svg,
        r#"<text x="16" y="24" font-size="15">Elbow circle of the arm L1 = 1.4, L2 = 1.3: swivel angles (radians) from −π to π</text>"#
    )?;
    writeln!(
        svg,
        r##"<text x="16" y="44" fill="#555">swivel 0 puts the elbow towards +Z; positive swivel turns right-handed about shoulder→wrist</text>"##
    )?;
    writeln!(svg, "</svg>")?;
    Ok(svg)
}

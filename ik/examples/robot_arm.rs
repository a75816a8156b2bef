//! A KUKA iiwa 7 follows a smooth path: the flange draws a tilted circle, turning as it goes, and
//! each pose is solved nearest the last joints (`Srs::solve_nearest`). Prints the joints
//! along the way with the arm angle and the forward-kinematics error, and draws the arm at
//! a few steps and the feasible arm-angle intervals of every step into `docs/robot_arm.svg`.
//!
//! Run with `cargo run --release --example robot_arm`.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

use glam::{DAffine3, DMat3, DVec3};
use ik::{ArmAngles, Srs};

/// Steps along the circle.
const STEPS: usize = 120;

/// The home joints: the path starts at their flange pose.
const HOME: [f64; 7] = [0.0, 0.6, 0.0, -1.2, 0.0, 1.3, 0.0];

/// The flange pose at step `i`: a tilted circle of radius 0.15 m through the home pose's
/// flange, the flange turning to and fro about the base's Z axis as it goes.
fn pose(arm: &Srs, i: usize) -> DAffine3 {
    let home = arm.forward(&HOME);
    let t = 2.0 * PI * i as f64 / STEPS as f64;
    let offset = DVec3::new(0.04 * t.sin(), 0.15 * (t.cos() - 1.0), 0.15 * t.sin());
    let rotation = DMat3::from_rotation_z(0.3 * t.sin()) * home.matrix3;
    DAffine3::from_mat3_translation(rotation, home.translation + offset)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = Srs::kuka_iiwa7();
    let poses: Vec<DAffine3> = (0..=STEPS).map(|i| pose(&arm, i)).collect();
    let mut joints = vec![[0.0; 7]; poses.len()];
    arm.solve_many(&poses, &HOME, &mut joints)?;

    println!("KUKA iiwa 7: the flange on a circle, each pose solved nearest the last joints\n");
    println!("{:>4}  {:<62} {:>7} {:>9}", "step", "joints (degrees)", "ψ", "FK error");
    let mut largest_step: f64 = 0.0;
    for (i, (q, target)) in joints.iter().zip(&poses).enumerate() {
        if i > 0 {
            let step = q.iter().zip(&joints[i - 1]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            largest_step = largest_step.max(step);
        }
        if i % 10 == 0 {
            let degrees: Vec<String> = q.iter().map(|x| format!("{:+7.2}", x.to_degrees())).collect();
            let error = arm.forward(q).translation.distance(target.translation);
            println!("{i:>4}  {} {:>7.3} {error:>9.2e}", degrees.join(" "), arm.arm_angle(q));
        }
    }
    println!("\nlargest change of a joint between steps: {:.2}°", largest_step.to_degrees());
    let config = arm.configuration(&joints[0]);
    println!("configuration: {config:?}");

    let intervals: Vec<ArmAngles> =
        poses.iter().map(|p| arm.feasible_arm_angles(*p, config)).collect::<Result<_, _>>()?;
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/robot_arm.svg");
    std::fs::create_dir_all(path.parent().expect("docs folder"))?;
    std::fs::write(&path, svg(&arm, &joints, &intervals)?)?;
    println!("\nwrote {}", path.canonicalize()?.display());
    Ok(())
}

/// The joint positions of `q`: base, shoulder, elbow, wrist centre, flange. (Forward
/// kinematics of the arm cut short: the lengths past a point set to zero.)
fn skeleton(arm: &Srs, q: &[f64; 7]) -> [DVec3; 5] {
    let cut = |elbow_wrist: f64, wrist_flange: f64| Srs { elbow_wrist, wrist_flange, tool: None, ..*arm };
    [
        DVec3::ZERO,
        DVec3::new(0.0, 0.0, arm.base_shoulder),
        cut(0.0, 0.0).forward(q).translation,
        cut(arm.elbow_wrist, 0.0).forward(q).translation,
        arm.forward(q).translation,
    ]
}

/// An oblique view of the workspace: x to the lower right, y to the right, z up.
fn project(p: DVec3) -> (f64, f64) {
    (170.0 + 330.0 * (p.y + 0.45 * p.x), 420.0 - 330.0 * (p.z - 0.25 * p.x))
}

fn svg(arm: &Srs, joints: &[[f64; 7]], intervals: &[ArmAngles]) -> Result<String, std::fmt::Error> {
    let mut svg = String::new();
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 960 480" font-family="sans-serif" font-size="13">"#
    )?;
    writeln!(svg, r#"<rect width="960" height="480" fill="white"/>"#)?;
    writeln!(svg, r#"<text x="20" y="24" font-size="15">KUKA iiwa 7 following a circle (solve_nearest)</text>"#)?;
    // The flange's path.
    let trace: Vec<String> = joints
        .iter()
        .map(|q| {
            let (x, y) = project(arm.forward(q).translation);
            format!("{x:.1},{y:.1}")
        })
        .collect();
    writeln!(svg, r##"<polyline points="{}" fill="none" stroke="#888" stroke-dasharray="4 3"/>"##, trace.join(" "))?;
    // The arm at a few steps.
    let shown = 6;
    for k in 0..shown {
        let i = k * (joints.len() - 1) / shown;
        let hue = 360.0 * k as f64 / shown as f64;
        let points: Vec<String> = skeleton(arm, &joints[i])
            .iter()
            .map(|&p| {
                let (x, y) = project(p);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        writeln!(
            svg,
            r#"<polyline points="{}" fill="none" stroke="hsl({hue:.0},65%,45%)" stroke-width="3" stroke-linejoin="round"/>"#,
            points.join(" ")
        )?;
        for point in &points[1..4] {
            let (x, y) = point.split_once(',').expect("a point");
            writeln!(svg, r#"<circle cx="{x}" cy="{y}" r="4" fill="hsl({hue:.0},65%,35%)"/>"#)?;
        }
    }
    let (bx, by) = project(DVec3::ZERO);
    writeln!(svg, r##"<rect x="{:.1}" y="{by:.1}" width="40" height="10" fill="#444"/>"##, bx - 20.0)?;

    // The feasible arm angles of every step, and the solved one.
    let (left, top, width, height) = (560.0, 60.0, 370.0, 360.0);
    let x_of = |i: usize| left + width * i as f64 / (joints.len() - 1) as f64;
    let y_of = |psi: f64| top + height * (PI - psi) / (2.0 * PI);
    writeln!(svg, r#"<text x="{left}" y="44">feasible arm angles ψ (shaded) and the solved ψ, per step</text>"#)?;
    for (i, angles) in intervals.iter().enumerate() {
        let w = width / (joints.len() - 1) as f64 + 0.5;
        for &(lo, hi) in angles.intervals() {
            writeln!(
                svg,
                r##"<rect x="{:.1}" y="{:.1}" width="{w:.1}" height="{:.1}" fill="#9cc8e8"/>"##,
                x_of(i) - 0.5 * w,
                y_of(hi),
                y_of(lo) - y_of(hi)
            )?;
        }
    }
    let solved: Vec<String> =
        joints.iter().enumerate().map(|(i, q)| format!("{:.1},{:.1}", x_of(i), y_of(arm.arm_angle(q)))).collect();
    writeln!(svg, r##"<polyline points="{}" fill="none" stroke="#c03" stroke-width="2"/>"##, solved.join(" "))?;
    writeln!(svg, r##"<rect x="{left}" y="{top}" width="{width}" height="{height}" fill="none" stroke="#444"/>"##)?;
    for (psi, label) in [(PI, "π"), (0.0, "0"), (-PI, "−π")] {
        writeln!(svg, r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{label}</text>"#, left - 6.0, y_of(psi) + 4.0)?;
    }
    writeln!(
        svg,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">step</text>"#,
        left + 0.5 * width,
        top + height + 20.0
    )?;
    writeln!(svg, "</svg>")?;
    Ok(svg)
}

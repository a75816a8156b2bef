//! A small skeleton — an arm and a leg — built from `Mat4`s with a bind pose that is not the
//! kernel's canonical arm, animated over time: each chain's target and pole vector move, the
//! arm's swivel is kept inside joint limits (an elbow range and a shoulder cone), and
//! `TwoBoneIk` turns each chain onto its target. Prints every frame and draws them, with the
//! elbow circle's feasible arcs and the chosen elbow, into `docs/rig.svg`.
//!
//! `cargo run --release --example rig`

use std::fmt::Write as _;
use std::path::PathBuf;

use glam::{Mat4, Quat, Vec3};
use ik::{Arm, Cone, JointLimits, TwoBoneIk};

/// A chain of three joints: the start joint's model transform and the mid and end joints'
/// local transforms (bones along each joint's local +Y, the mid joint hinging about local −Z
/// opening, as in many rigs).
struct Chain {
    name: &'static str,
    start: Mat4,
    mid_local: Mat4,
    end_local: Mat4,
}

impl Chain {
    /// The model transforms after local corrections of the start and mid joints.
    fn model(&self, start_correction: Quat, mid_correction: Quat) -> [Mat4; 3] {
        let start = self.start * Mat4::from_quat(start_correction);
        let mid = start * self.mid_local * Mat4::from_quat(mid_correction);
        [start, mid, mid * self.end_local]
    }
}

fn skeleton() -> [Chain; 2] {
    // The shoulder, turned and tilted in its bind pose; the elbow bent by 0.5 rad.
    let arm = Chain {
        name: "arm",
        start: Mat4::from_rotation_translation(
            Quat::from_rotation_z(-1.9) * Quat::from_rotation_x(0.3),
            Vec3::new(0.25, 0.0, 1.45),
        ),
        mid_local: Mat4::from_rotation_translation(Quat::from_rotation_z(0.5), Vec3::Y * 0.30),
        end_local: Mat4::from_translation(Vec3::Y * 0.27),
    };
    // The hip, pointing down; the knee slightly bent.
    let leg = Chain {
        name: "leg",
        start: Mat4::from_rotation_translation(Quat::from_rotation_x(std::f32::consts::PI), Vec3::new(0.12, 0.0, 0.95)),
        mid_local: Mat4::from_rotation_translation(Quat::from_rotation_z(-0.2), Vec3::Y * 0.45),
        end_local: Mat4::from_translation(Vec3::Y * 0.43),
    };
    [arm, leg]
}

/// One solved frame of a chain, for printing and drawing.
struct Frame {
    joints: [Vec3; 3],
    target: Vec3,
    pole: Vec3,
    /// The arm's elbow circle and its feasible swivels.
    circle: Option<ElbowCircle>,
    reached: bool,
}

/// An elbow circle: its centre, the radius vectors at swivel 0 and π/2, and the feasible
/// swivel intervals.
struct ElbowCircle {
    centre: Vec3,
    zero: Vec3,
    quarter: Vec3,
    feasible: Vec<(f64, f64)>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let chains = skeleton();
    // The arm's limits, in model directions about the shoulder: the upper arm within 49° of
    // out, forward and down, the elbow bending at most 2.6 rad.
    let limits = JointLimits {
        elbow: (0.0, 2.6),
        shoulder_cone: Some(Cone { axis: Vec3::new(1.0, -0.5, -0.5), half_angle: 0.85 }),
        shoulder_twist: None,
    };
    let frames = 6;
    let mut solved: Vec<[Frame; 2]> = Vec::new();
    for frame in 0..frames {
        let time = frame as f32 / (frames - 1) as f32;
        let angle = std::f32::consts::TAU * time;
        // The hand circles in front of the shoulder; its pole sweeps from down over the back to up.
        let hand_target = Vec3::new(0.55 + 0.12 * angle.cos(), -0.25 + 0.15 * angle.sin(), 1.25 + 0.15 * angle.sin());
        let hand_pole = Quat::from_rotation_x(0.8 + 3.0 * time) * Vec3::new(0.0, 0.3, -1.0);
        // The foot steps forward and up; the knee points forward.
        let foot_target = Vec3::new(0.12, -0.35 * (angle.sin()), 0.12 + 0.12 * (1.0 - angle.cos()));
        let foot_pole = Vec3::new(0.0, -1.0, 0.1);
        let mut pair = Vec::new();
        for (chain, target, pole) in [(&chains[0], hand_target, hand_pole), (&chains[1], foot_target, foot_pole)] {
            let [start, mid, end] = chain.model(Quat::IDENTITY, Quat::IDENTITY);
            let s = start.w_axis.truncate();
            let mut circle = None;
            let mut pole_used = pole;
            if chain.name == "arm" {
                // Limits: the swivel the pole asks for, moved into the feasible ranges, then
                // handed to the chain as the pole towards the chosen elbow.
                let l1 = (mid.w_axis - start.w_axis).truncate().length();
                let l2 = (end.w_axis - mid.w_axis).truncate().length();
                let arm = Arm::new(l1, l2)?;
                // A target out of the arm's reach is taken at the nearest reachable distance
                // (TwoBoneIk points the chain at it the same way).
                let (min, max) = arm.reach();
                let relative = (target - s).normalize() * (target - s).length().clamp(min, max);
                let wanted = arm.swivel_of(pole, relative);
                let ranges = arm.feasible_swivels(relative, &limits)?;
                let used = match arm.solve_limited(relative, wanted, &limits) {
                    Ok(limited) => {
                        let (elbow, _) = arm.forward(&limited.pose);
                        pole_used = elbow.reject_from(relative);
                        format!("{:+.3}", limited.swivel)
                    }
                    Err(ik::IkError::OutsideLimits) => {
                        "none: no swivel is feasible, the pole is used as is".to_string()
                    }
                    Err(error) => return Err(error.into()),
                };
                // The elbow circle: swivel 0 and a quarter turn.
                let zero = arm.forward(&arm.solve(relative, 0.0)?).0;
                let quarter = arm.forward(&arm.solve(relative, std::f32::consts::FRAC_PI_2)?).0;
                let n = relative.normalize();
                let centre = n * zero.dot(n);
                circle = Some(ElbowCircle {
                    centre: s + centre,
                    zero: zero - centre,
                    quarter: quarter - centre,
                    feasible: ranges.intervals().to_vec(),
                });
                println!(
                    "frame {frame} arm: swivel asked {wanted:+.3}, feasible {:?}, used {used}",
                    ranges.intervals().iter().map(|(a, b)| format!("[{a:+.2}, {b:+.2}]")).collect::<Vec<_>>(),
                );
            }
            let job = TwoBoneIk {
                start,
                mid,
                end,
                target,
                pole: pole_used,
                mid_axis: -Vec3::Z,
                twist: 0.0,
                soften: 0.97,
                weight: 1.0,
            };
            let out = job.solve()?;
            let joints = chain.model(out.start, out.mid).map(|m| m.w_axis.truncate());
            println!(
                "frame {frame} {}: target {target:.3}, end {:.3} ({} reached), start correction {:.3}, mid {:.3}",
                chain.name,
                joints[2],
                if out.reached { "" } else { "not" },
                out.start,
                out.mid
            );
            pair.push(Frame { joints, target, pole, circle, reached: out.reached });
        }
        let [arm, leg]: [Frame; 2] = pair.try_into().map_err(|_| "two chains")?;
        solved.push([arm, leg]);
    }
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/rig.svg");
    std::fs::create_dir_all(path.parent().ok_or("docs folder")?)?;
    std::fs::write(&path, svg(&solved)?)?;
    println!("\nwrote {}", path.canonicalize()?.display());
    Ok(())
}

/// A side view (model −Y towards the viewer's right, Z up), one panel per frame.
fn svg(frames: &[[Frame; 2]]) -> Result<String, std::fmt::Error> {
    let (panel, height) = (190.0f32, 420.0f32);
    let width = panel * frames.len() as f32;
    let mut svg = String::new();
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">"#
    )?;
    writeln!(svg, r#"<rect width="{width}" height="{height}" fill="white"/>"#)?;
    for (i, pair) in frames.iter().enumerate() {
        let origin = panel * i as f32;
        let project =
            |p: Vec3| (origin + 100.0 - 200.0 * (p.y - 0.3 * p.x), height - 40.0 - 200.0 * (p.z + 0.15 * p.x));
        writeln!(svg, r#"<text x="{:.1}" y="18">frame {i}</text>"#, origin + 8.0)?;
        for frame in pair {
            if let Some(ElbowCircle { centre, zero, quarter, feasible }) = &frame.circle {
                // The elbow circle: grey where the limits exclude the swivel, green where allowed.
                let point = |s: f64| project(*centre + *zero * (s as f32).cos() + *quarter * (s as f32).sin());
                let mut path = String::new();
                for k in 0..=96 {
                    let (x, y) = point(-std::f64::consts::PI + std::f64::consts::TAU * k as f64 / 96.0);
                    write!(path, "{}{x:.1},{y:.1} ", if k == 0 { "M" } else { "L" })?;
                }
                writeln!(svg, r##"<path d="{path}" fill="none" stroke="#bbb" stroke-dasharray="3 2"/>"##)?;
                for &(from, to) in feasible {
                    let mut arc = String::new();
                    for k in 0..=32 {
                        let (x, y) = point(from + (to - from) * k as f64 / 32.0);
                        write!(arc, "{}{x:.1},{y:.1} ", if k == 0 { "M" } else { "L" })?;
                    }
                    writeln!(svg, r##"<path d="{arc}" fill="none" stroke="#2a2" stroke-width="2.5"/>"##)?;
                }
            }
            let [a, b, c] = frame.joints.map(project);
            writeln!(
                svg,
                r##"<polyline points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="none" stroke="#345" stroke-width="4" stroke-linecap="round"/>"##,
                a.0, a.1, b.0, b.1, c.0, c.1
            )?;
            writeln!(svg, r##"<circle cx="{:.1}" cy="{:.1}" r="4.5" fill="#e63"/>"##, b.0, b.1)?;
            let (tx, ty) = project(frame.target);
            let colour = if frame.reached { "#2a2" } else { "#c33" };
            writeln!(
                svg,
                r#"<circle cx="{tx:.1}" cy="{ty:.1}" r="6" fill="none" stroke="{colour}" stroke-width="1.5"/>"#
            )?;
            let (px, py) = project(frame.joints[1] + frame.pole.normalize() * 0.12);
            writeln!(
                svg,
                r##"<line x1="{:.1}" y1="{:.1}" x2="{px:.1}" y2="{py:.1}" stroke="#96c" stroke-dasharray="2 2"/>"##,
                b.0, b.1
            )?;
        }
    }
    writeln!(
        svg,
        r##"<text x="8" y="{:.1}" fill="#555">bones (mid joint orange), target circle (green: reached), pole (purple), the arm's elbow circle with its feasible swivels (green)</text>"##,
        height - 8.0
    )?;
    writeln!(svg, "</svg>")?;
    Ok(svg)
}

//! The paper's first step, the elbow point, written in `cga!` (Hildenbrand et al. 2006,
//! section 2): the elbow lies on the circle where the sphere of radius L1 about the
//! shoulder meets the sphere of radius L2 about the wrist, and the swivel plane picks the
//! point on it.
//!
//! Run with `cargo run --release --example elbow_point`.

use cga_core::{cga_fn, DualCircle, Vector};
use glam::DVec3;

cga_fn! {
    /// The elbow point and the elbow circle for a wrist target, arm lengths and swivel angle.
    fn elbow_point<T: Scalar>(pwx: T, pwy: T, pwz: T, l1: T, l2: T, swivel: T) -> (Vector<T>, DualCircle<T>) {
        let pw = up(pwx, pwy, pwz);
        // The spheres about the wrist and about the shoulder (at the origin) meet in a circle.
        let s1: DualSphere = pw - 0.5 * l2 * l2 * einf;
        let s2: DualOriginSphere = e0 - 0.5 * l1 * l1 * einf;
        let c_e: DualCircle = s1 ^ s2;
        // The line shoulder → wrist, and the reference plane through it and +Z.
        let l_sw: DualLine = dual(e0 ^ pw ^ einf);
        let pe2 = up(0.0, 0.0, 1.0);
        let pi_reference: DualPlane = dual(pe2 ^ pw ^ e0 ^ einf);
        // Swivel the plane about the line: the rotor is the normalised line as a quaternion.
        let q_swivel: Rotor = cos(0.5 * swivel) + sin(0.5 * swivel) * l_sw / norm(l_sw);
        let pi_swivel: DualPlane = q_swivel * pi_reference * reverse(q_swivel);
        // The plane cuts the circle in a point pair; split it and keep one point.
        let pp: PointPair = dual(c_e ^ pi_swivel);
        let einf_pp = einf << pp;
        let pe = grade((sqrt(scalar(pp << pp)) - pp) * inverse(einf_pp), 1);
        let elbow: Vector = down(pe);
        (elbow, c_e)
    }
    /// The same block as data: its generated code and what it costs.
    const ELBOW_EXPANSION;
}

fn main() {
    let (l1, l2) = (1.4, 1.3);
    println!("arm: upper arm L1 = {l1}, forearm L2 = {l2}, shoulder at the origin");
    for (wrist, swivel) in [
        (DVec3::new(1.1, 1.1, 1.1), 0.0),
        (DVec3::new(1.1, 1.1, 1.1), std::f64::consts::FRAC_PI_2),
        (DVec3::new(0.5, -1.0, 1.5), 1.0),
    ] {
        let (elbow, circle) = elbow_point(wrist.x, wrist.y, wrist.z, l1, l2, swivel);
        let elbow = DVec3::from(elbow);
        println!("\nwrist {wrist:.4}, swivel {swivel:.4} rad");
        println!("  elbow point         {elbow:.6}");
        println!("  |elbow|  - L1       {:+.2e}", elbow.length() - l1);
        println!("  |wrist - elbow| - L2 {:+.2e}", (wrist - elbow).length() - l2);
        println!(
            "  circle e0inf = {:.6} (the paper: -0.5 (|pw|² + L1² - L2²) = {:.6})",
            circle.e0inf,
            -0.5 * (wrist.length_squared() + l1 * l1 - l2 * l2)
        );
    }
    println!("\ncost of the expanded block: {}", ELBOW_EXPANSION.operations);
}

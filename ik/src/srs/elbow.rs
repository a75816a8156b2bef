//! The elbow's triangle: shoulder, elbow and wrist centre, of sides `d_se`, `d_ew` and the
//! wrist's distance. The elbow lies on the circle where the sphere of radius `d_se` about the
//! shoulder meets the sphere of radius `d_ew` about the wrist; the bend θ4 and the angle at the
//! shoulder are read from that circle's centre and radius.

#[cfg(not(any(feature = "std", test)))]
use crate::float::Float as _;

/// `((cos |θ4|, sin |θ4|), (cos α, sin α))` for upper arm `d_se`, forearm `d_ew` and wrist
/// distance `distance`, α the angle at the shoulder between the upper arm and the wrist. Out
/// of reach is clamped (a straight or folded arm). Both pairs are unit.
///
/// The squared sines come as products of differences `(D − L)(D + L)` and `(L − Δ)(L + Δ)`
/// (Heron's form, `D = d_se + d_ew`, `Δ = |d_se − d_ew|`): at a straight arm `D − L` is exact,
/// so θ4 keeps its digits where `1 − cos²` would lose half of them.
#[inline]
pub(crate) fn elbow_circle(d_se: f64, d_ew: f64, distance: f64) -> ((f64, f64), (f64, f64)) {
    let (sum, difference) = (d_se + d_ew, (d_se - d_ew).abs());
    let twice = 2.0 * d_se * d_ew;
    // 1 − cos θ4 and 1 + cos θ4, each ≥ 0.
    let one_minus = ((sum - distance) * (sum + distance)).max(0.0) / twice;
    let one_plus = ((distance - difference) * (distance + difference)).max(0.0) / twice;
    let (c4, s4) = unit(0.5 * (one_plus - one_minus), (one_minus * one_plus).sqrt(), (1.0, 0.0));
    // The wrist from the shoulder in the upper arm's frame: d_se + d_ew cos θ4 along it,
    // d_ew sin θ4 across.
    let at_shoulder = unit(d_se + d_ew * c4, d_ew * s4, (1.0, 0.0));
    ((c4, s4), at_shoulder)
}

/// `(x, y) / |(x, y)|`, or `otherwise` for the zero vector.
#[inline(always)]
fn unit(x: f64, y: f64, otherwise: (f64, f64)) -> (f64, f64) {
    let h = x.hypot(y);
    if h > 0.0 && h.is_finite() {
        (x / h, y / h)
    } else {
        otherwise
    }
}

/// The elbow, from the shoulder, for the wrist centre at `distance` along the unit `n` (not on
/// the base axis), at the arm angle of cosine `cos_psi` and sine `sin_psi`: the point of the
/// circle where the shoulder's sphere of radius `d_se` meets the wrist's sphere of radius
/// `d_ew`, turned by ψ about the shoulder→wrist line from the reference plane (the plane
/// through the base axis and the wrist), on the side `side` (+1: the side of the base's `+Z`,
/// which θ4 < 0 bends to; −1: the other).
#[allow(clippy::too_many_arguments)]
pub(crate) fn elbow_point(
    distance: f64,
    n: glam::DVec3,
    d_se: f64,
    d_ew: f64,
    cos_psi: f64,
    sin_psi: f64,
    side: f64,
) -> glam::DVec3 {
    let (nx, ny, nz, d) = (n.x, n.y, n.z, distance);
    let (l1, l2) = (d_se, d_ew);
    // L1² as L2² + delta, factored, so that L2² cancels exactly in the circle's plane.
    let delta = (l1 - l2) * (l1 + l2);
    let p: cga_core::Vector<f64> = cga_core::cga! {
        let n: Vector = unit(nx * e1 + ny * e2 + nz * e3);
        let wrist = up(d * n);
        let s_wrist: DualSphere = wrist - 0.5 * l2 * l2 * einf;
        let s_shoulder: DualOriginSphere = e0 - 0.5 * (l2 * l2 + delta) * einf;
        let c_e: DualCircle = s_wrist ^ s_shoulder;              // the elbow circle
        let l_sw: DualLine = dual(e0 ^ up(n) ^ einf);            // shoulder → wrist, unit
        let pi_reference: DualPlane = dual(up(0.0, 0.0, 1.0) ^ up(n) ^ e0 ^ einf);
        let pi_norm = norm(pi_reference);
        // q v ~q = v (cos ψ − sin ψ l_sw) for v ⟂ l_sw: the turn by ψ about the line.
        let turn: Rotor = cos_psi - sin_psi * l_sw;
        let pi_circle: DualPlane = einf << c_e;                  // the circle's plane
        let along = cut(-(pi_circle << e0) / (pi_circle << pi_circle) * d);
        let radius_squared = max(l1 * l1 - along * along, 0.0);
        // In the reference plane, ⟂ l_sw, towards +Z; then turned.
        let towards: Vector = (pi_reference << l_sw) * turn / pi_norm;
        along * n + side * sqrt(radius_squared) * towards
    };
    glam::DVec3::new(p.e1, p.e2, p.e3)
}

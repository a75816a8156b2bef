use cga_core::cga;

fn main() {
    let (x, y) = (1.0f64, 2.0);
    // A vector with e0 = 2 is neither a Sphere (e0 = 1) nor a Plane (no e0).
    let _ = cga! { x * e1 + y * e0 };
}

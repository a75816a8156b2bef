use cga_core::{cga, Sphere};

fn main() {
    let (x, y, z) = (1.0f64, 2.0, 3.0);
    // A Sphere has e0 = 1; twice a point does not.
    let _: Sphere<f64> = cga! { let s: Sphere = 2.0 * up(x, y, z); s };
}

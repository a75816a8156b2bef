use cga_core::{cga, DualSphere};

fn main() {
    let (x, y, z) = (1.0f64, 2.0, 3.0);
    // A DualSphere has e0 = 1; twice a point does not.
    let _: DualSphere<f64> = cga! { let s: DualSphere = 2.0 * up(x, y, z); s };
}

use cga_core::{cga, Vector};

fn main() {
    let (x, y) = (1.0f64, 2.0);
    // A free name is a Rust scalar, so a typo is rustc's "cannot find value", at the typo.
    let _: Vector<f64> = cga! { x * e1 + yy * e2 };
    let _ = y;
}

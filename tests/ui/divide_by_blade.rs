use cga_core::{cga, Vector};

fn main() {
    let x = 2.0f64;
    // Division is by scalars only; multiply by inverse(e2) instead.
    let _: Vector<f64> = cga! { x * e1 / e2 };
}

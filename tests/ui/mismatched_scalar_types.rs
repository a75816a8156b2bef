use cga_core::{cga, Vector};

fn main() {
    let x = 1.0f32;
    let y = 2.0f64;
    // All scalars of a block share one type; rustc points at the one that differs.
    let _: Vector<f32> = cga! { x * e1 + y * e2 };
}

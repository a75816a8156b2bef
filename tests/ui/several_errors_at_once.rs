use cga_core::{cga, Rotor};

fn main() {
    let (x, y) = (1.0f64, 2.0);
    // Every mistake in a block is reported, each at its own expression.
    let _: Rotor<f64> = cga! {
        let a: Vector = x * e12;
        let b = norm(y * e7);
        let c: DualLine = y * e1;
        a + b + c
    };
}

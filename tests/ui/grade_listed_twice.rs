use cga_core::{cga, Rotor};

fn main() {
    let x = 1.0f64;
    let _: Rotor<f64> = cga! { let r: Rotor = grade(x + x * e12 + e123, 0, 2, 0); r };
}

use cga_core::{cga, Rotor};

fn main() {
    let _: Rotor<f64> = cga! { e11 };
}

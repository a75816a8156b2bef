use cga_core::{cga, Vector};

fn main() {
    let x = 1.0f64;
    let _: Vector<f64> = cga! { x * e1 % e2 };
}

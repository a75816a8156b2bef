use cga_core::{cga, Vector};

fn main() {
    let x = 2.0f64;
    let _: Vector<f64> = cga! { (x * e1) & 3.0 };
}

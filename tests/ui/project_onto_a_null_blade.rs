use cga_core::{cga, Vector};

fn main() {
    let x = 1.0f64;
    // `einf` squares to 0: it has no inverse to project with.
    let _: Vector<f64> = cga! { project(x * e1, einf) };
}

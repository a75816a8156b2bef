use cga_core::{cga, Vector};

fn main() {
    let (x, k) = (2.0f64, 3.0f64);
    // A helper sees only its parameters: `k` must be passed in.
    let _: Vector<f64> = cga! {
        fn scaled(v: Vector) -> Vector { k * v }
        scaled(x * e1)
    };
}

use cga_core::{cga, Multivector};

fn main() {
    let x = 1.0f64;
    let _: Multivector<f64> = cga! { let m: Multivector = inverse(x * e1 + e12); m };
}

use cga_core::{cga, Multivector};

fn main() {
    let x = 1.0f64;
    // e0 ∧ einf generates a boost (a dilation), which `exp` does not take (yet).
    let _: Multivector<f64> = cga! { let r: Multivector = exp(x * (e0 ^ einf)); r };
}

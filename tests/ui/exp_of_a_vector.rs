use cga_core::{cga, Multivector};

fn main() {
    let x = 1.0f64;
    // `exp` is of a bivector: a rotation's plane, `x * e12`, not a vector.
    let _: Multivector<f64> = cga! { let r: Multivector = exp(x * e1); r };
}

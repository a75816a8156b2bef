use cga_core::{cga, Multivector};

fn main() {
    let x = 1.0f64;
    // `log` is of a motor (a rotor, translator or their product), not of a vector.
    let _: Multivector<f64> = cga! { let r: Multivector = log(x * e1); r };
}

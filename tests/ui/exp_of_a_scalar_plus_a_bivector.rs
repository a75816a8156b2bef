use cga_core::{cga, Multivector};

fn main() {
    let x = 1.0f64;
    // `exp` takes a scalar or a bivector; of a rotor (grades 0 and 2) it is not closed form.
    let _: Multivector<f64> = cga! { let r: Multivector = exp(x + e12); r };
}

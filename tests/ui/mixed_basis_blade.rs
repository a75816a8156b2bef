use cga_core::{cga, Multivector};

fn main() {
    let _: Multivector<f64> = cga! { let m: Multivector = e04; m };
}

use cga_core::{cga, Rotor};

fn main() {
    let r = Rotor::new(1.0f64, 0.0, 0.0, 0.0);
    // `sandwich` takes the versor and the value it applies to.
    let _: Rotor<f64> = cga! { let r: Rotor = r; sandwich(r) };
}

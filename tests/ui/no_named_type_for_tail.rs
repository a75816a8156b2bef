use cga_core::cga;

fn main() {
    let (x, y) = (1.0f64, 2.0);
    // A scalar plus a vector: no named type mixes grades 0 and 1 (only Multivector does).
    let _ = cga! { x + y * e1 };
}

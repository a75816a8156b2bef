use cga_core::cga;

fn main() {
    let (x, y) = (0.6f64, 0.8);
    // unit() declares |v| = 1 for a vector of named scalars; a sum is not one.
    let _: f64 = cga! { let n = unit((x + y) * e1 + y * e2 + x * e3); n << n };
}

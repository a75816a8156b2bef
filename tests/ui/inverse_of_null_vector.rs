use cga_core::{cga, Point};

fn main() {
    let (x, y, z) = (1.0f64, 2.0, 3.0);
    // A conformal point squares to zero, so it has no inverse.
    let _: Point<f64> = cga! { inverse(up(x, y, z)) };
}

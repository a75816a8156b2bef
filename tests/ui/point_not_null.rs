use cga_core::{cga, Point};

fn main() {
    let (x, y, z, r) = (1.0f64, 2.0, 3.0, 0.5);
    // A sphere of radius r is not a (null) point.
    let _: Point<f64> = cga! { let p: Point = up(x, y, z) - 0.5 * r * r * einf; p };
}

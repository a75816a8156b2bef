use cga_core::{cga, Point};

fn main() {
    let p = Point::new(1.0f64, 2.0, 3.0);
    // `e1 + e12` is no versor: its `v ~v` has a vector part, so `sandwich` would not keep
    // the grades of `p`.
    let _ = cga! { let p: Point = p; sandwich(e1 + e12, p) };
}

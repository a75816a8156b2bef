use cga_core::{cga_module, Point};

cga_module! {
    mod lines {
        // `a ^ b ^ einf` is the direct line: the error points here, at the helper's value.
        fn line_through(a: Point, b: Point) -> DualLine {
            a ^ b ^ einf
        }
    }
}

fn main() {
    let p = Point::new(0.0f64, 0.0, 0.0);
    let _ = lines::line_through(p, p);
}

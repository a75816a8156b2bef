use cga_core::{cga, DualCircle};

fn main() {
    let (x, y) = (1.0f64, 2.0);
    let _: DualCircle<f64> = cga! { meet(x * e1, y * e2) };
}

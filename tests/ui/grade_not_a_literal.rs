use cga_core::cga;

fn main() {
    let (x, k) = (1.0f64, 2.0f64);
    let _: f64 = cga! { grade(x * e12, k) };
}

use cga_core::cga;

fn main() {
    let x = 2.0f64;
    let _: f64 = cga! { sqrt(x + e1) };
}

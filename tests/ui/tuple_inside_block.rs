use cga_core::cga;

fn main() {
    let x = 1.0f64;
    let _: f64 = cga! { let t = (x, x); t };
}

use cga_core::cga;

fn main() {
    let x = 4.0f64;
    let _: f64 = cga! { x.sqrt() * 2.0 };
}

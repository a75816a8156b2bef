use cga_core::cga;

fn main() {
    let x = 2.0f64;
    let _: f64 = cga! {
        fn square(s: Scalar) -> Scalar { s * s }
        square(x, x)
    };
}

use cga_core::cga;

fn main() {
    let (x, y) = (2.0f64, 3.0f64);
    // `distance` takes points; a Euclidean vector is not one.
    let _: f64 = cga! {
        fn distance(a: Point, b: Point) -> Scalar { sqrt(-2.0 * scalar(a << b)) }
        distance(up(x, y, 0.0), x * e1)
    };
}

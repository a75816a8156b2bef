use cga_core::cga;

fn main() {
    let x = 2.0f64;
    // Helpers are expanded inline at compile time: a cycle of calls never ends.
    let _: f64 = cga! {
        fn halve(s: Scalar) -> Scalar { 0.5 * twice(s) }
        fn twice(s: Scalar) -> Scalar { 2.0 * halve(s) }
        halve(x)
    };
}

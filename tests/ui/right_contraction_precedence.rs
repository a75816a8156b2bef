use cga_core::cga;

// A precedence trap: Rust's `*` binds tighter than `>>`, so `a * b >> c` is `(a * b) >> c`,
// not the `a * (b >> c)` of the math convention (contractions before the geometric product).
// Meant as e1 * (e2 ⌊ e1) = 0, this is e12 ⌊ e1 = −e2, which no Scalar holds.
fn main() {
    let x = 1.0f64;
    let _: f64 = cga! { let s: Scalar = x * e1 * e2 >> e1; s };
}

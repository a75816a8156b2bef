use cga_core::cga;

// A precedence trap: Rust's `&` binds tighter than `^`, so the line through two points
// meeting a plane, `a ^ b ^ einf & plane`, is `a ^ b ^ (einf & plane)` — and einf meets a
// plane (which holds it) in exactly 0 — not the flat point `(a ^ b ^ einf) & plane`.
fn main() {
    let (x, y) = (1.0f64, 2.0f64);
    let _ = cga! {
        let a = up(x, 0.0, 0.0);
        let b = up(0.0, y, 1.0);
        let plane = up(0.0, 0.0, 0.0) ^ up(1.0, 0.0, 0.0) ^ up(0.0, 1.0, 0.0) ^ einf;
        normalize(a ^ b ^ einf & plane)
    };
}

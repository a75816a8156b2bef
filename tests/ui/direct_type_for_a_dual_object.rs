use cga_core::cga;

fn main() {
    let (x, y, z, r) = (1.0f64, 2.0, 3.0, 0.5);
    // `Sphere` is the direct form `a ^ b ^ c ^ d` (grade 4); centre and radius give the dual form.
    let _ = cga! { let s: Sphere = up(x, y, z) - 0.5 * r * r * einf; s };
}

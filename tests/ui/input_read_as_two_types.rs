use cga_core::{cga, DualSphere};

fn main() {
    let s = DualSphere::new(1.0f64, 0.0, 0.0, 0.5);
    let _: f64 = cga! { let a: DualSphere = s; let b: DualPlane = s; a << b };
}

use cga_core::{cga, Sphere};

fn main() {
    let s = Sphere::new(1.0f64, 0.0, 0.0, 0.5);
    let _: f64 = cga! { let a: Sphere = s; let b: Plane = s; a << b };
}

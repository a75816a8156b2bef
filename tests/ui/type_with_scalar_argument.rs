use cga_core::{cga, Sphere};

fn main() {
    let (x, y, z) = (1.0f32, 2.0, 3.0);
    let _: Sphere<f32> = cga! { let s: Sphere<f32> = up(x, y, z); s };
}

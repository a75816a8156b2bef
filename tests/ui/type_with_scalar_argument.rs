use cga_core::{cga, DualSphere};

fn main() {
    let (x, y, z) = (1.0f32, 2.0, 3.0);
    let _: DualSphere<f32> = cga! { let s: DualSphere<f32> = up(x, y, z); s };
}

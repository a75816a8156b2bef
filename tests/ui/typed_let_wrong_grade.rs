use cga_core::{cga, DualSphere};

fn main() {
    let (x, y, z, l1, l2) = (1.0f32, 1.0, 1.0, 1.4, 1.3);
    let _: DualSphere<f32> = cga! {
        let s1 = up(x, y, z) - 0.5 * l2 * l2 * einf;
        let s2 = e0 - 0.5 * l1 * l1 * einf;
        // The intersection of two spheres is a circle (a bivector), not a sphere.
        let c_e: DualSphere = s1 ^ s2;
        c_e
    };
}

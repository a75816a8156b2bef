use cga_core::cga;

fn main() {
    let x = 2.0f64;
    // `use` names a module defined with cga_module!, visible here.
    let _: f64 = cga! {
        use spheres;
        x
    };
}

//! Prints the generated code of the solver's `cga!` block and its operation counts.
//!
//! Run with `cargo run --example expansion -p ik`.

fn main() {
    println!("{}", ik::EXPANSION);
}

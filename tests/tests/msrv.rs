//! The minimum supported Rust version is honest: no library crate depends, through its normal
//! or build dependencies in this lockfile, on a crate that asks for a newer Rust than the
//! crate declares. (Our own code is held to it by clippy's `incompatible_msrv` lint, which
//! `.ci/run` runs with warnings as errors.)

use std::collections::{HashMap, HashSet};
use std::process::Command;

use serde_json::Value;

fn version(text: &str) -> (u64, u64, u64) {
    let mut parts = text.split('.').map(|p| p.parse::<u64>().unwrap());
    (parts.next().unwrap(), parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

#[test]
fn no_dependency_needs_a_newer_rust_than_the_library_crates_declare() {
    let output = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--locked"])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let metadata: Value = serde_json::from_slice(&output.stdout).unwrap();
    let packages: HashMap<&str, &Value> =
        metadata["packages"].as_array().unwrap().iter().map(|p| (p["id"].as_str().unwrap(), p)).collect();
    let nodes: HashMap<&str, &Value> =
        metadata["resolve"]["nodes"].as_array().unwrap().iter().map(|n| (n["id"].as_str().unwrap(), n)).collect();
    let mut checked = 0;
    for library in ["cga-macros", "cga-core", "ik"] {
        let (root, package) = packages.iter().find(|(_, p)| p["name"] == library).unwrap();
        let declared = package["rust_version"].as_str().unwrap_or_else(|| panic!("{library} declares no rust-version"));
        let mut stack = vec![*root];
        let mut seen = HashSet::new();
        while let Some(id) = stack.pop() {
            if !seen.insert(id) {
                continue;
            }
            let dependency = packages[id];
            if let Some(needed) = dependency["rust_version"].as_str() {
                assert!(
                    version(needed) <= version(declared),
                    "{library} declares rust-version {declared}, but its dependency {} {} needs {needed}",
                    dependency["name"],
                    dependency["version"]
                );
            }
            checked += 1;
            for edge in nodes[id]["deps"].as_array().unwrap() {
                let kinds = edge["dep_kinds"].as_array().unwrap();
                if kinds.iter().any(|k| k["kind"].is_null() || k["kind"] == "build") {
                    stack.push(edge["pkg"].as_str().unwrap());
                }
            }
        }
    }
    assert!(checked > 10, "only {checked} crates walked");
}

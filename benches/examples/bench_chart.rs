//! Draws the last `cargo bench -p benches --bench ik` run as `docs/benchmarks.svg`: ns per
//! solve of every implementation, f32 and f64, on a log scale, with the ratio to `cga`.
//!
//! `cargo bench -p benches --bench ik && cargo run --release -p benches --example bench_chart`
//!
//! It reads criterion's estimates (`target/criterion/ik_{f32,f64}/*/new/estimates.json`): the
//! slope where criterion fitted one (the number it prints), else the mean.

use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

use benches::TARGETS;

const IMPLEMENTATIONS: [&str; 7] =
    ["cga", "cga_batch", "cga_natural", "glam_by_hand", "conventional", "clifford_types", "dense_ga"];
const PRECISIONS: [(&str, &str); 2] = [("ik_f32", "#2f6fb0"), ("ik_f64", "#e08a2c")];

/// Nanoseconds per solve of one benchmark, or `None` if it has not been run.
fn ns_per_solve(criterion: &Path, group: &str, name: &str) -> Result<Option<f64>, Box<dyn Error>> {
    let path = criterion.join(group).join(name).join("new/estimates.json");
    let Ok(text) = std::fs::read_to_string(&path) else { return Ok(None) };
    let estimates: serde_json::Value = serde_json::from_str(&text)?;
    let estimate = ["slope", "mean"]
        .iter()
        .find_map(|kind| estimates[kind]["point_estimate"].as_f64())
        .ok_or_else(|| format!("{}: no slope or mean estimate", path.display()))?;
    Ok(Some(estimate / TARGETS as f64))
}

fn main() -> Result<(), Box<dyn Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("the workspace").to_path_buf();
    let criterion = root.join("target/criterion");
    let mut times = Vec::new();
    for name in IMPLEMENTATIONS {
        let row: Vec<Option<f64>> =
            PRECISIONS.iter().map(|(group, _)| ns_per_solve(&criterion, group, name)).collect::<Result<_, _>>()?;
        times.push((name, row));
    }
    let cga = times[0].1.clone();
    if cga.iter().any(Option::is_none) {
        return Err("no criterion results for cga: run `cargo bench -p benches --bench ik` first".into());
    }

    // Log scale, 1 ns to 1 ms.
    let (left, width, decades) = (120.0, 600.0, 6.0);
    let x = |ns: f64| left + width * ns.log10().clamp(0.0, decades) / decades;
    let (bar, gap, top) = (14.0, 10.0, 48.0);
    let height = top + IMPLEMENTATIONS.len() as f64 * (2.0 * bar + gap) + 40.0;
    let mut svg = String::new();
    writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 860 {height:.0}" font-family="sans-serif" font-size="12">"#
    )?;
    writeln!(svg, r#"<rect width="860" height="{height:.0}" fill="white"/>"#)?;
    writeln!(
        svg,
        r#"<text x="{left}" y="18" font-size="14">ns per solve (log scale) and time relative to cga — one run of cargo bench -p benches --bench ik</text>"#
    )?;
    for (i, (group, colour)) in PRECISIONS.iter().enumerate() {
        let legend = left + 140.0 * i as f64;
        writeln!(svg, r#"<rect x="{legend}" y="28" width="12" height="12" fill="{colour}"/>"#)?;
        writeln!(svg, r#"<text x="{}" y="38">{}</text>"#, legend + 16.0, &group[3..])?;
    }
    let bottom = height - 32.0;
    for decade in 0..=decades as i32 {
        let tick = x(10f64.powi(decade));
        let label = ["1 ns", "10 ns", "100 ns", "1 µs", "10 µs", "100 µs", "1 ms"][decade as usize];
        writeln!(svg, r##"<line x1="{tick}" y1="{top}" x2="{tick}" y2="{bottom}" stroke="#ddd"/>"##)?;
        writeln!(svg, r#"<text x="{tick}" y="{}" text-anchor="middle">{label}</text>"#, bottom + 16.0)?;
    }
    for (row, (name, row_times)) in times.iter().enumerate() {
        let y = top + row as f64 * (2.0 * bar + gap);
        writeln!(svg, r#"<text x="{}" y="{}" text-anchor="end">{name}</text>"#, left - 8.0, y + bar + 4.0)?;
        for (j, ((_, colour), time)) in PRECISIONS.iter().zip(row_times).enumerate() {
            let Some(ns) = time else { continue };
            let (y, end) = (y + j as f64 * bar, x(*ns));
            let ratio = ns / cga[j].expect("checked above");
            writeln!(
                svg,
                r#"<rect x="{left}" y="{y}" width="{:.1}" height="{}" fill="{colour}"/>"#,
                end - left,
                bar - 2.0
            )?;
            writeln!(
                svg,
                r#"<text x="{:.1}" y="{}">{} ({}×)</text>"#,
                end + 4.0,
                y + bar - 4.0,
                format_ns(*ns),
                three_digits(ratio)
            )?;
        }
    }
    writeln!(svg, "</svg>")?;
    let path = root.join("docs/benchmarks.svg");
    std::fs::write(&path, svg)?;
    println!("wrote {}", path.display());
    Ok(())
}

/// Three significant digits, in ns or µs.
fn format_ns(ns: f64) -> String {
    if ns >= 1000.0 {
        format!("{} µs", three_digits(ns / 1000.0))
    } else {
        format!("{} ns", three_digits(ns))
    }
}

/// `value` to three significant digits (no more than its integer part below 1000).
fn three_digits(value: f64) -> String {
    let decimals = (2 - value.abs().log10().floor() as i32).clamp(0, 2) as usize;
    format!("{value:.decimals$}")
}

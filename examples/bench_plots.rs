//! Draws the benchmark's plots from the CSV files `examples/bench.rs` writes: the cost of a frame against the
//! triangles per frame, the resolution and the enabled lights (`sweeps.csv`, one line per back end), and the
//! time/error trade-off of every setting on every scene (`results.csv`, one panel per scene, each point labelled
//! by its setting; PSNR against the exact reference where the scene has one, else against llvmpipe).
//!
//! Run: `cargo run --release --example bench_plots [-- BENCH_DIR OUT_DIR]` (defaults target/bench and docs),
//! after `cargo run --release --example bench` (results.csv) and `-- --sweeps` (sweeps.csv). Needs DejaVu Sans
//! (`apt-get install fonts-dejavu-core`).

#[path = "support/plot.rs"]
mod plot;

use plot::{Series, TradeoffPanel, TradeoffPoint, XAxis};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The settings of results.csv in the order of the key, with the short label drawn beside each point.
const SETTINGS: [(&str, &str); 10] = [
    ("llvmpipe", "llvm"),
    ("llvmpipe 1 thread", "llvm1"),
    ("softgl", "sgl"),
    ("softgl fastest-hint", "fast"),
    ("softgl 1 thread", "sgl1"),
    ("softgl phong", "phong"),
    ("softgl f64", "f64"),
    ("softgl depth32", "d32"),
    ("softpipe", "softpipe"),
    ("TinyGL", "TinyGL"),
];

/// A parsed CSV file: the header's column names and the rows' fields.
struct Csv {
    columns: HashMap<String, usize>,
    rows: Vec<Vec<String>>,
    path: PathBuf,
}

impl Csv {
    /// Reads `path`; an error that says how to make it when it is missing.
    fn read(path: &Path, make: &str) -> Result<Csv, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}; run the benchmark first: {make}", path.display()))?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or(format!("{} is empty", path.display()))?;
        let columns = header.split(',').enumerate().map(|(i, c)| (c.trim().to_string(), i)).collect();
        let rows = lines.map(|l| l.split(',').map(|f| f.trim().to_string()).collect()).collect();
        Ok(Csv { columns, rows, path: path.to_path_buf() })
    }

    /// The index of column `name`, or an error naming the file.
    fn col(&self, name: &str) -> Result<usize, String> {
        self.columns.get(name).copied().ok_or(format!("{}: no column {name}", self.path.display()))
    }
}

/// A number field: None for an empty field or "n/a"; "inf" is infinity.
fn num(field: Option<&String>) -> Result<Option<f64>, String> {
    match field.map(String::as_str) {
        None | Some("") | Some("n/a") => Ok(None),
        Some("inf") | Some("∞") => Ok(Some(f64::INFINITY)),
        Some(s) => s.parse().map(Some).map_err(|_| format!("not a number: {s:?}")),
    }
}

/// The trade-off panels, one per scene in the file's order: each setting's ms and its PSNR against the exact
/// reference where the scene has one (any row with an exact PSNR), else against llvmpipe.
fn tradeoff(csv: &Csv) -> Result<Vec<TradeoffPanel>, String> {
    let (scene, setting, ms) = (csv.col("scene")?, csv.col("setting")?, csv.col("ms")?);
    let (psnr, exact) = (csv.col("psnr_db")?, csv.col("exact_psnr_db")?);
    let mut panels: Vec<TradeoffPanel> = Vec::new();
    let mut has_exact: HashMap<String, bool> = HashMap::new();
    for r in &csv.rows {
        if num(r.get(exact))?.is_some() {
            has_exact.insert(r[scene].clone(), true);
        }
    }
    for r in &csv.rows {
        let name = r.get(scene).ok_or("short row")?;
        let ex = has_exact.contains_key(name);
        let Some(k) = SETTINGS.iter().position(|s| Some(&s.0.to_string()) == r.get(setting)) else {
            eprintln!("bench_plots: unknown setting {:?}, left out", r.get(setting));
            continue;
        };
        let (Some(t), Some(p)) = (num(r.get(ms))?, num(r.get(if ex { exact } else { psnr }))?) else { continue };
        if panels.last().is_none_or(|p| &p.scene != name) {
            panels.push(TradeoffPanel {
                scene: name.clone(),
                against: if ex { "exact".into() } else { "llvmpipe".into() },
                points: Vec::new(),
            });
        }
        let panel = panels.last_mut().expect("pushed");
        panel.points.push(TradeoffPoint { label: SETTINGS[k].1.into(), setting: k, ms: t, psnr: p });
    }
    Ok(panels)
}

/// The series of one sweep: one per back end (softgl, llvmpipe, TinyGL first), points sorted by x.
fn sweep(csv: &Csv, which: &str) -> Result<Vec<Series>, String> {
    let (sw, backend, x, ms) = (csv.col("sweep")?, csv.col("backend")?, csv.col("x")?, csv.col("ms")?);
    let mut out: Vec<Series> = Vec::new();
    for r in csv.rows.iter().filter(|r| r.get(sw).map(String::as_str) == Some(which)) {
        let (Some(xv), Some(t)) = (num(r.get(x))?, num(r.get(ms))?) else { continue };
        let name = r.get(backend).ok_or("short row")?;
        let i = match out.iter().position(|s| &s.name == name) {
            Some(i) => i,
            None => {
                out.push(Series { name: name.clone(), points: Vec::new() });
                out.len() - 1
            }
        };
        out[i].points.push((xv, t));
    }
    for s in &mut out {
        s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    // The legend in the same order in every plot: softgl, llvmpipe, TinyGL, then any other.
    let rank = |n: &str| ["softgl", "llvmpipe", "TinyGL"].iter().position(|&b| b == n).unwrap_or(3);
    out.sort_by_key(|s| rank(&s.name));
    if out.is_empty() {
        return Err(format!("{}: no rows of the {which} sweep", csv.path.display()));
    }
    Ok(out)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let bench = args.first().map_or(root.join("target/bench"), PathBuf::from);
    let out = args.get(1).map_or(root.join("docs"), PathBuf::from);
    if let Err(e) = plot::register_fonts() {
        eprintln!("bench_plots: {e}");
        std::process::exit(1);
    }
    std::fs::create_dir_all(&out).unwrap_or_else(|e| panic!("create {}: {e}", out.display()));
    let mut failed = false;
    let mut wrote = Vec::new();

    match Csv::read(&bench.join("results.csv"), "cargo run --release --example bench").and_then(|c| tradeoff(&c)) {
        Ok(panels) => {
            let settings: Vec<(String, String)> =
                SETTINGS.iter().map(|(full, short)| (short.to_string(), full.to_string())).collect();
            let path = out.join("tradeoff.png");
            match plot::tradeoff_plot(
                &path,
                "Time against error, per scene (1024×768; PSNR against the exact reference where there is one, else against llvmpipe)",
                &panels,
                &settings,
                4,
                (520, 400),
            ) {
                Ok(()) => wrote.push(path),
                Err(e) => {
                    eprintln!("bench_plots: {e}");
                    failed = true;
                }
            }
        }
        Err(e) => {
            eprintln!("bench_plots: {e}");
            failed = true;
        }
    }

    let plots = [
        (
            "triangles",
            "cost_triangles.png",
            "Frame time against triangles per frame (lit mesh, two lights, immediate mode)",
            "triangles per frame (log)",
            XAxis::LogPowers,
        ),
        (
            "resolution",
            "cost_resolution.png",
            "Frame time against resolution (fill scene, 256² … 4096²)",
            "pixels per frame (log scale; ticks at side × side)",
            XAxis::LogSquares,
        ),
        (
            "lights",
            "cost_lights.png",
            "Frame time against enabled positional lights (mesh200k's surface)",
            "enabled lights",
            XAxis::Linear,
        ),
    ];
    match Csv::read(&bench.join("sweeps.csv"), "cargo run --release --example bench -- --sweeps") {
        Ok(csv) => {
            for (which, file, title, x_desc, axis) in plots {
                let path = out.join(file);
                let r = sweep(&csv, which).and_then(|mut s| {
                    if axis == XAxis::LogSquares {
                        // x is pixels per side; plot pixels per frame.
                        for p in s.iter_mut().flat_map(|s| s.points.iter_mut()) {
                            p.0 *= p.0;
                        }
                    }
                    plot::cost_plot(&path, title, x_desc, axis, &s, (960, 620))
                });
                match r {
                    Ok(()) => wrote.push(path),
                    Err(e) => {
                        eprintln!("bench_plots: {e}");
                        failed = true;
                    }
                }
            }
        }
        Err(e) => {
            eprintln!("bench_plots: {e}");
            failed = true;
        }
    }
    for p in &wrote {
        println!("wrote {}", p.display());
    }
    if failed {
        std::process::exit(1);
    }
}

//! The memory benchmark: builds `examples/c/memory.c` against softgl and against Mesa's OSMesa (llvmpipe) and
//! reports, for both, (1) the bytes per pixel of a 1024×768 context with colour only, +depth 16 / 24 / 32,
//! +stencil 8 and +accum 16, beside the bytes its buffers need; (2) the heap and resident set over 10,000
//! frames of a small lit scene (256×256, four spheres), at frames 1, 100, 1,000 and 10,000; (3) a display list's
//! bytes per recorded vertex (glNormal3f + glVertex3f, and with glColor3f) for 10⁴ and 10⁵ vertices.
//!
//! Heap is glibc's allocated bytes (mallinfo2: uordblks + hblkhd), measured in the C program around what it
//! measures; the caller's colour buffer is allocated and touched before, so it is not counted. Prints a markdown
//! table and writes it to `target/bench/MEMORY.md`.
//!
//! Run: `cargo run --release --example bench_memory` (`-- --frames N` for another frame count).

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use support::{compile, lib_dir, softgl_args};

const W: u64 = 1024;
const H: u64 = 768;
/// The pixels of the 16×16 context whose growth is the per-context fixed cost.
const SMALL: u64 = 16 * 16;

/// Runs `bin` with `args` (without cargo's LD_LIBRARY_PATH, so that the rpath picks this run's libsoftgl.so);
/// the lines of its output split into words.
fn run(bin: &Path, args: &[String]) -> Result<Vec<Vec<String>>, String> {
    let o = Command::new(bin).env_remove("LD_LIBRARY_PATH").args(args).output().map_err(|e| e.to_string())?;
    if !o.status.success() {
        return Err(format!("{} {}: {}", bin.display(), args.join(" "), String::from_utf8_lossy(&o.stderr)));
    }
    Ok(String::from_utf8_lossy(&o.stdout).lines().map(|l| l.split_whitespace().map(String::from).collect()).collect())
}

/// The numbers after the line starting with `key` (e.g. "large HEAP RSS").
fn figures(lines: &[Vec<String>], key: &str) -> Result<Vec<f64>, String> {
    let l = lines.iter().find(|l| l.first().map(String::as_str) == Some(key)).ok_or(format!("no {key} line"))?;
    l[1..].iter().map(|v| v.parse().map_err(|_| format!("{key}: not a number {v:?}"))).collect()
}

/// A context's growth: (heap, rss) of the 16×16 context and of the 1024×768 one, in bytes.
struct ContextCost {
    small: (f64, f64),
    large: (f64, f64),
}

impl ContextCost {
    fn measure(bin: &Path, (d, s, a): (u32, u32, u32)) -> Result<ContextCost, String> {
        let args: Vec<String> =
            ["context".into(), W.to_string(), H.to_string(), d.to_string(), s.to_string(), a.to_string()].into();
        let out = run(bin, &args)?;
        let (sm, lg) = (figures(&out, "small")?, figures(&out, "large")?);
        Ok(ContextCost { small: (sm[0], sm[1]), large: (lg[0], lg[1]) })
    }

    /// Heap bytes per pixel of the whole 1024×768 context.
    fn heap_per_pixel(&self) -> f64 {
        self.large.0 / (W * H) as f64
    }

    /// Heap bytes per pixel past the per-context fixed cost: (large − small) / (pixels − 256).
    fn marginal_per_pixel(&self) -> f64 {
        (self.large.0 - self.small.0) / (W * H - SMALL) as f64
    }

    fn rss_per_pixel(&self) -> f64 {
        self.large.1 / (W * H) as f64
    }
}

fn kib(b: f64) -> String {
    format!("{:.0}", b / 1024.0)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let frames: u64 = args
        .iter()
        .position(|a| a == "--frames")
        .and_then(|i| args.get(i + 1))
        .map_or(10_000, |v| v.parse().expect("--frames N"));
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let work = root.join("target/bench");
    std::fs::create_dir_all(&work).expect("create target/bench");
    let src = root.join("examples/c/memory.c");
    let (sbin, obin) = (work.join("memory_softgl"), work.join("memory_osmesa"));
    compile(&src, &sbin, &softgl_args(&root, &lib_dir()))
        .unwrap_or_else(|e| panic!("building memory.c against softgl: {e}"));
    let osmesa = compile(&src, &obin, &["-lOSMesa".into(), "-lGLU".into(), "-lm".into()]).is_ok();
    if !osmesa {
        println!("bench_memory: OSMesa not found (apt-get install libosmesa6-dev libglu1-mesa-dev): softgl only");
    }
    let mut backends = vec![("softgl", sbin)];
    if osmesa {
        backends.push(("llvmpipe", obin));
    }
    let fail = |e: String| -> ! { panic!("bench_memory: {e}") };

    let mut md = String::from("# Memory\n\n");
    md.push_str(&format!(
        "Written by `cargo run --release --example bench_memory` (`examples/c/memory.c` through softgl and through \
         Mesa's OSMesa, llvmpipe). Heap: glibc's allocated bytes (mallinfo2 uordblks + hblkhd); RSS: resident \
         set (/proc/self/statm); both as the growth over what is measured. The caller's colour buffer is not \
         counted.\n\n\
         ## A context's bytes per pixel ({W}×{H})\n\n\
         Each context is created, made current on the caller's buffer and cleared (all its buffers), after a \
         warm-up context (the library's one-time set-up) and a 16×16 context of the same buffers (the \
         per-context fixed cost, in KiB). *Whole*: the {W}×{H} context's heap / pixels; *per pixel*: past the \
         fixed cost, (heap({W}×{H}) − heap(16×16)) / (pixels − 256). *Needed*: the bytes per pixel of the \
         depth, stencil and accumulation buffers at their bits (a renderer that draws straight into the \
         caller's buffer needs no colour plane of its own; softgl and llvmpipe both keep one, 4 B).\n\n"
    ));
    let configs: [(&str, (u32, u32, u32), f64); 6] = [
        ("colour only", (0, 0, 0), 0.0),
        ("+ depth 16", (16, 0, 0), 2.0),
        ("+ depth 24", (24, 0, 0), 3.0),
        ("+ depth 32", (32, 0, 0), 4.0),
        ("+ depth 24, stencil 8", (24, 8, 0), 4.0),
        ("+ depth 24, stencil 8, accum 16", (24, 8, 16), 12.0),
    ];
    let mut head = String::from("| buffers | needed B/px |");
    let mut rule = String::from("|---|---:|");
    for (name, _) in &backends {
        head.push_str(&format!(" {name} whole B/px | {name} per pixel B/px | {name} RSS B/px | {name} fixed KiB |"));
        rule.push_str("---:|---:|---:|---:|");
    }
    md.push_str(&format!("{head}\n{rule}\n"));
    for (label, planes, needed) in configs {
        let mut line = format!("| {label} | {needed:.0} |");
        for (_, bin) in &backends {
            let c = ContextCost::measure(bin, planes).unwrap_or_else(|e| fail(e));
            line.push_str(&format!(
                " {:.2} | {:.2} | {:.2} | {} |",
                c.heap_per_pixel(),
                c.marginal_per_pixel(),
                c.rss_per_pixel(),
                kib(c.small.0)
            ));
        }
        md.push_str(&format!("{line}\n"));
    }

    md.push_str(&format!(
        "\n## {frames} frames of a small lit scene\n\n\
         Four lit, specular spheres (24 × 12 triangle strips each) at 256×256 with a depth buffer, cleared, drawn \
         in immediate mode and finished each frame. Heap and resident set of the whole process, in KiB; the \
         growth from frame 100 to the last.\n\n"
    ));
    let marks: Vec<u64> = [1, 100, 1000, 10_000, 100_000].into_iter().filter(|&f| f <= frames).collect();
    let mut head = String::from("| back end |");
    let mut rule = String::from("|---|");
    for f in &marks {
        head.push_str(&format!(" heap @{f} | RSS @{f} |"));
        rule.push_str("---:|---:|");
    }
    md.push_str(&format!("{head} heap growth 100→{frames} | RSS growth 100→{frames} | s |\n{rule}---:|---:|---:|\n"));
    for (name, bin) in &backends {
        let t = std::time::Instant::now();
        let out = run(bin, &["frames".into(), frames.to_string()]).unwrap_or_else(|e| fail(e));
        let secs = t.elapsed().as_secs_f64();
        let at = |f: u64| {
            out.iter()
                .find(|l| l.len() == 4 && l[0] == "frame" && l[1] == f.to_string())
                .map(|l| (l[2].parse::<f64>().unwrap_or(f64::NAN), l[3].parse::<f64>().unwrap_or(f64::NAN)))
                .unwrap_or_else(|| fail(format!("{name}: no figure at frame {f}")))
        };
        let mut line = format!("| {name} |");
        for &f in &marks {
            let (h, r) = at(f);
            line.push_str(&format!(" {} | {} |", kib(h), kib(r)));
        }
        let last = *marks.last().expect("frames >= 1");
        let growth = if marks.contains(&100) {
            let ((h0, r0), (h1, r1)) = (at(100), at(last));
            format!(" {:+.0} KiB | {:+.0} KiB |", (h1 - h0) / 1024.0, (r1 - r0) / 1024.0)
        } else {
            " – | – |".into()
        };
        md.push_str(&format!("{line}{growth} {secs:.1} |\n"));
    }

    md.push_str(
        "\n## A display list's bytes per recorded vertex\n\n\
         The growth of the heap over glNewList(GL_COMPILE) … glEndList of one glBegin(GL_TRIANGLES) … glEnd of N \
         vertices, divided by N (a list compiled and deleted first, so that one-time costs are outside). \
         *Needed*: the values given, as floats (normal 12 B + vertex 12 B; + colour 12 B).\n\n",
    );
    let mut head = String::from("| vertex | N | needed B |");
    let mut rule = String::from("|---|---:|---:|");
    for (name, _) in &backends {
        head.push_str(&format!(" {name} heap B/vertex | {name} RSS B/vertex |"));
        rule.push_str("---:|---:|");
    }
    md.push_str(&format!("{head}\n{rule}\n"));
    for (label, color, needed) in [("glNormal3f + glVertex3f", 0, 24), ("glColor3f + glNormal3f + glVertex3f", 1, 36)] {
        for n in [10_000u64, 100_000] {
            let mut line = format!("| {label} | {n} | {needed} |");
            for (_, bin) in &backends {
                let out = run(bin, &["list".into(), n.to_string(), color.to_string()]).unwrap_or_else(|e| fail(e));
                let f = figures(&out, "list").unwrap_or_else(|e| fail(e));
                line.push_str(&format!(" {:.1} | {:.1} |", f[0] / n as f64, f[1] / n as f64));
            }
            md.push_str(&format!("{line}\n"));
        }
    }
    print!("{md}");
    let path = work.join("MEMORY.md");
    std::fs::write(&path, &md).expect("write MEMORY.md");
    println!("\nwritten to {}", path.display());
}

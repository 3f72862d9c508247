//! The benchmark: renders the scenes of `examples/c/bench.c` at 1024x768 through softgl's C ABI, through Mesa's
//! OSMesa (llvmpipe with all threads and with one, and softpipe) and through TinyGL, in the same run, alternating,
//! several runs each; prints the median ms/frame, the ratios to llvmpipe's and to TinyGL's time on the same scene,
//! for every setting the error against llvmpipe's image and, for the scenes made of spheres and planes, against
//! an exact f64 ray-cast reference (max channel difference, share of pixels over 1 LSB, PSNR), and the median peak
//! resident set of the runs. Writes the table to `target/bench/BENCHMARKS.table.md` and its rows to
//! `target/bench/results.csv`; `-- --sweeps` instead measures how the time grows with the work (triangles per
//! frame, resolution, lights) for softgl, llvmpipe and TinyGL into `target/bench/sweeps.csv`. The plots of both are
//! drawn by `cargo run --release --example bench_plots`.
//!
//! The display-list scenes draw the same geometry as their immediate twins: mesh200k_list is mesh200k's mesh
//! compiled once into a list, small1000_list calls a list of a small mesh 1000 times where small1000 issues the
//! same calls immediately. mesh200k_arrays draws mesh200k's triangles with glDrawArrays (three vertices each, as
//! many as immediate), mesh200k_elements with glDrawElements over the shared vertices (each referenced by up to
//! six triangles), mesh200k_vbo the same from buffer objects. spheres_stencil is spheres seen through a stencil
//! mask of 96 discs (GL_EQUAL, GL_KEEP), written each frame with colour writes off; spheres_blend the spheres half
//! transparent (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, depth writes off); spotfloor_fog the floor in linear fog.
//! tex_fill is fill's quads textured (a 256×256 RGBA texture, GL_LINEAR, GL_MODULATE), tex_mesh mesh200k_elements
//! with texture coordinates and a mipmapped texture (GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE over the lighting).
//! batches10k is 10,000 glBegin/glEnd batches of 2–4 unlit triangles each, a 100×100 grid of small widgets in
//! pixel coordinates with the depth test off, as GUIs and plotters draw.
//!
//! TinyGL (built from `../shared/anchors/tinygl`, or `$SOFTGL_TINYGL`, into `target/bench/tinygl/` with its own
//! flags) cannot render some scenes: bench.c's `tinygl_notes` says which and why, and which it draws as the
//! nearest equivalent; the table lists them under it. The peak resident set is the child's own VmHWM (read from
//! /proc at its end): the `ru_maxrss` of getrusage or wait4 would also hold this process's resident set at the
//! spawn, which the child's address space had before its execve.
//!
//! Run: `cargo run --release --example bench` (`-- --quick` for one run of each; `-- --sweeps [--quick]`).

mod support;

use softgl::image::{Diff, Image};
use std::path::{Path, PathBuf};
use std::process::Command;
use support::{compile, lib_dir, softgl_args};

const SCENES: [&str; 17] = [
    "cubes540",
    "spheres",
    "spheres_stencil",
    "spheres_blend",
    "spotfloor",
    "spotfloor_fog",
    "fill",
    "mesh200k",
    "mesh200k_list",
    "mesh200k_arrays",
    "mesh200k_elements",
    "mesh200k_vbo",
    "tex_fill",
    "tex_mesh",
    "small1000",
    "small1000_list",
    "batches10k",
];

/// One way of rendering: a binary, its extra argument and environment.
struct Setting {
    name: &'static str,
    bin: PathBuf,
    arg: &'static str,
    env: Vec<(&'static str, &'static str)>,
}

/// What one run of a scene gave: the frame times (ms) after the first, the image (when asked for) and the
/// child's peak resident set in KiB.
struct Outcome {
    times: Vec<f64>,
    image: Option<Image>,
    rss_kib: Option<f64>,
}

/// Runs `frames` frames of `scene` with `env` added to the setting's; None when the library cannot render the
/// scene (bench.c exits 3 after "n/a REASON").
fn run(
    s: &Setting,
    scene: &str,
    frames: usize,
    out: &Path,
    env: &[(&str, String)],
    want_image: bool,
) -> Result<Option<Outcome>, String> {
    // Without cargo's LD_LIBRARY_PATH, so that the binary's rpath picks the libsoftgl.so this run built.
    let o = Command::new(&s.bin)
        .env_remove("LD_LIBRARY_PATH")
        .args([scene, &frames.to_string(), out.to_str().unwrap(), s.arg])
        .envs(s.env.iter().copied())
        .envs(env.iter().map(|(k, v)| (*k, v.as_str())))
        .output()
        .map_err(|e| e.to_string())?;
    if o.status.code() == Some(3) {
        return Ok(None);
    }
    if !o.status.success() {
        return Err(format!("{} {scene}: {} {}", s.name, o.status, String::from_utf8_lossy(&o.stderr)));
    }
    let stdout = String::from_utf8_lossy(&o.stdout);
    let mut times = Vec::new();
    let mut rss_kib = None;
    for l in stdout.lines() {
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.as_slice() {
            ["frame", _, ms, "ms"] => times.extend(ms.parse::<f64>().ok()),
            ["peak_rss_kib", k] => rss_kib = k.parse().ok(),
            _ => {}
        }
    }
    if !times.is_empty() {
        times.remove(0);
    }
    let image = if want_image { Some(Image::read_pam(out)?) } else { None };
    Ok(Some(Outcome { times, image, rss_kib }))
}

/// The exact reference of a scene made of spheres and planes: each pixel centre's ray is cast against the true
/// surfaces in f64 and the GL lighting equation (GL 1.5 §2.14.1, the spec's spot test) is evaluated at the hit.
/// None for scenes that are not spheres and planes.
fn exact(scene: &str) -> Option<Image> {
    type V = [f64; 3];
    let (w, h) = (1024usize, 768usize);
    let dot = |a: V, b: V| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let sub = |a: V, b: V| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let add = |a: V, b: V| [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let mul = |a: V, k: f64| [a[0] * k, a[1] * k, a[2] * k];
    let unit = |a: V| mul(a, 1.0 / dot(a, a).sqrt());
    let cross = |a: V, b: V| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let eye: V = match scene {
        "spheres" => [0.0, 2.0, 16.0],
        "spotfloor" => [0.0, 6.0, 12.0],
        _ => return None,
    };
    // gluLookAt at the origin with up = y; gluPerspective(45, w/h).
    let forward = unit(sub([0.0; 3], eye));
    let side = unit(cross(forward, [0.0, 1.0, 0.0]));
    let up = cross(side, forward);
    let tan = (22.5f64).to_radians().tan();
    let aspect = w as f64 / h as f64;
    let viewer = mul(forward, -1.0); // the infinite viewer, in world space
    let mut img = Image { width: w, height: h, rgba: vec![0; w * h * 4] };
    let clear = [0.08, 0.09, 0.12];
    for j in 0..h {
        for i in 0..w {
            let x = ((i as f64 + 0.5) / w as f64 * 2.0 - 1.0) * tan * aspect;
            let y = ((j as f64 + 0.5) / h as f64 * 2.0 - 1.0) * tan;
            let d = unit(add(add(mul(side, x), mul(up, y)), forward));
            let mut c = clear;
            let mut best = f64::INFINITY;
            // (hit point, normal, diffuse, specular, shininess)
            let mut hit: Option<(V, V, V, f64, f64)> = None;
            if scene == "spheres" {
                for row in 0..3 {
                    for k in 0..6 {
                        let centre = [2.4 * (k as f64 - 2.5), 2.4 * (row as f64 - 1.0), 0.0];
                        let oc = sub(eye, centre);
                        let b = dot(oc, d);
                        let disc = b * b - (dot(oc, oc) - 1.0);
                        if disc < 0.0 {
                            continue;
                        }
                        let t = -b - disc.sqrt();
                        // The near plane is at 1 along the view axis.
                        if t > 0.0 && t * dot(d, forward) > 1.0 && t < best {
                            best = t;
                            let p = add(eye, mul(d, t));
                            let kd = [0.2 + 0.15 * k as f64, 0.3 + 0.2 * row as f64, 0.6];
                            hit = Some((p, unit(sub(p, centre)), kd, 0.6, 5.0 + 24.0 * k as f64));
                        }
                    }
                }
            } else if d[1] < 0.0 {
                let t = -eye[1] / d[1];
                let p = add(eye, mul(d, t));
                if p[0].abs() <= 10.0 && p[2].abs() <= 10.0 && t * dot(d, forward) < 100.0 {
                    hit = Some((p, [0.0, 1.0, 0.0], [0.7, 0.7, 0.75], 0.4, 20.0));
                }
            }
            if let Some((p, n, kd, ks, shininess)) = hit {
                // ambient = diffuse (GL_AMBIENT_AND_DIFFUSE), scene ambient 0.2, light ambient 0.
                let (l, att, light) = if scene == "spheres" {
                    (unit([-1.0, 1.0, 1.5]), 1.0, [1.0, 1.0, 1.0])
                } else {
                    let to = sub([0.5, 4.0, 1.0], p);
                    let dist = dot(to, to).sqrt();
                    let l = mul(to, 1.0 / dist);
                    let s = dot(mul(l, -1.0), unit([0.1, -1.0, -0.2]));
                    let spot = if s >= 35f64.to_radians().cos() { s.powf(8.0) } else { 0.0 };
                    (l, spot / (1.0 + 0.1 * dist + 0.02 * dist * dist), [1.0, 0.95, 0.8])
                };
                let ndotl = dot(n, l);
                let spec = if ndotl > 0.0 { dot(n, unit(add(l, viewer))).max(0.0).powf(shininess) } else { 0.0 };
                for ch in 0..3 {
                    c[ch] = kd[ch] * 0.2 + att * light[ch] * (kd[ch] * ndotl.max(0.0) + ks * spec);
                }
            }
            let o = ((h - 1 - j) * w + i) * 4;
            for (out, v) in img.rgba[o..o + 3].iter_mut().zip(c) {
                *out = (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            }
            img.rgba[o + 3] = 255;
        }
    }
    Some(img)
}

fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    if v.is_empty() { f64::NAN } else { v[v.len() / 2] }
}

/// TinyGL's library, built with its own flags by the anchor's build.sh into `work/tinygl/` when missing, and its
/// include directory; None (with the reason printed) when the anchor or the build is missing.
fn tinygl(root: &Path, work: &Path) -> Option<(PathBuf, PathBuf)> {
    let anchor = std::env::var_os("SOFTGL_TINYGL").map_or_else(|| root.join("../shared/anchors/tinygl"), PathBuf::from);
    let out = work.join("tinygl");
    let lib = out.join("libTinyGL.a");
    if !lib.exists() {
        if !anchor.join("build.sh").exists() {
            println!("bench: no TinyGL at {} (set SOFTGL_TINYGL): no TinyGL rows", anchor.display());
            return None;
        }
        let ok = Command::new("bash").arg(anchor.join("build.sh")).arg(&out).output().map(|o| o.status.success());
        if ok.ok() != Some(true) || !lib.exists() {
            println!("bench: building TinyGL with {} failed: no TinyGL rows", anchor.join("build.sh").display());
            return None;
        }
    }
    Some((lib, anchor.join("include")))
}

/// `v` with `digits` decimals, or "" when it is not a number (an n/a field of the CSV).
fn num(v: f64, digits: usize) -> String {
    if v.is_nan() { String::new() } else { format!("{v:.digits$}") }
}

/// A PSNR for the table (∞) or the CSV (inf).
fn psnr(p: f64, csv: bool) -> String {
    match p {
        p if p.is_infinite() => (if csv { "inf" } else { "∞" }).into(),
        p if p.is_nan() => String::new(),
        p => format!("{p:.2}"),
    }
}

/// The table's and the CSV's fields of an error: max, > 1 LSB, PSNR.
fn err_fields(d: Option<Diff>) -> ([String; 3], [String; 3]) {
    match d {
        Some(d) => (
            [d.max.to_string(), format!("{:.3}%", d.over1 * 100.0), psnr(d.psnr, false)],
            [d.max.to_string(), format!("{:.4}", d.over1 * 100.0), psnr(d.psnr, true)],
        ),
        None => (["–".into(), "–".into(), "–".into()], [String::new(), String::new(), String::new()]),
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let sweeps = std::env::args().any(|a| a == "--sweeps");
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let work = root.join("target/bench");
    std::fs::create_dir_all(&work).expect("create target/bench");
    let lib = lib_dir();
    let src = root.join("examples/c/bench.c");
    let (sbin, obin, tbin) = (work.join("bench_softgl"), work.join("bench_osmesa"), work.join("bench_tinygl"));
    let sargs = softgl_args(&root, &lib);
    compile(&src, &sbin, &sargs).unwrap_or_else(|e| panic!("building bench.c against softgl: {e}"));
    let osmesa = compile(&src, &obin, &["-lOSMesa".into(), "-lGLU".into(), "-lm".into()]).is_ok();
    if !osmesa {
        println!("bench: OSMesa not found (apt-get install libosmesa6-dev libglu1-mesa-dev): softgl only");
    }
    let tiny = tinygl(&root, &work).is_some_and(|(tlib, include)| {
        let args =
            ["-DBENCH_TINYGL".into(), format!("-I{}", include.display()), tlib.display().to_string(), "-lm".into()];
        compile(&src, &tbin, &args).map_err(|e| println!("bench: building bench.c against TinyGL: {e}")).is_ok()
    });
    let mut settings = vec![
        Setting { name: "softgl", bin: sbin.clone(), arg: "nicest", env: vec![] },
        Setting { name: "softgl fastest-hint", bin: sbin.clone(), arg: "fastest", env: vec![] },
        Setting { name: "softgl 1 thread", bin: sbin.clone(), arg: "nicest", env: vec![("RAYON_NUM_THREADS", "1")] },
        Setting { name: "softgl phong", bin: sbin.clone(), arg: "phong", env: vec![] },
        Setting { name: "softgl f64", bin: sbin.clone(), arg: "nicest", env: vec![("SOFTGL_PRECISION", "64")] },
        Setting { name: "softgl depth32", bin: sbin.clone(), arg: "nicest", env: vec![("SOFTGL_DEPTH_BITS", "32")] },
    ];
    if osmesa {
        settings.insert(0, Setting { name: "llvmpipe", bin: obin.clone(), arg: "nicest", env: vec![] });
        settings.insert(
            1,
            Setting { name: "llvmpipe 1 thread", bin: obin.clone(), arg: "nicest", env: vec![("LP_NUM_THREADS", "1")] },
        );
        settings.push(Setting {
            name: "softpipe",
            bin: obin.clone(),
            arg: "nicest",
            env: vec![("GALLIUM_DRIVER", "softpipe")],
        });
    }
    if tiny {
        settings.push(Setting { name: "TinyGL", bin: tbin.clone(), arg: "nicest", env: vec![] });
    }
    if sweeps {
        let keep = ["softgl", "llvmpipe", "TinyGL"];
        settings.retain(|s| keep.contains(&s.name));
        run_sweeps(&settings, &work, quick);
        println!("plots: cargo run --release --example bench_plots");
        return;
    }
    let notes: Vec<(String, String, String)> = if tiny {
        let o = Command::new(&tbin).arg("--notes").output().expect("bench_tinygl --notes");
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .filter_map(|l| {
                let mut f = l.splitn(3, '\t');
                Some((f.next()?.to_string(), f.next()?.to_string(), f.next()?.to_string()))
            })
            .collect()
    } else {
        Vec::new()
    };
    let (runs, frames) = if quick { (1, 3) } else { (5, 6) };
    let index = |name: &str| settings.iter().position(|s| s.name == name);
    let (llvmpipe, tinygl_k) = (index("llvmpipe"), index("TinyGL"));
    let mut table = String::new();
    table.push_str(
        "| scene | setting | ms/frame (median) | × llvmpipe | × TinyGL | max diff | > 1 LSB | PSNR dB | vs exact: max | > 1 LSB | PSNR dB | peak RSS MiB |\n",
    );
    table.push_str("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    let mut csv = String::from(
        "scene,setting,ms,x_llvmpipe,x_tinygl,max,over1_pct,psnr_db,exact_max,exact_over1_pct,exact_psnr_db,peak_rss_kib\n",
    );
    for scene in SCENES {
        let mut times: Vec<Vec<f64>> = vec![Vec::new(); settings.len()];
        let mut rss: Vec<Vec<f64>> = vec![Vec::new(); settings.len()];
        let mut images: Vec<Option<Image>> = vec![None; settings.len()];
        let mut na = vec![false; settings.len()];
        for _ in 0..runs {
            // Alternate the settings within each run so that load drifts hit them alike.
            for (k, s) in settings.iter().enumerate() {
                if na[k] {
                    continue;
                }
                let out = work.join(format!("{scene}_{k}.pam"));
                let f = if s.name == "softpipe" { frames.min(3) } else { frames };
                match run(s, scene, f, &out, &[], true) {
                    Ok(Some(o)) => {
                        times[k].push(median(&o.times));
                        rss[k].extend(o.rss_kib);
                        images[k] = o.image;
                    }
                    Ok(None) => na[k] = true,
                    Err(e) => eprintln!("bench: {e}"),
                }
            }
        }
        let reference = llvmpipe.and_then(|k| images[k].clone());
        let truth = exact(scene);
        let base = llvmpipe.map_or(f64::NAN, |k| median(&times[k]));
        let tbase = tinygl_k.map_or(f64::NAN, |k| median(&times[k]));
        for (k, s) in settings.iter().enumerate() {
            let ms = median(&times[k]);
            let mib = median(&rss[k]) / 1024.0;
            let diff = |r: &Option<Image>| match (r, &images[k]) {
                (Some(r), Some(i)) => r.diff(i),
                _ => None,
            };
            let (llvm_t, llvm_c) = err_fields(diff(&reference));
            let (exact_t, exact_c) = err_fields(diff(&truth));
            let line = if na[k] {
                format!("| {scene} | {} | n/a | – | – | – | – | – | – | – | – | – |\n", s.name)
            } else {
                let ratio =
                    |b: f64| if b.is_nan() || ms.is_nan() { "–".to_string() } else { format!("{:.2}", ms / b) };
                format!(
                    "| {scene} | {} | {ms:.1} | {} | {} | {} | {} | {mib:.1} |\n",
                    s.name,
                    ratio(base),
                    ratio(tbase),
                    llvm_t.join(" | "),
                    exact_t.join(" | "),
                )
            };
            print!("{line}");
            table.push_str(&line);
            csv.push_str(&format!(
                "{scene},{},{},{},{},{},{},{}\n",
                s.name,
                num(ms, 3),
                num(ms / base, 3),
                num(ms / tbase, 3),
                llvm_c.join(","),
                exact_c.join(","),
                num(median(&rss[k]), 0),
            ));
        }
    }
    if !notes.is_empty() {
        table.push_str("\nTinyGL:\n");
        println!("\nTinyGL:");
        for (kind, scene, text) in &notes {
            let line = if kind == "n/a" {
                format!("* {scene}: n/a: {text}")
            } else {
                format!("* {scene}: nearest equivalent: {text}")
            };
            println!("{line}");
            table.push_str(&line);
            table.push('\n');
        }
    }
    let table_path = work.join("BENCHMARKS.table.md");
    std::fs::write(&table_path, &table).expect("write table");
    let csv_path = work.join("results.csv");
    std::fs::write(&csv_path, &csv).expect("write results.csv");
    for scene in ["spheres", "spotfloor"] {
        if let Some(t) = exact(scene) {
            t.write_png(&work.join(format!("{scene}_exact.png"))).expect("write exact image");
        }
    }
    println!("\ntable: {}\nresults: {}", table_path.display(), csv_path.display());
    println!("plots: cargo run --release --example bench_plots");
}

/// One point of a sweep: the scene bench.c draws, the value on the x axis, the environment that sets it, and the
/// frames of each run (fewer where a frame is long).
struct Point {
    sweep: &'static str,
    scene: &'static str,
    x: u64,
    env: Vec<(&'static str, String)>,
    frames: usize,
}

/// The sweeps: time and peak resident set against triangles per frame (10² … 10⁷, mesh200k's lit two-light
/// surface drawn immediately), resolution (fill at 256² … 4096²) and enabled positional lights (0 … 8 on
/// mesh200k's surface), for each of `backends` alternating, several runs, medians; into `work/sweeps.csv`.
fn run_sweeps(backends: &[Setting], work: &Path, quick: bool) {
    let mut points = Vec::new();
    for e in 2..=7u32 {
        let n = 10u64.pow(e);
        let frames = match e {
            ..=5 => 8,
            6 => 4,
            _ => 2,
        };
        points.push(Point {
            sweep: "triangles",
            scene: "sweep_triangles",
            x: n,
            env: vec![("BENCH_N", n.to_string())],
            frames,
        });
    }
    for side in [256u64, 512, 1024, 2048, 4096] {
        let frames = match side {
            ..=1024 => 8,
            2048 => 4,
            _ => 3,
        };
        points.push(Point {
            sweep: "resolution",
            scene: "fill",
            x: side,
            env: vec![("BENCH_SIZE", format!("{side}x{side}"))],
            frames,
        });
    }
    for n in 0..=8u64 {
        points.push(Point {
            sweep: "lights",
            scene: "sweep_lights",
            x: n,
            env: vec![("BENCH_N", n.to_string())],
            frames: 6,
        });
    }
    let runs = if quick { 1 } else { 3 };
    let mut csv = String::from("sweep,backend,x,ms,peak_rss_kib\n");
    let csv_path = work.join("sweeps.csv");
    let out = work.join("sweep.pam");
    for p in &points {
        let frames = if quick { p.frames.min(3) } else { p.frames };
        let mut times: Vec<Vec<f64>> = vec![Vec::new(); backends.len()];
        let mut rss: Vec<Vec<f64>> = vec![Vec::new(); backends.len()];
        for _ in 0..runs {
            for (k, s) in backends.iter().enumerate() {
                match run(s, p.scene, frames, &out, &p.env, false) {
                    Ok(Some(o)) => {
                        times[k].push(median(&o.times));
                        rss[k].extend(o.rss_kib);
                    }
                    Ok(None) => {}
                    Err(e) => eprintln!("bench: {e}"),
                }
            }
        }
        for (k, s) in backends.iter().enumerate() {
            let (ms, kib) = (median(&times[k]), median(&rss[k]));
            println!("{} {} x={}: {ms:.2} ms, {:.1} MiB", p.sweep, s.name, p.x, kib / 1024.0);
            csv.push_str(&format!("{},{},{},{},{}\n", p.sweep, s.name, p.x, num(ms, 3), num(kib, 0)));
        }
        // Written after every point, so that an interrupted sweep keeps what it measured.
        std::fs::write(&csv_path, &csv).expect("write sweeps.csv");
    }
    let _ = std::fs::remove_file(&out);
    println!("\nsweeps: {}", csv_path.display());
}

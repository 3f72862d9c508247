//! The benchmark: renders the scenes of `examples/c/bench.c` at 1024x768 through softgl's C ABI and through Mesa's
//! OSMesa (llvmpipe, and softpipe), in the same run, alternating, several runs each; prints the median ms/frame,
//! the ratio to llvmpipe, and for every setting the error against llvmpipe's image and, for the scenes made of
//! spheres and planes, against an exact f64 ray-cast reference (max channel difference, share of pixels over
//! 1 LSB, PSNR). Writes the table to `target/bench/BENCHMARKS.table.md` and a plot of error
//! against time (one point per setting per scene) to `target/bench/tradeoff.png`.
//!
//! The display-list scenes draw the same geometry as their immediate twins: mesh200k_list is mesh200k's mesh
//! compiled once into a list, small1000_list calls a list of a small mesh 1000 times where small1000 issues the
//! same calls immediately. mesh200k_arrays draws mesh200k's triangles with glDrawArrays (three vertices each, as
//! many as immediate), mesh200k_elements with glDrawElements over the shared vertices (each referenced by up to
//! six triangles), mesh200k_vbo the same from buffer objects. spheres_stencil is spheres seen through a stencil
//! mask of 96 discs (GL_EQUAL, GL_KEEP), written each frame with colour writes off; spheres_blend the spheres half
//! transparent (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, depth writes off); spotfloor_fog the floor in linear fog. tex_fill is fill's quads textured (a 256×256 RGBA texture, GL_LINEAR,
//! GL_MODULATE), tex_mesh mesh200k_elements with texture coordinates and a mipmapped texture
//! (GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE over the lighting).
//!
//! Run: `cargo run --release --example bench` (`-- --quick` for one run of each).

mod support;

use softgl::image::Image;
use std::path::{Path, PathBuf};
use std::process::Command;
use support::{compile, lib_dir, softgl_args};

const SCENES: [&str; 16] = [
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
];

/// One way of rendering: a binary, its extra argument and environment.
struct Setting {
    name: &'static str,
    bin: PathBuf,
    arg: &'static str,
    env: Vec<(&'static str, &'static str)>,
}

/// Runs `frames` frames of `scene`; returns the frame times (ms) after the first and the image.
fn run(s: &Setting, scene: &str, frames: usize, out: &Path) -> Result<(Vec<f64>, Image), String> {
    // Without cargo's LD_LIBRARY_PATH, so that the binary's rpath picks the libsoftgl.so this run built.
    let o = Command::new(&s.bin)
        .env_remove("LD_LIBRARY_PATH")
        .args([scene, &frames.to_string(), out.to_str().unwrap(), s.arg])
        .envs(s.env.iter().copied())
        .output()
        .map_err(|e| e.to_string())?;
    if !o.status.success() {
        return Err(format!("{} {scene}: {}", s.name, String::from_utf8_lossy(&o.stderr)));
    }
    let times = String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2)?.parse().ok())
        .skip(1)
        .collect();
    Ok((times, Image::read_pam(out)?))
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

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { f64::NAN } else { v[v.len() / 2] }
}

/// A 3×5 pixel font for the plot's labels: each glyph is 5 rows of 3 bits (MSB left).
fn glyph(c: char) -> [u8; 5] {
    match c {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '8' => [7, 5, 7, 5, 7],
        'a' => [0, 7, 1, 7, 7],
        'b' => [4, 4, 7, 5, 7],
        'c' => [0, 7, 4, 4, 7],
        'd' => [1, 1, 7, 5, 7],
        'e' => [0, 7, 7, 4, 7],
        'f' => [3, 4, 6, 4, 4],
        'h' => [4, 4, 7, 5, 5],
        'i' => [2, 0, 2, 2, 2],
        'k' => [4, 5, 6, 5, 5],
        'l' => [6, 2, 2, 2, 7],
        'm' => [0, 7, 7, 5, 5],
        'n' => [0, 6, 5, 5, 5],
        'o' => [0, 7, 5, 5, 7],
        'p' => [0, 7, 5, 7, 4],
        'r' => [0, 7, 4, 4, 4],
        's' => [0, 7, 6, 1, 7],
        't' => [4, 7, 4, 4, 3],
        'u' => [0, 5, 5, 5, 7],
        'v' => [0, 5, 5, 5, 2],
        'x' => [0, 5, 2, 2, 5],
        'B' => [6, 5, 6, 5, 6],
        'N' => [5, 7, 7, 7, 5],
        'P' => [7, 5, 7, 4, 4],
        'R' => [6, 5, 6, 5, 5],
        'S' => [7, 4, 7, 1, 7],
        '/' => [1, 1, 2, 4, 4],
        '-' => [0, 0, 7, 0, 0],
        _ => [0; 5],
    }
}

/// Writes `text` with its top-left corner at (x, y), each font pixel drawn `scale`×`scale`.
fn text(img: &mut Image, x: i64, y: i64, text: &str, scale: i64, c: [u8; 4]) {
    for (k, ch) in text.chars().enumerate() {
        for (row, bits) in glyph(ch).iter().enumerate() {
            for col in 0..3 {
                if bits & (4 >> col) != 0 {
                    let (px, py) = (x + (k as i64 * 4 + col) * scale, y + row as i64 * scale);
                    for dy in 0..scale {
                        for dx in 0..scale {
                            mark(img, px + dx, py + dy, 0, c);
                        }
                    }
                }
            }
        }
    }
}

/// Draws a filled square marker.
fn mark(img: &mut Image, x: i64, y: i64, r: i64, c: [u8; 4]) {
    for yy in y - r..=y + r {
        for xx in x - r..=x + r {
            if xx >= 0 && yy >= 0 && (xx as usize) < img.width && (yy as usize) < img.height {
                let i = (yy as usize * img.width + xx as usize) * 4;
                img.rgba[i..i + 4].copy_from_slice(&c);
            }
        }
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let work = root.join("target/bench");
    std::fs::create_dir_all(&work).expect("create target/bench");
    let lib = lib_dir();
    let src = root.join("examples/c/bench.c");
    let (sbin, obin) = (work.join("bench_softgl"), work.join("bench_osmesa"));
    let sargs = softgl_args(&root, &lib);
    compile(&src, &sbin, &sargs).unwrap_or_else(|e| panic!("building bench.c against softgl: {e}"));
    let osmesa = compile(&src, &obin, &["-lOSMesa".into(), "-lGLU".into(), "-lm".into()]).is_ok();
    if !osmesa {
        println!("bench: OSMesa not found (apt-get install libosmesa6-dev libglu1-mesa-dev): softgl only");
    }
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
        settings.push(Setting {
            name: "softpipe",
            bin: obin.clone(),
            arg: "nicest",
            env: vec![("GALLIUM_DRIVER", "softpipe")],
        });
    }
    let (runs, frames) = if quick { (1, 3) } else { (5, 6) };
    let mut table = String::new();
    table.push_str(
        "| scene | setting | ms/frame (median) | × llvmpipe time | max diff | > 1 LSB | PSNR dB | vs exact: max | > 1 LSB | PSNR dB |\n",
    );
    table.push_str("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    // (scene index, setting index, ms, psnr) for the plot.
    let mut points = Vec::new();
    for (si, scene) in SCENES.iter().enumerate() {
        let mut times: Vec<Vec<f64>> = vec![Vec::new(); settings.len()];
        let mut images: Vec<Option<Image>> = vec![None; settings.len()];
        for _ in 0..runs {
            // Alternate the settings within each run so that load drifts hit them alike.
            for (k, s) in settings.iter().enumerate() {
                let out = work.join(format!("{scene}_{k}.pam"));
                let f = if s.name == "softpipe" { frames.min(3) } else { frames };
                match run(s, scene, f, &out) {
                    Ok((t, img)) => {
                        times[k].push(median(t));
                        images[k] = Some(img);
                    }
                    Err(e) => eprintln!("bench: {e}"),
                }
            }
        }
        let reference = if osmesa { images[0].clone() } else { None };
        let truth = exact(scene);
        let base = if osmesa { median(times[0].clone()) } else { f64::NAN };
        for (k, s) in settings.iter().enumerate() {
            let ms = median(times[k].clone());
            let (max, over, psnr) = match (&reference, &images[k]) {
                (Some(r), Some(i)) => r.diff(i).map_or((String::from("size"), String::new(), f64::NAN), |d| {
                    (d.max.to_string(), format!("{:.3}%", d.over1 * 100.0), d.psnr)
                }),
                _ => ("n/a".into(), "n/a".into(), f64::NAN),
            };
            let fmt_psnr = |p: f64| if p.is_infinite() { "∞".to_string() } else { format!("{p:.1}") };
            let psnr_s = fmt_psnr(psnr);
            let exact_diff = match (&truth, &images[k]) {
                (Some(t), Some(i)) => t.diff(i),
                _ => None,
            };
            let vs_exact = exact_diff.map_or("– | – | –".to_string(), |d| {
                format!("{} | {:.2}% | {}", d.max, d.over1 * 100.0, fmt_psnr(d.psnr))
            });
            let line = format!(
                "| {scene} | {} | {ms:.1} | {:.2} | {max} | {over} | {psnr_s} | {vs_exact} |\n",
                s.name,
                ms / base
            );
            print!("{line}");
            table.push_str(&line);
            // The plot shows the error against the exact image where there is one, else against llvmpipe.
            points.push((si, k, ms, exact_diff.map_or(psnr, |d| d.psnr)));
        }
    }
    let table_path = work.join("BENCHMARKS.table.md");
    std::fs::write(&table_path, &table).expect("write table");

    // The plot: x = log10(ms) over [0, 3] (1 ms .. 1 s), y = PSNR clipped to [20, 100] dB (∞ drawn at the top).
    let (w, h) = (640usize, 400usize);
    let mut plot = Image { width: w, height: h, rgba: [255, 255, 255, 255].repeat(w * h) };
    for x in 40..w - 10 {
        mark(&mut plot, x as i64, (h - 30) as i64, 0, [0, 0, 0, 255]);
    }
    for y in 10..h - 30 {
        mark(&mut plot, 40, y as i64, 0, [0, 0, 0, 255]);
    }
    // Decade ticks at 1, 10, 100, 1000 ms; PSNR ticks every 20 dB.
    let black = [0, 0, 0, 255];
    for (d, label) in ["1", "10", "100", "1000"].iter().enumerate() {
        let x = 40 + (d as f64 / 3.0 * (w - 60) as f64) as i64;
        mark(&mut plot, x, (h - 26) as i64, 2, black);
        text(&mut plot, x - 4 * label.len() as i64, (h - 20) as i64, label, 2, black);
    }
    text(&mut plot, (w / 2 - 40) as i64, (h - 10) as i64 - 2, "ms/frame", 1, black);
    for db in [20, 40, 60, 80, 100] {
        let y = (h - 30) as i64 - ((db - 20) as f64 / 80.0 * (h - 50) as f64) as i64;
        mark(&mut plot, 37, y, 1, black);
        text(&mut plot, 2, y - 4, &db.to_string(), 2, black);
    }
    text(&mut plot, 2, 2, "PSNR dB", 1, black);
    let scene_colors = [
        [220, 50, 47, 255],
        [38, 139, 210, 255],
        [133, 153, 0, 255],
        [211, 54, 130, 255],
        [42, 161, 152, 255],
        [108, 113, 196, 255],
        [203, 75, 22, 255],
        [88, 110, 117, 255],
        [181, 137, 0, 255],
        [108, 54, 190, 255],
        [0, 128, 64, 255],
        [160, 160, 40, 255],
        [40, 40, 40, 255],
        [230, 120, 190, 255],
        [120, 60, 20, 255],
        [0, 90, 160, 255],
    ];
    for &(si, k, ms, psnr) in &points {
        if !ms.is_finite() || ms <= 0.0 {
            continue;
        }
        let x = 40.0 + (ms.log10().clamp(0.0, 3.0) / 3.0) * (w - 60) as f64;
        let p = if psnr.is_nan() { 20.0 } else { psnr.clamp(20.0, 100.0) };
        let y = (h - 30) as f64 - (p - 20.0) / 80.0 * (h - 50) as f64;
        // Marker size tells the setting apart: bigger for softgl's settings.
        mark(&mut plot, x as i64, y as i64, 2 + k as i64, scene_colors[si % scene_colors.len()]);
    }
    for scene in ["spheres", "spotfloor"] {
        if let Some(t) = exact(scene) {
            t.write_png(&work.join(format!("{scene}_exact.png"))).expect("write exact image");
        }
    }
    // Legend: one colour per scene.
    for (si, name) in SCENES.iter().enumerate() {
        let y = 20 + si as i64 * 14;
        mark(&mut plot, (w - 120) as i64, y + 4, 3, scene_colors[si % scene_colors.len()]);
        text(&mut plot, (w - 110) as i64, y, name, 2, black);
    }
    let plot_path = work.join("tradeoff.png");
    plot.write_png(&plot_path).expect("write plot");
    println!("\ntable: {}\nplot: {}", table_path.display(), plot_path.display());
}

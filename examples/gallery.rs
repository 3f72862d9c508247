//! The main job: renders the figures of `examples/c/scenes.c` through softgl's C ABI into `gallery/*.png`, plus a
//! contact sheet. When Mesa's OSMesa is installed, the same program is built against it too, and each figure gets
//! a three-panel comparison (OSMesa | difference | softgl) and a line of figures. The GLUT programs
//! `examples/c/glut_*.c` run on softgl's headless GLUT, each writing its first frame as a figure.
//!
//! Run: `cargo run --release --example gallery`

mod support;

use softgl::image::Image;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;
use support::{compile, lib_dir, softgl_args};

fn run(bin: &Path, dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    // cargo run puts target/<profile> on LD_LIBRARY_PATH, which would win over the binary's rpath and could load
    // a stale libsoftgl.so from an earlier `cargo build`.
    let o = Command::new(bin).arg(dir).env_remove("LD_LIBRARY_PATH").output().map_err(|e| e.to_string())?;
    if o.status.success() {
        Ok(())
    } else {
        Err(format!("{} failed: {}", bin.display(), String::from_utf8_lossy(&o.stderr)))
    }
}

/// `sheet` with `figures` below it, each scaled down (by area averaging) to the sheet's width less the gaps: the
/// GLUT figures are larger than the grid's cells.
fn with_wide_figures(sheet: Image, figures: &[Image], gap: usize) -> Image {
    let width = sheet.width;
    let inner = width.saturating_sub(2 * gap).max(1);
    let scaled: Vec<Image> = figures.iter().map(|f| fit_width(f, inner)).collect();
    let height = sheet.height + scaled.iter().map(|f| f.height + gap).sum::<usize>();
    let mut out = Image { width, height, rgba: vec![255; width * height * 4] };
    out.rgba[..sheet.rgba.len()].copy_from_slice(&sheet.rgba);
    let mut y0 = sheet.height;
    for f in &scaled {
        for y in 0..f.height {
            let i = ((y0 + y) * width + gap) * 4;
            out.rgba[i..i + f.width * 4].copy_from_slice(&f.rgba[y * f.width * 4..(y + 1) * f.width * 4]);
        }
        y0 += f.height + gap;
    }
    out
}

/// `img` scaled to `width` (never up), each output pixel the average of the source pixels its area covers.
fn fit_width(img: &Image, width: usize) -> Image {
    if img.width <= width {
        return img.clone();
    }
    let k = img.width as f64 / width as f64;
    let height = ((img.height as f64 / k).round() as usize).max(1);
    let mut rgba = vec![0u8; width * height * 4];
    for y in 0..height {
        let (y0, y1) = ((y as f64 * k) as usize, (((y + 1) as f64 * k) as usize).clamp(y + 1, img.height));
        for x in 0..width {
            let (x0, x1) = ((x as f64 * k) as usize, (((x + 1) as f64 * k) as usize).clamp(x + 1, img.width));
            let mut sum = [0u32; 4];
            for sy in y0.min(img.height - 1)..y1 {
                for sx in x0.min(img.width - 1)..x1 {
                    let p = img.pixel(sx, sy);
                    for c in 0..4 {
                        sum[c] += p[c] as u32;
                    }
                }
            }
            let n = ((y1 - y0.min(img.height - 1)) * (x1 - x0.min(img.width - 1))).max(1) as u32;
            for c in 0..4 {
                rgba[(y * width + x) * 4 + c] = ((sum[c] + n / 2) / n) as u8;
            }
        }
    }
    Image { width, height, rgba }
}

/// `examples/c/glut_*.c`, sorted.
fn glut_programs(root: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root.join("examples/c"))
        .expect("read examples/c")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("glut_") && n.ends_with(".c")))
        .collect();
    v.sort();
    v
}

/// Builds a GLUT program against softgl (libsoftgl has GLUT) and runs it on the headless GLUT, which writes its
/// first frame to `sdir/NAME.pam` (the SOFTGL_GLUT_* environment).
fn run_glut(src: &Path, work: &Path, sdir: &Path, args: &[String]) -> Result<(), String> {
    let name = src.file_stem().and_then(|n| n.to_str()).expect("a file name");
    let bin = work.join(format!("{name}_softgl"));
    compile(src, &bin, args).map_err(|e| format!("building {name}.c against softgl failed:\n{e}"))?;
    let o = Command::new(&bin)
        .env_remove("LD_LIBRARY_PATH")
        .env("SOFTGL_GLUT_FRAMES", "1")
        .env("SOFTGL_GLUT_OUTPUT", sdir.join(format!("{name}.pam")))
        .output()
        .map_err(|e| e.to_string())?;
    if o.status.success() && sdir.join(format!("{name}.pam")).exists() {
        Ok(())
    } else {
        Err(format!("{name} failed ({}): {}", o.status, String::from_utf8_lossy(&o.stderr)))
    }
}

fn main() {
    let start = Instant::now();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = root.join("gallery");
    let work = root.join("target").join("gallery");
    std::fs::create_dir_all(&out).expect("create gallery/");
    std::fs::create_dir_all(&work).expect("create target/gallery/");
    let src = root.join("examples/c/scenes.c");
    let lib = lib_dir();

    let softgl_bin = work.join("scenes_softgl");
    let args = softgl_args(&root, &lib);
    if let Err(e) = compile(&src, &softgl_bin, &args) {
        eprintln!("gallery: building scenes.c against softgl failed:\n{e}");
        std::process::exit(1);
    }
    let osmesa_bin = work.join("scenes_osmesa");
    let osmesa = compile(&src, &osmesa_bin, &["-lOSMesa".into(), "-lGLU".into(), "-lm".into()]).is_ok();
    if !osmesa {
        println!("gallery: OSMesa not found (apt-get install libosmesa6-dev libglu1-mesa-dev), rendering softgl only");
    }
    let (sdir, odir) = (work.join("softgl"), work.join("osmesa"));
    if let Err(e) = run(&softgl_bin, &sdir) {
        eprintln!("gallery: {e}");
        std::process::exit(1);
    }
    if osmesa && let Err(e) = run(&osmesa_bin, &odir) {
        eprintln!("gallery: {e}");
        std::process::exit(1);
    }

    for glut in glut_programs(&root) {
        if let Err(e) = run_glut(&glut, &work, &sdir, &args) {
            eprintln!("gallery: {e}");
            std::process::exit(1);
        }
    }

    let mut names: Vec<String> = std::fs::read_dir(&sdir)
        .expect("read renders")
        .filter_map(|e| e.ok()?.file_name().into_string().ok()?.strip_suffix(".pam").map(str::to_string))
        .collect();
    names.sort();
    let (mut sheet, mut wide) = (Vec::new(), Vec::new());
    for name in &names {
        let img = Image::read_pam(&sdir.join(format!("{name}.pam"))).expect("read render");
        let png = out.join(format!("{name}.png"));
        img.write_png(&png).expect("write png");
        let mut line = format!("{name:<18} {}", png.display());
        let reference_path = odir.join(format!("{name}.pam"));
        if osmesa && reference_path.exists() {
            let reference = Image::read_pam(&reference_path).expect("read OSMesa render");
            match reference.diff(&img) {
                Some(d) => {
                    line += &format!(
                        "  vs OSMesa: max {} LSB, {:.2}% over 1 LSB, {} pixels covered by one side only, PSNR {:.1} dB",
                        d.max,
                        d.over1 * 100.0,
                        d.only_one,
                        d.psnr
                    );
                    reference.three_panel(&img).write_png(&out.join(format!("{name}_vs_osmesa.png"))).expect("png");
                }
                None => line += "  vs OSMesa: sizes differ",
            }
        }
        println!("{line}");
        if name.starts_with("glut_") { wide.push(img) } else { sheet.push(img) }
    }
    let contact = out.join("contact_sheet.png");
    with_wide_figures(Image::contact_sheet(&sheet, 2, 8), &wide, 8).write_png(&contact).expect("write contact sheet");
    println!(
        "contact sheet: {}  ({} figures in {:.1} s)",
        contact.display(),
        names.len(),
        start.elapsed().as_secs_f64()
    );
}

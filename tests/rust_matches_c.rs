//! The safe Rust API and the C ABI are one implementation: `examples/lit_cube.rs` and `examples/c/lit_cube.c` make
//! the same calls, and must give the same bytes, whether the Rust context owns its buffer or renders into the
//! caller's.

#[path = "../examples/lit_cube.rs"]
mod lit_cube;
#[path = "../examples/spot_floor.rs"]
mod spot_floor;

use softgl::image::Image;
use std::path::PathBuf;
use std::process::Command;

/// Builds `examples/c/NAME.c` against libsoftgl, runs it and returns its image (once per program: tests that
/// share a program share its build).
fn c_render(name: &str) -> Image {
    static BUILT: std::sync::Mutex<Vec<(String, Image)>> = std::sync::Mutex::new(Vec::new());
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, image)) = built.iter().find(|(n, _)| n == name) {
        return image.clone();
    }
    let image = c_build_and_run(name);
    built.push((name.to_string(), image.clone()));
    image
}

fn c_build_and_run(name: &str) -> Image {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap().to_path_buf();
    let lib = [deps.clone(), deps.parent().unwrap().to_path_buf()]
        .into_iter()
        .find(|d| d.join("libsoftgl.so").exists())
        .expect("libsoftgl.so is built for the tests");
    let work = deps.parent().unwrap().join("rust_matches_c");
    std::fs::create_dir_all(&work).unwrap();
    let bin = work.join(name);
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = Command::new(&cc)
        .args(["-O1", "-std=c99"])
        .arg(root.join(format!("examples/c/{name}.c")))
        .arg(format!("-I{}", root.join("include").display()))
        .arg(format!("-L{}", lib.display()))
        .arg("-lsoftgl")
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lm")
        .arg("-o")
        .arg(&bin)
        .status()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e} (install a C compiler)"));
    assert!(status.success(), "compiling {name}.c failed");
    let out = work.join(format!("{name}.pam"));
    assert!(Command::new(&bin).arg(&out).env_remove("LD_LIBRARY_PATH").status().unwrap().success());
    Image::read_pam(&out).unwrap()
}

fn assert_same(from_c: Image, from_rust: Image) {
    assert_eq!(from_c.width, from_rust.width);
    // The cube covers a good part of the image, lit: many distinct colours.
    let mut colours: Vec<[u8; 4]> = from_rust.rgba.chunks(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 100, "only {} colours", colours.len());
    assert!(from_c.rgba == from_rust.rgba, "the C and Rust renderings differ");
}

#[test]
fn rust_lit_cube_equals_c_lit_cube() {
    assert_same(c_render("lit_cube"), lit_cube::render().unwrap());
}

#[test]
fn rust_spot_floor_equals_c_spot_floor() {
    assert_same(c_render("spot_floor"), spot_floor::render().unwrap());
}

#[test]
fn rust_lit_cube_into_a_borrowed_buffer_equals_c_lit_cube() {
    use softgl::{Context, ContextConfig};
    let n = lit_cube::SIZE;
    let mut pixels = vec![[7u8; 4]; n * n];
    let address = pixels.as_ptr();
    {
        let mut ctx = Context::with_buffer(ContextConfig::default(), &mut pixels, n, n).unwrap();
        // The context renders into the caller's memory, not into a copy.
        assert_eq!(ctx.framebuffer().pixels().as_ptr(), address);
        lit_cube::draw(&mut ctx).unwrap();
        // Dropping the context rasterizes what is still waiting.
    }
    // The buffer is bottom row first, the image top row first.
    let rgba: Vec<u8> = pixels.chunks(n).rev().flatten().flatten().copied().collect();
    assert_same(c_render("lit_cube"), Image { width: n, height: n, rgba });
}

#[test]
fn a_borrowed_buffer_keeps_what_is_not_drawn_over() {
    use glam::Vec4;
    use softgl::{Context, ContextConfig, Primitive};
    let mut pixels: Vec<[u8; 4]> = (0..64u8).map(|k| [k, 255 - k, 3, 255]).collect();
    let before = pixels.clone();
    {
        let mut ctx = Context::with_buffer(ContextConfig::default(), &mut pixels, 8, 8).unwrap();
        // A triangle over the lower-left half; no clear.
        ctx.begin(Primitive::Triangles).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)] {
            ctx.vertex(Vec4::new(x, y, 0.0, 1.0));
        }
        ctx.end().unwrap();
    }
    let drawn = pixels.iter().zip(&before).filter(|(p, q)| p != q).count();
    assert!(pixels.iter().all(|p| *p == [255; 4] || before.contains(p)));
    assert_eq!(pixels[0], [255; 4], "the lower-left pixel is drawn");
    assert_eq!(pixels[63], before[63], "the upper-right pixel keeps its value");
    assert!((28..=36).contains(&drawn), "{drawn} pixels drawn");
}

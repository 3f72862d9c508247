//! The safe Rust API and the C ABI are one implementation: `examples/lit_cube.rs` and `examples/c/lit_cube.c` make
//! the same calls, and must give the same bytes.

#[path = "../examples/lit_cube.rs"]
mod lit_cube;
#[path = "../examples/spot_floor.rs"]
mod spot_floor;

use softgl::image::Image;
use std::path::PathBuf;
use std::process::Command;

/// Builds `examples/c/NAME.c` against libsoftgl, runs it and returns its image.
fn c_render(name: &str) -> Image {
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

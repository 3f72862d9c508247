//! What the examples that build C programs against libsoftgl share: finding the library this cargo run built
//! and compiling a C file against it (or against the system's OSMesa).

use std::path::{Path, PathBuf};
use std::process::Command;

/// The directory of the libsoftgl.so this cargo run built: target/<profile>/deps (a copy in target/<profile>/ is
/// only refreshed by `cargo build`), else target/<profile>.
pub fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let profile = exe.parent().and_then(Path::parent).expect("example binary sits in target/<profile>/examples");
    [profile.join("deps"), profile.to_path_buf()]
        .into_iter()
        .find(|d| d.join("libsoftgl.so").exists())
        .unwrap_or_else(|| panic!("libsoftgl.so not found under {}", profile.display()))
}

/// The compiler arguments that link against softgl: its headers, `lib`, an rpath to it, and libm.
pub fn softgl_args(root: &Path, lib: &Path) -> Vec<String> {
    vec![
        format!("-I{}", root.join("include").display()),
        format!("-L{}", lib.display()),
        "-lsoftgl".into(),
        format!("-Wl,-rpath,{}", lib.display()),
        "-lm".into(),
    ]
}

fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".into())
}

/// Compiles the C99 file `src` to `out` with `args` ($CC, else cc, at -O2); the compiler's message on failure.
pub fn compile(src: &Path, out: &Path, args: &[String]) -> Result<(), String> {
    let o = Command::new(cc())
        .args(["-O2", "-std=c99"])
        .arg(src)
        .arg("-o")
        .arg(out)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run {}: {e} (install a C compiler, e.g. apt-get install gcc)", cc()))?;
    if o.status.success() { Ok(()) } else { Err(String::from_utf8_lossy(&o.stderr).into_owned()) }
}

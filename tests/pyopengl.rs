//! PyOpenGL on softgl: the Python programs in `tests/python/` (every `*.py` but the `pyogl_` helpers) render lit
//! scenes through PyOpenGL's `osmesa` platform (`PYOPENGL_PLATFORM=osmesa`), once against Mesa's OSMesa (the
//! system's libOSMesa.so.8 and libGLU.so.1) and once against softgl (`LD_LIBRARY_PATH` naming `target/<profile>/lib`, the
//! build's directory of softgl's library names, as README tells users), and the files each run writes are compared:
//!
//! * `*.pam` images strictly: the same size, the same coverage (no pixel that is background on one side only) and
//!   every channel within 1 LSB (`softgl::image::Image::diff`, as `tests/c_compare.rs`); a failing image writes
//!   `target/pyopengl/failures/SCRIPT_IMAGE.png` (Mesa | difference | softgl).
//! * `values.txt` (queries, OSMesa's answers, GLU results, counts) line for line.
//! * `info.txt` holds what may differ (GL_VENDOR/RENDERER/VERSION and the GL libraries mapped into the process);
//!   the test checks that the softgl run really mapped libsoftgl and not Mesa's libOSMesa/libGLU, and the reverse.
//!
//! What PyOpenGL looks up (PyOpenGL 4.0's `OpenGL/platform/osmesa.py` and `ctypesloader.py`): it dlopens
//! `libOSMesa.so` first, then `libOSMesa.so.9` down to `.so.0`, for both GL and OSMesa entry points (RTLD_GLOBAL),
//! and `libGLU.so`, then `libGLU.so.9` ..., for GLU; `OSMesaGetCurrentContext` is its current-context test,
//! `OSMesaGetProcAddress` its route for names the library does not export and for extension entry points, and
//! `glGetString(GL_EXTENSIONS)` its extension check. The unversioned names matter: with libosmesa6-dev installed,
//! a directory holding only `libOSMesa.so.8` loses to the system's `libOSMesa.so` (Mesa), so the build's
//! directory has both.
//!
//! PyOpenGL is installed with `python3 -m pip install --user --upgrade PyOpenGL` when PyOpenGL 4's modules do not
//! import (Debian's python3-opengl is 3.1, without `OpenGL.osmesa.offscreen`); the test fails with an install hint
//! when that does not work either. `PYTHON` overrides the interpreter (default `python3`).

#[path = "suite/mod.rs"]
mod suite;

use softgl::image::Image;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

const TIMEOUT: Duration = Duration::from_secs(60);
const INSTALL_HINT: &str = "PyOpenGL 4 is needed: `python3 -m pip install --user --upgrade PyOpenGL` (pip itself: \
                            `sudo apt-get install python3-pip`), and Mesa's OSMesa and GLU: `sudo apt-get install \
                            libosmesa6 libglu1-mesa`";

struct Env {
    python: String,
    crate_dir: PathBuf,
    /// target/ (libraries of this build live under it, wherever CARGO_TARGET_DIR puts it).
    target_dir: PathBuf,
    /// target/<profile>/pyopengl: outputs and the link directory.
    work: PathBuf,
    /// target/pyopengl/failures.
    failures: PathBuf,
    /// The LD_LIBRARY_PATH of the softgl runs.
    softgl_path: String,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Side {
    Mesa,
    Softgl,
}

impl Side {
    fn name(self) -> &'static str {
        match self {
            Side::Mesa => "mesa",
            Side::Softgl => "softgl",
        }
    }
}

#[test]
fn pyopengl_scenes_match_mesa() {
    let env = find_env();
    let dir = env.crate_dir.join("tests").join("python");
    let mut scripts: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension().is_some_and(|x| x == "py") && !p.file_name().unwrap().to_string_lossy().starts_with("pyogl_")
        })
        .collect();
    scripts.sort();
    assert!(!scripts.is_empty(), "no scenes in {}", dir.display());
    let _ = fs::remove_dir_all(&env.failures);

    let mut failed = Vec::new();
    let mut programs = Vec::new();
    let _ = suite::image_dir(&env.target_dir, "pyopengl", true);
    for script in &scripts {
        let name = script.file_stem().unwrap().to_string_lossy().into_owned();
        let (mesa, softgl) = std::thread::scope(|s| {
            let m = s.spawn(|| run(&env, script, &name, Side::Mesa));
            let g = s.spawn(|| run(&env, script, &name, Side::Softgl));
            (m.join().unwrap(), g.join().unwrap())
        });
        let mut rows = Vec::new();
        let problems = match (mesa, softgl) {
            (Ok(a), Ok(b)) => compare(&env, &name, &a, &b, &mut rows),
            (a, b) => a.err().into_iter().chain(b.err()).collect(),
        };
        programs.push(suite::Program {
            name: name.clone(),
            passed: problems.is_empty(),
            notes: vec![format!("tests/python/{name}.py")],
            problems: problems.clone(),
            text_diffs: Vec::new(),
            images: rows,
        });
        if problems.is_empty() {
            println!("{name:<24} PASS");
        } else {
            println!("{name:<24} FAIL\n  {}", problems.join("\n  "));
            failed.push(name);
        }
    }
    let page = suite::write_section(
        &env.target_dir,
        "pyopengl",
        "Python programs through PyOpenGL's OSMesa platform, against Mesa (tests/python/)",
        "Each script runs once on Mesa's libOSMesa and libGLU and once with LD_LIBRARY_PATH at softgl's library \
         names; images and printed values are compared.",
        &programs,
    );
    println!("report: {}", page.display());
    println!("\n{} scenes, {} passed, {} failed", scripts.len(), scripts.len() - failed.len(), failed.len());
    assert!(failed.is_empty(), "PyOpenGL scenes failing: {}", failed.join(", "));
}

// ---------------------------------------------------------------------------------------------------------------
// Environment

fn find_env() -> Env {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string());
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().expect("current_exe");
    let deps_dir = exe.parent().expect("test executable has no parent").to_path_buf();
    let profile_dir = deps_dir.parent().expect("test executable is not in target/<profile>/deps").to_path_buf();
    let target_dir = profile_dir.parent().unwrap_or(&profile_dir).to_path_buf();

    match Command::new(&python).arg("--version").stdout(Stdio::null()).stderr(Stdio::null()).status() {
        Ok(s) if s.success() => {}
        _ => {
            panic!("`{python}` not found: install Python 3 (`sudo apt-get install python3 python3-pip`) or set PYTHON")
        }
    }
    ensure_pyopengl(&python);

    let work = profile_dir.join("pyopengl");
    // The build's directory of library names (build/compat.rs): libOSMesa.so(.8), libGL.so(.1), libGLU.so(.1),
    // the filters of the core, and libsoftgl.so.0, the core `cargo test` built; what README tells users to put
    // on LD_LIBRARY_PATH. It has the unversioned names PyOpenGL's loader tries first.
    let links = profile_dir.join("lib");
    for name in ["libOSMesa.so", "libOSMesa.so.8", "libGLU.so", "libGLU.so.1", "libsoftgl.so.0"] {
        assert!(links.join(name).exists(), "{} missing: build.rs writes it", links.join(name).display());
    }
    let softgl_path = links.display().to_string();
    let failures = target_dir.join("pyopengl").join("failures");
    Env { python, crate_dir, target_dir, work, failures, softgl_path }
}

/// PyOpenGL 4 (the scenes use its `OpenGL.osmesa.offscreen`) must import on the osmesa platform; installs or
/// upgrades it with pip (`--user`) when it does not.
fn ensure_pyopengl(python: &str) {
    let importable = || {
        Command::new(python)
            .args(["-c", "import OpenGL.GL, OpenGL.GLU, OpenGL.osmesa.offscreen"])
            .env("PYOPENGL_PLATFORM", "osmesa")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    };
    if importable() {
        return;
    }
    eprintln!("pyopengl: PyOpenGL 4 missing, running `{python} -m pip install --user --upgrade PyOpenGL`");
    let mut log = String::new();
    for extra in [&[][..], &["--break-system-packages"][..]] {
        match Command::new(python)
            .args(["-m", "pip", "install", "--user", "--upgrade", "--quiet", "PyOpenGL"])
            .args(extra)
            .output()
        {
            Ok(out) => log.push_str(&String::from_utf8_lossy(&out.stderr)),
            Err(e) => log.push_str(&format!("cannot run pip: {e}\n")),
        }
        if importable() {
            return;
        }
    }
    panic!("{INSTALL_HINT}\n(pip said: {})", log.trim());
}

// ---------------------------------------------------------------------------------------------------------------
// Running

fn run(env: &Env, script: &Path, name: &str, side: Side) -> Result<PathBuf, String> {
    let out_dir = env.work.join("out").join(side.name()).join(name);
    let _ = fs::remove_dir_all(&out_dir);
    fs::create_dir_all(&out_dir).map_err(|e| format!("create {}: {e}", out_dir.display()))?;
    let stderr_path = out_dir.with_extension("stderr");
    let stderr = fs::File::create(&stderr_path).map_err(|e| e.to_string())?;
    let mut cmd = Command::new(&env.python);
    cmd.arg(script)
        .arg(&out_dir)
        .current_dir(script.parent().unwrap())
        .env("PYOPENGL_PLATFORM", "osmesa")
        .env_remove("PYTHONPATH")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr);
    match side {
        Side::Mesa => cmd.env_remove("LD_LIBRARY_PATH"),
        Side::Softgl => cmd.env("LD_LIBRARY_PATH", &env.softgl_path),
    };
    let mut child = cmd.spawn().map_err(|e| format!("{}: cannot start {}: {e}", side.name(), env.python))?;
    let status = suite::wait(&mut child, TIMEOUT, side.name())?;
    if !status.success() {
        let err = fs::read_to_string(&stderr_path).unwrap_or_default();
        let hint = if side == Side::Mesa && err.contains("Unable to load OpenGL library") {
            format!("\n  {INSTALL_HINT}")
        } else {
            String::new()
        };
        let tail: Vec<&str> = err.lines().rev().take(15).collect::<Vec<_>>().into_iter().rev().collect();
        return Err(format!("{} run failed ({status}):\n    {}{hint}", side.name(), tail.join("\n    ")));
    }
    Ok(out_dir)
}

// ---------------------------------------------------------------------------------------------------------------
// Comparing

fn compare(env: &Env, name: &str, mesa: &Path, softgl: &Path, rows: &mut Vec<suite::ImageRow>) -> Vec<String> {
    let mut problems = Vec::new();
    let (a, b) = (suite::file_names(mesa), suite::file_names(softgl));
    for f in a.symmetric_difference(&b) {
        problems.push(format!("{f}: written by one side only"));
    }
    if !a.contains("values.txt") {
        problems.push("the Mesa run wrote no values.txt".to_string());
    }
    problems.extend(check_info(env, &mesa.join("info.txt"), Side::Mesa));
    problems.extend(check_info(env, &softgl.join("info.txt"), Side::Softgl));
    for f in a.intersection(&b) {
        let (pa, pb) = (mesa.join(f), softgl.join(f));
        if let Some(image) = f.strip_suffix(".pam") {
            let (ia, ib) = match (Image::read_pam(&pa), Image::read_pam(&pb)) {
                (Ok(ia), Ok(ib)) => (ia, ib),
                (ra, rb) => {
                    problems.extend(ra.err());
                    problems.extend(rb.err());
                    continue;
                }
            };
            let Some(d) = ia.diff(&ib) else {
                problems.push(format!("{f}: {}x{} (Mesa) vs {}x{} (softgl)", ia.width, ia.height, ib.width, ib.height));
                continue;
            };
            println!("  {name}/{image}: max={} only-one={} over1={:.3}%", d.max, d.only_one, 100.0 * d.over1);
            let (png, dir) = (format!("{name}_{image}.png"), suite::dir(&env.target_dir).join("pyopengl"));
            rows.push(suite::ImageRow::strict(image, &ia, &ib, &d, &dir, png));
            if d.max > 1 || d.only_one > 0 {
                let png = env.failures.join(format!("{name}_{image}.png"));
                let _ = fs::create_dir_all(&env.failures);
                let written = ia.three_panel(&ib).write_png(&png);
                problems.push(format!(
                    "{f}: max={} only-one={} over1={:.3}% (allowed: max 1, only-one 0); {}",
                    d.max,
                    d.only_one,
                    100.0 * d.over1,
                    written.map_or_else(|e| e, |_| format!("see {}", png.display()))
                ));
            }
        } else if f == "values.txt" {
            let (ta, tb) = (fs::read_to_string(&pa).unwrap_or_default(), fs::read_to_string(&pb).unwrap_or_default());
            let (la, lb): (Vec<&str>, Vec<&str>) = (ta.lines().collect(), tb.lines().collect());
            if la.len() != lb.len() {
                problems.push(format!("values.txt: {} lines (Mesa) vs {} (softgl)", la.len(), lb.len()));
            }
            for (x, y) in la.iter().zip(&lb) {
                if x != y {
                    problems.push(format!("values.txt differs:\n    - {x}\n    + {y}"));
                }
            }
        }
    }
    problems
}

/// info.txt must exist, name a GL version, and show the implementation the side is meant to use: on the softgl side
/// only libraries of this build (libsoftgl, or its compatibility libraries under Mesa's names), on the Mesa side
/// Mesa's libOSMesa and no libsoftgl.
fn check_info(env: &Env, path: &Path, side: Side) -> Vec<String> {
    let Ok(text) = fs::read_to_string(path) else {
        return vec![format!("{}: no info.txt", side.name())];
    };
    let mut problems = Vec::new();
    let version = text.lines().find_map(|l| l.strip_prefix("GL_VERSION ")).unwrap_or("");
    if !version.chars().next().is_some_and(|c| c.is_ascii_digit()) {
        problems.push(format!("{}: GL_VERSION {version:?} does not start with a number", side.name()));
    }
    let libs: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("lib ")).collect();
    let ours = |l: &str| Path::new(l).starts_with(&env.crate_dir) || Path::new(l).starts_with(&env.target_dir);
    let softgl = libs.iter().any(|l| l.contains("softgl"));
    let mesa: Vec<&&str> = libs
        .iter()
        .filter(|l| !ours(l) && (l.contains("libOSMesa.so") || l.contains("libGLU.so") || l.contains("libGL.so")))
        .collect();
    match side {
        Side::Softgl if !softgl || !mesa.is_empty() => problems.push(format!(
            "softgl run: PyOpenGL did not load softgl alone (mapped: {}); LD_LIBRARY_PATH was not honoured",
            libs.join(", ")
        )),
        Side::Mesa if softgl || mesa.is_empty() => {
            problems.push(format!("Mesa run: Mesa's libOSMesa not mapped (mapped: {})", libs.join(", ")))
        }
        _ => {}
    }
    problems
}

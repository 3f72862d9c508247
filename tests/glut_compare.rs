//! GLUT programs on softgl's headless GLUT against freeglut: every `glut_tests/*.c` (unmodified GLUT programs in the
//! style of the OpenGL Programming Guide and the GLUT examples) is built twice,
//!
//! * against freeglut (`cc prog.c -lglut -lGLU -lGL -lm`) and run under Xvfb (started once by the test) with the
//!   reference shim `glut_tests/reference/drive.c` preloaded, which makes freeglut follow the shared headless main
//!   loop contract (scripted clock, events, timers, menus, frame capture: see its header);
//! * against softgl (`cc prog.c -I include -L <lib> -lsoftgl -lm`: libsoftgl exports the glut* entry points too),
//!   run without a display;
//!
//! * and the freeglut build once more, unchanged and without a display, with `LD_LIBRARY_PATH` at
//!   `target/<profile>/lib` (softgl's libglut.so.3.12, libGL.so.1, libGLU.so.1): a prebuilt GLUT binary on softgl,
//!   which must print and write exactly what the softgl build did;
//!
//! all with the same `SOFTGL_GLUT_FRAMES`, `SOFTGL_GLUT_TICK_MS` and `SOFTGL_GLUT_EVENTS`, taken from the program's
//! `glut-test:` comment line (`frames=N tick=T events=ITER:EVENT;...`), and `SOFTGL_GLUT_OUTPUT` naming a fresh
//! directory (`glut_%w_%f.pam`). The two runs must exit 0, print the same standard output, and write the same frames
//! (names, so the same count per window), each compared strictly: the same size, no pixel that is background on one
//! side only, every channel within 1 LSB (`softgl::image::Image::diff`, as `tests/c_compare.rs`). A failing frame
//! writes `target/glut_tests/failures/PROG_FRAME.png` (freeglut | difference | softgl).
//!
//! A program may declare, on a `glut-test-mask: X,Y,W,H REASON` line (window pixels, top-left origin; repeatable), a
//! rectangle that the two cannot match for the stated reason; it is left out of the comparison and the reason is
//! printed. Likewise a `glut-test-line-differs: PREFIX REASON` line leaves the standard output lines that begin
//! with PREFIX out of the comparison. Only `text.c` needs them: softgl's GLUT_STROKE_ROMAN is drawn from the
//! public-domain Hershey data with spacing fitted to GLUT's (freeglut's own spacing table is not public-domain
//! data), so its advances and the pixels of its strokes differ; the bitmap fonts and the mono stroke font are
//! compared.
//!
//! Environment: `SOFTGL_GLUT_TEST=substring` runs only the programs whose name contains it; `SOFTGL_GLUT_SELF=1`
//! builds both sides against freeglut (checks that every program is deterministic under the shim);
//! `SOFTGL_GLUT_LIBDIR=DIR` links the softgl side against DIR/libsoftgl.so instead of this build's; `CC` overrides the
//! compiler. Needs Xvfb, freeglut and Mesa's GLX driver: `sudo apt-get install xvfb libglut-dev libgl1-mesa-dri`
//! (`freeglut3-dev` names libglut-dev on Debian 12).

#[path = "suite/mod.rs"]
mod suite;

use softgl::image::Image;
use std::collections::BTreeMap;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

const TIMEOUT: Duration = Duration::from_secs(60);
const WORKERS: usize = 2;
const INSTALL_HINT: &str = "Xvfb and freeglut are needed: `sudo apt-get install xvfb libglut-dev libgl1-mesa-dri` \
                            (freeglut3-dev is the older name of libglut-dev)";

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Side {
    Freeglut,
    Softgl,
    /// The freeglut build run unchanged on softgl, without a display: `LD_LIBRARY_PATH` at
    /// `target/<profile>/lib`, where the build puts softgl's libglut.so.3.12, libGL.so.1 and libGLU.so.1.
    Prebuilt,
}

impl Side {
    fn name(self) -> &'static str {
        match self {
            Side::Freeglut => "freeglut",
            Side::Softgl => "softgl",
            Side::Prebuilt => "prebuilt",
        }
    }
}

struct Env {
    cc: String,
    crate_dir: PathBuf,
    /// target/<profile>/glut_tests: binaries, the shim, outputs.
    work: PathBuf,
    /// target/<profile>, whose lib/ holds softgl's library names.
    profile_dir: PathBuf,
    /// target/glut_tests/failures.
    failures: PathBuf,
    /// target/, which holds the HTML report (tests/suite/mod.rs).
    target_dir: PathBuf,
    /// The report's directory of this suite's images.
    report_images: PathBuf,
    lib_dir: PathBuf,
    shim: PathBuf,
    display: String,
    self_mode: bool,
}

/// What a program's `glut-test:` line asks for.
#[derive(Clone, Debug, Default)]
struct Spec {
    frames: Option<u32>,
    tick: Option<u32>,
    events: String,
    /// (x, y, w, h, reason).
    masks: Vec<(usize, usize, usize, usize, String)>,
    /// Standard output lines, by their first word, that the two cannot print alike: (prefix, reason).
    line_differs: Vec<(String, String)>,
}

#[derive(Default)]
struct Outcome {
    /// The report's rows of the frames (three panels written into the report's glut_tests/).
    rows: Vec<suite::ImageRow>,
    problems: Vec<String>,
    /// (frame file, max, only-one, over1 share).
    frames: Vec<(String, u8, usize, f64)>,
    notes: Vec<String>,
}

/// Xvfb, killed when dropped.
struct Xvfb(Child);

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[test]
fn glut_programs_match_freeglut() {
    let (env, _xvfb) = find_env();
    let dir = env.crate_dir.join("glut_tests");
    let filter = std::env::var("SOFTGL_GLUT_TEST").unwrap_or_default();
    // The gallery's GLUT figures (examples/c/glut_*.c) are checked here too.
    let gallery = env.crate_dir.join("examples").join("c");
    let mut programs: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .chain(fs::read_dir(&gallery).unwrap_or_else(|e| panic!("cannot read {}: {e}", gallery.display())))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c") && stem(p).contains(&filter))
        .filter(|p| p.parent() == Some(dir.as_path()) || stem(p).starts_with("glut_"))
        .collect();
    programs.sort();
    assert!(!programs.is_empty(), "no glut_tests/*.c program matches {filter:?}");
    if filter.is_empty() {
        let _ = fs::remove_dir_all(&env.failures);
        let _ = suite::image_dir(&env.target_dir, "glut_tests", true);
    }
    if env.self_mode {
        println!("SOFTGL_GLUT_SELF=1: both sides are built against freeglut and run under Xvfb");
    }

    let start = Instant::now();
    let results: Mutex<BTreeMap<String, Outcome>> = Mutex::new(BTreeMap::new());
    let next = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..WORKERS.min(programs.len()) {
            s.spawn(|| {
                while let Some(src) = programs.get(next.fetch_add(1, Ordering::SeqCst)) {
                    let outcome = run_program(&env, src);
                    println!("{}", summary(&stem(src), &outcome));
                    results.lock().unwrap().insert(stem(src), outcome);
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    let failed: Vec<String> = results.iter().filter(|(_, o)| !o.problems.is_empty()).map(|(n, _)| n.clone()).collect();
    println!(
        "\n{} programs, {} passed, {} failed ({:.1} s)",
        results.len(),
        results.len() - failed.len(),
        failed.len(),
        start.elapsed().as_secs_f64()
    );
    for (name, o) in &results {
        if !o.problems.is_empty() {
            println!("---- {name} ----\n{}", o.problems.join("\n"));
        }
    }
    let programs: Vec<suite::Program> = results
        .iter_mut()
        .map(|(name, o)| suite::Program {
            name: name.clone(),
            passed: o.problems.is_empty(),
            notes: o.notes.clone(),
            problems: o.problems.clone(),
            text_diffs: Vec::new(),
            images: std::mem::take(&mut o.rows),
        })
        .collect();
    let page = suite::write_section(
        &env.target_dir,
        "glut_tests",
        &format!(
            "GLUT programs against freeglut 3.4 with Mesa's llvmpipe under Xvfb (glut_tests/, examples/c/glut_*.c){}",
            if filter.is_empty() { String::new() } else { format!(", only those matching SOFTGL_GLUT_TEST={filter}") }
        ),
        "Each program runs on softgl's headless GLUT and on freeglut (with the reference shim \
         glut_tests/reference/drive.c), on the same scripted clock and events; every frame is compared.",
        &programs,
    );
    println!("report: {}", page.display());
    assert!(failed.is_empty(), "GLUT programs failing: {}", failed.join(", "));
}

// ---------------------------------------------------------------------------------------------------------------
// Environment

fn find_env() -> (Env, Xvfb) {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let self_mode = std::env::var("SOFTGL_GLUT_SELF").is_ok_and(|v| v == "1");
    let exe = std::env::current_exe().expect("current_exe");
    let deps_dir = exe.parent().expect("test executable has no parent").to_path_buf();
    let profile_dir = deps_dir.parent().expect("test executable is not in target/<profile>/deps").to_path_buf();
    let target_dir = profile_dir.parent().unwrap_or(&profile_dir).to_path_buf();
    let work = profile_dir.join("glut_tests");
    fs::create_dir_all(&work).expect("create target/<profile>/glut_tests");

    match Command::new(&cc).arg("--version").stdout(Stdio::null()).stderr(Stdio::null()).status() {
        Ok(s) if s.success() => {}
        _ => panic!("C compiler `{cc}` not found: install one (`sudo apt-get install gcc`) or set CC"),
    }
    // freeglut, GLU and libGL must link.
    let probe = work.join("probe.c");
    fs::write(&probe, "#include <GL/freeglut.h>\nint main(void) { return glutGet(GLUT_ELAPSED_TIME) < 0; }\n")
        .expect("write probe");
    let out = Command::new(&cc)
        .arg(&probe)
        .arg("-o")
        .arg(work.join("probe"))
        .args(["-lglut", "-lGLU", "-lGL", "-lm"])
        .output()
        .expect("run cc");
    assert!(out.status.success(), "{INSTALL_HINT}\n(freeglut link test: {})", String::from_utf8_lossy(&out.stderr));

    // The reference shim.
    let shim = work.join("libglut_drive.so");
    let src = crate_dir.join("glut_tests").join("reference").join("drive.c");
    let out = Command::new(&cc)
        .args(["-O1", "-Wall", "-shared", "-fPIC"])
        .arg(&src)
        .arg("-o")
        .arg(&shim)
        .args(["-ldl", "-lGL"])
        .output()
        .expect("run cc");
    assert!(out.status.success(), "cannot build {}:\n{}", src.display(), String::from_utf8_lossy(&out.stderr));

    let lib_dir = match std::env::var_os("SOFTGL_GLUT_LIBDIR") {
        Some(dir) => PathBuf::from(dir),
        None => [deps_dir.clone(), profile_dir.clone()]
            .into_iter()
            .find(|d| d.join("libsoftgl.so").exists())
            .unwrap_or_else(|| deps_dir.clone()),
    };
    assert!(self_mode || lib_dir.join("libsoftgl.so").exists(), "libsoftgl.so not found in {}", lib_dir.display());

    let (xvfb, display) = start_xvfb();
    let env = Env {
        cc,
        crate_dir,
        work,
        profile_dir: profile_dir.clone(),
        failures: target_dir.join("glut_tests").join("failures"),
        report_images: suite::image_dir(&target_dir, "glut_tests", false),
        target_dir,
        lib_dir,
        shim,
        display,
        self_mode,
    };
    (env, xvfb)
}

/// Starts Xvfb on a free display (it writes the number it chose to its standard output: -displayfd 1).
fn start_xvfb() -> (Xvfb, String) {
    let child = Command::new("Xvfb")
        .args(["-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "-noreset"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| panic!("{INSTALL_HINT}\n(cannot start Xvfb: {e})"));
    let mut xvfb = Xvfb(child);
    let mut stdout = xvfb.0.stdout.take().expect("Xvfb stdout");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut text = String::new();
        let mut byte = [0u8; 1];
        while stdout.read(&mut byte).is_ok_and(|n| n == 1) && byte[0] != b'\n' {
            text.push(byte[0] as char);
        }
        let _ = tx.send(text);
    });
    let number = rx.recv_timeout(Duration::from_secs(20)).unwrap_or_default();
    if number.trim().parse::<u32>().is_err() {
        let status = xvfb.0.try_wait().ok().flatten();
        panic!("{INSTALL_HINT}\n(Xvfb did not report a display within 20 s; exit status {status:?})");
    }
    (xvfb, format!(":{}", number.trim()))
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

fn parse_spec(src: &Path) -> Result<Spec, String> {
    let text = fs::read_to_string(src).map_err(|e| format!("{}: {e}", src.display()))?;
    let mut spec = Spec::default();
    for line in text.lines() {
        if let Some(i) = line.find("glut-test-line-differs:") {
            let rest = line[i + "glut-test-line-differs:".len()..].trim();
            let (prefix, reason) = rest.split_once(' ').ok_or(format!("line-differs without a reason: {line}"))?;
            spec.line_differs.push((prefix.to_string(), reason.trim().to_string()));
        } else if let Some(i) = line.find("glut-test-mask:") {
            let rest = line[i + "glut-test-mask:".len()..].trim();
            let (rect, reason) = rest.split_once(' ').ok_or(format!("mask without a reason: {line}"))?;
            let v: Vec<usize> =
                rect.split(',').map(|x| x.parse().map_err(|_| format!("bad mask {line}"))).collect::<Result<_, _>>()?;
            if v.len() != 4 || reason.trim().is_empty() {
                return Err(format!("bad mask (X,Y,W,H REASON): {line}"));
            }
            spec.masks.push((v[0], v[1], v[2], v[3], reason.trim().to_string()));
        } else if let Some(i) = line.find("glut-test:") {
            for word in line[i + "glut-test:".len()..].split_whitespace() {
                let (k, v) = word.split_once('=').ok_or(format!("bad glut-test word {word:?}"))?;
                match k {
                    "frames" => spec.frames = Some(v.parse().map_err(|_| format!("bad frames {v:?}"))?),
                    "tick" => spec.tick = Some(v.parse().map_err(|_| format!("bad tick {v:?}"))?),
                    "events" => spec.events = v.to_string(),
                    _ => return Err(format!("unknown glut-test key {k:?}")),
                }
            }
        }
    }
    Ok(spec)
}

// ---------------------------------------------------------------------------------------------------------------
// Build and run

fn compile(env: &Env, src: &Path, side: Side) -> Result<PathBuf, String> {
    let dir = env.work.join("bin").join(side.name());
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let bin = dir.join(stem(src));
    let _ = fs::remove_file(&bin);
    let mut cmd = Command::new(&env.cc);
    cmd.args(["-O1", "-std=gnu99"]).arg(src).arg("-o").arg(&bin);
    if side == Side::Softgl && !env.self_mode {
        cmd.arg(format!("-I{}", env.crate_dir.join("include").display()))
            .arg(format!("-L{}", env.lib_dir.display()))
            .arg("-lsoftgl")
            .arg(format!("-Wl,-rpath,{}", env.lib_dir.display()))
            .arg("-lm");
    } else {
        cmd.args(["-lglut", "-lGLU", "-lGL", "-lm"]);
    }
    let out = cmd.output().map_err(|e| format!("cannot run {}: {e}", env.cc))?;
    if !out.status.success() {
        let text = String::from_utf8_lossy(&out.stderr);
        let lines: Vec<&str> = text.lines().take(12).collect();
        let hint = if side == Side::Softgl && (text.contains("GL/glut.h") || text.contains("GL/freeglut.h")) {
            " (softgl's GLUT headers are not in include/ yet)"
        } else if side == Side::Softgl && text.contains("undefined reference to `glut") {
            " (libsoftgl does not export the glut* entry points yet)"
        } else {
            ""
        };
        return Err(format!("{} build failed{hint}:\n  {}", side.name(), lines.join("\n  ")));
    }
    Ok(bin)
}

/// Runs `bin` with the spec's environment into a fresh directory; returns it and the standard output.
fn run(env: &Env, bin: &Path, name: &str, spec: &Spec, side: Side) -> Result<(PathBuf, String), String> {
    let out_dir = env.work.join("out").join(side.name()).join(name);
    let _ = fs::remove_dir_all(&out_dir);
    fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let stdout_path = env.work.join("out").join(side.name()).join(format!("{name}.stdout"));
    let stderr_path = env.work.join("out").join(side.name()).join(format!("{name}.stderr"));
    let mut cmd = Command::new(bin);
    cmd.current_dir(&out_dir)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LD_PRELOAD")
        .env_remove("SOFTGL_GLUT_FRAMES")
        .env_remove("SOFTGL_GLUT_TICK_MS")
        .env_remove("SOFTGL_GLUT_EVENTS")
        .env("SOFTGL_GLUT_OUTPUT", out_dir.join("glut_%w_%f.pam"))
        .stdin(Stdio::null())
        .stdout(fs::File::create(&stdout_path).map_err(|e| e.to_string())?)
        .stderr(fs::File::create(&stderr_path).map_err(|e| e.to_string())?);
    if let Some(n) = spec.frames {
        cmd.env("SOFTGL_GLUT_FRAMES", n.to_string());
    }
    if let Some(t) = spec.tick {
        cmd.env("SOFTGL_GLUT_TICK_MS", t.to_string());
    }
    if !spec.events.is_empty() {
        cmd.env("SOFTGL_GLUT_EVENTS", &spec.events);
    }
    if side == Side::Freeglut || (env.self_mode && side == Side::Softgl) {
        cmd.env("DISPLAY", &env.display).env("LD_PRELOAD", &env.shim);
    } else {
        cmd.env_remove("DISPLAY");
    }
    if side == Side::Prebuilt {
        cmd.env("LD_LIBRARY_PATH", env.profile_dir.join("lib"));
    }
    let mut child = cmd.spawn().map_err(|e| format!("{}: cannot start: {e}", side.name()))?;
    let status = suite::wait(&mut child, TIMEOUT, side.name())?;
    if !status.success() {
        let err = fs::read_to_string(&stderr_path).unwrap_or_default();
        let tail: Vec<&str> = err.lines().rev().take(12).collect::<Vec<_>>().into_iter().rev().collect();
        let hint = if side == Side::Freeglut && (err.contains("GLX") || err.contains("display")) {
            format!("\n  {INSTALL_HINT}")
        } else {
            String::new()
        };
        return Err(format!("{} run failed ({status}):\n  {}{hint}", side.name(), tail.join("\n  ")));
    }
    Ok((out_dir, fs::read_to_string(&stdout_path).unwrap_or_default()))
}

fn run_program(env: &Env, src: &Path) -> Outcome {
    let name = stem(src);
    let mut outcome = Outcome::default();
    let spec = match parse_spec(src) {
        Ok(s) => s,
        Err(e) => {
            outcome.problems.push(e);
            return outcome;
        }
    };
    let bins = (compile(env, src, Side::Freeglut), compile(env, src, Side::Softgl));
    let (fg_bin, sg_bin) = match bins {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => {
            // The freeglut side still runs, so that its frames can be looked at.
            if let Ok(a) = &a
                && let Err(e) = run(env, a, &name, &spec, Side::Freeglut)
            {
                outcome.problems.push(e);
            }
            outcome.problems.extend(a.err());
            outcome.problems.extend(b.err());
            return outcome;
        }
    };
    let (fg, sg) = (run(env, &fg_bin, &name, &spec, Side::Freeglut), run(env, &sg_bin, &name, &spec, Side::Softgl));
    let ((fg_dir, fg_out), (sg_dir, sg_out)) = match (fg, sg) {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => {
            outcome.problems.extend(a.err());
            outcome.problems.extend(b.err());
            return outcome;
        }
    };
    // Lines a `glut-test-line-differs:` declaration names are left out, with its reason noted.
    let keep = |out: &str| -> String {
        out.lines()
            .filter(|l| !spec.line_differs.iter().any(|(prefix, _)| l.starts_with(prefix.as_str())))
            .map(|l| format!("{l}\n"))
            .collect()
    };
    for (prefix, reason) in &spec.line_differs {
        outcome.notes.push(format!("output lines \"{prefix}...\" not compared: {reason}"));
    }
    let sg_out_full = sg_out.clone();
    let (fg_out, sg_out) = (keep(&fg_out), keep(&sg_out));
    if fg_out != sg_out {
        outcome.problems.push(format!("standard output differs:\n  freeglut: {fg_out:?}\n  softgl:   {sg_out:?}"));
    }
    compare_frames(env, &name, &spec, &fg_dir, &sg_dir, &mut outcome);
    if !env.self_mode {
        // The binary built against freeglut, run headless on softgl's libglut.so.3.12, must print and write
        // exactly what the softgl build did.
        match run(env, &fg_bin, &name, &spec, Side::Prebuilt) {
            Ok((pb_dir, pb_out)) => {
                if pb_out != sg_out_full {
                    outcome
                        .problems
                        .push(format!("prebuilt: standard output {pb_out:?} differs from the softgl build's"));
                }
                outcome.problems.extend(suite::identical_files(
                    &sg_dir,
                    &pb_dir,
                    "the freeglut build run on softgl's libglut.so.3.12",
                ));
            }
            Err(e) => outcome.problems.push(format!("prebuilt: {e}")),
        }
    }
    outcome
}

// ---------------------------------------------------------------------------------------------------------------
// Comparison

fn compare_frames(env: &Env, name: &str, spec: &Spec, fg: &Path, sg: &Path, outcome: &mut Outcome) {
    let (a, b) = (suite::file_names(fg), suite::file_names(sg));
    if a.is_empty() {
        outcome.problems.push("the freeglut run wrote no frame".to_string());
    }
    for f in a.difference(&b) {
        outcome.problems.push(format!("{f}: written by freeglut, not by softgl"));
    }
    for f in b.difference(&a) {
        outcome.problems.push(format!("{f}: written by softgl, not by freeglut"));
    }
    for (x, y, w, h, reason) in &spec.masks {
        outcome.notes.push(format!("masked {x},{y} {w}x{h}: {reason}"));
    }
    for f in a.intersection(&b) {
        let (ia, ib) = match (Image::read_pam(&fg.join(f)), Image::read_pam(&sg.join(f))) {
            (Ok(x), Ok(y)) => (x, y),
            (x, y) => {
                outcome.problems.extend(x.err());
                outcome.problems.extend(y.err());
                continue;
            }
        };
        if (ia.width, ia.height) != (ib.width, ib.height) {
            outcome
                .problems
                .push(format!("{f}: {}x{} (freeglut) vs {}x{} (softgl)", ia.width, ia.height, ib.width, ib.height));
            continue;
        }
        let mut ib_masked = ib.clone();
        for (x, y, w, h, _) in &spec.masks {
            for yy in *y..(*y + *h).min(ia.height) {
                for xx in *x..(*x + *w).min(ia.width) {
                    let i = (yy * ia.width + xx) * 4;
                    ib_masked.rgba[i..i + 4].copy_from_slice(&ia.rgba[i..i + 4]);
                }
            }
        }
        let d = ia.diff(&ib_masked).expect("same size");
        outcome.frames.push((f.clone(), d.max, d.only_one, d.over1));
        let frame = f.trim_end_matches(".pam");
        let png = format!("{name}_{frame}.png");
        outcome.rows.push(suite::ImageRow::strict(frame, &ia, &ib, &d, &env.report_images, png));
        if d.max > 1 || d.only_one > 0 {
            let frame = f.trim_end_matches(".pam");
            let png = env.failures.join(format!("{name}_{frame}.png"));
            let written = fs::create_dir_all(&env.failures)
                .map_err(|e| e.to_string())
                .and_then(|_| ia.three_panel(&ib).write_png(&png));
            outcome.problems.push(format!(
                "{f}: max={} only-one={} over1={:.3}% (allowed: max 1, only-one 0); {}",
                d.max,
                d.only_one,
                100.0 * d.over1,
                written.map_or_else(|e| e, |_| format!("see {}", png.display()))
            ));
        }
    }
}

fn summary(name: &str, o: &Outcome) -> String {
    let verdict = if o.problems.is_empty() { "PASS" } else { "FAIL" };
    let max = o.frames.iter().map(|f| f.1).max().unwrap_or(0);
    let only = o.frames.iter().map(|f| f.2).sum::<usize>();
    let mut line = format!("{name:<18} frames={:<3} max={max:<3} only-one={only:<5}", o.frames.len());
    for n in &o.notes {
        line.push_str("  ");
        line.push_str(n);
    }
    if let Some(p) = o.problems.first() {
        line.push_str("  ");
        line.push_str(p.lines().next().unwrap_or(""));
    }
    format!("{line}  {verdict}")
}

//! The C comparison suite: every `c_tests/*.c` program is compiled twice, against softgl (`libsoftgl.so` and the
//! headers in `include/`) and against the system's Mesa OSMesa + GLU, run with a fresh output directory each, and the
//! files the two runs wrote are compared.
//!
//! * Images (`*.pam`, binary PAM P7 RGBA 8-bit, top row first) must have the same size; a pixel is "only-one" when
//!   it equals the clear colour (the most frequent colour of the OSMesa image) on exactly one side. The test passes
//!   when the largest per-channel difference over the other pixels is at most `max-diff` and the only-one count is at
//!   most `coverage`, both declared in the program by a comment line `softgl-test: max-diff=N coverage=M`
//!   (defaults 1 and 0). A third key, `psnr=P`, also requires the peak signal-to-noise ratio of the softgl image
//!   against the OSMesa one (RGB, over all pixels, 10·log10(255²/MSE) dB) to be at least P: for programs whose
//!   geometry legitimately differs from Mesa's (GLU's NURBS tessellation), whose figures are then measured and
//!   written in the program's header.
//! * Text (`*.txt`) must match exactly, line by line.
//! * The softgl side must exit 0 within 60 s; a crash, a timeout or a non-zero exit fails the program.
//! * Prebuilt binaries: the OSMesa build is run a second time, unchanged, with `LD_LIBRARY_PATH` pointing at
//!   `target/<profile>/lib` (softgl's libOSMesa.so.8, libGLU.so.1, ...: build/compat.rs), and must write files
//!   byte-identical to the softgl build's.
//!
//! Environment:
//! * `SOFTGL_CTEST=substring` runs only the programs whose name contains it.
//! * `SOFTGL_CTEST_SELF=1` builds both sides against OSMesa, to validate the runner and the programs (every program
//!   must then pass, which also shows that each is deterministic).
//! * `CC` overrides the C compiler (default `cc`).
//! * `SOFTGL_CTEST_STATS=1` prints every image's figures (max, over-1 share, only-one, PSNR), passing or not.
//!
//! A failing image writes `target/c_tests/failures/NAME_IMAGE.png`: OSMesa | difference (amplified) | softgl.
//! Every run writes its section of the HTML report `target/report/index.html` (tests/suite/mod.rs): each
//! program with its status, its figures and the three panels of each of its images, so the state of conformance
//! is seen at a glance.

#[path = "suite/mod.rs"]
mod suite;

use softgl::image::Image;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

const TIMEOUT: Duration = Duration::from_secs(60);
const WORKERS: usize = 2;
const INSTALL_HINT: &str = "OSMesa not found: run `sudo apt-get install libosmesa6-dev libglu1-mesa-dev` \
                            (README's test command does it for you)";

/// The two builds of each program.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Side {
    Softgl,
    Osmesa,
    /// The OSMesa build run unchanged on softgl: `LD_LIBRARY_PATH` at `target/<profile>/lib`, where the build
    /// puts softgl's libOSMesa.so.8 and libGLU.so.1 (build/compat.rs).
    Prebuilt,
}

impl Side {
    fn dir_name(self) -> &'static str {
        match self {
            Side::Softgl => "softgl",
            Side::Osmesa => "osmesa",
            Side::Prebuilt => "prebuilt",
        }
    }
}

/// Where things are, found once.
struct Env {
    cc: String,
    crate_dir: PathBuf,
    /// target/<profile>: the C binaries and outputs go under its c_tests/.
    profile_dir: PathBuf,
    /// The directory holding libsoftgl.so (target/<profile>/deps, see find_env).
    lib_dir: PathBuf,
    /// target/, which holds c_tests/failures.
    target_dir: PathBuf,
    self_mode: bool,
}

/// Tolerance declared in a program's source.
#[derive(Clone, Copy, Debug)]
struct Tolerance {
    max_diff: u32,
    coverage: u64,
    /// The least PSNR (dB) required, if declared.
    psnr: Option<f64>,
}

/// What comparing one program's outputs found.
#[derive(Default)]
struct Outcome {
    /// The tolerance the program declares.
    tolerance: Option<Tolerance>,
    /// Build or run problems (compile error, crash, timeout, non-zero exit, missing files).
    problems: Vec<String>,
    /// Per-image results: (image name, stats, pass).
    images: Vec<(String, ImageStats, bool)>,
    /// Text files that matched / differed (with the printed diff).
    text_ok: usize,
    text_diffs: Vec<(String, String)>,
}

impl Outcome {
    fn passed(&self) -> bool {
        self.problems.is_empty() && self.text_diffs.is_empty() && self.images.iter().all(|(_, _, ok)| *ok)
    }
}

#[derive(Clone, Copy, Default, Debug)]
struct ImageStats {
    pixels: u64,
    max_diff: u32,
    over1: u64,
    only_one: u64,
    /// PSNR of softgl's image against OSMesa's (RGB, dB; infinite when identical).
    psnr: f64,
}

#[test]
fn c_programs_match_osmesa() {
    let env = find_env();
    let programs = list_programs(&env.crate_dir.join("c_tests"));
    assert!(!programs.is_empty(), "no c_tests/*.c programs found in {}", env.crate_dir.display());

    let filter = std::env::var("SOFTGL_CTEST").unwrap_or_default();
    let programs: Vec<PathBuf> =
        programs.into_iter().filter(|p| filter.is_empty() || stem(p).contains(&filter)).collect();
    assert!(!programs.is_empty(), "SOFTGL_CTEST={filter:?} matches no program in c_tests/");

    if env.self_mode {
        println!("SOFTGL_CTEST_SELF=1: both sides are built against OSMesa");
    }
    remove_old_failure_images(&env, &programs, filter.is_empty());
    let results: Mutex<BTreeMap<String, Outcome>> = Mutex::new(BTreeMap::new());
    let next = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..WORKERS.min(programs.len()) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(src) = programs.get(i) else { break };
                    let outcome = run_program(&env, src);
                    let line = summary_line(&stem(src), &outcome);
                    println!("{line}");
                    results.lock().unwrap().insert(stem(src), outcome);
                }
            });
        }
    });

    let results = results.into_inner().unwrap();
    let mut failed = Vec::new();
    let mut report = String::new();
    for (name, outcome) in &results {
        if outcome.passed() {
            continue;
        }
        failed.push(name.clone());
        let _ = writeln!(report, "---- {name} ----");
        for p in &outcome.problems {
            let _ = writeln!(report, "{p}");
        }
        for (file, diff) in &outcome.text_diffs {
            let _ = writeln!(report, "text {file} differs (- osmesa, + softgl):\n{diff}");
        }
        for (image, st, ok) in &outcome.images {
            if !ok {
                let _ = writeln!(
                    report,
                    "image {image}: max={} over1={:.2}% only-one={} psnr={:.2} (see {})",
                    st.max_diff,
                    percent(st.over1, st.pixels),
                    st.only_one,
                    st.psnr,
                    failure_png(&env, name, image).display()
                );
            }
        }
    }
    if std::env::var_os("SOFTGL_CTEST_STATS").is_some() {
        for (name, outcome) in results.iter() {
            for (image, st, _) in &outcome.images {
                println!(
                    "stats {name}/{image}: max={} over1={:.3}% only-one={} psnr={:.2}",
                    st.max_diff,
                    percent(st.over1, st.pixels),
                    st.only_one,
                    st.psnr
                );
            }
        }
    }
    let report_path = write_report(&env, &results, &filter);
    println!("\n{} programs, {} passed, {} failed", results.len(), results.len() - failed.len(), failed.len());
    println!("report: {}", report_path.display());
    if !failed.is_empty() {
        println!("\n{report}");
    }
    assert!(failed.is_empty(), "c_tests failing: {}", failed.join(", "));
}

// ---------------------------------------------------------------------------------------------------------------
// Environment

fn find_env() -> Env {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let self_mode = std::env::var("SOFTGL_CTEST_SELF").map(|v| v == "1").unwrap_or(false);

    // target/<profile>/deps/c_compare-HASH -> target/<profile>
    let exe = std::env::current_exe().expect("current_exe");
    let deps_dir = exe.parent().expect("test executable has no parent directory").to_path_buf();
    let profile_dir = deps_dir.parent().expect("test executable is not in target/<profile>/deps").to_path_buf();
    let target_dir = profile_dir.parent().unwrap_or(&profile_dir).to_path_buf();

    match Command::new(&cc).arg("--version").stdout(Stdio::null()).stderr(Stdio::null()).status() {
        Ok(s) if s.success() => {}
        _ => panic!("C compiler `{cc}` not found: install one (e.g. `sudo apt-get install gcc`) or set CC"),
    }
    check_osmesa(&cc, &profile_dir);

    // `cargo test` builds the cdylib for the integration test into target/<profile>/deps/ and does not copy it up to
    // target/<profile>/ (only `cargo build` does that, so a copy there may be stale). Use the one in deps/.
    let lib_dir = [deps_dir.clone(), profile_dir.clone()]
        .into_iter()
        .find(|d| d.join("libsoftgl.so").exists())
        .unwrap_or_else(|| deps_dir.clone());
    if !self_mode {
        assert!(
            lib_dir.join("libsoftgl.so").exists(),
            "libsoftgl.so not found in {} or {}: Cargo.toml must keep crate-type = [\"cdylib\", \"rlib\"]",
            deps_dir.display(),
            profile_dir.display()
        );
    }
    Env { cc, crate_dir, profile_dir, lib_dir, target_dir, self_mode }
}

/// Fails with the install hint unless the OSMesa and GLU headers and libraries are usable.
fn check_osmesa(cc: &str, profile_dir: &Path) {
    let header = Path::new("/usr/include/GL/osmesa.h");
    assert!(header.exists(), "{INSTALL_HINT}\n({} is missing)", header.display());
    let dir = profile_dir.join("c_tests").join("probe");
    fs::create_dir_all(&dir).expect("create probe dir");
    let src = dir.join("osmesa_probe.c");
    fs::write(
        &src,
        "#include <GL/osmesa.h>\n#include <GL/glu.h>\n\
         int main(void) { return OSMesaGetCurrentContext() != 0 || gluErrorString(0) == 0; }\n",
    )
    .expect("write probe");
    let out = Command::new(cc)
        .arg(&src)
        .arg("-o")
        .arg(dir.join("osmesa_probe"))
        .args(["-lOSMesa", "-lGLU", "-lm"])
        .output()
        .expect("run cc");
    assert!(out.status.success(), "{INSTALL_HINT}\n(link test failed: {})", String::from_utf8_lossy(&out.stderr));
}

fn list_programs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

/// Reads `softgl-test: max-diff=N coverage=M` from the source.
fn tolerance(src: &Path) -> Tolerance {
    let text = fs::read_to_string(src).unwrap_or_default();
    let mut t = Tolerance { max_diff: 1, coverage: 0, psnr: None };
    if let Some(line) = text.lines().find(|l| l.contains("softgl-test:")) {
        let rest = &line[line.find("softgl-test:").unwrap() + "softgl-test:".len()..];
        for word in rest.split_whitespace() {
            if let Some(v) = word.strip_prefix("max-diff=") {
                t.max_diff = v.parse().unwrap_or_else(|_| panic!("{}: bad max-diff {v:?}", src.display()));
            } else if let Some(v) = word.strip_prefix("psnr=") {
                t.psnr = Some(v.parse().unwrap_or_else(|_| panic!("{}: bad psnr {v:?}", src.display())));
            } else if let Some(v) = word.strip_prefix("coverage=") {
                t.coverage = v.parse().unwrap_or_else(|_| panic!("{}: bad coverage {v:?}", src.display()));
            }
        }
    }
    t
}

// ---------------------------------------------------------------------------------------------------------------
// Build and run

fn compile(env: &Env, src: &Path, side: Side) -> Result<PathBuf, String> {
    let name = stem(src);
    let bin_dir = env.profile_dir.join("c_tests").join(side.dir_name());
    fs::create_dir_all(&bin_dir).map_err(|e| format!("create {}: {e}", bin_dir.display()))?;
    let bin = bin_dir.join(&name);
    let _ = fs::remove_file(&bin);
    let c_tests = env.crate_dir.join("c_tests");
    let mut cmd = Command::new(&env.cc);
    cmd.args(["-O1", "-std=c99", "-pthread"]);
    if side == Side::Softgl && !env.self_mode {
        let lib_dir = &env.lib_dir;
        cmd.arg(format!("-I{}", env.crate_dir.join("include").display()))
            .arg(format!("-I{}", c_tests.display()))
            .arg(src)
            .arg("-o")
            .arg(&bin)
            .arg(format!("-L{}", lib_dir.display()))
            .arg("-lsoftgl")
            .arg(format!("-Wl,-rpath,{}", lib_dir.display()))
            .arg("-lm");
    } else {
        cmd.arg(format!("-I{}", c_tests.display())).arg(src).arg("-o").arg(&bin).args(["-lOSMesa", "-lGLU", "-lm"]);
    }
    let out = cmd.output().map_err(|e| format!("cannot run {}: {e}", env.cc))?;
    if !out.status.success() {
        let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        let lines: Vec<&str> = text.lines().collect();
        let shown = lines.len().min(40);
        let more =
            if lines.len() > shown { format!("\n... ({} more lines)", lines.len() - shown) } else { String::new() };
        return Err(format!("{} build failed:\n{}{more}", side.dir_name(), lines[..shown].join("\n")));
    }
    Ok(bin)
}

/// Runs `bin OUT_DIR` with a fresh OUT_DIR, killing it after TIMEOUT. Returns the output directory.
fn run(env: &Env, bin: &Path, name: &str, side: Side) -> Result<PathBuf, String> {
    let base = env.profile_dir.join("c_tests").join("out").join(side.dir_name());
    let out_dir = base.join(name);
    let _ = fs::remove_dir_all(&out_dir);
    fs::create_dir_all(&out_dir).map_err(|e| format!("create {}: {e}", out_dir.display()))?;
    let log_dir = base.join("logs");
    fs::create_dir_all(&log_dir).map_err(|e| format!("create {}: {e}", log_dir.display()))?;
    let stdout_path = log_dir.join(format!("{name}.stdout"));
    let stderr_path = log_dir.join(format!("{name}.stderr"));
    let stdout = fs::File::create(&stdout_path).map_err(|e| e.to_string())?;
    let stderr = fs::File::create(&stderr_path).map_err(|e| e.to_string())?;

    // Without cargo's LD_LIBRARY_PATH, so that the rpath picks the library this test run built (or, for the
    // prebuilt run, softgl's compatibility names in place of Mesa's).
    let mut cmd = Command::new(bin);
    match side {
        Side::Prebuilt => cmd.env("LD_LIBRARY_PATH", env.profile_dir.join("lib")),
        _ => cmd.env_remove("LD_LIBRARY_PATH"),
    };
    let mut child = cmd
        .arg(&out_dir)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .map_err(|e| format!("{} run failed to start: {e}", side.dir_name()))?;
    let status = suite::wait(&mut child, TIMEOUT, side.dir_name())?;
    if !status.success() {
        let err = fs::read_to_string(&stderr_path).unwrap_or_default();
        let tail: Vec<&str> = err.lines().rev().take(20).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        return Err(format!("{} run failed ({}):\n{}", side.dir_name(), describe_status(&status), tail.join("\n")));
    }
    Ok(out_dir)
}

fn describe_status(status: &std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(sig) = status.signal() {
            return format!("killed by signal {sig}");
        }
    }
    match status.code() {
        Some(c) => format!("exit status {c}"),
        None => "unknown exit status".to_string(),
    }
}

fn run_program(env: &Env, src: &Path) -> Outcome {
    let name = stem(src);
    let tol = tolerance(src);
    let mut outcome = Outcome { tolerance: Some(tol), ..Outcome::default() };

    let osmesa_bin = compile(env, src, Side::Osmesa);
    let softgl_bin = compile(env, src, Side::Softgl);
    let (osmesa_bin, softgl_bin) = match (osmesa_bin, softgl_bin) {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => {
            outcome.problems.extend(a.err());
            outcome.problems.extend(b.err());
            return outcome;
        }
    };
    let osmesa_out = run(env, &osmesa_bin, &name, Side::Osmesa);
    let softgl_out = run(env, &softgl_bin, &name, Side::Softgl);
    let (osmesa_out, softgl_out) = match (osmesa_out, softgl_out) {
        (Ok(a), Ok(b)) => (a, b),
        (a, b) => {
            outcome.problems.extend(a.err());
            outcome.problems.extend(b.err());
            return outcome;
        }
    };
    compare_dirs(env, &name, tol, &osmesa_out, &softgl_out, &mut outcome);
    if !env.self_mode {
        // The binary built against Mesa, run on softgl, must write exactly what the softgl build wrote.
        match run(env, &osmesa_bin, &name, Side::Prebuilt) {
            Ok(prebuilt_out) => outcome.problems.extend(suite::identical_files(
                &softgl_out,
                &prebuilt_out,
                "the OSMesa build run on softgl's libOSMesa.so.8",
            )),
            Err(e) => outcome.problems.push(e),
        }
    }
    outcome
}

// ---------------------------------------------------------------------------------------------------------------
// Comparison

fn compare_dirs(env: &Env, name: &str, tol: Tolerance, osmesa: &Path, softgl: &Path, outcome: &mut Outcome) {
    let a = suite::file_names(osmesa);
    let b = suite::file_names(softgl);
    if a.is_empty() {
        outcome.problems.push("the OSMesa run wrote no output file".to_string());
    }
    for f in a.difference(&b) {
        outcome.problems.push(format!("{f}: written by OSMesa, missing from softgl"));
    }
    for f in b.difference(&a) {
        outcome.problems.push(format!("{f}: written by softgl, not by OSMesa"));
    }
    for f in a.intersection(&b) {
        let (pa, pb) = (osmesa.join(f), softgl.join(f));
        if f.ends_with(".pam") {
            let image = f.trim_end_matches(".pam");
            match (Image::read_pam(&pa), Image::read_pam(&pb)) {
                (Ok(ia), Ok(ib)) => {
                    let Some(d) = ia.diff(&ib) else {
                        outcome.problems.push(format!(
                            "{f}: size {}x{} (OSMesa) vs {}x{} (softgl)",
                            ia.width, ia.height, ib.width, ib.height
                        ));
                        continue;
                    };
                    let pixels = (ia.width * ia.height) as u64;
                    let st = ImageStats {
                        pixels,
                        max_diff: d.max as u32,
                        over1: (d.over1 * pixels as f64).round() as u64,
                        only_one: d.only_one as u64,
                        psnr: psnr(&ia, &ib),
                    };
                    let ok = st.max_diff <= tol.max_diff
                        && st.only_one <= tol.coverage
                        && tol.psnr.is_none_or(|p| st.psnr >= p);
                    // Every image's three panels go into the report; a failing one's also into failures/.
                    let panels = ia.three_panel(&ib);
                    let mut paths = vec![report_png(env, name, image)];
                    if !ok {
                        paths.push(failure_png(env, name, image));
                    }
                    for path in paths {
                        let written = fs::create_dir_all(path.parent().unwrap())
                            .map_err(|e| e.to_string())
                            .and_then(|_| panels.write_png(&path));
                        if let Err(e) = written {
                            outcome.problems.push(format!("{f}: cannot write {}: {e}", path.display()));
                        }
                    }
                    outcome.images.push((image.to_string(), st, ok));
                }
                (ra, rb) => {
                    if let Err(e) = ra {
                        outcome.problems.push(format!("{f} (OSMesa): {e}"));
                    }
                    if let Err(e) = rb {
                        outcome.problems.push(format!("{f} (softgl): {e}"));
                    }
                }
            }
        } else {
            let ta = fs::read(&pa).unwrap_or_default();
            let tb = fs::read(&pb).unwrap_or_default();
            if ta == tb {
                outcome.text_ok += 1;
            } else {
                let diff = line_diff(&String::from_utf8_lossy(&ta), &String::from_utf8_lossy(&tb));
                outcome.text_diffs.push((f.clone(), diff));
            }
        }
    }
}

/// Deletes the failure and report images of the programs about to run (all of them when no filter is set), so that the folder
/// only ever shows the failures of the latest run.
fn remove_old_failure_images(env: &Env, programs: &[PathBuf], all: bool) {
    let names: Vec<String> = programs.iter().map(|p| format!("{}_", stem(p))).collect();
    for dir in [env.target_dir.join("c_tests").join("failures"), suite::dir(&env.target_dir).join("c_tests")] {
        let Ok(entries) = fs::read_dir(dir) else {
            continue;
        };
        for e in entries.filter_map(|e| e.ok()) {
            let file = e.file_name().to_string_lossy().into_owned();
            if file.ends_with(".png") && (all || names.iter().any(|n| file.starts_with(n.as_str()))) {
                let _ = fs::remove_file(e.path());
            }
        }
    }
}

fn report_png(env: &Env, name: &str, image: &str) -> PathBuf {
    suite::dir(&env.target_dir).join("c_tests").join(format!("{name}_{image}.png"))
}

fn failure_png(env: &Env, name: &str, image: &str) -> PathBuf {
    env.target_dir.join("c_tests").join("failures").join(format!("{name}_{image}.png"))
}

/// A line-by-line diff (longest common subsequence), with line numbers, cut after 60 lines.
fn line_diff(a: &str, b: &str) -> String {
    let la: Vec<&str> = a.lines().collect();
    let lb: Vec<&str> = b.lines().collect();
    let (n, m) = (la.len(), lb.len());
    let mut out = String::new();
    let mut shown = 0;
    let mut push = |out: &mut String, s: String| {
        if shown < 60 {
            out.push_str(&s);
            out.push('\n');
        } else if shown == 60 {
            out.push_str("  ...\n");
        }
        shown += 1;
    };
    if n * m > 4_000_000 {
        // Too large for the table: compare position by position.
        for i in 0..n.max(m) {
            let (x, y) = (la.get(i), lb.get(i));
            if x != y {
                if let Some(x) = x {
                    push(&mut out, format!("-{:5}: {x}", i + 1));
                }
                if let Some(y) = y {
                    push(&mut out, format!("+{:5}: {y}", i + 1));
                }
            }
        }
        return out;
    }
    let mut lcs = vec![vec![0u32; m + 1]; n + 1];
    for i in (0..n).rev() {
        for j in (0..m).rev() {
            lcs[i][j] = if la[i] == lb[j] { lcs[i + 1][j + 1] + 1 } else { lcs[i + 1][j].max(lcs[i][j + 1]) };
        }
    }
    let (mut i, mut j) = (0, 0);
    while i < n || j < m {
        if i < n && j < m && la[i] == lb[j] {
            i += 1;
            j += 1;
        } else if i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1]) {
            push(&mut out, format!("-{:5}: {}", i + 1, la[i]));
            i += 1;
        } else {
            push(&mut out, format!("+{:5}: {}", j + 1, lb[j]));
            j += 1;
        }
    }
    out
}

/// The PSNR of `b` against `a` over the RGB channels (dB; infinite when equal).
fn psnr(a: &Image, b: &Image) -> f64 {
    let (mut sum, mut n) = (0.0f64, 0u64);
    for y in 0..a.height {
        for x in 0..a.width {
            let (p, q) = (a.pixel(x, y), b.pixel(x, y));
            for c in 0..3 {
                let d = p[c] as f64 - q[c] as f64;
                sum += d * d;
                n += 1;
            }
        }
    }
    if sum == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 * n as f64 / sum).log10() }
}

fn percent(n: u64, total: u64) -> f64 {
    if total == 0 { 0.0 } else { 100.0 * n as f64 / total as f64 }
}

fn summary_line(name: &str, o: &Outcome) -> String {
    let verdict = if o.passed() { "PASS" } else { "FAIL" };
    let mut parts = Vec::new();
    if !o.images.is_empty() {
        let mut total = ImageStats { psnr: f64::INFINITY, ..ImageStats::default() };
        for (_, st, _) in &o.images {
            total.psnr = total.psnr.min(st.psnr);
            total.pixels += st.pixels;
            total.max_diff = total.max_diff.max(st.max_diff);
            total.over1 += st.over1;
            total.only_one += st.only_one;
        }
        parts.push(format!(
            "max={:<3} over1={:.2}%  only-one={}",
            total.max_diff,
            percent(total.over1, total.pixels),
            total.only_one
        ));
        if total.psnr.is_finite() {
            parts.push(format!("psnr={:.1}", total.psnr));
        }
    }
    if o.text_ok + o.text_diffs.len() > 0 {
        parts.push(if o.text_diffs.is_empty() { "text ok".to_string() } else { "text DIFFERS".to_string() });
    }
    if !o.problems.is_empty() {
        parts.push(o.problems[0].lines().next().unwrap_or("").to_string());
    }
    format!("{name:<22} {:<48} {verdict}", parts.join("  "))
}

/// This run's section of the HTML report (tests/suite/mod.rs).
fn write_report(env: &Env, results: &BTreeMap<String, Outcome>, filter: &str) -> PathBuf {
    let programs: Vec<suite::Program> = results
        .iter()
        .map(|(name, o)| {
            let mut notes = Vec::new();
            if let Some(t) = o.tolerance {
                let psnr = t.psnr.map(|p| format!(", psnr ≥ {p} dB")).unwrap_or_default();
                notes.push(format!("declared tolerance: max-diff {}, coverage {}{psnr}", t.max_diff, t.coverage));
            }
            if o.text_ok + o.text_diffs.len() > 0 {
                notes.push(format!("text files: {} identical, {} differ", o.text_ok, o.text_diffs.len()));
            }
            suite::Program {
                name: name.clone(),
                passed: o.passed(),
                notes,
                problems: o.problems.clone(),
                text_diffs: o.text_diffs.clone(),
                images: o
                    .images
                    .iter()
                    .map(|(image, st, ok)| suite::ImageRow {
                        name: image.clone(),
                        ok: *ok,
                        max: st.max_diff,
                        over1_percent: percent(st.over1, st.pixels),
                        only_one: st.only_one,
                        psnr: st.psnr,
                        png: format!("{name}_{image}.png"),
                    })
                    .collect(),
            }
        })
        .collect();
    suite::write_section(
        &env.target_dir,
        "c_tests",
        &if filter.is_empty() {
            "C programs against Mesa 22.3.6's OSMesa (c_tests/)".to_string()
        } else {
            format!("C programs against Mesa 22.3.6's OSMesa (c_tests/, only those matching SOFTGL_CTEST={filter})")
        },
        "Each program is built against softgl and against the system's OSMesa and GLU; the OSMesa build also runs \
         on softgl's libOSMesa.so.8 and must write what the softgl build wrote. Reference: OSMesa (llvmpipe).",
        &programs,
    )
}

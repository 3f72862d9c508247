//! What the comparison suites share (tests/c_compare.rs, glut_compare.rs, pyopengl.rs): running a program with a
//! time limit, and the HTML report of the comparison suites: `target/report/index.html`, one page listing every comparison program
//! (the C programs against OSMesa, the GLUT programs against freeglut, the PyOpenGL scripts against Mesa) with its
//! status, its figures and the three panels (reference | difference | softgl) of each image, which sit beside it
//! in `target/report/SUITE/`. Each suite writes its section (`target/report/SUITE.section.html`) when it runs and
//! then rebuilds the page from every section present, so the page shows the latest run of each suite.
//! Test files that use it say `#[path = "suite/mod.rs"] mod suite;`.

#![allow(dead_code)]

use softgl::image::{Diff, Image};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, ExitStatus};
use std::time::{Duration, Instant};

/// Waits for `child`, killing it after `limit`; `who` names it in the errors.
pub fn wait(child: &mut Child, limit: Duration, who: &str) -> Result<ExitStatus, String> {
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Ok(status),
            Ok(None) if start.elapsed() > limit => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("{who} run timed out after {} s", limit.as_secs()));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(format!("{who} run: wait failed: {e}")),
        }
    }
}

/// The file names in `dir` (none when it cannot be read).
pub fn file_names(dir: &Path) -> std::collections::BTreeSet<String> {
    fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).collect())
        .unwrap_or_default()
}

/// What differs between the files a prebuilt binary's run wrote (`prebuilt`) and the softgl build's (`softgl`),
/// which must be the same names with the same bytes: one line per difference, `what` naming the prebuilt run.
pub fn identical_files(softgl: &Path, prebuilt: &Path, what: &str) -> Vec<String> {
    let (a, b) = (file_names(softgl), file_names(prebuilt));
    let mut problems = Vec::new();
    if a != b {
        problems.push(format!("{what} wrote {b:?}, the softgl build {a:?}"));
    }
    for f in a.intersection(&b) {
        if fs::read(softgl.join(f)).ok() != fs::read(prebuilt.join(f)).ok() {
            problems.push(format!("{f}: {what} differs from the softgl build"));
        }
    }
    problems
}

/// One compared image.
pub struct ImageRow {
    pub name: String,
    pub ok: bool,
    /// Largest channel difference over pixels covered on both sides.
    pub max: u32,
    /// Share of pixels more than 1 LSB apart, in percent.
    pub over1_percent: f64,
    /// Pixels covered on one side only.
    pub only_one: u64,
    /// PSNR in dB (infinite when identical).
    pub psnr: f64,
    /// The three panels' file, relative to the suite's image directory.
    pub png: String,
}

impl ImageRow {
    /// The row of an image compared strictly (every channel within 1 LSB, the same coverage), with its three
    /// panels (`reference` | difference | `softgl`) written to `dir/png`.
    pub fn strict(name: &str, reference: &Image, softgl: &Image, d: &Diff, dir: &Path, png: String) -> ImageRow {
        let _ = reference.three_panel(softgl).write_png(&dir.join(&png));
        ImageRow {
            name: name.to_string(),
            ok: d.max <= 1 && d.only_one == 0,
            max: d.max as u32,
            over1_percent: 100.0 * d.over1,
            only_one: d.only_one as u64,
            psnr: d.psnr,
            png,
        }
    }
}

/// One comparison program.
#[derive(Default)]
pub struct Program {
    pub name: String,
    pub passed: bool,
    /// Declared tolerances, masks, what the program is compared with.
    pub notes: Vec<String>,
    pub problems: Vec<String>,
    /// Text files that differ: (file, diff).
    pub text_diffs: Vec<(String, String)>,
    pub images: Vec<ImageRow>,
}

/// `target/report`, from `target/<profile>`.
pub fn dir(target_dir: &Path) -> PathBuf {
    target_dir.join("report")
}

/// The directory of `suite`'s images (created; emptied when `fresh`).
pub fn image_dir(target_dir: &Path, suite: &str, fresh: bool) -> PathBuf {
    let d = dir(target_dir).join(suite);
    if fresh {
        let _ = fs::remove_dir_all(&d);
    }
    let _ = fs::create_dir_all(&d);
    d
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Writes `suite`'s section (`heading`, an `intro` paragraph of HTML, and a block per program, failing ones first)
/// and rebuilds `target/report/index.html`; returns the page's path.
pub fn write_section(target_dir: &Path, suite: &str, heading: &str, intro: &str, programs: &[Program]) -> PathBuf {
    let failed = programs.iter().filter(|p| !p.passed).count();
    let identical = programs.iter().filter(|p| p.passed && p.images.iter().all(|i| i.max == 0)).count();
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<section id=\"{suite}\"><h2>{heading}</h2>\n<p>{} programs: {} passed ({identical} with every image \
         bit-identical), {failed} failed. {intro}</p>\n<nav>",
        programs.len(),
        programs.len() - failed
    );
    let mut order: Vec<&Program> = programs.iter().collect();
    order.sort_by_key(|p| (p.passed, p.name.as_str()));
    for p in &order {
        let v = if p.passed { "PASS" } else { "FAIL" };
        let _ = write!(h, "<a class=\"{v}\" href=\"#{suite}-{}\">{}</a> ", escape(&p.name), escape(&p.name));
    }
    h.push_str("</nav>\n");
    for p in &order {
        let v = if p.passed { "PASS" } else { "FAIL" };
        let _ = writeln!(h, "<h3 id=\"{suite}-{0}\"><span class=\"{v}\">{v}</span> {0}</h3>", escape(&p.name));
        if !p.notes.is_empty() {
            let _ = writeln!(h, "<p>{}</p>", escape(&p.notes.join("; ")));
        }
        for problem in &p.problems {
            let _ = writeln!(h, "<pre class=\"FAIL\">{}</pre>", escape(problem));
        }
        for (file, diff) in &p.text_diffs {
            let _ = writeln!(h, "<p>{} differs (- reference, + softgl):</p><pre>{}</pre>", escape(file), escape(diff));
        }
        if p.images.is_empty() {
            continue;
        }
        h.push_str(
            "<table><tr><th>image</th><th>max</th><th>&gt;1 LSB</th><th>only one</th><th>PSNR</th>\
             <th>reference | difference | softgl</th></tr>\n",
        );
        for i in &p.images {
            let psnr = if i.psnr.is_finite() { format!("{:.1} dB", i.psnr) } else { "identical".to_string() };
            let _ = writeln!(
                h,
                "<tr><td class=\"{}\">{}</td><td>{}</td><td>{:.3}%</td><td>{}</td><td>{psnr}</td>\
                 <td><img loading=\"lazy\" src=\"{suite}/{}\" alt=\"{}\"></td></tr>",
                if i.ok { "PASS" } else { "FAIL" },
                escape(&i.name),
                i.max,
                i.over1_percent,
                i.only_one,
                escape(&i.png),
                escape(&i.name)
            );
        }
        h.push_str("</table>\n");
    }
    h.push_str("</section>\n");
    let d = dir(target_dir);
    let _ = fs::create_dir_all(&d);
    let _ = fs::write(d.join(format!("{suite}.section.html")), h);
    rebuild(&d)
}

/// The page from every section present, in a fixed order (then any other, by name).
fn rebuild(d: &Path) -> PathBuf {
    let mut sections: Vec<PathBuf> =
        fs::read_dir(d).map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect()).unwrap_or_default();
    sections.retain(|p| p.to_string_lossy().ends_with(".section.html"));
    let rank = |p: &PathBuf| {
        let n = p.file_name().unwrap().to_string_lossy().into_owned();
        (["c_tests.", "glut_tests.", "pyopengl."].iter().position(|s| n.starts_with(s)).unwrap_or(9), n)
    };
    sections.sort_by_key(rank);
    let mut page = String::from(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>softgl: the comparison suites</title>\n<style>\
         body{font-family:sans-serif;margin:1em 2em} table{border-collapse:collapse} td,th{border-bottom:1px solid \
         #ccc;padding:2px 8px;text-align:left;vertical-align:top} .PASS{color:#070} .FAIL{color:#b00;font-weight:\
         bold} pre{background:#f4f4f4;padding:4px;white-space:pre-wrap} img{image-rendering:pixelated;max-width:100%} \
         nav{line-height:1.6}</style></head><body>\n<h1>softgl: the comparison suites</h1>\n<p>Written by the test \
         command (<code>bash scripts/test.sh</code>); each section is the latest run of its suite. Figures: the \
         largest channel difference over pixels covered on both sides, the share of pixels more than 1 LSB apart, \
         pixels covered on one side only, PSNR.</p>\n",
    );
    for s in &sections {
        page.push_str(&fs::read_to_string(s).unwrap_or_default());
    }
    page.push_str("</body></html>\n");
    let path = d.join("index.html");
    let _ = fs::write(&path, page);
    path
}

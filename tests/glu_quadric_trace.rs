//! softgl's quadrics against Mesa's GLU 9.0.2, call by call: `tests/glu_trace/quadric_trace.c`, linked against the
//! system's libGLU with its own glBegin/glEnd/glVertex3f/glNormal3f/glTexCoord2f, prints every GL call GLU makes
//! (floats as bits) for a list of cases, and each case's calls from `softgl::glu::quadric` must be the same calls
//! with the same bits, in the same order, and the same GLU error.
//!
//! The cases: the four shapes in every draw style, normal mode, orientation and texture setting, over sizes that
//! cover cones, inner radius 0 and equal radii, negative and over-360° sweeps, one stack, clamped slices and
//! stacks, and the invalid arguments. Where Mesa's GLU reads tables it never filled (GLU_FLAT normals under
//! GLU_POINT or GLU_SILHOUETTE for spheres and cylinders; a sphere's south-pole normal when stacks > slices,
//! without texture coordinates) its normals are stack garbage: there the normals are left out of the comparison
//! and everything else is compared.

use softgl::glu::enums::*;
use softgl::glu::quadric::{DrawStyle, GlCall, Normals, Orientation, Quadric};
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// One case: the shape's name, its numeric arguments, and the quadric state.
struct Case {
    shape: &'static str,
    args: Vec<f64>,
    q: Quadric,
}

impl Case {
    fn line(&self) -> String {
        let style = match self.q.draw_style {
            DrawStyle::Fill => GLU_FILL,
            DrawStyle::Line => GLU_LINE,
            DrawStyle::Silhouette => GLU_SILHOUETTE,
            DrawStyle::Point => GLU_POINT,
        };
        let normals = match self.q.normals {
            Normals::None => GLU_NONE,
            Normals::Flat => GLU_FLAT,
            Normals::Smooth => GLU_SMOOTH,
        };
        let orientation = if self.q.orientation == Orientation::Inside { GLU_INSIDE } else { GLU_OUTSIDE };
        let args: Vec<String> = self.args.iter().map(|a| format!("{a:e}")).collect();
        format!("{} {style} {normals} {orientation} {} {}", self.shape, self.q.texture as u8, args.join(" "))
    }

    /// softgl's calls, in the trace's text form.
    fn softgl(&self) -> Vec<String> {
        let mut calls = Vec::new();
        let a = &self.args;
        let r = match self.shape {
            "sphere" => self.q.sphere(&mut calls, a[0], a[1] as i32, a[2] as i32),
            "cylinder" => self.q.cylinder(&mut calls, a[0], a[1], a[2], a[3] as i32, a[4] as i32),
            "disk" => self.q.disk(&mut calls, a[0], a[1], a[2] as i32, a[3] as i32),
            _ => self.q.partial_disk(&mut calls, a[0], a[1], a[2] as i32, a[3] as i32, a[4], a[5]),
        };
        let mut out: Vec<String> = calls.iter().map(text).collect();
        if let Err(e) = r {
            out.push(format!("ERR {}", e.code()));
        }
        out
    }

    /// Whether Mesa's GLU reads unfilled normal tables for this case (its normals are then garbage).
    fn garbage_normals(&self) -> bool {
        let round = matches!(self.shape, "sphere" | "cylinder");
        let flat_unfilled =
            self.q.normals == Normals::Flat && matches!(self.q.draw_style, DrawStyle::Point | DrawStyle::Silhouette);
        let pole = self.shape == "sphere"
            && self.q.normals == Normals::Smooth
            && self.q.draw_style == DrawStyle::Fill
            && !self.q.texture
            && (self.args[2] as i32).min(239) > (self.args[1] as i32).min(239);
        (round && flat_unfilled) || pole
    }
}

fn text(c: &GlCall) -> String {
    match c {
        GlCall::Begin(p) => format!("B {}", u32::from(*p)),
        GlCall::End => "E".to_string(),
        GlCall::Vertex(v) => format!("V {:08x} {:08x} {:08x}", v[0].to_bits(), v[1].to_bits(), v[2].to_bits()),
        GlCall::Normal(v) => format!("N {:08x} {:08x} {:08x}", v[0].to_bits(), v[1].to_bits(), v[2].to_bits()),
        GlCall::TexCoord(v) => format!("T {:08x} {:08x}", v[0].to_bits(), v[1].to_bits()),
    }
}

/// Every quadric state.
fn states() -> Vec<Quadric> {
    let mut v = Vec::new();
    for draw_style in [DrawStyle::Fill, DrawStyle::Line, DrawStyle::Silhouette, DrawStyle::Point] {
        for normals in [Normals::None, Normals::Flat, Normals::Smooth] {
            for orientation in [Orientation::Outside, Orientation::Inside] {
                for texture in [false, true] {
                    v.push(Quadric { draw_style, normals, orientation, texture });
                }
            }
        }
    }
    v
}

fn cases() -> Vec<Case> {
    let spheres: &[&[f64]] = &[
        &[1.0, 8.0, 6.0],
        &[0.75, 3.0, 2.0],
        &[2.5, 2.0, 1.0],
        &[1.0, 5.0, 9.0], // stacks > slices
        &[0.3, 17.0, 11.0],
        &[1.0, 300.0, 4.0], // slices clamped to 239
        &[1.0, 4.0, 300.0], // stacks clamped to 239
        &[0.0, 6.0, 3.0],   // radius 0
        &[1e-30, 7.0, 5.0], // tiny
        &[1.0, 1.0, 4.0],   // invalid: slices
        &[1.0, 4.0, 0.0],   // invalid: stacks
        &[-1.0, 4.0, 4.0],  // invalid: radius
        &[f64::NAN, 4.0, 2.0],
    ];
    let cylinders: &[&[f64]] = &[
        &[1.0, 1.0, 2.0, 8.0, 3.0],
        &[1.0, 0.0, 1.5, 12.0, 4.0], // a cone
        &[0.0, 0.7, 1.0, 5.0, 2.0],  // an inverted cone
        &[0.5, 1.25, 0.0, 6.0, 2.0], // a flat ring (height 0, radii differ)
        &[0.3, 0.9, 3.7, 2.0, 1.0],
        &[1.0, 1.0, 1.0, 400.0, 2.0], // slices clamped
        &[1.0, 0.5, 1.0, 7.0, 240.0],
        &[1.0, 1.0, 0.0, 4.0, 1.0],  // invalid: zero length
        &[1.0, 1.0, 1.0, 1.0, 1.0],  // invalid: slices
        &[1.0, 1.0, 1.0, 4.0, 0.0],  // invalid: stacks
        &[-1.0, 1.0, 1.0, 4.0, 1.0], // invalid: base
        &[1.0, -1.0, 1.0, 4.0, 1.0], // invalid: top
        &[1.0, 1.0, -1.0, 4.0, 1.0], // invalid: height
    ];
    let disks: &[&[f64]] = &[
        &[0.0, 1.0, 8.0, 3.0],
        &[0.5, 1.5, 10.0, 2.0],
        &[1.0, 1.0, 6.0, 2.0], // zero width
        &[0.0, 2.0, 3.0, 1.0],
        &[0.25, 1.0, 500.0, 1.0], // slices clamped
        &[0.0, 0.0, 4.0, 1.0],    // invalid: outer 0
        &[0.5, 0.25, 4.0, 1.0],   // invalid: inner > outer
        &[-0.5, 1.0, 4.0, 1.0],   // invalid: inner < 0
        &[0.0, 1.0, 4.0, 0.0],    // invalid: loops
    ];
    let partials: &[&[f64]] = &[
        &[0.0, 1.0, 8.0, 3.0, 0.0, 90.0],
        &[0.5, 1.0, 6.0, 2.0, 30.0, 135.0],
        &[0.5, 1.0, 6.0, 2.0, 30.0, -135.0], // negative sweep
        &[0.0, 1.0, 5.0, 2.0, 10.0, 400.0],  // sweep > 360: 360
        &[0.0, 1.0, 5.0, 2.0, 10.0, -400.0], // sweep < −360: 360 too
        &[0.2, 1.0, 7.0, 3.0, -45.0, 360.0],
        &[1.0, 1.0, 4.0, 2.0, 20.0, 200.0], // zero width
        &[0.0, 1.5, 9.0, 1.0, 270.0, 45.0],
        &[0.3, 0.9, 4.0, 2.0, 0.0, 0.0], // zero sweep
        &[0.0, 1.0, 4.0, 2.0, f64::NAN, f64::NAN],
        &[0.0, 1.0, 1.0, 2.0, 0.0, 90.0], // invalid: slices
    ];
    let mut v = Vec::new();
    for q in states() {
        for (shape, list) in [("sphere", spheres), ("cylinder", cylinders), ("disk", disks), ("partial", partials)] {
            for args in list {
                v.push(Case { shape, args: args.to_vec(), q });
            }
        }
    }
    // The largest grids, in one state each.
    let big = Quadric { texture: true, ..Quadric::default() };
    v.push(Case { shape: "sphere", args: vec![1.0, 239.0, 239.0], q: big });
    v.push(Case { shape: "cylinder", args: vec![1.0, 0.25, 2.0, 239.0, 239.0], q: big });
    v.push(Case {
        shape: "disk",
        args: vec![0.1, 1.0, 239.0, 239.0],
        q: Quadric { draw_style: DrawStyle::Line, ..big },
    });
    v
}

/// Compiles the tracer against the system's GLU; panics with the install hint when that fails.
fn build_tracer() -> PathBuf {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().expect("current_exe");
    let dir = exe.parent().and_then(|d| d.parent()).expect("target/<profile>").join("glu_trace");
    std::fs::create_dir_all(&dir).expect("create target/<profile>/glu_trace");
    let out = dir.join("quadric_trace");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let r = Command::new(&cc)
        .arg(crate_dir.join("tests/glu_trace/quadric_trace.c"))
        .args(["-O1", "-o"])
        .arg(&out)
        .args(["-lGLU", "-lm"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(
        r.status.success(),
        "building the GLU tracer failed (install libglu1-mesa-dev: scripts/test.sh does): {}",
        String::from_utf8_lossy(&r.stderr)
    );
    out
}

#[test]
fn quadrics_make_mesa_glus_calls() {
    let tracer = build_tracer();
    let cases = cases();
    let input: String = cases.iter().map(|c| c.line() + "\n").collect();
    let mut child = Command::new(&tracer)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", tracer.display()));
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let output = child.wait_with_output().expect("tracer output");
    writer.join().expect("writer thread").expect("write the cases");
    assert!(output.status.success(), "the tracer failed");
    let text = String::from_utf8(output.stdout).expect("utf-8 trace");

    // Split the trace into cases.
    let mut mesa: Vec<(String, Vec<String>)> = Vec::new();
    for line in text.lines() {
        if let Some(case) = line.strip_prefix("CASE ") {
            mesa.push((case.to_string(), Vec::new()));
        } else if line != "DONE" {
            mesa.last_mut().expect("a CASE line first").1.push(line.to_string());
        }
    }
    assert_eq!(mesa.len(), cases.len(), "the tracer answered every case");

    let (mut compared, mut calls, mut masked) = (0, 0, 0);
    let mut failures = Vec::new();
    for (case, (line, theirs)) in cases.iter().zip(&mesa) {
        assert_eq!(&case.line(), line);
        let mut ours = case.softgl();
        let mut theirs = theirs.clone();
        if case.garbage_normals() {
            ours.retain(|l| !l.starts_with('N'));
            theirs.retain(|l| !l.starts_with('N'));
            masked += 1;
        }
        compared += 1;
        calls += theirs.len();
        if ours != theirs {
            let at = ours.iter().zip(&theirs).position(|(a, b)| a != b).unwrap_or(ours.len().min(theirs.len()));
            failures.push(format!(
                "{line}: {} calls (softgl) vs {} (Mesa), first difference at call {at}: softgl {:?}, Mesa {:?}",
                ours.len(),
                theirs.len(),
                ours.get(at),
                theirs.get(at)
            ));
        }
    }
    println!("{compared} cases, {calls} GL calls compared ({masked} cases without their garbage normals)");
    assert!(
        failures.is_empty(),
        "{} of {compared} cases differ:\n{}",
        failures.len(),
        failures[..failures.len().min(20)].join("\n")
    );
}

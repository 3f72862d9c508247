//! softgl's GLUT shapes (`softgl::glut::shapes`) against freeglut 3.4 on Mesa's llvmpipe, pixel for pixel.
//!
//! `glut_tests/shapes_check/shapes_check.c` draws every shape, solid and wire, in seven modes (unlit; lit smooth;
//! lit flat; lit from a display list; lit and textured; unlit as polygon-mode lines; unlit while compiled with
//! GL_COMPILE_AND_EXECUTE; unlit with a colour array the program left enabled) with real freeglut under
//! Xvfb, and writes each back buffer and the GL state after each draw (the client arrays' enables, the current
//! normal and texture coordinate, the error). This test builds and runs it, then makes the same calls through
//! softgl's C entry points on an OSMesa context, the shapes through `softgl::glut::shapes::draw`, and compares
//! every image and state line. It needs a C compiler, freeglut's development files and xvfb-run (Debian:
//! `apt-get install gcc freeglut3-dev xvfb`); without them it fails saying so.

use softgl::enums::*;
use softgl::ffi::gl::*;
use softgl::ffi::osmesa::*;
use softgl::glut::shapes::{Shape, draw};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::ptr::null_mut;

const W: i32 = 128;
const H: i32 = 128;
const MODES: i32 = 8;
const SPONGE_OFFSET: [f64; 3] = [0.1, -0.05, 0.0];

/// The C program's table, in its order: name, the scale applied before drawing, the shapes drawn.
fn shapes() -> Vec<(&'static str, f32, Vec<Shape>)> {
    use Shape::*;
    let sponge = |levels, scale| SierpinskiSponge { levels, offset: SPONGE_OFFSET, scale };
    vec![
        ("sphere", 1.0, vec![Sphere { radius: 1.2, slices: 14, stacks: 9 }]),
        ("sphere_thin", 1.0, vec![Sphere { radius: 1.3, slices: 3, stacks: 2 }]),
        ("cube", 1.0, vec![Cube { size: 1.6 }]),
        ("cone", 1.0, vec![Cone { base: 1.0, height: 2.0, slices: 11, stacks: 4 }]),
        ("torus", 1.0, vec![Torus { inner: 0.4, outer: 1.1, sides: 9, rings: 15 }]),
        ("dodecahedron", 1.0, vec![Dodecahedron]),
        ("octahedron", 1.5, vec![Octahedron]),
        ("tetrahedron", 1.5, vec![Tetrahedron]),
        ("icosahedron", 1.5, vec![Icosahedron]),
        ("rhombic", 1.5, vec![RhombicDodecahedron]),
        ("sponge", 1.0, vec![sponge(3, 1.5)]),
        ("cylinder", 1.0, vec![Cylinder { radius: 0.8, height: 1.6, slices: 10, stacks: 3 }]),
        ("teapot", 1.0, vec![Teapot { size: 1.0 }]),
        ("teapot_b", 1.0, vec![Teapot { size: 1.3 }]),
        ("teacup", 1.0, vec![Teacup { size: 2.0 }]),
        ("teaspoon", 1.0, vec![Teaspoon { size: 2.5 }]),
        (
            "degenerate",
            1.0,
            vec![
                Sphere { radius: 1.0, slices: 0, stacks: 5 },
                Cone { base: 1.0, height: 1.0, slices: 5, stacks: 0 },
                Torus { inner: 0.2, outer: 1.0, sides: 1, rings: 5 },
                sponge(-1, 1.0),
                Cube { size: 0.0 },
                Sphere { radius: 1.0, slices: 1, stacks: 3 },
            ],
        ),
        // More than 65535 vertices: the GLushort indices wrap, as freeglut's.
        ("sphere_wrap", 1.0, vec![Sphere { radius: 1.2, slices: 300, stacks: 300 }]),
        (
            "odd",
            1.0,
            vec![
                Cone { base: 0.6, height: -1.5, slices: 7, stacks: 2 },
                Torus { inner: 1.0, outer: 0.5, sides: 5, rings: 7 },
                Cube { size: -1.0 },
                Cylinder { radius: 0.5, height: -1.0, slices: 6, stacks: 1 },
                Teapot { size: 0.0 },
                Teacup { size: -1.0 },
            ],
        ),
    ]
}

/// The C program's `setup`, call for call.
fn setup(mode: i32) {
    let light_pos = [2.0f32, 3.0, 4.0, 1.0];
    let diffuse = [0.8f32, 0.5, 0.3, 1.0];
    let back = [0.2f32, 0.6, 0.9, 1.0];
    let white = [1.0f32; 4];
    glViewport(0, 0, W, H);
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 3.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, light_pos.as_ptr()) };
    glTranslatef(0.0, 0.0, -6.0);
    glRotatef(25.0, 1.0, 0.0, 0.0);
    glRotatef(-35.0, 0.0, 1.0, 0.0);
    glColor3f(0.85, 0.55, 0.35);
    glShadeModel(if mode == 2 { GL_FLAT } else { GL_SMOOTH });
    if (1..=4).contains(&mode) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        unsafe {
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse.as_ptr());
            glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back.as_ptr());
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white.as_ptr());
        }
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0);
    } else {
        glDisable(GL_LIGHTING);
    }
    if mode == 4 {
        let mut checker = [0u8; 8 * 8 * 4];
        for i in 0..64 {
            let on = ((i % 8) + (i / 8)) % 2 == 1;
            checker[4 * i..4 * i + 4].copy_from_slice(&if on { [255, 255, 255, 255] } else { [40, 90, 160, 255] });
        }
        unsafe {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker.as_ptr().cast())
        };
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
        glEnable(GL_TEXTURE_2D);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
    glPolygonMode(GL_FRONT_AND_BACK, if mode == 5 { GL_LINE } else { GL_FILL });
    if mode == 7 {
        static COLORS: std::sync::OnceLock<Vec<f32>> = std::sync::OnceLock::new();
        let colors = COLORS.get_or_init(|| {
            (0..100_000u32)
                .flat_map(|i| {
                    let c = |k: u32| ((i * k) % 256) as f32 / 255.0;
                    [c(37), c(91), c(13), 1.0]
                })
                .collect()
        });
        unsafe { glColorPointer(4, GL_FLOAT, 0, colors.as_ptr().cast()) };
        glEnableClientState(GL_COLOR_ARRAY);
    } else {
        glDisableClientState(GL_COLOR_ARRAY);
    }
    glNormal3f(0.1, 0.2, 0.3);
    glTexCoord2f(0.3, 0.6);
    glEnableClientState(GL_VERTEX_ARRAY);
}

/// The C program's `record`: the state line (formatted as C's `%.9g` would for these values, compared as numbers)
/// and the pixels.
fn record(name: &str) -> (Vec<String>, Vec<u8>) {
    let err = glGetError();
    let (mut n, mut t) = ([0.0f32; 4], [0.0f32; 4]);
    unsafe {
        glGetFloatv(GL_CURRENT_NORMAL, n.as_mut_ptr());
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t.as_mut_ptr());
    }
    let line = vec![
        name.to_string(),
        glIsEnabled(GL_VERTEX_ARRAY).to_string(),
        glIsEnabled(GL_NORMAL_ARRAY).to_string(),
        glIsEnabled(GL_TEXTURE_COORD_ARRAY).to_string(),
        n[0].to_string(),
        n[1].to_string(),
        n[2].to_string(),
        t[0].to_string(),
        t[1].to_string(),
        format!("0x{err:x}"),
    ];
    let mut pixels = vec![0u8; (W * H * 4) as usize];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe { glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels.as_mut_ptr().cast()) };
    (line, pixels)
}

/// Where freeglut draws for a reference run.
#[derive(Clone, Copy, PartialEq)]
enum Target {
    /// A GLX window on Xvfb (Mesa's llvmpipe), the back buffer read before glutSwapBuffers.
    Glx,
    /// An OSMesa context of Mesa's libOSMesa (llvmpipe): the project's reference renderer.
    OsMesa,
    /// An OSMesa context of libsoftgl: freeglut's own calls on softgl, which softgl's shapes must equal exactly.
    Softgl,
}

/// Builds and runs the freeglut program for `target` into `out` and returns its state lines (the renderer's line
/// first); panics with what to install when a tool is missing.
fn run_freeglut(target: Target, out: &Path) -> Vec<Vec<String>> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    std::fs::create_dir_all(out).unwrap();
    let bin = out.join("shapes_check");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut build = Command::new(&cc);
    build.args(["-O1", "-std=c99"]).arg(root.join("glut_tests/shapes_check/shapes_check.c"));
    match target {
        Target::Glx => {}
        Target::OsMesa => {
            build.args(["-DUSE_OSMESA", "-lOSMesa"]);
        }
        Target::Softgl => {
            let exe = std::env::current_exe().unwrap();
            let deps = exe.parent().unwrap().to_path_buf();
            let lib = [deps.clone(), deps.parent().unwrap().to_path_buf()]
                .into_iter()
                .find(|d| d.join("libsoftgl.so").exists())
                .expect("libsoftgl.so is built for the tests");
            build.arg("-DUSE_OSMESA").arg(format!("-I{}", root.join("include").display()));
            build.arg(format!("-L{}", lib.display())).arg("-lsoftgl").arg(format!("-Wl,-rpath,{}", lib.display()));
        }
    }
    let status = build
        .args(["-lglut", "-lGL", "-lm", "-o"])
        .arg(&bin)
        .status()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e} (install a C compiler: apt-get install gcc)"));
    assert!(
        status.success(),
        "compiling shapes_check.c against freeglut failed (apt-get install freeglut3-dev libosmesa6-dev)"
    );
    let status = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1024x768x24"])
        .arg(&bin)
        .arg(out)
        .env_remove("LD_LIBRARY_PATH")
        .status()
        .unwrap_or_else(|e| panic!("cannot run xvfb-run: {e} (apt-get install xvfb)"));
    assert!(status.success(), "shapes_check under xvfb-run failed");
    let state = std::fs::read_to_string(out.join("state.txt")).unwrap();
    state.lines().map(|l| l.split(' ').map(str::to_string).collect()).collect()
}

/// The cases where softgl's core (not its shapes: freeglut's own calls on softgl give the same pixels and state,
/// which the test checks) differs from Mesa's llvmpipe: the number of pixels, and whether the state differs.
/// * Lit, textured lines (the teaset's, the torus's, the 300 × 300 sphere's wire forms) and three lit pixels off
///   by one.
/// * Under GL_COMPILE_AND_EXECUTE Mesa leaves current the attributes of a line loop's FIRST vertex (its vbo_save
///   closes the loop with a copy of the first vertex), softgl those of the last: the current normal after the
///   wire shapes whose last draw is a loop of vertices with different normals (see
///   `glut_tests/shapes_check/line_loop_current.c`).
const CORE_DEVIATIONS: [(&str, usize, bool); 15] = [
    ("sphere_solid_4", 1, false),
    ("torus_wire_4", 1, false),
    ("teapot_wire_4", 4, false),
    ("teapot_b_wire_4", 3, false),
    ("teacup_wire_4", 3, false),
    ("teaspoon_wire_4", 3, false),
    ("sphere_wrap_wire_4", 15, false),
    ("odd_solid_1", 1, false),
    ("odd_solid_3", 1, false),
    ("sphere_wire_6", 0, true),
    ("sphere_thin_wire_6", 0, true),
    ("cone_wire_6", 0, true),
    ("torus_wire_6", 0, true),
    ("cylinder_wire_6", 0, true),
    ("sphere_wrap_wire_6", 0, true),
];

/// The pixels of two images that differ, and the largest channel difference.
fn diff(a: &[u8], b: &[u8]) -> (usize, u8) {
    let (mut count, mut max) = (0, 0);
    for (p, q) in a.chunks(4).zip(b.chunks(4)) {
        let d = p.iter().zip(q).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        max = max.max(d);
        count += (d > 0) as usize;
    }
    (count, max)
}

/// Whether two state lines agree (the numbers as f32).
fn same_state(a: &[String], b: &[String]) -> bool {
    a.len() == 10
        && b.len() == 10
        && a[..4] == b[..4]
        && a[9] == b[9]
        && a[4..9].iter().zip(&b[4..9]).all(|(x, y)| x.parse::<f32>().ok() == y.parse::<f32>().ok())
}

#[test]
fn glut_shapes_equal_freeglut_on_llvmpipe() {
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("glut_shapes");
    let dirs = [tmp.join("glx"), tmp.join("osmesa"), tmp.join("softgl_freeglut"), tmp.join("softgl")];
    let glx = run_freeglut(Target::Glx, &dirs[0]);
    let osmesa = run_freeglut(Target::OsMesa, &dirs[1]);
    let own = run_freeglut(Target::Softgl, &dirs[2]);
    assert!(glx[0].join(" ").contains("llvmpipe"), "the GLX reference must be llvmpipe: {:?}", glx[0]);
    assert!(osmesa[0].join(" ").contains("llvmpipe"), "the OSMesa reference must be llvmpipe: {:?}", osmesa[0]);
    assert!(own[0].join(" ").contains("softgl"), "freeglut must have drawn through libsoftgl: {:?}", own[0]);
    std::fs::create_dir_all(&dirs[3]).unwrap();

    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; (W * H * 4) as usize];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H), 1);
    let mut failures = Vec::new();
    let mut report = String::from(
        "case                     vs freeglut on: softgl      OSMesa llvmpipe   GLX llvmpipe (pixels, max diff)\n",
    );
    let mut case = 0;
    for (name, scale, list) in shapes() {
        for solid in [true, false] {
            for mode in 0..MODES {
                setup(mode);
                glScalef(scale, scale, scale);
                let draw_all = || {
                    softgl::ffi::gl(|c| {
                        for s in &list {
                            // As GLUT's C entry points call it: other enabled arrays from the program's memory.
                            softgl::glut::shapes::draw_with(c, s, solid, &softgl::ffi::ProgramMemory);
                        }
                        Ok(())
                    })
                };
                if mode == 3 {
                    glNewList(1, GL_COMPILE);
                    draw_all();
                    glEndList();
                    glNormal3f(-0.3, 0.5, 0.7);
                    glCallList(1);
                } else if mode == 6 {
                    glNewList(1, GL_COMPILE_AND_EXECUTE);
                    draw_all();
                    glEndList();
                } else {
                    draw_all();
                }
                let case_name = format!("{name}_{}_{mode}", if solid { "solid" } else { "wire" });
                let (line, pixels) = record(&case_name);
                case += 1;
                std::fs::write(dirs[3].join(format!("{case_name}.rgba")), &pixels).unwrap();
                let image = |d: &Path| std::fs::read(d.join(format!("{case_name}.rgba"))).unwrap();
                let (own_img, osm_img, glx_img) = (image(&dirs[2]), image(&dirs[1]), image(&dirs[0]));
                let d_own = diff(&pixels, &own_img);
                let d_osm = diff(&pixels, &osm_img);
                let d_glx = diff(&pixels, &glx_img);
                let states = [&own[case], &osmesa[case], &glx[case]].map(|l| same_state(&line, l));
                report += &format!(
                    "{case_name:24} {:>5} {:3}{}   {:>5} {:3}{}   {:>5} {:3}{}\n",
                    d_own.0,
                    d_own.1,
                    if states[0] { "" } else { " STATE" },
                    d_osm.0,
                    d_osm.1,
                    if states[1] { "" } else { " STATE" },
                    d_glx.0,
                    d_glx.1,
                    if states[2] { "" } else { " STATE" },
                );
                // Exactly freeglut's calls: the same pixels and state as freeglut on softgl.
                let mut ok = d_own.0 == 0 && states[0];
                // Mesa's pixels and state, but for the core's known deviations (which freeglut on softgl shows as
                // well, as the line above checks).
                let (allowed, state_differs) =
                    CORE_DEVIATIONS.iter().find(|d| d.0 == case_name).map_or((0, false), |d| (d.1, d.2));
                ok &= d_osm.0 <= allowed && (states[1] || state_differs);
                // GLX's pixels too, where Mesa's two paths agree.
                ok &= d_glx.0 <= allowed || diff(&osm_img, &glx_img).0 > 0;
                ok &= states[2] || state_differs;
                if !ok {
                    failures.push(case_name.clone());
                }
                if name != "degenerate" {
                    let background = &pixels[..4];
                    assert!(pixels.chunks(4).any(|p| p != background), "{name}: nothing drawn");
                }
            }
        }
    }
    OSMesaDestroyContext(ctx);
    println!("{report}");
    assert!(failures.is_empty(), "{} of {case} cases differ from freeglut: {failures:?}\n{report}", failures.len());
}

/// Draws the sphere unlit, then sets the lit state (materials included) and draws it again with `shapes::draw`
/// (`through_arrays`: an array draw must take the material of now, as glBegin does) or as the same triangles
/// through glBegin/glEnd; returns the image.
fn material_then_draw(through_arrays: bool) -> Vec<u8> {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, null_mut());
    let mut buf = vec![0u8; (W * H * 4) as usize];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H), 1);
    let sphere = Shape::Sphere { radius: 1.2, slices: 14, stacks: 9 };
    setup(0);
    softgl::ffi::gl(|c| {
        draw(c, &sphere, true);
        Ok(())
    });
    setup(1);
    if through_arrays {
        softgl::ffi::gl(|c| {
            draw(c, &sphere, true);
            Ok(())
        });
    } else {
        let g = softgl::glut::shapes::geometry(&sphere, true).unwrap();
        let softgl::glut::shapes::Draws::Elements { indices, per_part, .. } = &g.draws else { panic!() };
        for strip in indices.chunks(*per_part) {
            glBegin(GL_TRIANGLE_STRIP);
            for &i in strip {
                let i = i as usize * 3;
                glNormal3f(g.normals[i], g.normals[i + 1], g.normals[i + 2]);
                glVertex3f(g.vertices[i], g.vertices[i + 1], g.vertices[i + 2]);
            }
            glEnd();
        }
    }
    glFinish();
    OSMesaDestroyContext(ctx);
    buf
}

#[test]
fn array_draws_take_the_material_set_since_the_last_draw() {
    let arrays = material_then_draw(true);
    assert_eq!(diff(&arrays, &material_then_draw(false)), (0, 0));
    // Orange (the front material), not the default grey, nowhere.
    assert!(arrays.chunks(4).all(|p| p[0] > p[2] || p == &arrays[..4]));
}

#[test]
fn compiled_shapes_leave_the_current_values_as_they_were() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, null_mut());
    let mut buf = vec![0u8; (W * H * 4) as usize];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H), 1);
    let current = || {
        let (mut n, mut t) = ([0.0f32; 4], [0.0f32; 4]);
        unsafe {
            glGetFloatv(GL_CURRENT_NORMAL, n.as_mut_ptr());
            glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t.as_mut_ptr());
        }
        (n, t)
    };
    for mode in [GL_COMPILE, GL_COMPILE_AND_EXECUTE] {
        glNewList(1, mode);
        softgl::ffi::gl(|c| {
            draw(c, &Shape::Teapot { size: 1.0 }, true); // normals and texture coordinates
            draw(c, &Shape::Sphere { radius: 1.0, slices: 1, stacks: 3 }, false); // loops of one vertex
            Ok(())
        });
        glEndList();
        glNormal3f(-0.3, 0.5, 0.7);
        glTexCoord2f(0.3, 0.6);
        let before = current();
        glCallList(1);
        assert_eq!(current(), before);
        assert_eq!(glGetError(), GL_NO_ERROR);
        // The client arrays freeglut enables are left disabled.
        assert_eq!([GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY].map(|a| glIsEnabled(a)), [0; 3]);
    }
    OSMesaDestroyContext(ctx);
}

/// Renders `f` into a fresh 128×128 context after `setup(1)` and returns the image.
fn render(f: impl FnOnce()) -> Vec<u8> {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, null_mut());
    let mut buf = vec![0u8; (W * H * 4) as usize];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H), 1);
    setup(1);
    f();
    glFinish();
    OSMesaDestroyContext(ctx);
    buf
}

fn draw_current(shape: Shape, solid: bool) {
    softgl::ffi::gl(|c| {
        draw(c, &shape, solid);
        Ok(())
    });
}

#[test]
fn bound_buffer_objects_do_not_change_the_shape_and_stay_bound() {
    let cube = Shape::Cube { size: 1.5 };
    let plain = render(|| draw_current(cube, true));
    let bound = render(|| {
        let mut names = [0u32; 2];
        unsafe { glGenBuffers(2, names.as_mut_ptr()) };
        glBindBuffer(GL_ARRAY_BUFFER, names[0]);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, names[1]);
        draw_current(cube, true);
        let mut b = [0i32; 2];
        unsafe {
            glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &mut b[0]);
            glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &mut b[1]);
        }
        assert_eq!(b, [names[0] as i32, names[1] as i32]);
        assert_eq!(glGetError(), GL_NO_ERROR);
    });
    assert_eq!(diff(&plain, &bound), (0, 0));
    assert!(plain.chunks(4).any(|p| p != &plain[..4]), "the cube is drawn");
}

#[test]
fn shapes_between_begin_and_end_draw_nothing_and_raise_invalid_operation() {
    let empty = render(|| {});
    let inside = render(|| {
        glBegin(GL_TRIANGLES);
        draw_current(Shape::Teapot { size: 1.0 }, true);
        draw_current(Shape::Sphere { radius: 1.0, slices: 8, stacks: 8 }, false);
        glEnd();
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        assert_eq!(glGetError(), GL_NO_ERROR);
    });
    assert_eq!(diff(&empty, &inside), (0, 0));
}

#[test]
fn hostile_arguments_return_at_once() {
    let start = std::time::Instant::now();
    let image = render(|| {
        use Shape::*;
        let nan = f64::NAN;
        for s in [
            Sphere { radius: 1.0, slices: i32::MAX, stacks: i32::MAX },
            Sphere { radius: 1.0, slices: i32::MIN, stacks: 3 },
            Sphere { radius: nan, slices: 5, stacks: 5 },
            Cone { base: 1.0, height: 1.0, slices: -5, stacks: 3 },
            Cone { base: 1.0, height: 1.0, slices: 3, stacks: i32::MAX },
            Cone { base: 0.0, height: 0.0, slices: 3, stacks: 2 },
            Cylinder { radius: 1.0, height: 1.0, slices: 1 << 16, stacks: 1 << 16 },
            Cylinder { radius: f64::INFINITY, height: nan, slices: 4, stacks: 2 },
            Torus { inner: 1.0, outer: 1.0, sides: i32::MAX, rings: i32::MAX },
            Torus { inner: nan, outer: 1.0, sides: 3, rings: 3 },
            SierpinskiSponge { levels: i32::MAX, offset: [0.0; 3], scale: 1.0 },
            SierpinskiSponge { levels: i32::MIN, offset: [nan; 3], scale: nan },
            Cube { size: f64::INFINITY },
            // Within the vertex bound, past the draw-call bound: a million strips or loops.
            Sphere { radius: 1.0, slices: 1, stacks: 1_000_000 },
            Torus { inner: 0.2, outer: 1.0, sides: 2, rings: 500_000 },
        ] {
            draw_current(s, true);
            draw_current(s, false);
        }
        assert_eq!(glGetError(), GL_NO_ERROR);
    });
    assert_eq!(image.len(), (W * H * 4) as usize);
    assert!(start.elapsed().as_secs() < 20, "took {:?}", start.elapsed());
}

#[test]
fn the_deepest_sponge_softgl_draws_is_drawn() {
    let levels = softgl::glut::shapes::MAX_SPONGE_LEVELS;
    let s = Shape::SierpinskiSponge { levels, offset: [0.0; 3], scale: 1.5 };
    let start = std::time::Instant::now();
    let solid = render(|| draw_current(s, true));
    assert!(solid.chunks(4).any(|p| p != &solid[..4]));
    let deeper =
        render(|| draw_current(Shape::SierpinskiSponge { levels: levels + 1, offset: [0.0; 3], scale: 1.5 }, true));
    assert!(deeper.chunks(4).all(|p| p == &deeper[..4]), "deeper than the bound: nothing");
    eprintln!("sponge level {levels}: {:?}", start.elapsed());
}

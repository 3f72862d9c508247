//! softgl's headless GLUT from C: the programs of glut_tests/smoke/ built with softgl's headers (include/GL/
//! freeglut.h, generated) against libsoftgl.so and run with scripted SOFTGL_GLUT_* settings; their callbacks'
//! order, glutGet answers, font metrics and frames are checked against the contract and against what freeglut
//! 3.4 printed under Xvfb (glut_tests/smoke/fonts_freeglut.txt, from the same fonts.c built with -lglut).

use softgl::image::Image;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The directory of the libsoftgl.so `cargo test` built.
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [deps.to_path_buf(), deps.parent().unwrap().to_path_buf()]
        .into_iter()
        .find(|d| d.join("libsoftgl.so").exists())
        .expect("libsoftgl.so next to the test (crate-type cdylib)")
}

fn scratch(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("glut_c_test").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Builds the C file `src` into `dir/prog` against softgl's headers and library.
fn build(dir: &Path, src: &Path) -> PathBuf {
    let exe = dir.join("prog");
    let lib = lib_dir();
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wno-unused-parameter", "-O1"])
        .arg(format!("-I{}", root().join("include").display()))
        .arg(src)
        .arg("-o")
        .arg(&exe)
        .arg(format!("-L{}", lib.display()))
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lsoftgl")
        .output()
        .expect("run cc (install gcc: apt-get install gcc)");
    assert!(out.status.success(), "cc {}: {}", src.display(), String::from_utf8_lossy(&out.stderr));
    exe
}

fn run(exe: &Path, dir: &Path, args: &[&str], env: &[(&str, String)]) -> Output {
    let mut c = Command::new(exe);
    c.current_dir(dir).args(args);
    // The program finds libsoftgl.so by its rpath (cargo's LD_LIBRARY_PATH may name other builds of it).
    c.env_remove("LD_LIBRARY_PATH");
    for k in ["SOFTGL_GLUT_FRAMES", "SOFTGL_GLUT_TICK_MS", "SOFTGL_GLUT_OUTPUT", "SOFTGL_GLUT_EVENTS"] {
        c.env_remove(k);
    }
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run the program")
}

const EVENTS: &str = "1:key:a+shift;1:special:F1;2:mouse:left:down:5,6+ctrl;2:motion:7,8;2:mouse:left:up:7,8;\
                      3:passive:1,2;3:key:z@4;3:keyup:b;4:menu:right:2/2;4:reshape:32,24";

/// What events.c prints for EVENTS with a 20 ms tick: derived from the contract (CONFORMANCE.md, GLUT).
const EXPECTED: &str = "menus 1 2
windows 1 4
0 reshape 1 64x48
0 status 1 1
0 entry 1 1
0 idle
0 display 1
0 display 4
20 key 1 a 0,0 mods 1
20 special 1 0,0 mods 0
20 idle
20 display 1
40 mouse 0 0 5,6 mods 2
40 motion 7,8
40 mouse 0 1 7,8 mods 0
40 timer 1 win 1
40 idle
40 display 1
60 passive 1,2
60 keyup b 1,2
80 menustatus 1 1,2
80 menu 1 value 12
80 menustatus 0 1,2
80 reshape 1 32x24
80 timer 2 win 1
80 display 1
120 timer 3 win 1
";

#[test]
fn scripted_events_reach_the_callbacks_in_the_contracts_order() {
    let dir = scratch("events");
    let exe = build(&dir, &root().join("glut_tests/smoke/events.c"));
    let env = [
        ("SOFTGL_GLUT_FRAMES", "6".to_string()),
        ("SOFTGL_GLUT_TICK_MS", "20".to_string()),
        ("SOFTGL_GLUT_OUTPUT", "ev_%w_%f.pam".to_string()),
        ("SOFTGL_GLUT_EVENTS", EVENTS.to_string()),
    ];
    let out = run(&exe, &dir, &[], &env);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stdout), EXPECTED);
    // Four frames of the double-buffered window (swaps), one of the single-buffered subwindow (display returned):
    // five, fewer than asked, so the loop ended when nothing more could happen.
    for (f, w, h) in [("ev_1_0000.pam", 64, 48), ("ev_1_0003.pam", 32, 24)] {
        let img = Image::read_pam(&dir.join(f)).unwrap();
        assert_eq!((img.width, img.height), (w, h), "{f}");
        // glClearColor(0, 0.5, 1, 1) without GLUT_ALPHA: alpha reads 255.
        assert!(img.rgba.chunks(4).all(|p| p == [0, 128, 255, 255]), "{f}");
    }
    let sub = Image::read_pam(&dir.join("ev_4_0000.pam")).unwrap();
    assert_eq!((sub.width, sub.height, sub.pixel(3, 3)), (16, 8, [255, 0, 0, 255]));
    assert!(!dir.join("ev_1_0004.pam").exists());
}

#[test]
fn bitmap_font_metrics_are_freeglut_s_and_frames_equal_read_pixels() {
    let dir = scratch("fonts");
    let exe = build(&dir, &root().join("glut_tests/smoke/fonts.c"));
    let env = [
        ("SOFTGL_GLUT_FRAMES", "7".to_string()),
        ("SOFTGL_GLUT_OUTPUT", "f_%w_%f.pam".to_string()),
        ("SMOKE_CAPTURE", "own_%d.pam".to_string()),
    ];
    let out = run(&exe, &dir, &[], &env);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let freeglut = std::fs::read_to_string(root().join("glut_tests/smoke/fonts_freeglut.txt")).unwrap();
    assert_eq!(String::from_utf8_lossy(&out.stdout), freeglut);
    for i in 0..7 {
        let own = Image::read_pam(&dir.join(format!("own_{i}.pam"))).unwrap();
        let frame = Image::read_pam(&dir.join(format!("f_1_{i:04}.pam"))).unwrap();
        assert_eq!(own, frame, "frame {i}: the captured frame is what glReadPixels reads");
        // Text was drawn: the glyph colour (1, 1, 0.5) is there.
        assert!(own.rgba.chunks(4).any(|p| p == [255, 255, 128, 255]), "frame {i} has no text");
    }
}

/// glutGet, glutDeviceGet and glutLayerGet of three display modes answer what freeglut 3.4 answered under Xvfb
/// (glut_tests/smoke/gets_freeglut.txt), but for the X visual id (GLUT_WINDOW_FORMAT_ID: 0) and freeglut's
/// joystick and spaceball figures, which come from no device (softgl: 0), and freeglut's spaceball warning.
#[test]
fn glut_get_answers_as_freeglut_under_xvfb() {
    let dir = scratch("gets");
    let exe = build(&dir, &root().join("glut_tests/smoke/gets.c"));
    let out = run(&exe, &dir, &[], &[]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
    let normal = |t: &str| -> Vec<String> {
        t.lines()
            .filter(|l| !l.contains("fgInitialiseSpaceball") && !l.trim().is_empty())
            .map(|l| {
                l.split_whitespace()
                    .filter(|w| !["format=", "sbb=", "ownjoy=", "jb=", "jaxes="].iter().any(|p| w.starts_with(p)))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect()
    };
    let freeglut = std::fs::read_to_string(root().join("glut_tests/smoke/gets_freeglut.txt")).unwrap();
    assert_eq!(normal(&String::from_utf8_lossy(&out.stdout)), normal(&freeglut));
}

/// A PNG file's RGBA pixels, rows top first.
fn read_png(path: &Path) -> Image {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.color_type, info.bit_depth), (png::ColorType::Rgba, png::BitDepth::Eight));
    buf.truncate(info.buffer_size());
    Image { width: info.width as usize, height: info.height as usize, rgba: buf }
}

/// scene.c's two frames equal freeglut 3.4 + llvmpipe's under Xvfb (captured by the program with glReadPixels
/// there: glut_tests/smoke/scene_freeglut_*.png), and glDrawBuffer/glReadBuffer(GL_BACK) work as there.
#[test]
fn a_scene_gives_freeglut_s_pixels() {
    let dir = scratch("scene");
    let exe = build(&dir, &root().join("glut_tests/smoke/scene.c"));
    let env = [("SOFTGL_GLUT_FRAMES", "2".to_string()), ("SOFTGL_GLUT_OUTPUT", "scene_%w_%f.png".to_string())];
    let out = run(&exe, &dir, &[], &env);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = "frame 0 draw 0x405 read 0x405 depth 32 error 0x0\nframe 1 draw 0x405 read 0x405 depth 32 error 0x0\n";
    assert_eq!(String::from_utf8_lossy(&out.stdout), text);
    for f in 0..2 {
        let ours = read_png(&dir.join(format!("scene_1_{f:04}.png")));
        let theirs = read_png(&root().join(format!("glut_tests/smoke/scene_freeglut_{f}.png")));
        assert_eq!((ours.width, ours.height), (theirs.width, theirs.height));
        let differ = ours.rgba.chunks(4).zip(theirs.rgba.chunks(4)).filter(|(a, b)| a != b).count();
        assert_eq!(differ, 0, "frame {f}: {differ} pixels differ from freeglut's");
    }
}

/// A C program of `body` (inside main, after the includes) built and run with no arguments.
fn program(name: &str, body: &str) -> Output {
    let dir = scratch(name);
    let src = dir.join("p.c");
    let text = format!(
        "#include <GL/freeglut.h>\n#include <stdio.h>\nstatic void d(void) {{}}\nint main(int argc, char **argv) {{\n{body}\nreturn 3;\n}}\n"
    );
    std::fs::write(&src, text).unwrap();
    let exe = build(&dir, &src);
    run(&exe, &dir, &[], &[("SOFTGL_GLUT_OUTPUT", "x_%w_%f.pam".to_string())])
}

#[test]
fn freeglut_s_fatal_errors_print_its_message_and_exit_1() {
    let cases = [
        (
            "noinit",
            "(void)argc; (void)argv; (void)d; glutCreateWindow(\"x\");",
            "Function <glutCreateWindow> called without first calling 'glutInit'.",
        ),
        (
            "nodisplay",
            "(void)d; glutInit(&argc, argv); glutCreateWindow(\"x\"); glutMainLoop();",
            "ERROR:  No display callback registered for window 1",
        ),
        (
            "nowindow",
            "(void)d; glutInit(&argc, argv); glutMainLoop();",
            "ERROR:  glutMainLoop called with no windows created.",
        ),
        (
            "noredisplay",
            "(void)d; glutInit(&argc, argv); glutPostRedisplay();",
            "Function <glutPostRedisplay> called with no current window defined.",
        ),
        (
            "twice",
            "(void)d; glutInit(&argc, argv); glutInit(&argc, argv);",
            "illegal glutInit() reinitialization attempt",
        ),
    ];
    for (name, body, msg) in cases {
        let out = program(name, body);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(err.starts_with("freeglut ") && err.contains(msg), "{name}: {err}");
    }
}

#[test]
fn harmless_bad_calls_are_warnings_or_no_ops() {
    let body = "glutInit(&argc, argv);
        glutSetWindow(7); printf(\"%d\\n\", glutGetWindow());
        glutDisplayFunc(d);
        printf(\"%d %d\\n\", glutGet(GLUT_WINDOW_WIDTH), glutGetModifiers());
        printf(\"%d\\n\", glutCreateSubWindow(9, 0, 0, 10, 10));
        glutDestroyWindow(5); glutAddMenuEntry(\"x\", 1); glutAttachMenu(GLUT_LEFT_BUTTON);
        glutBitmapCharacter((void *)0x1234, 65);
        printf(\"%d\\n\", glutBitmapWidth(GLUT_STROKE_ROMAN, 65));
        printf(\"%d %d\\n\", glutGet(GLUT_INIT_STATE), glutGet(GLUT_ELAPSED_TIME));
        glutCreateWindow(\"w\"); glutDisplayFunc(d);
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
        glutMainLoop();
        printf(\"returned %d\\n\", glutGetWindow());
        return 0;";
    let out = program("harmless", body);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert_eq!(String::from_utf8_lossy(&out.stdout), "0\n0 0\n0\n0\n1 0\nreturned 1\n");
    for w in [
        "glutSetWindow(): window ID 7 not found!",
        "glutGetModifiers() called outside an input callback",
        "glutBitmapCharacter: bitmap font 0x00001234 not found",
        "glutBitmapWidth: bitmap font",
    ] {
        assert!(err.contains(w), "no warning {w:?} in {err}");
    }
}

#[test]
fn destroyed_windows_and_glut_main_loop_event() {
    let body = "static int w1, w2; (void)d;
        glutInit(&argc, argv);
        glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
        w1 = glutCreateWindow(\"1\"); glutDisplayFunc(disp); glutCloseFunc(closed);
        w2 = glutCreateWindow(\"2\"); glutDisplayFunc(disp); glutCloseFunc(closed);
        glutMainLoopEvent(); printf(\"after event %d\\n\", glutGetWindow());
        glutMainLoopEvent(); printf(\"after event\\n\");
        glutPostWindowRedisplay(w1); glutMainLoopEvent();
        glutLeaveMainLoop(); glutMainLoop(); printf(\"returned\\n\");
        glutDestroyWindow(w1); printf(\"done %d %d\\n\", glutGetWindow(), w2);
        return 0;";
    let dir = scratch("destroy");
    let src = dir.join("p.c");
    let head = "#include <GL/freeglut.h>\n#include <stdio.h>\nstatic void d(void) {}
        static void closed(void) { printf(\"close %d\\n\", glutGetWindow()); }
        static void disp(void) {
            printf(\"display %d t=%d\\n\", glutGetWindow(), glutGet(GLUT_ELAPSED_TIME));
            if (glutGetWindow() == 2) glutDestroyWindow(2);
        }\n";
    std::fs::write(&src, format!("{head}int main(int argc, char **argv) {{\n{body}\n}}\n")).unwrap();
    let exe = build(&dir, &src);
    let out = run(&exe, &dir, &[], &[("SOFTGL_GLUT_FRAMES", "10".to_string())]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // Iteration 0: both displays (window 2 destroys itself: its close callback); iteration 1: nothing posted;
    // iteration 2 (80 ms): window 1's posted redisplay; then glutMainLoop returns at once (glutLeaveMainLoop).
    let want = "display 1 t=0\ndisplay 2 t=0\nclose 2\nafter event 0\nafter event\ndisplay 1 t=80\nreturned\nclose 1\ndone 0 2\n";
    assert_eq!(String::from_utf8_lossy(&out.stdout), want);
    // Window 1's two frames; none from window 2, gone when its display callback returned.
    assert!(dir.join("glut_1_0000.png").exists() && dir.join("glut_1_0001.png").exists());
    assert!(!dir.join("glut_2_0000.png").exists());
}

#[test]
fn glut_init_removes_the_x_options() {
    let body = "int i; (void)d; glutInit(&argc, argv);
        for (i = 0; i < argc; i++) printf(\"[%s]\", i ? argv[i] : \"prog\");
        printf(\" %d %d %d %d\\n\", glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT),
               glutGet(GLUT_INIT_WINDOW_X), glutGet(GLUT_INIT_WINDOW_Y));
        return 0;";
    let dir = scratch("argv");
    let src = dir.join("p.c");
    std::fs::write(&src, format!("#include <GL/glut.h>\n#include <stdio.h>\nstatic void d(void) {{}}\nint main(int argc, char **argv) {{\n{body}\n}}\n")).unwrap();
    let exe = build(&dir, &src);
    // (freeglut 3.4 under Xvfb prints the same for these arguments without -display, which it would open.)
    let args = ["a", "-display", ":9", "-geometry", "200x100+5+6", "-iconic", "b", "-direct", "-gldebug", "-sync", "c"];
    let out = run(&exe, &dir, &args, &[]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stdout), "[prog][a][b][c] 200 100 5 6\n");
    // freeglut's fatal error for both -direct and -indirect.
    let out = run(&exe, &dir, &["-direct", "-indirect"], &[]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err} {}", String::from_utf8_lossy(&out.stdout));
    assert!(err.contains("): parameters ambiguity, -direct and -indirect cannot be both specified"), "{err}");
}

/// softgl's GLUT headers compile strictly in C++ too, and GLUT 3.7's and freeglut's names all resolve.
#[test]
fn the_headers_compile_in_cpp() {
    let dir = scratch("cpp");
    let src = dir.join("p.cpp");
    let text = "#include <GL/glut.h>\n#include <GL/freeglut.h>\n#include <GL/freeglut_ext.h>\n\
        static void menu(int) {}\nstatic void key(unsigned char, int, int) {}\n\
        int main(int argc, char **argv) {\n glutInit(&argc, argv);\n glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);\n\
        glutCreateWindow(\"x\");\n glutKeyboardFunc(key);\n glutCreateMenu(menu);\n\
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, 'a');\n glutStrokeCharacter(GLUT_STROKE_ROMAN, 'a');\n\
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);\n\
        return glutGet(GLUT_VERSION) == 30400 && FREEGLUT && GLUT_API_VERSION == 4 ? 0 : 1;\n}\n";
    std::fs::write(&src, text).unwrap();
    let lib = lib_dir();
    let out = Command::new("c++")
        .args(["-Wall", "-Wextra", "-Werror", "-pedantic"])
        .arg(format!("-I{}", root().join("include").display()))
        .arg(&src)
        .arg("-o")
        .arg(dir.join("prog"))
        .arg(format!("-L{}", lib.display()))
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lsoftgl")
        .output()
        .expect("run c++ (install g++: apt-get install g++)");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = run(&dir.join("prog"), &dir, &[], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
}

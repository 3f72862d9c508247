//! The headers of `include/GL/` as a C program sees them: they compile with `-Wall -Wextra -Werror -pedantic`, in
//! C and C++, with and without GL_GLEXT_PROTOTYPES (GL 1.4, 1.5 and the extension prototypes only with it, the
//! PFNGL…PROC typedefs always, each equal to its prototype's type); every GL 1.0–1.5 constant of Mesa's headers
//! (build/mesa_api.txt) and every GLU_* constant has the value the system's `<GL/gl.h>`, `<GL/glext.h>` and
//! `<GL/glu.h>` (Mesa 22.3.6, GLU 9.0.2) give it; and the extensions GL_EXTENSIONS lists are named, and ordered, as
//! Mesa's OSMesa lists them.

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../build/mesa.rs"]
mod mesa;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

/// A fresh directory for this test's files, under target/.
fn scratch(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("headers_test").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Compiles `src` (written to `dir/file`) with `args`; Err(diagnostics) when the compiler fails.
fn compile(dir: &Path, file: &str, src: &str, args: &[&str]) -> Result<(), String> {
    let path = dir.join(file);
    std::fs::write(&path, src).unwrap();
    let compiler = if file.ends_with(".cpp") { "c++".to_string() } else { cc() };
    let out = Command::new(compiler)
        .args(args)
        .arg("-c")
        .arg(&path)
        .arg("-o")
        .arg(dir.join(format!("{file}.o")))
        .output()
        .unwrap_or_else(|e| panic!("cannot run the C compiler: {e}"));
    if out.status.success() {
        Ok(())
    } else {
        Err(format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
    }
}

fn include_arg() -> String {
    format!("-I{}", root().join("include").display())
}

const STRICT: &[&str] = &["-Wall", "-Wextra", "-Werror", "-pedantic", "-Wno-unused-variable"];

/// A program of the GL 1.1–1.5 era: the version and extension macros, GLU's types and callbacks, the PFNGL…PROC
/// typedefs, and calls of 1.0–1.3 functions, which gl.h always declares.
const SAMPLE: &str = r#"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#if !defined(GL_VERSION_1_1) || !defined(GL_VERSION_1_2) || !defined(GL_VERSION_1_3) || !defined(GL_VERSION_1_4) || !defined(GL_VERSION_1_5)
#error "GL_VERSION_1_x"
#endif
#if !defined(GL_ARB_multitexture) || !defined(GL_ARB_imaging) || !defined(GL_EXT_vertex_array) || !defined(GL_ARB_vertex_buffer_object)
#error "extension macros"
#endif
#if !defined(GLU_VERSION_1_1) || !defined(GLU_VERSION_1_2) || !defined(GLU_VERSION_1_3)
#error "GLU_VERSION_1_x"
#endif

static void GLAPIENTRY on_vertex(void *v) { (void)v; }

int sample(void) {
    GLUquadric *q = gluNewQuadric();
    GLUquadricObj *qo = q;
    GLUtesselator *t = gluNewTess();
    GLUtesselatorObj *to = t;
    GLUtriangulatorObj *tr = t;
    GLUnurbs *n = gluNewNurbsRenderer();
    GLUnurbsObj *no = n;
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
    gluQuadricDrawStyle(qo, GLU_FILL);
    gluDeleteTess(to);
    (void)tr;
    gluDeleteNurbsRenderer(no);
    gluDeleteQuadric(q);

    PFNGLDRAWRANGEELEMENTSPROC dre = glDrawRangeElements;
    PFNGLTEXIMAGE3DPROC ti3 = glTexImage3D;
    PFNGLACTIVETEXTUREPROC at = glActiveTexture;
    PFNGLACTIVETEXTUREARBPROC ata = glActiveTextureARB;
    PFNGLMULTITEXCOORD2FARBPROC mtc = glMultiTexCoord2fARB;
    PFNGLBLENDCOLORPROC bc = glBlendColor;
    PFNGLBINDBUFFERPROC bb = 0;
    PFNGLBINDBUFFERARBPROC bba = 0;
    PFNGLBLENDEQUATIONEXTPROC be = 0;
    PFNGLFOGCOORDFEXTPROC fc = 0;
    PFNGLLOCKARRAYSEXTPROC la = 0;
    PFNGLVERTEXPOINTEREXTPROC vpe = 0;
    (void)dre; (void)ti3; (void)at; (void)ata; (void)mtc; (void)bc; (void)bb; (void)bba; (void)be; (void)fc;
    (void)la; (void)vpe;

    glActiveTextureARB(GL_TEXTURE1_ARB);
    glClientActiveTexture(GL_TEXTURE0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glBlendEquation(GL_FUNC_ADD);
    glGetString(GL_EXTENSIONS);
    return GL_SAMPLES_PASSED + GL_ARRAY_BUFFER + GL_FOG_COORDINATE_SOURCE + GL_TEXTURE_COMPRESSED + GL_BGRA_EXT +
           GL_FUNC_ADD_EXT + GL_ARRAY_BUFFER_ARB + GL_TEXTURE_3D_EXT + GL_CLAMP_TO_BORDER_ARB + GLU_TESS_WINDING_ODD;
}

#ifdef GL_GLEXT_PROTOTYPES
/* GL 1.4, 1.5 and the extensions' prototypes, each of its PFNGL...PROC type. */
int sample_ext(void) {
    PFNGLBINDBUFFERPROC bb = glBindBuffer;
    PFNGLBINDBUFFERARBPROC bba = glBindBufferARB;
    PFNGLBLENDEQUATIONEXTPROC be = glBlendEquationEXT;
    PFNGLFOGCOORDFEXTPROC fc = glFogCoordfEXT;
    PFNGLMULTIDRAWELEMENTSPROC mde = glMultiDrawElements;
    PFNGLLOCKARRAYSEXTPROC la = glLockArraysEXT;
    PFNGLVERTEXPOINTEREXTPROC vpe = glVertexPointerEXT;
    (void)bb; (void)bba; (void)be; (void)fc; (void)mde; (void)la; (void)vpe;
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0);
    glSecondaryColor3fEXT(1.0f, 0.5f, 0.25f);
    glPointParameterfEXT(GL_POINT_SIZE_MIN_EXT, 1.0f);
    return glIsBuffer(0);
}
#endif
"#;

#[test]
fn a_program_compiles_strictly_with_and_without_glext_prototypes() {
    let dir = scratch("sample");
    let inc = include_arg();
    for defs in [&[][..], &["-DGL_GLEXT_PROTOTYPES"][..]] {
        // (C++ when a C++ compiler is installed: scripts/test.sh installs only gcc.)
        let cxx = Command::new("c++").arg("--version").output().is_ok_and(|o| o.status.success());
        if !cxx {
            eprintln!("headers: no c++ compiler, the headers are compiled as C only");
        }
        let files = [("sample.c", "-std=c99"), ("sample11.c", "-std=c11"), ("sample.cpp", "-std=c++11")];
        for (file, std) in files.into_iter().filter(|f| cxx || !f.0.ends_with(".cpp")) {
            let mut args: Vec<&str> = STRICT.to_vec();
            args.extend([std, inc.as_str()]);
            args.extend(defs);
            if let Err(e) = compile(&dir, file, SAMPLE, &args) {
                panic!("{file} {defs:?} does not compile against include/:\n{e}");
            }
        }
    }
}

/// glext.h included first (it includes gl.h for the types), and gl.h with GL_GLEXT_LEGACY (no glext.h: no GL 1.4).
#[test]
fn glext_h_first_and_gl_glext_legacy() {
    let dir = scratch("order");
    let inc = include_arg();
    let args = [STRICT, &["-std=c99", inc.as_str(), "-DGL_GLEXT_PROTOTYPES"]].concat();
    let src = "#include <GL/glext.h>\nPFNGLBINDBUFFERPROC p = glBindBuffer;\nint f(void) { return GL_ARRAY_BUFFER + GL_TEXTURE0; }\n";
    compile(&dir, "first.c", src, &args).unwrap_or_else(|e| panic!("glext.h first:\n{e}"));
    let legacy = [&args[..], &["-DGL_GLEXT_LEGACY"]].concat();
    let src = "#include <GL/gl.h>\n#ifdef GL_ARRAY_BUFFER\n#error glext.h included\n#endif\nint f(void) { return GL_TEXTURE0; }\n";
    compile(&dir, "legacy.c", src, &legacy).unwrap_or_else(|e| panic!("GL_GLEXT_LEGACY:\n{e}"));
}

#[test]
fn without_glext_prototypes_gl_1_4_is_not_declared() {
    let dir = scratch("no_prototypes");
    let inc = include_arg();
    let args = ["-std=c99", "-Werror=implicit-function-declaration", inc.as_str()];
    for call in ["glBindBuffer(GL_ARRAY_BUFFER, 0)", "glBlendEquationEXT(GL_FUNC_ADD_EXT)", "glFogCoordf(1.0f)"] {
        let src = format!("#include <GL/gl.h>\nvoid f(void) {{ {call}; }}\n");
        assert!(compile(&dir, "call.c", &src, &args).is_err(), "{call} is declared without GL_GLEXT_PROTOTYPES");
        let with = [&args[..], &["-DGL_GLEXT_PROTOTYPES"]].concat();
        compile(&dir, "call.c", &src, &with).unwrap_or_else(|e| panic!("{call} with GL_GLEXT_PROTOTYPES:\n{e}"));
    }
}

/// Every PFNGL…PROC typedef of gl.h and glext.h initialised with its function, under GL_GLEXT_PROTOTYPES: each
/// typedef is its prototype's type (an incompatible pointer is an error under -Werror).
#[test]
fn every_pfn_typedef_is_its_prototypes_type() {
    let mut text = String::new();
    for h in ["gl.h", "glext.h"] {
        text += &std::fs::read_to_string(root().join("include/GL").join(h)).unwrap();
    }
    let protos: Vec<String> = text
        .lines()
        .filter_map(|l| {
            l.strip_prefix("GLAPI ")?.split_once("GLAPIENTRY ")?.1.split_once('(').map(|(n, _)| n.to_string())
        })
        .collect();
    let mut src = String::from("#define GL_GLEXT_PROTOTYPES\n#include <GL/gl.h>\n");
    let mut count = 0;
    for l in text.lines().filter(|l| l.starts_with("typedef") && l.contains("(APIENTRYP PFN")) {
        let pfn = l.split("(APIENTRYP ").nth(1).unwrap().split(')').next().unwrap();
        let f = protos.iter().find(|p| format!("PFN{}PROC", p.to_uppercase()) == pfn);
        let f = f.unwrap_or_else(|| panic!("{pfn} has no prototype"));
        src += &format!("{pfn} p{count} = {f};\n");
        count += 1;
    }
    assert!(count > 150, "only {count} PFNGL...PROC typedefs");
    let dir = scratch("pfn");
    let inc = include_arg();
    let args = [STRICT, &["-std=c99", inc.as_str()]].concat();
    compile(&dir, "pfn.c", &src, &args).unwrap_or_else(|e| panic!("PFNGL...PROC typedefs:\n{e}"));
}

/// Compiles and runs a program against the system's headers that prints `NAME VALUE` for each name.
fn system_values(dir: &Path, includes: &str, names: &[String]) -> Vec<(String, u64)> {
    let mut src = format!("#include <stdio.h>\n{includes}\nint main(void) {{\n");
    for n in names {
        src += &format!("    printf(\"{n} %llu\\n\", (unsigned long long)({n}));\n");
    }
    src += "    return 0;\n}\n";
    let c = dir.join("system.c");
    std::fs::write(&c, src).unwrap();
    let exe = dir.join("system");
    let out = Command::new(cc()).arg("-std=c99").arg(&c).arg("-o").arg(&exe).output().unwrap();
    assert!(out.status.success(), "against the system's headers: {}", String::from_utf8_lossy(&out.stderr));
    let out = Command::new(&exe).output().unwrap();
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            let (n, v) = l.split_once(' ').unwrap();
            (n.to_string(), v.parse().unwrap())
        })
        .collect()
}

/// A C11 file against include/ that fails to compile for a name not defined or of another value.
fn assert_values(dir: &Path, includes: &str, values: &[(String, u64)]) {
    let mut src = format!("{includes}\n");
    for (n, v) in values {
        src += &format!("#ifndef {n}\n#error \"{n} is not defined\"\n#endif\n");
        src += &format!("_Static_assert((unsigned long long)({n}) == {v}ULL, \"{n} is not {v}\");\n");
    }
    let inc = include_arg();
    let args = [STRICT, &["-std=c11", inc.as_str()]].concat();
    compile(dir, "values.c", &src, &args).unwrap_or_else(|e| {
        let lines: Vec<&str> = e.lines().filter(|l| l.contains("error")).take(20).collect();
        panic!("constants of include/ that differ from the system's:\n{}", lines.join("\n"))
    });
}

#[test]
fn every_gl_1_x_constant_has_mesas_value() {
    let m = mesa::Mesa::read(root().join("build/mesa_api.txt").to_str().unwrap());
    let names: Vec<String> = m.enums.iter().map(|e| e.0.clone()).collect();
    let core = m.enums.iter().filter(|e| e.2.starts_with("GL_VERSION_1_") || e.2 == "GL_ARB_imaging").count();
    assert!(core > 800, "{core} GL 1.0-1.5 constants");
    let dir = scratch("gl_values");
    let values = system_values(&dir, "#include <GL/gl.h>\n#include <GL/glext.h>", &names);
    assert_eq!(values.len(), names.len());
    // Mesa's values as the list has them, and softgl's header the same.
    for ((n, v), (_, written, _)) in values.iter().zip(&m.enums) {
        let w = match written.strip_prefix("0x") {
            Some(h) => u64::from_str_radix(h, 16).unwrap(),
            None => written.parse().unwrap(),
        };
        assert_eq!(*v, w, "{n}: build/mesa_api.txt says {written}");
    }
    assert_values(&dir, "#include <GL/gl.h>", &values);
}

#[test]
fn every_glu_constant_has_mesas_value() {
    let text = std::fs::read_to_string("/usr/include/GL/glu.h").expect("the system's GL/glu.h (libglu1-mesa-dev)");
    let defines: Vec<(String, String)> = text
        .lines()
        .filter_map(|l| l.strip_prefix("#define GLU_"))
        .map(|l| {
            let mut w = l.split_whitespace();
            (format!("GLU_{}", w.next().unwrap()), w.next().unwrap_or("").to_string())
        })
        .collect();
    assert!(defines.len() > 150, "{} GLU constants", defines.len());
    // GLU_TESS_MAX_COORD is a double (1.0e150): its text is compared.
    let ours = std::fs::read_to_string(root().join("include/GL/glu.h")).unwrap();
    let (floats, ints): (Vec<_>, Vec<_>) = defines.into_iter().partition(|(_, v)| v.contains('.'));
    for (n, v) in &floats {
        assert!(ours.lines().any(|l| l.split_whitespace().eq(["#define", n, v])), "{n} is not {v} in glu.h");
    }
    let names: Vec<String> = ints.into_iter().map(|(n, _)| n).collect();
    let dir = scratch("glu_values");
    let values = system_values(&dir, "#include <GL/glu.h>", &names);
    assert_values(&dir, "#include <GL/glu.h>", &values);
}

/// Mesa's GL_EXTENSIONS (OSMesa with llvmpipe) names every extension of the table's `extension` rows but softgl's
/// GL_WIN_phong_shading (the listed ones and those waiting for entry points), and the rows follow Mesa's order.
#[test]
fn extensions_are_named_and_ordered_as_mesa_lists_them() {
    let dir = scratch("mesa_extensions");
    let src = "#include <GL/osmesa.h>\n#include <stdio.h>\n#include <stdlib.h>\nint main(void) {\n\
               OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);\n\
               void *b = malloc(16 * 16 * 4);\n\
               if (!c || !OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 16, 16)) return 1;\n\
               printf(\"%s\\n\", (const char *)glGetString(GL_EXTENSIONS));\n\
               OSMesaDestroyContext(c);\n free(b);\n return 0;\n}\n";
    let c = dir.join("mesa_extensions.c");
    std::fs::write(&c, src).unwrap();
    let exe = dir.join("mesa_extensions");
    let out = Command::new(cc()).arg(&c).arg("-o").arg(&exe).arg("-lOSMesa").output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = Command::new(&exe).output().unwrap();
    assert!(out.status.success());
    let mesa = String::from_utf8(out.stdout).unwrap();
    let mesa: Vec<&str> = mesa.split_whitespace().collect();
    let ours = softgl::EXTENSIONS_STRING.to_str().unwrap();
    let mut rows: Vec<&str> = ours.split(' ').collect();
    rows.extend(softgl::ffi::procs::PENDING_EXTENSIONS.iter().map(|p| p.0));
    let mut at: Vec<usize> = Vec::new();
    for x in rows.iter().filter(|x| **x != "GL_WIN_phong_shading") {
        at.push(mesa.iter().position(|m| m == x).unwrap_or_else(|| panic!("Mesa does not list {x}")));
    }
    // The listed ones in Mesa's order (those still waiting are checked for their names only).
    let listed = ours.split(' ').filter(|x| *x != "GL_WIN_phong_shading").count();
    assert!(at[..listed].windows(2).all(|w| w[0] < w[1]), "GL_EXTENSIONS is not in Mesa's order: {ours}");
}

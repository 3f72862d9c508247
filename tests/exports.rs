//! The command table's promises: every `extern "C"` function of `src/ffi/` is in OSMesaGetProcAddress's table
//! (generated from `src/api.table`, which also generates them), every name in that table is exported, and
//! CONFORMANCE.md has a row for each; and the checked list: every GL 1.0-1.5, GLU 1.3 and OSMesa entry point of
//! Mesa's libraries and every ARB/EXT name of one (build/mesa_api.txt, scripts/mesa_api.py) is exported, but
//! those `STILL_MISSING` says, and GL_EXTENSIONS lists no extension whose entry points are not all exported. GLUT's
//! entry points have their own table (glutGetProcAddress's) and rows.

use softgl::ffi::procs::{EXPORTS, EXTENSIONS, PENDING_ALIASES, PENDING_EXTENSIONS, lookup};

fn extern_fns() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/ffi");
    let mut names = Vec::new();
    for f in ["gl.rs", "glu.rs", "glu_entry.rs", "osmesa.rs", "osmesa_entry.rs"] {
        let src = std::fs::read_to_string(format!("{dir}/{f}")).unwrap();
        for line in src.lines().filter(|l| l.starts_with("pub ")) {
            // (A function-pointer type such as `pub type _GLUfuncptr = Option<unsafe extern "C" fn()>` has no name.)
            if let Some(rest) = line.split("extern \"C\" fn ").nth(1)
                && rest.starts_with(|c: char| c.is_alphanumeric() || c == '_')
            {
                names.push(rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect());
            }
        }
    }
    names
}

#[test]
fn every_extern_fn_is_in_the_table_and_every_name_resolves() {
    let fns = extern_fns();
    let missing: Vec<&String> = fns.iter().filter(|n| !EXPORTS.contains(&n.as_str())).collect();
    assert!(missing.is_empty(), "extern \"C\" functions missing from src/api.table: {missing:?}");
    let unresolved: Vec<&&str> = EXPORTS.iter().filter(|n| lookup(n).is_none()).collect();
    assert!(unresolved.is_empty(), "names GetProcAddress does not resolve: {unresolved:?}");
    assert_eq!(fns.len(), EXPORTS.len(), "the table names a function twice, or one that is not exported");
    assert!(lookup("glNoSuchFunction").is_none());
}

/// GLUT's entry points: every `extern "C"` function of ffi/glut_entry.rs is in its own table (glutGetProcAddress
/// resolves it), none is in OSMesaGetProcAddress's, and CONFORMANCE.md has a row for each.
#[test]
fn glut_entry_points_are_listed() {
    use softgl::ffi::glut_entry::{GLUT_EXPORTS, lookup as glut_lookup};
    let src = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/ffi/glut_entry.rs")).unwrap();
    let fns: Vec<String> = src
        .lines()
        .filter_map(|l| l.split("extern \"C\" fn ").nth(1))
        .map(|r| r.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect())
        .collect();
    assert_eq!(fns.len(), GLUT_EXPORTS.len());
    assert!(fns.iter().all(|n| GLUT_EXPORTS.contains(&n.as_str()) && glut_lookup(n).is_some()));
    assert!(fns.iter().all(|n| lookup(n).is_none()), "a GLUT name in OSMesaGetProcAddress's table");
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/CONFORMANCE.md")).unwrap();
    let missing: Vec<&String> = fns.iter().filter(|n| !doc.contains(&format!("| `{n}` |"))).collect();
    assert!(missing.is_empty(), "CONFORMANCE.md has no row for {missing:?}");
    // The font handles of freeglut's Unix header are exported data.
    for f in ["glutStrokeRoman", "glutBitmap8By13", "glutBitmapHelvetica18"] {
        assert!(glut_lookup(f).is_none(), "{f} is data, not a function");
    }
}

#[path = "../build/pattern.rs"]
mod pattern;
use pattern::expand;

#[test]
fn conformance_lists_every_export() {
    assert_eq!(expand("glRect{s,i}[v]"), ["glRects", "glRectsv", "glRecti", "glRectiv"]);
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/CONFORMANCE.md")).unwrap();
    let rows: Vec<String> = doc
        .lines()
        .filter_map(|l| l.strip_prefix("| `")?.split_once("` |").map(|(name, _)| name.to_string()))
        .flat_map(|p| expand(&p))
        .collect();
    let missing: Vec<&&str> = EXPORTS.iter().filter(|n| !rows.iter().any(|r| r == *n)).collect();
    assert!(missing.is_empty(), "CONFORMANCE.md has no row for {missing:?}");
}

#[path = "../build/mesa.rs"]
mod mesa;
use mesa::Mesa;

fn mesa() -> Mesa {
    Mesa::read(concat!(env!("CARGO_MANIFEST_DIR"), "/build/mesa_api.txt"))
}

/// The entry points of Mesa's libOSMesa and libGLU (build/mesa_api.txt) that softgl does not export yet. The list
/// can only shrink: the test fails on a missing name not listed here, and on a listed name that is exported.
const STILL_MISSING: &[&str] = &[];

/// Every GL 1.0-1.5 entry point of Mesa's libOSMesa, every ARB/EXT name of one (the aliases and EXT_vertex_array's
/// pointer functions: 127), every GLU 1.3 entry point of Mesa's libGLU and every OSMesa entry point.
fn mesa_names(m: &Mesa) -> Vec<&str> {
    let mut v: Vec<&str> = m.gl.iter().map(|g| g.0.as_str()).collect();
    v.extend(m.aliases.iter().map(|a| a.0.as_str()));
    v.extend(m.extfns.iter().map(|a| a.0.as_str()));
    v.extend(m.glu.iter().map(String::as_str));
    v.extend(m.osmesa.iter().map(String::as_str));
    v
}

#[test]
fn every_entry_point_of_mesa_is_exported_but_those_still_missing() {
    let m = mesa();
    // The list as scripts/mesa_api.py wrote it from Mesa 22.3.6 and Mesa GLU 9.0.2.
    assert_eq!((m.gl.len(), m.aliases.len() + m.extfns.len(), m.glu.len(), m.osmesa.len()), (484, 127, 59, 13));
    let names = mesa_names(&m);
    let missing: Vec<&str> = names.iter().copied().filter(|n| !EXPORTS.contains(n)).collect();
    let unlisted: Vec<&&str> = missing.iter().filter(|n| !STILL_MISSING.contains(n)).collect();
    assert!(unlisted.is_empty(), "not exported: {unlisted:?}");
    let done: Vec<&&str> = STILL_MISSING.iter().filter(|n| !missing.contains(n)).collect();
    assert!(done.is_empty(), "exported now, or not Mesa's: remove from STILL_MISSING: {done:?}");
    // Besides the list and the extensions' entry points (glLockArraysEXT, ...), softgl exports one GL 2.0 function,
    // which Mesa's libOSMesa exports too.
    let extra: Vec<&str> =
        EXPORTS.iter().copied().filter(|n| !names.contains(n) && m.extension_of(n).is_none()).collect();
    assert_eq!(extra, ["glBlendEquationSeparate"], "exported by softgl beyond Mesa's GL 1.0-1.5 and GLU 1.3");
}

/// CONFORMANCE.md's rows with status `missing` name exactly the entry points STILL_MISSING names.
#[test]
fn conformance_says_what_is_missing() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/CONFORMANCE.md")).unwrap();
    let mut rows: Vec<String> = doc
        .lines()
        .filter_map(|l| l.strip_prefix("| `")?.split_once("` | missing |").map(|(name, _)| name.to_string()))
        .flat_map(|p| expand(&p))
        .collect();
    let mut listed: Vec<String> = STILL_MISSING.iter().map(|s| s.to_string()).collect();
    rows.sort();
    listed.sort();
    let only_doc: Vec<&String> = rows.iter().filter(|r| !listed.contains(r)).collect();
    let only_list: Vec<&String> = listed.iter().filter(|r| !rows.contains(r)).collect();
    assert!(
        only_doc.is_empty() && only_list.is_empty(),
        "CONFORMANCE.md says missing: {only_doc:?}; STILL_MISSING also: {only_list:?}"
    );
}

#[test]
fn aliases_wait_only_for_their_target() {
    let m = mesa();
    for (alias, target) in PENDING_ALIASES {
        assert!(!EXPORTS.contains(target), "{alias} waits for {target}, which is exported");
        assert!(STILL_MISSING.contains(target), "{alias} waits for {target}, which is not in STILL_MISSING");
    }
    // Every alias of Mesa's whose target is exported is exported too (an alias row for each).
    for (alias, target, _) in &m.aliases {
        assert_eq!(EXPORTS.contains(&alias.as_str()), EXPORTS.contains(&target.as_str()), "{alias} and {target}");
    }
}

#[test]
fn extensions_listed_have_every_entry_point() {
    let m = mesa();
    let listed = EXTENSIONS.to_str().unwrap();
    assert_eq!(softgl::EXTENSIONS_STRING, EXTENSIONS);
    for x in listed.split(' ') {
        let missing: Vec<&String> = m.entry_points(x).iter().filter(|n| !EXPORTS.contains(&n.as_str())).collect();
        assert!(missing.is_empty(), "GL_EXTENSIONS lists {x}, whose {missing:?} softgl does not export");
        assert!(!PENDING_EXTENSIONS.iter().any(|p| p.0 == x));
    }
    for (x, n) in PENDING_EXTENSIONS {
        assert!(!listed.split(' ').any(|l| l == *x) && !EXPORTS.contains(n), "{x} waits for {n}");
    }
    // The extensions of the names programs call are listed: the ARB/EXT names' extensions.
    for x in [
        "GL_ARB_multitexture",
        "GL_EXT_texture_object",
        "GL_EXT_texture3D",
        "GL_EXT_blend_color",
        "GL_EXT_blend_minmax",
        "GL_EXT_blend_func_separate",
        "GL_EXT_fog_coord",
        "GL_EXT_secondary_color",
        "GL_ARB_point_parameters",
        "GL_EXT_multi_draw_arrays",
        "GL_ARB_vertex_buffer_object",
        "GL_EXT_draw_range_elements",
        "GL_EXT_vertex_array",
        "GL_EXT_compiled_vertex_array",
    ] {
        assert!(listed.split(' ').any(|l| l == x), "{x} is not listed");
    }
}

/// The names the built library really exports (`nm -D` of target/<profile>/deps/libsoftgl.so, which `cargo test`
/// builds for the integration tests), against the table's.
#[test]
fn the_cdylib_exports_the_table() {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let lib = [deps.to_path_buf(), deps.parent().unwrap().to_path_buf()]
        .into_iter()
        .map(|d| d.join("libsoftgl.so"))
        .find(|p| p.exists())
        .expect("libsoftgl.so next to the test (crate-type cdylib)");
    let out = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&lib).output().expect("run nm");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let syms: Vec<&str> = text.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
    let absent: Vec<&&str> = EXPORTS.iter().filter(|n| !syms.contains(n)).collect();
    assert!(absent.is_empty(), "{} does not export {absent:?}", lib.display());
    // GLUT's functions are in their own table, and its nine font handles are data.
    use softgl::ffi::glut_entry::GLUT_EXPORTS;
    let fonts = ["glutStrokeRoman", "glutStrokeMonoRoman", "glutBitmap9By15", "glutBitmap8By13"];
    let fonts2 = ["glutBitmapTimesRoman10", "glutBitmapTimesRoman24", "glutBitmapHelvetica10"];
    let fonts3 = ["glutBitmapHelvetica12", "glutBitmapHelvetica18"];
    let data: Vec<&str> = fonts.into_iter().chain(fonts2).chain(fonts3).collect();
    let absent: Vec<&&str> = GLUT_EXPORTS.iter().chain(&data).filter(|n| !syms.contains(n)).collect();
    assert!(absent.is_empty(), "{} does not export {absent:?}", lib.display());
    let api: Vec<&&str> = syms
        .iter()
        .filter(|s| s.starts_with("gl") || s.starts_with("OSMesa"))
        .filter(|s| !EXPORTS.contains(s) && !GLUT_EXPORTS.contains(s) && !data.contains(s))
        .collect();
    assert!(api.is_empty(), "exported but not in the table: {api:?}");
}

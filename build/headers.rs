//! The layout of `include/GL/gl.h` and `include/GL/glext.h`, as Mesa's headers lay out theirs: gl.h declares the
//! GL 1.0–1.3 constants and prototypes (1.2's, the imaging subset's and 1.3's with their PFNGL…PROC typedefs) and
//! GL_ARB_multitexture's, then includes glext.h, which declares GL 1.4 and 1.5 and the extensions, their PFNGL…PROC
//! typedefs always and their prototypes only under GL_GLEXT_PROTOTYPES.
//!
//! The prototypes (with their doc comments) are cbindgen's, of the entry points of `src/ffi/gl.rs`, placed in the
//! block of Mesa's headers that declares them (`build/mesa_api.txt`, in its order): a block holds only what softgl
//! exports, and an entry point Mesa's headers do not declare goes to glext.h's last block. The constants are those
//! of Mesa's blocks, with Mesa's values (a constant of `src/enums.rs` must have the same value, or the build fails),
//! then the other constants of `src/enums.rs`.

use super::api::mesa::Mesa;
use std::collections::HashMap;
use std::fmt::Write as _;

/// One prototype of cbindgen's output: its doc comment (as cbindgen writes it, possibly empty), return type and
/// parameter list.
struct Proto {
    doc: String,
    ret: String,
    params: String,
}

/// cbindgen's declarations by name: each is an optional `/** ... */` comment, then `GLAPI`, the return type, the
/// name and the parameters up to `);`, spread over lines.
fn prototypes(cbindgen: &str) -> (Vec<String>, HashMap<String, Proto>) {
    let (mut order, mut map) = (Vec::new(), HashMap::new());
    let (mut doc, mut decl) = (String::new(), String::new());
    let mut in_doc = false;
    for line in cbindgen.lines() {
        let l = line.trim();
        if in_doc || l.starts_with("/**") {
            doc.push_str(line);
            doc.push('\n');
            in_doc = !l.ends_with("*/");
            continue;
        }
        if decl.is_empty() && !l.starts_with("GLAPI") {
            if !l.is_empty() && !l.starts_with('#') && !l.starts_with("//") && !l.starts_with("extern") && l != "}" {
                panic!("headers: cannot read cbindgen's line {line}");
            }
            doc.clear();
            continue;
        }
        decl.push_str(l);
        decl.push(' ');
        if l.ends_with(';') {
            let d = decl.trim().trim_start_matches("GLAPI").trim().trim_end_matches(';').trim().to_string();
            let open = d.find('(').expect("a prototype's parameters");
            let head = d[..open].trim_end();
            let name_at = head.rfind(|c: char| !(c.is_alphanumeric() || c == '_')).map_or(0, |i| i + 1);
            let name = head[name_at..].to_string();
            let ret = head[..name_at].trim().to_string();
            let params = d[open + 1..d.rfind(')').expect("a closing parenthesis")].trim().to_string();
            order.push(name.clone());
            map.insert(name, Proto { doc: std::mem::take(&mut doc), ret, params });
            decl.clear();
        }
    }
    (order, map)
}

/// `const GLubyte *` + `glGetString` -> `const GLubyte *GLAPIENTRY glGetString` (a space unless a pointer).
fn joined(ret: &str, mid: &str) -> String {
    if ret.ends_with('*') { format!("{ret}{mid}") } else { format!("{ret} {mid}") }
}

fn prototype(s: &mut String, name: &str, p: &Proto) {
    s.push_str(&p.doc);
    writeln!(s, "GLAPI {}({});\n", joined(&p.ret, &format!("GLAPIENTRY {name}")), p.params).unwrap();
}

fn pfn(s: &mut String, name: &str, p: &Proto) {
    writeln!(s, "typedef {} ({});", joined(&p.ret, &format!("(APIENTRYP PFN{}PROC)", name.to_uppercase())), p.params)
        .unwrap();
}

/// The constants of `src/enums.rs`: (name, value as written).
fn enums(text: &str) -> Vec<(String, String)> {
    text.lines()
        .filter_map(|l| {
            let rest = l.strip_prefix("pub const ")?;
            let (name, value) = rest.split_once(": u32 = ")?;
            Some((name.to_string(), value.trim_end_matches(';').to_string()))
        })
        .collect()
}

fn number(v: &str) -> u64 {
    match v.strip_prefix("0x").or_else(|| v.strip_prefix("0X")) {
        Some(h) => u64::from_str_radix(&h.replace('_', ""), 16),
        None => v.replace('_', "").parse(),
    }
    .unwrap_or_else(|e| panic!("headers: the constant value {v}: {e}"))
}

const CPP_OPEN: &str = "#ifdef __cplusplus\nextern \"C\" {\n#endif\n";
const CPP_CLOSE: &str = "#ifdef __cplusplus\n}\n#endif\n";

/// gl.h and glext.h: `preamble` goes after gl.h's guard (types and calling-convention macros), `cbindgen` is
/// cbindgen's output for `src/ffi/gl.rs` alone, `enums_rs` the text of `src/enums.rs`.
pub fn gl_headers(notice: &str, preamble: &str, cbindgen: &str, enums_rs: &str, mesa: &Mesa) -> (String, String) {
    let (order, protos) = prototypes(cbindgen);
    let ours = enums(enums_rs);
    for (name, value) in &ours {
        if let Some((_, v, b)) = mesa.enums.iter().find(|e| &e.0 == name) {
            assert_eq!(number(value), number(v), "src/enums.rs: {name} = {value}, but Mesa's {b} says {v}");
        }
    }
    let mut placed: Vec<&str> = Vec::new();
    let mut block = |s: &mut String, b: &str, names: &[&str], guarded: bool, typedefs: bool| {
        writeln!(s, "\n/* ----- {b} */\n").unwrap();
        for (n, v, _) in mesa.enums.iter().filter(|e| e.2 == b) {
            writeln!(s, "#define {n} {v}").unwrap();
        }
        let here: Vec<&str> = names.iter().copied().filter(|n| protos.contains_key(*n)).collect();
        placed.extend(here.iter().map(|n| order.iter().find(|o| o == n).unwrap().as_str()));
        if here.is_empty() {
            return;
        }
        s.push('\n');
        if typedefs {
            for n in &here {
                pfn(s, n, &protos[*n]);
            }
            s.push('\n');
        }
        if guarded {
            s.push_str("#ifdef GL_GLEXT_PROTOTYPES\n");
        }
        for n in &here {
            prototype(s, n, &protos[*n]);
        }
        if guarded {
            s.push_str("#endif /* GL_GLEXT_PROTOTYPES */\n");
        }
    };
    let core = |b: &str| mesa.gl.iter().filter(|g| g.1 == b).map(|g| g.0.as_str()).collect::<Vec<_>>();

    let mut gl = String::new();
    writeln!(gl, "{notice}\n\n#ifndef __gl_h_\n#define __gl_h_\n\n#include <stddef.h>\n{preamble}").unwrap();
    gl.push_str("#define GL_VERSION_1_1 1\n#define GL_VERSION_1_2 1\n#define GL_VERSION_1_3 1\n");
    gl.push_str("#define GL_ARB_imaging 1\n\n");
    gl.push_str(CPP_OPEN);
    block(&mut gl, "GL_VERSION_1_1", &core("GL_VERSION_1_1"), false, false);
    for b in ["GL_VERSION_1_2", "GL_ARB_imaging", "GL_VERSION_1_3"] {
        block(&mut gl, b, &core(b), false, true);
    }
    let ext_names = |x: &str| mesa.entry_points(x).iter().map(String::as_str).collect::<Vec<_>>();
    gl.push_str("\n#ifndef GL_ARB_multitexture\n#define GL_ARB_multitexture 1\n");
    block(&mut gl, "GL_ARB_multitexture", &ext_names("GL_ARB_multitexture"), false, true);
    gl.push_str("#endif /* GL_ARB_multitexture */\n\n");
    gl.push_str(CPP_CLOSE);
    // As Mesa's gl.h: GL_GLEXT_LEGACY keeps glext.h out.
    gl.push_str("\n#if !defined(GL_GLEXT_LEGACY)\n#include <GL/glext.h>\n#endif\n\n#endif /* __gl_h_ */\n");

    let mut ext = String::new();
    writeln!(ext, "{notice}\n\n#ifndef __glext_h_\n#define __glext_h_ 1\n").unwrap();
    ext.push_str("/* The types and calling-convention macros (gl.h includes this header after defining them). */\n");
    ext.push_str("#include <GL/gl.h>\n\n");
    ext.push_str(CPP_OPEN);
    for b in ["GL_VERSION_1_4", "GL_VERSION_1_5"] {
        writeln!(ext, "\n#ifndef {b}\n#define {b} 1").unwrap();
        block(&mut ext, b, &core(b), true, true);
        writeln!(ext, "#endif /* {b} */").unwrap();
    }
    for (x, _) in mesa.extensions.iter().filter(|e| e.0 != "GL_ARB_multitexture") {
        writeln!(ext, "\n#ifndef {x}\n#define {x} 1").unwrap();
        block(&mut ext, x, &ext_names(x), true, true);
        writeln!(ext, "#endif /* {x} */").unwrap();
    }
    ext.push_str("\n/* ----- softgl's other constants (of GL 2.0 and later, and extensions Mesa's headers name elsewhere) */\n\n");
    for (n, v) in ours.iter().filter(|(n, _)| !mesa.enums.iter().any(|e| &e.0 == n)) {
        writeln!(ext, "#define {n} {v}").unwrap();
    }
    let rest: Vec<&str> = order.iter().map(String::as_str).filter(|n| !placed.contains(n)).collect();
    if !rest.is_empty() {
        // (Of later GL versions: as glext.h declares them, with typedefs, prototypes under GL_GLEXT_PROTOTYPES.)
        ext.push_str("\n/* ----- softgl's other entry points */\n\n");
        for n in &rest {
            pfn(&mut ext, n, &protos[*n]);
        }
        ext.push_str("\n#ifdef GL_GLEXT_PROTOTYPES\n");
        for n in &rest {
            prototype(&mut ext, n, &protos[*n]);
        }
        ext.push_str("#endif /* GL_GLEXT_PROTOTYPES */\n");
    }
    ext.push('\n');
    ext.push_str(CPP_CLOSE);
    ext.push_str("\n#endif /* __glext_h_ */\n");
    (gl, ext)
}

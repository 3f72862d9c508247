//! The command table's promises: every `extern "C"` function of `src/ffi/` is in OSMesaGetProcAddress's table
//! (generated from `src/api.table`, which also generates them), every name in that table is exported, and CONFORMANCE.md has a row for each.

use softgl::ffi::procs::{EXPORTS, lookup};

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

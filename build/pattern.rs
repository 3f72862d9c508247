//! Brace patterns of entry-point names, shared by the table's `alias` rows (build/api.rs) and the check that
//! CONFORMANCE.md has a row for every export (tests/exports.rs).

/// The names a brace pattern stands for: `glColor{3,4}{b,s}[v]` is glColor3b, glColor3bv, glColor3s, ...
pub fn expand(pattern: &str) -> Vec<String> {
    let Some(open) = pattern.find(['{', '[']) else {
        return vec![pattern.to_string()];
    };
    let close = open + pattern[open..].find(['}', ']']).expect("a closing brace");
    let options: Vec<&str> = if pattern.as_bytes()[open] == b'[' {
        vec!["", &pattern[open + 1..close]]
    } else {
        pattern[open + 1..close].split(',').collect()
    };
    let rest = expand(&pattern[close + 1..]);
    options.iter().flat_map(|o| rest.iter().map(move |r| format!("{}{o}{r}", &pattern[..open]))).collect()
}

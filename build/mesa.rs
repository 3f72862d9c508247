//! `build/mesa_api.txt` (written by `scripts/mesa_api.py`, which says how): what Mesa 22.3.6's libOSMesa and Mesa
//! GLU 9.0.2's libGLU export and the constants of Mesa's headers, read by build/api.rs (aliases and extensions),
//! build.rs (the headers' layout) and tests/exports.rs (softgl's exports against them).

#![allow(dead_code)]

/// The list, row by row.
#[derive(Debug, Default)]
pub struct Mesa {
    /// GL 1.0–1.5 entry points and the header block declaring each (GL_VERSION_1_1 … GL_VERSION_1_5,
    /// GL_ARB_imaging), in the headers' order.
    pub gl: Vec<(String, String)>,
    /// Names exported at a GL 1.0–1.5 function's address: (alias, function, extension).
    pub aliases: Vec<(String, String, String)>,
    /// Other suffixed names of GL 1.0–1.5 functions, with their own signature: (name, extension).
    pub extfns: Vec<(String, String)>,
    /// Extensions and the entry points of their header block that libOSMesa exports.
    pub extensions: Vec<(String, Vec<String>)>,
    /// Constants: (name, value as written, block).
    pub enums: Vec<(String, String, String)>,
    pub glu: Vec<String>,
    pub osmesa: Vec<String>,
}

impl Mesa {
    pub fn parse(text: &str) -> Mesa {
        let mut m = Mesa::default();
        for line in text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
            let w: Vec<String> = line.split_whitespace().map(str::to_string).collect();
            match w[0].as_str() {
                "gl" => m.gl.push((w[1].clone(), w[2].clone())),
                "alias" => m.aliases.push((w[1].clone(), w[2].clone(), w[3].clone())),
                "extfn" => m.extfns.push((w[1].clone(), w[2].clone())),
                "ext" => m.extensions.push((w[1].clone(), w[2..].to_vec())),
                "enum" => m.enums.push((w[1].clone(), w[2].clone(), w[3].clone())),
                "glu" => m.glu.push(w[1].clone()),
                "osmesa" => m.osmesa.push(w[1].clone()),
                other => panic!("mesa_api.txt: unknown row kind {other}"),
            }
        }
        m
    }

    pub fn read(path: &str) -> Mesa {
        Mesa::parse(&std::fs::read_to_string(path).unwrap_or_else(|e| panic!("read {path}: {e}")))
    }

    /// The extension whose header block declares an extension entry point.
    pub fn extension_of(&self, name: &str) -> Option<&str> {
        self.aliases
            .iter()
            .find(|a| a.0 == name)
            .map(|a| a.2.as_str())
            .or_else(|| self.extfns.iter().find(|a| a.0 == name).map(|a| a.1.as_str()))
            .or_else(|| self.extensions.iter().find(|e| e.1.iter().any(|n| n == name)).map(|e| e.0.as_str()))
    }

    /// The entry points of an extension that libOSMesa exports (none for an extension the list does not know).
    pub fn entry_points(&self, extension: &str) -> &[String] {
        self.extensions.iter().find(|e| e.0 == extension).map_or(&[], |e| &e.1[..])
    }
}

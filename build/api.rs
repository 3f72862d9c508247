//! The command table (`src/api.table`) and what is generated from it: the GL entry points (`src/ffi/gl.rs`),
//! the recorded command type (`src/command.rs`), OSMesaGetProcAddress's table and GL_EXTENSIONS (`src/ffi/procs.rs`) and the fuzz
//! driver (`tests/fuzz/driver.rs`, run by `tests/fuzz.rs`). The outputs are plain Rust, committed, written only
//! when their content changes (CI checks them as it checks the headers), and cbindgen reads the entry points
//! from them.
//!
//! The table's rows (a row goes on over the indented lines after it; `#` starts a comment line; `///` lines are
//! the doc comment of the next `gl` or `family` row):
//!
//! ```text
//! ## Title                       a section of the entry points (a comment line in gl.rs)
//! command [begin] Name(T, ..) [dirty(PARTS)] => EXPR
//!     a recorded command: its payload types, what it leaves stale in the plan (`state::Dirty` parts joined by
//!     `|`, generated as `command::dirty::NAME` for the method that executes it; `capability` for glEnable), and
//!     how it executes (`ctx` is the context, a0, a1, .. the payload fields by reference); `begin` marks it legal
//!     between glBegin and glEnd
//! gl glName(p: CType, ..) [-> CType] => Name(..)
//!     an entry point that builds the command `Name` from its arguments (may use `?`; an error is the command's
//!     error, raised when it executes)
//! gl now glName(p: CType, ..) [-> CType] [where EXPR] => EXPR
//!     an entry point that runs at once, also while a display list is compiled (GL 1.5 §5.4): EXPR is its body;
//!     `where` as for `extern` rows
//! family glName[(p: CType, ..)] COUNTS TYPES [v] ARGS => Name(..V..)
//!     the type variants glName{COUNTS}{TYPES}[v] of one command, each taking the parameters in parentheses (if
//!     any) before the components: ARGS are the component names, {V} stands for
//!     the array of the components as given ([x, y] or the values read from `v`); a count `_4` means four
//!     components and no count in the names (the `v` variants' pointer is annotated with the count)
//! alias NAME = TARGET            (brace patterns of as many names, in the same order)
//! alias SUFFIX PATTERN ..
//!     extension names of entry points: each NAME (or each name the patterns give, with SUFFIX: ARB, EXT)
//!     exported as a function with TARGET's signature that calls it, anywhere in the table; each must be an alias
//!     Mesa's libOSMesa exports at TARGET's address (build/mesa_api.txt), and one whose TARGET no row declares
//!     is left out until it is (`procs::PENDING_ALIASES`)
//! extension GL_NAME
//!     an extension softgl implements: GL_EXTENSIONS (`procs::EXTENSIONS`, in the rows' order) lists it once every
//!     entry point of it that Mesa's libOSMesa exports (build/mesa_api.txt) is exported
//! extern module glName(p: CType, ..) [-> CType] [where EXPR] => BODY
//!     a GLU, OSMesa or GLUT entry point (module `glu`, `osmesa` or `glut`), generated into ffi/module_entry.rs
//!     with its doc
//!     comment: BODY calls the function of ffi/module.rs that does the work; `where EXPR` is a precondition beyond
//!     pointer sizes that a caller must meet (a Rust bool over the parameters and the fuzz driver `fz`): the
//!     driver draws again until it holds. GLUT's entry points are left out of OSMesaGetProcAddress's table and
//!     of the fuzz driver (glutMainLoop exits the process, and they call the program back); glut_entry.rs
//!     gets its own table for glutGetProcAddress
//! ```
//!
//! Every pointer parameter (and every OSMesaContext handle) carries a size annotation after its type, in
//! brackets; the generator refuses a pointer without one (and an annotation on anything else), and strips it
//! from the emitted signature. It says what the spec requires the caller to provide, which is what the fuzz
//! driver passes (never less; a larger size than it can allocate makes it draw the arguments again or pass NULL):
//!
//! ```text
//! p: *const GLfloat [4]                   4 elements of the pointee type (the largest count any pname takes)
//! p: *const GLint [EXPR]                  EXPR elements: a Rust expression over the other (scalar) parameters,
//!                                         by name with their C types, and the driver's size helpers
//!                                         (tests/fuzz/rt.rs); it is converted to i128, negative means 0
//! p: *mut c_void [bytes: EXPR]            EXPR bytes, e.g. [bytes: pack_bytes(width, height, format, r#type)]
//! p: *mut c_void [bytes: EXPR, bound]     as above, and the buffer stays in use after the call (OSMesaMakeCurrent
//!                                         binds it): the driver keeps it alive until it destroys the contexts
//! p: *const c_void [retained]             an address kept for later (a vertex array's pointer: an offset into
//!                                         a buffer object, or client memory the program keeps alive); the
//!                                         driver passes NULL or small offsets, which softgl reads only from
//!                                         buffer objects
//! p: *const *const c_void [offsets: EXPR] EXPR such addresses (glMultiDrawElements' index pointers)
//! p: *const c_char [cstr]                 a NUL-terminated string
//! p: *const c_int [zero-terminated]       a list of (key, value) pairs ended by a 0 key
//! c: OSMesaContext [context]              a context handle: a live one, a destroyed one's pointer, NULL, garbage
//! c: OSMesaContext [context: destroyed]   as above, and the context is gone after the call
//! q: *mut T [object: NEW/DELETE]          an object the entry point NEW returns and DELETE frees (a GLU quadric,
//!                                         tessellator, ...): NULL or a live one (the driver keeps those NEW
//!                                         returned and forgets those passed to DELETE, which it calls at a reset)
//! f: FnPtrType [callback]                 a callback (of a type that is not a pointer): NULL or a function that
//!                                         does nothing (`Fuzz::callback`)
//! ```

use std::fmt::Write as _;

#[path = "pattern.rs"]
mod pattern;
use pattern::expand;

#[path = "mesa.rs"]
pub mod mesa;
use mesa::Mesa;

#[derive(Debug)]
struct Command {
    name: String,
    begin: bool,
    fields: Vec<String>,
    exec: String,
    /// The `Dirty` parts it leaves stale (`|`-separated), "capability" for glEnable's, None for nothing.
    dirty: Option<String>,
}

#[derive(Debug)]
struct Entry {
    name: String,
    doc: Vec<String>,
    params: Vec<Param>,
    ret: Option<String>,
    /// Some(command) for a recorded entry point (the body builds it), None for one that runs at once.
    command: Option<String>,
    body: String,
    /// The fuzz driver's precondition (`where EXPR`), as for `extern` rows.
    guard: Option<String>,
}

/// A parameter: its name, its C type (as emitted) and, for a pointer or a context handle, the size annotation the
/// fuzz driver reads (the text between the brackets).
#[derive(Debug, Clone)]
struct Param {
    name: String,
    ty: String,
    size: Option<String>,
}

/// Whether a parameter type is a pointer (or a handle that is one) and so needs a size annotation.
fn is_pointer(ty: &str) -> bool {
    ty.starts_with('*') || ty == "OSMesaContext"
}

/// A hand-written entry point (`extern` row): its module, its signature as the table describes it, and the
/// precondition the fuzz driver must satisfy before calling it (`where EXPR`).
#[derive(Debug)]
struct Extern {
    module: String,
    name: String,
    doc: Vec<String>,
    params: Vec<Param>,
    ret: Option<String>,
    guard: Option<String>,
    /// The body of the generated entry point (a call of the hand-written function that does the work).
    body: String,
}

#[derive(Debug)]
enum Item {
    Section(String),
    Entry(Entry),
    /// An `alias` row's name and the entry point it forwards to, until `resolve_aliases` makes it an `Entry`
    /// (or drops it while its target is not in the table yet).
    Alias {
        name: String,
        target: String,
    },
}

#[derive(Debug, Default)]
struct Table {
    commands: Vec<Command>,
    items: Vec<Item>,
    /// Hand-written entry points.
    externs: Vec<Extern>,
    /// The `extension` rows: the extensions softgl implements, in GL_EXTENSIONS' order.
    extensions: Vec<String>,
    /// The `alias` rows whose target is not in the table yet (name, target).
    pending: Vec<(String, String)>,
}

/// The C type of a type suffix (GL 1.5 Table 2.2's letters).
fn c_type(suffix: &str) -> &'static str {
    match suffix {
        "b" => "GLbyte",
        "s" => "GLshort",
        "i" => "GLint",
        "f" => "GLfloat",
        "d" => "GLdouble",
        "ub" => "GLubyte",
        "us" => "GLushort",
        "ui" => "GLuint",
        _ => panic!("api.table: unknown type suffix {suffix}"),
    }
}

fn split_top(s: &str, sep: char) -> Vec<String> {
    let (mut depth, mut cur, mut out) = (0i32, String::new(), Vec::new());
    for ch in s.chars() {
        match ch {
            '(' | '[' | '<' | '{' => depth += 1,
            ')' | ']' | '>' | '}' => depth -= 1,
            _ => {}
        }
        if ch == sep && depth == 0 {
            out.push(cur.trim().to_string());
            cur.clear();
        } else {
            cur.push(ch);
        }
    }
    if !cur.trim().is_empty() {
        out.push(cur.trim().to_string());
    }
    out
}

/// `name(a: T, b: *const U [4]) -> R` into its parts; a pointer parameter without a size annotation (or an
/// annotation on a parameter that is not a pointer) is an error.
fn signature(s: &str) -> (String, Vec<Param>, Option<String>) {
    let open = s.find('(').unwrap_or_else(|| panic!("api.table: no parameter list in {s}"));
    let close = s.rfind(')').expect("closing parenthesis");
    let name = s[..open].trim().to_string();
    let params = split_top(&s[open + 1..close], ',')
        .into_iter()
        .map(|p| {
            let (n, t) = p.split_once(':').unwrap_or_else(|| panic!("api.table: parameter {p} of {name}"));
            let (ty, size) = match t.split_once('[') {
                Some((ty, a)) => {
                    let a =
                        a.trim().strip_suffix(']').unwrap_or_else(|| panic!("api.table: unclosed [ in {p} of {name}"));
                    (ty.trim().to_string(), Some(a.trim().to_string()))
                }
                None => (t.trim().to_string(), None),
            };
            match (is_pointer(&ty), &size) {
                (true, None) => panic!("api.table: the pointer parameter {p} of {name} has no size annotation"),
                (false, Some(a)) if a != "callback" => {
                    panic!("api.table: a size annotation on {p} of {name}, which is not a pointer")
                }
                _ => {}
            }
            Param { name: n.trim().to_string(), ty, size }
        })
        .collect();
    let ret = s[close + 1..].trim().strip_prefix("->").map(|r| r.trim().to_string());
    (name, params, ret)
}

/// The command an entry point's body builds: the identifier it starts with.
fn command_of(body: &str) -> String {
    body.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect()
}

fn parse(text: &str) -> Table {
    // Join continuation lines onto their row.
    let mut rows: Vec<String> = Vec::new();
    for line in text.lines() {
        if line.trim().is_empty() || (line.starts_with('#') && !line.starts_with("##")) {
            continue;
        }
        if line.starts_with(char::is_whitespace) {
            let last = rows.last_mut().expect("api.table: a continuation line before any row");
            last.push('\n');
            last.push_str(line);
        } else {
            rows.push(line.to_string());
        }
    }
    let mut t = Table::default();
    let mut doc: Vec<String> = Vec::new();
    for row in rows {
        if let Some(d) = row.strip_prefix("///") {
            doc.push(d.strip_prefix(' ').unwrap_or(d).to_string());
            continue;
        }
        let (head, expr) = match row.split_once("=>") {
            Some((h, e)) => (h.trim().to_string(), e.trim().to_string()),
            None => (row.trim().to_string(), String::new()),
        };
        if let Some(title) = head.strip_prefix("##") {
            t.items.push(Item::Section(title.trim().to_string()));
        } else if let Some(rest) = head.strip_prefix("command ") {
            let (begin, rest) = match rest.strip_prefix("begin ") {
                Some(r) => (true, r),
                None => (false, rest),
            };
            let (rest, dirty) = match rest.rfind(" dirty(") {
                Some(i) => {
                    let d = rest[i + " dirty(".len()..].trim().strip_suffix(')').expect("dirty(...) closes");
                    (&rest[..i], Some(d.to_string()))
                }
                None => (rest, None),
            };
            let (name, fields) = match rest.find('(') {
                Some(i) => (rest[..i].trim().to_string(), split_top(&rest[i + 1..rest.rfind(')').unwrap()], ',')),
                None => (rest.trim().to_string(), Vec::new()),
            };
            t.commands.push(Command { name, begin, fields, exec: expr, dirty });
        } else if let Some(rest) = head.strip_prefix("gl ") {
            let (now, rest) = match rest.strip_prefix("now ") {
                Some(r) => (true, r),
                None => (false, rest),
            };
            let (rest, guard) = match rest.split_once(" where ") {
                Some((s, g)) => (s, Some(g.trim().to_string())),
                None => (rest, None),
            };
            let (name, params, ret) = signature(rest);
            let command = (!now).then(|| command_of(&expr));
            let doc = std::mem::take(&mut doc);
            t.items.push(Item::Entry(Entry { name, doc, params, ret, command, body: expr, guard }));
        } else if let Some(rest) = head.strip_prefix("alias ") {
            // `alias NAME = TARGET` (NAME and TARGET brace patterns of the same names in the same order), or
            // `alias SUFFIX PATTERN..`: each name the patterns give, under that name with SUFFIX. Resolved after
            // the whole table is read (`resolve_aliases`).
            let pairs: Vec<(String, String)> = match rest.split_once('=') {
                Some((names, targets)) => {
                    let names: Vec<String> = names.split_whitespace().flat_map(expand).collect();
                    let targets: Vec<String> = targets.split_whitespace().flat_map(expand).collect();
                    assert_eq!(names.len(), targets.len(), "api.table: alias {rest}: as many names as targets");
                    names.into_iter().zip(targets).collect()
                }
                None => {
                    let mut words = rest.split_whitespace();
                    let suffix = words.next().expect("api.table: alias SUFFIX NAMES");
                    words.flat_map(expand).map(|t| (format!("{t}{suffix}"), t)).collect()
                }
            };
            for (name, target) in pairs {
                t.items.push(Item::Alias { name, target });
            }
        } else if let Some(rest) = head.strip_prefix("extension ") {
            t.extensions.push(rest.trim().to_string());
        } else if let Some(rest) = head.strip_prefix("family ") {
            // `glName(p: CType, ..)`: parameters that come before the components (glMultiTexCoord's target).
            let name_end = rest.find(char::is_whitespace).unwrap_or(rest.len());
            let (lead, rest) = match rest[..name_end].find('(') {
                Some(open) => {
                    let close = rest.find(')').expect("api.table: family parameters");
                    let (_, lead, _) = signature(&rest[..=close]);
                    (lead, format!("{}{}", &rest[..open], &rest[close + 1..]))
                }
                None => (Vec::new(), rest.to_string()),
            };
            let words: Vec<&str> = rest.split_whitespace().collect();
            let (base, counts, types) = (words[0], words[1], words[2]);
            let (vector, args) = if words[3] == "v" { (true, words[4]) } else { (false, words[3]) };
            let args: Vec<&str> = args.split(',').collect();
            let doc = std::mem::take(&mut doc);
            for n in counts.split(',') {
                // `_4`: four components, no count in the name (glRect).
                let (count, n) = match n.strip_prefix('_') {
                    Some(c) => (c.parse::<usize>().expect("family count"), ""),
                    None => (n.parse().expect("family count"), n),
                };
                for ty in types.split(',') {
                    let ct = c_type(ty);
                    let name = format!("{base}{n}{ty}");
                    let comps: Vec<String> = args[..count].iter().map(|a| a.to_string()).collect();
                    let sub =
                        |s: &str| s.replace("{name}", &name).replace("{n}", n).replace("{args}", &comps.join(", "));
                    let d: Vec<String> = doc.iter().map(|l| sub(l)).collect();
                    let n = &count.to_string();
                    let params = lead
                        .iter()
                        .cloned()
                        .chain(comps.iter().map(|a| Param { name: a.clone(), ty: ct.to_string(), size: None }))
                        .collect();
                    let body = expr.replace("{V}", &format!("[{}]", comps.join(", ")));
                    let command = Some(command_of(&expr));
                    t.items.push(Item::Entry(Entry {
                        name: name.clone(),
                        doc: d.clone(),
                        params,
                        ret: None,
                        command: command.clone(),
                        body,
                        guard: None,
                    }));
                    if vector {
                        let vname = format!("{name}v");
                        let vdoc = vec![
                            format!(
                                "{vname}: as {name}, from `v`, which must hold {n} value{} (null: GL_INVALID_VALUE).",
                                if count == 1 { "" } else { "s" }
                            ),
                            String::new(),
                            "# Safety".to_string(),
                            format!("`v` must be null or point to {n} readable values."),
                        ];
                        let read = format!("unsafe {{ read_array::<{ct}, {n}>(v) }}?");
                        t.items.push(Item::Entry(Entry {
                            name: vname,
                            doc: vdoc,
                            params: lead
                                .iter()
                                .cloned()
                                .chain([Param {
                                    name: "v".to_string(),
                                    ty: format!("*const {ct}"),
                                    size: Some(n.clone()),
                                }])
                                .collect(),
                            ret: None,
                            command,
                            body: expr.replace("{V}", &read),
                            guard: None,
                        }));
                    }
                }
            }
        } else if let Some(rest) = head.strip_prefix("extern ") {
            let (module, sig) = rest.split_once(' ').expect("extern module name");
            let (sig, guard) = match sig.split_once(" where ") {
                Some((s, g)) => (s, Some(g.trim().to_string())),
                None => (sig, None),
            };
            let (name, params, ret) = signature(sig.trim());
            let doc = std::mem::take(&mut doc);
            t.externs.push(Extern { module: module.trim().to_string(), name, doc, params, ret, guard, body: expr });
        } else {
            panic!("api.table: cannot read the row {row}");
        }
    }
    t
}

/// Turns each `alias` row into an entry point that calls its target with the target's signature, where the target
/// is in the table; the others wait in `Table::pending` (tests/exports.rs reports them). An alias must be one that
/// Mesa's libOSMesa exports at its target's address (build/mesa_api.txt), and its name no other row's.
fn resolve_aliases(t: &mut Table, mesa: &Mesa) {
    let items = std::mem::take(&mut t.items);
    let declared: Vec<String> = items
        .iter()
        .filter_map(|i| match i {
            Item::Entry(e) => Some(e.name.clone()),
            _ => None,
        })
        .collect();
    let mut aliased: Vec<String> = Vec::new();
    for item in items {
        let Item::Alias { name, target } = item else {
            t.items.push(item);
            continue;
        };
        // The same alias written twice (in two sections, by two branches) is one.
        if aliased.contains(&name) {
            continue;
        }
        aliased.push(name.clone());
        let Some((_, _, ext)) = mesa.aliases.iter().find(|a| a.0 == name && a.1 == target) else {
            panic!("api.table: alias {name} = {target}: Mesa's libOSMesa exports no such alias (build/mesa_api.txt)")
        };
        assert!(!declared.contains(&name), "api.table: {name} is both an alias and an entry point");
        let Some(e) = t.items.iter().find_map(|i| match i {
            Item::Entry(e) if e.name == target => Some(e),
            _ => None,
        }) else {
            t.pending.push((name, target));
            continue;
        };
        let args: Vec<&str> = e.params.iter().map(|p| p.name.as_str()).collect();
        let mut doc =
            vec![format!("{name} ({ext}): {target} under its extension name, which Mesa's libOSMesa exports too.")];
        if e.params.iter().any(|p| p.ty.starts_with('*')) {
            doc.extend([String::new(), "# Safety".to_string(), format!("As {target}'s.")]);
        }
        let alias = Entry {
            doc,
            name,
            params: e.params.clone(),
            ret: e.ret.clone(),
            command: None,
            body: format!("unsafe {{ {target}({}) }}", args.join(", ")),
            guard: e.guard.clone(),
        };
        t.items.push(Item::Entry(alias));
    }
    let mut seen = std::collections::HashSet::new();
    for i in &t.items {
        if let Item::Entry(e) = i {
            assert!(seen.insert(e.name.clone()), "api.table: {} is declared twice", e.name);
        }
    }
}

const NOTICE: &str = "Generated by build.rs from src/api.table: do not edit; change the table.";

fn gl_rs(t: &Table) -> String {
    let mut s = String::new();
    writeln!(s, "//! The GL entry points (`<GL/gl.h>`). {NOTICE}").unwrap();
    s.push_str(
        "//!\n//! A recorded entry point decodes its arguments into a `Command` and submits it (`ffi::submit`): executed at\n\
         //! once, or put in the display list being compiled; one that runs at once (GL 1.5 §5.4) calls the core\n\
         //! directly. See `ffi/mod.rs` for the rules they share; the links go to the Khronos reference pages.\n\n",
    );
    s.push_str("#![allow(non_snake_case, unused_unsafe, clippy::missing_safety_doc, clippy::too_many_arguments)]\n\n");
    s.push_str("use super::convert::*;\nuse super::types::*;\nuse super::*;\nuse crate::command::Command;\n");
    s.push_str("use crate::enums::*;\nuse crate::error::GlError;\nuse crate::state::lighting::*;\nuse crate::state::*;\nuse crate::context::lists::ListMode;\nuse crate::state::arrays::ArrayKind;\nuse glam::{DMat4, DVec3, DVec4, Mat4, Vec3, Vec4};\n");
    s.push_str("use libc::c_void;\n");
    for (k, item) in t.items.iter().enumerate() {
        match item {
            // A section of hand-written entry points only (GLU's, OSMesa's) has no line here.
            Item::Section(_) if !matches!(t.items.get(k + 1), Some(Item::Entry(_))) => {}
            Item::Alias { .. } => unreachable!("resolve_aliases leaves no alias rows"),
            Item::Section(title) => {
                let line = format!("// ----- {title} ");
                writeln!(s, "\n{line}{}", "-".repeat(118usize.saturating_sub(line.chars().count()))).unwrap();
            }
            Item::Entry(e) => {
                let unsafe_ = e.params.iter().any(|p| p.ty.starts_with('*'));
                entry_header(&mut s, &e.doc, &e.name, &e.params, &e.ret, unsafe_);
                match &e.command {
                    Some(c) => {
                        let cmd = t
                            .commands
                            .iter()
                            .find(|k| &k.name == c)
                            .unwrap_or_else(|| panic!("api.table: {} builds the unknown command {c}", e.name));
                        // Recorded: the command's value; executed at once: its arguments bound to a0, a1, .. and the
                        // command's execution, with no Command built in between.
                        let rest = e.body[c.len()..].trim();
                        let args = match rest.strip_prefix('(').and_then(|r| r.strip_suffix(')')) {
                            Some(inner) => split_top(inner, ','),
                            None => Vec::new(),
                        };
                        let binds: String = args
                            .iter()
                            .zip(&cmd.fields)
                            .enumerate()
                            .map(|(i, (a, ty))| match ty.strip_prefix("Box<").and_then(|t| t.strip_suffix('>')) {
                                // A boxed payload is not boxed to execute at once: `Box::new(v)` binds &&v (the
                                // execution reads **a0), another boxed value binds as a reference to its contents.
                                Some(inner) => match a.strip_prefix("Box::new(").and_then(|v| v.strip_suffix(')')) {
                                    Some(v) => format!("let a{i}: &&{inner} = &&({v}); "),
                                    None => format!("let a{i}: &{inner} = &({a}); "),
                                },
                                None => format!("let a{i}: &{ty} = &({a}); "),
                            })
                            .collect();
                        writeln!(
                            s,
                            "    submit::<{}>(|| Ok(Command::{}), |ctx| {{ {binds}{} }})",
                            cmd.begin,
                            indent(&e.body),
                            cmd.exec
                        )
                        .unwrap();
                    }
                    None => writeln!(s, "    {}", indent(&e.body)).unwrap(),
                }
                s.push_str("}\n");
            }
        }
    }
    s
}

/// Continuation lines of a table expression, indented as the body of a function.
fn indent(body: &str) -> String {
    let lines: Vec<&str> = body.lines().collect();
    let common =
        lines[1..].iter().filter(|l| !l.trim().is_empty()).map(|l| l.len() - l.trim_start().len()).min().unwrap_or(0);
    let mut out = lines[0].to_string();
    for l in &lines[1..] {
        out.push('\n');
        if !l.trim().is_empty() {
            out.push_str("    ");
            out.push_str(&l[common.min(l.len())..]);
        }
    }
    out
}

fn command_rs(t: &Table) -> String {
    let mut s = String::new();
    writeln!(
        s,
        "//! The recorded commands: one variant per GL command that a display list records (GL 1.5 §5.4). {NOTICE}"
    )
    .unwrap();
    s.push_str(
        "//!\n//! The C entry points build these from their decoded arguments; `Context::submit` executes one or puts it\n\
         //! in the list being compiled, and `glCallList` executes a list's commands in order.\n\n",
    );
    s.push_str("#![allow(missing_docs)]\n\n");
    s.push_str("use crate::context::Context;\nuse crate::error::GlError;\nuse crate::state::lighting::*;\nuse crate::state::*;\n");
    s.push_str("use glam::{DVec3, DVec4, Vec3, Vec4};\n\n");
    s.push_str("/// A GL command with its arguments decoded, as executed or recorded in a display list.\n");
    s.push_str("///\n/// ```\n/// use glam::DVec3;\n/// use softgl::command::Command;\n/// use softgl::{Context, ContextConfig};\n");
    s.push_str("/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);\n");
    s.push_str("/// let cmd = Command::Translate(DVec3::new(1.0, 2.0, 3.0));\n/// assert!(!cmd.begin_ok()); // illegal between glBegin and glEnd\n");
    s.push_str(
        "/// ctx.submit(cmd).unwrap();\n/// assert_eq!(ctx.state().matrices.modelview.top().w_axis.y, 2.0);\n/// ```\n",
    );
    s.push_str("#[derive(Clone, Debug, PartialEq)]\npub enum Command {\n");
    for c in &t.commands {
        if c.fields.is_empty() {
            writeln!(s, "    {},", c.name).unwrap();
        } else {
            writeln!(s, "    {}({}),", c.name, c.fields.join(", ")).unwrap();
        }
    }
    s.push_str("}\n\nimpl Command {\n");
    s.push_str("    /// Whether the command is legal between glBegin and glEnd (GL 1.5 §2.6.3).\n");
    s.push_str("    pub fn begin_ok(&self) -> bool {\n        match self {\n");
    for c in &t.commands {
        let pat = if c.fields.is_empty() { c.name.clone() } else { format!("{}(..)", c.name) };
        writeln!(s, "            Command::{pat} => {},", c.begin).unwrap();
    }
    s.push_str("        }\n    }\n\n");
    s.push_str("    /// Executes the command on `ctx` (the error it returns is recorded by the caller).\n");
    s.push_str("    #[inline(always)]\n");
    s.push_str("    pub fn execute<C: crate::framebuffer::ColorStorage>(&self, ctx: &mut Context<C>) -> Result<(), GlError> {\n");
    s.push_str("        match self {\n");
    for c in &t.commands {
        let pat = if c.fields.is_empty() {
            c.name.clone()
        } else {
            let names: Vec<String> = (0..c.fields.len()).map(|i| format!("a{i}")).collect();
            format!("{}({})", c.name, names.join(", "))
        };
        writeln!(s, "            Command::{pat} => {},", c.exec).unwrap();
    }
    s.push_str("        }\n    }\n}\n");
    s.push_str(
        "\n/// What each command leaves stale in the plan, from the table's `dirty(...)`: the `Context` method that\n\
         /// executes it marks these (`Capability::dirty` says it for glEnable; a command not listed changes nothing\n\
         /// derived).\npub mod dirty {\n    use crate::state::Dirty;\n",
    );
    for c in &t.commands {
        let Some(d) = c.dirty.as_deref().filter(|d| *d != "capability") else { continue };
        let parts: Vec<String> = d.split('|').map(|p| format!("Dirty::{}", p.trim())).collect();
        let mut konst = String::new();
        for (i, ch) in c.name.chars().enumerate() {
            if ch.is_uppercase() && i > 0 {
                konst.push('_');
            }
            konst.push(ch.to_ascii_uppercase());
        }
        writeln!(s, "    /// {}.", c.name).unwrap();
        let value = parts.iter().skip(1).fold(parts[0].clone(), |acc, p| format!("{acc}.union({p})"));
        writeln!(s, "    pub const {konst}: Dirty = {value};").unwrap();
    }
    s.push_str("}\n");
    s
}

/// An entry point's doc comment, attribute and signature line, up to its opening brace.
fn entry_header(s: &mut String, doc: &[String], name: &str, params: &[Param], ret: &Option<String>, unsafe_: bool) {
    s.push('\n');
    for d in doc {
        if d.is_empty() { s.push_str("///\n") } else { writeln!(s, "/// {d}").unwrap() }
    }
    let params: Vec<String> = params.iter().map(|p| format!("{}: {}", p.name, p.ty)).collect();
    let ret = ret.as_ref().map(|r| format!(" -> {r}")).unwrap_or_default();
    writeln!(s, "#[unsafe(no_mangle)]").unwrap();
    let unsafe_ = if unsafe_ { "unsafe " } else { "" };
    writeln!(s, "pub {unsafe_}extern \"C\" fn {name}({}){ret} {{", params.join(", ")).unwrap();
}

/// The GLU or OSMesa entry points (`module` = "glu" or "osmesa"): each calls the hand-written function of its row.
fn entry_rs(t: &Table, module: &str) -> String {
    let mut s = String::new();
    writeln!(s, "//! The {module} entry points. {NOTICE}\n//!\n//! Each calls the function of `ffi/{module}.rs` that does the work.\n").unwrap();
    s.push_str("#![allow(non_snake_case, unused_imports, unused_unsafe, clippy::missing_safety_doc, clippy::too_many_arguments)]\n");
    if module == "glut" {
        s.push_str("#![allow(clippy::redundant_closure)]\n");
    }
    s.push('\n');
    writeln!(s, "use super::{module}::*;\nuse super::types::*;\nuse libc::{{c_char, c_int, c_void}};").unwrap();
    for e in t.externs.iter().filter(|e| e.module == module) {
        // Unsafe to call from Rust exactly when the function doing the work is (its contract is the caller's).
        let unsafe_ = e.body.trim_start().starts_with("unsafe");
        entry_header(&mut s, &e.doc, &e.name, &e.params, &e.ret, unsafe_);
        assert!(!e.body.is_empty(), "api.table: extern {} has no body (=> the function that does the work)", e.name);
        if module == "glut" {
            // GLUT's entry points catch panics themselves (GLU's and OSMesa's functions do it inside).
            writeln!(s, "    guard(|| {})", e.body).unwrap();
        } else {
            writeln!(s, "    {}", e.body).unwrap();
        }
        s.push_str("}\n");
    }
    if module == "glut" {
        s.push_str("\n/// Every GLUT entry point, in the table's order.\npub const GLUT_EXPORTS: &[&str] = &[\n");
        for e in t.externs.iter().filter(|e| e.module == module) {
            writeln!(s, "    \"{}\",", e.name).unwrap();
        }
        s.push_str("];\n\n/// The address of the GLUT entry point `name` (glutGetProcAddress), or None.\n");
        s.push_str("pub fn lookup(name: &str) -> Option<*const ()> {\n    Some(match name {\n");
        for e in t.externs.iter().filter(|e| e.module == module) {
            writeln!(s, "        \"{0}\" => {0} as *const (),", e.name).unwrap();
        }
        s.push_str("        _ => return None,\n    })\n}\n");
    }
    s
}

/// The table's `extension` rows that GL_EXTENSIONS lists: those every entry point of which, as Mesa's libOSMesa
/// exports them (build/mesa_api.txt), the table exports; and the others, with the first entry point missing.
fn extensions(t: &Table, mesa: &Mesa, names: &[(String, String)]) -> (Vec<String>, Vec<(String, String)>) {
    let (mut listed, mut pending) = (Vec::new(), Vec::new());
    for x in &t.extensions {
        match mesa.entry_points(x).iter().find(|n| !names.iter().any(|(_, e)| e == *n)) {
            None => listed.push(x.clone()),
            Some(missing) => pending.push((x.clone(), missing.clone())),
        }
    }
    (listed, pending)
}

fn procs_rs(t: &Table, mesa: &Mesa) -> String {
    let mut s = String::new();
    writeln!(s, "//! OSMesaGetProcAddress's table: every exported entry point by name, and GL_EXTENSIONS. {NOTICE}\n")
        .unwrap();
    s.push_str("use super::osmesa::OSMESAproc;\nuse super::{gl, glu, osmesa};\n\n");
    let mut names: Vec<(String, String)> = Vec::new();
    for item in &t.items {
        if let Item::Entry(e) = item {
            names.push(("gl".to_string(), e.name.clone()));
        }
    }
    // GLUT's entry points are not OSMesa's: glutGetProcAddress finds them (ffi/glut_entry.rs's own table).
    names.extend(t.externs.iter().filter(|e| e.module != "glut").map(|e| (e.module.clone(), e.name.clone())));
    let (listed, pending) = extensions(t, mesa, &names);
    s.push_str(
        "/// GL_EXTENSIONS: the table's `extension` rows whose entry points (those of the extension's header block\n\
         /// that Mesa's libOSMesa exports, build/mesa_api.txt) are all exported, in the rows' order.\n",
    );
    writeln!(s, "pub const EXTENSIONS: &std::ffi::CStr = c\"{}\";\n", listed.join(" ")).unwrap();
    s.push_str("/// The `extension` rows not listed yet, each with an entry point of it that is not exported.\n");
    s.push_str("pub const PENDING_EXTENSIONS: &[(&str, &str)] = &[\n");
    for (x, n) in &pending {
        writeln!(s, "    (\"{x}\", \"{n}\"),").unwrap();
    }
    s.push_str("];\n\n/// The `alias` rows whose target is not in the table yet: (alias, target).\n");
    s.push_str("pub const PENDING_ALIASES: &[(&str, &str)] = &[\n");
    for (a, x) in &t.pending {
        writeln!(s, "    (\"{a}\", \"{x}\"),").unwrap();
    }
    s.push_str("];\n\n");
    s.push_str("/// Every exported entry point, in the table's order.\npub const EXPORTS: &[&str] = &[\n");
    for (_, n) in &names {
        writeln!(s, "    \"{n}\",").unwrap();
    }
    s.push_str(
        "];\n\n/// The address of the exported function `name`, or None.\npub fn lookup(name: &str) -> OSMESAproc {\n",
    );
    s.push_str("    let p: *const () = match name {\n");
    for (m, n) in &names {
        writeln!(s, "        \"{n}\" => {m}::{n} as *const (),").unwrap();
    }
    s.push_str("        _ => return None,\n    };\n");
    s.push_str(
        "    // SAFETY: `p` is the address of an `extern \"C\" fn`; the caller casts it back to its real signature\n\
         \x20   // before calling, as GetProcAddress's contract says.\n\
         \x20   Some(unsafe { std::mem::transmute::<*const (), unsafe extern \"C\" fn()>(p) })\n}\n",
    );
    s
}

/// The driver's method that draws a hostile value of a scalar C type (by the type's name: GLenum and GLuint are
/// the same Rust type but not the same kind of value).
fn draw_fn(ty: &str) -> &'static str {
    match ty {
        "GLenum" => "gl_enum",
        "GLbitfield" => "gl_bitfield",
        "GLboolean" => "gl_boolean",
        "GLbyte" => "gl_byte",
        "GLubyte" => "gl_ubyte",
        "GLshort" => "gl_short",
        "GLushort" => "gl_ushort",
        "GLint" | "GLsizei" | "c_int" => "gl_int",
        "GLuint" => "gl_uint",
        "GLsizeiptr" | "GLintptr" => "gl_intptr",
        "GLfloat" | "GLclampf" => "gl_float",
        "GLdouble" | "GLclampd" => "gl_double",
        "c_void" | "c_char" => "byte",
        "*mut c_void" => "null_ptr",
        _ => panic!("api.table: the fuzz driver cannot draw a value of type {ty}"),
    }
}

/// One driver function: draws the scalars and handles, then a buffer per pointer of exactly its annotated size
/// (drawing the arguments again when that is too large), checks the row's precondition, calls the entry point and
/// checks the buffers' guard bytes.
fn fuzz_fn(
    s: &mut String,
    module: &str,
    name: &str,
    params: &[Param],
    ret: &Option<String>,
    guard: &Option<String>,
    objects: &[ObjectKind],
) {
    let ann = |p: &Param| p.size.clone().unwrap_or_default();
    writeln!(s, "\npub fn {name}(fz: &mut Fuzz) {{").unwrap();
    s.push_str("    let mut attempt = 0u32;\n    loop {\n");
    // Scalars and handles first: the sizes are expressions over them.
    let mut freed = Vec::new();
    let mut deleted = Vec::new();
    for p in params {
        if let Some(kind) = object_kind(p) {
            writeln!(s, "        let {}: {} = fz.object(\"{}\") as {};", p.name, p.ty, kind.new, p.ty).unwrap();
            if kind.delete == name {
                deleted.push((p.name.clone(), kind.new));
            }
        } else if p.size.as_deref() == Some("callback") {
            writeln!(s, "        let {}: {} = fz.callback();", p.name, p.ty).unwrap();
        } else if p.ty == "OSMesaContext" {
            match ann(p).as_str() {
                "context" => {}
                "context: destroyed" => freed.push(p.name.clone()),
                _ => panic!("api.table: {name}'s {} is a handle: [context] or [context: destroyed]", p.name),
            }
            writeln!(s, "        let {}: OSMesaContext = fz.context();", p.name).unwrap();
        } else if !is_pointer(&p.ty) {
            writeln!(s, "        let {}: {} = fz.{}();", p.name, p.ty, draw_fn(&p.ty)).unwrap();
        }
    }
    let mut bufs = Vec::new();
    let mut held = Vec::new();
    for p in params.iter().filter(|p| p.ty.starts_with('*') && object_kind(p).is_none()) {
        let a = ann(p);
        let elem = p.ty.strip_prefix("*const ").or_else(|| p.ty.strip_prefix("*mut ")).unwrap_or(&p.ty).to_string();
        let n = &p.name;
        let (expr, bound) = match a.strip_suffix(", bound") {
            Some(e) => (e.trim().to_string(), true),
            None => (a.clone(), false),
        };
        if expr == "cstr" {
            writeln!(s, "        let mut {n} = fz.c_string_arg();").unwrap();
        } else if expr == "retained" {
            writeln!(s, "        let mut {n} = fz.retained();").unwrap();
        } else if let Some(count) = expr.strip_prefix("offsets:") {
            writeln!(s, "        let len_: i128 = {{ {} }} as i128;", count.trim()).unwrap();
            writeln!(s, "        let Some(mut {n}) = fz.buffer::<usize>(attempt, len_, Fuzz::offset) else {{").unwrap();
            s.push_str("            attempt += 1;\n            continue;\n        };\n");
        } else if expr == "zero-terminated" {
            writeln!(s, "        let mut {n} = fz.attrib_list();").unwrap();
        } else {
            let (bytes, count) = match expr.strip_prefix("bytes:") {
                Some(e) => (true, e.trim().to_string()),
                None => (false, expr.clone()),
            };
            if bytes && elem != "c_void" {
                panic!("api.table: {name}'s {n}: a [bytes: ..] size needs a c_void pointer");
            }
            let (ety, fill) = if bytes { ("u8".to_string(), "byte") } else { (elem.clone(), draw_fn(&elem)) };
            writeln!(s, "        let len_: i128 = {{ {count} }} as i128;").unwrap();
            writeln!(s, "        let Some(mut {n}) = fz.buffer::<{ety}>(attempt, len_, Fuzz::{fill}) else {{").unwrap();
            s.push_str("            attempt += 1;\n            continue;\n        };\n");
        }
        bufs.push((n.clone(), p.ty.clone()));
        if bound {
            held.push(n.clone());
        }
    }
    if let Some(g) = guard {
        writeln!(s, "        if !({g}) {{").unwrap();
        s.push_str("            attempt += 1;\n            if attempt > 8 {\n                return;\n            }\n");
        s.push_str("            continue;\n        }\n");
    }
    for (n, ty) in &bufs {
        writeln!(s, "        let {n}_ptr = {n}.ptr() as {ty};").unwrap();
    }
    let fmt: Vec<String> = params.iter().map(|p| format!("{}={{:?}}", p.name)).collect();
    let is_buf = |p: &Param| p.ty.starts_with('*') && object_kind(p).is_none();
    let vals: Vec<String> =
        params.iter().map(|p| if is_buf(p) { format!("{}.describe()", p.name) } else { p.name.clone() }).collect();
    if params.is_empty() {
        s.push_str("        let args = String::new;\n");
    } else {
        writeln!(s, "        let args = || format!(\"{}\", {});", fmt.join(", "), vals.join(", ")).unwrap();
    }
    let call: Vec<String> =
        params.iter().map(|p| if is_buf(p) { format!("{}_ptr", p.name) } else { p.name.clone() }).collect();
    writeln!(
        s,
        "        let r = fz.call(\"{name}\", &args, || unsafe {{ softgl::ffi::{module}::{name}({}) }});",
        call.join(", ")
    )
    .unwrap();
    for (n, _) in &bufs {
        writeln!(s, "        fz.check(\"{name}\", \"{n}\", &{n}, &args);").unwrap();
    }
    for n in &freed {
        writeln!(s, "        fz.destroyed({n});").unwrap();
    }
    for (n, kind) in &deleted {
        writeln!(s, "        fz.deleted_object(\"{kind}\", {n} as *mut c_void);").unwrap();
    }
    for n in &held {
        writeln!(s, "        fz.hold({n});").unwrap();
    }
    match ret.as_deref() {
        _ if objects.iter().any(|k| k.new == name) => {
            writeln!(s, "        fz.created_object(\"{name}\", r as *mut c_void);").unwrap()
        }
        Some("OSMesaContext") => s.push_str("        fz.created(r);\n"),
        Some("*const GLubyte") => s.push_str("        fz.returned_string(r);\n"),
        _ => s.push_str("        let _ = r;\n"),
    }
    s.push_str("        return;\n    }\n}\n");
}

/// A kind of object (`[object: NEW/DELETE]`): the entry points that make and free it.
#[derive(Debug, Clone, PartialEq)]
struct ObjectKind {
    new: String,
    delete: String,
}

/// The object kind a parameter's `[object: NEW/DELETE]` annotation names.
fn object_kind(p: &Param) -> Option<ObjectKind> {
    let a = p.size.as_deref()?.strip_prefix("object:")?;
    let (new, delete) = a.split_once('/').unwrap_or_else(|| panic!("api.table: {}: [object: NEW/DELETE]", p.name));
    assert!(p.ty.starts_with("*mut "), "api.table: an [object] parameter {} must be a *mut pointer", p.name);
    Some(ObjectKind { new: new.trim().to_string(), delete: delete.trim().to_string() })
}

/// The fuzz driver (tests/fuzz/driver.rs): the GLenum values of src/enums.rs and src/glu/enums.rs, the list of
/// entry points, the function that frees the objects it made, and one driver function per entry point.
fn fuzz_rs(t: &Table, enums: &str) -> String {
    let mut s = String::new();
    s.push_str(
        "//! The fuzz driver: one function per entry point of the command table, which draws hostile arguments\n",
    );
    s.push_str(
        "//! from `Fuzz` (tests/fuzz/rt.rs) and calls it; every buffer has exactly the size its annotation gives.\n",
    );
    writeln!(s, "//! {NOTICE}\n").unwrap();
    s.push_str(
        "#![allow(non_snake_case, unused_mut, unused_variables, unused_unsafe, unused_braces, clippy::all)]\n\n",
    );
    s.push_str("use super::rt::*;\nuse libc::{c_char, c_int, c_void};\nuse softgl::enums::*;\n");
    s.push_str("use softgl::ffi::osmesa::OSMesaContext;\nuse softgl::ffi::types::*;\nuse softgl::glu::enums::*;\n");
    // The object and callback types of the hand-written entry points, from their modules.
    let mut objects: Vec<ObjectKind> = Vec::new();
    let mut types: Vec<String> = Vec::new();
    for e in t.externs.iter().filter(|e| e.module != "glut") {
        for p in &e.params {
            let ty = if let Some(k) = object_kind(p) {
                if !objects.contains(&k) {
                    objects.push(k);
                }
                p.ty.trim_start_matches("*mut ").to_string()
            } else if p.size.as_deref() == Some("callback") {
                p.ty.clone()
            } else {
                continue;
            };
            let path = format!("softgl::ffi::{}::{ty}", e.module);
            if !types.contains(&path) {
                types.push(path);
            }
        }
    }
    for path in &types {
        writeln!(s, "use {path};").unwrap();
    }
    s.push('\n');
    s.push_str("/// Every GLenum value of src/enums.rs and src/glu/enums.rs.\npub const ENUMS: &[u32] = &[\n");
    for line in enums.lines() {
        if let Some(rest) = line.strip_prefix("pub const ")
            && let Some((name, _)) = rest.split_once(": u32")
        {
            writeln!(s, "    {name},").unwrap();
        }
    }
    s.push_str(
        "];\n\n/// An entry point: its name, whether it is legal between glBegin and glEnd, and its driver function.\n",
    );
    s.push_str("pub struct EntryPoint {\n    pub name: &'static str,\n    pub begin: bool,\n    pub call: fn(&mut Fuzz),\n}\n\n");
    s.push_str("/// Every entry point of the table, in its order.\npub const ENTRY_POINTS: &[EntryPoint] = &[\n");
    let begin_of = |e: &Entry| e.command.as_ref().is_some_and(|c| t.commands.iter().any(|k| &k.name == c && k.begin));
    for item in &t.items {
        if let Item::Entry(e) = item {
            writeln!(s, "    EntryPoint {{ name: \"{0}\", begin: {1}, call: {0} }},", e.name, begin_of(e)).unwrap();
        }
    }
    for e in t.externs.iter().filter(|e| e.module != "glut") {
        writeln!(s, "    EntryPoint {{ name: \"{0}\", begin: false, call: {0} }},", e.name).unwrap();
    }
    s.push_str("];\n");
    s.push_str("\n/// Frees an object the driver holds, by the name of the entry point that made it (its kind).\n");
    s.push_str("pub fn delete_object(kind: &str, p: *mut c_void) {\n    match kind {\n");
    for k in &objects {
        let e = t.externs.iter().find(|e| e.name == k.delete).expect("api.table: an [object]'s DELETE entry point");
        let ty = &e.params.iter().find(|p| object_kind(p).is_some()).expect("DELETE takes the object").ty;
        writeln!(s, "        \"{}\" => unsafe {{ softgl::ffi::{}::{}(p as {ty}) }},", k.new, e.module, k.delete)
            .unwrap();
    }
    s.push_str("        _ => {}\n    }\n}\n");
    for item in &t.items {
        if let Item::Entry(e) = item {
            fuzz_fn(&mut s, "gl", &e.name, &e.params, &e.ret, &e.guard, &objects);
        }
    }
    // GLUT is not fuzzed: glutMainLoop exits the process and its entry points call the program back.
    for e in t.externs.iter().filter(|e| e.module != "glut") {
        fuzz_fn(&mut s, &e.module, &e.name, &e.params, &e.ret, &e.guard, &objects);
    }
    s
}

fn write_if_changed(path: &str, text: &str) {
    if std::fs::read_to_string(path).ok().as_deref() != Some(text) {
        if let Some(dir) = std::path::Path::new(path).parent() {
            std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("create {}: {e}", dir.display()));
        }
        std::fs::write(path, text).unwrap_or_else(|e| panic!("write {path}: {e}"));
    }
}

/// Reads the table and writes the generated files.
pub fn generate(table: &str) {
    let text = std::fs::read_to_string(table).unwrap_or_else(|e| panic!("read {table}: {e}"));
    let mut t = parse(&text);
    let mesa = Mesa::read("build/mesa_api.txt");
    resolve_aliases(&mut t, &mesa);
    for item in &t.items {
        if let Item::Entry(e) = item
            && let Some(c) = &e.command
            && !t.commands.iter().any(|k| &k.name == c)
        {
            panic!("api.table: {} builds the unknown command {c}", e.name);
        }
    }
    write_if_changed("src/ffi/gl.rs", &gl_rs(&t));
    write_if_changed("src/command.rs", &command_rs(&t));
    write_if_changed("src/ffi/procs.rs", &procs_rs(&t, &mesa));
    write_if_changed("src/ffi/glu_entry.rs", &entry_rs(&t, "glu"));
    write_if_changed("src/ffi/osmesa_entry.rs", &entry_rs(&t, "osmesa"));
    write_if_changed("src/ffi/glut_entry.rs", &entry_rs(&t, "glut"));
    let mut enums = std::fs::read_to_string("src/enums.rs").expect("read src/enums.rs");
    enums += &std::fs::read_to_string("src/glu/enums.rs").expect("read src/glu/enums.rs");
    write_if_changed("tests/fuzz/driver.rs", &fuzz_rs(&t, &enums));
}

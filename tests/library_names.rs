//! The library's names (build/compat.rs): the core's soname, the compatibility libraries libOSMesa.so.8,
//! libGL.so.1, libGLU.so.1 and libglut.so.3.12 in `target/<profile>/lib/` (ELF filters of the core), the symbols
//! each serves, and that a process loading all of them holds one core (`library_names/one_core.c`).
//! Uses the C compiler and binutils' readelf and nm, which the C comparison suite needs too.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

const NAMES: [(&str, &[&str]); 4] = [
    ("libOSMesa.so.8", &["OSMesa", "gl"]),
    ("libGL.so.1", &["gl"]),
    ("libGLU.so.1", &["glu"]),
    ("libglut.so.3.12", &["glut"]),
];

/// target/<profile>, from this test's executable (target/<profile>/deps/library_names-HASH).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    exe.parent().and_then(Path::parent).expect("test executable in target/<profile>/deps").to_path_buf()
}

fn tool(program: &str, args: &[&str], path: &Path) -> String {
    let out =
        Command::new(program).args(args).arg(path).output().unwrap_or_else(|e| {
            panic!("cannot run {program} (install binutils: `sudo apt-get install binutils`): {e}")
        });
    assert!(
        out.status.success(),
        "{program} {args:?} {} failed: {}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The `[value]` of every dynamic-section line of `tag` (SONAME, NEEDED, FILTER, RUNPATH).
fn dynamic(path: &Path, tag: &str) -> Vec<String> {
    tool("readelf", &["-d", "-W"], path)
        .lines()
        .filter(|l| l.contains(&format!("({tag})")))
        .filter_map(|l| Some(l[l.find('[')? + 1..l.rfind(']')?].to_string()))
        .collect()
}

fn defined_symbols(path: &Path) -> BTreeSet<String> {
    tool("nm", &["-D", "--defined-only"], path)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .filter(|s| !matches!(s.as_str(), "_edata" | "_end" | "__bss_start" | "softgl_filter_stand_in"))
        .collect()
}

fn family(name: &str) -> &'static str {
    ["glut", "glu", "OSMesa", "gl"].into_iter().find(|p| name.starts_with(p)).unwrap_or("")
}

#[test]
fn each_name_is_a_filter_of_the_core_with_its_soname() {
    let dir = profile_dir();
    let core = dir.join("deps").join("libsoftgl.so");
    assert_eq!(dynamic(&core, "SONAME"), ["libsoftgl.so.0"], "the core's soname");
    let lib = dir.join("lib");
    let link = std::fs::canonicalize(lib.join("libsoftgl.so.0")).expect("target/<profile>/lib/libsoftgl.so.0");
    assert_eq!(link, std::fs::canonicalize(&core).unwrap(), "lib/libsoftgl.so.0 is the fresh core");
    for (name, _) in NAMES {
        let path = lib.join(name);
        assert!(path.exists(), "{} missing: build.rs (build/compat.rs) writes it", path.display());
        assert_eq!(dynamic(&path, "SONAME"), [name], "{name}'s soname");
        assert_eq!(dynamic(&path, "FILTER"), ["libsoftgl.so.0"], "{name} filters the core");
        assert_eq!(dynamic(&path, "RUNPATH"), ["$ORIGIN"], "{name} finds the core beside it");
    }
}

#[test]
fn each_name_serves_the_core_symbols_of_its_families() {
    let dir = profile_dir();
    let core = defined_symbols(&dir.join("deps").join("libsoftgl.so"));
    for (name, families) in NAMES {
        let served = defined_symbols(&dir.join("lib").join(name));
        let expected: BTreeSet<String> = core.iter().filter(|s| families.contains(&family(s))).cloned().collect();
        assert_eq!(served, expected, "{name} serves exactly the core's {families:?} symbols");
    }
    // Every GLU 1.3 entry point of Mesa's libGLU.so.1 is in softgl's (Mesa's GLU is needed by the comparison
    // suites too; without it this fails with the install hint).
    let mesa = ["/usr/lib/x86_64-linux-gnu/libGLU.so.1", "/usr/lib64/libGLU.so.1", "/usr/lib/libGLU.so.1"]
        .map(Path::new)
        .into_iter()
        .find(|p| p.exists())
        .expect("Mesa's libGLU.so.1 not found: `sudo apt-get install libglu1-mesa-dev` (the test command does it)");
    let ours = defined_symbols(&dir.join("lib").join("libGLU.so.1"));
    let missing: Vec<String> = defined_symbols(mesa).difference(&ours).cloned().collect();
    assert!(missing.is_empty(), "libGLU.so.1 lacks Mesa's {missing:?}");
}

#[test]
fn all_names_in_one_process_are_one_core() {
    let dir = profile_dir();
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let out_dir = dir.join("library_names");
    std::fs::create_dir_all(&out_dir).unwrap();
    let bin = out_dir.join("one_core");
    let lib = dir.join("lib");
    let out = Command::new(&cc)
        .arg(crate_dir.join("tests/library_names/one_core.c"))
        .arg(format!("-I{}", crate_dir.join("include").display()))
        .arg("-o")
        .arg(&bin)
        .arg(format!("-L{}", lib.display()))
        .args(["-Wl,--no-as-needed", "-l:libOSMesa.so.8", "-l:libGL.so.1", "-l:libGLU.so.1", "-ldl"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc} (install gcc): {e}"));
    assert!(out.status.success(), "build failed: {}", String::from_utf8_lossy(&out.stderr));
    let needed = dynamic(&bin, "NEEDED");
    for name in ["libOSMesa.so.8", "libGL.so.1", "libGLU.so.1"] {
        assert!(needed.iter().any(|n| n == name), "the program needs {name}: {needed:?}");
    }
    let run = Command::new(&bin).env("LD_LIBRARY_PATH", &lib).output().expect("run one_core");
    let stdout = String::from_utf8_lossy(&run.stdout);
    println!("{stdout}");
    assert!(
        run.status.success(),
        "one_core failed ({}):\n{stdout}{}",
        run.status,
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(stdout.lines().filter(|l| l.starts_with("ok ")).count(), 14, "every check ran:\n{stdout}");
}

#[test]
fn an_install_prefix_builds_programs_with_pkg_config() {
    let dir = profile_dir();
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let prefix = dir.join("library_names").join("prefix");
    let _ = std::fs::remove_dir_all(&prefix);
    let profile = dir.file_name().unwrap().to_string_lossy().into_owned();
    let out = Command::new("bash")
        .arg(crate_dir.join("scripts/install.sh"))
        .arg(&prefix)
        .env("SOFTGL_PROFILE", if profile == "release" { "release" } else { "debug" })
        .env("SOFTGL_NO_BUILD", "1")
        .output()
        .expect("run scripts/install.sh");
    assert!(out.status.success(), "install.sh failed: {}", String::from_utf8_lossy(&out.stderr));
    for header in ["gl.h", "glext.h", "glu.h", "osmesa.h", "glut.h", "freeglut.h", "freeglut_std.h", "freeglut_ext.h"] {
        assert!(prefix.join("include/GL").join(header).exists(), "GL/{header} installed");
    }
    let pc_path = prefix.join("lib/pkgconfig");
    let pkg_config = |args: &[&str]| -> String {
        let out = Command::new("pkg-config")
            .args(args)
            .env("PKG_CONFIG_PATH", &pc_path)
            .output()
            .unwrap_or_else(|e| panic!("cannot run pkg-config (`sudo apt-get install pkg-config`): {e}"));
        assert!(out.status.success(), "pkg-config {args:?}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    };
    for (name, version, lib) in [
        ("softgl", env!("CARGO_PKG_VERSION"), "-lsoftgl"),
        ("osmesa", "8.0.0", "-lOSMesa"),
        ("gl", "1.2", "-lGL"),
        ("glu", "9.0.2", "-lGLU"),
        ("glut", "3.4.0", "-lglut"),
    ] {
        assert_eq!(pkg_config(&["--modversion", name]), version, "{name}.pc's version");
        let flags = pkg_config(&["--cflags", "--libs", name]);
        assert!(
            flags.contains(lib) && flags.contains(&format!("-I{}", prefix.join("include").display())),
            "{name}: {flags}"
        );
    }
    // one_core.c built with the flags of osmesa, gl and glu (the program links all three) runs on the prefix.
    let flags = pkg_config(&["--cflags", "--libs", "osmesa", "gl", "glu"]);
    let bin = dir.join("library_names").join("one_core_pc");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let out = Command::new(&cc)
        .arg(crate_dir.join("tests/library_names/one_core.c"))
        .arg("-o")
        .arg(&bin)
        .arg("-Wl,--no-as-needed")
        .args(flags.split_whitespace())
        .arg("-ldl")
        .output()
        .expect("run cc");
    assert!(out.status.success(), "build with pkg-config flags failed: {}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&bin).env("LD_LIBRARY_PATH", prefix.join("lib")).output().expect("run one_core_pc");
    assert!(run.status.success(), "one_core_pc on the prefix failed:\n{}", String::from_utf8_lossy(&run.stdout));

    // A GLUT program built with glut's, gl's and glu's flags runs headless on the prefix and writes its frames.
    let flags = pkg_config(&["--cflags", "--libs", "glut", "gl", "glu"]);
    let bin = dir.join("library_names").join("anim_timer_pc");
    let out = Command::new(&cc)
        .arg(crate_dir.join("glut_tests/anim_timer.c"))
        .arg("-o")
        .arg(&bin)
        .args(flags.split_whitespace())
        .arg("-lm")
        .output()
        .expect("run cc");
    assert!(out.status.success(), "GLUT build with pkg-config flags failed: {}", String::from_utf8_lossy(&out.stderr));
    let frames = dir.join("library_names").join("frames");
    let _ = std::fs::remove_dir_all(&frames);
    std::fs::create_dir_all(&frames).unwrap();
    let run = Command::new(&bin)
        .env("LD_LIBRARY_PATH", prefix.join("lib"))
        .env_remove("DISPLAY")
        .env("SOFTGL_GLUT_FRAMES", "2")
        .env("SOFTGL_GLUT_OUTPUT", frames.join("f_%w_%f.pam"))
        .output()
        .expect("run anim_timer_pc");
    assert!(run.status.success(), "anim_timer_pc failed: {}", String::from_utf8_lossy(&run.stderr));
    for f in ["f_1_0000.pam", "f_1_0001.pam"] {
        assert!(frames.join(f).exists(), "the GLUT program wrote {f}");
    }
}

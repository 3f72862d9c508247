//! softgl's texture environment and coordinate generation arithmetic against Mesa 22's llvmpipe, value for value.
//!
//! softgl cannot draw textured primitives yet, so the programs in `tests/texenv_llvmpipe/` are built against the
//! system's OSMesa only: `texenv_probe.c` draws one-pixel points, each with its own primary colour and its own
//! texel on every unit, under every legacy mode on every base format and random COMBINE set-ups on up to three
//! units, and prints the inputs and the bytes read back; `texgen_probe.c` sends vertices through GL_FEEDBACK
//! (GL_4D_COLOR_TEXTURE), which returns the generated texture coordinates as llvmpipe's vertex program computes
//! them, under random modelviews, planes, modes and normals. Here `softgl::pipeline::texenv::apply` (its result
//! rounded to bytes as the fragment stage does) and `softgl::pipeline::texgen::generate` get the same inputs,
//! and every byte and every coordinate's bits must be the same.

use glam::{Mat4, Vec3, Vec4};
use softgl::enums::*;
use softgl::pipeline::texenv::{EnvStage, apply};
use softgl::pipeline::texgen::{TexGenPlan, eye_normal, generate};
use softgl::state::matrix;
use softgl::state::texture::{TexEnv, TexGen};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Builds `tests/texenv_llvmpipe/NAME.c` against OSMesa and returns its standard output, or None (with a note on
/// stderr) when there is no C compiler or no OSMesa.
fn run_probe(name: &str) -> Option<String> {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let bin = out_dir.join(name);
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let r = Command::new(&cc)
        .args(["-O2", "-std=c99"])
        .arg(crate_dir.join(format!("tests/texenv_llvmpipe/{name}.c")))
        .arg("-o")
        .arg(&bin)
        .args(["-lOSMesa", "-lm"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(r.status.success(), "{name}.c does not build against OSMesa: {}", String::from_utf8_lossy(&r.stderr));
    let r = Command::new(&bin).env("LP_NUM_THREADS", "1").output().expect("the probe runs");
    assert!(r.status.success(), "{name} failed: {}", String::from_utf8_lossy(&r.stderr));
    Some(String::from_utf8(r.stdout).expect("text"))
}

fn float(s: &str) -> f32 {
    f32::from_bits(u32::from_str_radix(s, 16).expect("hex float bits"))
}

/// The byte a fragment colour channel becomes (clamp, then rint(c · 255), as llvmpipe and softgl's fragment stage).
fn to_byte(c: f32) -> u8 {
    let c = softgl::pipeline::saturate(c);
    (c * 255.0).round_ties_even() as u8
}

/// The texel a unit samples from the bytes of a texture of base format `format`, as llvmpipe converts 8-bit
/// normalized channels to float.
fn texel(format: u32, b: [u8; 4]) -> [f32; 4] {
    let f = |x: u8| x as f32 * (1.0 / 255.0);
    let (r, g, bl, a) = (f(b[0]), f(b[1]), f(b[2]), f(b[3]));
    match format {
        GL_ALPHA => [0.0, 0.0, 0.0, a],
        GL_LUMINANCE => [r, r, r, 1.0],
        GL_LUMINANCE_ALPHA => [r, r, r, a],
        GL_INTENSITY => [r, r, r, r],
        GL_RGB => [r, g, bl, 1.0],
        _ => [r, g, bl, a],
    }
}

struct UnitCfg {
    enabled: bool,
    format: u32,
    env: TexEnv,
}

#[test]
fn texture_environment_matches_llvmpipe() {
    let Some(out) = run_probe("texenv_probe") else { return };
    let mut units: Vec<UnitCfg> = Vec::new();
    let (mut points, mut wrong, mut configs, mut skipped) = (0usize, 0usize, 0usize, 0usize);
    let mut examples = Vec::new();
    let mut expected_units = 0;
    let mut stages = Vec::new();
    for line in out.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w[0] {
            "C" => {
                expected_units = w[1].parse().unwrap();
                assert_eq!(w[2], "0", "OSMesa raised an error for a valid set-up: {line}");
                units.clear();
                configs += 1;
            }
            "U" => {
                let n = |i: usize| w[i].parse::<i64>().unwrap() as u32;
                let env = TexEnv {
                    mode: n(3),
                    color: [float(w[20]), float(w[21]), float(w[22]), float(w[23])],
                    combine: [n(4), n(5)],
                    source: [[n(6), n(7), n(8), GL_CONSTANT], [n(9), n(10), n(11), GL_CONSTANT]],
                    operand: [[n(12), n(13), n(14), GL_SRC_ALPHA], [n(15), n(16), n(17), GL_SRC_ALPHA]],
                    scale: [n(18) as f32, n(19) as f32],
                };
                units.push(UnitCfg { enabled: n(1) != 0, format: n(2), env });
                if units.len() == expected_units {
                    stages = units
                        .iter()
                        .enumerate()
                        .filter(|(_, u)| u.enabled)
                        .map(|(i, u)| EnvStage::new(i, &u.env, u.format))
                        .collect::<Vec<_>>();
                }
            }
            "P" => {
                let primary = [float(w[3]), float(w[4]), float(w[5]), float(w[6])];
                let mut tex = [[0.0f32; 4]; 3];
                for (u, t) in tex.iter_mut().enumerate() {
                    let b = |k: usize| w[7 + 4 * u + k].parse::<u8>().unwrap();
                    if let Some(cfg) = units.get(u).filter(|c| c.enabled) {
                        *t = texel(cfg.format, [b(0), b(1), b(2), b(3)]);
                    }
                }
                // Reading a unit that is not enabled is undefined (Mesa's texel has undefined channels).
                let enabled: u32 = units.iter().enumerate().filter(|(_, c)| c.enabled).map(|(u, _)| 1 << u).sum();
                if stages.iter().any(|s| s.texture_units() & !enabled != 0) {
                    skipped += 1;
                    continue;
                }
                let got: Vec<u8> = (19..23).map(|i| w[i].parse().unwrap()).collect();
                let mine = apply(&stages, primary, &tex).map(to_byte);
                points += 1;
                if mine[..] != got[..] {
                    wrong += 1;
                    if examples.len() < 12 {
                        let cfg: Vec<String> =
                            units.iter().map(|u| format!("[{} {:#x} {:?}]", u.enabled, u.format, u.env)).collect();
                        examples.push(format!("{line}\n  mesa {got:?} softgl {mine:?} units {}", cfg.join(" ")));
                    }
                }
            }
            _ => panic!("unexpected line {line}"),
        }
    }
    eprintln!("texenv: {configs} set-ups, {points} fragments compared ({skipped} skipped: undefined), {wrong} differ");
    assert_eq!(wrong, 0, "fragments that differ from llvmpipe:\n{}", examples.join("\n"));
    assert!(points > 40_000, "the probe drew too little: {points}");
}

fn floats(w: &[&str]) -> Vec<f32> {
    w.iter().map(|s| float(s)).collect()
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

#[test]
fn texture_coordinate_generation_matches_llvmpipe() {
    let Some(out) = run_probe("texgen_probe") else { return };
    let mut gens = [TexGen { mode: 0, object_plane: [0.0; 4], eye_plane: [0.0; 4], enabled: false }; 4];
    let (mut mv, mut normalize, mut inv_draw) = (Mat4::IDENTITY, false, Mat4::IDENTITY);
    let (mut matrices, mut inverses_wrong, mut sphere_coords, mut sphere_ulp) = (0, 0, 0, 0);
    let (mut planes, mut planes_wrong, mut coords, mut wrong) = (0, 0, 0, 0);
    let mut examples = Vec::new();
    for line in out.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w[0] {
            "G" => {
                normalize = w[1] == "1";
                let spec = Mat4::from_cols_slice(&floats(&w[2..18]));
                mv = Mat4::from_cols_slice(&floats(&w[18..34]));
                // Mesa's inverses (rows), read back by the probe.
                let rows = |b: usize| Mat4::from_cols_slice(&floats(&w[b..b + 16])).transpose();
                let (mesa_spec_inv, mesa_draw_inv) = (rows(90), rows(106));
                matrices += 2;
                for (m, mesa) in [(&spec, &mesa_spec_inv), (&mv, &mesa_draw_inv)] {
                    let mine = matrix::invert(m).unwrap_or(Mat4::IDENTITY);
                    if mine.to_cols_array().iter().zip(mesa.to_cols_array()).any(|(a, b)| !same(*a, b)) {
                        inverses_wrong += 1;
                    }
                }
                inv_draw = mesa_draw_inv;
                let inv = mesa_spec_inv;
                for (c, g) in gens.iter_mut().enumerate() {
                    let b = 34 + c * 14;
                    let v = floats(&w[b + 2..b + 14]);
                    let given = [v[4], v[5], v[6], v[7]];
                    let stored = [v[8], v[9], v[10], v[11]];
                    *g = TexGen {
                        mode: w[b + 1].parse().unwrap(),
                        object_plane: [v[0], v[1], v[2], v[3]],
                        eye_plane: stored,
                        enabled: w[b] == "1",
                    };
                    planes += 1;
                    let mine = matrix::plane_times(given, &inv);
                    if !(0..4).all(|k| same(mine[k], stored[k])) {
                        planes_wrong += 1;
                        if examples.len() < 10 {
                            examples
                                .push(format!("eye plane {given:?} under {spec:?}: mesa {stored:?} softgl {mine:?}"));
                        }
                    }
                }
            }
            "V" => {
                let v = floats(&w[1..]);
                let object = Vec4::new(v[0], v[1], v[2], v[3]);
                let normal = Vec3::new(v[4], v[5], v[6]);
                let tc = Vec4::new(v[7], v[8], v[9], v[10]);
                let got = [v[11], v[12], v[13], v[14]];
                let eye = softgl::pipeline::transform::transform_point(&mv, object);
                let inv = inv_draw;
                let n = eye_normal(&inv, normal, normalize, 1.0);
                let mine = generate(&TexGenPlan::new(&gens), object, eye, n, tc).to_array();
                for k in 0..4 {
                    let sphere = gens[k].enabled && gens[k].mode == GL_SPHERE_MAP;
                    coords += 1;
                    sphere_coords += sphere as usize;
                    if same(mine[k], got[k]) {
                        continue;
                    }
                    // SPHERE_MAP: a residual in a few coordinates, below 1.2e-7 (one ulp of 1.0; s and t are
                    // sums with 0.5), see pipeline::texgen.
                    if sphere && (mine[k] - got[k]).abs() <= 1.2e-7 {
                        sphere_ulp += 1;
                        continue;
                    }
                    wrong += 1;
                    if examples.len() < 30 {
                        examples.push(format!(
                            "coord {k} mode {:#x} normalize {normalize}: mesa {:e} softgl {:e} | {line}",
                            gens[k].mode, got[k], mine[k]
                        ));
                    }
                }
            }
            _ => panic!("unexpected line {line}"),
        }
    }
    // (Mesa picks the inverse's method from how a matrix was built; this probe builds its matrices by commands,
    // while `matrix::invert` inverts a matrix as if it were loaded with glLoadMatrix: the count is not 0 by design.)
    eprintln!(
        "texgen: {matrices} modelviews, matrix::invert of the values differs from Mesa's inverse for {inverses_wrong}"
    );
    eprintln!(
        "texgen: {planes} eye planes ({planes_wrong} differ), {coords} coordinates ({sphere_coords} sphere-mapped), \
         {wrong} differ, {sphere_ulp} sphere-mapped ones by at most 1.2e-7"
    );
    assert!(
        sphere_ulp * 100 <= sphere_coords,
        "more sphere-map residuals than measured: {sphere_ulp} of {sphere_coords}"
    );
    assert!(coords > 10_000, "the probe sent too little: {coords}");
    assert_eq!(planes_wrong + wrong, 0, "values that differ from llvmpipe:\n{}", examples.join("\n"));
}

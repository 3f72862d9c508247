//! `pipeline::sample` against llvmpipe: `tests/sample_llvmpipe/probe.c`, built against the system's OSMesa only,
//! draws one 64×64 screen-aligned quad per case with GL_REPLACE and texture coordinates (s, t, r, q) affine in
//! window x and y, chosen dyadic so that llvmpipe's interpolation is exact; this test rebuilds each case's texture
//! object, computes every pixel's coordinates the same way, samples each 2×2 quad with `sample_quad` and compares
//! the 8-bit results with OSMesa's pixels. Each case prints its share of pixels within 1 LSB and exactly equal.
//!
//! The texels come from a hash both sides compute; quads are llvmpipe's (rows counted from the top of the window,
//! y down, so a quad's top-left pixel is the upper one in GL's y-up window coordinates).

use softgl::enums::*;
use softgl::pipeline::sample::sample_quad;
use softgl::plan::texture::Sampler;
use softgl::state::texture::{Target, TexFormat, TexImage, TexObject, Texels};
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::Arc;

const W: usize = 64;
const H: usize = 64;

fn hash(seed: u32, level: u32, face: u32, x: u32, y: u32, z: u32) -> u32 {
    let mut h = seed
        .wrapping_mul(0x9E3779B1)
        .wrapping_add(level.wrapping_mul(0x85EBCA77))
        .wrapping_add(face.wrapping_mul(0xC2B2AE3D))
        .wrapping_add(z.wrapping_mul(0x27D4EB2F))
        .wrapping_add(y.wrapping_mul(0x165667B1))
        .wrapping_add(x.wrapping_mul(0xD3A2646C));
    h ^= h >> 15;
    h = h.wrapping_mul(0x2C1B3C6D);
    h ^= h >> 12;
    h = h.wrapping_mul(0x297A2D39);
    h ^= h >> 15;
    h
}

#[derive(Clone)]
struct Case {
    name: &'static str,
    /// 1, 2, 3 or 6 (cube).
    target: u32,
    /// 0 RGBA8, 1 RGB8, 2 L8, 3 A8, 4 LA8, 5 I8, 6 DEPTH_COMPONENT16.
    fmt: u32,
    size: [u32; 3],
    levels: u32,
    seed: u32,
    min: u32,
    mag: u32,
    wrap: [u32; 3],
    border: [f32; 4],
    min_lod: f32,
    max_lod: f32,
    base: i32,
    max_level: i32,
    obj_bias: f32,
    unit_bias: f32,
    cmp_mode: u32,
    cmp_func: u32,
    depth_mode: u32,
    depth_test: bool,
    /// s0, ds/dx, ds/dy, t0, ..., r0, ..., q0, dq/dx, dq/dy (window coordinates, y up).
    p: [f32; 12],
    /// softgl's quads taken with the top-left pixel on the lower row instead (the orientation check).
    flip: bool,
}

fn case(name: &'static str) -> Case {
    Case {
        name,
        target: 2,
        fmt: 0,
        size: [16, 16, 1],
        levels: 1,
        seed: 1,
        min: GL_NEAREST,
        mag: GL_NEAREST,
        wrap: [GL_REPEAT; 3],
        border: [0.0; 4],
        min_lod: -1000.0,
        max_lod: 1000.0,
        base: 0,
        max_level: 1000,
        obj_bias: 0.0,
        unit_bias: 0.0,
        cmp_mode: GL_NONE,
        cmp_func: GL_LEQUAL,
        depth_mode: GL_LUMINANCE,
        depth_test: false,
        p: [0.0, 1.0 / 64.0, 0.0, 0.0, 0.0, 1.0 / 64.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        flip: false,
    }
}

impl Case {
    fn filters(mut self, min: u32, mag: u32) -> Case {
        (self.min, self.mag) = (min, mag);
        self
    }
    fn wraps(mut self, w: u32) -> Case {
        self.wrap = [w; 3];
        self
    }
    fn coords(mut self, p: [f32; 12]) -> Case {
        self.p = p;
        self
    }
    fn mip(mut self, size: u32) -> Case {
        self.size = [size, size, if self.target == 3 { size } else { 1 }];
        self.levels = 32 - size.leading_zeros();
        self
    }

    fn line(&self) -> String {
        let mut v: Vec<String> = [
            self.target,
            self.fmt,
            self.size[0],
            self.size[1],
            self.size[2],
            self.levels,
            self.seed,
            self.min,
            self.mag,
            self.wrap[0],
            self.wrap[1],
            self.wrap[2],
        ]
        .iter()
        .map(|x| x.to_string())
        .collect();
        v.extend(self.border.iter().chain([self.min_lod, self.max_lod].iter()).map(|x| format!("{x:e}")));
        v.extend([self.base, self.max_level].iter().map(|x| x.to_string()));
        v.extend([self.obj_bias, self.unit_bias].iter().map(|x| format!("{x:e}")));
        v.extend([self.cmp_mode, self.cmp_func, self.depth_mode, self.depth_test as u32].iter().map(|x| x.to_string()));
        v.extend(self.p.iter().map(|x| format!("{x:e}")));
        v.join(" ")
    }

    fn object(&self) -> TexObject {
        let target = match self.target {
            1 => Target::Tex1D,
            2 => Target::Tex2D,
            3 => Target::Tex3D,
            _ => Target::Cube,
        };
        let mut obj = TexObject::new(1, target);
        let (ifmt, format) = match self.fmt {
            0 | 7 => (GL_RGBA8, TexFormat::Rgba8),
            1 => (GL_RGB8, TexFormat::Rgb8),
            2 => (GL_LUMINANCE8, TexFormat::L8),
            3 => (GL_ALPHA8, TexFormat::A8),
            4 => (GL_LUMINANCE8_ALPHA8, TexFormat::La8),
            5 => (GL_INTENSITY8, TexFormat::I8),
            _ => (GL_DEPTH_COMPONENT16, TexFormat::L8),
        };
        for level in 0..self.levels {
            let [w, h, d] = self.size.map(|v| (v >> level).max(1));
            for face in 0..target.faces() {
                let mut u8s = Vec::new();
                let mut fs = Vec::new();
                for z in 0..d {
                    for y in 0..h {
                        for x in 0..w {
                            let v = if self.fmt == 7 {
                                hash(self.seed, level, 0, 0, 0, 0)
                            } else {
                                hash(self.seed, level, face as u32, x, y, z)
                            };
                            let b = v.to_le_bytes();
                            match self.fmt {
                                0 | 7 => u8s.push(b),
                                1 => u8s.push([b[0], b[1], b[2], 255]),
                                2 => u8s.push([b[0], b[0], b[0], 255]),
                                3 => u8s.push([0, 0, 0, b[0]]),
                                4 => u8s.push([b[0], b[0], b[0], b[1]]),
                                5 => u8s.push([b[0]; 4]),
                                _ => {
                                    let d = (v & 0xffff) as f32 * (1.0f64 / 65535.0) as f32;
                                    fs.push([d, d, d, 1.0]);
                                }
                            }
                        }
                    }
                }
                let texels = if self.fmt == 6 { Texels::Float(fs) } else { Texels::Unorm8(u8s) };
                obj.images[face][level as usize] = Some(Arc::new(TexImage {
                    width: w,
                    height: if self.target == 1 { 1 } else { h },
                    depth: if self.target == 3 { d } else { 1 },
                    border: 0,
                    internal_format: ifmt,
                    format,
                    texels,
                    depth32: Vec::new(),
                    compressed: None,
                }));
            }
        }
        let p = &mut obj.params;
        p.min_filter = self.min;
        p.mag_filter = self.mag;
        p.wrap = self.wrap;
        p.border_color = self.border;
        p.min_lod = self.min_lod;
        p.max_lod = self.max_lod;
        p.base_level = self.base;
        p.max_level = self.max_level;
        p.lod_bias = self.obj_bias;
        p.compare_mode = self.cmp_mode;
        p.compare_func = self.cmp_func;
        p.depth_mode = self.depth_mode;
        obj
    }

    /// softgl's image, bottom row first like OSMesa's buffer.
    fn render(&self) -> Vec<u8> {
        let sampler = Sampler::new(&self.object(), self.unit_bias).expect("complete texture");
        let mut img = vec![0u8; W * H * 4];
        let at = |x: usize, y: usize| -> [f32; 4] {
            let (fx, fy) = (x as f64 + 0.5, y as f64 + 0.5);
            let c = |i: usize| (self.p[i] as f64 + self.p[i + 1] as f64 * fx + self.p[i + 2] as f64 * fy) as f32;
            [c(0), c(3), c(6), c(9)]
        };
        for yi in (0..H).step_by(2) {
            let top = H - 1 - yi;
            for x0 in (0..W).step_by(2) {
                let px = if self.flip {
                    [(x0, top - 1), (x0 + 1, top - 1), (x0, top), (x0 + 1, top)]
                } else {
                    [(x0, top), (x0 + 1, top), (x0, top - 1), (x0 + 1, top - 1)]
                };
                let coords = px.map(|(x, y)| at(x, y));
                let mut out = [[0.0; 4]; 4];
                sample_quad(&sampler, &coords, &mut out);
                for (k, (x, y)) in px.iter().enumerate() {
                    let o = (y * W + x) * 4;
                    for c in 0..4 {
                        let v = out[k][c];
                        let v = if v > 0.0 { v } else { 0.0 };
                        let v = if v < 1.0 { v } else { 1.0 };
                        img[o + c] = (v * 255.0).round_ties_even() as u8;
                    }
                }
            }
        }
        img
    }
}

fn build_probe() -> PathBuf {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().expect("current_exe");
    let dir = exe.parent().and_then(|d| d.parent()).expect("target/<profile>").join("sample_llvmpipe");
    std::fs::create_dir_all(&dir).expect("create target/<profile>/sample_llvmpipe");
    let out = dir.join("probe");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let r = Command::new(&cc)
        .arg(crate_dir.join("tests/sample_llvmpipe/probe.c"))
        .args(["-O1", "-o"])
        .arg(&out)
        .args(["-lOSMesa"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(r.status.success(), "building the OSMesa probe failed: {}", String::from_utf8_lossy(&r.stderr));
    out
}

/// OSMesa's images for the cases, in order.
fn osmesa(cases: &[Case]) -> Vec<Vec<u8>> {
    let probe = build_probe();
    let mut child = Command::new(&probe)
        .env("LP_NUM_THREADS", "0")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("run the probe");
    let input: String = cases.iter().map(|c| c.line() + "\n").collect();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let mut bytes = Vec::new();
    child.stdout.take().unwrap().read_to_end(&mut bytes).unwrap();
    writer.join().unwrap().unwrap();
    assert!(child.wait().unwrap().success(), "the probe failed");
    assert_eq!(bytes.len(), cases.len() * W * H * 4, "the probe's output size");
    bytes.chunks(W * H * 4).map(|c| c.to_vec()).collect()
}

/// (share within 1 LSB, share equal, max difference).
fn compare(a: &[u8], b: &[u8]) -> (f64, f64, u8) {
    let (mut near, mut equal, mut max) = (0, 0, 0u8);
    for (pa, pb) in a.chunks(4).zip(b.chunks(4)) {
        let d = pa.iter().zip(pb).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        max = max.max(d);
        near += (d <= 1) as usize;
        equal += (d == 0) as usize;
    }
    let n = (a.len() / 4) as f64;
    (near as f64 / n, equal as f64 / n, max)
}

const X: f32 = 1.0 / 64.0;

fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    let wraps = [
        ("repeat", GL_REPEAT),
        ("clamp", GL_CLAMP),
        ("edge", GL_CLAMP_TO_EDGE),
        ("border", GL_CLAMP_TO_BORDER),
        ("mirror", GL_MIRRORED_REPEAT),
    ];
    // Magnified 16×16 over s, t ∈ [−0.75, 1.75]: every wrap mode, both filters, with a border colour.
    let wide = [-0.75, 2.5 * X, 0.0, -0.75, 0.0, 2.5 * X, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    for (wn, w) in wraps {
        for (fname, f) in [("nearest", GL_NEAREST), ("linear", GL_LINEAR)] {
            let mut c =
                case(Box::leak(format!("mag_{fname}_{wn}").into_boxed_str())).filters(f, f).wraps(w).coords(wide);
            c.border = [0.2, 0.4, 0.6, 0.8];
            v.push(c);
        }
    }
    // Non-power-of-two sizes (the REPEAT arithmetic differs).
    for (wn, w) in [("repeat", GL_REPEAT), ("mirror", GL_MIRRORED_REPEAT), ("edge", GL_CLAMP_TO_EDGE)] {
        for (fname, f) in [("nearest", GL_NEAREST), ("linear", GL_LINEAR)] {
            let mut c =
                case(Box::leak(format!("npot_{fname}_{wn}").into_boxed_str())).filters(f, f).wraps(w).coords(wide);
            c.size = [12, 10, 1];
            v.push(c);
        }
    }
    // Minified mipmap chains: every minification filter, at LODs with fractions (3/4 and 5/2 texels per pixel
    // on a 64×64 chain), and a magnification filter that differs.
    let minify = [0.0, 3.0 * X, 0.5 * X, 0.0, 0.25 * X, 2.5 * X, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    for (mn, m) in [
        ("nn", GL_NEAREST_MIPMAP_NEAREST),
        ("ln", GL_LINEAR_MIPMAP_NEAREST),
        ("nl", GL_NEAREST_MIPMAP_LINEAR),
        ("ll", GL_LINEAR_MIPMAP_LINEAR),
        ("linear", GL_LINEAR),
    ] {
        for (wn, w) in [("repeat", GL_REPEAT), ("border", GL_CLAMP_TO_BORDER)] {
            let c = case(Box::leak(format!("min_{mn}_{wn}").into_boxed_str()))
                .filters(m, GL_LINEAR)
                .wraps(w)
                .coords(minify)
                .mip(64);
            v.push(c);
        }
    }
    // Projective coordinates (q from 1 to 4 across the window): the LOD changes from quad to quad, through
    // magnification into minification.
    let proj = [0.0, 2.0 * X, 0.25 * X, 0.0, 0.0, 2.0 * X, 0.0, 0.0, 0.0, 1.0, 3.0 * X, 0.0];
    for (mn, m, mag) in [
        ("ll", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
        ("nl_mag_nearest", GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST),
        ("ln_mag_linear", GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR),
        ("nn", GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
    ] {
        for (wn, w) in [("repeat", GL_REPEAT), ("mirror", GL_MIRRORED_REPEAT)] {
            let c = case(Box::leak(format!("proj_{mn}_{wn}").into_boxed_str()))
                .filters(m, mag)
                .wraps(w)
                .coords(proj)
                .mip(32);
            v.push(c);
        }
    }
    // LOD bias (object and unit), MIN/MAX_LOD, BASE/MAX_LEVEL.
    let mut c = case("bias").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).coords(proj).mip(32);
    c.obj_bias = 0.5;
    c.unit_bias = 0.25;
    v.push(c.clone());
    c.name = "bias_negative";
    c.obj_bias = -1.5;
    v.push(c.clone());
    let mut c = case("lod_clamps").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).coords(proj).mip(32);
    c.min_lod = 1.25;
    c.max_lod = 2.5;
    v.push(c.clone());
    c.name = "levels_base_max";
    c.min_lod = -1000.0;
    c.max_lod = 1000.0;
    c.base = 1;
    c.max_level = 3;
    v.push(c.clone());
    c.name = "lod_equal";
    c.base = 0;
    c.max_level = 1000;
    c.min_lod = 1.5;
    c.max_lod = 1.5;
    v.push(c);
    // 1D and 3D.
    let mut c = case("tex1d_linear_mip").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).coords(proj);
    c.target = 1;
    c = c.mip(64);
    c.size = [64, 1, 1];
    v.push(c);
    let mut c = case("tex3d_linear").filters(GL_LINEAR, GL_LINEAR);
    c.target = 3;
    c.size = [8, 8, 8];
    c.p = [-0.25, 1.5 * X, 0.0, 0.0, 0.0, 1.25 * X, 0.125, 0.25 * X, 0.5 * X, 1.0, 0.0, 0.0];
    v.push(c.clone());
    c.name = "tex3d_mip";
    c = c.filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).mip(32);
    c.p = [0.0, 2.0 * X, 0.0, 0.0, 0.0, 1.5 * X, 0.0, 1.0 * X, 0.75 * X, 1.0, 2.0 * X, 0.0];
    v.push(c);
    // Cube maps: directions sweeping across faces.
    let cube = [-1.0, 2.0 * X, 0.0, 1.0, 0.0, -2.0 * X, 0.75, -1.5 * X, 0.5 * X, 1.0, 0.0, 0.0];
    for (mn, m, mag) in [
        ("nearest", GL_NEAREST, GL_NEAREST),
        ("linear", GL_LINEAR, GL_LINEAR),
        ("ll", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
        ("nn_mag_nearest", GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
    ] {
        let mut c = case(Box::leak(format!("cube_{mn}").into_boxed_str())).filters(m, mag).coords(cube);
        c.target = 6;
        c = c.mip(16);
        v.push(c);
    }
    let mut c = case("cube_levels").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).coords(cube);
    c.target = 6;
    c.fmt = 7;
    c = c.mip(16);
    v.push(c);
    let mut c = case("cube_projective").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    c.target = 6;
    c = c.mip(16);
    c.p = [-1.0, 2.0 * X, 0.0, 1.0, 0.0, -2.0 * X, 0.75, -1.5 * X, 0.5 * X, -1.0, 0.0, 1.0 * X];
    v.push(c);
    // Other 8-bit formats, with a border colour (its reduction to the base format).
    for (fname, f) in [("rgb8", 1), ("l8", 2), ("a8", 3), ("la8", 4), ("i8", 5)] {
        let mut c = case(Box::leak(format!("fmt_{fname}_border").into_boxed_str()))
            .filters(GL_LINEAR, GL_LINEAR)
            .wraps(GL_CLAMP_TO_BORDER)
            .coords(wide);
        c.fmt = f;
        c.border = [0.2, 0.4, 0.6, 0.8];
        v.push(c);
    }
    // Depth textures: comparison (r from 0 to 1 across the window) and the depth texture modes.
    let shadow = [0.0, 1.0 * X, 0.0, 0.0, 0.0, 1.0 * X, 0.0, 0.5 * X, 0.5 * X, 1.0, 0.0, 0.0];
    for (fname, f) in [("nearest", GL_NEAREST), ("linear", GL_LINEAR)] {
        for (dn, d) in [("luminance", GL_LUMINANCE), ("intensity", GL_INTENSITY), ("alpha", GL_ALPHA)] {
            let mut c = case(Box::leak(format!("shadow_{fname}_{dn}").into_boxed_str())).filters(f, f).coords(shadow);
            c.fmt = 6;
            c.cmp_mode = GL_COMPARE_R_TO_TEXTURE;
            c.depth_mode = d;
            v.push(c);
        }
    }
    let mut c = case("shadow_gequal_border").filters(GL_LINEAR, GL_LINEAR).coords(wide).wraps(GL_CLAMP_TO_BORDER);
    c.fmt = 6;
    c.cmp_mode = GL_COMPARE_R_TO_TEXTURE;
    c.cmp_func = GL_GEQUAL;
    c.border = [0.5, 0.0, 0.0, 0.0];
    c.p[6] = 0.25;
    c.p[8] = 0.5 * X;
    v.push(c);
    let mut c = case("depth_values").filters(GL_LINEAR, GL_LINEAR).coords(wide);
    c.fmt = 6;
    v.push(c);
    // The same magnified quads with a depth test (llvmpipe's linear rasterizer is not used then).
    for name in ["mag_nearest_repeat", "mag_linear_repeat", "mag_linear_edge"] {
        let mut c = v.iter().find(|c| c.name == name).unwrap().clone();
        c.name = Box::leak(format!("{name}_depth_test").into_boxed_str());
        c.depth_test = true;
        v.push(c);
    }
    v
}

#[test]
fn sampling_matches_llvmpipe() {
    let cases = cases();
    let mesa = osmesa(&cases);
    let mut report = String::new();
    let mut bad = Vec::new();
    for (c, m) in cases.iter().zip(&mesa) {
        let mut ours = c.render();
        // GL_REPLACE keeps the fragment's colour (white) where the texture has no colour: alpha textures.
        if c.fmt == 3 || (c.fmt == 6 && c.depth_mode == GL_ALPHA) {
            for px in ours.chunks_mut(4) {
                px[..3].fill(255);
            }
        }
        let (near, equal, max) = compare(&ours, m);
        if std::env::var("SAMPLE_DEBUG").is_ok_and(|v| v == c.name) {
            for (i, (a, b)) in ours.chunks(4).zip(m.chunks(4)).enumerate() {
                if a != b {
                    println!("{} ({}, {}): ours {a:?} mesa {b:?}", c.name, i % W, i / W);
                }
            }
        }
        report += &format!(
            "{:28} within 1 LSB {:7.3}%  equal {:7.3}%  max diff {max}\n",
            c.name,
            near * 100.0,
            equal * 100.0
        );
        if equal < 1.0 {
            bad.push(c.name);
        }
    }
    println!("{report}");
    // Every case is bit-exact (measured: all pixels equal, not only within 1 LSB).
    assert!(bad.is_empty(), "cases with pixels differing from llvmpipe: {bad:?}\n{report}");
    // The quad orientation matters where the LOD varies along y: the quads taken upside down must not match.
    let (i, c) = cases.iter().enumerate().find(|(_, c)| c.name == "proj_ll_repeat").unwrap();
    let flipped = Case { flip: true, ..c.clone() }.render();
    let (near, _, _) = compare(&flipped, &mesa[i]);
    assert!(near < 0.95, "the flipped quads matched {near}: the orientation test is not sensitive");
}

/// The cost of `sample_quad` per quad, printed (run with --nocapture; a benchmark note, not an assertion).
#[test]
fn cost_per_quad() {
    let configs = [
        ("rgba8 nearest repeat (8-bit path)", case("a").filters(GL_NEAREST, GL_NEAREST)),
        ("rgba8 linear repeat (8-bit path)", case("b").filters(GL_LINEAR, GL_LINEAR)),
        ("rgba8 linear mipmap linear (8-bit path)", case("c").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).mip(64)),
        ("rgba8 linear border (float path)", case("d").filters(GL_LINEAR, GL_LINEAR).wraps(GL_CLAMP_TO_BORDER)),
        (
            "rgba8 linear mipmap linear border (float path)",
            case("e").filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).wraps(GL_CLAMP_TO_BORDER).mip(64),
        ),
    ];
    for (name, c) in configs {
        let sampler = Sampler::new(&c.object(), 0.0).unwrap();
        let n = 200_000;
        let mut out = [[0.0f32; 4]; 4];
        let mut acc = 0.0f32;
        let t = std::time::Instant::now();
        for k in 0..n {
            let s = (k % 977) as f32 * (1.0 / 977.0);
            let d = 1.3 / 64.0;
            let coords = [[s, s, 0.0, 1.0], [s + d, s, 0.0, 1.0], [s, s + d, 0.0, 1.0], [s + d, s + d, 0.0, 1.0]];
            sample_quad(&sampler, &coords, &mut out);
            acc += out[3][0];
        }
        let ns = t.elapsed().as_nanos() as f64 / n as f64;
        println!("{name:48} {ns:7.1} ns per quad ({acc})");
    }
}

//! softgl's GLU image functions against Mesa's GLU 9.0.2, call by call and byte by byte:
//! `tests/glu_trace/mipmap_trace.c`, linked against the system's libGLU with its own glGetIntegerv, glGetString,
//! glPixelStorei, glTexImage1D/2D and glGetTexLevelParameteriv over a simulated GL state, prints every GL call
//! GLU makes, with the bytes of each image GLU hands over as GL would read them under the unpack state GLU has
//! set; `softgl::glu::mipmap` must make the same calls, in the same order, with the same bytes and the same
//! return code. gluScaleImage's output buffer is compared byte for byte.
//!
//! The cases: gluScaleImage for every format × type GLU accepts (to the same type and to another), enlarging and
//! shrinking odd sizes, exact halving, 1×N and N×1, under caller pixel stores (row length, skips, alignment,
//! swap bytes, lsb first); gluBuild{1,2}DMipmaps and gluBuild{1,2}DMipmapLevels for every format × type, power-
//! of-two and odd sizes, sizes above the simulated maximum texture size, 1×N and N×1, GL below 1.1 (no proxy),
//! user / base / max levels, and every GLU error. Where GL reads a row past the end of the buffer GLU hands over
//! (the first scaled 2D level goes to GL unpadded under the caller's alignment), the bytes past the buffer are
//! heap garbage in Mesa and are left out of the comparison (softgl prints them as `??`). Bytes of GLU's scratch
//! images it never writes (a packed type's 1D image scaled as one component per pixel; the *Levels halving of an
//! odd width reading past the halved image) are zeros on both sides: the tracer runs with glibc's M_PERTURB
//! filling allocated blocks with 0. The client image is followed by zeros in the tracer: GLU's scalers read a pixel
//! past its end with weight 0 (which matters for floats, NaN · 0 being NaN), and softgl reads bytes outside the
//! client's slice as 0. Left out: a packed type's 3D image 1 pixel wide or high but not both (Mesa's packed
//! slice halver steps two images per pixel and reads heap memory past its buffer), and 3D scaling under pack
//! states with padding or skips (Mesa's internal 3D scaler packs under the caller's pack state into a buffer of
//! the unpadded size and overruns the heap).

use softgl::enums::*;
use softgl::glu::mipmap::{self, TexCalls};
use softgl::state::PixelStore;
use std::collections::HashMap;
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// The simulated GL, printing each call as the tracer does.
struct Sim {
    state: HashMap<u32, i32>,
    proxy: (i32, i32, i32),
    version: bool,
    out: Vec<String>,
}

fn comps(format: u32) -> usize {
    match format {
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        GL_LUMINANCE_ALPHA => 2,
        _ => 1,
    }
}

fn group_bytes(format: u32, ty: u32) -> usize {
    match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => comps(format),
        GL_UNSIGNED_SHORT | GL_SHORT => 2 * comps(format),
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4 * comps(format),
        GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV => 1,
        GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV => 4,
        _ => 2,
    }
}

impl Sim {
    fn new(max: i32, version: bool, unpack: &[i32; 8], pack: &[i32; 8]) -> Sim {
        let mut state = HashMap::new();
        for (p, v) in UNPACK.iter().zip(unpack).chain(PACK.iter().zip(pack)) {
            state.insert(*p, *v);
        }
        state.insert(GL_MAX_TEXTURE_SIZE, max);
        Sim { state, proxy: (0, 0, 0), version, out: Vec::new() }
    }

    fn get(&self, p: u32) -> i32 {
        self.state.get(&p).copied().unwrap_or(0)
    }

    fn image(&self, (w, h, d): (i32, i32, i32), format: u32, ty: u32, pixels: Option<&[u8]>) -> String {
        let Some(p) = pixels else { return "null".into() };
        let gs = group_bytes(format, ty);
        let len = if self.get(GL_UNPACK_ROW_LENGTH) > 0 { self.get(GL_UNPACK_ROW_LENGTH) } else { w } as usize;
        let align = self.get(GL_UNPACK_ALIGNMENT).max(1) as usize;
        let stride = (len * gs).div_ceil(align) * align;
        let rows =
            if d > 0 && self.get(GL_UNPACK_IMAGE_HEIGHT) > 0 { self.get(GL_UNPACK_IMAGE_HEIGHT) } else { h } as usize;
        let mut s = String::new();
        for z in 0..d.max(1) as usize {
            if z > 0 {
                s.push('/');
            }
            let image = if d > 0 { (self.get(GL_UNPACK_SKIP_IMAGES) as usize + z) * rows } else { 0 };
            for r in 0..h.max(0) as usize {
                if r > 0 {
                    s.push('|');
                }
                let start = (image + self.get(GL_UNPACK_SKIP_ROWS) as usize + r) * stride
                    + self.get(GL_UNPACK_SKIP_PIXELS) as usize * gs;
                for i in 0..w.max(0) as usize * gs {
                    match p.get(start + i) {
                        Some(b) => s.push_str(&format!("{b:02x}")),
                        None => s.push_str("??"),
                    }
                }
            }
        }
        s
    }
}

impl TexCalls for Sim {
    fn get_integer(&mut self, pname: u32) -> i32 {
        self.out.push(format!("GI {pname}"));
        self.get(pname)
    }
    fn get_string(&mut self, name: u32) -> Option<Vec<u8>> {
        self.out.push(format!("GS {name}"));
        Some(if self.version { b"2.1 Mesa".to_vec() } else { b"1.0".to_vec() })
    }
    fn pixel_store(&mut self, pname: u32, param: i32) {
        self.out.push(format!("PS {pname} {param}"));
        self.state.insert(pname, param);
    }
    fn tex_image_1d(
        &mut self,
        target: u32,
        level: i32,
        ifmt: i32,
        w: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        if target == GL_PROXY_TEXTURE_1D {
            self.proxy = (w, 1, 1);
        }
        let img = self.image((w, 1, 0), format, ty, pixels);
        self.out.push(format!("TI1 {target} {level} {ifmt} {w} {border} {format} {ty} {img}"));
    }
    fn tex_image_2d(
        &mut self,
        target: u32,
        level: i32,
        ifmt: i32,
        w: i32,
        h: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        if target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP {
            self.proxy = (w, h, 1);
        }
        let img = self.image((w, h, 0), format, ty, pixels);
        self.out.push(format!("TI2 {target} {level} {ifmt} {w} {h} {border} {format} {ty} {img}"));
    }
    fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        ifmt: i32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        if target == GL_PROXY_TEXTURE_3D {
            self.proxy = (w, h, d);
        }
        let img = self.image((w, h, d), format, ty, pixels);
        self.out.push(format!("TI3 {target} {level} {ifmt} {w} {h} {d} {border} {format} {ty} {img}"));
    }
    fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> i32 {
        self.out.push(format!("GTLP {target} {level} {pname}"));
        let lim = self.get(GL_MAX_TEXTURE_SIZE) >> level;
        let (w, h, d) = self.proxy;
        if w >= 0 && h >= 0 && d >= 0 && w <= lim && h <= lim && d <= lim { w } else { 0 }
    }
}

const UNPACK: [u32; 8] = [
    GL_UNPACK_ALIGNMENT,
    GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS,
    GL_UNPACK_SWAP_BYTES,
    GL_UNPACK_LSB_FIRST,
    GL_UNPACK_SKIP_IMAGES,
    GL_UNPACK_IMAGE_HEIGHT,
];

const PACK: [u32; 8] = [
    GL_PACK_ALIGNMENT,
    GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS,
    GL_PACK_SWAP_BYTES,
    GL_PACK_LSB_FIRST,
    GL_PACK_SKIP_IMAGES,
    GL_PACK_IMAGE_HEIGHT,
];

/// The 2D store padded with no image height and no skipped images, and the default pack state.
fn with3(s: [i32; 6]) -> [i32; 8] {
    [s[0], s[1], s[2], s[3], s[4], s[5], 0, 0]
}
const PACK_DEFAULT: [i32; 8] = [4, 0, 0, 0, 0, 0, 0, 0];

fn store(s: &[i32]) -> PixelStore {
    PixelStore {
        alignment: s[0],
        row_length: s[1],
        skip_rows: s[2],
        skip_pixels: s[3],
        swap_bytes: s[4] != 0,
        lsb_first: s[5] != 0,
        ..PixelStore::default()
    }
}

enum Case {
    Scale {
        format: u32,
        win: i32,
        hin: i32,
        tin: u32,
        wout: i32,
        hout: i32,
        tout: u32,
        outlen: usize,
        unpack: [i32; 6],
        pack: [i32; 6],
        data: Vec<u8>,
    },
    Mip {
        kind: i32,
        target: u32,
        ifmt: i32,
        size: (i32, i32, i32),
        format: u32,
        ty: u32,
        levels: [i32; 3],
        max: i32,
        version: bool,
        unpack: [i32; 8],
        pack: [i32; 8],
        data: Vec<u8>,
    },
}

fn hex(b: &[u8]) -> String {
    b.iter().map(|v| format!("{v:02x}")).collect()
}

fn join(s: &[i32]) -> String {
    s.iter().map(|v| v.to_string()).collect::<Vec<_>>().join(" ")
}

impl Case {
    fn line(&self) -> String {
        match self {
            Case::Scale { format, win, hin, tin, wout, hout, tout, outlen, unpack, pack, data } => format!(
                "S {format} {win} {hin} {tin} {wout} {hout} {tout} {outlen} {} {} {}",
                join(unpack),
                join(pack),
                hex(data)
            ),
            Case::Mip { kind, target, ifmt, size: (w, h, d), format, ty, levels, max, version, unpack, pack, data } => {
                format!(
                    "M {kind} {target} {ifmt} {w} {h} {d} {format} {ty} {} {} {} {max} {} {} {} {}",
                    levels[0],
                    levels[1],
                    levels[2],
                    *version as i32,
                    join(unpack),
                    join(pack),
                    hex(data)
                )
            }
        }
    }

    fn softgl(&self) -> Vec<String> {
        match self {
            Case::Scale { format, win, hin, tin, wout, hout, tout, outlen, unpack, pack, data } => {
                let mut out = vec![0xa5u8; *outlen];
                let r = mipmap::scale_image(
                    *format,
                    *win,
                    *hin,
                    *tin,
                    data,
                    *wout,
                    *hout,
                    *tout,
                    &mut out,
                    &store(unpack),
                    &store(pack),
                );
                vec![format!("RET {}", r.err().map_or(0, |e| e.code())), format!("OUT {}", hex(&out))]
            }
            Case::Mip { kind, target, ifmt, size: (w, h, d), format, ty, levels, max, version, unpack, pack, data } => {
                let mut sim = Sim::new(*max, *version, unpack, pack);
                let [u, b, m] = *levels;
                let (t, i, f, y) = (*target, *ifmt, *format, *ty);
                let (w, h, d) = (*w, *h, *d);
                let r = match kind {
                    1 => mipmap::build_1d_mipmaps(&mut sim, t, i, w, f, y, data),
                    2 => mipmap::build_2d_mipmaps(&mut sim, t, i, w, h, f, y, data),
                    3 => mipmap::build_3d_mipmaps(&mut sim, t, i, w, h, d, f, y, data),
                    11 => mipmap::build_1d_mipmap_levels(&mut sim, t, i, w, f, y, u, b, m, data),
                    12 => mipmap::build_2d_mipmap_levels(&mut sim, t, i, w, h, f, y, u, b, m, data),
                    _ => mipmap::build_3d_mipmap_levels(&mut sim, t, i, w, h, d, f, y, u, b, m, data),
                };
                sim.out.push(format!("RET {}", r.err().map_or(0, |e| e.code())));
                sim.out
            }
        }
    }
}

const FORMATS: [u32; 13] = [
    GL_COLOR_INDEX,
    GL_STENCIL_INDEX,
    GL_DEPTH_COMPONENT,
    GL_RED,
    GL_GREEN,
    GL_BLUE,
    GL_ALPHA,
    GL_RGB,
    GL_RGBA,
    GL_BGR,
    GL_BGRA,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
];

const TYPES: [u32; 20] = [
    GL_UNSIGNED_BYTE,
    GL_BYTE,
    GL_BITMAP,
    GL_UNSIGNED_SHORT,
    GL_SHORT,
    GL_UNSIGNED_INT,
    GL_INT,
    GL_FLOAT,
    GL_UNSIGNED_BYTE_3_3_2,
    GL_UNSIGNED_BYTE_2_3_3_REV,
    GL_UNSIGNED_SHORT_5_6_5,
    GL_UNSIGNED_SHORT_5_6_5_REV,
    GL_UNSIGNED_SHORT_4_4_4_4,
    GL_UNSIGNED_SHORT_4_4_4_4_REV,
    GL_UNSIGNED_SHORT_5_5_5_1,
    GL_UNSIGNED_SHORT_1_5_5_5_REV,
    GL_UNSIGNED_INT_8_8_8_8,
    GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_INT_10_10_10_2,
    GL_UNSIGNED_INT_2_10_10_10_REV,
];

fn is_packed(ty: u32) -> bool {
    TYPES[8..].contains(&ty)
}

/// Whether GLU accepts the combination (a packed type holds RGB or RGBA / BGRA only).
fn fits(format: u32, ty: u32) -> bool {
    match ty {
        GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV | GL_UNSIGNED_SHORT_5_6_5 | GL_UNSIGNED_SHORT_5_6_5_REV => {
            format == GL_RGB
        }
        t if is_packed(t) => format == GL_RGBA || format == GL_BGRA,
        _ => true,
    }
}

/// A deterministic xorshift stream.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}

/// `n` bytes of client image of type `ty`: floats mostly in −0.25..1.25 with a few large and special values,
/// other types random bytes.
fn data(rng: &mut Rng, ty: u32, n: usize) -> Vec<u8> {
    if ty == GL_FLOAT {
        let mut v = Vec::with_capacity(n);
        while v.len() < n {
            let r = rng.next();
            let f = match r % 64 {
                0 => f32::NAN,
                1 => 1e9,
                2 => -3.5,
                _ => (r >> 16) as u32 as f32 / u32::MAX as f32 * 1.5 - 0.25,
            };
            v.extend_from_slice(&f.to_le_bytes());
        }
        v.truncate(n);
        v
    } else {
        (0..n).map(|_| rng.next() as u8).collect()
    }
}

const STORES: [[i32; 6]; 4] = [[4, 0, 0, 0, 0, 0], [1, 9, 1, 2, 1, 1], [8, 0, 2, 1, 0, 0], [2, 11, 0, 3, 1, 0]];

fn cases() -> Vec<Case> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut v = Vec::new();
    let sizes = [(5, 3, 8, 4), (7, 5, 3, 2), (4, 4, 2, 2), (1, 6, 3, 2), (6, 1, 2, 3), (3, 3, 7, 7), (9, 4, 4, 9)];
    for (fi, &format) in FORMATS.iter().enumerate() {
        for (ti, &tin) in TYPES.iter().enumerate() {
            if !fits(format, tin) {
                continue;
            }
            let other =
                TYPES.iter().copied().filter(|&t| fits(format, t) && t != tin).nth((fi + ti) % 5).unwrap_or(tin);
            for (si, &(win, hin, wout, hout)) in sizes.iter().enumerate() {
                for tout in [tin, other] {
                    let unpack = STORES[(fi + ti + si) % 4];
                    let pack = STORES[(fi + 2 * ti + si + 1) % 4];
                    let n = mipmap::image_bytes(win, hin, format, tin, &store(&unpack)).unwrap();
                    let outlen = mipmap::image_bytes(wout, hout, format, tout, &store(&pack)).unwrap() + 3;
                    let data = data(&mut rng, tin, n);
                    v.push(Case::Scale { format, win, hin, tin, wout, hout, tout, outlen, unpack, pack, data });
                }
            }
        }
    }
    // gluScaleImage's errors and zero sizes.
    let d = STORES[0];
    for (format, win, hin, tin, tout) in [
        (GL_RGB, 0, -1, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE),
        (GL_RGB, -1, 2, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE),
        (0x1234, 2, 2, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE),
        (GL_RGB, 2, 2, 0x1234, GL_UNSIGNED_BYTE),
        (GL_RGB, 2, 2, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_4_4_4_4),
        (GL_RGBA, 2, 2, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE),
    ] {
        v.push(Case::Scale {
            format,
            win,
            hin,
            tin,
            wout: 3,
            hout: 3,
            tout,
            outlen: 64,
            unpack: d,
            pack: d,
            data: vec![7; 64],
        });
    }

    // The builders.
    let sizes_2d = [(8, 8), (5, 3), (100, 3), (1, 7), (7, 1), (16, 4), (3, 129), (2, 2), (1, 1)];
    let sizes_1d = [8, 5, 100, 1, 6, 64];
    for (fi, &format) in FORMATS.iter().enumerate() {
        for (ti, &ty) in TYPES.iter().enumerate() {
            if !fits(format, ty) && (fi + ti) % 3 != 0 {
                continue;
            }
            for (si, &(w, h)) in sizes_2d.iter().enumerate() {
                let unpack = STORES[(fi + ti + si) % 4];
                let n = mipmap::image_bytes(w, h, format, ty, &store(&unpack)).unwrap();
                let data = data(&mut rng, ty, n);
                let (version, max) = if si == 5 { (false, 8) } else { (true, 64) };
                let target = if si == 6 { GL_TEXTURE_CUBE_MAP_POSITIVE_Y } else { GL_TEXTURE_2D };
                v.push(Case::Mip {
                    kind: 2,
                    target,
                    ifmt: 4,
                    size: (w, h, 1),
                    format,
                    ty,
                    levels: [0; 3],
                    max,
                    version,
                    unpack: with3(unpack),
                    pack: PACK_DEFAULT,
                    data,
                });
            }
            for (si, &w) in sizes_1d.iter().enumerate() {
                let unpack = STORES[(fi + 2 * ti + si) % 4];
                let n = mipmap::image_bytes(w, 1, format, ty, &store(&unpack)).unwrap();
                let data = data(&mut rng, ty, n);
                let max = if si == 5 { 16 } else { 64 };
                v.push(Case::Mip {
                    kind: 1,
                    target: GL_TEXTURE_1D,
                    ifmt: 3,
                    size: (w, 1, 1),
                    format,
                    ty,
                    levels: [0; 3],
                    max,
                    version: si != 4,
                    unpack: with3(unpack),
                    pack: PACK_DEFAULT,
                    data,
                });
            }
            // The Levels variants: user / base / max, non-power-of-two sides, illegal levels.
            let level_cases: [(i32, i32, [i32; 3]); 6] = [
                (8, 4, [0, 0, 3]),
                (16, 16, [2, 3, 5]),
                (6, 8, [0, 0, 3]),
                (32, 5, [1, 1, 6]),
                (8, 8, [0, 1, 2]),
                (4, 4, [1, 0, 2]),
            ];
            for (li, &(w, h, levels)) in level_cases.iter().enumerate() {
                let unpack = STORES[(fi + ti + li) % 4];
                let n = mipmap::image_bytes(w, h, format, ty, &store(&unpack)).unwrap();
                let data = data(&mut rng, ty, n);
                v.push(Case::Mip {
                    kind: 12,
                    target: GL_TEXTURE_2D,
                    ifmt: 4,
                    size: (w, h, 1),
                    format,
                    ty,
                    levels,
                    max: 64,
                    version: true,
                    unpack: with3(unpack),
                    pack: PACK_DEFAULT,
                    data: data.clone(),
                });
                let n = mipmap::image_bytes(w, 1, format, ty, &store(&unpack)).unwrap();
                let data1 = data.get(..n).map(<[u8]>::to_vec).unwrap_or_else(|| vec![0; n]);
                v.push(Case::Mip {
                    kind: 11,
                    target: GL_TEXTURE_1D,
                    ifmt: 4,
                    size: (w, 1, 1),
                    format,
                    ty,
                    levels,
                    max: 64,
                    version: true,
                    unpack: with3(unpack),
                    pack: PACK_DEFAULT,
                    data: data1,
                });
            }
        }
    }
    // The 3D builders: power-of-two, scaled (through GLU's 16-bit 3D scaler, under the caller's pack state),
    // above the maximum, slices and columns, and the Levels variant; under 3D unpack states.
    let sizes_3d = [(4, 4, 4), (3, 5, 2), (1, 1, 8), (8, 1, 4), (1, 4, 4), (5, 4, 1), (16, 8, 2), (2, 2, 3)];
    let stores_3d: [[i32; 8]; 4] =
        [[4, 0, 0, 0, 0, 0, 0, 0], [1, 9, 1, 2, 1, 0, 1, 7], [8, 0, 2, 1, 0, 0, 0, 0], [2, 5, 0, 0, 1, 0, 2, 0]];
    // Pack states that keep Mesa inside its scratch image (its internal gluScaleImage3D packs the scaled image
    // under the caller's pack state into a buffer of the unpadded size: padding or skips overrun the heap).
    let packs_3d: [[i32; 8]; 3] = [[1, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0], [1, 0, 0, 0, 0, 1, 0, 0]];
    for (fi, &format) in FORMATS.iter().enumerate() {
        for (ti, &ty) in TYPES.iter().enumerate() {
            if ty == GL_BITMAP || !fits(format, ty) {
                continue;
            }
            for (si, &(w, h, d)) in sizes_3d.iter().enumerate() {
                if is_packed(ty) && (w == 1) != (h == 1) {
                    // Mesa's packed slice halver steps two images per pixel and reads past its buffer.
                    continue;
                }
                let unpack = stores_3d[(fi + ti + si) % 4];
                let pack = packs_3d[(fi + 2 * ti + si) % 3];
                let n = mipmap::image_bytes_3d(w, h, d, format, ty, &store(&unpack), unpack[7], unpack[6]).unwrap();
                let data = data(&mut rng, ty, n);
                let max = if si == 6 { 8 } else { 64 };
                v.push(Case::Mip {
                    kind: 3,
                    target: GL_TEXTURE_3D,
                    ifmt: 4,
                    size: (w, h, d),
                    format,
                    ty,
                    levels: [0; 3],
                    max,
                    version: true,
                    unpack,
                    pack,
                    data: data.clone(),
                });
                let levels = if w * h * d > 16 { [1, 1, 4] } else { [0, 0, 3] };
                v.push(Case::Mip {
                    kind: 13,
                    target: GL_TEXTURE_3D,
                    ifmt: 4,
                    size: (w, h, d),
                    format,
                    ty,
                    levels,
                    max,
                    version: true,
                    unpack,
                    pack,
                    data,
                });
            }
        }
    }
    // The builders' errors.
    for (kind, w, h, format, ty, levels) in [
        (2, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, [0; 3]),
        (2, 4, -3, GL_RGB, GL_UNSIGNED_BYTE, [0; 3]),
        (1, -1, 1, GL_RGB, GL_UNSIGNED_BYTE, [0; 3]),
        (2, 4, 4, 0x1234, GL_UNSIGNED_BYTE, [0; 3]),
        (2, 4, 4, GL_RGB, 0x1234, [0; 3]),
        (12, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, [0, 0, 2]),
        (11, 4, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, [0, 0, 2]),
        (12, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, [0, 0, 3]),
        (12, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, [1, 0, 1]),
        (12, 6, 5, GL_RGB, GL_UNSIGNED_BYTE, [0, 0, 0]),
        (11, 4, 1, GL_RGB, GL_UNSIGNED_BYTE, [0, 2, 1]),
        (12, -4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, [0, 0, 2]),
        (3, 4, 4, GL_RGB, GL_BITMAP, [0; 3]),
        (3, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, [0; 3]),
        (13, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, [0, 0, 3]),
        (13, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, [0, 0, 1]),
    ] {
        v.push(Case::Mip {
            kind,
            target: GL_TEXTURE_2D,
            ifmt: 3,
            size: (w, h, 1),
            format,
            ty,
            levels,
            max: 64,
            version: true,
            unpack: with3(d),
            pack: PACK_DEFAULT,
            data: vec![1; 256],
        });
    }
    v
}

/// Compiles the tracer against the system's GLU; panics with the install hint when that fails.
fn build_tracer() -> PathBuf {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::current_exe().expect("current_exe");
    let dir = exe.parent().and_then(|d| d.parent()).expect("target/<profile>").join("glu_trace");
    std::fs::create_dir_all(&dir).expect("create target/<profile>/glu_trace");
    let out = dir.join("mipmap_trace");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let r = Command::new(&cc)
        .arg(crate_dir.join("tests/glu_trace/mipmap_trace.c"))
        .args(["-O1", "-o"])
        .arg(&out)
        .args(["-lGLU", "-lm"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(
        r.status.success(),
        "building the GLU tracer failed (install libglu1-mesa-dev: scripts/test.sh does): {}",
        String::from_utf8_lossy(&r.stderr)
    );
    out
}

/// Whether softgl's line matches Mesa's, `??` in softgl's standing for any byte.
fn same(ours: &str, theirs: &str) -> bool {
    ours.len() == theirs.len()
        && ours.bytes().zip(theirs.bytes()).all(|(a, b)| a == b || (a == b'?' && b.is_ascii_hexdigit()))
}

#[test]
fn image_functions_make_mesa_glus_calls_and_bytes() {
    let tracer = build_tracer();
    let cases = cases();
    let input: String = cases.iter().map(|c| c.line() + "\n").collect();
    let mut child = Command::new(&tracer)
        // Without the thread cache, every allocation goes through glibc's M_PERTURB fill.
        .env("GLIBC_TUNABLES", "glibc.malloc.tcache_count=0")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", tracer.display()));
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let output = child.wait_with_output().expect("tracer output");
    writer.join().expect("writer thread").expect("write the cases");
    assert!(output.status.success(), "the tracer failed");
    let text = String::from_utf8(output.stdout).expect("utf-8 trace");

    let mut mesa: Vec<Vec<String>> = Vec::new();
    for line in text.lines() {
        if line.starts_with("CASE ") {
            mesa.push(Vec::new());
        } else {
            mesa.last_mut().expect("a CASE line first").push(line.to_string());
        }
    }
    assert_eq!(mesa.len(), cases.len(), "the tracer answered every case");

    let (mut compared, mut calls, mut bytes) = (0, 0, 0);
    let mut failures = Vec::new();
    for (i, (case, theirs)) in cases.iter().zip(&mesa).enumerate() {
        let ours = case.softgl();
        // gluScaleImage reads the pixel store through glGetIntegerv; softgl's takes it as arguments.
        let theirs: Vec<&String> =
            theirs.iter().filter(|l| !(matches!(case, Case::Scale { .. }) && l.starts_with("GI "))).collect();
        compared += 1;
        calls += theirs.len();
        bytes += theirs.iter().map(|l| l.len() / 2).sum::<usize>();
        let at = ours.iter().zip(&theirs).position(|(a, b)| !same(a, b));
        if at.is_some() || ours.len() != theirs.len() {
            let at = at.unwrap_or(ours.len().min(theirs.len()));
            let line = case.line();
            failures.push(format!(
                "case {i} ({}): {} calls (softgl) vs {} (Mesa), first difference at call {at}:\n  softgl {:?}\n  Mesa   {:?}",
                &line[..line.len().min(120)],
                ours.len(),
                theirs.len(),
                ours.get(at).map(|s| &s[..s.len().min(400)]),
                theirs.get(at).map(|s| &s[..s.len().min(400)])
            ));
        }
    }
    println!("{compared} cases, {calls} GL calls and about {bytes} bytes compared");
    assert!(
        failures.is_empty(),
        "{} of {compared} cases differ:\n{}",
        failures.len(),
        failures[..failures.len().min(12)].join("\n")
    );
}

//! Compressed texture formats (GL 1.5 §3.8.3, ARB_texture_compression): the block formats softgl decodes, their
//! sizes, and their decoders, which give the texels Mesa 22.3's llvmpipe samples (probed: its glGetTexImage and
//! its drawing agree, byte for byte, with the arithmetic below on random blocks).
//!
//! S3TC (EXT_texture_compression_s3tc): 4×4 blocks of two RGB 5-6-5 end points, widened by repeating their top
//! bits, and 2-bit indices. The colours between the end points are 8-bit lerps c0 + ((c1 − c0) · w >> 8) (an
//! arithmetic shift, so it rounds down), w = 85 for 1/3 and 170 for 2/3; DXT1 blocks whose first end point is not
//! larger take the rounded mean (c0 + c1 + 1) / 2 and black (transparent in the RGBA form) instead. DXT3 adds 4-bit
//! alphas (k · 17); DXT5 (and RGTC, EXT/ARB_texture_compression_rgtc) 8-bit end points with 3-bit indices into
//! six lerps (w = ⌊k · 255 / 7⌋) or four (w = ⌊k · 255 / 5⌋) and 0, 255. The signed RGTC forms take signed end
//! points, −127 and 127 for the two constants, and read as max(v / 127, −1).
//!
//! ETC2 and EAC (GL 4.3 / ES 3.0 Annex C): ETC1's individual and differential modes and ETC2's T, H and planar
//! modes, the punch-through alpha form, EAC's 8-bit alpha and 11-bit R / RG channels (kept as 16 bits, (v << 5) |
//! (v >> 6), and read as floats, as Mesa keeps them). FXT1 (3DFX_texture_compression_FXT1): 8×4 blocks in four
//! modes, 5-bit colours widened by rounding (c · 255 / 31, not by repeating bits) and lerps rounded to nearest;
//! llvmpipe fetches FXT1 texels one by one as floats and filters them in floats, so softgl samples them so too.
//!
//! Deviations: softgl has no compressor. Mesa compresses images given to glTexImage with a compressed internal
//! format and sub-images given to glTexSubImage and glCopyTexSubImage; softgl stores the generic formats
//! (GL_COMPRESSED_RGB, ...) uncompressed, and refuses specific compressed formats in glTexImage / glCopyTexImage
//! and uncompressed updates of compressed images (GL_INVALID_OPERATION).

use crate::state::texture::Texels;

/// GL_COMPRESSED_RGB_S3TC_DXT1_EXT.
pub const GL_COMPRESSED_RGB_S3TC_DXT1_EXT: u32 = 0x83F0;
/// GL_COMPRESSED_RGBA_S3TC_DXT1_EXT.
pub const GL_COMPRESSED_RGBA_S3TC_DXT1_EXT: u32 = 0x83F1;
/// GL_COMPRESSED_RGBA_S3TC_DXT3_EXT.
pub const GL_COMPRESSED_RGBA_S3TC_DXT3_EXT: u32 = 0x83F2;
/// GL_COMPRESSED_RGBA_S3TC_DXT5_EXT.
pub const GL_COMPRESSED_RGBA_S3TC_DXT5_EXT: u32 = 0x83F3;
/// GL_COMPRESSED_RED_RGTC1.
pub const GL_COMPRESSED_RED_RGTC1: u32 = 0x8DBB;
/// GL_COMPRESSED_SIGNED_RED_RGTC1.
pub const GL_COMPRESSED_SIGNED_RED_RGTC1: u32 = 0x8DBC;
/// GL_COMPRESSED_RG_RGTC2.
pub const GL_COMPRESSED_RG_RGTC2: u32 = 0x8DBD;
/// GL_COMPRESSED_SIGNED_RG_RGTC2.
pub const GL_COMPRESSED_SIGNED_RG_RGTC2: u32 = 0x8DBE;
/// GL_COMPRESSED_R11_EAC.
pub const GL_COMPRESSED_R11_EAC: u32 = 0x9270;
/// GL_COMPRESSED_SIGNED_R11_EAC.
pub const GL_COMPRESSED_SIGNED_R11_EAC: u32 = 0x9271;
/// GL_COMPRESSED_RG11_EAC.
pub const GL_COMPRESSED_RG11_EAC: u32 = 0x9272;
/// GL_COMPRESSED_SIGNED_RG11_EAC.
pub const GL_COMPRESSED_SIGNED_RG11_EAC: u32 = 0x9273;
/// GL_COMPRESSED_RGB8_ETC2.
pub const GL_COMPRESSED_RGB8_ETC2: u32 = 0x9274;
/// GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2.
pub const GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2: u32 = 0x9276;
/// GL_COMPRESSED_RGBA8_ETC2_EAC.
pub const GL_COMPRESSED_RGBA8_ETC2_EAC: u32 = 0x9278;
/// GL_COMPRESSED_RGB_FXT1_3DFX.
pub const GL_COMPRESSED_RGB_FXT1_3DFX: u32 = 0x86B0;
/// GL_COMPRESSED_RGBA_FXT1_3DFX.
pub const GL_COMPRESSED_RGBA_FXT1_3DFX: u32 = 0x86B1;

/// A block-compressed format softgl decodes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Block {
    /// DXT1 without alpha.
    Dxt1Rgb,
    /// DXT1 with its 1-bit alpha.
    Dxt1Rgba,
    /// DXT3: explicit 4-bit alpha.
    Dxt3,
    /// DXT5: interpolated alpha.
    Dxt5,
    /// RGTC1 (red).
    Rgtc1,
    /// Signed RGTC1.
    SignedRgtc1,
    /// RGTC2 (red, green).
    Rgtc2,
    /// Signed RGTC2.
    SignedRgtc2,
    /// ETC2 RGB (ETC1's modes and T, H, planar).
    Etc2Rgb8,
    /// ETC2 RGB with punch-through alpha.
    Etc2Rgb8A1,
    /// ETC2 RGB with an EAC alpha block.
    Etc2Rgba8,
    /// EAC R11.
    R11,
    /// Signed EAC R11.
    SignedR11,
    /// EAC RG11.
    Rg11,
    /// Signed EAC RG11.
    SignedRg11,
    /// FXT1 (3DFX_texture_compression_FXT1), 8×4 blocks, alpha read as 1.
    Fxt1Rgb,
    /// FXT1 with alpha.
    Fxt1Rgba,
}

/// What GL_COMPRESSED_TEXTURE_FORMATS lists: Mesa's list for llvmpipe, in its order. Mesa lists neither the RGBA
/// form of DXT1 nor RGTC, though it takes them.
pub const LISTED: [u32; 12] = [
    GL_COMPRESSED_RGB_FXT1_3DFX,
    GL_COMPRESSED_RGBA_FXT1_3DFX,
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
    GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
    GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
    GL_COMPRESSED_RGB8_ETC2,
    GL_COMPRESSED_RGBA8_ETC2_EAC,
    GL_COMPRESSED_R11_EAC,
    GL_COMPRESSED_RG11_EAC,
    GL_COMPRESSED_SIGNED_R11_EAC,
    GL_COMPRESSED_SIGNED_RG11_EAC,
    GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2,
];

impl Block {
    /// The format of a GLenum, None for anything else (generic compressed formats included).
    ///
    /// ```
    /// # use softgl::texcompress::Block;
    /// assert_eq!(Block::from_gl(0x83F3), Some(Block::Dxt5));
    /// assert_eq!(Block::from_gl(0x84ED), None); // GL_COMPRESSED_RGB
    /// ```
    pub fn from_gl(e: u32) -> Option<Block> {
        Some(match e {
            GL_COMPRESSED_RGB_S3TC_DXT1_EXT => Block::Dxt1Rgb,
            GL_COMPRESSED_RGBA_S3TC_DXT1_EXT => Block::Dxt1Rgba,
            GL_COMPRESSED_RGBA_S3TC_DXT3_EXT => Block::Dxt3,
            GL_COMPRESSED_RGBA_S3TC_DXT5_EXT => Block::Dxt5,
            GL_COMPRESSED_RED_RGTC1 => Block::Rgtc1,
            GL_COMPRESSED_SIGNED_RED_RGTC1 => Block::SignedRgtc1,
            GL_COMPRESSED_RG_RGTC2 => Block::Rgtc2,
            GL_COMPRESSED_SIGNED_RG_RGTC2 => Block::SignedRgtc2,
            GL_COMPRESSED_RGB8_ETC2 => Block::Etc2Rgb8,
            GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2 => Block::Etc2Rgb8A1,
            GL_COMPRESSED_RGBA8_ETC2_EAC => Block::Etc2Rgba8,
            GL_COMPRESSED_R11_EAC => Block::R11,
            GL_COMPRESSED_SIGNED_R11_EAC => Block::SignedR11,
            GL_COMPRESSED_RG11_EAC => Block::Rg11,
            GL_COMPRESSED_SIGNED_RG11_EAC => Block::SignedRg11,
            GL_COMPRESSED_RGB_FXT1_3DFX => Block::Fxt1Rgb,
            GL_COMPRESSED_RGBA_FXT1_3DFX => Block::Fxt1Rgba,
            _ => return None,
        })
    }

    /// The GLenum (GL_TEXTURE_INTERNAL_FORMAT).
    pub fn gl(self) -> u32 {
        match self {
            Block::Dxt1Rgb => GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
            Block::Dxt1Rgba => GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
            Block::Dxt3 => GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
            Block::Dxt5 => GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
            Block::Rgtc1 => GL_COMPRESSED_RED_RGTC1,
            Block::SignedRgtc1 => GL_COMPRESSED_SIGNED_RED_RGTC1,
            Block::Rgtc2 => GL_COMPRESSED_RG_RGTC2,
            Block::SignedRgtc2 => GL_COMPRESSED_SIGNED_RG_RGTC2,
            Block::Etc2Rgb8 => GL_COMPRESSED_RGB8_ETC2,
            Block::Etc2Rgb8A1 => GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2,
            Block::Etc2Rgba8 => GL_COMPRESSED_RGBA8_ETC2_EAC,
            Block::R11 => GL_COMPRESSED_R11_EAC,
            Block::SignedR11 => GL_COMPRESSED_SIGNED_R11_EAC,
            Block::Rg11 => GL_COMPRESSED_RG11_EAC,
            Block::SignedRg11 => GL_COMPRESSED_SIGNED_RG11_EAC,
            Block::Fxt1Rgb => GL_COMPRESSED_RGB_FXT1_3DFX,
            Block::Fxt1Rgba => GL_COMPRESSED_RGBA_FXT1_3DFX,
        }
    }

    /// Bytes per 4×4 block.
    pub fn block_bytes(self) -> usize {
        match self {
            Block::Dxt1Rgb
            | Block::Dxt1Rgba
            | Block::Rgtc1
            | Block::SignedRgtc1
            | Block::Etc2Rgb8
            | Block::Etc2Rgb8A1
            | Block::R11
            | Block::SignedR11 => 8,
            _ => 16,
        }
    }

    /// Block width and height in texels.
    pub fn block_size(self) -> (usize, usize) {
        if matches!(self, Block::Fxt1Rgb | Block::Fxt1Rgba) { (8, 4) } else { (4, 4) }
    }

    /// The bytes of a `width` × `height` × `depth` image: whole blocks, ⌈w / 4⌉ · ⌈h / 4⌉ · depth of them.
    ///
    /// ```
    /// # use softgl::texcompress::Block;
    /// assert_eq!(Block::Dxt1Rgb.image_bytes(5, 3, 1), 16);
    /// assert_eq!(Block::Dxt5.image_bytes(0, 3, 1), 0);
    /// ```
    pub fn image_bytes(self, width: usize, height: usize, depth: usize) -> usize {
        let (bw, bh) = self.block_size();
        width.div_ceil(bw) * height.div_ceil(bh) * depth * self.block_bytes()
    }

    /// GL_TEXTURE_RED_SIZE … _DEPTH_SIZE as Mesa reports them (4 bits for S3TC's colours and alphas, 8 for RGTC).
    pub fn sizes(self) -> [u32; 7] {
        match self {
            Block::Dxt1Rgb => [4, 4, 4, 0, 0, 0, 0],
            Block::Dxt1Rgba | Block::Dxt3 | Block::Dxt5 => [4, 4, 4, 4, 0, 0, 0],
            Block::Rgtc1 | Block::SignedRgtc1 => [8, 0, 0, 0, 0, 0, 0],
            Block::Rgtc2 | Block::SignedRgtc2 => [8, 8, 0, 0, 0, 0, 0],
            Block::Etc2Rgb8 => [8, 8, 8, 0, 0, 0, 0],
            Block::Etc2Rgb8A1 => [8, 8, 8, 1, 0, 0, 0],
            Block::Etc2Rgba8 => [8, 8, 8, 8, 0, 0, 0],
            Block::R11 | Block::SignedR11 => [11, 0, 0, 0, 0, 0, 0],
            Block::Rg11 | Block::SignedRg11 => [11, 11, 0, 0, 0, 0, 0],
            Block::Fxt1Rgb => [4, 4, 4, 0, 0, 0, 0],
            Block::Fxt1Rgba => [4, 4, 4, 1, 0, 0, 0],
        }
    }

    /// Whether the texels are signed (sampled as floats).
    pub fn signed(self) -> bool {
        matches!(self, Block::SignedRgtc1 | Block::SignedRgtc2 | Block::SignedR11 | Block::SignedRg11)
    }

    /// Whether the texels are sampled as floats: the signed formats, the 11-bit EAC ones (which Mesa keeps as
    /// 16-bit channels) and FXT1 (which llvmpipe fetches texel by texel as floats, b · (1 / 255), and filters in
    /// floats).
    pub fn float(self) -> bool {
        self.signed() || matches!(self, Block::R11 | Block::Rg11 | Block::Fxt1Rgb | Block::Fxt1Rgba)
    }

    /// A float format's block: its red and (RG forms) green channels, row by row.
    fn float_block(self, b: &[u8; 16]) -> ([f32; 16], Option<[f32; 16]>) {
        let two = matches!(self, Block::SignedRgtc2 | Block::Rg11 | Block::SignedRg11);
        let chan = |b: &[u8]| -> [f32; 16] {
            match self {
                Block::SignedRgtc1 | Block::SignedRgtc2 => signed_channel(b).map(snorm8),
                Block::R11 | Block::Rg11 => eac11(b, false).map(|v| {
                    let u16 = (v << 5) | (v >> 6);
                    u16 as f32 * (1.0f64 / 65535.0) as f32
                }),
                _ => eac11(b, true).map(|v| {
                    let m = v.abs();
                    let s16 = ((m << 5) | (m >> 5)) * v.signum();
                    (s16 as f32 * (1.0f32 / 32767.0)).max(-1.0)
                }),
            }
        };
        (chan(&b[0..8]), two.then(|| chan(&b[8..16])))
    }

    /// The decoded texels of a `width` × `height` image from its blocks (rows of blocks, top-down as GL's rows
    /// go: block row 0 holds texel rows 0–3). Missing bytes decode as zeros. None when the texels cannot be
    /// allocated.
    pub fn decode(self, blocks: &[u8], width: usize, height: usize) -> Option<Texels> {
        let n = width.checked_mul(height)?;
        if let Block::Fxt1Rgb | Block::Fxt1Rgba = self {
            let Texels::Unorm8(bytes) = self.decode_bytes(blocks, width, height, n)? else { return None };
            let mut out = Vec::new();
            out.try_reserve_exact(n).ok()?;
            out.extend(bytes.iter().map(|p| p.map(|c| c as f32 * (1.0f32 / 255.0))));
            return Some(Texels::Float(out));
        }
        if self.float() {
            // 4×4 blocks (the float formats other than FXT1).
            let (per_row, bb) = (width.div_ceil(4), self.block_bytes());
            let block = |bx: usize, by: usize| -> [u8; 16] {
                let mut b = [0u8; 16];
                let at = (by * per_row + bx) * bb;
                if let Some(src) = blocks.get(at..at + bb) {
                    b[..bb].copy_from_slice(src);
                }
                b
            };
            let mut out = Vec::new();
            out.try_reserve_exact(n).ok()?;
            out.resize(n, [0.0f32, 0.0, 0.0, 1.0]);
            for by in 0..height.div_ceil(4) {
                for bx in 0..per_row {
                    let (r, g) = self.float_block(&block(bx, by));
                    for t in 0..16 {
                        let (x, y) = (bx * 4 + t % 4, by * 4 + t / 4);
                        if x < width && y < height {
                            let p = &mut out[y * width + x];
                            p[0] = r[t];
                            if let Some(g) = &g {
                                p[1] = g[t];
                            }
                        }
                    }
                }
            }
            return Some(Texels::Float(out));
        }
        self.decode_bytes(blocks, width, height, n)
    }

    /// `decode` of the formats decoded to bytes (`n` = width × height texels).
    fn decode_bytes(self, blocks: &[u8], width: usize, height: usize, n: usize) -> Option<Texels> {
        let (bw, bh) = self.block_size();
        let per_row = width.div_ceil(bw);
        let bb = self.block_bytes();
        let block = |bx: usize, by: usize| -> [u8; 16] {
            let mut b = [0u8; 16];
            let at = (by * per_row + bx) * bb;
            if let Some(src) = blocks.get(at..at + bb) {
                b[..bb].copy_from_slice(src);
            }
            b
        };
        let mut out = Vec::new();
        out.try_reserve_exact(n).ok()?;
        out.resize(n, [0u8; 4]);
        for by in 0..height.div_ceil(bh) {
            for bx in 0..per_row {
                let b = block(bx, by);
                let texels: Vec<[u8; 4]> = match self {
                    Block::Fxt1Rgb | Block::Fxt1Rgba => fxt1(&b, self == Block::Fxt1Rgba).to_vec(),
                    _ => self.decode_block(&b).to_vec(),
                };
                for (t, px) in texels.iter().enumerate() {
                    let (x, y) = (bx * bw + t % bw, by * bh + t / bw);
                    if x < width && y < height {
                        out[y * width + x] = *px;
                    }
                }
            }
        }
        Some(Texels::Unorm8(out))
    }

    /// The 16 RGBA texels of one block of an unsigned format, row by row.
    fn decode_block(self, b: &[u8; 16]) -> [[u8; 4]; 16] {
        match self {
            Block::Dxt1Rgb | Block::Dxt1Rgba => s3tc_colors(&b[0..8], false, self == Block::Dxt1Rgba),
            Block::Dxt3 => {
                let mut c = s3tc_colors(&b[8..16], true, false);
                for (t, p) in c.iter_mut().enumerate() {
                    p[3] = ((b[t / 2] >> (4 * (t % 2))) & 15) * 17;
                }
                c
            }
            Block::Dxt5 => {
                let mut c = s3tc_colors(&b[8..16], true, false);
                let a = unsigned_channel(&b[0..8]);
                for (p, a) in c.iter_mut().zip(a) {
                    p[3] = a;
                }
                c
            }
            Block::Rgtc1 => unsigned_channel(&b[0..8]).map(|r| [r, 0, 0, 255]),
            Block::Rgtc2 => {
                let (r, g) = (unsigned_channel(&b[0..8]), unsigned_channel(&b[8..16]));
                std::array::from_fn(|t| [r[t], g[t], 0, 255])
            }
            Block::Etc2Rgb8 => etc2(&b[0..8], false),
            Block::Etc2Rgb8A1 => etc2(&b[0..8], true),
            Block::Etc2Rgba8 => {
                let mut c = etc2(&b[8..16], false);
                let a = eac8(&b[0..8]);
                for (p, a) in c.iter_mut().zip(a) {
                    p[3] = a;
                }
                c
            }
            _ => [[0; 4]; 16],
        }
    }
}

/// A compressed image's blocks as given (glGetCompressedTexImage returns them), with its format.
#[derive(Clone, Debug, PartialEq)]
pub struct Compressed {
    /// The block format.
    pub format: Block,
    /// The blocks, ⌈w / 4⌉ · ⌈h / 4⌉ of them, row by row.
    pub blocks: std::sync::Arc<Vec<u8>>,
}

/// The 8-bit lerp a + ((b − a) · w >> 8), rounding down.
fn lerp(a: i32, b: i32, w: i32) -> i32 {
    a + (((b - a) * w) >> 8)
}

/// 5 or 6 bits widened to 8 by repeating the top bits.
fn widen(v: u16, bits: u32) -> i32 {
    let v = v as i32;
    (v << (8 - bits)) | (v >> (2 * bits - 8))
}

/// The RGB of a 5-6-5 end point.
fn rgb565(c: u16) -> [i32; 3] {
    [widen(c >> 11, 5), widen((c >> 5) & 63, 6), widen(c & 31, 5)]
}

/// An S3TC colour block's texels: four colours always (`four`, DXT3/5), or by the end points' order (DXT1); the
/// DXT1 RGBA form's fourth colour transparent.
fn s3tc_colors(b: &[u8], four: bool, alpha: bool) -> [[u8; 4]; 16] {
    let c0 = u16::from_le_bytes([b[0], b[1]]);
    let c1 = u16::from_le_bytes([b[2], b[3]]);
    let bits = u32::from_le_bytes([b[4], b[5], b[6], b[7]]);
    let (e0, e1) = (rgb565(c0), rgb565(c1));
    let opaque = |c: [i32; 3]| [c[0] as u8, c[1] as u8, c[2] as u8, 255];
    let palette: [[u8; 4]; 4] = if four || c0 > c1 {
        [
            opaque(e0),
            opaque(e1),
            opaque(std::array::from_fn(|i| lerp(e0[i], e1[i], 85))),
            opaque(std::array::from_fn(|i| lerp(e0[i], e1[i], 170))),
        ]
    } else {
        [
            opaque(e0),
            opaque(e1),
            opaque(std::array::from_fn(|i| (e0[i] + e1[i] + 1) / 2)),
            [0, 0, 0, if alpha { 0 } else { 255 }],
        ]
    };
    std::array::from_fn(|t| palette[((bits >> (2 * t)) & 3) as usize])
}

/// The 16 values of a DXT5 alpha / RGTC channel block with end points `a0`, `a1` (signed or not) and 3-bit indices:
/// index 0 and 1 the end points, then six lerps when a0 > a1, else four and `lo`, `hi`.
fn channel(a0: i32, a1: i32, bits: u64, lo: i32, hi: i32) -> [i32; 16] {
    std::array::from_fn(|t| {
        let k = ((bits >> (3 * t)) & 7) as i32;
        match k {
            0 => a0,
            1 => a1,
            _ if a0 > a1 => lerp(a0, a1, (k - 1) * 255 / 7),
            6 => lo,
            7 => hi,
            _ => lerp(a0, a1, (k - 1) * 255 / 5),
        }
    })
}

/// The 48 index bits of a channel block.
fn index_bits(b: &[u8]) -> u64 {
    let mut v = [0u8; 8];
    v[..6].copy_from_slice(&b[2..8]);
    u64::from_le_bytes(v)
}

/// An unsigned channel block's bytes.
fn unsigned_channel(b: &[u8]) -> [u8; 16] {
    channel(b[0] as i32, b[1] as i32, index_bits(b), 0, 255).map(|v| v as u8)
}

/// A signed channel block's values in [−128, 127].
fn signed_channel(b: &[u8]) -> [i32; 16] {
    channel(b[0] as i8 as i32, b[1] as i8 as i32, index_bits(b), -127, 127)
}

/// A signed 8-bit normalized value as gallivm reads it: max(v · (1 / 127), −1) in f32.
fn snorm8(v: i32) -> f32 {
    (v as f32 * (1.0f32 / 127.0)).max(-1.0)
}

// ----- FXT1 (3DFX_texture_compression_FXT1) -------------------------------------------------------------------

/// A 5-bit value widened to 8 as Mesa's FXT1 decoder does: rounded, c · 255 / 31 (not by repeating bits: 3 → 25).
fn up5(c: u128) -> i32 {
    let c = (c & 31) as i32;
    (c * 255 + 15) / 31
}

/// A 6-bit green (5 bits and a low bit) widened to 8, rounded: c · 255 / 63.
fn up6(c: u128, low: u128) -> i32 {
    let c = (((c & 31) << 1) | (low & 1)) as i32;
    (c * 255 + 31) / 63
}

/// FXT1's interpolation: ((n − t) · c0 + t · c1 + n / 2) / n.
fn lerp_n(n: i32, t: i32, c0: i32, c1: i32) -> i32 {
    ((n - t) * c0 + t * c1 + n / 2) / n
}

/// An FXT1 block's 32 texels, 8 per row (the block's left 4×4 half holds texel indices 0–15, the right one
/// 16–31), in its mode: CC_HI (two RGB 5-5-5 colours, seven lerps and transparent black), CC_CHROMA (four
/// colours), CC_MIXED (two colour pairs, one per half, with 6-bit greens; four lerps, or three and transparent
/// black) or CC_ALPHA (three RGBA 5-5-5-5 colours: indexed, or lerped per half). `alpha`: the RGBA format (the
/// RGB one reads alpha as 1).
fn fxt1(b: &[u8; 16], alpha: bool) -> [[u8; 4]; 32] {
    let v = u128::from_le_bytes(*b);
    let at = |bit: u32| v >> bit;
    let word = |i: u32| (v >> (32 * i)) & 0xFFFF_FFFF;
    let rgba = |c: [i32; 4]| [c[0] as u8, c[1] as u8, c[2] as u8, if alpha { c[3] as u8 } else { 255 }];
    let mode = (v >> 125) & 7;
    let texel = |t: usize| -> [u8; 4] {
        let half = t & 16 != 0;
        let index2 = ((if half { word(1) } else { word(0) }) >> ((t & 15) * 2)) & 3;
        match mode {
            0 | 1 => {
                let k = ((v >> (3 * t)) & 7) as i32;
                if k == 7 {
                    return rgba([0; 4]);
                }
                let c0 = [up5(at(106)), up5(at(101)), up5(at(96))];
                let c1 = [up5(at(121)), up5(at(116)), up5(at(111))];
                let c: [i32; 3] = std::array::from_fn(|i| lerp_n(6, k, c0[i], c1[i]));
                rgba([c[0], c[1], c[2], 255])
            }
            2 => {
                let kk = at(64 + 15 * index2 as u32);
                rgba([up5(kk >> 10), up5(kk >> 5), up5(kk), 255])
            }
            3 if at(124) & 1 == 1 => {
                // Lerped: the half's own first colour towards the shared second one.
                let c0 =
                    if half { [at(104), at(99), at(94), at(119)] } else { [at(74), at(69), at(64), at(109)] }.map(up5);
                let c1 = [at(89), at(84), at(79), at(114)].map(up5);
                rgba(std::array::from_fn(|i| lerp_n(3, index2 as i32, c0[i], c1[i])))
            }
            3 => {
                if index2 == 3 {
                    return rgba([0; 4]);
                }
                let kk = at(64 + 15 * index2 as u32);
                rgba([up5(kk >> 10), up5(kk >> 5), up5(kk), up5(word(3) >> (index2 * 5 + 13))])
            }
            _ => {
                let (c0, c1, glsb, selb) = if half {
                    ([at(104), at(99), at(94)], [at(119), at(114), at(109)], at(126), at(33))
                } else {
                    ([at(74), at(69), at(64)], [at(89), at(84), at(79)], at(125), at(1))
                };
                let k = index2 as i32;
                if at(124) & 1 == 1 {
                    // Three colours and transparent black.
                    let (a, bb) = ([up5(c0[0]), up5(c0[1]), up5(c0[2])], [up5(c1[0]), up6(c1[1], glsb), up5(c1[2])]);
                    return match k {
                        3 => rgba([0; 4]),
                        0 => rgba([a[0], a[1], a[2], 255]),
                        2 => rgba([bb[0], bb[1], bb[2], 255]),
                        _ => rgba([(a[0] + bb[0]) / 2, (a[1] + bb[1]) / 2, (a[2] + bb[2]) / 2, 255]),
                    };
                }
                let a = [up5(c0[0]), up6(c0[1], glsb ^ selb), up5(c0[2])];
                let bb = [up5(c1[0]), up6(c1[1], glsb), up5(c1[2])];
                let c: [i32; 3] = std::array::from_fn(|i| lerp_n(3, k, a[i], bb[i]));
                rgba([c[0], c[1], c[2], 255])
            }
        }
    };
    std::array::from_fn(|i| {
        let (x, y) = (i % 8, i / 8);
        texel(if x < 4 { y * 4 + x } else { 16 + y * 4 + x - 4 })
    })
}

// ----- ETC2 and EAC (OpenGL 4.3 / ES 3.0 Annex C) ----------------------------------------------------------

/// ETC1's intensity modifiers per table: index (MSB, LSB) 0 → +a, 1 → +b, 2 → −a, 3 → −b.
const ETC_MODIFIERS: [[i32; 2]; 8] = [[2, 8], [5, 17], [9, 29], [13, 42], [18, 60], [24, 80], [33, 106], [47, 183]];
/// The T and H modes' distances.
const ETC_DISTANCES: [i32; 8] = [3, 6, 11, 16, 23, 32, 41, 64];
/// EAC's modifiers per table, by the 3-bit index.
const EAC_MODIFIERS: [[i32; 8]; 16] = [
    [-3, -6, -9, -15, 2, 5, 8, 14],
    [-3, -7, -10, -13, 2, 6, 9, 12],
    [-2, -5, -8, -13, 1, 4, 7, 12],
    [-2, -4, -6, -13, 1, 3, 5, 12],
    [-3, -6, -8, -12, 2, 5, 7, 11],
    [-3, -7, -9, -11, 2, 6, 8, 10],
    [-4, -7, -8, -11, 3, 6, 7, 10],
    [-3, -5, -8, -11, 2, 4, 7, 10],
    [-2, -6, -8, -10, 1, 5, 7, 9],
    [-2, -5, -8, -10, 1, 4, 7, 9],
    [-2, -4, -8, -10, 1, 3, 7, 9],
    [-2, -5, -7, -10, 1, 4, 6, 9],
    [-3, -4, -7, -10, 2, 3, 6, 9],
    [-1, -2, -3, -10, 0, 1, 2, 9],
    [-4, -6, -8, -9, 3, 5, 7, 8],
    [-3, -5, -7, -9, 2, 4, 6, 8],
];

/// Bits `hi` down to `lo` of a big-endian 64-bit block.
fn field(v: u64, hi: u32, lo: u32) -> i32 {
    ((v >> lo) & ((1u64 << (hi - lo + 1)) - 1)) as i32
}

/// `bits` bits widened to 8 by repeating the top ones.
fn extend(x: i32, bits: u32) -> i32 {
    (x << (8 - bits)) | (x >> (2 * bits - 8))
}

/// An ETC2 RGB block (ETC1's individual and differential modes, T, H, planar), or with punch-through alpha
/// (`punch`: the differential bit says opaque; when it does not, index 2 is transparent black and index 0 adds no
/// modifier). Texels row by row (the block's indices go down columns).
fn etc2(b: &[u8], punch: bool) -> [[u8; 4]; 16] {
    let v = u64::from_be_bytes(b[..8].try_into().expect("8 bytes"));
    let index = |i: usize| (((v >> (i + 16)) & 1) << 1 | ((v >> i) & 1)) as usize;
    let diff = field(v, 33, 33) == 1;
    let opaque = !punch || diff;
    let flip = field(v, 32, 32) == 1;
    let clamp = |c: i32| c.clamp(0, 255);
    let px = |c: [i32; 3]| [c[0] as u8, c[1] as u8, c[2] as u8, 255];
    let mut out = [[0u8; 4]; 16];
    let mut put = |i: usize, p: [u8; 4]| out[(i % 4) * 4 + i / 4] = p;
    // The base colours of ETC1's two sub-blocks, or the mode when the differential colours overflow.
    let (r, g, bl) = (field(v, 63, 59), field(v, 55, 51), field(v, 47, 43));
    let d = |hi, lo| {
        let x = field(v, hi, lo);
        if x & 4 != 0 { x - 8 } else { x }
    };
    let (dr, dg, db) = (d(58, 56), d(50, 48), d(42, 40));
    let individual = !diff && !punch;
    if individual || ((0..32).contains(&(r + dr)) && (0..32).contains(&(g + dg)) && (0..32).contains(&(bl + db))) {
        let (c1, c2) = if individual {
            let e = |hi, lo| field(v, hi, lo) * 17;
            ([e(63, 60), e(55, 52), e(47, 44)], [e(59, 56), e(51, 48), e(43, 40)])
        } else {
            let e = |x| extend(x, 5);
            ([e(r), e(g), e(bl)], [e(r + dr), e(g + dg), e(bl + db)])
        };
        let tables = [field(v, 39, 37) as usize, field(v, 36, 34) as usize];
        for i in 0..16 {
            let (x, y) = (i / 4, i % 4);
            let second = if flip { y >= 2 } else { x >= 2 };
            let (base, t) = if second { (c2, tables[1]) } else { (c1, tables[0]) };
            let k = index(i);
            if !opaque && k == 2 {
                put(i, [0; 4]);
                continue;
            }
            let m = ETC_MODIFIERS[t][k & 1] * if k >= 2 { -1 } else { 1 };
            let m = if !opaque && k == 0 { 0 } else { m };
            put(i, px(base.map(|c| clamp(c + m))));
        }
    } else if !(0..32).contains(&(r + dr)) {
        // T mode.
        let c1 = [(field(v, 60, 59) << 2 | field(v, 57, 56)) * 17, field(v, 55, 52) * 17, field(v, 51, 48) * 17];
        let c2 = [field(v, 47, 44) * 17, field(v, 43, 40) * 17, field(v, 39, 36) * 17];
        let dist = ETC_DISTANCES[(field(v, 35, 34) << 1 | field(v, 32, 32)) as usize];
        let paint = [c1, c2.map(|c| clamp(c + dist)), c2, c2.map(|c| clamp(c - dist))];
        for i in 0..16 {
            let k = index(i);
            put(i, if !opaque && k == 2 { [0; 4] } else { px(paint[k]) });
        }
    } else if !(0..32).contains(&(g + dg)) {
        // H mode.
        let (r1, g1, b1) =
            (field(v, 62, 59), field(v, 58, 56) << 1 | field(v, 52, 52), field(v, 51, 51) << 3 | field(v, 49, 47));
        let (r2, g2, b2) = (field(v, 46, 43), field(v, 42, 39), field(v, 38, 35));
        let order = ((r1 << 8 | g1 << 4 | b1) >= (r2 << 8 | g2 << 4 | b2)) as i32;
        let dist = ETC_DISTANCES[(field(v, 34, 34) << 2 | field(v, 32, 32) << 1 | order) as usize];
        let (c1, c2) = ([r1 * 17, g1 * 17, b1 * 17], [r2 * 17, g2 * 17, b2 * 17]);
        let paint = [
            c1.map(|c| clamp(c + dist)),
            c1.map(|c| clamp(c - dist)),
            c2.map(|c| clamp(c + dist)),
            c2.map(|c| clamp(c - dist)),
        ];
        for i in 0..16 {
            let k = index(i);
            put(i, if !opaque && k == 2 { [0; 4] } else { px(paint[k]) });
        }
    } else {
        // Planar mode: three colours (origin, horizontal, vertical) extrapolated.
        let o = [
            extend(field(v, 62, 57), 6),
            extend(field(v, 56, 56) << 6 | field(v, 54, 49), 7),
            extend(field(v, 48, 48) << 5 | field(v, 44, 43) << 3 | field(v, 41, 39), 6),
        ];
        let h = [
            extend(field(v, 38, 34) << 1 | field(v, 32, 32), 6),
            extend(field(v, 31, 25), 7),
            extend(field(v, 24, 19), 6),
        ];
        let vv = [extend(field(v, 18, 13), 6), extend(field(v, 12, 6), 7), extend(field(v, 5, 0), 6)];
        for i in 0..16 {
            let (x, y) = ((i / 4) as i32, (i % 4) as i32);
            put(i, px(std::array::from_fn(|c| clamp((x * (h[c] - o[c]) + y * (vv[c] - o[c]) + 4 * o[c] + 2) >> 2))));
        }
    }
    out
}

/// An EAC block's base, multiplier, table and 3-bit index of texel i (down the columns).
fn eac_fields(b: &[u8]) -> (i32, i32, usize, impl Fn(usize) -> usize) {
    let v = u64::from_be_bytes(b[..8].try_into().expect("8 bytes"));
    (field(v, 63, 56), field(v, 55, 52), field(v, 51, 48) as usize, move |i: usize| ((v >> (45 - 3 * i)) & 7) as usize)
}

/// An EAC alpha block (ETC2 RGBA8): base + modifier · multiplier, clamped to [0, 255]; row by row.
fn eac8(b: &[u8]) -> [u8; 16] {
    let (base, mul, table, index) = eac_fields(b);
    let mut out = [0u8; 16];
    for i in 0..16 {
        out[(i % 4) * 4 + i / 4] = (base + EAC_MODIFIERS[table][index(i)] * mul).clamp(0, 255) as u8;
    }
    out
}

/// An 11-bit EAC block (R11, RG11): 8 · base + 4 + 8 · modifier · multiplier (the modifier alone when the
/// multiplier is 0) in [0, 2047]; signed: 8 · base (−128 as −127) + the same, in [−1023, 1023]. Row by row.
fn eac11(b: &[u8], signed: bool) -> [i32; 16] {
    let (base, mul, table, index) = eac_fields(b);
    let mut out = [0i32; 16];
    for i in 0..16 {
        let m = EAC_MODIFIERS[table][index(i)];
        let m = if mul == 0 { m } else { m * mul * 8 };
        out[(i % 4) * 4 + i / 4] = if signed {
            let base = (base as u8 as i8 as i32).max(-127);
            (base * 8 + m).clamp(-1023, 1023)
        } else {
            (base * 8 + 4 + m).clamp(0, 2047)
        };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dxt1_palettes() {
        // c0 = pure red (0xF800) > c1 = pure blue (0x001F): four colours, indices 0, 1, 2, 3 in the first row.
        let b = [0x00, 0xF8, 0x1F, 0x00, 0b1110_0100, 0, 0, 0];
        let c = s3tc_colors(&b, false, true);
        assert_eq!(c[0], [255, 0, 0, 255]);
        assert_eq!(c[1], [0, 0, 255, 255]);
        assert_eq!(c[2], [170, 0, 84, 255]); // 255 + (−255 · 85 >> 8) = 170; 85·255 >> 8 = 84
        assert_eq!(c[3], [85, 0, 169, 255]);
        // c0 ≤ c1: the mean and transparent black.
        let b = [0x1F, 0x00, 0x00, 0xF8, 0b1110_0100, 0, 0, 0];
        let c = s3tc_colors(&b, false, true);
        assert_eq!(c[2], [128, 0, 128, 255]);
        assert_eq!(c[3], [0, 0, 0, 0]);
        assert_eq!(s3tc_colors(&b, false, false)[3], [0, 0, 0, 255]);
    }

    #[test]
    fn alpha_lerps() {
        // a0 = 255 > a1 = 0: index 2 is 255 + (−255 · 36 >> 8) = 219.
        let v = channel(255, 0, 2, 0, 255);
        assert_eq!(v[0], 219);
        let v = channel(0, 255, 6 | 7 << 3, 0, 255);
        assert_eq!((v[0], v[1]), (0, 255));
        assert_eq!(signed_channel(&[0x80, 0x7F, 0, 0, 0, 0, 0, 0])[0], -128);
        assert_eq!(snorm8(-128), -1.0);
    }

    #[test]
    fn partial_blocks_decode_inside_the_image() {
        let blocks = vec![0xFFu8; 16];
        let Some(Texels::Unorm8(t)) = Block::Dxt1Rgb.decode(&blocks, 5, 2) else { panic!() };
        assert_eq!(t.len(), 10);
    }
}

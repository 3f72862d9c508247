//! Images read back from a context or written by a C program: RGBA8 pixels, top row first, with PAM and PNG
//! files and the comparison figures the tests and the gallery print (max channel difference, share of pixels
//! over 1 LSB, pixels covered by only one side) and their three-panel picture.

use std::io::Write;
use std::path::Path;

/// An RGBA8 image, top row first.
///
/// ```
/// # use softgl::image::Image;
/// let img = Image { width: 2, height: 1, rgba: vec![255, 0, 0, 255, 0, 0, 255, 255] };
/// assert_eq!(img.pixel(1, 0), [0, 0, 255, 255]);
/// assert_eq!(img.rgba.len(), img.width * img.height * 4);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width * height * 4` bytes, rows top to bottom.
    pub rgba: Vec<u8>,
}

/// How two images differ.
///
/// ```
/// # use softgl::image::Image;
/// let a = Image { width: 2, height: 1, rgba: vec![0, 0, 0, 255, 10, 10, 10, 255] };
/// let mut b = a.clone();
/// b.rgba[4] = 13; // pixel 1's red differs by 3
/// let d = a.diff(&b).unwrap();
/// assert_eq!((d.max, d.over1, d.only_one), (3, 0.5, 0));
/// assert!(d.psnr.is_finite() && a.diff(&a).unwrap().psnr.is_infinite());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diff {
    /// The largest difference of any channel of any pixel.
    pub max: u8,
    /// Share (0..=1) of pixels with some channel more than 1 apart.
    pub over1: f64,
    /// Pixels that equal the background colour in one image and not in the other.
    pub only_one: usize,
    /// Peak signal-to-noise ratio in dB over the RGB channels (infinite when identical).
    pub psnr: f64,
}

impl Image {
    /// The framebuffer of a context (GL rows bottom first) as an image (top row first).
    ///
    /// ```
    /// # use softgl::{framebuffer::Framebuffer, image::Image};
    /// let mut fb = Framebuffer::new(1, 2, 0);
    /// fb.color = vec![[1, 1, 1, 1], [2, 2, 2, 2]]; // bottom row first
    /// let img = Image::from_framebuffer(&fb);
    /// assert_eq!(img.rgba, vec![2, 2, 2, 2, 1, 1, 1, 1]); // top row first
    /// ```
    pub fn from_framebuffer<C: crate::framebuffer::ColorStorage>(fb: &crate::framebuffer::Framebuffer<C>) -> Image {
        let (w, h) = (fb.width(), fb.height());
        let mut rgba = Vec::with_capacity(w * h * 4);
        for y in (0..h).rev() {
            for px in &fb.pixels()[y * w..(y + 1) * w] {
                rgba.extend_from_slice(px);
            }
        }
        Image { width: w, height: h, rgba }
    }

    /// The pixel at column `x`, row `y` (from the top).
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let img = Image { width: 1, height: 2, rgba: vec![1, 2, 3, 4, 5, 6, 7, 8] };
    /// assert_eq!(img.pixel(0, 0), [1, 2, 3, 4]); // the top row
    /// assert_eq!(img.pixel(0, 1), [5, 6, 7, 8]);
    /// ```
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 4] {
        let i = (y * self.width + x) * 4;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2], self.rgba[i + 3]]
    }

    /// Parses a binary PAM (P7, 8-bit, DEPTH 4 or 3).
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let pam = b"P7\nWIDTH 2\nHEIGHT 1\nDEPTH 3\nMAXVAL 255\nTUPLTYPE RGB\nENDHDR\n\x01\x02\x03\x04\x05\x06";
    /// let img = Image::from_pam(pam).unwrap();
    /// assert_eq!((img.width, img.height), (2, 1));
    /// assert_eq!(img.rgba, vec![1, 2, 3, 255, 4, 5, 6, 255]); // opaque
    /// assert!(Image::from_pam(&pam[..pam.len() - 1]).is_err()); // short data
    /// ```
    pub fn from_pam(data: &[u8]) -> Result<Image, String> {
        let end = data.windows(7).position(|w| w == b"ENDHDR\n").ok_or("PAM: no ENDHDR")?;
        let header = std::str::from_utf8(&data[..end]).map_err(|_| "PAM: header is not text")?;
        let (mut w, mut h, mut depth) = (0usize, 0usize, 0usize);
        for line in header.lines() {
            let mut it = line.split_whitespace();
            match (it.next(), it.next()) {
                (Some("WIDTH"), Some(v)) => w = v.parse().map_err(|_| "PAM: bad WIDTH")?,
                (Some("HEIGHT"), Some(v)) => h = v.parse().map_err(|_| "PAM: bad HEIGHT")?,
                (Some("DEPTH"), Some(v)) => depth = v.parse().map_err(|_| "PAM: bad DEPTH")?,
                _ => {}
            }
        }
        let body = &data[end + 7..];
        if !(depth == 3 || depth == 4) || body.len() != w * h * depth {
            return Err(format!("PAM: unsupported depth {depth} or short data"));
        }
        let rgba = if depth == 4 {
            body[..w * h * 4].to_vec()
        } else {
            body[..w * h * 3].chunks(3).flat_map(|p| [p[0], p[1], p[2], 255]).collect()
        };
        Ok(Image { width: w, height: h, rgba })
    }

    /// Reads a PAM file.
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let path = std::env::temp_dir().join(format!("softgl-doc-read-{}.pam", std::process::id()));
    /// let img = Image { width: 1, height: 1, rgba: vec![1, 2, 3, 4] };
    /// img.write_pam(&path).unwrap();
    /// assert_eq!(Image::read_pam(&path), Ok(img));
    /// std::fs::remove_file(&path).unwrap();
    /// assert!(Image::read_pam(&path).unwrap_err().contains("softgl-doc-read")); // the error names the file
    /// ```
    pub fn read_pam(path: &Path) -> Result<Image, String> {
        let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Image::from_pam(&data).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Writes a PNG file (RGBA8).
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let path = std::env::temp_dir().join(format!("softgl-doc-{}.png", std::process::id()));
    /// let img = Image { width: 2, height: 2, rgba: vec![255; 16] };
    /// img.write_png(&path).unwrap();
    /// let bytes = std::fs::read(&path).unwrap();
    /// assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    /// # std::fs::remove_file(&path).unwrap();
    /// ```
    pub fn write_png(&self, path: &Path) -> Result<(), String> {
        let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let file = std::fs::File::create(path).map_err(|e| err(&e))?;
        let mut enc = png::Encoder::new(std::io::BufWriter::new(file), self.width as u32, self.height as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| err(&e))?;
        writer.write_image_data(&self.rgba).map_err(|e| err(&e))?;
        writer.finish().map_err(|e| err(&e))?;
        Ok(())
    }

    /// Writes a binary PAM file.
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let path = std::env::temp_dir().join(format!("softgl-doc-write-{}.pam", std::process::id()));
    /// Image { width: 1, height: 1, rgba: vec![9, 8, 7, 6] }.write_pam(&path).unwrap();
    /// let bytes = std::fs::read(&path).unwrap();
    /// assert!(bytes.starts_with(b"P7\nWIDTH 1\nHEIGHT 1\nDEPTH 4\n"));
    /// assert!(bytes.ends_with(b"ENDHDR\n\x09\x08\x07\x06"));
    /// # std::fs::remove_file(&path).unwrap();
    /// ```
    pub fn write_pam(&self, path: &Path) -> Result<(), String> {
        let mut f = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        write!(f, "P7\nWIDTH {}\nHEIGHT {}\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", self.width, self.height)
            .and_then(|_| f.write_all(&self.rgba))
            .map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The most frequent colour (taken as the background when counting coverage; ties go to the smallest).
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let img = Image { width: 3, height: 1, rgba: vec![5, 5, 5, 255, 1, 1, 1, 255, 5, 5, 5, 255] };
    /// assert_eq!(img.most_common(), [5, 5, 5, 255]);
    /// let tie = Image { width: 2, height: 1, rgba: vec![5, 5, 5, 255, 1, 1, 1, 255] };
    /// assert_eq!(tie.most_common(), [1, 1, 1, 255]); // the smaller colour
    /// ```
    pub fn most_common(&self) -> [u8; 4] {
        let mut counts = std::collections::HashMap::new();
        for p in self.rgba.chunks(4) {
            *counts.entry([p[0], p[1], p[2], p[3]]).or_insert(0usize) += 1;
        }
        counts.into_iter().max_by_key(|&(c, n)| (n, std::cmp::Reverse(c))).map_or([0; 4], |(c, _)| c)
    }

    /// Per pixel: the largest channel difference, and whether exactly one side shows the background (`self`'s
    /// most common colour) there. Both images must have the same size.
    fn pixel_diffs(&self, other: &Image) -> Vec<(u8, bool)> {
        let bg = self.most_common();
        self.rgba
            .chunks(4)
            .zip(other.rgba.chunks(4))
            .map(|(a, b)| ((0..4).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0), (a == bg) != (b == bg)))
            .collect()
    }

    /// Compares `self` (the reference) with `other` of the same size; None when the sizes differ. Pixels covered by
    /// one side only are counted apart and left out of `max`.
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let black = [0, 0, 0, 255];
    /// let a = Image { width: 3, height: 1, rgba: [black, black, [9, 9, 9, 255]].concat() };
    /// let b = Image { width: 3, height: 1, rgba: [black, [200, 0, 0, 255], [11, 9, 9, 255]].concat() };
    /// let d = a.diff(&b).unwrap();
    /// // Pixel 1 is background (black) in `a` only: counted apart, and left out of `max`.
    /// assert_eq!((d.max, d.only_one), (2, 1));
    /// assert_eq!(a.diff(&Image { width: 1, height: 1, rgba: black.to_vec() }), None); // sizes differ
    /// ```
    pub fn diff(&self, other: &Image) -> Option<Diff> {
        if self.width != other.width || self.height != other.height {
            return None;
        }
        let (mut max, mut over1, mut only_one) = (0u8, 0usize, 0usize);
        for (d, one) in self.pixel_diffs(other) {
            if one {
                only_one += 1;
            } else {
                max = max.max(d);
            }
            over1 += (d > 1) as usize;
        }
        let sq: f64 = self
            .rgba
            .chunks(4)
            .zip(other.rgba.chunks(4))
            .map(|(a, b)| (0..3).map(|k| (a[k] as f64 - b[k] as f64).powi(2)).sum::<f64>())
            .sum();
        let n = (self.width * self.height).max(1);
        let mse = sq / (3 * n) as f64;
        let psnr = if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 / mse).log10() };
        Some(Diff { max, over1: over1 as f64 / n as f64, only_one, psnr })
    }

    /// Three panels side by side, enlarged so that small images are readable: `self` | the difference | `other`,
    /// colours shown opaque. In the middle panel an equal pixel is black, a difference grey to white (any non-zero
    /// difference at least 96), and a pixel covered by one side only magenta. Both images must have the same size.
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let a = Image { width: 2, height: 1, rgba: [[0, 0, 0, 255], [0, 0, 0, 255]].concat() };
    /// let b = Image { width: 2, height: 1, rgba: [[0, 0, 0, 255], [255, 0, 0, 255]].concat() };
    /// let p = a.three_panel(&b); // each pixel 4x4, panels 4 apart
    /// assert_eq!((p.width, p.height), (3 * 8 + 2 * 4, 4));
    /// assert_eq!(p.pixel(12, 0), [0, 0, 0, 255]); // middle panel: equal
    /// assert_eq!(p.pixel(16, 0), [255, 0, 255, 255]); // covered by `b` only
    /// ```
    pub fn three_panel(&self, other: &Image) -> Image {
        let scale = (256 / self.width.max(self.height).max(1)).clamp(1, 4);
        let gap = 4;
        let (w, h) = (self.width * scale, self.height * scale);
        let tw = 3 * w + 2 * gap;
        let mut out = Image { width: tw, height: h, rgba: [64, 64, 64, 255].repeat(tw * h) };
        let diffs = self.pixel_diffs(other);
        for y in 0..h {
            for x in 0..w {
                let i = (y / scale) * self.width + x / scale;
                let (d, one) = diffs[i];
                let mid = if one {
                    [255, 0, 255, 255]
                } else if d == 0 {
                    [0, 0, 0, 255]
                } else {
                    let v = (96 + d as u32 * 8).min(255) as u8;
                    [v, v, v, 255]
                };
                let opaque = |img: &Image| [img.rgba[i * 4], img.rgba[i * 4 + 1], img.rgba[i * 4 + 2], 255];
                for (panel, px) in [(0, opaque(self)), (1, mid), (2, opaque(other))] {
                    let o = (y * tw + panel * (w + gap) + x) * 4;
                    out.rgba[o..o + 4].copy_from_slice(&px);
                }
            }
        }
        out
    }

    /// Images laid out in a grid of `columns`, each cell the size of the largest image, `gap` pixels apart.
    ///
    /// ```
    /// # use softgl::image::Image;
    /// let red = Image { width: 1, height: 1, rgba: vec![255, 0, 0, 255] };
    /// let blue = Image { width: 1, height: 1, rgba: vec![0, 0, 255, 255] };
    /// let sheet = Image::contact_sheet(&[red, blue], 2, 1);
    /// assert_eq!((sheet.width, sheet.height), (5, 3));
    /// assert_eq!((sheet.pixel(1, 1), sheet.pixel(3, 1)), ([255, 0, 0, 255], [0, 0, 255, 255]));
    /// assert_eq!(sheet.pixel(0, 0), [255; 4]); // the gaps are white
    /// ```
    pub fn contact_sheet(images: &[Image], columns: usize, gap: usize) -> Image {
        let cw = images.iter().map(|i| i.width).max().unwrap_or(0);
        let ch = images.iter().map(|i| i.height).max().unwrap_or(0);
        let cols = columns.max(1).min(images.len().max(1));
        let rows = images.len().div_ceil(cols);
        let (tw, th) = (cols * cw + (cols + 1) * gap, rows * ch + (rows + 1) * gap);
        let mut out = Image { width: tw, height: th, rgba: vec![255; tw * th * 4] };
        for (k, img) in images.iter().enumerate() {
            let (ox, oy) = (gap + (k % cols) * (cw + gap), gap + (k / cols) * (ch + gap));
            for y in 0..img.height {
                let src = &img.rgba[y * img.width * 4..(y + 1) * img.width * 4];
                let i = ((oy + y) * tw + ox) * 4;
                out.rgba[i..i + src.len()].copy_from_slice(src);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pam_round_trip_and_diff() {
        let a = Image { width: 3, height: 1, rgba: vec![0, 0, 0, 255, 10, 20, 30, 255, 0, 0, 0, 255] };
        let dir = std::env::temp_dir().join(format!("softgl-image-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.pam");
        a.write_pam(&p).unwrap();
        assert_eq!(Image::read_pam(&p).unwrap(), a);
        let mut b = a.clone();
        b.rgba[4] = 13;
        let d = a.diff(&b).unwrap();
        assert_eq!((d.max, d.over1, d.only_one), (3, 1.0 / 3.0, 0));
        b.rgba[0] = 1;
        assert_eq!(a.diff(&b).unwrap().only_one, 1);
        assert!(a.diff(&a).unwrap().psnr.is_infinite());
        assert_eq!(a.three_panel(&b).width, 3 * 3 * 4 + 8);
        a.write_png(&dir.join("a.png")).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

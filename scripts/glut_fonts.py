#!/usr/bin/env python3
"""Converts the X11 bitmap fonts GLUT's bitmap fonts are made from into src/glut/font_data.rs.

The fonts (freeglut 3.4 names each by its XLFD; GLUT 3.7 used the same X fonts):
  GLUT_BITMAP_8_BY_13         -misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1   (xfonts-base: misc/8x13-ISO8859-1)
  GLUT_BITMAP_9_BY_15         -misc-fixed-medium-r-normal--15-140-75-75-C-90-iso8859-1   (misc/9x15-ISO8859-1)
  GLUT_BITMAP_TIMES_ROMAN_10  -adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1  (xfonts-75dpi: timR10-ISO8859-1)
  GLUT_BITMAP_TIMES_ROMAN_24  -adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1 (timR24-ISO8859-1)
  GLUT_BITMAP_HELVETICA_10    -adobe-helvetica-medium-r-normal--10-100-75-75-p-56-iso8859-1 (helvR10-ISO8859-1)
  GLUT_BITMAP_HELVETICA_12    -adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1 (helvR12-ISO8859-1)
  GLUT_BITMAP_HELVETICA_18    -adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1 (helvR18-ISO8859-1)

Licences: the misc-fixed fonts are public domain ("Public domain font. Share and enjoy."); the Adobe 75dpi fonts
are Copyright (c) 1984, 1987 Adobe Systems Incorporated and (c) 1988, 1991 Digital Equipment Corporation, whose
licence (Debian's /usr/share/doc/xfonts-75dpi/copyright) permits use, copying and redistribution with the
copyright notice, which the generated file carries.

The layout of each glyph is GLUT's (as freeglut draws it with glBitmap): every glyph of a font is a bitmap of
the font's height (the font bounding box's height + 1) and of its advance width (DWIDTH), with the font's origin
(xorig = 0, yorig = 1 - (bounding box y offset)); a glyph is placed in it by
its BBX, pixels outside the box are cut. Characters the font does not have are the space glyph (freeglut's widths of
them are the space's). Rows bottom first,
MSB first, each row padded to a byte (GL_UNPACK_ALIGNMENT 1).

The stroke fonts (src/glut/stroke_data.rs) come from the Hershey Roman Simplex font (hershey-fonts-data:
/usr/share/hershey-fonts/rowmans.jhf, characters 32..127; the Hershey Fonts were originally created by Dr. A. V.
Hershey while working at the U. S. National Bureau of Standards; the format of the font data was originally
created by James Hurt, Cognition, Inc.; the distribution may be used by anyone for any purpose), in GLUT's units:
100/21 per Hershey unit, y = (9 - y) (the baseline at 0, capitals 100 high), rounded to 3 decimals as GLUT's data
is. GLUT_STROKE_MONO_ROMAN puts every glyph's ink centre at x = 52.381 with the advance 104.762, as freeglut;
GLUT_STROKE_ROMAN uses Hershey's spacing narrowed by TRIM on each side (GLUT's proportional spacing is its own
table, which this approximates), so its glyphs' x positions and advances differ from freeglut's by a few units. Both report glutStrokeHeight 152.381, as freeglut 3.4 does.

Usage: scripts/glut_fonts.py [OUT] [STROKE_OUT]   (needs pcf2bdf: apt-get install pcf2bdf xfonts-base xfonts-75dpi
hershey-fonts-data)
"""
import gzip, os, subprocess, sys, tempfile

# freeglut's glyphs come from older releases of these fonts, in which the ASCII apostrophe, hyphen and grave were
# the typographic quotes and the minus sign: those characters are taken from the same font's ISO 10646 version
# (its file without the -ISO8859-1 suffix) at these code points, which give freeglut's glyphs.
ADOBE = {39: 0x2019, 45: 0x2212, 96: 0x2018}
FONTS = [
    ("FIXED_8X13", "misc/8x13-ISO8859-1", {45: 0x2013}),
    ("FIXED_9X15", "misc/9x15-ISO8859-1", {42: 0x2217, 68: 0x216E}),
    ("TIMES_ROMAN_10", "75dpi/timR10-ISO8859-1", ADOBE),
    ("TIMES_ROMAN_24", "75dpi/timR24-ISO8859-1", ADOBE),
    ("HELVETICA_10", "75dpi/helvR10-ISO8859-1", ADOBE),
    ("HELVETICA_12", "75dpi/helvR12-ISO8859-1", ADOBE),
    ("HELVETICA_18", "75dpi/helvR18-ISO8859-1", ADOBE),
]
ROOT = "/usr/share/fonts/X11"


def read_bdf(path):
    """The BDF's properties and glyphs: {encoding: (dwidth, (w, h, xoff, yoff), [row ints, top first])}."""
    with gzip.open(path) as f:
        pcf = f.read()
    with tempfile.TemporaryDirectory() as d:
        src, dst = os.path.join(d, "f.pcf"), os.path.join(d, "f.bdf")
        open(src, "wb").write(pcf)
        subprocess.run(["pcf2bdf", "-o", dst, src], check=True)
        lines = open(dst, encoding="latin-1").read().split("\n")
    props, glyphs, i = {}, {}, 0
    while i < len(lines):
        l = lines[i]
        k = l.split(" ", 1)
        if k[0] in ("FONT", "FONTBOUNDINGBOX", "COPYRIGHT", "NOTICE", "FONT_ASCENT", "FONT_DESCENT"):
            props[k[0]] = k[1] if len(k) > 1 else ""
        if k[0] == "STARTCHAR":
            enc, dw, bbx, rows = None, 0, None, []
            i += 1
            while not lines[i].startswith("ENDCHAR"):
                p = lines[i].split()
                if p[0] == "ENCODING":
                    enc = int(p[1])
                elif p[0] == "DWIDTH":
                    dw = int(p[1])
                elif p[0] == "BBX":
                    bbx = tuple(map(int, p[1:5]))
                elif p[0] == "BITMAP":
                    i += 1
                    while not lines[i].startswith("ENDCHAR"):
                        rows.append(int(lines[i], 16))
                        i += 1
                    break
                i += 1
            glyphs[enc] = (dw, bbx, rows)
        i += 1
    return props, glyphs


def layout(props, glyphs):
    """(height, xorig, yorig, [(advance, bytes bottom row first)] for 0..255)."""
    bw, bh, bx, by = map(int, props["FONTBOUNDINGBOX"].split())
    height, xorig, yorig = bh + 1, 0, 1 - by
    out = []
    for c in range(256):
        g = glyphs.get(c) if c >= 1 else None
        if g is None:
            g = glyphs[32]
        dw, (w, h, xo, yo), rows = g
        rowbytes = (dw + 7) // 8
        bits = [[0] * dw for _ in range(height)]  # bits[r][x], r = 0 the bottom row
        nbytes = (w + 7) // 8
        for j, v in enumerate(rows):
            y = yo + (h - 1 - j)  # above the baseline
            r = y + yorig
            for i in range(w):
                if v >> (nbytes * 8 - 1 - i) & 1:
                    x = xo + i + xorig
                    if 0 <= r < height and 0 <= x < dw:
                        bits[r][x] = 1
        data = []
        for r in range(height):
            for b in range(rowbytes):
                v = 0
                for k in range(8):
                    x = b * 8 + k
                    if x < dw and bits[r][x]:
                        v |= 0x80 >> k
                data.append(v)
        out.append((dw, data))
    return height, xorig, yorig, out


HERSHEY = "/usr/share/hershey-fonts/rowmans.jhf"
K = 100.0 / 21.0
# GLUT_STROKE_ROMAN's spacing is GLUT's own table; Hershey's left and right bounds narrowed by this many GLUT units
# on each side come closest to it (the median over the characters of the difference between freeglut 3.4's
# advances and Hershey's is 18.4: advances within 6.4 units on average, glyph positions within 2.1).
TRIM = 9.2


def read_jhf(path):
    """The glyphs of a .jhf file in order: (left, right, [strips of (x, y)]), y down as Hershey's."""
    recs, cur = [], ""
    for line in open(path, encoding="latin-1").read().split("\n"):
        # A record goes on over lines until it holds its count's pairs.
        cur += line
        if len(cur) >= 8 and len(cur) >= 8 + 2 * int(cur[5:8]):
            recs.append(cur)
            cur = ""
    out = []
    for r in recs:
        n = int(r[5:8])
        body = r[8:8 + 2 * n]
        left, right = ord(body[0]) - 82, ord(body[1]) - 82
        strips, s = [], []
        for i in range(2, len(body), 2):
            pair = body[i:i + 2]
            if pair == " R":
                if s:
                    strips.append(s)
                s = []
            else:
                s.append((ord(pair[0]) - 82, ord(pair[1]) - 82))
        if s:
            strips.append(s)
        out.append((left, right, strips))
    return out


def fmt(v):
    v = round(v, 3) + 0.0
    return f"{v:.3f}"


def stroke_font(name, const, glyphs, mono):
    s = [f"/// GLUT_STROKE_{const}.", f"pub const {const}: StrokeFont = StrokeFont {{", f'    name: "{name}",',
         "    height: 152.381,", "    glyphs: &["]
    for c in range(128):
        if c < 32 or c - 32 >= len(glyphs):
            s.append("        None,")
            continue
        left, right, strips = glyphs[c - 32]
        xs = [x for st in strips for x, _ in st]
        # Mono: the glyph's ink centred at 52.381 (11 units), as freeglut's; Roman: Hershey's left bound at 0.
        x0 = ((min(xs) + max(xs)) / 2 - 11 if xs else -11) if mono else left
        # Roman: Hershey's bounds narrowed by TRIM on each side, the space GLUT's 104.762.
        adv = "104.762" if mono or c == 32 else fmt((right - left) * K - 2 * TRIM)
        parts = []
        for st in strips:
            # Mono x: 52.381 plus the offset from the ink centre rounded to 3 decimals (GLUT's data sums so).
            px = (lambda x: 52.381 + round((x - x0 - 11) * K, 3)) if mono else (lambda x: (x - x0) * K - TRIM)
            pts = ", ".join(f"({fmt(px(x))}, {fmt((9 - y) * K)})" for x, y in st)
            parts.append(f"&[{pts}]")
        s.append(f"        Some(StrokeGlyph {{ advance: {adv}, strips: &[{', '.join(parts)}] }}), // {chr(c)!r}")
    s.append("    ],\n};\n")
    return s


def strokes(out):
    g = read_jhf(HERSHEY)
    s = ["//! GLUT's stroke fonts as data, generated by scripts/glut_fonts.py from the Hershey Roman Simplex font",
         "//! (hershey-fonts-data: rowmans.jhf): do not edit.", "//!",
         "//! The Hershey Fonts were originally created by Dr. A. V. Hershey while working at the U. S. National",
         "//! Bureau of Standards. The format of the font data was originally created by James Hurt, Cognition, Inc.,",
         "//! 900 Technology Park Drive, Billerica, MA 01821.", "",
         "use super::fonts::{StrokeFont, StrokeGlyph};", ""]
    s += stroke_font("Roman", "ROMAN", g, False)
    s += stroke_font("MonoRoman", "MONO_ROMAN", g, True)
    open(out, "w").write("\n".join(s))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "src", "glut", "font_data.rs")
    s = ["//! GLUT's bitmap fonts as data, generated by scripts/glut_fonts.py from the X11 fonts named below: do not edit.",
         "//!", "//! Each glyph: its advance (also its bitmap's width) and its rows, bottom first, each padded to a byte.", ""]
    for name, path, subst in FONTS:
        props, glyphs = read_bdf(os.path.join(ROOT, path + ".pcf.gz"))
        _, uni = read_bdf(os.path.join(ROOT, path.replace("-ISO8859-1", "") + ".pcf.gz"))
        for c, u in subst.items():
            glyphs[c] = uni[u]
        height, xorig, yorig, g = layout(props, glyphs)
        s.append(f"/// {props['FONT']} ({path}.pcf.gz).")
        for key in ("COPYRIGHT", "NOTICE"):
            if key in props:
                s.append(f"/// {key.title()}: {props[key].strip().strip(chr(34)).strip()}")
        s.append(f"pub const {name}: super::fonts::BitmapFont = super::fonts::BitmapFont {{")
        s.append(f"    name: {props['FONT'].lower()!r},".replace("'", '"'))
        s.append(f"    height: {height},\n    xorig: {xorig}.0,\n    yorig: {yorig}.0,\n    glyphs: &[")
        for c, (dw, data) in enumerate(g):
            s.append(f"        ({dw}, &[{', '.join(str(b) for b in data)}]),")
        s.append("    ],\n};\n")
    open(out, "w").write("\n".join(s))
    strokes(sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(out), "stroke_data.rs"))


if __name__ == "__main__":
    main()

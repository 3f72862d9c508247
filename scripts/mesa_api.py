#!/usr/bin/env python3
"""Writes build/mesa_api.txt: the GL 1.0-1.5, GLU 1.3 and OSMesa entry points that Mesa 22.3.6's libOSMesa and
Mesa GLU 9.0.2's libGLU export, the ARB/EXT names of GL 1.0-1.5 functions among them, the extensions those names
belong to, and the GL 1.0-1.5 constants of Mesa's headers. build.rs lays out include/GL/{gl,glext}.h from it and
tests/exports.rs checks softgl's exports against it.

How: the entry points are the names `nm -D --defined-only` lists for the two libraries, the GL ones sorted into
versions by the block of Mesa's headers that declares them (/usr/include/GL/gl.h: 1.0 and 1.1 up to its
"OpenGL 1.2" comment, then 1.2, GL_ARB_imaging and 1.3; glext.h: its GL_VERSION_1_4 and GL_VERSION_1_5 blocks).
An alias is a name libOSMesa exports at the same address as a GL 1.0-1.5 function (glapi's static dispatch gives
an alias the function's own stub), its extension the glext.h block (or gl.h's GL_ARB_multitexture) that declares
it; names that alias GL 2.0 and later functions (glVertexAttrib1fARB, ...) are left out. `extfn` rows are the
other names of GL 1.0-1.5 functions with a vendor suffix: EXT_vertex_array's pointer functions, which take a count
and have their own stubs. An extension's row lists the entry points its header block declares that libOSMesa
exports (glGenTexturesEXT, declared by EXT_texture_object, is not exported, so it is not one). The constants are
the #defines of the same blocks, and of the extension blocks below.

Run from the repository root on a machine with Mesa 22.3.6's libOSMesa.so.8, libGLU.so.1 and headers installed
(Debian bookworm's libosmesa6-dev, libglu1-mesa-dev, mesa-common-dev): python3 scripts/mesa_api.py
"""

import collections
import re
import subprocess

LIB = "/usr/lib/x86_64-linux-gnu/"
GL_H = open("/usr/include/GL/gl.h").read()
GLEXT_H = open("/usr/include/GL/glext.h").read()

# Extensions without entry points whose constants the headers carry (those softgl implements, or may).
EXTRA_EXTENSIONS = [
    "GL_EXT_abgr", "GL_EXT_bgra", "GL_EXT_packed_pixels", "GL_EXT_rescale_normal", "GL_EXT_separate_specular_color",
    "GL_ARB_texture_cube_map", "GL_EXT_texture_cube_map", "GL_ARB_texture_non_power_of_two", "GL_ARB_texture_env_add",
    "GL_EXT_texture_env_add", "GL_ARB_texture_env_combine", "GL_EXT_texture_env_combine", "GL_ARB_texture_env_dot3",
    "GL_EXT_texture_env_dot3", "GL_ARB_texture_env_crossbar", "GL_ATI_texture_env_combine3",
    "GL_NV_texture_env_combine4", "GL_ARB_texture_border_clamp", "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_texture_mirror_clamp_to_edge", "GL_EXT_texture_mirror_clamp", "GL_ATI_texture_mirror_once",
    "GL_SGIS_texture_edge_clamp", "GL_EXT_texture_edge_clamp", "GL_SGIS_texture_lod", "GL_EXT_texture_lod_bias",
    "GL_SGIS_generate_mipmap", "GL_ARB_depth_texture", "GL_ARB_shadow", "GL_ARB_half_float_pixel",
    "GL_NV_blend_square", "GL_EXT_copy_texture", "GL_EXT_subtexture", "GL_EXT_blend_subtract",
    "GL_EXT_texture_compression_s3tc", "GL_EXT_compiled_vertex_array", "GL_WIN_phong_shading",
]


def nm(lib):
    out = subprocess.run(["nm", "-D", "--defined-only", LIB + lib], capture_output=True, text=True, check=True)
    return [(w[0], w[2]) for w in (l.split() for l in out.stdout.splitlines()) if len(w) == 3]


def protos(text):
    return re.findall(r"GLAPI\s[^;(]*?\b(gl\w+)\s*\(", text)


def defines(text):
    return re.findall(r"^#define\s+(GL_\w+)\s+(0x[0-9A-Fa-f]+|\d+)\s*$", text, re.M)


# gl.h's blocks, by its section comments.
lines = GL_H.split("\n")


def at(comment):
    return next(i for i, l in enumerate(lines) if l.strip() == comment)


marks = [
    ("GL_VERSION_1_1", 0),
    ("GL_VERSION_1_2", at("* OpenGL 1.2")),
    ("GL_ARB_imaging", at("* GL_ARB_imaging")),
    ("GL_VERSION_1_3", at("* OpenGL 1.3")),
    ("GL_ARB_multitexture", at("* GL_ARB_multitexture (ARB extension 1 and OpenGL 1.2.1)")),
    (None, at('* Define this token if you want "old-style" header file behaviour (extensions')),
]
blocks = collections.OrderedDict()  # block name -> its text
for (name, start), (_, end) in zip(marks, marks[1:]):
    blocks[name] = "\n".join(lines[start:end])
ext_blocks = collections.OrderedDict(
    (m.group(1), m.group(2)) for m in re.finditer(r"^#ifndef (GL_\w+)\n(.*?)^#endif /\* \1 \*/", GLEXT_H, re.S | re.M)
)
for v in ["GL_VERSION_1_4", "GL_VERSION_1_5"]:
    blocks[v] = ext_blocks[v]
CORE_BLOCKS = ["GL_VERSION_1_1", "GL_VERSION_1_2", "GL_ARB_imaging", "GL_VERSION_1_3", "GL_VERSION_1_4",
               "GL_VERSION_1_5"]

osmesa = nm("libOSMesa.so.8")
exported = {n for _, n in osmesa}
address = {n: a for a, n in osmesa}
by_address = collections.defaultdict(list)
for a, n in osmesa:
    by_address[a].append(n)

core = collections.OrderedDict()
for b in CORE_BLOCKS:
    for p in protos(blocks[b]):
        if p in exported:
            core.setdefault(p, b)

# The block that declares an extension name: gl.h's GL_ARB_multitexture, else glext.h's.
declared_in = {}
for p in protos(blocks["GL_ARB_multitexture"]):
    declared_in[p] = "GL_ARB_multitexture"
for b, text in ext_blocks.items():
    if not b.startswith("GL_VERSION"):
        for p in protos(text):
            declared_in.setdefault(p, b)

aliases = []  # (alias, core function, extension)
for c in core:
    for n in sorted(by_address[address[c]]):
        if n != c:
            aliases.append((n, c, declared_in.get(n, "-")))
alias_names = {a for a, _, _ in aliases}
SUFFIX = r"(ARB|EXT|NV|SGIS|SGI|MESA|ATI|INGR|IBM|OES|APPLE|KHR|SUN|3DFX)$"
extfns = sorted(
    n for n in exported if n not in alias_names and re.sub(SUFFIX, "", n) in core and re.search(SUFFIX, n)
)

extensions = collections.OrderedDict()
for n in [a for a, _, _ in aliases] + extfns:
    e = declared_in.get(n)
    if e:
        extensions.setdefault(e, None)
for e in EXTRA_EXTENSIONS:
    if e in ext_blocks:  # (GL_EXT_texture_edge_clamp and a few others have no block in glext.h)
        extensions.setdefault(e, None)
for e in extensions:
    text = blocks["GL_ARB_multitexture"] if e == "GL_ARB_multitexture" else ext_blocks[e]
    extensions[e] = [p for p in protos(text) if p in exported]

glu = sorted(n for _, n in nm("libGLU.so.1") if n.startswith("glu"))

out = []
out.append("# Mesa 22.3.6's libOSMesa and Mesa GLU 9.0.2's libGLU: generated by scripts/mesa_api.py, which says how.")
out.append("# gl NAME BLOCK                a GL 1.0-1.5 entry point, BLOCK the header block declaring it")
out.append("# alias NAME CORE EXTENSION    NAME is exported at CORE's address (EXTENSION: the header block of NAME)")
out.append("# extfn NAME EXTENSION         a suffixed entry point of a GL 1.0-1.5 function with its own signature")
out.append("# ext EXTENSION NAME..         an extension and the entry points of its header block libOSMesa exports")
out.append("# enum NAME VALUE BLOCK        a constant of the header block BLOCK")
out.append("# glu NAME / osmesa NAME       the GLU and OSMesa entry points")
for c, b in core.items():
    out.append(f"gl {c} {b}")
for a, c, e in aliases:
    out.append(f"alias {a} {c} {e}")
for n in extfns:
    out.append(f"extfn {n} {declared_in[n]}")
for e, names in extensions.items():
    out.append(" ".join(["ext", e] + names))
seen = set()
# (glext.h's GL_VERSION_1_2 and GL_VERSION_1_3 blocks, which gl.h's definitions skip, name the same constants
# as gl.h's sections, and more: they count as those versions' too.)
sources = [(b, blocks[b]) for b in CORE_BLOCKS]
sources[2:2] = [("GL_VERSION_1_2", ext_blocks["GL_VERSION_1_2"])]
sources[5:5] = [("GL_VERSION_1_3", ext_blocks["GL_VERSION_1_3"])]
sources += [(e, blocks["GL_ARB_multitexture"] if e == "GL_ARB_multitexture" else ext_blocks[e]) for e in extensions]
for b, text in sources:
    for name, value in defines(text):
        if name in seen or name.startswith("GL_VERSION_") or name == b or name in ext_blocks:
            continue
        seen.add(name)
        out.append(f"enum {name} {value} {b}")
for n in glu:
    out.append(f"glu {n}")
for n in sorted(n for n in exported if n.startswith("OSMesa")):
    out.append(f"osmesa {n}")
open("build/mesa_api.txt", "w").write("\n".join(out) + "\n")
print(f"{len(core)} GL entry points, {len(aliases)} aliases, {len(extfns)} other extension names, "
      f"{len(extensions)} extensions, {len(seen)} constants, {len(glu)} GLU entry points")

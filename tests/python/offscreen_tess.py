"""PyOpenGL's own OSMesa helper and GLU callbacks from Python.

`OpenGL.osmesa.offscreen.OffscreenContext` (OSMesaCreateContextAttribs with a compatibility-profile request, its
own ctypes buffer, PyOpenGL's dispatch-layer make_current) twice, switching between the two contexts; in the first
a GLU tessellator whose begin/vertex/end/combine callbacks are Python functions fills a concave star with a hole,
flat-shaded with smooth-shaded glBegin/glEnd strips and lines around it; in the second a gluOrtho2D scene of
stippled lines, wide points and a glBitmap; each read back with glReadPixels and through OffscreenContext.read; then
OSMesaCreateContext with OSMesaPixelStore (a wider row length, rows top first) and OSMesaColorClamp.
"""
import ctypes
import math

import pyogl_common as common

out = common.Output()

from OpenGL import GL, GLU  # noqa: E402
from OpenGL.osmesa import offscreen  # noqa: E402
from OpenGL.raw.osmesa import mesa  # noqa: E402

out.value("available_missing", list(offscreen.available()))
W, H = 96, 96
first = offscreen.OffscreenContext(W, H, profile="compatibility", version=(1, 5))
second = offscreen.OffscreenContext(64, 48, profile="compatibility", version=(1, 5))
out.libraries()
out.note("GL_VERSION", GL.glGetString(GL.GL_VERSION))
out.value("second_size", mesa.OSMesaGetIntegerv(mesa.OSMESA_WIDTH), mesa.OSMesaGetIntegerv(mesa.OSMESA_HEIGHT))

# --- context 1: a tessellated star ------------------------------------------------------------------------------
first.make_current()
out.value("first_size", mesa.OSMesaGetIntegerv(mesa.OSMESA_WIDTH), mesa.OSMesaGetIntegerv(mesa.OSMESA_HEIGHT))
GL.glClearColor(0.0, 0.0, 0.0, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
GL.glMatrixMode(GL.GL_PROJECTION)
GL.glLoadIdentity()
GLU.gluOrtho2D(-1.2, 1.2, -1.2, 1.2)
GL.glMatrixMode(GL.GL_MODELVIEW)
GL.glLoadIdentity()

events = {"begin": 0, "vertex": 0, "combine": 0, "end": 0}


def on_begin(mode):
    events["begin"] += 1
    GL.glBegin(mode)


def on_vertex(v):
    events["vertex"] += 1
    GL.glColor3f(0.5 + 0.5 * v[0], 0.5 + 0.5 * v[1], 0.8)
    GL.glVertex2f(v[0], v[1])


def on_end():
    events["end"] += 1
    GL.glEnd()


def on_combine(coords, vertex_data, weights):
    events["combine"] += 1
    return (coords[0], coords[1], coords[2])


tess = GLU.gluNewTess()
GLU.gluTessCallback(tess, GLU.GLU_TESS_BEGIN, on_begin)
GLU.gluTessCallback(tess, GLU.GLU_TESS_VERTEX, on_vertex)
GLU.gluTessCallback(tess, GLU.GLU_TESS_END, on_end)
GLU.gluTessCallback(tess, GLU.GLU_TESS_COMBINE, on_combine)
GLU.gluTessProperty(tess, GLU.GLU_TESS_WINDING_RULE, GLU.GLU_TESS_WINDING_ODD)
GL.glShadeModel(GL.GL_SMOOTH)
# A five-pointed star drawn as one self-intersecting pentagram (the combine callback runs at its crossings), and a
# square hole in the middle.
star = [(math.cos(math.pi / 2 + k * 4 * math.pi / 5), math.sin(math.pi / 2 + k * 4 * math.pi / 5), 0.0)
        for k in range(5)]
hole = [(-0.15, -0.15, 0.0), (0.15, -0.15, 0.0), (0.15, 0.15, 0.0), (-0.15, 0.15, 0.0)]
GLU.gluTessBeginPolygon(tess, None)
for contour in (star, hole):
    GLU.gluTessBeginContour(tess)
    for p in contour:
        GLU.gluTessVertex(tess, p, p)
    GLU.gluTessEndContour(tess)
GLU.gluTessEndPolygon(tess)
GLU.gluDeleteTess(tess)
out.value("tess_events", events["begin"] > 0, events["begin"] == events["end"], events["combine"], events["vertex"] > 0)

GL.glShadeModel(GL.GL_FLAT)
GL.glBegin(GL.GL_TRIANGLE_STRIP)
for i in range(9):
    x = -1.1 + 2.2 * i / 8
    GL.glColor3f(i / 8.0, 1.0 - i / 8.0, 0.3)
    GL.glVertex2f(x, -1.15)
    GL.glVertex2f(x, -1.0)
GL.glEnd()
GL.glShadeModel(GL.GL_SMOOTH)
GL.glLineWidth(3.0)
GL.glBegin(GL.GL_LINE_LOOP)
GL.glColor3f(1.0, 0.0, 0.0)
GL.glVertex2f(-1.1, -0.9)
GL.glColor3f(0.0, 1.0, 0.0)
GL.glVertex2f(1.1, -0.9)
GL.glColor3f(0.0, 0.0, 1.0)
GL.glVertex2f(1.1, 1.1)
GL.glEnd()
out.value("error_first", GL.glGetError())
out.pam("star_readpixels", W, H, GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))

# --- context 2: lines, points and a bitmap --------------------------------------------------------------------
second.make_current()
out.value("second_size_current", mesa.OSMesaGetIntegerv(mesa.OSMESA_WIDTH))
GL.glClearColor(0.9, 0.9, 0.8, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
GL.glMatrixMode(GL.GL_PROJECTION)
GL.glLoadIdentity()
GLU.gluOrtho2D(0.0, 64.0, 0.0, 48.0)
GL.glMatrixMode(GL.GL_MODELVIEW)
GL.glLoadIdentity()
GL.glEnable(GL.GL_LINE_STIPPLE)
GL.glLineStipple(2, 0x33FF)
GL.glLineWidth(2.0)
GL.glColor3f(0.1, 0.2, 0.7)
GL.glBegin(GL.GL_LINES)
for i in range(6):
    GL.glVertex2f(4.0, 4.0 + 7.0 * i)
    GL.glVertex2f(60.0, 8.0 + 6.0 * i)
GL.glEnd()
GL.glDisable(GL.GL_LINE_STIPPLE)
GL.glPointSize(4.0)
GL.glBegin(GL.GL_POINTS)
for i in range(7):
    GL.glColor3f(i / 6.0, 0.3, 1.0 - i / 6.0)
    GL.glVertex2f(6.0 + 8.0 * i, 40.0)
GL.glEnd()
arrow = bytes([0x18, 0x3C, 0x7E, 0xFF, 0x18, 0x18, 0x18, 0x18])
GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
GL.glColor3f(0.8, 0.1, 0.1)
GL.glRasterPos2i(28, 20)
GL.glBitmap(8, 8, 0.0, 0.0, 10.0, 0.0, arrow)
GL.glBitmap(8, 8, 0.0, 0.0, 10.0, 0.0, arrow)
out.value("raster_position", common.flat(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)))
out.value("error_second", GL.glGetError())
out.pam("lines_readpixels", 64, 48, GL.glReadPixels(0, 0, 64, 48, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))
img = second.read()  # glFinish, then the context's own buffer (bottom row first)
out.pam("lines_offscreen_read", 64, 48, ctypes.string_at(ctypes.addressof(img), 64 * 48 * 4))

# Back to the first: its pixels are still there.
first.make_current()
out.pam("star_offscreen_read", W, H, ctypes.string_at(ctypes.addressof(first.read()), W * H * 4))
second.release()
first.release()
out.value("released_current", bool(mesa.OSMesaGetCurrentContext()))

# --- a third context, made the plain way: OSMesaCreateContext, a buffer with a row length wider than the image,
# rows top first (OSMESA_Y_UP 0), OSMesaColorClamp. ----------------------------------------------------------------
third = mesa.OSMesaCreateContext(mesa.OSMESA_RGBA, None)
TW, TH, ROW = 40, 30, 48
tbuf = (ctypes.c_ubyte * (ROW * TH * 4))()
assert mesa.OSMesaMakeCurrent(third, tbuf, GL.GL_UNSIGNED_BYTE, TW, TH)
mesa.OSMesaPixelStore(mesa.OSMESA_ROW_LENGTH, ROW)
mesa.OSMesaPixelStore(mesa.OSMESA_Y_UP, 0)
mesa.OSMesaColorClamp(GL.GL_TRUE)
out.value("third", mesa.OSMesaGetIntegerv(mesa.OSMESA_ROW_LENGTH), mesa.OSMesaGetIntegerv(mesa.OSMESA_Y_UP),
          mesa.OSMesaGetIntegerv(mesa.OSMESA_WIDTH), common.flat(GL.glGetIntegerv(GL.GL_DEPTH_BITS)))
GL.glClearColor(0.0, 0.3, 0.0, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
GL.glBegin(GL.GL_TRIANGLES)
GL.glColor3f(1.0, 0.0, 0.0)
GL.glVertex2f(-0.9, -0.9)
GL.glColor3f(0.0, 0.0, 1.0)
GL.glVertex2f(0.9, -0.9)
GL.glColor3f(1.0, 1.0, 1.0)
GL.glVertex2f(0.0, 0.9)
GL.glEnd()
GL.glFinish()
raw = ctypes.string_at(ctypes.addressof(tbuf), ROW * TH * 4)
rows = b"".join(raw[y * ROW * 4:y * ROW * 4 + TW * 4] for y in range(TH))
out.pam("third_buffer_top_down", TW, TH, rows, bottom_up=False)
out.value("third_padding_untouched", all(b == 0 for y in range(TH) for b in raw[y * ROW * 4 + TW * 4:(y + 1) * ROW * 4]))
mesa.OSMesaDestroyContext(third)
out.close()

"""A lit scene drawn from Python through PyOpenGL's osmesa platform.

OSMesaCreateContextExt (RGBA, 24-bit depth, 8-bit stencil) made current into a ctypes buffer; three lights (a
directional one, a point light with attenuation, a spot light) and five materials; gluPerspective and gluLookAt;
GLU quadrics (smooth sphere, cylinder with a texture, disk, a partial disk in GLU_LINE style); a display list; a
vertex-array mesh from Python ctypes buffers drawn with glDrawElements; a texture uploaded from Python bytes; the
extension route (glActiveTextureARB, which PyOpenGL resolves through OSMesaGetProcAddress); glReadPixels into
Python; OSMesaGetIntegerv, OSMesaGetColorBuffer and OSMesaGetDepthBuffer.
"""
import ctypes
import math

import pyogl_common as common

out = common.Output()

from OpenGL import GL, GLU, arrays  # noqa: E402  (after PYOPENGL_PLATFORM is set)
from OpenGL import osmesa  # noqa: E402
from OpenGL.GL.ARB import multitexture  # noqa: E402
from OpenGL.platform import PLATFORM  # noqa: E402

W, H = 160, 120
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
assert ctx, "OSMesaCreateContextExt failed"
buf = arrays.GLubyteArray.zeros((H, W, 4))
assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent failed"

out.libraries()
for name in ("GL_VENDOR", "GL_RENDERER", "GL_VERSION"):
    out.note(name, GL.glGetString(getattr(GL, name)))
exts = GL.glGetString(GL.GL_EXTENSIONS).split()
out.value("has_GL_ARB_multitexture", b"GL_ARB_multitexture" in exts)
out.value("has_GL_EXT_texture_env_combine", b"GL_EXT_texture_env_combine" in exts)

for pname in ("OSMESA_WIDTH", "OSMESA_HEIGHT", "OSMESA_FORMAT", "OSMESA_TYPE", "OSMESA_ROW_LENGTH",
              "OSMESA_Y_UP", "OSMESA_MAX_WIDTH", "OSMESA_MAX_HEIGHT"):
    out.value(pname, osmesa.OSMesaGetIntegerv(getattr(osmesa, pname)))
cw, ch, cfmt, cptr = osmesa.OSMesaGetColorBuffer(ctx)
out.value("color_buffer", cw, ch, cfmt, cptr.value == ctypes.addressof(buf))
out.value("current_is_ctx", ctypes.cast(osmesa.OSMesaGetCurrentContext(), ctypes.c_void_p).value
          == ctypes.cast(ctx, ctypes.c_void_p).value)

# The extension route: PyOpenGL finds an ARB entry point with OSMesaGetProcAddress.
out.value("proc_glActiveTextureARB", bool(PLATFORM.getExtensionProcedure(b"glActiveTextureARB")))
out.value("proc_glBindTexture", bool(PLATFORM.getExtensionProcedure(b"glBindTexture")))
out.value("wrapped_glActiveTextureARB", bool(multitexture.glActiveTextureARB))
for name in ("GL_DEPTH_BITS", "GL_STENCIL_BITS", "GL_RED_BITS", "GL_ALPHA_BITS", "GL_MAX_LIGHTS",
             "GL_MAX_TEXTURE_UNITS", "GL_MAX_LIST_NESTING"):
    out.value(name, common.flat(GL.glGetIntegerv(getattr(GL, name))))

# --- state ---------------------------------------------------------------------------------------------------
GL.glViewport(0, 0, W, H)
GL.glClearColor(0.1, 0.12, 0.2, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
GL.glEnable(GL.GL_DEPTH_TEST)
GL.glMatrixMode(GL.GL_PROJECTION)
GL.glLoadIdentity()
GLU.gluPerspective(40.0, W / H, 1.0, 30.0)
GL.glMatrixMode(GL.GL_MODELVIEW)
GL.glLoadIdentity()
GLU.gluLookAt(0.0, 3.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

GL.glEnable(GL.GL_LIGHTING)
GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.15, 0.15, 0.15, 1.0))
GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE)
# Light 0: directional, warm.
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.8, 0.7, 0.6, 1.0))
GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
# Light 1: a blue point light with attenuation.
GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-3.0, 1.5, 2.0, 1.0))
GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.2, 0.4, 1.0, 1.0))
GL.glLightf(GL.GL_LIGHT1, GL.GL_CONSTANT_ATTENUATION, 0.5)
GL.glLightf(GL.GL_LIGHT1, GL.GL_LINEAR_ATTENUATION, 0.1)
GL.glLightf(GL.GL_LIGHT1, GL.GL_QUADRATIC_ATTENUATION, 0.02)
# Light 2: a green spot from above.
GL.glLightfv(GL.GL_LIGHT2, GL.GL_POSITION, (2.0, 4.0, 0.0, 1.0))
GL.glLightfv(GL.GL_LIGHT2, GL.GL_DIFFUSE, (0.3, 1.0, 0.3, 1.0))
GL.glLightfv(GL.GL_LIGHT2, GL.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
GL.glLightf(GL.GL_LIGHT2, GL.GL_SPOT_CUTOFF, 30.0)
GL.glLightf(GL.GL_LIGHT2, GL.GL_SPOT_EXPONENT, 8.0)
for light in (GL.GL_LIGHT0, GL.GL_LIGHT1, GL.GL_LIGHT2):
    GL.glEnable(light)
out.value("light1_position_eye", common.flat(GL.glGetLightfv(GL.GL_LIGHT1, GL.GL_POSITION)))
out.value("light2_spot_eye", common.flat(GL.glGetLightfv(GL.GL_LIGHT2, GL.GL_SPOT_DIRECTION)))


def material(diffuse, specular=(0.0, 0.0, 0.0, 1.0), shininess=0.0, emission=(0.0, 0.0, 0.0, 1.0)):
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, [c * 0.3 for c in diffuse[:3]] + [1.0])
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, diffuse)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, specular)
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, shininess)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_EMISSION, emission)


# --- a floor from a display list -------------------------------------------------------------------------------
floor = GL.glGenLists(1)
GL.glNewList(floor, GL.GL_COMPILE)
material((0.6, 0.6, 0.6, 1.0))
GL.glNormal3f(0.0, 1.0, 0.0)
GL.glBegin(GL.GL_QUADS)
n = 8
for i in range(n):
    for j in range(n):
        x0, z0 = -5.0 + 10.0 * i / n, -5.0 + 10.0 * j / n
        x1, z1 = x0 + 10.0 / n, z0 + 10.0 / n
        for x, z in ((x0, z0), (x0, z1), (x1, z1), (x1, z0)):
            GL.glVertex3f(x, -1.0, z)
GL.glEnd()
GL.glEndList()
out.value("list_is_list", bool(GL.glIsList(floor)), bool(GL.glIsList(floor + 7)))
GL.glCallList(floor)

# --- GLU quadrics ---------------------------------------------------------------------------------------------
quad = GLU.gluNewQuadric()
GLU.gluQuadricNormals(quad, GLU.GLU_SMOOTH)
GL.glPushMatrix()
GL.glTranslatef(-2.0, 0.0, 0.0)
material((0.8, 0.1, 0.1, 1.0), (1.0, 1.0, 1.0, 1.0), 40.0)
GLU.gluSphere(quad, 1.0, 24, 16)
GL.glPopMatrix()

# A textured cylinder: an 8x8 checker uploaded from Python bytes, modulated by the lighting.
tex = GL.glGenTextures(1)
GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
checker = bytes(b for y in range(8) for x in range(8)
                for b in ((255, 230, 80, 255) if (x ^ y) & 1 else (40, 40, 160, 255)))
GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, checker)
GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
multitexture.glActiveTextureARB(GL.GL_TEXTURE0)
GL.glEnable(GL.GL_TEXTURE_2D)
GLU.gluQuadricTexture(quad, GL.GL_TRUE)
GL.glPushMatrix()
GL.glTranslatef(0.5, -1.0, -1.5)
GL.glRotatef(-90.0, 1.0, 0.0, 0.0)
material((1.0, 1.0, 1.0, 1.0), (0.5, 0.5, 0.5, 1.0), 10.0)
GLU.gluCylinder(quad, 0.8, 0.5, 2.2, 20, 4)
GL.glTranslatef(0.0, 0.0, 2.2)
GLU.gluDisk(quad, 0.0, 0.5, 20, 2)
GL.glPopMatrix()
GL.glDisable(GL.GL_TEXTURE_2D)
GLU.gluQuadricTexture(quad, GL.GL_FALSE)
out.value("texture_width", common.flat(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH)))

# A partial disk outline, unlit.
GL.glDisable(GL.GL_LIGHTING)
GL.glColor3f(1.0, 1.0, 0.2)
GLU.gluQuadricDrawStyle(quad, GLU.GLU_LINE)
GL.glPushMatrix()
GL.glTranslatef(0.0, 2.2, -2.0)
GLU.gluPartialDisk(quad, 0.3, 0.9, 16, 3, 30.0, 240.0)
GL.glPopMatrix()
GL.glEnable(GL.GL_LIGHTING)
GLU.gluDeleteQuadric(quad)

# --- a vertex-array mesh from Python buffers -------------------------------------------------------------------
# A wavy 9x9 grid: positions and normals in ctypes float arrays, indices in a ctypes ushort array.
N = 9
pos, nor = [], []
for j in range(N):
    for i in range(N):
        u, v = i / (N - 1), j / (N - 1)
        y = 0.25 * math.sin(u * math.pi * 2.0) * math.cos(v * math.pi)
        pos += [u * 2.4 - 1.2, y, v * 2.4 - 1.2]
        dx = 0.25 * 2.0 * math.pi * math.cos(u * math.pi * 2.0) * math.cos(v * math.pi) / 2.4
        dz = -0.25 * math.pi * math.sin(u * math.pi * 2.0) * math.sin(v * math.pi) / 2.4
        ln = math.sqrt(dx * dx + 1.0 + dz * dz)
        nor += [-dx / ln, 1.0 / ln, -dz / ln]
idx = []
for j in range(N - 1):
    for i in range(N - 1):
        a = j * N + i
        idx += [a, a + N, a + N + 1, a, a + N + 1, a + 1]
positions = (ctypes.c_float * len(pos))(*pos)
normals = (ctypes.c_float * len(nor))(*nor)
indices = (ctypes.c_ushort * len(idx))(*idx)
GL.glPushMatrix()
GL.glTranslatef(2.3, 0.2, 0.5)
GL.glRotatef(25.0, 0.0, 1.0, 0.0)
material((0.2, 0.7, 0.9, 1.0), (0.8, 0.8, 0.8, 1.0), 60.0)
GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_SHORT, indices)
GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
# The same grid's points again, unlit, with glDrawArrays.
GL.glDisable(GL.GL_LIGHTING)
GL.glPointSize(2.0)
GL.glColor3f(1.0, 0.5, 0.0)
GL.glTranslatef(0.0, 0.02, 0.0)
GL.glDrawArrays(GL.GL_POINTS, 0, N * N)
GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
GL.glEnable(GL.GL_LIGHTING)
GL.glPopMatrix()

# A small emissive, shiny sphere at the point light.
GL.glPushMatrix()
GL.glTranslatef(-3.0, 1.5, 2.0)
material((0.1, 0.1, 0.3, 1.0), (1.0, 1.0, 1.0, 1.0), 100.0, (0.3, 0.5, 1.0, 1.0))
q2 = GLU.gluNewQuadric()
GLU.gluSphere(q2, 0.2, 12, 8)
GLU.gluDeleteQuadric(q2)
GL.glPopMatrix()

# --- queries --------------------------------------------------------------------------------------------------
out.value("modelview", common.flat(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)))
out.value("projection", common.flat(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)))
mv = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)
pj = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)
vp = GL.glGetIntegerv(GL.GL_VIEWPORT)
out.value("viewport", common.flat(vp))
win = GLU.gluProject(-2.0, 0.0, 0.0, mv, pj, vp)
out.value("gluProject_sphere_centre", list(win))
out.value("gluUnProject", list(GLU.gluUnProject(win[0], win[1], win[2], mv, pj, vp)))
out.value("error", GL.glGetError())
GL.glFinish()

# --- read back -------------------------------------------------------------------------------------------------
pixels = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
out.value("readpixels_type_len", type(pixels).__name__, len(pixels))
out.pam("scene_readpixels", W, H, pixels)
# The same image straight from the OSMesa buffer the context renders into (Y up: row 0 is the bottom).
out.pam("scene_buffer", W, H, ctypes.string_at(ctypes.addressof(buf), W * H * 4))
# A window of pixels read as floats.
fl = GL.glReadPixels(60, 50, 2, 2, GL.GL_RGB, GL.GL_FLOAT)
out.value("readpixels_float", common.flat(fl))
depth_pixels = GL.glReadPixels(0, 0, W, H, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT)
dw, dh, bpv, dptr = osmesa.OSMesaGetDepthBuffer(ctx)
out.value("depth_buffer", dw, dh, bpv, bool(dptr))
if dptr:
    # The depth buffer through its pointer: how many pixels were drawn (depth < the cleared maximum), and the
    # nearest depth as a fraction of the maximum.
    words = ctypes.cast(dptr, ctypes.POINTER(ctypes.c_uint32 if bpv == 4 else ctypes.c_uint16))
    maxv = (1 << (8 * bpv)) - 1 if bpv < 4 else 0xFFFFFFFF
    vals = [words[i] for i in range(dw * dh)]
    mask = 0xFFFFFF if bpv == 4 else maxv
    covered = sum(1 for v in vals if (v & mask) != (maxv & mask))
    out.value("depth_covered", covered)
du = common.flat(depth_pixels)
out.value("readpixels_depth_count", len(du))
out.value("readpixels_depth_covered", sum(1 for v in du if v != 0xFFFFFFFF))
out.value("readpixels_depth_min", min(du) / 4294967295.0)
out.value("error_end", GL.glGetError())


osmesa.OSMesaDestroyContext(ctx)
out.close()

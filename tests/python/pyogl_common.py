"""Helpers shared by the PyOpenGL scenes (tests/pyopengl.rs runs them).

Each scene is run as `python3 SCENE.py OUT_DIR` with PYOPENGL_PLATFORM=osmesa, once against Mesa's libOSMesa and
once against softgl (LD_LIBRARY_PATH), and writes into OUT_DIR:
* `*.pam`: images (binary PAM, RGBA, top row first), compared pixel by pixel;
* `values.txt`: `name value` lines that both implementations must print identically;
* `info.txt`: what is allowed to differ (the GL strings, the libraries PyOpenGL mapped), checked for form only.
"""
import ctypes
import os
import sys

os.environ["PYOPENGL_PLATFORM"] = "osmesa"


class Output:
    """The files one scene writes."""

    def __init__(self):
        if len(sys.argv) != 2:
            sys.exit("usage: %s OUT_DIR" % sys.argv[0])
        self.dir = sys.argv[1]
        os.makedirs(self.dir, exist_ok=True)
        self.values = open(os.path.join(self.dir, "values.txt"), "w")
        self.info = open(os.path.join(self.dir, "info.txt"), "w")

    def value(self, name, *vals):
        """A compared line: floats with 4 decimals (GLU and glGet answer in float/double arithmetic that both
        implementations do the same way to far more digits than that), the rest as str()."""
        self.values.write("%s %s\n" % (name, " ".join(fmt(v) for v in vals)))

    def note(self, name, *vals):
        self.info.write("%s %s\n" % (name, " ".join(fmt(v) for v in vals)))

    def pam(self, name, width, height, rgba, bottom_up=True):
        """Writes `rgba` (width*height*4 bytes, GL's bottom row first unless bottom_up=False) as NAME.pam."""
        data = bytes(rgba)
        assert len(data) == width * height * 4, (name, len(data))
        stride = width * 4
        rows = [data[y * stride:(y + 1) * stride] for y in range(height)]
        if bottom_up:
            rows.reverse()
        with open(os.path.join(self.dir, name + ".pam"), "wb") as f:
            f.write(b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n" % (width, height))
            f.write(b"".join(rows))

    def libraries(self):
        """Notes the GL libraries mapped into this process (`lib PATH`), resolved, so the test can check which
        implementation PyOpenGL really loaded."""
        seen = []
        with open("/proc/self/maps") as maps:
            for line in maps:
                parts = line.split()
                if len(parts) >= 6:
                    path = parts[5]
                    base = os.path.basename(path)
                    if any(k in base for k in ("OSMesa", "libGL", "softgl", "glut")) and path not in seen:
                        seen.append(path)
        for path in seen:
            self.note("lib", os.path.realpath(path))

    def close(self):
        self.values.close()
        self.info.close()


def fmt(v):
    if isinstance(v, float):
        s = "%.4f" % v
        return "0.0000" if s == "-0.0000" else s
    if isinstance(v, bytes):
        return v.decode("latin-1")
    if isinstance(v, (list, tuple)):
        return " ".join(fmt(x) for x in v)
    return str(v)


def flat(m):
    """A PyOpenGL query result (nested lists, ctypes arrays or a scalar) as a flat list of Python numbers."""
    try:
        return [x for row in m for x in flat(row)]
    except TypeError:
        return [m]

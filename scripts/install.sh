#!/usr/bin/env bash
# Installs softgl into a prefix: bash scripts/install.sh PREFIX (default /usr/local).
#
#   PREFIX/lib/libsoftgl.so.0.1.0             the core (soname libsoftgl.so.0), with libsoftgl.so.0 and libsoftgl.so
#   PREFIX/lib/libOSMesa.so.8, libGL.so.1,    the names programs built against Mesa and freeglut look for: ELF
#     libGLU.so.1, libglut.so.3.12            filters that load the one core (build/compat.rs), with the
#                                             unversioned names for -lOSMesa, -lGL, -lGLU, -lglut
#   PREFIX/include/GL/*.h                     gl.h, glext.h, glu.h, osmesa.h, glut.h, freeglut.h, freeglut_std.h, freeglut_ext.h
#   PREFIX/lib/pkgconfig/{softgl,osmesa,gl,glu,glut}.pc
#
# cargo-c's `cargo cinstall` installs a Rust C library with its soname and a .pc file, but cannot make the
# compatibility names, so this script does the whole install. SOFTGL_PROFILE=debug installs the debug build
# (for quick tests); the default is the release build. SOFTGL_NO_BUILD=1 installs what is built without running
# cargo (tests/library_names.rs, which runs inside cargo test).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=${1:-/usr/local}
profile=${SOFTGL_PROFILE:-release}
case "$profile" in
  release) build_args=(--release --lib) ;;
  debug) build_args=(--lib) ;;
  *) echo "install.sh: SOFTGL_PROFILE must be release or debug" >&2; exit 2 ;;
esac
[ -n "${SOFTGL_NO_BUILD:-}" ] || cargo build "${build_args[@]}"
version=$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -1)
build=target/$profile
mkdir -p "$prefix/lib/pkgconfig" "$prefix/include/GL"
prefix=$(cd "$prefix" && pwd)
lib=$prefix/lib

# deps/ holds the latest build of the core (cargo test updates it without copying it up to target/<profile>).
install -m 755 "$build/deps/libsoftgl.so" "$lib/libsoftgl.so.$version"
ln -sf "libsoftgl.so.$version" "$lib/libsoftgl.so.0"
ln -sf libsoftgl.so.0 "$lib/libsoftgl.so"
for name in libOSMesa.so.8 libGL.so.1 libGLU.so.1 libglut.so.3.12; do
  install -m 755 "$build/lib/$name" "$lib/$name"
  ln -sf "$name" "$lib/${name%%.so*}.so"
done
install -m 644 include/GL/*.h "$prefix/include/GL/"

# pkg-config files: the names and versions of the libraries softgl stands in for (Mesa 22.3's osmesa 8.0.0,
# GLU 9.0.2, libGL 1.2, freeglut 3.4.0), so that build checks for them pass.
pc() { # file name description version library
  cat >"$lib/pkgconfig/$1.pc" <<EOF
prefix=$prefix
libdir=\${prefix}/lib
includedir=\${prefix}/include

Name: $2
Description: $3 (softgl $version)
Version: $4
Libs: -L\${libdir} -l$5
Libs.private: -lpthread -pthread -lm -ldl
Cflags: -I\${includedir}
EOF
}
pc softgl softgl "Software OpenGL 1.x with the OSMesa, GLU and GLUT interfaces" "$version" softgl
pc osmesa osmesa "Off-screen rendering library" 8.0.0 OSMesa
pc gl GL "OpenGL library for off-screen rendering" 1.2 GL
pc glu glu "OpenGL Utility Library" 9.0.2 GLU
pc glut glut "Headless GLUT" 3.4.0 glut
echo "installed softgl $version ($profile) into $prefix"

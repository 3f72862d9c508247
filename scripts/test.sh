#!/usr/bin/env bash
# Runs every softgl test on a fresh machine: installs what the tests need when it is missing and apt-get can be used (a
# C compiler, Mesa's OSMesa and GLU, which the C programs are compared against; pkg-config for README's lines; Xvfb and
# freeglut, the reference of the GLUT comparison; DejaVu Sans, the text of the benchmark's plots; PyOpenGL from the
# Python package index), then runs the unit tests, the doc tests and the live comparisons, checks that the committed
# headers and the files generated from the command table equal a fresh generation, and runs README.md's code blocks
# (scripts/readme.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
command -v cc >/dev/null 2>&1 || need+=(gcc libc6-dev)
[ -f /usr/include/GL/osmesa.h ] || need+=(libosmesa6-dev)
[ -f /usr/include/GL/glu.h ] || need+=(libglu1-mesa-dev)
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || need+=(fonts-dejavu-core)
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
command -v xvfb-run >/dev/null 2>&1 || need+=(xvfb xauth)
[ -f /usr/include/GL/freeglut.h ] || need+=(freeglut3-dev)
ls /usr/lib/*/dri/swrast_dri.so >/dev/null 2>&1 || need+=(libgl1-mesa-dri)
command -v python3 >/dev/null 2>&1 || need+=(python3 python3-pip)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" != 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; fi
  fi
  if command -v apt-get >/dev/null 2>&1 && { [ "$(id -u)" = 0 ] || [ -n "$sudo" ]; }; then
    echo "test.sh: installing ${need[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}" >/dev/null
  else
    echo "test.sh: missing ${need[*]} and cannot apt-get install them; the comparison tests will fail and say so" >&2
  fi
fi

if ! python3 -c "import OpenGL" >/dev/null 2>&1; then
  echo "test.sh: installing PyOpenGL"
  python3 -m pip install --quiet PyOpenGL ||
    echo "test.sh: cannot pip install PyOpenGL; the PyOpenGL test will fail and say so" >&2
fi

cargo build --all-targets
if git rev-parse --git-dir >/dev/null 2>&1; then
  # The headers and the files generated from the command table (build/api.rs) must equal a fresh generation.
  generated=(include src/ffi/gl.rs src/ffi/glu_entry.rs src/ffi/osmesa_entry.rs src/ffi/glut_entry.rs src/ffi/procs.rs
    src/command.rs tests/fuzz/driver.rs)
  if ! git diff --exit-code --stat -- "${generated[@]}"; then
    echo "test.sh: ${generated[*]} differ from a fresh generation by build.rs: commit the regenerated files" >&2
    exit 1
  fi
fi
cargo test --all-targets
cargo test --doc
bash scripts/readme.sh

#!/usr/bin/env bash
# Runs every softgl test on a fresh machine: installs what the tests need (a C compiler, Mesa's OSMesa and GLU,
# which the C programs are compared against) when it is missing and apt-get can be used, then runs the unit tests,
# the doc tests and the live comparison with OSMesa, and checks that the committed headers and the files generated
# from the command table equal a fresh generation.
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
command -v cc >/dev/null 2>&1 || need+=(gcc libc6-dev)
[ -f /usr/include/GL/osmesa.h ] || need+=(libosmesa6-dev)
[ -f /usr/include/GL/glu.h ] || need+=(libglu1-mesa-dev)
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

cargo build --all-targets
if git rev-parse --git-dir >/dev/null 2>&1; then
  # The headers and the files generated from the command table (build/api.rs) must equal a fresh generation.
  generated=(include src/ffi/gl.rs src/ffi/glu_entry.rs src/ffi/osmesa_entry.rs src/ffi/procs.rs src/command.rs
    tests/fuzz/driver.rs)
  if ! git diff --exit-code --stat -- "${generated[@]}"; then
    echo "test.sh: ${generated[*]} differ from a fresh generation by build.rs: commit the regenerated files" >&2
    exit 1
  fi
fi
cargo test --all-targets
cargo test --doc

#!/usr/bin/env bash
# Runs README.md as a newcomer would: every fenced code block, in order, from the top of the repository.
#   ```c NAME / ```python NAME   saved as NAME (the file the next commands use)
#   ```sh                        run with bash -euo pipefail, HOME pointing at a scratch directory (so that
#                                `$HOME/softgl` installs there); `bash scripts/test.sh` is not run again, since
#                                this script is part of it (it says so)
#   ```rust                      compiled and run by `cargo test --doc` (src/lib.rs includes README.md as a doc test)
# The files the blocks write are removed at the end. Fails on the first block that fails.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
scratch=$(mktemp -d)
export CARGO_HOME=${CARGO_HOME:-$HOME/.cargo} RUSTUP_HOME=${RUSTUP_HOME:-$HOME/.rustup}
made=()
cleanup() {
  for f in "${made[@]}"; do rm -f "$root/$f"; done
  rm -rf "$scratch"
}
trap cleanup EXIT

# The blocks as records: kind|name|first line number, then the body in $scratch/block.N.
n=0
kind=""
while IFS= read -r line || [ -n "$line" ]; do
  lineno=$((${lineno:-0} + 1))
  if [ -z "$kind" ] && [[ "$line" =~ ^\`\`\`([a-z]+)[[:space:]]*([^[:space:]]*)$ ]]; then
    kind=${BASH_REMATCH[1]}
    name=${BASH_REMATCH[2]}
    n=$((n + 1))
    : >"$scratch/block.$n"
    printf '%s|%s|%s\n' "$kind" "$name" "$lineno" >>"$scratch/blocks"
  elif [ -n "$kind" ] && [ "$line" = '```' ]; then
    kind=""
  elif [ -n "$kind" ]; then
    printf '%s\n' "$line" >>"$scratch/block.$n"
  fi
done <README.md
[ -z "$kind" ] || { echo "readme.sh: README.md has an unterminated code block" >&2; exit 1; }

mkdir -p "$scratch/home"
i=0
ran=0
while IFS='|' read -r kind name lineno; do
  i=$((i + 1))
  body="$scratch/block.$i"
  case "$kind" in
    c | python)
      [ -n "$name" ] || { echo "readme.sh: README.md:$lineno: a $kind block needs a file name after the language" >&2; exit 1; }
      cp "$body" "$root/$name"
      made+=("$name")
      echo "readme.sh: README.md:$lineno: saved $name"
      ;;
    sh)
      if grep -q '^bash scripts/test.sh' "$body"; then
        echo "readme.sh: README.md:$lineno: not running \`bash scripts/test.sh\` (this check is part of it)"
        grep -v '^bash scripts/test.sh' "$body" >"$body.run"
      else
        cp "$body" "$body.run"
      fi
      # Files the block writes in the repository (outputs of the quick starts) are removed afterwards.
      for f in prog prog_pc prog_mesa triangle.ppm sphere.ppm spin spin_freeglut spin_000{0,1,2,3}.png; do made+=("$f"); done
      echo "readme.sh: README.md:$lineno: running"
      sed 's/^/    /' "$body.run"
      if ! HOME="$scratch/home" bash -euo pipefail "$body.run"; then
        echo "readme.sh: README.md:$lineno: the block failed" >&2
        exit 1
      fi
      ran=$((ran + 1))
      ;;
    rust) echo "readme.sh: README.md:$lineno: rust block: run by cargo test --doc" ;;
    *) echo "readme.sh: README.md:$lineno: unknown block language $kind" >&2; exit 1 ;;
  esac
done <"$scratch/blocks"
for f in triangle.ppm sphere.ppm spin_0003.png; do
  [ -s "$root/$f" ] || { echo "readme.sh: the quick starts did not write $f" >&2; exit 1; }
done
echo "readme.sh: $ran shell blocks of README.md ran"

#!/usr/bin/env bash
# Regenerates the reference images tests/refs/x11/<program>.png from the X11 test programs
# tests/x11/<program>.c with the system's Mesa (llvmpipe, GALLIUM_DRIVER=llvmpipe): each program
# is compiled with cc (-lglut -lGLU -lGL -lX11) and run under its own Xvfb, which is stopped by
# its PID afterwards, by the `x11-ref` tool (crates/imagetest/src/bin/x11-ref.rs, the same code
# the tests use). Check groups llvmpipe is known to fail are switched off for these runs; they
# are listed with the reasons in crates/imagetest/src/x11.rs (MESA_SKIPS). Never edit
# references by hand: change a program, rerun this, and commit the PNGs.
#
# Usage: scripts/gen-x11-refs.sh [PROGRAM...]   (default: every program but the tools)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

cargo build --quiet -p softgl-imagetest --bin x11-ref
tool=${CARGO_TARGET_DIR:-$root/target}/debug/x11-ref

if [ $# -eq 0 ]; then
    set -- $(ls tests/x11/*.c | xargs -n1 basename | sed 's/\.c$//' | grep -vx xgrab)
fi
mkdir -p tests/refs/x11
for program in "$@"; do
    [ -f "tests/x11/$program.c" ] || { echo "gen-x11-refs: no program tests/x11/$program.c" >&2; exit 1; }
    "$tool" "$program" "tests/refs/x11/$program.png"
    echo "tests/refs/x11/$program.png"
done

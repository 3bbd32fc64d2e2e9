#!/usr/bin/env bash
# Regenerates tests/conformance/<name>.mesa.txt, the output of each error-conformance program
# tests/conformance/<name>.c on the system's Mesa (OSMesa on llvmpipe). Never edit these files
# by hand: change a program, rerun this, and commit the outputs. Where Mesa contradicts the
# GL 1.5 spec, tests/conformance/exceptions.txt says what the spec expects.
#
# Usage: scripts/gen-conformance.sh [NAME...]   (default: every program)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export GALLIUM_DRIVER=llvmpipe
unset LD_LIBRARY_PATH

if [ $# -eq 0 ]; then
    set -- $(ls tests/conformance/*.c | xargs -n1 basename | sed 's/\.c$//')
fi
for name in "$@"; do
    src=tests/conformance/$name.c
    [ -f "$src" ] || { echo "gen-conformance: no program $src" >&2; exit 1; }
    cc -std=gnu11 -O1 -Wall -Werror -o "$work/$name" "$src" -lOSMesa -lGL -lm
    "$work/$name" > "$work/$name.txt"
    mv "$work/$name.txt" "tests/conformance/$name.mesa.txt"
    echo "tests/conformance/$name.mesa.txt: $(wc -l < "tests/conformance/$name.mesa.txt") checks"
done

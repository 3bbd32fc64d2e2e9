#!/usr/bin/env bash
# Regenerates the reference images tests/refs/<scene>.png from tests/scenes/<scene>.c with the
# system's Mesa (OSMesa on llvmpipe): each scene is compiled with cc against -lOSMesa -lGL, run
# with softgl's libraries kept out of the way, and its PAM output converted to PNG by the
# `imagetest` tool (crates/imagetest). Never edit references by hand: change a scene, rerun this,
# and commit the PNGs.
#
# Usage: scripts/gen-refs.sh [SCENE...]   (default: every scene)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cargo build --quiet -p softgl-imagetest --bin imagetest
tool=${CARGO_TARGET_DIR:-$root/target}/debug/imagetest

if [ $# -eq 0 ]; then
    set -- $(ls tests/scenes/*.c | xargs -n1 basename | sed 's/\.c$//')
fi

# Mesa's OSMesa runs on llvmpipe; say so explicitly and use its default thread count.
export GALLIUM_DRIVER=llvmpipe
unset LD_LIBRARY_PATH

first=1
for scene in "$@"; do
    src=tests/scenes/$scene.c
    [ -f "$src" ] || { echo "gen-refs: no scene $src" >&2; exit 1; }
    cc -std=gnu11 -O1 -Wall -Werror -o "$work/$scene" "$src" -lOSMesa -lGL -lm
    if [ $first = 1 ]; then
        SCENE_PRINT_RENDERER=1 "$work/$scene" "$work/$scene.pam"
        first=0
    else
        "$work/$scene" "$work/$scene.pam"
    fi
    "$tool" topng "$work/$scene.pam" "tests/refs/$scene.png"
    echo "tests/refs/$scene.png"
done

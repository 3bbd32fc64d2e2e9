#!/usr/bin/env bash
# The whole test suite: formatting, clippy with warnings as errors, softgl's drop-in libraries
# (scripts/build-lib.sh), then every crate's tests, which include the image tests (the C scenes
# of tests/scenes on softgl's libOSMesa, and the X11 programs of tests/x11 and glxgears on
# softgl's libGL under private Xvfb servers, against Mesa's references, crates/imagetest), then
# the scene image tests again at every SIMD level the CPU has, which must all give the same
# pixels (crates/imagetest/tests/simd_levels.rs), and last piglit's GL 1.x + GLX list against the
# committed baseline (scripts/piglit.sh), in process and through a render server (--remote).
# System packages (Mesa, its headers, freeglut, Xvfb, glxgears, piglit, a C compiler) come from
# .ci/run on Debian 12. Tests that need X fail when Xvfb or glxgears is missing; only
# SOFTGL_SKIP_X=1, set on purpose, makes them skip (crates/imagetest/src/xvfb.rs).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

step() { printf '\n== %s\n' "$*"; }

if [ "${SOFTGL_SKIP_X:-}" = 1 ]; then
    echo "note: SOFTGL_SKIP_X=1: the X tests skip where Xvfb or glxgears is missing"
fi

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings"
cargo clippy --workspace --all-targets -- -D warnings

step "module layers of crates/gl/src (no import cycle, crates/gl/tests/module_layers.rs)"
cargo test -p softgl-gl --test module_layers

step "scripts/build-lib.sh"
bash scripts/build-lib.sh

step "cargo test --workspace"
cargo test --workspace

step "image tests at every SIMD level (SOFTGL_SIMD=scalar, sse2, avx2, avx512 as the CPU has)"
cargo test -p softgl-imagetest --test simd_levels -- --ignored --nocapture

step "scripts/piglit.sh (against tests/piglit/expected.tsv)"
bash scripts/piglit.sh

step "scripts/piglit.sh --remote (every test on softgl serve, against tests/piglit/expected-remote.tsv)"
bash scripts/piglit.sh --remote

echo
echo "all tests passed"

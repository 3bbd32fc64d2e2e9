#!/usr/bin/env bash
# The whole test suite: formatting, clippy with warnings as errors, softgl's drop-in libraries
# (scripts/build-lib.sh), then every crate's tests, which include the image tests (the C scenes
# of tests/scenes on softgl's libOSMesa, and the X11 programs of tests/x11 and glxgears on
# softgl's libGL under private Xvfb servers, against Mesa's references, crates/imagetest), and
# last piglit's GL 1.x + GLX list against the committed baseline (scripts/piglit.sh).
# System packages (Mesa, its headers, freeglut, Xvfb, glxgears, piglit, a C compiler) come from
# .ci/run on Debian 12.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

step() { printf '\n== %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings"
cargo clippy --workspace --all-targets -- -D warnings

step "scripts/build-lib.sh"
bash scripts/build-lib.sh

step "cargo test --workspace"
cargo test --workspace

step "scripts/piglit.sh (against tests/piglit/expected.tsv)"
bash scripts/piglit.sh

echo
echo "all tests passed"

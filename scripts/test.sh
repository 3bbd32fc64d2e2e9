#!/usr/bin/env bash
# The whole test suite: formatting, clippy with warnings as errors, softgl's drop-in libraries
# (scripts/build-lib.sh), then every crate's tests, which include the image tests (the C scenes
# of tests/scenes on softgl's libOSMesa against Mesa's references, crates/imagetest).
# System packages (Mesa's OSMesa and headers, a C compiler) come from .ci/run on Debian 12.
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

echo
echo "all tests passed"

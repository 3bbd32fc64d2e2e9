#!/bin/sh
# Builds softgl's C ABI and lays out build/lib/ as drop-in replacements for Mesa's libraries:
#   libsoftgl.so (the real file, SONAME libGL.so.1) and the symlinks libGL.so.1, libGL.so,
#   libGLX.so.0, libOpenGL.so.0, libOpenGL.so, libOSMesa.so.8, libOSMesa.so.
# Usage: scripts/build-lib.sh [--debug]   (run from anywhere inside the repository)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
profile=release
flag=--release
if [ "${1:-}" = "--debug" ]; then
    profile=debug
    flag=
fi
cd "$root"
cargo build $flag -p softgl-capi
target_dir=${CARGO_TARGET_DIR:-$root/target}
lib="$root/build/lib"
mkdir -p "$lib"
# Copy to a temporary name and rename, so programs running from build/lib keep their copy.
cp "$target_dir/$profile/libsoftgl.so" "$lib/libsoftgl.so.tmp$$"
mv -f "$lib/libsoftgl.so.tmp$$" "$lib/libsoftgl.so"
for name in libGL.so.1 libGL.so libGLX.so.0 libOpenGL.so.0 libOpenGL.so libOSMesa.so.8 libOSMesa.so; do
    ln -sfn libsoftgl.so "$lib/$name"
done
echo "softgl: $(nm -D --defined-only "$lib/libsoftgl.so" | grep -c ' T ') functions in $lib"

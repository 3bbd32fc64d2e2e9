#!/usr/bin/env bash
# Render-server load (issue #16): 1, 8 and 64 clients at once on one `softgl serve` (a Unix
# socket; a fresh server per count), each drawing FRAMES frames of SIZE x SIZE (a clear and
# 256 triangles) and reading each back (crates/wire/examples/load.rs). Prints per count the
# frames per second of all clients together, and the server's peak and final resident
# memory (VmHWM, VmRSS after the clients left). Not a test: numbers depend on the machine.
#
# usage: bench/load.sh   env: FRAMES (default 200), SIZE (default 256), COUNTS (default "1 8 64")
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
frames=${FRAMES:-200}
size=${SIZE:-256}
cargo build --release -q -p softgl-cli
cargo build --release -q -p softgl-wire --example load
bin=${CARGO_TARGET_DIR:-$root/target}/release
printf '%-8s %10s %10s %12s %12s\n' clients frames fps peak_MB after_MB
for n in ${COUNTS:-1 8 64}; do
    dir=$(mktemp -d)
    "$bin/softgl" serve --listen "unix:$dir/s.sock" 2>/dev/null &
    spid=$!
    for _ in $(seq 100); do [ -S "$dir/s.sock" ] && break; sleep 0.05; done
    line=$("$bin/examples/load" "unix:$dir/s.sock" "$n" "$frames" "$size")
    sleep 1
    hwm=$(awk '/VmHWM/ {print $2}' "/proc/$spid/status")
    rss=$(awk '/VmRSS/ {print $2}' "/proc/$spid/status")
    kill $spid; wait $spid 2>/dev/null || true
    rm -rf "$dir"
    fps=$(sed -n 's/.* fps=\([0-9.]*\).*/\1/p' <<<"$line")
    total=$(sed -n 's/.* frames=\([0-9]*\).*/\1/p' <<<"$line")
    printf '%-8s %10s %10s %12.1f %12.1f\n' "$n" "$total" "$fps" "$(bc -l <<<"$hwm/1024")" "$(bc -l <<<"$rss/1024")"
done

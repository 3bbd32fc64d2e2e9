#!/usr/bin/env bash
# Remote rendering against in process (issue #15): bench/glbench.c on softgl's libOSMesa, run
# in process, then with SOFTGL_SERVER pointing at a `softgl serve` over a Unix socket and over
# TCP loopback (a private server this script starts and stops by its PID), REPS times each,
# alternating. Prints median frames per second and the remote / in-process ratio. Not a test:
# the numbers depend on the machine (2 cores here, shared by the client and the server).
#
# usage: bench/remote.sh [WORKLOAD...]   env: REPS (default 3), SECONDS_PER_RUN (default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
reps=${REPS:-3}
secs=${SECONDS_PER_RUN:-2}
workloads=("$@")
[ ${#workloads[@]} -gt 0 ] || workloads=(lit_immediate immediate gears lit_dlist)
lib=$root/build/lib
[ -e "$lib/libOSMesa.so.8" ] || bash scripts/build-lib.sh
cargo build --release -q -p softgl-cli
out=${CARGO_TARGET_DIR:-$root/target}/bench
mkdir -p "$out"
cc -O2 -Wall -o "$out/glbench" bench/glbench.c -Wl,--no-as-needed -lOSMesa -lGL -lm

dir=$(mktemp -d)
log=$dir/serve.log
"${CARGO_TARGET_DIR:-$root/target}/release/softgl" serve --listen "unix:$dir/s.sock" \
    --listen tcp:127.0.0.1:0 2>"$log" &
spid=$!
trap 'kill $spid 2>/dev/null; wait $spid 2>/dev/null; rm -rf "$dir"' EXIT
for _ in $(seq 100); do
    grep -q "listening on tcp:" "$log" && break
    sleep 0.05
done
tcp=$(sed -n 's/^softgl serve: listening on \(tcp:.*\)$/\1/p' "$log" | head -1)
[ -n "$tcp" ] || { echo "bench: softgl serve did not start" >&2; cat "$log" >&2; exit 1; }

fps() { # WORKLOAD SERVER(or "")
    env ${2:+SOFTGL_SERVER=$2} LD_LIBRARY_PATH="$lib" "$out/glbench" "$1" "$secs" 2>/dev/null |
        sed -n 's/.* fps=\([0-9.]*\).*/\1/p'
}
median() { sort -n | awk '{v[NR]=$1} END {print (NR%2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }

printf '%-16s %12s %12s %12s %8s %8s\n' workload "in process" unix tcp "unix/in" "tcp/in"
for w in "${workloads[@]}"; do
    a=() b=() c=()
    for _ in $(seq "$reps"); do
        a+=("$(fps "$w" "")")
        b+=("$(fps "$w" "unix:$dir/s.sock")")
        c+=("$(fps "$w" "$tcp")")
    done
    ma=$(printf '%s\n' "${a[@]}" | median)
    mb=$(printf '%s\n' "${b[@]}" | median)
    mc=$(printf '%s\n' "${c[@]}" | median)
    awk -v w="$w" -v a="$ma" -v b="$mb" -v c="$mc" \
        'BEGIN { printf "%-16s %12s %12s %12s %8.2f %8.2f\n", w, a, b, c, b / a, c / a }'
done

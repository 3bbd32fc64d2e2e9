#!/usr/bin/env bash
# Remote rendering against in process (issue #15): bench/glbench.c on softgl's libOSMesa and
# Mesa's glxgears on softgl's libGL (under a private Xvfb), run in process, then with
# SOFTGL_SERVER pointing at a `softgl serve` over a Unix socket and over TCP loopback (a private
# server this script starts and stops by its PID), REPS times each, alternating. Prints median
# frames per second, the remote / in-process ratios, and from the Unix runs' SOFTGL_REMOTE_STATS
# line the round trips and bytes (sent + received) per frame. Not a test: the numbers depend on
# the machine (2 cores here, shared by the client, the server and Xvfb).
#
# usage: bench/remote.sh [WORKLOAD...]   (glbench workloads, or glxgears)
#   env: REPS (default 3), SECONDS_PER_RUN (default 2; glxgears runs 6 s: it reports every 5)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
reps=${REPS:-3}
secs=${SECONDS_PER_RUN:-2}
workloads=("$@")
[ ${#workloads[@]} -gt 0 ] || workloads=(glxgears lit_immediate immediate gears lit_dlist)
lib=$root/build/lib
[ -e "$lib/libOSMesa.so.8" ] || bash scripts/build-lib.sh
cargo build --release -q -p softgl-cli
out=${CARGO_TARGET_DIR:-$root/target}/bench
mkdir -p "$out"
cc -O2 -Wall -o "$out/glbench" bench/glbench.c -Wl,--no-as-needed -lOSMesa -lGL -lm
cc -O2 -Wall -o "$out/xgrab" tests/x11/xgrab.c -lX11

dir=$(mktemp -d)
log=$dir/serve.log
# Plain loopback TCP (--insecure) with a token, as a local client would use it (TLS: see
# docs/SECURITY.md); the clients send it as SOFTGL_TOKEN.
head -c 24 /dev/urandom | od -An -tx1 | tr -d ' \n' >"$dir/token"
export SOFTGL_TOKEN
SOFTGL_TOKEN=$(cat "$dir/token")
"${CARGO_TARGET_DIR:-$root/target}/release/softgl" serve --listen "unix:$dir/s.sock" \
    --listen tcp:127.0.0.1:0 --insecure --token-file "$dir/token" 2>"$log" &
spid=$!
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$dir/display" 2>/dev/null &
xpid=$!
trap 'kill $spid $xpid 2>/dev/null; wait $spid $xpid 2>/dev/null; rm -rf "$dir"' EXIT
for _ in $(seq 100); do
    [ -s "$dir/display" ] && break
    sleep 0.05
done
display=:$(cat "$dir/display")
for _ in $(seq 100); do
    grep -q "listening on tcp:" "$log" && break
    sleep 0.05
done
tcp=$(sed -n 's/^softgl serve: listening on \(tcp:.*\)$/\1/p' "$log" | head -1)
[ -n "$tcp" ] || { echo "bench: softgl serve did not start" >&2; cat "$log" >&2; exit 1; }

# One run: prints "FPS ROUND_TRIPS_PER_FRAME BYTES_PER_FRAME" (the last two "-" in process).
stats() { # STDERR-FILE
    sed -n 's/^softgl remote: .*(\([0-9.]*\)\/frame), .*(\([0-9]*\)\/frame), .*(\([0-9]*\)\/frame)$/\1 \2 \3/p' "$1" |
        awk 'NF == 3 { printf "%s %d\n", $1, $2 + $3; found = 1 } END { if (!found) print "- -" }'
}
fps() { # WORKLOAD SERVER(or "")
    local err=$dir/err
    if [ "$1" = glxgears ]; then
        env ${2:+SOFTGL_SERVER=$2 SOFTGL_REMOTE_STATS=1} DISPLAY="$display" vblank_mode=0 \
            LD_LIBRARY_PATH="$lib" glxgears >"$dir/gg.out" 2>"$err" &
        local gp=$!
        sleep 5.5
        DISPLAY="$display" "$out/xgrab" glxgears "$dir/gg.pam" >/dev/null 2>&1 || kill $gp
        wait $gp || true
        printf '%s %s\n' "$(sed -n 's/.*= \([0-9.]*\) FPS.*/\1/p' "$dir/gg.out" | head -1)" "$(stats "$err")"
    else
        local f
        f=$(env ${2:+SOFTGL_SERVER=$2 SOFTGL_REMOTE_STATS=1} LD_LIBRARY_PATH="$lib" \
            "$out/glbench" "$1" "$secs" 2>"$err" | sed -n 's/.* fps=\([0-9.]*\).*/\1/p')
        printf '%s %s\n' "$f" "$(stats "$err")"
    fi
}
median() { sort -n | awk '{v[NR]=$1} END {print (NR%2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }

printf '%-14s %11s %11s %11s %8s %8s %9s %12s\n' workload "in process" unix tcp "unix/in" "tcp/in" \
    "rt/frame" "bytes/frame"
for w in "${workloads[@]}"; do
    a=() b=() c=() rt=() by=()
    for _ in $(seq "$reps"); do
        a+=("$(fps "$w" "" | cut -d' ' -f1)")
        read -r f r n < <(fps "$w" "unix:$dir/s.sock")
        b+=("$f") rt+=("$r") by+=("$n")
        c+=("$(fps "$w" "$tcp" | cut -d' ' -f1)")
    done
    ma=$(printf '%s\n' "${a[@]}" | median)
    mb=$(printf '%s\n' "${b[@]}" | median)
    mc=$(printf '%s\n' "${c[@]}" | median)
    mr=$(printf '%s\n' "${rt[@]}" | median)
    mn=$(printf '%s\n' "${by[@]}" | median)
    awk -v w="$w" -v a="$ma" -v b="$mb" -v c="$mc" -v r="$mr" -v n="$mn" \
        'BEGIN { printf "%-14s %11s %11s %11s %8.2f %8.2f %9.2f %12d\n", w, a, b, c, b / a, c / a, r, n }'
done

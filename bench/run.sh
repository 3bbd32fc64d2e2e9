#!/usr/bin/env bash
# Benchmarks softgl against Mesa's llvmpipe in the same run: bench/glbench.c is built once
# (linked against libOSMesa.so.8 / libGL.so.1) and each workload runs REPS times on each
# implementation, alternating, with LD_LIBRARY_PATH=<repo>/build/lib for softgl and the system
# libraries for llvmpipe (GALLIUM_DRIVER=llvmpipe, default thread count on both). The table
# shows median frames per second and the ratio softgl / llvmpipe (> 1: softgl is faster); when
# softgl's last frame did not cover the same pixels as llvmpipe's (within 1%), the ratio column
# says "wrong" instead, since a frame that draws something else is not comparable.
# With hyperfine installed and BENCH_HYPERFINE=1, hyperfine also times whole runs.
#
# The workload `glxgears` is Mesa's glxgears at 1024x768 (vblank_mode=0) on a private Xvfb that
# this script starts and stops by its PID, measured the way ../shared/oracle/gears-fps.sh does:
# each run lasts GEARS_SECONDS (default 6) and gives glxgears' "frames in 5.0 seconds" rate; its
# GL_RENDERER (glxgears -info) must be softgl's resp. llvmpipe. Its frames are not compared (the
# animation follows the clock), so its ratio never says "wrong".
#
# usage: bench/run.sh [WORKLOAD...]   env: REPS (default 5), SECONDS_PER_RUN (default 1),
#                                     GEARS_SECONDS (default 6)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
reps=${REPS:-5}
secs=${SECONDS_PER_RUN:-1}
workloads=("$@")
[ ${#workloads[@]} -gt 0 ] || workloads=(immediate drawarrays drawelements fill_flat_z fill_smooth_z tri10 lit_immediate lit_drawelements lit_dlist textured gears glxgears blend fog alphatest stencil lines points drawpixels readpixels texmip texnearest texupload)
gears_secs=${GEARS_SECONDS:-6}

lib=$root/build/lib
if [ ! -e "$lib/libOSMesa.so.8" ]; then
    echo "bench: $lib/libOSMesa.so.8 missing, building it" >&2
    bash scripts/build-lib.sh || echo "bench: could not build softgl's libraries: softgl runs will fail" >&2
fi
out=${CARGO_TARGET_DIR:-$root/target}/bench
mkdir -p "$out"
cc -O2 -Wall -o "$out/glbench" bench/glbench.c -Wl,--no-as-needed -lOSMesa -lGL -lm
export GALLIUM_DRIVER=llvmpipe
unset LP_NUM_THREADS

# fps WORKLOAD softgl|mesa: one run's frames per second, or "fail" (also when the run was not
# on the implementation asked for: GL_RENDERER is llvmpipe exactly when it ran on Mesa).
fps() {
    local line
    if [ "$2" = softgl ]; then
        line=$(LD_LIBRARY_PATH=$lib "$out/glbench" "$1" "$secs" 2>/dev/null) || { echo fail; return; }
        case "$line" in *renderer=*llvmpipe*) echo fail; return ;; esac
    else
        line=$(env -u LD_LIBRARY_PATH "$out/glbench" "$1" "$secs" 2>/dev/null) || { echo fail; return; }
        case "$line" in *renderer=*llvmpipe*) ;; *) echo fail; return ;; esac
    fi
    sed -n 's/.* fps=\([0-9.]*\).* covered=\([0-9]*\).*/\1 \2/p' <<<"$line"
}

# A private X server for glxgears, stopped by its PID when the script exits.
xpid=""
xdisplay=""
xfd=$(mktemp)
trap '[ -n "$xpid" ] && kill "$xpid" 2>/dev/null; rm -f "$xfd"' EXIT
start_x() {
    command -v Xvfb >/dev/null && command -v glxgears >/dev/null || return 1
    Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$xfd" >/dev/null 2>&1 &
    xpid=$!
    for _ in $(seq 100); do [ -s "$xfd" ] && break; sleep 0.1; done
    [ -s "$xfd" ] && xdisplay=:$(head -n1 "$xfd")
}

# gears softgl|mesa: one glxgears run's frames per second (and a dummy coverage), or "fail".
gears() {
    local out fps
    [ -n "$xdisplay" ] || { echo fail; return; }
    if [ "$1" = softgl ]; then
        out=$(env DISPLAY="$xdisplay" vblank_mode=0 LD_LIBRARY_PATH="$lib" \
            timeout -s INT -k 5 "$gears_secs" glxgears -info -geometry 1024x768 2>&1) || true
        case "$out" in *GL_RENDERER*llvmpipe*) echo fail; return ;; esac
    else
        out=$(env -u LD_LIBRARY_PATH DISPLAY="$xdisplay" vblank_mode=0 \
            timeout -s INT -k 5 "$gears_secs" glxgears -info -geometry 1024x768 2>&1) || true
        case "$out" in *GL_RENDERER*llvmpipe*) ;; *) echo fail; return ;; esac
    fi
    fps=$(grep -oE '= *[0-9.]+ FPS' <<<"$out" | grep -oE '[0-9.]+' | tail -n1)
    if [ -n "$fps" ]; then echo "$fps 0"; else echo fail; fi
}

median() { tr ' ' '\n' | { grep -v '^$' || true; } | sort -g | awk '{a[NR]=$1} END {if (NR==0) print "fail"; else if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

[[ " ${workloads[*]} " == *" glxgears "* ]] && { start_x || echo "bench: no Xvfb or glxgears: glxgears fails" >&2; }

printf '%-16s %14s %14s %8s\n' workload "softgl fps" "llvmpipe fps" ratio
for w in "${workloads[@]}"; do
    s=() m=() sc=0 mc=0
    run=fps
    [ "$w" = glxgears ] && run=gears
    for ((i = 0; i < reps; i++)); do
        if [ $run = gears ]; then r=$(gears softgl); else r=$(fps "$w" softgl); fi
        [ "$r" = fail ] || { s+=("${r% *}"); sc=${r#* }; }
        if [ $run = gears ]; then r=$(gears mesa); else r=$(fps "$w" mesa); fi
        [ "$r" = fail ] || { m+=("${r% *}"); mc=${r#* }; }
    done
    sm=$(echo "${s[*]:-}" | median)
    mm=$(echo "${m[*]:-}" | median)
    if [ "$sm" = fail ] || [ "$mm" = fail ]; then
        ratio=-
    elif awk -v a="$sc" -v b="$mc" 'BEGIN {d = a - b; exit !(d * d > (0.01 * b) * (0.01 * b))}'; then
        # The frames did not cover the same pixels (within 1%): the speed is not comparable.
        ratio="wrong ($sc vs $mc px)"
    else
        ratio=$(awk -v a="$sm" -v b="$mm" 'BEGIN {printf "%.2f", a / b}')
    fi
    printf '%-16s %14s %14s %8s\n' "$w" "$sm" "$mm" "$ratio"
done

if [ "${BENCH_HYPERFINE:-0}" = 1 ] && command -v hyperfine >/dev/null; then
    for w in "${workloads[@]}"; do
        [ "$w" = glxgears ] && continue
        hyperfine --runs "$reps" -N \
            -n "softgl $w" "env LD_LIBRARY_PATH=$lib $out/glbench $w $secs" \
            -n "llvmpipe $w" "env -u LD_LIBRARY_PATH $out/glbench $w $secs"
    done
fi

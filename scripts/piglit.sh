#!/usr/bin/env bash
# Runs piglit's curated GL 1.0-1.5 + GLX list (282 tests, ../shared/oracle/piglit-gl1.sh, each
# on private Xvfb servers the runner starts and stops by PID) on softgl's build/lib, and
# compares the results with the committed baseline tests/piglit/expected.tsv. It fails (exit 1)
# when a test that passes in the baseline does not pass now, or a test crashes or times out
# that did not in the baseline (a regressed test is run once more, alone, before it counts, since
# a loaded machine can push a slow test past its timeout); improvements are listed (rerun with
# --update to keep them).
# It prints softgl's pass count next to llvmpipe's (264 on the same list, the oracle's
# baseline/llvmpipe.tsv).
#
# With --remote every test renders on a `softgl serve` (a private one on a Unix socket, started
# and stopped by its PID) through SOFTGL_SERVER, judged against tests/piglit/expected-remote.tsv.
#
# Usage: scripts/piglit.sh [--remote] [--update] [-t REGEX]
#   --remote   run every test remotely (issue #15), against its own baseline
#   --update   rewrite the baseline from this run (after checking it ran all tests)
#   -t REGEX   only tests whose name matches (no baseline check for the others; not with --update)
# Environment: ORACLE (default <repo>/../shared/oracle), TEST_TIMEOUT (seconds per test,
#   default 10: llvmpipe's slowest test on the list takes 6 s, and with 2 shards even a run
#   where every test hangs ends within 282 * 10 / 2 s = 24 min), JOBS (shards, default nproc),
#   PIGLIT_OUT (where the run's TSV goes, default target/piglit/softgl.tsv).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
oracle=${ORACLE:-$root/../shared/oracle}
expected=tests/piglit/expected.tsv
update=0
remote=0
filter=()
while [ $# -gt 0 ]; do
    case $1 in
        --update) update=1 ;;
        --remote) remote=1 ;;
        -t) filter=(-t "$2"); shift ;;
        *) sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
    esac
    shift
done
[ $update = 1 ] && [ ${#filter[@]} -gt 0 ] && { echo "piglit: --update runs every test; no -t" >&2; exit 2; }
[ -x "$oracle/piglit-gl1.sh" ] || { echo "piglit: no runner $oracle/piglit-gl1.sh (set ORACLE)" >&2; exit 2; }
[ -e build/lib/libGL.so.1 ] || bash scripts/build-lib.sh

name=softgl
if [ $remote = 1 ]; then
    expected=tests/piglit/expected-remote.tsv
    name=remote
    cargo build --release -q -p softgl-cli
    sdir=$(mktemp -d)
    "${CARGO_TARGET_DIR:-$root/target}/release/softgl" serve --listen "unix:$sdir/s.sock" \
        2>"$sdir/serve.log" &
    spid=$!
    trap 'kill $spid 2>/dev/null; wait $spid 2>/dev/null; rm -rf "$sdir"' EXIT
    for _ in $(seq 100); do
        grep -q "listening on" "$sdir/serve.log" && break
        sleep 0.05
    done
    export SOFTGL_SERVER=unix:$sdir/s.sock
fi
out=${PIGLIT_OUT:-${CARGO_TARGET_DIR:-$root/target}/piglit/$name.tsv}
mkdir -p "$(dirname "$out")"
rm -f "$out"
TEST_TIMEOUT=${TEST_TIMEOUT:-10} "$oracle/piglit-gl1.sh" "${filter[@]}" -o "$out" build/lib |
    grep -v '^pass ' || true
[ -s "$out" ] || { echo "piglit: the runner wrote no results" >&2; exit 2; }

# The baseline keeps what is stable from run to run: name, result, subtests passed/total.
current=$(mktemp)
awk -F'\t' 'NR > 1 { print $1 "\t" $2 "\t" $5 "\t" $6 }' "$out" > "$current"
total=$(grep -vc '^#' "$oracle/piglit-gl1.list" | tr -d ' ')
ran=$(wc -l < "$current")
passed=$(awk -F'\t' '$2 == "pass"' "$current" | wc -l)
llvmpipe=$(awk -F'\t' 'NR > 1 && $2 == "pass"' "$oracle/baseline/llvmpipe.tsv" | wc -l)
echo "piglit: softgl${SOFTGL_SERVER:+ (remote: SOFTGL_SERVER=$SOFTGL_SERVER)} passes $passed of $ran tests run (llvmpipe passes $llvmpipe of $total)"

if [ $update = 1 ]; then
    [ "$ran" = "$total" ] || { echo "piglit: only $ran of $total tests ran; baseline not updated" >&2; exit 1; }
    { printf 'name\tresult\tsubtests_passed\tsubtests_total\n'; cat "$current"; } > "$expected"
    echo "piglit: wrote $expected"
    exit 0
fi
[ -r "$expected" ] || { echo "piglit: no baseline $expected (run scripts/piglit.sh --update)" >&2; exit 1; }
echo "piglit: judged against $expected"

# judge: baseline vs $current, per test; prints regressions, improvements and a summary, and
# exits 1 when there is a regression.
judge() {
    awk -F'\t' -v total_filter="${#filter[@]}" '
    function broken(r) { return r == "crash" || r == "timeout" }
    FNR == NR { if (FNR > 1) base[$1] = $2; next }
    {
        now[$1] = $2
        if (!($1 in base)) { printf "new      %-8s %s (not in the baseline)\n", $2, $1; next }
        b = base[$1]
        if (b == "pass" && $2 != "pass") { printf "REGRESSED %s -> %s: %s\n", b, $2, $1; bad++ }
        else if (broken($2) && !broken(b)) { printf "REGRESSED %s -> %s: %s\n", b, $2, $1; bad++ }
        else if (b != "pass" && $2 == "pass") { printf "improved %s -> pass: %s\n", b, $1; better++ }
    }
    END {
        if (total_filter == 0)
            for (t in base) if (!(t in now)) { printf "MISSING  %s (in the baseline, not run)\n", t; bad++ }
        printf "piglit: %d regression(s), %d improvement(s) against the baseline\n", bad, better
        if (better > 0) print "piglit: rerun with --update to make the improvements the baseline"
        exit bad > 0
    }' "$expected" "$current"
}

verdict=$(mktemp)
trap 'rm -f "$current" "$verdict"; [ -z "${spid:-}" ] || { kill $spid; wait $spid; rm -rf "$sdir"; } 2>/dev/null' EXIT
if judge > "$verdict"; then cat "$verdict"; exit 0; fi
# A loaded machine can push a slow test over its timeout: run the regressed tests once more,
# alone and with a longer timeout (RERUN_TIMEOUT, default 60 s: texture-heavy tests such as
# lodbias take 6-7 s on a quiet 2-core machine and over 10 s under load), and judge again with
# their new results; what still regresses fails the run. More than 10 regressions are real
# and are not rerun.
regressed=$(sed -n 's/^REGRESSED [a-z]* -> [a-z]*: //p' "$verdict")
if [ -z "$regressed" ] || [ "$(wc -l <<<"$regressed")" -gt 10 ]; then cat "$verdict"; exit 1; fi
grep '^REGRESSED' "$verdict"
echo "piglit: running the $(wc -l <<<"$regressed") regressed test(s) again, one at a time"
regex=$(sed 's/[][\\.^$*+?(){}|]/\\&/g; s/.*/^&'$'\t''/' <<<"$regressed" | paste -sd'|')
again=$out.again
JOBS=1 TEST_TIMEOUT=${RERUN_TIMEOUT:-60} "$oracle/piglit-gl1.sh" -t "$regex" -o "$again" build/lib |
    grep -v '^pass ' || true
awk -F'\t' 'FNR == NR { if (FNR > 1) redo[$1] = $1 "\t" $2 "\t" $5 "\t" $6; next }
             { print ($1 in redo) ? redo[$1] : $0 }' "$again" "$current" > "$verdict"
cp "$verdict" "$current"
judge

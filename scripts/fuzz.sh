#!/usr/bin/env bash
# Fuzzes the wire protocol with cargo fuzz (issue #16, docs/SECURITY.md): the `decode` target
# (every decoder on arbitrary bytes) and the `session` target (a whole server session on
# arbitrary bytes), RUNS executions each (default 10^7), seeded with a valid session. Needs
# the nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`). Not part of
# scripts/test.sh (it takes tens of minutes); its short counterpart there is
# crates/wire/tests/session_bytes.rs. Prints libFuzzer's final statistics; exits non-zero on
# a crash, a timeout or running out of memory (the input is then under fuzz/artifacts/).
#
# usage: scripts/fuzz.sh [decode|session ...]   env: RUNS (default 10000000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${RUNS:-10000000}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(decode session)
mkdir -p "$root/fuzz/corpus/session" "$root/fuzz/corpus/decode"
# A valid session as the first seed (the test writes it when asked).
SOFTGL_WRITE_SEED="$root/fuzz/corpus/session/valid" \
    cargo test -q --release -p softgl-wire --test session_bytes a_valid_session_renders >/dev/null
cd "$root/fuzz"
for t in "${targets[@]}"; do
    echo "fuzz: $t, $runs runs"
    cargo +nightly fuzz run -O "$t" "corpus/$t" -- -runs="$runs" -max_len=4096 \
        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 2>&1 |
        grep -E '^(stat::|Done|==|SUMMARY|artifact)' || true
    [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "fuzz: $t failed" >&2; exit 1; }
done

#!/usr/bin/env bash
# Regenerates the hash-valued expectations of the tests. There is one table of them:
# `WANT` in crates/gl/src/raster/line_point_tests.rs, the FNV-1a hashes of line and point
# frames (cases 0..8, seeds 1 and 2, scalar level, one thread) as the fragment-list
# implementation drew them: fragments made on the calling thread and run through
# `fragment::process`, before the binned line and point records replaced it (the commit after
# 2c7b326). The hashes must come from that implementation, not from the one under test, so this
# checks out 2c7b326 (the test's first commit, on top of e14a843's renderer) in a temporary
# git worktree, appends a test there that prints each frame's hash with that tree's own
# `frame` and `hash`, runs it, and prints the table.
#
# Usage: scripts/gen-hashes.sh [--at REV] [--write]
#   --at REV  take the hashes from REV's implementation instead (e.g. --at HEAD: only when the
#             frames are meant to change, i.e. the test's inputs or the expected pixels; say why
#             in the commit)
#   --write   replace the WANT table of the current line_point_tests.rs with the result
# Without --write it exits 1 when the table differs from the file's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

rev=2c7b326
write=0
while [ $# -gt 0 ]; do
    case "$1" in
        --at) rev=$2; shift 2 ;;
        --write) write=1; shift ;;
        *) echo "usage: scripts/gen-hashes.sh [--at REV] [--write]" >&2; exit 2 ;;
    esac
done

file=crates/gl/src/raster/line_point_tests.rs
# A target directory of its own, and the worktree at a fixed place beside it, both kept under
# target/ between runs so that a second run rebuilds nothing (the build depends on the path).
target=${GEN_HASHES_TARGET_DIR:-$root/target/gen-hashes}
work=$target/work
cleanup() {
    git worktree remove --force "$work/src" 2>/dev/null || true
}
trap cleanup EXIT
cleanup
mkdir -p "$work"
git worktree add --quiet --detach "$work/src" "$rev"

cat >> "$work/src/$file" <<'EOF'

#[test]
fn gen_hashes_print() {
    for case in 0..8 {
        for (s, seed) in [1, 2].into_iter().enumerate() {
            let fr = frame(case, seed, simd::Level::Scalar, 1, None);
            println!("HASH {case} {s} {:#018x}", hash(&fr));
        }
    }
}
EOF

CARGO_TARGET_DIR="$target" cargo test --quiet --manifest-path "$work/src/Cargo.toml" \
    -p softgl-gl --lib gen_hashes_print -- --nocapture --test-threads 1 \
    >"$work/out" 2>"$work/err" || { cat "$work/err" "$work/out" >&2; exit 1; }

table=$(awk '$1 == "HASH" { h[$2, $3] = $4; n = $2 > n ? $2 : n }
    END { for (c = 0; c <= n; c++) printf "    [%s, %s],\n", h[c, 0], h[c, 1] }' "$work/out")
if [ "$(printf '%s\n' "$table" | grep -c '0x')" != 8 ]; then
    echo "gen-hashes: expected 8 rows of hashes, got:" >&2
    cat "$work/out" >&2
    exit 1
fi

current=$(awk '/^const WANT: /{on=1; next} on && /^\];/{exit} on' "$file")
echo "WANT of $file from the implementation at $rev:"
printf '%s\n' "$table"
if [ "$table" = "$current" ]; then
    echo "gen-hashes: $file already has this table"
    exit 0
fi
if [ "$write" = 1 ]; then
    table="$table" awk '/^const WANT: /{print; print ENVIRON["table"]; skip=1; next}
        skip && /^\];/{skip=0} !skip' "$file" >"$work/new"
    cp "$work/new" "$file"
    echo "gen-hashes: wrote the table into $file"
else
    echo "gen-hashes: $file has another table (--write replaces it)" >&2
    exit 1
fi

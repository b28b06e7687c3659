#!/bin/sh
# Valgrind memcheck of the paper run, with its footprint: 0 errors and 0 bytes
# definitely lost. It runs wheelsim's objects linked with the shared C
# library (wheelsim_memcheck): memcheck cannot replace a static binary's
# allocator. Skipped for a sanitizer build (make test SANITIZE=1), whose
# AddressSanitizer already checks memory and cannot run under valgrind.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
WS=$BUILD/tests/sim/wheelsim_memcheck
[ -x "$WS" ] || fail "$WS not built"

if nm "$WS" 2>/dev/null | grep -q __asan_init; then
    echo "$me: skipped: $WS is built with AddressSanitizer"
    exit 0
fi
command -v valgrind >/dev/null 2>&1 || fail "valgrind not installed (scripts/deps installs it)"

set +e
valgrind --tool=memcheck --leak-check=full --errors-for-leak-kinds=definite \
    --error-exitcode=99 "$WS" --out "$tmp/paper.csv" --footprint "$tmp/fp.csv" >"$tmp/vg" 2>&1
status=$?
set -e
[ "$status" -eq 0 ] || { tail -n 30 "$tmp/vg" >&2; fail "valgrind exit status $status"; }
grep -q "ERROR SUMMARY: 0 errors" "$tmp/vg" || { cat "$tmp/vg" >&2; fail "memcheck reports errors"; }
grep -q "definitely lost: 0 bytes" "$tmp/vg" || grep -q "All heap blocks were freed" "$tmp/vg" ||
    { cat "$tmp/vg" >&2; fail "memory definitely lost"; }
[ "$(rows "$tmp/paper.csv")" -eq 401 ] || fail "the run under valgrind wrote $(rows "$tmp/paper.csv") rows"
ok "$(grep 'ERROR SUMMARY' "$tmp/vg" | sed 's/^==[0-9]*== //'); $(grep -E 'definitely lost|All heap blocks' "$tmp/vg" | sed 's/^==[0-9]*== *//')"

# The failing path frees everything too.
set +e
valgrind --tool=memcheck --leak-check=full --errors-for-leak-kinds=definite \
    --error-exitcode=99 "$WS" --max-steps 50 --out "$tmp/short.csv" --footprint "$tmp/fp.csv" >"$tmp/vg" 2>&1
status=$?
set -e
[ "$status" -eq 1 ] || { tail -n 30 "$tmp/vg" >&2; fail "valgrind on a failing run: exit status $status"; }
grep -q "ERROR SUMMARY: 0 errors" "$tmp/vg" || { cat "$tmp/vg" >&2; fail "memcheck reports errors on a failing run"; }
ok "failing run (--max-steps 50) is clean too"

#!/bin/sh
# Smoke run of the benchmarks: scripts/bench/run --smoke (one
# repetition, 3- and 4-wheel robots) must finish, print a table with every
# row and a number in every measured cell, and write the same table, with
# the machine and date, to its results file. It times nothing worth quoting.
# The run itself fails, and so this test, when the SymPy derivation misses a
# closed form at the trailing castor or disagrees with the generated H, h, E or rhs.
set -eu
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# scripts/bench/run works in $BUILD/bench: here a build folder of its own,
# holding links to the binaries it runs (tests/bench.mk's BENCH_BINS), so
# that nothing is written into the suite's build folder.
top=$(pwd)
for b in wheelgen tests/sim/wheelsim_all peer/simbody_hilare bench/sim_bench bench/batch_bench libwheeldyn.so; do
    mkdir -p "$tmp/build/$(dirname "$b")"
    ln -s "$top/${BUILD:-build}/$b" "$tmp/build/$b"
done
BUILD=$tmp/build
export BUILD

if ! scripts/bench/run --smoke --no-build --out "$tmp/results.md" >"$tmp/table" 2>"$tmp/log"; then
    cat "$tmp/log"
    echo "bench_smoke: scripts/bench/run --smoke failed"
    exit 1
fi
fail=0
# Rows per benchmark: 1 derivation (processes, like for like with --only as
# a process and in-process, in-process, trigsimp),
# 2 rhs (ops and ns against two SymPy variants), 3 simulation (two runs,
# processes, integration and its first run), 4 scaling (time, rhs alone,
# rhs ops, constraint_forces ops, ns),
# 5 output (CSV and npy), 6 sweeps (--table vs Simbody, parallel 2 vs 1),
# 7 Python (the batch rhs).
for want in "1 5" "2 4" "3 6" "4 5" "5 2" "6 2" "7 1"; do
    set -- $want
    got=$(grep -c "^| $1 |" "$tmp/table" || true)
    if [ "$got" -ne "$2" ]; then
        echo "bench_smoke: benchmark $1 has $got rows, expected $2"
        fail=1
    fi
done
# Every row has a measured value in Ours and a ratio or exponent; a row
# reporting no tolerance reaching the target has neither and fails here. With
# one repetition on tiny robots a growth exponent may come out negative (the
# 4-wheel run timed faster than the 3-wheel one): that is still a measurement.
bad=$(awk -F'|' '/^\| [1-7] \|/ && ($4 !~ /[0-9]/ || $6 !~ /^ *(n\^-?)?[0-9.]+(×)? *$/)' "$tmp/table")
if [ -n "$bad" ]; then
    echo "bench_smoke: rows without a measurement:"
    echo "$bad"
    fail=1
fi
grep -q "nproc [0-9]" "$tmp/table" || { echo "bench_smoke: the machine line lacks nproc"; fail=1; }
# The results file holds the table printed.
if ! grep -F -x -f "$tmp/table" "$tmp/results.md" >/dev/null || \
   [ "$(grep -c '^| [1-7] |' "$tmp/results.md")" -ne 25 ]; then
    echo "bench_smoke: $tmp/results.md does not hold the printed table"
    fail=1
fi
[ "$fail" -eq 0 ] && echo "bench_smoke: table complete (25 rows)"
exit "$fail"

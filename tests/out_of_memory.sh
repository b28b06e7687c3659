#!/bin/sh
# An allocation failure is reported in one line naming the model file, exit
# status 1, nothing written: never "std::bad_alloc" alone, never CLN's or GMP's
# abort. The model is within every limit of the generator (model_bounds.h)
# and needs far more memory than it may take here: the scaling benchmark's
# 48-wheel robot, about 370 MB, under an address-space limit of 24 MB, set by
# the shell's ulimit -v and by prlimit. A smaller model must run under the
# same limit: the failure is the model's need, not the program's start.
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
gen=$BUILD/wheelgen
# The sanitizers reserve terabytes of address space at start: no limit on it
# leaves them room to run.
if [ -n "${WS_SANITIZED:-}" ]; then echo "skipped under the sanitizers"; exit 0; fi

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
failed=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; failed=$((failed + 1)); }

limit_kb=24576
python3 scripts/bench/synth_model.py 48 "$tmp/syn48.toml" || exit 1
mkdir "$tmp/out" "$tmp/small"
echo "old" >"$tmp/out/syn48.h"
small=$(ls models/*.toml | head -n 1)

(ulimit -v $limit_kb && "$gen" --only rhs -o "$tmp/small" "$small" >/dev/null 2>"$tmp/small.err")
[ $? -eq 0 ] && ok "$small derives under ulimit -v $limit_kb" || bad "$small fails under ulimit -v $limit_kb: $(cat "$tmp/small.err")"

# check HOW: the run under the limit, refused in one line with the file.
check() {
    rc=$1
    msg=$(cat "$tmp/err")
    problem=""
    [ "$rc" -eq 1 ] || problem="exit status $rc, want 1"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || problem="$problem; $(wc -l <"$tmp/err") lines on stderr"
    case "$msg" in "wheelgen: $tmp/syn48.toml: out of memory"*) ;; *) problem="$problem; not 'wheelgen: FILE: out of memory'" ;; esac
    [ "$(ls -A "$tmp/out")" = "syn48.h" ] && [ "$(cat "$tmp/out/syn48.h")" = "old" ] || problem="$problem; the output folder changed"
    [ -z "$problem" ] && ok "under $2: $msg" || { bad "under $2: $problem"; echo "  stderr: $msg"; }
}
(ulimit -v $limit_kb && exec "$gen" -o "$tmp/out" "$tmp/syn48.toml" >/dev/null 2>"$tmp/err")
check $? "ulimit -v $limit_kb"
prlimit --as=$((limit_kb * 1024)) "$gen" -o "$tmp/out" "$tmp/syn48.toml" >/dev/null 2>"$tmp/err"
check $? "prlimit --as=$((limit_kb * 1024))"
[ "$failed" -eq 0 ]

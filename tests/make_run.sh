#!/bin/sh
# `make run MODEL=NAME` writes into OUT/NAME/ and nowhere else in OUT: the
# default model's run and another model's, one after the other, each leave a
# folder of their own holding their CSVs and figures, the first untouched by
# the second, and a file an earlier run left in a model's folder is gone after
# its next run; a MODEL without a model file is refused in one line and
# removes nothing.
set -u
BUILD=${BUILD:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
check() { if [ "$1" -eq 0 ]; then echo "ok: $2"; else echo "FAIL: $2"; failed=$((failed + 1)); fi; }
san=
case "$BUILD" in */sanitize) san="SANITIZE=1" ;; esac
out="$tmp/out"
ws="$BUILD/wheelsim"
# run [MODEL=NAME]: make run into $out, its output in $tmp/run.log.
run() { make -s --no-print-directory BUILD="$BUILD" $san OUT="$out" run "$@" >"$tmp/run.log" 2>&1; }

# The default model is make's; the other, the first of the rest by the size
# of its generated .c that wheelsim plans for with its defaults.
default=$(sed -n 's/^MODEL ?= //p' Makefile)
[ -f "models/$default.toml" ] || { echo "FAIL: test set-up: the default MODEL '$default' has no model file"; exit 1; }
other=
for c in $(ls -S $(ls generated/*.c | grep -v -e '_model\.c$' -e '_baked\.c$') | tac); do
    m=$(basename "$c" .c)
    [ "$m" = "$default" ] && continue
    if "$ws" --model "$m" --out "$tmp/probe.csv" >/dev/null 2>&1; then other=$m; break; fi
done
[ -n "$other" ] || { echo "FAIL: test set-up: no second model that wheelsim plans for"; exit 1; }

run
check $? "make run (MODEL=$default) succeeds"
[ "$(ls "$out")" = "$default" ]
check $? "it writes out/$default/ and nothing else in out/ (got: $(ls "$out" | tr '\n' ' '))"
[ -s "$out/$default/$default.csv" ] && [ -s "$out/$default/$default.footprint.csv" ] &&
    [ -s "$out/$default/path.png" ] && [ -s "$out/$default/motion.gif" ]
check $? "out/$default/ holds the run's CSV, footprint, path.png and motion.gif"
cp -r "$out/$default" "$tmp/first"

# A file an earlier run of $other left, and one beside $default's run.
mkdir "$out/$other"
echo "left by an earlier run" >"$out/$other/stale.png"
echo "the user's" >"$out/$default/notes.txt"
cp "$out/$default/notes.txt" "$tmp/first/"
run MODEL="$other"
check $? "make run MODEL=$other succeeds"
[ "$(ls "$out" | LC_ALL=C sort | tr '\n' ' ')" = "$(printf '%s\n' "$default" "$other" | LC_ALL=C sort | tr '\n' ' ')" ]
check $? "it writes out/$other/ beside out/$default/ (got: $(ls "$out" | tr '\n' ' '))"
[ -s "$out/$other/$other.csv" ] && [ -s "$out/$other/path.png" ] && [ ! -e "$out/$other/$default.csv" ]
check $? "out/$other/ holds $other's CSV and figures, none of $default's"
[ ! -e "$out/$other/stale.png" ]
check $? "a file an earlier run left in out/$other/ is gone after its next run"
diff -r "$tmp/first" "$out/$default" >/dev/null
check $? "out/$default/ is untouched by $other's run"

run MODEL=../escape
rc=$?
[ "$rc" -ne 0 ] && [ "$(wc -l <"$tmp/run.log")" -eq 1 ] && grep -q 'MODEL=\.\./escape' "$tmp/run.log" &&
    [ "$(ls "$out" | wc -l)" -eq 2 ] && [ -s "$out/$default/$default.csv" ]
check $? "MODEL=../escape is refused in one line, naming it, with nothing removed (got: $(cat "$tmp/run.log"))"

[ "$failed" -eq 0 ]

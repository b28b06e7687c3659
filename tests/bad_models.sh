#!/bin/sh
# Every file in tests/bad_models/ (plus a 10 MB file made here) must be refused
# by wheelgen with exit status 1, one line on stderr of the form
# "FILE:LINE: message" or "FILE: message" containing the fragment named on the
# file's first line ("# expect: ..."), and an output folder left exactly as it was.
set -u
BUILD=${BUILD:-build}
gen="$BUILD/wheelgen"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The output folder starts with files in it: a refused model must not touch them.
mkdir "$tmp/out" "$tmp/before"
cp generated/hilare.h generated/hilare.c "$tmp/out/"
cp "$tmp/out/"* "$tmp/before/"

# Too large to be a model: 10 MB of comment lines.
big="$tmp/huge.toml"
echo '# expect: larger than 1 MiB' >"$big"
awk 'BEGIN { for (i = 0; i < 160000; i++) printf "# padding padding padding padding padding padding pad\n" }' >>"$big"

# One wheel and one parameter more than the generator's limits (model_bounds.h),
# each refused before the derivation (a 200-wheel robot took 3 GB).
limit() { sed -n "s/^constexpr size_t $1 = \([0-9]*\);/\1/p" gen/model/model_bounds.h; }
wheels="$tmp/too_many_wheels.toml"
params="$tmp/too_many_parameters.toml"
echo "# expect: [[wheel]]: too many ($(($(limit max_wheels) + 1))), at most $(limit max_wheels)" >"$wheels"
echo "# expect: [parameters]: too many ($(($(limit max_parameters) + 1))), at most $(limit max_parameters)" >"$params"
sed 1d tests/bad_models/number_out_of_range.toml | sed 's/value = "1e400"/value = "94"/' | tee -a "$params" | awk -v n="$(limit max_wheels)" '
    { print } /^\[\[wheel\]\]/ { w = 1; one = "" } w && /^$/ { w = 0 }
    w { one = one $0 "\n" }
    END { for (i = 0; i < n - 2; i++) { s = one; gsub(/name = "castor"/, "name = \"castor" i "\"", s); printf "\n%s", s } }' >>"$wheels"
awk -v n="$(limit max_parameters)" '/^\[parameters\]/ { print; for (i = 0; i < n - 7; i++) printf "p%d = { value = \"1\", unit = \"\", doc = \"\" }\n", i; next } { print }' \
    "$params" >"$params.new" && mv "$params.new" "$params"

tried=0
failed=0
for f in tests/bad_models/*.toml "$big" "$wheels" "$params"; do
    tried=$((tried + 1))
    want=$(head -n 1 "$f" | sed -n 's/^# expect: //p')
    if [ -z "$want" ]; then
        echo "FAIL $f: no '# expect:' line"; failed=$((failed + 1)); continue
    fi
    "$gen" -o "$tmp/out" "$f" >"$tmp/stdout" 2>"$tmp/stderr"
    rc=$?
    lines=$(wc -l <"$tmp/stderr")
    msg=$(cat "$tmp/stderr")
    problem=""
    [ "$rc" -eq 1 ] || problem="exit status $rc, want 1"
    [ "$lines" -eq 1 ] || problem="$problem; $lines lines on stderr, want 1"
    case "$msg" in "$f:"*) ;; *) problem="$problem; message does not start with '$f:'" ;; esac
    case "$msg" in *"$want"*) ;; *) problem="$problem; message lacks '$want'" ;; esac
    [ ! -s "$tmp/stdout" ] || problem="$problem; something on stdout"
    diff -r "$tmp/before" "$tmp/out" >/dev/null || problem="$problem; output folder changed"
    if [ -n "$problem" ]; then
        echo "FAIL $f: $problem"; echo "  stderr: $msg"; failed=$((failed + 1))
        rm -rf "$tmp/out" && cp -r "$tmp/before" "$tmp/out"
    fi
done
echo "bad models: $tried tried, $((tried - failed)) refused cleanly"

# -o names a folder: a regular file there is refused as not a folder, a
# missing path as missing, each in one line and exit 2 (a bad command line).
: >"$tmp/plain"
for case in "$tmp/plain:is not one" "$tmp/missing:does not exist"; do
    dir=${case%%:*} want=${case#*:}
    msg=$("$gen" -o "$dir" tests/models/hilare_paper.toml 2>&1 >/dev/null)
    rc=$?
    if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$msg" | wc -l)" -ne 1 ] || case "$msg" in *"$want"*) false ;; *) true ;; esac; then
        echo "FAIL -o $dir: exit $rc, want 2 and one line with '$want': $msg"; failed=$((failed + 1))
    fi
done
[ "$failed" -eq 0 ]

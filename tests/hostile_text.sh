#!/bin/sh
# Text from a model file never becomes code. Each hostile string (comment
# closers, trigraphs, newlines and other control characters, quotes,
# backslashes, preprocessor lines, terminal escapes) is put into a
# parameter's doc and unit, a velocity's doc, and the references, of the
# model with the smallest glue. wheelgen must either refuse the file in one
# line naming it (exit 1, nothing written), or write files that compile as
# C99 with trigraphs on (gcc -std=c99 -pedantic -Werror) and as C++17, hold no
# control character but newlines, and whose rhs, H, h and Jacobians equal,
# bit for bit at 200 points, those of the model without the string.
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
gen=$BUILD/wheelgen

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
failed=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; failed=$((failed + 1)); }

m=$(basename "$(ls -S generated/*_model.c | tail -n 1)" _model.c)
up=$(echo "$m" | tr a-z A-Z)
model=models/$m.toml
std="-std=c99 -Wall -Wextra -pedantic -Werror -O1"

# The probe's output: rhs, H, h and Jacobians at 200 fixed points (%a).
probe() { # dir out
    gcc $std -I"$1" -DMODEL="$m" -DMODEL_UPPER="$up" -DMODEL_HEADER="\"$m.h\"" \
        tests/precision_probe.c "$1/$m.c" -o "$1/probe" -lm 2>"$1/probe.err" && "$1/probe" >"$2"
}
mkdir "$tmp/clean"
"$gen" -o "$tmp/clean" "$model" >/dev/null || { echo "FAIL set-up: wheelgen on $model"; exit 1; }
probe "$tmp/clean" "$tmp/clean.out" || { echo "FAIL set-up: the probe of $m"; cat "$tmp/clean/probe.err"; exit 1; }

# Hostile strings, as TOML basic-string bodies (TOML's own escapes).
cat >"$tmp/strings" <<'EOF'
x */ #undef sin
mass */\n#undef sin\n#define sin(v) (0.0*(v))\n/* batteries included
??/
a??=b??(c??)d??<e??>f??!g??'h??-
trailing backslash \\
a \"quoted\" \\\" word
/* nested /* open
// line comment
\r carriage return
\t tab
\u001b[31m red \u001b[0m
\u0000 nul
\u007f del
$(touch /tmp/pwned) `id`
%s %n %99999999d
naïve ünïcode — dash
EOF

# Puts the string $S at the start of the first `key = "` after the line
# that matches `after`, inline tables included; for the references, a table
# is added if the model has none.
plant() { # key after out
    if [ "$1" = source ] && ! grep -q '^\[references\]' "$model"; then
        { cat "$model"; printf '\n[references]\nsource = "%s"\n' "$S"; } >"$3"; return 0
    fi
    awk -v key="$1" -v after="$2" '
        !done && seen && (i = index($0, key " = \"")) && (i == 1 || substr($0, i - 1, 1) ~ /[ {,]/) {
            n = i + length(key) + 3
            $0 = substr($0, 1, n) ENVIRON["S"] substr($0, n + 1); done = 1
        }
        $0 ~ after { seen = 1 }
        { print }
        END { if (!done) exit 1 }' "$model" >"$3"
}

i=0
while IFS= read -r S; do
    export S
    i=$((i + 1))
    for where in "doc:^\[parameters\]" "unit:^\[parameters\]" "doc:^\[\[velocity\]\]" "doc:^\[\[steering\]\]" \
        "source:^\[references\]"; do
        key=${where%%:*}
        d="$tmp/case"; rm -rf "$d"; mkdir "$d" "$d/out"
        label="string $i in the first $key after ${where#*:}"
        plant "$key" "${where#*:}" "$d/$m.toml" || continue
        "$gen" --bake -o "$d/out" "$d/$m.toml" >/dev/null 2>"$d/err"
        rc=$?
        if [ "$rc" -ne 0 ]; then
            if [ "$rc" -eq 1 ] && [ "$(wc -l <"$d/err")" -eq 1 ] && grep -q "^$d/$m.toml:[0-9]*: " "$d/err" &&
                [ -z "$(ls -A "$d/out")" ]; then
                ok "$label: refused in one line: $(cut -c1-100 "$d/err" | sed "s|$d/||")"
            else
                bad "$label: exit $rc, $(head -c 300 "$d/err")"
            fi
            continue
        fi
        if LC_ALL=C grep -l "$(printf '[\001-\011\013-\037\177]')" "$d/out/"* >"$d/ctl" 2>/dev/null; then
            bad "$label: control characters in $(tr '\n' ' ' <"$d/ctl")"; continue
        fi
        if ! gcc $std -trigraphs -I"$d/out" -Iruntime/model -c "$d/out/${m}_model.c" -o "$d/glue.o" 2>"$d/cc.err" ||
            ! gcc $std -trigraphs -c "$d/out/${m}_baked.c" -o "$d/baked.o" 2>>"$d/cc.err" ||
            ! echo "#include \"$m.h\"" | g++ -std=c++17 -Wall -Wextra -pedantic -Werror -trigraphs -fsyntax-only \
                -I"$d/out" -x c++ - 2>>"$d/cc.err"; then
            bad "$label: the generated files do not compile: $(head -c 300 "$d/cc.err")"; continue
        fi
        if ! probe "$d/out" "$d/probe.out" || ! cmp -s "$tmp/clean.out" "$d/probe.out"; then
            bad "$label: rhs, H, h or the Jacobians changed (or the probe failed: $(head -c 200 "$d/out/probe.err"))"
            continue
        fi
        ok "$label: compiles as C99 and C++17, the same numbers"
    done
done <"$tmp/strings"
[ "$i" -gt 10 ] || bad "only $i strings were read"

echo "hostile text: $failed failed"
[ "$failed" -eq 0 ]

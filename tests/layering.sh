#!/bin/sh
# The rooms of gen/ and runtime/ include only what the README's room table
# lets them: each `#include "x.h"` of a file in room R must name a header of
# R itself, of a room in R's "may include" column, of the folder above the
# rooms (gen/error.h), or of generated/ and the C library. The table is the
# one source of the rule; a room missing from it is a failure too.
set -u
cd "$(dirname "$0")/.." || exit 1

rules=$(awk -F'|' '/^\| `(gen|runtime)(\/[a-z_]+)+\/` \|/ {
    room = $2; gsub(/[ `]/, "", room); sub(/\/$/, "", room)
    may = $4; gsub(/[ `]/, "", may); gsub(/\/,/, " ", may); sub(/\/$/, "", may)
    if (may == "everyruntimeroom") may = "*runtime"
    print room ":" may
}' README.md)
[ -n "$rules" ] || { echo "FAIL no room table found in README.md"; exit 1; }

failed=0
checked=0
# Which room holds a header: the folder of the one file of that basename.
room_of() { find gen runtime -name "$1" -printf '%h\n' | head -n 1; }

for dir in $(find gen runtime -mindepth 1 -type d ! -name __pycache__ | sort); do
    rule=$(printf '%s\n' "$rules" | awk -F: -v r="$dir" '$1 == r { print $2; found = 1 } END { if (!found) print "?" }')
    if [ "$rule" = "?" ]; then
        echo "FAIL $dir: not in the README's room table"; failed=$((failed + 1)); continue
    fi
    top=${dir%%/*}
    for f in "$dir"/*.c "$dir"/*.h "$dir"/*.cc "$dir"/*.cpp; do
        [ -f "$f" ] || continue
        for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
            hroom=$(room_of "$h")
            [ -n "$hroom" ] || continue          # generated/ or the C library
            checked=$((checked + 1))
            [ "$hroom" = "$dir" ] && continue
            [ "$hroom" = "$top" ] && continue     # gen/error.h
            case " $rule " in
                *" $hroom "*) continue ;;
                *" *$top "*) case "$hroom" in "$top"/*) continue ;; esac ;;
            esac
            echo "FAIL $f includes $h, of $hroom, which $dir may not include"
            failed=$((failed + 1))
        done
    done
done
echo "layering: $checked includes checked, $failed not allowed"
[ "$checked" -gt 0 ] && [ "$failed" -eq 0 ]

#!/bin/sh
# The README's example firmware step (the C block after the
# "<!-- firmware-example -->" marker) compiles against the generated header:
# host double and float with gcc, and Cortex-M4 float when arm-none-eabi-gcc
# is installed; the float builds do no double arithmetic (-Wdouble-promotion).
set -u
cd "$(dirname "$0")/.." || exit 1
out=$(mktemp -d) || exit 1
trap 'rm -rf "$out"' EXIT INT TERM

awk '/<!-- firmware-example -->/ { armed = 1; next }
     armed && /^```c$/ { inside = 1; next }
     inside && /^```$/ { exit }
     inside { print }' README.md >"$out/example.c"
[ -s "$out/example.c" ] || { echo "FAIL firmware_example: no C block after the marker in README.md"; exit 1; }
lines=$(wc -l <"$out/example.c")
model=$(sed -n 's/^#include "\([a-z0-9_]*\)\.h"$/\1/p' "$out/example.c" | head -n 1)
upper=$(echo "$model" | tr '[:lower:]' '[:upper:]')
[ -f "generated/$model.h" ] || { echo "FAIL firmware_example: the example includes no generated header"; exit 1; }

failed=0
std="-std=c99 -Wall -Wextra -Werror -pedantic -O2 -Igenerated"
build() { # label compiler flags...
    label=$1 cc=$2
    shift 2
    if "$cc" $std "$@" -c "$out/example.c" -o "$out/$label.o" 2>"$out/$label.err"; then
        echo "ok   $label: the README example ($lines lines) compiles"
    else
        echo "FAIL $label: $(head -n 5 "$out/$label.err")"
        failed=$((failed + 1))
    fi
}
build host-double gcc
build host-float gcc "-D${upper}_REAL_FLOAT" -Wdouble-promotion
if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
    build cortex-m4-float arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 \
        "-D${upper}_REAL_FLOAT" -Wdouble-promotion
else
    echo "skip cortex-m4-float: arm-none-eabi-gcc is not installed (scripts/deps installs it)"
fi
[ "$failed" -eq 0 ]

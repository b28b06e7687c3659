#!/bin/sh
# The generated model code is standalone, pure C99:
#  - <name>.c includes only "<name>.h" and <math.h>, <name>.h only <math.h>,
#    and the header compiles on its own;
#  - no pow() and no allocation in either file;
#  - <name>.c compiles with -std=c99 -Wall -Wextra -pedantic -Werror, in double
#    and in float (-D<NAME>_REAL_FLOAT), with gcc and clang, and for Cortex-M4
#    when arm-none-eabi-gcc is installed (scripts/deps installs it);
#  - every object defines no mutable data (nm: no D/B/C/G/S symbols);
#  - the float build does no double arithmetic: -Wdouble-promotion is clean,
#    it calls no double libm function, and on Cortex-M4 no __aeabi_d* helper.
# Checks generated/ and, when built, $BUILD/test-generated (tests/models/).
# The text checks (includes, pow, allocation) cover every model. The builds
# and what is checked on their objects (the compilers x double/float x
# Cortex-M4 matrix) cover in `make test` the subset of tests/model_set.sh,
# in each folder: one model per Campion class, the smallest, and the
# largest, each with its baked variant; every model with WS_FULL=1 (`make
# check`).
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
. tests/model_set.sh

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM

std="-std=c99 -Wall -Wextra -pedantic -Werror -O2"
arm="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
# Double-precision libm functions a float build must not call.
double_math="sin cos tan asin acos atan atan2 sinh cosh tanh exp exp2 expm1 log log2 log10
log1p pow sqrt cbrt hypot fabs floor ceil fmod fmin fmax fma round trunc sincos"

failed=0
checked=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; failed=$((failed + 1)); }

# Each listed symbol that nm reports defined as mutable data is a failure.
# (POSIX sh has no local variables: each function's names carry its prefix.)
check_no_data() { # label object nm
    nd_syms=$("$3" "$2" | awk '$2 ~ /^[DdBbCGgSsVv]$/ { print $3 }' | tr '\n' ' ')
    if [ -n "$nd_syms" ]; then bad "$1: mutable data symbols: $nd_syms"; else ok "$1: no mutable data"; fi
}

# A float object must not call a double libm function (or, on soft-double
# targets, a double arithmetic helper __aeabi_d*).
check_float_calls() { # label object nm
    fc_calls=$("$3" -u "$2" | awk '{ print $NF }' | tr '\n' ' ')
    fc_found=""
    for fc_sym in $fc_calls; do
        case "$fc_sym" in __aeabi_d* | __aeabi_[fi]2d | __aeabi_l2d) fc_found="$fc_found $fc_sym"; continue ;; esac
        for fc_d in $double_math; do [ "$fc_sym" = "$fc_d" ] && fc_found="$fc_found $fc_sym"; done
    done
    if [ -n "$fc_found" ]; then bad "$1: double-precision calls:$fc_found"; else ok "$1: single precision only (calls: ${fc_calls:-none})"; fi
}

check_model() { # dir name build (1: also the builds, 0: the text checks only)
    cm_dir=$1 name=$2
    upper=$(echo "$name" | tr '[:lower:]' '[:upper:]')
    cm_c=$cm_dir/$name.c cm_h=$cm_dir/$name.h
    cm_key=$tmp/$(echo "$cm_dir" | tr / _)-$name  # unique across directories and jobs

    # Includes: the header, then <math.h>, nothing else.
    incs=$(grep -h '^[[:space:]]*#[[:space:]]*include' "$cm_c" "$cm_h" | sed 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*//' | sort -u)
    extra=$(echo "$incs" | grep -v -x -e '<math.h>' -e "\"$name.h\"" | tr '\n' ' ')
    if [ -n "$extra" ]; then bad "$cm_c: includes other than \"$name.h\" and <math.h>: $extra"
    elif ! grep -q "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"$name.h\"" "$cm_c"; then bad "$cm_c: does not include \"$name.h\""
    elif grep -q "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"" "$cm_h"; then bad "$cm_h: includes a local header"
    else ok "$name: includes only \"$name.h\" and <math.h>"; fi

    hits=$(grep -n -E '(^|[^A-Za-z0-9_])pow[fl]?[[:space:]]*\(' "$cm_c" "$cm_h")
    if [ -n "$hits" ]; then bad "$name: pow() call: $hits"; else ok "$name: no pow()"; fi
    hits=$(grep -n -E '(^|[^A-Za-z0-9_])(malloc|calloc|realloc|free|alloca)[[:space:]]*\(' "$cm_c" "$cm_h")
    if [ -n "$hits" ]; then bad "$name: allocation: $hits"; else ok "$name: no allocation"; fi
    [ "$3" -eq 1 ] || { echo "skip $name builds: not in make test's subset (make check builds it)"; return; }

    for cc in gcc clang; do
        for real in double float; do
            flags=$std
            [ "$real" = float ] && flags="$flags -D${upper}_REAL_FLOAT -Wdouble-promotion"
            label="$name $cc $real"
            o=$cm_key-$cc-$real.o
            # shellcheck disable=SC2086
            if ! printf '#include "%s.h"\n' "$name" | $cc $flags -I"$cm_dir" -x c -c - -o "$o.hdr" 2>"$o.err"; then
                bad "$label: $cm_h does not compile on its own: $(head -n 3 "$o.err")"; continue
            fi
            # shellcheck disable=SC2086
            if ! $cc $flags -I"$cm_dir" -c "$cm_c" -o "$o" 2>"$o.err"; then
                bad "$label: does not compile: $(head -n 5 "$o.err")"; continue
            fi
            ok "$label: compiles ($flags)"
            check_no_data "$label" "$o" nm
            [ "$real" = float ] && check_float_calls "$label" "$o" nm
        done
    done

    if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
        for real in double float; do
            flags="$arm $std"
            [ "$real" = float ] && flags="$flags -D${upper}_REAL_FLOAT -Wdouble-promotion"
            label="$name cortex-m4 $real"
            o=$cm_key-arm-$real.o
            # shellcheck disable=SC2086
            if ! arm-none-eabi-gcc $flags -I"$cm_dir" -c "$cm_c" -o "$o" 2>"$o.err"; then
                bad "$label: does not compile: $(head -n 5 "$o.err")"; continue
            fi
            ok "$label: compiles ($flags)"
            check_no_data "$label" "$o" arm-none-eabi-nm
            [ "$real" = float ] && check_float_calls "$label" "$o" arm-none-eabi-nm
        done
    else
        echo "skip $name cortex-m4: arm-none-eabi-gcc is not installed (scripts/deps installs it)"
    fi
}

for tool in gcc clang nm; do
    command -v "$tool" >/dev/null 2>&1 || { echo "generated_compile.sh: $tool is not installed (run scripts/deps)"; exit 1; }
done

# A model's code is <name>.c beside its <name>.h; <name>_model.c is runtime glue.
# Two models are checked at a time, each into its own log (the machine has two
# cores and each compile is single-threaded); the logs are printed in order.
jobs=0
built=0
for dir in generated "$BUILD/test-generated"; do
    [ -d "$dir" ] || continue
    picked=$(model_set "$dir") || exit 1
    for h in "$dir"/*.h; do
        [ -e "$h" ] || continue
        name=$(basename "$h" .h)
        checked=$((checked + 1))
        log=$tmp/log.$(printf '%04d' "$checked")
        # A baked variant is built with its model.
        if echo "$picked" | grep -qx "${name%_baked}"; then compile=1; built=$((built + 1)); else compile=0; fi
        if [ -f "$dir/$name.c" ]; then
            check_model "$dir" "$name" "$compile" >"$log" 2>&1 &
            jobs=$((jobs + 1))
            [ "$jobs" -lt 2 ] || { wait; jobs=0; }
        else
            echo "FAIL $h: no $name.c beside it" >"$log"
        fi
    done
done
wait
cat "$tmp"/log.* 2>/dev/null
failed=$(cat "$tmp"/log.* 2>/dev/null | grep -c '^FAIL')

[ "$checked" -gt 0 ] || { echo "generated_compile.sh: no generated model found in generated/"; exit 1; }
echo "generated_compile.sh: $checked models ($built of them built), $failed failures"
[ "$failed" -eq 0 ]

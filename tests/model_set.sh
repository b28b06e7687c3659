# tests/model_set.sh: the models a test that repeats one check on every model
# runs (sourced by those tests). `make test` runs a representative subset,
# `make check` (WS_FULL=1) every model.
#
# The subset rule reads the generated headers, never a list of names: for
# each Campion class (<NAME>_DELTA_M, <NAME>_DELTA_S in DIR/<name>.h) the
# model whose DIR/<name>.c is smallest, and the one whose .c is largest
# overall. Every class brings its own functions (castors, steering, the
# posture classes' rows), and the smallest of each shows them at the least
# cost; the largest is where size-dependent trouble (compile limits, stack,
# the emulator's memory, rounding over many operations) shows first.

# model_set DIR [NAME...]: the names of the models generated in DIR (baked
# variants left out), or of the NAMEs, one per line in file order; all of
# them when WS_FULL=1.
model_set() {
    ms_dir=$1
    shift
    if [ "$#" -eq 0 ]; then
        for ms_h in "$ms_dir"/*.h; do
            ms_n=$(basename "$ms_h" .h)
            case $ms_n in *_baked) [ -f "$ms_dir/${ms_n%_baked}.h" ] && continue ;; esac
            [ -f "$ms_dir/$ms_n.c" ] && set -- "$@" "$ms_n"
        done
    fi
    ms_all=$*
    for ms_n in $ms_all; do
        [ -f "$ms_dir/$ms_n.h" ] && [ -f "$ms_dir/$ms_n.c" ] ||
            { echo "model_set: no $ms_dir/$ms_n.h and .c" >&2; return 1; }
    done
    if [ "${WS_FULL:-0}" = 1 ]; then
        for ms_n in $ms_all; do echo "$ms_n"; done
        return
    fi
    # "class size name" per model, sorted by size: the first of each class
    # and the last line overall.
    ms_pick=$(for ms_n in $ms_all; do
        ms_u=$(echo "$ms_n" | tr '[:lower:]' '[:upper:]')
        ms_class=$(sed -n "s/^#define ${ms_u}_DELTA_\([MS]\) \([0-9]*\).*/\2/p" "$ms_dir/$ms_n.h" | paste -sd, -)
        echo "${ms_class:-?} $(wc -c <"$ms_dir/$ms_n.c") $ms_n"
    done | sort -k2,2n -k3,3 | awk -v dir="$ms_dir" '
        $1 !~ /^[0-9]+,[0-9]+$/ { printf "model_set: %s/%s.h: no _DELTA_M and _DELTA_S defines\n", dir, $3 >"/dev/stderr"; bad = 1 }
        !seen[$1]++ { print $3 }
        END { print $3; exit bad }') || return 1
    for ms_n in $ms_all; do
        echo "$ms_pick" | grep -qx "$ms_n" && echo "$ms_n"
    done
    return 0
}

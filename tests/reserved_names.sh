#!/bin/sh
# A parameter may take any name that wheelgen accepts: for every argument name
# of every generated function and of the runtime glue (read from the committed
# generated/ files), and for a sample of each class of reserved name, a model
# using it as a parameter (and a sample as the model's and a velocity's name)
# must either be refused in one line ("FILE:LINE: message", exit status 1,
# nothing written) or give files that compile: the sources and the glue as
# C99, the headers as C99 and as C++17.
set -u
BUILD=${BUILD:-build}
gen="$BUILD/wheelgen"
CC=${CC:-cc}
CXX=${CXX:-c++}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cflags="-std=c99 -pedantic -Wall -Wextra -Werror"

# Every array argument (name[]) and pointer argument (*name) of the generated
# headers' prototypes and of the glue's functions.
args=$(cat generated/*.h generated/*_model.c |
       grep -o -e '[A-Za-z_][A-Za-z0-9_]*\[\]' -e '\*[A-Za-z_][A-Za-z0-9_]*[,)]' |
       tr -d '[]*,)' | sort -u)
[ "$(printf '%s\n' "$args" | wc -l)" -gt 10 ] || { echo "FAIL: found only these argument names: $args"; exit 1; }

# Samples of the other reserved classes: C and C++ keywords, <math.h>,
# <errno.h>, <stddef.h> and <stdbool.h> names, the size macros, the runtime's
# prefix, the model's own prefix, the generated temporaries and coordinates.
samples="int class new delete this template operator namespace and not asm bool true false typeof
M_PI NAN INFINITY HUGE_VAL errno EDOM NULL size_t NQ NSTEER NSTEERABLE NWHEEL ws_model ws_x
probe_real probe_params PROBE_SIN PROBE_NQ PROBE_H tmp0 loc1 sqrt2 phi_left dphi_left tau_left s_theta"
# Model names: the runtime's prefix without its _ (ws_model is the runtime's
# type), another model's baked variant, and the classes above as the prefix.
model_samples="ws probe_baked diffdrive_baked class NAN errno bool typeof"
# Velocity names: an argument of the generated functions.
velocity_samples="twist nu tau"

# A differential drive with a castor: the parameter is the castor's offset,
# so every function body, the castor trail, the checks and the wheel geometry
# of the glue load it.
# model PARAMETER [MODEL [VELOCITY]]: the model file with those names.
model() {
    cat <<EOF
name = "${2:-probe}"

[parameters]
$1 = { value = "0.03", unit = "m", doc = "castor offset" }

[platform]
mass = 30
inertia = 0.7

[[wheel]]
name = "right"
type = "fixed"
alpha = "-pi/2"
l = 0.17
beta = "pi"
radius = 0.05
mass = 1
spin_inertia = 0.001
yaw_inertia = 0.001
driven = true

[[wheel]]
name = "left"
type = "fixed"
alpha = "pi/2"
l = 0.17
beta = 0
radius = 0.05
mass = 1
spin_inertia = 0.001
yaw_inertia = 0.001
driven = true

[[wheel]]
name = "front"
type = "castor"
alpha = 0
l = 0.2
offset = "$1"
radius = 0.03
mass = 0.2
spin_inertia = 0.0001
yaw_inertia = 0.0001
driven = false

[[velocity]]
name = "${3:-fwd}"
body = [1, 0, 0]

[[velocity]]
name = "turn"
body = [0, 0, 1]
EOF
}

tried=0
refused=0
failed=0
for probe in $(printf 'parameter:%s\n' $args $samples) $(printf 'model:%s\n' $model_samples) \
             $(printf 'velocity:%s\n' $velocity_samples); do
    tried=$((tried + 1))
    kind=${probe%%:*}
    name=${probe#*:}
    dir="$tmp/$kind-$name"
    mkdir -p "$dir/out"
    m=probe
    case $kind in
    parameter) f="$dir/$m.toml"; model "$name" >"$f" ;;
    model) m=$name; f="$dir/$m.toml"; model d "$name" >"$f" ;;
    velocity) f="$dir/$m.toml"; model d probe "$name" >"$f" ;;
    esac
    "$gen" --bake -o "$dir/out" "$f" >/dev/null 2>"$dir/stderr"
    rc=$?
    msg=$(cat "$dir/stderr")
    if [ "$rc" -ne 0 ]; then
        problem=""
        [ "$rc" -eq 1 ] || problem="exit status $rc, want 1"
        [ "$(wc -l <"$dir/stderr")" -eq 1 ] || problem="$problem; not one line on stderr"
        case "$msg" in "$f:"*) ;; *) problem="$problem; message does not start with '$f:'" ;; esac
        [ -z "$(ls "$dir/out")" ] || problem="$problem; files written"
        if [ -n "$problem" ]; then
            echo "FAIL $probe: refused badly: $problem"; echo "  stderr: $msg"; failed=$((failed + 1))
        else
            refused=$((refused + 1))
        fi
        continue
    fi
    o="$dir/out"
    problem=""
    for c in $m.c ${m}_baked.c; do
        $CC $cflags -I"$o" -c "$o/$c" -o "$dir/${c%.c}.o" 2>>"$dir/cc" || problem="$problem $c"
    done
    $CC $cflags -I"$o" -Iruntime/model -c "$o/${m}_model.c" -o "$dir/glue.o" 2>>"$dir/cc" || problem="$problem ${m}_model.c"
    for h in $m.h ${m}_baked.h; do
        printf '#include "%s"\n' "$h" >"$dir/use.c"
        $CC $cflags -I"$o" -fsyntax-only "$dir/use.c" 2>>"$dir/cc" || problem="$problem $h(C99)"
        $CXX -std=c++17 -Wall -Wextra -Werror -I"$o" -fsyntax-only -x c++ "$dir/use.c" 2>>"$dir/cc" || problem="$problem $h(C++17)"
    done
    if [ -n "$problem" ]; then
        echo "FAIL $probe: accepted, but these do not compile:$problem"; head -n 3 "$dir/cc" | sed 's/^/  /'
        failed=$((failed + 1))
    fi
done
echo "reserved names: $tried tried, $refused refused in one line, $((tried - refused - failed)) compiled, $failed failed"
[ "$failed" -eq 0 ]

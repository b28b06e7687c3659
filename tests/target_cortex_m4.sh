#!/bin/sh
# The float build on an emulated Cortex-M4 (QEMU mps2-an386, semihosting,
# newlib) against the host's double build of the same program,
# tests/target/firmware_run.c: RK4 at 1 kHz for 1 s under constant torques,
# then every firmware function at a fixed state. For every model of models/,
# both the regular functions (<model>.c) and the baked variant
# (<model>_baked.c, the defaults folded in) are checked so, each against its
# own host builds.
#
# Bounds, from float precision (eps_f = 2^-24 = 6.0e-8), normwise per line
# (|got - want| <= bound * max |want| of the line):
#  - a function is straight-line code of n operations, n = call_ops of the
#    header's <MODEL>_FUNCTIONS list (its own and those of the functions it
#    calls), each rounding by at most eps_f of the running size of the
#    terms: n eps_f, doubled, 2 n eps_f, where the terms are of the
#    result's size. Where they cancel (the multipliers of mecanum4: 840
#    eps_f on 255 operations) the rounding is the expression's at that
#    state, not the target's: a host float build of the same program
#    measures it as e_host. The target performs the same IEEE single
#    operations (-std=c99 contracts no a*b+c, x86-64 has no excess
#    precision) but for libm's last-ulp choices (newlib's, not glibc's),
#    which perturb the same computation by at most as much again: the bound
#    is 2 n eps_f + 2 e_host. e_host itself must stay below 1e-3: a float
#    result with fewer than three significant digits is of no use to a
#    firmware, and a float path that computed something else would show
#    there (the largest seen is 1.5e-4, offaxle's multipliers).
#  - the integrated state: each of the 1000 steps rounds the update at
#    |x| (a few eps_f) and evaluates rhs four times, whose rounding enters
#    multiplied by dt (HILARE's 137 operations: 1000 * (4 + 137 * dt * 4 / 6
#    ...) eps_f); below 1000 * 5 eps_f = 3e-4 of the state's size for these
#    smooth, non-chaotic 1 s runs: bound 5e-4 (the worst seen, 1.2e-4, is
#    tricycle_powered's). The
#    functions are evaluated at a fixed state that float represents exactly,
#    so only their own rounding enters.
# A baked function evaluates the regular one's expressions with the
# parameters folded into constants, the defaults rounded once to float as
# the regular build's parameters are: it gets the regular one's n.
# `make test` checks the subset of tests/model_set.sh (one model of models/
# per Campion class, the smallest, and the largest), `make check`
# (WS_FULL=1) every model; TARGET_MODEL=NAME checks that model alone. The
# skip happens only when QEMU or the cross compiler is missing (scripts/deps
# installs both).
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
. tests/model_set.sh
models=${TARGET_MODEL:-$(model_set generated $(for f in models/*.toml; do basename "$f" .toml; done))} || exit 1

for tool in arm-none-eabi-gcc qemu-system-arm; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "SKIP target_cortex_m4: $tool is not installed (scripts/deps installs gcc-arm-none-eabi and qemu-system-arm)"
        exit 0
    fi
done

out=$(mktemp -d) || exit 1
trap 'rm -rf "$out"' EXIT INT TERM
arm="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"

fail() { echo "FAIL target_cortex_m4: $*"; exit 1; }

# check NAME [BAKED]: build, run and compare the program against generated/NAME.c;
# the bounds come from $ops, lines "function call_ops".
check() {
    name=$1 up=$(echo "$1" | tr '[:lower:]' '[:upper:]') dir=$out/$1
    defs="-DMODEL=$name -DMODEL_UPPER=$up -DMODEL_HEADER=\"$name.h\"${2:+ -D$2}"
    for f in normal_loads inverse_dynamics; do
        grep -q "^void ${name}_$f(" "generated/$name.h" || defs="$defs -DNO_$(echo $f | tr '[:lower:]' '[:upper:]')"
    done
    mkdir -p "$dir" || exit 1
    # shellcheck disable=SC2086
    gcc -std=c99 -Wall -Wextra -Werror -pedantic -O2 $defs -Igenerated tests/target/firmware_run.c \
        "generated/$name.c" -o "$dir/host" -lm 2>"$dir/host.err" || fail "$name: host build: $(head -n 5 "$dir/host.err")"
    # shellcheck disable=SC2086
    gcc -std=c99 -Wall -Wextra -Werror -pedantic -O2 $defs -D${up}_REAL_FLOAT -Igenerated tests/target/firmware_run.c \
        "generated/$name.c" -o "$dir/host_float" -lm 2>"$dir/host.err" || fail "$name: host float build: $(head -n 5 "$dir/host.err")"
    # shellcheck disable=SC2086
    arm-none-eabi-gcc $arm -std=c99 -Wall -Wextra -Werror -O2 $defs -D${up}_REAL_FLOAT -Igenerated \
        -T tests/target/link.ld --specs=rdimon.specs -nostartfiles \
        tests/target/startup.c tests/target/firmware_run.c "generated/$name.c" -o "$dir/prog.elf" -lm \
        2>"$dir/arm.err" || fail "$name: Cortex-M4 build: $(head -n 5 "$dir/arm.err")"

    "$dir/host" >"$dir/host.txt" || fail "$name: the host program failed"
    "$dir/host_float" >"$dir/host_float.txt" || fail "$name: the host float program failed"
    # A fault handler spins, so a crash shows as the time limit.
    timeout 120 qemu-system-arm -M mps2-an386 -nographic -semihosting -monitor none -serial none \
        -kernel "$dir/prog.elf" >"$dir/target.txt" 2>"$dir/qemu.err" || fail "$name: QEMU: exit $?: $(head -n 3 "$dir/qemu.err")"
    grep -q '^done$' "$dir/target.txt" || fail "$name: the target program did not finish: $(tail -n 3 "$dir/target.txt")"

    awk -v state_bound=5e-4 -v eps=5.96e-8 -v name="$name" '
        # rel(line, ref): the normwise relative difference of line from ref.
        function rel(a, b,    n, i, size, err, d, x, y) {
            n = split(a, x, " "); split(b, y, " "); size = 0; err = 0
            for (i = 2; i <= n; i++) { d = y[i] < 0 ? -y[i] : y[i]; if (d > size) size = d }
            for (i = 2; i <= n; i++) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > err) err = d }
            return size > 0 ? err / size : err
        }
        FILENAME == ARGV[1] { ops[$1] = $2; next }
        FILENAME == ARGV[2] { if ($1 != "done") { want[$1] = $0; lines++ } next }
        FILENAME == ARGV[3] { hostf[$1] = $0; next }
        $1 == "done" { next }
        {
            if (!($1 in want)) { printf "FAIL %s %s: not printed by the host\n", name, $1; bad++; next }
            n = split(want[$1], w, " ")
            if (n != NF || split(hostf[$1], w, " ") != n) {
                printf "FAIL %s %s: %d values on the target, %d on the host\n", name, $1, NF - 1, n - 1; bad++; next
            }
            f = $1; sub(/_(x|tau)$/, "", f)   # rhs_jacobian prints two lines
            if ($1 != "state" && !(f in ops)) { printf "FAIL %s %s: no operation count in the header\n", name, $1; bad++; next }
            e_host = rel(hostf[$1], want[$1])
            if (!(e_host <= 1e-3)) { printf "FAIL %s %s: the host float build is %.2e off the double build\n", name, $1, e_host; bad++; next }
            bound = ($1 == "state" ? state_bound : 2 * ops[f] * eps + 2 * e_host)
            e = rel($0, want[$1])
            printf "%-4s %-22s %-20s %3d values, |float - double| / max|double| = %.2e (host float %.2e, bound %.1e)\n", (e <= bound ? "ok" : "FAIL"), name, $1, n - 1, e, e_host, bound
            if (!(e <= bound)) bad++
            seen++
        }
        END { if (seen != lines) { printf "FAIL %s: %d result lines on the target, %d on the host\n", name, seen, lines; bad++ } exit bad > 0 }
    ' "$ops" "$dir/host.txt" "$dir/host_float.txt" "$dir/target.txt" || fail "$name: float results outside their bounds"
}

for model in $models; do
    ops=$out/$model.ops
    sed -n 's/^    X(\([a-z_]*\), [a-z_0-9]*, [0-9]*, \([0-9]*\)).*/\1 \2/p' "generated/$model.h" >"$ops"
    [ -s "$ops" ] || fail "generated/$model.h: no ${model}_FUNCTIONS list"
    check "$model"
    check "${model}_baked" BAKED
done
echo "target_cortex_m4:" $models "(each regular and baked): float on an emulated Cortex-M4 agrees with the host double builds"

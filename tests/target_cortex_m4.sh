#!/bin/sh
# The float build on an emulated Cortex-M4 (QEMU mps2-an386, semihosting,
# newlib) against the host's double build of the same program,
# tests/target/firmware_run.c: RK4 at 1 kHz for 1 s under constant torques,
# then every firmware function at the final state. Both the regular
# functions (<model>.c) and the baked variant (<model>_baked.c, the defaults
# folded in) are checked so, each against its own host build.
#
# Bounds, from float precision (eps_f = 2^-24 = 6.0e-8), normwise per line
# (|got - want| <= bound * max |want| of the line):
#  - each function is straight-line code of at most about 600 operations
#    (rhs_param_jacobian, the largest), each rounding by at most eps_f of the
#    running size of the terms: 600 eps_f = 3.6e-5, doubled for the float
#    input state, which itself differs from the host's: bound 1e-4;
#  - the integrated state: each of the 1000 steps rounds the update at
#    |x| (a few eps_f) and evaluates rhs four times (137 operations):
#    1000 * (4 + 137 * dt * 4 / 6 ...) eps_f is below 1000 * 5 eps_f = 3e-4 of
#    the state's size for this smooth, non-chaotic 1 s run: bound 5e-4. The
#    functions are evaluated at a fixed state that float represents exactly,
#    so only their own rounding enters.
# The baked functions have fewer operations (constants folded), and their
# constants are the double defaults rounded once to float, a relative
# eps_f each: the same bounds hold.
# The model is the one whose header the program includes; the skip happens
# only when QEMU or the cross compiler is missing (scripts/deps installs
# both).
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
model=${TARGET_MODEL:-hilare}

for tool in arm-none-eabi-gcc qemu-system-arm; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "SKIP target_cortex_m4: $tool is not installed (scripts/deps installs gcc-arm-none-eabi and qemu-system-arm)"
        exit 0
    fi
done

out=$BUILD/target
mkdir -p "$out" || exit 1
arm="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"

fail() { echo "FAIL target_cortex_m4: $*"; exit 1; }

# check NAME [BAKED]: build, run and compare the program against generated/NAME.c.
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
    arm-none-eabi-gcc $arm -std=c99 -Wall -Wextra -Werror -O2 $defs -D${up}_REAL_FLOAT -Igenerated \
        -T tests/target/link.ld --specs=rdimon.specs -nostartfiles \
        tests/target/startup.c tests/target/firmware_run.c "generated/$name.c" -o "$dir/prog.elf" -lm \
        2>"$dir/arm.err" || fail "$name: Cortex-M4 build: $(head -n 5 "$dir/arm.err")"

    "$dir/host" >"$dir/host.txt" || fail "$name: the host program failed"
    # A fault handler spins, so a crash shows as the time limit.
    timeout 120 qemu-system-arm -M mps2-an386 -nographic -semihosting -monitor none -serial none \
        -kernel "$dir/prog.elf" >"$dir/target.txt" 2>"$dir/qemu.err" || fail "$name: QEMU: exit $?: $(head -n 3 "$dir/qemu.err")"
    grep -q '^done$' "$dir/target.txt" || fail "$name: the target program did not finish: $(tail -n 3 "$dir/target.txt")"

    awk -v state_bound=5e-4 -v fn_bound=1e-4 -v name="$name" '
        NR == FNR { if ($1 != "done") { want[$1] = $0; lines++ } next }
        $1 == "done" { next }
        {
            if (!($1 in want)) { printf "FAIL %s %s: not printed by the host\n", name, $1; bad++; next }
            n = split(want[$1], w, " ")
            if (n != NF) { printf "FAIL %s %s: %d values on the target, %d on the host\n", name, $1, NF - 1, n - 1; bad++; next }
            size = 0; err = 0
            for (i = 2; i <= n; i++) { a = w[i] < 0 ? -w[i] : w[i]; if (a > size) size = a }
            for (i = 2; i <= n; i++) { d = $i - w[i]; if (d < 0) d = -d; if (d > err) err = d }
            bound = ($1 == "state" ? state_bound : fn_bound)
            rel = size > 0 ? err / size : err
            printf "%-4s %-15s %-20s %3d values, worst |float - double| / max|double| = %.2e (bound %.0e)\n", (rel <= bound ? "ok" : "FAIL"), name, $1, n - 1, rel, bound
            if (!(rel <= bound)) bad++
            seen++
        }
        END { if (seen != lines) { printf "FAIL %s: %d result lines on the target, %d on the host\n", name, seen, lines; bad++ } exit bad > 0 }
    ' "$dir/host.txt" "$dir/target.txt" || fail "$name: float results outside their bounds"
}

check "$model"
check "${model}_baked" BAKED
echo "target_cortex_m4: $model and ${model}_baked, float on an emulated Cortex-M4, agree with the host double builds"

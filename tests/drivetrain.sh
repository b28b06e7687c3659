#!/bin/sh
# Gearmotors and joint friction, on tests/drivetrain/motor_drive.toml: two
# wheels on DC gearmotors (n, k_t, k_e, R, rotor inertia J_m) with viscous and
# Coulomb friction. wheelgen writes its C; tests/drivetrain_check.c runs it.
#  1. At constant voltage U (Coulomb off) the wheels' steady rate is the closed
#     form omega = n k_t U / (n^2 k_t k_e + R b): there rhs gives nudot = 0,
#     inverse_dynamics gives back U on each motor, rhs_jacobian's pole is
#     -1/tau_m with tau_m = H_vv r^2 / (2 (n^2 k_t k_e / R + b)) (H_vv with the
#     robot's mass and the rotors' reflected n^2 J_m / r^2), and the step
#     response from rest is v_ss (1 - exp(-t / tau_m)).
#  2. Turning from rest, all friction on: T(t) - T(0) = W_el - W_R - W_f, the
#     electrical energy drawn less what R and the friction dissipated, each
#     integrated by the check from the model's parameters alone.
#  3. Planted error: the same model with the rotors dropped from M (rotor
#     inertia 0) while the balance still counts their energy must fail 2.
#  4. wheelsim on every model of models/ with a voltage input: --voltage-limit
#     clips those inputs (and the summary says V), a generous one lets the
#     plan reach its goal; on a model without motors the option is refused
#     in one line.
set -u
BUILD=${BUILD:-build}
CC=${CC:-cc}
gen="$BUILD/wheelgen"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
ok() { echo "ok: $1"; }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }
# lt A B: A < B, as numbers.
lt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
# rel A B: |A - B| / |B|.
rel() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; if (b < 0) b = -b; printf "%.3e", d / b }'; }
get() { sed -n "s/^$1 //p" "$2"; }

model=tests/drivetrain/motor_drive.toml
build() { # DIR MODEL: generate and compile the check against it
    mkdir -p "$1" && "$gen" -o "$1" "$2" >/dev/null &&
        $CC -std=c99 -Wall -Wextra -Werror -pedantic -O2 -I"$1" tests/drivetrain_check.c "$1/motor_drive.c" -lm -o "$1/check"
}
build "$tmp/real" "$model" || { echo "FAIL: wheelgen or cc on $model"; exit 1; }

"$tmp/real/check" steady 6 >"$tmp/steady" || fail "steady run"
# rhs and the closed form are two roundings of one rational function apart:
# 1e-12 relative is a few hundred ulps.
e=$(rel "$(get wheel_rate_at_ss "$tmp/steady")" "$(get omega_ss "$tmp/steady")")
lt "$e" 1e-12 && ok "steady wheel rate is n k_t U / (n^2 k_t k_e + R b) to $e" || fail "steady wheel rate off by $e"
e=$(awk -v a="$(get vdot_at_ss "$tmp/steady")" -v s="$(get vdot_scale "$tmp/steady")" 'BEGIN { if (a < 0) a = -a; printf "%.3e", a / s }')
lt "$e" 1e-12 && ok "nudot = 0 at the steady speed ($e of v_ss / tau_m)" || fail "nudot at the steady speed is $e of v_ss / tau_m"
for k in 0 1; do
    e=$(rel "$(get inverse_voltage_$k "$tmp/steady")" 6)
    lt "$e" 1e-12 && ok "inverse_dynamics gives back 6 V on motor $k ($e)" || fail "inverse_dynamics voltage $k off by $e"
done
e=$(rel "$(get jacobian_tau_m "$tmp/steady")" "$(get tau_m "$tmp/steady")")
lt "$e" 1e-12 && ok "rhs_jacobian's pole is -1/tau_m, tau_m = $(get tau_m "$tmp/steady") s ($e)" || fail "mechanical pole off by $e"
# RK4 at tau_m/400 errs by about (1/400)^4 / 120 relative over the run (~1e-13);
# a rotor inertia left out of H would move tau_m by ~10 %.
e=$(get step_response_error "$tmp/steady")
lt "$e" 1e-9 && ok "step response is v_ss (1 - exp(-t/tau_m)) to $e of v_ss" || fail "step response off by $e of v_ss"

"$tmp/real/check" energy 6 4 >"$tmp/energy" || fail "energy run"
# RK4 at 1 ms over 3 s, time scales >= 0.05 s: ~1e-10 of the peak T.
e=$(get energy_residual "$tmp/energy")
lt "$e" 1e-8 && ok "T - T(0) = W_el - W_R - W_f to $e of the peak T (W_el $(get W_el "$tmp/energy") J)" ||
    fail "energy balance off by $e of the peak T"

sed 's/rotor_inertia = "J_m"/rotor_inertia = "0"/' "$model" >"$tmp/motor_drive.toml"
grep -q 'rotor_inertia = "0"' "$tmp/motor_drive.toml" || fail "planted variant: no rotor_inertia to drop"
build "$tmp/planted" "$tmp/motor_drive.toml" || fail "wheelgen or cc on the planted variant"
"$tmp/planted/check" energy 6 4 planted >"$tmp/planted.out" || fail "planted energy run"
e=$(get energy_residual "$tmp/planted.out")
lt 1e-3 "$e" && ok "planted error (rotors out of M, in the energy) breaks the balance by $e" ||
    fail "planted error not seen: residual $e"

WS="$BUILD/wheelsim"
motors=0
for f in models/*.toml; do
    m=$(basename "$f" .toml)
    inputs=$("$WS" --describe "$m" | sed -n 's/^inputs tau ([^)]*): //p')
    case " $inputs" in
    *" u_"*) ;;
    *)
        [ -n "${plain:-}" ] || plain=$m
        continue ;;
    esac
    motors=$((motors + 1))
    "$WS" --model "$m" --out "$tmp/free.csv" 2>"$tmp/free" || { fail "$m: the plain run failed"; continue; }
    peak=$(sed -n 's/^  peak torque: *//p' "$tmp/free" | tr -d '|,' | awk '{ for (i = 2; i <= NF; i += 3) if ($i > p) p = $i } END { print p }')
    # Half the unclipped peak must clip; twice it must not, and reach the goal.
    half=$(awk -v p="$peak" 'BEGIN { print p / 2 }')
    "$WS" --model "$m" --voltage-limit "$half" --out "$tmp/half.csv" 2>"$tmp/half"
    grep -q "saturated at --voltage-limit" "$tmp/half" && ok "$m: --voltage-limit $half V (half the peak) saturates" ||
        fail "$m: --voltage-limit $half did not saturate: $(cat "$tmp/half")"
    top=$(sed -n 's/^  peak torque: *//p' "$tmp/half" | tr -d '|,' | awk '{ for (i = 2; i <= NF; i += 3) if ($i > p) p = $i } END { print p }')
    lt "$(awk -v t="$top" -v h="$half" 'BEGIN { print t - h }')" 1e-12 && ok "$m: peak input $top V within $half V" ||
        fail "$m: peak input $top V beyond --voltage-limit $half"
    grep -q "^  peak torque: .* V" "$tmp/half" || fail "$m: the summary does not give the voltages in V"
    "$WS" --model "$m" --voltage-limit "$(awk -v p="$peak" 'BEGIN { print 2 * p }')" --out "$tmp/twice.csv" 2>"$tmp/twice" &&
        ok "$m: --voltage-limit twice the peak ($peak V) reaches the goal" || fail "$m: $(tail -n 1 "$tmp/twice")"
done
[ "$motors" -gt 0 ] || fail "no model in models/ has a motor"
if [ -n "${plain:-}" ]; then
    "$WS" --model "$plain" --voltage-limit 12 --out "$tmp/plain.csv" 2>"$tmp/plain"
    rc=$?
    [ "$rc" -eq 2 ] && [ "$(wc -l <"$tmp/plain")" -eq 1 ] && grep -q "^wheelsim: --voltage-limit: model $plain has no motor" "$tmp/plain" &&
        ok "--voltage-limit on $plain (no motor) refused in one line" || fail "--voltage-limit on $plain: exit $rc, $(cat "$tmp/plain")"
fi

[ "$failed" -eq 0 ]

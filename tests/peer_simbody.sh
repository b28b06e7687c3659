#!/bin/sh
# Cross-check against an independent multibody engine: HILARE built in
# Simbody from bodies, pins and no-slip constraints ($BUILD/peer/simbody_hilare)
# must reproduce wheelsim, which integrates the generated reduced equations.
# The two share no code, only parameter values. The Simbody model has the
# paper's wheels, so the model under test is the frozen copy of the paper's
# model, tests/models/hilare_paper.toml; every parameter value is read from
# it (through wheelsim --describe), none is written here.
#
#   0. Simbody's kinematics: the wheel and fork speeds it derives from its own
#      constraint Jacobian equal the paper's S (eq. 12) at a generic state, so
#      its pin angles carry the paper's signs.
#   a. free motion from v = 0.5 m/s, omega = 0.8 rad/s, castor trailing, 10 s;
#   b. constant torques (1, 2) N m from rest, 4 s.
# For (a) and (b): the initial kinetic energies agree, the final states agree,
# and in (a) Simbody conserves energy (a lateral no-slip row placed at the
# contact point instead of the wheel centre makes it lose about 6 % per s).
set -eu

BUILD=${BUILD:-build}
SIMBODY=$BUILD/peer/simbody_hilare
WHEELSIM=$BUILD/tests/sim/wheelsim_all
MODEL=hilare_paper
for b in "$SIMBODY" "$WHEELSIM"; do
    [ -x "$b" ] || { echo "peer_simbody: $b not built" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Integrator settings: both sides control the local error per step to 1e-12,
# so over a few thousand steps the global error stays near 1e-10 on states of
# size up to ~80 rad, two orders inside the 1e-8 agreement asked of the two.
SIM_ACC=1e-12
WS_TOL="--rtol 1e-12 --atol 1e-12"
STATE_TOL=1e-8
# Kinetic energy at the same state is a sum of a few positive products on
# both sides: rounding only, a few ulps of T.
T0_RTOL=1e-12
# Simbody's own energy drift at accuracy 1e-12 over 10 s: the same bar as
# wheelsim's free motion (tests/wheelsim_free_motion.sh).
DRIFT_RTOL=1e-10

half_pi=$(awk 'BEGIN { printf "%.17g", atan2(1, 0) }')
fail=0

# The model's parameters: "NAME DEFAULT" per line of --describe's table.
"$WHEELSIM" --describe $MODEL | awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 } on { print $1, $2 }' >"$tmp/params"
[ "$(wc -l <"$tmp/params")" -eq 8 ] || { echo "FAIL: --describe $MODEL gave $(wc -l <"$tmp/params") parameters, expected the peer's 8"; exit 1; }
params=$(awk '{ printf " --param %s=%s", $1, $2 }' "$tmp/params")
value() { awk -v n="$1" '$1 == n { print $2 }' "$tmp/params"; }

# --- 0. Simbody's q dot against eq. 12 ---------------------------------------
# A generic state (no angle at a multiple of pi/2) with the default parameters.
r=$(value r) L=$(value L) d=$(value d)
init0="0.1,0.2,0.3,0.7,0.4,0.5,0.6,0.5,0.8"
# shellcheck disable=SC2086
"$SIMBODY" $params --init "$init0" --qdot >"$tmp/qdot"
if ! awk -v init="$init0" -v r=$r -v L=$L -v d=$d '
    {
        split(init, s, ",")
        th = s[3]; b = s[4]; v = s[8]; w = s[9]
        e[1] = -v * sin(th); e[2] = v * cos(th); e[3] = w
        e[4] = (v * cos(b) - (d + L * sin(b)) * w) / d
        e[5] = -(v + L * w) / r; e[6] = (v - L * w) / r
        e[7] = -(v * sin(b) + L * w * cos(b)) / r
        worst = 0
        for (i = 1; i <= 7; i++) {
            dev = $i - e[i]; if (dev < 0) dev = -dev
            scale = e[i] < 0 ? -e[i] : e[i]; if (scale < 1) scale = 1
            if (dev / scale > worst) { worst = dev / scale; wi = i }
        }
        # A 6x4 well-conditioned least-squares solve: rounding near 1e-15.
        printf "kinematics: Simbody q dot vs eq. 12: worst relative deviation %.3g (q dot %d)\n", worst, wi
        exit !(worst <= 1e-12)
    }' "$tmp/qdot"; then
    echo "FAIL: Simbody's wheel and fork speeds differ from the paper's S (eq. 12)"
    fail=1
fi

# --- a and b: Simbody against wheelsim ---------------------------------------
# compare NAME INIT TORQUE DURATION CHECK_DRIFT (1: also bound Simbody's energy drift)
compare() {
    name=$1 init=$2 torque=$3 duration=$4
    # shellcheck disable=SC2086
    if ! "$SIMBODY" $params --init "$init" --torque "$torque" --duration "$duration" \
            --accuracy $SIM_ACC --stats >"$tmp/$name.simbody" 2>"$tmp/$name.stats"; then
        cat "$tmp/$name.stats"; echo "FAIL: $name: simbody_hilare failed"; return 1
    fi
    # shellcheck disable=SC2086
    if ! "$WHEELSIM" --model $MODEL --controller none --torque "$torque" --init "$init" \
            --duration "$duration" $WS_TOL --out "$tmp/$name.csv" 2>"$tmp/$name.wheelsim"; then
        cat "$tmp/$name.wheelsim"; echo "FAIL: $name: wheelsim failed"; return 1
    fi
    sed 's/.*T0 \([^ ]*\) wall \([^ ]*\) s.*/\1 \2/' "$tmp/$name.stats" >"$tmp/$name.t0"
    awk -v name="$name" -v check_drift="$5" -v stol=$STATE_TOL -v t0tol=$T0_RTOL -v dtol=$DRIFT_RTOL '
        function abs(x) { return x < 0 ? -x : x }
        FILENAME == ARGV[1] { for (i = 1; i <= 10; i++) sb[i] = $i; next }
        FILENAME == ARGV[2] { t0_sb = $1; wall = $2; next }
        FNR == 1 {
            n = split($0, h, ",")
            for (i = 1; i <= n; i++) col[h[i]] = i
            split("x y theta beta_castor phi_right phi_left phi_castor v omega energy", want, " ")
            for (i = 1; i <= 10; i++)
                if (!(want[i] in col)) { printf "FAIL: %s: no column %s in wheelsim CSV\n", name, want[i]; bad = 1; exit 1 }
            next
        }
        FNR == 2 { split($0, first, ",") }
        { last = $0 }
        END {
            if (bad) exit 1
            split(last, f, ",")
            worst = 0; wi = 1
            for (i = 1; i <= 9; i++) {
                dev = abs(f[col[want[i]]] - sb[i])
                if (dev > worst) { worst = dev; wi = i }
            }
            t0_ws = first[col["energy"]]
            t0dev = abs(t0_sb - t0_ws) / (t0_ws > 1 ? t0_ws : 1)
            printf "%s: worst final-state deviation %.3g (%s), initial energy deviation %.3g (relative)\n", \
                name, worst, want[wi], t0dev
            ok = worst <= stol && t0dev <= t0tol
            if (check_drift) {
                drift = abs(sb[10] - t0_sb) / t0_sb
                printf "%s: Simbody energy drift %.3g (relative), wall %s s\n", name, drift, wall
                ok = ok && drift <= dtol
            } else
                printf "%s: Simbody wall %s s\n", name, wall
            if (!ok) printf "FAIL: %s: beyond tolerance (state %g, energy %g, drift %g)\n", name, stol, t0tol, dtol
            exit !ok
        }' "$tmp/$name.simbody" "$tmp/$name.t0" "$tmp/$name.csv"
}

compare free "0,0,0,$half_pi,0,0,0,0.5,0.8" 0,0 10 1 || fail=1
compare torque "0,0,0,$half_pi,0,0,0,0,0" 1,2 4 0 || fail=1

[ "$fail" -eq 0 ] && echo "peer_simbody: Simbody and wheelsim agree"
exit "$fail"

#!/bin/sh
# Cross-check against an independent multibody engine: robots built in
# Simbody from bodies, pins and no-slip constraints ($BUILD/peer/simbody_*)
# must reproduce wheelsim, which integrates the generated reduced equations.
# The two share no code, only parameter values. Each Simbody robot is built by
# hand for one geometry, so the model under test is a frozen copy under
# tests/models/: HILARE's (hilare_paper.toml, class (2,0)) and a bicycle's
# (bicycle_peer.toml, class (1,1), steered). Every parameter value is read
# from the model (through wheelsim --describe), none is written here.
#
#   0. Simbody's kinematics: the wheel and fork speeds it derives from its own
#      constraint Jacobian equal the model's closed form at a generic state
#      (HILARE: the paper's S, eq. 12), so its pin angles carry the model's
#      signs.
#   a. free motion (HILARE: v = 0.5 m/s, omega = 0.8 rad/s, castor trailing,
#      10 s; the bicycle: v = 2 m/s, delta = 0.3 rad, ddelta = 0.1 rad/s, 6 s,
#      through a turn and the steering's drift);
#   b. constant torques from rest (HILARE (1, 2) N m, 4 s; the bicycle
#      tau_rear = -3 N m, tau_delta = 0.02 N m, 3 s, steering to about 0.5 rad);
#   c. the bicycle: a closed-loop run's logged torques, replayed (below).
# For (a) and (b): the initial kinetic energies agree, the final states agree,
# and in (a) Simbody conserves energy (a lateral no-slip row placed at the
# contact point instead of the wheel centre makes it lose about 6 % per s).
set -eu

BUILD=${BUILD:-build}
WHEELSIM=$BUILD/tests/sim/wheelsim_all
for b in "$BUILD/peer/simbody_hilare" "$BUILD/peer/simbody_bicycle" "$WHEELSIM"; do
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

# use PEER MODEL NPARAM: the peer and model under test, with the model's
# parameters ("NAME DEFAULT" per line of --describe's table) in $tmp/params
# and as --param options in $params.
use() {
    SIMBODY=$BUILD/peer/$1 MODEL=$2
    "$WHEELSIM" --describe "$MODEL" | awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 } on { print $1, $2 }' >"$tmp/params"
    [ "$(wc -l <"$tmp/params")" -eq "$3" ] || { echo "FAIL: --describe $MODEL gave $(wc -l <"$tmp/params") parameters, expected the peer's $3"; exit 1; }
    params=$(awk '{ printf " --param %s=%s", $1, $2 }' "$tmp/params")
}
value() { awk -v n="$1" '$1 == n { print $2 }' "$tmp/params"; }

# kinematics INIT NAME AWK: Simbody's q dot at the generic state INIT (no
# angle at a multiple of pi/2) against the closed form that AWK computes into
# e[1..nq] from s[] (INIT) and the parameters passed as -v.
kinematics() {
    init0=$1 name=$2 form=$3
    shift 3
    # shellcheck disable=SC2086
    "$SIMBODY" $params --init "$init0" --qdot >"$tmp/qdot" || { echo "FAIL: $SIMBODY --qdot failed"; return 1; }
    awk -v init="$init0" -v name="$name" "$@" '
        {
            split(init, s, ",")
            '"$form"'
            worst = 0
            for (i = 1; i <= NF; i++) {
                dev = $i - e[i]; if (dev < 0) dev = -dev
                scale = e[i] < 0 ? -e[i] : e[i]; if (scale < 1) scale = 1
                if (dev / scale > worst) { worst = dev / scale; wi = i }
            }
            # A small, well-conditioned least-squares solve: rounding near 1e-15.
            printf "kinematics: Simbody q dot vs %s: worst relative deviation %.3g (q dot %d)\n", name, worst, wi
            exit !(worst <= 1e-12)
        }' "$tmp/qdot" || { echo "FAIL: Simbody's wheel and fork speeds differ from $name"; return 1; }
}

# --- HILARE --------------------------------------------------------------------
use simbody_hilare hilare_paper 8
r=$(value r) L=$(value L) d=$(value d)
init0="0.1,0.2,0.3,0.7,0.4,0.5,0.6,0.5,0.8"
kinematics "$init0" "eq. 12" '
    th = s[3]; b = s[4]; v = s[8]; w = s[9]
    e[1] = -v * sin(th); e[2] = v * cos(th); e[3] = w
    e[4] = (v * cos(b) - (d + L * sin(b)) * w) / d
    e[5] = -(v + L * w) / r; e[6] = (v - L * w) / r
    e[7] = -(v * sin(b) + L * w * cos(b)) / r' -v r="$r" -v L="$L" -v d="$d" || fail=1

# --- a and b: Simbody against wheelsim ---------------------------------------
# compare NAME INIT INPUTS DURATION CHECK_DRIFT (1: also bound Simbody's
# energy drift). INPUTS is a constant torque list, or a CSV input history
# (a path) that both replay, interpolated linearly. The peer prints the
# model's state, in --describe's order, and the energy.
compare() {
    name="$MODEL $1" init=$2 duration=$4
    case $3 in
        */*) sim_in="--inputs $3" ws_in="--inputs $3" ;;
        *) sim_in="--torque $3" ws_in="--controller none --torque $3" ;;
    esac
    states=$("$WHEELSIM" --describe "$MODEL" | sed -n 's/^state x = \[q; nu\] ([^)]*): *//p')
    # shellcheck disable=SC2086
    if ! "$SIMBODY" $params --init "$init" $sim_in --duration "$duration" \
            --accuracy $SIM_ACC --stats >"$tmp/$1.simbody" 2>"$tmp/$1.stats"; then
        cat "$tmp/$1.stats"; echo "FAIL: $name: $SIMBODY failed"; return 1
    fi
    # shellcheck disable=SC2086
    if ! "$WHEELSIM" --model $MODEL $ws_in --init "$init" \
            --duration "$duration" $WS_TOL --out "$tmp/$1.csv" 2>"$tmp/$1.wheelsim"; then
        cat "$tmp/$1.wheelsim"; echo "FAIL: $name: wheelsim failed"; return 1
    fi
    sed 's/.*T0 \([^ ]*\) wall \([^ ]*\) s.*/\1 \2/' "$tmp/$1.stats" >"$tmp/$1.t0"
    awk -v name="$name" -v check_drift="$5" -v stol=$STATE_TOL -v t0tol=$T0_RTOL -v dtol=$DRIFT_RTOL \
        -v states="$states" '
        function abs(x) { return x < 0 ? -x : x }
        BEGIN { nx = split(states " energy", want, " ") - 1 }
        FILENAME == ARGV[1] { if (NF != nx + 1) { printf "FAIL: %s: the peer printed %d values, expected %d\n", name, NF, nx + 1; bad = 1; exit 1 }
                              for (i = 1; i <= NF; i++) sb[i] = $i; next }
        FILENAME == ARGV[2] { t0_sb = $1; wall = $2; next }
        FNR == 1 {
            n = split($0, h, ",")
            for (i = 1; i <= n; i++) col[h[i]] = i
            for (i = 1; i <= nx + 1; i++)
                if (!(want[i] in col)) { printf "FAIL: %s: no column %s in wheelsim CSV\n", name, want[i]; bad = 1; exit 1 }
            next
        }
        FNR == 2 { split($0, first, ",") }
        { last = $0 }
        END {
            if (bad) exit 1
            split(last, f, ",")
            worst = 0; wi = 1
            for (i = 1; i <= nx; i++) {
                dev = abs(f[col[want[i]]] - sb[i])
                if (dev > worst) { worst = dev; wi = i }
            }
            t0_ws = first[col["energy"]]
            t0dev = abs(t0_sb - t0_ws) / (t0_ws > 1 ? t0_ws : 1)
            printf "%s: worst final-state deviation %.3g (%s), initial energy deviation %.3g (relative)\n", \
                name, worst, want[wi], t0dev
            ok = worst <= stol && t0dev <= t0tol
            if (check_drift) {
                drift = abs(sb[nx + 1] - t0_sb) / t0_sb
                printf "%s: Simbody energy drift %.3g (relative), wall %s s\n", name, drift, wall
                ok = ok && drift <= dtol
            } else
                printf "%s: Simbody wall %s s\n", name, wall
            if (!ok) printf "FAIL: %s: beyond tolerance (state %g, energy %g, drift %g)\n", name, stol, t0tol, dtol
            exit !ok
        }' "$tmp/$1.simbody" "$tmp/$1.t0" "$tmp/$1.csv"
}

use simbody_hilare hilare_paper 8
compare free "0,0,0,$half_pi,0,0,0,0.5,0.8" 0,0 10 1 || fail=1
compare torque "0,0,0,$half_pi,0,0,0,0,0" 1,2 4 0 || fail=1

# --- the bicycle -----------------------------------------------------------------
# Kinematics: omega = v tan(delta) / Lw from the rear wheel's lateral row; each
# wheel's rolling speed is its centre's speed along its plane, v for the rear
# and v / cos(delta) for the front, so phi dot = -that / r.
use simbody_bicycle bicycle_peer 9
kinematics "0.1,0.2,0.3,0.4,0.5,0.6,1.5,0.3" "the bicycle's closed form" '
    th = s[3]; dl = s[4]; v = s[7]; z = s[8]
    e[1] = v * cos(th); e[2] = v * sin(th); e[3] = v * sin(dl) / cos(dl) / Lw; e[4] = z
    e[5] = -v / r; e[6] = -v / (r * cos(dl))' -v r="$(value r)" -v Lw="$(value Lw)" || fail=1
compare free "0,0,0,0.3,0,0,2,0.1" 0,0 6 1 || fail=1
compare torque "0,0,0,0,0,0,0,0" -3,0.02 3 0 || fail=1

# A closed-loop run: wheelsim's tracking controller drives the bicycle to
# (1.5, -0.4, 1.0), turning hard (the plan starts with the steering at
# -1.14 rad); its torques, logged every 5 ms, are replayed in Simbody and in
# wheelsim, both ending a step on every row, where the interpolated torques
# kink. The two replays must agree as above. Simbody's replay must also
# reach the goal within the default --goal-tol, 1 mm and 1 mrad: it differs
# from the closed loop only by the linear interpolation of the torques
# between rows, an O(h^2) error at h = 5 ms (measured 1.4e-5 m).
goal=1.5,-0.4,1.0
# shellcheck disable=SC2086
if ! "$WHEELSIM" --model $MODEL --to $goal $WS_TOL --dt-out 0.005 --out "$tmp/closed.csv" 2>"$tmp/closed.err"; then
    cat "$tmp/closed.err"; echo "FAIL: $MODEL: the closed-loop run missed its goal"; fail=1
else
    nx=$("$WHEELSIM" --describe "$MODEL" | sed -n 's/^state x = \[q; nu\] (--init, \([0-9]*\) values).*/\1/p')
    init=$(sed -n 2p "$tmp/closed.csv" | cut -d, -f2-$((nx + 1)))
    duration=$(tail -n 1 "$tmp/closed.csv" | cut -d, -f1)
    compare closed_loop "$init" "$tmp/closed.csv" "$duration" 0 || fail=1
    awk -v goal="$goal" '{ split(goal, g, ","); h = $3 - g[3]; h = atan2(sin(h), cos(h))
        d = sqrt(($1 - g[1])^2 + ($2 - g[2])^2)
        printf "closed loop: Simbody replays the controller to %.3g m and %.3g rad of the goal\n", d, (h < 0 ? -h : h)
        exit !(d <= 1e-3 && (h < 0 ? -h : h) <= 1e-3) }' "$tmp/closed_loop.simbody" ||
        { echo "FAIL: $MODEL: Simbody's replay of the closed loop ends beyond 1 mm / 1 mrad"; fail=1; }
fi

[ "$fail" -eq 0 ] && echo "peer_simbody: Simbody and wheelsim agree"
exit "$fail"

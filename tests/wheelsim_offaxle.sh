#!/bin/sh
# The (2,0) planner on a robot whose body origin is not on its fixed wheels'
# axle line (tests/models/off_axle_drive.toml: driven axle L behind the
# origin, so the flat point is (-L, 0)). The planner steers the flat point, the axle line's point
# nearest the origin, and maps it to the origin's posture; the run must reach
# the paper's goal and one that turns by 1 rad, exactly with the exact model
# and within 1 cm / 0.02 rad with a 20 % heavier plant.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
M=off_axle_drive
WSBIN=$WSALL

"$WSALL" --describe "$M" >"$tmp/describe" || fail "--describe $M failed"
# d: the flat point's body x, -L.
d=$(awk '$1 == "L" { print -$2 }' "$tmp/describe")
lt "$d" -0.01 || fail "test set-up: the model's axle offset L = '${d#-}'"
plant=$(awk '/^parameters/ { on = 1; next } /^[^ ]/ { on = 0 }
    on && ($1 == "m_c" || $1 == "I_c") && !/\[derived/ { printf "--plant-param %s=%.17g ", $1, 1.2 * $2 }' "$tmp/describe")

for goal in 1.5,-0.4,0 1.5,-0.4,1.0; do
    set -- $(echo "$goal" | tr , ' ')
    gx=$1 gy=$2 gt=$3
    ws 0 --model "$M" --to "$goal"
    set -- $(pose_error "$tmp/out.csv" "$gx" "$gy" "$gt")
    lt "$1" 1e-6 && lt "$2" 1e-6 || fail "--to $goal: final error $1 m, $2 rad"
    # The origin really is off the axle: it slides sideways at -d omega,
    # while the flat point (d, 0) never does (the fixed wheels' no-slip condition).
    # Central differences over 0.01 s rows: O(1e-4) m/s of truncation.
    set -- $(awk -F, -v cx="$(col "$tmp/out.csv" x)" -v cy="$(col "$tmp/out.csv" y)" \
        -v ct="$(col "$tmp/out.csv" theta)" -v d="$d" '
        NR > 1 { n++; X[n] = $cx; Y[n] = $cy; T[n] = $ct; t[n] = $1 }
        END {
            for (i = 2; i < n; i++) {
                h = t[i + 1] - t[i - 1]; s = sin(T[i]); c = cos(T[i])
                vx = (X[i + 1] - X[i - 1]) / h; vy = (Y[i + 1] - Y[i - 1]) / h
                w = (T[i + 1] - T[i - 1]) / h
                lat = -s * vx + c * vy            # origin, along body y
                flat = lat + d * w                # the point (d, 0)
                if (lat < 0) lat = -lat; if (flat < 0) flat = -flat
                if (lat > ml) ml = lat; if (flat > mf) mf = flat
            }
            printf "%.3e %.3e\n", ml, mf
        }' "$tmp/out.csv")
    lt 0.02 "$1" || fail "--to $goal: the origin hardly slides sideways ($1 m/s): is it off the axle?"
    lt "$2" 1e-3 || fail "--to $goal: the flat point slides sideways at $2 m/s"
    ok "--to $goal: error below 1e-6; the origin slides sideways up to $1 m/s, the flat point $2 m/s"
    # shellcheck disable=SC2086
    ws 0 --model "$M" --to "$goal" $plant --goal-tol 0.01,0.02
    set -- $(pose_error "$tmp/out.csv" "$gx" "$gy" "$gt")
    lt "$1" 0.01 && lt "$2" 0.02 || fail "--to $goal, +20 % mass and inertia: final error $1 m, $2 rad"
    ok "--to $goal, +20 % mass and inertia: error $1 m, $2 rad"
done

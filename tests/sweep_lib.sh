# tests/sweep_lib.sh: a run table for the tests of --table and scripts/sweep
# (sourced after wheelsim_lib.sh): the paper's manoeuvre (the paper's robot,
# SWEEP_MODEL, the default) perturbed. It is built from the model's
# --describe, so that it follows any edit of the model file: the first two
# base parameters (a derived one follows them) with a non-zero default are
# drawn, the first within 2 % of its
# value (normal), the second within 5 % (uniform), and the goal's x varies
# by row.

SWEEP_MODEL=${SWEEP_MODEL:-hilare}

# mc_table FILE ROWS: the table.
mc_table() {
    "$WS" --describe "$SWEEP_MODEL" >"$tmp/describe" || fail "--describe failed"
    awk -v rows="$2" '
        /^parameters/ { on = 1; next }
        /^[^ ]/ { on = 0 }
        on && /\[base\]$/ && $2 + 0 != 0 && n < 2 { name[n + 0] = $1; v[n + 0] = $2 + 0; n++ }
        END {
            if (n < 2) exit 1
            a = v[1] < 0 ? -v[1] : v[1]
            printf "run,%s~normal(%.17g,%.17g),%s~uniform(%.17g,%.17g),to_x\n", name[0], v[0],
                   (v[0] < 0 ? -v[0] : v[0]) * 0.02, name[1], v[1] - 0.05 * a, v[1] + 0.05 * a
            for (i = 1; i <= rows; i++) printf "mc%03d,,,%.3f\n", i, 1.0 + 0.02 * i
        }' "$tmp/describe" >"$1" || fail "the model has fewer than two non-zero parameters to draw"
}

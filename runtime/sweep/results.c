/* results.c: --table's result rows (see results.h). */
#include "results.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "slip.h"

/* A text field, quoted as CSV needs when it holds a comma, a quote or a
 * line break. */
static void text_field(ws_line *l, const char *s)
{
    char buf[2 * WS_REASON_LEN + 4];
    size_t n = 0;
    if (!s[strcspn(s, ",\"\r\n")]) {
        ws_line_str(l, s);
        return;
    }
    buf[n++] = '"';
    for (; *s && n + 3 < sizeof buf; s++) {
        if (*s == '"')
            buf[n++] = '"';
        buf[n++] = *s == '\n' || *s == '\r' ? ' ' : *s;
    }
    buf[n++] = '"';
    buf[n] = '\0';
    ws_line_str(l, buf);
}

void ws_results_header(ws_line *l, const ws_table *t, const ws_model *m, int timing)
{
    static const char *const figures[] = { "status", "pos_err", "head_err", "x", "y", "theta", "t" };
    static const char *const tail[] = { "mu_req", "mu_wheel", "mu_t", "energy_residual", "rhs_evals", "steps" };
    char name[256];
    size_t k;
    int j;
    ws_line_str(l, "row");
    ws_line_str(l, "run");
    for (j = 0; j < t->ncol; j++) {
        const char *head = t->col[j].head, *tilde = strchr(head, '~');
        if (j == t->run_col)
            continue;
        /* A drawn column's values are its draws: it is named by what it sets. */
        snprintf(name, sizeof name, "%.*s", tilde ? (int)(tilde - head) : (int)strlen(head), head);
        text_field(l, name);
    }
    for (k = 0; k < sizeof figures / sizeof figures[0]; k++)
        ws_line_str(l, figures[k]);
    for (j = 0; j < m->ntau; j++) {
        snprintf(name, sizeof name, "peak_%s", m->tau_names[j]);
        ws_line_str(l, name);
    }
    for (j = 0; j < m->ntau; j++) {
        snprintf(name, sizeof name, "peak_d%s", m->q_names[m->driven_q[j]]);
        ws_line_str(l, name);
    }
    for (k = 0; k < sizeof tail / sizeof tail[0]; k++)
        ws_line_str(l, tail[k]);
    if (timing)
        ws_line_str(l, "wall_s");
    ws_line_str(l, "reason");
}

/* The run's figures, or as many empty fields when it did not start. */
static void figures(ws_line *l, const ws_run_result *res, const ws_model *m, int timing)
{
    const int started = res->rows > 0;
    const int n = 6 + 2 * m->ntau + 6 + (timing != 0);
    int j;
    if (!started) {
        for (j = 0; j < n; j++)
            ws_line_str(l, "");
        return;
    }
    ws_line_num(l, res->pos_err);
    ws_line_num(l, res->head_err);
    for (j = 0; j < 3; j++)
        ws_line_num(l, res->pose[j]);
    ws_line_num(l, res->t);
    for (j = 0; j < m->ntau; j++)
        ws_line_num(l, res->peak_tau[j]);
    for (j = 0; j < m->ntau; j++)
        ws_line_num(l, res->peak_speed[j]);
    if (res->mu_wheel >= 0) {
        ws_line_num(l, res->mu_req);
        ws_line_str(l, ws_wheel_name(m, res->mu_wheel));
        ws_line_num(l, res->mu_t);
    } else {
        ws_line_str(l, "");
        ws_line_str(l, "");
        ws_line_str(l, "");
    }
    ws_line_num(l, res->energy_residual);
    ws_line_num(l, (double)res->rhs_evals);
    ws_line_num(l, (double)res->steps);
    if (timing)
        ws_line_num(l, res->wall);
}

int ws_results_row(ws_line *l, const ws_table *t, int row, const char *id, const double v[],
                   const ws_run_result *res, const ws_model *m, int timing, int flush)
{
    const char *const *cell = t->cell + (size_t)row * (size_t)t->ncol;
    const int cells = t->ncells[row] == t->ncol;
    int j;
    ws_line_num(l, (double)(row + 1));
    text_field(l, id);
    for (j = 0; j < t->ncol; j++) {
        if (j == t->run_col)
            continue;
        if (t->col[j].draw != WS_DRAW_NONE && isfinite(v[j]))
            ws_line_num(l, v[j]);
        else
            text_field(l, cells && t->col[j].draw == WS_DRAW_NONE ? cell[j] : "");
    }
    ws_line_str(l, ws_run_status_name(res->status));
    figures(l, res, m, timing);
    text_field(l, res->reason);
    return ws_line_end(l, flush);
}

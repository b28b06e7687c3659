/* test_steer.c: the steering solver (runtime/plan/steer.c) on every model of the
 * registry with steering coordinates (models/ and tests/models/), at their
 * default parameters: the rows it solves, the rates by the implicit-function
 * theorem against differences along a motion, the singularities it reports,
 * and the branch rule. Admissible twists come from the model's own
 * body_twist at a random steering, so the test needs no closed form. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "model_check.h"
#include "steer.h"

#define SEED 0x5354454552ULL  /* "STEER" */
#define SAMPLES 300
#define PI 3.14159265358979323846
#define FOR_EACH_STEERED(m) \
    for (const ws_model *const *mp_ = ws_models; (m = *mp_) != NULL; mp_++) if (m->nsteer > 0)

/* The solver stops at row sines below 1e-12 and its last Newton step takes
 * them to rounding; 1e-10 leaves a factor 100 for the sine's own rounding
 * at wheel speeds down to 1e-4 of the twist's size. */
#define ROW_BOUND 1e-10

/* Steering angles drawn within +-1.2 rad of straight ahead: every model's
 * velocity rows are regular there (tan 1.2 = 2.6), and the start of each
 * solve lies within 0.3 rad of the solution, well inside one branch. */
#define SIGMA_RANGE 1.2
#define START_OFFSET 0.3

typedef struct sample {
    double p[64], q[WS_STEER_MAX_Q], nu[16], sigma[WS_STEER_MAX], twist[3];
} sample;

/* A random admissible twist: the model's body twist at a random steering
 * and random eta (the castors' and wheels' angles do not enter). */
static void admissible(const ws_model *m, const double p[], mc_rng *rng, sample *s)
{
    int j;
    memset(s->q, 0, sizeof s->q);
    for (j = 0; j < m->nsteer; j++) {
        s->sigma[j] = mc_uniform(rng, -SIGMA_RANGE, SIGMA_RANGE);
        s->q[m->steer_q[j]] = s->sigma[j];
    }
    for (j = 0; j < m->nnu; j++)
        s->nu[j] = mc_uniform(rng, -2.0, 2.0);
    m->body_twist(s->q, s->nu, p, s->twist);
}

static double worst_row(const ws_steer *st, const double sigma[], const double twist[3])
{
    double r[WS_STEER_MAX], w = 0.0;
    assert_int_equal(ws_steer_residual(st, sigma, twist, r), WS_STEER_OK);
    for (int k = 0; k < st->nrow; k++)
        if (fabs(r[k]) > w)
            w = fabs(r[k]);
    return w;
}

static int wheels_rolling_back(const ws_model *m, const ws_steer *st, const double sigma[],
                               const double twist[3])
{
    double q[WS_STEER_MAX_Q] = { 0 }, beta[WS_STEER_MAX];
    int n = 0;
    for (int j = 0; j < m->nsteer; j++)
        q[m->steer_q[j]] = sigma[j];
    m->steering_angles(q, st->p, beta);
    for (int k = 0; k < st->nrow; k++) {
        const double a = st->alpha[k] + beta[k];
        const double ux = twist[0] - twist[2] * st->y[k], uy = twist[1] + twist[2] * st->x[k];
        if (-sin(a) * ux + cos(a) * uy < 0.0)
            n++;
    }
    return n;
}

/* Solving from near a random steering restores rows of rounding size, and
 * each wheel's angle modulo pi (its branch is the start's). */
static void test_rows_vanish_at_admissible_twists(void **state)
{
    const ws_model *m;
    mc_rng rng;
    (void)state;
    mc_rng_seed(&rng, SEED);
    FOR_EACH_STEERED(m) {
        double p[64], worst = 0.0;
        ws_steer st;
        assert_true(m->nparam <= 64 && m->nnu <= 16);
        m->params_default(p);
        assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
        for (int i = 0; i < SAMPLES; i++) {
            sample s;
            double sigma[WS_STEER_MAX], q[WS_STEER_MAX_Q] = { 0 }, b0[WS_STEER_MAX], b1[WS_STEER_MAX];
            int wheel = 0, status;
            admissible(m, p, &rng, &s);
            for (int j = 0; j < m->nsteer; j++)
                sigma[j] = s.sigma[j] + mc_uniform(&rng, -START_OFFSET, START_OFFSET);
            status = ws_steer_solve(&st, s.twist, WS_STEER_NEAREST, sigma, &wheel);
            if (status != WS_STEER_OK)
                fail_msg("%s sample %d: %s (wheel %d)", m->name, i, ws_steer_status_text(status), wheel);
            worst = fmax(worst, worst_row(&st, sigma, s.twist));
            m->steering_angles(s.q, p, b0);
            for (int j = 0; j < m->nsteer; j++)
                q[m->steer_q[j]] = sigma[j];
            m->steering_angles(q, p, b1);
            for (int k = 0; k < st.nrow; k++)
                if (fabs(remainder(b1[k] - b0[k], PI)) > 1e-8)
                    fail_msg("%s sample %d: wheel %d at %.17g, not %.17g mod pi", m->name, i,
                             st.wheel[k], b1[k], b0[k]);
        }
        if (worst > ROW_BOUND)
            fail_msg("%s: row residual %.3g > %.3g", m->name, worst, ROW_BOUND);
        printf("%-18s %d steerable wheel(s), %d coordinate(s): worst row %.2e over %d twists\n",
               m->name, st.nrow, st.nsteer, worst, SAMPLES);
    }
}

/* Random twists, admissible or not: a solution must make the rows vanish;
 * only rows that outnumber the coordinates may have none, and then no sigma
 * on a fine grid comes near satisfying them (one coordinate) -- the solver
 * did not give up on a solvable twist. Independent wheels solve every twist. */
static void test_random_twists_are_solved_or_refused(void **state)
{
    const ws_model *m;
    mc_rng rng;
    (void)state;
    mc_rng_seed(&rng, SEED + 1);
    FOR_EACH_STEERED(m) {
        double p[64];
        int refused = 0;
        ws_steer st;
        m->params_default(p);
        assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
        for (int i = 0; i < SAMPLES; i++) {
            double tw[3], sigma[WS_STEER_MAX] = { 0 };
            int status, wheel;
            for (int j = 0; j < 3; j++)
                tw[j] = mc_uniform(&rng, -1.0, 1.0);
            status = ws_steer_solve(&st, tw, WS_STEER_NEAREST, sigma, &wheel);
            if (status == WS_STEER_OK) {
                assert_true(worst_row(&st, sigma, tw) <= ROW_BOUND);
                continue;
            }
            if (status != WS_STEER_NO_SOLUTION || st.nrow <= st.nsteer)
                fail_msg("%s twist (%g, %g, %g): %s", m->name, tw[0], tw[1], tw[2],
                         ws_steer_status_text(status));
            refused++;
            assert_true(wheel >= 0 && wheel < m->nwheel);
            if (st.nsteer == 1) {
                /* A grid of 3e-4 rad, then 3e-7 rad about its best point:
                 * a root would show as rows below ~1e-6 (slopes of order 1). */
                const double step = 2.0 * PI / 20000;
                double best = 1.0, at = 0.0;
                for (int g = 0; g <= 20000; g++) {
                    double sg = -PI + step * g, w = worst_row(&st, &sg, tw);
                    if (w < best) {
                        best = w;
                        at = sg;
                    }
                }
                for (int g = -1000; g <= 1000; g++) {
                    double sg = at + step * g / 1000;
                    best = fmin(best, worst_row(&st, &sg, tw));
                }
                if (best < 1e-5)
                    fail_msg("%s: refused a twist that sigma meets to %.2g", m->name, best);
            }
        }
        printf("%-18s random twists: %d of %d have no steering\n", m->name, refused, SAMPLES);
    }
}

/* Along sigma(t) = sigma0 + zeta t at constant eta, the model's admissible
 * twist moves; the implicit-function rates at t = 0 from that twist and its
 * central difference (step 1e-5 s, error ~1e-10 relative) give zeta back. */
static void test_rates_match_the_motion(void **state)
{
    const ws_model *m;
    mc_rng rng;
    (void)state;
    mc_rng_seed(&rng, SEED + 2);
    FOR_EACH_STEERED(m) {
        double p[64], worst = 0.0;
        ws_steer st;
        m->params_default(p);
        assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
        for (int i = 0; i < SAMPLES; i++) {
            const double h = 1e-5;
            sample s;
            double zeta[WS_STEER_MAX], got[WS_STEER_MAX], tp[3], tm[3], td[3], q[WS_STEER_MAX_Q];
            int status, wheel;
            admissible(m, p, &rng, &s);
            for (int j = 0; j < m->nsteer; j++)
                zeta[j] = mc_uniform(&rng, -1.0, 1.0);
            memcpy(q, s.q, sizeof q);
            for (int j = 0; j < m->nsteer; j++)
                q[m->steer_q[j]] = s.sigma[j] + h * zeta[j];
            m->body_twist(q, s.nu, p, tp);
            for (int j = 0; j < m->nsteer; j++)
                q[m->steer_q[j]] = s.sigma[j] - h * zeta[j];
            m->body_twist(q, s.nu, p, tm);
            for (int j = 0; j < 3; j++)
                td[j] = (tp[j] - tm[j]) / (2.0 * h);
            status = ws_steer_rate(&st, s.sigma, s.twist, td, got, &wheel);
            if (status != WS_STEER_OK)
                fail_msg("%s sample %d: %s", m->name, i, ws_steer_status_text(status));
            for (int j = 0; j < m->nsteer; j++)
                worst = fmax(worst, fabs(got[j] - zeta[j]));
        }
        /* The difference's rounding, ~1e-16/1e-5 relative to twists of
         * order 1 amplified by the rows' sensitivity (a few at 1.2 rad),
         * and dbeta/dsigma's ~1e-10: 1e-7 rad/s of rates of order 1. */
        if (worst > 1e-7)
            fail_msg("%s: rate error %.3g rad/s", m->name, worst);
        printf("%-18s rates: worst error %.2e rad/s\n", m->name, worst);
    }
}

/* A twist turning about a steerable wheel's centre leaves that wheel's
 * angle free; so does the zero twist. Both are reported, naming it. */
static void test_icr_at_a_wheel_is_reported(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_STEERED(m) {
        double p[64], sigma[WS_STEER_MAX] = { 0 }, zeta[WS_STEER_MAX];
        const double rest[3] = { 0, 0, 0 }, td[3] = { 0, 0, 1 };
        ws_steer st;
        int wheel;
        m->params_default(p);
        assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
        for (int k = 0; k < st.nrow; k++) {
            const double tw[3] = { st.y[k] * 0.7, -st.x[k] * 0.7, 0.7 };
            wheel = -2;
            assert_int_equal(ws_steer_solve(&st, tw, WS_STEER_NEAREST, sigma, &wheel), WS_STEER_ICR_AT_WHEEL);
            assert_int_equal(wheel, st.wheel[k]);
            assert_int_equal(ws_steer_rate(&st, sigma, tw, td, zeta, &wheel), WS_STEER_ICR_AT_WHEEL);
            for (int j = 0; j < st.nsteer; j++)
                assert_true(sigma[j] == 0.0);   /* left as it was */
        }
        assert_int_equal(ws_steer_solve(&st, rest, WS_STEER_NEAREST, sigma, &wheel), WS_STEER_ICR_AT_WHEEL);
    }
}

/* Started on the other branch (every coordinate turned by pi), Newton stays
 * there; ROLL_FORWARD never leaves more wheels rolling against their
 * centre's velocity, and on some twists of every model it leaves fewer. */
static void test_roll_forward_picks_the_branch(void **state)
{
    const ws_model *m;
    mc_rng rng;
    (void)state;
    mc_rng_seed(&rng, SEED + 3);
    FOR_EACH_STEERED(m) {
        double p[64];
        int fewer = 0;
        ws_steer st;
        m->params_default(p);
        assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
        for (int i = 0; i < SAMPLES; i++) {
            sample s;
            double near[WS_STEER_MAX], fwd[WS_STEER_MAX];
            int nb, fb;
            admissible(m, p, &rng, &s);
            for (int j = 0; j < m->nsteer; j++)
                near[j] = fwd[j] = s.sigma[j] + PI;
            assert_int_equal(ws_steer_solve(&st, s.twist, WS_STEER_NEAREST, near, NULL), WS_STEER_OK);
            assert_int_equal(ws_steer_solve(&st, s.twist, WS_STEER_ROLL_FORWARD, fwd, NULL), WS_STEER_OK);
            assert_true(worst_row(&st, fwd, s.twist) <= ROW_BOUND);
            nb = wheels_rolling_back(m, &st, near, s.twist);
            fb = wheels_rolling_back(m, &st, fwd, s.twist);
            assert_true(fb <= nb);
            fewer += fb < nb;
        }
        if (fewer == 0)
            fail_msg("%s: ROLL_FORWARD never changed the branch", m->name);
    }
}

static void test_bad_input_is_refused(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_STEERED(m) {
        double p[64], sigma[WS_STEER_MAX] = { 0 };
        const double tw[3] = { NAN, 0, 0 };
        ws_steer st;
        m->params_default(p);
        assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
        assert_int_equal(ws_steer_solve(&st, tw, WS_STEER_NEAREST, sigma, NULL), WS_STEER_BAD_INPUT);
        break;
    }
    for (const ws_model *const *mp = ws_models; (m = *mp) != NULL; mp++)
        if (m->nsteer == 0) {
            double p[64];
            ws_steer st;
            m->params_default(p);
            assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_BAD_INPUT);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_vanish_at_admissible_twists),
        cmocka_unit_test(test_random_twists_are_solved_or_refused),
        cmocka_unit_test(test_rates_match_the_motion),
        cmocka_unit_test(test_icr_at_a_wheel_is_reported),
        cmocka_unit_test(test_roll_forward_picks_the_branch),
        cmocka_unit_test(test_bad_input_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

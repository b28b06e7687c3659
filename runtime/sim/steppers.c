/* steppers.c: the odeiv2 steppers a run may name, in one table (see sim.h). */
#include "sim.h"

#include <stdio.h>
#include <string.h>

/* Every stepper --stepper offers, in the order the list names them; the
 * implicit ones need the model's rhs_jacobian. */
static const struct {
    const char *name;
    const gsl_odeiv2_step_type *const *type;
    int implicit;
} steppers[] = {
    { "rk8pd", &gsl_odeiv2_step_rk8pd, 0 },
    { "rkf45", &gsl_odeiv2_step_rkf45, 0 },
    { "rkck", &gsl_odeiv2_step_rkck, 0 },
    { "rk4", &gsl_odeiv2_step_rk4, 0 },
    { "msadams", &gsl_odeiv2_step_msadams, 0 },
    { "msbdf", &gsl_odeiv2_step_msbdf, 1 },
    { "rk4imp", &gsl_odeiv2_step_rk4imp, 1 },
    { "bsimp", &gsl_odeiv2_step_bsimp, 1 },
};
#define NSTEPPERS (sizeof steppers / sizeof steppers[0])

const gsl_odeiv2_step_type *ws_sim_stepper(const char *name)
{
    size_t i;
    for (i = 0; i < NSTEPPERS; i++)
        if (strcmp(name, steppers[i].name) == 0)
            return *steppers[i].type;
    return NULL;
}

int ws_sim_stepper_implicit(const gsl_odeiv2_step_type *type)
{
    size_t i;
    for (i = 0; i < NSTEPPERS; i++)
        if (type == *steppers[i].type)
            return steppers[i].implicit;
    return 0;
}

const char *ws_sim_stepper_name(size_t i, int *implicit)
{
    if (i >= NSTEPPERS)
        return NULL;
    if (implicit)
        *implicit = steppers[i].implicit;
    return steppers[i].name;
}

size_t ws_sim_stepper_list(char *buf, size_t n)
{
    size_t i, len = 0;
    if (n > 0)
        buf[0] = '\0';
    for (i = 0; i < NSTEPPERS; i++) {
        const char *sep = i == 0 ? "" : i + 1 < NSTEPPERS ? ", " : " or ";
        const int k = snprintf(buf + (len < n ? len : n), len < n ? n - len : 0, "%s%s", sep, steppers[i].name);
        len += k > 0 ? (size_t)k : 0;
    }
    return len;
}

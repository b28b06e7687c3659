/* python_reference MODEL DIR FUNCTION...: the oracle of tests/python/: each
 * FUNCTION of MODEL evaluated point by point through the descriptor of the
 * static build (wheelsim's objects, not libwheeldyn.so), with its own list
 * of the functions' arguments and outputs, so that a wrong entry of the
 * Python interface's table is caught. DIR/FUNCTION.in holds the points, one
 * after the other, each its arguments and then the parameter vector, as raw
 * doubles; DIR/FUNCTION.out gets each point's outputs one after the other. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wheel_model.h"

/* Each function's argument and output sizes, by name, and the call. */
static int sizes(const ws_model *m, const char *f, int *in, int *out)
{
    const int nq = m->nq, nx = m->nq + m->nnu, nu = m->nnu, nt = m->ntau, np = m->nparam;
    const int nw = m->nwheel, ns = m->nsteerable;
#define IS(name, i, o) if (!strcmp(f, name)) { *in = (i) + np; *out = (o); return 0; }
    IS("rhs", nx + nt, nx) IS("dynamics", nx, nu * nu + nu + nu * nt + nq) IS("kinetic_energy", nx, 1)
    IS("constraint_matrix", nq, m->nc * nq) IS("null_space", nq, nq * nu) IS("mass_matrix", nq, nq * nq)
    IS("bias_forces", 2 * nq, nq) IS("reduced_mass", nq, nu * nu) IS("reduced_bias", nq + nu, nu)
    IS("input_map", nq, nu * nt) IS("constraint_forces", nx + nt, m->nc) IS("contact_forces", nx + nt, 2 * nw)
    IS("normal_loads", nx + nu, nw) IS("inverse_dynamics", nx + nu, nt)
    IS("rhs_jacobian", nx + nt, nx * nx + nx * nt) IS("rhs_param_jacobian", nx + nt, nx * np)
    IS("wheel_speeds", nx, nw) IS("odometry", nq + m->nsteer + nw, nu) IS("velocity_map", nq, nu * nq)
    IS("body_twist", nq + nu, 3) IS("steering_angles", nq, ns) IS("steering_jacobian", nq, ns * m->nsteer)
    IS("castor_trail", 3, m->ncastor) IS("check_values", 0, m->ncheck)
    IS("wheel_geometry", 0, WS_WHEEL_NGEO * nw)
#undef IS
    return -1;
}

static void call(const ws_model *m, const char *f, const double *a, int nargs, double *o)
{
    const int nq = m->nq, nx = m->nq + m->nnu, nu = m->nnu, nt = m->ntau;
    const double *p = a + nargs;
#define A1(name) if (!strcmp(f, #name)) { m->name(a, p, o); return; }
#define A2(name, k) if (!strcmp(f, #name)) { m->name(a, a + (k), p, o); return; }
    A1(constraint_matrix) A1(null_space) A1(mass_matrix) A1(reduced_mass) A1(input_map)
    A1(wheel_speeds) A1(velocity_map) A1(steering_angles) A1(steering_jacobian)
    A2(rhs, nx) A2(bias_forces, nq) A2(reduced_bias, nq) A2(constraint_forces, nx)
    A2(contact_forces, nx) A2(normal_loads, nx) A2(inverse_dynamics, nx) A2(rhs_param_jacobian, nx)
    A2(odometry, nq) A2(body_twist, nq)
#undef A1
#undef A2
    if (!strcmp(f, "dynamics"))
        m->dynamics(a, p, o, o + nu * nu, o + nu * nu + nu, o + nu * nu + nu + nu * nt);
    else if (!strcmp(f, "kinetic_energy"))
        o[0] = m->kinetic_energy(a, p);
    else if (!strcmp(f, "rhs_jacobian"))
        m->rhs_jacobian(a, a + nx, p, o, o + nx * nx);
    else if (!strcmp(f, "castor_trail"))
        m->castor_trail(p, a, o);
    else if (!strcmp(f, "check_values"))
        m->check_values(p, o);
    else if (!strcmp(f, "wheel_geometry"))
        m->wheel_geometry(p, o);
}

static int run(const ws_model *m, const char *dir, const char *f)
{
    char path[4096];
    int in, out;
    double a[4096], o[4096];
    FILE *fi, *fo;
    if (sizes(m, f, &in, &out) || in > 4096 || out > 4096) {
        fprintf(stderr, "python_reference: %s: unknown function or too large\n", f);
        return 1;
    }
    snprintf(path, sizeof path, "%s/%s.in", dir, f);
    fi = fopen(path, "rb");
    snprintf(path, sizeof path, "%s/%s.out", dir, f);
    fo = fopen(path, "wb");
    if (!fi || !fo) {
        fprintf(stderr, "python_reference: %s: cannot open its files in %s\n", f, dir);
        return 1;
    }
    while (fread(a, sizeof(double), (size_t)in, fi) == (size_t)in) {
        call(m, f, a, in - m->nparam, o);
        fwrite(o, sizeof(double), (size_t)out, fo);
    }
    fclose(fi);
    return fclose(fo) != 0;
}

int main(int argc, char **argv)
{
    int i, k, failed = 0;
    if (argc < 3)
        return 2;
    for (i = 0; ws_models[i] && strcmp(ws_models[i]->name, argv[1]); i++)
        ;
    if (!ws_models[i]) {
        fprintf(stderr, "python_reference: no model %s\n", argv[1]);
        return 2;
    }
    for (k = 3; k < argc; k++)
        failed |= run(ws_models[i], argv[2], argv[k]);
    return failed;
}

/* wheel_model.h: the descriptor through which the runtime sees one generated model.
 *
 * wheelgen writes generated/<name>_model.c, which fills one `const ws_model`
 * named <name>_model. The generated <name>.c/.h stay free of this header: the
 * glue file adapts them (flat double parameter vector -> <name>_params).
 *
 * All arrays are flat and row-major; all sizes are given by the fields below.
 * Parameter vectors hold the model's parameters in model-file order. */
#ifndef WHEEL_MODEL_H
#define WHEEL_MODEL_H

typedef struct ws_model {
    const char *name;          /* model name, the prefix of its generated C */
    const char *source;        /* model file it was generated from */
    int nq;                    /* generalised coordinates q = [x y theta beta.. sigma.. phi..] */
    int nnu;                   /* independent velocities nu = [eta; zeta]: delta_m + nsteer */
    int ntau;                  /* inputs: wheel torques, steering torques, castor steering torques */
    int nc;                    /* constraint rows of A */
    int nparam;                /* parameters */
    int ncastor;               /* castors, whose steering angles follow theta in q */
    int nwheel;                /* wheels, whose angles end q */
    int nsteer;                /* steering coordinates sigma, after the castors in q; zeta = their rates */
    int nsteerable;            /* steerable wheels, whose beta steering_angles gives */
    const char *const *q_names;      /* nq:     "x", "y", "theta", "beta_castor", "phi_right", ... */
    const char *const *nu_names;     /* nnu:    "v", "omega" */
    const char *const *tau_names;    /* ntau:   "tau_right", "tau_left" */
    const char *const *tau_units;    /* ntau:   "N m", or "V" for a motor's voltage; NULL: all "N m" */
    const char *const *param_names;  /* nparam: in model-file order */
    const char *const *param_units;  /* nparam */
    const double *nu_body;     /* delta_m x 3: row k of eta on the body twist (v_x, v_y, omega),
                                * when these rows are constants; NULL when they vary with the
                                * parameters or the steering (velocity_map gives them then) */
    /* 1 when H (reduced_mass_constant) or E (input_map_constant) is built
     * from the parameters alone, the same at every state; else 0. */
    int reduced_mass_constant;
    int input_map_constant;
    const int *driven_q;       /* ntau: index into q of the coordinate each input drives */
    const int *castor_q;       /* ncastor: index into q of each castor's steering angle */
    const int *steer_q;        /* nsteer: index into q of each steering coordinate */
    const char *const *param_docs;   /* nparam: each parameter's doc string */
    int mobility_degree;       /* Campion's class (delta_m, delta_s): the platform's */
    int steer_degree;          /* degrees of freedom, and of steering */

    /* The bounds wheelgen checked at the defaults, for any parameter vector:
     * check_values(p, out) fills out[ncheck] with the checked quantities;
     * check_bound[k] is one of WS_BOUND_* (must be > 0, >= 0, or finite
     * only); check_what[k] names the quantity ("wheel 'right' radius") and
     * check_text[k] is its expression as written in the model file. */
    int ncheck;
    const char *const *check_what;
    const char *const *check_text;
    const int *check_bound;
    void (*check_values)(const double p[], double out[]);

    /* Model defaults, p[nparam]. */
    void (*params_default)(double p[]);
    /* Derived parameters, whose model-file value is an expression of others:
     * param_expr[k] is that expression and param_from[k] the parameters it
     * reads ("m_b, m_p"), both "" for a base parameter; derive_params(p)
     * recomputes every derived entry of p from the others. All three are NULL
     * in a model without derived parameters. */
    const char *const *param_expr;
    const char *const *param_from;
    void (*derive_params)(double p[]);
    /* Steering limits, NULL in a model without any: steer_limit[nsteer] is
     * the largest |sigma| of each steering coordinate (0: none), and
     * castor_range[2 * ncastor] each castor's [lo, hi] of beta (lo > hi: none). */
    const double *steer_limit;
    const double *castor_range;
    /* Steering angle of each castor when it trails behind its axis while the
     * platform moves with the body twist (v_x, v_y, omega): beta[ncastor]. */
    void (*castor_trail)(const double p[], const double twist[3], double beta[]);

    /* The generated equations; see generated/<name>.h for each one's meaning. */
    void (*constraint_matrix)(const double q[], const double p[], double A[]);   /* nc x nq */
    void (*null_space)(const double q[], const double p[], double S[]);          /* nq x nnu */
    void (*mass_matrix)(const double q[], const double p[], double M[]);         /* nq x nq */
    void (*bias_forces)(const double q[], const double qdot[], const double p[], double V[]); /* nq */
    void (*reduced_mass)(const double q[], const double p[], double H[]);        /* nnu x nnu */
    void (*reduced_bias)(const double q[], const double nu[], const double p[], double h[]); /* nnu */
    void (*input_map)(const double q[], const double p[], double E[]);           /* nnu x ntau */
    void (*rhs)(const double x[], const double tau[], const double p[], double xdot[]); /* nq+nnu */
    /* H, h, E and qdot = S nu at x in one call that shares the sines and
     * cosines; NULL in a hand-written model without it. */
    void (*dynamics)(const double x[], const double p[], double H[], double h[], double E[], double qdot[]);
    double (*kinetic_energy)(const double x[], const double p[]);
    /* Q = B tau - D (nq): the inputs less the joints' friction and motor
     * back-EMF; NULL in a model without motors or friction, whose Q is B tau
     * (1 at each input's coordinate). */
    void (*joint_forces)(const double qdot[], const double tau[], const double p[], double Q[]);
    /* The firmware API. A model without one (see its report) leaves it NULL. */
    void (*constraint_forces)(const double x[], const double tau[], const double p[], double lambda[]); /* nc */
    void (*contact_forces)(const double x[], const double tau[], const double p[], double F[]);  /* 2 per wheel */
    void (*normal_loads)(const double x[], const double nudot[], const double p[], double N[]);  /* 1 per wheel */
    void (*inverse_dynamics)(const double x[], const double nudot[], const double p[], double tau[]); /* ntau */
    void (*rhs_jacobian)(const double x[], const double tau[], const double p[], double Jx[], double Jtau[]);
    void (*rhs_param_jacobian)(const double x[], const double tau[], const double p[], double Jp[]);
    void (*wheel_speeds)(const double x[], const double p[], double dphi[]);                     /* 1 per wheel */
    /* dphi_measured[nsteer + nwheel]: the steering rates, then the wheel rates. */
    void (*odometry)(const double q[], const double dphi_measured[], const double p[], double nu[]); /* nnu */
    void (*velocity_map)(const double q[], const double p[], double N[]);       /* nnu x nq */
    void (*body_twist)(const double q[], const double nu[], const double p[], double twist[]); /* 3 */
    void (*steering_angles)(const double q[], const double p[], double beta[]); /* nsteerable */
    /* d beta / d sigma of steering_angles, nsteerable x nsteer, row-major. */
    void (*steering_jacobian)(const double q[], const double p[], double dbeta[]);

    /* Wheel geometry, in model-file order, for planners and drawings.
     * wheel_type[k] is one of WS_WHEEL_*; wheel_steer_q1[k] is 1 + the index
     * into q of a castor's steering angle, else 0; wheel_steerable1[k] is
     * 1 + the index of a steerable wheel's angle in steering_angles(), else 0.
     * wheel_geometry(p, out) fills out[WS_WHEEL_NGEO * nwheel] at the
     * parameters p: per wheel (Campion's alpha, l, beta) the axis (wheel
     * centre, castor steering axis) x = l cos alpha and y = l sin alpha in
     * the body frame; the angle alpha + beta of a fixed or Swedish wheel,
     * alpha of a castor or steerable wheel (add its beta); the castor's
     * offset d (0 for the others); the radius; a Swedish wheel's roller
     * angle gamma (0 for the others), its one force direction being
     * (-sin, cos) of alpha + beta + gamma. The wheel's axle, its no-slip
     * normal, points along (cos, sin) of alpha + beta, and it rolls along
     * (-sin, cos) of it; a castor's wheel centre is the axis plus
     * d (sin, -cos) of alpha + beta. */
    const char *const *wheel_names;
    const int *wheel_type;
    const int *wheel_steer_q1;
    const int *wheel_steerable1;
    void (*wheel_geometry)(const double p[], double out[]);

    /* Where the velocities stop spanning the admissible motions (S is
     * singular): singular_values(p, q, out) fills out[nsingular] with
     * quantities that vanish there, singular_text[k] names each in the
     * model's names ("cos(delta)"). None: nsingular 0. */
    int nsingular;
    const char *const *singular_text;
    void (*singular_values)(const double p[], const double q[], double out[]);
} ws_model;

/* The glue names these constants (wheelgen's glue spec): the values are the
 * runtime's own, and a name either side lacks fails to compile. */
enum { WS_WHEEL_FIXED = 0, WS_WHEEL_CASTOR = 1, WS_WHEEL_STEERABLE = 2, WS_WHEEL_SWEDISH = 3 };
/* check_bound: the value must be finite and also > 0, >= 0, or nothing more. */
enum { WS_BOUND_FINITE = 0, WS_BOUND_POSITIVE = 1, WS_BOUND_NONNEGATIVE = 2 };
enum { WS_WHEEL_X, WS_WHEEL_Y, WS_WHEEL_ANGLE, WS_WHEEL_OFFSET, WS_WHEEL_RADIUS, WS_WHEEL_ROLLER, WS_WHEEL_NGEO };

/* Every model linked into wheelsim, NULL-terminated (build/model_registry.c). */
extern const ws_model *const ws_models[];

#endif

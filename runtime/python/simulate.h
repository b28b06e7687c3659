/* simulate.h: one wheelsim run in-process, for the Python interface.
 *
 * The run takes wheelsim's command line and goes through the runtime's own
 * steps (options, selection, report, simulation, summary), so that it
 * writes the files wheelsim writes, bit for bit, and ends with its exit
 * status. What wheelsim prints goes to text buffers instead of stderr and
 * stdout, and the summary's figures are handed over as values. */
#ifndef WDPY_SIMULATE_H
#define WDPY_SIMULATE_H

#include <stddef.h>

#include "wheel_model.h"

/* The figures of wheelsim's summary. */
typedef struct wdpy_summary {
    int status;                          /* wheelsim's exit status */
    int model;                           /* index of the run's model in ws_models[], or -1 */
    unsigned long rows, rhs_evals, steps, jacobian_evals;
    double t, pose[3];                   /* the last row */
    double error_position, error_heading; /* to --to */
    double energy0, energy, work, peak_energy;
    int slip, mu_wheel;                  /* mu_wheel: -1 without a slip figure */
    double mu_req, mu_t;
    double wall;                         /* the simulation's wall time, s */
    int probed;                          /* 1: lin holds --linearize's x*, tau*, A, B */
    double lin_t;
} wdpy_summary;

/* What a run printed: its stderr and stdout, each NUL-terminated and
 * owned by the caller (free with wdpy_free), and the one line that says
 * why it failed ("" when it did not). */
typedef struct wdpy_output {
    char *err, *out;
    char message[1024];
} wdpy_output;

/* Runs wheelsim with argv[0..argc-1] (argv[0] is the program's name).
 * arrays[3 ntau + nx + ntau + nx nx + nx ntau] receives the peak wheel
 * speeds, the peak torques and the time at the torque limit per input,
 * then --linearize's x*, tau*, A and B, for the run's model, which the
 * caller names in argv and sized arrays for (nmax doubles; a model that
 * needs more is refused). Returns the exit status. */
int wdpy_simulate(int argc, char **argv, wdpy_summary *s, double arrays[], size_t nmax,
                  wdpy_output *printed);

/* The model called name, or NULL with wheelsim's message in msg. */
const ws_model *wdpy_model_named(const char *name, char *msg, size_t n);

/* Frees what wdpy_simulate put into printed. */
void wdpy_free(wdpy_output *printed);

#endif

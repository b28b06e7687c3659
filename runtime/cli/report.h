/* report.h: what wheelsim keeps of a run as it goes, and its output files.
 *
 * The row and step callbacks (sim.h) write every output row to --out (CSV
 * or npy), --footprint and --linearize-out, with the reference columns of
 * the torque law, and keep the figures of the summary (summary.h). Peaks
 * are taken over every accepted integration step, so that a coarse
 * --dt-out cannot hide them; the pose and the energy balance are those of
 * the last output row, which is the final time. Each function that can
 * fail prints its one-line message and returns wheelsim's exit status. */
#ifndef WS_REPORT_H
#define WS_REPORT_H

#include <stdio.h>

#include "csv.h"
#include "footprint.h"
#include "npy.h"
#include "options.h"
#include "out_file.h"
#include "row_file.h"
#include "sim.h"
#include "torque_law.h"
#include "wheel_model.h"

/* EXIT_SIGNAL + the signal: a run stopped by SIGINT or SIGTERM, as a shell
 * reports a process the signal ended. */
enum { EXIT_OK = 0, EXIT_INTEGRATION = 1, EXIT_INPUT = 2, EXIT_MISSED = 3, EXIT_SLIP = 3, EXIT_SIGNAL = 128 };

/* One linearization: time, x*, tau*, A, B (see linearize.h). */
typedef struct ws_linear {
    double t, *x, *tau, *A, *B;
} ws_linear;

typedef struct ws_report {
    const ws_model *m;
    const ws_torque_law *law; /* the reference columns and the reference state */
    const double *p_plant;    /* for the residual, the slip check and the linearizations */
    /* The output files. */
    ws_out_file file[3];      /* those given of --out, --footprint, --linearize-out */
    int nfile;
    ws_out_file *out_f, *fp_f, *lin_f;   /* each among them, or NULL */
    const char *out_name;     /* --out, or "stdout" */
    ws_row_file out_file;
    FILE *out;
    ws_npy npy_header;
    ws_npy *npy;              /* --format npy, once its header is written; else NULL (CSV) */
    ws_csv_rows csv_rows;
    ws_csv_rows *csv;         /* the CSV's rows, once its header is written; else NULL */
    FILE *fp_out;             /* --footprint, or NULL */
    ws_footprint fp;
    int write_errno;          /* non-zero once a write failed */
    const char *write_what;   /* the option naming the file that failed */
    ws_out_file *write_file;  /* that file, or NULL (stdout) */
    double write_t;           /* the time of the row it failed at */
    double flushed;           /* wall time of the latest flush of the row files */
    /* The summary's figures. */
    unsigned long rows;
    double t, pose[3], energy0, energy, work;
    double peak_energy;       /* max T: the scale of the energy balance */
    double *peak_speed;       /* ntau: max |phi dot| of each driven wheel */
    double *peak_tau;         /* ntau: max |tau| */
    double *saturated;        /* ntau: time at the torque limit */
    int slip;                 /* 1 if the model has contact forces and normal loads */
    double mu_req, mu_t;      /* max over steps and wheels of |F|/N, and when */
    int mu_wheel;
    double *mu;               /* nwheel: |F|/N at the latest row or step */
    /* The linearizations, at the latest output row for --linearize-out and
     * at --linearize's time. */
    FILE *lin_out;            /* --linearize-out, or NULL */
    int lin_errno;            /* non-zero once a write to it failed */
    int lin_status;           /* non-zero once ws_linearize failed */
    double lin_t;             /* the time of the latest one */
    ws_linear row_lin, probe_lin;
    int probed;               /* probe_lin holds --linearize's matrices */
    double *mem;              /* the arrays above */
} ws_report;

/* From now on SIGINT and SIGTERM stop the run at its next output row, so
 * that ws_report_close completes the files (whole rows, the npy shape
 * counting them); ws_report_signal then gives the signal (else 0). */
void ws_report_catch_signals(void);
int ws_report_signal(void);

/* Monotonic wall time in s. */
double ws_wall_time(void);

/* Set up *r for a run of m under law and open the output files, refusing
 * before --out truncates anything what the options ask that the model or
 * the run cannot give. *r must be zeroed first. Returns EXIT_OK or the exit
 * status, the message printed. */
int ws_report_open(ws_report *r, const ws_options *o, const ws_model *m, const double p_plant[],
                   const ws_torque_law *law, double duration);

/* Flush and close the files, also after a failed run (the rows kept, and
 * for npy the shape that counts them), and free *r's arrays. Returns code,
 * or EXIT_INPUT where code was EXIT_OK and a file could not be completed. */
int ws_report_close(ws_report *r, const ws_options *o, int code);

/* sim.h's row, step and probe callbacks; ctx is a ws_report. */
int ws_report_row(void *ctx, const ws_sim_row *row);
void ws_report_step(void *ctx, const ws_sim_row *row);
void ws_report_probe(void *ctx, const ws_sim_row *row);

#endif

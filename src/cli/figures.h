/* spall CLI: figures and the report of a result folder. Each figure is drawn into its
 * temporaries (the io module's DIR/.NAME.EXT.tmp-XXXXXX: files of the run's folder, or
 * spall_temp_create without one) and renamed into place when complete (with the run's
 * other files, when the folder defers), then listed in the report. */
#ifndef SPALL_CLI_FIGURES_H
#define SPALL_CLI_FIGURES_H

#include <stddef.h>

#include <cJSON.h>

#include "spall/bearing.h"
#include "spall/diagnosis.h"
#include "spall/kinematics.h"
#include "spall/plot.h"
#include "spall/report.h"

typedef struct cli_figs {
    const char *dir;      /* result folder                                  */
    struct spall_outdir *od; /* borrowed: the run's folder (figures are adopted so that an
                              * aborted run removes them), or NULL (spall plot)        */
    spall_status fatal;   /* first system failure (disk full, ...): stops the run */
    char fatal_msg[1024]; /* its message                                    */
    unsigned formats;     /* SPALL_PLOT_* bits                              */
    int failed;           /* figures that could not be drawn                */
    int no_js;            /* 1: no interactive plots in the report          */
    size_t n;             /* figures drawn                                  */
    char name[32][40];    /* their names (file base)                        */
    char caption[32][200];/* and captions                                   */
    char base[4096];      /* scratch: the figure's path base (messages)     */
    struct spall_afile *af[3]; /* the figure being drawn: its files in od (PNG, SVG, PDF) */
    char *tmpf[3];        /* or, without od, its temporaries (owned)        */
    spall_status begin_st;/* the temporaries could not be made              */
    char begin_msg[512];  /* its message                                    */
    char *plot[32];       /* owned: each figure's interactive plot, encoded
                             (cli_fig_plot), or NULL; released by
                             cli_report_from_summary                         */
} cli_figs;

/* Prepare fig for figure `name` (its temporaries, size, labels). */
void cli_fig_begin(cli_figs *F, spall_figure *fig, const char *name, const char *title,
                   const char *xlabel, const char *ylabel);

/* Finish figure `name`: on success commit its files (renamed into place) and add it to the
 * report (to be listed by cli_figs_report); on failure count it and remove the
 * temporaries. */
void cli_fig_end(cli_figs *F, const char *name, spall_status st, const char *caption);

/* Give the figure just finished as `name` its interactive plot in report.html (the data
 * is encoded now, so p's arrays may go). Nothing happens when that figure failed. */
void cli_fig_plot(cli_figs *F, const char *name, const spall_report_plot *p);

/* The data of the figures of a simulation run as plain arrays, from memory after a run or
 * read back from a result folder (spall plot). Columns are borrowed. */
typedef struct cli_run_data {
    size_t n;                  /* kept steady-state samples                          */
    const double *t;           /* [n] time, s                                        */
    const double *x, *y, *vx;  /* [n] shaft displacement and velocity, or NULL       */
    const char *xunit, *vunit; /* their units                                        */
    size_t nq;                 /* element contact forces Q1..Qnq (0 = none)          */
    const double *const *q;    /* [nq][n]                                            */
    double t_show;             /* time-history window, s                             */
    size_t np;                 /* Poincare points of the primary section             */
    const double *px, *py;     /* [np] first two state components                    */
    const char *pxname, *pyname, *pxunit, *pyunit, *section;
} cli_run_data;

/* Figures of a run: time history, orbit, phase trajectory, Poincare map, contact forces. */
void cli_run_figures(cli_figs *F, const cli_run_data *d);

/* The quasi-static load distribution of the case's bearing under its radial load. */
struct spall_case;
void cli_load_figure(cli_figs *F, const struct spall_case *c, const spall_bearing *b);

/* Figures of an analysis: amplitude spectrum, squared-envelope spectrum (both with the
 * bearing frequencies marked; the envelope spectrum with the fault bands of relative
 * tolerance tol shaded) and the kurtogram (rows[r][0..nbands[r]-1] at levels[r]). */
void cli_analysis_figures(cli_figs *F, const char *channel, const char *unit, const spall_freqs *f,
                          double fs, const double *freq, const double *amp, size_t nb,
                          const double *sesf, const double *ses, size_t nses, double band_lo,
                          double band_hi, const double *const *rows, const size_t *nbands,
                          const double *levels, size_t nrows, const spall_plot_band *used, double tol);

/* The order-domain squared-envelope spectrum ses[0..nses-1] at orders ord[] (figure
 * order_envelope_spectrum), the fault orders (frequencies at a shaft rate of 1) marked. */
void cli_order_figure(cli_figs *F, const char *channel, const char *unit, const spall_freqs *orders,
                      const double *ord, const double *ses, size_t nses, int samples_per_rev, double band_lo,
                      double band_hi, double tol);

/* Write DIR/report.html from a result's summary JSON (case, bearing frequencies, diagnosis,
 * motion, counters, input) and the figures drawn; releases the figures' plot data. */
spall_status cli_report_from_summary(const char *dir, const cJSON *summary, cli_figs *F);

/* Add every figure drawn so far to the report (in drawing order). */
void cli_figs_report(const cli_figs *F, spall_report *r);

/* Signal analysis of one channel: amplitude spectrum, squared-envelope spectrum,
 * kurtogram, statistics, diagnosis. Writes spectrum.csv, envelope_spectrum.csv and
 * kurtogram.csv into the folder (through io's atomic writers), returns the JSON of the
 * analysis, and draws its figures into F (when F is not NULL). */
struct spall_outdir;
spall_status cli_analysis(const double *x, size_t n, double fs, const char *channel,
                          const char *unit, const spall_freqs *f, const spall_diag_options *dopt,
                          struct spall_outdir *d, cli_figs *F, cJSON **json_out,
                          spall_diagnosis *diag_out);

/* The diagnosis as JSON (verdict, confidence, ranked hypotheses with their evidence). */
cJSON *cli_diagnosis_json(const spall_diagnosis *dg, int combined);


#endif

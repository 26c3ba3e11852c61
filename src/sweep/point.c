/* spall: one point of a sweep (see include/spall/sweep.h).
 *
 * Steps for point i: 1. copy the base case and apply the axis values of its grid
 * coordinates with spall_case_set; 2. build bearing, model and protocol (setup.h) —
 * a model instance of its own, so points share no mutable state; 3. simulate from y0
 * (continuation) or the model's initial state, with the transient of the case (seed
 * 000: N_t = 500 periods, N_q = 450 discarded); a sink keeps the steady-state samples
 * of one output for its spectrum; 4. the outputs at the Poincare instants of the chosen
 * section (exact states, see sim.h); 5. the amplitude spectrum (Hann window,
 * spall_spectrum_amplitude): its strongest lines (local maxima refined by a parabola
 * through three bins) and its bins up to SPALL_SWEEP_SPECTRUM_ORDERS x the section
 * frequency, at most SPALL_SWEEP_SPECTRUM_BINS (keep_spectrum);
 * 6. optionally the largest Lyapunov exponent by Benettin's method on the model's ODE,
 * from the final state, renormalised once per section period; 7. the motion type from
 * the Poincare points (spall_motion_classify). Every step is deterministic and depends
 * only on the point, never on the thread or the order. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/nonlinear.h"
#include "spall/setup.h"
#include "spall/signal.h"
#include "spall/sim.h"
#include "sweep/sweep_impl.h"

spall_sweep_opts spall_sweep_opts_default(void)
{
    spall_sweep_opts o;
    memset(&o, 0, sizeof o);
    o.lyapunov_periods = 200;
    snprintf(o.freq_output, sizeof o.freq_output, "x");
    o.n_freqs = 3;
    o.shard_index = 0;
    o.shard_count = 1;
    return o;
}

/* Apply the axis values of grid index g to c. */
static spall_status apply_point(spall_case *c, const spall_sweep_opts *o, size_t g, double *param)
{
    size_t stride = 1;
    for (size_t a = o->n_axes; a-- > 0;) {
        const spall_sweep_axis *ax = &o->axes[a];
        size_t j = (g / stride) % ax->n;
        stride *= ax->n;
        spall_status st = spall_case_set(c, ax->key, ax->text[j], "--param");
        if (st) return st;
        param[a] = ax->value[j];
    }
    return spall_case_validate(c);
}

typedef struct keep_sink {
    size_t chan;
    double *x;
    size_t n, cap;
    int oom;
} keep_sink;

static spall_status keep_sample(void *user, double t, const double *out, size_t n)
{
    (void)t;
    (void)n;
    keep_sink *k = (keep_sink *)user;
    if (k->n == k->cap) {
        size_t nc = k->cap ? 2 * k->cap : 4096;
        double *q = realloc(k->x, nc * sizeof *q);
        if (!q) return SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory keeping samples");
        k->x = q;
        k->cap = nc;
    }
    k->x[k->n++] = out[k->chan];
    return SPALL_OK;
}

/* The n_lines strongest local maxima of amp[1..nb-2] (DC excluded), by amplitude (ties:
 * the lower bin), each refined by the vertex of the parabola through its three bins. */
static void top_lines(const double *amp, size_t nb, double df, size_t n_lines, double *freq,
                      double *a_out, size_t *n_found)
{
    size_t nf = 0;
    size_t idx[SPALL_SWEEP_MAX_FREQS];
    for (size_t k = 1; k + 1 < nb; k++) {
        if (!(amp[k] > amp[k - 1] && amp[k] >= amp[k + 1])) continue;
        /* insert into the sorted list of the best nf */
        size_t pos = nf;
        while (pos > 0 && amp[idx[pos - 1]] < amp[k])
            pos--;
        if (pos >= n_lines) continue;
        size_t last = nf < n_lines ? nf : n_lines - 1;
        for (size_t q = last; q > pos; q--)
            idx[q] = idx[q - 1];
        idx[pos] = k;
        if (nf < n_lines) nf++;
    }
    for (size_t i = 0; i < nf; i++) {
        size_t k = idx[i];
        double a = amp[k - 1], b = amp[k], c = amp[k + 1], den = a - 2 * b + c;
        double d = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
        if (!(fabs(d) <= 0.5)) d = 0.0;
        freq[i] = ((double)k + d) * df;
        a_out[i] = b;
    }
    *n_found = nf;
}

/* The spectrum kept with a point: bins 0 .. up to SPALL_SWEEP_SPECTRUM_ORDERS / T (T the
 * section period; all nb bins when that is beyond them), and when more than
 * SPALL_SWEEP_SPECTRUM_BINS, the largest of each run of g adjacent bins, g the smallest
 * run length that fits (bin j then stands for raw bins j g .. j g + g - 1, at j g df). */
static spall_status keep_spectrum(const double *amp, size_t nb, double df, double T,
                                  spall_sweep_point *p)
{
    size_t n = nb;
    if (T > 0.0 && df > 0.0) {
        double k = floor(SPALL_SWEEP_SPECTRUM_ORDERS / (T * df) + 1e-9) + 1.0;
        if (k < (double)n) n = k < 2.0 ? 2 : (size_t)k;
    }
    if (n > nb) n = nb;
    size_t g = (n + SPALL_SWEEP_SPECTRUM_BINS - 1) / SPALL_SWEEP_SPECTRUM_BINS;
    size_t m = (n + g - 1) / g;
    p->spec = malloc(m * sizeof *p->spec);
    if (!p->spec) return SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
    for (size_t j = 0; j < m; j++) {
        double v = amp[j * g];
        for (size_t i = j * g + 1; i < (j + 1) * g && i < n; i++)
            if (amp[i] > v) v = amp[i];
        p->spec[j] = (float)v;
    }
    p->n_spec = m;
    p->spec_df = (double)g * df;
    return SPALL_OK;
}

/* Index of the section named name in the options (the first when name is ""), or -1. */
static int find_section(const spall_sim_opts *so, const char *name)
{
    if (!name[0]) return so->n_sections ? 0 : -1;
    for (size_t k = 0; k < so->n_sections; k++)
        if (strcmp(so->section_name[k], name) == 0) return (int)k;
    return -1;
}

/* The set-up of one point, shared by the check and the run. */
typedef struct point_setup {
    spall_case *c;
    spall_bearing b;
    spall_model m;
    spall_sim_opts so;
    int sec;
    size_t chan;
} point_setup;

static void setup_free(point_setup *s)
{
    spall_model_destroy(&s->m);
    free(s->c);
    s->c = NULL;
}

static spall_status setup_point(const spall_case *base, const spall_sweep_opts *o, uint64_t index,
                                spall_sweep_point *p, point_setup *s)
{
    memset(s, 0, sizeof *s);
    size_t g;
    spall_sweep_locate(o, index, &g, &p->branch, &p->direction, &p->step);
    p->index = index;
    p->n_axes = o->n_axes;
    s->c = malloc(sizeof *s->c);
    if (!s->c) return SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
    memcpy(s->c, base, sizeof *s->c);
    spall_status st = apply_point(s->c, o, g, p->param);
    if (!st) st = spall_setup_bearing(s->c, &s->b);
    if (!st) st = spall_setup_model(s->c, &s->b, &s->m);
    if (!st) st = spall_setup_sim(s->c, &s->m, &s->so);
    if (st) return st;
    s->sec = find_section(&s->so, o->section);
    if (s->sec < 0) {
        char names[128] = "";
        for (size_t k = 0; k < s->so.n_sections; k++) {
            strncat(names, k ? ", " : "", sizeof names - strlen(names) - 1);
            strncat(names, s->so.section_name[k], sizeof names - strlen(names) - 1);
        }
        return SPALL_ERROR(SPALL_ENOTFOUND, "--section %s: this case has the Poincare sections %s",
                           o->section, names[0] ? names : "(none)");
    }
    size_t ch = s->m.n_outputs;
    for (size_t i = 0; i < s->m.n_outputs; i++)
        if (strcmp(s->m.outputs[i].name, o->freq_output) == 0) ch = i;
    if (ch == s->m.n_outputs) {
        char names[256] = "";
        for (size_t i = 0; i < s->m.n_outputs; i++) {
            strncat(names, i ? ", " : "", sizeof names - strlen(names) - 1);
            strncat(names, s->m.outputs[i].name, sizeof names - strlen(names) - 1);
        }
        return SPALL_ERROR(SPALL_ENOTFOUND, "--freq-output %s: model %s has the outputs %s",
                           o->freq_output, s->m.type->name, names);
    }
    s->chan = ch;
    return SPALL_OK;
}

spall_status spall_sweep_check(const spall_case *base, const spall_sweep_opts *o)
{
    if (!o->n_axes || o->n_axes > SPALL_SWEEP_MAX_AXES)
        return SPALL_ERROR(SPALL_EINVAL, "sweep: give 1 to %d --param axes (got %zu)",
                           SPALL_SWEEP_MAX_AXES, o->n_axes);
    double total = 1;
    for (size_t a = 0; a < o->n_axes; a++)
        total *= (double)o->axes[a].n;
    if (total * (o->continuation ? 2 : 1) > SPALL_SWEEP_MAX_POINTS)
        return SPALL_ERROR(SPALL_ERANGE, "sweep: %.0f points, at most %d", total,
                           SPALL_SWEEP_MAX_POINTS);
    if (o->n_freqs > SPALL_SWEEP_MAX_FREQS)
        return SPALL_ERROR(SPALL_ERANGE, "--freqs %zu: at most %d", o->n_freqs,
                           SPALL_SWEEP_MAX_FREQS);
    if (o->shard_count < 1 || o->shard_index >= o->shard_count)
        return SPALL_ERROR(SPALL_ERANGE, "--shard %zu/%zu: give I/N with 0 <= I < N",
                           o->shard_index, o->shard_count);
    if (o->lyapunov && (o->lyapunov_periods < 10 || o->lyapunov_periods > 1000000))
        return SPALL_ERROR(SPALL_ERANGE, "--lyapunov-periods %zu: valid 10..1000000",
                           o->lyapunov_periods);
    for (size_t a = 0; a < o->n_axes; a++)
        for (size_t b = a + 1; b < o->n_axes; b++)
            if (strcmp(o->axes[a].key, o->axes[b].key) == 0)
                return SPALL_ERROR(SPALL_EINVAL, "--param %s given twice", o->axes[a].key);
    size_t n = spall_sweep_grid_size(o);
    spall_sweep_opts oc = *o;
    oc.continuation = 0;
    for (size_t g = 0; g < n; g++) {
        spall_sweep_point p;
        memset(&p, 0, sizeof p);
        point_setup s;
        spall_status st = setup_point(base, &oc, g, &p, &s);
        setup_free(&s);
        if (st) return st;
    }
    return SPALL_OK;
}

/* Time of the i-th kept Poincare point of a section (as spall_sim_run takes them: the
 * multiples k T, k >= 1, not before the transient). */
static double poincare_time(const spall_sim_opts *so, int sec, size_t i)
{
    double T = so->section_period[sec];
    double hgrid = so->iopts.h > 0 && !so->iopts.stop_at_discontinuities ? so->iopts.h : 0.0;
    long k = 1;
    for (;; k++) {
        double tp = k * T;
        double te = hgrid > 0 ? ceil(tp / hgrid - 1e-9) * hgrid : tp;
        if (!(tp < so->t_transient - 1e-12 * fmax(1.0, te))) break;
    }
    return (double)(k + (long)i) * T;
}

spall_status spall_sweep_point_run(const spall_case *base, const spall_sweep_opts *o,
                                   uint64_t index, const double *y0, spall_sweep_point *p)
{
    memset(p, 0, sizeof *p);
    p->lyapunov = NAN;
    p->roughness = NAN;
    point_setup s;
    spall_status st = setup_point(base, o, index, p, &s);
    if (st) {
        setup_free(&s);
        return st;
    }
    spall_model *m = &s.m;
    p->n_state = m->n_state;
    p->n_outputs = m->n_outputs;
    s.so.y0 = y0;
    /* a sweep point keeps every steady-state Poincare point (its protocol bounds them:
     * N_t - N_q periods), so its results do not depend on the simulator's window */
    s.so.points_window = SIZE_MAX;
    keep_sink ks = {s.chan, NULL, 0, 0, 0};
    spall_sim_sink sink = {keep_sample, &ks, NULL};
    spall_sim_result r;
    double *yp = NULL, *outbuf = NULL, *amp = NULL, *scale = NULL, *growth = NULL;
    double ben_lo = NAN, ben_hi = NAN;
    spall_spectrum *sp = NULL;
    spall_clear_error();
    spall_status sst = spall_sim_run(m, &s.so, &sink, &r);
    p->steps = r.counters.steps;
    p->rhs_calls = r.counters.rhs_calls;
    p->t_final = r.t_final;
    if (sst) {
        if (sst == SPALL_ENOMEM) {
            st = sst;
            goto done;
        }
        p->failed = 1;
        snprintf(p->error, sizeof p->error, "%s",
                 spall_last_error()[0] ? spall_last_error() : spall_status_str(sst));
        goto done;
    }
    p->y_final = malloc(m->n_state * sizeof *p->y_final);
    p->rms = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *p->rms);
    p->p2p = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *p->p2p);
    p->mean = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *p->mean);
    if (!p->y_final || !p->rms || !p->p2p || !p->mean) {
        st = SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
        goto done;
    }
    memcpy(p->y_final, r.y_final, m->n_state * sizeof *p->y_final);
    for (size_t i = 0; i < m->n_outputs; i++) {
        p->rms[i] = r.stats[i].rms;
        p->p2p[i] = r.stats[i].p2p;
        p->mean[i] = r.stats[i].mean;
    }
    /* outputs at the Poincare instants of the chosen section */
    size_t np = r.n_points[s.sec];
    p->n_poincare = np;
    p->poincare = malloc((np * m->n_outputs > 0 ? np * m->n_outputs : 1) * sizeof *p->poincare);
    if (!p->poincare) {
        st = SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
        goto done;
    }
    double t0 = poincare_time(&s.so, s.sec, r.n_points_total[s.sec] - np);
    for (size_t i = 0; i < np; i++) {
        double tk = t0 + (double)i * s.so.section_period[s.sec];
        if (m->type->outputs(m, tk, r.points[s.sec] + i * m->n_state,
                             p->poincare + i * m->n_outputs)) {
            p->failed = 1;
            snprintf(p->error, sizeof p->error,
                     "model outputs failed at the Poincare point t = %.9g s", tk);
            goto done;
        }
    }
    /* the amplitude spectrum of the chosen output: its strongest lines, and the bins
     * kept with the point (keep_spectrum) */
    if (ks.n >= 16) {
        st = spall_spectrum_create(ks.n, "hann", &sp);
        if (st) goto done;
        size_t nb = spall_spectrum_bins(sp);
        amp = malloc(nb * sizeof *amp);
        if (!amp) {
            st = SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
            goto done;
        }
        st = spall_spectrum_amplitude(sp, ks.x, amp);
        if (st) goto done;
        double df = 1.0 / (s.so.dt_out * (double)ks.n);
        if (o->n_freqs > 0) top_lines(amp, nb, df, o->n_freqs, p->freq, p->amp, &p->n_freqs);
        st = keep_spectrum(amp, nb, df, s.so.section_period[s.sec], p);
        if (st) goto done;
    }
    /* largest Lyapunov exponent (Benettin) from the final state */
    double T = s.so.section_period[s.sec];
    if (o->lyapunov) {
        spall_lyapunov_opts lo = spall_lyapunov_opts_default();
        lo.integrator = s.so.integrator;
        lo.iopts = s.so.iopts;
        lo.t_renorm = T;
        lo.n_renorm = o->lyapunov_periods;
        lo.t_transient = 0.0;
        /* norm scale per state component: the steady-state RMS of the output of the same
         * name (rotor2dof: x, y, vx, vy), else 1 */
        scale = malloc(m->n_state * sizeof *scale);
        if (!scale) {
            st = SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
            goto done;
        }
        for (size_t j = 0; j < m->n_state; j++) {
            scale[j] = 1.0;
            for (size_t i = 0; i < m->n_outputs; i++)
                if (strcmp(m->outputs[i].name, m->state_names[j]) == 0 && r.stats[i].rms > 0)
                    scale[j] = r.stats[i].rms;
        }
        lo.scale = scale;
        growth = malloc(lo.n_renorm * sizeof *growth);
        if (!growth) {
            st = SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
            goto done;
        }
        lo.log_growth = growth;
        double lam = NAN;
        spall_status lst = spall_lyapunov_benettin(&m->ode, r.t_final, r.y_final, &lo, &lam);
        if (lst == SPALL_ENOMEM) {
            st = lst;
            goto done;
        }
        if (!lst) {
            p->lyapunov = lam;
            /* spread: the exponent of each quarter of the renormalisations (chosen: 4 blocks) */
            size_t nb = lo.n_renorm / 4;
            ben_lo = INFINITY;
            ben_hi = -INFINITY;
            for (size_t b = 0; b < 4 && nb > 0; b++) {
                double acc = 0.0;
                for (size_t k = b * nb; k < (b + 1) * nb; k++) acc += growth[k];
                double v = acc / ((double)nb * lo.t_renorm);
                ben_lo = fmin(ben_lo, v);
                ben_hi = fmax(ben_hi, v);
            }
            if (!isfinite(ben_lo)) ben_lo = ben_hi = NAN;
        }
    }
    /* motion type from the Poincare points of the section */
    spall_motion_info mi;
    memset(&mi, 0, sizeof mi);
    mi.type = SPALL_MOTION_UNRESOLVED;
    if (np >= 4) {
        spall_motion_opts mo = spall_motion_opts_default();
        mo.sample_period = T;
        mo.lyapunov = p->lyapunov;
        mo.lyapunov_lo = ben_lo;
        mo.lyapunov_hi = ben_hi;
        mo.random_forcing = m->random_forcing;
        if (m->n_forcings >= 2) {
            mo.f_forcing1 = 1.0 / m->forcing_periods[0];
            mo.f_forcing2 = 1.0 / m->forcing_periods[1];
        }
        spall_status cst = spall_motion_classify(r.points[s.sec], np, m->n_state, &mo, &mi);
        if (cst) snprintf(mi.reason, sizeof mi.reason, "%s", spall_last_error());
    } else {
        snprintf(mi.reason, sizeof mi.reason, "fewer than 4 steady-state Poincare points");
    }
    p->motion = (int)mi.type;
    p->period = mi.period;
    if (!o->lyapunov) p->lyapunov = mi.lyapunov;
    p->roughness = mi.roughness;
    /* the record's reason names the deciding test (the record keeps no separate field) */
    size_t k = 0;
    if (mi.decided_by[0] && strcmp(mi.decided_by, "none") != 0) {
        int w = snprintf(p->reason, sizeof p->reason, "decided by %s: ", mi.decided_by);
        k = w > 0 && (size_t)w < sizeof p->reason ? (size_t)w : 0;
    }
    memcpy(p->reason + k, mi.reason, sizeof p->reason - k - 1);
    p->reason[sizeof p->reason - 1] = '\0';
done:
    spall_spectrum_free(sp);
    free(amp);
    free(scale);
    free(growth);
    free(yp);
    free(outbuf);
    free(ks.x);
    spall_sim_result_free(&r);
    setup_free(&s);
    if (st) spall_sweep_point_free(p);
    return st;
}

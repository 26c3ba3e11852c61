/* spall: defect width from the entry-exit separation of the averaged pass (see
 * include/spall/sizing.h and docs/parts/sizing.md).
 *
 * Width definition: the simulations put the element inside a race defect while its centre's
 * angle relative to the defect lies within +-W/(2R), R = (d_m + D)/2 on the outer race and
 * (d_m - D)/2 on the inner (src/models/defect_windows.c, rotor2dof_case.c): W is the arc
 * length on the race surface. That angle grows at |w_c - w_race| = 2 pi f_pass / Z, so the
 * crossing lasts dt = W / (R 2 pi f_pass / Z) and W = v_rel dt, v_rel = 2 pi R f_pass / Z. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/signal.h"
#include "spall/sizing.h"

#define PI 3.14159265358979323846

void spall_size_options_init(spall_size_options *o)
{
    if (!o) return;
    memset(o, 0, sizeof *o);
    o->race = -1;
    o->align = 0.10;
    o->entry_snr = 3.0;
    o->blocks = 8;
    o->min_passes = 16;
    o->max_rel_se = 0.5;
}

const char *spall_size_outcome_name(spall_size_outcome o)
{
    switch (o) {
    case SPALL_SIZE_OK: return "estimate";
    case SPALL_SIZE_NOT_CLEAR: return "fault not clear";
    case SPALL_SIZE_NO_ENTRY: return "no double event";
    case SPALL_SIZE_OUT_OF_RANGE: return "out of range";
    case SPALL_SIZE_FEW_PASSES: return "too few passes";
    case SPALL_SIZE_UNSUPPORTED: return "not supported";
    }
    return "?";
}

void spall_size_result_free(spall_size_result *r)
{
    if (!r) return;
    spall_analysis_free(r->analysis);
    free(r->avg_env);
    free(r->avg_low);
    free(r->avg_dlow);
    free(r);
}

/* Linear interpolation of y[0..n-1] at fractional index u (0 outside). */
static double interp(const double *y, size_t n, double u)
{
    if (!(u >= 0.0) || u > (double)(n - 1)) return 0.0;
    size_t i = (size_t)u;
    if (i >= n - 1) return y[n - 1];
    double a = u - (double)i;
    return y[i] + a * (y[i + 1] - y[i]);
}

/* Vertex of the parabola through (i-1, i, i+1), as an offset in [-0.5, 0.5]. */
static double parabolic(const double *y, size_t n, size_t i)
{
    if (i == 0 || i + 1 >= n) return 0.0;
    double d = y[i - 1] - 2.0 * y[i] + y[i + 1];
    if (d == 0.0) return 0.0;
    double o = 0.5 * (y[i - 1] - y[i + 1]) / d;
    return o > 0.5 ? 0.5 : o < -0.5 ? -0.5 : o;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Quantile q of v[0..n-1] (sorted copy, linear between order statistics). */
static double quantile(const double *v, size_t n, double q)
{
    double *s = malloc(n * sizeof *s);
    if (!s || n == 0) {
        free(s);
        return NAN;
    }
    memcpy(s, v, n * sizeof *s);
    qsort(s, n, sizeof *s, cmp_double);
    double u = q * (double)(n - 1);
    size_t i = (size_t)u;
    double r = i + 1 < n ? s[i] + (u - i) * (s[i + 1] - s[i]) : s[n - 1];
    free(s);
    return r;
}

/* The low band's impulse response h (the zero-phase filter of a unit impulse), HN samples
 * with its centre at HN/2, at fractional offset u samples from the centre (0 outside). */
typedef struct lowpulse {
    const double *h;
    size_t hn;
    double fs;
} lowpulse;

static double hval(const lowpulse *lp, double u)
{
    return interp(lp->h, lp->hn, (double)(lp->hn / 2) + u);
}

/* The events in one averaged pass of P samples, sample h at the aligned exit: E the squared
 * envelope, Lw the low band, D its derivative. The exit at the largest E within +-guard_e
 * of h. The exit's own low-band pulse, a h(t - t_exit), is fitted to Lw within +-qs samples
 * of it (least squares) and its derivative removed from D, so that its flanks and side lobes
 * are not taken for the entry; s = sign(a). The entry (the unloading moves the low band the
 * other way) at the largest -s D in [exit - P/2 + 1, exit - max(qs, 2)]. Fractional sample
 * indices; 0 when found, -1 else. */
static int locate(const double *E, const double *Lw, const double *D, size_t P, size_t h, size_t guard_e,
                  size_t qs, const lowpulse *lp, double *i_exit, double *i_entry, size_t *k_entry,
                  int *at_edge)
{
    size_t lo = h > guard_e ? h - guard_e : 0, hi = h + guard_e < P ? h + guard_e : P - 1;
    size_t ke = lo;
    for (size_t k = lo; k <= hi; k++)
        if (E[k] > E[ke]) ke = k;
    double ie = (double)ke + parabolic(E, P, ke);
    *i_exit = ie;
    size_t a = ke > qs ? ke - qs : 0, b = ke + qs < P ? ke + qs : P - 1;
    double num = 0.0, den = 0.0;
    for (size_t k = a; k <= b; k++) {
        double hv = hval(lp, (double)k - ie);
        num += Lw[k] * hv;
        den += hv * hv;
    }
    double amp = den > 0 ? num / den : 0.0;
    double sgn = amp >= 0.0 ? 1.0 : -1.0; /* the exit's low-band pulse */
    size_t g = qs > 2 ? qs : 2; /* the exit's own low-band response reaches this far back */
    if (ke < g + 2) return -1;
    size_t w0 = ke > P / 2 - 1 ? ke - (P / 2 - 1) : 1, w1 = ke - g;
    double *nd = malloc(P * sizeof *nd);
    if (!nd) return -1;
    for (size_t k = 0; k < P; k++) {
        double u = (double)k - ie;
        double dh = 0.5 * (hval(lp, u + 1.0) - hval(lp, u - 1.0)) * lp->fs;
        nd[k] = -sgn * (D[k] - amp * dh);
    }
    size_t kb = w0;
    double best = -INFINITY;
    for (size_t k = w0; k <= w1; k++)
        if (nd[k] > best) {
            best = nd[k];
            kb = k;
        }
    if (!(best > 0.0)) {
        free(nd);
        return -1;
    }
    *at_edge = kb == w0 ? 1 : kb == w1 ? 2 : 0;
    *i_entry = (double)kb + parabolic(nd, P, kb);
    *k_entry = kb;
    free(nd);
    return 0;
}

static spall_status refuse(spall_size_result *r, spall_size_outcome o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static spall_status refuse(spall_size_result *r, spall_size_outcome o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->reason, sizeof r->reason, fmt, ap);
    va_end(ap);
    r->outcome = o;
    return SPALL_OK;
}

/* Steps 4-8 on the prepared signals env (squared envelope) and dlow (low-band derivative). */
static spall_status average_and_locate(spall_size_result *r, const spall_size_options *o,
                                       const double *env, const double *low, const double *dlow,
                                       size_t n, double fs, double T0, const lowpulse *lp)
{
    /* the averaging grid: P samples per period, the exit at sample h = P/2 */
    size_t P = (size_t)floor(T0 * fs + 0.5);
    if (P < 16)
        return refuse(r, SPALL_SIZE_OUT_OF_RANGE,
                      "the fault period is %zu samples at %g Hz: too short to separate two events "
                      "(>= 16 needed)",
                      P, fs);
    size_t h = P / 2;
    /* phase of the exits: the peak of the envelope folded at T0 */
    double *fold = calloc(P, sizeof *fold), *cnt = calloc(P, sizeof *cnt);
    double *tmpl = calloc(P, sizeof *tmpl);
    size_t maxp = (size_t)((double)n / (T0 * fs)) + 2;
    double *tk = malloc(maxp * sizeof *tk), *ck = malloc(maxp * sizeof *ck);
    if (!fold || !cnt || !tmpl || !tk || !ck) {
        free(fold), free(cnt), free(tmpl), free(tk), free(ck);
        return SPALL_ERROR(SPALL_ENOMEM, "size: out of memory");
    }
    for (size_t i = 0; i < n; i++) {
        double ph = fmod((double)i / fs, T0) / T0;
        size_t b = (size_t)(ph * P);
        if (b >= P) b = P - 1;
        fold[b] += env[i];
        cnt[b] += 1.0;
    }
    size_t kb = 0;
    for (size_t b = 0; b < P; b++) {
        fold[b] = cnt[b] > 0 ? fold[b] / cnt[b] : 0.0;
        if (fold[b] > fold[kb]) kb = b;
    }
    double phase = (double)kb / P * T0;
    /* exits predicted on a uniform train, each far enough from the ends for a whole period */
    double T = T0, t0 = phase;
    while (t0 - 0.5 * T0 * (1 + o->align) < 0) t0 += T0;
    size_t np = 0;
    double span = (double)(n - 1) / fs;
    for (double t = t0; t + 0.5 * T0 * (1 + o->align) < span && np < maxp; t += T0) tk[np++] = t;
    if ((int)np < o->min_passes) {
        free(fold), free(cnt), free(tmpl), free(tk), free(ck);
        return refuse(r, SPALL_SIZE_FEW_PASSES,
                      "%zu fault periods in the record; the average needs %d: give a longer record",
                      np, o->min_passes);
    }
    const double ds = 1.0 / fs;
    int L = (int)ceil(o->align * T0 * fs);
    double *corr = malloc((size_t)(2 * L + 1) * sizeof *corr);
    if (!corr) {
        free(fold), free(cnt), free(tmpl), free(tk), free(ck);
        return SPALL_ERROR(SPALL_ENOMEM, "size: out of memory");
    }
    /* two rounds: align each pass on the template (the current average), then fit a uniform
     * train through the aligned exits (its period is the measured fault period) */
    for (int round = 0; round < 3; round++) {
        memset(tmpl, 0, P * sizeof *tmpl);
        for (size_t k = 0; k < np; k++)
            for (size_t m = 0; m < P; m++)
                tmpl[m] += interp(env, n, (tk[k] + ((double)m - h) * ds) * fs);
        double tm = 0.0;
        for (size_t m = 0; m < P; m++) tm += tmpl[m];
        tm /= P;
        for (size_t m = 0; m < P; m++) tmpl[m] -= tm;
        if (round == 2) break;
        for (size_t k = 0; k < np; k++) {
            int lb = 0;
            for (int l = -L; l <= L; l++) {
                double c = 0.0;
                for (size_t m = 0; m < P; m++)
                    c += tmpl[m] * interp(env, n, (tk[k] + (l + (double)m - h) * ds) * fs);
                corr[l + L] = c;
                if (c > corr[lb]) lb = l + L;
            }
            ck[k] = tk[k] + (lb - L + parabolic(corr, (size_t)(2 * L + 1), (size_t)lb)) * ds;
        }
        /* least-squares line ck = a + k T through the aligned exits */
        double sk = 0, st = 0, skk = 0, skt = 0;
        for (size_t k = 0; k < np; k++) {
            sk += k;
            st += ck[k];
            skk += (double)k * k;
            skt += k * ck[k];
        }
        double den = np * skk - sk * sk;
        double Tn = den > 0 ? (np * skt - sk * st) / den : T;
        if (fabs(Tn / T0 - 1.0) < 0.05) T = Tn; /* a fit off by more is not a train */
        double a = (st - T * sk) / np, ss = 0;
        for (size_t k = 0; k < np; k++) ss += (ck[k] - a - k * T) * (ck[k] - a - k * T);
        r->align_rms = sqrt(ss / np);
        /* the next round searches around the fitted train, keeping each pass's own offset */
        size_t q = 0;
        for (size_t k = 0; k < np; k++) {
            double t = ck[k];
            if (fabs(t - (a + k * T)) > o->align * T) t = a + k * T; /* a lost pass */
            if (t - 0.5 * T < 0 || t + 0.5 * T > span) continue;
            tk[q++] = t;
        }
        np = q;
    }
    free(corr);
    r->f_fault = 1.0 / T;
    r->passes = np;
    if ((int)np < o->min_passes) {
        free(fold), free(cnt), free(tmpl), free(tk), free(ck);
        return refuse(r, SPALL_SIZE_FEW_PASSES, "%zu passes aligned; the average needs %d", np,
                      o->min_passes);
    }
    /* the averages, with the per-sample standard error of the low-band derivative */
    r->navg = P;
    r->avg_dt = ds;
    r->avg_t0 = -(double)h * ds;
    r->avg_env = calloc(P, sizeof *r->avg_env);
    r->avg_low = calloc(P, sizeof *r->avg_low);
    r->avg_dlow = calloc(P, sizeof *r->avg_dlow);
    double *d2 = calloc(P, sizeof *d2);
    int nb = o->blocks;
    if (nb > 32) nb = 32;
    if ((size_t)nb > np / 4) nb = (int)(np / 4);
    if (nb < 2) nb = 2;
    double *be = calloc((size_t)nb * P, sizeof *be), *bd = calloc((size_t)nb * P, sizeof *bd);
    double *bl = calloc((size_t)nb * P, sizeof *bl);
    if (!r->avg_env || !r->avg_low || !r->avg_dlow || !d2 || !be || !bd || !bl) {
        free(fold), free(cnt), free(tmpl), free(tk), free(ck), free(d2), free(be), free(bd), free(bl);
        return SPALL_ERROR(SPALL_ENOMEM, "size: out of memory");
    }
    for (size_t k = 0; k < np; k++) {
        int blk = (int)((double)k * nb / np);
        for (size_t m = 0; m < P; m++) {
            double u = (tk[k] + ((double)m - h) * ds) * fs;
            double e = interp(env, n, u), lw = interp(low, n, u), dl = interp(dlow, n, u);
            r->avg_env[m] += e;
            r->avg_low[m] += lw;
            r->avg_dlow[m] += dl;
            d2[m] += dl * dl;
            be[(size_t)blk * P + m] += e;
            bd[(size_t)blk * P + m] += dl;
            bl[(size_t)blk * P + m] += lw;
        }
    }
    for (size_t m = 0; m < P; m++) {
        r->avg_env[m] /= np;
        r->avg_low[m] /= np;
        r->avg_dlow[m] /= np;
        double var = d2[m] / np - r->avg_dlow[m] * r->avg_dlow[m];
        d2[m] = sqrt((var > 0 ? var : 0) / np); /* standard error of the average */
    }
    size_t guard_e = (size_t)ceil(0.5 * o->align * P);
    size_t qs = (size_t)ceil(fs / (4.0 * r->low_hi));
    double ie, ii;
    size_t ki;
    int edge = 0;
    int found = locate(r->avg_env, r->avg_low, r->avg_dlow, P, h, guard_e, qs, lp, &ie, &ii, &ki, &edge);
    double se_med = NAN;
    if (found == 0) {
        size_t w0 = (size_t)ie > P / 2 - 1 ? (size_t)ie - (P / 2 - 1) : 1;
        se_med = quantile(d2 + w0, (size_t)ie - w0 + 1 > 0 ? (size_t)ie - w0 + 1 : 1, 0.5);
    }
    free(d2);
    /* blocks */
    double bdt[32];
    int nbd = 0;
    r->nblocks = nb;
    for (int b = 0; b < nb; b++) {
        double *E = be + (size_t)b * P, *Lb = bl + (size_t)b * P, *D = bd + (size_t)b * P, e2, i2;
        size_t k2;
        int ed2 = 0;
        r->block_dt[b] = NAN;
        if (locate(E, Lb, D, P, h, guard_e, qs, lp, &e2, &i2, &k2, &ed2) == 0 && !ed2) {
            r->block_dt[b] = (e2 - i2) * ds;
            bdt[nbd++] = r->block_dt[b];
        }
    }
    free(be), free(bd), free(bl), free(fold), free(cnt), free(tmpl), free(tk), free(ck);
    if (found != 0)
        return refuse(r, SPALL_SIZE_NO_ENTRY,
                      "no entry event: the averaged low-band derivative has no extremum of the "
                      "sign opposite to the exit's in the half period before it");
    r->t_exit = r->avg_t0 + ie * ds;
    r->t_entry = r->avg_t0 + ii * ds;
    r->dt = (ie - ii) * ds;
    r->entry_snr = se_med > 0 ? fabs(r->avg_dlow[ki]) / se_med : INFINITY;
    if (nbd >= 2) {
        double mu = 0, v = 0;
        for (int b = 0; b < nbd; b++) mu += bdt[b];
        mu /= nbd;
        for (int b = 0; b < nbd; b++) v += (bdt[b] - mu) * (bdt[b] - mu);
        r->dt_se = sqrt(v / (nbd - 1)) / sqrt((double)nbd);
        r->dt_iqr = quantile(bdt, (size_t)nbd, 0.75) - quantile(bdt, (size_t)nbd, 0.25);
    } else {
        r->dt_se = r->dt_iqr = NAN;
    }
    if (r->entry_snr < o->entry_snr)
        return refuse(r, SPALL_SIZE_NO_ENTRY,
                      "no double event: the entry candidate %.3f ms before the exit is %.2f times "
                      "the standard error of the average (%g needed)",
                      r->dt * 1e3, r->entry_snr, o->entry_snr);
    if (isfinite(r->dt_se) && r->dt_se > o->max_rel_se * r->dt)
        return refuse(r, SPALL_SIZE_NO_ENTRY,
                      "no consistent double event: the blocks of passes put the entry %.3f ms "
                      "before the exit with a standard error of %.3f ms, more than %g of it",
                      r->dt * 1e3, r->dt_se * 1e3, o->max_rel_se);
    if (edge == 1 || r->dt > 0.5 * T * (1.0 - 1e-9))
        return refuse(r, SPALL_SIZE_OUT_OF_RANGE,
                      "the entry lies at the start of the search window (half a fault period, "
                      "%.3f ms, before the exit): dt is not resolved",
                      0.5 * T * 1e3);
    if (edge == 2)
        return refuse(r, SPALL_SIZE_OUT_OF_RANGE,
                      "the entry candidate lies at the end of the search window, %.3f ms before "
                      "the exit (a quarter period of the low band's %.0f Hz top, where the exit's "
                      "own low-band response reaches): the entry is not resolved from the exit",
                      (double)(qs > 2 ? qs : 2) * ds * 1e3, r->low_hi);
    if (r->dt < r->resolution)
        return refuse(r, SPALL_SIZE_OUT_OF_RANGE,
                      "dt = %.3f ms is under the low band's resolution, %.3f ms (the main lobe of its "
                      "response to the exit, %.0f-%.0f Hz): the entry is not resolved from the exit",
                      r->dt * 1e3, r->resolution * 1e3, r->low_lo, r->low_hi);
    if (r->dt < 2.0 * ds)
        return refuse(r, SPALL_SIZE_OUT_OF_RANGE,
                      "dt = %.3f ms is under 2 samples (%.3f ms at %g Hz): not resolved",
                      r->dt * 1e3, 2e3 * ds, fs);
    r->outcome = SPALL_SIZE_OK;
    return SPALL_OK;
}

spall_status spall_size_estimate(const double *x, size_t n, double fs, const spall_bearing *b,
                                 const spall_freqs *f, const spall_size_options *opt,
                                 spall_size_result **out)
{
    if (!x || !b || !f || !out) return SPALL_ERROR(SPALL_EINVAL, "size: NULL argument");
    *out = NULL;
    spall_size_options o;
    if (opt)
        o = *opt;
    else
        spall_size_options_init(&o);
    if (!(fs > 0) || !isfinite(fs))
        return SPALL_ERROR(SPALL_ERANGE, "size: sample rate %g Hz: must be finite and > 0", fs);
    if (!(b->d > 0) || !(b->dm > b->d) || b->z < 1)
        return SPALL_ERROR(SPALL_EGEOM,
                           "size: bearing %s has D = %g m, d_m = %g m, Z = %d: sizing needs the "
                           "geometry (D > 0, d_m > D, Z >= 1)",
                           b->name, b->d, b->dm, b->z);
    if (o.race != -1 && o.race != SPALL_FAULT_OUTER && o.race != SPALL_FAULT_INNER)
        return SPALL_ERROR(SPALL_ERANGE, "size: race %d: valid outer (%d), inner (%d) or -1",
                           o.race, SPALL_FAULT_OUTER, SPALL_FAULT_INNER);
    if (!(o.align > 0 && o.align <= 0.25) || !(o.entry_snr >= 0) || o.blocks < 2 ||
        o.min_passes < 4 || !(o.max_rel_se > 0))
        return SPALL_ERROR(SPALL_ERANGE,
                           "size: options align %g (valid (0, 0.25]), entry_snr %g (>= 0), "
                           "blocks %d (>= 2), min_passes %d (>= 4), max_rel_se %g (> 0)",
                           o.align, o.entry_snr, o.blocks, o.min_passes, o.max_rel_se);
    if (o.band_hi > o.band_lo && (o.band_lo < 0 || o.band_hi > fs / 2))
        return SPALL_ERROR(SPALL_ERANGE, "size: band %g..%g Hz: must lie in [0, fs/2 = %g] Hz",
                           o.band_lo, o.band_hi, fs / 2);
    spall_size_result *r = calloc(1, sizeof *r);
    if (!r) return SPALL_ERROR(SPALL_ENOMEM, "size: out of memory");
    r->race = -1;
    r->f_ses = NAN;
    r->dt = r->dt_se = r->dt_iqr = r->width = r->width_se = r->width_iqr = NAN;
    r->t_entry = r->t_exit = r->entry_snr = r->align_rms = NAN;
    *out = r;
    spall_diag_options dopt;
    if (o.diag)
        dopt = *o.diag;
    else
        spall_diag_options_init(&dopt);
    if (o.band_hi > o.band_lo) {
        dopt.band = SPALL_BAND_FIXED;
        dopt.band_lo = o.band_lo;
        dopt.band_hi = o.band_hi;
    }
    spall_status st = spall_analysis_run(x, n, fs, f, &dopt, &r->analysis);
    if (st) {
        spall_size_result_free(r);
        *out = NULL;
        return st;
    }
    const spall_analysis *a = r->analysis;
    int race = o.race;
    if (race < 0) {
        if (a->diag.fault == SPALL_FAULT_OUTER || a->diag.fault == SPALL_FAULT_INNER)
            race = a->diag.fault;
        else if (a->diag.fault < 0)
            return refuse(r, SPALL_SIZE_NOT_CLEAR, "%s", a->diag.evidence);
        else
            return refuse(r, SPALL_SIZE_UNSUPPORTED,
                          "the verdict is a %s fault: only outer- and inner-race defects are "
                          "sized (give --race to size a race anyway)",
                          spall_fault_name((spall_fault_kind)a->diag.fault));
    }
    r->race = race;
    const spall_hypothesis *hy = &a->diag.hyp[race];
    r->f_kin = race == SPALL_FAULT_OUTER ? f->bpfo : f->bpfi;
    if (hy->level != SPALL_EVIDENCE_CLEAR || hy->periodic)
        return refuse(r, SPALL_SIZE_NOT_CLEAR,
                      "the %s family (%s) is %s in the diagnosis%s: no fault period to average "
                      "over",
                      spall_fault_name((spall_fault_kind)race), hy->key,
                      hy->periodic ? "periodic (not fault evidence)"
                                   : spall_evidence_name(hy->level),
                      a->diag.fault >= 0 && a->diag.fault != race ? " (the verdict names another "
                                                                    "fault)"
                                                                  : "");
    /* the fault frequency from the found harmonic lines (amplitude-weighted f / k) */
    double sw = 0, sf = 0;
    for (int k = 0; k < hy->nharm; k++)
        if (hy->harm[k].found) {
            sw += hy->harm[k].amp;
            sf += hy->harm[k].amp * hy->harm[k].f / (k + 1);
        }
    if (sw > 0) r->f_ses = sf / sw;
    double f0 = sw > 0 ? r->f_ses : r->f_kin;
    r->band_lo = a->band_lo;
    r->band_hi = a->band_hi;
    r->low_hi = o.low_hi > 0 ? o.low_hi : fs / 20.0;
    if (o.low_hi <= 0 && r->band_lo > 0 && 0.5 * r->band_lo < r->low_hi) r->low_hi = 0.5 * r->band_lo;
    r->low_lo = f0;
    if (!(r->low_hi > 2.0 * r->low_lo))
        return refuse(r, SPALL_SIZE_OUT_OF_RANGE,
                      "the low band %.0f..%.0f Hz is too narrow (the resonance band starts at "
                      "%.0f Hz)",
                      r->low_lo, r->low_hi, r->band_lo);
    /* the prepared signals on the analysis length */
    size_t nn = a->n;
    double *env = malloc(nn * sizeof *env), *low = malloc(nn * sizeof *low),
           *dlow = malloc(nn * sizeof *dlow);
    spall_envelope *ev = NULL;
    spall_filter *fl = NULL;
    if (!env || !low || !dlow) st = SPALL_ERROR(SPALL_ENOMEM, "size: out of memory");
    if (!st) st = spall_envelope_create(nn, "hann", &ev);
    if (!st) st = spall_filter_create(nn, &fl);
    if (!st) st = spall_envelope_compute(ev, x, fs, r->band_lo, r->band_hi, dopt.filter_order, env);
    if (!st) st = spall_filter_bandpass(fl, x, fs, r->low_lo, r->low_hi, 4, low);
    if (!st) {
        for (size_t i = 0; i < nn; i++) env[i] *= env[i];
        for (size_t i = 0; i < nn; i++) {
            size_t i0 = i > 0 ? i - 1 : 0, i1 = i + 1 < nn ? i + 1 : nn - 1;
            dlow[i] = (low[i1] - low[i0]) * fs / (double)(i1 - i0);
        }
        double R = race == SPALL_FAULT_OUTER ? 0.5 * (b->dm + b->d) : 0.5 * (b->dm - b->d);
        r->race_radius = R;
        /* the low band's impulse response, for the exit's own pulse (locate) */
        size_t hn = (size_t)floor(fs / f0 + 0.5) + 4;
        double *hk = calloc(nn, sizeof *hk), *hh = malloc(hn * sizeof *hh);
        if (!hk || !hh) st = SPALL_ERROR(SPALL_ENOMEM, "size: out of memory");
        if (!st) {
            hk[nn / 2] = 1.0;
            st = spall_filter_bandpass(fl, hk, fs, r->low_lo, r->low_hi, 4, hk);
        }
        if (!st) {
            for (size_t i = 0; i < hn; i++) {
                long j = (long)(nn / 2) - (long)(hn / 2) + (long)i;
                hh[i] = j >= 0 && j < (long)nn ? hk[j] : 0.0;
            }
            lowpulse lp = {hh, hn, fs};
            /* resolution: the main lobe of the low band's impulse response, 2 x its first zero */
            size_t z0 = 1;
            while (hn / 2 + z0 < hn && hh[hn / 2 + z0] > 0.0) z0++;
            r->resolution = 2.0 * (double)z0 / fs;
            st = average_and_locate(r, &o, env, low, dlow, nn, fs, 1.0 / f0, &lp);
        }
        free(hk);
        free(hh);
        r->v_rel = 2.0 * PI * R * r->f_fault / b->z;
        if (!st && r->outcome == SPALL_SIZE_OK) {
            r->width = r->v_rel * r->dt;
            r->width_se = r->v_rel * r->dt_se;
            r->width_iqr = r->v_rel * r->dt_iqr;
            snprintf(r->reason, sizeof r->reason,
                     "width %.3f mm +- %.3f mm (dt %.4f ms, v_rel %.3f m/s, %zu passes)",
                     r->width * 1e3, r->width_se * 1e3, r->dt * 1e3, r->v_rel, r->passes);
        } else if (!st) {
            r->width = r->v_rel * r->dt;
            r->width_se = r->v_rel * r->dt_se;
            r->width_iqr = r->v_rel * r->dt_iqr;
        }
    }
    spall_envelope_free(ev);
    spall_filter_free(fl);
    free(env), free(low), free(dlow);
    if (st) {
        spall_size_result_free(r);
        *out = NULL;
    }
    return st;
}

/* spall: fault-frequency matching in the squared-envelope spectrum, and the analysis pipeline.
 *
 * Sources: Randall & Antoni 2011 (MSSP 25:485-520) for the procedure (pre-whitening, band
 * from the kurtogram, SES, fault lines with their harmonics and sidebands: shaft-rate for an
 * inner race, cage-rate for an element) and Antoni 2007 for the kurtogram.
 *
 * Line detection is a constant-false-alarm test (chosen design, stated in docs/parts/signal.md):
 * away from discrete lines the SES amplitude of a band-limited random signal is close to
 * Rayleigh distributed, for which P(A > r median) = 2^(-r^2). A line is found when the largest
 * bin of its search window (M bins) exceeds the local median by the ratio r_T that M noise bins
 * all stay below with probability 1 - pfa:  r_T^2 = -log2(1 - (1 - pfa)^(1/M)). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "signal/signal_impl.h"
#include "spall/diagnosis.h"

void spall_diag_options_init(spall_diag_options *o)
{
    if (!o) return;
    memset(o, 0, sizeof *o);
    o->tol = 0.02;
    o->nharm = 4;
    o->min_harmonics = 2;
    o->pfa = 0.01;
    o->prewhiten = 1;
    o->methods = 0;
    o->band = SPALL_BAND_KURTOGRAM;
    o->band_lo = 0.0;
    o->band_hi = 0.0;
    o->kurtogram_levels = 0;
    o->min_bw = 0.0;
    o->filter_order = 6;
    o->highpass = 0.0;
    o->window = "hann";
    o->pfa_clear = 1e-4;
    o->pfa_weak = 1e-2;
    o->depth_min = 0.05;
    o->discrete_db = 10.0;
    o->floor_db = 70.0;
}

/* the longest sub-harmonic period of the ball-pass rate removed as periodic, in ball-pass
 * periods (chosen: the doubling cascade 2, 4, 8 and the periodic windows up to 12) */
#define SPALL_SUBHARMONIC_MAX 12

/* the benchmark method's residual (periodic and discrete parts removed) must stand this far
 * over the instrument floor to carry impacts of its own (chosen) */
#define SPALL_RESIDUAL_MARGIN_DB 20.0

static const char *const method_names[SPALL_METHOD_COUNT] = {"kurtogram", "cpw", "benchmark"};
static const char *const level_names[3] = {"absent", "weak", "clear"};

const char *spall_method_name(spall_method_kind m)
{
    return (m >= 0 && m < SPALL_METHOD_COUNT) ? method_names[m] : "none";
}

const char *spall_evidence_name(spall_evidence_level l)
{
    return (l >= 0 && l <= SPALL_EVIDENCE_CLEAR) ? level_names[l] : "absent";
}

static const char *const fault_names[SPALL_FAULT_COUNT] = {"cage", "outer race", "inner race",
                                                           "rolling element"};
static const char *const fault_keys[SPALL_FAULT_COUNT] = {"ftf", "bpfo", "bpfi", "bsf2"};
static const char *const fault_verdicts[SPALL_FAULT_COUNT] = {
    "cage fault", "outer race fault", "inner race fault", "rolling element fault"};

const char *spall_fault_name(spall_fault_kind k)
{
    return (k >= 0 && k < SPALL_FAULT_COUNT) ? fault_names[k] : "none";
}

typedef struct diag_ctx {
    const double *ses;
    size_t nbins;
    double df;
    double fr; /* shaft rate for the coincidence rule */
    double pfa;
    double dc;       /* mean squared envelope (the SES's DC); 0: unknown */
    double *scratch; /* median scratch [nbins] */
} diag_ctx;

/* Median of ses over [f - w, f + w] (bins 1 .. nbins-1). */
static double local_median(const diag_ctx *c, double f, double w)
{
    long k0 = (long)floor((f - w) / c->df), k1 = (long)ceil((f + w) / c->df);
    if (k0 < 1) k0 = 1;
    if (k1 > (long)c->nbins - 1) k1 = (long)c->nbins - 1;
    if (k1 < k0) return 0.0;
    size_t m = (size_t)(k1 - k0 + 1);
    memcpy(c->scratch, c->ses + k0, m * sizeof *c->scratch);
    double hi = spall_select_kth(c->scratch, m, m / 2);
    if (m % 2) return hi;
    double lo = c->scratch[0]; /* the largest of the m/2 below */
    for (size_t i = 1; i < m / 2; i++)
        if (c->scratch[i] > lo) lo = c->scratch[i];
    return 0.5 * (lo + hi);
}

/* Search [centre - hw, centre + hw]: largest bin, parabolic frequency interpolation, SNR over
 * the local median (half-width mw), CFAR threshold, shaft-harmonic coincidence. */
static void search_line(const diag_ctx *c, double centre, double hw, double mw, spall_line *L)
{
    memset(L, 0, sizeof *L);
    L->f_expected = centre;
    L->f_lo = centre - hw;
    L->f_hi = centre + hw;
    long k0 = (long)ceil(L->f_lo / c->df), k1 = (long)floor(L->f_hi / c->df);
    if (k0 < 1) k0 = 1;
    if (k1 > (long)c->nbins - 2) k1 = (long)c->nbins - 2;
    if (k1 < k0) {
        /* window narrower than a bin: take the nearest bin */
        k0 = k1 = (long)floor(centre / c->df + 0.5);
        if (k0 < 1 || k0 > (long)c->nbins - 2) {
            L->snr_db = -INFINITY;
            L->thr_db = INFINITY;
            L->p = 1.0;
            return;
        }
    }
    long kb = k0;
    for (long k = k0; k <= k1; k++)
        if (c->ses[k] > c->ses[kb]) kb = k;
    double a = c->ses[kb - 1], b = c->ses[kb], d = c->ses[kb + 1], den = a - 2.0 * b + d;
    double delta = (den < 0.0) ? 0.5 * (a - d) / den : 0.0;
    if (delta > 0.5 || delta < -0.5) delta = 0.0;
    L->f = ((double)kb + delta) * c->df;
    L->amp = b;
    L->median = local_median(c, centre, mw);
    L->snr_db = (L->median > 0.0 && b > 0.0) ? 20.0 * log10(b / L->median) : -INFINITY;
    double M = (double)(k1 - k0 + 1);
    double r2 = -log2(1.0 - pow(1.0 - c->pfa, 1.0 / M));
    L->thr_db = 10.0 * log10(r2);
    if (c->fr > 0.0) {
        /* a shaft harmonic inside the window makes the line ambiguous only when the peak
         * found sits on it, i.e. nearer to the shaft harmonic than to the fault frequency
         * searched; a distinct peak beside it (H7018C: BPFI 1473.9 Hz beside 15 x 100 Hz)
         * is the fault line (chosen rule) */
        double lo = L->f_lo - c->df, hi = L->f_hi + c->df, m = ceil(lo / c->fr);
        if (m < 1.0) m = 1.0;
        for (; m * c->fr <= hi; m += 1.0)
            if (fabs(L->f - m * c->fr) <= fabs(L->f - centre)) L->shaft_coincident = 1;
    }
    L->found = (L->snr_db >= L->thr_db) && !L->shaft_coincident;
    /* P(the largest of M Rayleigh bins exceeds r median) = 1 - (1 - 2^(-r^2))^M */
    L->p = 1.0;
    if (!L->shaft_coincident && L->median > 0.0 && b > 0.0) {
        double r = b / L->median, q = exp2(-r * r);
        L->p = -expm1(M * log1p(-q));
        if (!(L->p > 1e-300)) L->p = 1e-300;
    }
}

/* Fisher's method: X = -2 sum ln p_i is chi-squared with 2k degrees of freedom under noise. */
static double fisher_pool(const double *p, int k)
{
    if (k <= 0) return 1.0;
    double X = 0.0;
    for (int i = 0; i < k; i++) X -= 2.0 * log(p[i]);
    double q = gsl_cdf_chisq_Q(X, 2.0 * k);
    return q > 1e-300 ? q : 1e-300;
}

/* One hypothesis: harmonic k = 1 in f_kin (1 +- tol); harmonic k >= 2 around k f1 (f1 the
 * found fundamental, window k df/2 + 2 df, at most tol k f_kin) or around k f_kin (1 +- tol);
 * sidebands +- s around every harmonic (at the peak found, else at k f_kin), window
 * max(2 df, tol s); the BSF line for the element. grade() turns the lines into evidence. */
static void eval_hypothesis(const diag_ctx *c, const spall_diag_options *o, spall_fault_kind kind,
                            double f_kin, double s, double f_extra, spall_hypothesis *h)
{
    memset(h, 0, sizeof *h);
    h->kind = kind;
    h->name = fault_names[kind];
    h->key = fault_keys[kind];
    h->f_kin = f_kin;
    h->sb_spacing = s;
    h->p_family = 1.0;
    h->depth = NAN;
    double f_top = (double)(c->nbins - 2) * c->df;
    if (!(f_kin > 0.0) || f_kin * (1.0 + o->tol) >= f_top) return;
    double mw = 0.5 * f_kin; /* local-median half-width (chosen: half the fundamental) */
    int nh = o->nharm;
    while (nh > 1 && (double)nh * f_kin * (1.0 + o->tol) >= f_top)
        nh--;
    h->nharm = nh;
    double f1 = 0.0;
    for (int k = 1; k <= nh; k++) {
        spall_line *L = &h->harm[k - 1];
        double kk = (double)k;
        if (k == 1 || f1 <= 0.0) {
            search_line(c, kk * f_kin, o->tol * kk * f_kin, mw, L);
        } else {
            double hw = 0.5 * kk * c->df + 2.0 * c->df;
            if (hw > o->tol * kk * f_kin) hw = o->tol * kk * f_kin;
            search_line(c, kk * f1, hw, mw, L);
        }
        if (k == 1 && L->found) f1 = L->f;
        if (s > 0.0) {
            double hw = fmax(2.0 * c->df, o->tol * s), fc = L->found ? L->f : L->f_expected;
            search_line(c, fc - s, hw, mw, &h->sb_lo[k - 1]);
            search_line(c, fc + s, hw, mw, &h->sb_hi[k - 1]);
        }
    }
    if (f_extra > 0.0 && f_extra * (1.0 + o->tol) < f_top) {
        h->has_extra = 1;
        search_line(c, f_extra, o->tol * f_extra, 0.5 * f_extra, &h->extra);
    }
}

/* Frequencies (Hz) already explained by a stronger family, each with its tolerance. */
#define SPALL_CLAIMS_MAX 1024
typedef struct claims {
    double f[SPALL_CLAIMS_MAX], tol[SPALL_CLAIMS_MAX];
    int n;
    double df;
} claims;

static int explained(const claims *cl, const spall_line *L)
{
    for (int i = 0; cl && i < cl->n; i++)
        if (fabs(L->f - cl->f[i]) <= cl->tol[i]) return 1;
    return 0;
}

static void claim(claims *cl, double f, double tol)
{
    if (cl->n < SPALL_CLAIMS_MAX && f > 0.0) {
        cl->f[cl->n] = f;
        cl->tol[cl->n++] = tol;
    }
}

/* A family explains its found lines and, from its found fundamental f1, the lattice
 * k f1 + m s (k = 1 .. nharm + 2, |m| <= 6, s the sideband spacing): an inner-race fault's
 * spectrum holds k BPFI +- m f_shaft, and 2 BPFI - 6 f_shaft lies 2 % from 2xBSF on a 6205. */
static void claim_lines(claims *cl, const spall_hypothesis *h)
{
    double df = cl->df;
    for (int k = 0; k < h->nharm; k++) {
        if (h->harm[k].found) claim(cl, h->harm[k].f, 1.5 * df);
        if (h->sb_spacing > 0.0) {
            if (h->sb_lo[k].found) claim(cl, h->sb_lo[k].f, 1.5 * df);
            if (h->sb_hi[k].found) claim(cl, h->sb_hi[k].f, 1.5 * df);
        }
    }
    if (h->has_extra && h->extra.found) claim(cl, h->extra.f, 1.5 * df);
    if (!h->harm[0].found) return;
    double f1 = h->harm[0].f, s = h->sb_spacing;
    int mmax = s > 0.0 ? 6 : 0;
    for (int k = 1; k <= h->nharm + 2; k++)
        for (int m = -mmax; m <= mmax; m++)
            claim(cl, k * f1 + m * s, (1.5 + 0.5 * k) * df + 0.005 * abs(m) * s);
}

/* Evidence of one family: every line's p-value pooled by Fisher's method into p_family (a
 * line that a stronger family already explains counts as absent, p = 1); the modulation depth
 * is the strongest first-order line (harmonic 1, or BSF) over the SES's DC; the level. */
static void grade(const diag_ctx *c, const spall_diag_options *o, const claims *cl,
                  spall_hypothesis *h)
{
    h->harmonics_found = h->sidebands_found = 0;
    h->score = 0.0;
    h->p_family = 1.0;
    h->nlines = 0;
    h->passed = 0;
    h->shallow = 0;
    h->level = SPALL_EVIDENCE_ABSENT;
    if (h->nharm == 0) return;
    double pl[3 * SPALL_DIAG_MAX_HARM + 1];
    int np = 0, fund = 0;
    double a1 = 0.0;
#define LINE_P(L) (explained(cl, (L)) ? 1.0 : (L)->p)
#define LINE_FOUND(L) ((L)->found && !explained(cl, (L)))
    for (int k = 0; k < h->nharm; k++) {
        const spall_line *L = &h->harm[k];
        pl[np++] = LINE_P(L);
        int fk = LINE_FOUND(L);
        if (fk) {
            h->harmonics_found++;
            h->score += L->snr_db - L->thr_db;
            if (k == 0) {
                fund = 1;
                a1 = L->amp;
            }
        }
        if (h->sb_spacing > 0.0) {
            const spall_line *sb[2] = {&h->sb_lo[k], &h->sb_hi[k]};
            for (int j = 0; j < 2; j++) {
                if (sb[j]->f_expected <= 0.0) continue; /* a sideband below 0 Hz */
                pl[np++] = LINE_P(sb[j]);
                if (LINE_FOUND(sb[j]) && fk) {
                    h->sidebands_found++;
                    h->score += 0.5 * (sb[j]->snr_db - sb[j]->thr_db);
                }
            }
        }
    }
    if (h->has_extra) {
        pl[np++] = LINE_P(&h->extra);
        if (LINE_FOUND(&h->extra)) {
            h->harmonics_found++;
            h->score += h->extra.snr_db - h->extra.thr_db;
            fund = 1;
            if (h->extra.amp > a1) a1 = h->extra.amp;
        }
    }
#undef LINE_P
#undef LINE_FOUND
    h->nlines = np;
    h->p_family = fisher_pool(pl, np);
    h->depth = c->dc > 0.0 && fund ? a1 / c->dc : (c->dc > 0.0 ? 0.0 : NAN);
    /* the line rule: the fundamental and at least min_harmonics lines of the family, a
     * sideband of a found harmonic counting as one (an inner-race fault shows BPFI with
     * shaft-rate sidebands before its higher harmonics, which speed fluctuation smears
     * first: Randall & Antoni 2011 sec. 2.2) */
    h->passed = fund && h->harmonics_found + h->sidebands_found >= o->min_harmonics;
    int deep = !(h->depth < o->depth_min); /* NaN (unknown depth) passes */
    if (h->passed && h->p_family < o->pfa_clear && deep) {
        h->level = SPALL_EVIDENCE_CLEAR;
    } else if (h->passed || h->p_family < o->pfa_weak) {
        h->level = SPALL_EVIDENCE_WEAK;
        h->shallow = h->passed && h->p_family < o->pfa_clear && !deep;
    }
}

static spall_status check_options(const spall_diag_options *o)
{
    if (!(o->tol > 0.0 && o->tol < 0.2))
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis tolerance %g: need 0 < tol < 0.2", o->tol);
    if (o->nharm < 1 || o->nharm > SPALL_DIAG_MAX_HARM)
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis nharm %d: need 1..%d", o->nharm,
                           SPALL_DIAG_MAX_HARM);
    if (o->min_harmonics < 1 || o->min_harmonics > o->nharm + 1)
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis min_harmonics %d: need 1..nharm+1 = %d",
                           o->min_harmonics, o->nharm + 1);
    if (!(o->pfa > 0.0 && o->pfa < 0.5))
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis pfa %g: need 0 < pfa < 0.5", o->pfa);
    if (!(o->pfa_clear > 0.0 && o->pfa_clear <= o->pfa_weak && o->pfa_weak < 0.5))
        return SPALL_ERROR(SPALL_ERANGE,
                           "diagnosis pfa_clear %g, pfa_weak %g: need 0 < pfa_clear <= pfa_weak < 0.5",
                           o->pfa_clear, o->pfa_weak);
    if (!(o->depth_min >= 0.0 && o->depth_min < 2.0))
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis depth_min %g: need 0 <= depth_min < 2",
                           o->depth_min);
    if (o->methods >= (1u << SPALL_METHOD_COUNT))
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis methods mask 0x%x: valid bits 0x1 (kurtogram), "
                           "0x2 (cpw), 0x4 (benchmark); 0 = all", o->methods);
    if (!(o->floor_db >= 0.0 && o->floor_db <= 300.0))
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis floor_db %g: need 0 (off) .. 300 dB", o->floor_db);
    if (!(o->discrete_db > 0.0 && o->discrete_db < 100.0))
        return SPALL_ERROR(SPALL_ERANGE, "diagnosis discrete_db %g: need 0 < discrete_db < 100 dB",
                           o->discrete_db);
    return SPALL_OK;
}

/* Order of two hypotheses: level, then methods clear (combined only), then family p-value. */
static int better(const spall_hypothesis *b, const spall_hypothesis *a)
{
    if (b->level != a->level) return b->level > a->level;
    int cb = __builtin_popcount(b->methods_clear), ca = __builtin_popcount(a->methods_clear);
    if (cb != ca) return cb > ca;
    return b->p_family < a->p_family;
}

static void rank_hypotheses(spall_diagnosis *d)
{
    for (int i = 0; i < SPALL_FAULT_COUNT; i++) d->rank[i] = i;
    for (int i = 1; i < SPALL_FAULT_COUNT; i++) { /* insertion sort, best first */
        int v = d->rank[i], j = i;
        while (j > 0 && better(&d->hyp[v], &d->hyp[d->rank[j - 1]])) {
            d->rank[j] = d->rank[j - 1];
            j--;
        }
        d->rank[j] = v;
    }
}

/* A rolling-element defect is carried through the load zone at the cage rate, so an FTF
 * family is element evidence (Randall & Antoni 2011 sec. 2); "cage fault" needs the cage's
 * own symptom, an FTF line in the raw spectrum, and no direct element evidence (chosen rule). */
static void element_reasoning(spall_diagnosis *d, int cage_direct)
{
    spall_hypothesis *E = &d->hyp[SPALL_FAULT_ELEMENT], *C = &d->hyp[SPALL_FAULT_CAGE];
    int element_direct = E->level > SPALL_EVIDENCE_ABSENT;
    if (C->level > E->level) {
        E->level = C->level;
        E->via_ftf = 1;
        E->depth = C->depth;
        if (C->p_family < E->p_family) E->p_family = C->p_family;
    }
    if (!cage_direct || element_direct) C->level = SPALL_EVIDENCE_ABSENT;
}

static void set_verdict(spall_diagnosis *d)
{
    rank_hypotheses(d);
    const spall_hypothesis *best = &d->hyp[d->rank[0]];
    int clear = best->level == SPALL_EVIDENCE_CLEAR;
    d->fault = clear ? (int)best->kind : -1;
    d->verdict = clear ? fault_verdicts[best->kind] : "no fault detected";
}

static spall_status diagnose_one(const double *ses, size_t nbins, double df, double dc,
                                 const spall_freqs *f, const spall_diag_options *opt,
                                 int cage_direct, spall_diagnosis *out)
{
    if (nbins < 16 || !(df > 0.0))
        return SPALL_ERROR(SPALL_EINVAL,
                           "envelope spectrum of %zu bins, df = %g Hz: need >= 16 bins, df > 0",
                           nbins, df);
    double fr = fabs(f->shaft - f->outer);
    if (!(fr > 0.0) || !(f->bpfo > 0.0) || !(f->bpfi > 0.0))
        return SPALL_ERROR(SPALL_EINVAL,
                           "fault frequencies: shaft %g, BPFO %g, BPFI %g Hz: must be > 0", fr,
                           f->bpfo, f->bpfi);
    diag_ctx c = {ses, nbins, df, fr, opt->pfa, dc, malloc(nbins * sizeof(double))};
    if (!c.scratch)
        return SPALL_ERROR(SPALL_ENOMEM, "diagnosis scratch of %zu bins: out of memory (%zu bytes)",
                           nbins, nbins * sizeof(double));
    memset(out, 0, sizeof *out);
    eval_hypothesis(&c, opt, SPALL_FAULT_CAGE, f->ftf, 0.0, 0.0, &out->hyp[SPALL_FAULT_CAGE]);
    eval_hypothesis(&c, opt, SPALL_FAULT_OUTER, f->bpfo, 0.0, 0.0, &out->hyp[SPALL_FAULT_OUTER]);
    eval_hypothesis(&c, opt, SPALL_FAULT_INNER, f->bpfi, fr, 0.0, &out->hyp[SPALL_FAULT_INNER]);
    eval_hypothesis(&c, opt, SPALL_FAULT_ELEMENT, f->bsf2, f->ftf, f->bsf,
                    &out->hyp[SPALL_FAULT_ELEMENT]);
    /* explaining away: grade every family alone, then, strongest first, each family with the
     * lines of the stronger (weak or clear) families taken out: the 3rd harmonic of 2xBSF on
     * the 4th of BPFO is no evidence of an element defect (chosen rule) */
    for (int k = 0; k < SPALL_FAULT_COUNT; k++) grade(&c, opt, NULL, &out->hyp[k]);
    rank_hypotheses(out);
    int order[SPALL_FAULT_COUNT];
    memcpy(order, out->rank, sizeof order);
    static __thread claims cl;
    cl.n = 0;
    cl.df = df;
    for (int r = 0; r < SPALL_FAULT_COUNT; r++) {
        spall_hypothesis *h = &out->hyp[order[r]];
        if (r > 0) grade(&c, opt, &cl, h);
        if (h->level > SPALL_EVIDENCE_ABSENT) claim_lines(&cl, h);
    }
    free(c.scratch);
    element_reasoning(out, cage_direct);
    out->cage_direct = cage_direct;
    set_verdict(out);
    return SPALL_OK;
}

/* ------------------------------------------------------------------ evidence in words */

static void cat(char *buf, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void cat(char *buf, size_t cap, const char *fmt, ...)
{
    size_t len = strlen(buf);
    if (len + 1 >= cap) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + len, cap - len, fmt, ap);
    va_end(ap);
}

/* "<" for a p-value at the floor of the pooled test (1e-300), "=" otherwise. */
static const char *p_rel(double p) { return p > 1e-300 ? "=" : "<"; }

static void cat_methods(char *buf, size_t cap, unsigned mask)
{
    int first = 1;
    for (int m = 0; m < SPALL_METHOD_COUNT; m++)
        if (mask & (1u << m)) {
            cat(buf, cap, "%s%s", first ? "" : ", ", method_names[m]);
            first = 0;
        }
}

static const char *family_word(const spall_hypothesis *h)
{
    static const char *const fam[SPALL_FAULT_COUNT] = {"FTF", "BPFO", "BPFI", "2xBSF"};
    return h->via_ftf ? "cage-rate (FTF) modulation" : fam[h->kind];
}

/* The first-order line the family is described by: harmonic 1, or BSF when stronger. */
static const spall_line *lead_line(const spall_hypothesis *h)
{
    if (h->has_extra && h->extra.found && (!h->harm[0].found || h->extra.snr_db > h->harm[0].snr_db))
        return &h->extra;
    return &h->harm[0];
}

static void describe(char *buf, size_t cap, const spall_diagnosis *d, int combined, double depth_min)
{
    buf[0] = '\0';
    if (d->fault >= 0) {
        const spall_hypothesis *h = &d->hyp[d->fault];
        /* an element verdict carried by the FTF family is described by that family's lines */
        const spall_hypothesis *hl = h->via_ftf ? &d->hyp[SPALL_FAULT_CAGE] : h;
        const spall_line *L = lead_line(hl);
        cat(buf, cap, "%s", d->verdict);
        if (combined) cat(buf, cap, " (%s)", d->confident ? "confident" : "probable");
        cat(buf, cap, ": %s family clear", family_word(h));
        if (combined) {
            cat(buf, cap, " in ");
            cat_methods(buf, cap, h->methods_clear);
            if (h->methods_weak) {
                cat(buf, cap, ", weak in ");
                cat_methods(buf, cap, h->methods_weak);
            }
        }
        if (h->via_ftf)
            cat(buf, cap, " (the defect carried through the load zone at the cage rate; no 2xBSF line)");
        cat(buf, cap, " - %s line at %.2f Hz (kinematic %.2f Hz), %d harmonics, %d sidebands, SNR %.1f dB, "
            "p %s %.1e, modulation depth %.2f",
            L == &hl->extra ? "bsf" : hl->key, L->f, L->f_expected,
            hl->harmonics_found, hl->sidebands_found, L->snr_db, p_rel(h->p_family),
            h->p_family, h->depth);
    } else {
        cat(buf, cap, "no fault detected: no line family is clear");
    }
    /* the rest: weak, shallow and periodic families */
    for (int r = 0; r < SPALL_FAULT_COUNT; r++) {
        const spall_hypothesis *h = &d->hyp[d->rank[r]];
        if ((int)h->kind == d->fault) continue;
        if (h->kind == SPALL_FAULT_CAGE && d->hyp[SPALL_FAULT_ELEMENT].via_ftf) continue;
        if (h->periodic) {
            cat(buf, cap, "; periodic, not fault evidence: %s family (clear in ", family_word(h));
            cat_methods(buf, cap, h->methods_clear);
            cat(buf, cap, ", not once the discrete components are removed)");
        } else if (h->level == SPALL_EVIDENCE_CLEAR) {
            cat(buf, cap, "; also clear: %s family (p %s %.1e)", family_word(h),
                p_rel(h->p_family), h->p_family);
        } else if (h->level == SPALL_EVIDENCE_WEAK) {
            cat(buf, cap, "; weak: %s family (p %s %.1e", family_word(h),
                p_rel(h->p_family), h->p_family);
            if (combined && h->methods_weak) {
                cat(buf, cap, ", ");
                cat_methods(buf, cap, h->methods_weak);
            }
            if (h->shallow) cat(buf, cap, ", modulation depth %.3f < %.2f: too shallow for impacts", h->depth, depth_min);
            cat(buf, cap, ")");
        }
    }
}

spall_status spall_diagnose_spectrum(const double *ses, size_t nbins, double df,
                                     const spall_freqs *f, const spall_diag_options *opt,
                                     spall_diagnosis *out)
{
    spall_diag_options def;
    if (!ses || !f || !out)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (ses %p, f %p, out %p)", (const void *)ses,
                           (const void *)f, (void *)out);
    if (!opt) {
        spall_diag_options_init(&def);
        opt = &def;
    }
    spall_status st = check_options(opt);
    if (st) return st;
    if ((st = diagnose_one(ses, nbins, df, 0.0, f, opt, 0, out))) return st;
    describe(out->evidence, sizeof out->evidence, out, 0, opt->depth_min);
    return SPALL_OK;
}

/* Combination (chosen rules, docs/models.md): a family's level is its level in the benchmark
 * method, the only one that removes the discrete (periodic) components before the envelope;
 * a family clear in the kurtogram or CPW method but not in the benchmark method is periodic,
 * not fault evidence. The verdict is the best clear family; it is confident when clear in
 * >= 2 methods, not carried by the FTF family alone, and no rival family is clear. */
static void combine(const spall_method_result *m, const spall_diag_options *opt, int cage_direct,
                    spall_diagnosis *out)
{
    memset(out, 0, sizeof *out);
    out->cage_direct = cage_direct;
    int bench = m[SPALL_METHOD_BENCHMARK].ran;
    for (int k = 0; k < SPALL_FAULT_COUNT; k++) {
        unsigned mc = 0, mw = 0;
        int rep = -1;
        for (int j = 0; j < SPALL_METHOD_COUNT; j++) {
            if (!m[j].ran) continue;
            const spall_hypothesis *h = &m[j].diag.hyp[k];
            if (h->level == SPALL_EVIDENCE_CLEAR) mc |= 1u << j;
            if (h->level == SPALL_EVIDENCE_WEAK) mw |= 1u << j;
            if (rep < 0 || h->level > m[rep].diag.hyp[k].level ||
                (h->level == m[rep].diag.hyp[k].level && h->p_family < m[rep].diag.hyp[k].p_family))
                rep = j;
        }
        spall_hypothesis *o = &out->hyp[k];
        *o = m[rep].diag.hyp[k];
        o->methods_clear = mc;
        o->methods_weak = mw;
        o->confident = 0;
        o->periodic = 0;
        /* the benchmark method, which removed the discrete components first, decides; a
         * family clear elsewhere but not there is periodic content, not fault evidence */
        if (bench) {
            const spall_hypothesis *hb = &m[SPALL_METHOD_BENCHMARK].diag.hyp[k];
            o->level = hb->level;
            o->via_ftf = hb->via_ftf;
            o->periodic = (mc & ~(1u << SPALL_METHOD_BENCHMARK)) && hb->level != SPALL_EVIDENCE_CLEAR;
            if (o->periodic) o->level = SPALL_EVIDENCE_ABSENT;
        }
    }
    set_verdict(out);
    if (out->fault >= 0) {
        spall_hypothesis *h = &out->hyp[out->fault];
        int rival = 0;
        for (int k = 0; k < SPALL_FAULT_COUNT; k++) {
            if (k == out->fault || out->hyp[k].level != SPALL_EVIDENCE_CLEAR) continue;
            /* a rival: another clear family with at least a quarter of the verdict's
             * modulation depth (chosen; a far shallower one is a by-product of the strong
             * family's spectrum, e.g. its combination lines) */
            if (!(out->hyp[k].depth < 0.25 * h->depth)) rival = 1;
        }
        /* nor is a verdict confident when another family, weak or clear, is the more
         * significant (smaller p_family): the evidence points two ways */
        for (int k = 0; k < SPALL_FAULT_COUNT; k++)
            if (k != out->fault && out->hyp[k].level != SPALL_EVIDENCE_ABSENT &&
                !out->hyp[k].periodic && out->hyp[k].p_family < h->p_family)
                rival = 1;
        h->confident = __builtin_popcount(h->methods_clear) >= 2 && !h->via_ftf && !rival &&
                       !opt->motion_chaotic;
        out->confident = h->confident;
    }
    describe(out->evidence, sizeof out->evidence, out, 1, opt->depth_min);
    if (out->fault >= 0 && opt->motion_chaotic)
        cat(out->evidence, sizeof out->evidence,
            "; not confident: the simulated motion is chaotic, and a rotor rattling in its "
            "clearance impacts at the ball-pass rate without a defect");
}

void spall_analysis_free(spall_analysis *a)
{
    if (!a) return;
    for (int m = 0; m < SPALL_METHOD_COUNT; m++) free(a->method[m].ses);
    spall_kurtogram_map_clear(&a->kurtogram);
    free(a);
}

static double max_fault_freq(const spall_freqs *f)
{
    return fmax(fmax(f->bpfo, f->bpfi), fmax(f->bsf2, f->ftf));
}

/* Workspaces shared by the methods of one analysis. */
typedef struct method_ws {
    size_t n;
    double fs;
    spall_filter *flt;
    spall_kurtogram *kg;
    spall_envelope *env;
    double *tmp; /* [n] */
} method_ws;

/* One method on the prepared record w (overwritten): high-pass (Bedrosian 1963: the envelope
 * separates from the carrier only above the modulation band, so not for a fixed band), band
 * (kurtogram / fixed / whole), SES, band kurtosis and the SES's DC, evidence. map: the
 * kurtogram map when the band came from it (else left empty). */
static spall_status run_method(method_ws *ws, spall_analysis *a, spall_method_kind kind,
                               double *w, const spall_freqs *f, const spall_diag_options *opt,
                               int cage_direct, spall_kurtogram_map *map)
{
    spall_status st;
    spall_method_result *r = &a->method[kind];
    double fs = ws->fs;
    size_t nu = ws->n;
    r->ran = 1;
    r->name = method_names[kind];
    r->band_level = -1.0;
    spall_band_mode mode = opt->band;
    if (kind == SPALL_METHOD_CPW && mode == SPALL_BAND_KURTOGRAM) mode = SPALL_BAND_FULL;
    double fm = max_fault_freq(f);
    a->highpass = 0.0;
    if (mode != SPALL_BAND_FIXED && opt->highpass >= 0.0) {
        double hp = opt->highpass > 0.0 ? opt->highpass : (double)(opt->nharm + 1) * fm;
        if (hp > 0.0 && hp < 0.25 * fs) {
            if ((st = spall_filter_bandpass(ws->flt, w, fs, hp, 0.5 * fs, opt->filter_order, w)))
                return st;
            a->highpass = hp;
        }
    }
    switch (mode) {
    case SPALL_BAND_KURTOGRAM: {
        double min_bw = opt->min_bw;
        if (min_bw <= 0.0) {
            min_bw = (double)(opt->nharm + 1) * fm;
            if (min_bw > 0.5 * fs) min_bw = 0.5 * fs;
        }
        spall_kurtogram_pick p;
        if ((st = spall_kurtogram_compute(ws->kg, w, fs, min_bw, &p)) ||
            (map && (st = spall_kurtogram_map_copy(spall_kurtogram_get_map(ws->kg), map))))
            return st;
        r->band_lo = fmax(a->highpass, p.fc - 0.5 * p.bw);
        r->band_hi = fmin(0.5 * fs, p.fc + 0.5 * p.bw);
        r->band_level = p.level;
        break;
    }
    case SPALL_BAND_FIXED:
        if (!(opt->band_lo >= 0.0 && opt->band_hi > opt->band_lo && opt->band_hi <= 0.5 * fs))
            return SPALL_ERROR(SPALL_ERANGE, "fixed band [%g, %g] Hz: need 0 <= lo < hi <= fs/2 = %g",
                               opt->band_lo, opt->band_hi, 0.5 * fs);
        r->band_lo = opt->band_lo;
        r->band_hi = opt->band_hi;
        break;
    case SPALL_BAND_FULL:
        r->band_lo = a->highpass;
        r->band_hi = 0.5 * fs;
        break;
    default:
        return SPALL_ERROR(SPALL_EINVAL, "band mode %d: use kurtogram (0), fixed (1) or full (2)",
                           (int)opt->band);
    }
    r->ses = malloc(a->nbins * sizeof *r->ses);
    if (!r->ses)
        return SPALL_ERROR(SPALL_ENOMEM, "envelope spectrum of %zu bins: out of memory (%zu bytes)",
                           a->nbins, a->nbins * sizeof *r->ses);
    double lo = r->band_lo, hi = r->band_hi;
    if (lo <= 0.0 && hi >= 0.5 * fs) lo = hi = 0.0; /* whole band */
    if (lo <= 0.0 && hi > 0.0) lo = 0.0;
    if ((st = spall_envelope_spectrum(ws->env, w, fs, lo, hi, opt->filter_order, 1, r->ses)))
        return st;
    /* band kurtosis of the analytic band signal z: E|z|^4 / (E|z|^2)^2 - 2 (0 for complex
     * Gaussian noise, -1 for a tone, > 0 for impacts; Antoni 2006 MSSP 20:282-307); E|z|^2 is
     * the DC of the squared envelope, the reference of the modulation depth */
    if ((st = spall_envelope_last(ws->env, ws->tmp))) return st; /* the band's envelope, as computed for the SES */
    double m2 = 0.0, m4 = 0.0;
    for (size_t i = 0; i < nu; i++) {
        double p2 = ws->tmp[i] * ws->tmp[i];
        m2 += p2;
        m4 += p2 * p2;
    }
    m2 /= (double)nu;
    m4 /= (double)nu;
    r->band_kurtosis = m2 > 0.0 ? m4 / (m2 * m2) - 2.0 : 0.0;
    r->ses_mean = m2;
    return diagnose_one(r->ses, a->nbins, a->df, m2, f, opt, cage_direct, &r->diag);
}

/* The cage's own symptom: an FTF line in the raw amplitude spectrum (CFAR, pfa_clear). */
static spall_status cage_line(const double *x, size_t n, double fs, const spall_freqs *f,
                              const spall_diag_options *opt, int *direct)
{
    *direct = 0;
    spall_spectrum *sp = NULL;
    size_t nb = n / 2 + 1;
    double *amp = malloc(nb * sizeof *amp), *scr = malloc(nb * sizeof *scr);
    spall_status st = SPALL_OK;
    if (!amp || !scr) {
        st = SPALL_ERROR(SPALL_ENOMEM, "spectrum of %zu samples: out of memory", n);
        goto done;
    }
    if ((st = spall_spectrum_create(n, "hann", &sp)) || (st = spall_spectrum_amplitude(sp, x, amp)))
        goto done;
    diag_ctx c = {amp, nb, fs / (double)n, fabs(f->shaft - f->outer), opt->pfa, 0.0, scr};
    spall_line L;
    if (f->ftf * (1.0 + opt->tol) < 0.5 * fs) {
        search_line(&c, f->ftf, opt->tol * f->ftf, 0.5 * f->ftf, &L);
        *direct = L.found && L.p < opt->pfa_clear;
    }
done:
    spall_spectrum_free(sp);
    free(amp);
    free(scr);
    return st;
}

/* Pipeline (Randall & Antoni 2011 fig. 27; Smith & Randall 2015's three methods):
 * 1. keep the last n' = spall_fft_good_size(n) samples (fast FFT lengths; n' >= 0.97 n for
 *    n >= 10^4), statistics of them;
 * 2. the cage's own symptom in the raw spectrum (for the element/cage rule);
 * 3. method "kurtogram": the record, high-passed, band of largest spectral kurtosis, SES;
 *    method "cpw": cepstral pre-whitening, high-passed, whole band, SES (opt->prewhiten);
 *    method "benchmark": the parts periodic at the shaft and cage periods removed
 *    (synchronous removal), then every other discrete line (spectral editing), high-passed,
 *    kurtogram band, SES;
 * 4. graded evidence per method, combined into one verdict. */
spall_status spall_analysis_run(const double *x, size_t n, double fs, const spall_freqs *f,
                                const spall_diag_options *opt, spall_analysis **out)
{
    spall_diag_options def;
    spall_status st;
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "out is NULL");
    *out = NULL;
    if (!x || !f)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (x %p, f %p)", (const void *)x,
                           (const void *)f);
    if (!opt) {
        spall_diag_options_init(&def);
        opt = &def;
    }
    if ((st = check_options(opt))) return st;
    if (!(fs > 0.0)) return SPALL_ERROR(SPALL_EINVAL, "fs = %g Hz: must be > 0", fs);
    size_t nu = spall_fft_good_size(n);
    if (nu < 4096)
        return SPALL_ERROR(SPALL_EINVAL, "record of %zu samples: the analysis needs >= 4096", n);
    const double *x0 = x + (n - nu);
    for (size_t i = 0; i < nu; i++)
        if (!isfinite(x0[i]))
            return SPALL_ERROR(SPALL_EINVAL, "sample %zu is %g: the record must be finite",
                               n - nu + i, x0[i]);

    spall_analysis *a = calloc(1, sizeof *a);
    double *w = malloc(nu * sizeof *w);
    spall_whitener *wh = NULL;
    spall_kurtogram_map maps[SPALL_METHOD_COUNT];
    memset(maps, 0, sizeof maps);
    method_ws ws = {nu, fs, NULL, NULL, NULL, malloc(nu * sizeof(double))};
    double *xf = malloc(nu * sizeof *xf);
    const double *xs = xf;
    if (!a || !w || !ws.tmp || !xf) {
        st = SPALL_ERROR(SPALL_ENOMEM, "analysis of %zu samples: out of memory (%zu bytes asked)", nu,
                         2 * nu * sizeof(double));
        goto fail;
    }
    a->fs = fs;
    a->n_input = n;
    a->n = nu;
    a->nbins = nu / 2 + 1;
    a->df = fs / (double)nu;
    a->band_mode = opt->band;
    if ((st = spall_stats_compute(x0, nu, &a->stats))) goto fail;
    /* the instrument floor: white Gaussian noise opt->floor_db below the record's standard
     * deviation (fixed seed), so that content below any measurement chain's dynamic range
     * (a noise-free simulation's round-off, its integrator's step pattern) cannot be picked as
     * a band or a line; far below the noise of every measured record */
    memcpy(xf, x0, nu * sizeof *xf);
    a->floor_rms = 0.0;
    if (opt->floor_db > 0.0 && a->stats.std > 0.0) {
        gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
        if (!rng) {
            st = SPALL_ERROR(SPALL_ENOMEM, "noise floor generator: out of memory");
            goto fail;
        }
        gsl_rng_set(rng, 1);
        a->floor_rms = a->stats.std * pow(10.0, -opt->floor_db / 20.0);
        for (size_t i = 0; i < nu; i++) xf[i] += gsl_ran_gaussian_ziggurat(rng, a->floor_rms);
        gsl_rng_free(rng);
    }
    int L = opt->kurtogram_levels;
    if (L <= 0) {
        L = 7;
        while (L > 1 && nu / ((size_t)1 << L) < 64) L--;
    }
    if ((st = spall_filter_create(nu, &ws.flt)) || (st = spall_envelope_create(nu, opt->window, &ws.env)) ||
        (st = spall_whitener_create(nu, &wh)) ||
        (opt->band == SPALL_BAND_KURTOGRAM && (st = spall_kurtogram_create(nu, L, &ws.kg))))
        goto fail;
    for (size_t i = 0; i < nu; i++) w[i] = xs[i] - a->stats.mean;
    int cage_direct = 0;
    if ((st = cage_line(w, nu, fs, f, opt, &cage_direct))) goto fail;
    unsigned want = opt->methods ? opt->methods : (1u << SPALL_METHOD_COUNT) - 1u;
    if (!opt->prewhiten) want &= ~(1u << SPALL_METHOD_CPW);
    if (!want) {
        st = SPALL_ERROR(SPALL_EINVAL, "no diagnosis method left to run (methods 0x%x, prewhiten 0: "
                         "cpw was the only one)", opt->methods);
        goto fail;
    }
    double hp = 0.0;
    /* kurtogram */
    if ((want & (1u << SPALL_METHOD_KURTOGRAM)) &&
        (st = run_method(&ws, a, SPALL_METHOD_KURTOGRAM, w, f, opt, cage_direct,
                         &maps[SPALL_METHOD_KURTOGRAM])))
        goto fail;
    hp = a->highpass;
    /* cpw */
    if (want & (1u << SPALL_METHOD_CPW)) {
        if ((st = spall_whiten(wh, xs, w)) ||
            (st = run_method(&ws, a, SPALL_METHOD_CPW, w, f, opt, cage_direct, NULL)))
            goto fail;
        a->prewhitened = 1;
    }
    if (want & (1u << SPALL_METHOD_BENCHMARK)) {
        /* benchmark: the parts periodic at the shaft period and at the cage period (whose
         * harmonics hold the ball-pass rate Z f_c, where varying compliance lives) go first, by
         * synchronous removal at the kinematic periods; then every other discrete line.
         * A rotor rattling in its clearance responds to the ball-pass forcing with period-n
         * motion (period doubling, n-periodic windows: Nan et al. 2016; Zhao et al. 2019
         * fig. 7) of period n ball-pass periods, whose spectrum holds lines at k BPFO / n:
         * periodic too, so removed at the period n / BPFO where those lines are present
         * (n <= SPALL_SUBHARMONIC_MAX; the test keeps a fault's impacts with slip, which
         * have no such lines, from a removal over few, long periods). */
        for (size_t i = 0; i < nu; i++) w[i] = xs[i] - a->stats.mean;
        {
            /* BPFO = Z f_c exactly in the kinematics, not always in published multipliers */
            double fper[2];
            int np = 0;
            if (fabs(f->shaft - f->outer) > 0.0) fper[np++] = fabs(f->shaft - f->outer);
            if (f->ftf > 0.0) fper[np++] = f->ftf;
            if ((st = spall_periodic_remove(w, nu, fs, fper, np, f->bpfo,
                                            f->bpfo > 0.0 ? SPALL_SUBHARMONIC_MAX : 0, w,
                                            &a->synchronous_fraction, &a->subharmonic_order)))
                goto fail;
        }
        if ((st = spall_discrete_remove(wh, w, opt->discrete_db, w, &a->discrete_fraction)))
            goto fail;
        /* what the removals leave, over the instrument floor: a residual within
         * SPALL_RESIDUAL_MARGIN_DB of the floor is the leftover of the periodic parts (their
         * slow change over the record, the estimates' error), modulated as they are, not a
         * random part of its own; the method's families then count as weak at most */
        double er = 0.0;
        for (size_t i = 0; i < nu; i++) er += w[i] * w[i];
        a->residual_over_floor_db = a->floor_rms > 0.0
                                        ? 10.0 * log10(er / ((double)nu * a->floor_rms * a->floor_rms))
                                        : INFINITY;
        if ((st = run_method(&ws, a, SPALL_METHOD_BENCHMARK, w, f, opt, cage_direct,
                             &maps[SPALL_METHOD_BENCHMARK])))
            goto fail;
        if (a->residual_over_floor_db < SPALL_RESIDUAL_MARGIN_DB) {
            spall_diagnosis *bd = &a->method[SPALL_METHOD_BENCHMARK].diag;
            for (int k = 0; k < SPALL_FAULT_COUNT; k++)
                if (bd->hyp[k].level == SPALL_EVIDENCE_CLEAR) bd->hyp[k].level = SPALL_EVIDENCE_WEAK;
            set_verdict(bd);
        }
    }
    if (want & (1u << SPALL_METHOD_KURTOGRAM)) a->highpass = hp;
    combine(a->method, opt, cage_direct, &a->diag);
    /* the primary method: the one whose evidence carried the verdict (lowest p among those
     * where it is clear), else the benchmark method */
    int prim = SPALL_METHOD_BENCHMARK;
    while (!a->method[prim].ran && prim > 0) prim--;
    if (a->diag.fault >= 0) {
        double best = INFINITY;
        for (int m = 0; m < SPALL_METHOD_COUNT; m++) {
            const spall_hypothesis *h = &a->method[m].diag.hyp[a->diag.fault];
            if (a->method[m].ran && h->level == SPALL_EVIDENCE_CLEAR && h->p_family < best) {
                best = h->p_family;
                prim = m;
            }
        }
    }
    a->primary = prim;
    const spall_method_result *pr = &a->method[prim];
    a->ses = pr->ses;
    a->band_lo = pr->band_lo;
    a->band_hi = pr->band_hi;
    a->band_fc = 0.5 * (pr->band_lo + pr->band_hi);
    a->band_bw = pr->band_hi - pr->band_lo;
    a->band_level = pr->band_level;
    a->band_kurtosis = pr->band_kurtosis;
    a->band_mode = prim == SPALL_METHOD_CPW && opt->band == SPALL_BAND_KURTOGRAM ? SPALL_BAND_FULL : opt->band;
    int mapm = maps[prim].nrows > 0 ? prim : (maps[SPALL_METHOD_BENCHMARK].nrows > 0 ? SPALL_METHOD_BENCHMARK
                                                                                  : SPALL_METHOD_KURTOGRAM);
    a->kurtogram = maps[mapm];
    a->kurtogram_method = maps[mapm].nrows > 0 ? mapm : -1;
    memset(&maps[mapm], 0, sizeof maps[mapm]);
    for (int m = 0; m < SPALL_METHOD_COUNT; m++) spall_kurtogram_map_clear(&maps[m]);
    spall_envelope_free(ws.env);
    spall_filter_free(ws.flt);
    spall_kurtogram_free(ws.kg);
    spall_whitener_free(wh);
    free(ws.tmp);
    free(xf);
    free(w);
    *out = a;
    return SPALL_OK;
fail:
    for (int m = 0; m < SPALL_METHOD_COUNT; m++) spall_kurtogram_map_clear(&maps[m]);
    spall_envelope_free(ws.env);
    spall_filter_free(ws.flt);
    spall_kurtogram_free(ws.kg);
    spall_whitener_free(wh);
    free(ws.tmp);
    free(xf);
    free(w);
    spall_analysis_free(a);
    return st;
}

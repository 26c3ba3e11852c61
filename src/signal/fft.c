/* spall: FFTW planner guard (see signal_impl.h) and the fast-length helper. */
#include <pthread.h>

#include "signal/signal_impl.h"
#include "spall/signal.h"

static pthread_mutex_t spall_fftw_planner_lock = PTHREAD_MUTEX_INITIALIZER;

/* Resident plans: one plan per (kind, length, in-place) made is kept until the process ends,
 * so that FFTW keeps its twiddle tables (shared among the plans of one size, computed with
 * sines and cosines when the first is made, freed with the last) for the next plan of that
 * size: an analysis makes some twenty plans of a few sizes. Only lengths up to
 * SPALL_RESIDENT_MAX_N (chosen: 2^21, tables of at most a few tens of MB) and
 * SPALL_RESIDENT_SLOTS (chosen) of them. Under the planner lock. */
#define SPALL_RESIDENT_SLOTS 32
#define SPALL_RESIDENT_MAX_N ((size_t)1 << 21)
static struct {
    int kind, inplace;
    size_t n;
    fftw_plan p;
} resident[SPALL_RESIDENT_SLOTS];
static int nresident = 0;

static fftw_plan plan_raw(spall_plan_kind kind, size_t n, void *in, void *out)
{
    fftw_plan p = NULL;
    switch (kind) {
    case SPALL_PLAN_R2C:
        p = fftw_plan_dft_r2c_1d((int)n, (double *)in, (fftw_complex *)out, FFTW_ESTIMATE);
        break;
    case SPALL_PLAN_C2R:
        p = fftw_plan_dft_c2r_1d((int)n, (fftw_complex *)in, (double *)out, FFTW_ESTIMATE);
        break;
    case SPALL_PLAN_C2C_FWD:
        p = fftw_plan_dft_1d((int)n, (fftw_complex *)in, (fftw_complex *)out, FFTW_FORWARD,
                             FFTW_ESTIMATE);
        break;
    case SPALL_PLAN_C2C_BWD:
        p = fftw_plan_dft_1d((int)n, (fftw_complex *)in, (fftw_complex *)out, FFTW_BACKWARD,
                             FFTW_ESTIMATE);
        break;
    }
    return p;
}

fftw_plan spall_plan_make_locked(spall_plan_kind kind, size_t n, void *in, void *out)
{
    if (n == 0 || n > (size_t)0x7fffffff) return NULL;
    pthread_mutex_lock(&spall_fftw_planner_lock);
    fftw_plan p = plan_raw(kind, n, in, out);
    int inplace = in == out;
    if (p && n <= SPALL_RESIDENT_MAX_N && nresident < SPALL_RESIDENT_SLOTS) {
        int have = 0;
        for (int i = 0; i < nresident && !have; i++)
            have = resident[i].kind == (int)kind && resident[i].n == n && resident[i].inplace == inplace;
        if (!have) {
            /* FFTW_ESTIMATE plans without touching the arrays */
            fftw_plan r = plan_raw(kind, n, in, out);
            if (r) {
                resident[nresident].kind = (int)kind;
                resident[nresident].n = n;
                resident[nresident].inplace = inplace;
                resident[nresident++].p = r;
            }
        }
    }
    pthread_mutex_unlock(&spall_fftw_planner_lock);
    return p;
}

void spall_plan_destroy_locked(fftw_plan p)
{
    if (!p) return;
    pthread_mutex_lock(&spall_fftw_planner_lock);
    fftw_destroy_plan(p);
    pthread_mutex_unlock(&spall_fftw_planner_lock);
}

/* Largest n' <= n with prime factors in {2, 3, 5, 7}: FFTW is fastest on such lengths. */
size_t spall_fft_good_size(size_t n)
{
    for (size_t m = n; m > 0; m--) {
        size_t r = m;
        while (r % 2 == 0)
            r /= 2;
        while (r % 3 == 0)
            r /= 3;
        while (r % 5 == 0)
            r /= 5;
        while (r % 7 == 0)
            r /= 7;
        if (r == 1) return m;
    }
    return 0;
}

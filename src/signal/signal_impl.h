/* spall internal: FFTW planner guard shared by the signal workspaces.
 * FFTW's planner (fftw_plan_*, fftw_destroy_plan) is not thread-safe; fftw_execute_* on
 * distinct plans/arrays is. Every plan in spall is made and destroyed through these two
 * functions, which hold one static pthread mutex. */
#ifndef SPALL_SIGNAL_IMPL_H
#define SPALL_SIGNAL_IMPL_H

#include <fftw3.h>
#include <stddef.h>

#define SPALL_PI 3.14159265358979323846

/* Plan kinds made under the lock. */
typedef enum spall_plan_kind {
    SPALL_PLAN_R2C = 0, /* real n -> complex n/2+1 */
    SPALL_PLAN_C2R = 1, /* complex n/2+1 -> real n (unnormalised) */
    SPALL_PLAN_C2C_FWD = 2,
    SPALL_PLAN_C2C_BWD = 3
} spall_plan_kind;

/* Make an FFTW_ESTIMATE plan under the planner lock; NULL on failure. */
fftw_plan spall_plan_make_locked(spall_plan_kind kind, size_t n, void *in, void *out);

/* Destroy a plan under the planner lock (NULL is a no-op). */
void spall_plan_destroy_locked(fftw_plan p);

/* The k-th smallest of v[0..n-1] (k < n, 0-based; Hoare's selection, expected O(n)); v is
 * reordered: v[0..k-1] <= v[k] <= v[k+1..n-1]. The same value a sort would put at v[k]. */
double spall_select_kth(double *v, size_t n, size_t k);

/* Coherent sum of a window: sum w[i]. */
double spall_window_sum_impl(const double *w, size_t n);

#endif

/* spall: resonances f_el and f_eh of the seed-003 ball-bearing model (include/spall/ballbearing.h;
 * seed S3 = Niu et al. 2014, section 3.5, Tables 2 and 3).
 *
 * Seed S3 reads its two resonances off the frequency spectrum of the simulated pedestal
 * acceleration under the defect impacts: f_el (pedestal dominated) and f_eh (contact
 * dominated). The matching quantity of the linearised model is the peak of the
 * pedestal-acceleration frequency response to a force on the pedestal (the impact on the
 * outer race loads the outer ring, which is part of the pedestal mass). For a damped mode
 * this peak lies above the damped natural frequency Im(lambda): for one degree of freedom
 * the acceleration response |omega^2 / (k - m omega^2 + i c omega)| peaks at
 * omega_n / sqrt(1 - 2 zeta^2), while Im(lambda) = omega_n sqrt(1 - zeta^2). With a fixed
 * pedestal damping, zeta = c / (2 sqrt(k m)) grows as the pedestal stiffness falls, so the
 * peak moves up most at the softest pedestal: that is what bends seed S3's f_el curve
 * (380.4, 593.1, 1038 Hz: ratios 1.56 and 1.75 against sqrt(3) = 1.73 and sqrt(10/3) = 1.83).
 * Both the peak and the modal frequency are returned. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>

#include "spall/ballbearing.h"

#define PI 3.14159265358979323846

/* |pedestal acceleration| at omega for a unit force on the pedestal: the modal sum
 * omega |sum_k V[iv][k] w_k / (i omega - lambda_k)|, w = V^-1 e_iv (times 1/m_p, dropped). */
static double frf(const gsl_matrix_complex *V, const gsl_vector_complex *ev,
                  const gsl_vector_complex *w, size_t iv, double f)
{
    const double om = 2.0 * PI * f;
    gsl_complex s = gsl_complex_rect(0.0, 0.0);
    for (size_t k = 0; k < ev->size; k++) {
        gsl_complex t =
            gsl_complex_mul(gsl_matrix_complex_get(V, iv, k), gsl_vector_complex_get(w, k));
        gsl_complex d = gsl_complex_sub(gsl_complex_rect(0.0, om), gsl_vector_complex_get(ev, k));
        s = gsl_complex_add(s, gsl_complex_div(t, d));
    }
    return om * gsl_complex_abs(s);
}

/* Largest peak of the FRF on [f0, f1]: a scan at step df, then golden-section refinement
 * on the bracket around the best grid point (to 1e-3 Hz). */
static double frf_peak(const gsl_matrix_complex *V, const gsl_vector_complex *ev,
                       const gsl_vector_complex *w, size_t iv, double f0, double f1, double df)
{
    double best = -1.0, fb = f0;
    for (double f = f0; f <= f1; f += df) {
        double a = frf(V, ev, w, iv, f);
        if (a > best) {
            best = a;
            fb = f;
        }
    }
    double a = fmax(f0, fb - df), b = fmin(f1, fb + df);
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = frf(V, ev, w, iv, c), fd = frf(V, ev, w, iv, d);
    while (b - a > 1e-3) {
        if (fc > fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = frf(V, ev, w, iv, c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = frf(V, ev, w, iv, d);
        }
    }
    return 0.5 * (a + b);
}

static size_t state_index(const spall_model *m, const char *name)
{
    for (size_t i = 0; i < m->n_state; i++)
        if (!strcmp(m->state_names[i], name)) return i;
    return (size_t)-1;
}

/* Steps:
 *  1. the model without defects at its starting equilibrium (quasi-static solution with
 *     centrifugal force, speeds of pure rolling: the operating point of p);
 *  2. Jacobian of the right-hand side by central differences (1e-10 m or rad on positions
 *     and angles, 1e-7 on rates); eigenvalues and eigenvectors by gsl_eigen_nonsymmv;
 *  3. modal frequencies: the mode below 3 kHz whose largest displacement component is the
 *     pedestal's x (f_el_modal, zeta_el), the mode above 2 kHz whose largest component is the
 *     inner ring's x relative to the pedestal (f_eh_modal);
 *  4. the pedestal-acceleration response to a force on the pedestal along x, from the modal
 *     sum; f_el = its largest peak on [20, 3000] Hz, f_eh = its largest peak on
 *     [2000, 30000] Hz. */
spall_status spall_ballbearing_resonances(const spall_ballbearing_params *p,
                                          spall_bb_resonances *out)
{
    if (!p || !out) return SPALL_ERROR(SPALL_EINVAL, "ballbearing resonances: NULL argument");
    spall_ballbearing_params q = *p;
    q.n_defects = 0;
    spall_model m;
    spall_status st = spall_ballbearing_create(&q, &m);
    if (st) return st;
    const size_t n = m.n_state;
    const size_t ixp = state_index(&m, "xp"), ivxp = state_index(&m, "vxp"),
                 ixi = state_index(&m, "x");
    gsl_matrix *J = gsl_matrix_alloc(n, n);
    gsl_vector_complex *ev = gsl_vector_complex_alloc(n), *b = gsl_vector_complex_calloc(n),
                       *w = gsl_vector_complex_alloc(n);
    gsl_matrix_complex *V = gsl_matrix_complex_alloc(n, n), *LU = gsl_matrix_complex_alloc(n, n);
    gsl_eigen_nonsymmv_workspace *ws = gsl_eigen_nonsymmv_alloc(n);
    gsl_permutation *perm = gsl_permutation_alloc(n);
    double *y = calloc(3 * n, sizeof *y);
    if (!J || !ev || !b || !w || !V || !LU || !ws || !perm || !y) {
        st = SPALL_ERROR(SPALL_ENOMEM, "ballbearing resonances: out of memory (%zu states)", n);
        goto done;
    }
    if (ixp >= n || ivxp >= n || ixi >= n) {
        st = SPALL_ERROR(SPALL_EINTERNAL, "ballbearing resonances: ring states not found");
        goto done;
    }
    double *f1 = y + n, *f2 = y + 2 * n;
    m.type->initial_state(&m, y);
    for (size_t j = 0; j < n; j++) {
        const char *u = m.state_units[j];
        double h = (!strcmp(u, "m") || !strcmp(u, "rad")) ? 1e-10 : 1e-7;
        double y0 = y[j];
        y[j] = y0 + h;
        m.ode.rhs(0.0, y, f1, m.ode.ctx);
        y[j] = y0 - h;
        m.ode.rhs(0.0, y, f2, m.ode.ctx);
        y[j] = y0;
        for (size_t i = 0; i < n; i++)
            gsl_matrix_set(J, i, j, (f1[i] - f2[i]) / (2.0 * h));
    }
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int e1 = gsl_eigen_nonsymmv(J, ev, V, ws);
    int sg = 0;
    gsl_matrix_complex_memcpy(LU, V);
    int e2 = e1 ? e1 : gsl_linalg_complex_LU_decomp(LU, perm, &sg);
    gsl_vector_complex_set(b, ivxp, gsl_complex_rect(1.0, 0.0));
    int e3 = e2 ? e2 : gsl_linalg_complex_LU_solve(LU, perm, b, w);
    gsl_set_error_handler(old);
    if (e3) {
        st = SPALL_ERROR(SPALL_ENOCONV, "ballbearing resonances: eigen decomposition failed (%s)",
                         gsl_strerror(e3));
        goto done;
    }
    double best_el = 0.0, best_eh = 0.0;
    out->f_el_modal = out->f_eh_modal = out->zeta_el = NAN;
    for (size_t k = 0; k < n; k++) {
        gsl_complex lam = gsl_vector_complex_get(ev, k);
        double f = GSL_IMAG(lam) / (2.0 * PI);
        if (f < 20.0) continue;
        double vmax = 0.0;
        for (size_t i = 0; i < n; i++)
            if (!strcmp(m.state_units[i], "m"))
                vmax = fmax(vmax, gsl_complex_abs(gsl_matrix_complex_get(V, i, k)));
        if (!(vmax > 0.0)) continue;
        double vp = gsl_complex_abs(gsl_matrix_complex_get(V, ixp, k)) / vmax;
        double vr = gsl_complex_abs(gsl_complex_sub(gsl_matrix_complex_get(V, ixi, k),
                                                    gsl_matrix_complex_get(V, ixp, k))) /
                    vmax;
        if (f < 3000.0 && vp > best_el) {
            best_el = vp;
            out->f_el_modal = f;
            out->zeta_el = -GSL_REAL(lam) / gsl_complex_abs(lam);
        }
        if (f > 2000.0 && vr > best_eh) {
            best_eh = vr;
            out->f_eh_modal = f;
        }
    }
    out->f_el = frf_peak(V, ev, w, ivxp, 20.0, 3000.0, 2.0);
    out->f_eh = frf_peak(V, ev, w, ivxp, 2000.0, 30000.0, 10.0);
    st = SPALL_OK;
done:
    free(y);
    gsl_permutation_free(perm);
    gsl_eigen_nonsymmv_free(ws);
    gsl_matrix_complex_free(LU);
    gsl_matrix_complex_free(V);
    gsl_vector_complex_free(w);
    gsl_vector_complex_free(b);
    gsl_vector_complex_free(ev);
    gsl_matrix_free(J);
    spall_model_destroy(&m);
    return st;
}

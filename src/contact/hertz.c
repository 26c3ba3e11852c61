/* spall: Hertz point contact of a ball on a grooved race (Harris &
 * Kotzalas 2006 ch. 6; Hamrock & Brewe 1983; Brewe & Hamrock 1977). */
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_ellint.h>

#include "spall/contact.h"

#define PI 3.14159265358979323846
#define KAPPA_MAX 1000.0

/* GSL takes the modulus k = sqrt(m). The domain is checked here so that GSL's error handler
 * (which aborts by default) is never reached. */
spall_status spall_ellint_ke(double m, double *K, double *E)
{
    if (!(m >= 0.0 && m < 1.0))
        return SPALL_ERROR(SPALL_ERANGE, "elliptic integrals: parameter m = %g: must be in [0, 1)",
                           m);
    double k = sqrt(m);
    if (K) *K = gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE);
    if (E) *E = gsl_sf_ellint_Ecomp(k, GSL_PREC_DOUBLE);
    return SPALL_OK;
}

/* F(kappa) - F_target, with F(kappa) = [(kappa^2+1)E - 2K] / [(kappa^2-1)E] (Harris eq. 6.29). */
static double f_of_kappa(double kappa, void *p)
{
    double target = *(const double *)p;
    double k2 = kappa * kappa, m = 1.0 - 1.0 / k2, K, E;
    spall_ellint_ke(m, &K, &E);
    return ((k2 + 1.0) * E - 2.0 * K) / ((k2 - 1.0) * E) - target;
}

/* Steps: F = 0 gives kappa = 1 (circular contact). Otherwise bracket kappa in
 * [1 + 1e-9, 1000] (F is monotonic increasing in kappa, Harris & Kotzalas 2006 ch. 6), check the sign
 * change ourselves, and run GSL's Brent solver to an interval of 1e-14 relative. */
spall_status spall_hertz_kappa(double f_rho, double *kappa)
{
    if (!kappa) return SPALL_ERROR(SPALL_EINVAL, "hertz kappa: NULL output");
    if (!(f_rho >= 0.0 && f_rho < 1.0))
        return SPALL_ERROR(SPALL_ERANGE, "curvature difference F(rho) = %g: must be in [0, 1)",
                           f_rho);
    double lo = 1.0 + 1e-9, hi = KAPPA_MAX;
    double target = f_rho;
    if (f_of_kappa(lo, &target) >= 0.0) {
        *kappa = f_rho == 0.0 ? 1.0 : lo;
        return SPALL_OK;
    }
    if (f_of_kappa(hi, &target) < 0.0)
        return SPALL_ERROR(SPALL_ERANGE,
                           "curvature difference F(rho) = %.12g needs an ellipticity above %g "
                           "(nearly a line contact): use a line-contact law",
                           f_rho, KAPPA_MAX);
    gsl_function fn = {f_of_kappa, &target};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return SPALL_ERROR(SPALL_ENOMEM, "hertz kappa: cannot allocate the root solver");
    gsl_root_fsolver_set(s, &fn, lo, hi);
    int status = GSL_CONTINUE, iter = 0;
    double r = 0.5 * (lo + hi);
    while (status == GSL_CONTINUE && iter++ < 200) {
        gsl_root_fsolver_iterate(s);
        r = gsl_root_fsolver_root(s);
        double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
        status = gsl_root_test_interval(a, b, 0.0, 1e-14);
    }
    gsl_root_fsolver_free(s);
    if (status != GSL_SUCCESS)
        return SPALL_ERROR(SPALL_ENOCONV, "hertz kappa: Brent did not converge for F(rho) = %.12g",
                           f_rho);
    *kappa = r;
    return SPALL_OK;
}

double spall_reduced_modulus(const spall_material *m1, const spall_material *m2)
{
    return 1.0 / ((1.0 - m1->nu * m1->nu) / m1->E + (1.0 - m2->nu * m2->nu) / m2->E);
}

/* Steps (Harris & Kotzalas 2006 ch. 6; Hamrock & Brewe 1983):
 *  1. gamma = D cos(alpha)/d_m; curvatures rho_I1 = rho_I2 = 2/D,
 *     inner: rho_II1 = +(2/D) gamma/(1-gamma), outer: rho_II1 = -(2/D) gamma/(1+gamma),
 *     rho_II2 = -1/(f D); Sum_rho and F(rho); R_x = (D/2)(1 -+ gamma), R_y = f D/(2f-1).
 *  2. kappa, K(m), E(m): exact (Brent + GSL) or the closed forms with alpha_r = R_y/R_x:
 *     HB83: kappa = alpha_r^(2/pi), E = 1 + (pi/2-1)/alpha_r, K = pi/2 + (pi/2-1) ln alpha_r;
 *     BH77: kappa = 1.0339 alpha_r^0.636, E = 1.0003 + 0.5968/alpha_r, K = 1.5277 + 0.6023 ln
 * alpha_r.
 *  3. a* = (2 kappa^2 E/pi)^(1/3), b* = (2E/(pi kappa))^(1/3),
 *     delta* = (2K/pi) (pi/(2 kappa^2 E))^(1/3).
 *  4. K_c = (4 sqrt(2)/3) E* Sum_rho^(-1/2) delta*^(-3/2) (seed S0 eqs. 7-8). With the
 *     approximate kappa, K, E this is the same as Hamrock's deflection formula (Hamrock & Brewe 1983). */
spall_status spall_point_contact_init(double d, double dm, double alpha, double f, spall_race race,
                                      const spall_material *ball, const spall_material *race_mat,
                                      spall_ellipticity method, spall_point_contact *out)
{
    if (!ball || !race_mat || !out)
        return SPALL_ERROR(SPALL_EINVAL, "point contact: NULL argument");
    if (!(d > 0.0) || !(dm > d))
        return SPALL_ERROR(SPALL_ERANGE, "point contact: D = %g m, d_m = %g m: need 0 < D < d_m", d,
                           dm);
    if (!(f > 0.5) || !isfinite(f))
        return SPALL_ERROR(SPALL_EGEOM, "point contact: groove conformity f = %g: must be > 0.5",
                           f);
    if (!(alpha >= 0.0 && alpha < PI / 2))
        return SPALL_ERROR(SPALL_ERANGE,
                           "point contact: contact angle %g deg: must be in [0, 90) deg",
                           alpha * 180.0 / PI);
    if (!(ball->E > 0.0) || !(race_mat->E > 0.0))
        return SPALL_ERROR(SPALL_ERANGE, "point contact: Young's moduli %g, %g Pa: must be > 0",
                           ball->E, race_mat->E);
    spall_point_contact c = {0};
    c.race = race;
    c.method = method;
    c.gamma = d * cos(alpha) / dm;
    double g = c.gamma;
    double rho_ii1 =
        race == SPALL_RACE_INNER ? (2.0 / d) * g / (1.0 - g) : -(2.0 / d) * g / (1.0 + g);
    double rho_ii2 = -1.0 / (f * d);
    double rho_i = 2.0 / d;
    c.sum_rho = rho_i + rho_i + rho_ii1 + rho_ii2;
    c.f_rho = ((rho_i - rho_i) + (rho_ii1 - rho_ii2)) / c.sum_rho;
    c.rx = 0.5 * d * (race == SPALL_RACE_INNER ? 1.0 - g : 1.0 + g);
    c.ry = f * d / (2.0 * f - 1.0);
    double ar = c.ry / c.rx;
    switch (method) {
    case SPALL_ELLIPTICITY_EXACT: {
        spall_status s = spall_hertz_kappa(c.f_rho, &c.kappa);
        if (s) return s;
        s = spall_ellint_ke(1.0 - 1.0 / (c.kappa * c.kappa), &c.ell_k, &c.ell_e);
        if (s) return s;
        break;
    }
    case SPALL_ELLIPTICITY_HB83:
        c.kappa = pow(ar, 2.0 / PI);
        c.ell_e = 1.0 + (PI / 2.0 - 1.0) / ar;
        c.ell_k = PI / 2.0 + (PI / 2.0 - 1.0) * log(ar);
        break;
    case SPALL_ELLIPTICITY_BH77:
        c.kappa = 1.0339 * pow(ar, 0.6360);
        c.ell_e = 1.0003 + 0.5968 / ar;
        c.ell_k = 1.5277 + 0.6023 * log(ar);
        break;
    default:
        return SPALL_ERROR(SPALL_EINVAL,
                           "point contact: ellipticity method %d: must be 0 (exact), 1 "
                           "(hamrock-brewe-1983) or 2 (brewe-hamrock-1977)",
                           (int)method);
    }
    double k2 = c.kappa * c.kappa;
    c.a_star = cbrt(2.0 * k2 * c.ell_e / PI);
    c.b_star = cbrt(2.0 * c.ell_e / (PI * c.kappa));
    c.delta_star = (2.0 * c.ell_k / PI) * cbrt(PI / (2.0 * k2 * c.ell_e));
    c.e_star = spall_reduced_modulus(ball, race_mat);
    c.k = (4.0 * sqrt(2.0) / 3.0) * c.e_star / sqrt(c.sum_rho) / pow(c.delta_star, 1.5);
    *out = c;
    return SPALL_OK;
}

/* c = [3Q/(2 Sum_rho E*)]^(1/3); a = a* c, b = b* c, p_max = 3Q/(2 pi a b),
 * delta = delta* (Sum_rho/2) c^2 (Harris & Kotzalas 2006 ch. 6; Harris eqs. 6.35-6.43). */
spall_status spall_point_contact_load(const spall_point_contact *c, double q,
                                      spall_contact_state *out)
{
    if (!c || !out) return SPALL_ERROR(SPALL_EINVAL, "point contact load: NULL argument");
    if (!(q >= 0.0) || !isfinite(q))
        return SPALL_ERROR(SPALL_ERANGE, "contact load Q = %g N: must be a finite value >= 0", q);
    double cc = cbrt(3.0 * q / (2.0 * c->sum_rho * c->e_star));
    out->q = q;
    out->a = c->a_star * cc;
    out->b = c->b_star * cc;
    out->p_max = q > 0.0 ? 3.0 * q / (2.0 * PI * out->a * out->b) : 0.0;
    out->delta = c->delta_star * 0.5 * c->sum_rho * cc * cc;
    return SPALL_OK;
}

double spall_contact_combine(double k_i, double k_o, double n)
{
    return pow(pow(1.0 / k_i, 1.0 / n) + pow(1.0 / k_o, 1.0 / n), -n);
}

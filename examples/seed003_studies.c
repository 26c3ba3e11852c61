/* Seed 003 studies with the "ballbearing" model (Niu, Cao, He, Li, J. Manuf. Sci. Eng. 136
 * (2014) 041015). Each study reads its example case (examples/seed003_*.ini), varies one
 * key through spall_case_set, integrates with the case's integrator and prints a table.
 * Build and run: examples/seed003_run.sh (compiles this file against build/libspall.a).
 *
 *   width     defect width vs impact force (9000 rpm, F_a = 3000 N; seed Fig. 14)
 *   radial    pure radial load, contact forces of ball 1 over a cage turn (Fig. 16) and
 *             defect position vs impact force (Fig. 17)
 *   spectra   outer/inner defects: spectrum and envelope-spectrum lines (Figs. 19, 21),
 *             dynamic fault frequencies from the mean cage speed vs kinematic ones
 *   fel       f_el, f_eh vs axial load and pedestal stiffness (Tables 2, 3)
 *   h7018c    the H7018C test: envelope spectrum of the pedestal acceleration (Fig. 27)
 *   orbit     orbital speed of ball 1 through the load zone, combined loads (Fig. 22)
 * Usage: seed003_studies <study> <examples dir> [width: depth, e.g. "0.2 mm";
 *        h7018c: contact damping, e.g. "1500 N*s/m"] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "spall/ballbearing.h"
#include "spall/case.h"
#include "spall/integrator.h"
#include "spall/setup.h"
#include "spall/signal.h"


#define PI 3.14159265358979323846

typedef struct run {
    spall_case c;
    spall_bearing b;
    spall_model m;
    double *y, *out;
    double fs;     /* sample rate, Hz */
    double t_keep; /* samples before this time are not stored */
    size_t n, cap;
    double *ax; /* pedestal acceleration x */
    double *qo1, *qi1, *tt, *wo1;
    double wsum; /* sum of w_cage samples */
    double kick; /* initial pedestal velocity added along x, m/s */
    size_t wn;
} run;

static int sample(double t, const double *y, void *u)
{
    run *r = (run *)u;
    r->m.type->outputs(&r->m, t, y, r->out);
    if (t < r->t_keep || r->n >= r->cap) return 0;
    r->tt[r->n] = t;
    r->ax[r->n] = r->out[0];
    r->qi1[r->n] = r->out[10];
    r->qo1[r->n] = r->out[11];
    r->wo1[r->n] = r->out[14];
    r->n++;
    r->wsum += r->out[7];
    r->wn++;
    return 0;
}

static void die(const char *what, spall_status st)
{
    fprintf(stderr, "seed003_studies: %s failed (%s)\n", what, spall_status_str(st));
    exit(1);
}

static void load(run *r, const char *dir, const char *file)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    memset(r, 0, sizeof *r);
    spall_status st = spall_case_parse_file(&r->c, path);
    if (st) die(path, st);
}

static void set(run *r, const char *key, const char *val)
{
    spall_status st = spall_case_set(&r->c, key, val, "study");
    if (st) die(key, st);
}

/* Integrate [0, T] sampling at fs; keep samples from t_keep. Returns the CPU seconds. */
static double go(run *r, double T, double fs, double t_keep)
{
    spall_status st;
    if ((st = spall_setup_bearing(&r->c, &r->b))) die("bearing", st);
    if ((st = spall_setup_model(&r->c, &r->b, &r->m))) die("model", st);
    r->y = calloc(r->m.n_state, sizeof *r->y);
    r->out = calloc(r->m.n_outputs, sizeof *r->out);
    r->fs = fs;
    r->t_keep = t_keep;
    r->cap = (size_t)((T - t_keep) * fs) + 4;
    r->ax = calloc(r->cap, sizeof(double));
    r->qo1 = calloc(r->cap, sizeof(double));
    r->qi1 = calloc(r->cap, sizeof(double));
    r->tt = calloc(r->cap, sizeof(double));
    r->wo1 = calloc(r->cap, sizeof(double));
    r->m.type->initial_state(&r->m, r->y);
    r->y[12] += r->kick; /* vxp */
    spall_integrator_opts o = spall_integrator_opts_default();
    o.rtol = r->c.solver.rtol;
    o.atol = r->c.solver.atol;
    o.max_events = 256;
    spall_integrator *w = NULL;
    if ((st = spall_integrator_create(r->c.solver.integrator, r->m.n_state, &o, &w)))
        die("integrator", st);
    clock_t c0 = clock();
    if ((st = spall_integrate(w, &r->m.ode, 0.0, r->y, T, 1.0 / fs, sample, r)))
        die("integrate", st);
    spall_integrator_free(w);
    return (double)(clock() - c0) / CLOCKS_PER_SEC;
}

static void done(run *r)
{
    spall_model_destroy(&r->m);
    free(r->y);
    free(r->out);
    free(r->ax);
    free(r->qo1);
    free(r->qi1);
    free(r->tt);
    free(r->wo1);
}

/* Largest local maximum of spec in [f0, f1] (bin df), excluding +-guard bins around the
 * previous picks. */
static double peak(const double *s, size_t nb, double df, double f0, double f1, double *amp)
{
    size_t k0 = (size_t)fmax(1.0, f0 / df), k1 = (size_t)fmin((double)nb - 2, f1 / df), best = k0;
    for (size_t k = k0; k <= k1; k++)
        if (s[k] > s[best] && s[k] >= s[k - 1] && s[k] >= s[k + 1]) best = k;
    if (amp) *amp = s[best];
    return best * df;
}

/* Envelope spectrum (squared envelope of the band [lo, hi]) of the last power-of-two samples. */
static double *env_spectrum(const run *r, double lo, double hi, size_t *nb, double *df)
{
    size_t n = 1;
    while (2 * n <= r->n)
        n *= 2;
    spall_envelope *e = NULL;
    spall_envelope_create(n, "hann", &e);
    double *s = calloc(n / 2 + 1, sizeof *s);
    spall_envelope_spectrum(e, r->ax + (r->n - n), r->fs, lo, hi, 4, 1, s);
    spall_envelope_free(e);
    *nb = n / 2 + 1;
    *df = r->fs / n;
    return s;
}

static double *amp_spectrum(const run *r, size_t *nb, double *df)
{
    size_t n = 1;
    while (2 * n <= r->n)
        n *= 2;
    spall_spectrum *sp = NULL;
    spall_spectrum_create(n, "hann", &sp);
    double *a = calloc(n / 2 + 1, sizeof *a);
    spall_spectrum_amplitude(sp, r->ax + (r->n - n), a);
    spall_spectrum_free(sp);
    *nb = n / 2 + 1;
    *df = r->fs / n;
    return a;
}

/* Impact force of ball 1 crossing an outer-race defect centred at theta_d (rad): the largest
 * outer contact load from the window's middle to 0.3 ms after its exit. */
static double impact_force(run *r, double theta_d, double width)
{
    double wc = 2.0 * PI * r->m.freqs.ftf;
    double ro = 0.5 * r->b.dm + 0.5 * r->b.d * cos(r->b.alpha);
    double half = width / (2.0 * ro);
    double t_mid = theta_d / wc, t_exit = (theta_d + half) / wc;
    double qmax = 0.0;
    for (size_t i = 0; i < r->n; i++)
        if (r->tt[i] >= t_mid && r->tt[i] <= t_exit + 3e-4 && r->qo1[i] > qmax) qmax = r->qo1[i];
    return qmax;
}

static void study_width(const char *dir, const char *only_depth)
{
    const double widths[] = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0,
                             4.5,  5.0, 5.5,  6.0, 6.5, 7.0, 8.0};
    const char *depths[2] = {"0.2 mm",
                             "0.05 mm"}; /* the case's (0.2 mm, section 3.4's) and a shallow one */
    if (only_depth) depths[0] = only_depth;
    for (int dk = 0; dk < (only_depth ? 1 : 2); dk++) {
        printf(
            "# defect width vs impact force, 9000 rpm, F_a = 3000 N (seed 003 Fig. 14), depth %s\n",
            depths[dk]);
        printf("# width_mm  Q_before_N  impact_force_N  ratio  cpu_s\n");
        for (size_t i = 0; i < sizeof widths / sizeof widths[0]; i++) {
            run r;
            load(&r, dir, "seed003_width.ini");
            char v[32];
            snprintf(v, sizeof v, "%g mm", widths[i]);
            set(&r, "defect.width", v);
            set(&r, "defect.depth", depths[dk]);
            double th = r.c.defects[0].angle;
            double wc = 0.5 * r.c.operating.speed * (1.0 - 11.1125 / 116.96 * cos(15.0 * PI / 180));
            double T = th / wc + 1.2e-3;
            double cpu = go(&r, T, 1e6, 0.0);
            double q0 = r.qo1[(size_t)(0.5 * th / wc * 1e6)];
            double qi = impact_force(&r, th, widths[i] * 1e-3);
            printf("%6.2f  %10.1f  %12.1f  %6.3f  %.2f\n", widths[i], q0, qi, qi / q0, cpu);
            done(&r);
        }
    }
}

static void study_radial(const char *dir)
{
    run r;
    load(&r, dir, "seed003_radial.ini");
    r.c.defect_count = 0; /* healthy run for the load distribution */
    double wc = 0.5 * r.c.operating.speed * (1.0 - 11.1125 / 116.96);
    double T = 2.0 * PI / wc;
    go(&r, T, 50e3, 0.0);
    printf(
        "# pure radial 1000 N, 10000 rpm, alpha = 0: contact forces of ball 1 over one cage turn "
        "(seed 003 Fig. 16)\n# angle_deg  Q_i_N  Q_o_N  Q_o-Q_i_N\n");
    int outer_above = 1;
    for (size_t i = 0; i < r.n; i += r.n / 24) {
        double ang = fmod(r.tt[i] * wc, 2 * PI) * 180 / PI;
        printf("%7.1f  %8.1f  %8.1f  %7.1f\n", ang, r.qi1[i], r.qo1[i], r.qo1[i] - r.qi1[i]);
    }
    for (size_t i = 0; i < r.n; i++)
        if (r.qo1[i] <= r.qi1[i]) outer_above = 0;
    printf("# outer above inner at every sample: %s\n", outer_above ? "yes" : "NO");
    done(&r);
    printf("# defect position vs impact force, 2.0 mm x 0.2 mm outer defect (seed 003 Fig. 17)\n"
           "# theta_d_deg  impact_force_N  Q_o_before_entry_N\n");
    for (int k = 0; k < 12; k++) {
        double thd = (15.0 + 30.0 * k) * PI / 180.0;
        run q;
        load(&q, dir, "seed003_radial.ini");
        char v[32];
        snprintf(v, sizeof v, "%g deg", thd * 180 / PI);
        set(&q, "defect.angle", v);
        double Tq = thd / wc + 1.0e-3;
        go(&q, Tq, 1e6, 0.0);
        double ro = 0.5 * q.b.dm + 0.5 * q.b.d;                    /* alpha = 0 */
        double qh = q.qo1[(size_t)((thd - 2e-3 / ro) / wc * 1e6)]; /* one width before entry */
        printf("%7.1f  %10.1f  %10.1f\n", thd * 180 / PI, impact_force(&q, thd, 2e-3), qh);
        done(&q);
    }
}

static void lines(run *r, const char *label, double f_fault, double f_shaft)
{
    size_t nb;
    double df, a0, a1;
    double *s = amp_spectrum(r, &nb, &df);
    double fpk = peak(s, nb, df, 1000.0, 0.45 * r->fs, &a0);
    free(s);
    double *e = env_spectrum(r, 0.5 * fpk, fmin(2.0 * fpk, 0.45 * r->fs), &nb, &df);
    double fe = peak(e, nb, df, 20.0, 3.2 * f_fault, &a1);
    /* the fault line and its shaft sidebands */
    double af, al, ah;
    double ff = peak(e, nb, df, f_fault - 3 * df, f_fault + 3 * df, &af);
    peak(e, nb, df, ff - f_shaft - 3 * df, ff - f_shaft + 3 * df, &al);
    peak(e, nb, df, ff + f_shaft - 3 * df, ff + f_shaft + 3 * df, &ah);
    double fc = r->wsum / r->wn / (2 * PI);
    printf("%s: spectrum peak %.0f Hz; band %.0f-%.0f Hz; envelope strongest %.1f Hz (df %.2f); "
           "fault line %.1f Hz amp %.3g, sidebands -fs %.3g +fs %.3g; mean cage %.4f Hz (kinematic "
           "%.4f)\n",
           label, fpk, 0.5 * fpk, fmin(2.0 * fpk, 0.45 * r->fs), fe, df, ff, af, al, ah, fc,
           r->m.freqs.ftf);
    free(e);
}

static void study_spectra(const char *dir)
{
    const char *files[2] = {"seed003_outer.ini", "seed003_inner.ini"};
    for (int k = 0; k < 2; k++) {
        run r;
        load(&r, dir, files[k]);
        double cpu = go(&r, r.c.solver.duration, r.c.solver.sample_rate, r.c.solver.transient);
        double fs_ = r.m.freqs.shaft, fc = r.wsum / r.wn / (2 * PI);
        double z = r.b.z;
        double kin = k == 0 ? r.m.freqs.bpfo : r.m.freqs.bpfi;
        double dyn = k == 0 ? z * fc : z * (fs_ - fc);
        printf("# %s (cpu %.1f s): kinematic %s %.2f Hz, dynamic (mean cage speed) %.2f Hz, "
               "difference %+.3f %%\n",
               files[k], cpu, k == 0 ? "BPFO" : "BPFI", kin, dyn, 100.0 * (dyn - kin) / kin);
        lines(&r, files[k], dyn, fs_);
        done(&r);
    }
}

/* f_el, f_eh (seed 003 Tables 2, 3) from spall_ballbearing_resonances: the peaks of the
 * pedestal-acceleration response of the linearised healthy bearing at its operating point
 * (as a spectrum of the simulated acceleration shows them), with the modal (damped natural)
 * frequencies beside them. */
static void study_fel(const char *dir)
{
    printf("# f_el, f_eh: peaks of the pedestal-acceleration FRF of the linearised model "
           "(seed 003 Tables 2, 3)\n"
           "# F_a_N  k_p_N/m  f_el_Hz  seed_f_el  f_el_modal_Hz  zeta_el  f_eh_Hz  seed_f_eh  "
           "f_eh_modal_Hz\n");
    const double fa[5] = {3000, 4000, 5000, 5000, 5000}, kp[5] = {15e6, 15e6, 15e6, 5e6, 5e7};
    const double sel[5] = {594.5, 593.7, 593.1, 380.4, 1038},
                 seh[5] = {5328, 5488, 5636, 5619, 5698};
    for (int k = 0; k < 5; k++) {
        run r;
        load(&r, dir, "seed003_fel.ini");
        r.c.defect_count = 0;
        char v[32];
        snprintf(v, sizeof v, "%g N", fa[k]);
        set(&r, "operating.axial_load", v);
        snprintf(v, sizeof v, "%g N/m", kp[k]);
        set(&r, "ballbearing.pedestal_stiffness_x", v);
        set(&r, "ballbearing.pedestal_stiffness_y", v);
        spall_status st;
        if ((st = spall_setup_bearing(&r.c, &r.b))) die("bearing", st);
        if ((st = spall_setup_model(&r.c, &r.b, &r.m))) die("model", st);
        /* the parameters the case built (the model keeps a copy first in its state) */
        spall_model_destroy(&r.m);
        spall_ballbearing_params p;
        spall_ballbearing_params_default(&p);
        p.bearing = r.b;
        p.omega_s = spall_case_shaft_speed(&r.c);
        p.fr = r.c.operating.radial_load;
        p.fa = r.c.operating.axial_load;
        p.inner_mass = r.c.ballbearing.inner_mass;
        p.ped_mass = r.c.ballbearing.pedestal_mass;
        p.ped_kx = r.c.ballbearing.pedestal_stiffness_x;
        p.ped_ky = r.c.ballbearing.pedestal_stiffness_y;
        p.ped_cx = r.c.ballbearing.pedestal_damping_x;
        p.ped_cy = r.c.ballbearing.pedestal_damping_y;
        p.contact_damping = r.c.ballbearing.contact_damping;
        p.cage = r.c.ballbearing.cage;
        spall_bb_resonances res;
        if ((st = spall_ballbearing_resonances(&p, &res))) die("resonances", st);
        printf("%6.0f  %8.3g  %8.1f  %8.1f  %8.1f  %6.3f  %8.0f  %8.0f  %8.0f\n", fa[k], kp[k],
               res.f_el, sel[k], res.f_el_modal, res.zeta_el, res.f_eh, seh[k], res.f_eh_modal);
    }
}

/* Orbital speed of ball 1 through the load zone under combined loads (seed 003 Fig. 22):
 * the H7018C case without its defect, one cage revolution after one shaft revolution. */
static void study_orbit(const char *dir)
{
    run r;
    load(&r, dir, "seed003_h7018c.ini");
    r.c.defect_count = 0;
    double wc = 0.5 * r.c.operating.speed * (1.0 - 11.1125 / 116.96 * cos(15.0 * PI / 180));
    double T0 = 0.01, T = T0 + 2.0 * PI / wc;
    go(&r, T, 20e3, T0);
    printf("# ball 1 orbital speed, 6000 rpm, F_r = 11 kN, F_a = 2 kN, cage (seed 003 Fig. 22); "
           "pure-rolling FTF %.3f rad/s\n# angle_deg  w_orb_rad/s  w/FTF-1_%%  Q_i_N\n",
           2 * PI * r.m.freqs.ftf);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < r.n; i++) {
        lo = fmin(lo, r.wo1[i]);
        hi = fmax(hi, r.wo1[i]);
    }
    for (size_t i = 0; i < r.n; i += r.n / 24) {
        double ang = fmod(r.tt[i] * wc, 2 * PI) * 180 / PI;
        printf("%7.1f  %9.3f  %+7.3f  %8.1f\n", ang, r.wo1[i],
               100 * (r.wo1[i] / (2 * PI * r.m.freqs.ftf) - 1), r.qi1[i]);
    }
    printf("# range %.3f .. %.3f rad/s (%+.2f %% .. %+.2f %% of FTF)\n", lo, hi,
           100 * (lo / (2 * PI * r.m.freqs.ftf) - 1), 100 * (hi / (2 * PI * r.m.freqs.ftf) - 1));
    done(&r);
}

static void study_h7018c(const char *dir, const char *contact_damping)
{
    run r;
    load(&r, dir, "seed003_h7018c.ini");
    if (contact_damping) {
        set(&r, "ballbearing.contact_damping", contact_damping);
        printf("# contact damping %s\n", contact_damping);
    }
    double cpu = go(&r, r.c.solver.duration, r.c.solver.sample_rate, r.c.solver.transient);
    double fc = r.wsum / r.wn / (2 * PI), fs_ = r.m.freqs.shaft;
    double dyn = r.b.z * (fs_ - fc);
    printf("# H7018C, 6000 rpm, 11 kN / 2 kN, 1.0 mm inner spall (cpu %.1f s): kinematic BPFI "
           "%.2f Hz, dynamic %.2f Hz (%+.3f %%)\n",
           cpu, r.m.freqs.bpfi, dyn, 100.0 * (dyn - r.m.freqs.bpfi) / r.m.freqs.bpfi);
    lines(&r, "h7018c", dyn, fs_);
    done(&r);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s width|radial|spectra|fel|h7018c|orbit <examples dir>\n",
                argv[0]);
        return 2;
    }
    const char *dir = argv[2];
    if (!strcmp(argv[1], "width"))
        study_width(dir, argc > 3 ? argv[3] : NULL);
    else if (!strcmp(argv[1], "radial"))
        study_radial(dir);
    else if (!strcmp(argv[1], "spectra"))
        study_spectra(dir);
    else if (!strcmp(argv[1], "fel"))
        study_fel(dir);
    else if (!strcmp(argv[1], "h7018c"))
        study_h7018c(dir, argc > 3 ? argv[3] : NULL);
    else if (!strcmp(argv[1], "orbit"))
        study_orbit(dir);
    else {
        fprintf(stderr, "unknown study %s\n", argv[1]);
        return 2;
    }
    return 0;
}

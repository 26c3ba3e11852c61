/* Tests of the sweep module (include/spall/sweep.h): axis parsing against the case's
 * units and ranges, one point against a direct simulation, seed 000 physics (period-1 at
 * 8000 rpm, the varying-compliance line f_vc = Z f_c), and the identities the issue asks
 * for: thread count 1 vs 2, shards + merge vs one run, resume after losing records, and
 * continuation across threads. Small sweeps with few periods keep it fast. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "spall/case.h"
#include "spall/setup.h"
#include "spall/sim.h"
#include "spall/sweep.h"
#include "sweep/sweep_impl.h"

#define RPM (2.0 * M_PI / 60.0)

/* seed 000 Table 1, healthy, with a short protocol for the identity tests */
static const char *healthy_case =
    "[bearing]\nname = 6002\nclearance = 20 um\ncontact_stiffness = 7.055e9 N/m^1.5\n"
    "[rotor]\nmodel = rotor2dof\nmass = 0.6 kg\ndamping = 200 N*s/m\n"
    "[operating]\nspeed = 8000 rpm\nradial_load = 6 N\n"
    "[solver]\nintegrator = rk4\nsteps_per_period = 1000\nperiods = 500\ntransient_periods = 450\n"
    "[output]\ntimeseries = false\n";

static char tmp_root[256];

static void tmp_dir(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", tmp_root, name);
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    if (b) b[n] = '\0';
    fclose(f);
    if (len) *len = (size_t)n;
    return b;
}

/* 1 when DIR1/name and DIR2/name exist and are byte-identical. */
static int same_file(const char *d1, const char *d2, const char *name)
{
    char p1[512], p2[512];
    snprintf(p1, sizeof p1, "%s/%s", d1, name);
    snprintf(p2, sizeof p2, "%s/%s", d2, name);
    size_t n1 = 0, n2 = 0;
    char *a = slurp(p1, &n1), *b = slurp(p2, &n2);
    int ok = a && b && n1 == n2 && memcmp(a, b, n1) == 0 && n1 > 0;
    free(a);
    free(b);
    return ok;
}

static void rm_rf(const char *path)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", path);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", path);
}

static void test_axes(const spall_case *c)
{
    spall_sweep_axis ax;
    /* units on every part */
    spall_status st = spall_sweep_axis_parse(c, "operating.speed=7000rpm:7100rpm:50rpm", &ax);
    CHECK_INT("range status", SPALL_OK, st);
    CHECK_INT("7000:7100:50 rpm has 3 values", 3, (long)ax.n);
    if (ax.n == 3) {
        CHECK_CLOSE("first value 7000 rpm in rad/s", 7000 * RPM, ax.value[0], 1e-15);
        CHECK_CLOSE("last value 7100 rpm in rad/s", 7100 * RPM, ax.value[2], 1e-15);
    }
    CHECK_CLOSE("display factor rpm -> rad/s (2 pi/60)", RPM, ax.display_factor, 1e-15);
    double v1 = ax.n == 3 ? ax.value[1] : 0;
    spall_sweep_axis_free(&ax);
    /* a unit on the last part only applies to all three */
    st = spall_sweep_axis_parse(c, "operating.speed=7000:7100:50 rpm", &ax);
    CHECK_INT("unit on STEP only: status", SPALL_OK, st);
    CHECK_TRUE("unit on STEP only gives the same values", ax.n == 3 && ax.value[1] == v1, NULL);
    spall_sweep_axis_free(&ax);
    /* 9000 points: 7000:16000:1 rpm */
    st = spall_sweep_axis_parse(c, "operating.speed=7000:16000:50rpm", &ax);
    CHECK_INT("7000:16000:50 rpm has (16000-7000)/50 + 1 = 181 values", 181, (long)ax.n);
    if (ax.n == 181) CHECK_CLOSE("last value exactly 16000 rpm", 16000 * RPM, ax.value[180], 0);
    spall_sweep_axis_free(&ax);
    /* explicit list with units, and an integer key */
    st = spall_sweep_axis_parse(c, "bearing.clearance=10um,0.02 mm", &ax);
    CHECK_INT("list status", SPALL_OK, st);
    CHECK_TRUE("list values 1e-5 m and 2e-5 m",
               ax.n == 2 && fabs(ax.value[0] - 1e-5) < 1e-20 && fabs(ax.value[1] - 2e-5) < 1e-20,
               NULL);
    spall_sweep_axis_free(&ax);
    /* a unit on the last list entry applies to the bare ones, as for ranges */
    st = spall_sweep_axis_parse(c, "operating.speed=7000,8000 rpm", &ax);
    CHECK_TRUE("list 7000,8000 rpm: both in rpm",
               st == SPALL_OK && ax.n == 2 && ax.value[0] == 7000 * RPM, NULL);
    spall_sweep_axis_free(&ax);
    st = spall_sweep_axis_parse(c, "solver.periods=100:400:100", &ax);
    CHECK_TRUE("integer range 100:400:100 = 100, 200, 300, 400",
               st == SPALL_OK && ax.n == 4 && ax.value[3] == 400, NULL);
    spall_sweep_axis_free(&ax);
    /* bad input: each an input error (exit 2) with a message naming the flag */
    static const struct {
        const char *arg;
        spall_status want;
    } bad[] = {
        {"operating.sped=1:2:1rpm", SPALL_ENOTFOUND},
        {"operating.speed=8000:7000:50rpm", SPALL_ERANGE},
        {"operating.speed=7000:8000:0rpm", SPALL_ERANGE},
        {"operating.speed=7000:8000:50 kg", SPALL_EUNITS},
        {"operating.speed=7000:8000", SPALL_EPARSE},
        {"operating.speed=", SPALL_EPARSE},
        {"operating.speed", SPALL_EPARSE},
        {"operating.speed=1e7:2e7:1e6rpm", SPALL_ERANGE},
        {"bearing.clearance=10um,,20um", SPALL_EPARSE},
        {"rotor.model=rotor2dof:x:y", SPALL_EINVAL},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        spall_clear_error();
        st = spall_sweep_axis_parse(c, bad[i].arg, &ax);
        char what[160];
        snprintf(what, sizeof what, "--param %s is rejected with %s", bad[i].arg,
                 spall_status_name(bad[i].want));
        CHECK_INT(what, bad[i].want, st);
        CHECK_TRUE("  ... as an input error with a message naming --param",
                   spall_status_is_input_error(st) && strstr(spall_last_error(), "--param") != NULL,
                   spall_last_error());
        spall_sweep_axis_free(&ax);
    }
}

/* One point against a direct simulation of the same case, and seed 000 physics. */
/* The spectrum a point keeps (sweep.h, SPALL_SWEEP_SPECTRUM_*): for 50 kept periods of the
 * section period T_vc, bins 0 .. 32 f_vc at df = f_vc / 50, i.e. 32 x 50 + 1 bins; its
 * largest bin above bin 2 is the bin of the strongest line, with that line's amplitude;
 * it survives the record (encode, read) bit for bit; a record in the older layout
 * (SPALLSW1, no spectrum) still reads, with no spectrum. */
static void test_kept_spectrum(const spall_sweep_point *p, double fvc)
{
    CHECK_INT("kept spectrum: 32 orders x 50 steady periods + 1 bins", 32 * 50 + 1,
              (long)p->n_spec);
    CHECK_CLOSE("kept spectrum: bin spacing f_vc / 50 (the kept record spans 50 T_vc)",
                fvc / 50, p->spec_df, 1e-4);
    if (!p->spec || p->n_spec < 4) return;
    size_t best = 3;
    for (size_t k = 3; k < p->n_spec; k++)
        if (p->spec[k] > p->spec[best]) best = k;
    CHECK_CLOSE_ABS("kept spectrum: largest bin above bin 2 within half a bin of the line f1",
                    p->freq[0], (double)best * p->spec_df, 0.5 * p->spec_df);
    CHECK_TRUE("kept spectrum: that bin holds the line's amplitude a1 (as float32)",
               p->spec[best] == (float)p->amp[0], NULL);
    unsigned char *buf = NULL;
    size_t len = 0;
    spall_status st = spall_sweep_record_encode(p, &buf, &len);
    CHECK_INT("record with the spectrum encodes", SPALL_OK, st);
    if (st) return;
    char path[512];
    tmp_dir(path, sizeof path, "record.bin");
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(buf, 1, len, f);
        fclose(f);
    }
    spall_sweep_point q;
    st = spall_sweep_record_read(path, p->index, &q);
    CHECK_INT("record with the spectrum reads back", SPALL_OK, st);
    if (!st) {
        CHECK_TRUE("  ... with the same bins, bit for bit",
                   q.n_spec == p->n_spec && q.spec_df == p->spec_df && q.spec &&
                       memcmp(q.spec, p->spec, p->n_spec * sizeof *p->spec) == 0,
                   NULL);
        spall_sweep_point_free(&q);
    }
    /* the older layout: magic SPALLSW1 and no spectrum block (n, df, bins) before the
     * final state and the checksum */
    size_t blk = 16 + 4 * p->n_spec, tail = 8 * p->n_state;
    unsigned char *v1 = malloc(len);
    if (v1 && len > blk + tail + 8) {
        size_t head = len - 8 - tail - blk;
        memcpy(v1, buf, head);
        memcpy(v1 + head, buf + head + blk, tail);
        v1[7] = '1';
        uint64_t h = spall_sweep_fnv(SPALL_FNV_INIT, v1, head + tail);
        memcpy(v1 + head + tail, &h, 8);
        f = fopen(path, "wb");
        if (f) {
            fwrite(v1, 1, head + tail + 8, f);
            fclose(f);
        }
        st = spall_sweep_record_read(path, p->index, &q);
        CHECK_INT("a SPALLSW1 record (no spectrum) still reads", SPALL_OK, st);
        if (!st) {
            CHECK_TRUE("  ... with no spectrum and the same lines and final state",
                       q.n_spec == 0 && !q.spec && q.freq[0] == p->freq[0] &&
                           q.y_final && q.y_final[0] == p->y_final[0],
                       NULL);
            spall_sweep_point_free(&q);
        }
        buf[len - 9] ^= 1; /* a damaged SPALLSW2 record fails its checksum */
        f = fopen(path, "wb");
        if (f) {
            fwrite(buf, 1, len, f);
            fclose(f);
        }
        CHECK_INT("a damaged record with a spectrum is refused", SPALL_EFORMAT,
                  spall_sweep_record_read(path, p->index, &q));
    }
    free(v1);
    free(buf);
    remove(path);
}

static void test_point(const spall_case *c)
{
    spall_sweep_axis ax;
    spall_sweep_axis_parse(c, "operating.speed=8000rpm,12000rpm", &ax);
    spall_sweep_opts o = spall_sweep_opts_default();
    o.n_axes = 1;
    o.axes = &ax;
    spall_sweep_point p;
    spall_status st = spall_sweep_point_run(c, &o, 0, NULL, &p);
    CHECK_INT("point 0 (8000 rpm) runs", SPALL_OK, st);
    /* independent path: the case with speed set by hand, set up and simulated directly */
    spall_case *d = malloc(sizeof *d);
    memcpy(d, c, sizeof *d);
    spall_case_set(d, "operating.speed", "8000 rpm", "test");
    spall_bearing b;
    spall_model m;
    spall_sim_opts so;
    spall_sim_result r;
    memset(&m, 0, sizeof m);
    st = spall_setup_bearing(d, &b);
    if (!st) st = spall_setup_model(d, &b, &m);
    if (!st) st = spall_setup_sim(d, &m, &so);
    if (!st) st = spall_sim_run(&m, &so, NULL, &r);
    CHECK_INT("direct simulation runs", SPALL_OK, st);
    if (!st) {
        CHECK_CLOSE("RMS of x: sweep point = direct simulation (bit for bit)", r.stats[0].rms,
                    p.rms[0], 0);
        CHECK_CLOSE("p2p of vy: sweep point = direct simulation", r.stats[3].p2p, p.p2p[3], 0);
        /* the section is sampled at k T_vc for k = N_q .. N_t inclusive (sim.h) */
        CHECK_INT("Poincare points: k = 450..500 of N_t = 500, N_q = 450 (seed 000)", 51,
                  (long)p.n_poincare);
        CHECK_CLOSE("Poincare x: sweep point = direct section state", r.points[0][0], p.poincare[0],
                    0);
        CHECK_CLOSE("final state x = direct", r.y_final[0], p.y_final[0], 0);
        /* outputs at the Poincare instants t_k = k T_vc: the balls sit at 2 pi j / Z there
         * (element 1 at phase 0), so the contact force is, independently (seed 000 eq. 5),
         * Fx = sum_j K max(x cos phi_j + y sin phi_j - u, 0)^1.5 cos phi_j */
        double x = p.poincare[0], y = p.poincare[1], fx = 0, fy = 0;
        for (int j = 0; j < 9; j++) {
            double ph = 2 * M_PI * j / 9, dl = x * cos(ph) + y * sin(ph) - 20e-6;
            if (dl > 0) {
                fx += 7.055e9 * pow(dl, 1.5) * cos(ph);
                fy += 7.055e9 * pow(dl, 1.5) * sin(ph);
            }
        }
        CHECK_CLOSE("Fx at the first Poincare point = Hertz sum at phi_j = 2 pi j/9", fx,
                    p.poincare[6], 1e-9);
        CHECK_CLOSE_ABS("Fy at the first Poincare point = Hertz sum", fy, p.poincare[7],
                        1e-9 * fabs(fx));
        /* seed 000 section 5: period-one motion at 8000 rpm */
        CHECK_INT("seed 000 Fig. 7(a): motion at 8000 rpm is periodic", 1, p.motion);
        CHECK_INT("seed 000 Fig. 7(a): period-1 at 8000 rpm", 1, (long)p.period);
        /* the strongest line of x is the varying-compliance frequency f_vc = Z f_c */
        double fvc = m.freqs.bpfo;
        CHECK_CLOSE("strongest line of x at f_vc = Z f_c (kinematics)", fvc, p.freq[0], 1e-3);
        CHECK_CLOSE("f_vc at 8000 rpm = 9 x 0.5 (1 - 4.7625/23.5) x 133.33 Hz",
                    9 * 0.5 * (1 - 4.7625 / 23.5) * 8000 / 60, fvc, 1e-12);
        test_kept_spectrum(&p, fvc);
        spall_sim_result_free(&r);
    }
    spall_model_destroy(&m);
    free(d);
    spall_sweep_point_free(&p);
    spall_sweep_axis_free(&ax);
}

static size_t count_records(const char *dir)
{
    char p[512];
    snprintf(p, sizeof p, "%s/points", dir);
    DIR *d = opendir(p);
    size_t n = 0;
    if (!d) return 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (e->d_name[0] == 'p') n++;
    closedir(d);
    return n;
}

static void test_identities(spall_case *c)
{
    /* short protocol: 60 periods, 40 discarded -> 20 Poincare points per point */
    spall_case_set(c, "solver.periods", "60", "test");
    spall_case_set(c, "solver.transient_periods", "40", "test");
    spall_sweep_axis ax;
    spall_status st = spall_sweep_axis_parse(c, "operating.speed=8000:11000:1000rpm", &ax);
    spall_sweep_opts o = spall_sweep_opts_default();
    o.n_axes = 1;
    o.axes = &ax;
    char d1[300], d2[300], s0[300], s1[300], dm[300];
    tmp_dir(d1, sizeof d1, "t1");
    tmp_dir(d2, sizeof d2, "t2");
    tmp_dir(s0, sizeof s0, "shard0");
    tmp_dir(s1, sizeof s1, "shard1");
    tmp_dir(dm, sizeof dm, "merged");
    size_t nc = 0;
    o.threads = 1;
    st = spall_sweep_run(c, &o, d1, 0, 0, &nc);
    CHECK_INT("sweep on 1 thread", SPALL_OK, st);
    CHECK_INT("  computed 4 points", 4, (long)nc);
    o.threads = 2;
    st = spall_sweep_run(c, &o, d2, 0, 0, &nc);
    CHECK_INT("sweep on 2 threads", SPALL_OK, st);
    CHECK_TRUE("sweep.csv identical for 1 and 2 threads", same_file(d1, d2, "sweep.csv"), NULL);
    CHECK_TRUE("bifurcation.csv identical for 1 and 2 threads",
               same_file(d1, d2, "bifurcation.csv"), NULL);
    /* the same folder again without --resume or --force is refused */
    spall_clear_error();
    st = spall_sweep_run(c, &o, d2, 0, 0, &nc);
    CHECK_INT("a non-empty folder is refused without --resume/--force", SPALL_EEXIST, st);
    /* shards 0/2 and 1/2, merged */
    o.shard_count = 2;
    o.shard_index = 0;
    st = spall_sweep_run(c, &o, s0, 0, 0, &nc);
    CHECK_INT("shard 0/2 computes 2 of 4 points", 2, (long)nc);
    o.shard_index = 1;
    st = spall_sweep_run(c, &o, s1, 0, 0, &nc);
    CHECK_INT("shard 1/2 computes 2 of 4 points", 2, (long)nc);
    o.shard_count = 1;
    o.shard_index = 0;
    const char *dirs[2] = {s0, s1};
    spall_sweep_summary sm;
    st = spall_sweep_merge(dirs, 2, dm, 0, &sm);
    CHECK_INT("merge of the two shards", SPALL_OK, st);
    if (!st) {
        CHECK_INT("merged: not partial", 0, sm.partial);
        spall_sweep_summary_free(&sm);
    }
    CHECK_TRUE("sweep.csv of merged shards = one run", same_file(d1, dm, "sweep.csv"), NULL);
    CHECK_TRUE("bifurcation.csv of merged shards = one run", same_file(d1, dm, "bifurcation.csv"),
               NULL);
    /* resume: lose two records (as a kill would leave them missing), resume on 2 threads */
    char rec[400];
    snprintf(rec, sizeof rec, "%s/points/p00000001.bin", d2);
    unlink(rec);
    snprintf(rec, sizeof rec, "%s/points/p00000003.bin", d2);
    FILE *f = fopen(rec, "r+b"); /* a damaged record (checksum) is recomputed too */
    if (f) {
        fseek(f, 40, SEEK_SET);
        fputc(0x5a, f);
        fclose(f);
    }
    st = spall_sweep_run(c, &o, d2, 1, 0, &nc);
    CHECK_INT("resume", SPALL_OK, st);
    CHECK_INT("resume computes only the 2 missing/damaged points", 2, (long)nc);
    CHECK_TRUE("sweep.csv after resume = uninterrupted run", same_file(d1, d2, "sweep.csv"), NULL);
    CHECK_TRUE("bifurcation.csv after resume = uninterrupted run",
               same_file(d1, d2, "bifurcation.csv"), NULL);
    st = spall_sweep_run(c, &o, d2, 1, 0, &nc);
    CHECK_INT("resume of a complete sweep computes nothing", 0, (long)nc);
    /* resuming with another case is refused (manifest hash) */
    spall_case *c2 = malloc(sizeof *c2);
    memcpy(c2, c, sizeof *c2);
    spall_case_set(c2, "rotor.damping", "210 N*s/m", "test");
    spall_clear_error();
    st = spall_sweep_run(c2, &o, d2, 1, 0, &nc);
    CHECK_INT("resume of a different sweep is refused", SPALL_EINVAL, st);
    CHECK_CONTAINS("  ... naming the hash", spall_last_error(), "different sweep");
    free(c2);
    spall_sweep_axis_free(&ax);

    /* continuation on a 2-D grid (2 branches): threads 1 vs 2, and resume mid-branch */
    spall_sweep_axis ax2[2];
    spall_sweep_axis_parse(c, "rotor.damping=200,250 N*s/m", &ax2[0]);
    spall_sweep_axis_parse(c, "operating.speed=8000:10000:1000rpm", &ax2[1]);
    o.n_axes = 2;
    o.axes = ax2;
    o.continuation = 1;
    char c1[300], c2d[300];
    tmp_dir(c1, sizeof c1, "cont1");
    tmp_dir(c2d, sizeof c2d, "cont2");
    o.threads = 1;
    st = spall_sweep_run(c, &o, c1, 0, 0, &nc);
    CHECK_INT("continuation: 2 branches x (3 up + 3 down) = 12 points", 12, (long)nc);
    CHECK_INT("  12 records", 12, (long)count_records(c1));
    o.threads = 2;
    st = spall_sweep_run(c, &o, c2d, 0, 0, &nc);
    CHECK_TRUE("continuation sweep.csv identical for 1 and 2 threads",
               same_file(c1, c2d, "sweep.csv"), NULL);
    snprintf(rec, sizeof rec, "%s/points/p00000004.bin", c2d);
    unlink(rec);
    snprintf(rec, sizeof rec, "%s/points/p00000005.bin", c2d);
    unlink(rec);
    st = spall_sweep_run(c, &o, c2d, 1, 0, &nc);
    CHECK_INT("continuation resume recomputes the branch from its first missing point", 2,
              (long)nc);
    CHECK_TRUE("continuation: resumed = uninterrupted (bifurcation.csv)",
               same_file(c1, c2d, "bifurcation.csv"), NULL);
    /* the first down point starts from the top up point's state, not from rest: it
     * differs from an up point only through the initial state */
    spall_sweep_axis_free(&ax2[0]);
    spall_sweep_axis_free(&ax2[1]);
}

int main(void)
{
    snprintf(tmp_root, sizeof tmp_root, "%s/test_sweep_tmp", SPALL_BINARY_DIR);
    rm_rf(tmp_root);
    mkdir(tmp_root, 0755);
    spall_case *c = malloc(sizeof *c);
    spall_status st = spall_case_parse_string(c, healthy_case, "<healthy>");
    CHECK_INT("healthy seed 000 case parses", SPALL_OK, st);
    test_axes(c);
    test_point(c);
    test_identities(c);
    free(c);
    rm_rf(tmp_root);
    return check_summary();
}

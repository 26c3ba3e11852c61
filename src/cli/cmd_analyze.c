/* spall analyze: envelope analysis and fault diagnosis of a measured or simulated record
 * (CSV, WAV, MATLAB .mat or a spall result folder). */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"
#include "cli/figures.h"
#include "spall/io.h"
#include "spall/kinematics.h"
#include "spall/record.h"
#include "spall/signal.h"

/* chosen: largest |sample| analysed; squares and sums of 1e7 squares stay far from
 * DBL_MAX (1.8e308), and no physical signal in any unit comes near it */
#define ANALYZE_MAX_ABS 1e100

/* SIGINT/SIGTERM during an analysis: the flag is checked between the stages; a stopped
 * analysis removes what it wrote and exits 1 (README: exit codes). */
static volatile sig_atomic_t stop_flag = 0;

static void on_signal(int sig)
{
    (void)sig;
    stop_flag = 1;
}

void cli_analyze_stop_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int cli_analyze_stop_requested(void)
{
    return stop_flag != 0;
}

void cli_analyze_stop_request(void)
{
    stop_flag = 1;
}

/* matio (and HDF5 under it, for MAT 7.3) are not thread-safe: the records of a batch are
 * read one at a time */
static pthread_mutex_t read_lock = PTHREAD_MUTEX_INITIALIZER;

static spall_status check_stop(void)
{
    return stop_flag ? SPALL_ERROR(SPALL_EINTERRUPTED,
                                   "interrupted by a signal: the partial analysis was removed")
                     : SPALL_OK;
}

/* For a spall result folder: bearing name and shaft frequency from its summary.json. */
static void result_folder_defaults(const char *dir, char *bearing, size_t n, double *shaft_hz)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    FILE *f = fopen(path, "rb");
    if (!f) return;
    char *buf = malloc(1 << 22);
    size_t len = buf ? fread(buf, 1, (1 << 22) - 1, f) : 0;
    fclose(f);
    if (!buf) return;
    buf[len] = '\0';
    cJSON *root = cJSON_Parse(buf);
    free(buf);
    if (!root) return;
    const cJSON *b = cJSON_GetObjectItemCaseSensitive(root, "bearing");
    if (cJSON_IsString(b) && b->valuestring) snprintf(bearing, n, "%s", b->valuestring);
    const cJSON *fr = cJSON_GetObjectItemCaseSensitive(root, "frequencies");
    const cJSON *sh = fr ? cJSON_GetObjectItemCaseSensitive(fr, "shaft_hz") : NULL;
    if (cJSON_IsNumber(sh)) *shaft_hz = sh->valuedouble;
    cJSON_Delete(root);
}

/* Agreement of --fs and --rpm with the file's own values (chosen): a rate read from a WAV
 * header or derived from a time column is exact to round-off, a stored speed is a
 * nameplate or tachometer reading. */
#define FS_AGREE 1e-3
#define RPM_AGREE 0.01
/* The shaft speed search (chosen): +-3 % around the nominal speed (test rigs run 1-2 % off),
 * the shaft line and its first 4 harmonics; a note when the estimate is > 0.5 % off. */
#define SPEED_SEARCH 0.03
#define SPEED_HARMONICS 5
#define SPEED_NOTE 0.005


/* --speed-profile FILE: rows "time, rpm" (s, rev/min), comma- or blank-separated; blank
 * lines and '#' comments skipped, a first line that is not two numbers is a header. Times
 * strictly increase, speeds lie in (0, 1e6] rpm, at least 2 rows. *t and *rpm are new
 * arrays (free both). */
static spall_status read_speed_profile(const char *path, double **t, double **rpm, size_t *n)
{
    *t = *rpm = NULL;
    *n = 0;
    FILE *f = fopen(path, "rb");
    if (!f) return SPALL_ERROR(SPALL_EIO, "--speed-profile %s: cannot open: %s", path, strerror(errno));
    size_t cap = 0, m = 0, line = 0;
    int seen_data = 0;
    char buf[512];
    spall_status st = SPALL_OK;
    double *tt = NULL, *rr = NULL;
    while (fgets(buf, sizeof buf, f)) {
        line++;
        char *p = buf;
        char *hash = strchr(p, '#');
        if (hash) *hash = '\0';
        p[strcspn(p, "\r\n")] = '\0';
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '\0' || *p == '\n' || *p == '\r') continue;
        char *e1, *e2;
        double a = strtod(p, &e1);
        char *q = e1;
        while (*q == ' ' || *q == '\t' || *q == ',' || *q == ';') q++;
        double b = e1 != p ? strtod(q, &e2) : 0.0;
        int ok = e1 != p && e2 != q;
        if (ok) {
            while (*e2 == ' ' || *e2 == '\t' || *e2 == '\r' || *e2 == '\n') e2++;
            ok = *e2 == '\0';
        }
        if (!ok) {
            if (!seen_data && m == 0) {
                seen_data = 1; /* the header */
                continue;
            }
            st = SPALL_ERROR(SPALL_EPARSE, "--speed-profile %s:%zu: expected two numbers 'time_s, rpm', got '%.60s'",
                             path, line, p);
            break;
        }
        seen_data = 1;
        if (!isfinite(a) || !isfinite(b) || !(b > 0.0) || b > 1e6) {
            st = SPALL_ERROR(SPALL_ERANGE, "--speed-profile %s:%zu: speed %g rpm at t = %g s: valid (0, 1e6] rpm "
                             "(a finite time)", path, line, b, a);
            break;
        }
        if (m > 0 && !(a > tt[m - 1])) {
            st = SPALL_ERROR(SPALL_ERANGE, "--speed-profile %s:%zu: time %g s does not follow %g s: times must "
                             "increase", path, line, a, tt[m - 1]);
            break;
        }
        if (m == cap) {
            cap = cap ? 2 * cap : 256;
            double *t2 = realloc(tt, cap * sizeof *t2), *r2 = t2 ? realloc(rr, cap * sizeof *r2) : NULL;
            if (t2) tt = t2;
            if (!t2 || !r2) {
                st = SPALL_ERROR(SPALL_ENOMEM, "--speed-profile %s: out of memory", path);
                break;
            }
            rr = r2;
        }
        tt[m] = a;
        rr[m] = b;
        m++;
    }
    fclose(f);
    if (!st && m < 2)
        st = SPALL_ERROR(SPALL_EPARSE, "--speed-profile %s: %zu rows of 'time_s, rpm'; at least 2 needed", path, m);
    if (st) {
        free(tt);
        free(rr);
        return st;
    }
    *t = tt;
    *rpm = rr;
    *n = m;
    return SPALL_OK;
}

/* The shaft angle at the record's sample times inside a speed profile: the speed linear
 * between the profile's rows, the angle its exact integral (rev, 0 at the profile's start).
 * kt, kr hold n entries; *nk receives those filled. */
static void profile_angles(const double *pt, const double *prpm, size_t np, double t0, double fs, size_t n,
                           double *kt, double *kr, size_t *nk)
{
    size_t m = 0, seg = 0;
    double rev_at = 0.0; /* angle at pt[seg] */
    for (size_t i = 0; i < n; i++) {
        double t = t0 + (double)i / fs;
        if (t < pt[0] || t > pt[np - 1]) continue;
        while (seg + 2 < np && t > pt[seg + 1]) {
            rev_at += 0.5 * (prpm[seg] + prpm[seg + 1]) / 60.0 * (pt[seg + 1] - pt[seg]);
            seg++;
        }
        double h = pt[seg + 1] - pt[seg], u = t - pt[seg];
        double r0 = prpm[seg] / 60.0, r1 = prpm[seg + 1] / 60.0;
        kt[m] = t;
        kr[m] = rev_at + r0 * u + 0.5 * (r1 - r0) / h * u * u;
        m++;
    }
    *nk = m;
}

/* Copy of a JSON object with every key ending in "_hz" ending in "_order" instead (the
 * diagnosis of the order domain, whose frequencies are orders). */
static cJSON *json_hz_to_order(const cJSON *o)
{
    char *text = cJSON_PrintUnformatted(o);
    if (!text) return NULL;
    size_t len = strlen(text), cnt = 0;
    for (const char *p = text; (p = strstr(p, "_hz\"")); p += 4) cnt++;
    char *out = malloc(len + 3 * cnt + 1);
    if (!out) {
        free(text);
        return NULL;
    }
    char *w = out;
    for (const char *p = text; *p;) {
        if (strncmp(p, "_hz\"", 4) == 0) {
            memcpy(w, "_order\"", 7);
            w += 7;
            p += 4;
        } else {
            *w++ = *p++;
        }
    }
    *w = '\0';
    cJSON *r = cJSON_Parse(out);
    free(out);
    free(text);
    return r;
}

/* The diagnosis's words in the order domain: "line at 3.58 Hz (kinematic 3.58 Hz)" becomes
 * "line at order 3.58 (kinematic 3.58)". */
static void order_words(char *ev, size_t cap)
{
    char buf[2048];
    size_t w = 0;
    for (const char *p = ev; *p && w + 16 < sizeof buf;) {
        if (strncmp(p, "line at ", 8) == 0) {
            memcpy(buf + w, "line at order ", 14);
            w += 14;
            p += 8;
        } else if (strncmp(p, " Hz", 3) == 0) {
            p += 3;
        } else {
            buf[w++] = *p++;
        }
    }
    if (w >= cap) w = cap - 1;
    memcpy(ev, buf, w);
    ev[w] = '\0';
}

int cmd_analyze(int argc, char **argv)
{
    const char *input = NULL, *channel = NULL, *out = "spall-analysis", *bearing_name = NULL;
    const char *geometry = NULL, *orders = NULL, *catalogue = NULL, *batch = NULL;
    const char *tach = NULL, *speed_profile = NULL;
    double ppr_d = NAN;
    char *pass[128]; /* the options a batch passes on to every record */
    int npass = 0;
    double fs = NAN, rpm = NAN, tol_pct = NAN, band_lo = NAN, band_hi = NAN, floor_db = NAN;
    int force = 0, no_plots = 0, no_js = 0, json = 0, quiet = 0, no_prewhiten = 0, rpm_estimate = 0;
    int threads = 0, resume = 0, threads_given = 0;
    unsigned methods = 0;
    spall_status st;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (a[0] == '-' && !cli_is(a, "--batch") && !cli_is(a, "--out") && !cli_is(a, "-o") && !cli_is(a, "--force") &&
            !cli_is(a, "--json") && !cli_is(a, "--quiet") && !cli_is(a, "-q") && !cli_is(a, "--threads") &&
            !cli_is(a, "--resume") && npass + 2 <= 128) {
            pass[npass++] = argv[i];
            if (v && !cli_is(a, "--no-plots") && !cli_is(a, "--no-js") && !cli_is(a, "--no-prewhiten"))
                pass[npass++] = argv[i + 1];
        }
        if (cli_is(a, "--force")) { force = 1; continue; }
        if (cli_is(a, "--resume")) { resume = 1; continue; }
        if (cli_is(a, "--no-plots")) { no_plots = 1; continue; }
        if (cli_is(a, "--no-js")) { no_js = 1; continue; }
        if (cli_is(a, "--json")) { json = 1; continue; }
        if (cli_is(a, "--quiet") || cli_is(a, "-q")) { quiet = 1; continue; }
        if (cli_is(a, "--no-prewhiten")) { no_prewhiten = 1; continue; }
        if (a[0] != '-') {
            if (input) return cli_usage_error("analyze", "more than one input ('%s' and '%s')", input, a);
            input = a;
            continue;
        }
        if (!v) return cli_usage_error("analyze", "option '%s' needs a value", a);
        if (cli_is(a, "--fs")) {
            if ((st = cli_parse_double("--fs", v, 1.0, 1e9, "Hz", &fs))) return cli_fail("analyze", st);
        } else if (cli_is(a, "--rpm")) {
            if (strcmp(v, "estimate") == 0)
                rpm_estimate = 1;
            else if ((st = cli_parse_double("--rpm", v, 1e-3, 1e6, "rpm", &rpm)))
                return cli_fail("analyze", st);
        } else if (cli_is(a, "--threads")) {
            double t;
            if ((st = cli_parse_double("--threads", v, 1, 1024, "threads", &t))) return cli_fail("analyze", st);
            if (t != floor(t)) return cli_usage_error("analyze", "--threads '%s': give a whole number 1..1024", v);
            threads = (int)t;
            threads_given = 1;
        } else if (cli_is(a, "--floor")) {
            if ((st = cli_parse_double("--floor", v, 0.0, 300.0, "dB", &floor_db))) return cli_fail("analyze", st);
        } else if (cli_is(a, "--method")) {
            /* a comma-separated list of kurtogram, cpw, benchmark, or all */
            char buf[128];
            snprintf(buf, sizeof buf, "%s", v);
            methods = 0;
            char *save = NULL; /* strtok_r: records of a batch are analysed in threads */
            for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                int k = -1;
                if (strcmp(tok, "all") == 0) {
                    methods = (1u << SPALL_METHOD_COUNT) - 1u;
                    continue;
                }
                for (int m = 0; m < SPALL_METHOD_COUNT; m++)
                    if (strcmp(tok, spall_method_name((spall_method_kind)m)) == 0) k = m;
                if (k < 0)
                    return cli_usage_error("analyze", "--method '%s': valid: kurtogram, cpw, benchmark "
                                           "(comma-separated) or all", tok);
                methods |= 1u << k;
            }
            if (!methods) return cli_usage_error("analyze", "--method '%s' names no method", v);
        } else if (cli_is(a, "--tolerance")) {
            if ((st = cli_parse_double("--tolerance", v, 0.01, 20, "%", &tol_pct))) return cli_fail("analyze", st);
        } else if (cli_is(a, "--band")) {
            char *colon = strchr(v, ':');
            if (!colon) return cli_usage_error("analyze", "--band needs LOW:HIGH in Hz, e.g. --band 2000:5000");
            char lo[64];
            snprintf(lo, sizeof lo, "%.*s", (int)(colon - v), v);
            if ((st = cli_parse_double("--band (low edge)", lo, 0.0, 1e9, "Hz", &band_lo))) return cli_fail("analyze", st);
            if ((st = cli_parse_double("--band (high edge)", colon + 1, 0.0, 1e9, "Hz", &band_hi))) return cli_fail("analyze", st);
            if (band_hi <= band_lo) return cli_usage_error("analyze", "--band %s: the high edge must exceed the low edge", v);
        } else if (cli_bearing_opt(a, v, &bearing_name, &geometry, &orders, &catalogue))
            ;
        else if (cli_is(a, "--batch"))
            batch = v;
        else if (cli_is(a, "--channel"))
            channel = v;
        else if (cli_is(a, "--tach"))
            tach = v;
        else if (cli_is(a, "--speed-profile"))
            speed_profile = v;
        else if (cli_is(a, "--ppr")) {
            if ((st = cli_parse_double("--ppr", v, 1.0, 100000.0, "pulses per revolution", &ppr_d)))
                return cli_fail("analyze", st);
            if (ppr_d != floor(ppr_d))
                return cli_usage_error("analyze", "--ppr %s: a whole number of pulses per revolution, 1 .. 100000", v);
        }
        else if (cli_is(a, "--out") || cli_is(a, "-o"))
            out = v;
        else
            return cli_usage_error("analyze", "unknown option '%s'", a);
        i++;
    }
    if (batch) {
        int brc = input ? cli_usage_error("analyze", "--batch MANIFEST takes the records from the manifest: give no "
                                                     "INPUT ('%s')", input)
                  : json ? cli_usage_error("analyze", "--batch writes batch.json into --out; --json is for one record")
                  : (resume && force)
                      ? cli_usage_error("analyze", "--resume and --force contradict each other: --resume keeps the "
                                                   "records already analysed in %s, --force starts over", out)
                      : cli_analyze_batch(batch, out, force, quiet, threads, resume, pass, npass);
        return brc;
    }
    if (threads_given || resume)
        return cli_usage_error("analyze", "%s is for --batch MANIFEST (one record runs in one thread and is "
                               "not resumed)", resume ? "--resume" : "--threads");
    if (!input) return cli_usage_error("analyze", "give the INPUT file (CSV, WAV, .mat) or a spall result folder");
    if (tach && isnan(ppr_d))
        return cli_usage_error("analyze", "--tach %s needs --ppr N, the tachometer's pulses per revolution "
                                          "(a whole number, 1 .. 100000)", tach);
    if (!tach && !isnan(ppr_d))
        return cli_usage_error("analyze", "--ppr gives the pulses per revolution of --tach CHANNEL: give --tach too");
    if (tach && speed_profile)
        return cli_usage_error("analyze", "--tach and --speed-profile both give the shaft speed: give one");
    if (rpm_estimate && (tach || speed_profile))
        return cli_usage_error("analyze", "--rpm estimate searches the spectrum for a constant speed; with %s the "
                                          "speed comes from it: leave --rpm estimate out", tach ? "--tach" : "--speed-profile");
    char fold_bearing[64] = "";
    double fold_shaft = NAN;
    struct stat sb;
    int is_dir = stat(input, &sb) == 0 && S_ISDIR(sb.st_mode);
    if (is_dir) result_folder_defaults(input, fold_bearing, sizeof fold_bearing, &fold_shaft);
    spall_bearing b;
    spall_orders ord;
    int use_orders = 0;
    {
        int rc0 = cli_bearing_choice("analyze", bearing_name, geometry, orders, catalogue,
                                     (!geometry && !orders && fold_bearing[0]) ? fold_bearing : NULL, &b, &ord,
                                     &use_orders);
        if (rc0) return rc0;
    }
    cli_analyze_stop_install();
    spall_record *rec = NULL, *trec = NULL;
    double *kt = NULL, *kr = NULL; /* the shaft angle: kr[k] rev at kt[k] s (order tracking) */
    size_t nk = 0, npulses = 0, profile_rows = 0;
    double tach_lo = NAN, tach_hi = NAN, track_rpm = NAN;
    spall_order_result orr;
    memset(&orr, 0, sizeof orr);
    spall_analysis *oa = NULL;
    double *ordx = NULL;
    pthread_mutex_lock(&read_lock);
    st = spall_record_read(input, channel, &rec);
    pthread_mutex_unlock(&read_lock);
    if (st) return cli_fail("analyze", st);
    int rc = 0;
    spall_outdir *d = NULL;
    cJSON *root = NULL;
    if (!isnan(fs) && rec->fs > 0 && fabs(fs - rec->fs) > FS_AGREE * rec->fs) {
        /* an explicit option overrides the file, but never silently */
        const char *from = strcmp(rec->kind, "wav") == 0   ? "the audio file's header"
                           : strcmp(rec->kind, "csv") == 0 ? "the CSV time column"
                           : strcmp(rec->kind, "mat") == 0 ? "the .mat rate field"
                                                           : "the result folder's time column";
        fprintf(stderr,
                "spall analyze: warning: --fs %g Hz contradicts %s (%g Hz, %+.2f %%); using --fs as given "
                "(an explicit option overrides the file)\n",
                fs, from, rec->fs, 100.0 * (fs - rec->fs) / rec->fs);
    }
    if (isnan(fs)) fs = rec->fs;
    if (!(fs > 0)) {
        rc = cli_usage_error("analyze", "%s does not give its sample rate: add --fs HZ", input);
        goto done;
    }
    if (tach) {
        pthread_mutex_lock(&read_lock);
        st = spall_record_read(input, tach, &trec);
        pthread_mutex_unlock(&read_lock);
        if (st) {
            char msg[1024];
            snprintf(msg, sizeof msg, "%s", spall_last_error());
            rc = cli_fail("analyze", SPALL_ERROR(st, "--tach %s: %s", tach, msg));
            goto done;
        }
        if (trec->n != rec->n) {
            rc = cli_usage_error("analyze", "--tach %s: %zu samples, the channel %s %zu: the tachometer must be a "
                                 "channel of the same record", trec->channel, trec->n, rec->channel, rec->n);
            goto done;
        }
        size_t cap = rec->n / 2 + 1;
        kt = malloc(cap * sizeof *kt);
        kr = malloc(cap * sizeof *kr);
        if (!kt || !kr) {
            rc = cli_fail("analyze", SPALL_ERROR(SPALL_ENOMEM, "out of memory"));
            goto done;
        }
        if ((st = spall_tach_pulses(trec->x, trec->n, fs, rec->t0, kt, cap, &npulses, &tach_lo, &tach_hi))) {
            rc = cli_fail("analyze", st);
            goto done;
        }
        if (npulses < 2 && !(tach_hi > tach_lo)) {
            rc = cli_usage_error("analyze", "--tach %s: the channel is constant (%g) in %s: no pulses; order tracking "
                                 "needs at least 2 (valid: --tach names a pulse-train channel, --ppr its pulses per "
                                 "revolution)", trec->channel, trec->x[0], input);
            goto done;
        }
        if (npulses < 2) {
            rc = cli_usage_error("analyze", "--tach %s: %zu pulse%s in %s (a pulse: a rise from below %g to above "
                                 "%g, the middle of the channel's range -+ %g %% of it); order tracking needs at "
                                 "least 2 (valid: --tach names a pulse-train channel, --ppr its pulses per revolution)",
                                 trec->channel, npulses, npulses == 1 ? "" : "s", input, tach_lo, tach_hi,
                                 100 * SPALL_TACH_HYSTERESIS);
            goto done;
        }
        for (size_t k = 0; k < npulses; k++) kr[k] = (double)k / ppr_d;
        nk = npulses;
    } else if (speed_profile) {
        double *pt = NULL, *prpm = NULL;
        if ((st = read_speed_profile(speed_profile, &pt, &prpm, &profile_rows))) {
            rc = cli_fail("analyze", st);
            goto done;
        }
        kt = malloc(rec->n * sizeof *kt);
        kr = malloc(rec->n * sizeof *kr);
        if (!kt || !kr) {
            free(pt);
            free(prpm);
            rc = cli_fail("analyze", SPALL_ERROR(SPALL_ENOMEM, "out of memory"));
            goto done;
        }
        profile_angles(pt, prpm, profile_rows, rec->t0, fs, rec->n, kt, kr, &nk);
        double p0 = pt[0], p1 = pt[profile_rows - 1];
        free(pt);
        free(prpm);
        if (nk < 2) {
            rc = cli_usage_error("analyze", "--speed-profile %s covers %g .. %g s and the record %g .. %g s: %zu "
                                 "samples in both (at least 2 needed; the profile's times are those of the record)",
                                 speed_profile, p0, p1, rec->t0, rec->t0 + (double)(rec->n - 1) / fs, nk);
            goto done;
        }
    }
    if (nk >= 2) track_rpm = 60.0 * (kr[nk - 1] - kr[0]) / (kt[nk - 1] - kt[0]);
    double file_rpm = rec->rpm > 0 ? rec->rpm : (fold_shaft > 0 ? fold_shaft * 60.0 : NAN);
    const char *rpm_source = "--rpm";
    if (!isnan(track_rpm)) {
        /* the measured speed beats a stored nominal one: the time-domain analysis runs at its mean */
        const char *what = tach ? "the tachometer's" : "the speed profile's";
        double other = !isnan(rpm) ? rpm : file_rpm;
        if (!isnan(other) && fabs(track_rpm - other) > RPM_AGREE * other && !quiet)
            fprintf(stderr, "spall analyze: note: %s mean speed %.2f rpm differs from %s %g rpm by %+.2f %%; the "
                    "time-domain analysis uses %s\n", what, track_rpm, !isnan(rpm) ? "the --rpm" : "the stored",
                    other, 100.0 * (track_rpm - other) / other, !isnan(rpm) ? "--rpm" : "the mean speed");
        if (isnan(rpm)) {
            rpm = track_rpm;
            rpm_source = tach ? "tach mean" : "speed profile mean";
        }
    }
    if (!isnan(rpm) && !isnan(file_rpm) && strcmp(rpm_source, "--rpm") == 0 && fabs(rpm - file_rpm) > RPM_AGREE * file_rpm)
        fprintf(stderr,
                "spall analyze: warning: --rpm %g differs from the speed stored in %s (%g rpm) by %+.2f %%; "
                "using --rpm as given\n",
                rpm, input, file_rpm, 100.0 * (rpm - file_rpm) / file_rpm);
    if (isnan(rpm) && !isnan(file_rpm)) {
        rpm = file_rpm;
        rpm_source = rec->rpm > 0 ? "file" : "result folder";
    }
    if (isnan(rpm)) {
        rc = cli_usage_error("analyze", rpm_estimate ? "--rpm estimate searches near the speed stored in the file, "
                                                       "and %s has none: give --rpm N (the nominal speed)"
                                                     : "the shaft speed is not in %s: add --rpm N",
                             input);
        goto done;
    }
    /* the actual shaft speed from the spectrum near the nominal one */
    spall_speed_estimate se;
    memset(&se, 0, sizeof se);
    int have_se = 0;
    {
        double f0 = rpm / 60.0;
        int K = SPEED_HARMONICS;
        while (K > 1 && K * f0 * (1 + SPEED_SEARCH) >= 0.45 * fs) K--;
        spall_status sst = spall_shaft_speed_estimate(rec->x, rec->n, fs, f0, SPEED_SEARCH, K, &se);
        if (sst == SPALL_OK && se.lines < 2) {
            sst = SPALL_ERROR(SPALL_EINVAL, "%s, channel %s: no shaft-rate line stands out within +-%g %% of %g "
                              "rpm (%d of %d harmonics 20 dB above their surroundings; 2 needed)",
                              input, rec->channel, 100 * SPEED_SEARCH, rpm, se.lines, se.harmonics);
            have_se = -1; /* reported in summary.json, not used */
        }
        if (sst == SPALL_OK)
            have_se = 1;
        else if (rpm_estimate) {
            rc = cli_fail("analyze", sst);
            goto done;
        } else if (!quiet && !is_dir) /* a simulation's speed is exact: no note */
            fprintf(stderr, "spall analyze: note: no shaft speed estimate: %s\n", spall_last_error());
    }
    double rpm_given = rpm;
    if (have_se > 0 && !quiet && fabs(se.rpm - rpm) > SPEED_NOTE * rpm)
        fprintf(stderr,
                "spall analyze: note: the spectrum puts the shaft at %.1f rpm (harmonic sum of %d shaft "
                "harmonics within +-%g %%), %+.2f %% from the %s %g rpm; the fault frequencies use %s\n",
                se.rpm, se.harmonics, 100 * SPEED_SEARCH, 100.0 * (se.rpm - rpm) / rpm,
                strcmp(rpm_source, "--rpm") == 0 ? "given" : "file's", rpm,
                rpm_estimate ? "the estimate (--rpm estimate)" : "the given speed (--rpm estimate uses the estimate)");
    if (rpm_estimate) {
        rpm = se.rpm;
        rpm_source = "estimate";
    }
    if (rec->n < 4096) {
        rc = cli_fail("analyze", SPALL_ERROR(SPALL_EINVAL, "%s, channel %s: %zu samples; the analysis needs at least 4096",
                                             input, rec->channel, rec->n));
        goto done;
    }
    /* samples whose squares overflow (|x| near 1e300) make every statistic infinite: such a
     * record is refused instead of analysed into null statistics and a verdict */
    for (size_t i = 0; i < rec->n; i++) {
        if (fabs(rec->x[i]) > ANALYZE_MAX_ABS) {
            rc = cli_fail("analyze", SPALL_ERROR(SPALL_ERANGE,
                          "%s, channel %s: sample %zu is %g; the analysis squares the samples and "
                          "needs |x| <= %g (rescale the record, e.g. to m/s^2 or g)",
                          input, rec->channel, i + 1, rec->x[i], ANALYZE_MAX_ABS));
            goto done;
        }
    }
    spall_freqs fq;
    if (use_orders)
        spall_orders_freqs(&ord, rpm / 60.0, &fq);
    else if ((st = spall_kinematics(&b, rpm / 60.0, 0.0, b.alpha, &fq))) {
        rc = cli_fail("analyze", st);
        goto done;
    }
    if (fs < 2.2 * fq.bpfi) {
        rc = cli_fail("analyze", SPALL_ERROR(SPALL_ERANGE,
                      "--fs %g Hz is too low for this bearing at %g rpm: BPFI = %.1f Hz needs fs > %.0f Hz",
                      fs, rpm, fq.bpfi, 2.2 * fq.bpfi));
        goto done;
    }
    spall_diag_options dopt;
    spall_diag_options_init(&dopt);
    if (!isnan(tol_pct)) dopt.tol = tol_pct / 100.0;
    if (no_prewhiten) dopt.prewhiten = 0;
    dopt.methods = methods;
    if (!isnan(floor_db)) dopt.floor_db = floor_db;
    if (no_prewhiten && methods == (1u << SPALL_METHOD_CPW)) {
        rc = cli_usage_error("analyze", "--no-prewhiten leaves out the cpw method, the only one --method names");
        goto done;
    }
    if (!isnan(band_lo)) {
        if (band_hi > fs / 2) {
            rc = cli_usage_error("analyze", "--band high edge %g Hz is above the Nyquist frequency %g Hz", band_hi, fs / 2);
            goto done;
        }
        dopt.band = SPALL_BAND_FIXED;
        dopt.band_lo = band_lo;
        dopt.band_hi = band_hi;
    }
    if (cli_out_is_input_dir(out, input, is_dir)) { /* --force would delete it */
        rc = cli_fail("analyze", SPALL_ERROR(SPALL_EINVAL, "--out %s is the folder of the input %s: write the "
                                             "analysis into another folder", out, input));
        goto done;
    }
    if ((st = spall_outdir_create(out, force, &d))) {
        rc = cli_fail("analyze", st);
        goto done;
    }
    spall_outdir_set_deferred(d, 1); /* nothing visible before the run is complete */
    cli_figs F;
    memset(&F, 0, sizeof F);
    F.dir = out;
    F.od = d;
    F.no_js = no_js;
    F.formats = SPALL_PLOT_PNG | SPALL_PLOT_SVG;
    const char *unit = rec->unit[0] ? rec->unit : "1";
    if (!no_plots) {
        /* the raw record: the first 0.2 s (or all of it) */
        size_t nshow = rec->n < (size_t)(0.2 * fs) ? rec->n : (size_t)(0.2 * fs);
        if (nshow >= 2) {
            double *t = malloc(nshow * sizeof *t);
            if (t) {
                for (size_t i = 0; i < nshow; i++) t[i] = rec->t0 + i / fs;
                const double *ys[1] = {rec->x};
                char yl[192], title[200];
                snprintf(yl, sizeof yl, "%s (%s)", rec->channel, unit);
                snprintf(title, sizeof title, "Record %s", rec->channel);
                spall_figure fig;
                cli_fig_begin(&F, &fig, "record", title, "time t (s)", yl);
                cli_fig_end(&F, "record", spall_plot_time_history(&fig, t, nshow, ys, 1),
                            "The first 0.2 s of the record");
                spall_report_plot p;
                memset(&p, 0, sizeof p);
                p.kind = SPALL_REPORT_LINES;
                p.xlabel = "time t (s)";
                p.ylabel = yl;
                p.n = nshow;
                p.x = t;
                p.nseries = 1;
                p.y = ys;
                cli_fig_plot(&F, "record", &p);
                free(t);
            }
        }
    }
    cJSON *aj = NULL;
    spall_diagnosis dg;
    if (F.fatal) st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
    if (!st) st = check_stop();
    if (st) goto fail;
    st = cli_analysis(rec->x, rec->n, fs, rec->channel, unit, &fq, &dopt, d, no_plots ? NULL : &F, &aj, &dg);
    if (st && spall_status_is_input_error(st)) {
        /* the analysis does not know the file: name it */
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", spall_last_error());
        st = SPALL_ERROR(st, "%s, channel %s: %s", input, rec->channel, msg);
    }
    if (!st && F.fatal) st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
    if (!st) st = check_stop();
    if (st) goto fail;
    if (nk >= 2) {
        /* computed order tracking, then the same analysis with the orders as frequencies */
        spall_order_options oopt;
        spall_order_options_init(&oopt);
        st = spall_order_resample(rec->x, rec->n, fs, rec->t0, kt, kr, nk, &oopt, &orr);
        spall_freqs fo;
        if (!st) {
            if (use_orders)
                spall_orders_freqs(&ord, 1.0, &fo);
            else
                st = spall_kinematics(&b, 1.0, 0.0, b.alpha, &fo);
        }
        spall_diag_options dor = dopt;
        if (dor.band == SPALL_BAND_FIXED) dor.band = SPALL_BAND_KURTOGRAM; /* --band is in Hz */
        if (!st) st = spall_analysis_run(orr.x, orr.n, (double)orr.samples_per_rev, &fo, &dor, &oa);
        if (st && spall_status_is_input_error(st)) {
            char msg[1024];
            snprintf(msg, sizeof msg, "%s", spall_last_error());
            st = SPALL_ERROR(st, "%s, channel %s, order tracking (%s): %s", input, rec->channel,
                             tach ? "--tach" : "--speed-profile", msg);
        }
        if (!st && !(ordx = malloc(oa->nbins * sizeof *ordx))) st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        if (st) goto fail;
        for (size_t i = 0; i < oa->nbins; i++) ordx[i] = (double)i * oa->df;
        char u2[40];
        snprintf(u2, sizeof u2, "(%s)^2", unit);
        spall_column ocols[2] = {{"order", ""}, {"ses", u2}};
        const double *odata[2] = {ordx, oa->ses};
        if ((st = spall_table_write(d, "order_envelope_spectrum", SPALL_OUT_CSV, 2, ocols, oa->nbins, odata)))
            goto fail;
        if (!no_plots)
            cli_order_figure(&F, rec->channel, unit, &fo, ordx, oa->ses, oa->nbins, orr.samples_per_rev, oa->band_lo,
                             oa->band_hi, dor.tol);
        if (F.fatal) st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
        if (!st) st = check_stop();
        if (st) goto fail;
        cJSON *ot = cJSON_AddObjectToObject(aj, "order_tracking");
        cJSON_AddStringToObject(ot, "speed_from", tach ? "tach" : "speed_profile");
        if (tach) {
            cJSON_AddStringToObject(ot, "tach_channel", trec->channel);
            cJSON_AddNumberToObject(ot, "ppr", ppr_d);
            cJSON_AddNumberToObject(ot, "pulses", (double)npulses);
            cli_json_num(ot, "tach_level_low", tach_lo);
            cli_json_num(ot, "tach_level_high", tach_hi);
        } else {
            cJSON_AddStringToObject(ot, "speed_profile", speed_profile);
            cJSON_AddNumberToObject(ot, "profile_rows", (double)profile_rows);
        }
        cli_json_num(ot, "speed_min_rpm", 60.0 * orr.f_min);
        cli_json_num(ot, "speed_max_rpm", 60.0 * orr.f_max);
        cli_json_num(ot, "speed_mean_rpm", 60.0 * orr.f_mean);
        cJSON_AddNumberToObject(ot, "samples_per_rev", orr.samples_per_rev);
        cJSON_AddNumberToObject(ot, "samples", (double)orr.n);
        cli_json_num(ot, "revolutions", orr.revolutions);
        cli_json_num(ot, "first_rev", orr.rev0);
        cJSON *aa = cJSON_AddObjectToObject(ot, "antialias");
        cJSON_AddBoolToObject(aa, "applied", orr.filter_order > 0);
        cJSON_AddStringToObject(aa, "filter", "zero-phase Butterworth low-pass applied in the FFT domain before "
                                              "resampling, |H(f)|^2 = 1 / (1 + (f / fc)^(2 N))");
        cJSON_AddNumberToObject(aa, "order", oopt.filter_order);
        cli_json_num(aa, "cutoff_hz", orr.cutoff_hz);
        cli_json_num(aa, "cutoff_order_at_min_speed", orr.cutoff_order);
        cJSON_AddStringToObject(aa, "rule", "fc = 0.8 S f_min / 2: 80 % of the Nyquist frequency of the angular "
                                            "sampling (S samples per revolution) at the lowest shaft speed f_min; "
                                            "S = the smallest even number >= fs / f_min");
        cJSON_AddStringToObject(ot, "angle_interpolation", "monotone cubic (Fritsch-Carlson, as pchip) of time "
                                                           "against shaft angle through the angle points");
        cJSON_AddStringToObject(ot, "signal_interpolation", "cubic convolution (Keys 1981, a = -1/2) of the "
                                                            "low-passed record");
        cJSON *foj = cJSON_AddObjectToObject(ot, "fault_orders");
        cli_json_num(foj, "ftf", fo.ftf);
        cli_json_num(foj, "bpfo", fo.bpfo);
        cli_json_num(foj, "bpfi", fo.bpfi);
        cli_json_num(foj, "bsf", fo.bsf);
        cli_json_num(foj, "bsf2", fo.bsf2);
        cJSON *ob = cJSON_AddObjectToObject(ot, "demodulation_band");
        cJSON_AddStringToObject(ob, "chosen_by", oa->band_mode == SPALL_BAND_KURTOGRAM ? "kurtogram" : "full");
        cli_json_num(ob, "low_order", oa->band_lo);
        cli_json_num(ob, "high_order", oa->band_hi);
        cli_json_num(ot, "highpass_order", oa->highpass);
        cJSON_AddStringToObject(ot, "primary_method", spall_method_name(oa->primary));
        order_words(oa->diag.evidence, sizeof oa->diag.evidence);
        cJSON *dj = cli_diagnosis_json(&oa->diag, 1), *dj2 = dj ? json_hz_to_order(dj) : NULL;
        cJSON_Delete(dj);
        if (!dj2) {
            st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
            goto fail;
        }
        cJSON_AddItemToObject(ot, "diagnosis", dj2);
    }
    cJSON *in = NULL;
    root = cli_record_summary("analyze", input, rec, fs, rpm, &in);
    cJSON_AddStringToObject(in, "rpm_source", rpm_source);
    cJSON_AddStringToObject(root, "bearing", b.name);
    if (geometry || orders || catalogue) cJSON_AddStringToObject(root, "bearing_source", b.source);
    cJSON_AddItemToObject(root, "frequencies", cli_freqs_json(&fq));
    if (have_se) {
        if (have_se > 0)
            cli_json_num(aj, "shaft_speed_estimate_rpm", se.rpm);
        else
            cJSON_AddNullToObject(aj, "shaft_speed_estimate_rpm");
        cJSON *sj = cJSON_AddObjectToObject(aj, "shaft_speed_estimate");
        cJSON_AddStringToObject(sj, "method", "harmonic sum of the shaft-rate line and its first harmonics, "
                                              "Hann-windowed amplitude spectrum zero-padded 4x, each harmonic "
                                              "normalised in its window, parabolic peak refinement");
        cli_json_num(sj, "rpm", se.rpm);
        cli_json_num(sj, "nominal_rpm", rpm_given);
        cli_json_num(sj, "search_pct", 100 * se.search);
        cJSON_AddNumberToObject(sj, "harmonics", se.harmonics);
        cJSON_AddNumberToObject(sj, "lines_found", se.lines);
        cli_json_num(sj, "score", se.score);
        cJSON_AddBoolToObject(sj, "at_search_edge", se.at_edge);
        cJSON_AddBoolToObject(sj, "used_for_fault_frequencies", rpm_estimate);
    }
    cJSON_AddItemToObject(root, "analysis", aj);
    if (!no_plots && (st = cli_report_from_summary(out, root, &F))) goto fail;
    if ((st = check_stop())) goto fail;
    char *text = cJSON_Print(root);
    if (!text) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto fail;
    }
    st = spall_outdir_write_file(d, "summary.json", text, strlen(text));
    if (!st && json) puts(text);
    free(text);
    if (st) goto fail;
    st = spall_outdir_close(d);
    d = NULL;
    if (st) goto fail;
    if (!quiet && !json) {
        printf("spall analyze: %s, channel %s, %zu samples at %g Hz, %g rpm, bearing %s -> %s\n", input,
               rec->channel, rec->n, fs, rpm, b.name, out);
        printf("  verdict: %s\n", dg.evidence);
        if (oa)
            printf("  verdict (order domain, %.0f-%.0f rpm, %d samples per revolution): %s\n", 60.0 * orr.f_min,
                   60.0 * orr.f_max, orr.samples_per_rev, oa->diag.evidence);
    }
    goto done;
fail:
    rc = cli_fail("analyze", st);
    spall_outdir_abort(d);
    d = NULL;
done:
    cJSON_Delete(root);
    spall_record_free(rec);
    spall_record_free(trec);
    spall_order_result_free(&orr);
    spall_analysis_free(oa);
    free(ordx);
    free(kt);
    free(kr);
    return rc;
}

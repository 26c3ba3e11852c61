/* spall size: the width of an outer- or inner-race spall from a record (the entry-exit
 * separation of the averaged pass; src/analysis/sizing.c). The input path is analyze's:
 * the record reader, --fs/--rpm from the file, the shared bearing options. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"
#include "cli/figures.h"
#include "cli/size_match.h"
#include "spall/io.h"
#include "spall/kinematics.h"
#include "spall/record.h"
#include "spall/sizing.h"

/* the same limits as spall analyze (src/cli/cmd_analyze.c) */
#define SIZE_MAX_ABS 1e100
#define SIZE_MIN_SAMPLES 4096


int cmd_size(int argc, char **argv)
{
    const char *input = NULL, *channel = NULL, *out = "spall-size", *bearing_name = NULL;
    const char *geometry = NULL, *orders = NULL, *catalogue = NULL, *race_s = NULL, *match = NULL;
    double fs = NAN, rpm = NAN, band_lo = NAN, band_hi = NAN;
    int force = 0, no_plots = 0, json = 0, quiet = 0;
    spall_status st;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_is(a, "--force")) { force = 1; continue; }
        if (cli_is(a, "--no-plots")) { no_plots = 1; continue; }
        if (cli_is(a, "--json")) { json = 1; continue; }
        if (cli_is(a, "--quiet") || cli_is(a, "-q")) { quiet = 1; continue; }
        if (a[0] != '-') {
            if (input) return cli_usage_error("size", "more than one input ('%s' and '%s')", input, a);
            input = a;
            continue;
        }
        if (!v) return cli_usage_error("size", "option '%s' needs a value", a);
        if (cli_is(a, "--fs")) {
            if ((st = cli_parse_double("--fs", v, 1.0, 1e9, "Hz", &fs))) return cli_fail("size", st);
        } else if (cli_is(a, "--rpm")) {
            if ((st = cli_parse_double("--rpm", v, 1e-3, 1e6, "rpm", &rpm))) return cli_fail("size", st);
        } else if (cli_is(a, "--band")) {
            const char *colon = strchr(v, ':');
            if (!colon) return cli_usage_error("size", "--band needs LOW:HIGH in Hz, e.g. --band 2000:5000");
            char lo[64];
            snprintf(lo, sizeof lo, "%.*s", (int)(colon - v), v);
            if ((st = cli_parse_double("--band (low edge)", lo, 0.0, 1e9, "Hz", &band_lo))) return cli_fail("size", st);
            if ((st = cli_parse_double("--band (high edge)", colon + 1, 0.0, 1e9, "Hz", &band_hi)))
                return cli_fail("size", st);
            if (band_hi <= band_lo) return cli_usage_error("size", "--band %s: the high edge must exceed the low edge", v);
        } else if (cli_is(a, "--race")) {
            if (strcmp(v, "outer") && strcmp(v, "inner") && strcmp(v, "auto"))
                return cli_usage_error("size", "--race '%s': valid: outer, inner or auto (the diagnosis' verdict)", v);
            race_s = v;
        } else if (cli_is(a, "--match")) {
            if (strcmp(v, "housing"))
                return cli_usage_error("size", "--match '%s': valid: housing (the model simulated and fitted)", v);
            match = v;
        } else if (cli_bearing_opt(a, v, &bearing_name, &geometry, &orders, &catalogue))
            ;
        else if (cli_is(a, "--channel"))
            channel = v;
        else if (cli_is(a, "--out") || cli_is(a, "-o"))
            out = v;
        else
            return cli_usage_error("size", "unknown option '%s'", a);
        i++;
    }
    if (!input) return cli_usage_error("size", "give the INPUT file (CSV, WAV, .mat) or a spall result folder");
    if (orders)
        return cli_usage_error("size", "--orders gives fault frequencies only; the width needs the geometry "
                                       "(element and pitch diameter): use --bearing or --geometry");
    if (match && (geometry || catalogue || !bearing_name))
        return cli_usage_error("size", "--match housing simulates a catalogue bearing: give --bearing NAME "
                                       "(built-in, `spall bearings`), not --geometry or --catalogue");
    spall_bearing b;
    spall_orders ord;
    int use_orders = 0;
    {
        int rc0 = cli_bearing_choice("size", bearing_name, geometry, NULL, catalogue, NULL, &b, &ord, &use_orders);
        if (rc0) return rc0;
    }
    struct stat sb;
    int is_dir = stat(input, &sb) == 0 && S_ISDIR(sb.st_mode);
    spall_record *rec = NULL;
    if ((st = spall_record_read(input, channel, &rec))) return cli_fail("size", st);
    int rc = 0;
    spall_outdir *d = NULL;
    cJSON *root = NULL;
    spall_size_result *r = NULL;
    cli_size_match_result mr;
    memset(&mr, 0, sizeof mr);
    int matched = 0;
    if (isnan(fs)) fs = rec->fs;
    if (!(fs > 0)) {
        rc = cli_usage_error("size", "%s does not give its sample rate: add --fs HZ", input);
        goto done;
    }
    if (isnan(rpm) && rec->rpm > 0) rpm = rec->rpm;
    if (isnan(rpm)) {
        rc = cli_usage_error("size", "the shaft speed is not in %s: add --rpm N", input);
        goto done;
    }
    if (rec->n < SIZE_MIN_SAMPLES) {
        rc = cli_fail("size", SPALL_ERROR(SPALL_EINVAL, "%s, channel %s: %zu samples; sizing needs at least %d", input,
                                          rec->channel, rec->n, SIZE_MIN_SAMPLES));
        goto done;
    }
    for (size_t i = 0; i < rec->n; i++)
        if (!(fabs(rec->x[i]) <= SIZE_MAX_ABS)) {
            rc = cli_fail("size", SPALL_ERROR(SPALL_ERANGE, "%s, channel %s: sample %zu is %g: need a finite |x| <= %g",
                                              input, rec->channel, i + 1, rec->x[i], SIZE_MAX_ABS));
            goto done;
        }
    spall_freqs fq;
    if ((st = spall_kinematics(&b, rpm / 60.0, 0.0, b.alpha, &fq))) {
        rc = cli_fail("size", st);
        goto done;
    }
    if (fs < 2.2 * fq.bpfi) {
        rc = cli_fail("size", SPALL_ERROR(SPALL_ERANGE, "--fs %g Hz is too low for this bearing at %g rpm: BPFI = %.1f Hz "
                                          "needs fs > %.0f Hz", fs, rpm, fq.bpfi, 2.2 * fq.bpfi));
        goto done;
    }
    if (!isnan(band_hi) && band_hi > fs / 2) {
        rc = cli_usage_error("size", "--band high edge %g Hz is above the Nyquist frequency %g Hz", band_hi, fs / 2);
        goto done;
    }
    spall_size_options so;
    spall_size_options_init(&so);
    if (race_s && strcmp(race_s, "outer") == 0) so.race = SPALL_FAULT_OUTER;
    if (race_s && strcmp(race_s, "inner") == 0) so.race = SPALL_FAULT_INNER;
    if (!isnan(band_lo)) {
        so.band_lo = band_lo;
        so.band_hi = band_hi;
    }
    if (cli_out_is_input_dir(out, input, is_dir)) {
        rc = cli_fail("size", SPALL_ERROR(SPALL_EINVAL, "--out %s is the folder of the input %s: write into another "
                                          "folder", out, input));
        goto done;
    }
    if ((st = spall_outdir_create(out, force, &d))) {
        rc = cli_fail("size", st);
        goto done;
    }
    spall_outdir_set_deferred(d, 1);
    if ((st = spall_size_estimate(rec->x, rec->n, fs, &b, &fq, &so, &r))) {
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", spall_last_error());
        st = SPALL_ERROR(st, "%s, channel %s: %s", input, rec->channel, msg);
        goto fail;
    }
    if (match) {
        if (!quiet && !json) fprintf(stderr, "spall size: --match housing: fitting the defect width (about 45 simulations)\n");
        if ((st = cli_size_match(bearing_name, &b, &fq, rpm, fs, (double)rec->n / fs, r, &mr))) {
            char msg[1024];
            snprintf(msg, sizeof msg, "%s", spall_last_error());
            st = SPALL_ERROR(st, "%s", msg);
            goto fail;
        }
        matched = 1;
    }
    /* averaged_event.csv: the averaged pass, time relative to the aligned exit */
    if (r->navg > 0) {
        size_t cap = 128 + r->navg * 96;
        char *csv = malloc(cap);
        if (!csv) {
            st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
            goto fail;
        }
        size_t len = (size_t)snprintf(csv, cap, "t [s],squared_envelope [(%s)^2],low_band [%s],low_band_derivative [%s/s]\n",
                                      rec->unit[0] ? rec->unit : "1", rec->unit[0] ? rec->unit : "1",
                                      rec->unit[0] ? rec->unit : "1");
        for (size_t m = 0; m < r->navg && len < cap; m++)
            len += (size_t)snprintf(csv + len, cap - len, "%.9g,%.9g,%.9g,%.9g\n", r->avg_t0 + m * r->avg_dt,
                                    r->avg_env[m], r->avg_low[m], r->avg_dlow[m]);
        st = spall_outdir_write_file(d, "averaged_event.csv", csv, len);
        free(csv);
        if (st) goto fail;
    }
    cli_figs F;
    memset(&F, 0, sizeof F);
    F.dir = out;
    F.od = d;
    F.no_js = 1;
    F.formats = SPALL_PLOT_PNG | SPALL_PLOT_SVG;
    if (!no_plots && r->navg > 0) {
        /* the averaged pair: both normalised to a peak of 1, time in ms */
        size_t P = r->navg;
        double *t = malloc(P * sizeof *t), *ye = malloc(P * sizeof *ye), *yl = malloc(P * sizeof *yl);
        if (t && ye && yl) {
            double me = 0, ml = 0;
            for (size_t m = 0; m < P; m++) {
                me = fmax(me, fabs(r->avg_env[m]));
                ml = fmax(ml, fabs(r->avg_low[m]));
            }
            for (size_t m = 0; m < P; m++) {
                t[m] = 1e3 * (r->avg_t0 + m * r->avg_dt);
                ye[m] = me > 0 ? r->avg_env[m] / me : 0;
                yl[m] = ml > 0 ? r->avg_low[m] / ml : 0;
            }
            char n1[96], n2[96];
            snprintf(n1, sizeof n1, "squared envelope %.0f-%.0f Hz", r->band_lo, r->band_hi);
            snprintf(n2, sizeof n2, "low band %.0f-%.0f Hz", r->low_lo, r->low_hi);
            const char *names[2] = {n1, n2};
            const double *ys[2] = {ye, yl};
            double marks[2] = {1e3 * r->t_entry, 1e3 * r->t_exit};
            const char *labels[2] = {"entry", "exit"};
            size_t nm = isfinite(r->t_entry) ? 2 : 0;
            char title[200];
            snprintf(title, sizeof title, "Averaged pass (%zu passes): %s", r->passes,
                     r->outcome == SPALL_SIZE_OK ? "entry and exit" : spall_size_outcome_name(r->outcome));
            spall_figure fig;
            cli_fig_begin(&F, &fig, "averaged_event", title, "time from the exit (ms)", "normalised (1)");
            fig.names = names;
            cli_fig_end(&F, "averaged_event", spall_plot_marked_lines(&fig, t, P, ys, 2, marks, labels, nm),
                        "The averaged pass: resonance-band squared envelope and low-band signal, entry and exit marked");
        }
        free(t), free(ye), free(yl);
        if (F.fatal) {
            st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
            goto fail;
        }
    }
    if (matched && r->navg > 0) {
        /* the record's and the fitted simulation's averaged pass, normalised, on the record's grid */
        size_t P = r->navg;
        const spall_size_result *sm = mr.sim;
        double *t = malloc(P * sizeof *t), *y[4];
        for (int k = 0; k < 4; k++) y[k] = malloc(P * sizeof *y[k]);
        size_t cap = 128 + P * 96;
        char *csv = malloc(cap);
        if (t && y[0] && y[1] && y[2] && y[3] && csv) {
            double pe[4] = {0, 0, 0, 0};
            for (size_t m = 0; m < P; m++) {
                double tt = r->avg_t0 + m * r->avg_dt, u = (tt - sm->avg_t0) / sm->avg_dt;
                size_t i = u >= 0 ? (size_t)u : 0;
                double fr = u - (double)i;
                int in = u >= 0 && i + 1 < sm->navg;
                t[m] = 1e3 * tt;
                y[0][m] = r->avg_env[m];
                y[1][m] = in ? sm->avg_env[i] + fr * (sm->avg_env[i + 1] - sm->avg_env[i]) : 0;
                y[2][m] = r->avg_low[m];
                y[3][m] = in ? sm->avg_low[i] + fr * (sm->avg_low[i + 1] - sm->avg_low[i]) : 0;
                for (int k = 0; k < 4; k++) pe[k] = fmax(pe[k], fabs(y[k][m]));
            }
            size_t len = (size_t)snprintf(csv, cap, "t [s],record_squared_envelope [1],simulated_squared_envelope [1],"
                                          "record_low_band [1],simulated_low_band [1]\n");
            for (size_t m = 0; m < P; m++) {
                for (int k = 0; k < 4; k++) y[k][m] = pe[k] > 0 ? y[k][m] / pe[k] : 0;
                if (len < cap)
                    len += (size_t)snprintf(csv + len, cap - len, "%.9g,%.9g,%.9g,%.9g,%.9g\n", 1e-3 * t[m], y[0][m],
                                            y[1][m], y[2][m], y[3][m]);
            }
            st = spall_outdir_write_file(d, "match_event.csv", csv, len);
            if (!st && !no_plots) {
                for (size_t m = 0; m < P; m++) {
                    y[2][m] -= 2.5; /* the low band drawn below the envelope */
                    y[3][m] -= 2.5;
                }
                const char *names[4] = {"record: squared envelope", "housing model: squared envelope",
                                        "record: low band (-2.5)", "housing model: low band (-2.5)"};
                const double *ys[4] = {y[0], y[1], y[2], y[3]};
                char title[200];
                snprintf(title, sizeof title, "Record and housing model at W = %.3f mm (misfit %.3g)", 1e3 * mr.width,
                         mr.misfit);
                spall_figure fig;
                cli_fig_begin(&F, &fig, "match_event", title, "time from the exit (ms)", "normalised (1)");
                fig.names = names;
                cli_fig_end(&F, "match_event", spall_plot_time_history(&fig, t, P, ys, 4),
                            "The averaged pass of the record and of the fitted housing model, both normalised");
            }
        } else {
            st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        }
        free(t), free(csv);
        for (int k = 0; k < 4; k++) free(y[k]);
        if (st) goto fail;
        if (F.fatal) {
            st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
            goto fail;
        }
    }
    const spall_analysis *an = r->analysis;
    root = cli_record_summary("size", input, rec, fs, rpm, NULL);
    cJSON_AddStringToObject(root, "bearing", b.name);
    cJSON *fj = cJSON_AddObjectToObject(root, "frequencies");
    cli_json_num(fj, "shaft_hz", fq.shaft);
    cli_json_num(fj, "ftf_hz", fq.ftf);
    cli_json_num(fj, "bpfo_hz", fq.bpfo);
    cli_json_num(fj, "bpfi_hz", fq.bpfi);
    cJSON *dj = cJSON_AddObjectToObject(root, "diagnosis");
    cJSON_AddStringToObject(dj, "verdict", an->diag.verdict);
    cJSON_AddStringToObject(dj, "evidence", an->diag.evidence);
    cJSON *sj = cJSON_AddObjectToObject(root, "size");
    cJSON_AddBoolToObject(sj, "estimated", r->outcome == SPALL_SIZE_OK);
    cJSON_AddStringToObject(sj, "outcome", spall_size_outcome_name(r->outcome));
    cJSON_AddStringToObject(sj, "reason", r->reason);
    if (r->race >= 0)
        cJSON_AddStringToObject(sj, "race", r->race == SPALL_FAULT_OUTER ? "outer" : "inner");
    else
        cJSON_AddNullToObject(sj, "race");
    cli_json_num(sj, "width_mm", 1e3 * r->width);
    cli_json_num(sj, "width_se_mm", 1e3 * r->width_se);
    cli_json_num(sj, "width_iqr_mm", 1e3 * r->width_iqr);
    cli_json_num(sj, "dt_ms", 1e3 * r->dt);
    cli_json_num(sj, "dt_se_ms", 1e3 * r->dt_se);
    cli_json_num(sj, "dt_iqr_ms", 1e3 * r->dt_iqr);
    cli_json_num(sj, "t_entry_ms", 1e3 * r->t_entry);
    cli_json_num(sj, "t_exit_ms", 1e3 * r->t_exit);
    cli_json_num(sj, "entry_snr", r->entry_snr);
    cli_json_num(sj, "resolution_ms", r->resolution > 0 ? 1e3 * r->resolution : NAN);
    cli_json_num(sj, "v_rel_m_per_s", r->v_rel);
    cli_json_num(sj, "race_radius_mm", 1e3 * r->race_radius);
    cli_json_num(sj, "f_kinematic_hz", r->f_kin);
    cli_json_num(sj, "f_ses_hz", r->f_ses);
    cli_json_num(sj, "f_fault_hz", r->f_fault);
    cli_json_num(sj, "exit_scatter_rms_ms", 1e3 * r->align_rms);
    cJSON_AddNumberToObject(sj, "passes", (double)r->passes);
    cJSON_AddNumberToObject(sj, "blocks", r->nblocks);
    cJSON *bl = cJSON_AddArrayToObject(sj, "block_dt_ms");
    for (int k = 0; k < r->nblocks && k < 32; k++)
        cJSON_AddItemToArray(bl, isfinite(r->block_dt[k]) ? cJSON_CreateNumber(1e3 * r->block_dt[k]) : cJSON_CreateNull());
    cJSON *bj = cJSON_AddObjectToObject(sj, "bands");
    cli_json_num(bj, "resonance_lo_hz", r->band_lo);
    cli_json_num(bj, "resonance_hi_hz", r->band_hi);
    cli_json_num(bj, "low_lo_hz", r->low_lo);
    cli_json_num(bj, "low_hi_hz", r->low_hi);
    if (matched) {
        cJSON *mj = cJSON_AddObjectToObject(root, "match");
        cJSON_AddStringToObject(mj, "model", "housing");
        cJSON_AddStringToObject(mj, "fitted", "defect width (1-D: coarse grid, then GSL Brent)");
        cli_json_num(mj, "initial_width_mm", 1e3 * mr.initial_width);
        cli_json_num(mj, "width_mm", 1e3 * mr.width);
        cli_json_num(mj, "misfit", mr.misfit);
        cli_json_num(mj, "grid_lo_mm", 1e3 * mr.grid_lo);
        cli_json_num(mj, "grid_hi_mm", 1e3 * mr.grid_hi);
        cJSON_AddBoolToObject(mj, "at_grid_edge", mr.at_grid_edge);
        cJSON_AddNumberToObject(mj, "simulations", mr.evaluations);
        cli_json_num(mj, "simulated_estimate_mm", mr.sim && mr.sim->outcome == SPALL_SIZE_OK ? 1e3 * mr.sim->width : NAN);
        cJSON_AddNumberToObject(mj, "radial_load_n", 500);
        cJSON_AddNumberToObject(mj, "slip", 0.01);
    }
    char *text = cJSON_Print(root);
    if (!text) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto fail;
    }
    st = spall_outdir_write_file(d, "summary.json", text, strlen(text));
    if (!st && json) puts(text);
    free(text);
    if (st) goto fail;
    if (!no_plots && (st = cli_report_from_summary(out, root, &F))) goto fail;
    st = spall_outdir_close(d);
    d = NULL;
    if (st) goto fail;
    if (!quiet && !json) {
        printf("spall size: %s, channel %s, %zu samples at %g Hz, %g rpm, bearing %s -> %s\n", input, rec->channel,
               rec->n, fs, rpm, b.name, out);
        printf("  diagnosis: %s\n", an->diag.verdict);
        if (r->outcome == SPALL_SIZE_OK)
            printf("  %s race spall: width %.3f mm +- %.3f mm (standard error; block IQR %.3f mm)\n"
                   "  dt %.4f ms entry to exit, v_rel %.3f m/s, %zu passes, fault frequency %.3f Hz\n",
                   r->race == SPALL_FAULT_OUTER ? "outer" : "inner", 1e3 * r->width, 1e3 * r->width_se,
                   1e3 * r->width_iqr, 1e3 * r->dt, r->v_rel, r->passes, r->f_fault);
        else
            printf("  no estimate (%s): %s\n", spall_size_outcome_name(r->outcome), r->reason);
        if (matched)
            printf("  matched housing model: width %.3f mm (from %.3f mm), misfit %.4g, %d simulations%s\n",
                   1e3 * mr.width, 1e3 * mr.initial_width, mr.misfit, mr.evaluations,
                   mr.at_grid_edge ? " (best at the grid's edge: the minimum may lie beyond)" : "");
    }
    goto done;
fail:
    rc = cli_fail("size", st);
    spall_outdir_abort(d);
    d = NULL;
done:
    cJSON_Delete(root);
    spall_size_result_free(r);
    spall_size_result_free(mr.sim);
    spall_record_free(rec);
    return rc;
}

/* spall freq: characteristic (pure-rolling) frequencies of a bearing. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "spall/kinematics.h"

int cmd_freq(int argc, char **argv)
{
    const char *name = NULL, *geometry = NULL, *orders = NULL, *catalogue = NULL;
    double rpm = NAN, outer_rpm = 0.0, alpha_deg = NAN, v_kmh = NAN, radius = NAN;
    double z = NAN, d_mm = NAN, dm_mm = NAN; /* a user's own geometry */
    int json = 0;
    spall_status st;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_is(a, "--json")) {
            json = 1;
            continue;
        }
        if (!v) return cli_usage_error("freq", "option '%s' needs a value", a);
        if (cli_bearing_opt(a, v, &name, &geometry, &orders, &catalogue))
            ;
        else if (cli_is(a, "--rpm")) {
            if ((st = cli_parse_double("--rpm", v, 0.0, 1e6, "rpm", &rpm))) return cli_fail("freq", st);
        } else if (cli_is(a, "--outer-rpm")) {
            if ((st = cli_parse_double("--outer-rpm", v, -1e6, 1e6, "rpm", &outer_rpm))) return cli_fail("freq", st);
        } else if (cli_is(a, "--contact-angle")) {
            if ((st = cli_parse_double("--contact-angle", v, 0.0, 89.9, "deg", &alpha_deg))) return cli_fail("freq", st);
        } else if (cli_is(a, "--elements")) {
            if ((st = cli_parse_double("--elements", v, 1, 1000, "per row", &z))) return cli_fail("freq", st);
            if (z != floor(z)) return cli_usage_error("freq", "--elements %s: a whole number of rolling elements", v);
        } else if (cli_is(a, "--element-diameter")) {
            if ((st = cli_parse_double("--element-diameter", v, 0.01, 1e4, "mm", &d_mm))) return cli_fail("freq", st);
        } else if (cli_is(a, "--pitch-diameter")) {
            if ((st = cli_parse_double("--pitch-diameter", v, 0.01, 1e5, "mm", &dm_mm))) return cli_fail("freq", st);
        } else if (cli_is(a, "--train-speed")) {
            if ((st = cli_parse_double("--train-speed", v, 0.0, 1000.0, "km/h", &v_kmh))) return cli_fail("freq", st);
        } else if (cli_is(a, "--wheel-radius")) {
            if ((st = cli_parse_double("--wheel-radius", v, 0.05, 5.0, "m", &radius))) return cli_fail("freq", st);
        } else
            return cli_usage_error("freq", "unknown option '%s'", a);
        i++;
    }
    spall_bearing b;
    spall_orders ord;
    int use_orders = 0;
    int own = !isnan(z) || !isnan(d_mm) || !isnan(dm_mm);
    if (own && (geometry || orders))
        return cli_usage_error("freq", "--elements/--element-diameter/--pitch-diameter and %s both give the "
                                       "geometry: give one", geometry ? "--geometry" : "--orders");
    if (orders && (!isnan(alpha_deg) || outer_rpm != 0.0))
        return cli_usage_error("freq", "--orders are multiples of the shaft speed with the outer ring fixed: "
                                       "%s does not apply", !isnan(alpha_deg) ? "--contact-angle" : "--outer-rpm");
    int rc0 = cli_bearing_choice("freq", name, geometry, orders, catalogue, "6002", &b, &ord, &use_orders);
    if (rc0) return rc0;
    if (own) {
        if (isnan(z) || isnan(d_mm) || isnan(dm_mm))
            return cli_usage_error("freq", "your own geometry needs all of --elements, --element-diameter and "
                                           "--pitch-diameter (and --contact-angle when it is not 0)");
        if (d_mm >= dm_mm)
            return cli_usage_error("freq", "--element-diameter %g mm must be smaller than --pitch-diameter %g mm", d_mm,
                                   dm_mm);
        snprintf(b.name, sizeof b.name, "custom");
        snprintf(b.description, sizeof b.description, "user geometry: Z = %g, D = %g mm, d_m = %g mm", z, d_mm, dm_mm);
        b.z = (int)z;
        b.d = d_mm * 1e-3;
        b.dm = dm_mm * 1e-3;
        if (isnan(alpha_deg)) b.alpha = 0.0;
    }
    spall_freqs f;
    double alpha = isnan(alpha_deg) ? b.alpha : alpha_deg * M_PI / 180.0;
    if (!isnan(v_kmh) || !isnan(radius)) {
        if (isnan(v_kmh) || isnan(radius))
            return cli_usage_error("freq", "the railway form needs both --train-speed (km/h) and --wheel-radius (m)");
        if (!isnan(rpm)) return cli_usage_error("freq", "give either --rpm or --train-speed/--wheel-radius, not both");
        b.alpha = alpha;
        if (use_orders) {
            spall_orders_freqs(&ord, v_kmh / 3.6 / (2.0 * M_PI * radius), &f);
            st = SPALL_OK;
        } else
            st = spall_kinematics_railway(&b, v_kmh / 3.6, radius, &f);
    } else {
        if (isnan(rpm)) return cli_usage_error("freq", "--rpm is required (or --train-speed with --wheel-radius)");
        if (use_orders) {
            spall_orders_freqs(&ord, rpm / 60.0, &f);
            st = SPALL_OK;
        } else
            st = spall_kinematics(&b, rpm / 60.0, outer_rpm / 60.0, alpha, &f);
    }
    if (st) return cli_fail("freq", st);
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "bearing", b.name);
        if (geometry || orders) cJSON_AddStringToObject(o, "bearing_source", b.source);
        cli_json_num(o, "contact_angle_deg", alpha * 180.0 / M_PI);
        cli_json_num(o, "shaft_hz", f.shaft);
        cli_json_num(o, "outer_hz", f.outer);
        cli_json_num(o, "ftf_hz", f.ftf);
        cli_json_num(o, "bpfo_hz", f.bpfo);
        cli_json_num(o, "bpfi_hz", f.bpfi);
        cli_json_num(o, "bsf_hz", f.bsf);
        cli_json_num(o, "bsf2_hz", f.bsf2);
        if (!isnan(v_kmh)) {
            cli_json_num(o, "train_speed_kmh", v_kmh);
            cli_json_num(o, "wheel_radius_m", radius);
        }
        double fs = fabs(f.shaft - f.outer);
        if (fs > 0) {
            cJSON *ordj = cJSON_AddObjectToObject(o, "orders");
            cli_json_num(ordj, "ftf", f.ftf / fs);
            cli_json_num(ordj, "bpfo", f.bpfo / fs);
            cli_json_num(ordj, "bpfi", f.bpfi / fs);
            cli_json_num(ordj, "bsf", f.bsf / fs);
            cli_json_num(ordj, "bsf2", f.bsf2 / fs);
        }
        return cli_print_json(o);
    }
    printf("%s (%s), contact angle %.2f deg\n", b.name, b.description, alpha * 180.0 / M_PI);
    double fs = fabs(f.shaft - f.outer);
    printf("  %-34s %12s %10s\n", "frequency", "Hz", "x shaft");
    const struct { const char *n; double v; } rows[] = {
        {"shaft (inner ring) f_s", f.shaft}, {"cage FTF", f.ftf}, {"ball pass outer BPFO", f.bpfo},
        {"ball pass inner BPFI", f.bpfi}, {"element spin BSF", f.bsf}, {"element defect 2xBSF", f.bsf2}};
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
        printf("  %-34s %12.4f %10.5f\n", rows[i].n, rows[i].v, fs > 0 ? rows[i].v / fs : NAN);
    return 0;
}

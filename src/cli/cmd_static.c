/* spall static: quasi-static load distribution under radial and axial load. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "spall/quasistatic.h"

/* chosen: largest contact deflection accepted, as a fraction of the element diameter
 * (a 6002 at its static load rating C0 = 2.85 kN deflects about 0.8 % of D) */
#define STATIC_MAX_DEFLECTION_D 0.02

int cmd_static(int argc, char **argv)
{
    const char *name = "6002";
    spall_bearing b;
    double fr = 0, fa = 0, fr_angle = 0, clear = NAN, k = 0, phi1 = 0;
    int json = 0;
    spall_status st;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_is(a, "--json")) {
            json = 1;
            continue;
        }
        if (!v) return cli_usage_error("static", "option '%s' needs a value", a);
        if (cli_is(a, "--bearing"))
            name = v;
        else if (cli_is(a, "--radial")) {
            if ((st = cli_parse_double("--radial", v, 0, 1e9, "N", &fr))) return cli_fail("static", st);
        } else if (cli_is(a, "--axial")) {
            if ((st = cli_parse_double("--axial", v, 0, 1e9, "N", &fa))) return cli_fail("static", st);
        } else if (cli_is(a, "--load-angle")) {
            if ((st = cli_parse_double("--load-angle", v, -360, 360, "deg", &fr_angle))) return cli_fail("static", st);
        } else if (cli_is(a, "--clearance")) {
            if ((st = cli_parse_double("--clearance", v, -1000, 1000, "um", &clear))) return cli_fail("static", st);
        } else if (cli_is(a, "--stiffness")) {
            if ((st = cli_parse_double("--stiffness", v, 1, 1e16, "N/m^n", &k))) return cli_fail("static", st);
        } else if (cli_is(a, "--phase")) {
            if ((st = cli_parse_double("--phase", v, -360, 360, "deg", &phi1))) return cli_fail("static", st);
        } else
            return cli_usage_error("static", "unknown option '%s'", a);
        i++;
    }
    if (fr == 0 && fa == 0) return cli_usage_error("static", "give a load: --radial N and/or --axial N");
    if ((st = cli_bearing(name, &b))) return cli_fail("static", st);
    spall_quasistatic_input in;
    spall_quasistatic_init(&in, &b);
    in.fr = fr;
    in.fa = fa;
    in.fr_angle = fr_angle * M_PI / 180;
    in.phi1 = phi1 * M_PI / 180;
    if (!isnan(clear)) in.clearance = clear * 1e-6;
    if (k > 0) in.k = k;
    static spall_quasistatic_result r;
    if ((st = spall_quasistatic_solve(&b, &in, &r))) return cli_fail("static", st);
    /* Hertz theory and the rigid-ring model hold for contact deflections small against
     * the element (Harris & Kotzalas, Essential Concepts, ch. 6: elastic half-spaces); a
     * solution beyond STATIC_MAX_DEFLECTION_D of the element diameter is refused */
    double dmax = 0.0;
    for (int j = 0; j < r.count; j++) dmax = fmax(dmax, r.el[j].delta);
    if (!(dmax <= STATIC_MAX_DEFLECTION_D * b.d))
        return cli_fail("static", SPALL_ERROR(SPALL_ERANGE,
                        "the solution is outside the model's validity: the largest contact "
                        "deflection is %.4g um = %.3g %% of the element diameter D = %.4g mm "
                        "(at most %.0f %%: Hertz contact assumes deflections small against the "
                        "element); Q_max = %.4g N, ring displacement %.4g um: reduce --radial/"
                        "--axial or check --stiffness",
                        dmax * 1e6, 100 * dmax / b.d, b.d * 1e3, 100 * STATIC_MAX_DEFLECTION_D,
                        r.q_max, 1e6 * sqrt(r.x * r.x + r.y * r.y + r.z * r.z)));
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "bearing", b.name);
        cli_json_num(o, "radial_load_n", fr);
        cli_json_num(o, "axial_load_n", fa);
        cli_json_num(o, "clearance_m", r.clearance);
        cli_json_num(o, "k", r.k);
        cli_json_num(o, "exponent", r.n);
        cli_json_num(o, "x_m", r.x);
        cli_json_num(o, "y_m", r.y);
        cli_json_num(o, "z_m", r.z);
        cli_json_num(o, "q_max_n", r.q_max);
        cJSON_AddNumberToObject(o, "q_max_element", r.i_max + 1);
        cJSON_AddNumberToObject(o, "loaded_elements", r.n_loaded);
        cli_json_num(o, "load_zone_half_angle_deg", r.zone_half_angle * 180 / M_PI);
        cli_json_num(o, "stribeck_ratio_z_qmax_over_fr", fr > 0 ? b.z * r.q_max / fr : NAN);
        cJSON *els = cJSON_AddArrayToObject(o, "elements");
        for (int j = 0; j < r.count; j++) {
            cJSON *e = cJSON_CreateObject();
            cJSON_AddNumberToObject(e, "index", j + 1);
            cJSON_AddNumberToObject(e, "row", r.el[j].row);
            cli_json_num(e, "azimuth_deg", r.el[j].phi * 180 / M_PI);
            cli_json_num(e, "deflection_m", r.el[j].delta);
            cli_json_num(e, "load_n", r.el[j].q);
            cli_json_num(e, "contact_angle_deg", r.el[j].alpha * 180 / M_PI);
            cJSON_AddItemToArray(els, e);
        }
        return cli_print_json(o);
    }
    printf("%s under F_r = %g N (at %g deg), F_a = %g N, clearance %.4g um, K = %.5e (n = %.4g)\n",
           b.name, fr, fr_angle, fa, r.clearance * 1e6, r.k, r.n);
    printf("  inner-ring displacement: x = %.6g um, y = %.6g um, z = %.6g um\n", r.x * 1e6,
           r.y * 1e6, r.z * 1e6);
    printf("  largest element load Q_max = %.6g N (element %d); Z Q_max / F_r = %.4f\n", r.q_max,
           r.i_max + 1, fr > 0 ? b.z * r.q_max / fr : NAN);
    printf("  loaded elements %d of %d; load-zone half-angle %.2f deg\n", r.n_loaded, r.count,
           r.zone_half_angle * 180 / M_PI);
    printf("  %4s %4s %10s %14s %12s %10s\n", "el", "row", "az (deg)", "deflect (um)", "load (N)",
           "alpha (deg)");
    for (int j = 0; j < r.count; j++)
        printf("  %4d %4d %10.3f %14.6g %12.6g %10.4f\n", j + 1, r.el[j].row, r.el[j].phi * 180 / M_PI,
               r.el[j].delta * 1e6, r.el[j].q, r.el[j].alpha * 180 / M_PI);
    return 0;
}

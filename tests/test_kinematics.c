/* Characteristic frequencies against seed S0 Table 2, seed S2 Table 2, the CWRU 6205
 * multipliers, the seed S3 H7018C BPFI and the pure-rolling dwell identity
 * (Harris & Kotzalas 2006 ch. 8; Zhao et al. 2019; Ma et al. 2022; Niu et al. 2014; CWRU). */
#include <math.h>

#include "check.h"
#include "spall/kinematics.h"

#define PI 3.14159265358979323846

static spall_bearing get(const char *name)
{
    spall_bearing b;
    spall_status s = spall_catalogue_find(name, &b);
    CHECK_INT(name, SPALL_OK, s);
    return b;
}

static void test_s0(void)
{
    /* 12 000 rpm, f_s = 200 Hz, Z = 9, d_m = 23.5 mm (Zhao et al. 2019 Table 2) */
    spall_bearing b = get("6002");
    spall_freqs f;
    CHECK_INT("6002 at 200 Hz", SPALL_OK, spall_kinematics(&b, 200.0, 0.0, b.alpha, &f));
    /* D = 4.7625 mm row [V] */
    CHECK_VALUE("s0.ftf", f.ftf, "Hz");
    CHECK_VALUE("s0.bpfo", f.bpfo, "Hz");
    CHECK_VALUE("s0.bpfi", f.bpfi, "Hz");
    CHECK_VALUE("s0.bsf", f.bsf, "Hz");
    CHECK_CLOSE("FTF (D 4.7625)", 79.734, f.ftf, 1e-5);
    CHECK_CLOSE("BPFO (D 4.7625)", 717.606, f.bpfo, 1e-6);
    CHECK_CLOSE("BPFI (D 4.7625)", 1082.394, f.bpfi, 1e-6);
    CHECK_CLOSE("BSF (D 4.7625)", 473.17, f.bsf, 1e-5);
    CHECK_CLOSE("2 BSF (D 4.7625)", 946.35, f.bsf2, 1e-5);
    /* the seed's printed Table 2 (it used D = 4.760): the catalogue 6002 within 0.02 % */
    CHECK_CLOSE("seed S0 Table 2 BPFO 717.71 within 0.02 %", 717.71, f.bpfo, 2e-4);
    CHECK_CLOSE("seed S0 Table 2 BPFI 1082.30 within 0.02 %", 1082.30, f.bpfi, 2e-4);
    CHECK_CLOSE("seed S0 Table 2 cage 79.74 within 0.02 %", 79.74, f.ftf, 2e-4);
    CHECK_CLOSE("seed S0 Table 2 shaft 200", 200.0, f.shaft, 0.0);
    /* D = 4.760 mm row [V], reproducing the seed to its digits */
    b.d = 4.760e-3;
    spall_kinematics(&b, 200.0, 0.0, 0.0, &f);
    CHECK_VALUE("s0_d4760.ftf", f.ftf, "Hz");
    CHECK_VALUE("s0_d4760.bpfo", f.bpfo, "Hz");
    CHECK_VALUE("s0_d4760.bpfi", f.bpfi, "Hz");
    CHECK_CLOSE("FTF (D 4.760)", 79.745, f.ftf, 1e-5);
    CHECK_CLOSE("BPFO (D 4.760)", 717.702, f.bpfo, 1e-6);
    CHECK_CLOSE("BPFI (D 4.760)", 1082.298, f.bpfi, 1e-6);
    CHECK_CLOSE("BSF (D 4.760)", 473.44, f.bsf, 1e-5);
    CHECK_CLOSE("2 BSF (D 4.760)", 946.88, f.bsf2, 1e-5);
    CHECK_CLOSE("BPFO + BPFI = Z f_s", 1800.0, f.bpfo + f.bpfi, 1e-13);
}

static void test_s2(void)
{
    /* seed S2 Table 2 at 200 km/h with R = 0.46 m (Ma et al. 2022; R derived here) */
    spall_bearing b = get("s2-trb");
    spall_freqs f;
    CHECK_INT("railway 200 km/h", SPALL_OK, spall_kinematics_railway(&b, 200.0 / 3.6, 0.46, &f));
    CHECK_VALUE("s2.axle", f.shaft, "Hz");
    CHECK_VALUE("s2.crf", f.ftf, "Hz");
    CHECK_VALUE("s2.fcfo", f.bpfo, "Hz");
    CHECK_VALUE("s2.fcfi", f.bpfi, "Hz");
    CHECK_VALUE("s2.bsf", f.bsf, "Hz");
    CHECK_VALUE("s2.bsf2", f.bsf2, "Hz");
    CHECK_CLOSE("ARF (axle) 19.22 [S]", 19.22, f.shaft, 2e-4);
    CHECK_CLOSE("axle 19.2216 [V]", 19.2216, f.shaft, 5e-6);
    CHECK_CLOSE("CRF 8.255", 8.255, f.ftf, 1e-4);
    CHECK_CLOSE("FCFO 140.34", 140.34, f.bpfo, 5e-5);
    CHECK_CLOSE("FCFO 140.336 [V]", 140.336, f.bpfo, 5e-6);
    CHECK_CLOSE("FCFI 186.43", 186.43, f.bpfi, 5e-5);
    CHECK_CLOSE("FCFI 186.432 [V]", 186.432, f.bpfi, 5e-6);
    CHECK_CLOSE("BSF 65.76", 65.76, f.bsf, 5e-5);
    CHECK_CLOSE("2 BSF 131.52 (Table 3 roller fault)", 131.52, f.bsf2, 5e-5);
    /* 300 km/h [V] */
    spall_kinematics_railway(&b, 300.0 / 3.6, 0.46, &f);
    CHECK_CLOSE("300 km/h axle", 28.832, f.shaft, 2e-5);
    CHECK_CLOSE("300 km/h FTF", 12.383, f.ftf, 5e-5);
    CHECK_CLOSE("300 km/h BPFO", 210.50, f.bpfo, 3e-5);
    CHECK_CLOSE("300 km/h BPFI", 279.65, f.bpfi, 3e-5);
    CHECK_CLOSE("300 km/h BSF", 98.64, f.bsf, 5e-5);
    /* the inner-race angle gives FCFO = 140.18 instead (why the seed used alpha_o) */
    spall_kinematics(&b, 200.0 / 3.6 / (2 * PI * 0.46), 0.0, b.alpha_i, &f);
    CHECK_VALUE("s2.fcfo_alpha_i", f.bpfo, "Hz");
    CHECK_CLOSE("FCFO with alpha_i = 7.5 deg", 140.18, f.bpfo, 5e-5);
}

static void test_cwru_h7018c(void)
{
    /* CWRU 6205-2RS JEM in multiples of shaft speed */
    spall_bearing b = get("cwru");
    spall_freqs f;
    spall_kinematics(&b, 1.0, 0.0, 0.0, &f);
    CHECK_VALUE("cwru.ftf", f.ftf, "");
    CHECK_VALUE("cwru.bpfo", f.bpfo, "");
    CHECK_VALUE("cwru.bpfi", f.bpfi, "");
    CHECK_VALUE("cwru.bsf", f.bsf, "");
    CHECK_VALUE("cwru.bsf2", f.bsf2, "");
    CHECK_CLOSE("CWRU FTF x", 0.39831, f.ftf, 2e-5);
    CHECK_CLOSE("CWRU BPFO x", 3.58478, f.bpfo, 2e-6);
    CHECK_CLOSE("CWRU BPFI x", 5.41522, f.bpfi, 2e-6);
    CHECK_CLOSE("CWRU BSF x", 2.35675, f.bsf, 5e-6);
    CHECK_CLOSE("CWRU 2 BSF x = published 4.7135", 4.7135, f.bsf2, 2e-5);
    /* H7018C at 6000 rpm, alpha = 15 deg (inferred geometry) */
    b = get("h7018c");
    spall_kinematics(&b, 100.0, 0.0, b.alpha, &f);
    CHECK_VALUE("h7018c.bpfi", f.bpfi, "Hz");
    CHECK_CLOSE("H7018C BPFI 1473.9 Hz [S3]", 1473.9, f.bpfi, 5e-5);
    CHECK_CLOSE("H7018C BPFI 1473.89 [V]", 1473.89, f.bpfi, 5e-6);
    CHECK_CLOSE("H7018C BPFO 1226.11", 1226.11, f.bpfo, 5e-6);
    CHECK_CLOSE("H7018C FTF 45.41", 45.41, f.ftf, 1e-4);
    CHECK_CLOSE("H7018C BSF 521.8", 521.8, f.bsf, 1e-4);
}

static void test_identities(void)
{
    /* pure-rolling dwell identity (derived here): a ball crosses a W = 2 mm defect in the same
     * time on either race, t = 2W(D_i+D_e)/(omega_i D_i D_e) = 0.2825 ms for S0 at 12 000 rpm. */
    spall_bearing b = get("6002");
    spall_freqs f;
    spall_kinematics(&b, 200.0, 0.0, 0.0, &f);
    double W = 2e-3, Di = b.dm - b.d, De = b.dm + b.d;
    double wi = 2 * PI * 200.0, wc = 2 * PI * f.ftf;
    double t_inner = (2 * W / Di) / (wi - wc), t_outer = (2 * W / De) / wc;
    CHECK_VALUE("dwell_ms", t_inner * 1e3, "ms");
    CHECK_CLOSE("dwell on the inner race (ms)", 0.2825, t_inner * 1e3, 2e-4);
    CHECK_CLOSE("dwell on the outer race (ms)", 0.2825, t_outer * 1e3, 2e-4);
    CHECK_CLOSE("dwell inner = outer (pure rolling)", t_outer, t_inner, 1e-13);
    CHECK_CLOSE("closed form 2W(Di+De)/(wi Di De)", 2 * W * (Di + De) / (wi * Di * De), t_inner,
                1e-13);
    /* only relative ring speed matters: (f + g, g) gives the same BPFO, BPFI, BSF as (f, 0) and
     * the cage turns g faster */
    spall_freqs g;
    spall_kinematics(&b, 200.0 + 37.85, 37.85, 0.0, &g);
    CHECK_CLOSE("BPFO invariant under common rotation", f.bpfo, g.bpfo, 1e-13);
    CHECK_CLOSE("BPFI invariant under common rotation", f.bpfi, g.bpfi, 1e-13);
    CHECK_CLOSE("BSF invariant under common rotation", f.bsf, g.bsf, 1e-13);
    CHECK_CLOSE("cage shifted by the common rotation", f.ftf + 37.85, g.ftf, 1e-13);
    /* rotating outer ring, fixed inner: FTF = f (1 + gamma)/2, BPFO = Z f (1 - gamma)/2 */
    double gam = b.d / b.dm;
    spall_kinematics(&b, 0.0, 50.0, 0.0, &g);
    CHECK_CLOSE("outer rotating: FTF", 25.0 * (1 + gam), g.ftf, 1e-13);
    CHECK_CLOSE("outer rotating: BPFO", 9 * 25.0 * (1 - gam), g.bpfo, 1e-13);
    CHECK_CLOSE("outer rotating: BPFI", 9 * 25.0 * (1 + gam), g.bpfi, 1e-13);
    CHECK_INT("alpha = 90 deg rejected", SPALL_ERANGE,
              spall_kinematics(&b, 200.0, 0.0, PI / 2, &g));
    CHECK_CONTAINS("message names the range", spall_last_error(), "[0, 90)");
    CHECK_INT("wheel radius 0 rejected", SPALL_ERANGE, spall_kinematics_railway(&b, 10.0, 0.0, &g));
}

int main(void)
{
    test_s0();
    test_s2();
    test_cwru_h7018c();
    test_identities();
    return check_summary();
}

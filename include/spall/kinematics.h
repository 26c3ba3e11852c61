/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: characteristic (pure-rolling) frequencies of a rolling-element bearing.
 * Reference: Harris & Kotzalas (2006) ch. 8. */
#ifndef SPALL_KINEMATICS_H
#define SPALL_KINEMATICS_H

#include "bearing.h"

#ifdef __cplusplus
extern "C" {
#endif

/* All in Hz. */
typedef struct spall_freqs {
    double shaft; /* inner-ring (shaft) rotation frequency f_i                */
    double outer; /* outer-ring rotation frequency f_o                        */
    double ftf;   /* cage / fundamental train frequency                       */
    double bpfo;  /* ball-pass frequency, outer race (= varying compliance)   */
    double bpfi;  /* ball-pass frequency, inner race                          */
    double bsf;   /* element spin frequency relative to the cage              */
    double bsf2;  /* 2 x BSF: impact rate of an element defect                */
} spall_freqs;

/* Frequencies for inner ring at f_inner Hz and outer ring at f_outer Hz (either may be
 * zero) and contact angle alpha (rad; pass b->alpha for the nominal one). */
SPALL_API spall_status spall_kinematics(const spall_bearing *b, double f_inner, double f_outer,
                                        double alpha, spall_freqs *out);

/* Railway form: axle frequency from train speed v (m/s) and wheel radius r (m),
 * f_s = v / (2 pi r), inner ring rotating with the axle, outer ring fixed. */
SPALL_API spall_status spall_kinematics_railway(const spall_bearing *b, double v, double r,
                                                spall_freqs *out);

#ifdef __cplusplus
}
#endif

#endif

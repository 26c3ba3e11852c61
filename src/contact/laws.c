/* spall: the registry of contact laws, chosen by name (one const table feeds lookup, --help
 * and listing: docs/architecture.md, "Registries"), and the per-bearing stiffness / load
 * convenience functions. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "spall/contact.h"

#define PI 3.14159265358979323846

/* Point-contact laws: both races from spall_point_contact_init, combined with n = 3/2. */
static spall_status point_law(const spall_bearing *b, double alpha, spall_ellipticity m,
                              const char *name, spall_contact_stiffness *out)
{
    if (!spall_bearing_is_ball(b))
        return SPALL_ERROR(SPALL_EINVAL,
                           "contact law \"%s\" is for ball bearings; bearing %s is a %s bearing "
                           "(use \"palmgren\" or \"trb-row\")",
                           name, b->name, spall_bearing_kind_str(b->kind));
    spall_contact_stiffness s;
    memset(&s, 0, sizeof s);
    s.law = name;
    s.line = 0;
    s.n = 1.5;
    s.alpha = alpha;
    spall_status st = spall_point_contact_init(b->d, b->dm, alpha, b->fi, SPALL_RACE_INNER,
                                               &b->element, &b->ring, m, &s.inner);
    if (st) return st;
    st = spall_point_contact_init(b->d, b->dm, alpha, b->fo, SPALL_RACE_OUTER, &b->element,
                                  &b->ring, m, &s.outer);
    if (st) return st;
    s.k_i = s.inner.k;
    s.k_o = s.outer.k;
    s.k = spall_contact_combine(s.k_i, s.k_o, s.n);
    s.e_star = s.inner.e_star;
    s.rx_i = s.inner.rx;
    s.rx_o = s.outer.rx;
    s.c_i = 1.0;
    s.c_f = 0.0;
    s.cos_io = 1.0;
    *out = s;
    return SPALL_OK;
}

static spall_status law_hertz(const spall_bearing *b, double alpha, spall_contact_stiffness *out)
{
    return point_law(b, alpha, SPALL_ELLIPTICITY_EXACT, "hertz", out);
}

static spall_status law_hb83(const spall_bearing *b, double alpha, spall_contact_stiffness *out)
{
    return point_law(b, alpha, SPALL_ELLIPTICITY_HB83, "hamrock-brewe-1983", out);
}

static spall_status law_bh77(const spall_bearing *b, double alpha, spall_contact_stiffness *out)
{
    return point_law(b, alpha, SPALL_ELLIPTICITY_BH77, "brewe-hamrock-1977", out);
}

static void line_common(const spall_bearing *b, double alpha_o, double alpha_i, const char *name,
                        spall_contact_stiffness *s)
{
    memset(s, 0, sizeof *s);
    s->law = name;
    s->line = 1;
    s->n = 10.0 / 9.0;
    s->alpha = alpha_o;
    s->length = b->length;
    s->rx_i = 0.5 * b->d * (1.0 - b->d * cos(alpha_i) / b->dm);
    s->rx_o = 0.5 * b->d * (1.0 + b->d * cos(alpha_o) / b->dm);
    s->e_star = spall_reduced_modulus(&b->element, &b->ring);
    s->k_i = s->k_o = spall_palmgren_k(b->length);
    s->c_i = 1.0;
    s->c_f = 0.0;
    s->cos_io = 1.0;
}

/* Palmgren per contact, inner and outer in series: K = K_l 2^(-10/9). */
static spall_status law_palmgren(const spall_bearing *b, double alpha, spall_contact_stiffness *out)
{
    if (spall_bearing_is_ball(b))
        return SPALL_ERROR(SPALL_EINVAL,
                           "contact law \"palmgren\" is for roller bearings; bearing %s is a %s "
                           "bearing (use \"hertz\")",
                           b->name, spall_bearing_kind_str(b->kind));
    double ai = b->kind == SPALL_BEARING_TAPERED_ROLLER ? b->alpha_i : alpha;
    line_common(b, alpha, ai, "palmgren", out);
    out->k = spall_contact_combine(out->k_i, out->k_o, out->n);
    return SPALL_OK;
}

/* Seed S2 tapered row: k = K_ne along the outer-race normal (Ma et al. 2022). */
static spall_status law_trb(const spall_bearing *b, double alpha, spall_contact_stiffness *out)
{
    if (b->kind != SPALL_BEARING_TAPERED_ROLLER)
        return SPALL_ERROR(
            SPALL_EINVAL,
            "contact law \"trb-row\" is for tapered roller bearings; bearing %s is a "
            "%s bearing",
            b->name, spall_bearing_kind_str(b->kind));
    spall_trb_row row;
    spall_status st = spall_trb_row_constant(alpha, b->alpha_i, b->alpha_f, b->length, &row);
    if (st) return st;
    line_common(b, alpha, b->alpha_i, "trb-row", out);
    out->k = row.k_ne;
    out->c_i = row.c_i;
    out->c_f = row.c_f;
    out->cos_io = cos(alpha - b->alpha_i);
    return SPALL_OK;
}

static const spall_contact_law laws[] = {
    {"hertz", "Hertz point contact, ellipticity solved exactly (GSL elliptic integrals, Brent)",
     1.5, 0, law_hertz},
    {"hamrock-brewe-1983", "Hertz point contact with the Hamrock & Brewe (1983) closed forms", 1.5,
     0, law_hb83},
    {"brewe-hamrock-1977", "Hertz point contact with the Brewe & Hamrock (1977) closed forms", 1.5,
     0, law_bh77},
    {"palmgren", "Palmgren line contact, delta = 3.84e-5 Q^0.9 / l^0.8 (mm, N) per race",
     10.0 / 9.0, 1, law_palmgren},
    {"trb-row",
     "seed S2 tapered-roller row: Palmgren with the roller force balance, along the "
     "outer-race normal",
     10.0 / 9.0, 1, law_trb},
};
#define NLAWS (sizeof laws / sizeof laws[0])

size_t spall_contact_law_count(void)
{
    return NLAWS;
}

const spall_contact_law *spall_contact_law_get(size_t i)
{
    return i < NLAWS ? &laws[i] : NULL;
}

spall_status spall_contact_law_find(const char *name, const spall_contact_law **out)
{
    if (!name || !out) return SPALL_ERROR(SPALL_EINVAL, "contact law lookup: NULL argument");
    for (size_t i = 0; i < NLAWS; i++) {
        if (strcasecmp(name, laws[i].name) == 0) {
            *out = &laws[i];
            return SPALL_OK;
        }
    }
    char all[256] = "";
    for (size_t i = 0; i < NLAWS; i++) {
        size_t l = strlen(all);
        snprintf(all + l, sizeof all - l, "%s%s", i ? ", " : "", laws[i].name);
    }
    return SPALL_ERROR(SPALL_ENOTFOUND, "contact law \"%s\" unknown: valid laws are %s", name, all);
}

const char *spall_contact_law_default(const spall_bearing *b)
{
    if (spall_bearing_is_ball(b)) return "hertz";
    return b->kind == SPALL_BEARING_TAPERED_ROLLER ? "trb-row" : "palmgren";
}

spall_status spall_contact_stiffness_compute(const spall_bearing *b, const char *law, double alpha,
                                             spall_contact_stiffness *out)
{
    if (!b || !out) return SPALL_ERROR(SPALL_EINVAL, "contact stiffness: NULL argument");
    spall_status st = spall_bearing_validate(b);
    if (st) return st;
    if (!(alpha >= 0.0 && alpha < PI / 2))
        return SPALL_ERROR(SPALL_ERANGE,
                           "contact stiffness: contact angle %g deg: must be in [0, 90) deg",
                           alpha * 180.0 / PI);
    const spall_contact_law *l = NULL;
    st = spall_contact_law_find(law ? law : spall_contact_law_default(b), &l);
    if (st) return st;
    return l->stiffness(b, alpha, out);
}

/* Line contact at load q: a = l/2, Hertz half-width b = sqrt(4 w R/(pi E*)) with w = q/l and
 * p_max = 2 w/(pi b) (Johnson, Contact Mechanics, eq. 4.45), delta from Palmgren. */
static void line_state(double q, double length, double rx, double e_star, spall_contact_state *st)
{
    double w = q / length;
    st->q = q;
    st->a = 0.5 * length;
    st->b = sqrt(4.0 * w * rx / (PI * e_star));
    st->p_max = q > 0.0 ? 2.0 * w / (PI * st->b) : 0.0;
    st->delta = spall_palmgren_deflection(q, length);
}

spall_status spall_contact_stiffness_load(const spall_contact_stiffness *s, double q,
                                          spall_contact_load *out)
{
    if (!s || !out) return SPALL_ERROR(SPALL_EINVAL, "contact load: NULL argument");
    if (!(q >= 0.0) || !isfinite(q))
        return SPALL_ERROR(SPALL_ERANGE, "contact load Q = %g N: must be a finite value >= 0", q);
    out->q = q;
    if (!s->line) {
        spall_status st = spall_point_contact_load(&s->inner, q, &out->inner);
        if (st) return st;
        st = spall_point_contact_load(&s->outer, q, &out->outer);
        if (st) return st;
        out->delta = out->inner.delta + out->outer.delta;
        return SPALL_OK;
    }
    line_state(s->c_i * q, s->length, s->rx_i, s->e_star, &out->inner);
    line_state(q, s->length, s->rx_o, s->e_star, &out->outer);
    out->delta = out->outer.delta + out->inner.delta * s->cos_io;
    return SPALL_OK;
}

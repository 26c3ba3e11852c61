/* spall: the HTML report page (include/spall/report.h).
 *
 * Items are appended to a body buffer as escaped HTML as they come; a figure leaves a
 * placeholder (control character 0x01, its index, 0x01; escaped text can never contain
 * 0x01) that spall_report_write() replaces with the <figure> once it can check, next to
 * the output path, which files exist. The page is one file: inline CSS, no external
 * resources, and a five-line inline script that records on <body> whether every image
 * loaded (data-images="ok", data-images-loaded="k/n"), which tests read back through
 * headless Chromium. A figure with a plot (spall_report_figure_plot) also gets its data as
 * JSON with float32 base64 arrays; a page with any plot then inlines uPlot (with its MIT
 * licence) and src/report/viewer.js, which draw the plots above the static pictures. A page
 * without scripts (spall_report_set_scripts, --no-js) has no <script> element at all. */
#include "spall/report.h"
#include "spall/plot.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "spall/io.h"
#include "spall/plot.h"
#include "spall/version.h"

/* The page's scripts and styles, embedded at build time by cmake/embed_text.cmake from
 * third_party/uplot/ (uPlot, MIT licence) and src/report/viewer.js, viewer.css. */
#define SPALL_UPLOT_VERSION "1.6.32"
extern const unsigned char spall_asset_uplot_js[], spall_asset_uplot_css[],
    spall_asset_uplot_licence[], spall_asset_viewer_js[], spall_asset_viewer_css[];
extern const size_t spall_asset_uplot_js_len, spall_asset_uplot_css_len,
    spall_asset_uplot_licence_len, spall_asset_viewer_js_len, spall_asset_viewer_css_len;

/* ---- a growing string ---- */

typedef struct sbuf {
    char *s;
    size_t len, cap;
    int failed;
} sbuf;

static void sb_add(sbuf *b, const char *p, size_t n)
{
    if (b->failed) return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *s = realloc(b->s, cap);
        if (!s) {
            b->failed = 1;
            return;
        }
        b->s = s;
        b->cap = cap;
    }
    memcpy(b->s + b->len, p, n);
    b->len += n;
    b->s[b->len] = '\0';
}

static void sb_puts(sbuf *b, const char *p)
{
    sb_add(b, p, strlen(p));
}

static void sb_vprintf(sbuf *b, const char *fmt, va_list ap)
{
    char tmp[1024];
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(tmp, sizeof tmp, fmt, aq);
    va_end(aq);
    if (n < 0) {
        b->failed = 1;
        return;
    }
    if ((size_t)n < sizeof tmp) {
        sb_add(b, tmp, (size_t)n);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        b->failed = 1;
        return;
    }
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    sb_add(b, big, (size_t)n);
    free(big);
}

static void sb_printf(sbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void sb_printf(sbuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    sb_vprintf(b, fmt, ap);
    va_end(ap);
}

/* HTML-escape text: & < > " ' become entities; control characters other than tab, newline
 * and carriage return are dropped (they are not allowed in HTML text); other bytes (UTF-8)
 * pass through. */
static void sb_esc(sbuf *b, const char *p)
{
    if (!p) return;
    for (; *p; p++) {
        unsigned char c = (unsigned char)*p;
        switch (c) {
        case '&':
            sb_puts(b, "&amp;");
            break;
        case '<':
            sb_puts(b, "&lt;");
            break;
        case '>':
            sb_puts(b, "&gt;");
            break;
        case '"':
            sb_puts(b, "&quot;");
            break;
        case '\'':
            sb_puts(b, "&#39;");
            break;
        default:
            if (c < 0x20 && c != '\n' && c != '\t' && c != '\r') break;
            if (c == 0x7f) break;
            sb_add(b, p, 1);
        }
    }
}

/* A relative URL from a file path: bytes outside the unreserved set (RFC 3986 2.3) and
 * '/' are percent-encoded, so spaces, '#', '?' and non-ASCII names work from file://. */
static void sb_url(sbuf *b, const char *p)
{
    static const char hex[] = "0123456789ABCDEF";
    for (; *p; p++) {
        unsigned char c = (unsigned char)*p;
        if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
            c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
            sb_add(b, p, 1);
        } else {
            char e[3] = {'%', hex[c >> 4], hex[c & 15]};
            sb_add(b, e, 3);
        }
    }
}

/* ---- the report object ---- */

typedef struct report_fig {
    char *base;
    char *caption;
    unsigned formats;
    char *plot; /* owned: the interactive plot's JSON (spall_report_figure_plot), or NULL */
} report_fig;

struct spall_report {
    char *title;
    sbuf body;
    char **headings; /* owned */
    size_t nheadings, capheadings;
    report_fig *figs; /* owned */
    size_t nfigs, capfigs;
    int in_section, in_kv;
    int no_scripts; /* spall_report_set_scripts(r, 0): no <script> in the page */
};

static char *dupstr(const char *s)
{
    size_t n = strlen(s ? s : "");
    char *d = malloc(n + 1);
    if (d) memcpy(d, s ? s : "", n + 1);
    return d;
}

spall_status spall_report_create(const char *title, spall_report **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "report: out is NULL");
    *out = NULL;
    spall_report *r = calloc(1, sizeof *r);
    if (!r) return SPALL_ERROR(SPALL_ENOMEM, "report: %zu bytes", sizeof *r);
    r->title = dupstr(title && title[0] ? title : "spall report");
    if (!r->title) {
        free(r);
        return SPALL_ERROR(SPALL_ENOMEM, "report: title");
    }
    *out = r;
    return SPALL_OK;
}

void spall_report_free(spall_report *r)
{
    if (!r) return;
    free(r->title);
    free(r->body.s);
    for (size_t i = 0; i < r->nheadings; i++)
        free(r->headings[i]);
    free(r->headings);
    for (size_t i = 0; i < r->nfigs; i++) {
        free(r->figs[i].base);
        free(r->figs[i].caption);
        free(r->figs[i].plot);
    }
    free(r->figs);
    free(r);
}

void spall_report_set_scripts(spall_report *r, int on)
{
    if (r) r->no_scripts = !on;
}

static spall_status status_of(const spall_report *r, const char *what)
{
    if (r->body.failed) return SPALL_ERROR(SPALL_ENOMEM, "report: out of memory adding %s", what);
    return SPALL_OK;
}

static void close_kv(spall_report *r)
{
    if (r->in_kv) sb_puts(&r->body, "</tbody></table>\n");
    r->in_kv = 0;
}

#define REPORT_CHECK(r, what)                                                                      \
    do {                                                                                           \
        if (!(r)) return SPALL_ERROR(SPALL_EINVAL, "report %s: report is NULL", (what));           \
    } while (0)

spall_status spall_report_section(spall_report *r, const char *heading)
{
    REPORT_CHECK(r, "section");
    close_kv(r);
    if (r->in_section) sb_puts(&r->body, "</section>\n");
    if (r->nheadings == r->capheadings) {
        size_t cap = r->capheadings ? 2 * r->capheadings : 16;
        char **h = realloc(r->headings, cap * sizeof *h);
        if (!h) return SPALL_ERROR(SPALL_ENOMEM, "report section: %zu headings", cap);
        r->headings = h;
        r->capheadings = cap;
    }
    char *h = dupstr(heading);
    if (!h) return SPALL_ERROR(SPALL_ENOMEM, "report section heading");
    r->headings[r->nheadings++] = h;
    sb_printf(&r->body, "<section id=\"s%zu\">\n<h2>", r->nheadings);
    sb_esc(&r->body, heading);
    sb_puts(&r->body, "</h2>\n");
    r->in_section = 1;
    return status_of(r, "a section");
}

spall_status spall_report_paragraph(spall_report *r, const char *text)
{
    REPORT_CHECK(r, "paragraph");
    close_kv(r);
    sb_puts(&r->body, "<p>");
    sb_esc(&r->body, text);
    sb_puts(&r->body, "</p>\n");
    return status_of(r, "a paragraph");
}

spall_status spall_report_kv(spall_report *r, const char *key, const char *value)
{
    REPORT_CHECK(r, "key/value");
    if (!r->in_kv) sb_puts(&r->body, "<table class=\"kv\"><tbody>\n");
    r->in_kv = 1;
    sb_puts(&r->body, "<tr><th scope=\"row\">");
    sb_esc(&r->body, key);
    sb_puts(&r->body, "</th><td>");
    sb_esc(&r->body, value);
    sb_puts(&r->body, "</td></tr>\n");
    return status_of(r, "a key/value row");
}

spall_status spall_report_kvf(spall_report *r, const char *key, const char *fmt, ...)
{
    REPORT_CHECK(r, "key/value");
    if (!fmt)
        return SPALL_ERROR(SPALL_EINVAL, "report key/value \"%s\": format is NULL", key ? key : "");
    sbuf v = {0};
    va_list ap;
    va_start(ap, fmt);
    sb_vprintf(&v, fmt, ap);
    va_end(ap);
    if (v.failed) {
        free(v.s);
        return SPALL_ERROR(SPALL_ENOMEM, "report key/value \"%s\"", key ? key : "");
    }
    spall_status st = spall_report_kv(r, key, v.s ? v.s : "");
    free(v.s);
    return st;
}

spall_status spall_report_table(spall_report *r, const char *caption, size_t nrows, size_t ncols,
                                const char *const *cells, int header)
{
    REPORT_CHECK(r, "table");
    if (nrows == 0 || ncols == 0 || !cells)
        return SPALL_ERROR(SPALL_EINVAL,
                           "report table \"%s\": %zu x %zu cells: need at least 1 x 1",
                           caption ? caption : "", nrows, ncols);
    close_kv(r);
    sb_puts(&r->body, "<table class=\"grid\">\n");
    if (caption) {
        sb_puts(&r->body, "<caption>");
        sb_esc(&r->body, caption);
        sb_puts(&r->body, "</caption>\n");
    }
    for (size_t i = 0; i < nrows; i++) {
        int head = header && i == 0;
        if (i == 0 && head) sb_puts(&r->body, "<thead>");
        if ((i == 0 && !head) || (i == 1 && header)) sb_puts(&r->body, "<tbody>\n");
        sb_puts(&r->body, "<tr>");
        for (size_t j = 0; j < ncols; j++) {
            sb_puts(&r->body, head ? "<th scope=\"col\">" : "<td>");
            sb_esc(&r->body, cells[i * ncols + j]);
            sb_puts(&r->body, head ? "</th>" : "</td>");
        }
        sb_puts(&r->body, "</tr>\n");
        if (head) sb_puts(&r->body, "</thead>\n");
    }
    if (!(header && nrows == 1)) sb_puts(&r->body, "</tbody>");
    sb_puts(&r->body, "</table>\n");
    return status_of(r, "a table");
}

spall_status spall_report_pre(spall_report *r, const char *caption, const char *text)
{
    REPORT_CHECK(r, "preformatted text");
    close_kv(r);
    if (caption) {
        sb_puts(&r->body, "<p class=\"precap\">");
        sb_esc(&r->body, caption);
        sb_puts(&r->body, "</p>\n");
    }
    sb_puts(&r->body, "<pre>");
    sb_esc(&r->body, text);
    sb_puts(&r->body, "</pre>\n");
    return status_of(r, "preformatted text");
}

spall_status spall_report_note(spall_report *r, spall_report_note_kind kind, const char *text)
{
    REPORT_CHECK(r, "note");
    static const char *const cls[3] = {"note", "warning", "verdict"};
    static const char *const lead[3] = {"Note", "Warning", "Verdict"};
    if ((int)kind < 0 || (int)kind > 2)
        return SPALL_ERROR(SPALL_EINVAL,
                           "report note: kind = %d: use SPALL_NOTE_INFO, _WARNING or _VERDICT",
                           (int)kind);
    close_kv(r);
    sb_printf(&r->body, "<div class=\"%s\"><strong>%s:</strong> ", cls[kind], lead[kind]);
    sb_esc(&r->body, text);
    sb_puts(&r->body, "</div>\n");
    return status_of(r, "a note");
}

spall_status spall_report_figure(spall_report *r, const char *base, unsigned formats,
                                 const char *caption)
{
    REPORT_CHECK(r, "figure");
    if (!base || !base[0])
        return SPALL_ERROR(SPALL_EINVAL, "report figure \"%s\": base path is empty",
                           caption ? caption : "");
    if (!(formats & (SPALL_PLOT_PNG | SPALL_PLOT_SVG)))
        return SPALL_ERROR(SPALL_EINVAL,
                           "report figure %s: formats = 0x%x: a page can show PNG or SVG; include "
                           "SPALL_PLOT_PNG or _SVG",
                           base, formats);
    close_kv(r);
    if (r->nfigs == r->capfigs) {
        size_t cap = r->capfigs ? 2 * r->capfigs : 16;
        report_fig *f = realloc(r->figs, cap * sizeof *f);
        if (!f) return SPALL_ERROR(SPALL_ENOMEM, "report figure: %zu figures", cap);
        r->figs = f;
        r->capfigs = cap;
    }
    report_fig *f = &r->figs[r->nfigs];
    f->base = dupstr(base);
    f->caption = dupstr(caption ? caption : "");
    f->formats = formats;
    f->plot = NULL;
    if (!f->base || !f->caption) {
        free(f->base);
        free(f->caption);
        return SPALL_ERROR(SPALL_ENOMEM, "report figure %s", base);
    }
    sb_printf(&r->body, "\x01%zu\x01", r->nfigs);
    r->nfigs++;
    return status_of(r, "a figure");
}

/* ---- interactive plots: JSON with float32 arrays in base64 ---- */

/* A JSON string; '<', '>' and '&' are written as \u escapes so that the text can never
 * close the inline <script> that holds it. */
static void sb_jstr(sbuf *b, const char *p)
{
    static const char hex[] = "0123456789abcdef";
    sb_puts(b, "\"");
    for (; p && *p; p++) {
        unsigned char c = (unsigned char)*p;
        if (c == '"' || c == '\\') {
            char e[2] = {'\\', (char)c};
            sb_add(b, e, 2);
        } else if (c < 0x20 || c == '<' || c == '>' || c == '&' || c == 0x7f) {
            char e[6] = {'\\', 'u', '0', '0', hex[c >> 4], hex[c & 15]};
            sb_add(b, e, 6);
        } else {
            sb_add(b, p, 1);
        }
    }
    sb_puts(b, "\"");
}

/* A JSON number (17 significant digits: the double round-trips); null when not finite. */
static void sb_jnum(sbuf *b, double v)
{
    if (isfinite(v))
        sb_printf(b, "%.17g", v);
    else
        sb_puts(b, "null");
}

/* n values as little-endian IEEE-754 float32, base64-encoded (RFC 4648 section 4), in
 * quotes. get(i) reads value i. */
static void sb_f32_b64(sbuf *b, size_t n, double (*get)(const void *, size_t), const void *src)
{
    static const char tab[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned char q[3];
    size_t nq = 0;
    char o[4];
    sb_puts(b, "\"");
    for (size_t i = 0; i < n; i++) {
        float f = (float)get(src, i);
        uint32_t u;
        memcpy(&u, &f, 4);
        for (int k = 0; k < 4; k++) {
            q[nq++] = (unsigned char)(u >> (8 * k));
            if (nq == 3) {
                o[0] = tab[q[0] >> 2];
                o[1] = tab[((q[0] & 3) << 4) | (q[1] >> 4)];
                o[2] = tab[((q[1] & 15) << 2) | (q[2] >> 6)];
                o[3] = tab[q[2] & 63];
                sb_add(b, o, 4);
                nq = 0;
            }
        }
    }
    if (nq) {
        if (nq == 1) q[1] = 0;
        q[2] = 0;
        o[0] = tab[q[0] >> 2];
        o[1] = tab[((q[0] & 3) << 4) | (q[1] >> 4)];
        o[2] = nq == 2 ? tab[(q[1] & 15) << 2] : '=';
        o[3] = '=';
        sb_add(b, o, 4);
    }
    sb_puts(b, "\"");
}

static double get_dbl(const void *p, size_t i)
{
    return ((const double *)p)[i];
}

static double get_size(const void *p, size_t i)
{
    return (double)((const size_t *)p)[i];
}

static double get_flt(const void *p, size_t i)
{
    return (double)((const float *)p)[i];
}

/* A JSON array of n numbers read by get. */
static void sb_jarr(sbuf *b, size_t n, double (*get)(const void *, size_t), const void *src)
{
    sb_puts(b, "[");
    for (size_t i = 0; i < n; i++) {
        if (i) sb_puts(b, ",");
        sb_jnum(b, get(src, i));
    }
    sb_puts(b, "]");
}

/* The sweep spectra of a points plot (spec_*): all groups' values as one float32 base64
 * string. Within SPALL_REPORT_SPECTRUM_BUDGET values in all, every bin; beyond it, each
 * group longer than 2 cols bins becomes cols columns of w adjacent bins, each written as
 * its minimum and maximum in the order they occur (the viewer puts them at the column's
 * first and last bin), cols = budget / (2 ngroups), at least 64. */
static void spectra_json(const spall_report_plot *p, sbuf *b)
{
    size_t total = 0, ng = p->ngroups;
    for (size_t g = 0; g < ng; g++)
        total += p->spec_n[g];
    size_t cols = (size_t)-1;
    if (total > SPALL_REPORT_SPECTRUM_BUDGET) {
        cols = SPALL_REPORT_SPECTRUM_BUDGET / (2 * ng);
        if (cols < 64) cols = 64;
    }
    size_t *w = calloc(ng ? ng : 1, sizeof *w), m = 0;
    float *v = NULL;
    if (!w) {
        b->failed = 1;
        return;
    }
    for (size_t g = 0; g < ng; g++) {
        size_t n = p->spec_n[g];
        w[g] = n > 2 * cols ? (n + cols - 1) / cols : 1;
        m += w[g] > 1 ? 2 * ((n + w[g] - 1) / w[g]) : n;
    }
    v = malloc((m ? m : 1) * sizeof *v);
    if (!v) {
        free(w);
        b->failed = 1;
        return;
    }
    size_t k = 0;
    for (size_t g = 0; g < ng; g++) {
        const float *a = p->spec + p->spec_off[g];
        size_t n = p->spec_n[g];
        if (w[g] == 1) {
            memcpy(v + k, a, n * sizeof *v);
            k += n;
            continue;
        }
        for (size_t c = 0; c * w[g] < n; c++) {
            size_t i0 = c * w[g], i1 = i0 + w[g] < n ? i0 + w[g] : n, imn = i0, imx = i0;
            for (size_t i = i0; i < i1; i++) {
                if (a[i] < a[imn]) imn = i;
                if (a[i] > a[imx]) imx = i;
            }
            v[k++] = a[imn <= imx ? imn : imx];
            v[k++] = a[imn <= imx ? imx : imn];
        }
    }
    sb_puts(b, ",\"spec_label\":");
    sb_jstr(b, p->spec_label ? p->spec_label : "amplitude");
    sb_puts(b, ",\"spec_df\":");
    sb_jarr(b, ng, get_dbl, p->spec_df);
    sb_puts(b, ",\"spec_n\":");
    sb_jarr(b, ng, get_size, p->spec_n);
    sb_puts(b, ",\"spec_w\":");
    sb_jarr(b, ng, get_size, w);
    sb_puts(b, ",\"spec\":");
    sb_f32_b64(b, k, get_flt, v);
    free(v);
    free(w);
}

/* The plot's JSON (read by src/report/viewer.js). Steps: check the fields the kind needs;
 * write labels and flags; write x as x0/dx when it is given as NULL or found uniform to
 * 1e-9 of its span (so bin frequencies stay exact), else as float32; then the series, the
 * marker frequencies, the sweep groups or the kurtogram rows. */
static spall_status plot_json(const spall_report_plot *p, sbuf *b)
{
    static const char *const kinds[3] = {"lines", "points", "bands"};
    if ((int)p->kind < 0 || (int)p->kind > 2)
        return SPALL_ERROR(SPALL_EINVAL,
                           "report plot: kind = %d: use SPALL_REPORT_LINES, _POINTS or _BANDS",
                           (int)p->kind);
    if (p->kind != SPALL_REPORT_BANDS) {
        if (p->n < 2 || p->nseries < 1 || p->nseries > 8 || !p->y)
            return SPALL_ERROR(SPALL_EINVAL,
                               "report plot: n = %zu samples, nseries = %zu: need n >= 2 and 1 <= "
                               "nseries <= 8 with y set",
                               p->n, p->nseries);
        for (size_t k = 0; k < p->nseries; k++)
            if (!p->y[k]) return SPALL_ERROR(SPALL_EINVAL, "report plot: y[%zu] is NULL", k);
        if (!p->x && !(p->dx > 0.0 && isfinite(p->dx) && isfinite(p->x0)))
            return SPALL_ERROR(SPALL_EINVAL,
                               "report plot: x is NULL and dx = %g: give x or a finite dx > 0",
                               p->dx);
        if (p->group && (p->ngroups < 1 || !p->group_label))
            return SPALL_ERROR(SPALL_EINVAL,
                               "report plot: group given with ngroups = %zu and %s labels",
                               p->ngroups, p->group_label ? "" : "no");
        for (size_t i = 0; p->group && i < p->n; i++)
            if (p->group[i] >= p->ngroups)
                return SPALL_ERROR(SPALL_EINVAL, "report plot: group[%zu] = %zu: valid 0..%zu", i,
                                   p->group[i], p->ngroups - 1);
        if (p->group && p->nlines && (!p->line_f || !p->line_a))
            return SPALL_ERROR(SPALL_EINVAL, "report plot: nlines = %zu without line_f/line_a",
                               p->nlines);
        if (p->group && p->spec_n) {
            if (!p->spec_df || !p->spec_off)
                return SPALL_ERROR(SPALL_EINVAL,
                                   "report plot: spec_n given without spec_df and spec_off");
            for (size_t g = 0; g < p->ngroups; g++)
                if (p->spec_n[g] && (!p->spec || !(p->spec_df[g] > 0.0) || p->spec_n[g] < 2))
                    return SPALL_ERROR(SPALL_EINVAL,
                                       "report plot: spectrum of group %zu: %zu bins at %g Hz: "
                                       "need spec set, >= 2 bins and a spacing > 0",
                                       g, p->spec_n[g], p->spec_df[g]);
        }
    } else {
        if (p->nrows < 1 || !p->nbands || !p->rows || !p->levels || !(p->fmax > 0.0))
            return SPALL_ERROR(SPALL_EINVAL,
                               "report plot (bands): nrows = %zu, fmax = %g: need nrows >= 1, "
                               "fmax > 0 and nbands, rows, levels set",
                               p->nrows, p->fmax);
        for (size_t r = 0; r < p->nrows; r++)
            if (!p->rows[r] || p->nbands[r] < 1)
                return SPALL_ERROR(SPALL_EINVAL, "report plot (bands): row %zu is empty", r);
    }
    sb_printf(b, "{\"kind\":\"%s\",\"xlabel\":", kinds[p->kind]);
    char lab[512];
    spall_axis_label(p->xlabel, lab, sizeof lab);
    sb_jstr(b, lab);
    sb_puts(b, ",\"ylabel\":");
    spall_axis_label(p->ylabel, lab, sizeof lab);
    sb_jstr(b, lab);
    if (p->note) {
        sb_puts(b, ",\"note\":");
        sb_jstr(b, p->note);
    }
    if (p->kind == SPALL_REPORT_BANDS) {
        sb_puts(b, ",\"vlabel\":");
        sb_jstr(b, p->vlabel ? p->vlabel : "");
        sb_puts(b, ",\"fmax\":");
        sb_jnum(b, p->fmax);
        sb_puts(b, ",\"levels\":[");
        for (size_t r = 0; r < p->nrows; r++) {
            if (r) sb_puts(b, ",");
            sb_jnum(b, p->levels[r]);
        }
        sb_puts(b, "],\"rows\":[");
        for (size_t r = 0; r < p->nrows; r++) {
            if (r) sb_puts(b, ",");
            sb_f32_b64(b, p->nbands[r], get_dbl, p->rows[r]);
        }
        sb_puts(b, "]}");
        return SPALL_OK;
    }
    sb_printf(b, ",\"n\":%zu,\"logy\":%s,\"path\":%s,\"equal\":%s", p->n,
              p->logy ? "true" : "false", p->path ? "true" : "false",
              p->equal && p->kind == SPALL_REPORT_POINTS ? "true" : "false");
    if (p->view_x1 > p->view_x0 && isfinite(p->view_x0) && isfinite(p->view_x1)) {
        sb_puts(b, ",\"view\":[");
        sb_jnum(b, p->view_x0);
        sb_puts(b, ",");
        sb_jnum(b, p->view_x1);
        sb_puts(b, "]");
    }
    double x0 = p->x0, dx = p->dx;
    int uniform = p->x == NULL;
    if (p->x && p->kind == SPALL_REPORT_LINES) {
        x0 = p->x[0];
        dx = (p->x[p->n - 1] - p->x[0]) / (double)(p->n - 1);
        double span = fabs(p->x[p->n - 1] - p->x[0]);
        uniform = dx > 0.0 && isfinite(dx);
        for (size_t i = 0; uniform && i < p->n; i++)
            if (!(fabs(p->x[i] - (x0 + (double)i * dx)) <= 1e-9 * span)) uniform = 0;
    }
    if (uniform) {
        sb_puts(b, ",\"x0\":");
        sb_jnum(b, x0);
        sb_puts(b, ",\"dx\":");
        sb_jnum(b, dx);
    } else {
        sb_puts(b, ",\"x\":");
        sb_f32_b64(b, p->n, get_dbl, p->x);
    }
    sb_puts(b, ",\"y\":[");
    for (size_t k = 0; k < p->nseries; k++) {
        if (k) sb_puts(b, ",");
        sb_f32_b64(b, p->n, get_dbl, p->y[k]);
    }
    sb_puts(b, "],\"names\":[");
    for (size_t k = 0; k < p->nseries; k++) {
        char dflt[32];
        snprintf(dflt, sizeof dflt, "y%zu", k + 1);
        if (k) sb_puts(b, ",");
        sb_jstr(b, p->names && p->names[k] ? p->names[k] : dflt);
    }
    sb_puts(b, "]");
    if (p->freqs) {
        const spall_freqs *f = p->freqs;
        const char *nm[6] = {"shaft", "ftf", "bpfo", "bpfi", "bsf", "bsf2"};
        const double v[6] = {f->shaft, f->ftf, f->bpfo, f->bpfi, f->bsf, f->bsf2};
        sb_puts(b, ",\"freqs\":{");
        for (int i = 0; i < 6; i++) {
            sb_printf(b, "%s\"%s\":", i ? "," : "", nm[i]);
            sb_jnum(b, v[i]);
        }
        sb_puts(b, "},\"tol\":");
        sb_jnum(b, p->tol > 0.0 ? p->tol : 0.0);
    }
    if (p->group) {
        sb_puts(b, ",\"group\":");
        sb_f32_b64(b, p->n, get_size, p->group);
        sb_puts(b, ",\"labels\":[");
        for (size_t g = 0; g < p->ngroups; g++) {
            if (g) sb_puts(b, ",");
            sb_jstr(b, p->group_label[g] ? p->group_label[g] : "");
        }
        sb_printf(b, "],\"nlines\":%zu", p->nlines);
        if (p->nlines) {
            sb_puts(b, ",\"line_f\":");
            sb_f32_b64(b, p->ngroups * p->nlines, get_dbl, p->line_f);
            sb_puts(b, ",\"line_a\":");
            sb_f32_b64(b, p->ngroups * p->nlines, get_dbl, p->line_a);
            sb_puts(b, ",\"line_label\":");
            sb_jstr(b, p->line_label ? p->line_label : "");
        }
        if (p->spec_n) spectra_json(p, b);
    }
    sb_puts(b, "}");
    return SPALL_OK;
}

spall_status spall_report_plot_encode(const spall_report_plot *p, char **json)
{
    if (!json) return SPALL_ERROR(SPALL_EINVAL, "report plot: json is NULL");
    *json = NULL;
    if (!p) return SPALL_ERROR(SPALL_EINVAL, "report plot: spall_report_plot is NULL");
    sbuf b = {0};
    spall_status st = plot_json(p, &b);
    if (st == SPALL_OK && b.failed) st = SPALL_ERROR(SPALL_ENOMEM, "report plot: out of memory");
    if (st != SPALL_OK) {
        free(b.s);
        return st;
    }
    *json = b.s;
    return SPALL_OK;
}

static spall_status attach_plot(spall_report *r, char *json)
{
    if (r->nfigs == 0) {
        free(json);
        return SPALL_ERROR(SPALL_EINVAL, "report plot: add its figure first (spall_report_figure)");
    }
    report_fig *f = &r->figs[r->nfigs - 1];
    if (f->plot) {
        free(json);
        return SPALL_ERROR(SPALL_EINVAL, "report plot: figure %s already has a plot", f->base);
    }
    f->plot = json;
    return SPALL_OK;
}

spall_status spall_report_figure_plot(spall_report *r, const spall_report_plot *p)
{
    REPORT_CHECK(r, "plot");
    char *json = NULL;
    spall_status st = spall_report_plot_encode(p, &json);
    if (st != SPALL_OK) return st;
    return attach_plot(r, json);
}

spall_status spall_report_figure_plot_encoded(spall_report *r, const char *json)
{
    REPORT_CHECK(r, "plot");
    if (!json || json[0] != '{')
        return SPALL_ERROR(SPALL_EINVAL,
                           "report plot: not an encoded plot (use spall_report_plot_encode)");
    if (strstr(json, "</"))
        return SPALL_ERROR(SPALL_EINVAL, "report plot: the encoded plot contains \"</\"");
    char *c = dupstr(json);
    if (!c) return SPALL_ERROR(SPALL_ENOMEM, "report plot: out of memory");
    return attach_plot(r, c);
}

/* Rows: name, Hz (7 significant digits), order f / f_shaft (4 decimals; "-" when the shaft
 * frequency is 0). */
spall_status spall_report_freqs_table(spall_report *r, const char *caption, const spall_freqs *fr)
{
    REPORT_CHECK(r, "frequency table");
    if (!fr) return SPALL_ERROR(SPALL_EINVAL, "report frequency table: spall_freqs is NULL");
    const char *names[6] = {"shaft",
                            "FTF (cage)",
                            "BPFO (outer race)",
                            "BPFI (inner race)",
                            "BSF (element spin)",
                            "2xBSF (element defect)"};
    const double v[6] = {fr->shaft, fr->ftf, fr->bpfo, fr->bpfi, fr->bsf, fr->bsf2};
    char num[6][2][32];
    const char *cells[7 * 3] = {"frequency", "Hz", "order (x shaft)"};
    for (int i = 0; i < 6; i++) {
        snprintf(num[i][0], sizeof num[i][0], "%.7g", v[i]);
        if (fr->shaft > 0.0)
            snprintf(num[i][1], sizeof num[i][1], "%.4f", v[i] / fr->shaft);
        else
            snprintf(num[i][1], sizeof num[i][1], "-");
        cells[3 * (i + 1)] = names[i];
        cells[3 * (i + 1) + 1] = num[i][0];
        cells[3 * (i + 1) + 2] = num[i][1];
    }
    return spall_report_table(r, caption, 7, 3, cells, 1);
}

/* ---- writing ---- */

static const char page_css[] =
    "body{font-family:system-ui,-apple-system,\"Segoe UI\",Roboto,\"DejaVu Sans\",Arial,sans-serif;"
    "margin:0;color:#1b1b1b;background:#fafafa;line-height:1.45}\n"
    "header{background:#14306e;color:#fff;padding:1.2em 2em}\n"
    "header h1{margin:0;font-size:1.7em}header p{margin:.3em 0 0;opacity:.85}\n"
    "nav{background:#fff;border-bottom:1px solid #ddd;padding:.5em 2em}\n"
    "nav ol{margin:0;padding:0;list-style:none;display:flex;flex-wrap:wrap;gap:.4em 1.4em}\n"
    "nav a{color:#14306e;text-decoration:none}nav a:hover{text-decoration:underline}\n"
    "main{max-width:1150px;margin:0 auto;padding:1em 2em 3em}\n"
    "section{background:#fff;border:1px solid #e2e2e2;border-radius:6px;padding:.6em 1.4em "
    "1.2em;margin:1.2em 0}\n"
    "h2{color:#14306e;border-bottom:2px solid #e6eaf3;padding-bottom:.2em}\n"
    "table{border-collapse:collapse;margin:.8em 0}\n"
    "th,td{border:1px solid #d5d5d5;padding:.3em .8em;text-align:left;vertical-align:top}\n"
    "table.kv th{background:#f2f4f8;font-weight:600;white-space:nowrap}\n"
    "table.grid thead th{background:#e6eaf3}table.grid td{font-variant-numeric:tabular-nums}\n"
    "caption{caption-side:top;text-align:left;font-weight:600;padding:.2em 0}\n"
    "pre{background:#f5f5f5;border:1px solid "
    "#e0e0e0;padding:.8em;overflow:auto;max-height:32em;font-size:.9em}\n"
    ".precap{font-weight:600;margin-bottom:.2em}\n"
    ".note,.warning,.verdict{padding:.7em 1em;border-radius:5px;margin:.8em 0}\n"
    ".note{background:#eef3fb;border-left:5px solid #5b7fc4}\n"
    ".warning{background:#fff4e0;border-left:5px solid #e69100}\n"
    ".verdict{background:#e9f6ec;border-left:6px solid #2f8f46;font-size:1.15em}\n"
    "figure{margin:1.2em 0;text-align:center}\n"
    "figure img{max-width:100%;height:auto;border:1px solid #e2e2e2;background:#fff}\n"
    "figcaption{margin-top:.4em;color:#333}figcaption .files{font-size:.85em;color:#666}\n"
    ".missing{color:#b00020;font-weight:600}\n"
    "footer{color:#777;font-size:.85em;text-align:center;padding:1em}\n";

/* Sets data-images (ok / missing) and data-images-loaded (k/n) on <body> once the page
 * and all its images have finished loading. */
static const char page_script[] =
    "<script>\n"
    "window.addEventListener('load',function(){var im=document.images,ok=0;\n"
    "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)ok++;}\n"
    "document.body.setAttribute('data-images-loaded',ok+'/'+im.length);\n"
    "document.body.setAttribute('data-images',ok===im.length?'ok':'missing');});\n"
    "</script>\n";

static int file_exists_near(const char *report_path, const char *rel)
{
    char full[4096];
    const char *slash = strrchr(report_path, '/');
    int n;
    if (rel[0] == '/' || !slash)
        n = snprintf(full, sizeof full, "%s", rel);
    else
        n = snprintf(full, sizeof full, "%.*s/%s", (int)(slash - report_path), report_path, rel);
    if (n < 0 || (size_t)n >= sizeof full) return 0;
    struct stat st;
    if (stat(full, &st) == 0 && S_ISREG(st.st_mode)) return 1;
    /* a figure of the same run still under its hidden temporary (spall_temp_exists): the
     * folder publishes it with the report (spall_outdir_close) */
    if (rel[0] == '/' || strchr(rel, '/')) return 0;
    n = slash ? snprintf(full, sizeof full, "%.*s", (int)(slash - report_path), report_path)
              : snprintf(full, sizeof full, ".");
    if (n < 0 || (size_t)n >= sizeof full) return 0;
    return spall_temp_exists(full, rel);
}

static void render_figure(sbuf *b, const report_fig *f, size_t idx, const char *path,
                          int scripts)
{
    static const struct {
        unsigned bit;
        const char *ext;
    } fmts[3] = {{SPALL_PLOT_PNG, "png"}, {SPALL_PLOT_SVG, "svg"}, {SPALL_PLOT_PDF, "pdf"}};
    const char *shown = (f->formats & SPALL_PLOT_PNG) ? "png" : "svg";
    char rel[4096];
    snprintf(rel, sizeof rel, "%s.%s", f->base, shown);
    sb_puts(b, "<figure>\n");
    if (f->plot && scripts) {
        /* the interactive plot (drawn by viewer.js from the JSON of script #spall-plot-idx);
         * the static picture stays below it for print and for pages without JavaScript */
        sb_printf(b, "<div class=\"iplot\" data-plot=\"%zu\"></div>\n", idx);
        sb_printf(b, "<script type=\"application/json\" id=\"spall-plot-%zu\">", idx);
        sb_puts(b, f->plot);
        sb_puts(b, "</script>\n");
    }
    sb_puts(b, "<div class=\"static\">");
    if (file_exists_near(path, rel)) {
        sb_puts(b, "<a href=\"");
        sb_url(b, rel);
        sb_puts(b, "\"><img src=\"");
        sb_url(b, rel);
        sb_puts(b, "\" alt=\"");
        sb_esc(b, f->caption[0] ? f->caption : rel);
        sb_puts(b, "\"></a>\n");
    } else {
        sb_puts(b, "<p class=\"missing\">figure file missing: ");
        sb_esc(b, rel);
        sb_puts(b, "</p>\n");
    }
    sb_puts(b, "</div>\n<figcaption>");
    sb_esc(b, f->caption);
    sb_puts(b, " <span class=\"files\">(");
    int first = 1;
    for (int i = 0; i < 3; i++) {
        if (!(f->formats & fmts[i].bit)) continue;
        snprintf(rel, sizeof rel, "%s.%s", f->base, fmts[i].ext);
        if (!first) sb_puts(b, " &middot; ");
        first = 0;
        sb_puts(b, "<a href=\"");
        sb_url(b, rel);
        sb_puts(b, "\">");
        sb_esc(b, fmts[i].ext);
        sb_puts(b, "</a>");
    }
    sb_puts(b, ")</span></figcaption>\n</figure>\n");
}

/* Steps: assemble head (title, inline CSS), header, contents, the body with each figure
 * placeholder rendered, the closing tags and the image-check script; write it to
 * PATH atomically (spall_file_write_atomic, the one atomic write of a buffer). */
spall_status spall_report_write(const spall_report *r, const char *path)
{
    if (!r || !path || !path[0])
        return SPALL_ERROR(SPALL_EINVAL, "report write: NULL report or empty path");
    sbuf b = {0};
    sb_puts(&b,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>");
    sb_esc(&b, r->title);
    sb_puts(&b, "</title>\n<style>\n");
    sb_puts(&b, page_css);
    int live = 0, scripts = !r->no_scripts;
    for (size_t i = 0; scripts && i < r->nfigs; i++)
        if (r->figs[i].plot) live++;
    if (live) {
        sb_add(&b, (const char *)spall_asset_uplot_css, spall_asset_uplot_css_len);
        sb_puts(&b, "\n");
        sb_add(&b, (const char *)spall_asset_viewer_css, spall_asset_viewer_css_len);
    }
    sb_puts(&b, scripts ? "</style>\n</head>\n<body data-images=\"pending\""
                        : "</style>\n</head>\n<body");
    if (live) sb_printf(&b, " data-plots=\"pending\" data-plots-expected=\"%d\"", live);
    sb_puts(&b, ">\n<header><h1>");
    sb_esc(&b, r->title);
    sb_puts(&b, "</h1><p>spall " SPALL_VERSION_STRING " report</p></header>\n");
    if (r->nheadings) {
        sb_puts(&b, "<nav><ol>\n");
        for (size_t i = 0; i < r->nheadings; i++) {
            sb_printf(&b, "<li><a href=\"#s%zu\">", i + 1);
            sb_esc(&b, r->headings[i]);
            sb_puts(&b, "</a></li>\n");
        }
        sb_puts(&b, "</ol></nav>\n");
    }
    sb_puts(&b, "<main>\n");
    const char *p = r->body.s ? r->body.s : "";
    while (*p) {
        const char *q = strchr(p, '\x01');
        if (!q) {
            sb_puts(&b, p);
            break;
        }
        sb_add(&b, p, (size_t)(q - p));
        char *end = NULL;
        unsigned long idx = strtoul(q + 1, &end, 10);
        if (end && *end == '\x01' && idx < r->nfigs)
            render_figure(&b, &r->figs[idx], (size_t)idx, path, scripts);
        p = end && *end == '\x01' ? end + 1 : q + 1;
    }
    if (r->in_kv) sb_puts(&b, "</tbody></table>\n");
    if (r->in_section) sb_puts(&b, "</section>\n");
    sb_puts(&b, "</main>\n<footer>Written by spall " SPALL_VERSION_STRING
                ". This page needs no network: figures are files next to it");
    if (live)
        sb_puts(&b, "; the interactive plots are drawn by uPlot " SPALL_UPLOT_VERSION
                    " (MIT licence), inside this page");
    sb_puts(&b, ".</footer>\n");
    if (scripts) sb_puts(&b, page_script);
    if (live) {
        /* uPlot (MIT licence, third_party/uplot/LICENSE, reproduced here as the licence
         * asks), then the viewer that builds the plots */
        sb_puts(&b, "<script>\n/* uPlot " SPALL_UPLOT_VERSION "\n");
        sb_add(&b, (const char *)spall_asset_uplot_licence, spall_asset_uplot_licence_len);
        sb_puts(&b, "*/\n");
        sb_add(&b, (const char *)spall_asset_uplot_js, spall_asset_uplot_js_len);
        sb_puts(&b, "\n</script>\n<script>\n");
        sb_add(&b, (const char *)spall_asset_viewer_js, spall_asset_viewer_js_len);
        sb_puts(&b, "\n</script>\n");
    }
    sb_puts(&b, "</body>\n</html>\n");
    if (b.failed) {
        free(b.s);
        return SPALL_ERROR(SPALL_ENOMEM, "report %s: out of memory", path);
    }

    spall_status st = spall_file_write_atomic(path, b.s, b.len);
    free(b.s);
    return st;
}

/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: a one-page HTML report (report.html) that opens from disk with no server and no
 * network: one file with its CSS inline, no external scripts or fonts; figures are
 * referenced by relative path (PNG or SVG through <img>).
 *
 * Build a report by adding items in order: sections (headings), paragraphs, key/value
 * rows (consecutive rows form one table), tables, preformatted text, figures with
 * captions, and notes (info, warning, verdict). All text is HTML-escaped. Then write it
 * atomically (a temporary file in the same folder, renamed over the target). See
 * docs/parts/plot.md, "Report layout". */
#ifndef SPALL_REPORT_H
#define SPALL_REPORT_H

#include <stddef.h>

#include "export.h"
#include "kinematics.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct spall_report spall_report;

/* Kinds of note. */
typedef enum spall_report_note_kind {
    SPALL_NOTE_INFO = 0,    /* plain remark                              */
    SPALL_NOTE_WARNING = 1, /* something the reader must not miss        */
    SPALL_NOTE_VERDICT = 2  /* the diagnosis verdict, shown prominently  */
} spall_report_note_kind;

/* New empty report with a page title (copied). *out is owned by the caller (free it with
 * spall_report_free). */
SPALL_API spall_status spall_report_create(const char *title, spall_report **out);

/* Free a report; NULL is a no-op. */
SPALL_API void spall_report_free(spall_report *r);

/* Start a new section with a heading; it also gets an entry in the page's contents. */
SPALL_API spall_status spall_report_section(spall_report *r, const char *heading);

/* A paragraph of text. */
SPALL_API spall_status spall_report_paragraph(spall_report *r, const char *text);

/* One key/value row; consecutive rows form one two-column table. */
SPALL_API spall_status spall_report_kv(spall_report *r, const char *key, const char *value);

/* One key/value row with a printf-style value. */
SPALL_API spall_status spall_report_kvf(spall_report *r, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* A table of nrows x ncols cells given row-major (cells[i * ncols + j]; NULL = empty);
 * header != 0 makes row 0 the header row. caption may be NULL. */
SPALL_API spall_status spall_report_table(spall_report *r, const char *caption, size_t nrows,
                                          size_t ncols, const char *const *cells, int header);

/* Preformatted text (e.g. the case file), with an optional caption (NULL = none). */
SPALL_API spall_status spall_report_pre(spall_report *r, const char *caption, const char *text);

/* A figure: base is the figure's path relative to the report's folder without extension
 * (as given to spall_figure.path_base, minus the folder), formats the SPALL_PLOT_* bits
 * that were written. The page shows the PNG (or else the SVG) and links every format. */
SPALL_API spall_status spall_report_figure(spall_report *r, const char *base, unsigned formats,
                                           const char *caption);

/* A note of the given kind. */
SPALL_API spall_status spall_report_note(spall_report *r, spall_report_note_kind kind,
                                         const char *text);

/* The standard table of bearing frequencies: one row each for shaft, FTF, BPFO, BPFI, BSF
 * and 2xBSF with the value in Hz and the order (multiple of the shaft frequency). */
SPALL_API spall_status spall_report_freqs_table(spall_report *r, const char *caption,
                                                const spall_freqs *fr);

/* Write the page to path atomically (temporary file + rename). Figures whose files are
 * missing next to path are flagged on the page. */
SPALL_API spall_status spall_report_write(const spall_report *r, const char *path);

#ifdef __cplusplus
}
#endif

#endif

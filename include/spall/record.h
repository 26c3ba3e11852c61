/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: reading one channel of a measured or simulated signal ("a record") from CSV,
 * WAV (and every format libsndfile reads), MATLAB .mat (matio) or a spall result folder.
 *
 * Channel rules (also in docs/parts/io.md):
 *  - CSV: a header name ("x", or "x [m]" matched by its name part), else a 1-based column
 *    number. A column named t or time gives fs (and t0). No channel: the only data column.
 *  - WAV: a 1-based channel number; no channel: a mono file's only channel.
 *  - .mat: a variable name (X105_DE_time), or a struct field with dots (bearing.gs);
 *    for a field, a sibling sr / fs field gives fs. No channel: the only numeric vector,
 *    else the only *_DE_time. Otherwise the error lists the candidates.
 *  - result folder: DIR/timeseries.csv or DIR/timeseries.mat, channel by name.
 * Every reader checks every sample is finite, never crashes on malformed input, and
 * reports file:line (CSV) or the variable (MAT) in its error. Samples are doubles; WAV
 * integer formats are normalised to [-1, 1) full scale as libsndfile does. */
#ifndef SPALL_RECORD_H
#define SPALL_RECORD_H

#include "export.h"
#include "status.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Most samples one record may hold (chosen: 2^24 = 16 777 216, 5.8 min at 48 kHz). The
 * analysis holds about 150 bytes per sample (spectra, kurtogram filter bank, envelope;
 * measured: 299 MB peak for 2e6 samples), so a record at the cap needs about 2.5 GB.
 * Readers refuse a longer record before they read its samples (WAV, MAT: from the header)
 * or as soon as the row count passes the cap (CSV), naming the file, the count and the cap. */
#define SPALL_RECORD_MAX_SAMPLES ((size_t)1 << 24)

/* One channel of samples. Heap object: free with spall_record_free. */
typedef struct spall_record {
    double *x;         /* owned: the samples, n of them */
    size_t n;          /* number of samples */
    double fs;         /* Hz; 0 when the file does not say */
    double t0;         /* s, time of the first sample; 0 unless a time column gave it */
    double rpm;        /* shaft speed found in the file (CWRU X105RPM), rev/min; 0 when none */
    char channel[128]; /* the channel as found: "X105_DE_time", "bearing.gs", "x", "2" */
    char unit[32];     /* the unit when the file says ("m", "g"), else "" */
    char kind[8];      /* "csv", "wav", "mat" or "result" */
} spall_record;

/* Read one channel from PATH: a folder is a spall result folder; otherwise by extension
 * (.csv .txt .tsv .dat -> CSV, .mat -> MAT, .wav .flac .ogg .aiff .au ... -> libsndfile),
 * else by content (MAT header, RIFF/FORM/fLaC/OggS magic, else CSV). channel may be NULL. */
SPALL_API spall_status spall_record_read(const char *path, const char *channel, spall_record **out);

/* Free a record. Safe on NULL. */
SPALL_API void spall_record_free(spall_record *r);

/* CSV from a file. */
SPALL_API spall_status spall_csv_read(const char *path, const char *channel, spall_record **out);

/* CSV from memory (len bytes, need not be NUL-terminated); name is used in messages. */
SPALL_API spall_status spall_csv_read_buf(const char *buf, size_t len, const char *name,
                                          const char *channel, spall_record **out);

/* WAV (or any libsndfile format) from a file. */
SPALL_API spall_status spall_wav_read(const char *path, const char *channel, spall_record **out);

/* WAV (or any libsndfile format) from memory, through libsndfile's virtual I/O. */
SPALL_API spall_status spall_wav_read_buf(const void *buf, size_t len, const char *name,
                                          const char *channel, spall_record **out);

/* MATLAB .mat (v4, v5, v7.3) from a file. */
SPALL_API spall_status spall_mat_read(const char *path, const char *channel, spall_record **out);

/* MATLAB .mat from memory (matio opens files by name: spooled to a temporary file). */
SPALL_API spall_status spall_mat_read_buf(const void *buf, size_t len, const char *name,
                                          const char *channel, spall_record **out);

/* A real numeric scalar variable (or dotted struct field) of a .mat, e.g. X105RPM. */
SPALL_API spall_status spall_mat_read_scalar(const char *path, const char *name, double *value);

/* List a .mat's readable channels (numeric vectors, struct fields dotted) into buf as
 * "name (n), name (n), ..." (truncated to cap). */
SPALL_API spall_status spall_mat_list(const char *path, char *buf, size_t cap);

#ifdef __cplusplus
}
#endif

#endif

/* spall: WAV and other libsndfile formats, one channel (see include/spall/record.h).
 *
 * Steps: open with libsndfile (a path, or a memory buffer through sf_open_virtual);
 * choose the channel (1-based; a mono file needs none); read frames in blocks of
 * SPALL_WAV_BLOCK, keeping one channel; check that as many frames came as the header
 * promised (a truncated data chunk is an error, not a silently short signal) and that
 * every sample is finite; the sample rate comes from the file. Integer formats are
 * normalised by libsndfile to [-1, 1) full scale. */
#include "io/io_impl.h"

#include <errno.h>
#include <math.h>
#include <sndfile.h>
#include <stdlib.h>
#include <string.h>

#define SPALL_WAV_BLOCK 4096                      /* chosen: frames per read */
#define SPALL_WAV_MAXFRAMES ((sf_count_t)1 << 32) /* chosen: 4.3e9 frames (34 GB of doubles) */

typedef struct membuf {
    const unsigned char *p;
    sf_count_t len, pos;
} membuf;

static sf_count_t vlen(void *u)
{
    return ((membuf *)u)->len;
}

static sf_count_t vseek(sf_count_t off, int whence, void *u)
{
    membuf *m = u;
    sf_count_t np = whence == SEEK_SET ? off : whence == SEEK_CUR ? m->pos + off : m->len + off;
    if (np < 0 || np > m->len) return -1;
    m->pos = np;
    return np;
}

static sf_count_t vread(void *ptr, sf_count_t count, void *u)
{
    membuf *m = u;
    if (count < 0) return 0;
    sf_count_t left = m->len - m->pos;
    if (count > left) count = left;
    memcpy(ptr, m->p + m->pos, (size_t)count);
    m->pos += count;
    return count;
}

static sf_count_t vwrite(const void *ptr, sf_count_t count, void *u)
{
    (void)ptr;
    (void)count;
    (void)u;
    return 0;
}

static sf_count_t vtell(void *u)
{
    return ((membuf *)u)->pos;
}

/* RIFF/WAVE truncation check: libsndfile silently shortens a truncated data chunk to
 * what the file holds, so walk the chunks (id, 32-bit little-endian size, data padded to
 * even length; Microsoft RIFF specification) and compare the declared data size with the
 * bytes present. rd(off, 8 bytes) reads the file or the buffer. Returns 0 or -1. */
typedef int (*rd8_fn)(void *u, long long off, unsigned char b[8]);

static int riff_truncated(rd8_fn rd, void *u, long long fsize, long long *want)
{
    unsigned char b[8];
    if (fsize < 12 || rd(u, 0, b) != 0 || memcmp(b, "RIFF", 4)) return 0;
    if (rd(u, 8, b) != 0 || memcmp(b, "WAVE", 4)) return 0;
    long long off = 12;
    for (int k = 0; k < 1000 && off + 8 <= fsize; k++) {
        if (rd(u, off, b) != 0) return 0;
        unsigned long long sz = (unsigned long long)b[4] | (unsigned long long)b[5] << 8 |
                                (unsigned long long)b[6] << 16 | (unsigned long long)b[7] << 24;
        if (!memcmp(b, "data", 4)) {
            if (sz == 0 || sz == 0xFFFFFFFFull) return 0; /* streamed: size unknown */
            *want = off + 8 + (long long)sz;
            return *want > fsize ? -1 : 0;
        }
        off += 8 + (long long)sz + (long long)(sz & 1);
    }
    return 0;
}

static int rd8_file(void *u, long long off, unsigned char b[8])
{
    FILE *fp = u;
    if (fseek(fp, (long)off, SEEK_SET) != 0) return -1;
    return fread(b, 1, 8, fp) == 8 ? 0 : -1;
}

static int rd8_mem(void *u, long long off, unsigned char b[8])
{
    membuf *m = u;
    if (off < 0 || off + 8 > m->len) return -1;
    memcpy(b, m->p + off, 8);
    return 0;
}

static spall_status wav_parse(SNDFILE *sf, const SF_INFO *info, const char *name,
                              const char *channel, spall_record **out)
{
    spall_status st = SPALL_OK;
    double *block = NULL;
    spall_record *r = NULL;
    long ch = 0;
    if (info->channels < 1 || info->samplerate < 1) {
        return SPALL_ERROR(SPALL_EFORMAT, "%s: %d channels at %d Hz: not a usable sound file", name,
                           info->channels, info->samplerate);
    }
    if (!channel || !channel[0]) {
        if (info->channels != 1)
            return SPALL_ERROR(SPALL_ENOTFOUND,
                               "%s: %d channels; choose one with a channel number 1..%d", name,
                               info->channels, info->channels);
        ch = 1;
    } else {
        char *end;
        ch = strtol(channel, &end, 10);
        if (*end || ch < 1 || ch > info->channels)
            return SPALL_ERROR(SPALL_ENOTFOUND,
                               "%s: channel \"%s\": give a channel number 1..%d (the file has %d)",
                               name, channel, info->channels, info->channels);
    }
    if (info->frames < 0 || info->frames > SPALL_WAV_MAXFRAMES)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: header claims %lld frames (at most %lld)", name,
                           (long long)info->frames, (long long)SPALL_WAV_MAXFRAMES);
    if (info->frames == 0) return SPALL_ERROR(SPALL_EFORMAT, "%s: no samples", name);
    if ((unsigned long long)info->frames > SPALL_RECORD_MAX_SAMPLES)
        return SPALL_ERROR(SPALL_ERANGE,
                           "%s: %lld samples per channel, more than the %zu a record may hold "
                           "(its analysis would need about %.1f GB): cut the record into parts",
                           name, (long long)info->frames, (size_t)SPALL_RECORD_MAX_SAMPLES,
                           150e-9 * (double)info->frames);
    char cname[32];
    snprintf(cname, sizeof cname, "%ld", ch);
    r = spall_record_alloc("wav", cname, "");
    if (!r) return SPALL_ENOMEM;
    /* grow with the data actually read, not with the frame count the header claims */
    spall_dvec xs = {0};
    block = malloc((size_t)SPALL_WAV_BLOCK * (size_t)info->channels * sizeof(double));
    if (!block) {
        st = SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory", name);
        goto done;
    }
    r->fs = info->samplerate;
    sf_count_t total = 0;
    while (total < info->frames) {
        sf_count_t want = info->frames - total;
        if (want > SPALL_WAV_BLOCK) want = SPALL_WAV_BLOCK;
        sf_count_t got = sf_readf_double(sf, block, want);
        if (got <= 0) break;
        for (sf_count_t i = 0; i < got; i++) {
            double v = block[i * info->channels + (ch - 1)];
            if (!isfinite(v)) {
                st = SPALL_ERROR(SPALL_EFORMAT, "%s: channel %ld sample %lld is not finite", name,
                                 ch, (long long)(total + i + 1));
                spall_dvec_free(&xs);
                goto done;
            }
            if (spall_dvec_push(&xs, v) != SPALL_OK) {
                st = SPALL_ENOMEM;
                spall_dvec_free(&xs);
                goto done;
            }
        }
        total += got;
    }
    r->x = xs.v;
    if (sf_error(sf) != SF_ERR_NO_ERROR) {
        st = SPALL_ERROR(SPALL_EFORMAT, "%s: read error after %lld frames: %s", name,
                         (long long)total, sf_strerror(sf));
        goto done;
    }
    if (total != info->frames) {
        st = SPALL_ERROR(SPALL_EFORMAT,
                         "%s: truncated: the header promises %lld frames, the file holds %lld",
                         name, (long long)info->frames, (long long)total);
        goto done;
    }
    r->n = (size_t)total;
    *out = r;
    r = NULL;
done:
    free(block);
    spall_record_free(r);
    return st;
}

spall_status spall_wav_read(const char *path, const char *channel, spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_wav_read: out is NULL");
    *out = NULL;
    if (!path) return SPALL_ERROR(SPALL_EINVAL, "spall_wav_read: path is NULL");
    FILE *probe = fopen(path, "rb");
    if (!probe) return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    long long fsize = -1, want = 0;
    if (fseek(probe, 0, SEEK_END) == 0) fsize = ftell(probe);
    int trunc = fsize > 0 && riff_truncated(rd8_file, probe, fsize, &want) != 0;
    fclose(probe);
    if (fsize == 0) return SPALL_ERROR(SPALL_EFORMAT, "%s: empty file, not a sound file", path);
    if (trunc)
        return SPALL_ERROR(
            SPALL_EFORMAT,
            "%s: truncated: the data chunk ends at byte %lld, the file has %lld bytes", path, want,
            fsize);
    SF_INFO info;
    memset(&info, 0, sizeof info);
    SNDFILE *sf = sf_open(path, SFM_READ, &info);
    if (!sf)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: not a readable sound file: %s", path,
                           sf_strerror(NULL));
    spall_status st = wav_parse(sf, &info, path, channel, out);
    sf_close(sf);
    return st;
}

spall_status spall_wav_read_buf(const void *buf, size_t len, const char *name, const char *channel,
                                spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_wav_read_buf: out is NULL");
    *out = NULL;
    if (!name) name = "(buffer)";
    if (!buf || len == 0) return SPALL_ERROR(SPALL_EFORMAT, "%s: empty", name);
    membuf m = {buf, (sf_count_t)len, 0};
    long long want = 0;
    if (riff_truncated(rd8_mem, &m, (long long)len, &want) != 0)
        return SPALL_ERROR(
            SPALL_EFORMAT,
            "%s: truncated: the data chunk ends at byte %lld, the buffer has %zu bytes", name, want,
            len);
    SF_VIRTUAL_IO vio = {vlen, vseek, vread, vwrite, vtell};
    SF_INFO info;
    memset(&info, 0, sizeof info);
    SNDFILE *sf = sf_open_virtual(&vio, SFM_READ, &info, &m);
    if (!sf)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: not a readable sound file: %s", name,
                           sf_strerror(NULL));
    spall_status st = wav_parse(sf, &info, name, channel, out);
    sf_close(sf);
    return st;
}

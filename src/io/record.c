/* spall: one entry point for signal input, dispatching by folder, extension, then content. */
#include "io/io_impl.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

typedef spall_status (*reader_fn)(const char *path, const char *channel, spall_record **out);

/* The registry of file kinds: extension -> reader (one list, docs/architecture.md "Registries"). */
static const struct {
    const char *ext;
    reader_fn read;
} kinds[] = {
    {"csv", spall_csv_read},  {"txt", spall_csv_read},  {"tsv", spall_csv_read},
    {"dat", spall_csv_read},  {"mat", spall_mat_read},  {"wav", spall_wav_read},
    {"wave", spall_wav_read}, {"flac", spall_wav_read}, {"ogg", spall_wav_read},
    {"aif", spall_wav_read},  {"aiff", spall_wav_read}, {"au", spall_wav_read},
    {"snd", spall_wav_read},  {"w64", spall_wav_read},  {"rf64", spall_wav_read},
    {"caf", spall_wav_read},
};

static reader_fn by_content(const char *path)
{
    unsigned char h[128];
    FILE *fp = fopen(path, "rb");
    if (!fp) return spall_csv_read; /* the CSV reader reports the open error */
    size_t n = fread(h, 1, sizeof h, fp);
    fclose(fp);
    if (n >= 4 && (!memcmp(h, "RIFF", 4) || !memcmp(h, "RF64", 4) || !memcmp(h, "FORM", 4) ||
                   !memcmp(h, "fLaC", 4) || !memcmp(h, "OggS", 4) || !memcmp(h, ".snd", 4)))
        return spall_wav_read;
    if (n == 128 && ((h[126] == 'I' && h[127] == 'M') || (h[126] == 'M' && h[127] == 'I')))
        return spall_mat_read;
    if (n >= 6 && !memcmp(h, "MATLAB", 6)) return spall_mat_read;
    return spall_csv_read;
}

spall_status spall_result_dir_read(const char *dir, const char *channel, spall_record **out)
{
    /* the .mat first: binary, exact and much faster to read than the CSV */
    static const char *files[] = {"timeseries.mat", "timeseries.csv"};
    for (size_t i = 0; i < 2; i++) {
        size_t n = strlen(dir) + strlen(files[i]) + 2;
        char *p = malloc(n);
        if (!p) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        snprintf(p, n, "%s/%s", dir, files[i]);
        struct stat st;
        if (stat(p, &st) == 0 && S_ISREG(st.st_mode)) {
            spall_status s =
                i == 0 ? spall_mat_read(p, channel, out) : spall_csv_read(p, channel, out);
            free(p);
            if (s == SPALL_OK) snprintf((*out)->kind, sizeof(*out)->kind, "result");
            return s;
        }
        free(p);
    }
    return SPALL_ERROR(SPALL_ENOTFOUND,
                       "%s is a folder but not a spall result folder: no timeseries.csv or "
                       "timeseries.mat in it",
                       dir);
}

spall_status spall_record_read(const char *path, const char *channel, spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_record_read: out is NULL");
    *out = NULL;
    if (!path || !path[0]) return SPALL_ERROR(SPALL_EINVAL, "input: empty path");
    struct stat st;
    if (stat(path, &st) != 0)
        return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    if (S_ISDIR(st.st_mode)) return spall_result_dir_read(path, channel, out);
    if (!S_ISREG(st.st_mode)) return SPALL_ERROR(SPALL_EIO, "%s is not a regular file", path);
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(slash ? slash : path, '.');
    if (dot) {
        for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
            if (!strcasecmp(dot + 1, kinds[i].ext)) return kinds[i].read(path, channel, out);
    }
    return by_content(path)(path, channel, out);
}

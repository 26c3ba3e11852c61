/* spall: result folder and atomic files (see include/spall/io.h), and the one
 * temporary-file convention every spall output follows.
 *
 * The pattern is the classic one for crash-safe files on POSIX: write to a temporary in
 * the same folder (same file system, so rename(2) is atomic), fflush + fsync the file,
 * rename(2) it onto the final name, then fsync the folder so the rename itself is durable.
 * The temporary of DIR/NAME is always DIR/.NAME.tmp-XXXXXX (hidden; mkstemp's six
 * characters), whoever writes it: spall's own streams (spall_afile, spools), a whole
 * buffer (spall_file_write_atomic: sweep records, manifest, report) and files another
 * library writes by name (spall_temp_create + spall_temp_publish: the figures). Only
 * temp_template() below builds that name and only spall_temp_is() recognises it.
 * With spall_outdir_set_deferred() the renames of a run wait for spall_outdir_close():
 * until then every committed file keeps its hidden name, so a run killed at any point
 * (SIGKILL while plotting included) leaves no visible result file. */
#include "io/io_impl.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#define SPALL_OUTDIR_MAXPATH 4095      /* PATH_MAX - 1 on Linux: longest usable --out */
#define SPALL_OUTDIR_LOCK ".spall-lock" /* hidden lock file held while a run writes */

struct spall_outdir {
    char *path;                           /* owned, as given (trailing '/' stripped) */
    char **created; /* owned: folders this run made, outermost first */
    size_t ncreated, capcreated;
    int lock_fd;     /* the held lock on DIR/.spall-lock, -1 when none */
    char *lock_path; /* owned: DIR/.spall-lock */
    char **temps; /* owned: live temporary paths (NULL slots when finished) */
    size_t ntemps, captemps;
    char **done; /* owned: committed final paths */
    char **pend; /* owned: per done[i], its hidden temporary until close publishes it (NULL
                  * once published) */
    size_t ndone, capdone;
    int partial;
    int defer; /* publish committed files at close only (spall_outdir_set_deferred) */
};

struct spall_afile {
    spall_outdir *dir; /* borrowed */
    size_t slot;       /* index into dir->temps */
    FILE *fp;          /* owned; NULL after detach */
    char *final;       /* owned: DIR/NAME */
};

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

static char *join(const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    char *p = malloc(na + nb + 2);
    if (!p) return NULL;
    memcpy(p, a, na);
    p[na] = '/';
    memcpy(p + na + 1, b, nb + 1);
    return p;
}

/* 1 if DIR has any entry besides . and .. ; -1 on error (errno set). */
static int dir_nonempty(const char *path)
{
    DIR *dp = opendir(path);
    if (!dp) return -1;
    struct dirent *e;
    int any = 0;
    while ((e = readdir(dp)) != NULL) {
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            any = 1;
            break;
        }
    }
    closedir(dp);
    return any;
}

#define SPALL_TEMP_MARK ".tmp-" /* DIR/.NAME.tmp-XXXXXX */

/* 1 if name is a spall temporary (".NAME.tmp-XXXXXX", see temp_template) or the lock
 * file. */
static int is_spall_temp(const char *name)
{
    size_t n = strlen(name);
    if (!strcmp(name, SPALL_OUTDIR_LOCK)) return 1;
    if (name[0] != '.') return 0;
    return n >= 13 && !strncmp(name + n - 11, SPALL_TEMP_MARK, 5);
}

int spall_temp_is(const char *name)
{
    return name && strcmp(name, SPALL_OUTDIR_LOCK) != 0 && is_spall_temp(name);
}

/* The temporary of PATH = DIR/NAME: "DIR/.NAME.tmp-XXXXXX" (malloc'd, the X's for
 * mkstemp), or NULL when out of memory. The only place the name is built. */
static char *temp_template(const char *path)
{
    size_t plen = strlen(path);
    char *tmp = malloc(plen + 16);
    if (!tmp) return NULL;
    const char *slash = strrchr(path, '/');
    size_t dlen = slash ? (size_t)(slash - path) + 1 : 0;
    memcpy(tmp, path, dlen);
    snprintf(tmp + dlen, plen - dlen + 16, ".%s" SPALL_TEMP_MARK "XXXXXX", path + dlen);
    return tmp;
}

/* Create the temporary of PATH (mode 0666 less 0022: results are shareable); *tmp gets
 * its path (malloc'd), *fd an open descriptor. */
static spall_status temp_make(const char *path, char **tmp, int *fd)
{
    *tmp = temp_template(path);
    if (!*tmp) return SPALL_ERROR(SPALL_ENOMEM, "out of memory writing %s", path);
    *fd = mkstemp(*tmp);
    if (*fd < 0) {
        int e = errno;
        free(*tmp);
        *tmp = NULL;
        return SPALL_ERROR(spall_status_from_errno(e), "cannot create %s: %s", path, strerror(e));
    }
    (void)fchmod(*fd, 0666 & ~(mode_t)0022); /* mkstemp makes 0600 */
    return SPALL_OK;
}

int spall_temp_exists(const char *dir, const char *name)
{
    if (!dir || !name || !name[0]) return 0;
    DIR *dp = opendir(dir[0] ? dir : ".");
    if (!dp) return 0;
    size_t n = strlen(name);
    struct dirent *e;
    int hit = 0;
    while (!hit && (e = readdir(dp)) != NULL) {
        const char *m = e->d_name;
        hit = m[0] == '.' && strlen(m) == n + 12 && !strncmp(m + 1, name, n) &&
              !strncmp(m + 1 + n, SPALL_TEMP_MARK, 5);
    }
    closedir(dp);
    return hit;
}

/* 1 if name is a file a spall result folder holds at its top level: summary.json,
 * report.html, tables (.csv, .mat) and figures (.png, .svg, .pdf). --force removes
 * exactly these (and temporaries), so a new run never inherits an older run's files. */
static int is_spall_result(const char *name)
{
    static const char *const ext[] = {".csv", ".mat", ".png", ".svg", ".pdf"};
    if (!strcmp(name, "summary.json") || !strcmp(name, "report.html")) return 1;
    size_t n = strlen(name);
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
        if (n > 4 && !strcmp(name + n - 4, ext[i])) return 1;
    return 0;
}

/* 1 when DIR/NAME exists (any kind). */
static int has_entry(const char *dir, const char *name)
{
    char *p = join(dir, name);
    struct stat st;
    int r = p && lstat(p, &st) == 0;
    free(p);
    return r;
}

/* Count entries (the lock file aside) and how many are spall temporaries; with remove,
 * delete the temporaries and (remove == 2) the result files. -1 on error. */
static int scan_dir(const char *path, int remove, size_t *nall, size_t *ntemp)
{
    DIR *dp = opendir(path);
    if (!dp) return -1;
    struct dirent *e;
    *nall = *ntemp = 0;
    while ((e = readdir(dp)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (!strcmp(e->d_name, SPALL_OUTDIR_LOCK)) continue;
        (*nall)++;
        int tmp = is_spall_temp(e->d_name);
        if (tmp) (*ntemp)++;
        if ((tmp && remove) || (remove == 2 && is_spall_result(e->d_name))) {
            {
                char *p = join(path, e->d_name);
                struct stat st;
                if (p && lstat(p, &st) == 0 && S_ISREG(st.st_mode)) (void)unlink(p);
                free(p);
            }
        }
    }
    closedir(dp);
    return 0;
}

static void fsync_dir(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
        (void)fsync(fd); /* best effort: some file systems refuse fsync on folders */
        close(fd);
    }
}

/* fsync the folder that holds PATH (its rename durable). */
static void fsync_parent(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash) {
        fsync_dir(".");
        return;
    }
    size_t dlen = (size_t)(slash - path) + 1;
    char *dir = malloc(dlen + 1);
    if (!dir) return;
    memcpy(dir, path, dlen);
    dir[dlen] = '\0';
    fsync_dir(dir);
    free(dir);
}

/* mkdir -p that remembers which folders it made, outermost first. */
static spall_status make_dirs(spall_outdir *d)
{
    char *p = dup_str(d->path);
    if (!p) return SPALL_ERROR(SPALL_ENOMEM, "out of memory preparing %s", d->path);
    size_t len = strlen(p);
    for (size_t i = 1; i <= len; i++) {
        if (p[i] != '/' && p[i] != '\0') continue;
        char save = p[i];
        p[i] = '\0';
        struct stat st;
        if (stat(p, &st) == 0) {
            if (!S_ISDIR(st.st_mode)) {
                spall_status s = SPALL_ERROR(
                    SPALL_EIO, "output folder %s: %s exists and is not a folder", d->path, p);
                free(p);
                return s;
            }
        } else if (mkdir(p, 0777) == 0) {
            if (d->ncreated == d->capcreated) {
                size_t nc = d->capcreated ? 2 * d->capcreated : 16;
                char **nn = realloc(d->created, nc * sizeof *nn);
                if (!nn) {
                    (void)rmdir(p);
                    free(p);
                    return SPALL_ERROR(SPALL_ENOMEM, "out of memory preparing %s", d->path);
                }
                d->created = nn;
                d->capcreated = nc;
            }
            d->created[d->ncreated] = dup_str(p);
            if (!d->created[d->ncreated]) {
                free(p);
                return SPALL_ERROR(SPALL_ENOMEM, "out of memory preparing %s", d->path);
            }
            d->ncreated++;
        } else if (errno != EEXIST) {
            int e = errno;
            free(p);
            return SPALL_ERROR(spall_status_from_errno(e), "cannot create output folder %s: %s",
                               d->path, strerror(e));
        }
        p[i] = save;
    }
    free(p);
    return SPALL_OK;
}

/* Give up the lock: remove the lock file while still holding it, then close. */
static void unlock_dir(spall_outdir *d)
{
    if (d->lock_fd >= 0) {
        if (d->lock_path) (void)unlink(d->lock_path);
        close(d->lock_fd);
        d->lock_fd = -1;
    }
}

/* Take DIR/.spall-lock (flock, exclusive, not waiting) and write this process's id in it.
 * A lock file removed by its holder between our open and our flock is detected by
 * comparing the inode locked with the one the name now points to, and retried. */
static spall_status lock_dir(spall_outdir *d)
{
    d->lock_path = join(d->path, SPALL_OUTDIR_LOCK);
    if (!d->lock_path) return SPALL_ERROR(SPALL_ENOMEM, "out of memory preparing %s", d->path);
    for (int attempt = 0; attempt < 100; attempt++) {
        int fd = open(d->lock_path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0) {
            int e = errno;
            return SPALL_ERROR(spall_status_from_errno(e), "cannot create the lock file %s: %s",
                               d->lock_path, strerror(e));
        }
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            char buf[32] = {0};
            ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
            close(fd);
            if (e == EWOULDBLOCK) {
                long pid = n > 0 ? strtol(buf, NULL, 10) : 0;
                char who[48] = "";
                if (pid > 0) snprintf(who, sizeof who, " (process %ld)", pid);
                return SPALL_ERROR(SPALL_EEXIST,
                                   "output folder %s is being written by another spall run%s: "
                                   "wait for it to finish or choose another folder",
                                   d->path, who);
            }
            return SPALL_ERROR(spall_status_from_errno(e), "cannot lock %s: %s", d->lock_path,
                               strerror(e));
        }
        struct stat a, b;
        if (fstat(fd, &a) == 0 && stat(d->lock_path, &b) == 0 && a.st_dev == b.st_dev &&
            a.st_ino == b.st_ino) {
            char buf[32];
            int n = snprintf(buf, sizeof buf, "%ld\n", (long)getpid());
            if (ftruncate(fd, 0) != 0 || pwrite(fd, buf, (size_t)n, 0) != n) {
                int e = errno;
                (void)unlink(d->lock_path);
                close(fd);
                return SPALL_ERROR(SPALL_ESYS, "writing the lock file %s failed: %s", d->lock_path,
                                   strerror(e));
            }
            d->lock_fd = fd;
            return SPALL_OK;
        }
        close(fd); /* the holder removed it as we locked: try the new one */
    }
    return SPALL_ERROR(SPALL_ESYS, "cannot lock %s: it keeps being replaced", d->lock_path);
}

static void remove_created_dirs(spall_outdir *d)
{
    unlock_dir(d);
    for (size_t i = d->ncreated; i-- > 0;) {
        (void)rmdir(d->created[i]); /* fails harmlessly if something else is inside */
        free(d->created[i]);
        d->created[i] = NULL;
    }
    d->ncreated = 0;
}

static void outdir_free(spall_outdir *d)
{
    unlock_dir(d);
    free(d->lock_path);
    for (size_t i = 0; i < d->ncreated; i++)
        free(d->created[i]);
    free(d->created);
    for (size_t i = 0; i < d->ntemps; i++)
        free(d->temps[i]);
    for (size_t i = 0; i < d->ndone; i++) {
        free(d->done[i]);
        free(d->pend[i]);
    }
    free(d->pend);
    free(d->temps);
    free(d->done);
    free(d->path);
    free(d);
}

/* Steps: validate the path; mkdir -p recording what was made; if DIR already existed,
 * check it is writable and empty (or force); with force remove a stale summary.json and
 * stale temporaries (".NAME.tmp-XXXXXX") left by a killed run. */
spall_status spall_outdir_create(const char *dir, int force, spall_outdir **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_outdir_create: out is NULL");
    *out = NULL;
    if (!dir || !dir[0]) return SPALL_ERROR(SPALL_EINVAL, "output folder: empty path");
    if (strlen(dir) > SPALL_OUTDIR_MAXPATH)
        return SPALL_ERROR(SPALL_EINVAL,
                           "output folder: the path has %zu characters, more than the %d the "
                           "system allows (it begins \"%.48s...\")",
                           strlen(dir), SPALL_OUTDIR_MAXPATH, dir);
    spall_outdir *d = calloc(1, sizeof *d);
    if (!d || !(d->path = dup_str(dir))) {
        free(d);
        return SPALL_ERROR(SPALL_ENOMEM, "out of memory preparing %s", dir);
    }
    d->lock_fd = -1;
    size_t len = strlen(d->path);
    while (len > 1 && d->path[len - 1] == '/')
        d->path[--len] = '\0';

    struct stat st;
    int existed = stat(d->path, &st) == 0;
    if (existed && !S_ISDIR(st.st_mode)) {
        outdir_free(d);
        return SPALL_ERROR(SPALL_EIO, "output folder %s exists and is not a folder", dir);
    }
    spall_status s = make_dirs(d);
    if (s != SPALL_OK) {
        remove_created_dirs(d);
        outdir_free(d);
        return s;
    }
    if (access(d->path, W_OK | X_OK) != 0) {
        int e = errno;
        remove_created_dirs(d);
        outdir_free(d);
        return SPALL_ERROR(spall_status_from_errno(e), "output folder %s is not writable: %s",
                           dir, strerror(e));
    }
    s = lock_dir(d);
    if (s != SPALL_OK) {
        remove_created_dirs(d);
        outdir_free(d);
        return s;
    }
    if (existed) {
        int ne = dir_nonempty(d->path);
        if (ne < 0) {
            int e = errno;
            outdir_free(d);
            return SPALL_ERROR(spall_status_from_errno(e), "cannot list output folder %s: %s", dir,
                               strerror(e));
        }
        size_t nall = 0, ntemp = 0;
        if (ne) (void)scan_dir(d->path, 0, &nall, &ntemp);
        if (ne && nall == 0) ne = 0; /* only the lock file (ours, or a killed run's) */
        if (ne && !force) {
            outdir_free(d);
            if (nall > 0 && ntemp == nall)
                return SPALL_ERROR(SPALL_EEXIST,
                                   "output folder %s holds only %zu temporar%s of an interrupted "
                                   "run (.*.tmp-*): remove them or pass --force",
                                   dir, ntemp, ntemp == 1 ? "y" : "ies");
            return SPALL_ERROR(SPALL_EEXIST,
                               "output folder %s exists and is not empty: choose another "
                               "folder or pass --force to overwrite",
                               dir);
        }
        if (ne && force && ntemp == 0 && !has_entry(d->path, "summary.json") &&
            !has_entry(d->path, "manifest.json")) {
            /* --force replaces a spall result, never a folder of other files (a user's
             * own CSV files would match the result patterns) */
            outdir_free(d);
            return SPALL_ERROR(SPALL_EEXIST,
                               "output folder %s is not a spall result folder (no summary.json, "
                               "no manifest.json, no spall temporaries): --force replaces only "
                               "a spall result; choose a new or empty folder",
                               dir);
        }
        if (ne && force) (void)scan_dir(d->path, 2, &nall, &ntemp);
        if (ne && force) {
            char *summary = join(d->path, "summary.json");
            if (!summary) {
                outdir_free(d);
                return SPALL_ERROR(SPALL_ENOMEM, "out of memory preparing %s", dir);
            }
            if (unlink(summary) != 0 && errno != ENOENT) {
                int e = errno;
                s = SPALL_ERROR(spall_status_from_errno(e), "cannot remove stale %s: %s", summary,
                                strerror(e));
                free(summary);
                outdir_free(d);
                return s;
            }
            free(summary);
        }
    }
    *out = d;
    return SPALL_OK;
}

const char *spall_outdir_path(const spall_outdir *d)
{
    return d ? d->path : "";
}

void spall_outdir_set_partial(spall_outdir *d)
{
    if (d) d->partial = 1;
}

int spall_outdir_is_partial(const spall_outdir *d)
{
    return d ? d->partial : 0;
}

size_t spall_outdir_committed(const spall_outdir *d)
{
    return d ? d->ndone : 0;
}

void spall_outdir_abort(spall_outdir *d)
{
    if (!d) return;
    for (size_t i = 0; i < d->ntemps; i++)
        if (d->temps[i]) (void)unlink(d->temps[i]);
    for (size_t i = 0; i < d->ndone; i++)
        (void)unlink(d->pend[i] ? d->pend[i] : d->done[i]);
    remove_created_dirs(d);
    outdir_free(d);
}

/* Publish every committed file: rename each hidden temporary onto its name, in commit
 * order (summary.json, committed last, arrives last), then fsync the folder once. */
static spall_status publish(spall_outdir *d)
{
    for (size_t i = 0; i < d->ndone; i++) {
        if (!d->pend[i]) continue;
        if (rename(d->pend[i], d->done[i]) != 0) {
            int e = errno;
            return SPALL_ERROR(SPALL_ESYS, "cannot rename %s onto %s: %s", d->pend[i], d->done[i],
                               strerror(e));
        }
        free(d->pend[i]);
        d->pend[i] = NULL;
    }
    fsync_dir(d->path);
    return SPALL_OK;
}

spall_status spall_outdir_close(spall_outdir *d)
{
    if (!d) return SPALL_OK;
    for (size_t i = 0; i < d->ntemps; i++) {
        if (d->temps[i]) {
            spall_status s =
                SPALL_ERROR(SPALL_EINTERNAL, "output folder %s closed with temporary %s still open",
                            d->path, d->temps[i]);
            return s;
        }
    }
    spall_status s = publish(d);
    if (s != SPALL_OK) {
        spall_outdir_abort(d); /* nothing half-published is left */
        return s;
    }
    outdir_free(d);
    return SPALL_OK;
}

/* Record FINAL (owned by d from now on) as committed, published from TMP (owned too; NULL
 * when the file already has its final name). */
static spall_status add_done(spall_outdir *d, char *final, char *tmp)
{
    if (d->ndone == d->capdone) {
        size_t nc = d->capdone ? 2 * d->capdone : 8;
        char **nd = realloc(d->done, nc * sizeof *nd);
        if (nd) d->done = nd;
        char **np = nd ? realloc(d->pend, nc * sizeof *np) : NULL;
        if (np) d->pend = np;
        if (!nd || !np) {
            if (tmp) (void)unlink(tmp);
            spall_status s = SPALL_ERROR(SPALL_ENOMEM, "out of memory recording %s", final);
            free(final);
            free(tmp);
            return s;
        }
        d->capdone = nc;
    }
    d->done[d->ndone] = final;
    d->pend[d->ndone++] = tmp;
    return SPALL_OK;
}

/* Reserve a temporary path in d and register it. Internal, used by afile and spools. */
static spall_status reserve_temp(spall_outdir *d, const char *name, int *fd_out, size_t *slot)
{
    if (d->ntemps == d->captemps) {
        size_t nc = d->captemps ? 2 * d->captemps : 8;
        char **nt = realloc(d->temps, nc * sizeof *nt);
        if (!nt) return SPALL_ERROR(SPALL_ENOMEM, "out of memory opening %s/%s", d->path, name);
        d->temps = nt;
        d->captemps = nc;
    }
    char *final = join(d->path, name);
    if (!final) return SPALL_ERROR(SPALL_ENOMEM, "out of memory opening %s/%s", d->path, name);
    char *tmp = NULL;
    int fd = -1;
    spall_status s = temp_make(final, &tmp, &fd);
    free(final);
    /* inside a folder this run holds, any failure to create a file is a system one */
    if (s == SPALL_EIO) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", spall_last_error());
        return SPALL_ERROR(SPALL_ESYS, "%s", msg);
    }
    if (s != SPALL_OK) return s;
    d->temps[d->ntemps] = tmp;
    *slot = d->ntemps++;
    *fd_out = fd;
    return SPALL_OK;
}

static void release_temp(spall_outdir *d, size_t slot, int remove)
{
    if (d->temps[slot]) {
        if (remove) (void)unlink(d->temps[slot]);
        free(d->temps[slot]);
        d->temps[slot] = NULL;
    }
}

spall_status spall_afile_open(spall_outdir *d, const char *name, spall_afile **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_afile_open: out is NULL");
    *out = NULL;
    if (!d) return SPALL_ERROR(SPALL_EINVAL, "spall_afile_open: no output folder");
    if (!name || !name[0] || strchr(name, '/') || !strcmp(name, ".") || !strcmp(name, ".."))
        return SPALL_ERROR(SPALL_EINVAL, "output file name \"%s\": must be a plain file name",
                           name ? name : "(null)");
    spall_afile *f = calloc(1, sizeof *f);
    if (!f) return SPALL_ERROR(SPALL_ENOMEM, "out of memory opening %s/%s", d->path, name);
    f->dir = d;
    f->final = join(d->path, name);
    if (!f->final) {
        free(f);
        return SPALL_ERROR(SPALL_ENOMEM, "out of memory opening %s/%s", d->path, name);
    }
    int fd;
    spall_status s = reserve_temp(d, name, &fd, &f->slot);
    if (s != SPALL_OK) {
        free(f->final);
        free(f);
        return s;
    }
    f->fp = fdopen(fd, "wb");
    if (!f->fp) {
        int e = errno;
        close(fd);
        release_temp(d, f->slot, 1);
        s = SPALL_ERROR(SPALL_ESYS, "cannot open %s for writing: %s", f->final, strerror(e));
        free(f->final);
        free(f);
        return s;
    }
    *out = f;
    return SPALL_OK;
}

FILE *spall_afile_fp(spall_afile *f)
{
    return f ? f->fp : NULL;
}

const char *spall_afile_tmp_path(const spall_afile *f)
{
    return f ? f->dir->temps[f->slot] : NULL;
}

spall_status spall_afile_detach(spall_afile *f)
{
    if (!f || !f->fp) return SPALL_OK;
    int bad = ferror(f->fp);
    int e = 0;
    if (fclose(f->fp) != 0) {
        bad = 1;
        e = errno;
    }
    f->fp = NULL;
    if (bad)
        return SPALL_ERROR(SPALL_ESYS, "writing %s failed: %s", f->final,
                           e ? strerror(e) : "stream error");
    return SPALL_OK;
}

/* Steps: flush + ferror check; fsync the data; close; record the name as committed
 * with its temporary (close renames it onto the final name and fsyncs the folder). On any failure the temporary is
 * removed and the error names the final path and the errno text. */
spall_status spall_afile_commit(spall_afile *f)
{
    if (!f) return SPALL_ERROR(SPALL_EINVAL, "spall_afile_commit: NULL file");
    spall_outdir *d = f->dir;
    const char *tmp = d->temps[f->slot];
    spall_status s = SPALL_OK;
    int e = 0;
    if (f->fp) {
        if (fflush(f->fp) != 0 || ferror(f->fp)) {
            e = errno;
            s = SPALL_ERROR(SPALL_ESYS, "writing %s failed: %s", f->final,
                            e ? strerror(e) : "stream error");
        } else if (fsync(fileno(f->fp)) != 0 && errno != EINVAL) {
            e = errno;
            s = SPALL_ERROR(SPALL_ESYS, "fsync of %s failed: %s", f->final, strerror(e));
        }
        if (fclose(f->fp) != 0 && s == SPALL_OK) {
            e = errno;
            s = SPALL_ERROR(SPALL_ESYS, "closing %s failed: %s", f->final, strerror(e));
        }
        f->fp = NULL;
    } else {
        /* detached: written by name by another library; reopen to fsync */
        int fd = open(tmp, O_RDONLY);
        if (fd < 0) {
            e = errno;
            s = SPALL_ERROR(SPALL_ESYS, "cannot reopen %s: %s", tmp, strerror(e));
        } else {
            if (fsync(fd) != 0 && errno != EINVAL) {
                e = errno;
                s = SPALL_ERROR(SPALL_ESYS, "fsync of %s failed: %s", f->final, strerror(e));
            }
            close(fd);
        }
    }
    if (s != SPALL_OK) {
        release_temp(d, f->slot, 1);
        free(f->final);
        free(f);
        return s;
    }
    if (!d->defer && rename(tmp, f->final) != 0) {
        e = errno;
        s = SPALL_ERROR(SPALL_ESYS, "cannot rename %s onto %s: %s", tmp, f->final, strerror(e));
        release_temp(d, f->slot, 1);
        free(f->final);
        free(f);
        return s;
    }
    char *t = NULL;
    if (d->defer) { /* complete and durable under its hidden name: close publishes it */
        t = d->temps[f->slot];
        d->temps[f->slot] = NULL;
    } else {
        release_temp(d, f->slot, 0);
        fsync_dir(d->path);
    }
    s = add_done(d, f->final, t); /* ownership of both moves to d */
    free(f);
    return s;
}

void spall_outdir_set_deferred(spall_outdir *d, int on)
{
    if (d) d->defer = on != 0;
}

void spall_afile_abort(spall_afile *f)
{
    if (!f) return;
    if (f->fp) fclose(f->fp);
    release_temp(f->dir, f->slot, 1);
    free(f->final);
    free(f);
}

spall_status spall_outdir_write_file(spall_outdir *d, const char *name, const void *data,
                                     size_t len)
{
    spall_afile *f;
    spall_status s = spall_afile_open(d, name, &f);
    if (s != SPALL_OK) return s;
    if (len && fwrite(data, 1, len, f->fp) != len) {
        int e = errno;
        s = SPALL_ERROR(SPALL_ESYS, "writing %s failed: %s", f->final, strerror(e));
        spall_afile_abort(f);
        return s;
    }
    return spall_afile_commit(f);
}

/* ---- spools: hidden binary temporaries registered with the folder (internal) */

spall_status spall_outdir_spool_open(spall_outdir *d, const char *name, FILE **fp, size_t *slot)
{
    int fd;
    spall_status s = reserve_temp(d, name, &fd, slot);
    if (s != SPALL_OK) return s;
    *fp = fdopen(fd, "w+b");
    if (!*fp) {
        int e = errno;
        close(fd);
        release_temp(d, *slot, 1);
        return SPALL_ERROR(SPALL_ESYS, "cannot open spool %s/%s: %s", d->path, name, strerror(e));
    }
    return SPALL_OK;
}

void spall_outdir_spool_remove(spall_outdir *d, size_t slot)
{
    release_temp(d, slot, 1);
}

const char *spall_outdir_temp_path(const spall_outdir *d, size_t slot)
{
    return d->temps[slot];
}

/* ---- one atomic write of a whole buffer, without a folder object (sweep records written
 * by many threads, the report): the same steps as spall_afile_commit */

spall_status spall_file_write_atomic(const char *path, const void *data, size_t len)
{
    if (!path || !path[0]) return SPALL_ERROR(SPALL_EINVAL, "atomic write: empty path");
    char *tmp = NULL;
    int fd = -1;
    spall_status s = temp_make(path, &tmp, &fd);
    if (s != SPALL_OK) return s;
    const unsigned char *p = (const unsigned char *)data;
    size_t left = len;
    int e = 0;
    const char *what = "writing";
    while (left) {
        ssize_t w = write(fd, p, left);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            e = w < 0 ? errno : EIO;
            break;
        }
        p += w;
        left -= (size_t)w;
    }
    if (!e && fsync(fd) != 0 && errno != EINVAL) {
        e = errno;
        what = "fsync of";
    }
    if (close(fd) != 0 && !e) {
        e = errno;
        what = "closing";
    }
    if (!e && rename(tmp, path) != 0) {
        e = errno;
        what = "renaming into place";
    }
    if (e) {
        (void)unlink(tmp);
        free(tmp);
        return SPALL_ERROR(SPALL_ESYS, "%s %s failed: %s", what, path, strerror(e));
    }
    free(tmp);
    fsync_parent(path);
    return SPALL_OK;
}

spall_status spall_temp_create(const char *path, char **tmp)
{
    if (!tmp) return SPALL_ERROR(SPALL_EINVAL, "spall_temp_create: tmp is NULL");
    *tmp = NULL;
    if (!path || !path[0]) return SPALL_ERROR(SPALL_EINVAL, "temporary file: empty path");
    int fd = -1;
    spall_status s = temp_make(path, tmp, &fd);
    if (s == SPALL_OK) close(fd);
    return s;
}

spall_status spall_temp_publish(char *tmp, const char *path, spall_status st)
{
    if (!tmp) return st;
    if (st == SPALL_OK) {
        int e = 0;
        const char *what = "fsync of";
        int fd = open(tmp, O_RDONLY);
        if (fd < 0) {
            e = errno;
            what = "reopening";
        } else {
            if (fsync(fd) != 0 && errno != EINVAL) e = errno;
            close(fd);
        }
        if (!e && rename(tmp, path) != 0) {
            e = errno;
            what = "renaming into place";
        }
        if (e) st = SPALL_ERROR(SPALL_ESYS, "%s %s failed: %s", what, path, strerror(e));
        else fsync_parent(path);
    }
    if (st != SPALL_OK) (void)unlink(tmp);
    free(tmp);
    return st;
}

void spall_dir_remove_results(const char *dir)
{
    size_t nall, ntemp;
    if (dir && dir[0]) (void)scan_dir(dir, 2, &nall, &ntemp);
}

void spall_dir_remove_temps(const char *dir)
{
    size_t nall, ntemp;
    if (dir && dir[0]) (void)scan_dir(dir, 1, &nall, &ntemp);
}

/* Concurrency of the signal workspaces: FFTW's planner is not thread-safe, so spall serialises
 * plan creation with one mutex (src/signal/fft.c). Four threads create and destroy envelope
 * workspaces of different lengths at the same time and each must still get the closed-form
 * squared-envelope line of an AM carrier (2 m A^2 at fm, see test_signal.c). The kurtogram
 * must be bit-for-bit the same with 1 and 2 OpenMP threads set, and when two threads compute
 * maps of the same record at once, each in its own workspace (as the records of
 * `spall analyze --batch --threads 2` do). */
#include <math.h>
#include <omp.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/signal.h"

#define PI 3.14159265358979323846

typedef struct job {
    size_t n;      /* record length, fs/n = 0.1 Hz x an integer */
    double result; /* SES at fm */
    int status;
} job;

static void *worker(void *arg)
{
    job *j = arg;
    double fs = 12000.0, fc = 3000.0, fm = 97.0, m = 0.45, A = 1.7;
    double *x = malloc(j->n * sizeof *x), *spec = malloc((j->n / 2 + 1) * sizeof *spec);
    j->status = -1;
    if (!x || !spec) goto out;
    for (size_t i = 0; i < j->n; i++) {
        double t = (double)i / fs;
        x[i] = A * (1.0 + m * cos(2.0 * PI * fm * t)) * cos(2.0 * PI * fc * t);
    }
    for (int rep = 0; rep < 5; rep++) { /* create/free repeatedly to collide in the planner */
        spall_envelope *e = NULL;
        if (spall_envelope_create(j->n, "hann", &e) != SPALL_OK) goto out;
        spall_envelope_spectrum(e, x, fs, 0.0, 0.0, 0, 1, spec);
        j->result = spec[(size_t)(fm * (double)j->n / fs + 0.5)];
        spall_envelope_free(e);
    }
    j->status = 0;
out:
    free(x);
    free(spec);
    return NULL;
}

typedef struct kjob {
    const double *x;
    size_t n;
    double *kurt; /* the map's kurtosis values, malloc'd; NULL on failure */
} kjob;

static void *kworker(void *arg)
{
    kjob *j = arg;
    spall_kurtogram *k = NULL;
    if (spall_kurtogram_create(j->n, 7, &k) != SPALL_OK) return NULL;
    for (int rep = 0; rep < 3 && spall_kurtogram_compute(k, j->x, 1.0, 0.0, NULL) == SPALL_OK; rep++)
        if (rep == 2) {
            const spall_kurtogram_map *m = spall_kurtogram_get_map(k);
            if ((j->kurt = malloc(m->nkurt * sizeof *j->kurt))) memcpy(j->kurt, m->kurt, m->nkurt * sizeof *j->kurt);
        }
    spall_kurtogram_free(k);
    return NULL;
}

int main(void)
{
    job jobs[4] = {{24000, 0, 0}, {36000, 0, 0}, {48000, 0, 0}, {60000, 0, 0}};
    pthread_t th[4];
    for (int i = 0; i < 4; i++)
        pthread_create(&th[i], NULL, worker, &jobs[i]);
    for (int i = 0; i < 4; i++)
        pthread_join(th[i], NULL);
    for (int i = 0; i < 4; i++) {
        char what[96];
        snprintf(what, sizeof what, "thread %d (n = %zu): SES at fm = 2 m A^2", i, jobs[i].n);
        CHECK_INT("thread finished", 0, jobs[i].status);
        CHECK_CLOSE(what, 2.0 * 0.45 * 1.7 * 1.7, jobs[i].result, 1e-9);
    }

    size_t n = 1 << 17;
    double *x = malloc(n * sizeof *x), *k1 = NULL;
    unsigned s = 12345u;
    for (size_t i = 0; i < n; i++) {
        s = s * 1103515245u + 12345u;
        x[i] = ((double)(s >> 8) / 16777216.0 - 0.5) + ((i % 977) < 3 ? 4.0 : 0.0);
    }
    spall_kurtogram *k = NULL;
    spall_kurtogram_create(n, 7, &k);
    const spall_kurtogram_map *m = spall_kurtogram_get_map(k);
    omp_set_num_threads(1);
    spall_kurtogram_compute(k, x, 1.0, 0.0, NULL);
    k1 = malloc(m->nkurt * sizeof *k1);
    memcpy(k1, m->kurt, m->nkurt * sizeof *k1);
    omp_set_num_threads(2);
    spall_kurtogram_compute(k, x, 1.0, 0.0, NULL);
    long diff = 0;
    for (size_t i = 0; i < m->nkurt; i++)
        diff += (k1[i] != m->kurt[i]);
    CHECK_INT("kurtogram bands differing between 1 and 2 threads", 0, diff);
    kjob kj[2];
    pthread_t kt[2];
    for (int i = 0; i < 2; i++) {
        kj[i].x = x;
        kj[i].n = n;
        kj[i].kurt = NULL;
        pthread_create(&kt[i], NULL, kworker, &kj[i]);
    }
    for (int i = 0; i < 2; i++) pthread_join(kt[i], NULL);
    for (int i = 0; i < 2; i++) {
        long dk = kj[i].kurt ? 0 : -1;
        for (size_t q = 0; kj[i].kurt && q < m->nkurt; q++) dk += (k1[q] != kj[i].kurt[q]);
        char what[96];
        snprintf(what, sizeof what, "kurtogram in thread %d of 2 at once: bands differing from the serial map", i);
        CHECK_INT(what, 0, dk);
        free(kj[i].kurt);
    }
    spall_kurtogram_free(k);
    free(k1);
    free(x);
    return check_summary();
}

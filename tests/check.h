/* spall test harness: every check prints what it expected and what it got, at full
 * precision, and the program ends with "N passed, N failed". Exit status is non-zero
 * when any check failed (or none ran); 77 when every check was skipped. Every check line
 * is flushed as it is printed (ctest pipes stdout), so a test that crashes keeps them.
 * Header-only so that each tests/test_*.c is one executable. */
#ifndef SPALL_TEST_CHECK_H
#define SPALL_TEST_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int check_passed_ = 0, check_failed_ = 0, check_skipped_ = 0;

/* |got - expected| <= rtol*|expected| + atol */
static inline int check_close_(const char *what, double expected, double got, double rtol,
                               double atol, const char *file, int line)
{
    double err = fabs(got - expected);
    int ok = isfinite(got) && err <= rtol * fabs(expected) + atol;
    printf("%s %s: expected %.12g, got %.12g (rel err %.3g, tol rel %.3g abs %.3g)  [%s:%d]\n",
           ok ? "PASS" : "FAIL", what, expected, got,
           expected != 0.0 ? err / fabs(expected) : err, rtol, atol, file, line);
    fflush(stdout);
    if (ok)
        check_passed_++;
    else
        check_failed_++;
    return ok;
}

static inline int check_true_(const char *what, int cond, const char *detail, const char *file,
                              int line)
{
    printf("%s %s%s%s  [%s:%d]\n", cond ? "PASS" : "FAIL", what, detail ? ": " : "",
           detail ? detail : "", file, line);
    fflush(stdout);
    if (cond)
        check_passed_++;
    else
        check_failed_++;
    return cond;
}

static inline int check_int_(const char *what, long expected, long got, const char *file, int line)
{
    int ok = expected == got;
    printf("%s %s: expected %ld, got %ld  [%s:%d]\n", ok ? "PASS" : "FAIL", what, expected, got,
           file, line);
    fflush(stdout);
    if (ok)
        check_passed_++;
    else
        check_failed_++;
    return ok;
}

static inline int check_str_contains_(const char *what, const char *haystack, const char *needle,
                                      const char *file, int line)
{
    int ok = haystack && needle && strstr(haystack, needle) != NULL;
    printf("%s %s: expected text containing \"%s\", got \"%s\"  [%s:%d]\n", ok ? "PASS" : "FAIL",
           what, needle ? needle : "(null)", haystack ? haystack : "(null)", file, line);
    fflush(stdout);
    if (ok)
        check_passed_++;
    else
        check_failed_++;
    return ok;
}

#define CHECK_CLOSE(what, expected, got, rtol)                                                     \
    check_close_((what), (expected), (got), (rtol), 0.0, __FILE__, __LINE__)
#define CHECK_CLOSE_ABS(what, expected, got, atol)                                                 \
    check_close_((what), (expected), (got), 0.0, (atol), __FILE__, __LINE__)
#define CHECK_TRUE(what, cond, detail) check_true_((what), (cond), (detail), __FILE__, __LINE__)
#define CHECK_INT(what, expected, got) check_int_((what), (expected), (got), __FILE__, __LINE__)
#define CHECK_CONTAINS(what, hay, needle)                                                          \
    check_str_contains_((what), (hay), (needle), __FILE__, __LINE__)
#define CHECK_SKIP(what, why)                                                                      \
    do {                                                                                           \
        printf("SKIP %s: %s\n", (what), (why));                                                    \
        fflush(stdout);                                                                            \
        check_skipped_++;                                                                          \
    } while (0)

/* A number the docs quote from this test: printed as "VALUE id = v unit" (all digits), read
 * by validation/validate.py for the claims with `value = "id"` of a [[run]] with `test`
 * (validation/claims.toml), so that the docs' copy of it is checked, never typed by hand. */
static inline void check_value_(const char *id, double v, const char *unit)
{
    printf("VALUE %s = %.17g%s%s\n", id, v, unit && *unit ? " " : "", unit ? unit : "");
    fflush(stdout);
}
#define CHECK_VALUE(id, v, unit) check_value_((id), (v), (unit))

/* Parts of a test that may be skipped as a whole are ctest entries of their own (a line
 * "/\* ctest part: NAME *\/" in the source; CMakeLists.txt runs them as "test --part NAME").
 * check_part(argc, argv, "NAME") says whether to run part NAME: with "--part NAME", only that
 * part runs; without --part, every part but the named ones. NULL is the unnamed rest. */
static inline int check_part(int argc, char **argv, const char *name)
{
    const char *want = NULL;
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--part") == 0) want = argv[i + 1];
    if (!want) return name == NULL;
    return name && strcmp(want, name) == 0;
}

/* Exit status of a test whose every check was skipped (CMakeLists.txt gives it to ctest
 * as SKIP_RETURN_CODE, so that the summary says "Skipped", not "Passed"). */
#define CHECK_SKIP_EXIT 77

/* Print the closing line and return the exit status for main(): 1 when a check failed,
 * CHECK_SKIP_EXIT when nothing ran but skips, else 0. */
static inline int check_summary(void)
{
    if (check_skipped_)
        printf("%d passed, %d failed, %d skipped\n", check_passed_, check_failed_, check_skipped_);
    else
        printf("%d passed, %d failed\n", check_passed_, check_failed_);
    if (check_failed_) return 1;
    if (check_skipped_ && !check_passed_) return CHECK_SKIP_EXIT;
    if (!check_passed_) {
        printf("FAIL no check ran\n");
        return 1;
    }
    return 0;
}

#endif

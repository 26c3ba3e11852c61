/* Tests of the report page (include/spall/report.h): a page with every kind of item is
 * written to build/test_report_out/report.html; it must name every figure file (URL-
 * encoded), escape text, balance its tags, reference nothing on the network, flag a
 * missing figure, leave no temporary file, overwrite atomically and report errors.
 * The page is opened in headless Chromium by test_report_chromium.c. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/report.h"
#include "spall/io.h"
#include "test_plot_util.h"
#include "test_report_util.h"

int main(void)
{
    char dir[1024], path[1200];
    snprintf(dir, sizeof dir, "%s/test_report_out", SPALL_BINARY_DIR);
    snprintf(path, sizeof path, "%s/report.html", dir);
    if (!tp_fresh_dir(dir)) {
        printf("FAIL cannot create %s\n", dir);
        return 1;
    }
    spall_status st = tr_build(dir, path);
    CHECK_INT("report: build and write", SPALL_OK, st);
    if (st != SPALL_OK) printf("  error: %s\n", spall_last_error());
    size_t n = 0;
    char *h = tp_read_file(path, &n);
    CHECK_TRUE("report: file exists", h != NULL, path);
    if (!h) return check_summary();

    CHECK_TRUE("report: starts with <!DOCTYPE html>", strncmp(h, "<!DOCTYPE html>", 15) == 0, NULL);
    CHECK_TRUE("report: ends with </html>", n >= 8 && strcmp(h + n - 8, "</html>\n") == 0, NULL);
    CHECK_TRUE("report: declares UTF-8", strstr(h, "<meta charset=\"utf-8\">") != NULL, NULL);
    /* every figure file by name (a space is %20 in a URL, RFC 3986) */
    CHECK_TRUE("report: <img> spectrum.png", strstr(h, "<img src=\"spectrum.png\"") != NULL, NULL);
    CHECK_TRUE("report: link spectrum.svg", strstr(h, "href=\"spectrum.svg\"") != NULL, NULL);
    CHECK_TRUE("report: <img> orbit.png", strstr(h, "<img src=\"orbit.png\"") != NULL, NULL);
    CHECK_TRUE("report: <img> my%20bifurcation.png",
               strstr(h, "<img src=\"my%20bifurcation.png\"") != NULL, NULL);
    CHECK_TRUE("report: link my%20bifurcation.pdf",
               strstr(h, "href=\"my%20bifurcation.pdf\"") != NULL, NULL);
    CHECK_INT("report: <img> count = the 3 rendered figures", 3, tp_count(h, "<img "));
    CHECK_TRUE("report: missing figure flagged",
               strstr(h, "figure file missing: nothere.png") != NULL, NULL);
    /* escaping (HTML 5, 13.1.2.6: & < > " in text and attributes) */
    CHECK_TRUE("report: title escaped",
               strstr(h, "<title>Outer race &lt;2 mm&gt; &amp; &quot;co&quot;</title>") != NULL,
               NULL);
    CHECK_TRUE("report: no raw <2 mm>", strstr(h, "<2 mm>") == NULL, NULL);
    CHECK_TRUE("report: case text escaped", strstr(h, "# defect &lt; 2 mm &amp; outer") != NULL,
               NULL);
    CHECK_TRUE("report: note escaped", strstr(h, "synthetic signal &lt;test&gt;") != NULL, NULL);
    /* structure: 5 sections, tables balanced, rows = 7 (frequency table) + 2 + 3 (kv) */
    CHECK_INT("report: <section count", 5, tp_count(h, "<section "));
    CHECK_INT("report: </section> count", 5, tp_count(h, "</section>"));
    CHECK_INT("report: <table count (1 grid + 2 key/value)", 3, tp_count(h, "<table "));
    CHECK_INT("report: </table> count", 3, tp_count(h, "</table>"));
    CHECK_INT("report: <tr> count (7 + 2 + 3)", 12, tp_count(h, "<tr>"));
    CHECK_INT("report: </tr> count", 12, tp_count(h, "</tr>"));
    CHECK_INT("report: <figure> count = </figure>", tp_count(h, "<figure>"),
              tp_count(h, "</figure>"));
    CHECK_INT("report: contents entries = sections", 5, tp_count(h, "<li><a href=\"#s"));
    CHECK_TRUE("report: verdict box",
               strstr(h, "<div class=\"verdict\"><strong>Verdict:</strong> outer-race defect") !=
                   NULL,
               NULL);
    CHECK_TRUE("report: counters row",
               strstr(h, "<th scope=\"row\">rhs calls</th><td>493824</td>") != NULL, NULL);
    /* nothing on the network, nothing external */
    CHECK_TRUE("report: no http:// or https://",
               strstr(h, "http://") == NULL && strstr(h, "https://") == NULL, NULL);
    CHECK_TRUE("report: no <link> and no external script",
               strstr(h, "<link") == NULL && strstr(h, "<script src") == NULL, NULL);
    CHECK_TRUE("report: no placeholder byte left", memchr(h, '\x01', n) == NULL, NULL);
    free(h);

    /* the standard frequency table: seed S0 Table 2 (Zhao et al. 2019), orders = f / 200 Hz */
    {
        spall_report *rf = NULL;
        spall_report_create("freqs", &rf);
        spall_freqs fr;
        memset(&fr, 0, sizeof fr);
        fr.shaft = 200.0, fr.ftf = 79.745, fr.bpfo = 717.702, fr.bpfi = 1082.298, fr.bsf = 473.44,
        fr.bsf2 = 946.88;
        CHECK_INT("freqs table: status", SPALL_OK, spall_report_freqs_table(rf, "S0", &fr));
        char fp[1300];
        snprintf(fp, sizeof fp, "%s/freqs.html", dir);
        spall_report_write(rf, fp);
        spall_report_free(rf);
        char *t = tp_read_file(fp, NULL);
        const char *r1 = "<td>BPFO (outer race)</td><td>717.702</td><td>3.5885</td>";
        const char *r2 = "<td>BPFI (inner race)</td><td>1082.298</td><td>5.4115</td>";
        const char *r3 = "<td>2xBSF (element defect)</td><td>946.88</td><td>4.7344</td>";
        CHECK_TRUE("freqs table: BPFO row, order 717.702 / 200 = 3.5885", t && strstr(t, r1), r1);
        CHECK_TRUE("freqs table: BPFI row, order 1082.298 / 200 = 5.4115", t && strstr(t, r2), r2);
        CHECK_TRUE("freqs table: 2xBSF row, order 946.88 / 200 = 4.7344", t && strstr(t, r3), r3);
        free(t);
    }

    /* overwrite atomically, and no temporary file is left behind */
    st = tr_build(dir, path);
    CHECK_INT("report: second write over the first", SPALL_OK, st);
    DIR *d = opendir(dir);
    int leftovers = 0;
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) != NULL)
            if (spall_temp_is(e->d_name) || strstr(e->d_name, "tmp")) leftovers++;
        closedir(d);
    }
    CHECK_INT("report: temporary files left", 0, leftovers);

    /* errors */
    spall_report *r = NULL;
    CHECK_INT("report: create", SPALL_OK, spall_report_create("x", &r));
    char bad[1300];
    snprintf(bad, sizeof bad, "%s/no_such_dir/report.html", dir);
    st = spall_report_write(r, bad);
    CHECK_INT("report: write into a missing folder -> SPALL_EIO", SPALL_EIO, st);
    CHECK_CONTAINS("report: message names the path", spall_last_error(), "no_such_dir/report.html");
    CHECK_INT("report: figure without PNG or SVG -> SPALL_EINVAL", SPALL_EINVAL,
              spall_report_figure(r, "a", SPALL_PLOT_PDF, "pdf only"));
    CHECK_INT("report: empty table -> SPALL_EINVAL", SPALL_EINVAL,
              spall_report_table(r, "t", 0, 2, NULL, 0));
    spall_report_free(r);
    spall_report_free(NULL);
    printf("report is %s\n", path);
    return check_summary();
}

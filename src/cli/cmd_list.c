/* spall list: what the registries hold — models, integrators, contact laws, defect profiles,
 * drop models, traction curves, spectral windows, plot types. The same tables feed name
 * lookup and the error messages that list valid names. */
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "spall/contact.h"
#include "spall/defect.h"
#include "spall/integrator.h"
#include "spall/model.h"
#include "spall/plot.h"
#include "spall/signal.h"
#include "spall/traction.h"

static const char *const kinds[] = {"models", "integrators", "contact-laws", "profiles", "drops",
                                    "traction", "windows", "plots"};

static void list(const char *what, int json, cJSON *arr)
{
    char line[256];
    (void)line;
#define ROW(name, doc)                                                                             \
    do {                                                                                           \
        if (json) {                                                                                \
            cJSON *o = cJSON_CreateObject();                                                       \
            cJSON_AddStringToObject(o, "kind", what);                                              \
            cJSON_AddStringToObject(o, "name", name);                                              \
            cJSON_AddStringToObject(o, "doc", doc);                                                \
            cJSON_AddItemToArray(arr, o);                                                          \
        } else                                                                                     \
            printf("  %-22s %s\n", name, doc);                                                     \
    } while (0)
    if (!json) printf("%s:\n", what);
    if (!strcmp(what, "models"))
        for (size_t i = 0; i < spall_model_count(); i++) ROW(spall_model_get(i)->name, spall_model_get(i)->doc);
    if (!strcmp(what, "integrators"))
        for (size_t i = 0; i < spall_integrator_count(); i++) {
            const spall_integrator_type *t = spall_integrator_get(i);
            char doc[256];
            snprintf(doc, sizeof doc, "order %d, %s; %s", t->order, t->adaptive ? "adaptive" : "fixed step", t->doc);
            ROW(t->name, doc);
        }
    if (!strcmp(what, "contact-laws"))
        for (size_t i = 0; i < spall_contact_law_count(); i++) ROW(spall_contact_law_get(i)->name, spall_contact_law_get(i)->doc);
    if (!strcmp(what, "profiles"))
        for (size_t i = 0; i < spall_defect_profile_count(); i++)
            ROW(spall_defect_profile_get(i)->name, spall_defect_profile_get(i)->doc);
    if (!strcmp(what, "drops")) {
        static const char *const doc[] = {"(D/2)(1 - cos(W/D)), seed 000 eq. (15)", "D/2 - sqrt(D^2/4 - W^2/4), flat race",
                                          "chord corrected for the race curvature (geometry derived, docs/models.md)",
                                          "finite element size: smooth entry, impact at the trailing edge (Moazen Ahmadi, Petersen & Howard 2015)"};
        for (int i = 0; i < 4; i++) ROW(spall_drop_model_name((spall_drop_model)i), doc[i]);
    }
    if (!strcmp(what, "traction"))
        for (size_t i = 0; i < spall_traction_count(); i++) ROW(spall_traction_get(i)->name, spall_traction_get(i)->doc);
    if (!strcmp(what, "windows"))
        for (size_t i = 0; i < spall_window_count(); i++) ROW(spall_window_at(i)->name, spall_window_at(i)->doc);
    if (!strcmp(what, "plots"))
        for (size_t i = 0; i < spall_plot_type_count(); i++)
            ROW(spall_plot_type_get(i)->name, spall_plot_type_get(i)->description);
#undef ROW
}

int cmd_list(int argc, char **argv)
{
    int json = 0;
    const char *only = NULL;
    for (int i = 1; i < argc; i++) {
        if (cli_is(argv[i], "--json")) {
            json = 1;
            continue;
        }
        int found = 0;
        for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
            if (!strcmp(argv[i], kinds[k])) found = 1;
        if (!found || only)
            return cli_usage_error("list", "'%s': give one of models, integrators, contact-laws, profiles, "
                                           "drops, traction, windows, plots (or nothing for all)", argv[i]);
        only = argv[i];
    }
    cJSON *arr = json ? cJSON_CreateArray() : NULL;
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        if (!only || !strcmp(only, kinds[k])) list(kinds[k], json, arr);
    if (json) return cli_print_json(arr);
    return 0;
}

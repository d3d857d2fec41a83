/* reseal: rewrites DIR/manifest.json for the files it lists as they are now. A test helper:
 * a test edits a file of a result folder (a NaN, a cut) and reseals it, so that the checks
 * behind the manifest (hd_csv, hd_rundir) are reached. Usage: reseal DIR */
#include <stdio.h>
#include <stdlib.h>

#include "hd_manifest.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: reseal DIR\n");
        return 2;
    }
    hd_manifest *m = malloc(sizeof *m);
    hd_error err = {0};
    if (!m || hd_manifest_read(argv[1], m, &err) != HD_OK) {
        fprintf(stderr, "reseal: %s\n", err.msg);
        return 1;
    }
    for (int k = 0; k < m->n; k++) {
        hd_manifest_entry now;
        if (hd_manifest_entry_of(argv[1], m->e[k].name, m->e[k].part, &now, &err) != HD_OK) {
            fprintf(stderr, "reseal: %s\n", err.msg);
            return 1;
        }
        m->e[k] = now;
    }
    int rc = hd_manifest_write(argv[1], m, &err) == HD_OK ? 0 : 1;
    if (rc) fprintf(stderr, "reseal: %s\n", err.msg);
    free(m);
    return rc;
}

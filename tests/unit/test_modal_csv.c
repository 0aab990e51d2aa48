/*
 * test_modal_csv.c — the modes tables carry every digit of the results:
 * each number of modes.csv and mode_shapes.csv reads back (strtod) to the
 * very double the eigen-solver gave (printed "%.17g", which round-trips),
 * and no damping ratio of an undamped rotor prints as "-0". Before, the
 * frequencies had 10 significant digits and the shapes 8.
 *
 * The rotor: a uniform steel shaft on two bearings, undamped (ζ = 0).
 */
#include "tests/support/testlib.h"

#include "runtime/modal_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char model[] =
    "material steel { density 7810 kg/m^3; E 211 GPa; G 81.2 GPa; }\n"
    "rotor R { speed 3000 rpm; shaft steel { section 1 m od 50 mm elements 6; }\n"
    "  disk D at 400 mm { mass 10 kg; Id 0.05 kg*m^2; Ip 0.1 kg*m^2; } }\n"
    "bearing A at R:0 mm { k 1e7 N/m; }\nbearing B at R:1000 mm { k 1e7 N/m; }\n";

/* Field col (0-based) of line `row` (0: the header) of path, into buf. */
static int field(const char *path, int row, int col, char *buf, size_t size)
{
    FILE *f = fopen(path, "r");
    char line[4096];
    int r = 0, ok = 0;
    while (f && fgets(line, sizeof line, f))
        if (r++ == row) {
            char *s = line;
            for (int c = 0; c < col && s; c++) s = strchr(s, ',') ? strchr(s, ',') + 1 : NULL;
            if (s) {
                size_t n = strcspn(s, ",\n");
                snprintf(buf, size, "%.*s", (int)(n < size ? n : size - 1), s);
                ok = 1;
            }
            break;
        }
    if (f) fclose(f);
    return ok;
}

int main(void)
{
    ir_model *ir = test_compile(model);
    modal_result mr;
    double speeds[1] = {0};
    test_modes(ir, 0.0, 4, &mr);
    char dir[] = "/tmp/whirl-modal-csv-XXXXXX", err[256], path[512], v[64];
    CHECK(mkdtemp(dir) != NULL);
    run_info ri = {"modes", "test.rotor", 0, NULL};
    CHECK(mio_write_modes(dir, &ri, ir, speeds, &mr, err, sizeof err) == 0);
    snprintf(path, sizeof path, "%s/modes.csv", dir);
    for (int k = 0; k < mr.nmodes; k++) {
        CHECK(field(path, k + 1, 2, v, sizeof v)); /* frequency_rad_s */
        CHECK(strtod(v, NULL) == mr.modes[k].freq);
        CHECK(field(path, k + 1, 3, v, sizeof v)); /* undamped_rad_s */
        CHECK(strtod(v, NULL) == mr.modes[k].wn);
        CHECK(field(path, k + 1, 4, v, sizeof v)); /* damping_ratio */
        CHECK(strcmp(v, "0") == 0);                /* undamped: "0", never "-0" */
    }
    snprintf(path, sizeof path, "%s/mode_shapes.csv", dir);
    CHECK(field(path, 1, 3, v, sizeof v)); /* z_m of node 0 */
    CHECK(strtod(v, NULL) == 0.0);
    CHECK(field(path, 2, 3, v, sizeof v)); /* node 1 at 1/6 m: every digit */
    CHECK(strtod(v, NULL) == ir->nodes[1].z);
    modal_free(&mr);
    ir_free(ir);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
    return test_report("modal csv digits");
}

/*
 * test_friswell.c — the two-disk rotor of Friswell, Penny, Garvey & Lees,
 * Dynamics of Rotating Machines (CUP 2010), Example 5.9.1 (models/two_disk.rotor):
 * a 1.5 m, 50 mm steel shaft in six Timoshenko elements, disks of 280 and
 * 350 mm (70 mm thick, bored 50 mm) at 0.5 and 1 m, isotropic 1 MN/m
 * bearings at the ends, no damping.  The book's natural frequencies (rad/s):
 *     at rest:   86.66, 274.31, 716.78 (each twice)
 *     4000 rpm:  85.39, 87.80, 251.78, 294.71, 600.18, 827.08
 * printed to two decimals, so agreement is checked to one unit of the last
 * printed digit, 0.01 rad/s.  (Eight of the nine values round to the book's
 * figure; the third at rest is 716.786, printed 716.78 in the book.)
 * At 4000 rpm the modes come in backward/forward pairs.
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"

#include <stdlib.h>
#include <string.h>

static ir_model *load(const char *path)
{
    front_unit u;
    ir_model *ir = front_compile(&u, path, NULL, 0, NULL, 0);
    if (!ir) {
        diag_print(&u.diag, stderr);
        exit(2);
    }
    front_unit_free(&u);
    return ir;
}

int main(int argc, char **argv)
{
    ir_model *ir = load(argc > 1 ? argv[1] : "models/two_disk.rotor");
    static const double rest[6] = {86.66, 86.66, 274.31, 274.31, 716.78, 716.78};
    static const double spin[6] = {85.39, 87.80, 251.78, 294.71, 600.18, 827.08};
    modal_result mr;
    test_modes(ir, 0.0, 6, &mr);
    for (int i = 0; i < 6; i++) CHECK_NEAR(mr.modes[i].freq, rest[i], 0.01);
    modal_free(&mr);
    test_modes(ir, 4000 * M_PI / 30, 6, &mr);
    for (int i = 0; i < 6; i++) {
        CHECK_NEAR(mr.modes[i].freq, spin[i], 0.01);
        CHECK(mr.modes[i].whirl == (i % 2 ? WHIRL_FORWARD : WHIRL_BACKWARD));
    }
    modal_free(&mr);
    ir_free(ir);
    return test_report("friswell_5_9_1");
}

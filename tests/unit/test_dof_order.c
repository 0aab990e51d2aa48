/*
 * test_dof_order.c — DOF numbering: a permutation of 0..n−1, node DOFs
 * contiguous, and a narrow band.  A single shaft of N nodes with 4 DOFs per
 * node couples only neighbours: half-bandwidth 7 (= 2·4 − 1).  Two rotors
 * joined by an inter-shaft bearing at distant node numbers must not widen
 * the band to the distance between them (reverse Cuthill–McKee).
 */
#include "tests/support/testlib.h"

#include <stdlib.h>

static void permutation(const ir_model *ir)
{
    char *seen = calloc((size_t)ir->ndof, 1);
    for (int k = 0; k < ir->nnodes; k++)
        for (int j = 0; j < IR_NLOCAL; j++) {
            int d = ir->nodes[k].dof[j];
            if (d < 0) continue;
            CHECK(d < ir->ndof);
            if (d < ir->ndof) {
                CHECK(!seen[d]);
                seen[d] = 1;
            }
        }
    for (int i = 0; i < ir->ndof; i++) CHECK(seen[i]);
    free(seen);
}

int main(void)
{
    ir_model *one =
        test_compile("material steel { density 7850 kg/m^3; E 210 GPa; poisson 0.3; }\n"
                     "rotor R { speed 0 rpm; shaft steel { section 1 m od 50 mm elements 20; } }\n"
                     "bearing A at R:0 m { k 1e7 N/m; }\nbearing B at R:1 m { k 1e7 N/m; }\n");
    CHECK(one->ndof == 21 * 4);
    CHECK(one->half_bandwidth == 7);
    permutation(one);
    ir_free(one);

    /* inner rotor nodes 0..30, outer 31..41: the inter-shaft bearing joins
       inner node 25 to outer node 41; natural order would give ≥ 16 nodes apart */
    ir_model *two = test_compile(
        "material steel { density 7850 kg/m^3; E 210 GPa; poisson 0.3; }\n"
        "rotor LP { speed 100 rad/s; shaft steel { section 1500 mm od 50 mm elements 30; } }\n"
        "rotor HP at 500 mm { speed 1.4 * LP.speed;\n"
        "  shaft steel { section 750 mm od 90 mm id 70 mm elements 10; } }\n"
        "bearing K1 at LP:0 mm { k 1e7 N/m; }\nbearing K2 at LP:1500 mm { k 1e7 N/m; }\n"
        "bearing K3 at HP:0 mm { k 1e7 N/m; }\n"
        "bearing K4 at HP:750 mm to LP:1250 mm { k 1e8 N/m; }\n");
    permutation(two);
    printf("dual rotor: %d DOFs, half-bandwidth %d\n", two->ndof, two->half_bandwidth);
    CHECK(two->half_bandwidth <= 4 * 4 - 1);
    ir_free(two);
    return test_report("dof_order");
}

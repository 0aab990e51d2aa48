/*
 * lower.h — from the checked model to the IR: the mesh of each shaft
 * (nodes at section ends, subdivisions, disks, stations and bearing seats),
 * rigid bodies, pedestals, and a band-narrowing DOF numbering.
 */
#ifndef WHIRL_LOWER_H
#define WHIRL_LOWER_H

#include "compiler/ir/ir.h"
#include "compiler/model.h"

#include <stdbool.h>

/* Build the IR.  Cannot fail on a checked model, but for running out of
   memory: then NULL.  `source` is the file name recorded in the IR. */
ir_model *lower_model(const model *m, const char *source);

/* Number DOFs by reverse Cuthill–McKee over the node graph (dof_order.c):
   false when out of memory (the numbering is then not done). */
bool lower_number_dofs(ir_model *ir);

#endif

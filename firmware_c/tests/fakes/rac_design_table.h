/*
 * rac_design_table.h (TEST FAKE) - same declarations as the generated
 * generated/design/rac_design_table.h, so main.c links against fake_rac_core.c in the
 * port tests. Never used by the real ase_rac.
 */
#ifndef RAC_DESIGN_TABLE_H
#define RAC_DESIGN_TABLE_H

#include "rac/rac_controller.h"

extern const rac_design rac_design_table[];
extern const unsigned rac_design_count;
const rac_design *rac_design_find(const char *name);

#endif

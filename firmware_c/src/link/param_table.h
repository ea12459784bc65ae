/*
 * param_table.h - names of the tunable rac_params fields, so the command line
 * (--param NAME=VALUE) and later the MAVLink PARAM protocol set them by name.
 * Takes already-parsed numbers: string parsing stays in the port (no libc parsers here).
 */
#ifndef RAC_LINK_PARAM_TABLE_H
#define RAC_LINK_PARAM_TABLE_H

#include "rac/rac_controller.h"

typedef enum {
    PRM_OK = 0,
    PRM_E_NAME = -1,  /* no such parameter */
    PRM_E_VALUE = -2  /* not a number of that parameter's type (integer, 0/1, finite) */
} prm_status;

/* Set one parameter. Range checks beyond the type are rac_params_check()'s job. */
prm_status prm_set(rac_params *prm, const char *name, double value);
/* Read one parameter as a double (for status/echo); PRM_E_NAME if unknown. */
prm_status prm_get(const rac_params *prm, const char *name, double *value);
/* Enumerate names (i < prm_count()). */
unsigned prm_count(void);
const char *prm_name(unsigned i);

#endif

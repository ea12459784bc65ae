/*
 * param_table.h - the tunable rac_params fields by name: the command line (--param
 * NAME=VALUE) and the MAVLink parameter protocol (port/linux) set them through this table.
 *
 * The table is fixed at compile time: the same count, order, names and types in every run
 * (the MAVLink parameter protocol needs that invariant for param_index and param_count).
 * Each entry has
 *   - a name of at most PRM_NAME_MAX characters (the MAVLink param_id): the rac_params field
 *     name in upper case where that fits (the MAVLink ecosystem's convention: ArduPilot, PX4,
 *     MAVProxy), a longer field name kept as a command-line alias; every lookup, by name,
 *     alias or param_id, ignores ASCII case (osc_g, OSC_G and Osc_G are one parameter);
 *   - a type, numerically equal to MAV_PARAM_TYPE (values travel as a C cast to float:
 *     MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_C_CAST);
 *   - a range, checked here; the core's rac_params_check() adds the cross-field rules;
 *   - when a change takes effect while the controller runs (prm_when, prm_decide).
 * Takes already-parsed numbers: string parsing stays in the port (no libc parsers here).
 */
#ifndef RAC_LINK_PARAM_TABLE_H
#define RAC_LINK_PARAM_TABLE_H

#include <stdbool.h>
#include <stdint.h>

#include "rac/rac_controller.h"

#define PRM_NAME_MAX 16u /* MAVLink param_id: 16 chars, NUL-terminated only when shorter */

/* Wire types, numerically MAV_PARAM_TYPE_* (checked against the mavgen enum in the port). */
#define PRM_TYPE_UINT8 1u  /* booleans: 0 or 1 */
#define PRM_TYPE_UINT16 3u /* window and sample counts */
#define PRM_TYPE_REAL32 9u /* everything else (stored as rac_real) */

typedef enum {
    PRM_OK = 0,
    PRM_E_NAME = -1,     /* no such parameter */
    PRM_E_VALUE = -2,    /* not finite, not of the parameter's type (integer, 0/1) or out of range */
    PRM_E_READONLY = -3  /* listed, but not settable */
} prm_status;

/* When a change made while the controller runs takes effect (docs/linux_port.md). */
typedef enum {
    PRM_WHEN_NOW = 0,       /* from the next control step, in any mode */
    PRM_WHEN_SWITCH_ON = 1, /* part of the adaptive law: while the loop is switched on
                               (IDENTIFYING, ACTIVE) the new value is held and comes into
                               force once it is not (log-off, disengage, fault), so the next
                               switch-on uses it; at once otherwise */
    PRM_WHEN_DISENGAGED = 2, /* sizes an estimation window: accepted only while disengaged
                               (mode OFF) with the commands at neutral; the histories restart
                               (as after a sensor fault); refused otherwise */
    PRM_WHEN_NEVER = 3       /* read-only */
} prm_when;

typedef struct {
    const char *name;  /* <= PRM_NAME_MAX chars */
    const char *alias; /* command-line alias (the longer rac_params field name), or NULL */
    uint8_t type;      /* PRM_TYPE_* */
    prm_when when;
    double lo, hi;     /* range; lo/hi excluded when lo_open/hi_open */
    bool lo_open, hi_open;
} prm_info;

/* What to do with a valid new value of a parameter, given the controller's state. */
typedef enum {
    PRM_APPLY_NOW = 0,       /* write it into the parameters in force */
    PRM_APPLY_DEFER = 1,     /* keep it as configured; in force once the loop is off */
    PRM_APPLY_RESTART = 2,   /* write it and restart the estimation histories */
    PRM_REFUSE_ENGAGED = 3,  /* not while engaged / not at neutral */
    PRM_REFUSE_READONLY = 4
} prm_action;

/* Number of entries (constant) and entry i (NULL if i >= prm_count()). */
unsigned prm_count(void);
const prm_info *prm_at(unsigned i);
const char *prm_name(unsigned i);
/* The command-line name of the four surface limits at once (prm_set). */
#define PRM_ALL_SURFACES "U_LIMIT_DEG"
/* Two NUL-terminated names equal, ignoring ASCII case (false if either is NULL). */
bool prm_same_name(const char *a, const char *b);
/* Index of a NUL-terminated name or command-line alias, any case; -1 if unknown. */
int prm_index(const char *name);
/* Index of a MAVLink param_id: 16 bytes, NUL-terminated only when shorter, any case; -1 if
   unknown. The alias is not accepted here (the wire name is the table name). */
int prm_index_id(const char id[PRM_NAME_MAX]);

/* Is v a value of entry i (finite, integer / 0-1 for its type, inside its range)? */
prm_status prm_check(unsigned i, double v);
/* Check and write entry i. PRM_E_READONLY for read-only entries (nothing written). */
prm_status prm_set_at(rac_params *prm, unsigned i, double v);
/* Read entry i. */
prm_status prm_get_at(const rac_params *prm, unsigned i, double *v);
/* By name or alias, any case, for the command line: also PRM_ALL_SURFACES (all four at once,
   command line only). Range checks as prm_set_at; cross-field rules are rac_params_check's. */
prm_status prm_set(rac_params *prm, const char *name, double value);
prm_status prm_get(const rac_params *prm, const char *name, double *value);

/* The decision of the when-rules: mode is the controller's, neutral true when the last
   command sent was neutral on every surface. */
prm_action prm_decide(prm_when when, rac_mode mode, bool neutral);
/* Loop switched on: the adaptive law is running (IDENTIFYING or ACTIVE). */
bool prm_switched_on(rac_mode mode);
/* Entries whose value differs between two parameter sets (0 = none). */
unsigned prm_differences(const rac_params *a, const rac_params *b);

#endif

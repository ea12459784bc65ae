/*
 * rac_types.h - fixed sizes, status codes and modes shared by every module of the
 * reconfigurable adaptive controller (RAC) core. No heap: every buffer is sized here,
 * at compile time, for the largest case of the model database.
 */
#ifndef RAC_TYPES_H
#define RAC_TYPES_H

#include <stdbool.h>
#include <stdint.h>

#ifdef RAC_USE_FLOAT
typedef float rac_real;
#else
typedef double rac_real;
#endif

/* Largest dimensions over all cases (report: p = 2 flutter/LCO, p = 4 LCO + rigid body). */
#define RAC_P_MAX 4u   /* outputs (sensors) */
#define RAC_M 4u       /* inputs: AIL, TEF, ILEF, OLEF */
#define RAC_Q_MAX 4u   /* I/O history length (pq >= n for every case) */
/* Regressor phi_k = [Y_k; u_k; W_k]: p*q + m + m*(q-1) = (p+m)*q. */
#define RAC_NPHI_MAX ((RAC_P_MAX + RAC_M) * RAC_Q_MAX)
#define RAC_TRI_MAX (RAC_NPHI_MAX * (RAC_NPHI_MAX + 1) / 2) /* packed symmetric nphi x nphi */
#define RAC_S_MAX 32u  /* MPE data window (samples) */
#define RAC_ENV_HIST 80u /* block 8's envelope history (samples): 1 s at 80 Hz */

typedef enum {
    RAC_OK = 0,
    RAC_E_ARG = -1,        /* null pointer or dimension out of range */
    RAC_E_SINGULAR = -2,   /* matrix not positive definite / ill-conditioned beyond guard */
    RAC_E_NONFINITE = -3,  /* NaN or Inf in input or result */
    RAC_E_RANGE = -4       /* value outside its physical range */
} rac_status;

typedef enum {
    RAC_MODE_OFF = 0,
    RAC_MODE_ARMED = 1,
    RAC_MODE_IDENTIFYING = 2,
    RAC_MODE_ACTIVE = 3,
    RAC_MODE_LOGGED_OFF = 4,
    RAC_MODE_FAULT = 5
} rac_mode;

typedef enum {
    RAC_ID_NONE = 0,
    RAC_ID_INITIAL_MODEL = 1,
    RAC_ID_CONVERGING = 2,
    RAC_ID_CONVERGED = 3,
    RAC_ID_DIVERGED = 4,
    RAC_ID_REFUSED = 5   /* the model gate: the design does not predict the open-loop
                            window, nothing commanded, latched until the pilot engages */
} rac_id_state;

/* Why block 8 switched the controller on. */
typedef enum {
    RAC_SWITCH_NONE = 0,
    RAC_SWITCH_IMPACT = 1,     /* |y| above switch_on_g */
    RAC_SWITCH_GROWING = 2,    /* envelope above osc_g and grown by growth_ratio */
    RAC_SWITCH_SUSTAINED = 3   /* envelope above osc_g for osc_hold_s (an established LCO) */
} rac_switch_cause;

/* How the design in use was chosen at the last switch-on (rac_report.pick_source): what a
   campaign needs to tell a wing block 5 placed from one it could not. */
typedef enum {
    RAC_PICK_NONE = 0,       /* no pick (yet): no database, or block 5 still filling its
                                window after the switch-on */
    RAC_PICK_SIGNATURE = 1,  /* block 5: the design nearest the wing-tip signature, within
                                select_threshold */
    RAC_PICK_UNMATCHED = 2,  /* block 5 matched nothing within select_threshold (or had no
                                signature): the design in hand kept */
    RAC_PICK_PREDICTION = 3  /* the model gate's scan of the table (gate_pick_best,
                                gate_repick): the best predictor of the open-loop window */
} rac_pick_source;

#endif

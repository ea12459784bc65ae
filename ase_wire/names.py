"""The names every side of the wire shares: sample period, sensors, surfaces, modes.

One copy: the plant, the controller's Python side and the rig import these; the C side has
its own in firmware_c/include/rac/rac_types.h (the same values, checked by the shared
vectors and the loop tests).
"""

from __future__ import annotations

import math

RATE_HZ = 80
DT = 1.0 / RATE_HZ
"""The loop's sample period, s (80 Hz: the report's Phase II software update rate)."""

SENSORS: tuple[str, ...] = ("tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw")
"""Sensor signals in wire order: the wing-tip accelerometers (g, leading and trailing edge)
and the fuselage roll and yaw sensors (deg); bit i of a validity mask is SENSORS[i]."""
TIP_SENSORS: tuple[str, ...] = SENSORS[:2]
SENSORS_VALID_ALL = (1 << len(SENSORS)) - 1

SURFACES: tuple[str, ...] = ("ail", "tef", "ilef", "olef")
"""Control surfaces in wire order: aileron, trailing-edge flap, inboard and outboard
leading-edge flaps (commands in degrees about trim)."""

CTRL_MODES: tuple[str, ...] = ("off", "armed", "identifying", "active", "logged_off", "fault")
"""The controller's modes by their wire value (ASE_CTRL_STATUS.mode, CTRL_STATUS.Mode)."""
MODE_IDENTIFYING = CTRL_MODES.index("identifying")
MODE_ACTIVE = CTRL_MODES.index("active")

ID_STATES: tuple[str, ...] = ("none", "initial_model", "converging", "converged", "diverged",
                              "refused")
"""The identification states by their wire value (ASE_CTRL_STATUS.id_state, CTRL_STATUS.IdState);
"refused": the model gate refused the design, nothing was commanded."""
ID_STATE_REFUSED = ID_STATES.index("refused")

STATUS_COUNTERS: tuple[str, ...] = ("crc_errors", "counter_errors", "rx_errors",
                                    "sensor_timeouts")
"""The controller's receive counters in ASE_CTRL_STATUS (the ground-station link)."""

PICK_SOURCES: tuple[str, ...] = ("none", "signature", "unmatched", "prediction")
"""How the controller chose its design at the last switch-on, by wire value
(ASE_CTRL_STATUS.pick_source): none yet, block 5's signature match, no match (the design in
hand kept), the model gate's scan by prediction of the open-loop window."""
PICK_FIELDS: tuple[str, ...] = ("pick_source", "pick_distance", "nearest_case_id",
                                "nearest_distance", "runner_up_case_id", "runner_up_distance")
"""Block 5's result in ASE_CTRL_STATUS (MAVLink 2 extension fields; not on CAN, whose status
frame is full): the distances are weighted wing-tip signature distances, -1 for none; case
ids 0 for none. The same names in the plant's `ctrl` telemetry."""


def mode_name(mode: int) -> str:
    """The name of a controller mode's wire value (the number itself if unknown)."""
    return CTRL_MODES[mode] if 0 <= mode < len(CTRL_MODES) else str(mode)


def sample_of(t: float) -> int:
    """The sample k at which something at plant time t acts: the first k with k dt >= t
    (1e-6 of a sample absorbs the rounding of t = k dt written in decimal)."""
    return max(0, math.ceil(t / DT - 1e-6))

"""The ground station's end of the MAVLink link to the controller (both ports of ase_rac).

The rig engages the controller from it before a run (COMMAND_LONG MAV_CMD_ASE_ENGAGE,
answered by COMMAND_ACK), then hands the same port to the plant, which receives the
controller's status and heartbeats through it and sends the timeline's pilot engage and
disengage at exact samples. With a signing key (ase_wire/signing.py) its commands are
signed; the controller refuses unsigned ones. Every PARAM_VALUE it hears (the controller
sends one to the ground station whenever anyone sets a parameter) is kept in
`param_values`, for the plant to record as an event.
"""

from __future__ import annotations

import time
from typing import Any

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import (
    COMPID_GCS,
    SYSID_CONTROLLER,
    SYSID_GCS,
    MavEndpoint,
    field_index,
)
from ase_wire.names import PICK_FIELDS, STATUS_COUNTERS

_STATUS_ID = mav.MAVLINK_MSG_ID_ASE_CTRL_STATUS
_STATUS = mav.MAVLink_ase_ctrl_status_message
_ST_SAMPLE, _ST_STEP_MAX, _ST_ID_ERROR = field_index(_STATUS, "sample", "step_time_max_us",
                                                     "id_error")
_ST_COUNTERS = list(zip(STATUS_COUNTERS, field_index(_STATUS, *STATUS_COUNTERS), strict=True))
_ST_PICK = list(zip(PICK_FIELDS, field_index(_STATUS, *PICK_FIELDS), strict=True))
_ACK_COMMAND, _ACK_RESULT = field_index(mav.MAVLink_command_ack_message, "command", "result")
_PV_ID, _PV_VALUE = field_index(mav.MAVLink_param_value_message, "param_id", "param_value")
_N_COUNTERS = len(STATUS_COUNTERS)


class GroundStation:
    """A MAVLink ground station on 127.0.0.1:`port` talking to the controller's port."""

    def __init__(self, port: int, controller_port: int, status_modulus: int = 1 << 32,
                 key: bytes | None = None, link_id: int = 0) -> None:
        # what the controller sends (ACK, status, PARAM_VALUE) only from its own port
        self.ep = MavEndpoint(("127.0.0.1", port), ("127.0.0.1", controller_port), SYSID_GCS,
                              COMPID_GCS, key=key, link_id=link_id, only_peer=True)
        self.controller_port = controller_port
        self.modulus = status_modulus
        """ASE_CTRL_STATUS.sample echoes the sample counter modulo this (the link's)."""
        self.counters = {n: 0 for n in STATUS_COUNTERS}
        self.step_time_max_us: float | None = None
        self.id_error: float | None = None
        self.pick: dict[str, float] | None = None  # PICK_FIELDS of the last status
        self.last_sample: int | None = None
        self.heartbeats = 0
        self.statuses = 0
        self.status_waits_missed = 0
        self._acks: list[tuple[int, int]] = []   # COMMAND_ACK: (command, result)
        self.param_values: list[tuple[str, float]] = []
        """PARAM_VALUEs heard since the last `take_param_values` (name, value)."""

    def take(self, msgs: list[tuple[int, list[Any]]]) -> None:
        """Absorb messages from the controller ((msgid, field values), as poll_values gives
        them): here from drain, and from the plant's C exchange (plant_exchange.py)."""
        for msgid, v in msgs:
            if msgid == _STATUS_ID:
                self.statuses += 1
                self.last_sample = int(v[_ST_SAMPLE])
                for n, i in _ST_COUNTERS:
                    self.counters[n] = int(v[i])
                self.step_time_max_us = float(v[_ST_STEP_MAX])
                self.id_error = float(v[_ST_ID_ERROR])
                self.pick = {n: v[i] for n, i in _ST_PICK}
            elif msgid == mav.MAVLINK_MSG_ID_HEARTBEAT:
                self.heartbeats += 1
            elif msgid == mav.MAVLINK_MSG_ID_COMMAND_ACK:
                self._acks.append((v[_ACK_COMMAND], v[_ACK_RESULT]))
            elif msgid == mav.MAVLINK_MSG_ID_PARAM_VALUE:
                pid = v[_PV_ID]
                name = pid.decode("ascii", "replace") if isinstance(pid, bytes) else str(pid)
                self.param_values.append((name.rstrip("\0"), float(v[_PV_VALUE])))

    def take_status(self, statuses: int, heartbeats: int,
                    last: tuple[Any, ...] | None) -> None:
        """What `take` leaves of `statuses` statuses and `heartbeats` heartbeats, the last
        status's values given (`last`, plant_exchange.GCS_STATUS_KEYS' order: the sample,
        STATUS_COUNTERS, step_time_max_us, id_error, PICK_FIELDS): from the plant's C
        exchange, which decoded them."""
        self.heartbeats += heartbeats
        if statuses and last is not None:
            self.statuses += statuses
            self.last_sample = last[0]
            self.counters.update(zip(STATUS_COUNTERS, last[1:_N_COUNTERS + 1], strict=True))
            self.step_time_max_us = last[_N_COUNTERS + 1]
            self.id_error = last[_N_COUNTERS + 2]
            self.pick = dict(zip(PICK_FIELDS, last[_N_COUNTERS + 3:], strict=True))

    def take_param_values(self) -> list[tuple[str, float]]:
        out, self.param_values = self.param_values, []
        return out

    def drain(self, timeout_s: float = 0.0) -> None:
        self.take(self.ep.poll_values(timeout_s))

    def wait_status(self, k: int, timeout_s: float) -> bool:
        """Drain until the status of sample k is in (bounded); True if it came."""
        want = k % self.modulus
        deadline = time.monotonic() + timeout_s
        self.drain(0.0)
        while self.last_sample != want:
            left = deadline - time.monotonic()
            if left <= 0:
                self.status_waits_missed += 1
                return False
            self.drain(left)
        return True

    def wait_heartbeat(self, timeout_s: float) -> bool:
        seen = self.heartbeats
        deadline = time.monotonic() + timeout_s
        while self.heartbeats == seen:
            left = deadline - time.monotonic()
            if left <= 0:
                return False
            self.drain(min(left, 0.1))
        return True

    def engage(self, engage: bool, timeout_s: float) -> tuple[bool, str]:
        """MAV_CMD_ASE_ENGAGE (1 engage, 0 pilot disengage), resent every 0.5 s until
        acknowledged or timeout_s: (accepted, the outcome in words)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self._acks.clear()
            self.ep.send(self.ep.mav.command_long_encode(SYSID_CONTROLLER, 0,
                                                         mav.MAV_CMD_ASE_ENGAGE, 0,
                                                         1.0 if engage else 0.0,
                                                         0, 0, 0, 0, 0, 0))
            t_resend = min(deadline, time.monotonic() + 0.5)
            while time.monotonic() < t_resend:
                self.drain(min(0.05, max(t_resend - time.monotonic(), 0.0)))
                for command, result in self._acks:
                    if command == mav.MAV_CMD_ASE_ENGAGE:
                        if result == mav.MAV_RESULT_ACCEPTED:
                            return True, "accepted"
                        return False, f"refused (result {result})"
        return False, f"not acknowledged within {timeout_s:g} s"

    def close(self) -> None:
        self.ep.close()

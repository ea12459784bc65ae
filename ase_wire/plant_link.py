"""The plant's end of the sensor/command loop: one interface, two transports.

`PlantLink.send_sensors` puts sample k on the wire (with its sensor-validity mask) and
returns the values as they went out; `PlantLink.wire_values` gives those values without
sending (a silent bus still records what the sensors read). `PlantLink.poll` returns what
the controller sent (commands with their echoed counter, status), written once here: a
transport only says how to wait for and decode its next messages (`_recv_internal`), as
python-can's BusABC backends do. The CAN transport uses python-can's socketcan interface
with the contract's frames (and can inject error frames); the MAVLink transport uses
ASE_HIL_SENSOR / ASE_HIL_COMMAND / ASE_CTRL_STATUS over UDP.
"""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any

import numpy as np

from ase_wire import can_codec
from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import COMPID_PLANT, SYSID_PLANT, MavEndpoint, field_index
from ase_wire.names import DT, PICK_FIELDS, SENSORS, SENSORS_VALID_ALL

CAN_ERR_INJECTED = 0x088
"""The error class of an injected error frame: CAN_ERR_PROT | CAN_ERR_BUSERROR."""


class LinkError(RuntimeError):
    """The link cannot do what was asked (e.g. error frames on MAVLink)."""


@dataclass
class RxCommand:
    echo: int            # echoed sample counter (low byte on CAN, full on MAVLink)
    u_deg: tuple[float, float, float, float]
    rx_ns: int


@dataclass
class RxStatus:
    mode: int
    id_state: int
    case_id: int
    deadline_misses: int
    step_time_us: float
    id_error: float | None = None
    pick: dict[str, float] | None = None  # PICK_FIELDS (MAVLink only: not in the CAN frame)


class PlantLink(ABC):
    echo_modulus: int
    """Commands echo the sample counter modulo this."""

    @abstractmethod
    def wire_values(self, k: int, y: dict[str, float],
                    valid: int = SENSORS_VALID_ALL) -> dict[str, float]:
        """The sensor values of sample k as they go on the wire (scaled, quantised)."""

    @abstractmethod
    def send_sensors(self, k: int, y: dict[str, float],
                     valid: int = SENSORS_VALID_ALL) -> dict[str, float]:
        """Send sample k (bit i of `valid`: SENSORS[i] is valid); the values as sent."""

    @abstractmethod
    def _recv_internal(self, timeout_s: float) -> list[RxCommand | RxStatus] | None:
        """The decoded messages of what arrived within timeout_s; None when nothing did
        (an empty list: something came that carries no command or status). Bad frames
        are counted by the transport, never returned or raised."""

    def send_error_frames(self, n: int) -> tuple[int, str | None]:
        """Inject n bus error frames: (how many failed, the first failure's text)."""
        raise LinkError(f"{type(self).__name__} has no error frames (the can link has)")

    def poll(self, timeout_s: float) -> tuple[list[RxCommand], list[RxStatus]]:
        """What the controller sent within timeout_s: returns as soon as a command came and
        the queue is drained, or at the deadline."""
        cmds: list[RxCommand] = []
        stats: list[RxStatus] = []
        deadline = time.monotonic() + max(timeout_s, 0.0)
        wait = max(timeout_s, 0.0)
        while True:
            batch = self._recv_internal(wait)
            if batch is None:
                break
            for item in batch:
                if isinstance(item, RxCommand):
                    cmds.append(item)
                else:
                    stats.append(item)
            now = time.monotonic()
            if cmds and now >= deadline:
                break
            wait = 0.0 if cmds else max(deadline - now, 0.0)
        return cmds, stats

    @abstractmethod
    def counters(self) -> dict[str, int]: ...

    @abstractmethod
    def close(self) -> None: ...


class CanPlantLink(PlantLink):
    echo_modulus = 256

    def __init__(self, channel: str) -> None:
        import can  # python-can: only the can link needs it (and SocketCAN)

        self._can = can
        self.bus = can.Bus(interface="socketcan", channel=channel, receive_own_messages=False,
                           can_filters=[
                               {"can_id": can_codec.ID_SURFACE_CMD, "can_mask": 0x7FF},
                               {"can_id": can_codec.ID_CTRL_STATUS, "can_mask": 0x7FF},
                               {"can_id": can_codec.ID_CTRL_HEARTBEAT, "can_mask": 0x7FF}])
        self.rx = can_codec.RxCounters()

    def wire_values(self, k: int, y: dict[str, float],
                    valid: int = SENSORS_VALID_ALL) -> dict[str, float]:
        return can_codec.decode_sensor_values(dict(can_codec.encode_sensors(k, y, valid)))

    def send_sensors(self, k: int, y: dict[str, float],
                     valid: int = SENSORS_VALID_ALL) -> dict[str, float]:
        frames = can_codec.encode_sensors(k, y, valid)
        for can_id, data in frames:
            self.bus.send(self._can.Message(arbitration_id=can_id, data=data,
                                            is_extended_id=False))
        return can_codec.decode_sensor_values(dict(frames))

    def send_error_frames(self, n: int) -> tuple[int, str | None]:
        failed, first = 0, None
        for _ in range(n):
            try:
                self.bus.send(self._can.Message(arbitration_id=CAN_ERR_INJECTED,
                                                is_error_frame=True, is_extended_id=False,
                                                dlc=8, data=bytes(8)))
            except self._can.CanError as exc:
                failed += 1
                first = first or f"send failed: {exc}"
        return failed, first

    def _recv_internal(self, timeout_s: float) -> list[RxCommand | RxStatus] | None:
        msg = self.bus.recv(timeout=timeout_s)
        if msg is None:
            return None
        if msg.is_error_frame:
            self.rx.error_frames += 1
            return []
        data = bytes(msg.data)
        if msg.arbitration_id == can_codec.ID_SURFACE_CMD:
            c = can_codec.decode_command(data, self.rx)
            if c is not None:
                return [RxCommand(c.echo, c.u_deg, time.monotonic_ns())]
        elif msg.arbitration_id == can_codec.ID_CTRL_STATUS:
            s = can_codec.decode_status(data, self.rx)
            if s is not None:
                return [RxStatus(int(s["mode"]), int(s["id_state"]), int(s["case_id"]),
                                 int(s["deadline_misses"]), float(s["step_time_us"]))]
        elif msg.arbitration_id != can_codec.ID_CTRL_HEARTBEAT:
            self.rx.unknown_id += 1
        return []

    def counters(self) -> dict[str, int]:
        return self.rx.as_dict()

    def close(self) -> None:
        self.bus.shutdown()


_SENSOR_ID = mav.MAVLINK_MSG_ID_ASE_HIL_SENSOR
_COMMAND_ID = mav.MAVLINK_MSG_ID_ASE_HIL_COMMAND
_STATUS_ID = mav.MAVLINK_MSG_ID_ASE_CTRL_STATUS
# where the loop's fields are in a message's values (the dialect's order: MavEndpoint.poll_values)
_CMD = mav.MAVLink_ase_hil_command_message
(_CMD_ECHO,) = field_index(_CMD, "sample_echo")
_CMD_U = field_index(_CMD, "ail", "tef", "ilef", "olef")
_ST = mav.MAVLink_ase_ctrl_status_message
_STATUS_INT = field_index(_ST, "mode", "id_state", "case_id", "deadline_misses")
_ST_STEP, _ST_ID_ERROR = field_index(_ST, "step_time_us", "id_error")
_STATUS_PICK = list(zip(PICK_FIELDS, field_index(_ST, *PICK_FIELDS), strict=True))

class MavPlantLink(PlantLink):
    echo_modulus = 1 << 32

    def __init__(self, bind: tuple[str, int], controller: tuple[str, int]) -> None:
        # commands only from the controller's own address and port (as the controller takes
        # sensor samples only from ours): anything else is counted and dropped
        self.ep = MavEndpoint(bind, controller, SYSID_PLANT, COMPID_PLANT, only_peer=True)

    def wire_values(self, k: int, y: dict[str, float],
                    valid: int = SENSORS_VALID_ALL) -> dict[str, float]:
        return {n: float(np.float32(y[n])) for n in SENSORS}

    def send_sensors(self, k: int, y: dict[str, float],
                     valid: int = SENSORS_VALID_ALL) -> dict[str, float]:
        vals = self.wire_values(k, y, valid)
        self.ep.send_values(_SENSOR_ID, (round(k * DT * 1e6), k, vals["tip_accel_le"],
                                         vals["tip_accel_te"], vals["fus_roll"],
                                         vals["fus_yaw"], valid))
        return vals

    def _recv_internal(self, timeout_s: float) -> list[RxCommand | RxStatus] | None:
        msgs = self.ep.poll_values(timeout_s)
        if not msgs:
            return None
        out: list[RxCommand | RxStatus] = []
        for msgid, v in msgs:
            if msgid == _COMMAND_ID:
                out.append(self.command_from_values(v, time.monotonic_ns()))
            elif msgid == _STATUS_ID:
                out.append(self.status_from_values(v))
        return out

    @staticmethod
    def command_from_values(v: list[Any], rx_ns: int) -> RxCommand:
        """An ASE_HIL_COMMAND's field values (the dialect's order), received at rx_ns."""
        return RxCommand(int(v[_CMD_ECHO]), tuple(v[i] for i in _CMD_U), rx_ns)

    @staticmethod
    def status_from_values(v: list[Any]) -> RxStatus:
        """An ASE_CTRL_STATUS's field values (the dialect's order)."""
        return RxStatus(*[int(v[i]) for i in _STATUS_INT], float(v[_ST_STEP]),
                        float(v[_ST_ID_ERROR]), {n: v[i] for n, i in _STATUS_PICK})

    def counters(self) -> dict[str, int]:
        return {"bad_messages": self.ep.bad_messages, "foreign_datagrams": self.ep.foreign}

    def close(self) -> None:
        self.ep.close()

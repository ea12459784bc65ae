"""The plant side of the sensor/command loop: one interface, two transports.

`PlantLink.send_sensors` puts sample k on the wire; `PlantLink.poll` returns what the
controller sent (commands with their echoed counter, status). The CAN transport uses
python-can's socketcan interface with the contract's frames; the MAVLink transport uses
ASE_HIL_SENSOR / ASE_HIL_COMMAND / ASE_CTRL_STATUS over UDP.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Protocol

from hil.links import can_codec
from hil.links.mavlink_codec import COMPID_PLANT, SYSID_PLANT, MavEndpoint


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


class PlantLink(Protocol):
    echo_modulus: int

    def send_sensors(self, k: int, t: float, y: dict[str, float]) -> dict[str, float]: ...
    def poll(self, timeout_s: float) -> tuple[list[RxCommand], list[RxStatus]]: ...
    def counters(self) -> dict[str, int]: ...
    def close(self) -> None: ...


class CanPlantLink:
    echo_modulus = 256

    def __init__(self, channel: str) -> None:
        import can

        self.bus = can.Bus(interface="socketcan", channel=channel, receive_own_messages=False,
                           can_filters=[
                               {"can_id": can_codec.ID_SURFACE_CMD, "can_mask": 0x7FF},
                               {"can_id": can_codec.ID_CTRL_STATUS, "can_mask": 0x7FF},
                               {"can_id": can_codec.ID_CTRL_HEARTBEAT, "can_mask": 0x7FF}])
        self._can = can
        self.rx = can_codec.RxCounters()

    def send_sensors(self, k: int, t: float, y: dict[str, float]) -> dict[str, float]:
        frames = can_codec.encode_sensors(k, y)
        for can_id, data in frames:
            self.bus.send(self._can.Message(arbitration_id=can_id, data=data,
                                            is_extended_id=False))
        return can_codec.decode_sensor_values(dict(frames))

    def poll(self, timeout_s: float) -> tuple[list[RxCommand], list[RxStatus]]:
        cmds: list[RxCommand] = []
        stats: list[RxStatus] = []
        deadline = time.monotonic() + max(timeout_s, 0.0)
        wait = max(timeout_s, 0.0)
        while True:
            msg = self.bus.recv(timeout=wait)
            if msg is None:
                break
            wait = 0.0
            if msg.is_error_frame:
                self.rx.error_frames += 1
                continue
            data = bytes(msg.data)
            if msg.arbitration_id == can_codec.ID_SURFACE_CMD:
                c = can_codec.decode_command(data, self.rx)
                if c is not None:
                    cmds.append(RxCommand(c.echo, c.u_deg, time.monotonic_ns()))
            elif msg.arbitration_id == can_codec.ID_CTRL_STATUS:
                s = can_codec.decode_status(data, self.rx)
                if s is not None:
                    stats.append(RxStatus(**s))
            elif msg.arbitration_id != can_codec.ID_CTRL_HEARTBEAT:
                self.rx.unknown_id += 1
            if cmds and time.monotonic() >= deadline:
                break
        return cmds, stats

    def counters(self) -> dict[str, int]:
        return self.rx.as_dict()

    def close(self) -> None:
        self.bus.shutdown()


class MavPlantLink:
    echo_modulus = 1 << 32

    def __init__(self, bind: tuple[str, int], controller: tuple[str, int]) -> None:
        self.ep = MavEndpoint(bind, controller, SYSID_PLANT, COMPID_PLANT)

    def send_sensors(self, k: int, t: float, y: dict[str, float]) -> dict[str, float]:
        import numpy as np

        vals = {n: float(np.float32(y[n])) for n in
                ("tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw")}
        msg = self.ep.mav.ase_hil_sensor_encode(round(t * 1e6), k, vals["tip_accel_le"],
                                                vals["tip_accel_te"], vals["fus_roll"],
                                                vals["fus_yaw"], 0xF)
        self.ep.send(msg)
        return vals

    def poll(self, timeout_s: float) -> tuple[list[RxCommand], list[RxStatus]]:
        cmds: list[RxCommand] = []
        stats: list[RxStatus] = []
        deadline = time.monotonic() + max(timeout_s, 0.0)
        wait = max(timeout_s, 0.0)
        while True:
            msgs = self.ep.poll(wait)
            if not msgs:
                break
            for m in msgs:
                kind = m.get_type()
                if kind == "ASE_HIL_COMMAND":
                    cmds.append(RxCommand(int(m.sample_echo), (m.ail, m.tef, m.ilef, m.olef),
                                          time.monotonic_ns()))
                elif kind == "ASE_CTRL_STATUS":
                    stats.append(RxStatus(int(m.mode), int(m.id_state), int(m.case_id),
                                          int(m.deadline_misses), float(m.step_time_us),
                                          float(m.id_error)))
            wait = 0.0 if cmds else max(deadline - time.monotonic(), 0.0)
            if cmds and time.monotonic() >= deadline:
                break
        return cmds, stats

    def counters(self) -> dict[str, int]:
        return {"bad_messages": self.ep.bad_messages}

    def close(self) -> None:
        self.ep.close()

"""Encode and check the CAN frames of the contract, with cantools over contracts/ase_hil.dbc.

The .dbc is the single source of truth: this module loads it at run time; only the C side
needs generated code. Every decode path returns a reason instead of raising, so that a bad
frame is counted and never crashes the plant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import cantools

from ase_wire.crc8 import frame_crc

DBC_PATH = Path(__file__).resolve().parents[1] / "contracts" / "ase_hil.dbc"

ID_SENSOR_TIP = 0x101
ID_SENSOR_FUS = 0x102
ID_SURFACE_CMD = 0x110
ID_CTRL_STATUS = 0x120
ID_CTRL_HEARTBEAT = 0x130


@lru_cache(maxsize=1)
def database() -> cantools.database.can.Database:
    return cantools.database.load_file(str(DBC_PATH))


SENSOR_SIGNALS: dict[str, tuple[str, str]] = {
    "tip_accel_le": ("SENSOR_TIP", "TipAccelLE"), "tip_accel_te": ("SENSOR_TIP", "TipAccelTE"),
    "fus_roll": ("SENSOR_FUS", "FusRoll"), "fus_yaw": ("SENSOR_FUS", "FusYaw"),
}
"""Sensor name (ase_wire.names.SENSORS) -> (message, signal) of the DBC."""
COMMAND_SIGNALS: dict[str, tuple[str, str]] = {
    "ail": ("SURFACE_CMD", "AilCmd"), "tef": ("SURFACE_CMD", "TefCmd"),
    "ilef": ("SURFACE_CMD", "IlefCmd"), "olef": ("SURFACE_CMD", "OlefCmd"),
}
"""Surface name (ase_wire.names.SURFACES) -> (message, signal) of its command."""


def signal_range(msg_name: str, sig_name: str) -> tuple[float, float]:
    """A signal's [minimum, maximum] in the DBC (an unbounded side is -inf / inf)."""
    sig = database().get_message_by_name(msg_name).get_signal_by_name(sig_name)
    lo = float(sig.minimum) if sig.minimum is not None else -math.inf
    hi = float(sig.maximum) if sig.maximum is not None else math.inf
    return lo, hi


def _seal(can_id: int, data: bytearray) -> bytes:
    data[7] = frame_crc(can_id, bytes(data[:7]))
    return bytes(data)


def _clip(name: str, msg_name: str, value: float) -> float:
    lo, hi = signal_range(msg_name, name)
    return min(max(value, lo), hi)


def encode_sensors(sample: int, y: dict[str, float], valid: int = 0xF) -> list[tuple[int, bytes]]:
    """SENSOR_TIP and SENSOR_FUS of one sample (values clipped to the DBC ranges)."""
    db = database()
    counter = sample & 0xFFFF
    tip = db.get_message_by_frame_id(ID_SENSOR_TIP)
    fus = db.get_message_by_frame_id(ID_SENSOR_FUS)
    d1 = bytearray(tip.encode({
        "TipAccelLE": _clip("TipAccelLE", "SENSOR_TIP", y["tip_accel_le"]),
        "TipAccelTE": _clip("TipAccelTE", "SENSOR_TIP", y["tip_accel_te"]),
        "SampleCounter": counter, "SensorValid": valid & 0x3, "Reserved": 0, "Crc8": 0,
    }, scaling=True, strict=True))
    d2 = bytearray(fus.encode({
        "FusRoll": _clip("FusRoll", "SENSOR_FUS", y["fus_roll"]),
        "FusYaw": _clip("FusYaw", "SENSOR_FUS", y["fus_yaw"]),
        "SampleCounter": counter, "SensorValid": (valid >> 2) & 0x3, "Reserved": 0, "Crc8": 0,
    }, scaling=True, strict=True))
    return [(ID_SENSOR_TIP, _seal(ID_SENSOR_TIP, d1)), (ID_SENSOR_FUS, _seal(ID_SENSOR_FUS, d2))]


def decode_sensor_values(frames: dict[int, bytes]) -> dict[str, float]:
    """The sensor values as they went on the wire (after scaling and quantisation)."""
    db = database()
    tip = db.decode_message(ID_SENSOR_TIP, frames[ID_SENSOR_TIP])
    fus = db.decode_message(ID_SENSOR_FUS, frames[ID_SENSOR_FUS])
    return {"tip_accel_le": float(tip["TipAccelLE"]), "tip_accel_te": float(tip["TipAccelTE"]),
            "fus_roll": float(fus["FusRoll"]), "fus_yaw": float(fus["FusYaw"])}


@dataclass
class Command:
    echo: int
    u_deg: tuple[float, float, float, float]


@dataclass
class RxCounters:
    """Why received frames were dropped (the plant side of DESIGN's bad-input rule)."""

    crc_errors: int = 0
    wrong_length: int = 0
    unknown_id: int = 0
    error_frames: int = 0
    decode_errors: int = 0
    extra: dict[str, int] = field(default_factory=dict)

    def as_dict(self) -> dict[str, int]:
        return {"crc_errors": self.crc_errors, "wrong_length": self.wrong_length,
                "unknown_id": self.unknown_id, "error_frames": self.error_frames,
                "decode_errors": self.decode_errors}


def check_frame(can_id: int, data: bytes, counters: RxCounters) -> bool:
    if len(data) != 8:
        counters.wrong_length += 1
        return False
    if data[7] != frame_crc(can_id, bytes(data[:7])):
        counters.crc_errors += 1
        return False
    return True


def decode_command(data: bytes, counters: RxCounters) -> Command | None:
    if not check_frame(ID_SURFACE_CMD, data, counters):
        return None
    try:
        sig = database().decode_message(ID_SURFACE_CMD, data, scaling=True)
    except Exception:  # cantools raises several types on malformed data
        counters.decode_errors += 1
        return None
    u = (float(sig["AilCmd"]), float(sig["TefCmd"]), float(sig["IlefCmd"]), float(sig["OlefCmd"]))
    return Command(echo=int(sig["EchoCounter"]), u_deg=u)


def decode_status(data: bytes, counters: RxCounters) -> dict[str, float] | None:
    if not check_frame(ID_CTRL_STATUS, data, counters):
        return None
    try:
        sig = database().decode_message(ID_CTRL_STATUS, data, scaling=True,
                                        decode_choices=False)
    except Exception:
        counters.decode_errors += 1
        return None
    return {"mode": int(sig["Mode"]), "id_state": int(sig["IdState"]),
            "case_id": int(sig["CaseId"]), "deadline_misses": int(sig["DeadlineMisses"]),
            "step_time_us": float(sig["StepTime"])}


def encode_command(echo: int, u_deg: tuple[float, float, float, float]) -> bytes:
    """SURFACE_CMD as the controller sends it (used by tests and fault injection)."""
    msg = database().get_message_by_frame_id(ID_SURFACE_CMD)
    names = ("AilCmd", "TefCmd", "IlefCmd", "OlefCmd")
    values = {n: _clip(n, "SURFACE_CMD", v) for n, v in zip(names, u_deg, strict=True)}
    values.update({"EchoCounter": echo & 0xFF, "Crc8": 0})
    return _seal(ID_SURFACE_CMD, bytearray(msg.encode(values, scaling=True, strict=True)))

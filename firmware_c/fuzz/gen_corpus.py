#!/usr/bin/env python3
"""Write the libFuzzer seed corpora of firmware_c/fuzz from the rig's real encoders.

The frames and messages are the ones the rig puts on the wire: CAN sensor frames from
ase_wire.can_codec (cantools over contracts/ase_hil.dbc, CRC-8 sealed), MAVLink 2 messages
from the pymavlink codec generated from contracts/ase_hil.xml (ase_wire/generated), the
parameter names, kinds and defaults from hil.controller_params (the table of
firmware_c/src/link/param_table.c). Each seed is wrapped in its harness's input format (the
comment at the top of each fuzz_<name>.c); the attacks of issue 21 are among them (the
counter jump to 2^31 - 5, the spoofed disengage, the PARAM_SET clip of u_limit_*_deg).

    .venv/bin/python firmware_c/fuzz/gen_corpus.py           # rewrite corpus/
    .venv/bin/python firmware_c/fuzz/gen_corpus.py --check   # exit 1 if corpus/ is stale

Deterministic: the same sources give the same bytes (make test-fuzz runs --check).
"""

from __future__ import annotations

import argparse
import math
import struct
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from ase_wire import can_codec  # noqa: E402
from ase_wire.generated import ase_hil_mavlink as mav  # noqa: E402
from hil.controller_params import TABLE  # noqa: E402

CORPUS = Path(__file__).resolve().parent / "corpus"
SYSID, COMPID = 1, 1          # the controller (APP_MAV_SYSID, APP_MAV_COMPID)
GCS_SYSID, PLANT_SYSID, STRANGER_SYSID = 255, 2, 77

Seeds = Iterator[tuple[str, bytes]]


class _Sink:
    def write(self, _buf: bytes) -> None:  # pymavlink wants a file; we only pack
        pass


def _mav(sysid: int) -> mav.MAVLink:
    return mav.MAVLink(_Sink(), srcSystem=sysid, srcComponent=1)


def _y(k: int, amp: float = 0.5) -> dict[str, float]:
    w = math.sin(2.0 * math.pi * 5.0 * k / 80.0)
    return {"tip_accel_le": amp * w, "tip_accel_te": -amp * w, "fus_roll": 0.1 * w,
            "fus_yaw": 0.05 * w}


def _f32(v: float) -> bytes:
    return struct.pack("<f", v)


# ---- frame guard -------------------------------------------------------------------------

def _can_rec(can_id: int, data: bytes, seal: bool = False) -> bytes:
    op = {can_codec.ID_SENSOR_TIP: 0, can_codec.ID_SENSOR_FUS: 1}.get(can_id, 2)
    head = bytes([op | (4 if seal else 0)])
    if op == 2:
        head += struct.pack("<I", can_id)
    return head + bytes([len(data)]) + data.ljust(8, b"\0")[:8]


def _can_sample(k: int, valid: int = 0xF) -> bytes:
    return b"".join(_can_rec(i, d) for i, d in can_codec.encode_sensors(k, _y(k), valid))


def _mav_rec(counter: int, y: tuple[float, float, float, float], valid: int = 0xF) -> bytes:
    return b"\x00" + struct.pack("<I", counter & 0xFFFFFFFF) + b"".join(map(_f32, y)) + \
        bytes([valid])


def frame_guard() -> Seeds:
    p2, p4 = b"\x01", b"\x03"
    yield "can_run", p2 + b"".join(_can_sample(k) for k in range(1, 21))
    yield "can_wrap", p4 + b"".join(_can_sample(k & 0xFFFF) for k in range(65530, 65542))
    jump = b"".join(_can_sample(k) for k in range(1, 6)) + _can_sample(1 + 0x8000)
    yield "can_jump_held", p2 + jump + b"".join(_can_sample(k) for k in range(6, 12))
    yield "can_resync", p2 + b"".join(_can_sample(k) for k in [1, 2, 3, 900, 901, 902, 903])
    tip, fus = can_codec.encode_sensors(7, _y(7))
    bad_crc = bytes([tip[1][0] ^ 0xFF]) + tip[1][1:]
    yield "can_bad_crc", p2 + _can_sample(6) + _can_rec(tip[0], bad_crc) + \
        _can_rec(fus[0], fus[1]) + _can_sample(8)
    yield "can_bad_len", p2 + _can_sample(1) + _can_rec(tip[0], tip[1][:6]) + _can_sample(2)
    yield "can_odd_ids", p2 + _can_rec(0x20000000, b"") + _can_rec(0x80000101, tip[1]) + \
        _can_rec(0x40000102, fus[1]) + _can_rec(0x120, tip[1]) + b"\x03" + _can_sample(3)
    yield "can_invalid", p4 + _can_sample(1, valid=0x5) + _can_sample(2, valid=0x0) + \
        _can_sample(3)
    yield "can_duplicates", p2 + _can_sample(1) + _can_sample(1) + _can_sample(2) + \
        _can_rec(tip[0], tip[1]) + _can_rec(tip[0], tip[1]) + _can_rec(fus[0], fus[1])
    run = b"".join(_mav_rec(k, (0.1, -0.1, 0.2, 0.0)) for k in range(1, 21))
    yield "mav_run", b"\x81" + run
    attack = _mav_rec(2**31 - 5, (0.0, 0.0, 0.0, 0.0))
    yield "mav_jump_attack", b"\x81" + run[:22 * 5] + attack + run[22 * 5:]
    yield "mav_bad_values", b"\x83" + _mav_rec(1, (math.nan, 0.0, 0.0, 0.0)) + \
        _mav_rec(2, (math.inf, 0.0, 0.0, 0.0)) + _mav_rec(3, (1e9, 0.0, 0.0, 0.0)) + \
        _mav_rec(4, (0.0, 0.0, 0.0, 0.0), valid=0x1) + b"\x02\x02" + \
        _mav_rec(5, (0.0, 0.0, 0.0, 0.0)) + _mav_rec(3, (0.0, 0.0, 0.0, 0.0))


# ---- parameter table ---------------------------------------------------------------------

def _id16(name: str) -> bytes:
    return name.encode().ljust(16, b"\0")[:16]


def param_table() -> Seeds:
    names = b"".join(b"\x00" + _id16(p.name) for p in TABLE)
    names += b"".join(b"\x00" + _id16(p.name.lower()) for p in TABLE)   # any case is a hit
    yield "lookup_all", names + b"\x00" + _id16("no_such_param") + b"\x00" + b"k" * 16
    yield "table_names", b"".join(bytes([1, i]) + b"\xff" * 16 for i in range(len(TABLE)))
    yield "set_defaults_wire", b"".join(bytes([2, i]) + _f32(p.default)
                                        for i, p in enumerate(TABLE))
    yield "set_bounds", b"".join(bytes([3, i]) + struct.pack("<d", v)
                                 for i, p in enumerate(TABLE)
                                 for v in (p.lo, p.hi, p.lo - 1.0, p.hi + 1.0, math.nan))
    by_name = b""
    for p in TABLE:
        for name in filter(None, (p.name, p.alias)):
            by_name += bytes([4, len(name)]) + name.encode() + struct.pack("<d", p.default)
    by_name += bytes([4, 11]) + b"u_limit_deg" + struct.pack("<d", 0.001)
    by_name += bytes([4, 11]) + b"u_limit_deg" + struct.pack("<d", 31.0)
    yield "set_by_name", by_name
    idx = [p.name for p in TABLE].index("U_LIMIT_AIL_DEG")
    yield "u_limit_clip", b"".join(bytes([2, idx + k]) + _f32(0.001) for k in range(4))
    yield "when_rules", b"".join(bytes([5, w, m, n]) for w in range(4) for m in range(6)
                                 for n in range(2))


# ---- control step ------------------------------------------------------------------------

def control_step() -> Seeds:
    engage, burst = b"\x0b", b"\x04"  # op 3 | 8: engage; op 4: a burst of sine periods
    yield "lco_burst", b"\x00\x03" + engage + burst + b"\xc8" + _f32(1.0) + b"\x32\x0f"
    yield "lco_burst_big", b"\x01\x03" + engage + burst + b"\xff" + _f32(8.0) + b"\x28\x0f" + \
        burst + b"\xff" + _f32(8.0) + b"\x28\x0f"
    yield "auto_pick", bytes([255, 3]) + engage + burst + b"\xff" + _f32(2.0) + b"\x3c\x0f"
    can = b""
    for k in range(1, 40):
        for can_id, data in can_codec.encode_sensors(k, _y(k, 2.0)):
            op = 0 | (8 if can_id == can_codec.ID_SENSOR_FUS else 0)
            can += bytes([op, len(data)]) + data
        can += b"\x02"
    yield "can_frames", b"\x00\x03" + engage + can
    mavs = b"".join(b"\x01\x01" + b"".join(map(_f32, (0.5, -0.5, 0.1, 0.0))) + b"\x0f\x02"
                    for _ in range(30))
    yield "mav_samples", b"\x00\x03" + engage + mavs + b"\x02\x02\x02\x02\x02"
    idx = [p.name for p in TABLE].index("U_LIMIT_AIL_DEG")
    clip = b"".join(bytes([5, idx + k]) + _f32(0.001) for k in range(4))
    yield "param_clip", b"\x00\x03" + engage + burst + b"\x64" + _f32(3.0) + b"\x32\x0f" + \
        clip + burst + b"\x64" + _f32(3.0) + b"\x32\x0f"
    yield "faults", b"\x00\x01" + engage + burst + b"\x20" + _f32(1.0) + b"\x32\x0f" + \
        b"\x01\x01" + _f32(math.nan) + _f32(0.0) * 3 + b"\x0f\x02" + b"\x02" * 6 + \
        burst + b"\x20" + _f32(1.0) + b"\x32\x03" + b"\x03" + b"\x02" * 3


# ---- the Linux port's MAVLink link ---------------------------------------------------------

PLANT, GCS, STRANGER, PERIOD = 0, 1, 2, 3
FRAMED_IDS = [0, 76, 75, 21, 20, 23]  # fuzz_mav_udp.c's selector order (HEARTBEAT ...)
_SELECTOR = {mid: i for i, mid in enumerate(FRAMED_IDS)}
_SELECTOR[mav.MAVLINK_MSG_ID_ASE_HIL_SENSOR] = 6


def _dgram(who: int, data: bytes) -> bytes:
    return bytes([who]) + struct.pack("<H", len(data)) + data


SIGNED, WRONG_KEY = 8, 16  # fuzz_mav_udp.c's record header: sign it (with the wrong key)


def _framed(who: int, msg: mav.MAVLink_message, m: mav.MAVLink, sign: int = 0) -> bytes:
    """The message's body in the harness's framed form (it adds header and CRC, and signs
    it with the run's key for SIGNED, another key for SIGNED | WRONG_KEY)."""
    raw = msg.pack(m)
    body = raw[10:10 + raw[1]]  # MAVLink 2: 10 header bytes, then the payload
    rec = bytes([_SELECTOR[msg.get_msgId()], msg.get_srcSystem(), msg.get_srcComponent()])
    rec += body
    return bytes([who | 4 | sign]) + struct.pack("<H", len(rec)) + rec


def _sensor(m: mav.MAVLink, k: int, amp: float = 0.5, valid: int = 0xF) -> bytes:
    y = _y(k, amp)
    return m.ase_hil_sensor_encode(k * 12500, k, y["tip_accel_le"], y["tip_accel_te"],
                                   y["fus_roll"], y["fus_yaw"], valid).pack(m)


def _engage(m: mav.MAVLink, param1: float, target: int = SYSID) -> bytes:
    return m.command_long_encode(target, COMPID, mav.MAV_CMD_ASE_ENGAGE, 0, param1,
                                 0, 0, 0, 0, 0, 0).pack(m)


def mav_udp() -> Seeds:
    plant, gcs, stranger = _mav(PLANT_SYSID), _mav(GCS_SYSID), _mav(STRANGER_SYSID)
    hb = gcs.heartbeat_encode(mav.MAV_TYPE_GCS, mav.MAV_AUTOPILOT_INVALID, 0, 0, 0).pack(gcs)
    run = b"".join(_dgram(PLANT, _sensor(plant, k)) for k in range(1, 41))
    yield "lockstep_run", b"\x00" + _dgram(GCS, hb) + _dgram(GCS, _engage(gcs, 1.0)) + run
    yield "spoofed_disengage", b"\x00" + _dgram(GCS, _engage(gcs, 1.0)) + run[:7 * 20] + \
        _dgram(STRANGER, _engage(stranger, 0.0, target=0)) + run[7 * 20:]
    yield "foreign_sensor", b"\x00" + _dgram(STRANGER, _sensor(stranger, 1)) + \
        _dgram(GCS, _sensor(gcs, 2)) + _dgram(PLANT, _sensor(plant, 3))
    yield "counter_jump", b"\x00" + run[:10 * 20] + \
        _dgram(PLANT, _sensor(plant, 2**31 - 5)) + run[10 * 20:]
    params = [
        gcs.param_request_list_encode(SYSID, COMPID).pack(gcs),
        gcs.param_request_read_encode(SYSID, COMPID, b"KAPPA", -1).pack(gcs),
        gcs.param_request_read_encode(SYSID, COMPID, b"osc_g", -1).pack(gcs),   # any case
        gcs.param_request_read_encode(SYSID, COMPID, b"", 3).pack(gcs),
        gcs.param_request_read_encode(SYSID, COMPID, b"no_such_param", -1).pack(gcs),
        gcs.param_set_encode(SYSID, COMPID, b"KAPPA", 0.25, mav.MAV_PARAM_TYPE_REAL32).pack(gcs),
        gcs.param_set_encode(SYSID, COMPID, b"WINDOW", 16, mav.MAV_PARAM_TYPE_UINT16).pack(gcs),
        # MAVProxy's set of an integer entry: REAL32, C cast
        gcs.param_set_encode(SYSID, COMPID, b"WINDOW", 12, mav.MAV_PARAM_TYPE_REAL32).pack(gcs),
        gcs.param_set_encode(SYSID, COMPID, b"DT", 0.01, mav.MAV_PARAM_TYPE_REAL32).pack(gcs),
        gcs.param_set_encode(SYSID, COMPID, b"KAPPA", 0.25, mav.MAV_PARAM_TYPE_UINT8).pack(gcs),
        gcs.param_set_encode(SYSID, 9, b"KAPPA", 0.5, mav.MAV_PARAM_TYPE_REAL32).pack(gcs),
    ]
    yield "param_protocol", b"\x00" + b"".join(_dgram(GCS, p) for p in params) + run[:5 * 20]
    clip = b"".join(
        _dgram(STRANGER, stranger.param_set_encode(SYSID, COMPID, f"U_LIMIT_{s}_DEG".encode(),
                                                   0.001, mav.MAV_PARAM_TYPE_REAL32)
               .pack(stranger)) for s in ("AIL", "TEF", "ILEF", "OLEF"))
    yield "param_clip", b"\x00" + _dgram(GCS, _engage(gcs, 1.0)) + run[:10 * 20] + clip + \
        run[10 * 20:]
    ci = gcs.command_int_encode(SYSID, COMPID, 0, mav.MAV_CMD_ASE_ENGAGE, 0, 0, 1.0, 0, 0, 0,
                                0, 0, 0).pack(gcs)
    bundle = hb + _engage(gcs, 1.0) + ci + _engage(gcs, 0.5) + _engage(gcs, 0.0)
    yield "one_datagram", b"\x01" + _dgram(GCS, bundle) + _dgram(GCS, bundle[:20]) + \
        _dgram(GCS, b"\xfd" + bytes(300)) + _dgram(GCS, b"\xfe\x09" + bytes(14)) + \
        _dgram(GCS, bytes(2100)) + bytes([PERIOD]) * 4
    framed = [_framed(GCS, gcs.heartbeat_encode(6, 8, 0, 0, 0), gcs),
              _framed(GCS, gcs.command_long_encode(SYSID, COMPID, mav.MAV_CMD_ASE_ENGAGE, 0,
                                                   1.0, 0, 0, 0, 0, 0, 0), gcs),
              _framed(GCS, gcs.param_set_encode(SYSID, COMPID, b"u_limit_ail_deg", 5.0,
                                                mav.MAV_PARAM_TYPE_REAL32), gcs),
              _framed(GCS, gcs.param_request_read_encode(SYSID, COMPID, b"hist_q", -1), gcs),
              _framed(GCS, gcs.param_request_list_encode(SYSID, COMPID), gcs)]
    framed += [_framed(PLANT, plant.ase_hil_sensor_encode(k * 12500, k, 0.5, -0.5, 0.1, 0.0,
                                                          15), plant) for k in range(1, 11)]
    yield "framed", b"\x02" + b"".join(framed) + bytes([PERIOD]) * 3
    # signed as hil signs: the engage, a parameter write and read, then a run; the same
    # commands signed with another key in between (refused)
    signed = [_framed(GCS, gcs.command_long_encode(SYSID, COMPID, mav.MAV_CMD_ASE_ENGAGE, 0,
                                                   1.0, 0, 0, 0, 0, 0, 0), gcs, SIGNED),
              _framed(GCS, gcs.param_set_encode(SYSID, COMPID, b"kappa", 0.25,
                                                mav.MAV_PARAM_TYPE_REAL32), gcs, SIGNED),
              _framed(GCS, gcs.command_long_encode(SYSID, COMPID, mav.MAV_CMD_ASE_ENGAGE, 0,
                                                   0.0, 0, 0, 0, 0, 0, 0), gcs,
                      SIGNED | WRONG_KEY),
              _framed(GCS, gcs.param_set_encode(SYSID, COMPID, b"u_limit_ail_deg", 0.001,
                                                mav.MAV_PARAM_TYPE_REAL32), gcs,
                      SIGNED | WRONG_KEY),
              _framed(GCS, gcs.param_request_list_encode(SYSID, COMPID), gcs, SIGNED)]
    signed += [_framed(PLANT, plant.ase_hil_sensor_encode(k * 12500, k, 0.5, -0.5, 0.1, 0.0,
                                                          15), plant) for k in range(1, 21)]
    yield "signed", b"\x00" + b"".join(signed) + bytes([PERIOD]) * 2


# ---- the flight image's byte stream ------------------------------------------------------

def fw_mav() -> Seeds:
    gcs = _mav(GCS_SYSID)
    hb = gcs.heartbeat_encode(mav.MAV_TYPE_GCS, mav.MAV_AUTOPILOT_INVALID, 0, 0, 0).pack(gcs)
    ci = gcs.command_int_encode(SYSID, COMPID, 0, mav.MAV_CMD_ASE_ENGAGE, 0, 0, 1.0, 0, 0, 0,
                                0, 0, 0).pack(gcs)
    other = gcs.param_request_list_encode(SYSID, COMPID).pack(gcs)
    stream = hb + _engage(gcs, 1.0) + ci + _engage(gcs, 0.0) + _engage(gcs, 0.0, target=9) + \
        _engage(gcs, 2.0) + other + b"\x00\xfd\x55" + hb
    yield "stream_whole", b"\x00\x00" + stream
    yield "stream_bytewise", b"\x01\x00" + stream
    yield "stream_chunks_refused", b"\x07\x80" + stream
    broken = bytearray(_engage(gcs, 1.0))
    broken[-1] ^= 0xFF
    yield "bad_crc_then_good", b"\x05\x00" + bytes(broken) + _engage(gcs, 1.0) + \
        _engage(gcs, 1.0)[:17] + hb


HARNESSES: dict[str, Callable[[], Seeds]] = {
    "frame_guard": frame_guard, "param_table": param_table, "control_step": control_step,
    "mav_udp": mav_udp, "fw_mav": fw_mav,
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare, do not write")
    args = ap.parse_args()
    stale = []
    for harness, seeds in HARNESSES.items():
        folder = CORPUS / harness
        want = dict(seeds())
        have = {p.name: p.read_bytes() for p in folder.glob("*")} if folder.is_dir() else {}
        if args.check:
            stale += [f"{harness}/{n}" for n in sorted(set(want) ^ set(have))
                      if n in want or n in have]
            stale += [f"{harness}/{n}" for n in want if n in have and have[n] != want[n]]
            continue
        folder.mkdir(parents=True, exist_ok=True)
        for name in set(have) - set(want):
            (folder / name).unlink()
        for name, data in want.items():
            (folder / name).write_bytes(data)
        print(f"{harness}: {len(want)} seeds")
    if stale:
        print("seed corpus is stale (run firmware_c/fuzz/gen_corpus.py and commit): "
              + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

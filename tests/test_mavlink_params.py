"""End-to-end: the MAVLink parameter protocol of the real `ase_rac`, pymavlink as the GCS.

The controller (the real core, case lco_case1) runs as its own process on the MAVLink lane in
lockstep, on loopback ports leased like `hil run` leases them; this test is its ground station
and, to switch the loop on, its plant. What is checked, against
https://mavlink.io/en/services/parameter.html (docs/linux_port.md has the table):

- PARAM_REQUEST_LIST: every parameter once, param_count and param_index right, the same list
  (count, order, names, types) every time and after sets;
- PARAM_REQUEST_READ: param_index -1 looks up by name (16 chars without a NUL, bytes after a NUL
  ignored), any other index by index (the name ignored); unknown -> PARAM_ERROR;
- PARAM_SET: always answered with PARAM_VALUE: the new value, or on a refused set (out of
  range, wrong type, read-only, a cross-field rule, refused while engaged) the value still held,
  plus PARAM_ERROR naming the reason; an unknown name gets PARAM_ERROR only;
- requests for another system or component are ignored, component 0 is every component;
- while the loop is switched on: a surface limit is in force at the next step, a gain of the
  adaptive law is held (prm_pending) until the loop is off, a window size is refused until the
  controller is disengaged at neutral.

The controller runs with a signing key (`--mav-key`, as `hil run` starts it) and this ground
station signs what it sends (ase_wire/signing.py); tests/test_mav_signing.py has what an
unsigned or wrongly signed sender gets.
"""

from __future__ import annotations

import math
import subprocess
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import (
    COMPID_GCS,
    COMPID_PLANT,
    SYSID_CONTROLLER,
    SYSID_GCS,
    SYSID_PLANT,
    MavEndpoint,
)
from ase_wire.signing import LINK_ID_RIG, load_key, new_key_file
from hil.ports import PortLease
from hil.run import CONTROLLER_BIN

CASE = "lco_case1"
COMPID_CONTROLLER = 1          # MAV_COMP_ID_AUTOPILOT1 (firmware_c/port/linux/app.h)
REAL32 = mav.MAV_PARAM_TYPE_REAL32
UINT16 = mav.MAV_PARAM_TYPE_UINT16
UINT8 = mav.MAV_PARAM_TYPE_UINT8
F32_EPS = 1e-6
QUIET_S = 0.3                  # how long "no answer" is waited for


def _id(name: str | bytes) -> bytes:
    """A param_id as pymavlink packs it (char[16]: zero-padded, no NUL at 16 chars)."""
    return name if isinstance(name, bytes) else name.encode("ascii")


@dataclass
class Rig:
    proc: subprocess.Popen[bytes]
    log: Path
    gcs: MavEndpoint
    plant: MavEndpoint
    k: int = 0
    ail: list[float] = field(default_factory=list)
    queued: dict[int, list[Any]] = field(default_factory=dict)   # per endpoint, unread

    # -- ground station --------------------------------------------------------------------
    def wait(self, ep: MavEndpoint, pred: Callable[[Any], bool],
             timeout_s: float = 3.0) -> Any | None:
        """The first message on ep that pred accepts (those before it dropped), or None."""
        q = self.queued.setdefault(id(ep), [])
        end = time.monotonic() + timeout_s
        while True:
            while q:
                m = q.pop(0)
                if pred(m):
                    return m
            left = end - time.monotonic()
            if left <= 0:
                return None
            q.extend(ep.poll(min(0.05, left)))

    def drain(self, ep: MavEndpoint) -> None:
        self.queued[id(ep)] = []
        while ep.poll(0.0):
            pass

    def value(self, name: str, timeout_s: float = 3.0) -> Any | None:
        return self.wait(self.gcs, lambda m: m.get_type() == "PARAM_VALUE"
                         and m.param_id == name, timeout_s)

    def error(self, timeout_s: float = 3.0) -> Any | None:
        return self.wait(self.gcs, lambda m: m.get_type() == "PARAM_ERROR", timeout_s)

    def read(self, name: str | bytes, index: int = -1,
             target: tuple[int, int] = (SYSID_CONTROLLER, COMPID_CONTROLLER)) -> None:
        self.gcs.send(self.gcs.mav.param_request_read_encode(*target, _id(name), index))

    def set(self, name: str | bytes, value: float, ptype: int,
            target: tuple[int, int] = (SYSID_CONTROLLER, COMPID_CONTROLLER)) -> None:
        self.gcs.send(self.gcs.mav.param_set_encode(*target, _id(name), value, ptype))

    def set_answer(self, name: str, value: float, ptype: int) -> tuple[Any, Any | None]:
        """PARAM_SET, then its PARAM_VALUE and (if refused) its PARAM_ERROR."""
        self.drain(self.gcs)
        self.set(name, value, ptype)
        v = self.value(name.upper())                 # answered by the table's (upper-case) id
        assert v is not None, f"PARAM_SET {name} not answered with PARAM_VALUE"
        return v, self.error(QUIET_S)

    def listing(self) -> dict[int, Any]:
        self.drain(self.gcs)
        self.gcs.send(self.gcs.mav.param_request_list_encode(SYSID_CONTROLLER, 0))
        got: dict[int, Any] = {}
        while True:
            m = self.wait(self.gcs, lambda m: m.get_type() == "PARAM_VALUE")
            assert m is not None, f"PARAM_REQUEST_LIST: {len(got)} PARAM_VALUE, then silence"
            assert m.param_index not in got, f"index {m.param_index} sent twice"
            got[m.param_index] = m
            if len(got) == m.param_count:
                return got

    def engage(self, on: bool) -> None:
        self.gcs.send(self.gcs.mav.command_long_encode(SYSID_CONTROLLER, 0,
                                                       mav.MAV_CMD_ASE_ENGAGE, 0,
                                                       1.0 if on else 0.0, 0, 0, 0, 0, 0, 0))
        ack = self.wait(self.gcs, lambda m: m.get_type() == "COMMAND_ACK")
        assert ack is not None and ack.result == mav.MAV_RESULT_ACCEPTED

    # -- plant: one lockstep sample of a steady 5.6 Hz, 0.5 g wing-tip oscillation ----------
    def step(self) -> tuple[Any, Any]:
        self.k += 1
        t = self.k / 80.0
        le = 0.5 * math.sin(2 * math.pi * 5.6 * t)
        te = 0.4 * math.sin(2 * math.pi * 5.6 * t + 0.4)
        self.plant.send(self.plant.mav.ase_hil_sensor_encode(self.k * 12500, self.k, le, te,
                                                             0.0, 0.0, 0x0F))
        k = self.k
        st = self.wait(self.plant, lambda m: m.get_type() == "ASE_CTRL_STATUS" and m.sample == k)
        cmd = self.wait(self.plant, lambda m: m.get_type() == "ASE_HIL_COMMAND"
                        and m.sample_echo == k)         # status first, then the command
        assert st is not None and cmd is not None, f"sample {k} not answered"
        self.ail.append(cmd.ail)
        return st, cmd

    def stderr(self) -> str:
        return self.log.read_text()


@pytest.fixture
def rig(tmp_path: Path) -> Iterator[Rig]:
    if not CONTROLLER_BIN.is_file():
        pytest.fail(f"{CONTROLLER_BIN} not built: run `make build`")
    lease = PortLease(3)
    ctrl_port, gcs_port, plant_port = lease.ports
    log = tmp_path / "controller.log"
    key_file = new_key_file(tmp_path / "mav_key.hex")
    cmd = [str(CONTROLLER_BIN), "--case", CASE, "--link", "mavlink", "--mode", "lockstep",
           "--mav-key", str(key_file),
           "--mav-bind", f"127.0.0.1:{ctrl_port}", "--gcs-peer", f"127.0.0.1:{gcs_port}",
           "--plant-peer", f"127.0.0.1:{plant_port}", "--idle-timeout-s", "0",
           # switch on at once on the test's 0.5 g oscillation (block 8's impact test)
           "--param", "switch_on_g=0.2", "--param", "osc_g=0.1", "--param", "kappa=0.25",
           # synthetic samples no design predicts: the model gate would refuse the design
           "--param", "guard_model_gate=0"]
    gcs = MavEndpoint(("127.0.0.1", gcs_port), ("127.0.0.1", ctrl_port), SYSID_GCS, COMPID_GCS,
                      key=load_key(key_file), link_id=LINK_ID_RIG)
    plant = MavEndpoint(("127.0.0.1", plant_port), ("127.0.0.1", ctrl_port), SYSID_PLANT,
                        COMPID_PLANT)
    with log.open("wb") as fh:
        proc = subprocess.Popen(cmd, stderr=fh)
    r = Rig(proc, log, gcs, plant)
    try:
        hb = r.wait(gcs, lambda m: m.get_type() == "HEARTBEAT", 10.0)
        assert hb is not None, f"no HEARTBEAT from ase_rac:\n{r.stderr()}"
        assert hb.get_srcSystem() == SYSID_CONTROLLER
        yield r
        proc.terminate()
        assert proc.wait(10) == 0, r.stderr()
        assert "stop reason=signal" in r.stderr()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        gcs.close()
        plant.close()
        lease.release()


def _signature(listing: dict[int, Any]) -> list[tuple[int, str, int, int]]:
    return [(i, m.param_id, m.param_type, m.param_count) for i, m in sorted(listing.items())]


def test_list_is_complete_typed_and_invariant(rig: Rig) -> None:
    first = rig.listing()
    n = len(first)
    assert sorted(first) == list(range(n))
    names = [first[i].param_id for i in range(n)]
    assert len(set(names)) == n and all(1 <= len(x) <= 16 for x in names)
    types = {first[i].param_id: first[i].param_type for i in range(n)}
    for name in ("KAPPA", "Q_WEIGHT", "R_WEIGHT", "SWITCH_ON_G", "OSC_G", "LOGOFF_G",
                 "LOGOFF_TIME_S", "U_LIMIT_AIL_DEG", "THETA_TRUST", "DT"):
        assert types[name] == REAL32, name
    for name in ("WINDOW", "STFA_WINDOW", "SELECT_MIN_SAMP", "PRM_PENDING"):
        assert types[name] == UINT16, name
    for name in ("GUARD_REGULARISE", "GUARD_TRUST", "GUARD_DIVERGENCE", "HIST_Q"):
        assert types[name] == UINT8, name
    assert "U_LIMIT_OLEF_DEG" in names and "GUARD_REGULARISE" in names   # exactly 16 chars
    values = {first[i].param_id: first[i].param_value for i in range(n)}
    assert values["KAPPA"] == pytest.approx(0.25, abs=F32_EPS)           # --param kappa=0.25
    assert values["DT"] == pytest.approx(1 / 80, abs=F32_EPS)
    assert 2 <= values["HIST_Q"] <= 4 and values["PRM_PENDING"] == 0
    # integer parameters travel as a C cast to float (not bytewise): 32 is 32.0
    assert values["WINDOW"] == float(int(values["WINDOW"])) and values["WINDOW"] >= 4
    # the same list again, and after sets (one accepted, one refused)
    assert _signature(rig.listing()) == _signature(first)
    rig.set_answer("R_WEIGHT", 2.0, REAL32)
    rig.set_answer("KAPPA", 7.0, REAL32)
    again = rig.listing()
    assert _signature(again) == _signature(first)
    assert again[names.index("R_WEIGHT")].param_value == pytest.approx(2.0)
    assert again[names.index("KAPPA")].param_value == pytest.approx(0.25, abs=F32_EPS)


def test_read_by_name_and_by_index(rig: Rig) -> None:
    listing = rig.listing()
    n = len(listing)
    index = {m.param_id: i for i, m in listing.items()}
    rig.read("KAPPA")
    v = rig.value("KAPPA")
    assert v is not None and v.param_index == index["KAPPA"] and v.param_count == n
    rig.read("U_LIMIT_OLEF_DEG")                       # 16 chars: no NUL on the wire
    v = rig.value("U_LIMIT_OLEF_DEG")
    assert v is not None and v.param_index == index["U_LIMIT_OLEF_DEG"]
    rig.read(b"window\x00junk_after")                  # what follows a NUL does not count
    v = rig.value("WINDOW")
    assert v is not None and v.param_index == index["WINDOW"]
    rig.read("osc_g")                    # the id in lower case: the same parameter, its name
    v = rig.value("OSC_G")
    assert v is not None and v.param_index == index["OSC_G"]
    assert all(i.isupper() and len(i) <= 16 for i in index), sorted(index)
    rig.read("no_such_thing", index["HIST_Q"])         # an index: the name is ignored
    v = rig.value("HIST_Q")
    assert v is not None and v.param_index == index["HIST_Q"]
    for name, idx in (("no_such_thing", -1), ("KAPPA", n), ("KAPPA", -2), ("kapp", -1)):
        rig.drain(rig.gcs)
        rig.read(name, idx)
        e = rig.error()
        assert e is not None and e.error == mav.MAV_PARAM_ERROR_DOES_NOT_EXIST, (name, idx)
        assert e.param_index == idx
        assert e.target_system == SYSID_GCS and e.target_component == COMPID_GCS
        assert rig.wait(rig.gcs, lambda m: m.get_type() == "PARAM_VALUE", QUIET_S) is None


def test_set_is_answered_with_the_value_held(rig: Rig) -> None:
    v, e = rig.set_answer("Q_WEIGHT", 3.5, REAL32)
    assert v.param_value == 3.5 and e is None and v.param_type == REAL32
    rig.read("Q_WEIGHT")
    v = rig.value("Q_WEIGHT")
    assert v is not None and v.param_value == 3.5
    v, e = rig.set_answer("WINDOW", 16, UINT16)
    assert v.param_value == 16.0 and e is None
    # REAL32 for an integer entry, as MAVProxy sends every set (C cast, as ArduPilot takes it);
    # a lower-case id is the same parameter
    v, e = rig.set_answer("window", 12, REAL32)
    assert v.param_value == 12.0 and e is None and v.param_type == UINT16
    assert v.param_id == "WINDOW"
    v, e = rig.set_answer("GUARD_GROSS", 0, REAL32)
    assert v.param_value == 0.0 and e is None and v.param_type == UINT8

    refused = [  # name, value, type, reason; the value held must come back unchanged
        ("KAPPA", 1.5, REAL32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),     # kappa < 1
        ("KAPPA", math.nan, REAL32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),
        ("WINDOW", 33, UINT16, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),     # RAC_S_MAX 32
        ("WINDOW", 8.5, UINT16, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),    # not an integer
        ("WINDOW", 8, UINT8, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),       # wrong type
        ("WINDOW", 8.5, REAL32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),    # REAL32: integer
        ("GUARD_TRUST", 0.5, REAL32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),  # 0 or 1
        ("Q_WEIGHT", 2, mav.MAV_PARAM_TYPE_INT32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),
        ("GUARD_TRUST", 2, UINT8, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),  # 0 or 1
        ("OSC_G", 0.5, REAL32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),     # > switch_on_g
        ("U_LIMIT_OLEF_DEG", 31, REAL32, mav.MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE),
        ("DT", 0.01, REAL32, mav.MAV_PARAM_ERROR_READ_ONLY),
        ("HIST_Q", 3, UINT8, mav.MAV_PARAM_ERROR_READ_ONLY),
        ("PRM_PENDING", 0, UINT16, mav.MAV_PARAM_ERROR_READ_ONLY),
    ]
    for name, value, ptype, reason in refused:
        rig.read(name)
        before = rig.value(name)
        assert before is not None
        v, e = rig.set_answer(name, value, ptype)
        assert v.param_value == before.param_value, (name, value)
        assert v.param_index == before.param_index and v.param_type == before.param_type
        assert e is not None and e.error == reason, (name, value, ptype)
        assert e.param_id == name and e.param_index == before.param_index

    # an unknown name: PARAM_ERROR only, there is no value to report
    rig.drain(rig.gcs)
    rig.set("no_such_thing", 1.0, REAL32)
    e = rig.error()
    assert e is not None and e.error == mav.MAV_PARAM_ERROR_DOES_NOT_EXIST
    assert e.param_id == "no_such_thing" and e.param_index == -1
    assert rig.wait(rig.gcs, lambda m: m.get_type() == "PARAM_VALUE", QUIET_S) is None
    assert "param_sets=4 param_refused=14 " in _stop(rig)


def test_requests_for_other_targets_are_ignored(rig: Rig) -> None:
    rig.drain(rig.gcs)
    for target in ((42, COMPID_CONTROLLER), (SYSID_CONTROLLER, 7), (42, 0)):
        rig.set("R_WEIGHT", 5.0, REAL32, target)
        rig.read("R_WEIGHT", -1, target)
        rig.gcs.send(rig.gcs.mav.param_request_list_encode(*target))
    assert rig.wait(rig.gcs, lambda m: m.get_type() in ("PARAM_VALUE", "PARAM_ERROR"),
                    QUIET_S) is None
    rig.read("R_WEIGHT", -1, (SYSID_CONTROLLER, 0))     # component 0: every component
    v = rig.value("R_WEIGHT")
    assert v is not None and v.param_value == 1.0       # never set by the ones above
    rig.read("R_WEIGHT", -1, (0, 0))                    # system 0: every system
    assert rig.value("R_WEIGHT") is not None


def test_changes_while_the_loop_is_switched_on(rig: Rig) -> None:
    rig.engage(True)
    st, _ = rig.step()
    assert st.mode in (mav.ASE_CTRL_MODE_IDENTIFYING, mav.ASE_CTRL_MODE_ACTIVE)
    for _ in range(40):
        st, _ = rig.step()
    assert st.mode in (mav.ASE_CTRL_MODE_IDENTIFYING, mav.ASE_CTRL_MODE_ACTIVE)
    assert max(abs(a) for a in rig.ail) > 0.05          # the loop commands the aileron

    # a surface limit: in force from the next step
    v, e = rig.set_answer("U_LIMIT_AIL_DEG", 0.05, REAL32)
    assert e is None and v.param_value == pytest.approx(0.05)
    rig.ail.clear()
    for _ in range(40):
        st, _ = rig.step()
    assert st.mode in (mav.ASE_CTRL_MODE_IDENTIFYING, mav.ASE_CTRL_MODE_ACTIVE)
    assert max(abs(a) for a in rig.ail) <= 0.05 + F32_EPS

    # a gain of the adaptive law: accepted and reported, held until the loop is off
    rig.drain(rig.gcs)
    rig.set("R_WEIGHT", 1.5, REAL32)
    v = rig.value("R_WEIGHT")
    assert v is not None and v.param_value == 1.5
    pending = rig.value("PRM_PENDING")                  # announced after the answer
    assert pending is not None and pending.param_value == 1
    rig.step()
    assert "param R_WEIGHT=1.5 (held until the loop is off" in rig.stderr()

    # a window size: refused while engaged, the GCS keeps seeing the value held
    v, e = rig.set_answer("WINDOW", 16, UINT16)
    assert v.param_value == 32 and e is not None
    assert e.error == mav.MAV_PARAM_ERROR_PERMISSION_DENIED

    # pilot disengage: the loop is off, the held gain comes into force
    rig.drain(rig.gcs)
    rig.engage(False)
    pending = rig.value("PRM_PENDING")
    assert pending is not None and pending.param_value == 0
    assert "1 held parameter change now in force" in rig.stderr()
    # once the disengage fade has brought the commands to neutral, the window may change
    for _ in range(40):
        st, cmd = rig.step()
    assert st.mode == mav.ASE_CTRL_MODE_OFF and cmd.ail == 0.0 and cmd.tef == 0.0
    v, e = rig.set_answer("WINDOW", 16, UINT16)
    assert e is None and v.param_value == 16
    st, _ = rig.step()
    assert st.mode == mav.ASE_CTRL_MODE_OFF              # restarted histories, still off
    assert "param WINDOW=16 (in force, its estimation window restarted)" in rig.stderr()
    # engaged again, the loop switches on with the new parameters and the limit still holds
    rig.engage(True)
    rig.ail.clear()
    for _ in range(20):
        st, _ = rig.step()
    assert st.mode in (mav.ASE_CTRL_MODE_IDENTIFYING, mav.ASE_CTRL_MODE_ACTIVE)
    assert max(abs(a) for a in rig.ail) <= 0.05 + F32_EPS
    assert "param_refused=1 " in _stop(rig)


def _stop(rig: Rig) -> str:
    """SIGTERM, clean exit, the summary line."""
    rig.proc.terminate()
    assert rig.proc.wait(10) == 0
    text = rig.stderr()
    return next(line for line in text.splitlines() if line.startswith("ase_rac: stop"))

"""MAVLink 2 signing on the ground-station link, against the real processes (issue: trust the
links). Each test flies `hil run` on the MAVLink lane (lockstep, lco_case2) and attacks the
controller's port from another socket on loopback while it flies.

Before signing, a COMMAND_LONG disengage from sysid 77 on a random port (broadcast target 0,
or with a forged signature) was obeyed, and four PARAM_SET ``u_limit_*_deg = 0.001`` from
sysid 66 clipped the aileron for the rest of the run while summary.json said
``controller_params: {}``. Now the controller takes commands, parameter reads and writes only
signed with the run's key (`hil run` makes one per flight, or takes ``--mav-key``): the
unsigned, the wrongly signed and the replayed are refused, counted (controller.log's stop
line, summary.json ``controller_link``) and listed as ``mav_refused`` events; a parameter
change from anyone who holds the key is accepted and shows up as a ``param_value`` event in
the recording and in ``controller_link.param_changes``.
"""

from __future__ import annotations

import json
import os
import secrets
import socket
import subprocess
import time
from pathlib import Path
from typing import Any

import pytest

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import sign_outgoing
from ase_wire.signing import load_key, sign_timestamp_now, write_key_file
from hil.recorder import read_mcap
from hil.timeseries import read_series

ROOT = Path(__file__).resolve().parents[1]
HIL = ROOT / ".venv" / "bin" / "hil"
SYSID_CONTROLLER = 1
LIMITS = ("U_LIMIT_AIL_DEG", "U_LIMIT_ILEF_DEG", "U_LIMIT_OLEF_DEG", "U_LIMIT_TEF_DEG")


class _Sink:
    def write(self, _data: bytes) -> None:
        pass


def _link(sysid: int, key: bytes | None = None, link_id: int = 0) -> Any:
    link = mav.MAVLink(_Sink(), srcSystem=sysid, srcComponent=1)
    if key is not None:
        sign_outgoing(link, key, link_id)
    return link


def _disengage(link: Any, target: int = 0) -> bytes:
    return bytes(link.command_long_encode(target, 0, mav.MAV_CMD_ASE_ENGAGE, 0, 0.0,
                                          0, 0, 0, 0, 0, 0).pack(link))


def _param_set(link: Any, name: str, value: float) -> bytes:
    return bytes(link.param_set_encode(SYSID_CONTROLLER, 0, name.encode(), value,
                                       mav.MAV_PARAM_TYPE_REAL32).pack(link))


def _start(out: Path, *extra: str) -> tuple[subprocess.Popen[str], int]:
    """`hil run` of lco_case2 on the MAVLink lane (lockstep unless extra says otherwise);
    returns once the controller is engaged
    (plant_config.json is written after the rig's signed engage was acknowledged), with the
    controller's port."""
    proc = subprocess.Popen([str(HIL), "run", str(ROOT / "scenarios" / "lco_case2.toml"),
                             "--link", "mavlink", "--no-reference", "--out", str(out), *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    cfg_path = out / "plant_config.json"
    deadline = time.monotonic() + 60
    while not cfg_path.is_file() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.02)
    assert cfg_path.is_file(), proc.communicate(timeout=60)[0][-3000:]
    time.sleep(0.1)            # written: let the plant read it
    return proc, int(json.loads(cfg_path.read_text())["link"]["controller_port"])


def _finish(proc: subprocess.Popen[str], out: Path) -> dict[str, Any]:
    stdout, _ = proc.communicate(timeout=180)
    assert proc.returncode in (0, 1), stdout[-3000:]     # flown to the end and judged
    return dict(json.loads((out / "summary.json").read_text()))


def test_spoofed_commands_and_parameter_writes_are_refused(tmp_path: Path) -> None:
    """A stranger without the key, from its own port: unsigned disengages (its sysid, the
    ground station's sysid 255, broadcast and addressed), a disengage signed with a key of
    its own (a forged signature), and the four surface-limit PARAM_SETs of the finding,
    unsigned and forged. None of it acts; each is counted; the run passes as without it."""
    out = tmp_path / "run"
    # realtime: the flight lasts its 8 s of wall time, so both bursts meet a flying
    # controller (a lockstep flight ended before the second, once the loop got fast)
    proc, port = _start(out, "--mode", "realtime")
    forged_key = secrets.token_bytes(32)
    sent = {"unsigned": 0, "bad_signature": 0}
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        for burst in range(2):               # at once after the engage, and 1 s later
            if burst:
                time.sleep(1.0)
            for sysid in (77, 255):
                for target in (0, SYSID_CONTROLLER):
                    s.sendto(_disengage(_link(sysid), target), ("127.0.0.1", port))
                    sent["unsigned"] += 1
                s.sendto(_disengage(_link(sysid, forged_key, burst)), ("127.0.0.1", port))
                sent["bad_signature"] += 1
            for name in LIMITS:
                s.sendto(_param_set(_link(66), name, 0.001), ("127.0.0.1", port))
                sent["unsigned"] += 1
                s.sendto(_param_set(_link(66, forged_key, 3), name, 0.001), ("127.0.0.1", port))
                sent["bad_signature"] += 1
            # the controller still flies (its stop line is not written): it got the burst
            assert "ase_rac: stop" not in (out / "controller.log").read_text(), \
                "the flight ended before the attack was over"
    summary = _finish(proc, out)
    assert summary["passed"], summary.get("error")
    link = summary["controller_link"]
    assert link["signing"] == "on"
    assert link["mav_unsigned"] == sent["unsigned"] == 16, link
    assert link["mav_bad_signature"] == sent["bad_signature"] == 12, link
    assert link["mav_replayed"] == 0 and link["param_sets"] == 0 and link["param_refused"] == 0
    assert link["param_changes"] == []
    assert link["mav_signed_ok"] >= 1                  # the rig's own, signed, engage
    refused = [e for e in summary["events"] if e["kind"] == "mav_refused"]
    assert len(refused) == 20        # of 28: the log has the first 20, the counters all
    assert {e["why"] for e in refused} == {"unsigned", "bad_signature"}
    assert {e["sysid"] for e in refused} >= {77, 255}
    assert {e["msg"] for e in refused} == {"COMMAND_LONG", "PARAM_SET"}
    assert all(e["from"] != f"127.0.0.1:{port}" for e in refused)
    log = (out / "controller.log").read_text()
    assert "disengaged by ground station" not in log and "ase_rac: param " not in log
    # flown engaged to the end, surfaces unclipped
    kinds = [e["kind"] for e in summary["events"]]
    assert "switch_on" in kinds and "param_value" not in kinds
    ts = read_series(out)
    assert ts["ctrl.mode"][-1] == ts["ctrl.mode"][len(ts["ctrl.mode"]) // 2]
    assert summary["metrics"]["max_surface_deg"] > 0.1


def test_signed_writes_are_taken_and_recorded_replays_are_not(tmp_path: Path) -> None:
    """With the run's key (given with --mav-key): a PARAM_SET U_LIMIT_AIL_DEG = 0.001 from
    sysid 66 is accepted (the key is the authority, not the sysid) and recorded (a
    param_value event in the recording, controller_link.param_changes); the same bytes sent
    again are a replay and refused; a signed disengage timestamped two minutes ago on a new
    stream is refused as a replay; the aileron is clipped from the set on. Forged
    ASE_HIL_COMMAND and PARAM_VALUE sent to the plant's ports are dropped. In realtime, so
    the flight lasts its 8 s and the set lands mid-flight (a lockstep flight takes less than
    a second of wall time, after the plant's start-up)."""
    key_file = write_key_file(tmp_path / "run.key", secrets.token_bytes(32))
    assert (os.stat(key_file).st_mode & 0o777) == 0o600
    key = load_key(key_file)
    out = tmp_path / "run"
    proc, port = _start(out, "--mav-key", str(key_file), "--mode", "realtime")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        time.sleep(3.0)                          # the plant is up and flying (t about 2 s)
        signed = _param_set(_link(66, key, 5), "U_LIMIT_AIL_DEG", 0.001)
        s.sendto(signed, ("127.0.0.1", port))
        time.sleep(0.2)
        s.sendto(signed, ("127.0.0.1", port))            # a replay of a captured message
        old = _link(66, key, 6)
        old.signing.timestamp = sign_timestamp_now() - 120 * 100_000
        s.sendto(_disengage(old), ("127.0.0.1", port))   # recorded two minutes ago
        # and the other direction: a forged full-deflection command to the plant's loop
        # port, a forged PARAM_VALUE to the ground station's: not from the controller's
        # port, so dropped and counted by the plant
        cfg = json.loads((out / "plant_config.json").read_text())
        fake = _link(SYSID_CONTROLLER)
        for i in range(5):
            s.sendto(bytes(fake.ase_hil_command_encode(400 + i, 30.0, 30.0, 30.0, 30.0)
                           .pack(fake)), ("127.0.0.1", cfg["link"]["plant_port"]))
            s.sendto(bytes(fake.param_value_encode(b"U_LIMIT_AIL_DEG", 99.0,
                                                   mav.MAV_PARAM_TYPE_REAL32, 30, 10)
                           .pack(fake)), ("127.0.0.1", cfg["gcs"]["port"]))
        assert proc.poll() is None, "the run ended before the attack was over"
    summary = _finish(proc, out)
    link = summary["controller_link"]
    assert link["param_sets"] == 1 and link["mav_replayed"] == 2, link
    assert link["mav_unsigned"] == 0 and link["mav_bad_signature"] == 0, link
    assert [(p["name"], p["value"]) for p in link["param_changes"]] == [
        ("U_LIMIT_AIL_DEG", 0.001)]
    refused = [e for e in summary["events"] if e["kind"] == "mav_refused"]
    assert [e["why"] for e in refused] == ["replayed", "replayed"]
    assert [e["msg"] for e in refused] == ["PARAM_SET", "COMMAND_LONG"]
    log = (out / "controller.log").read_text()
    assert "disengaged by ground station" not in log
    # in the recording itself, at the sample the plant heard it
    _, events, end = read_mcap(out / "recording.mcap")
    assert end is not None
    assert end["link_counters"]["foreign_datagrams"] == 5, end["link_counters"]
    assert end["gcs"]["foreign_datagrams"] == 5, end["gcs"]
    pv = [e for e in events if e["kind"] == "param_value" and e["name"] == "U_LIMIT_AIL_DEG"]
    assert len(pv) == 1 and abs(pv[0]["value"] - 0.001) < 1e-6 and pv[0]["k"] > 0, pv
    assert any(e["kind"] == "param_value" for e in summary["events"])
    # the set acted: the aileron command is within 0.001 deg from then on
    ts = read_series(out)
    after = ts["t"] > pv[0]["t"] + 0.05
    assert after.any() and float(abs(ts["u.ail.cmd"][after]).max()) <= 0.001 + 1e-6


def test_a_key_file_others_can_read_is_bad_input(tmp_path: Path) -> None:
    """`hil run --mav-key` checks the file as ase_rac does: exit 2, naming it, before
    anything flies."""
    key_file = tmp_path / "loose.key"
    key_file.write_text(secrets.token_bytes(32).hex() + "\n")
    key_file.chmod(0o644)
    res = subprocess.run([str(HIL), "run", str(ROOT / "scenarios" / "lco_case2.toml"),
                          "--link", "mavlink", "--no-reference", "--out", str(tmp_path / "run"),
                          "--mav-key", str(key_file)], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 2, res.stderr
    assert "chmod 600" in res.stderr and str(key_file) in res.stderr
    assert not (tmp_path / "run" / "summary.json").exists()
    key_file.chmod(0o600)
    key_file.write_text("00" * 31 + "\n")
    res = subprocess.run([str(HIL), "run", str(ROOT / "scenarios" / "lco_case2.toml"),
                          "--mav-key", str(key_file), "--out", str(tmp_path / "run")],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "64 hex digits" in res.stderr, res.stderr


def test_the_python_side_signs_as_the_spec_says(tmp_path: Path) -> None:
    """MavEndpoint with a key: what it sends verifies with that key (pymavlink's own check,
    which refuses unsigned and wrongly signed), its timestamp is the wall clock's even after
    a long pause (a controller restarted since takes a new stream only within a minute of
    its clock), and a key file is written 0600 and read back."""
    from ase_wire.mavlink_codec import MavEndpoint
    from ase_wire.signing import new_key_file

    key = load_key(new_key_file(tmp_path / "k.hex"))
    assert (os.stat(tmp_path / "k.hex").st_mode & 0o777) == 0o600
    rx_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx_sock.bind(("127.0.0.1", 0))
    port = rx_sock.getsockname()[1]
    tx = MavEndpoint(("127.0.0.1", 0), ("127.0.0.1", port), 255, 190, key=key, link_id=2)
    try:
        tx.mav.signing.timestamp = sign_timestamp_now() - 3600 * 100_000   # an hour behind
        tx.send(tx.mav.heartbeat_encode(6, 8, 0, 0, 4))
        data = rx_sock.recv(512)
        checker = _link(1)
        checker.signing.secret_key = key                   # verifies, takes nothing unsigned
        msgs = checker.parse_buffer(data) or []
        assert [m.get_type() for m in msgs] == ["HEARTBEAT"]
        stamp = int.from_bytes(data[-12:-6], "little")
        assert data[-13] == 2 and abs(stamp - sign_timestamp_now()) < 5 * 100_000
        wrong = _link(1)
        wrong.signing.secret_key = secrets.token_bytes(32)
        with pytest.raises(mav.MAVError, match="Invalid signature"):
            wrong.parse_buffer(data)
    finally:
        tx.close()
        rx_sock.close()

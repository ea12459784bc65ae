"""MAVProxy, a real ground station, against a real `ase_rac` (issue 22, item 4).

MAVProxy fetched all parameters of a running ase_rac, but `param set osc_g 0.3` and
`param set OSC_G 0.35` both answered "Unable to find parameter": MAVProxy, like ArduPilot's
and PX4's parameter sets, works in upper case, and our ids were lower case. Now the ids are
the upper-case form (docs/linux_port.md section 4) and every lookup ignores case.

One run, as the rig flies (signed, loopback only): ase_rac (the real core, lco_case1, the
MAVLink lane in lockstep, `--mav-key`) and `mavproxy.py` (MAVProxy 1.8.75, `make mavproxy`)
as its ground station on the port `--gcs-peer` names, driven through its stdin:

- signing: MAVProxy takes a passphrase (`signing key PASSPHRASE`) and signs with its
  SHA-256; the controller's key file is that digest as 64 hex digits (mode 0600). The stop
  line must count MAVProxy's messages signed and none unsigned, forged or replayed;
- fetch: MAVProxy's mav.parm has every id of the table and no other (39: the 37 of
  param_table.c and the port's HIST_Q, PRM_PENDING);
- read: `param show OSC_G` prints the value `--param osc_g=0.1` (lower case, as a scenario
  writes it) started the controller with;
- set: `param set osc_g 0.15` (typed in lower case, as in the issue) and `param set WINDOW 16`
  (a UINT16, which MAVProxy sends as REAL32); the controller logs both as accepted and our
  own ground-station code (ase_wire's signed MavEndpoint) reads the new values back;
- engage and disengage: `long 44100 1` / `long 44100 0` (MAV_CMD_ASE_ENGAGE of
  contracts/ase_hil.xml), acknowledged MAV_RESULT_ACCEPTED, logged by the controller, and
  seen by MAVProxy in the controller's HEARTBEAT (ARMED, DISARMED).

MAVProxy's state (mav.tlog, mav.parm, ~/.mavproxy) goes into the test's tmp folder
(`--state-basedir`, HOME); its working directory (another tmp folder) stays empty: with
those two set, nothing lands in the folder it is started from (the repository).
"""

from __future__ import annotations

import hashlib
import os
import queue
import re
import secrets
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import SYSID_CONTROLLER, MavEndpoint
from ase_wire.signing import load_key, write_key_file
from hil import controller_params as cp
from hil.controller_log import stop_fields
from hil.ports import PortLease
from hil.run import CONTROLLER_BIN

ROOT = Path(__file__).resolve().parents[1]
MAVPROXY = ROOT / ".venv" / "bin" / "mavproxy.py"
COMPID_CONTROLLER = 1
MAV_CMD_ASE_ENGAGE = 44100
LINK_ID_CHECK = 7             # our checker's signing stream (MAVProxy's is its own)
SYSID_CHECK, COMPID_CHECK = 250, 190


def _dialect_engage_id() -> int:
    text = (ROOT / "contracts" / "ase_hil.xml").read_text()
    m = re.search(r'<entry value="(\d+)" name="MAV_CMD_ASE_ENGAGE"', text)
    assert m is not None
    return int(m.group(1))


class Console:
    """MAVProxy's stdin and stdout: send a command, wait for a pattern in what follows."""

    def __init__(self, proc: subprocess.Popen[str]) -> None:
        self.proc = proc
        self.text = ""
        self._q: queue.Queue[str] = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self._q.put(line)

    def mark(self) -> int:
        self._pump(0.0)
        return len(self.text)

    def _pump(self, timeout_s: float) -> None:
        try:
            self.text += self._q.get(timeout=timeout_s) if timeout_s > 0 else self._q.get_nowait()
            while True:
                self.text += self._q.get_nowait()
        except queue.Empty:
            pass

    def send(self, cmd: str) -> int:
        start = self.mark()
        assert self.proc.stdin is not None
        self.proc.stdin.write(cmd + "\n")
        self.proc.stdin.flush()
        return start

    def expect(self, pattern: str, since: int = 0, timeout_s: float = 10.0) -> re.Match[str]:
        end = time.monotonic() + timeout_s
        rx = re.compile(pattern)
        while True:
            m = rx.search(self.text, since)
            if m is not None:
                return m
            left = end - time.monotonic()
            if left <= 0 or (self.proc.poll() is not None and self._q.empty()):
                raise AssertionError(f"MAVProxy never printed /{pattern}/; it printed:\n"
                                     f"{self.text[since:][-3000:]}")
            self._pump(min(0.1, left))


def _read_back(ep: MavEndpoint, name: str, timeout_s: float = 3.0) -> float:
    """PARAM_REQUEST_READ by id from our own (signed) ground-station code; the value."""
    while ep.poll(0.0):
        pass
    ep.send(ep.mav.param_request_read_encode(SYSID_CONTROLLER, COMPID_CONTROLLER,
                                             name.encode("ascii"), -1))
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        for m in ep.poll(0.05):
            if m.get_type() == "PARAM_VALUE" and m.param_id == name:
                return float(m.param_value)
    raise AssertionError(f"no PARAM_VALUE {name} for our read")


def _log_wait(log: Path, text: str, timeout_s: float = 5.0) -> None:
    end = time.monotonic() + timeout_s
    while text not in log.read_text():
        assert time.monotonic() < end, f"controller log never said {text!r}:\n{log.read_text()}"
        time.sleep(0.05)


def test_mavproxy_reads_sets_and_engages_the_controller_signed(tmp_path: Path) -> None:
    if not CONTROLLER_BIN.is_file():
        pytest.fail(f"{CONTROLLER_BIN} not built: run `make build`")
    if not MAVPROXY.is_file():
        pytest.fail(f"{MAVPROXY} not installed: run `make mavproxy`")
    assert _dialect_engage_id() == MAV_CMD_ASE_ENGAGE == mav.MAV_CMD_ASE_ENGAGE
    t0 = time.monotonic()

    # MAVProxy's key is SHA-256(passphrase) (mavproxy_signing.passphrase_to_key): the key
    # file holds that digest, as hil writes any key (ase_wire.signing.write_key_file)
    passphrase = secrets.token_hex(16)
    key_file = write_key_file(tmp_path / "mav_key.hex",
                              hashlib.sha256(passphrase.encode("ascii")).digest())
    assert load_key(key_file) == hashlib.sha256(passphrase.encode("ascii")).digest()

    lease = PortLease(4)
    ctrl_port, gcs_port, plant_port, check_port = lease.ports
    log = tmp_path / "controller.log"
    state = tmp_path / "mavproxy"
    cwd = tmp_path / "cwd"            # as a repository would be: MAVProxy must leave it alone
    state.mkdir()
    cwd.mkdir()
    ctrl_cmd = [str(CONTROLLER_BIN), "--case", "lco_case1", "--link", "mavlink",
                "--mode", "lockstep", "--mav-key", str(key_file),
                "--mav-bind", f"127.0.0.1:{ctrl_port}", "--gcs-peer", f"127.0.0.1:{gcs_port}",
                "--plant-peer", f"127.0.0.1:{plant_port}", "--idle-timeout-s", "0",
                "--param", "osc_g=0.1"]         # lower case, as the scenarios write it
    # headless, loopback only, no stream requests; only the modules the test uses (the
    # default set has terrain, adsb, ... which would reach out on their own), no MAVFTP
    # attempt (ase_rac has none: MAVProxy would wait for it to time out before
    # PARAM_REQUEST_LIST); its state in the tmp folder
    mp_cmd = [str(MAVPROXY), f"--master=udpin:127.0.0.1:{gcs_port}", "--streamrate=-1",
              "--default-modules=log,signing,param,cmdlong",
              f"--state-basedir={state}", f"--cmd=set param_ftp 0; signing key {passphrase}"]
    env = {k: v for k, v in os.environ.items() if not k.startswith("DISPLAY")}
    env.update(HOME=str(state), MPLBACKEND="Agg", PYTHONUNBUFFERED="1")
    check = MavEndpoint(("127.0.0.1", check_port), ("127.0.0.1", ctrl_port), SYSID_CHECK,
                        COMPID_CHECK, key=load_key(key_file), link_id=LINK_ID_CHECK)
    with log.open("wb") as fh:
        ctrl = subprocess.Popen(ctrl_cmd, stderr=fh)
    mp = subprocess.Popen(mp_cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, cwd=cwd, env=env, text=True, bufsize=1)
    con = Console(mp)
    try:
        # the fetch: every parameter of the table, by PARAM_REQUEST_LIST
        n = len(cp.TABLE) + len(cp.PORT_EXTRA)
        con.expect(r"Detected vehicle 1:1", timeout_s=15.0)
        m = con.expect(r"Received (\d+) parameters", timeout_s=15.0)
        assert int(m.group(1)) == n == 43
        m = con.expect(r"Saved (\d+) parameters to (\S+)", m.start())   # written, closed
        parm = Path(m.group(2))
        assert int(m.group(1)) == n and parm.parent == state
        saved = [ln.split()[0] for ln in parm.read_text().splitlines() if ln.strip()]
        assert sorted(saved) == sorted([p.name for p in cp.TABLE] + list(cp.PORT_EXTRA))

        # read: the --param value, by its upper-case id
        at = con.send("param show OSC_G")
        m = con.expect(r"OSC_G\s+([0-9.eE+-]+)", at)
        assert float(m.group(1)) == pytest.approx(0.1, abs=1e-6)
        at = con.send("param show WINDOW")
        m = con.expect(r"WINDOW\s+([0-9.eE+-]+)", at)
        assert float(m.group(1)) == 32.0

        # set: typed in lower case (MAVProxy sends OSC_G), and a UINT16 (sent as REAL32)
        at = con.send("param set osc_g 0.15")
        _log_wait(log, "ase_rac: param OSC_G=0.15 (in force)")
        assert "Unable to find parameter" not in con.text[at:]
        con.send("param set WINDOW 16")
        _log_wait(log, "ase_rac: param WINDOW=16 (in force, its estimation window restarted)")
        assert _read_back(check, "OSC_G") == pytest.approx(0.15, abs=1e-6)
        assert _read_back(check, "WINDOW") == 16.0
        at = con.send("param show OSC_G")        # MAVProxy's own copy, from the PARAM_VALUE
        m = con.expect(r"OSC_G\s+([0-9.eE+-]+)", at)
        assert float(m.group(1)) == pytest.approx(0.15, abs=1e-6)

        # engage and disengage by COMMAND_LONG MAV_CMD_ASE_ENGAGE
        at = con.send(f"long {MAV_CMD_ASE_ENGAGE} 1")
        con.expect(rf"COMMAND_ACK {{command : {MAV_CMD_ASE_ENGAGE}, result : "
                   rf"{mav.MAV_RESULT_ACCEPTED},", at)
        _log_wait(log, "ase_rac: engaged by ground station")
        con.expect(r"\bARMED\b", at)              # the controller's HEARTBEAT says so
        at = con.send(f"long {MAV_CMD_ASE_ENGAGE} 0")
        con.expect(rf"COMMAND_ACK {{command : {MAV_CMD_ASE_ENGAGE}, result : "
                   rf"{mav.MAV_RESULT_ACCEPTED},", at)
        _log_wait(log, "ase_rac: disengaged by ground station")
        con.expect(r"\bDISARMED\b", at)
    finally:
        if mp.stdin is not None:
            mp.stdin.close()                      # EOF: MAVProxy's input loop stops it
        try:
            mp.wait(10)
        except subprocess.TimeoutExpired:
            mp.send_signal(signal.SIGTERM)
            try:
                mp.wait(5)
            except subprocess.TimeoutExpired:
                mp.kill()
                mp.wait()
        if ctrl.poll() is None:
            ctrl.terminate()
        try:
            ctrl.wait(10)
        except subprocess.TimeoutExpired:
            ctrl.kill()
            ctrl.wait()
        check.close()
        lease.release()

    text = log.read_text()
    assert ctrl.returncode == 0, text
    stop = stop_fields(text.splitlines())
    assert stop is not None, text
    # MAVProxy signed every message it sent (requests, sets, commands); none was refused
    assert stop["mav_signing"] == "on"
    assert int(stop["mav_unsigned"]) == 0 and int(stop["mav_bad_signature"]) == 0, stop
    assert int(stop["mav_replayed"]) == 0 and int(stop["mav_streams_full"]) == 0, stop
    assert int(stop["mav_signed_ok"]) >= 6, stop
    assert int(stop["param_sets"]) == 2 and int(stop["param_refused"]) == 0, stop
    # MAVProxy's state went to --state-basedir and HOME, none into its working directory
    assert (state / "mav.tlog").is_file()
    assert list(cwd.iterdir()) == []
    assert not any((ROOT / f).exists() for f in ("mav.tlog", "mav.tlog.raw", "mav.parm"))
    print(f"MAVProxy test: {time.monotonic() - t0:.1f} s")

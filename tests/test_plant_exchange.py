"""The sample's MAVLink exchange in C (plant_server/kernel/plant_exchange.c, plant_exchange.py)
is an accelerator of the Python path, never a second protocol: the datagram it sends is the
one pymavlink's packer makes, what it takes decodes to what MavPlantLink and the ground
station decode, anything else it hands back whole to pymavlink's parser, and a seeded
lockstep run records the same bytes with it (and its blocks of quiet samples) and without
it (issue 20)."""

from __future__ import annotations

import socket
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.ground_station import GroundStation
from ase_wire.mavlink_codec import (
    COMPID_PLANT,
    SYSID_CONTROLLER,
    SYSID_PLANT,
    _Sink,
    free_udp_port,
    pack_values,
)
from ase_wire.plant_link import MavPlantLink
from plant_server import plant_exchange as px

SENSOR = mav.MAVLINK_MSG_ID_ASE_HIL_SENSOR
COMMAND = mav.MAVLINK_MSG_ID_ASE_HIL_COMMAND
STATUS = mav.MAVLINK_MSG_ID_ASE_CTRL_STATUS


def test_the_exchange_is_built_and_in_use() -> None:
    # make test builds it (Makefile: plant-kernel); a plant that silently fell back to the
    # Python path would pass every other test, only slower
    assert px.status() == "c", px.status()


class Rig:
    """A plant's link and ground station, and a socket where the controller would be."""

    def __init__(self) -> None:
        cp, pp, gp = free_udp_port(), free_udp_port(), free_udp_port()
        self.ctrl = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.ctrl.bind(("127.0.0.1", cp))
        self.ctrl.settimeout(2.0)
        self.stranger = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.stranger.bind(("127.0.0.1", 0))
        self.plant_port, self.gcs_port = pp, gp
        self.link = MavPlantLink(("127.0.0.1", pp), ("127.0.0.1", cp))
        self.gcs = GroundStation(gp, cp)
        self.xchg = px.Exchange(self.link, self.gcs)
        self.mav = mav.MAVLink(_Sink(), srcSystem=SYSID_CONTROLLER, srcComponent=1)

    def pack(self, msgid: int, values: list[object]) -> bytes:
        buf = pack_values(self.mav, msgid, values)
        self.mav.seq = (self.mav.seq + 1) % 256
        return buf

    def command(self, k: int, u: tuple[float, ...] = (1.5, -2.25, 0.5, 0.0)) -> bytes:
        return self.pack(COMMAND, [k, *u])

    def status(self, k: int, mode: int = 3, case_id: int = 2) -> bytes:
        cls = mav.MAVLink_ase_ctrl_status_message
        v: dict[str, object] = {n: 0 for n in cls.fieldnames}
        v.update(sample=k, mode=mode, id_state=2, case_id=case_id, id_error=0.03125,
                 step_time_us=12.5, step_time_max_us=40.0, deadline_misses=1, crc_errors=2,
                 pick_source=1, pick_distance=0.25, nearest_case_id=case_id,
                 nearest_distance=0.25, runner_up_case_id=5, runner_up_distance=-1.0)
        return self.pack(STATUS, [v[n] for n in cls.fieldnames])

    def to_plant(self, *bufs: bytes, sock: socket.socket | None = None) -> None:
        for b in bufs:
            (sock or self.ctrl).sendto(b, ("127.0.0.1", self.plant_port))

    def to_gcs(self, *bufs: bytes) -> None:
        for b in bufs:
            self.ctrl.sendto(b, ("127.0.0.1", self.gcs_port))

    def settle(self) -> None:
        time.sleep(0.02)        # loopback delivers at once; leave no doubt

    def sample(self, k: int, timeout_s: float = 0.5, gcs_mode: int = px.GCS_WAIT,
               wait_s: float = 0.2) -> px.Exchanged:
        y = {"tip_accel_le": 0.5, "tip_accel_te": -0.25, "fus_roll": 0.0, "fus_yaw": 1.0}
        assert self.xchg.ready()
        r = self.xchg.sample(k, y, 0b1101, timeout_s, 0.0, gcs_mode, wait_s)
        self.gcs.take_status(r.gcs_statuses, r.gcs_heartbeats, r.gcs_last)
        return r

    def close(self) -> None:
        for s in (self.ctrl, self.stranger):
            s.close()
        self.link.close()
        self.gcs.close()


@pytest.fixture
def rig() -> Iterator[Rig]:
    r = Rig()
    yield r
    r.close()


def test_the_sensor_datagram_is_the_one_pymavlinks_packer_makes(rig: Rig) -> None:
    twin = mav.MAVLink(_Sink(), srcSystem=SYSID_PLANT, srcComponent=COMPID_PLANT)
    for k in (0, 1, 255, 256, 80_000):
        twin.seq = rig.link.ep.mav.seq
        r = rig.sample(k, timeout_s=0.001, gcs_mode=px.GCS_NONE)
        assert r.phase == px.COMMAND and r.got is None        # nobody answered
        got, _ = rig.ctrl.recvfrom(4096)
        want = pack_values(twin, SENSOR, [round(k * 0.0125 * 1e6), k, 0.5, -0.25, 0.0, 1.0,
                                          0b1101])
        assert got == want, k
        assert rig.link.ep.mav.seq == (twin.seq + 1) % 256
    assert rig.link.ep.mav.total_packets_sent == 5


def test_what_it_takes_decodes_as_the_python_path_decodes_it(rig: Rig) -> None:
    k = 7
    rig.to_plant(b"not mavlink", sock=rig.stranger)      # foreign: counted and dropped
    rig.to_plant(rig.status(k), rig.command(k - 1), rig.command(k))
    hb = rig.mav.heartbeat_encode(0, 0, 0, 0, 0).pack(rig.mav)
    rig.to_gcs(hb, rig.status(k - 1), rig.status(k))
    rig.settle()
    r = rig.sample(k)
    assert r.phase == px.DONE and r.got is not None and not r.status_missed
    assert r.got.echo == k and r.got.u_deg == (1.5, -2.25, 0.5, 0.0)
    assert r.got.rx_ns >= r.sent_ns
    [st] = r.status_groups                   # one group: the status before the command
    assert rig.link.ep.foreign == 1
    assert rig.gcs.heartbeats == 1 and rig.gcs.statuses == 2 and rig.gcs.last_sample == k
    c_state = (st, dict(rig.gcs.counters), rig.gcs.pick, rig.gcs.id_error,
               rig.gcs.step_time_max_us)
    # the same bytes through the Python path: the same values, of the same types
    py = Rig()
    try:
        py.to_plant(py.status(k), py.command(k - 1), py.command(k))
        py.to_gcs(hb, py.status(k - 1), py.status(k))
        py.settle()
        cmds, stats = py.link.poll(0.0)
        py.gcs.drain(0.0)
        assert [c.echo for c in cmds] == [k - 1, k]
        assert cmds[-1].u_deg == r.got.u_deg
        s0 = stats[0]
        py_status = (s0.mode, s0.id_state, s0.case_id, s0.deadline_misses, s0.step_time_us,
                     s0.id_error, *s0.pick.values())
        assert tuple(s0.pick) == px.STATUS_KEYS[6:]
        py_state = (py_status, dict(py.gcs.counters), py.gcs.pick, py.gcs.id_error,
                    py.gcs.step_time_max_us)
        assert py_state == c_state
        assert [type(v) for v in py_status] == [type(v) for v in st]
        assert [type(v) for v in py.gcs.pick.values()] == \
            [type(v) for v in rig.gcs.pick.values()]
        assert py.link.ep.mav.total_packets_received == rig.link.ep.mav.total_packets_received
        assert py.gcs.ep.mav.total_bytes_received == rig.gcs.ep.mav.total_bytes_received
    finally:
        py.close()


def test_a_stale_command_is_waited_past_and_the_deadline_holds(rig: Rig) -> None:
    rig.to_plant(rig.command(3))
    rig.settle()
    t0 = time.monotonic()
    r = rig.sample(4, timeout_s=0.05)
    waited = time.monotonic() - t0
    assert r.phase == px.COMMAND and r.got is None
    assert 0.05 <= waited < 0.5
    assert r.gcs_statuses == 0 and r.gcs_heartbeats == 0   # no command, no ground station


def test_a_missing_ground_station_status_is_reported(rig: Rig) -> None:
    rig.to_plant(rig.command(9))
    rig.settle()
    r = rig.sample(9, wait_s=0.02)
    assert r.phase == px.DONE and r.got is not None and r.status_missed


@pytest.mark.parametrize("what", ["bad crc", "two messages", "longer payload", "signed",
                                  "another message"])
def test_what_it_does_not_take_goes_back_whole_to_pymavlinks_parser(rig: Rig,
                                                                     what: str) -> None:
    k = 11
    good = rig.command(k)
    if what == "bad crc":
        odd = good[:-1] + bytes(((good[-1] + 1) % 256,))
    elif what == "two messages":
        odd = rig.status(k) + rig.command(k)
    elif what == "longer payload":
        payload = good[10:-2].ljust(20, b"\0") + b"\x01\x02"    # 2 bytes too many
        body = bytes((good[0], len(payload))) + good[2:10] + payload
        crc = mav.x25crc(body[1:] + bytes((mav.MAVLink_ase_hil_command_message.crc_extra,)))
        odd = body + bytes((crc.crc & 0xFF, crc.crc >> 8))
    elif what == "signed":
        signer = mav.MAVLink(_Sink(), srcSystem=SYSID_CONTROLLER, srcComponent=1)
        signer.signing.secret_key = bytes(range(32))
        signer.signing.sign_outgoing = True
        signer.signing.timestamp = 1
        odd = signer.ase_hil_command_encode(k, 1.5, -2.25, 0.5, 0.0).pack(signer)
    else:
        odd = rig.mav.heartbeat_encode(0, 0, 0, 0, 0).pack(rig.mav)
    rig.to_plant(odd)
    rig.to_plant(b"stranger", sock=rig.stranger)     # read with it, after it: still foreign
    if what != "two messages":
        rig.to_plant(good)
    rig.settle()
    r = rig.sample(k)
    assert r.phase == px.SENT and r.got is None      # stopped at the odd datagram
    assert rig.link.ep.pending and not rig.xchg.ready()
    # handed back: the odd datagram and the peer's after it (read in the same batch), in order
    assert rig.link.ep.pending == [odd] + ([] if what == "two messages" else [good])
    assert rig.link.ep.foreign == 1
    cmds, _ = rig.link.poll(0.5)                      # the Python path goes on
    assert not rig.link.ep.pending
    assert [c.echo for c in cmds] == ([k] if what == "bad crc" else [k, k]
                                      if what in ("longer payload", "signed") else [k])
    assert rig.link.ep.bad_messages == (1 if what == "bad crc" else 0)
    assert rig.xchg.ready()


def test_a_seeded_lockstep_run_records_the_same_bytes_with_and_without_it(
        hil_run, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    runs = {}
    for path in ("c", "off"):
        if path == "off":
            monkeypatch.setenv(px.ENV, "off")
        res = hil_run("scenarios/faults/pilot_disengage_engage.toml", link="mavlink",
                      mode="lockstep", duration=6.0, reference=False, out=tmp_path / path)
        runs[path] = (res.out / "timeseries.csv").read_bytes()
        timing = res.summary["timing"]
        assert timing["plant_exchange"] == "c" if path == "c" else \
            timing["plant_exchange"].startswith("python"), timing["plant_exchange"]
        assert timing["plant_exchanges_c"] == (timing["commands_fresh"] if path == "c" else 0)
        assert timing["commands_fresh"] > 400
        # most samples in blocks of quiet samples, not all: the pilot's disengage and
        # engage and the controller's mode changes are flown one at a time (a block ends
        # before an event and stops at a status with another mode)
        blocks = timing["plant_samples_in_blocks"]
        assert (0.5 * timing["commands_fresh"] < blocks < timing["commands_fresh"] - 4
                if path == "c" else blocks == 0), blocks
    assert len(runs["c"]) > 10_000
    assert runs["c"] == runs["off"]

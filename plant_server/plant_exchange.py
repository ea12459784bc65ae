"""A sample's MAVLink exchange in C (plant_server/kernel/plant_exchange.c), with the Python
path's semantics message by message.

In a lockstep run the plant sends sample k, waits for the command echoing it (reading the
status sent with it) and then for the status of k at the ground station. In Python that was
about 140 us of a 240 us sample (issue 20). The C call does the sending, waiting, reading,
framing, CRC checking and decoding (mavgen's C codec of the dialect XML), and hands back what
the Python path would have absorbed: the command of k, per group of statuses the run loop
absorbs together the last one (absorbing a status overwrites every field it carries, then
compares the mode), and at the ground station how many statuses and heartbeats came and the
last status. The run loop and the ground station absorb those with the same code as what
the Python path decodes (PlantServer._absorb_status_record, GroundStation.take_status). It
is an accelerator, never a second protocol:

* used only where its library was built (`make build`: build/plant_kernel/
  libase_plant_exchange.so), for the MAVLink link only, and for a sample only when neither
  endpoint's pymavlink parser holds a partial message or a handed-back datagram, nobody has
  a message callback and nothing on the loop link is signed;
* it takes only what the Python fast path takes of the messages a sample brings (one
  unsigned MAVLink 2 message a datagram, a good CRC, a payload no longer than the message's,
  from the peer's address and port); anything else from the peer stops the call and is
  handed back whole (MavEndpoint.push_back), and the Python path goes on from there:
  pymavlink parses and counts it as before;
* ASE_HIL_PLANT_EXCHANGE=off forces the Python path (tests/test_plant_exchange.py flies
  both and compares what they record).
"""

from __future__ import annotations

import ctypes
import logging
import os
import socket
import struct
from pathlib import Path
from typing import Any, NamedTuple

from ase_wire.ground_station import GroundStation
from ase_wire.mavlink_codec import DATAGRAM_MAX
from ase_wire.names import DT, PICK_FIELDS, SENSORS, STATUS_COUNTERS
from ase_wire.plant_link import MavPlantLink, RxCommand
from plant_server import native

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = ROOT / "build" / "plant_kernel" / "libase_plant_exchange.so"
ENV = "ASE_HIL_PLANT_EXCHANGE"
ABI = 2

MAX_GROUPS = 4
DGRAM = DATAGRAM_MAX   # as MavEndpoint reads a datagram (XCHG_DGRAM in the C file)
BATCH = 8

# where a call stopped (plant_exchange.c)
SENT, COMMAND, DRAINED, DONE = 1, 2, 3, 4
GCS_NONE, GCS_DRAIN, GCS_WAIT = 0, 1, 2
EP_LOOP, EP_GCS = 0, 1

_I64 = ctypes.c_int64
_F64 = ctypes.c_double

STATUS_KEYS = ("mode", "id_state", "case_id", "deadline_misses", "step_time_us", "id_error",
               *PICK_FIELDS)
"""struct xchg_status: ASE_CTRL_STATUS as the run loop absorbs it (its `ctrl` keys)."""
GCS_STATUS_KEYS = ("sample", *STATUS_COUNTERS, "step_time_max_us", "id_error", *PICK_FIELDS)
"""struct xchg_gcs_status: ASE_CTRL_STATUS as the ground station keeps it."""
_FLOATS = frozenset(("step_time_us", "id_error", "step_time_max_us", "pick_distance",
                     "nearest_distance", "runner_up_distance"))


def _record(name: str, keys: tuple[str, ...]) -> tuple[type[ctypes.Structure], struct.Struct]:
    """A C record of int64 and double fields (the dialect's float fields as double) and the
    struct that reads it: ints come back as int and floats as float, as pymavlink's."""
    fields = [(n, _F64 if n in _FLOATS else _I64) for n in keys]
    rec = type(name, (ctypes.Structure,), {"_fields_": fields})
    return rec, struct.Struct("<" + "".join("d" if n in _FLOATS else "q" for n in keys))


_Status, _STATUS = _record("_Status", STATUS_KEYS)
_GcsStatus, _GCS_STATUS = _record("_GcsStatus", GCS_STATUS_KEYS)


class _Endpoint(ctypes.Structure):
    _fields_ = [("fd", _I64), ("peer_addr", ctypes.c_uint32), ("peer_port", ctypes.c_uint32)]


_IN_FIELDS = ("k", "seq", "valid", "gcs_mode", "gcs_last_sample")
_IN_DOUBLES = ("y0", "y1", "y2", "y3", "timeout_s", "deadline_s", "status_wait_s")
_OUT_FIELDS = ("phase", "got", "seq_out", "sent_ns", "sent_bytes", "send_errno",
               "status_missed", "deadline_ns", "pushback_ep", "pushback_n", "done_ns",
               "loop_foreign", "loop_packets", "loop_bytes",
               "gcs_foreign", "gcs_packets", "gcs_bytes",
               "cmd_echo", "cmd_rx_ns", "n_groups", "gcs_statuses", "gcs_heartbeats", "waits",
               "enter_ns")
_OUT_DOUBLES = ("w0", "w1", "w2", "w3", "u0", "u1", "u2", "u3")


class _Out(ctypes.Structure):
    """struct xchg_out: what a call did (one per sample of a block)."""
    _fields_ = [*[(n, _I64) for n in _OUT_FIELDS], *[(n, _F64) for n in _OUT_DOUBLES],
                ("groups", _Status * MAX_GROUPS), ("gcs_last", _GcsStatus)]


class _Exchange(ctypes.Structure):
    """struct plant_exchange: set once, then the in and out blocks (read and written each
    with one struct call: ctypes' per-field access cost more than the C exchange)."""
    _fields_ = [("loop", _Endpoint), ("gcs", _Endpoint), ("dt", _F64),
                ("sysid", _I64), ("compid", _I64), ("echo_modulus_m1", _I64),
                *[(n, _I64) for n in _IN_FIELDS],
                *[(n, _F64) for n in _IN_DOUBLES],
                ("o", _Out),
                ("pushback_len", _I64 * BATCH), ("pushback", ctypes.c_char * (BATCH * DGRAM))]


BLOCK_MAX = 16


class _BlockRec(ctypes.Structure):
    _fields_ = [("o", _Out), ("surf", _F64 * 8)]


class _Block(ctypes.Structure):
    """struct plant_block: a block of quiet lockstep samples (plant_exchange_block)."""
    _fields_ = [("sense", ctypes.c_void_p), ("sample", ctypes.c_void_p),
                ("kernel", ctypes.c_void_p), ("z", ctypes.c_void_p),
                ("n_sub", _I64), ("n_fus", _I64), ("draws", _I64), ("m", _I64),
                ("n_state", _I64), ("perm", _I64 * 4), ("deg", _F64),
                ("k0", _I64), ("n", _I64), ("noise", ctypes.c_void_p), ("gust_held", _F64),
                ("last_mode", _I64), ("valid", _I64), ("waits_missed", _I64),
                ("plus_zero", _I64),
                ("timeout_s", _F64), ("status_wait_s", _F64),
                ("n_done", _I64), ("stopped", _I64), ("draws_used", _I64),
                ("sense_ns", _I64), ("step_ns", _I64),
                ("rec", _BlockRec * BLOCK_MAX)]


_IN = struct.Struct(f"<{len(_IN_FIELDS)}q{len(_IN_DOUBLES)}d")
_IN_AT = getattr(_Exchange, _IN_FIELDS[0]).offset
_OUT = struct.Struct(f"<{len(_OUT_FIELDS)}q{len(_OUT_DOUBLES)}d")
_OUT_AT = _Exchange.o.offset
_GROUPS_IN_OUT = _Out.groups.offset
_GCS_IN_OUT = _Out.gcs_last.offset
_REC_AT = _Block.rec.offset
_REC_SIZE = ctypes.sizeof(_BlockRec)
_SURF_IN_REC = _BlockRec.surf.offset
_SURF = struct.Struct("<8d")
_PUSHBACK_AT = _Exchange.pushback.offset
_PUSHBACK_LEN = struct.Struct(f"<{BATCH}q")
_PUSHBACK_LEN_AT = _Exchange.pushback_len.offset
assert SENSORS == ("tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw")   # y, y_wire


_loaded: Any | None = None
_refused: str | None = None


def _load() -> Any | None:
    """The library once per process, or None (and why, logged)."""
    global _loaded, _refused
    if _loaded is not None or _refused is not None:
        return _loaded
    lib, _refused = native.open_library(LIBRARY, ENV, "plant_exchange_abi", ABI)
    if lib is not None:
        lib.plant_exchange_size.restype = ctypes.c_size_t
        lib.plant_block_size.restype = ctypes.c_size_t
        sizes = ((lib.plant_exchange_size(), ctypes.sizeof(_Exchange), "struct"),
                 (lib.plant_block_size(), ctypes.sizeof(_Block), "block struct"))
        wrong = [f"{what} of {c} bytes, this binding's is {py}" for c, py, what in sizes
                 if c != py]
        if wrong:
            _refused = f"{LIBRARY}: {'; '.join(wrong)} (rebuild)"
        else:
            lib.plant_exchange_sample.restype = None
            lib.plant_exchange_sample.argtypes = [ctypes.c_void_p]
            lib.plant_exchange_block.restype = None
            lib.plant_exchange_block.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
            _loaded = lib
    if _refused is not None:
        log.info("plant exchange: the Python path (%s)", _refused)
    return _loaded


def status() -> str:
    """'c' if the exchange can be used in this process, else 'python: <why>'."""
    return "c" if _load() is not None else f"python: {_refused}"


def _endpoint_fields(ep: Any) -> tuple[int, int, int]:
    """(fd, peer address, peer port) of a MavEndpoint, the address and port as sockaddr_in
    holds them (network byte order)."""
    host, port = ep.peer
    return ep.sock.fileno(), int.from_bytes(socket.inet_aton(host), "little"), \
        socket.htons(port)


class Exchanged(NamedTuple):
    """What one call did, decoded: the Python path goes on from `phase`."""
    phase: int
    got: RxCommand | None
    sent_ns: int
    deadline_s: float          # the deadline of the part where the call stopped
    y_wire: dict[str, float]   # the values as sent (MavPlantLink.wire_values)
    status_groups: list[tuple[Any, ...]]
    """Per group of the loop's statuses the run loop absorbs together, the last status
    (STATUS_KEYS' values)."""
    gcs_statuses: int          # the ground station: how many statuses and heartbeats came
    gcs_heartbeats: int
    gcs_last: tuple[Any, ...] | None   # ... and the last status (GCS_STATUS_KEYS' values)
    status_missed: bool        # GCS_WAIT: the status of k did not come in time


class Exchange:
    """The C exchange bound to the plant's MAVLink link and (optional) ground station."""

    def __init__(self, link: MavPlantLink, gcs: GroundStation | None) -> None:
        lib = _load()
        if lib is None:
            raise RuntimeError(f"plant exchange unavailable: {_refused}")
        if not link.ep.only_peer or (gcs is not None and not gcs.ep.only_peer):
            raise ValueError("the C exchange takes datagrams from the peer only (only_peer)")
        self._call = lib.plant_exchange_sample
        self.link = link
        self.gcs = gcs
        x = self._x = _Exchange()
        x.loop.fd, x.loop.peer_addr, x.loop.peer_port = _endpoint_fields(link.ep)
        x.gcs.fd = -1
        if gcs is not None:
            x.gcs.fd, x.gcs.peer_addr, x.gcs.peer_port = _endpoint_fields(gcs.ep)
        x.sysid = link.ep.mav.srcSystem
        x.compid = link.ep.mav.srcComponent
        x.echo_modulus_m1 = link.echo_modulus - 1
        x.dt = DT
        self._xp = ctypes.addressof(x)
        # the struct's bytes, read and written with struct (ctypes' per-field access costs
        # about as much as the exchange, and c_char arrays stop at a NUL)
        self._mem = memoryview((ctypes.c_char * ctypes.sizeof(x)).from_address(self._xp)
                               ).cast("B")
        self.done_ns = 0
        """When the last call's C part returned (CLOCK_MONOTONIC ns): the bench's split."""
        self._block: _Block | None = None
        self.time_ns = dict.fromkeys(("encode", "controller", "receive", "exchanges",
                                      "block_sense", "block_step", "block_samples"), 0)
        """Where the C calls' time went (ns; and how many exchanges with a command, how
        many samples in blocks): the sensor frame's encoding to its send, the send to the
        command's arrival (the controller's turn, the system calls and wake-ups), the
        command to the call's end (the drain, the ground station's status); in blocks, the
        kernel's sensors and steps. bench/bench_loop.py's breakdown."""
        self.waits = 0
        """How often the calls blocked for what they waited for (about one a sample when
        the controller's status and command come together, more when each wakes the plant)."""

    def ready(self) -> bool:
        """Whether this sample may go through C: nothing is signed on the loop link, no
        parser holds a partial message or a handed-back datagram, and nobody has a message
        callback."""
        lep = self.link.ep
        loop = lep.mav
        if loop.signing.sign_outgoing or loop.buf_len() or loop.callback is not None \
                or lep.pending:
            return False
        if self.gcs is not None:
            g = self.gcs.ep
            if g.mav.buf_len() or g.mav.callback is not None or g.pending \
                    or not g.takes_unsigned_plain():
                return False
        return True

    def sample(self, k: int, y: dict[str, float], valid: int, timeout_s: float | None,
               deadline_s: float, gcs_mode: int, status_wait_s: float) -> Exchanged:
        """Send sample k (the sensor values, rounded to float32 on the way) and do what the
        Python path does until its command (and the ground station's status) is in; see the
        C file for the parts. timeout_s (lockstep): the command's deadline after the send;
        None (realtime): deadline_s, CLOCK_MONOTONIC seconds."""
        lep = self.link.ep
        link = lep.mav
        gcs = self.gcs
        mem = self._mem
        _IN.pack_into(mem, _IN_AT, k, link.seq, valid, gcs_mode,
                      -1 if gcs is None or gcs.last_sample is None else gcs.last_sample,
                      y["tip_accel_le"], y["tip_accel_te"], y["fus_roll"], y["fus_yaw"],
                      0.0 if timeout_s is None else timeout_s, deadline_s, status_wait_s)
        self._call(self._xp)
        return self._decoded(mem, _OUT_AT)

    def _decoded(self, mem: memoryview, at: int) -> Exchanged:
        """The call's out block at `at` (the exchange's, or a block's record) decoded, and
        what the Python path keeps of it applied to the endpoints (sequence number,
        counters, datagrams handed back)."""
        lep = self.link.ep
        link = lep.mav
        gcs = self.gcs
        (phase, got, seq, sent_ns, sent_bytes, err, missed, deadline_ns, pb_ep, pb_n,
         self.done_ns, l_foreign, l_packets, l_bytes, g_foreign, g_packets, g_bytes,
         cmd_echo, cmd_rx_ns, n_groups, gcs_statuses, gcs_heartbeats, waits, enter_ns,
         w0, w1, w2, w3, u0, u1, u2, u3) = _OUT.unpack_from(mem, at)
        if err:
            raise OSError(err, os.strerror(err))
        self.waits += waits
        if got:
            t = self.time_ns
            t["encode"] += sent_ns - enter_ns
            t["controller"] += cmd_rx_ns - sent_ns
            t["receive"] += self.done_ns - cmd_rx_ns
            t["exchanges"] += 1
        # what MavEndpoint._sendto keeps after a send, and the parser's counters after a read
        link.seq = seq
        link.total_packets_sent += 1
        link.total_bytes_sent += sent_bytes
        if l_foreign or l_packets:
            lep.foreign += l_foreign
            link.total_packets_received += l_packets
            link.total_bytes_received += l_bytes
        if g_foreign or g_packets:
            g = gcs.ep                                       # type: ignore[union-attr]
            g.foreign += g_foreign
            g.mav.total_packets_received += g_packets
            g.mav.total_bytes_received += g_bytes
            if g.mav.signing.secret_key is not None:
                # unpack_datagram's count of the unsigned messages a key holder takes
                g.mav.signing.unsigned_count += g_packets
        if pb_n:
            xm = self._mem
            pb = lep if pb_ep == EP_LOOP else gcs.ep         # type: ignore[union-attr]
            lens = _PUSHBACK_LEN.unpack_from(xm, _PUSHBACK_LEN_AT)
            for i in range(pb_n):
                p = _PUSHBACK_AT + i * DGRAM
                pb.push_back(bytes(xm[p:p + lens[i]]))
        groups_at = at + _GROUPS_IN_OUT
        return Exchanged(
            phase, RxCommand(cmd_echo, (u0, u1, u2, u3), cmd_rx_ns) if got else None,
            sent_ns, deadline_ns / 1e9,
            {"tip_accel_le": w0, "tip_accel_te": w1, "fus_roll": w2, "fus_yaw": w3},
            [_STATUS.unpack_from(mem, groups_at + i * _STATUS.size) for i in range(n_groups)],
            gcs_statuses, gcs_heartbeats,
            _GCS_STATUS.unpack_from(mem, at + _GCS_IN_OUT) if gcs_statuses else None,
            bool(missed))

    def block(self, kernel: Any, k0: int, n: int, perm: list[int], n_fus: int, draws: int,
              noise_addr: int, gust_held: float, last_mode: int, valid: int, timeout_s: float,
              status_wait_s: float, n_sub: int, deg: float, plus_zero: bool
              ) -> tuple[list[tuple[Exchanged, tuple[float, ...]]], Exchanged | None, int]:
        """Fly samples k0 .. k0 + n - 1 (at most BLOCK_MAX) as a block (plant_exchange.c):
        ([(exchange, the surfaces' positions and rates before the step)] of the samples
        done, the stopping sample's exchange or None, the noise draws used). The kernel's
        state buffer is flown: the caller puts the state in before and takes it after."""
        lib = _load()
        b = self._block
        if b is None:
            b = self._block = _Block()
            b.sense = kernel.sense_address
            b.sample = kernel.sample_address
            self._bmem = memoryview((ctypes.c_char * ctypes.sizeof(b)).from_address(
                ctypes.addressof(b))).cast("B")
            self._bp = ctypes.addressof(b)
        b.kernel = kernel.address
        b.z = kernel.z_address
        b.n_sub, b.n_fus, b.draws, b.m = n_sub, n_fus, draws, 4
        b.n_state = kernel.n_state
        b.perm[:] = perm
        b.deg = deg
        b.k0, b.n, b.noise, b.gust_held, b.last_mode, b.valid = \
            k0, n, noise_addr, gust_held, last_mode, valid
        gcs = self.gcs
        b.waits_missed = gcs.status_waits_missed                # type: ignore[union-attr]
        b.plus_zero = 1 if plus_zero else 0
        b.timeout_s, b.status_wait_s = timeout_s, status_wait_s
        x = self._x
        x.seq = self.link.ep.mav.seq
        x.gcs_last_sample = -1 if gcs.last_sample is None else gcs.last_sample  # type: ignore
        lib.plant_exchange_block(self._xp, self._bp)
        t = self.time_ns
        t["block_sense"] += b.sense_ns
        t["block_step"] += b.step_ns
        t["block_samples"] += b.n_done
        mem = self._bmem
        done = []
        for j in range(b.n_done):
            at = _REC_AT + j * _REC_SIZE
            done.append((self._decoded(mem, at), _SURF.unpack_from(mem, at + _SURF_IN_REC)))
        stop = self._decoded(mem, _REC_AT + b.n_done * _REC_SIZE) if b.stopped else None
        return done, stop, b.draws_used

"""A sample's MAVLink exchange in C (plant_server/kernel/plant_exchange.c), the Python path's
semantics message by message.

In a lockstep run the plant sends sample k, waits for the command echoing it (reading the
status sent with it) and then for the status of k at the ground station. In Python that was
about 140 us of a 240 us sample (issue 20); the C call does the sending, waiting, reading,
framing and CRC checking, and hands every message it took back in arrival order, as msgid
and payload: the Python side decodes them with the dialect's own structs
(`mavlink_codec.payload_values`), so the values are the ones `poll_values` gives, and feeds
them to the same code that absorbs them today (MavPlantLink's commands and statuses, the
ground station's `take`). It is an accelerator, never a second protocol:

* used only where its library was built (`make build`: build/plant_kernel/
  libase_plant_exchange.so), for the MAVLink link only, and for a sample only when neither
  endpoint's pymavlink parser holds a partial message and nobody has a message callback;
* it takes only what the Python fast path takes (one unsigned MAVLink 2 message of a
  datagram, with a good CRC, of the few ids a sample brings, from the peer's address and
  port); anything else from the peer stops the call and is handed back whole
  (MavEndpoint.push_back), and the Python path goes on from there: pymavlink parses and
  counts it as before;
* ASE_HIL_PLANT_EXCHANGE=off forces the Python path (tests/test_plant_exchange.py flies
  both and compares what they record).
"""

from __future__ import annotations

import ctypes
import logging
import os
import struct
from pathlib import Path
from typing import Any, NamedTuple

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.ground_station import GroundStation
from ase_wire.names import DT, SENSORS
from ase_wire.plant_link import MavPlantLink, RxCommand, RxStatus

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = ROOT / "build" / "plant_kernel" / "libase_plant_exchange.so"
ENV = "ASE_HIL_PLANT_EXCHANGE"
ABI = 1

MAX_ITEMS = 32
PAYLOAD = 64
DGRAM = 2048

# where a call stopped (plant_exchange.c)
SENT, COMMAND, DRAINED, DONE = 1, 2, 3, 4
GCS_NONE, GCS_DRAIN, GCS_WAIT = 0, 1, 2
EP_LOOP, EP_GCS = 0, 1
IN_WAIT, IN_DRAIN, IN_GCS = 0, 1, 2
_COMMAND_ID = mav.MAVLINK_MSG_ID_ASE_HIL_COMMAND

_I64 = ctypes.c_int64


class _Item(ctypes.Structure):
    _fields_ = [("ep", ctypes.c_int32), ("in_", ctypes.c_int32), ("msgid", ctypes.c_uint32),
                ("len", ctypes.c_int32), ("group", ctypes.c_int32), ("pad_", ctypes.c_int32),
                ("rx_ns", _I64), ("payload", ctypes.c_char * PAYLOAD)]


class _Endpoint(ctypes.Structure):
    _fields_ = [("fd", _I64), ("peer_addr", ctypes.c_uint32), ("peer_port", ctypes.c_uint32)]


_IN_FIELDS = ("k", "seq", "valid", "gcs_mode", "gcs_last_sample")
_IN_DOUBLES = ("y0", "y1", "y2", "y3", "timeout_s", "deadline_s", "status_wait_s")
_OUT_FIELDS = ("phase", "got", "seq_out", "sent_ns", "sent_bytes", "send_errno",
               "status_missed", "deadline_ns", "pushback_ep", "pushback_len", "n_items",
               "done_ns", "loop_foreign", "loop_packets", "loop_bytes",
               "gcs_foreign", "gcs_packets", "gcs_bytes")


class _Exchange(ctypes.Structure):
    """struct plant_exchange: set once, then the in and out blocks (read and written each
    with one struct call: ctypes' per-field access cost more than the C exchange)."""
    _fields_ = [("loop", _Endpoint), ("gcs", _Endpoint), ("dt", ctypes.c_double),
                ("sysid", _I64), ("compid", _I64), ("echo_modulus_m1", _I64),
                *[(n, _I64) for n in _IN_FIELDS],
                *[(n, ctypes.c_double) for n in _IN_DOUBLES],
                *[(n, _I64) for n in _OUT_FIELDS], ("y_wire", ctypes.c_double * 4),
                ("items", _Item * MAX_ITEMS), ("pushback", ctypes.c_char * DGRAM)]


_IN = struct.Struct(f"<{len(_IN_FIELDS)}q{len(_IN_DOUBLES)}d")
_IN_AT = getattr(_Exchange, _IN_FIELDS[0]).offset
_OUT = struct.Struct(f"<{len(_OUT_FIELDS)}q4d")
_OUT_AT = getattr(_Exchange, _OUT_FIELDS[0]).offset


_loaded: Any | None = None
_refused: str | None = None


def _load() -> Any | None:
    """The library once per process, or None (and why, logged)."""
    global _loaded, _refused
    if _loaded is not None or _refused is not None:
        return _loaded
    if os.environ.get(ENV, "").lower() in ("off", "0", "no", "python"):
        _refused = f"{ENV}={os.environ[ENV]}"
    elif not LIBRARY.exists():
        _refused = f"{LIBRARY} not built (make build)"
    else:
        lib = ctypes.CDLL(str(LIBRARY))
        if lib.plant_exchange_abi() != ABI:
            _refused = f"{LIBRARY}: ABI {lib.plant_exchange_abi()}, expected {ABI} (rebuild)"
        else:
            lib.plant_exchange_size.restype = ctypes.c_size_t
            if lib.plant_exchange_size() != ctypes.sizeof(_Exchange):
                _refused = (f"{LIBRARY}: struct of {lib.plant_exchange_size()} bytes, "
                            f"this binding's is {ctypes.sizeof(_Exchange)} (rebuild)")
            else:
                lib.plant_exchange_sample.restype = None
                lib.plant_exchange_sample.argtypes = [ctypes.c_void_p]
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
    import socket

    host, port = ep.peer
    addr = int.from_bytes(socket.inet_aton(host), "little")
    return ep.sock.fileno(), addr, socket.htons(port)


class Exchanged(NamedTuple):
    """What one call did, decoded: the Python path goes on from `phase`."""
    phase: int
    got: RxCommand | None
    sent_ns: int
    deadline_s: float          # the deadline of the part where the call stopped
    y_wire: dict[str, float]   # the values as sent (MavPlantLink.wire_values)
    status_groups: list[list[RxStatus]]   # the loop's statuses, as its polls grouped them
    gcs_msgs: list[tuple[int, list[Any]]]  # the ground station's (msgid, values)
    status_missed: bool


# an item's header (struct xchg_item): ep, in, msgid, len, group, pad, rx_ns
_ITEM_HEAD = struct.Struct("<iiIiiiq")
_ITEMS_AT = _Exchange.items.offset
_ITEM_SIZE = ctypes.sizeof(_Item)
_PAYLOAD_AT = _Item.payload.offset
_PUSHBACK_AT = _Exchange.pushback.offset
# the messages the C call takes: their payload's struct (zero-extended by C to PAYLOAD bytes,
# at least every message's size) and the permutation to the dialect's field order
_DECODE = {msgid: (mav.mavlink_map[msgid].unpacker.unpack_from, mav.mavlink_map[msgid].orders)
           for msgid in (mav.MAVLINK_MSG_ID_ASE_HIL_COMMAND, mav.MAVLINK_MSG_ID_ASE_CTRL_STATUS,
                         mav.MAVLINK_MSG_ID_HEARTBEAT)}
assert all(mav.mavlink_map[i].unpacker.size <= PAYLOAD for i in _DECODE)
assert SENSORS == ("tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw")   # y, y_wire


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
        self.done_ns = 0
        """When the last call's C part returned (CLOCK_MONOTONIC ns)."""
        # the struct's bytes, read without ctypes' per-field cost (and c_char's NUL cut)
        self._mem = memoryview((ctypes.c_char * ctypes.sizeof(x)).from_address(self._xp)).cast("B")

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
        C file for the parts."""
        lep = self.link.ep
        link = lep.mav
        gcs = self.gcs
        mem = self._mem
        _IN.pack_into(mem, _IN_AT, k, link.seq, valid, gcs_mode,
                      -1 if gcs is None or gcs.last_sample is None else gcs.last_sample,
                      y["tip_accel_le"], y["tip_accel_te"], y["fus_roll"], y["fus_yaw"],
                      0.0 if timeout_s is None else timeout_s, deadline_s, status_wait_s)
        self._call(self._xp)
        (phase, got_index, seq, sent_ns, sent_bytes, err, missed, deadline_ns, pb_ep, pb_len,
         n, self.done_ns, l_foreign, l_packets, l_bytes, g_foreign, g_packets, g_bytes,
         w0, w1, w2, w3) = _OUT.unpack_from(mem, _OUT_AT)
        if err:
            raise OSError(err, os.strerror(err))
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
        got = None
        groups: list[list[RxStatus]] = []
        gcs_msgs: list[tuple[int, list[Any]]] = []
        last_group = None
        for i in range(n):
            at = _ITEMS_AT + i * _ITEM_SIZE
            ep, part, msgid, _len, group, _pad, rx_ns = _ITEM_HEAD.unpack_from(mem, at)
            unpack, orders = _DECODE[msgid]
            t = unpack(mem, at + _PAYLOAD_AT)
            values = [t[o] for o in orders]
            if ep == EP_GCS:
                gcs_msgs.append((msgid, values))
            elif msgid == _COMMAND_ID:
                if i == got_index:
                    got = self.link.command_from_values(values, rx_ns)
            else:
                g_id = group if part == IN_WAIT else -1
                if g_id != last_group:
                    groups.append([])
                    last_group = g_id
                groups[-1].append(self.link.status_from_values(values))
        if pb_len:
            pb = lep if pb_ep == EP_LOOP else gcs.ep   # type: ignore[union-attr]
            pb.push_back(bytes(mem[_PUSHBACK_AT:_PUSHBACK_AT + pb_len]))
        return Exchanged(phase, got, sent_ns, deadline_ns / 1e9,
                         {"tip_accel_le": w0, "tip_accel_te": w1, "fus_roll": w2,
                          "fus_yaw": w3},
                         groups, gcs_msgs, bool(missed))

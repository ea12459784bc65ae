"""MAVLink 2 over UDP on loopback, with the codec mavgen generated from contracts/ase_hil.xml.

One UDP socket per endpoint; `MavEndpoint.poll` parses every datagram and returns decoded
messages. Bad bytes are counted by the generated parser (CRC, unknown IDs), never raised.

The loop's hot path (issue 20) goes around pymavlink's byte-at-a-time parser and packer where
it can, with the generated classes' own metadata (crc_extra, struct, field order), so the
dialect XML stays the one source: `decode_datagram` takes a datagram that is exactly one
unsigned MAVLink 2 message of a known id with a good CRC and no array or string field, and
gives the same message object the parser would (6 us against 15 a message here); anything
else (signed, several messages, bad bytes, a parser holding a partial message) goes through
pymavlink, which counts it as before. `pack_unsigned` packs what `msg.pack` would, byte for
byte, when nothing is signed. The plant's loop goes one step further and makes no message
objects at all: `unpack_datagram` and `pack_values` (under `decode_datagram` and
`pack_unsigned`) work on a message's field values in the dialect's order, and the endpoint's
`poll_values` and `send_values` use them (3 messages received and 1 sent a sample; measured
on the lockstep loop with the plant's other changes of 2026-12-21: 28 to 41x real time,
median of 5 interleaved runs each). tests/test_mavlink_fastpath.py holds all of them to
pymavlink's.
With a signing key (`key`), everything the endpoint sends is signed (MAVLink 2 signing,
ase_wire/signing.py); what it receives is taken signed or not (the controller does not sign
what it sends: docs/security.md).
"""

from __future__ import annotations

import select
import socket
import struct
from collections.abc import Sequence
from typing import Any

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.signing import KEY_LEN, sign_timestamp_now

SYSID_CONTROLLER = 1
SYSID_PLANT = 2
SYSID_GCS = 255
COMPID_GCS = 190
COMPID_PLANT = 200


_MAP = mav.mavlink_map
_CRC_EXTRA = {msgid: bytes((cls.crc_extra,)) for msgid, cls in _MAP.items()}
# the classes decode_datagram builds itself: no arrays (every field one value), no strings
_PLAIN = frozenset(msgid for msgid, cls in _MAP.items()
                   if all(n == 1 for n in cls.lengths)
                   and not any(t.startswith("char") for t in cls.fieldtypes))
_V2_HEADER = struct.Struct("<BBBBBBBHB")
_V2_OVERHEAD = 12   # 10 header bytes, 2 CRC bytes; unsigned
DATAGRAM_MAX = 4096
"""The most of a datagram an endpoint reads (a longer one is cut there)."""


def field_index(cls: Any, *names: str) -> list[int]:
    """Where the named fields of message class `cls` are in its values (the dialect's order:
    unpack_datagram, MavEndpoint.poll_values)."""
    return [cls.fieldnames.index(n) for n in names]


def unpack_datagram(link: Any, data: bytes) -> tuple[int, list[Any]] | None:
    """(message id, field values in the dialect's order) of a datagram that is one unsigned
    MAVLink 2 message of a known, plain id (no array or string field) with a good CRC, with
    the receiving generated MAVLink object's (`link`) signing policy and counters kept as
    its parser keeps them; None for anything else, which the caller gives to the parser."""
    n = len(data)
    if n < _V2_OVERHEAD or data[0] != mav.PROTOCOL_MARKER_V2 or data[2] != 0 \
            or n != data[1] + _V2_OVERHEAD:
        return None
    msgid = data[7] | data[8] << 8 | data[9] << 16
    if msgid not in _PLAIN or link.callback is not None:     # the parser would call it
        return None
    if mav.x25crc(data[1:n - 2] + _CRC_EXTRA[msgid]).crc != (data[n - 2] | data[n - 1] << 8):
        return None                       # the parser names and counts the bad CRC
    signing = link.signing
    if signing.secret_key is not None:
        # what the parser does with an unsigned message when it holds a key
        if signing.allow_unsigned_callback is None \
                or not signing.allow_unsigned_callback(link, msgid):
            return None                   # refused: the parser counts the rejection
        signing.unsigned_count += 1
    if n - _V2_OVERHEAD > _MAP[msgid].unpacker.size:
        return None     # longer than this dialect's message (a newer one's extensions)
    values = payload_values(msgid, data[10:n - 2])
    link.total_bytes_received += n      # the parser's counters, as it keeps them
    link.total_packets_received += 1
    return msgid, values


def payload_values(msgid: int, payload: bytes) -> list[Any]:
    """The field values, in the dialect's order, of a plain message's payload as it came on
    the wire (MAVLink 2 drops trailing zeros: zero-extended here) or zero-extended already
    (at least the message's size: the rest is ignored)."""
    cls = _MAP[msgid]
    size = cls.unpacker.size
    if len(payload) < size:               # MAVLink 2 drops a payload's trailing zeros
        payload += bytes(size - len(payload))
    t = cls.unpacker.unpack_from(payload)
    return [t[o] for o in cls.orders]


def decode_datagram(link: Any, data: bytes) -> Any | None:
    """The message object the generated parser would make of the datagram (`unpack_datagram`
    takes it), or None."""
    got = unpack_datagram(link, data)
    if got is None:
        return None
    msgid, values = got
    n = len(data)
    m = _MAP[msgid](*values)
    m._signed = False
    m._msgbuf = buf = bytearray(data)
    m._payload = buf[6:n - 2]             # sic: the parser's slice, header bytes 6-9 and all
    m._crc = data[n - 2] | data[n - 1] << 8
    m._header = mav.MAVLink_header(msgid, 0, data[3], data[1], data[4], data[5], data[6])
    return m


# per plain message id: the permutation from the dialect's field order to the wire's
_WIRE_ORDER = {msgid: [cls.fieldnames.index(f) for f in cls.ordered_fieldnames]
               for msgid, cls in _MAP.items() if msgid in _PLAIN}


def pack_values(link: Any, msgid: int, values: Sequence[Any]) -> bytes:
    """The datagram `msg.pack(link)` makes of a plain message with these field values (the
    dialect's order), byte for byte, for an unsigning link (the caller checks); no message
    object is made."""
    cls = _MAP[msgid]
    payload = cls.unpacker.pack(*[values[i] for i in _WIRE_ORDER[msgid]])
    plen = len(payload)
    while plen > 1 and payload[plen - 1] == 0:    # MAVLink 2's trailing-zero truncation
        plen -= 1
    head = _V2_HEADER.pack(mav.PROTOCOL_MARKER_V2, plen, 0, 0, link.seq, link.srcSystem,
                           link.srcComponent, msgid & 0xFFFF, msgid >> 16)
    body = head + payload[:plen]
    crc = mav.x25crc(body[1:] + _CRC_EXTRA[msgid]).crc
    return body + bytes((crc & 0xFF, crc >> 8))


def pack_unsigned(link: Any, msg: Any) -> bytes:
    """msg.pack(link), byte for byte, for an unsigning link (the caller checks) and a plain
    message (no array or string field)."""
    # msg.get_msgId(), not msg.id: a field may be called id (AIRSPEED)
    return pack_values(link, msg.get_msgId(), [getattr(msg, f) for f in msg.fieldnames])


class _Sink:
    """The generated MAVLink object wants a file; we send datagrams ourselves."""

    def write(self, _data: bytes) -> None:  # pragma: no cover - never used
        pass


class MavEndpoint:
    def __init__(self, bind: tuple[str, int], peer: tuple[str, int] | None,
                 sysid: int, compid: int, key: bytes | None = None, link_id: int = 0,
                 only_peer: bool = False) -> None:
        if not bind[0].startswith("127."):
            raise ValueError(f"MAVLink endpoint {bind} is not on loopback")
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(bind)
        self.sock.setblocking(False)
        self.peer = peer
        self.mav = mav.MAVLink(_Sink(), srcSystem=sysid, srcComponent=compid)
        self.mav.robust_parsing = True
        self.bad_messages = 0
        self.only_peer = only_peer
        """Take datagrams from `peer`'s address and port only (the others are counted in
        `foreign` and dropped): on loopback nobody else can send from that port."""
        self.foreign = 0
        self.pending: list[bytes] = []
        """Datagrams from the peer handed back unread (push_back): read before the socket."""
        if key is not None:
            sign_outgoing(self.mav, key, link_id)

    @property
    def port(self) -> int:
        return int(self.sock.getsockname()[1])

    def send(self, msg: Any, peer: tuple[str, int] | None = None) -> None:
        link = self.mav
        if link.signing.sign_outgoing:
            # never behind the wall clock: a controller started (or restarted) since takes a
            # new stream only within a minute of its clock
            link.signing.timestamp = max(link.signing.timestamp, sign_timestamp_now())
            buf = msg.pack(link)
        elif msg.get_msgId() in _PLAIN:
            buf = pack_unsigned(link, msg)
        else:
            buf = msg.pack(link)
        self._sendto(buf, peer)

    def send_values(self, msgid: int, values: Sequence[Any],
                    peer: tuple[str, int] | None = None) -> None:
        """send() of the message `msgid` with these field values (the dialect's order),
        without making a message object where nothing is signed."""
        if self.mav.signing.sign_outgoing or msgid not in _PLAIN:
            self.send(_MAP[msgid](*values), peer)
        else:
            self._sendto(pack_values(self.mav, msgid, values), peer)

    def _sendto(self, buf: bytes, peer: tuple[str, int] | None) -> None:
        dest = peer or self.peer
        if dest is None:
            raise ValueError("no MAVLink peer to send to")
        link = self.mav
        self.sock.sendto(buf, dest)
        # what the generated MAVLink.send does after a send: the sequence number counts on
        link.seq = (link.seq + 1) % 256
        link.total_packets_sent += 1
        link.total_bytes_sent += len(buf)

    def poll(self, timeout_s: float) -> list[Any]:
        """The messages that came within timeout_s (as soon as one did), as the generated
        classes' objects."""
        return self._poll(timeout_s, decode_datagram, lambda m: m)

    def poll_values(self, timeout_s: float) -> list[tuple[int, list[Any]]]:
        """poll() as (message id, field values in the dialect's order): no message objects
        on the fast path (the plant's loop)."""
        return self._poll(timeout_s, unpack_datagram,
                          lambda m: (m.get_msgId(), [getattr(m, f) for f in m.fieldnames]))

    def push_back(self, data: bytes) -> None:
        """A datagram from the peer that someone else read (plant_server/plant_exchange.py's
        C exchange, which takes only its fast path's messages): the next poll takes it
        first, as if it were still in the socket."""
        self.pending.append(bytes(data))

    def takes_unsigned_plain(self) -> bool:
        """Whether this endpoint takes every unsigned message as unpack_datagram does
        without asking anyone: no key, or sign_outgoing's accept-all policy."""
        signing = self.mav.signing
        return signing.secret_key is None or signing.allow_unsigned_callback is _accept_unsigned

    def _poll(self, timeout_s: float, fast: Any, from_parser: Any) -> list[Any]:
        out: list[Any] = []
        if timeout_s > 0.0 and not self.pending:
            ready, _, _ = select.select([self.sock], [], [], timeout_s)
            if not ready:
                return out
        while True:     # the socket is non-blocking: read until it is empty
            if self.pending:
                data = self.pending.pop(0)
            else:
                try:
                    data, addr = self.sock.recvfrom(DATAGRAM_MAX)
                except BlockingIOError:
                    return out
                if self.only_peer and (addr[0], addr[1]) != self.peer:
                    self.foreign += 1
                    continue
            if self.mav.buf_len() == 0:         # no partial message held by the parser
                m = fast(self.mav, data)
                if m is not None:
                    out.append(m)
                    continue
            try:
                msgs = self.mav.parse_buffer(data) or []
            except mav.MAVError:
                self.bad_messages += 1
                continue
            for m in msgs:
                if m.get_type() == "BAD_DATA":
                    self.bad_messages += 1
                else:
                    out.append(from_parser(m))

    def close(self) -> None:
        self.sock.close()


def sign_outgoing(link: Any, key: bytes, link_id: int) -> None:
    """Sign what `link` (a generated MAVLink object) sends from now on with `key`, timestamps
    from the wall clock; it still takes what it receives unsigned."""
    if len(key) != KEY_LEN:
        raise ValueError(f"a MAVLink signing key is {KEY_LEN} bytes, not {len(key)}")
    link.signing.secret_key = key
    link.signing.link_id = link_id
    link.signing.sign_outgoing = True
    link.signing.timestamp = sign_timestamp_now()
    link.signing.allow_unsigned_callback = _accept_unsigned


def _accept_unsigned(_link: Any, _msgid: int) -> bool:
    """sign_outgoing's policy for what arrives: unsigned is taken (docs/security.md)."""
    return True


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])

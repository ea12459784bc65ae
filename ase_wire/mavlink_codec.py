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
byte, when nothing is signed. tests/test_mavlink_fastpath.py holds both to pymavlink's.
With a signing key (`key`), everything the endpoint sends is signed (MAVLink 2 signing,
ase_wire/signing.py); what it receives is taken signed or not (the controller does not sign
what it sends: docs/security.md).
"""

from __future__ import annotations

import select
import socket
import struct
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


def decode_datagram(link: Any, data: bytes) -> Any | None:
    """The message of a datagram that is one unsigned MAVLink 2 message of a known, plain id
    (no array or string field) with a good CRC, decoded as the generated parser would
    (`link`: the receiving generated MAVLink object, for its signing policy and counters);
    None for anything else, which the caller gives to the parser."""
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
    cls = _MAP[msgid]
    payload = data[10:n - 2]
    size = cls.unpacker.size
    if len(payload) < size:               # MAVLink 2 drops a payload's trailing zeros
        payload += bytes(size - len(payload))
    t = cls.unpacker.unpack(payload)
    m = cls(*[t[o] for o in cls.orders])
    m._signed = False
    m._msgbuf = buf = bytearray(data)
    m._payload = buf[6:n - 2]             # sic: the parser's slice, header bytes 6-9 and all
    m._crc = data[n - 2] | data[n - 1] << 8
    m._header = mav.MAVLink_header(msgid, 0, data[3], data[1], data[4], data[5], data[6])
    link.total_bytes_received += n      # the parser's counters, as it keeps them
    link.total_packets_received += 1
    return m


def pack_unsigned(link: Any, msg: Any) -> bytes:
    """msg.pack(link), byte for byte, for an unsigning link (the caller checks) and a plain
    message (no array or string field)."""
    payload = msg.unpacker.pack(*[getattr(msg, f) for f in msg.ordered_fieldnames])
    plen = len(payload)
    while plen > 1 and payload[plen - 1] == 0:    # MAVLink 2's trailing-zero truncation
        plen -= 1
    msgid = msg.get_msgId()      # not msg.id: a field may be called id (AIRSPEED)
    head = _V2_HEADER.pack(mav.PROTOCOL_MARKER_V2, plen, 0, 0, link.seq, link.srcSystem,
                           link.srcComponent, msgid & 0xFFFF, msgid >> 16)
    body = head + payload[:plen]
    crc = mav.x25crc(body[1:] + _CRC_EXTRA[msgid]).crc
    return body + bytes((crc & 0xFF, crc >> 8))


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
        if key is not None:
            sign_outgoing(self.mav, key, link_id)

    @property
    def port(self) -> int:
        return int(self.sock.getsockname()[1])

    def send(self, msg: Any, peer: tuple[str, int] | None = None) -> None:
        dest = peer or self.peer
        if dest is None:
            raise ValueError("no MAVLink peer to send to")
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
        self.sock.sendto(buf, dest)
        # what the generated MAVLink.send does after a send: the sequence number counts on
        link.seq = (link.seq + 1) % 256
        link.total_packets_sent += 1
        link.total_bytes_sent += len(buf)

    def poll(self, timeout_s: float) -> list[Any]:
        out: list[Any] = []
        if timeout_s > 0.0:
            ready, _, _ = select.select([self.sock], [], [], timeout_s)
            if not ready:
                return out
        while True:     # the socket is non-blocking: read until it is empty
            try:
                data, addr = self.sock.recvfrom(4096)
            except BlockingIOError:
                return out
            if self.only_peer and (addr[0], addr[1]) != self.peer:
                self.foreign += 1
                continue
            if self.mav.buf_len() == 0:         # no partial message held by the parser
                m = decode_datagram(self.mav, data)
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
                    out.append(m)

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
    link.signing.allow_unsigned_callback = lambda _mav, _msgid: True


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])

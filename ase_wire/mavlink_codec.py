"""MAVLink 2 over UDP on loopback, with the codec mavgen generated from contracts/ase_hil.xml.

One UDP socket per endpoint; `MavEndpoint.poll` parses every datagram and returns decoded
messages. Bad bytes are counted by the generated parser (CRC, unknown IDs), never raised.
With a signing key (`key`), everything the endpoint sends is signed (MAVLink 2 signing,
ase_wire/signing.py); what it receives is taken signed or not (the controller does not sign
what it sends: docs/security.md).
"""

from __future__ import annotations

import select
import socket
from typing import Any

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.signing import KEY_LEN, sign_timestamp_now

SYSID_CONTROLLER = 1
SYSID_PLANT = 2
SYSID_GCS = 255
COMPID_GCS = 190
COMPID_PLANT = 200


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
        if self.mav.signing.sign_outgoing:
            # never behind the wall clock: a controller started (or restarted) since takes a
            # new stream only within a minute of its clock
            self.mav.signing.timestamp = max(self.mav.signing.timestamp, sign_timestamp_now())
        self.sock.sendto(msg.pack(self.mav), dest)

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

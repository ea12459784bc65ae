"""The MAVLink hot path (ase_wire/mavlink_codec.py: decode_datagram, pack_unsigned) against
pymavlink's own parser and packer, which it goes around for speed (issue 20): on every plain
message of the dialect, with random field values, it packs the same bytes and decodes the same
message; on anything it does not take (signed, several messages in a datagram, bad CRC, any
byte changed or cut) it says None, and the endpoint's parser counts it as before."""

from __future__ import annotations

import struct
import time
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ase_wire import mavlink_codec as mc
from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import MavEndpoint, decode_datagram, pack_unsigned, sign_outgoing

PLAIN = sorted(mc._PLAIN)
DIALECT_IDS = [mav.MAVLINK_MSG_ID_ASE_HIL_SENSOR, mav.MAVLINK_MSG_ID_ASE_HIL_COMMAND,
               mav.MAVLINK_MSG_ID_ASE_CTRL_STATUS, mav.MAVLINK_MSG_ID_HEARTBEAT]


class _Sink:
    def write(self, _data: bytes) -> None:
        pass


def _link(sysid: int = 1, compid: int = 1) -> Any:
    link = mav.MAVLink(_Sink(), srcSystem=sysid, srcComponent=compid)
    link.robust_parsing = True
    return link


_INT = {"uint8_t": (0, 255), "int8_t": (-128, 127), "uint16_t": (0, 65535),
        "int16_t": (-32768, 32767), "uint32_t": (0, 2**32 - 1), "int32_t": (-2**31, 2**31 - 1),
        "uint64_t": (0, 2**64 - 1), "int64_t": (-2**63, 2**63 - 1)}


def _value(ftype: str) -> st.SearchStrategy[Any]:
    base = ftype.split("_mavlink_version")[0]
    if base in _INT:
        lo, hi = _INT[base]
        # zeros often: they exercise MAVLink 2's trailing-zero truncation
        return st.one_of(st.just(0), st.integers(lo, hi))
    if base == "float":
        return st.one_of(st.just(0.0), st.floats(width=32, allow_nan=False))
    if base == "double":
        return st.one_of(st.just(0.0), st.floats(allow_nan=False))
    raise AssertionError(f"a plain message has a field of type {ftype}")


@st.composite
def plain_messages(draw: Any, ids: list[int] | None = None) -> Any:
    cls = mav.mavlink_map[draw(st.sampled_from(ids or PLAIN))]
    args = [draw(_value(t)) for t in cls.fieldtypes]
    return cls(*args)


def _fields(m: Any) -> dict[str, Any]:
    return {f: getattr(m, f) for f in m.fieldnames}


def test_the_dialect_messages_of_the_loop_are_on_the_fast_path() -> None:
    assert set(DIALECT_IDS) <= mc._PLAIN
    # an array or string message is not: the parser keeps it (PARAM_VALUE's param_id)
    assert mav.MAVLINK_MSG_ID_PARAM_VALUE not in mc._PLAIN


@settings(max_examples=300, deadline=None)
@given(plain_messages(), st.integers(0, 255), st.integers(1, 255), st.integers(0, 255))
def test_pack_unsigned_is_pymavlinks_pack(msg: Any, seq: int, sysid: int, compid: int) -> None:
    link = _link(sysid, compid)
    link.seq = seq
    assert pack_unsigned(link, msg) == msg.pack(link)


@settings(max_examples=300, deadline=None)
@given(plain_messages(), st.integers(0, 255))
def test_decode_datagram_is_the_parsers_message(msg: Any, seq: int) -> None:
    tx = _link(2, 200)
    tx.seq = seq
    data = msg.pack(tx)
    fast, slow = _link(), _link()
    got = decode_datagram(fast, data)
    (want,) = slow.parse_buffer(data)
    assert got is not None and type(got) is type(want)
    assert _fields(got) == _fields(want)
    for a in ("_signed", "_crc", "_payload", "_msgbuf"):
        assert getattr(got, a) == getattr(want, a), a
    h, w = got.get_header(), want.get_header()
    assert (h.msgId, h.incompat_flags, h.compat_flags, h.mlen, h.seq, h.srcSystem,
            h.srcComponent) == (w.msgId, w.incompat_flags, w.compat_flags, w.mlen, w.seq,
                                w.srcSystem, w.srcComponent)
    assert (fast.total_packets_received, fast.total_bytes_received) == \
        (slow.total_packets_received, slow.total_bytes_received)


@settings(max_examples=300, deadline=None)
@given(plain_messages(), st.integers(0, 255), st.integers(1, 255), st.integers(0, 255))
def test_pack_values_and_unpack_datagram_are_pymavlinks(msg: Any, seq: int, sysid: int,
                                                         compid: int) -> None:
    """The object-free pair the plant's loop uses (MavEndpoint.send_values, poll_values):
    pack_values of a message's values in the dialect's order is msg.pack, and
    unpack_datagram gives back the parser's message id and values (and counts as it does)."""
    link = _link(sysid, compid)
    link.seq = seq
    values = [getattr(msg, f) for f in msg.fieldnames]
    data = mc.pack_values(link, msg.get_msgId(), values)
    assert data == msg.pack(link)
    fast, slow = _link(), _link()
    got = mc.unpack_datagram(fast, data)
    (want,) = slow.parse_buffer(data)
    assert got == (want.get_msgId(), [getattr(want, f) for f in want.fieldnames])
    assert (fast.total_packets_received, fast.total_bytes_received) == \
        (slow.total_packets_received, slow.total_bytes_received)


def test_poll_values_is_poll_on_the_fast_path_and_off_it() -> None:
    """poll_values gives what poll gives, as (id, values): plain messages decoded here,
    a PARAM_VALUE (a string field) and a signed message through the parser, junk counted."""
    rx = {"objects": MavEndpoint(("127.0.0.1", 0), None, 2, 200),
          "values": MavEndpoint(("127.0.0.1", 0), None, 2, 200)}
    tx = MavEndpoint(("127.0.0.1", 0), None, 1, 1)
    signer = _link(1, 1)
    sign_outgoing(signer, bytes(range(32)), 0)
    try:
        datagrams = [mav.MAVLink_ase_hil_command_message(9, 1.5, -2.0, 0.25, 0.0).pack(tx.mav),
                     mav.MAVLink_param_value_message(b"MPE_LAMBDA", 1000.0, 9, 40, 3).pack(
                         tx.mav),
                     b"\x00\x01junk",
                     mav.MAVLink_heartbeat_message(1, 2, 3, 4, 5, 3).pack(signer)]
        for ep in rx.values():
            for d in datagrams:
                tx.sock.sendto(d, ("127.0.0.1", ep.port))
        got = {}
        for name, ep in rx.items():
            poll = ep.poll if name == "objects" else ep.poll_values
            out: list[Any] = []
            deadline = time.monotonic() + 5.0
            while len(out) < 3 and time.monotonic() < deadline:
                out += poll(0.5)
            got[name] = out
        assert [(m.get_msgId(), [getattr(m, f) for f in m.fieldnames])
                for m in got["objects"]] == got["values"]
        assert [i for i, _ in got["values"]] == [mav.MAVLINK_MSG_ID_ASE_HIL_COMMAND,
                                                 mav.MAVLINK_MSG_ID_PARAM_VALUE,
                                                 mav.MAVLINK_MSG_ID_HEARTBEAT]
        assert rx["objects"].bad_messages == rx["values"].bad_messages == 1
    finally:
        for ep in (*rx.values(), tx):
            ep.close()


@settings(max_examples=500, deadline=None)
@given(plain_messages(DIALECT_IDS), st.data())
def test_a_changed_or_cut_datagram_is_never_taken_unless_the_parser_takes_it(
        msg: Any, data: Any) -> None:
    good = bytearray(msg.pack(_link(2, 200)))
    kind = data.draw(st.sampled_from(["flip", "cut", "extend"]))
    if kind == "flip":
        i = data.draw(st.integers(0, len(good) - 1))
        good[i] ^= data.draw(st.integers(1, 255))
    elif kind == "cut":
        good = good[:data.draw(st.integers(0, len(good) - 1))]
    else:
        good += bytes(data.draw(st.lists(st.integers(0, 255), min_size=1, max_size=20)))
    bad = bytes(good)
    got = decode_datagram(_link(), bad)
    if got is None:
        return
    # taken: then the parser decodes the same message from the same bytes (a flip in a
    # field's byte that the CRC catches never gets here; a CRC collision would, for both)
    msgs = [m for m in (_link().parse_buffer(bad) or []) if m.get_type() != "BAD_DATA"]
    assert len(msgs) == 1 and type(msgs[0]) is type(got) and _fields(msgs[0]) == _fields(got)


def test_what_the_fast_path_does_not_take() -> None:
    tx = _link(2, 200)
    msg = mav.MAVLink_ase_hil_command_message(7, 1.0, 2.0, 3.0, 4.0)
    one = msg.pack(tx)
    assert decode_datagram(_link(), one) is not None
    assert decode_datagram(_link(), one + one) is None          # two messages: the parser's
    assert decode_datagram(_link(), b"\xfe" + one[1:]) is None   # MAVLink 1 marker
    crc_off = bytearray(one)
    crc_off[-1] ^= 1
    assert decode_datagram(_link(), bytes(crc_off)) is None
    signer = _link(2, 200)
    sign_outgoing(signer, bytes(range(32)), 0)
    assert decode_datagram(_link(), msg.pack(signer)) is None    # signed: the parser checks it
    # a receiver with a key that refuses unsigned messages: refused here, the parser counts it
    strict = _link()
    strict.signing.secret_key = bytes(32)
    strict.signing.allow_unsigned_callback = lambda _l, _id: False
    assert decode_datagram(strict, one) is None
    lenient = _link()
    sign_outgoing(lenient, bytes(32), 0)         # takes unsigned (our endpoints' policy)
    assert decode_datagram(lenient, one) is not None and lenient.signing.unsigned_count == 1
    cb = _link()
    cb.set_callback(lambda _m: None)
    assert decode_datagram(cb, one) is None                      # the parser calls callbacks
    # a payload longer than this dialect's message (a newer dialect's extension fields) with
    # a good CRC: the parser's, which takes the fields it knows (this raised struct.error
    # out of the endpoint's poll before 2026-12-21: a crash of the plant's loop)
    payload = one[10:-2].ljust(20, b"\0") + b"\x01\x02"
    body = bytes((one[0], len(payload))) + one[2:10] + payload
    crc = mav.x25crc(body[1:] + bytes((mav.MAVLink_ase_hil_command_message.crc_extra,))).crc
    longer = body + bytes((crc & 0xFF, crc >> 8))
    assert decode_datagram(_link(), longer) is None
    [parsed] = _link().parse_buffer(longer)
    assert parsed.sample_echo == 7 and parsed.olef == 4.0


def test_the_endpoint_counts_bad_datagrams_and_keeps_a_partial_message_to_the_parser() -> None:
    a = MavEndpoint(("127.0.0.1", 0), None, 2, 200)
    b = MavEndpoint(("127.0.0.1", 0), ("127.0.0.1", a.port), 1, 1)
    a.peer = ("127.0.0.1", b.port)
    try:
        cmd = mav.MAVLink_ase_hil_command_message(42, 1.5, -2.0, 0.25, 0.0)
        good = cmd.pack(b.mav)
        for data in (good, b"\x00\x01junk", good[:-1] + bytes([good[-1] ^ 0xFF]), good):
            b.sock.sendto(data, ("127.0.0.1", a.port))
        got = a.poll(1.0)
        while len(got) < 2:
            more = a.poll(0.5)
            assert more, got
            got += more
        assert [m.sample_echo for m in got] == [42, 42]
        assert a.bad_messages == 2                                # the junk and the bad CRC
        # a datagram holding the first half of a message: the parser holds it, and the next
        # datagram goes to the parser too (it completes or resynchronises, as before)
        b.sock.sendto(good[:8], ("127.0.0.1", a.port))
        b.sock.sendto(good[8:], ("127.0.0.1", a.port))
        got = a.poll(1.0) + a.poll(0.2)
        assert [m.sample_echo for m in got] == [42]
    finally:
        a.close()
        b.close()


def test_the_endpoint_numbers_what_it_sends() -> None:
    """MavEndpoint.send counts the sequence on as pymavlink's MAVLink.send does (it packed
    and sent with seq 0 for ever before)."""
    a = MavEndpoint(("127.0.0.1", 0), None, 2, 200)
    b = MavEndpoint(("127.0.0.1", 0), ("127.0.0.1", a.port), 1, 1)
    try:
        got: list[Any] = []
        for k in range(300):
            b.send(b.mav.ase_hil_command_encode(k, 0.0, 0.0, 0.0, 0.0))
            while len(got) <= k:          # one at a time: no socket buffer to overflow
                more = a.poll(1.0)
                assert more
                got += more
        assert [m.get_seq() for m in got] == [k % 256 for k in range(300)]
        assert b.mav.total_packets_sent == 300
    finally:
        a.close()
        b.close()


@pytest.mark.parametrize("nan", [float("nan"), struct.unpack("<f", b"\x01\x00\xc0\x7f")[0]])
def test_nan_values_pack_and_decode_bit_for_bit(nan: float) -> None:
    link = _link()
    msg = mav.MAVLink_ase_hil_command_message(1, nan, 0.0, nan, 1.0)
    data = msg.pack(link)
    assert pack_unsigned(link, msg) == data
    got = decode_datagram(_link(), data)
    assert got is not None
    assert struct.pack("<f", got.ail) == struct.pack("<f", _link().parse_buffer(data)[0].ail)

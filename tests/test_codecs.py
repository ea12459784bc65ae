"""Wire codecs: CAN frames through the .dbc with CRC-8, MAVLink through the generated dialect."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from ase_wire import can_codec
from ase_wire.crc8 import crc8_j1850, frame_crc
from ase_wire.mavlink_codec import MavEndpoint, free_udp_port

finite = st.floats(min_value=-30.0, max_value=30.0, allow_nan=False)


def test_crc8_check_value() -> None:
    assert crc8_j1850(b"123456789") == 0x4B


@given(st.integers(0, 0xFFFF), finite, finite,
       st.floats(-160, 160, allow_nan=False), st.floats(-160, 160, allow_nan=False))
def test_sensor_frames_round_trip(k: int, le: float, te: float, roll: float, yaw: float) -> None:
    frames = dict(can_codec.encode_sensors(k, {"tip_accel_le": le, "tip_accel_te": te,
                                              "fus_roll": roll, "fus_yaw": yaw}))
    cnt = can_codec.RxCounters()
    for can_id, data in frames.items():
        assert len(data) == 8
        assert can_codec.check_frame(can_id, data, cnt)
    vals = can_codec.decode_sensor_values(frames)
    assert abs(vals["tip_accel_le"] - le) <= 0.0005 + 1e-9
    assert abs(vals["fus_roll"] - roll) <= 0.0025 + 1e-9
    sig = can_codec.database().decode_message(can_codec.ID_SENSOR_TIP, frames[0x101])
    assert sig["SampleCounter"] == k


@given(st.integers(0, 255), st.tuples(finite, finite, finite, finite))
def test_command_round_trip(echo: int, u: tuple[float, float, float, float]) -> None:
    cnt = can_codec.RxCounters()
    cmd = can_codec.decode_command(can_codec.encode_command(echo, u), cnt)
    assert cmd is not None and cmd.echo == echo
    for got, want in zip(cmd.u_deg, u, strict=True):
        want = min(max(want, -25.6), 25.5875)
        assert abs(got - want) <= 0.00625 + 1e-9


@given(st.integers(0, 63), st.integers(0, 7))
def test_any_single_bit_flip_is_a_crc_error(byte: int, bit: int) -> None:
    data = bytearray(can_codec.encode_command(3, (1.0, 2.0, 0.5, -0.5)))
    data[byte // 8] ^= 1 << bit
    cnt = can_codec.RxCounters()
    assert can_codec.decode_command(bytes(data), cnt) is None
    assert cnt.crc_errors == 1


@given(st.binary(max_size=16))
def test_garbage_is_counted_never_raised(data: bytes) -> None:
    cnt = can_codec.RxCounters()
    cmd = can_codec.decode_command(data, cnt)
    if cmd is None:
        assert cnt.crc_errors + cnt.wrong_length + cnt.decode_errors == 1


def test_crc_covers_the_identifier() -> None:
    payload = bytes(range(7))
    assert frame_crc(0x101, payload) != frame_crc(0x102, payload)


def test_mavlink_sensor_round_trip_over_udp() -> None:
    pa, pb = free_udp_port(), free_udp_port()
    a = MavEndpoint(("127.0.0.1", pa), ("127.0.0.1", pb), 2, 200)
    b = MavEndpoint(("127.0.0.1", pb), ("127.0.0.1", pa), 1, 1)
    try:
        a.send(a.mav.ase_hil_sensor_encode(12_500, 7, 1.25, -0.5, 0.0, 0.0, 0xF))
        a.sock.sendto(b"\xfd\x00garbage", ("127.0.0.1", pb))
        msgs = []
        for _ in range(20):
            msgs += b.poll(0.1)
            if msgs:
                break
        kinds = [m.get_type() for m in msgs]
        assert "ASE_HIL_SENSOR" in kinds
        m = next(m for m in msgs if m.get_type() == "ASE_HIL_SENSOR")
        assert m.sample == 7 and abs(m.tip_accel_le - 1.25) < 1e-6
    finally:
        a.close()
        b.close()

"""Zenoh telemetry and MCAP recording, over real loopback TCP sessions."""

from __future__ import annotations

import json
import os
import secrets
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import zenoh
from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader

from ase_wire.telemetry import (
    BATCH,
    BATCH_MAX,
    TelemetryError,
    TelemetryPublisher,
    decode_payload,
    encode_batch,
    encode_payload,
    free_tcp_port,
    key_expr,
    message_tag,
    run_selector,
    split_batch,
    tcp_endpoint,
    zenoh_config,
)
from hil.recorder import TelemetryRecorder, read_mcap

ROOT = Path(__file__).resolve().parents[1]


def make_sample(k: int) -> dict[str, Any]:
    t = k / 80.0
    return {
        "k": k,
        "t": t,
        "y": {"tip_accel_le": 0.5 * k, "tip_accel_te": -0.25 * k, "fus_roll": 0.1, "fus_yaw": 0.0},
        "u_cmd": {"ail": 1.0, "tef": 0.5, "ilef": 0.0, "olef": -0.5},
        "u_pos": {"ail": 0.9, "tef": 0.4, "ilef": 0.0, "olef": -0.4},
        "ctrl": {
            "mode": 2,
            "id_state": 1,
            "case_id": 3,
            "id_error": 0.01,
            "step_time_us": 4.5,
            "deadline_misses": 0,
        },
        "link": {"cmd_fresh": True, "cmd_latency_us": 120.0, "crc_errors": 0, "counter_errors": 0},
    }


@pytest.fixture
def endpoint() -> str:
    return tcp_endpoint(free_tcp_port())


def test_config_is_loopback_only_without_scouting() -> None:
    cfg = zenoh_config(["tcp/127.0.0.1:7000"], ["tcp/127.0.0.1:7001"], mode="client")
    assert json.loads(cfg.get_json("mode")) == "client"
    assert json.loads(cfg.get_json("scouting/multicast/enabled")) is False
    assert json.loads(cfg.get_json("scouting/gossip/enabled")) is False
    # no SHM: its watchdog threads would start mid-run, after --pin-loop placed the threads
    assert json.loads(cfg.get_json("transport/shared_memory/enabled")) is False
    assert json.loads(cfg.get_json("listen/endpoints")) == ["tcp/127.0.0.1:7000"]
    assert json.loads(cfg.get_json("connect/endpoints")) == ["tcp/127.0.0.1:7001"]
    # not told to listen -> listens nowhere (Zenoh's default would be all interfaces)
    assert json.loads(zenoh_config(None, None).get_json("listen/endpoints")) == []


@pytest.mark.parametrize(
    "bad",
    [
        "tcp/0.0.0.0:7447",
        "tcp/localhost:7447",
        "udp/127.0.0.1:7447",
        "tcp/127.0.0.1:0",
        "tcp/127.0.0.1:70000",
        "tcp/[::]:7447",
    ],
)
def test_config_rejects_non_loopback_endpoints(bad: str) -> None:
    with pytest.raises(ValueError, match=r"127\.0\.0\.1"):
        zenoh_config([bad], None)
    with pytest.raises(ValueError, match=r"127\.0\.0\.1"):
        zenoh_config(None, [bad])


def test_keys_and_port() -> None:
    assert key_expr("run-1", "sample") == "ase_hil/run-1/sample"
    assert key_expr("run-1", "event") == "ase_hil/run-1/event"
    assert key_expr("run-1", "end") == "ase_hil/run-1/end"
    assert run_selector("run-1") == "ase_hil/run-1/**"
    for bad in ("", "a/b", "a*", "a b"):
        with pytest.raises(ValueError):
            key_expr(bad, "sample")
    assert 1 <= free_tcp_port() <= 65535


def test_2000_samples_none_lost_and_mcap_readable(tmp_path: Path, endpoint: str) -> None:
    path = tmp_path / "recording.mcap"
    n = 2000
    with TelemetryRecorder("r2000", endpoint, path) as rec:
        t_wall = time.time_ns()
        with TelemetryPublisher("r2000", endpoint) as pub:
            for k in range(n):
                pub.sample(make_sample(k))
                if k == 400:
                    pub.event({"k": k, "t": k / 80, "kind": "switch_on", "detail": "growing LCO"})
            pub.end({"k": n - 1, "t": (n - 1) / 80, "reason": "duration"})
            end = rec.wait_end(10.0)
        assert end is not None and end["samples"] == n and end["reason"] == "duration"
        stats = rec.close()
    assert stats.samples == n and stats.missing == 0 and stats.gaps == ()
    assert stats.duplicates == 0 and stats.invalid == 0 and stats.write_errors == ()
    assert stats.events == 1 and stats.end_received

    samples, events, end2 = read_mcap(path)
    assert [s["k"] for s in samples] == list(range(n))
    assert samples[123] == make_sample(123)
    assert events == [{"k": 400, "t": 5.0, "kind": "switch_on", "detail": "growing LCO"}]
    assert end2 == end

    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        topics = {ch.topic: ch for ch in summary.channels.values()}
        assert {"/sample", "/event", "/end"} <= set(topics)
        for ch in topics.values():
            assert ch.message_encoding == "json"
            assert summary.schemas[ch.schema_id].encoding == "jsonschema"
            json.loads(summary.schemas[ch.schema_id].data)
        for _, _ch, msg in reader.iter_messages(topics=["/sample"]):
            k = json.loads(msg.data)["k"]
            assert msg.log_time == round(k / 80 * 1e9)  # plant time
            assert msg.publish_time >= t_wall - 10**9  # receive wall time
            assert msg.sequence == k


def test_gaps_duplicates_and_out_of_order(tmp_path: Path, endpoint: str) -> None:
    order = [k for k in range(100) if k not in (10, 11, 12, 50, 60)]
    order.insert(order.index(61) + 1, 60)  # 60 arrives late, after 61
    order.insert(order.index(20) + 1, 20)  # 20 twice
    with TelemetryRecorder("gaps", endpoint, tmp_path / "g.mcap") as rec:
        with TelemetryPublisher("gaps", endpoint) as pub:
            for k in order:
                pub.sample(make_sample(k))
            pub.end({"k": 104, "t": 104 / 80, "reason": "duration", "samples": 105})
            assert rec.wait_end(5.0) is not None
        stats = rec.close()
    assert stats.samples == 96
    assert stats.duplicates == 1
    assert stats.out_of_order == 1
    assert stats.gaps == ((10, 12), (50, 50), (100, 104))  # tail from end.samples
    assert stats.missing == 9
    samples, _, _ = read_mcap(tmp_path / "g.mcap")
    assert [s["k"] for s in samples] == sorted(set(order))


def test_invalid_messages_are_counted_and_kept(tmp_path: Path, endpoint: str) -> None:
    bad = [
        b"not json",
        b'{"k": 1}',
        b'{"k": -1, "t": 0.0}',
        b"[1, 2]",
        b'{"k": 2, "t": NaN}',
        b'{"k": true, "t": 0.0}',
        b'{"k": 3, "t": 1e300}',
        b'{"k": 4294967296, "t": 0.0}',
        b"[" * 100_000,
    ]
    path = tmp_path / "bad.mcap"
    with TelemetryRecorder("bad", endpoint, path) as rec:
        session = zenoh.open(zenoh_config(None, [endpoint]))
        try:
            keys = [key_expr("bad", "sample"), "ase_hil/bad/other"]
            pubs = [
                session.declare_publisher(
                    k,
                    reliability=zenoh.Reliability.RELIABLE,
                    congestion_control=zenoh.CongestionControl.BLOCK,
                )
                for k in keys
            ]
            deadline = time.monotonic() + 5
            while not all(p.matching_status.matching for p in pubs) and time.monotonic() < deadline:
                time.sleep(0.005)
            pubs[0].put(json.dumps(make_sample(0)))
            for b in bad:
                pubs[0].put(b)
            pubs[1].put(json.dumps(make_sample(1)))
            pubs[0].put(json.dumps(make_sample(1)))
            end_pub = session.declare_publisher(key_expr("bad", "end"))
            while not end_pub.matching_status.matching and time.monotonic() < deadline:
                time.sleep(0.005)
            end_pub.put(json.dumps({"k": 1, "t": 1 / 80, "reason": "done"}))
            assert rec.wait_end(5.0) is not None
        finally:
            session.close()
        stats = rec.close()
    assert stats.invalid == len(bad) + 1 and stats.samples == 2 and stats.missing == 0
    samples, _, end = read_mcap(path)
    assert [s["k"] for s in samples] == [0, 1] and end is not None
    with open(path, "rb") as f:
        invalid = [json.loads(m.data) for _, _, m in make_reader(f).iter_messages(["/invalid"])]
    assert [i["raw"] for i in invalid[:-1]] == [b.decode()[:4096] for b in bad]
    assert "unknown telemetry key" in invalid[-1]["error"]


def test_write_error_keeps_a_readable_prefix(tmp_path: Path, endpoint: str) -> None:
    path = tmp_path / "err.mcap"
    rec = TelemetryRecorder("err", endpoint, path)
    writer = rec._writer
    assert writer is not None
    real_add = writer.add_message
    calls = 0

    def failing_add(*args: Any, **kwargs: Any) -> None:
        nonlocal calls
        calls += 1
        if calls > 100:
            raise OSError(28, "No space left on device")
        real_add(*args, **kwargs)

    writer.add_message = failing_add  # type: ignore[method-assign]
    with TelemetryPublisher("err", endpoint) as pub:
        for k in range(300):
            pub.sample(make_sample(k))
        pub.end({"k": 299, "t": 299 / 80, "reason": "duration"})
        assert rec.wait_end(5.0) is not None  # counting goes on after the error
    stats = rec.close()
    assert stats.samples == 300 and len(stats.write_errors) == 1
    assert "No space left" in stats.write_errors[0]
    samples, _, end = read_mcap(path)
    assert [s["k"] for s in samples] == list(range(100)) and end is None


def test_truncated_file_reads_its_intact_prefix(tmp_path: Path, endpoint: str) -> None:
    path = tmp_path / "full.mcap"
    with TelemetryRecorder("trunc", endpoint, path, chunk_size=4096) as rec:
        with TelemetryPublisher("trunc", endpoint) as pub:
            for k in range(500):
                pub.sample(make_sample(k))
            pub.end({"k": 499, "t": 499 / 80, "reason": "duration"})
            assert rec.wait_end(5.0) is not None
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])  # as if the recorder itself had crashed
    samples, _, end = read_mcap(cut)
    ks = [s["k"] for s in samples]
    assert 0 < len(ks) < 500 and ks == list(range(len(ks))) and end is None


def test_publisher_without_recorder_fails_clearly() -> None:
    ep = tcp_endpoint(free_tcp_port())
    with pytest.raises(TelemetryError, match="no telemetry recorder"):
        TelemetryPublisher("lonely", ep, match_timeout_s=0.3)


def test_second_recorder_on_same_port_fails_clearly(tmp_path: Path, endpoint: str) -> None:
    with TelemetryRecorder("a", endpoint, tmp_path / "a.mcap"):
        with pytest.raises(TelemetryError, match="cannot listen"):
            TelemetryRecorder("b", endpoint, tmp_path / "b.mcap")
    read_mcap(tmp_path / "b.mcap")  # even the failed recorder leaves a valid (empty) file


_STREAMER = """
import sys, time
from ase_wire.telemetry import TelemetryPublisher
pub = TelemetryPublisher(sys.argv[1], sys.argv[2])
k = 0
while True:
    pub.sample({"k": k, "t": k / 80.0, "y": {"tip_accel_le": 1.0, "tip_accel_te": -1.0}})
    k += 1
    time.sleep(0.001)
"""


def test_recording_survives_publisher_sigkill(tmp_path: Path, endpoint: str) -> None:
    path = tmp_path / "killed.mcap"
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    with TelemetryRecorder("killed", endpoint, path) as rec:
        proc = subprocess.Popen([sys.executable, "-c", _STREAMER, "killed", endpoint], env=env)
        try:
            deadline = time.monotonic() + 15
            while rec.stats().samples < 300:
                assert proc.poll() is None, "publisher process exited early"
                assert time.monotonic() < deadline, "publisher never streamed"
                time.sleep(0.01)
        finally:
            proc.send_signal(signal.SIGKILL)
            proc.wait(timeout=10)
        assert rec.wait_end(0.3) is None
        time.sleep(0.1)
        stats = rec.close()
    assert stats.samples >= 300 and stats.missing == 0 and not stats.end_received
    samples, events, end = read_mcap(path)
    assert [s["k"] for s in samples] == list(range(stats.samples))
    assert events == [] and end is None


def test_a_keyed_recorder_records_only_the_plants_tagged_messages(tmp_path: Path,
                                                                  endpoint: str) -> None:
    """Any loopback client could publish under a run's keys (the run id is in the world-
    readable plant_config.json); with the run's key only tagged messages are recorded.
    Untagged and wrongly tagged ones are counted and kept on /invalid, and a tag made for
    one stream does not verify on another."""
    key = secrets.token_bytes(32)
    path = tmp_path / "keyed.mcap"
    with TelemetryRecorder("keyed", endpoint, path, key=key) as rec:
        with TelemetryPublisher("keyed", endpoint) as stranger, \
                TelemetryPublisher("keyed", endpoint, key=secrets.token_bytes(32)) as guesser, \
                TelemetryPublisher("keyed", endpoint, key=key) as plant:
            for k in range(100, 110):               # future samples, before the genuine ones
                forged = make_sample(k)
                forged["y"]["tip_accel_le"] = 999.0
                stranger.sample(forged)
                guesser.sample(forged)
            for k in range(120):
                plant.sample(make_sample(k))
            plant.end({"k": 119, "t": 119 / 80, "reason": "duration", "samples": 120})
            assert rec.wait_end(5.0) is not None
        stats = rec.close()
    assert stats.unauthenticated == 20 and stats.invalid == 0
    assert stats.samples == 120 and stats.duplicates == 0 and stats.conflicts == 0
    samples, _, _ = read_mcap(path)
    assert [s["k"] for s in samples] == list(range(120))
    assert all(s["y"]["tip_accel_le"] == 0.5 * s["k"] for s in samples)
    with path.open("rb") as f:
        kept = [json.loads(m.data) for _, ch, m in make_reader(f).iter_messages()
                if ch.topic == "/invalid"]
    assert len(kept) == 20
    assert {x["error"] for x in kept} == {"unauthenticated: no tag",
                                          "unauthenticated: the tag does not verify"}
    good = make_sample(1)
    data = json.dumps(good).encode()
    assert message_tag(key, key_expr("keyed", "sample"), data) != \
        message_tag(key, key_expr("keyed", "event"), data)


def test_a_duplicate_that_disagrees_is_a_conflict(tmp_path: Path, endpoint: str) -> None:
    with TelemetryRecorder("dup", endpoint, tmp_path / "d.mcap") as rec:
        with TelemetryPublisher("dup", endpoint) as pub:
            for k in range(10):
                pub.sample(make_sample(k))
            pub.sample(make_sample(3))               # the same bytes again: a duplicate
            other = make_sample(5)
            other["y"]["tip_accel_le"] = 9.0
            pub.sample(other)                        # different bytes: a conflict
            pub.end({"k": 9, "t": 9 / 80, "reason": "duration", "samples": 10})
            assert rec.wait_end(5.0) is not None
        stats = rec.close()
    assert stats.duplicates == 2 and stats.conflicts == 1 and stats.samples == 10


def test_encode_payload_writes_the_values_numpy_and_python_hold() -> None:
    # orjson (issue 20) must record what the standard encoder did: numpy scalars as the
    # float64 / int / bool they convert to (a float32 as its float64 value, not its shortest
    # float32 spelling), non-finite floats as null, keys as strings
    payload = {"a": np.float64(0.1), "b": float("nan"), "c": np.int64(3),
               "d": np.array([1.0, np.inf]), "e": np.bool_(True),
               "f": [np.float32(0.1), -0.0, 1e-5, 1e300], 7: {"g": None}}
    got = decode_payload(encode_payload(payload))
    assert got == {"a": 0.1, "b": None, "c": 3, "d": [1.0, None], "e": True,
                   "f": [float(np.float32(0.1)), -0.0, 1e-5, 1e300], "7": {"g": None}}
    assert got["f"][0] == 0.10000000149011612
    plain = {"k": 3, "t": 0.0375, "y": {"tip": -0.123456789012345}, "ok": False}
    assert decode_payload(encode_payload(plain)) == plain


def test_batched_samples_are_recorded_as_if_each_came_alone(tmp_path: Path,
                                                            endpoint: str) -> None:
    """A lockstep plant publishes its samples 16 to a message (ase_wire/telemetry.py,
    Batches): the recording holds each sample's own bytes on /sample, as unbatched, and an
    event comes after every sample published before it (the batch is sent first)."""
    key = secrets.token_bytes(32)
    path = tmp_path / "batched.mcap"
    with TelemetryRecorder("batched", endpoint, path, key=key) as rec:
        with TelemetryPublisher("batched", endpoint, key=key, batch_samples=7) as pub:
            for k in range(100):
                if k == 40:
                    pub.event({"k": k, "t": k / 80, "kind": "switch_on", "detail": "at 40"})
                pub.sample(make_sample(k))
            pub.end({"k": 99, "t": 99 / 80, "reason": "duration"})   # 99 = 14 x 7 + 1 held
            end = rec.wait_end(5.0)
        stats = rec.close()
    assert end is not None and end["samples"] == 100
    assert stats.samples == 100 and stats.missing == 0 and stats.invalid == 0
    assert stats.unauthenticated == 0 and stats.duplicates == 0 and stats.events == 1
    with path.open("rb") as f:
        arrived = [(ch.topic, m.data) for _, ch, m in
                   make_reader(f).iter_messages(log_time_order=False)]
    recorded = [d for topic, d in arrived if topic == "/sample"]
    assert recorded == [encode_payload(make_sample(k)) for k in range(100)]
    topics = [topic for topic, _ in arrived]
    assert topics.index("/event") == 40 and topics[-1] == "/end"


def test_a_batch_is_refused_whole_when_its_tag_or_its_framing_is_wrong(tmp_path: Path,
                                                                       endpoint: str) -> None:
    """One tag covers a batch: a forged one is refused with all its samples (one count); a
    batch whose framing does not hold is invalid, kept on /invalid, and the rest recorded."""
    key = secrets.token_bytes(32)
    path = tmp_path / "bad_batch.mcap"
    with TelemetryRecorder("bb", endpoint, path, key=key) as rec:
        with TelemetryPublisher("bb", endpoint, key=secrets.token_bytes(32),
                                batch_samples=4) as guesser:
            for k in range(4):
                guesser.sample(make_sample(50 + k))
        broken = encode_batch([encode_payload(make_sample(60))])[:-3]      # cut short
        session = zenoh.open(zenoh_config(None, [endpoint]))
        try:
            raw = session.declare_publisher(key_expr("bb", BATCH),
                                            reliability=zenoh.Reliability.RELIABLE)
            deadline = time.monotonic() + 5
            while not raw.matching_status.matching and time.monotonic() < deadline:
                time.sleep(0.005)
            raw.put(broken, attachment=message_tag(key, key_expr("bb", BATCH), broken))
        finally:
            session.close()
        with TelemetryPublisher("bb", endpoint, key=key, batch_samples=4) as plant:
            for k in range(10):
                plant.sample(make_sample(k))
            plant.end({"k": 9, "t": 9 / 80, "reason": "duration"})
            assert rec.wait_end(5.0) is not None
        stats = rec.close()
    assert stats.unauthenticated == 1 and stats.invalid == 1
    assert stats.samples == 10 and stats.missing == 0
    samples, _, _ = read_mcap(path)
    assert [s["k"] for s in samples] == list(range(10))
    with path.open("rb") as f:
        kept = [json.loads(m.data) for _, ch, m in make_reader(f).iter_messages()
                if ch.topic == "/invalid"]
    assert sorted(x["error"].split(":")[0] for x in kept) == ["sample batch",
                                                             "unauthenticated"]


@settings(max_examples=300, deadline=None)
@given(st.one_of(st.binary(max_size=200),
                 st.lists(st.binary(min_size=1, max_size=40), min_size=1, max_size=20).map(
                     encode_batch)))
def test_split_batch_takes_only_what_encode_batch_makes(data: bytes) -> None:
    try:
        parts = split_batch(data)
    except ValueError:
        return
    assert encode_batch(parts) == data and 1 <= len(parts) <= BATCH_MAX and all(parts)


def test_a_publisher_refuses_a_batch_size_out_of_range(endpoint: str) -> None:
    for bad in (0, BATCH_MAX + 1):
        with pytest.raises(ValueError, match="batch_samples"):
            TelemetryPublisher("x", endpoint, match_timeout_s=0, batch_samples=bad)

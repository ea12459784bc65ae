"""Telemetry over Zenoh (loopback TCP only) and its MCAP recording.

Wire layout, one Zenoh key per stream of a run::

    ase_hil/<run_id>/sample   one JSON object per 80 Hz plant step
    ase_hil/<run_id>/event    discrete events (switch-on, damage, faults, ...)
    ase_hil/<run_id>/end      one final object when the run ends normally

Network rules (hard): multicast and gossip scouting are off, and every endpoint
is an explicit ``tcp/127.0.0.1:PORT``.  The recorder listens, the publisher
connects.  Publishers are RELIABLE with congestion control BLOCK, so a slow
recorder slows the publisher down instead of losing samples.

Payloads are strict JSON (RFC 8259): non-finite floats are sent as ``null``.
"""

from __future__ import annotations

import json
import logging
import math
import queue
import re
import socket
import threading
import time
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import IO, Any, Literal

import zenoh
from mcap.reader import make_reader
from mcap.records import Channel, Message
from mcap.stream_reader import StreamReader
from mcap.writer import Writer

log = logging.getLogger(__name__)

Kind = Literal["sample", "event", "end"]
KINDS: tuple[Kind, ...] = ("sample", "event", "end")
KEY_PREFIX = "ase_hil"

_T_MAX = 1e9  # s; plant time in ns must fit MCAP's uint64 log_time
_ENDPOINT_RE = re.compile(r"^tcp/127\.0\.0\.1:(\d{1,5})$")
_RUN_ID_RE = re.compile(r"^[A-Za-z0-9_.\-]+$")


class TelemetryError(RuntimeError):
    """A telemetry session could not be set up or used (the message says why)."""


# --------------------------------------------------------------------------- config


def _check_endpoint(endpoint: str) -> str:
    m = _ENDPOINT_RE.match(endpoint)
    if m is None or not 1 <= int(m.group(1)) <= 65535:
        raise ValueError(
            "telemetry endpoint must be 'tcp/127.0.0.1:PORT' with 1 <= PORT <= 65535, "
            f"got {endpoint!r}"
        )
    return endpoint


def zenoh_config(
    listen: list[str] | None,
    connect: list[str] | None,
    *,
    mode: Literal["peer", "client"] = "peer",
) -> zenoh.Config:
    """Zenoh config with no scouting and only the given loopback TCP endpoints.

    ``None`` and ``[]`` both mean "none": a session that is not told to listen does not
    listen anywhere (Zenoh's default would be every interface).
    """
    if mode not in ("peer", "client"):
        raise ValueError(f"zenoh mode must be 'peer' or 'client', got {mode!r}")
    listen_eps = [_check_endpoint(e) for e in (listen or [])]
    connect_eps = [_check_endpoint(e) for e in (connect or [])]
    cfg = zenoh.Config()
    cfg.insert_json5("mode", json.dumps(mode))
    cfg.insert_json5("scouting/multicast/enabled", "false")
    cfg.insert_json5("scouting/gossip/enabled", "false")
    cfg.insert_json5("listen/endpoints", json.dumps(listen_eps))
    cfg.insert_json5("connect/endpoints", json.dumps(connect_eps))
    return cfg


def free_tcp_port() -> int:
    """A TCP port on 127.0.0.1 that was free a moment ago (the OS picked it)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def tcp_endpoint(port: int) -> str:
    """``tcp/127.0.0.1:<port>``."""
    return _check_endpoint(f"tcp/127.0.0.1:{port}")


def _check_run_id(run_id: str) -> str:
    if not _RUN_ID_RE.match(run_id):
        raise ValueError(f"run_id must be non-empty and use only [A-Za-z0-9_.-], got {run_id!r}")
    return run_id


def key_expr(run_id: str, kind: Kind) -> str:
    """Key expression of one telemetry stream: ``ase_hil/<run_id>/<kind>``."""
    if kind not in KINDS:
        raise ValueError(f"unknown telemetry kind {kind!r}")
    return f"{KEY_PREFIX}/{_check_run_id(run_id)}/{kind}"


def run_selector(run_id: str) -> str:
    """Key expression matching every stream of a run: ``ase_hil/<run_id>/**``."""
    return f"{KEY_PREFIX}/{_check_run_id(run_id)}/**"


# --------------------------------------------------------------------------- JSON


def _jsonable(obj: Any) -> Any:
    """Copy of ``obj`` with numpy scalars/arrays made native and non-finite floats as None."""
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, bool) or obj is None or isinstance(obj, (int, str)):
        return obj
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if hasattr(obj, "tolist"):  # numpy scalar or array
        return _jsonable(obj.tolist())
    raise TypeError(
        f"telemetry payload value of type {type(obj).__name__} is not JSON-serialisable"
    )


def encode_payload(payload: Mapping[str, Any]) -> bytes:
    """Strict, compact JSON bytes of a payload (NaN/inf become null)."""
    try:
        text = json.dumps(payload, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError):
        text = json.dumps(_jsonable(payload), allow_nan=False, separators=(",", ":"))
    return text.encode()


def _reject_constant(name: str) -> Any:
    raise ValueError(f"non-standard JSON constant {name}")


def _decode_strict(data: bytes) -> dict[str, Any]:
    obj = json.loads(data, parse_constant=_reject_constant)
    if not isinstance(obj, dict):
        raise ValueError(f"payload is a JSON {type(obj).__name__}, not an object")
    return obj


def _finite_number(obj: dict[str, Any], key: str) -> float:
    v = obj.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ValueError(f"field {key!r} must be a finite number, got {v!r}")
    return float(v)


def _plant_time(obj: dict[str, Any]) -> float:
    t = _finite_number(obj, "t")
    if not 0.0 <= t <= _T_MAX:
        raise ValueError(f"field 't' (plant time, s) must be in [0, {_T_MAX:g}], got {t!r}")
    return t


def _counter(obj: dict[str, Any]) -> int:
    v = obj.get("k")
    if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < 2**32:
        raise ValueError(f"field 'k' must be an integer in [0, 2**32), got {v!r}")
    return v


# --------------------------------------------------------------------------- publisher


def _matching(pub: zenoh.Publisher) -> bool:
    # zenoh 1.x returns a MatchingStatus object here (the stub says bool)
    status: Any = pub.matching_status
    return bool(getattr(status, "matching", status))


class TelemetryPublisher:
    """Publishes a run's telemetry to a recorder listening on ``connect_endpoint``.

    The constructor waits up to ``match_timeout_s`` for the recorder's subscription to
    reach this session, so the first samples are not published into the void; it raises
    :class:`TelemetryError` if none arrives (``match_timeout_s=0`` skips the wait).
    ``put`` blocks rather than drops when the link is congested.
    """

    def __init__(
        self,
        run_id: str,
        connect_endpoint: str,
        *,
        match_timeout_s: float = 5.0,
        mode: Literal["peer", "client"] = "peer",
    ) -> None:
        self.run_id = _check_run_id(run_id)
        self.endpoint = _check_endpoint(connect_endpoint)
        self.samples_sent = 0
        self._closed = False
        try:
            self._session = zenoh.open(zenoh_config(None, [self.endpoint], mode=mode))
        except zenoh.ZError as exc:
            raise TelemetryError(
                f"telemetry publisher cannot connect to {self.endpoint}: {exc}"
            ) from exc
        self._pubs = {
            kind: self._session.declare_publisher(
                key_expr(run_id, kind),
                encoding=zenoh.Encoding.APPLICATION_JSON,
                reliability=zenoh.Reliability.RELIABLE,
                congestion_control=zenoh.CongestionControl.BLOCK,
            )
            for kind in KINDS
        }
        if match_timeout_s > 0 and not self.wait_matched(match_timeout_s):
            self.close()
            raise TelemetryError(
                f"no telemetry recorder subscribed to {run_selector(run_id)} via {self.endpoint} "
                f"within {match_timeout_s:g} s (is the recorder listening there?)"
            )

    def wait_matched(self, timeout_s: float) -> bool:
        """True once a subscriber matches every stream of this run (polls until timeout)."""
        deadline = time.monotonic() + timeout_s
        while True:
            if all(_matching(p) for p in self._pubs.values()):
                return True
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.005)

    def _put(self, kind: Kind, payload: Mapping[str, Any]) -> None:
        if self._closed:
            raise TelemetryError(f"telemetry publisher of run {self.run_id!r} is closed")
        self._pubs[kind].put(encode_payload(payload))

    def sample(self, payload: Mapping[str, Any]) -> None:
        """Publish one plant-step sample (see the module docs for its fields)."""
        self._put("sample", payload)
        self.samples_sent += 1

    def event(self, payload: Mapping[str, Any]) -> None:
        """Publish one event ``{"k", "t", "kind", "detail"}``."""
        self._put("event", payload)

    def end(self, payload: Mapping[str, Any]) -> None:
        """Publish the end message; ``samples`` defaults to the number of samples sent."""
        body = dict(payload)
        body.setdefault("samples", self.samples_sent)
        self._put("end", body)

    def close(self) -> None:
        """Flush and close the session (idempotent)."""
        if self._closed:
            return
        self._closed = True
        try:
            for p in self._pubs.values():
                p.undeclare()
        finally:
            self._session.close()

    def __enter__(self) -> TelemetryPublisher:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()


# --------------------------------------------------------------------------- recorder

_NUM = {"type": ["number", "null"]}
_INT = {"type": "integer"}

SCHEMAS: dict[str, dict[str, Any]] = {
    "/sample": {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "ase_hil.Sample",
        "description": "One 80 Hz plant step: sensors, surfaces, controller and link status.",
        "type": "object",
        "required": ["k", "t"],
        "properties": {
            "k": {"type": "integer", "minimum": 0, "description": "plant sample counter"},
            "t": {"type": "number", "description": "plant time, s"},
            "y": {
                "type": "object",
                "description": "sensors: tip accelerations in g, fuselage roll/yaw in deg",
                "properties": {
                    n: _NUM for n in ("tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw")
                },
            },
            "u_cmd": {
                "type": "object",
                "description": "surface commands, deg",
                "properties": {n: _NUM for n in ("ail", "tef", "ilef", "olef")},
            },
            "u_pos": {
                "type": "object",
                "description": "surface positions, deg",
                "properties": {n: _NUM for n in ("ail", "tef", "ilef", "olef")},
            },
            "ctrl": {
                "type": "object",
                "properties": {
                    "mode": _INT,
                    "id_state": _INT,
                    "case_id": _INT,
                    "id_error": _NUM,
                    "step_time_us": _NUM,
                    "deadline_misses": _INT,
                },
            },
            "link": {
                "type": "object",
                "properties": {
                    "cmd_fresh": {"type": "boolean"},
                    "cmd_latency_us": _NUM,
                    "crc_errors": _INT,
                    "counter_errors": _INT,
                },
            },
        },
    },
    "/event": {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "ase_hil.Event",
        "type": "object",
        "required": ["t", "kind"],
        "properties": {
            "k": _INT,
            "t": {"type": "number", "description": "plant time, s"},
            "kind": {"type": "string"},
            "detail": {"type": "string"},
        },
    },
    "/end": {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "ase_hil.End",
        "type": "object",
        "required": ["t", "reason"],
        "properties": {
            "k": _INT,
            "t": {"type": "number", "description": "plant time, s"},
            "reason": {"type": "string"},
            "samples": {"type": "integer", "description": "samples published in the run"},
        },
        "additionalProperties": True,
    },
    "/invalid": {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "ase_hil.Invalid",
        "description": "A received message that was not valid telemetry, kept for diagnosis.",
        "type": "object",
        "required": ["key", "error", "raw"],
        "properties": {
            "key": {"type": "string"},
            "error": {"type": "string"},
            "raw": {"type": "string"},
        },
    },
}


@dataclass(frozen=True)
class RecorderStats:
    """Counters of a recording.

    ``missing`` counts sample counters ``k`` never received in ``[base, last]`` where
    ``base`` is ``first_k`` (0 unless configured; with ``None`` the lowest k received)
    and ``last`` is the highest k received, or ``base + end.samples - 1`` if the end
    message says more samples were sent.  ``gaps`` lists those as inclusive ranges.
    A late sample fills its gap (and counts in ``out_of_order``); a repeated k counts
    in ``duplicates`` and not again in ``samples``.
    """

    samples: int
    events: int
    duplicates: int
    out_of_order: int
    missing: int
    gaps: tuple[tuple[int, int], ...]
    invalid: int
    end_received: bool
    last_k: int | None
    write_errors: tuple[str, ...]

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


_STOP = object()
_RAW_KEEP = 4096


class TelemetryRecorder:
    """Records every telemetry message of one run into an MCAP file.

    Thread model: the Zenoh subscriber callback (a Zenoh thread) only stamps the
    receive wall time and enqueues ``(recv_ns, key, bytes)`` on an unbounded queue, so
    it never blocks the network.  One writer thread owns the MCAP writer: it validates,
    writes, updates counters (under ``_lock`` so :meth:`stats` can read them from any
    thread) and flushes the file whenever the queue runs dry.  The first MCAP write
    error stops writing (counting goes on) so what was written stays a valid prefix;
    :meth:`close` always finishes the file.

    Channels ``/sample``, ``/event``, ``/end`` (and ``/invalid`` for malformed input),
    JSON message encoding with a jsonschema schema each; ``log_time`` = plant time
    ``t`` in ns, ``publish_time`` = receive wall time in ns, ``sequence`` = ``k``.
    """

    def __init__(
        self,
        run_id: str,
        listen_endpoint: str,
        mcap_path: str | Path,
        *,
        first_k: int | None = 0,
        chunk_size: int = 64 * 1024,
        mode: Literal["peer", "client"] = "peer",
    ) -> None:
        self.run_id = _check_run_id(run_id)
        self.endpoint = _check_endpoint(listen_endpoint)
        self.path = Path(mcap_path)
        self._first_k = first_k
        self._lock = threading.Lock()
        self._queue: queue.SimpleQueue[Any] = queue.SimpleQueue()
        self._end_event = threading.Event()
        self._end: dict[str, Any] | None = None
        self._seen: set[int] = set()
        self._max_k: int | None = None
        self._events = 0
        self._dups = 0
        self._ooo = 0
        self._invalid = 0
        self._write_errors: list[str] = []
        self._last_log_ns = 0
        self._closed = False
        self._session: zenoh.Session | None = None
        self._subscriber: Any = None

        self._file: IO[bytes] = open(self.path, "wb")  # closed in close()
        self._writer = Writer(self._file, chunk_size=chunk_size)
        self._writing = True  # False after the first write error: keep the valid prefix
        self._writer.start(profile="", library="ase-hil")
        self._channels: dict[str, int] = {}
        for topic, schema in SCHEMAS.items():
            sid = self._writer.register_schema(
                name=str(schema["title"]), encoding="jsonschema", data=json.dumps(schema).encode()
            )
            self._channels[topic] = self._writer.register_channel(
                topic, "json", sid, {"run_id": run_id}
            )
        self._writer.add_metadata("ase_hil.run", {"run_id": run_id, "listen": self.endpoint})
        self._thread = threading.Thread(
            target=self._run_writer, name=f"mcap-writer-{run_id}", daemon=True
        )
        self._thread.start()
        try:
            self._session = zenoh.open(zenoh_config([self.endpoint], None, mode=mode))
            self._subscriber = self._session.declare_subscriber(
                run_selector(run_id), self._on_sample
            )
        except Exception as exc:
            self.close()
            raise TelemetryError(
                f"telemetry recorder cannot listen on {self.endpoint}: {exc}"
            ) from exc

    # Zenoh thread: never blocks, never raises.
    def _on_sample(self, sample: zenoh.Sample) -> None:
        self._queue.put((time.time_ns(), str(sample.key_expr), sample.payload.to_bytes()))

    def _run_writer(self) -> None:
        while True:
            item = self._queue.get()
            if item is _STOP:
                return
            try:
                self._handle(*item)
            except Exception as exc:  # a bug here must not stop the recording
                log.exception("telemetry recorder: message on %s not handled", item[1])
                with self._lock:
                    self._write_errors.append(f"handling {item[1]}: {type(exc).__name__}: {exc}")
            if self._queue.empty():
                self._flush()

    def _flush(self) -> None:
        try:
            self._file.flush()
        except OSError as exc:
            self._fail(f"flush: {exc}")

    def _fail(self, what: str) -> None:
        with self._lock:
            self._write_errors.append(what)
        if self._writing:
            log.error("MCAP recording %s stops writing after error: %s", self.path, what)
        self._writing = False

    def _write(self, topic: str, log_ns: int, recv_ns: int, data: bytes, seq: int = 0) -> None:
        if not self._writing:
            return
        try:
            self._writer.add_message(self._channels[topic], log_ns, data, recv_ns, seq & 0xFFFFFFFF)
        except Exception as exc:  # disk full, closed file, ...: keep the valid prefix
            self._fail(f"{topic} message: {type(exc).__name__}: {exc}")

    def _handle(self, recv_ns: int, key: str, data: bytes) -> None:
        prefix = f"{KEY_PREFIX}/{self.run_id}/"
        kind = key[len(prefix) :] if key.startswith(prefix) else ""
        try:
            if kind not in KINDS:
                raise ValueError(f"unknown telemetry key {key!r}")
            obj = _decode_strict(data)
            t = _plant_time(obj)
            k = _counter(obj) if kind == "sample" else 0
        except (ValueError, RecursionError) as exc:  # UnicodeDecodeError is a ValueError
            with self._lock:
                self._invalid += 1
            raw = data[:_RAW_KEEP].decode("utf-8", errors="replace")
            body = json.dumps({"key": key, "error": str(exc), "raw": raw}).encode()
            self._write("/invalid", self._last_log_ns, recv_ns, body)
            return
        log_ns = max(0, round(t * 1e9))
        self._last_log_ns = log_ns
        self._write(f"/{kind}", log_ns, recv_ns, data, k)
        with self._lock:
            if kind == "sample":
                self._count_sample(k)
            elif kind == "event":
                self._events += 1
            elif self._end is None:
                self._end = obj
                self._end_event.set()

    def _count_sample(self, k: int) -> None:
        if k in self._seen:
            self._dups += 1
            return
        if self._max_k is not None and k < self._max_k:
            self._ooo += 1
        self._seen.add(k)
        if self._max_k is None or k > self._max_k:
            if self._max_k is not None and k > self._max_k + 1:
                log.debug("run %s: sample gap %d..%d", self.run_id, self._max_k + 1, k - 1)
            self._max_k = k

    def stats(self) -> RecorderStats:
        """A consistent snapshot of the counters (callable from any thread)."""
        with self._lock:
            seen = sorted(self._seen)
            end = self._end
            base = self._first_k if self._first_k is not None else (seen[0] if seen else 0)
            last = self._max_k if self._max_k is not None else base - 1
            n_end = end.get("samples") if end else None
            if isinstance(n_end, int) and not isinstance(n_end, bool):
                last = max(last, base + n_end - 1)
            gaps: list[tuple[int, int]] = []
            expect = base
            for k in seen:
                if k < base:
                    continue
                if k > expect:
                    gaps.append((expect, k - 1))
                expect = k + 1
            if last >= expect:
                gaps.append((expect, last))
            return RecorderStats(
                samples=len(seen),
                events=self._events,
                duplicates=self._dups,
                out_of_order=self._ooo,
                missing=sum(b - a + 1 for a, b in gaps),
                gaps=tuple(gaps),
                invalid=self._invalid,
                end_received=end is not None,
                last_k=self._max_k,
                write_errors=tuple(self._write_errors),
            )

    def wait_end(self, timeout_s: float) -> dict[str, Any] | None:
        """The end message once it and everything before it is written, else None on timeout."""
        if not self._end_event.wait(timeout_s):
            return None
        with self._lock:
            return dict(self._end) if self._end is not None else None

    def close(self) -> RecorderStats:
        """Stop receiving, write what was queued, finish the MCAP file (idempotent)."""
        if self._closed:
            return self.stats()
        self._closed = True
        for step in (self._undeclare, self._close_session):
            try:
                step()
            except Exception as exc:  # the recording matters more than a clean zenoh shutdown
                log.warning(
                    "telemetry recorder %s: %s failed: %s", self.endpoint, step.__name__, exc
                )
        self._queue.put(_STOP)
        self._thread.join(timeout=30.0)
        hung = self._thread.is_alive()
        if hung:  # writer stuck (e.g. a hung disk): leave what it wrote alone
            self._fail("writer thread did not stop within 30 s; MCAP summary not written")
        else:
            while not self._queue.empty():  # stragglers queued after the stop marker
                item = self._queue.get()
                if item is not _STOP:
                    self._handle(*item)
        try:
            if not hung:  # also after a write error: finish() flushes the chunk in memory
                stats = {k: json.dumps(v) for k, v in self.stats().as_dict().items()}
                self._writer.add_metadata("ase_hil.recorder", stats)
                self._writer.finish()
        except Exception as exc:
            self._fail(f"finish: {type(exc).__name__}: {exc}")
        finally:
            self._writing = False
            self._file.close()
        return self.stats()

    def _undeclare(self) -> None:
        if self._subscriber is not None:
            self._subscriber.undeclare()

    def _close_session(self) -> None:
        if self._session is not None:
            self._session.close()

    def __enter__(self) -> TelemetryRecorder:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()


# --------------------------------------------------------------------------- reading


def _iter_raw(f: IO[bytes]) -> list[tuple[str, bytes]]:
    """(topic, data) of every message in file order; tolerates a truncated file."""
    try:
        reader = make_reader(f)
        return [(ch.topic, msg.data) for _, ch, msg in reader.iter_messages(log_time_order=False)]
    except Exception as exc:  # no footer / truncated: read records until the damage
        log.warning("MCAP file has no valid summary (%s); reading it as a stream", exc)
    f.seek(0)
    topics: dict[int, str] = {}
    out: list[tuple[str, bytes]] = []
    try:
        for rec in StreamReader(f).records:
            if isinstance(rec, Channel):
                topics[rec.id] = rec.topic
            elif isinstance(rec, Message) and rec.channel_id in topics:
                out.append((topics[rec.channel_id], rec.data))
    except Exception as exc:
        log.warning("MCAP stream ends in a damaged record (%s); keeping %d messages", exc, len(out))
    return out


def read_mcap(
    path: str | Path,
) -> tuple[list[dict[str, Any]], list[dict[str, Any]], dict[str, Any] | None]:
    """Samples (sorted by k, first copy of a repeated k kept), events (sorted by k,
    arrival order within a k) and the end message (None if the run did not end)."""
    with open(path, "rb") as f:
        raw = _iter_raw(f)
    samples: dict[int, dict[str, Any]] = {}
    events: list[dict[str, Any]] = []
    end: dict[str, Any] | None = None
    for topic, data in raw:
        if topic not in ("/sample", "/event", "/end"):
            continue
        obj = json.loads(data)
        if topic == "/sample":
            samples.setdefault(int(obj["k"]), obj)
        elif topic == "/event":
            events.append(obj)
        elif end is None:
            end = obj
    events.sort(key=lambda e: e.get("k", 0) if isinstance(e.get("k"), int) else 0)
    return [samples[k] for k in sorted(samples)], events, end

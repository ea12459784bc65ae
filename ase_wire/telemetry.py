"""Telemetry over Zenoh (loopback TCP only): the streams, their payloads and schemas, and
the publisher the plant uses (the rig's recorder is hil/recorder.py).

Wire layout, one Zenoh key per stream of a run::

    ase_hil/<run_id>/sample   one JSON object per 80 Hz plant step
    ase_hil/<run_id>/samples  several of them in one message (below)
    ase_hil/<run_id>/event    discrete events (switch-on, damage, faults, ...)
    ase_hil/<run_id>/end      one final object when the run ends normally

Batches: a lockstep plant publishes its samples in batches (`TelemetryPublisher`'s
``batch_samples``; the plant's default is 16 in lockstep and 1, unbatched, in realtime): a
``samples`` message is the samples' own JSON objects, each behind its length (4 bytes, little
endian; `encode_batch`, `split_batch`), so that the recorder records each one's very bytes
on ``/sample`` as if it had come alone. One put carries 16 samples instead of one (a put and
its tag were a tenth of a lockstep sample's time, issue 20). A batch goes out when it is full,
and before any event or end message (so a stream's order is the plant's) and at close (the
plant closes on SIGTERM too: plant_server/lifetime.py). A plant killed outright (SIGKILL, a
crash of the interpreter) loses the samples of its unsent batch, at most 15: its recording
ends that much earlier, as it would have ended at the kill (there is no end message to count
them missing against).

Network rules (hard): multicast and gossip scouting are off, and every endpoint
is an explicit ``tcp/127.0.0.1:PORT``.  The recorder listens, the publisher
connects.  Publishers are RELIABLE with congestion control BLOCK, so a slow
recorder slows the publisher down instead of losing samples.

Payloads are strict JSON (RFC 8259): non-finite floats are sent as ``null``.

Authentication: the recorder listens on loopback, where any local process can connect and
publish under a run's keys (the run id is in the world-readable plant_config.json). With a
per-run key (32 random bytes in a file only the run's user can read, in the format of
ase_wire/signing.py's key files) every message carries, as its Zenoh attachment, the
HMAC-SHA256 of its key expression and payload (:func:`message_tag`); a recorder given the
key records only messages whose tag verifies and counts the others. It is not encryption:
anyone on the host who can connect reads the telemetry; only the plant holding the key can
write the run's record.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
import math
import re
import socket
import time
from collections.abc import Callable, Mapping
from typing import Any, Literal

import orjson
import zenoh

log = logging.getLogger(__name__)

Kind = Literal["sample", "event", "end"]
KINDS: tuple[Kind, ...] = ("sample", "event", "end")
"""The recorded streams (one MCAP channel each)."""
BATCH = "samples"
"""The key of sample batches: recorded as their samples, on ``/sample``."""
BATCH_MAX = 256
"""Samples in one batch at most (a publisher's ``batch_samples``; a longer batch is refused)."""
KEY_PREFIX = "ase_hil"

_T_MAX = 1e9  # s; plant time in ns must fit MCAP's uint64 log_time
_ENDPOINT_RE = re.compile(r"^tcp/127\.0\.0\.1:(\d{1,5})$")
_RUN_ID_RE = re.compile(r"^[A-Za-z0-9_.\-]+$")


class TelemetryError(RuntimeError):
    """A telemetry session could not be set up or used (the message says why)."""


# --------------------------------------------------------------------------- config


def check_endpoint(endpoint: str) -> str:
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
    listen_eps = [check_endpoint(e) for e in (listen or [])]
    connect_eps = [check_endpoint(e) for e in (connect or [])]
    cfg = zenoh.Config()
    cfg.insert_json5("mode", json.dumps(mode))
    cfg.insert_json5("scouting/multicast/enabled", "false")
    cfg.insert_json5("scouting/gossip/enabled", "false")
    cfg.insert_json5("listen/endpoints", json.dumps(listen_eps))
    cfg.insert_json5("connect/endpoints", json.dumps(connect_eps))
    # no shared memory: the telemetry is TCP on loopback and never allocates in SHM, and
    # with it on a session starts its SHM watchdog threads and another runtime worker when
    # the first large message (a sample batch) goes out, after the plant has placed its
    # threads (hil run --pin-loop: they then ran on the loop's CPU; test_cpu_pinning)
    cfg.insert_json5("transport/shared_memory/enabled", "false")
    return cfg


def free_tcp_port() -> int:
    """A TCP port on 127.0.0.1 that was free a moment ago (the OS picked it)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def tcp_endpoint(port: int) -> str:
    """``tcp/127.0.0.1:<port>``."""
    return check_endpoint(f"tcp/127.0.0.1:{port}")


def check_run_id(run_id: str) -> str:
    if not _RUN_ID_RE.match(run_id):
        raise ValueError(f"run_id must be non-empty and use only [A-Za-z0-9_.-], got {run_id!r}")
    return run_id


def key_expr(run_id: str, kind: str) -> str:
    """Key expression of one telemetry stream: ``ase_hil/<run_id>/<kind>`` (a kind of
    KINDS, or BATCH)."""
    if kind not in KINDS and kind != BATCH:
        raise ValueError(f"unknown telemetry kind {kind!r}")
    return f"{KEY_PREFIX}/{check_run_id(run_id)}/{kind}"


def run_selector(run_id: str) -> str:
    """Key expression matching every stream of a run: ``ase_hil/<run_id>/**``."""
    return f"{KEY_PREFIX}/{check_run_id(run_id)}/**"


# --------------------------------------------------------------------------- JSON


def _jsonable(obj: Any) -> Any:
    """Copy of ``obj`` with numpy scalars/arrays made native and non-finite floats as None."""
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, bool) or obj is None or isinstance(obj, (int, str)):
        return obj
    if isinstance(obj, float):    # numpy's float64 too: made a float (orjson takes no subclass)
        return float(obj) if math.isfinite(obj) else None
    if hasattr(obj, "tolist"):  # numpy scalar or array
        return _jsonable(obj.tolist())
    raise TypeError(
        f"telemetry payload value of type {type(obj).__name__} is not JSON-serialisable"
    )


def encode_payload(payload: Mapping[str, Any]) -> bytes:
    """Strict, compact JSON bytes of a payload (NaN/inf become null).

    orjson, not json: a sample's hundred floats took the standard encoder 28 us (its float
    formatting) and orjson 3 us, in a lockstep loop of a few hundred microseconds a sample
    (issue 20). The same values come back (both write the shortest round-trip form; only
    the spelling of some exponents differs), and orjson writes non-finite floats as null
    itself. A payload it cannot take whole (a numpy scalar, a non-string key) goes through
    `_jsonable` first."""
    try:
        # not OPT_SERIALIZE_NUMPY: it writes a float32 in float32's shortest form (0.1), where
        # the recorded value has always been the float64 it converts to (0.10000000149011612)
        return orjson.dumps(payload)
    except TypeError:
        return orjson.dumps(_jsonable(payload))


def _reject_constant(name: str) -> Any:
    raise ValueError(f"non-standard JSON constant {name}")


def decode_payload(data: bytes) -> dict[str, Any]:
    obj = json.loads(data, parse_constant=_reject_constant)
    if not isinstance(obj, dict):
        raise ValueError(f"payload is a JSON {type(obj).__name__}, not an object")
    return obj


def finite_number(obj: dict[str, Any], key: str) -> float:
    v = obj.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ValueError(f"field {key!r} must be a finite number, got {v!r}")
    return float(v)


def plant_time_of(obj: dict[str, Any]) -> float:
    t = finite_number(obj, "t")
    if not 0.0 <= t <= _T_MAX:
        raise ValueError(f"field 't' (plant time, s) must be in [0, {_T_MAX:g}], got {t!r}")
    return t


def counter_of(obj: dict[str, Any]) -> int:
    v = obj.get("k")
    if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < 2**32:
        raise ValueError(f"field 'k' must be an integer in [0, 2**32), got {v!r}")
    return v


def encode_batch(parts: list[bytes]) -> bytes:
    """A ``samples`` message: each sample's JSON bytes behind its length (4 bytes, LE)."""
    return b"".join(len(p).to_bytes(4, "little") + p for p in parts)


def split_batch(data: bytes) -> list[bytes]:
    """The samples' JSON bytes of a ``samples`` message; ValueError if it is not one (a
    length past the end, an empty part, more than BATCH_MAX parts, nothing)."""
    parts: list[bytes] = []
    i, n = 0, len(data)
    while i < n:
        if n - i < 4:
            raise ValueError(f"sample batch: {n - i} stray bytes at offset {i}")
        size = int.from_bytes(data[i:i + 4], "little")
        if size == 0 or i + 4 + size > n:
            raise ValueError(f"sample batch: a part of {size} bytes at offset {i} of {n}")
        parts.append(data[i + 4:i + 4 + size])
        if len(parts) > BATCH_MAX:
            raise ValueError(f"sample batch: more than {BATCH_MAX} samples")
        i += 4 + size
    if not parts:
        raise ValueError("sample batch: empty")
    return parts


# --------------------------------------------------------------------------- publisher


def message_tag(key: bytes, key_expr: str, data: bytes) -> bytes:
    """HMAC-SHA256 over the key expression and the payload: a tag from one stream or run
    does not verify on another."""
    return hmac.new(key, key_expr.encode() + b"\0" + data, hashlib.sha256).digest()


def _matching(pub: zenoh.Publisher) -> bool:
    # zenoh 1.x returns a MatchingStatus object here (the stub says bool)
    status: Any = pub.matching_status
    return bool(getattr(status, "matching", status))


class TelemetryPublisher:
    """Publishes a run's telemetry to a recorder listening on ``connect_endpoint``.

    The constructor waits up to ``match_timeout_s`` for the recorder's subscription to
    reach this session, so the first samples are not published into the void; it raises
    :class:`TelemetryError` if none arrives (``match_timeout_s=0`` skips the wait).
    ``put`` blocks rather than drops when the link is congested. With ``key`` every
    message is tagged (module docs, Authentication). With ``batch_samples`` > 1 samples go
    out in batches of that many (module docs, Batches).
    """

    def __init__(
        self,
        run_id: str,
        connect_endpoint: str,
        *,
        match_timeout_s: float = 5.0,
        mode: Literal["peer", "client"] = "peer",
        key: bytes | None = None,
        batch_samples: int = 1,
    ) -> None:
        self.run_id = check_run_id(run_id)
        self.endpoint = check_endpoint(connect_endpoint)
        if not 1 <= batch_samples <= BATCH_MAX:
            raise ValueError(f"batch_samples must be in [1, {BATCH_MAX}], got {batch_samples}")
        self.samples_sent = 0
        self._batch = batch_samples
        # the batch held: a sample's encoded bytes (sample), or how to make its payload
        # (sample_later: made and encoded when the batch goes out)
        self._pending: list[bytes | tuple[Callable[..., Mapping[str, Any]], tuple[Any, ...]]] \
            = []
        streams = (*KINDS, BATCH)
        self._keys = {kind: key_expr(run_id, kind) for kind in streams}
        # message_tag's HMAC with the key and the key expression already absorbed, per
        # stream: a message's tag is then a copy and its payload (the same digest)
        self._tag_base = None if key is None else {
            kind: hmac.new(key, self._keys[kind].encode() + b"\0", hashlib.sha256)
            for kind in streams}
        self._closed = False
        try:
            self._session = zenoh.open(zenoh_config(None, [self.endpoint], mode=mode))
        except zenoh.ZError as exc:
            raise TelemetryError(
                f"telemetry publisher cannot connect to {self.endpoint}: {exc}"
            ) from exc
        self._pubs = {
            kind: self._session.declare_publisher(
                self._keys[kind],
                encoding=zenoh.Encoding.APPLICATION_OCTET_STREAM if kind == BATCH
                else zenoh.Encoding.APPLICATION_JSON,
                reliability=zenoh.Reliability.RELIABLE,
                congestion_control=zenoh.CongestionControl.BLOCK,
            )
            for kind in streams if kind != BATCH or batch_samples > 1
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

    def _put(self, kind: str, data: bytes) -> None:
        if self._closed:
            raise TelemetryError(f"telemetry publisher of run {self.run_id!r} is closed")
        if self._tag_base is None:
            self._pubs[kind].put(data)
        else:
            mac = self._tag_base[kind].copy()
            mac.update(data)
            self._pubs[kind].put(data, attachment=mac.digest())

    def sample(self, payload: Mapping[str, Any]) -> None:
        """Publish one plant-step sample (see the module docs for its fields), or add it
        to the batch (published when full)."""
        data = encode_payload(payload)
        if self._batch == 1:
            self._put("sample", data)
        else:
            if self._closed:
                raise TelemetryError(f"telemetry publisher of run {self.run_id!r} is closed")
            self._pending.append(data)
            if len(self._pending) >= self._batch:
                self.flush()
        self.samples_sent += 1

    def sample_later(self, make: Callable[..., Mapping[str, Any]], args: tuple[Any, ...]
                     ) -> None:
        """sample(make(*args)), with the payload made when the batch goes out (at once when
        unbatched): a lockstep loop builds and encodes its batch's samples together, with
        warm caches, instead of one each between the controller's turns (issue 20). `args`
        must not change until then (the caller passes copies of what it will change)."""
        if self._batch == 1:
            self.sample(make(*args))
            return
        if self._closed:
            raise TelemetryError(f"telemetry publisher of run {self.run_id!r} is closed")
        self._pending.append((make, args))
        if len(self._pending) >= self._batch:
            self.flush()
        self.samples_sent += 1

    def flush(self) -> None:
        """Publish the batch of samples held (if any)."""
        if self._pending:
            parts = [p if isinstance(p, bytes) else encode_payload(p[0](*p[1]))
                     for p in self._pending]
            self._pending = []
            self._put(BATCH, encode_batch(parts))

    def event(self, payload: Mapping[str, Any]) -> None:
        """Publish one event ``{"k", "t", "kind", "detail"}`` (after the samples held)."""
        self.flush()
        self._put("event", encode_payload(payload))

    def end(self, payload: Mapping[str, Any]) -> None:
        """Publish the end message; ``samples`` defaults to the number of samples sent."""
        self.flush()
        body = dict(payload)
        body.setdefault("samples", self.samples_sent)
        self._put("end", encode_payload(body))

    def close(self) -> None:
        """Publish the samples held, then close the session (idempotent)."""
        if self._closed:
            return
        held = len(self._pending)
        try:
            self.flush()
        except Exception as exc:      # closing must finish (the session); the loss is logged
            log.error("telemetry publisher of run %s: %d samples not published at close: %s",
                      self.run_id, held, exc)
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


# --------------------------------------------------------------------------- schemas

_NUM = {"type": ["number", "null"]}
_INT = {"type": "integer"}
_INT_OR_NULL = {"type": ["integer", "null"]}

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
                    # block 5's pick (ase_wire.names.PICK_FIELDS): null before the first status
                    "pick_source": _INT_OR_NULL,
                    "pick_distance": _NUM,
                    "nearest_case_id": _INT_OR_NULL,
                    "nearest_distance": _NUM,
                    "runner_up_case_id": _INT_OR_NULL,
                    "runner_up_distance": _NUM,
                },
            },
            "link": {
                "type": "object",
                "properties": {
                    "cmd_fresh": {"type": "boolean"},
                    "cmd_latency_us": _NUM,
                    "wake_err_us": {**_NUM, "description": "realtime: how late the plant's "
                                    "tick began, us (null in lockstep)"},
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



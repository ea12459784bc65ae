"""The rig's telemetry recorder: every message of one run into an MCAP file, and its reader.

The streams, payloads and schemas are the wire's (ase_wire/telemetry.py); this module
subscribes to a run's streams on a loopback Zenoh endpoint it listens on, validates and
counts what arrives and writes it to ``recording.mcap``. A batch of samples (the ``samples``
key: a lockstep plant's) is authenticated whole and recorded sample by sample on ``/sample``,
each with its own bytes, as if it had come alone; a batch whose framing does not hold is
counted invalid and kept on ``/invalid``.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import IO, Any, Literal

import zenoh
from mcap.reader import make_reader
from mcap.records import Channel, Message
from mcap.stream_reader import StreamReader
from mcap.writer import Writer

from ase_wire.telemetry import (
    BATCH,
    KEY_PREFIX,
    KINDS,
    SCHEMAS,
    TelemetryError,
    check_endpoint,
    check_run_id,
    counter_of,
    decode_payload,
    message_tag,
    plant_time_of,
    run_selector,
    split_batch,
    zenoh_config,
)

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RecorderStats:
    """Counters of a recording.

    ``missing`` counts sample counters ``k`` never received in ``[base, last]`` where
    ``base`` is ``first_k`` (0 unless configured; with ``None`` the lowest k received)
    and ``last`` is the highest k received, or ``base + end.samples - 1`` if the end
    message says more samples were sent.  ``gaps`` lists those as inclusive ranges.
    A late sample fills its gap (and counts in ``out_of_order``); a repeated k counts
    in ``duplicates`` and not again in ``samples``, and in ``conflicts`` too when its bytes
    differ from the first copy's (the record of that sample cannot be trusted: the runner
    fails the run). ``unauthenticated`` counts messages refused for a missing or wrong tag
    (a recorder given the run's key); they are kept on ``/invalid``, not recorded.
    """

    samples: int
    events: int
    duplicates: int
    conflicts: int
    unauthenticated: int
    out_of_order: int
    missing: int
    gaps: tuple[tuple[int, int], ...]
    invalid: int
    end_received: bool
    last_k: int | None
    write_errors: tuple[str, ...]

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


_RAW_KEEP = 4096
# Messages Zenoh holds for the writer before it pushes back on the publisher: 16 s of
# samples at 1 kHz (a lockstep run's pace), about 16 MB, for a disk that stalls a moment.
_QUEUE_CAPACITY = 16384


class TelemetryRecorder:
    """Records every telemetry message of one run into an MCAP file.

    Thread model: Zenoh queues each message in a FIFO channel of its own (Rust: no Python
    and no GIL on the receiving side; a Python callback there had to take the GIL from the
    writer thread before Zenoh could deliver the next message, and a stalled receiver holds
    up the publisher, whose congestion control is BLOCK).  The channel holds _QUEUE_CAPACITY
    messages; beyond that it blocks, and so does the publisher, so nothing is dropped.  One
    writer thread takes the messages, stamps the receive wall time, owns the MCAP writer: it
    validates, writes,
    updates counters (under ``_lock`` so :meth:`stats` can read them from any thread) and
    flushes the file whenever the channel runs dry.  The first MCAP write
    error stops writing (counting goes on) so what was written stays a valid prefix;
    :meth:`close` always finishes the file.

    ``sink`` (the live view) is called with each recorded message after it is written, on
    the writer thread; it must not block (hil/live.py only queues).

    Channels ``/sample``, ``/event``, ``/end`` (and ``/invalid`` for malformed input),
    JSON message encoding with a jsonschema schema each; ``log_time`` = plant time
    ``t`` in ns, ``publish_time`` = receive wall time in ns (when the writer took the
    message from the channel), ``sequence`` = ``k``.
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
        key: bytes | None = None,
        sink: Callable[[str, int, bytes, dict[str, Any]], None] | None = None,
    ) -> None:
        self.run_id = check_run_id(run_id)
        self._key = key
        self._sink = sink      # e.g. the live view (hil/live.py): each recorded message
        self.endpoint = check_endpoint(listen_endpoint)
        self.path = Path(mcap_path)
        self._first_k = first_k
        self._lock = threading.Lock()
        self._end_event = threading.Event()
        self._end: dict[str, Any] | None = None
        self._seen: dict[int, bytes] = {}    # k -> digest of its first copy
        self._max_k: int | None = None
        self._events = 0
        self._dups = 0
        self._conflicts = 0
        self._unauth = 0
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
        self._thread: threading.Thread | None = None
        try:
            self._session = zenoh.open(zenoh_config([self.endpoint], None, mode=mode))
            self._subscriber = self._session.declare_subscriber(
                run_selector(run_id), zenoh.handlers.FifoChannel(_QUEUE_CAPACITY)
            )
        except Exception as exc:
            self.close()
            raise TelemetryError(
                f"telemetry recorder cannot listen on {self.endpoint}: {exc}"
            ) from exc
        # the writer waits on the handler, not on the subscriber: close() undeclares the
        # subscriber while the writer is blocked in recv() (the same object would be borrowed)
        self._thread = threading.Thread(
            target=self._run_writer, args=(self._subscriber.handler,),
            name=f"mcap-writer-{run_id}", daemon=True
        )
        self._thread.start()

    def _run_writer(self, channel: Any) -> None:
        """Until the channel is closed (close() undeclares the subscriber) and drained."""
        while True:
            try:        # either raises ZError once the channel is closed and empty
                sample = channel.try_recv()
                if sample is None:
                    self._flush()
                    sample = channel.recv()          # blocks without the GIL
            except zenoh.ZError:                     # closed, and everything in it taken
                return
            key = str(sample.key_expr)
            try:
                att = sample.attachment
                self._handle(time.time_ns(), key, sample.payload.to_bytes(),
                             None if att is None else att.to_bytes())
            except Exception as exc:  # a bug here must not stop the recording
                log.exception("telemetry recorder: message on %s not handled", key)
                with self._lock:
                    self._write_errors.append(f"handling {key}: {type(exc).__name__}: {exc}")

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

    def _handle(self, recv_ns: int, key: str, data: bytes, tag: bytes | None = None) -> None:
        prefix = f"{KEY_PREFIX}/{self.run_id}/"
        kind = key[len(prefix) :] if key.startswith(prefix) else ""
        if self._key is not None and (
                tag is None or not hmac.compare_digest(tag, message_tag(self._key, key, data))):
            with self._lock:
                self._unauth += 1
            self._keep_invalid(recv_ns, key, data, "unauthenticated: " + (
                "no tag" if tag is None else "the tag does not verify"))
            return
        if kind == BATCH:
            # the batch's tag covers its samples: each is then recorded as if it came alone
            try:
                parts = split_batch(data)
            except ValueError as exc:
                with self._lock:
                    self._invalid += 1
                self._keep_invalid(recv_ns, key, data, str(exc))
                return
            for part in parts:
                self._record(recv_ns, prefix + "sample", "sample", part)
            return
        self._record(recv_ns, key, kind, data)

    def _record(self, recv_ns: int, key: str, kind: str, data: bytes) -> None:
        """Validate, count and write one authenticated message of stream `kind`."""
        try:
            if kind not in KINDS:
                raise ValueError(f"unknown telemetry key {key!r}")
            obj = decode_payload(data)
            t = plant_time_of(obj)
            k = counter_of(obj) if kind == "sample" else 0
        except (ValueError, RecursionError) as exc:  # UnicodeDecodeError is a ValueError
            with self._lock:
                self._invalid += 1
            self._keep_invalid(recv_ns, key, data, str(exc))
            return
        log_ns = max(0, round(t * 1e9))
        self._last_log_ns = log_ns
        self._write(f"/{kind}", log_ns, recv_ns, data, k)
        if self._sink is not None:
            self._sink(f"/{kind}", log_ns, data, obj)
        with self._lock:
            if kind == "sample":
                self._count_sample(k, data)
            elif kind == "event":
                self._events += 1
            elif self._end is None:
                self._end = obj
                self._end_event.set()

    def _keep_invalid(self, recv_ns: int, key: str, data: bytes, why: str) -> None:
        """What is not recorded is still kept, on /invalid, with the reason."""
        raw = data[:_RAW_KEEP].decode("utf-8", errors="replace")
        body = json.dumps({"key": key, "error": why, "raw": raw}).encode()
        self._write("/invalid", self._last_log_ns, recv_ns, body)

    def _count_sample(self, k: int, data: bytes) -> None:
        digest = hashlib.sha256(data).digest()
        first = self._seen.get(k)
        if first is not None:
            self._dups += 1
            if first != digest:
                self._conflicts += 1
            return
        if self._max_k is not None and k < self._max_k:
            self._ooo += 1
        self._seen[k] = digest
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
                conflicts=self._conflicts,
                unauthenticated=self._unauth,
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
        hung = False
        if self._thread is not None:  # it ends once it has taken what the channel held
            self._thread.join(timeout=30.0)
            hung = self._thread.is_alive()
        if hung:  # writer stuck (e.g. a hung disk): leave what it wrote alone
            self._fail("writer thread did not stop within 30 s; MCAP summary not written")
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

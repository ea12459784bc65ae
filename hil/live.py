"""`hil run --live [PORT]`: a run's telemetry served live as a Foxglove WebSocket server.

Foxglove (or any client of its WebSocket protocol, subprotocol ``foxglove.sdk.v1``) connects
to ``ws://127.0.0.1:PORT`` and plots the wing-tip accelerations, the surfaces and the
controller's mode as the plant flies. The server is foxglove-sdk's, on loopback only.

What is served is what the recorder records, message for message (the recorder forwards each
message it has validated and authenticated, after writing it): per flight phase
(``open_loop`` for the reference run, ``closed_loop``),

======================  ====================================================================
/<phase>/sample         every 80 Hz sample, the recording's bytes (schema ase_hil.Sample)
/<phase>/controller     its controller part: k, t and ``ctrl`` (mode, id_state, case_id, ...)
/<phase>/event          the timeline and the controller's events (ase_hil.Event)
/<phase>/end            the end message (ase_hil.End)
======================  ====================================================================

Log time is plant time (ns), so a lockstep run plots on the same axis as a realtime one.

A slow viewer never slows the run: logging only queues the message for each client, and a
client's queue holds at most ``BACKLOG`` messages (foxglove-sdk drops the oldest beyond it,
about 10 s of samples); the recording is the record, the live view a view.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from typing import Any

import foxglove

from ase_wire.telemetry import SCHEMAS

BACKLOG = 2048
"""Messages queued per client before the oldest are dropped (samples of ~10 s)."""
PHASES = ("open_loop", "closed_loop")


def _controller_schema() -> dict[str, Any]:
    sample = SCHEMAS["/sample"]
    return {"$schema": sample["$schema"], "title": "ase_hil.Controller", "type": "object",
            "properties": {"k": sample["properties"]["k"], "t": sample["properties"]["t"],
                           "ctrl": sample["properties"]["ctrl"]}}


class LiveView:
    """A Foxglove WebSocket server on 127.0.0.1:port (0: any free port, see ``port``)."""

    def __init__(self, port: int = 8765, name: str = "ase-hil") -> None:
        self._ctx = foxglove.Context()
        self._server = foxglove.start_server(name=name, host="127.0.0.1", port=port,
                                             context=self._ctx, message_backlog_size=BACKLOG)
        schemas = {**{t: s for t, s in SCHEMAS.items() if t in ("/sample", "/event", "/end")},
                   "/controller": _controller_schema()}
        self._channels = {
            f"/{phase}{topic}": foxglove.Channel(
                f"/{phase}{topic}", message_encoding="json", context=self._ctx,
                schema=foxglove.Schema(name=str(schema["title"]), encoding="jsonschema",
                                       data=json.dumps(schema).encode()))
            for phase in PHASES for topic, schema in schemas.items()}
        self._lock = threading.Lock()
        self.forwarded = 0
        self.errors = 0

    @property
    def port(self) -> int:
        return int(self._server.port)

    @property
    def url(self) -> str:
        return f"ws://127.0.0.1:{self.port}"

    def sink(self, phase: str) -> Callable[[str, int, bytes, dict[str, Any]], None]:
        """The recorder's sink for one flight phase: (topic, log_ns, data, obj) -> None."""
        if phase not in PHASES:
            raise ValueError(f"phase {phase!r} is not one of {PHASES}")

        def forward(topic: str, log_ns: int, data: bytes, obj: dict[str, Any]) -> None:
            self._forward(phase, topic, log_ns, data, obj)
        return forward

    def _forward(self, phase: str, topic: str, log_ns: int, data: bytes,
                 obj: dict[str, Any]) -> None:
        try:
            self._channels[f"/{phase}{topic}"].log(data, log_time=log_ns)
            if topic == "/sample" and isinstance(obj.get("ctrl"), dict):
                self._channels[f"/{phase}/controller"].log(
                    {"k": obj.get("k"), "t": obj.get("t"), "ctrl": obj["ctrl"]}, log_time=log_ns)
            with self._lock:
                self.forwarded += 1
        except Exception:  # a view's failure must not touch the recording
            with self._lock:
                self.errors += 1

    def close(self) -> None:
        self._server.stop()


__all__ = ["BACKLOG", "PHASES", "LiveView"]

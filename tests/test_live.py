"""`hil run --live`: the run's telemetry as a Foxglove WebSocket server (hil/live.py).

A real run, a real client of the protocol (websockets, subprotocol foxglove.sdk.v1): what
the viewer receives is what the recording holds, and a viewer that never reads does not
stop the run.
"""

from __future__ import annotations

import json
import re
import struct
import subprocess
import threading
import time
from pathlib import Path
from typing import Any

from websockets.sync.client import connect

from hil.recorder import read_mcap

ROOT = Path(__file__).resolve().parents[1]
HIL = ROOT / ".venv" / "bin" / "hil"
SUBPROTOCOL = "foxglove.sdk.v1"


def _advertised(ws: Any, topics: set[str], timeout_s: float = 10.0) -> dict[str, dict]:
    chans: dict[str, dict] = {}
    deadline = time.monotonic() + timeout_s
    while not topics <= chans.keys() and time.monotonic() < deadline:
        msg = ws.recv(timeout=deadline - time.monotonic())
        if isinstance(msg, str):
            doc = json.loads(msg)
            if doc["op"] == "advertise":
                chans.update({c["topic"]: c for c in doc["channels"]})
    assert topics <= chans.keys(), sorted(chans)
    return chans


def test_a_live_viewer_receives_the_recorded_samples_and_a_stuck_one_stops_nothing(
        tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = subprocess.Popen([str(HIL), "run", str(ROOT / "scenarios" / "lco_case2.toml"),
                             "--link", "mavlink", "--no-reference", "--out", str(out),
                             "--live", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    url = None
    for line in proc.stderr:                    # printed before anything flies
        m = re.search(r"live view: (ws://127\.0\.0\.1:\d+)", line)
        if m:
            url = m.group(1)
            break
    assert url is not None, proc.stderr.read()[-2000:]
    rest: list[str] = []
    drain = threading.Thread(target=lambda: rest.extend(proc.stderr), daemon=True)
    drain.start()

    want = {"/closed_loop/sample", "/closed_loop/controller", "/closed_loop/end"}
    with connect(url, subprotocols=[SUBPROTOCOL], open_timeout=10) as viewer, \
            connect(url, subprotocols=[SUBPROTOCOL], open_timeout=10) as stuck:
        chans = _advertised(viewer, want)
        assert json.loads(chans["/closed_loop/sample"]["schema"])["title"] == "ase_hil.Sample"
        assert chans["/closed_loop/sample"]["schemaEncoding"] == "jsonschema"
        subs = {i: chans[t]["id"] for i, t in enumerate(sorted(want))}
        topic_of = {i: t for i, t in enumerate(sorted(want))}
        viewer.send(json.dumps({"op": "subscribe", "subscriptions": [
            {"id": i, "channelId": c} for i, c in subs.items()]}))
        _advertised(stuck, want)
        stuck.send(json.dumps({"op": "subscribe", "subscriptions": [
            {"id": 0, "channelId": chans["/closed_loop/sample"]["id"]}]}))
        # `stuck` never reads again: its queue fills, foxglove-sdk drops its oldest
        got: dict[str, list[tuple[int, bytes]]] = {t: [] for t in want}
        deadline = time.monotonic() + 120
        while not got["/closed_loop/end"] and time.monotonic() < deadline:
            msg = viewer.recv(timeout=deadline - time.monotonic())
            if isinstance(msg, bytes) and msg[0] == 1:        # message data
                _, sub, log_ns = struct.unpack_from("<BIQ", msg)
                got[topic_of[sub]].append((log_ns, msg[13:]))
    assert proc.wait(timeout=120) == 0, "".join(rest)[-3000:]

    samples, _, end = read_mcap(out / "recording.mcap")
    assert len(samples) == 640 and end is not None          # the stuck viewer cost nothing
    recorded = {s["k"]: s for s in samples}
    live = [json.loads(data) for _, data in got["/closed_loop/sample"]]
    # subscribed before the plant's first sample: every one, in order, as recorded
    assert [s["k"] for s in live] == list(range(640))
    assert all(s == recorded[s["k"]] for s in live)
    assert all(log_ns == round(s["t"] * 1e9) for (log_ns, _), s in
               zip(got["/closed_loop/sample"], live, strict=True))
    ctrl = [json.loads(data) for _, data in got["/closed_loop/controller"]]
    assert [c["k"] for c in ctrl] == list(range(640))
    assert all(c["ctrl"] == recorded[c["k"]]["ctrl"] for c in ctrl)
    assert {c["ctrl"]["mode"] for c in ctrl} >= {1, 3}          # armed, then active
    assert json.loads(got["/closed_loop/end"][0][1])["samples"] == 640

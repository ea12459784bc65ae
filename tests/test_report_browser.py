"""The report in a real browser: headless Chromium (Debian's chromium-headless-shell) renders a
run's report.html and a suite's index.html; every image must load and the key-instants table
must be there. Driven over the DevTools protocol (websockets, on loopback); a screenshot of
each page is written beside the run's outputs (report.png, index.png).
"""

from __future__ import annotations

import base64
import itertools
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from websockets.sync.client import ClientConnection, connect

ROOT = Path(__file__).resolve().parents[1]
BASE = (ROOT / "scenarios" / "lco_case1.toml").read_text()
CHROMIUM = shutil.which("chromium-headless-shell") or shutil.which("chromium")
# a browser that talks to nothing but us: no updates, no sync, no first-run network
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-address=127.0.0.1",
         "--remote-debugging-port=0", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--disable-default-apps",
         "--disable-extensions", "--allow-file-access-from-files", "--window-size=1280,2000"]

pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="needs chromium-headless-shell "
                                "(make deps-test installs it)")


class DevTools:
    """A minimal DevTools-protocol client: one page, flat sessions, blocking calls."""

    def __init__(self, ws: ClientConnection) -> None:
        self.ws = ws
        self._ids = itertools.count(1)
        self.events: list[dict[str, Any]] = []

    def call(self, method: str, session: str | None = None, timeout_s: float = 30.0,
             **params: Any) -> dict[str, Any]:
        mid = next(self._ids)
        msg: dict[str, Any] = {"id": mid, "method": method, "params": params}
        if session is not None:
            msg["sessionId"] = session
        self.ws.send(json.dumps(msg))
        deadline = time.monotonic() + timeout_s
        while True:
            doc = json.loads(self.ws.recv(timeout=max(0.01, deadline - time.monotonic())))
            if doc.get("id") == mid:
                if "error" in doc:
                    raise RuntimeError(f"{method}: {doc['error']}")
                return doc.get("result", {})
            self.events.append(doc)

    def wait_event(self, method: str, timeout_s: float = 30.0) -> dict[str, Any]:
        deadline = time.monotonic() + timeout_s
        while True:
            for i, ev in enumerate(self.events):
                if ev.get("method") == method:
                    return self.events.pop(i)
            self.events.append(json.loads(self.ws.recv(
                timeout=max(0.01, deadline - time.monotonic()))))


def _browser(tmp: Path) -> Iterator[DevTools]:
    # its own process group: chromium's zygote and renderers outlive a terminated parent
    proc = subprocess.Popen([str(CHROMIUM), *FLAGS, f"--user-data-dir={tmp}", "about:blank"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    assert proc.stderr is not None
    url = None
    for line in proc.stderr:
        m = re.search(r"DevTools listening on (ws://127\.0\.0\.1:\d+/\S+)", line)
        if m:
            url = m.group(1)
            break
    assert url is not None, "chromium printed no DevTools address"
    threading.Thread(target=lambda: [None for _ in proc.stderr], daemon=True).start()
    try:
        with connect(url, open_timeout=30, max_size=64 * 1024 * 1024) as ws:
            yield DevTools(ws)
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        try:                # whatever of the browser's group is left (it was left running)
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


@pytest.fixture(scope="module")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator[DevTools]:
    yield from _browser(tmp_path_factory.mktemp("chromium"))


@pytest.fixture(scope="module")
def suite_out(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A suite of two runs over MAVLink: lco_case2 as committed (switched on, identified and
    suppressed: its report has key instants) and 3 s of lco_case1."""
    src = tmp_path_factory.mktemp("scn")
    shutil.copy(ROOT / "scenarios" / "lco_case2.toml", src)
    (src / "lco_case1.toml").write_text((ROOT / "scenarios" / "lco_case1.toml").read_text()
                                        .replace("duration_s = 8.0", "duration_s = 3.0"))
    out = tmp_path_factory.mktemp("suite")
    res = subprocess.run([sys.executable, "-m", "hil.suite", str(src), "--link", "mavlink",
                          "--jobs", "2", "--out", str(out), "--force"],
                         capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert res.returncode in (0, 1), res.stdout[-2000:] + res.stderr[-2000:]
    return out


def _render(dt: DevTools, page: Path, shot: Path) -> dict[str, Any]:
    """Open `page`, wait for its load event, and return what the page itself says of its
    images and tables; a full-page screenshot into `shot`."""
    target = dt.call("Target.createTarget", url="about:blank")["targetId"]
    session = dt.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
    dt.call("Page.enable", session)
    dt.call("Page.navigate", session, url=page.as_uri())
    dt.wait_event("Page.loadEventFired")
    probe = """JSON.stringify({
      images: Array.from(document.images).map(i => ({src: i.getAttribute('src'),
               complete: i.complete, width: i.naturalWidth, height: i.naturalHeight})),
      headings: Array.from(document.querySelectorAll('h1,h2,h3')).map(h => h.textContent),
      tables: document.querySelectorAll('table').length,
      links: Array.from(document.querySelectorAll('a[href]')).map(a => a.getAttribute('href')),
      text: document.body.innerText})"""
    got = dt.call("Runtime.evaluate", session, expression=probe, returnByValue=True)
    shot.write_bytes(base64.b64decode(dt.call("Page.captureScreenshot", session, format="png",
                                              captureBeyondViewport=True)["data"]))
    dt.call("Target.closeTarget", targetId=target)
    return json.loads(got["result"]["value"])


def test_a_report_renders_with_every_image_and_its_key_instants(browser: DevTools,
                                                                suite_out: Path) -> None:
    run = suite_out / "lco_case2"
    page = _render(browser, run / "report.html", run / "report.png")
    # every plot the run wrote is on the page (tip accelerations, surfaces, controller)
    assert {i["src"] for i in page["images"]} == \
        {f"plots/{p.name}" for p in (run / "plots").glob("*.png")}, page["images"]
    assert len(page["images"]) >= 3
    broken = [i for i in page["images"] if not (i["complete"] and i["width"] > 100
                                                and i["height"] > 100)]
    assert not broken, broken
    assert any("Key instants" in h for h in page["headings"]), page["headings"]
    instants = page["text"].split("Key instants (plant time)", 1)[1].split("Metrics", 1)[0]
    assert "switch-on" in instants and "suppressed" in instants, instants
    assert page["tables"] >= 4                # expectations, instants, metrics, timing...
    shot = (run / "report.png").read_bytes()
    assert shot[:8] == b"\x89PNG\r\n\x1a\n" and len(shot) > 20_000


def test_a_suites_index_renders_and_links_every_report(browser: DevTools,
                                                       suite_out: Path) -> None:
    page = _render(browser, suite_out / "index.html", suite_out / "index.png")
    assert page["tables"] >= 1
    reports = [h for h in page["links"] if h.endswith("report.html")]
    assert sorted(reports) == ["lco_case1/report.html", "lco_case2/report.html"], page["links"]
    assert all((suite_out / h).is_file() for h in reports)
    assert not [i for i in page["images"] if not (i["complete"] and i["width"] > 0)]

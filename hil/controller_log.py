"""What the controller's log (controller.log, ase_rac's stderr) says about its ground-station
link, for summary.json: the signing counters of its stop line, each refused message as an
event, each parameter it accepted over MAVLink.

ase_rac writes one ``ase_rac: refused WHY msgid=.. sysid=.. compid=.. from=A:P t=.. total=..``
line per message its signing check refused (the first 20, then every 1000th: the counters
have them all), one ``ase_rac: param NAME=VALUE (when)`` line per PARAM_SET it accepted, and
one ``ase_rac: stop reason=.. key=value ...`` line when it stops (one per process: a
restarted controller adds its own; the counters are summed).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from ase_wire.generated import ase_hil_mavlink as mav

LINK_COUNTERS = ("mav_signed_ok", "mav_unsigned", "mav_bad_signature", "mav_replayed",
                 "mav_streams_full", "foreign_sensor", "mav_parse_errors", "param_sets",
                 "param_refused")
"""The stop line's counters summary.json carries under ``controller_link``."""

_REFUSED = re.compile(r"^ase_rac: refused (\w+) msgid=(\d+) sysid=(\d+) compid=(\d+) "
                      r"from=([0-9.]+:\d+) t=([0-9.]+) total=(\d+)")
_PARAM = re.compile(r"^ase_rac: param (\S+)=(\S+) \((.*)\)$")
_STOP = "ase_rac: stop "


def _msg_name(msgid: int) -> str:
    cls = mav.mavlink_map.get(msgid)
    return str(cls.msgname) if cls is not None else f"msgid {msgid}"


def stop_fields(lines: list[str]) -> dict[str, Any] | None:
    """The controller's own account of its run: the ``key=value`` fields of the last line
    ``ase_rac: stop reason=...`` it prints when it ends (port/linux/app.c
    app_print_summary): its counters (stale, late and bad frames, parameter writes), deadline
    misses, wake-up error and step time p50/p99/max in us. Numbers as int or float, ``nan``
    (nothing measured) as None; None without such a line (a killed controller). A restarted
    controller prints one per start: the last is the one that flew to the end; ``starts``
    counts them."""
    lines = [ln for ln in lines if ln.startswith(_STOP)]
    if not lines:
        return None
    out: dict[str, Any] = {"starts": len(lines)}
    for field in lines[-1][len(_STOP):].split():
        key, sep, text = field.partition("=")
        if not sep:
            continue
        try:
            num = float(text)
        except ValueError:
            out[key] = text
            continue
        out[key] = None if num != num else (int(num) if text.lstrip("-").isdigit() else num)
    return out


def read_controller_log(path: Path) -> dict[str, Any]:
    """{"counters": {...} or {} without a stop line, "signing": "on"/"off"/None,
    "refusals": [event, ...], "param_changes": [{name, value, when}, ...],
    "stop": the last stop line's fields (stop_fields) or None}."""
    counters: dict[str, int] = {}
    signing: str | None = None
    refusals: list[dict[str, Any]] = []
    params: list[dict[str, Any]] = []
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError:
        lines = []
    for line in lines:
        m = _REFUSED.match(line)
        if m:
            why, msgid, sysid, compid, src, t, total = m.groups()
            name = _msg_name(int(msgid))
            refusals.append({
                "kind": "mav_refused", "source": "controller", "why": why, "msg": name,
                "msgid": int(msgid), "sysid": int(sysid), "compid": int(compid), "from": src,
                "t_controller_s": float(t), "refused_total": int(total),
                "detail": f"controller refused {why} {name} from sysid {sysid} at {src}"})
            continue
        m = _PARAM.match(line)
        if m:
            try:
                value: float | str = float(m.group(2))
            except ValueError:
                value = m.group(2)
            params.append({"name": m.group(1), "value": value, "when": m.group(3)})
            continue
        if line.startswith(_STOP):
            kv = dict(w.split("=", 1) for w in line[len(_STOP):].split() if "=" in w)
            signing = kv.get("mav_signing", signing)
            for k in LINK_COUNTERS:
                if k in kv:
                    try:
                        counters[k] = counters.get(k, 0) + int(kv[k])
                    except ValueError:
                        pass
    return {"counters": counters, "signing": signing, "refusals": refusals,
            "param_changes": params, "stop": stop_fields(lines)}

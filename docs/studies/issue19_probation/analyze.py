"""Compare a variant's runs (out/LABEL.json) with the nearest-pick baseline (out/base_nearest.json):
how the trial verdict sorts the laws that held a wing from those that grew it."""
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
base = json.loads((HERE / "out/base_nearest.json").read_text())
var = json.loads((HERE / f"out/{sys.argv[1]}.json").read_text())["runs"]
TOL = 0.05
cells = {}
for k, v in var.items():
    b = base.get(k)
    if not v or not b:
        continue
    bad = b["closed_peak_g"] > b["open_peak_g"] + TOL
    good = b["suppressed_in_budget"] and not bad
    cls = "bad" if bad else "good" if good else "other"
    log = v.get("prob_log") or []
    verdict = "untried" if not log else ("fail" if v["prob_refused"] else "pass")
    cells.setdefault((cls, verdict), []).append(k)
    if "-v" in sys.argv and log:
        s = " ".join(f"{d}:{so:+.2f}/{st:+.2f}" for d, so, st in log)
        print(f"{k:24s} {cls:5s} {verdict:7s} base {b['peak_ratio']:5.2f} now {v['peak_ratio']:5.2f} "
              f"sup {v['suppressed_in_budget']!s:5s} {s}")
for key in sorted(cells):
    print(key, len(cells[key]))
worse = sorted(((v["peak_ratio"], k, v["closed_peak_g"] - v["open_peak_g"]) for k, v in var.items()
                if v and v["closed_peak_g"] > v["open_peak_g"] + TOL), reverse=True)
print("beyond tol:", len(worse))
for r, k, d in worse[:60]:
    v = var[k]
    print(f"  {k:24s} {r:5.2f}x +{d:.2f} g design {v['design']:13s} probref {v['prob_refused']} "
          f"div {v['logged_off_diverged']} log {[(a, round(b, 2), round(c, 2)) for a, b, c in v['prob_log']]}")

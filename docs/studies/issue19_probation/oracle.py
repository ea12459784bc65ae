"""An upper bound on any trial verdict: the linear loop's slowest root (out/linear_gain.json, theta
frozen) read exactly at the trial gains. A run passes a stage at gain g if sigma(g) < sigma(0) -
margin; counts how the nearest pick's worse-than-open-loop and suppressed runs would be sorted."""
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
GAINS = (0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)
lin = json.loads((HERE / "out/linear_gain.json").read_text())
flown = {k: v for k, v in lin.items() if not v["refused"]}
print(f"{len(flown)} runs flown (not refused by the gate) under the nearest pick: "
      f"{sum(v['worse'] for v in flown.values())} worse beyond 0.05 g, "
      f"{sum(v['suppressed'] and not v['worse'] for v in flown.values())} suppressed in budget")
print("stages            margin  worse-passed  worse-failed  suppressed-passed  suppressed-failed")
for stages in ((0.1,), (0.2,), (0.3,), (0.5,), (0.2, 0.5), (0.1, 0.3), (0.2, 0.5, 0.7), (1.0,),
               (0.2, 0.5, 1.0)):
    for margin in (0.0, 0.5):
        c = {"wp": 0, "wf": 0, "sp": 0, "sf": 0}
        for v in flown.values():
            s = dict(zip(GAINS, v["sigma"]))
            ok = all(s[g] < s[0.0] - margin for g in stages)
            if v["worse"]:
                c["wp" if ok else "wf"] += 1
            elif v["suppressed"]:
                c["sp" if ok else "sf"] += 1
        print(f"{str(stages):17s} {margin:6.1f}  {c['wp']:12d}  {c['wf']:12d}  {c['sp']:17d}  {c['sf']:17d}")

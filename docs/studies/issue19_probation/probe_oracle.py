"""What a perfect probe of the control path at the critical frequency could tell: for each run
the nearest pick flew (out/base_nearest.json, not refused), the linear loop's critical root (the
open-loop wing's least damped flexible root, tracked along the root locus in loop gain from g = 0
in steps of 0.01) and its first-order damping change d sigma / d g at g = 0 (the sign a probe of
the law-times-path phase at the flutter frequency estimates). Compared with the loop's stability
at full gain and with the flown outcome (worse than open loop beyond 0.05 g / suppressed).

    .venv/bin/python docs/studies/issue19_probation/probe_oracle.py"""
import json
from collections import Counter

import numpy as np
from flown_loop import DT, HERE, FlownLoop, case_keys

res = json.loads((HERE / "out/base_nearest.json").read_text())
keys = case_keys()
tab: Counter = Counter()
out = {}
for rid, v in res.items():
    if not v or v["refused"]:
        continue
    loop = FlownLoop(keys[rid], v["design"])
    roots = loop.roots
    ol = np.linalg.eigvals(loop.ad).astype(complex)
    s_ol = np.log(ol) / DT
    flex = [z for z in s_ol if z.imag / (2 * np.pi) > 2.0]  # flexible modes above 2 Hz
    crit = max(flex, key=lambda z: z.real)
    z = np.exp(crit * DT)
    track = [z]
    for g in np.arange(0.01, 0.101, 0.01):
        r = roots(float(g))
        z = r[np.argmin(np.abs(r - z))]
        track.append(z)
    sig = [float(np.log(abs(x)) / DT) for x in track]
    slope = (sig[1] - sig[0]) / 0.01
    full = float(np.log(np.max(np.abs(roots(1.0)))) / DT)
    worse = v["closed_peak_g"] > v["open_peak_g"] + 0.05
    outcome = "worse" if worse else "suppressed" if v["suppressed_in_budget"] else "neither"
    probe = "probe: damps" if slope < 0 else "probe: drives"
    tab[(outcome, probe, "stable at g=1" if full < 0 else "unstable at g=1")] += 1
    out[rid] = {"crit_hz": crit.imag / 2 / np.pi, "crit_sigma": crit.real, "slope": slope,
                "sigma_g01": sig[-1], "sigma_full": full, "outcome": outcome}
for key in sorted(tab):
    print(key, tab[key])
(HERE / "out/probe_oracle.json").write_text(json.dumps(out, indent=1))

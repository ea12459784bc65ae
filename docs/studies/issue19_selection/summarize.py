"""Summarise offline_campaign --json outputs: worse beyond 0.05 g, max ratio, suppressed
within budget, refused, median suppression time (runs suppressed within budget)."""
import json
import sys
from pathlib import Path

import numpy as np

TOL_G = 0.05


def summary(path: Path) -> dict:
    res = {k: v for k, v in json.loads(path.read_text()).items() if v}
    worse = [(v["peak_ratio"], k) for k, v in res.items()
             if v["closed_peak_g"] - v["open_peak_g"] > TOL_G]
    sup = [v["suppression_time_s"] for v in res.values() if v["suppressed_in_budget"]]
    return {"name": path.stem, "n": len(res), "worse": len(worse),
            "worse_any": sum(v["peak_ratio"] > 1 + 1e-9 for v in res.values()),
            "max_ratio": max(v["peak_ratio"] for v in res.values()),
            "suppressed": len(sup), "refused": sum(v["refused"] for v in res.values()),
            "diverged": sum(v["logged_off_diverged"] for v in res.values()),
            "median_sup": float(np.median(sup)) if sup else None,
            "worst": sorted(worse, reverse=True)[:6]}


if __name__ == "__main__":
    print("| run | wings | worse >0.05 g | worse any | max ratio | suppressed in budget "
          "| refused | logged off diverged | median supp (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    rows = [summary(Path(p)) for p in sys.argv[1:]]
    for s in rows:
        ms = f"{s['median_sup']:.2f}" if s["median_sup"] is not None else "-"
        print(f"| {s['name']} | {s['n']} | {s['worse']} | {s['worse_any']} | "
              f"{s['max_ratio']:.2f} | "
              f"{s['suppressed']} | {s['refused']} | {s['diverged']} | {ms} |")
    for s in rows:
        if s["worst"]:
            print(s["name"], "worst:", ", ".join(f"{k} {r:.2f}" for r, k in s["worst"]))

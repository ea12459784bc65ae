"""Build the design set: the dispersed-wings campaign's dispersions drawn with another seed
(docs/studies/issue19_selection/design_set.toml, seed 7, 4 draws per case), so that the robust gains are designed on
wings independent of the 207 they are measured on. Writes docs/studies/issue19_selection/nb/<case>-d<draw>.json."""
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
from hil.campaign.spec import load_campaign  # noqa: E402

ORDER = sys.argv[1:] or ["lco_case4:0", "damage_case3:0", "lco_case5:0", "damage_case2:0",
                         "lco_case3:0", "lco_case4:1", "damage_case3:1", "lco_case5:1"]
camp = load_campaign(ROOT / "docs/studies/issue19_selection/design_set.toml")
by = {f"{r.base_case}:{r.draw}": r for r in camp.runs}
for r in (by[o] for o in ORDER):
    out = ROOT / f"docs/studies/issue19_selection/nb/{r.base_case}-d{r.draw}.json"
    if out.exists():
        continue
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(r.inputs, f)
    t0 = time.monotonic()
    rc = subprocess.run(["nice", "-n", "10", str(ROOT / ".venv/bin/hil"), "models", "build-case",
                         "--inputs", f.name, "--out", str(out)], cwd=ROOT,
                        capture_output=True, text=True).returncode
    print(f"{r.base_case} d{r.draw} rc {rc} {time.monotonic() - t0:.0f} s {r.dispersed}",
          flush=True)

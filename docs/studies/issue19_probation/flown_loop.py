"""The flown law's linear loop on a campaign wing (theta frozen at theta0), shared by
linear_gain.py and probe_oracle.py: the wing's case file from the case cache, its design from the
committed table, rac.design_lq's loop, and its closed-loop roots with the plant's input scaled
by a loop gain g (the law's own states fed its unscaled command: the probation's trial)."""
import csv
import dataclasses
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))
from ase_wire.names import DT  # noqa: E402  (DT: also for the scripts that import it from here)
from plant_server.case import load_case_ref  # noqa: E402
from rac import design as dsg  # noqa: E402
from rac import design_lq  # noqa: E402

CACHE = ROOT / "build" / "case-cache"     # where `hil campaign` built the wings
RUNS = ROOT / "docs" / "campaigns" / "dispersed_wings" / "runs.csv"


def case_keys() -> dict[str, str]:
    """run_id -> the wing's case key, from the committed campaign table."""
    with RUNS.open() as fh:
        return {r["run_id"]: r["case_key"] for r in csv.DictReader(fh)}


class FlownLoop:
    """One run's law on its wing: ad (the open-loop wing), roots(g), sigma(z)."""

    def __init__(self, case_key: str, design: str, cache: Path = CACHE) -> None:
        case = load_case_ref(str(sorted(cache.glob(f"{case_key}*.json"))[0]))
        d = json.loads((ROOT / dsg.DESIGN_JSON).read_text())["cases"][design]
        self.k = np.hstack([np.array(d["K1"]), np.array(d["K2"])])
        fcs = not int(case.flight.get("n_rigid", 0))
        self.ad, bd, cd = design_lq.design_model(case, DT, 0.0, fcs)
        self.lp = design_lq.loop(self.ad, bd, cd, np.array(d["theta0"]), np.array(d["L0"]),
                                 d["p"], d["m"], d["q"])
        self.n = self.ad.shape[0]

    def roots(self, g: float) -> Any:
        """The closed loop's discrete roots with the plant's input scaled by g."""
        bu = self.lp.bu.copy()
        bu[:self.n] *= g
        return np.linalg.eigvals(design_lq.closed(dataclasses.replace(self.lp, bu=bu), self.k)[0])

    @staticmethod
    def sigma(z: Any) -> Any:
        """A discrete root's growth rate (1/s)."""
        return np.log(np.abs(z)) / DT

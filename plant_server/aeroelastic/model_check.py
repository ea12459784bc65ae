"""Whether a freshly built model-database case is the committed one (`hil models build --check`).

The database is rebuilt from the pipeline's sources deterministically, but not bit for bit
on every machine: another CPU or BLAS changes the last of the ten significant digits the JSON
carries (measured: 1e-9 to 1e-8 relative between this project's machines). So the check
compares the two documents' structure exactly (keys, lengths, strings such as the source
digest, integers, booleans) and their numbers within a tolerance:

    |a - b| <= RTOL * max(|a|, |b|) + FLOOR * scale

where scale is the largest magnitude in the array the number belongs to (a state-space matrix,
a mode shape: any list of numbers only), or, for a number outside an array, its own magnitude
but at least 1.
* RTOL (1e-6) is a hundred times the largest rounding seen between machines on the numbers
  that matter, and far below what a change of a physical input (a stiffness, a lag, a store)
  moves.
* FLOOR (1e-7 of the array's largest entry) is where the pipeline's arithmetic leaves noise
  in entries that are zero by physics: lco_rbf's flexible rows of the bank-angle column (a
  rigid roll has no stiffness) are -1.4e-4 on one machine and exactly 0 on the next, 3.7e-9
  of that matrix's 3.7e4. An entry that small moves no root of the model measurably (a
  3.7e-3 change of a 3.7e4 stiffness moves its 30 Hz root by 1e-5 rad/s), so for entries
  far below their array's largest the floor, not their own size, sets the tolerance; a
  coupling term of 5e-6 of the largest, like lco_case1's a[3][4], is still compared to 2 %
  of itself.
* The floor of at least 1e-7 absolute for a number outside an array is for the provenance's
  small dimensionless numbers: relative errors of the reduction and of the fit (8e-5 to 8e-3)
  and damping ratios (1e-3). They are differences of large numbers (speed_error is
  v7 / v40 - 1), so a machine's rounding of v7 moves them absolutely, by about 1e-9, which
  is 1e-5 of the smallest of them. The other numbers outside arrays below 1 are fitted lags
  (reduced frequencies), small growth rates (1/s) or inputs copied from the configuration;
  above 1 (speeds, frequencies, masses) RTOL rules.
* An integer is compared exactly, and an integer against a float is a change of type (a
  count such as n_modes that became a float would break its loaders).
The check reports the largest difference it let through as a fraction of its tolerance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

RTOL = 1e-6
FLOOR = 1e-7
TOP = "(top)"   # the path of the document itself


@dataclass(frozen=True)
class Difference:
    path: str      # where, e.g. "state_space.a[3][4]"
    what: str      # "value", "keys", "length", "type"
    committed: Any
    fresh: Any
    relative: float | None = None   # for numbers: |a - b| / max(|a|, |b|)

    def __str__(self) -> str:
        if self.what == "value" and self.relative is not None:
            return (f"{self.path}: {self.committed!r} committed, {self.fresh!r} fresh "
                    f"({self.relative:.1e} relative)")
        if self.what == "keys":
            return (f"{self.path}: keys only in the committed case {self.committed}, only in "
                    f"the fresh one {self.fresh}")
        what = {"length": "lengths", "type": "types", "value": "values"}[self.what]
        return f"{self.path}: {what} differ ({self.committed!r} committed, {self.fresh!r} fresh)"


def summary(diffs: list[Difference], first: int = 3) -> str:
    """How many differences, and the first few with their paths, for a one-line report."""
    return f"{len(diffs)} difference(s), first: " + "; ".join(str(d) for d in diffs[:first])


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _numeric_scale(x: Any) -> float | None:
    """The largest finite magnitude in a (nested) list of numbers; None when it holds anything
    else."""
    if _is_number(x):
        return abs(float(x)) if math.isfinite(float(x)) else 0.0
    if isinstance(x, list) and x:
        scales = [_numeric_scale(v) for v in x]
        if all(s is not None for s in scales):
            return max(s for s in scales if s is not None)
    return None


def compare(committed: Any, fresh: Any, path: str = "", scale: float | None = None
            ) -> tuple[list[Difference], float]:
    """Differences between two JSON documents (see the module docstring), and the largest
    difference, as a fraction of its tolerance, among the numbers found equal."""
    diffs: list[Difference] = []
    worst = 0.0
    if isinstance(committed, dict) and isinstance(fresh, dict):
        if set(committed) != set(fresh):
            return [Difference(path or TOP, "keys", sorted(set(committed) - set(fresh)),
                               sorted(set(fresh) - set(committed)))], worst
        for key in committed:
            d, w = compare(committed[key], fresh[key], f"{path}.{key}" if path else key)
            diffs += d
            worst = max(worst, w)
        return diffs, worst
    if isinstance(committed, list) and isinstance(fresh, list):
        if len(committed) != len(fresh):
            return [Difference(path or TOP, "length", len(committed), len(fresh))], worst
        if scale is None:
            sa, sb = _numeric_scale(committed), _numeric_scale(fresh)
            scale = max(sa, sb) if sa is not None and sb is not None else None
        for i, (a, b) in enumerate(zip(committed, fresh, strict=True)):
            d, w = compare(a, b, f"{path}[{i}]", scale)
            diffs += d
            worst = max(worst, w)
        return diffs, worst
    if _is_number(committed) and _is_number(fresh):
        if isinstance(committed, int) != isinstance(fresh, int):
            return [Difference(path or TOP, "type", type(committed).__name__,
                               type(fresh).__name__)], worst
        if isinstance(committed, int):
            if committed != fresh:
                diffs.append(Difference(path or TOP, "value", committed, fresh, None))
            return diffs, worst
        a, b = float(committed), float(fresh)
        if not (math.isfinite(a) and math.isfinite(b)):
            # NaN or an infinity is equal only to itself (a tolerance would let it through)
            if not (a == b or (math.isnan(a) and math.isnan(b))):
                diffs.append(Difference(path or TOP, "value", committed, fresh))
            return diffs, worst
        big = max(abs(a), abs(b))
        tol = RTOL * big + FLOOR * (max(big, 1.0) if scale is None else scale)
        if abs(a - b) > tol:
            diffs.append(Difference(path or TOP, "value", committed, fresh, abs(a - b) / big))
            return diffs, worst
        return diffs, abs(a - b) / tol if tol > 0 else 0.0
    if type(committed) is not type(fresh):
        return [Difference(path or TOP, "type", type(committed).__name__,
                           type(fresh).__name__)], worst
    if committed != fresh:
        diffs.append(Difference(path or TOP, "value", committed, fresh))
    return diffs, worst

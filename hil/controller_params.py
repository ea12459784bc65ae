"""The controller's parameter table as `ase_rac --param` takes it, for the scenario checker.

A scenario's ``[controller] params`` become ``ase_rac --param NAME=VALUE``; ase_rac refuses a
bad one, but the rig only learnt of it when the engage timed out (12 s). The checker refuses
it at load with the file, line and parameter instead. The table is
firmware_c/src/link/param_table.c (names, aliases, kinds, ranges; docs/linux_port.md section
4), with rac_params_check's cross-field rules; tests/test_bad_input.py checks it against
that source, so a parameter added there and not here fails a test, not a run.

Names: the MAVLink parameter id is the upper-case form (OSC_G; the MAVLink ecosystem's
convention: ArduPilot, PX4, MAVProxy), at most 16 characters; wherever a human types one
(scenario files and the campaigns that fly them, ``hil run --param``, ``ase_rac --param``, a
ground station's ``param set``) it is matched without regard to case, so ``osc_g = 0.3`` in
a scenario is OSC_G on the wire.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Literal

Kind = Literal["real", "integer", "flag", "read-only"]
When = Literal["now", "switch-on", "disengaged", "read-only"]
"""When a change made while the controller runs takes effect (param_table.h's prm_when;
docs/linux_port.md section 3)."""

TIP_G_MAX = 32.767          # the wing-tip accelerometers' wire range (contracts/ase_hil.dbc)
BIG = 1e6                   # the table's sanity bound of the unbounded weights
DT = 1.0 / 80.0
GROWTH_WINDOW_MAX_S = 80 * DT - 0.25   # block 8's 1 s history less its 0.25 s peak window


@dataclass(frozen=True)
class Param:
    name: str
    kind: Kind
    lo: float = 0.0
    hi: float = 1.0
    lo_open: bool = False
    hi_open: bool = False
    default: float = 0.0
    alias: str | None = None
    when: When = "now"

    def range_text(self) -> str:
        left, right = "(" if self.lo_open else "[", ")" if self.hi_open else "]"
        return f"{left}{self.lo:g}, {self.hi:g}{right}"

    def problem(self, value: float) -> str | None:
        """Why ase_rac would refuse `value` for this parameter, or None."""
        if self.kind == "read-only":
            return f"{self.name} is read-only"
        if self.kind == "flag" and value not in (0.0, 1.0):
            return f"{self.name} = {value:g}: 0 or 1"
        if self.kind == "integer" and value != int(value):
            return f"{self.name} = {value:g}: an integer in {self.range_text()}"
        above = value > self.lo if self.lo_open else value >= self.lo
        below = value < self.hi if self.hi_open else value <= self.hi
        if not (above and below):
            return f"{self.name} = {value:g} is outside {self.range_text()}"
        return None


def _real(name: str, lo: float, lo_open: bool, hi: float, hi_open: bool,
          default: float, when: When = "now") -> Param:
    return Param(name, "real", lo, hi, lo_open, hi_open, default, when=when)


def _integer(name: str, lo: float, hi: float, default: float, alias: str | None = None,
             when: When = "switch-on") -> Param:
    return Param(name, "integer", lo, hi, default=default, alias=alias, when=when)


def _flag(name: str, default: float, alias: str | None = None) -> Param:
    return Param(name, "flag", 0.0, 1.0, default=default, alias=alias, when="switch-on")


OPEN, SHUT = True, False
TABLE: tuple[Param, ...] = (
    _real("KAPPA", 0.0, OPEN, 1.0, OPEN, 0.3, when="switch-on"),
    _integer("WINDOW", 4, 32, 32, when="disengaged"),
    _real("MPE_LAMBDA", 0.0, SHUT, BIG, SHUT, 1000.0, when="switch-on"),
    _real("Q_WEIGHT", 0.0, OPEN, BIG, SHUT, 1.0, when="switch-on"),
    _real("R_WEIGHT", 0.0, OPEN, BIG, SHUT, 1.0, when="switch-on"),
    _real("SWITCH_ON_G", 0.0, OPEN, TIP_G_MAX, SHUT, 1.5),
    _real("OSC_G", 0.0, OPEN, TIP_G_MAX, SHUT, 0.2),
    _real("GROWTH_RATIO", 1.0, OPEN, 100.0, SHUT, 1.2),
    _real("GROWTH_WINDOW_S", DT, SHUT, GROWTH_WINDOW_MAX_S, SHUT, 0.5),
    _real("OSC_HOLD_S", 0.0, OPEN, 60.0, SHUT, 1.0),
    _real("LOGOFF_G", 0.0, SHUT, TIP_G_MAX, SHUT, 0.05),
    _real("LOGOFF_TIME_S", 0.0, OPEN, 600.0, SHUT, 2.0),
    _real("U_LIMIT_AIL_DEG", 0.0, OPEN, 30.0, SHUT, 25.0),
    _real("U_LIMIT_TEF_DEG", 0.0, OPEN, 30.0, SHUT, 20.0),
    _real("U_LIMIT_ILEF_DEG", 0.0, OPEN, 30.0, SHUT, 10.0),
    _real("U_LIMIT_OLEF_DEG", 0.0, OPEN, 30.0, SHUT, 10.0),
    _flag("GUARD_REGULARISE", 1),
    _flag("GUARD_TRUST", 1, alias="guard_bound_adaptation"),
    _real("THETA_TRUST", 0.0, OPEN, 10.0, SHUT, 0.2, when="switch-on"),
    _flag("GUARD_INPUT_REF", 1, alias="guard_input_reference"),
    _real("FADE_TIME_S", 0.0, OPEN, 10.0, SHUT, 0.25),
    _flag("GUARD_DIVERGENCE", 1),
    _real("DIVERGE_RATIO", 1.0, OPEN, 100.0, SHUT, 2.0),
    _real("DIVERGE_GRACE_S", 0.0, SHUT, 60.0, SHUT, 0.5),
    _integer("STFA_WINDOW", 4, 64, 40, when="disengaged"),
    _integer("SELECT_MIN_SAMP", 4, 64, 16, alias="select_min_samples"),
    _real("SELECT_THRESHOLD", 0.0, SHUT, BIG, SHUT, 10.0),
    _flag("MPE_QR", 0),
    _flag("GUARD_MODEL_GATE", 1),
    _real("GATE_MAX_ERROR", 0.0, OPEN, 1.0, SHUT, 0.1, when="switch-on"),
    _integer("GATE_MIN_SAMPLES", 4, 32, 16),
    _flag("GATE_REPICK", 0),
    _flag("GATE_NEED_PICK", 1),
    _integer("GATE_PICK_BEST", 0, 2, 1),
    _real("GATE_PICK_MARGIN", 0.0, SHUT, 1.0, SHUT, 0.3, when="switch-on"),
    _real("GATE_PICK_ERROR", 0.0, SHUT, 1.0, SHUT, 0.05, when="switch-on"),
    _flag("GUARD_GROSS", 1),
    _real("GROSS_RATIO", 1.0, OPEN, 100.0, SHUT, 3.0),
    _integer("SOFT_START_N", 0, 80, 4),
    _real("SOFT_START_FROM", 0.0, SHUT, 1.0, SHUT, 0.5, when="switch-on"),
    Param("DT", "read-only", DT, DT, default=DT, when="read-only"),
)
# `u_limit_deg` sets the four surface limits at once (as ase_rac takes it)
ALL_SURFACES = Param("U_LIMIT_DEG", "real", 0.0, 30.0, True, False, 25.0)
# by the upper-case form: names are matched without regard to case (ase_rac's prm_index)
_BY_NAME = {n.upper(): p for p in (*TABLE, ALL_SURFACES) for n in (p.name, p.alias)
            if n is not None}
# the two read-only entries the Linux port adds after the table (port/linux/app.c)
PORT_EXTRA: tuple[str, ...] = ("HIST_Q", "PRM_PENDING")


def canonical(name: str) -> str:
    """The case-insensitive form a name is matched in (ASCII upper case, as ase_rac's)."""
    return "".join(chr(ord(c) - 32) if "a" <= c <= "z" else c for c in name)


def lookup(name: str) -> Param | None:
    """The entry of a name or alias in any case (osc_g, OSC_G), or None."""
    return _BY_NAME.get(canonical(name))


def _values(params: Mapping[str, float]) -> dict[str, float]:
    """Every parameter's value with `params` set over the defaults (by table name)."""
    out = {p.name: p.default for p in TABLE}
    for name, value in params.items():
        p = lookup(name)
        if p is ALL_SURFACES:
            out.update({q.name: value for q in TABLE if q.name.startswith("U_LIMIT_")})
        elif p is not None:
            out[p.name] = value
    return out


# rac_params_check's rules between parameters (the table's own ranges are per parameter)
CROSS_RULES: tuple[tuple[str, str], ...] = (("OSC_G", "SWITCH_ON_G"),
                                            ("SELECT_MIN_SAMP", "STFA_WINDOW"))
"""(a, b): a <= b."""


def problems(params: Mapping[str, float]) -> Iterator[tuple[str, str]]:
    """(parameter as written, why ase_rac would refuse it) for each bad one."""
    for name, value in params.items():
        p = lookup(name)
        if p is None:
            near = difflib.get_close_matches(canonical(name), list(_BY_NAME), n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            yield name, (f"no controller parameter {name!r}{hint}; the table is in "
                         "docs/linux_port.md section 4")
            continue
        why = p.problem(value)
        if why is not None:
            yield name, why
    values = _values(params)
    written = {}                     # table name -> the name the scenario wrote
    for name in params:
        p = lookup(name)
        if p is not None:
            if p.name in written:    # osc_g and OSC_G (or a name and its alias): which one?
                yield name, (f"{p.name} is written twice ({written[p.name]!r} and {name!r}: "
                             "names are matched in any case, aliases included)")
            written[p.name] = name
    for a, b in CROSS_RULES:
        if values[a] > values[b] and (a in written or b in written):
            yield written.get(a, written.get(b, a)), (
                f"{a} = {values[a]:g} is above {b} = {values[b]:g} (ase_rac's "
                f"rac_params_check: {a} <= {b})")

"""Offline controller design step (report block 4): per database case, the identified-form
parameters theta0 = [alpha0, CB0, -alpha0 P0], the estimator gain L0, and the gains K1, K2 of
the desired model u* = -K1 Y - K2 W (eq 2.23).

- theta0: a ridge-regularised least-squares fit of the identified form on the exact design
  model (`arx_fit`). Unregularised, the q = 4 fit of a 15-state plant has near-cancelling
  coefficients (||alpha0|| up to 62, lco_case3), and a 1 % change of alpha, which MPE makes
  on closed-loop data, destabilised the loop (measured); a relative ridge of 1e-5 keeps
  ||alpha0|| below 8 for a one-step fit error of at most 1.4 % (lco_case5 has its own,
  0.1x: ||alpha0|| 14.6, fit 1.5 %).
- K1, K2: the discounted LQ design on the full-order design model under the on-line law
  (rac/design_lq.py). The report's LQR on the I/O-history model (`io_design`, kept for the
  estimator gain and for lco_rbf, whose rigid-body heading mode no discount can meet) was slow
  or unstable on the full plant for five of the eight cases (docs/controller_design.md).
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import control
import numpy as np
from numpy.typing import NDArray

from ase_wire.names import DT
from plant_server.case import available_cases, load_case
from rac import design_lq
from rac.reference import Design, io_state_space
from rac.stfa_reference import case_signature

if TYPE_CHECKING:
    from rac.design_lq import Loop

Array = NDArray[np.float64]


ARX_RIDGE = 1e-5  # relative ridge of the theta0 fit (times the mean diagonal of Phi'Phi)


def arx_fit(
    ad: Array, bd: Array, cd: Array, q: int, n_segments: int = 400, seg_len: int = 48,
    seed: int = 1, ridge: float = ARX_RIDGE
) -> tuple[Array, float]:
    """Least-squares fit of the identified form y_{k+1} = theta phi_k on the linear plant.

    The plant (actuators included) has more states than pq, so the form is an
    approximation. The plant is open-loop unstable, so one long record would be dominated by
    the growing mode and say nothing about the inputs: the fit uses many short segments from
    random initial states with a persistently exciting random input, scaled so that the
    free and the forced response are of similar size. Returns theta and the relative
    one-step prediction error on fresh segments.
    """
    rng = np.random.default_rng(seed)
    m = bd.shape[1]
    # Initial-state scale: the state an input sequence of unit size produces in seg_len steps.
    x_scale = np.sqrt(np.mean(np.abs(bd) ** 2)) * np.sqrt(seg_len)

    def regress(n_seg: int) -> tuple[Array, Array]:
        phis, tg = [], []
        for _ in range(n_seg):
            x = rng.standard_normal(ad.shape[0]) * x_scale
            ys, us = [], []
            for _ in range(seg_len):
                u = rng.standard_normal(m)
                ys.append(cd @ x)
                us.append(u)
                x = ad @ x + bd @ u
            for k in range(q - 1, seg_len - 1):
                Y = np.concatenate(ys[k - q + 1 : k + 1][::-1])
                W = np.concatenate(us[k - q + 1 : k][::-1]) if q > 1 else np.zeros(0)
                phis.append(np.concatenate([Y, us[k], W]))
                tg.append(ys[k + 1])
        return np.array(phis), np.array(tg)

    Phi, T = regress(n_segments)
    gram = Phi.T @ Phi
    lam = ridge * float(np.trace(gram)) / gram.shape[0]
    theta = np.linalg.solve(gram + lam * np.eye(gram.shape[0]), Phi.T @ T)
    Phi2, T2 = regress(n_segments // 4)
    err = float(np.linalg.norm(T2 - Phi2 @ theta) / np.linalg.norm(T2))
    return theta.T.copy(), err


DEFAULT_Q = 4  # I/O history length (pq = 8 >= 7 ASE states)
LQR_R_SURFACES = np.array([1.0, 2.0, 8.0, 8.0])  # per deg^2: LEFs cost more (15 deg/s rate limit)
LQR_Q_OUTPUT = 1.0  # per g^2 on y_k
ESTIMATOR_RHO = 0.0  # error dynamics E_{k+1} = rho E_k (0: deadbeat)
LQR_RADIUS = 0.90  # prescribed degree of stability of the LQR


def io_design(
    theta0: Array,
    p: int,
    m: int,
    q: int,
    r_surfaces: Array = LQR_R_SURFACES,
    q_output: float = LQR_Q_OUTPUT,
    rho: float = ESTIMATOR_RHO,
    radius: float = LQR_RADIUS,
) -> tuple[Array, Array, Array]:
    """LQR gains K1, K2 on the I/O-history model (2.17) and the estimator gain L0 (2.21).

    The LQR is solved for (A/radius, B/radius), which places every closed-loop eigenvalue of
    the model inside |z| < radius (a prescribed degree of stability). On the true plant the
    history model is approximate (pq = 8 < 15 states with the actuators), and a plain LQR
    leans on directions of the non-minimal I/O realisation that the plant does not have;
    the radius keeps the design aggressive where it counts (chosen by closing the loop on
    the full design model, see tests/test_design.py).

    L0 = (J_p + I_p alpha0) - rho I puts the estimator error dynamics (2.20) at rho for the
    initial model; with the adapted gain (2.21) it stays there for every identified alpha.
    """
    a, b = io_state_space(theta0, p, m, q)
    pq = p * q
    qx = np.zeros(a.shape)
    qx[:p, :p] = q_output * np.eye(p)
    qx += 1e-6 * np.eye(a.shape[0])  # detectability of every history state
    k, _, _ = control.dlqr(a / radius, b / radius, qx, np.diag(r_surfaces))
    ae = a[:pq, :pq]
    l0 = ae - rho * np.eye(pq)
    return np.asarray(k[:, :pq]), np.asarray(k[:, pq:]), l0


# Database case identifiers (CTRL_STATUS.CaseId); stable across releases.
CASE_IDS = {
    "damage_case1": 1, "damage_case2": 2, "damage_case3": 3,
    "lco_case1": 11, "lco_case2": 12, "lco_case3": 13, "lco_case4": 14, "lco_case5": 15,
    "lco_rbf": 20,
}
P_MAX, M, Q_MAX, S_MAX = 4, 4, 4, 32
NPHI_MAX = (P_MAX + M) * Q_MAX


DESIGN_DECAY = 3.0  # 1/s: prescribed decay rate of the closed loop (discount of the LQ design)
DESIGN_RHO = float(np.exp(-DESIGN_DECAY * DT))  # the discount that prescribes it, per sample

LQ_R_SURFACES = 0.1 * LQR_R_SURFACES  # per deg^2, against 1 per g^2 on the wing tips
# Per design point, where the common settings do not give a working loop (measured on the rig,
# seeds 1-6; docs/controller_design.md, "Per-case settings"). lco_case4's 7-state plant has
# the tip launcher's 8.9 Hz hump next to the outboard MK-83's 8.7 Hz pitch mode: with the
# common ridge its theta0 drives the surfaces into their 25 deg limits (the MPE identifies it
# in 12 ms, the loop does not hold); a 10x ridge suppresses in 0.71-0.73 s and still
# identifies in 12 ms (100x: 0.61 s, but the MPE error never below 7 %). lco_case5 (8.8 Hz
# hump among the two MK-83s' pitch modes, 8.4-9.6 Hz in vacuo) took 1.2 s with the common
# settings; 3x the surface weight and 0.1x the ridge: 0.88-0.95 s on seeds 1-5, 1.08 s on
# seed 6 (3x alone: 3 seeds of 6; 2x, 5x, 10x, or the ridge alone: fewer).
# The prescribed decay is the common one for both (a 1.5x decay changed nothing that mattered).
LQ_R_SCALE: dict[str, float] = {"lco_case5": 3.0}
ARX_RIDGE_SCALE: dict[str, float] = {"lco_case4": 10.0, "lco_case5": 0.1}


def design_cases() -> list[str]:
    """The model-database cases that have a block-4 design, in the database's order."""
    return [n for n in available_cases() if n in CASE_IDS]


@dataclass
class DesignInputs:
    """What the gain design of one case works on."""

    p: int
    m: int
    q: int
    theta0: Array
    fit_err: float
    l0: Array
    loops: list[Loop]  # one per friction variant (design_lq.friction_variants)
    ru: Array
    rdu: Array


def design_inputs(name: str) -> DesignInputs:
    """theta0 (and its fit error), L0, the design loops and the weights of one case."""
    case = load_case(name)
    ad, bd, cd = design_lq.design_model(case, DT)
    p, m, q = cd.shape[0], bd.shape[1], DEFAULT_Q
    theta0, fit_err = arx_fit(ad, bd, cd, q, ridge=ARX_RIDGE * ARX_RIDGE_SCALE.get(name, 1.0))
    _, _, l0 = io_design(theta0, p, m, q)
    rates = np.array([a.rate_limit_deg_s for a in case.actuators])
    rdu = np.diag(1.0 / (rates * DT) ** 2)   # a rate-limited step per sample costs 1 g^2
    loops = [design_lq.loop(a, b, c, theta0, l0, p, m, q)
             for a, b, c in design_lq.friction_variants(name, DT)]
    ru = np.diag(LQ_R_SURFACES * LQ_R_SCALE.get(name, 1.0))
    return DesignInputs(p, m, q, theta0, float(fit_err), l0, loops, ru, rdu)


def design_case(name: str, ins: DesignInputs | None = None) -> dict[str, object]:
    """Block-4 design data of one model-database case (on `ins`, its design_inputs, when
    the caller has them already)."""
    ins = ins or design_inputs(name)
    p, m, q, fit_err = ins.p, ins.m, ins.q, ins.fit_err
    k1, k2, _ = design_lq.design_gains(ins.loops, p, m, q, DT, DESIGN_DECAY, ins.ru, ins.rdu)
    theta0, l0 = ins.theta0, ins.l0
    method = "lq_full_order"
    # 12 significant digits: the committed table must not depend on the last bits a given
    # BLAS produces, so that `make check-generated` compares like with like.
    theta0, k1, k2, l0 = (np.array([[float(f"{v:.12g}") for v in row] for row in a])
                          for a in (theta0, k1, k2, l0))
    # block 5: the critical mode's wing-tip signature [f Hz, m_le, m_te] (every case: the
    # two tip accelerometers, lco_rbf included)
    signature = np.array([float(f"{v:.12g}") for v in case_signature(name, p=2)])
    return {"name": name, "case_id": CASE_IDS[name], "p": p, "m": m, "q": q,
            "theta0": theta0, "L0": l0, "K1": k1, "K2": k2, "gain_design": method,
            "signature": signature,
            "fit_error": float(f"{fit_err:.3e}")}


def load_design(name: str) -> object:
    """The committed design of one case as an `rac.reference.Design`."""
    doc = json.loads((Path(__file__).resolve().parents[1] / DESIGN_JSON).read_text())
    d = doc["cases"][name]
    return Design(name=name, case_id=d["case_id"], p=d["p"], m=d["m"], q=d["q"],
                  theta0=np.array(d["theta0"]), L0=np.array(d["L0"]),
                  K1=np.array(d["K1"]), K2=np.array(d["K2"]),
                  signature=np.array(d.get("signature", [])))


DESIGN_JSON = "firmware_c/generated/design/rac_design_table.json"
DESIGN_C = "firmware_c/generated/design/rac_design_table.c"
DESIGN_H = "firmware_c/generated/design/rac_design_table.h"


def _c_matrix(mat: Array, rows: int, cols: int) -> str:
    out = []
    for i in range(rows):
        vals = [f"{mat[i, j]:.12g}" if i < mat.shape[0] and j < mat.shape[1] else "0"
                for j in range(cols)]
        out.append("{" + ", ".join(vals) + "}")
    return "{\n        " + ",\n        ".join(out) + "}"


def write_tables(root: object = None) -> list[str]:
    base = Path(root) if root else Path(__file__).resolve().parents[1]
    designs = [design_case(n) for n in design_cases()]
    (base / DESIGN_JSON).parent.mkdir(parents=True, exist_ok=True)
    doc = {"format": "ase-hil-design/1", "dt": DT, "cases": {
        str(d["name"]): {k: (v.tolist() if isinstance(v, np.ndarray) else v)
                         for k, v in d.items() if k != "name"} for d in designs}}
    (base / DESIGN_JSON).write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    h = """/* Generated by rac/design.py (`make generate`) from the model database. Do not edit. */
#ifndef RAC_DESIGN_TABLE_H
#define RAC_DESIGN_TABLE_H

#include "rac/rac_controller.h"

extern const rac_design rac_design_table[];
extern const unsigned rac_design_count;
/* The design of a case by name (e.g. "lco_case1"), NULL when unknown. */
const rac_design *rac_design_find(const char *name);

#endif
"""
    entries = []
    for d in designs:
        th, l0 = np.asarray(d["theta0"]), np.asarray(d["L0"])
        k1, k2 = np.asarray(d["K1"]), np.asarray(d["K2"])
        sig = np.asarray(d["signature"])
        entries.append(f"""    {{
        .case_id = {d["case_id"]}u,
        .name = "{d["name"]}",
        .p = {d["p"]}u,
        .q = {d["q"]}u,
        /* one-step fit error of the identified form on the design model: {d["fit_error"]:.3e} */
        .theta0 = {_c_matrix(th, P_MAX, NPHI_MAX)},
        .L0 = {_c_matrix(l0, P_MAX * Q_MAX, P_MAX * Q_MAX)},
        .K1 = {_c_matrix(k1, M, P_MAX * Q_MAX)},
        .K2 = {_c_matrix(k2, M, M * (Q_MAX - 1))},
        .y_scale = {{1, 1, 1, 1}},
        .u_scale = {{1, 1, 1, 1}},
        .signature = {{{", ".join(f"{v:.12g}" for v in sig)}}},
    }}""")
    c = ("/* Generated by rac/design.py (`make generate`) from the model database. "
         "Do not edit. */\n"
         "/* Layout: theta0 = [alpha0 (p x pq) | CB0 (p x m) | -alpha0 P0 (p x m(q-1))]; the\n"
         "   arrays are sized for the largest case and zero-padded. */\n"
         '#include "rac_design_table.h"\n\n#include <stddef.h>\n#include <string.h>\n\n'
         "const rac_design rac_design_table[] = {\n" + ",\n".join(entries) + "\n};\n\n"
         f"const unsigned rac_design_count = {len(designs)}u;\n\n"
         "const rac_design *rac_design_find(const char *name)\n{\n"
         "    for (unsigned i = 0u; i < rac_design_count; ++i) {\n"
         "        if (name != NULL && strcmp(rac_design_table[i].name, name) == 0) {\n"
         "            return &rac_design_table[i];\n        }\n    }\n    return NULL;\n}\n")
    (base / DESIGN_H).write_text(h)
    (base / DESIGN_C).write_text(c)
    return [DESIGN_JSON, DESIGN_C, DESIGN_H]


# How closely a regenerated design must reproduce the committed one (`--check`). theta0,
# L0 and the signature are linear algebra on fixed data: 1e-7 of the matrix's largest entry
# (1e-9 for the signature) allows for another BLAS. K1, K2 are the end of an iterative
# minimisation (design_lq.design_gains) that is NOT converged: its last round mostly stops at
# L-BFGS-B's iteration cap, and a 1e-12 change of the design model moves the gains by 2-70 %
# of their size (bench/bench_design_convergence.py, docs/controller_design.md "Known
# limits"); the gains designed on the machine of 2026-12-18 differed from the committed ones
# (designed on an earlier machine) by 2-55 % on every case. So the gains are checked by what
# they do, not entry by entry (`gain_problems`).
CHECK_RTOL = {"theta0": 1e-7, "L0": 1e-7, "signature": 1e-9}
# The committed gains, on the freshly built design loops at the discount the fresh design
# ends on, must stabilise every loop, cost at most GAIN_COST_RTOL more than the fresh gains
# and decay at least GAIN_DECAY_FRACTION as fast (against the fresh design's decay or the
# prescribed one, the smaller). Measured between two machines' designs of every case: cost
# ratios 0.995-1.008, decay ratios 0.80-1.08 (docs/controller_design.md); another case's
# gains, zero gains or 0.8x the gains do not even hold the loops (tests/test_design_check.py).
GAIN_COST_RTOL = 0.05
GAIN_DECAY_FRACTION = 0.7


def gain_merit(ins: DesignInputs, k1: Array, k2: Array, rho: float) -> tuple[float, float]:
    """(summed design cost at discount rho, decay rate 1/s of the slowest design-loop root)
    of the gains K1, K2 on the design loops `ins.loops`; the cost is inf when a loop is not
    stable at that discount."""
    k = np.hstack([np.asarray(k1, dtype=float), np.asarray(k2, dtype=float)])
    radius = design_lq.loops_radius(ins.loops, k)
    decay = float(-np.log(radius) / DT) if radius > 0 else np.inf
    cost, _ = design_lq.total_cost(k.ravel(), ins.loops, np.eye(ins.p), ins.ru, ins.rdu, rho)
    return (np.inf if cost >= 1e12 else cost), decay


def gain_merits(ins: DesignInputs, committed: dict[str, object], fresh: dict[str, object]
                ) -> tuple[float, float, float, float]:
    """(cost, decay) of the committed and of the fresh gains, both at the fresh gains'
    continuation discount (design_lq.discount: the target, or just above their slowest root
    where they do not reach it)."""
    kc = (np.asarray(committed["K1"], dtype=float), np.asarray(committed["K2"], dtype=float))
    kf = (np.asarray(fresh["K1"], dtype=float), np.asarray(fresh["K2"], dtype=float))
    rho = design_lq.discount(ins.loops, np.hstack(kf), DESIGN_RHO)
    return (*gain_merit(ins, *kc, rho), *gain_merit(ins, *kf, rho))


def gain_problems(name: str, ins: DesignInputs, committed: dict[str, object],
                  fresh: dict[str, object]) -> list[str]:
    """What is wrong with the committed K1, K2 against a fresh design on the same inputs."""
    kc = [np.shape(committed[k]) for k in ("K1", "K2")]
    kf = [np.shape(fresh[k]) for k in ("K1", "K2")]
    if kc != kf:
        return [f"{name}.K1/K2: shapes {kc[0]}/{kc[1]} committed, {kf[0]}/{kf[1]} designed"]
    jc, dc, jf, df = gain_merits(ins, committed, fresh)
    if not np.isfinite(jc):
        return [f"{name}.K1/K2: the committed gains do not hold the design loops at the fresh "
                f"design's discount (decay {dc:.2f} /s, fresh {df:.2f} /s)"]
    out = []
    if jc > (1.0 + GAIN_COST_RTOL) * jf:
        out.append(f"{name}.K1/K2: the committed gains cost {jc / jf:.3f}x the fresh design's "
                   f"(allowed {1.0 + GAIN_COST_RTOL:.2f}x)")
    if dc < GAIN_DECAY_FRACTION * min(df, DESIGN_DECAY):
        out.append(f"{name}.K1/K2: the committed gains decay at {dc:.2f} /s, the fresh design "
                   f"at {df:.2f} /s (at least {GAIN_DECAY_FRACTION:.0%} of it, or of "
                   f"{DESIGN_DECAY:g} /s, needed)")
    return out


def check_tables(root: object = None, verbose: bool = False) -> list[str]:
    """Regenerate every design in memory and compare it with the committed JSON; the list
    of differences beyond CHECK_RTOL and of gain problems (empty: fresh)."""
    base = Path(root) if root else Path(__file__).resolve().parents[1]
    doc = json.loads((base / DESIGN_JSON).read_text())
    names = design_cases()
    problems = []
    if sorted(names) != sorted(doc["cases"]):
        problems.append(f"cases {sorted(doc['cases'])} committed, {sorted(names)} in the database")
    for name in names:
        if name not in doc["cases"]:
            continue
        ins = design_inputs(name)
        new, old = design_case(name, ins), doc["cases"][name]
        for key, rtol in CHECK_RTOL.items():
            a, b = np.asarray(new[key]), np.asarray(old[key])
            scale = float(np.max(np.abs(b))) or 1.0
            err = float(np.max(np.abs(a - b))) if a.shape == b.shape else np.inf
            if err > rtol * scale:
                problems.append(f"{name}.{key}: differs by {err:.3g} (allowed {rtol * scale:.3g})")
        for key in ("p", "m", "q", "case_id", "gain_design"):
            if new[key] != old.get(key):
                problems.append(f"{name}.{key}: {new[key]!r} != committed {old.get(key)!r}")
        problems += gain_problems(name, ins, old, new)
        if verbose:
            jc, dc, jf, df = gain_merits(ins, old, new)
            print(f"{name}: cost committed/fresh {jc / jf:.3f}, decay {dc:.2f} / {df:.2f} /s",
                  flush=True)
    return problems


def main() -> None:
    if "--check" in sys.argv[1:]:
        problems = check_tables(verbose="-v" in sys.argv[1:])
        for p in problems:
            print(f"design table stale: {p}")
        if problems:
            print("run 'make generate' and commit")
            raise SystemExit(1)
        print("design table fresh (CHECK_RTOL; gains by cost and decay)")
        return
    for path in write_tables():
        print(f"wrote {path}")


if __name__ == "__main__":
    main()

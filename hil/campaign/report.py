"""The campaign report: report.html and plots/*.png in the campaign's --out.

What a control engineer looks at first:
* the verdicts per base case (runs, passed, success rate, median suppression time, the worst
  closed/open peak ratio);
* success rate against each dispersion (binned), and the hole position map of the damage runs;
* success and suppression against the wing's distance from the database (block 5's signature
  distance to its nearest design at the first switch-on), with how each bin's designs were
  picked (by signature, by prediction, or unmatched);
* the suppression times against their budget (LCO 1.0 s, damage 2.0 s after switch-on);
* closed-loop against open-loop peak, run by run (above the diagonal: the loop made it worse);
* the worst runs, each linked to its own run report.
"""

from __future__ import annotations

import html
import math
import os
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from hil.campaign.spec import Campaign
from hil.campaign.table import BUDGET_S, Table, median
from hil.paths import shown

COLORS = {"passed": "#2a7a2a", "failed": "#c0392b", "rig_failure": "#7f7f7f"}
N_WORST = 15


def _kind(base_case: str) -> str:
    return "damage" if base_case.startswith("damage") else "lco"


def _num(v: Any) -> float | None:
    return float(v) if isinstance(v, int | float) and math.isfinite(float(v)) else None


def _fmt(v: Any, digits: int = 3) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return html.escape(str(v))


def _plot_dispersions(table: Table, names: list[str], path: Path) -> bool:
    cols = [c for c in names if any(_num(r.get(c)) is not None for r in table.rows)]
    if not cols:
        return False
    n = len(cols)
    ncol = min(3, n)
    nrow = math.ceil(n / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.0 * nrow), squeeze=False)
    for ax, c in zip(axes.flat, cols, strict=False):
        pts = [(float(r[c]), r["status"] == "passed") for r in table.rows
               if _num(r.get(c)) is not None]
        lo, hi = min(p[0] for p in pts), max(p[0] for p in pts)
        nb = 6 if hi > lo else 1
        edges = [lo + (hi - lo) * i / nb for i in range(nb + 1)]
        mids, rates, counts = [], [], []
        for i in range(nb):
            sel = [ok for x, ok in pts if (edges[i] <= x < edges[i + 1])
                   or (i == nb - 1 and x == edges[-1])]
            if sel:
                mids.append(0.5 * (edges[i] + edges[i + 1]))
                rates.append(100.0 * sum(sel) / len(sel))
                counts.append(len(sel))
        width = (hi - lo) / nb * 0.85 if hi > lo else 0.1 * max(abs(lo), 1.0)
        ax.bar(mids, rates, width=width, color="#4a78b5")
        for x, y, k in zip(mids, rates, counts, strict=True):
            ax.text(x, y + 2, f"n={k}", ha="center", fontsize=7)
        ax.set_ylim(0, 112)
        ax.set_xlabel(c.removeprefix("d."))
        ax.set_ylabel("passed (%)")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle("success rate against each dispersion")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def _plot_holes(table: Table, path: Path) -> bool:
    rows = [r for r in table.rows if _num(r.get("d.hole.dy_in")) is not None]
    if not rows:
        return False
    fig, ax = plt.subplots(figsize=(5.5, 4.6))
    markers = {"damage_case1": "o", "damage_case2": "s", "damage_case3": "^"}
    for r in rows:
        ax.scatter(r["d.hole.dy_in"], r["d.hole.dx_in"], c=COLORS.get(r["status"], "k"),
                   marker=markers.get(r["base_case"], "x"), s=26, alpha=0.8)
    for name, m in markers.items():
        ax.scatter([], [], marker=m, c="k", label=name)
    for st, col in COLORS.items():
        ax.scatter([], [], marker="o", c=col, label=st)
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("hole moved outboard from the critical hole (in)")
    ax.set_ylabel("hole moved aft (in)")
    ax.set_title("hole positions (damage runs)")
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def _plot_suppression(table: Table, path: Path) -> bool:
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    any_data = False
    for ax, kind in zip(axes, ("lco", "damage"), strict=True):
        xs = [float(r["suppression_time_s"]) for r in table.rows
              if _kind(r["base_case"]) == kind and _num(r.get("suppression_time_s")) is not None]
        never = sum(1 for r in table.rows if _kind(r["base_case"]) == kind
                    and r.get("open_loop_oscillates") and r.get("suppression_time_s") is None)
        if xs:
            any_data = True
            ax.hist(xs, bins=20, color="#4a78b5")
        ax.axvline(BUDGET_S[kind], color="#c0392b", ls="--", label=f"budget {BUDGET_S[kind]} s")
        ax.set_title(f"{kind}: suppression after switch-on ({len(xs)} runs, {never} never)")
        ax.set_xlabel("s")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return any_data


DIVERGED_G = 100.0     # a peak above this is a wing that diverged (no structure survives it)


def _plot_peaks(table: Table, path: Path) -> bool:
    pts = [(float(r["open_loop_peak_g"]), float(r["closed_loop_peak_g"]), r["status"])
           for r in table.rows if _num(r.get("open_loop_peak_g")) and
           _num(r.get("closed_loop_peak_g")) is not None]
    if not pts:
        return False
    fig, ax = plt.subplots(figsize=(5.8, 5.0))
    n_div = 0
    for o, c, st in pts:
        div = o > DIVERGED_G or c > DIVERGED_G
        n_div += div
        ax.scatter(min(max(o, 1e-3), DIVERGED_G), min(max(c, 1e-3), DIVERGED_G),
                   c=COLORS.get(st, "k"), s=22 if div else 18, alpha=0.8,
                   marker="^" if div else "o")
    lo = max(1e-3, min(min(p[0] for p in pts), min(p[1] for p in pts)))
    ax.plot([lo, DIVERGED_G], [lo, DIVERGED_G], "k--", lw=0.8, label="closed = open")
    for st, col in COLORS.items():
        ax.scatter([], [], c=col, label=st)
    if n_div:
        ax.scatter([], [], marker="^", c="k", label=f"diverged (> {DIVERGED_G:g} g, drawn at "
                   f"the edge): {n_div}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("open-loop peak wing-tip acceleration (g)")
    ax.set_ylabel("closed-loop peak (g)")
    ax.set_title("closed against open loop (above the line: made worse)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def _per_case(table: Table) -> list[dict[str, Any]]:
    out = []
    for base in sorted({r["base_case"] for r in table.rows}):
        rows = [r for r in table.rows if r["base_case"] == base]
        sup = [float(r["suppression_time_s"]) for r in rows
               if _num(r.get("suppression_time_s")) is not None]
        ratios = [float(r["peak_ratio"]) for r in rows if _num(r.get("peak_ratio")) is not None]
        out.append({"case": base, "runs": len(rows),
                    "passed": sum(r["status"] == "passed" for r in rows),
                    "rig": sum(r["status"] == "rig_failure" for r in rows),
                    "refused": sum(_num(r.get("refused_t_s")) is not None for r in rows),
                    "median_sup": median(sup), "worst_ratio": max(ratios) if ratios else None})
    return out


def _distance_section(table: Table) -> list[str]:
    """The runs by their distance from the database (Table.by_pick_distance) as HTML."""
    rows = table.by_pick_distance()
    parts = [
        "<h2>Against the distance from the database</h2>",
        "<p>Block 5's weighted signature distance from the wing to its nearest design at the "
        "first switch-on (<code>nearest_distance</code>; 500 per Hz, 1000 per unit of "
        "normalised mode shape; block 5 picks below <code>select_threshold</code>, 10 by "
        "default). <i>picked</i>: how the design flown was chosen (signature / prediction "
        "/ unmatched: the design in hand kept, refused unless the model gate's scan found "
        "one). <i>none</i>: no pick recorded (never switched on, a rig failure, or a table "
        "flown before the pick was recorded).</p>",
        "<table><tr><th>distance</th><th>runs</th><th class='l'>picked</th><th>passed</th>"
        "<th>oscillating wings suppressed within budget</th><th>made worse</th>"
        "<th>median suppression (s)</th></tr>",
    ]
    for r in rows:
        picked = ", ".join(f"{k} {v}" for k, v in sorted(r["by_source"].items()))
        rate = f"{r['passed']} ({r['passed'] / r['judged']:.0%})" if r["judged"] else "-"
        sup = f"{r['suppressed']} / {r['asked']}" if r["asked"] else "-"
        parts.append(f"<tr><td class='l'>{html.escape(r['bin'])}</td><td>{r['runs']}</td>"
                     f"<td class='l'>{html.escape(picked) or '-'}</td><td>{rate}</td>"
                     f"<td>{sup}</td><td>{r['worse']}</td>"
                     f"<td>{_fmt(r['median_suppression_s'])}</td></tr>")
    parts.append("</table>")
    return parts


def worst_runs(table: Table, n: int = N_WORST) -> list[dict[str, Any]]:
    """Failed runs first (rig failures, then the largest closed/open peak ratio), then the
    passed runs with the largest ratios."""
    def key(r: dict[str, Any]) -> tuple[int, float]:
        rank = {"rig_failure": 0, "failed": 1}.get(r["status"], 2)
        return rank, -(_num(r.get("peak_ratio")) or 0.0)
    return sorted(table.rows, key=key)[:n]


def write_report(out: Path, table: Table, camp: Campaign) -> Path:
    plots = out / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    names = [c for c in (table.rows[0].keys() if table.rows else []) if c.startswith("d.")]
    figs = []
    for fn, title, draw in (
            ("peaks.png", "Closed against open-loop peak",
             lambda p: _plot_peaks(table, p)),
            ("suppression.png", "Suppression times against the budget",
             lambda p: _plot_suppression(table, p)),
            ("dispersions.png", "Success rate against each dispersion",
             lambda p: _plot_dispersions(table, names, p)),
            ("holes.png", "Hole position map", lambda p: _plot_holes(table, p))):
        if draw(plots / fn):
            figs.append((fn, title))
        else:
            (plots / fn).unlink(missing_ok=True)
    n = len(table)
    n_pass = sum(r["status"] == "passed" for r in table.rows)
    worse = table.made_worse()
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>campaign {html.escape(camp.header.name)}</title>",
        "<style>body{font-family:sans-serif;margin:1.5em;max-width:1100px}"
        "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;"
        "padding:3px 6px;text-align:right}th{background:#eee}td.l{text-align:left}"
        ".passed{color:#2a7a2a}.failed{color:#c0392b}.rig_failure{color:#7f7f7f}</style>",
        "</head><body>",
        f"<h1>Campaign {html.escape(camp.header.name)}</h1>",
        f"<p>{html.escape(camp.header.description)}</p>",
        f"<p>{n} runs: <b>{n_pass} passed ({(n_pass / n if n else 0):.1%})</b>, "
        f"{n - n_pass} not; {len(table.rig_failures())} rig failures; <b>{len(worse)} runs "
        "with a closed-loop peak above the open loop's</b>. Campaign file "
        f"<code>{html.escape(shown(camp.path))}</code>; table <a href='runs.csv'>runs.csv</a>, "
        "plan <a href='plan.json'>plan.json</a>.</p>",
        "<h2>Per base case</h2><table><tr><th>case</th><th>runs</th><th>passed</th>"
        "<th>rate</th><th>rig failures</th><th>refused by the model gate</th>"
        "<th>median suppression (s)</th><th>worst closed/open peak</th></tr>",
    ]
    for c in _per_case(table):
        parts.append(f"<tr><td class='l'>{c['case']}</td><td>{c['runs']}</td>"
                     f"<td>{c['passed']}</td><td>{c['passed'] / c['runs']:.0%}</td>"
                     f"<td>{c['rig']}</td><td>{c['refused']}</td><td>{_fmt(c['median_sup'])}</td>"
                     f"<td>{_fmt(c['worst_ratio'])}</td></tr>")
    parts.append("</table>")
    parts += _distance_section(table)
    for fn, title in figs:
        parts.append(f"<h2>{title}</h2><img src='plots/{fn}' alt='{title}'>")
    parts.append("<h2>Worst runs</h2><table><tr><th>run</th><th>status</th><th>open peak (g)"
                 "</th><th>closed peak (g)</th><th>ratio</th><th>suppression (s)</th>"
                 "<th>pick</th><th>distance</th><th>dispersion</th><th class='l'>reason</th>"
                 "</tr>")
    for r in worst_runs(table):
        disp = ", ".join(f"{k[2:]}={_fmt(v)}" for k, v in r.items()
                         if k.startswith("d.") and v is not None)
        link = r.get("run_dir") or ""
        rep = out / link / "report.html"
        name = (f"<a href='{html.escape(os.path.join(link, 'report.html'))}'>"
                f"{html.escape(r['run_id'])}</a>" if link and rep.is_file()
                else html.escape(r["run_id"]))
        parts.append(f"<tr><td class='l'>{name}</td><td class='{r['status']}'>{r['status']}"
                     f"</td><td>{_fmt(r.get('open_loop_peak_g'))}</td>"
                     f"<td>{_fmt(r.get('closed_loop_peak_g'))}</td>"
                     f"<td>{_fmt(r.get('peak_ratio'))}</td>"
                     f"<td>{_fmt(r.get('suppression_time_s'))}</td>"
                     f"<td class='l'>{_fmt(r.get('pick_case') or r.get('ctrl_case'))}</td>"
                     f"<td>{_fmt(r.get('nearest_distance'))}</td>"
                     f"<td class='l'>{html.escape(disp)}</td>"
                     f"<td class='l'>{html.escape((r.get('reason') or '')[:240])}</td></tr>")
    parts.append("</table></body></html>")
    page = out / "report.html"
    page.write_text("\n".join(parts) + "\n", encoding="utf-8")
    return page

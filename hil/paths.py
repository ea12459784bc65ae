"""Paths as the rig writes them into what travels (campaign tables, plans, reports, study
summaries): relative to the repository when inside it, so no machine's folders end up in a
committed file."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def shown(path: Path | str) -> str:
    """`path` relative to the repository when inside it, else as given."""
    p = Path(path)
    try:
        return str(p.resolve().relative_to(ROOT))
    except ValueError:
        return str(p)


def portable(text: str, *folders: Path | str) -> str:
    """`text` (a child's error lines) with each of `folders` (the most specific first, e.g. a
    campaign's out folder) and then the repository written as relative paths."""
    for folder in (*folders, ROOT):
        text = text.replace(f"{Path(folder).resolve()}/", "")
    return text

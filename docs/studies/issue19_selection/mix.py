"""A design table: the committed one with some cases' gains from another table.
    .venv/bin/python docs/studies/issue19_selection/mix.py OUT.json FROM.json CASE [CASE ...]"""
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
base = json.loads((ROOT / "firmware_c/generated/design/rac_design_table.json").read_text())
src = json.loads(Path(sys.argv[2]).read_text())
for c in sys.argv[3:]:
    base["cases"][c] = src["cases"][c]
Path(sys.argv[1]).write_text(json.dumps(base, indent=1, sort_keys=True) + "\n")

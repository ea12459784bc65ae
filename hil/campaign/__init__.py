"""Monte Carlo campaigns of the rig over dispersed wings, on Ray (`hil campaign`).

spec.py reads a campaign file and draws every run's wing; runner.py flies one run (a Ray
task: build or fetch its case, `hil run` it, make its row); driver.py runs them on an embedded
Ray or a cluster; table.py writes and reads runs.csv; report.py writes report.html; cli.py is
the command. docs/campaigns.md says how to write one.
"""

from hil.campaign.table import Table, read_table

__all__ = ["Table", "read_table"]

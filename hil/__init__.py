"""ase-hil: the rig (link codecs, orchestration, scenario runner, recorder, reports, CLI)."""

__version__ = "0.1.0"

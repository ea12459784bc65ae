"""ase-hil plant server: the simulated flexible aircraft (model database and simulator)."""

__version__ = "0.1.0"

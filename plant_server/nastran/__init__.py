"""Nastran bulk data: a SOL 145 deck of a wing's structure and aerodynamics (export.py).

Reads the aeroelastic pipeline's modules (plant_server/aeroelastic) without being part of
it: nothing here is in the model database's source digest.
"""

"""The wire contract's code, shared by every process of the rig (the ground floor).

contracts/ase_hil.dbc and contracts/ase_hil.xml are the single source of the wire format;
this package is their Python side: the names every side shares (`names`, `events`), the
plant configuration the rig writes and the plant reads (`plant_config`), the CRC and the
CAN and MAVLink codecs (`crc8`, `can_codec`, `mavlink_codec`, `generated/`), the plant's end
of the sensor/command loop (`plant_link`) and the Zenoh telemetry publisher (`telemetry`).

It imports no other package of the project (docs/architecture.md; tests/test_layers.py).
"""

"""CRC-8/SAE-J1850 as the CAN contract defines it (contracts/ase_hil.dbc)."""

from __future__ import annotations

_POLY = 0x1D


def _table() -> list[int]:
    out = []
    for byte in range(256):
        crc = byte
        for _ in range(8):
            crc = ((crc << 1) ^ _POLY) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
        out.append(crc)
    return out


_TABLE = _table()


def crc8_j1850(data: bytes, init: int = 0xFF) -> int:
    """CRC-8/SAE-J1850: poly 0x1D, init 0xFF, xorout 0xFF ("123456789" -> 0x4B)."""
    crc = init
    for b in data:
        crc = _TABLE[crc ^ b]
    return crc ^ 0xFF


def frame_crc(can_id: int, payload7: bytes) -> int:
    """The frame CRC: over the 11-bit identifier (low byte first) then payload bytes 0..6."""
    if len(payload7) != 7:
        raise ValueError("frame CRC covers exactly 7 payload bytes")
    return crc8_j1850(bytes((can_id & 0xFF, (can_id >> 8) & 0x07)) + payload7)

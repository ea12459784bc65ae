"""MAVLink 2 message signing keys for the ground-station link (docs/security.md).

A key file holds the 32-byte secret key as 64 hex digits (a trailing newline is allowed) and
must be readable by its owner only (mode 0600 or 0400): ``ase_rac --mav-key FILE`` refuses
anything else, and so does `load_key`. `hil run` writes a fresh key per run (`new_key_file`)
unless it is given one (``--mav-key``).

Timestamps follow the signing spec: 10 us units since 2015-01-01T00:00:00Z, from the wall
clock, so a ground station that starts later than another still signs newer than the last.
"""

from __future__ import annotations

import os
import secrets
import stat
import time
from pathlib import Path

KEY_LEN = 32
EPOCH_2015_UNIX_S = 1420070400
LINK_ID_RIG = 1
"""The link id `hil` itself signs with (the engage before the plant starts)."""
LINK_ID_PLANT = 2
"""The link id of the plant's ground station (the timeline's engage and disengage)."""


class KeyFileError(ValueError):
    """A key file that is missing, not 64 hex digits, or readable by others."""


def sign_timestamp_now() -> int:
    """The signing timestamp of now: 10 us units since 2015-01-01 (0 before it)."""
    return max(0, (time.time_ns() // 10_000) - EPOCH_2015_UNIX_S * 100_000)


def load_key(path: str | Path) -> bytes:
    p = Path(path)
    try:
        st = p.stat()
        text = p.read_text(encoding="ascii")
    except (OSError, UnicodeDecodeError) as exc:
        raise KeyFileError(f"MAVLink key file {p}: {exc}") from exc
    if not stat.S_ISREG(st.st_mode):
        raise KeyFileError(f"MAVLink key file {p}: not a regular file")
    if st.st_mode & 0o077:
        raise KeyFileError(f"MAVLink key file {p}: mode {stat.S_IMODE(st.st_mode):03o} lets "
                           "others read or change the key (chmod 600 it)")
    digits = text.rstrip(" \t\r\n")
    try:
        key = bytes.fromhex(digits) if len(digits) == 2 * KEY_LEN else b""
    except ValueError:
        key = b""
    if len(key) != KEY_LEN or not all(c in "0123456789abcdefABCDEF" for c in digits):
        raise KeyFileError(f"MAVLink key file {p}: not 64 hex digits (a 32-byte key)")
    return key


def write_key_file(path: str | Path, key: bytes) -> Path:
    """Write `key` as a key file, mode 0600 from the start (never readable by others)."""
    if len(key) != KEY_LEN:
        raise ValueError(f"a MAVLink signing key is {KEY_LEN} bytes, not {len(key)}")
    p = Path(path)
    fd = os.open(p, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o600)
    try:
        os.fchmod(fd, 0o600)  # whatever the umask
        os.write(fd, (key.hex() + "\n").encode("ascii"))
    finally:
        os.close(fd)
    return p


def new_key_file(path: str | Path) -> Path:
    """A fresh random key (secrets.token_bytes) in a new file at `path`, mode 0600."""
    return write_key_file(path, secrets.token_bytes(KEY_LEN))

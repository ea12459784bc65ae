"""Opening the plant's accelerator libraries (build/plant_kernel/*.so): the checks every one
makes before it is used, written once (plant_kernel.py, plant_exchange.py).

An accelerator is used only when its switch is not off, its library was built, and the
library's ABI number is the binding's; otherwise the caller runs its Python path and says
why (`status()` of each module)."""

from __future__ import annotations

import ctypes
import os
from pathlib import Path
from typing import Any


def open_library(path: Path, env: str, abi_symbol: str, abi: int
                 ) -> tuple[Any | None, str | None]:
    """(the library, None) or (None, why not): `env` set to off / 0 / no / python / numpy
    switches it off; `abi_symbol` is the library's int(void) that returns its ABI."""
    if os.environ.get(env, "").lower() in ("off", "0", "no", "python", "numpy"):
        return None, f"{env}={os.environ[env]}"
    if not path.exists():
        return None, f"{path} not built (make build)"
    lib = ctypes.CDLL(str(path))
    got = getattr(lib, abi_symbol)()
    if got != abi:
        return None, f"{path}: ABI {got}, expected {abi} (rebuild)"
    return lib, None

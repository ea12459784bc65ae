"""The plant's sample in C (plant_server/kernel/plant_step.c), bit for bit numpy's: the
sub-step loop (`Kernel.advance`), the sample from the commands in degrees (`Kernel.sample`:
PlantDynamics.step) and the sensors (`Kernel.sense`: PlantDynamics.sense_sensors).

PlantDynamics.step is 16 sub-steps of a 15-state system a sample; in numpy that is about 160
calls of a microsecond each, most of a lockstep sample's plant time (issue 20). The C loop
does the same arithmetic in the same order and calls, for its two matrix-vector products,
the very cblas_dgemv numpy's matmul calls (the OpenBLAS numpy ships), so a seeded run's time
series does not change by a bit. It is an accelerator, never a second model:

* it is used only if its shared library was built (`make build`, `make build-controller`:
  build/plant_kernel/libase_plant_step.so) and numpy's OpenBLAS is found;
* PlantDynamics._checked_kernel steps the case's own matrices both ways from a few states
  (limits, friction, a gust and a stuck surface included), senses them both ways, and the
  kernel is refused, for the whole process, if one bit differs (a numpy built on another
  BLAS, another CPU's kernel choice): PlantDynamics then runs its numpy path, which stays
  the reference;
* ASE_HIL_PLANT_KERNEL=off forces the numpy loop (tests/test_plant_kernel.py flies both).
"""

from __future__ import annotations

import ctypes
import logging
from pathlib import Path
from typing import Any

import numpy as np

from plant_server import native

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = ROOT / "build" / "plant_kernel" / "libase_plant_step.so"
ENV = "ASE_HIL_PLANT_KERNEL"
ABI = 2

_P = ctypes.c_void_p
_I = ctypes.c_int64
_DGEMV = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_int, _I, _I, ctypes.c_double, _P, _I,
                          _P, _I, ctypes.c_double, _P, _I)


class _Law(ctypes.Structure):
    _fields_ = [("mode", _I), ("vi", _I), ("k", ctypes.c_double), ("cap", ctypes.c_double),
                ("b", ctypes.c_double)]


class _Kernel(ctypes.Structure):
    _fields_ = [("dgemv", _DGEMV), ("nz", _I), ("n", _I), ("m", _I), ("nm", _I),
                ("phi", _P), ("gam_f", _P), ("pos_lim", _P), ("rate_lo", _P), ("rate_hi", _P),
                ("laws", _P), ("n_laws", _I), ("stuck_index", _P), ("stuck_pos", _P),
                ("n_stuck", _I), ("scratch", _P),
                # ABI 2: the sample's input and the sensors
                ("gam_u", _P), ("gam_u_ld", _I), ("gam_g", _P), ("gam_g_inc", _I),
                ("pos_lo", _P), ("c", _P), ("n_out", _I), ("d_gust", _P), ("bias", _P),
                ("noise_std", _P), ("q_safe", _P), ("q", _P), ("q_on", _P), ("noise", _I),
                ("u_scratch", _P), ("gu_scratch", _P)]


def _row_view(a: np.ndarray) -> tuple[int, int]:
    """(address, row stride in elements) of a 2-D float64 view with unit column stride, as
    numpy hands it to BLAS (lda); ValueError for anything else."""
    if a.dtype != np.float64 or a.ndim != 2 or a.strides[1] != 8 or a.strides[0] % 8:
        raise ValueError(f"not a BLAS row view: {a.dtype} strides {a.strides}")
    return a.ctypes.data, a.strides[0] // 8


def _strided(a: np.ndarray) -> tuple[int, int]:
    """(address, stride in elements) of a 1-D float64 view."""
    if a.dtype != np.float64 or a.ndim != 1 or a.strides[0] % 8:
        raise ValueError(f"not a float64 vector view: {a.dtype} strides {a.strides}")
    return a.ctypes.data, a.strides[0] // 8


def _numpy_dgemv() -> Any | None:
    """numpy's own cblas_dgemv (the scipy-openblas64 library its wheels bundle), or None."""
    libs = Path(np.__file__).resolve().parent.parent / "numpy.libs"
    for lib in sorted(libs.glob("libscipy_openblas64_*.so")):
        try:
            return _DGEMV(("scipy_cblas_dgemv64_", ctypes.CDLL(str(lib))))
        except (OSError, AttributeError):
            continue
    return None


_loaded: tuple[Any, Any] | None = None
_refused: str | None = None


def _load() -> tuple[Any, Any] | None:
    """(the kernel library, numpy's dgemv) once per process, or None (and why, logged)."""
    global _loaded, _refused
    if _loaded is not None or _refused is not None:
        return _loaded
    lib, _refused = native.open_library(LIBRARY, ENV, "plant_kernel_abi", ABI)
    if lib is not None:
        dgemv = _numpy_dgemv()
        if dgemv is None:
            _refused = "numpy's OpenBLAS (numpy.libs/libscipy_openblas64_*.so) not found"
        else:
            lib.plant_kernel_step.restype = None
            lib.plant_kernel_step.argtypes = [_P, _P, _P, _I, ctypes.c_int]
            _D = ctypes.c_double
            lib.plant_kernel_sample.restype = None
            lib.plant_kernel_sample.argtypes = [_P, _P, _P, _D, _D, _I, ctypes.c_int]
            lib.plant_kernel_sense.restype = None
            lib.plant_kernel_sense.argtypes = [_P, _P, _D, _P, _I, _P]
            _loaded = (lib, dgemv)
    if _refused is not None:
        log.info("plant kernel: the numpy loop (%s)", _refused)
    return _loaded


def refuse(why: str) -> None:
    """Use the numpy loop from now on in this process (a bit differed somewhere)."""
    global _loaded, _refused
    _loaded, _refused = None, why
    log.warning("plant kernel refused, the numpy loop from now on: %s", why)


def status() -> str:
    """'c' if the kernel is in use, else 'numpy: <why>'."""
    return "c" if _load() is not None else f"numpy: {_refused}"


class Kernel:
    """The C loop bound to one case's matrices (PlantDynamics._prepare builds one per case).

    Owns contiguous copies of every array the C side reads but the two views it reads as
    numpy hands them to BLAS (gam_u, gam_g: the caller keeps them alive), and the scratch it
    writes."""

    def __init__(self, phi: np.ndarray, gam_f: np.ndarray, n: int, m: int,
                 pos_lim: np.ndarray, rate_lim: np.ndarray,
                 laws: list[tuple[int, int, float, float, float]], *,
                 gam_u: np.ndarray, gam_g: np.ndarray | None, c: np.ndarray,
                 d_gust: np.ndarray | None, bias: np.ndarray, noise_std: np.ndarray,
                 quantum: np.ndarray, noise: bool) -> None:
        loaded = _load()
        if loaded is None:
            raise RuntimeError(f"plant kernel unavailable: {_refused}")
        self._lib, dgemv = loaded
        nz = phi.shape[0]
        nm = gam_f.shape[1]
        n_out = c.shape[0]
        q_on = quantum > 0
        f64 = [np.ascontiguousarray(a, dtype=np.float64)
               for a in (phi, gam_f, pos_lim, -rate_lim, rate_lim, -pos_lim, c, bias,
                         noise_std, np.where(q_on, quantum, 1.0), quantum,
                         d_gust if d_gust is not None else np.zeros(n_out))]
        self._q_on = q_on.astype(np.int64)
        self._keep = [*f64, gam_u, gam_g]
        self._laws = (_Law * max(1, len(laws)))(*[_Law(*law) for law in laws])
        self._stuck_index = (ctypes.c_int64 * m)()
        self._stuck_pos = (ctypes.c_double * m)()
        self._scratch = np.zeros(2 * nz + nm + m + nz)
        (phi_c, gam_c, pos_c, lo_c, hi_c, pos_lo_c, c_c, bias_c, std_c, qs_c, q_c,
         dg_c) = f64
        gu_addr, gu_ld = _row_view(gam_u)
        gg_addr, gg_inc = _strided(gam_g) if gam_g is not None else (None, 0)
        scratch = self._scratch.ctypes.data
        self._k = _Kernel(dgemv, nz, n, m, nm, phi_c.ctypes.data, gam_c.ctypes.data,
                          pos_c.ctypes.data, lo_c.ctypes.data, hi_c.ctypes.data,
                          ctypes.addressof(self._laws), len(laws),
                          ctypes.addressof(self._stuck_index),
                          ctypes.addressof(self._stuck_pos), 0, scratch,
                          gu_addr, gu_ld, gg_addr, gg_inc, pos_lo_c.ctypes.data,
                          c_c.ctypes.data, n_out,
                          dg_c.ctypes.data if d_gust is not None else None,
                          bias_c.ctypes.data, std_c.ctypes.data, qs_c.ctypes.data,
                          q_c.ctypes.data, self._q_on.ctypes.data, 1 if noise else 0,
                          scratch + 8 * (2 * nz + nm), scratch + 8 * (2 * nz + nm + m))
        self._kp = ctypes.addressof(self._k)
        self._step = self._lib.plant_kernel_step
        self._sample = self._lib.plant_kernel_sample
        self._sense = self._lib.plant_kernel_sense
        # advance()'s own state and input buffers, their addresses taken once (an ndarray's
        # .ctypes.data costs more than the C loop's 16 sub-steps of a 15-state plant)
        self._z = np.zeros(nz)
        self._gu = np.zeros(nz)
        self._u = np.zeros(m)
        self._out = np.zeros(n_out + 8)      # sense(): the case's sensors, the fuselage's
        self._zp = self._z.ctypes.data
        self._gup = self._gu.ctypes.data
        self._up = self._u.ctypes.data
        self._outp = self._out.ctypes.data
        self.n_out = n_out
        # what plant_exchange's block of samples flies with (its pointers to this kernel)
        self.address = self._kp
        self.z_address = self._zp
        self.z_buffer = self._z
        self.n_state = n
        self.sense_address = ctypes.cast(self._sense, ctypes.c_void_p).value
        self.sample_address = ctypes.cast(self._sample, ctypes.c_void_p).value

    def set_stuck(self, stuck: dict[int, float]) -> None:
        # the numpy loop applies them in the dict's order: independent entries, any order
        for j, (i, p) in enumerate(stuck.items()):
            self._stuck_index[j] = i
            self._stuck_pos[j] = p
        self._k.n_stuck = len(stuck)

    def advance(self, z: np.ndarray, gu: np.ndarray, n_sub: int, limits: bool) -> np.ndarray:
        """z (nz) advanced over n_sub sub-steps with the input gu held, as a new array (z
        is not touched); the C loop runs on the kernel's own buffers."""
        self._z[:] = z
        self._gu[:] = gu
        self._step(self._kp, self._zp, self._gup, n_sub, 1 if limits else 0)
        return self._z.copy()

    def sample(self, z: np.ndarray, u_deg: Any, deg: float, gust_held: float, n_sub: int,
               limits: bool) -> np.ndarray:
        """PlantDynamics.step from z with the surface commands u_deg (degrees): the new z, as
        a new array (z is not touched)."""
        self._z[:] = z
        self._u[:] = u_deg
        self._sample(self._kp, self._zp, self._up, deg, gust_held, n_sub, 1 if limits else 0)
        return self._z.copy()

    def sense(self, z: np.ndarray, gust_held: float, noise_addr: int, n_fus: int
              ) -> list[float]:
        """The case's sensors and then n_fus fuselage sensors' noise (plant_kernel_sense),
        from the normal draws at noise_addr, as Python floats."""
        self._z[:] = z
        self._sense(self._kp, self._zp, gust_held, noise_addr, n_fus, self._outp)
        return self._out[:self.n_out + n_fus].tolist()

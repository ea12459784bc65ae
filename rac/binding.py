"""The C RAC core (firmware_c/src/core) from Python, through ctypes and a flat C shim.

`RacC` has the interface of `rac.reference.RacReference` (engage, step, mode, id_state,
id_error, theta), so the two run side by side on the same data (tests/test_rac_binding.py,
docs/rac_binding.md). Python never mirrors a C struct: the controller lives in an opaque
buffer and every value crosses firmware_c/bindings/rac_py.h as a double, a string or an
int, so the core's structs may change without touching this file.

The shared library is build/firmware_c/librac_py.so when CMake has built it and it is newer
than every source; otherwise this module compiles it into build/hil_rac/librac_py.so
(`cc -O2 -ffp-contract=off -fPIC -shared`, rebuilt when a source is newer, under a file
lock so that parallel pytest workers do not race). $RAC_PY_LIB names a library to use as is.
"""

from __future__ import annotations

import ctypes
import dataclasses
import fcntl
import json
import os
import shlex
import subprocess
import tempfile
import threading
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from rac.reference import PICK_KEYS, Design, Params, RacReference

Array = NDArray[np.float64]

ROOT = Path(__file__).resolve().parents[1]
FW = ROOT / "firmware_c"
CMAKE_LIB = ROOT / "build" / "firmware_c" / "librac_py.so"
OWN_LIB = ROOT / "build" / "hil_rac" / "librac_py.so"
CFLAGS = ["-std=c11", "-O2", "-ffp-contract=off", "-fPIC", "-shared"]
ABI_VERSION = 1

# rac_status (rac_types.h) and the shim's own codes (rac_py.h).
RAC_OK, RAC_E_ARG, RAC_E_SINGULAR, RAC_E_NONFINITE, RAC_E_RANGE = 0, -1, -2, -3, -4
RAC_PY_E_NAME, RAC_PY_E_VALUE, RAC_PY_E_CASE, RAC_PY_E_STATE = -10, -11, -12, -13
STATUS_NAMES = {
    RAC_OK: "RAC_OK", RAC_E_ARG: "RAC_E_ARG", RAC_E_SINGULAR: "RAC_E_SINGULAR",
    RAC_E_NONFINITE: "RAC_E_NONFINITE", RAC_E_RANGE: "RAC_E_RANGE",
    RAC_PY_E_NAME: "RAC_PY_E_NAME", RAC_PY_E_VALUE: "RAC_PY_E_VALUE",
    RAC_PY_E_CASE: "RAC_PY_E_CASE", RAC_PY_E_STATE: "RAC_PY_E_STATE",
}


def sources() -> list[Path]:
    """Every file the library is built from (headers included, for the mtime check)."""
    pats = [("src/core", "*.c"), ("src/core", "*.h"), ("include/rac", "*.h"),
            ("generated/design", "*.c"), ("generated/design", "*.h"),
            ("bindings", "*.c"), ("bindings", "*.h")]
    return sorted(p for d, pat in pats for p in (FW / d).glob(pat))


def _newest_source() -> float:
    return max(p.stat().st_mtime for p in sources())


def _fresh(lib: Path) -> bool:
    return lib.exists() and lib.stat().st_mtime >= _newest_source()


def build_library(out: Path = OWN_LIB) -> Path:
    """Compile the core, the design table and the shim into `out` unless it is fresh."""
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out.parent / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if _fresh(out):
            return out
        newest = _newest_source()  # before compiling: an edit during the build is newer
        c_files = [p for p in sources() if p.suffix == ".c"]
        fd, tmp = tempfile.mkstemp(prefix=".librac_py.", suffix=".so", dir=out.parent)
        os.close(fd)
        cmd = [*shlex.split(os.environ.get("CC", "cc")), *CFLAGS,
               f"-I{FW / 'include'}", f"-I{FW / 'generated' / 'design'}",
               *map(str, c_files), "-o", tmp, "-lm"]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            os.unlink(tmp)
            raise RuntimeError(f"building {out} failed:\n{shlex.join(cmd)}\n{res.stderr}")
        os.chmod(tmp, 0o755)
        os.utime(tmp, (newest, newest))
        os.replace(tmp, out)  # atomic: a process that loaded the old file keeps its inode
        return out


def library_path() -> Path:
    env = os.environ.get("RAC_PY_LIB")
    if env:
        return Path(env)
    if _fresh(CMAKE_LIB):
        return CMAKE_LIB
    return build_library()


_lib: ctypes.CDLL | None = None
_lib_lock = threading.Lock()


def _declare(lib: ctypes.CDLL) -> None:
    vp, cp, dp, u = ctypes.c_void_p, ctypes.c_char_p, ctypes.POINTER(ctypes.c_double), \
        ctypes.c_uint
    sigs: dict[str, tuple[object, list[object]]] = {
        "rac_py_abi_version": (u, []),
        "rac_py_sizeof": (ctypes.c_size_t, []),
        "rac_py_alignof": (ctypes.c_size_t, []),
        "rac_py_real_size": (ctypes.c_size_t, []),
        "rac_py_case_count": (u, []),
        "rac_py_case_name": (cp, [u]),
        "rac_py_param_count": (u, []),
        "rac_py_param_name": (cp, [u]),
        "rac_py_param_len": (u, [u]),
        "rac_py_set_param": (ctypes.c_int, [vp, cp, ctypes.c_double]),
        "rac_py_get_param": (ctypes.c_int, [vp, cp, dp]),
        "rac_py_defaults": (None, [vp]),
        "rac_py_check": (ctypes.c_int, [vp]),
        "rac_py_init": (ctypes.c_int, [vp, cp]),
        "rac_py_dims": (ctypes.c_int, [vp, ctypes.POINTER(u)]),
        "rac_py_set_database": (ctypes.c_int, [vp]),
        "rac_py_step": (ctypes.c_int, [vp, dp, dp]),
        "rac_py_engage": (None, [vp, ctypes.c_int]),
        "rac_py_fault": (None, [vp, ctypes.c_int]),
        "rac_py_report": (ctypes.c_int, [vp, dp, u]),
        "rac_py_report_name": (cp, [u]),
        "rac_py_theta": (ctypes.c_int, [vp, dp, u]),
        "rac_py_design_matrix": (ctypes.c_int, [vp, cp, dp, u]),
        "rac_py_state_vec": (ctypes.c_int, [vp, cp, dp, u]),
    }
    for name, (res, args) in sigs.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args


def library() -> ctypes.CDLL:
    """The loaded shim (built on first use)."""
    global _lib
    with _lib_lock:
        if _lib is None:
            path = library_path()
            lib = ctypes.CDLL(str(path))
            _declare(lib)
            if lib.rac_py_abi_version() != ABI_VERSION:
                raise RuntimeError(f"{path}: rac_py ABI {lib.rac_py_abi_version()}, "
                                   f"rac/binding.py expects {ABI_VERSION}")
            _lib = lib
        return _lib


def case_names() -> list[str]:
    lib = library()
    return [lib.rac_py_case_name(i).decode() for i in range(lib.rac_py_case_count())]


def param_names() -> dict[str, int]:
    """The C parameter table: rac_params field name -> element count."""
    lib = library()
    return {lib.rac_py_param_name(i).decode(): lib.rac_py_param_len(i)
            for i in range(lib.rac_py_param_count())}


def _dptr(a: Array) -> ctypes._Pointer:  # type: ignore[type-arg]
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


class RacC:
    """The C core for one case, one call of `step` per sample (cf. RacReference).

    design: a case name of the C design table, or a `Design` (which must equal the table's:
    the table is compiled in). params: every field of `Params` is set by name; a field the
    C table lacks is an error. c_params: values for C-only parameters (e.g. fade_time_s),
    by C name. Counters of the statuses `rac_step` returned: `n_nonfinite`, `n_singular`,
    `n_other_error`; `last_status` is the last one. `step` never raises on a status: the
    core's command is returned as the firmware would compute it.
    """

    def __init__(self, design: str | Design, params: Params | None = None,
                 c_params: dict[str, float] | None = None) -> None:
        self._lib = lib = library()
        name = design if isinstance(design, str) else design.name
        self.name = name
        self.prm = params if params is not None else Params()
        size, align = lib.rac_py_sizeof(), lib.rac_py_alignof()
        self._raw = ctypes.create_string_buffer(size + align)
        addr = ctypes.addressof(self._raw)
        self._buf = ctypes.c_void_p(addr + (-addr) % align)
        lib.rac_py_defaults(self._buf)
        values = self._param_values(name, self.prm)
        values.update(c_params or {})
        for key, value in values.items():
            self._set(key, value)
        if name not in case_names():
            raise ValueError(f"unknown case {name!r}: the C design table has "
                             f"{', '.join(case_names())}")
        st = lib.rac_py_init(self._buf, name.encode())
        if st == RAC_E_RANGE:
            raise ValueError(f"case {name!r}: parameters rejected by rac_params_check "
                             f"(RAC_E_RANGE): {self._rejected(values)}")
        if st != RAC_OK:
            raise ValueError(f"case {name!r}: rac_init failed with {STATUS_NAMES.get(st, st)}")
        dims = (ctypes.c_uint * 4)()
        lib.rac_py_dims(self._buf, dims)
        self.p, self.m, self.q, self.nphi = (int(v) for v in dims)
        self._u = np.zeros(self.m)
        self._y = np.zeros(self.p)
        if isinstance(design, Design):
            self._check_design(design)

    # --- parameters -----------------------------------------------------------------
    @staticmethod
    def _param_values(name: str, prm: Params) -> dict[str, float]:
        known = param_names()
        out: dict[str, float] = {}
        for f in dataclasses.fields(prm):
            if f.name not in known:
                raise ValueError(f"case {name!r}: Params.{f.name} has no C counterpart: add "
                                 "it to the "
                                 "parameter table in firmware_c/bindings/rac_py.c "
                                 "once rac_params has it")
            v = np.asarray(getattr(prm, f.name), dtype=float)
            if v.ndim == 0:
                out[f.name] = float(v)
            else:
                if v.size != known[f.name]:
                    raise ValueError(f"case {name!r}: Params.{f.name} has {v.size} values, "
                                     f"C expects {known[f.name]}")
                for i, x in enumerate(v):
                    out[f"{f.name}[{i}]"] = float(x)
        return out

    def _set(self, key: str, value: float) -> None:
        st = self._lib.rac_py_set_param(self._buf, key.encode(), float(value))
        if st == RAC_PY_E_NAME:
            raise ValueError(f"case {self.name!r}: no C parameter {key!r} "
                             f"(known: {', '.join(param_names())})")
        if st == RAC_PY_E_VALUE:
            raise ValueError(f"case {self.name!r}: parameter {key}={value!r} is not a value "
                             "of its C type (finite; whole number for integers; 0/1 for flags)")

    def _rejected(self, values: dict[str, float]) -> str:
        """Which values rac_params_check rejects, each alone on top of the C defaults."""
        lib = self._lib
        probe = ctypes.create_string_buffer(lib.rac_py_sizeof() + lib.rac_py_alignof())
        addr = ctypes.addressof(probe)
        buf = ctypes.c_void_p(addr + (-addr) % lib.rac_py_alignof())
        bad = []
        for key, value in values.items():
            lib.rac_py_defaults(buf)
            lib.rac_py_set_param(buf, key.encode(), float(value))
            if lib.rac_py_check(buf) == RAC_E_RANGE:
                bad.append(f"{key}={value:g}")
        return ", ".join(bad) if bad else "a combination of values"

    def get_param(self, key: str) -> float:
        out = ctypes.c_double()
        if self._lib.rac_py_get_param(self._buf, key.encode(), ctypes.byref(out)) != 0:
            raise ValueError(f"case {self.name!r}: no C parameter {key!r}")
        return out.value

    # --- design ---------------------------------------------------------------------
    def design_matrix(self, which: str) -> Array:
        """"theta0", "L0", "K1" or "K2" of the compiled-in design table."""
        pq, mw = self.p * self.q, self.m * (self.q - 1)
        shape = {"theta0": (self.p, self.nphi), "L0": (pq, pq), "K1": (self.m, pq),
                 "K2": (self.m, mw)}[which]
        out = np.zeros(shape)
        n = self._lib.rac_py_design_matrix(self._buf, which.encode(), _dptr(out), out.size)
        if n != out.size:
            raise RuntimeError(f"rac_py_design_matrix({which}) returned {n}")
        return out

    def _check_design(self, d: Design) -> None:
        if (d.p, d.m, d.q) != (self.p, self.m, self.q):
            raise ValueError(f"case {d.name!r}: Design has p, m, q = {d.p}, {d.m}, {d.q}, "
                             f"the C table {self.p}, {self.m}, {self.q}")
        for which in ("theta0", "L0", "K1", "K2"):
            if not np.array_equal(self.design_matrix(which), getattr(d, which)):
                raise ValueError(f"case {d.name!r}: Design.{which} differs from the compiled "
                                 "design table (regenerate with `make generate`)")

    # --- the RacReference interface ---------------------------------------------------
    def set_database(self) -> None:
        """Block 5 over the whole compiled design table (rac_set_database)."""
        st = self._lib.rac_py_set_database(self._buf)
        if st != 0:
            raise ValueError(f"rac_set_database failed (status {st})")

    @property
    def selected(self) -> int:
        return int(self._rep("selected"))

    @property
    def pick(self) -> dict[str, float]:
        """Block 5's result at the last switch-on (rac_report; RacReference.pick)."""
        r = self.report
        return {k: r[k] for k in PICK_KEYS}

    def engage(self, on: bool) -> None:
        self._lib.rac_py_engage(self._buf, int(bool(on)))

    def fault(self, on: bool) -> None:
        self._lib.rac_py_fault(self._buf, int(bool(on)))

    def step(self, y: Array) -> Array:
        yv = np.asarray(y, dtype=float).ravel()
        if yv.size < self.p:
            raise ValueError(f"step: {yv.size} sensor values, case {self.name!r} needs {self.p}")
        self._y[:] = yv[: self.p]
        self._lib.rac_py_step(self._buf, _dptr(self._y), _dptr(self._u))
        return self._u.copy()

    @property
    def report(self) -> dict[str, float]:
        lib = self._lib
        n = lib.rac_py_report(self._buf, None, 0)
        out = np.zeros(n)
        lib.rac_py_report(self._buf, _dptr(out), n)
        return {lib.rac_py_report_name(i).decode(): float(out[i]) for i in range(n)}

    def _rep(self, key: str) -> float:
        return self.report[key]

    @property
    def mode(self) -> int:
        return int(self._rep("mode"))

    @property
    def id_state(self) -> int:
        return int(self._rep("id_state"))

    @property
    def id_error(self) -> float:
        return self._rep("id_error")

    @property
    def case_id(self) -> int:
        return int(self._rep("case_id"))

    @property
    def samples(self) -> int:
        return int(self._rep("samples"))

    @property
    def switch_on_sample(self) -> int:
        return int(self._rep("switch_on_sample"))

    @property
    def switch_cause(self) -> int:
        return int(self._rep("switch_cause"))

    @property
    def last_status(self) -> int:
        return int(self._rep("last_status"))

    @property
    def n_nonfinite(self) -> int:
        return int(self._rep("n_nonfinite"))

    @property
    def n_singular(self) -> int:
        return int(self._rep("n_singular"))

    @property
    def n_other_error(self) -> int:
        return int(self._rep("n_other_error"))

    @property
    def theta(self) -> Array:
        out = np.zeros((self.p, self.nphi))
        n = self._lib.rac_py_theta(self._buf, _dptr(out), out.size)
        if n != out.size:
            raise RuntimeError(f"rac_py_theta returned {n}")
        return out

    # --- internal state (read only) -------------------------------------------------
    def state_vec(self, which: str) -> Array:
        """Y, Yhat, W, phi_prev, win_phi, win_y, u_last, env_hist, engaged, fault, fade,
        env, stable_samples, osc_samples, since_on, env_ref, diverged, hist_fill, logoff_sq,
        logoff_mat, mpe_pending (see rac_py_state_vec in rac_py.h); win_* as (count, n)
        arrays."""
        lib = self._lib
        n = lib.rac_py_state_vec(self._buf, which.encode(), None, 0)
        if n < 0:
            raise ValueError(f"no C state {which!r}")
        out = np.zeros(n)
        if n:
            lib.rac_py_state_vec(self._buf, which.encode(), _dptr(out), n)
        if which == "win_phi":
            return out.reshape(-1, self.nphi)
        if which == "win_y":
            return out.reshape(-1, self.p)
        return out

    def load_into(self, ref: RacReference) -> None:
        """Give a RacReference this controller's state (the parts the reference has), so
        that the next `step` of both starts from the same state: a one-step comparison
        that rounding differences cannot accumulate into."""
        ref.theta = self.theta
        ref.Y = self.state_vec("Y")
        ref.Yhat = self.state_vec("Yhat")
        ref.W = self.state_vec("W")
        phi_prev = self.state_vec("phi_prev")
        ref.phi_prev = phi_prev if phi_prev.size else None
        ref.win_phi = [r.copy() for r in self.state_vec("win_phi")]
        ref.win_y = [r.copy() for r in self.state_vec("win_y")]
        ref.mode = self.mode
        ref.id_state = self.id_state
        ref.id_error = self.id_error
        ref.engaged = bool(self.state_vec("engaged")[0])
        ref.u_last = self.state_vec("u_last")
        ref.fade = float(self.state_vec("fade")[0])
        ref.fault_active = bool(self.state_vec("fault")[0])
        ref.stable_samples = int(self.state_vec("stable_samples")[0])
        ref.since_on = int(self.state_vec("since_on")[0])
        ref.env_ref = float(self.state_vec("env_ref")[0])
        ref.diverged = bool(self.state_vec("diverged")[0])
        ref.env_on = float(self.state_vec("env_on")[0])
        ref.gate_pending = bool(self.state_vec("gate_pending")[0])
        ref.act_n = int(self.state_vec("act_n")[0])
        ref.gate_scan = int(self.state_vec("gate_scan")[0])
        ref.gate_best = int(self.state_vec("gate_best")[0])
        ref.gate_best_error = float(self.state_vec("gate_best_error")[0])
        ref.hist_fill = int(self.state_vec("hist_fill")[0])
        ref.logoff_sq = int(self.state_vec("logoff_sq")[0])
        pq = ref.d.p * ref.d.q
        ref.logoff_mat = self.state_vec("logoff_mat").reshape(pq, pq)
        # an MPE update under way: its window is the one the C core holds now (the next step
        # pushes a sample before it finishes), so the reference redoes the solve on it
        ref.mpe_snap = None
        if self.state_vec("mpe_pending")[0]:
            phi, yw = np.array(ref.win_phi).T, np.array(ref.win_y).T
            dtheta = ref.dtheta_of(phi, yw)
            if dtheta is not None:
                ref.mpe_snap = (phi, yw, dtheta)
        # block 8 (switch-on) state, where the reference has it
        if hasattr(ref, "peaks"):
            ref.peaks = [float(v) for v in self.state_vec("env_hist")]
        if hasattr(ref, "osc_samples"):
            ref.osc_samples = int(self.state_vec("osc_samples")[0])
        if hasattr(ref, "switch_cause"):
            ref.switch_cause = self.switch_cause
        ref.env = float(self.state_vec("env")[0])


# --- shared test vectors (tests/vectors/rac_*.json, tools/make_rac_vectors.py) -------------

VECTOR_DIR = ROOT / "tests" / "vectors"
VECTOR_FORMAT = "ase-hil-rac-vector/1"


@dataclasses.dataclass
class Vector:
    """One recorded closed-loop run of the reference: per sample k, the events applied
    before step k, the controller input y (NaN where a sample was corrupted) and the
    reference's u, mode, id_state and id_error after step k."""

    name: str
    case: str
    params: Params
    c_params: dict[str, float]
    events: dict[int, list[dict[str, object]]]
    y: Array
    u: Array
    mode: NDArray[np.int64]
    id_state: NDArray[np.int64]
    id_error: Array
    doc: dict[str, object]

    def __len__(self) -> int:
        return len(self.y)


def _nan(x: object) -> float:
    return float("nan") if x is None else float(x)  # type: ignore[arg-type]


def params_from_json(d: dict[str, object]) -> Params:
    kw: dict[str, object] = {}
    for f in dataclasses.fields(Params):
        if f.name in d:
            v = d[f.name]
            kw[f.name] = np.array(v, dtype=float) if isinstance(v, list) else v
    return Params(**kw)  # type: ignore[arg-type]


def params_to_json(prm: Params) -> dict[str, object]:
    out: dict[str, object] = {}
    for f in dataclasses.fields(prm):
        v = getattr(prm, f.name)
        out[f.name] = [float(x) for x in v] if isinstance(v, np.ndarray) else v
    return out


def load_vector(path: str | Path) -> Vector:
    doc = json.loads(Path(path).read_text())
    if doc.get("format") != VECTOR_FORMAT:
        raise ValueError(f"{path}: not a {VECTOR_FORMAT} file")
    events: dict[int, list[dict[str, object]]] = {}
    for ev in doc["events"]:
        events.setdefault(int(ev["k"]), []).append(ev)
    s = doc["samples"]
    return Vector(
        name=doc["name"], case=doc["case"], params=params_from_json(doc["params"]),
        c_params=dict(doc.get("c_params", {})), events=events,
        y=np.array([[_nan(v) for v in r["y"]] for r in s]),
        u=np.array([[_nan(v) for v in r["u"]] for r in s]),
        mode=np.array([r["mode"] for r in s], dtype=np.int64),
        id_state=np.array([r["id_state"] for r in s], dtype=np.int64),
        id_error=np.array([_nan(r["id_error"]) for r in s]),
        doc={k: v for k, v in doc.items() if k != "samples"})


def vector_paths() -> list[Path]:
    return sorted(VECTOR_DIR.glob("rac_*.json"))


def apply_events(ctl: object, events: list[dict[str, object]]) -> list[str]:
    """Apply a sample's events (engage, fault) to a controller; returns the events the
    controller has no method for."""
    missing = []
    for ev in events:
        for key in ("engage", "fault"):
            if key in ev:
                fn = getattr(ctl, key, None)
                if callable(fn):
                    fn(bool(ev[key]))
                else:
                    missing.append(key)
    return missing

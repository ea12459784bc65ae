"""Time integration of one plant case: ASE state space + actuators + friction + sensors.

The linear part (ASE states, surface positions and rates) is discretised exactly (zero-order
hold through the matrix exponential) over a sub-step h = dt / n_sub. The nonlinear parts are
applied between sub-steps: the friction force is evaluated at the start of each sub-step and
held over it, and the actuators' rate and position limits project the surface states back
inside their bounds. With no friction and no limit active, n_sub exact sub-steps compose to
the exact ZOH discretisation over dt (tested against scipy).

Sensor sample k is taken at plant time k*dt from the state then (including the surfaces'
position and rate, which the accelerometers feel through the aerodynamic forces), so a
command computed from sample k acts on the interval [k*dt, (k+1)*dt).

Fault injection (the scenario timeline): `set_case` switches the model with the state kept
(damage, store change); `set_stuck` freezes one surface's actuator; a vertical gust velocity
(from `DrydenGust`) enters through the case's gust input column `b_gust` where the case has
one (an optional attribute of the case: the state derivative per m/s of gust velocity), held
over the sample period like the commands. The accelerometers also feel the gust force at once:
the case's optional `d_gust` (sensor units per m/s) adds the gust held over the period that
ends at the sample (the same instant as the state the sample is taken from).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import expm, solve_discrete_lyapunov

from plant_server import plant_kernel
from plant_server.aeroelastic.statespace import least_stable
from plant_server.case import FRICTION_ZETA_MAX, AseCase

Array = NDArray[np.float64]
DEG = np.pi / 180.0


@dataclass(frozen=True)
class LinearPlant:
    """Continuous linear system z' = F z + G_u u_cmd + G_f f with z = [x; delta; delta_dot]."""

    f: Array
    g_u: Array     # input: surface commands [rad]
    g_f: Array     # input: friction modal accelerations
    c: Array       # sensor outputs from z
    n_ase: int


def linear_plant(case: AseCase) -> LinearPlant:
    n = case.n_states
    nm = case.n_modes
    m = len(case.actuators)
    wn = np.array([a.wn_rad_s for a in case.actuators])
    zeta = np.array([a.zeta for a in case.actuators])
    nz = n + 2 * m
    f = np.zeros((nz, nz))
    f[:n, :n] = case.a
    f[:n, n:n + m] = case.b_pos
    f[:n, n + m:] = case.b_rate
    f[n:n + m, n + m:] = np.eye(m)
    f[n + m:, n:n + m] = -np.diag(wn**2)
    f[n + m:, n + m:] = -np.diag(2 * zeta * wn)
    g_u = np.zeros((nz, m))
    g_u[n + m:] = np.diag(wn**2)
    g_f = np.zeros((nz, nm))
    g_f[nm:2 * nm] = np.eye(nm)
    c = np.hstack([case.c, case.d_pos, case.d_rate])
    return LinearPlant(f=f, g_u=g_u, g_f=g_f, c=c, n_ase=n)


def zoh(f: Array, g: Array, h: float) -> tuple[Array, Array]:
    """Exact zero-order-hold discretisation (Van Loan block exponential)."""
    nz, ni = g.shape
    blk = np.zeros((nz + ni, nz + ni))
    blk[:nz, :nz] = f * h
    blk[:nz, nz:] = g * h
    e = expm(blk)
    return e[:nz, :nz], e[:nz, nz:]


def discrete_design_model(case: AseCase, dt: float) -> tuple[Array, Array, Array]:
    """(A, B, C) at the sample rate from surface commands [deg] to sensors, linear part only.

    This is what an offline design step sees of the plant: the exact ZOH model including the
    actuators' linear dynamics, without limits, friction or noise.
    """
    lin = linear_plant(case)
    ad, bd = zoh(lin.f, lin.g_u, dt)
    return ad, bd * DEG, lin.c


class PlantDynamics:
    """Integrates one case; the state is continuous across `set_case` (damage events)."""

    def __init__(self, case: AseCase, dt: float, n_sub: int = 16,
                 rng: np.random.Generator | None = None, noise: bool = True) -> None:
        if n_sub < 1:
            raise ValueError("n_sub must be >= 1")
        self.dt = dt
        self.n_sub = n_sub
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.noise_draws = NormalStream(self.rng)
        """The sensors' noise, drawn from rng in blocks and taken in order."""
        self.noise = noise
        self.case = case
        self._stuck: dict[int, float] = {}
        self._gust_held = 0.0           # the gust (m/s) held over the last sample period
        self._prepare(case)
        self.z = np.zeros(self.lin.f.shape[0])
        self.stick_filtered = 0.0   # the FCS's stick prefilter state (fcs_step), inches

    def _prepare(self, case: AseCase) -> None:
        self.lin = linear_plant(case)
        h = self.dt / self.n_sub
        g_gust = gust_column(case)
        g_g = np.zeros((self.lin.f.shape[0], 1))
        if g_gust is not None:
            g_g[:case.n_states, 0] = g_gust
        g = np.hstack([self.lin.g_u, self.lin.g_f, g_g])
        self._phi, gam = zoh(self.lin.f, g, h)
        m = len(case.actuators)
        nm = case.n_modes
        self._gam_u = gam[:, :m]
        self._gam_f = gam[:, m:m + nm]
        self._gam_g = gam[:, m + nm]
        self.gust_supported = g_gust is not None
        d_gust = gust_feedthrough(case)
        self._d_gust = d_gust if d_gust is not None and g_gust is not None else None
        self._m = m
        self._n = case.n_states
        self._pos_lim = np.array([a.pos_limit_deg for a in case.actuators]) * DEG
        self._rate_lim = np.array([a.rate_limit_deg_s for a in case.actuators]) * DEG
        self._sensor_noise = np.array([s.noise_std for s in case.sensors])
        self._sensor_bias = np.array([s.bias for s in case.sensors])
        self._sensor_q = np.array([s.quantum for s in case.sensors])
        # sense()'s quantiser, its masks made once (a sample's few numpy calls are its cost)
        self._q_on = self._sensor_q > 0
        self._q_all = bool(self._q_on.all())
        self._q_safe = np.where(self._q_on, self._sensor_q, 1.0)
        self._rate_lo = -self._rate_lim
        self._pos_lo = -self._pos_lim
        self._pos_slice = slice(self._n, self._n + m)
        self._rate_slice = slice(self._n + m, self._n + 2 * m)
        # friction_force's constants per law: (mode, index of its velocity in z, k, the cap on
        # c, b), each as the law's expression evaluates it left to right, so that k v v is
        # the very product ((8/3) zeta_ref / (omega a_ref^2)) v v always was (bit for bit)
        self._friction = [
            (fr.mode, nm + fr.mode,
             (8.0 / 3.0) * fr.zeta_ref / (fr.omega_rad_s * fr.a_ref * fr.a_ref),
             2.0 * FRICTION_ZETA_MAX * fr.omega_rad_s, float(self._gam_f[nm + fr.mode, fr.mode]))
            for fr in case.friction]
        self._kernel = self._checked_kernel()

    def _checked_kernel(self) -> plant_kernel.Kernel | None:
        """The C loop for this case's matrices if it reproduces the numpy loop bit for bit
        (plant_server/plant_kernel.py); None: the numpy loop."""
        if plant_kernel.status() != "c":
            return None
        kern = plant_kernel.Kernel(self._phi, self._gam_f, self._n, self._m, self._pos_lim,
                                   self._rate_lim, self._friction, gam_u=self._gam_u,
                                   gam_g=self._gam_g if self.gust_supported else None,
                                   c=self.lin.c, d_gust=self._d_gust, bias=self._sensor_bias,
                                   noise_std=self._sensor_noise, quantum=self._sensor_q,
                                   noise=self.noise)
        rng = np.random.default_rng(20)
        nz = self._phi.shape[0]
        scale = np.concatenate([np.full(self._n, 0.05), 1.5 * self._pos_lim,
                                1.5 * self._rate_lim])
        for trial in range(4):      # inside and beyond the limits, one surface held
            z0 = rng.standard_normal(nz) * scale
            gu = self._gam_u @ (rng.standard_normal(self._m) * 2.0 * self._pos_lim)
            stuck = {trial % self._m: 0.01} if trial % 2 else {}
            for limits in (True, False):
                zn = z0.copy()
                saved, self._stuck = self._stuck, stuck
                try:
                    zn = self._substeps_numpy(zn, gu, limits)
                finally:
                    self._stuck = saved
                kern.set_stuck(stuck)
                zc = kern.advance(z0, gu, self.n_sub, limits)
                if zc.tobytes() != zn.tobytes():
                    plant_kernel.refuse(f"case {self.case.name}: the C loop differs from numpy "
                                        f"by {float(np.max(np.abs(zc - zn))):.3g}")
                    return None
                # what step() and sense_sensors() fly: from the commands in degrees, a gust
                u = rng.standard_normal(self._m) * 2.0 * self._pos_lim / DEG
                gust = float(rng.standard_normal()) * 3.0 if trial >= 2 else 0.0
                held = gust if self.gust_supported else 0.0
                saved, self._stuck = self._stuck, stuck
                try:
                    zn = self._substeps_numpy(z0.copy(), self._input_numpy(u, limits, held),
                                              limits)
                finally:
                    self._stuck = saved
                zc = kern.sample(z0, u, DEG, held, self.n_sub, limits)
                draws = rng.standard_normal(self.lin.c.shape[0] + 4)
                yn = self._sensors_numpy(z0, held, draws, 4 - trial)
                yc = kern.sense(z0, held, draws.ctypes.data, 4 - trial)
                if zc.tobytes() != zn.tobytes() or np.array(yc).tobytes() != \
                        np.array(yn).tobytes():
                    plant_kernel.refuse(f"case {self.case.name}: the C sample or sensors differ "
                                        f"from numpy")
                    return None
        kern.set_stuck(self._stuck)
        return kern

    def set_case(self, case: AseCase) -> None:
        """Switch the model (e.g. damage) keeping the physical state continuous."""
        if case.n_states != self.case.n_states:
            raise ValueError("a damage case must keep the state dimension")
        self.case = case
        self._prepare(case)

    def critical_mode_state(self, tip_m: float) -> Array:
        """ASE state of the least-stable oscillatory eigenvector, at the phase where the
        wing-tip LE displacement of the whole mode shape is at its peak, scaled so that it is
        this displacement (m): the same measure as the friction law's amplitude (database.py
        friction_for), so a disturbance of the LCO's own tip amplitude starts on the LCO.

        A disturbance along the critical mode itself starts the run on the hump (or flutter)
        mode without the transient of a disturbance of one modal coordinate alone.
        """
        c = self.case
        ev, vec = np.linalg.eig(c.a)
        v = vec[:, least_stable(ev)]
        tip = complex(c.mode_tip_m @ v[:c.n_modes])
        if abs(tip) < 1e-12 * float(np.linalg.norm(v)):
            raise ValueError(f"{c.name}: the critical mode does not move the wing tip")
        return np.real(v / tip) * tip_m                    # tip displacement: real, tip_m

    def set_modal_state(self, eta: Array, eta_dot: Array) -> None:
        nm = self.case.n_modes
        self.z[:nm] = eta
        self.z[nm:2 * nm] = eta_dot

    @property
    def surface_pos_deg(self) -> Array:
        return self.z[self._n:self._n + self._m] / DEG

    @property
    def surface_rate_deg_s(self) -> Array:
        return self.z[self._n + self._m:] / DEG

    @property
    def kernel(self) -> plant_kernel.Kernel | None:
        """The C kernel of this case's matrices, or None (the numpy loop)."""
        return self._kernel

    @property
    def gust_held(self) -> float:
        """The gust (m/s) held over the last sample period (sense() reads its feedthrough)."""
        return self._gust_held

    def adopt_kernel_state(self) -> None:
        """Take the state the C kernel's buffer holds after it flew samples itself, each
        with no gust (plant_exchange's block of samples)."""
        if self._kernel is None:
            raise RuntimeError("no C kernel")
        self.z = self._kernel.z_buffer.copy()
        self._gust_held = 0.0

    def surface_state_deg(self) -> tuple[list[float], list[float]]:
        """(surface_pos_deg, surface_rate_deg_s) as Python floats, in one division."""
        both = (self.z[self._n:] / DEG).tolist()
        return both[:self._m], both[self._m:]

    def friction_force(self, z: Array) -> Array:
        """Modal friction forces over the next sub-step (see `Friction` for the law).

        Velocity-cubed damping f = -k v^3 (c = k v^2 capped at 2 FRICTION_ZETA_MAX omega), applied
        implicitly: with b the sub-step's velocity
        change per unit modal force, f = -c v / (1 + b c), c = k v^2. An explicit force
        would overshoot and blow up once b c > 2 (a large transient); the implicit one can
        only slow the mode down, for any amplitude.
        """
        f = np.zeros(self.case.n_modes)
        for mode, vi, k, cap, b in self._friction:
            v = float(z[vi])
            c = min(k * v * v, cap)
            f[mode] -= c * v / (1.0 + b * c)
        return f

    def set_stuck(self, surface: int, pos_deg: float | None) -> None:
        """Freeze surface `surface` at `pos_deg` (rate 0) from now on; None releases it."""
        if not 0 <= surface < self._m:
            raise ValueError(f"no surface {surface}")
        if pos_deg is None:
            self._stuck.pop(surface, None)
        else:
            self._stuck[surface] = float(pos_deg) * DEG
            self.z[self._n + surface] = self._stuck[surface]
            self.z[self._n + self._m + surface] = 0.0
        if self._kernel is not None:
            self._kernel.set_stuck(self._stuck)

    @property
    def stuck(self) -> dict[int, float]:
        """Stuck surfaces: index -> position in degrees."""
        return {i: p / DEG for i, p in self._stuck.items()}

    def fcs_step(self, stick_in: float = 0.0) -> Array:
        """The case's existing flight-control law (if any) for this sample: its surface
        commands in degrees, from the state now and the pilot's stick (inches) through the
        command prefilter, which this call advances by one sample (call it once per step)."""
        c = self.case
        if c.fcs_k is None or c.fcs_stick is None:
            return np.zeros(self._m)
        tau = c.fcs_stick_prefilter_s
        a = float(np.exp(-self.dt / tau)) if tau > 0 else 0.0
        self.stick_filtered = a * self.stick_filtered + (1.0 - a) * float(stick_in)
        return (c.fcs_k @ self.z[:self._n] + c.fcs_stick * self.stick_filtered) / DEG

    def step(self, u_cmd_deg: Array, limits: bool = True, gust_mps: float = 0.0) -> None:
        """Advance one sample period with the surface commands (and the gust) held."""
        # The sub-step loop is the plant's cost in a lockstep run (16 sub-steps a sample):
        # in C where plant_kernel checked it bit for bit against numpy, else numpy's ufuncs
        # and ndarray methods called directly (no np.clip/np.any wrappers), the same
        # arithmetic in the same order (clip = min(max(x, lo), hi)) as before either way.
        self._gust_held = float(gust_mps) if self.gust_supported else 0.0
        if self._kernel is not None:       # the whole sample in C; a new array, as numpy's
            self.z = self._kernel.sample(self.z, u_cmd_deg, DEG, self._gust_held, self.n_sub,
                                         limits)
        else:
            self.z = self._substeps_numpy(
                self.z, self._input_numpy(u_cmd_deg, limits, self._gust_held), limits)

    def _input_numpy(self, u_cmd_deg: Array, limits: bool, gust_held: float) -> Array:
        """The sample's input term gu of the sub-steps (the C kernel's plant_kernel_sample
        is checked against it)."""
        u = np.asarray(u_cmd_deg, dtype=float) * DEG
        if limits:
            u = np.minimum(np.maximum(u, self._pos_lo), self._pos_lim)
        gu = self._gam_u @ u
        if gust_held:
            gu = gu + self._gam_g * gust_held
        return gu

    def _substeps_numpy(self, z: Array, gu: Array, limits: bool) -> Array:
        """The sub-step loop in numpy: the reference the C loop is checked against."""
        phi, gam_f = self._phi, self._gam_f
        friction = self._friction
        pos_s, rate_s = self._pos_slice, self._rate_slice
        pos_lim, rate_lo, rate_hi = self._pos_lim, self._rate_lo, self._rate_lim
        stuck = self._stuck
        n, m = self._n, self._m
        for _ in range(self.n_sub):
            z = phi @ z + gu
            if friction:
                z = z + gam_f @ self.friction_force(z)
            if limits:
                rate = z[rate_s]
                np.maximum(rate, rate_lo, out=rate)
                np.minimum(rate, rate_hi, out=rate)
                pos = z[pos_s]
                hit = np.abs(pos) > pos_lim
                if hit.any():
                    pos[hit] = np.sign(pos[hit]) * pos_lim[hit]
                    rate[hit] = 0.0
            for i, p in stuck.items():
                z[n + i] = p
                z[n + m + i] = 0.0
        return z

    def outputs_true(self) -> Array:
        return self._outputs(self.z, self._gust_held)

    def _outputs(self, z: Array, gust_held: float) -> Array:
        y = self.lin.c @ z
        if self._d_gust is not None and gust_held:
            y = y + self._d_gust * gust_held
        return y

    def sense(self) -> Array:
        """Sensor readings now: true outputs + bias + white noise, quantised."""
        return self._sense_numpy(self.z, self._gust_held,
                                 self.noise_draws.take(self.lin.c.shape[0])
                                 if self.noise else None)

    def sense_sensors(self, n_total: int) -> list[float]:
        """sense() as Python floats, then, up to n_total, the fuselage sensors of a case
        without rigid-body states: they read noise about 0 (std 0.01), quantised to 0.005 as
        float(round(x) * 0.005) (bit for bit, the sign of a zero kept). The draws are taken
        in that order: the case's sensors' (if noise is on), then the fuselage's."""
        n_fus = max(0, n_total - self.lin.c.shape[0])
        count = (self.lin.c.shape[0] if self.noise else 0) + n_fus
        if self._kernel is not None:
            return self._kernel.sense(self.z, self._gust_held,
                                      self.noise_draws.take_address(count), n_fus)
        return self._sensors_numpy(self.z, self._gust_held, self.noise_draws.take(count),
                                   n_fus)

    def _sensors_numpy(self, z: Array, gust_held: float, draws: Array, n_fus: int
                       ) -> list[float]:
        """sense_sensors() in numpy and Python (the C kernel is checked against it)."""
        n_out = self.lin.c.shape[0]
        vals = self._sense_numpy(z, gust_held,
                                 draws[:n_out] if self.noise else None).tolist()
        for d in draws[n_out if self.noise else 0:][:n_fus].tolist():
            x = d * 0.01 / 0.005
            r = round(x)
            vals.append(r * 0.005 if r else math.copysign(0.0, x))
        return vals

    def _sense_numpy(self, z: Array, gust_held: float, draws: Array | None) -> Array:
        y = self._outputs(z, gust_held) + self._sensor_bias
        if draws is not None:
            y = y + draws * self._sensor_noise
        # np.where(q > 0, np.round(y / q) * q, y), bit for bit (np.round is rint at 0
        # decimals), in fewer calls: the masks are _prepare's
        yq = np.rint(y / self._q_safe) * self._sensor_q
        if self._q_all:
            return yq
        return np.where(self._q_on, yq, y)


class NormalStream:
    """A generator's standard normal draws, drawn in blocks and taken in order: the same
    values as one draw call per sample (the generator fills an array one normal at a time),
    at one numpy call per block instead of per sample."""

    BLOCK = 4096

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self._buf = np.empty(0)
        self._pos = 0

    def _ensure(self, n: int) -> None:
        if self._pos + n > self._buf.size:
            rest = self._buf[self._pos:]
            self._buf = np.concatenate([rest, self.rng.standard_normal(max(self.BLOCK, n))])
            self._pos = 0
            self._addr = self._buf.ctypes.data

    def take(self, n: int) -> Array:
        """The next n draws (a view: read it before the next take)."""
        self._ensure(n)
        out = self._buf[self._pos:self._pos + n]
        self._pos += n
        return out

    def give_back(self, n: int) -> None:
        """Untake the last n draws taken (a block of samples that stopped early)."""
        if not 0 <= n <= self._pos:
            raise ValueError(f"cannot give back {n} draws of {self._pos} taken")
        self._pos -= n

    def take_address(self, n: int) -> int:
        """take(n) as the address of its first float64 (for the C kernel)."""
        self._ensure(n)
        addr = self._addr + 8 * self._pos
        self._pos += n
        return addr


def _case_vector(case: AseCase, attr: str, size: int) -> Array | None:
    """An optional per-case vector attribute, checked: None if absent."""
    v = getattr(case, attr, None)
    if v is None:
        return None
    vec = np.asarray(v, dtype=float).reshape(-1)
    if vec.shape != (size,) or not np.all(np.isfinite(vec)):
        raise ValueError(f"case {case.name}: {attr} must be {size} finite numbers")
    return vec


def gust_column(case: AseCase) -> Array | None:
    """The case's gust input column (state derivative per m/s of vertical gust), if any."""
    return _case_vector(case, "b_gust", case.n_states)


def gust_feedthrough(case: AseCase) -> Array | None:
    """The sensors' direct feedthrough of the gust (sensor units per m/s), if the case has one."""
    return _case_vector(case, "d_gust", case.n_outputs)


class DrydenGust:
    """Vertical Dryden turbulence (MIL-F-8785C form), one value per sample.

    w_g = H(s) n with H(s) = sqrt(L/(pi V)) (1 + sqrt(3) tau s) / (1 + tau s)^2, tau = L/V,
    driven by white noise; discretised exactly (ZOH) at the sample time and scaled so that the
    stationary RMS of w_g is `intensity_m_s`. Starts from the stationary distribution, so the
    gust has its full intensity from the first sample. A representative filter, not a
    certification-grade turbulence model.
    """

    def __init__(self, intensity_m_s: float, scale_length_m: float, speed_mps: float, dt: float,
                 rng: np.random.Generator) -> None:
        if not (intensity_m_s > 0 and scale_length_m > 0 and speed_mps > 0 and dt > 0):
            raise ValueError("Dryden gust: intensity, scale length, speed and dt must be > 0")
        tau = scale_length_m / speed_mps
        gain = np.sqrt(scale_length_m / (np.pi * speed_mps))
        a = np.array([[0.0, 1.0], [-1.0 / tau**2, -2.0 / tau]])
        b = np.array([[0.0], [1.0]])
        self._c = gain * np.array([1.0 / tau**2, np.sqrt(3.0) / tau])
        self._ad, bd = zoh(a, b, dt)
        self._bd = bd[:, 0]
        p = solve_discrete_lyapunov(self._ad, np.outer(self._bd, self._bd))
        var_unit = float(self._c @ p @ self._c)
        self._scale = intensity_m_s / np.sqrt(var_unit)
        self._rng = rng
        self._x = np.linalg.cholesky(p + 1e-30 * np.eye(2)) @ rng.standard_normal(2)

    def step(self) -> float:
        """The gust velocity for this sample (m/s), then advance one sample."""
        w = float(self._c @ self._x) * self._scale
        self._x = self._ad @ self._x + self._bd * self._rng.standard_normal()
        return w

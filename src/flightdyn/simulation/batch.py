"""Many non-linear trajectories at once: one compiled fixed-step integrator of eq. (3).

:func:`simulate_batch` flies ``n_runs`` trajectories of the non-linear model on the same time
grid with the classical fourth-order Runge–Kutta method: the state of every run is one row of an
``(n_runs, 6)`` array, and the compiled loop integrates the runs on both cores. The runs may
differ in everything: trim (aircraft, flight condition, m_s, k_m), configuration flown, initial
deviation, input signal and PHR feedback gain. There is no Python loop over the runs or the steps.

Integrator
----------
Classical RK4 with a fixed step h (every run sees the same time grid), compiled by numba
(:mod:`flightdyn.simulation.rk4`): the right-hand side is the model's single source,
:func:`flightdyn.model.equations.derivative` (eq. (3) with δ_el = 0, SPEC decision 5), and the
runs are shared between the cores (``prange``), each integrated on its own with no allocation
per step. Inputs and outputs are ``(n_runs, 6)``. A Python ``input`` signal is evaluated on the
time grid beforehand (at t_k + h/2 and t_k + h, in blocks of steps).

The step, unless given, is ``h = STEP_RULE / max |λ|`` over the runs, λ the eigenvalues of the
(closed-loop) A4 at the trims, rounded down to 1/n s (n = 10, 16, 20, 25, 32, 40 …)
and at most 0.1 s. With ``STEP_RULE = 0.08`` the error against ``solve_ivp(rtol=1e-10)`` is
below 1e-6 of the response (max |x − x_ref| over max |x_ref − x_e| per state) on the wind
shear of the six aircraft, open and closed loop (``tests/test_batch_simulate.py``). The
global error of RK4 scales as h⁴: halving h divides it by 16. A fast input signal needs a
step given explicitly.

Domain of the model
-------------------
As :func:`flightdyn.simulation.trajectory.simulate`: V_a <= 0, α outside [−30°, 60°] (± 1e-9 rad) or h_G
outside [0, 11 000] m (± 1 mm) end a run. After each step the runs that crossed a limit are
located inside the step on the cubic Hermite interpolant of the step (states and derivatives
at both ends; fourth-order accurate like the integrator), frozen at that instant, flagged with
the time and the limit reached, and removed from the working arrays: they cost nothing more and
cannot disturb the others. A run whose state becomes non-finite is frozen at its last finite
state (``"non-finite"``). A run that starts outside the domain is flagged at t = 0.

Peak statistics
---------------
Every step, not only the stored samples, updates the per-run extremes of Δα = α − α_e, of the
load factor n_z = (L + F sin α)/(m g) and of Δδ_PHR = δ_PHR − δ_PHRe (input plus feedback).
An extreme between two steps is refined on the cubic through four successive steps (error
O((ω h)⁴) like the integrator, instead of O((ω h)²) for the raw samples). So the summaries are exact to
the integrator's accuracy even when only every k-th step, or no trajectory at all, is stored;
memory is then O(n_runs).
Layout: :mod:`flightdyn.simulation.trims` (selecting and joining trims),
:mod:`flightdyn.simulation.rk4` (the compiled integrator, the domain exits and the peak
tracking); the
PHR feedback of many trims at once is :func:`flightdyn.qualities.feedback_batch.design_phr_feedback_batch`.

References
----------
Seed 000, eq. (3) and §6 (session 3: wind shear, PHR feedback); SPEC decisions 5, 7, 11.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from flightdyn.analysis.linear import jacobians
from flightdyn.analysis.modes import eigenvalues as _eigenvalues_4x4
from flightdyn.analysis.trim import TrimResult
from flightdyn.core.status import EQUILIBRIUM_STATUSES
from flightdyn.core.checks import check_range
from flightdyn.core.errors import InputError, NoEquilibriumError
from flightdyn.model.aircraft import Configuration
from flightdyn.model.dynamics import IDX4
from flightdyn.qualities.control_design import GAIN_NAMES, GAIN_UNITS
from flightdyn.simulation.rk4 import InputSignal, input_values, Integrator
from flightdyn.simulation.inputs import check_dt, check_duration
from flightdyn.simulation.trajectory import LONG_NAMES, UNITS, VARIABLES
from flightdyn.simulation.trims import trim_shape
from flightdyn.simulation.trims import concat_trims, select_trims  # noqa: F401  (re-exported for scripts)

#: Step rule of the automatic step: h = STEP_RULE / max |λ| (see the module docstring).
STEP_RULE = 0.08
#: Largest automatic step, s.
STEP_MAX = 0.1
#: Automatic steps are 1/n s with n one of these (so that whole seconds fall on the grid).
STEPS_PER_SECOND = (10, 16, 20, 25, 32, 40, 50, 64, 80, 100, 125, 128, 160, 200, 250, 256, 320, 400, 500, 640, 800,
                    1000, 1250, 1280, 1600, 2000, 2500, 3200, 4000, 5000, 6400, 8000, 10000)
#: Most integration steps accepted in one call.
STEPS_MAX = 10_000_000
#: Most runs accepted in one call.
RUNS_MAX = 10_000_000
#: Largest memory the stored trajectories may take, bytes (raise store_every or drop trajectories).
TRAJECTORY_BYTES_MAX = 2 * 1024**3
#: Why a run ended early; ``exit_reason`` holds one of these strings.
EXIT_REASONS = ("none", "airspeed", "alpha", "altitude", "non-finite")
#: Per-run summary variables of the result, with their units.
SUMMARY_UNITS = {
    "peak_alpha_excursion": "rad",
    "peak_load_factor": "1",
    "min_load_factor": "1",
    "peak_dphr_excursion": "rad",
    "left_domain": "1",
    "exit_time": "s",
    "exit_reason": "1",
}
SUMMARY_LONG_NAMES = {
    "peak_alpha_excursion": "peak |alpha - alpha_e| over the run",
    "peak_load_factor": "largest load factor n_z = (L + F sin alpha) / (m g) over the run",
    "min_load_factor": "smallest load factor n_z = (L + F sin alpha) / (m g) over the run",
    "peak_dphr_excursion": "peak |dphr - dphr_e| over the run (input and feedback)",
    "left_domain": "the run left the domain of the model and was frozen",
    "exit_time": "time at which the run left the domain (NaN: never)",
    "exit_reason": "limit reached: none, airspeed (V_a <= 0), alpha (outside [-30, 60] deg), "
                   "altitude (outside [0, 11000] m), non-finite",
}

# --------------------------------------------------------------------------------------------
# Checks at the boundary


def _check_trims(trim_result) -> TrimResult:
    if not isinstance(trim_result, TrimResult):
        raise InputError(f"trim_result must be a TrimResult from flightdyn.analysis.trim(), got {type(trim_result).__name__}")
    if len(trim_shape(trim_result)) > 1:
        raise InputError(f"trim_result has shape {trim_shape(trim_result)}: give one point or a 1-d batch of runs "
                         "(flatten a grid with concat_trims(tr))")
    status = np.atleast_1d(np.asarray(trim_result.status))
    state = np.asarray(trim_result.state, dtype=float).reshape(-1, 6)
    bad = ~np.isin(status, EQUILIBRIUM_STATUSES) | ~np.isfinite(state).all(axis=-1)
    if bad.any():
        first = int(np.flatnonzero(bad)[0])
        raise NoEquilibriumError(f"trim status is {str(status[first])!r} for {int(bad.sum())} of {status.size} runs "
                         f"(first: run {first}): there is no equilibrium to start from; fly only the trims "
                         f"with status {', '.join(EQUILIBRIUM_STATUSES)}, e.g. select_trims(tr, tr.success)")
    return trim_result


def _rows(value, name: str, width: int, what: str, *, allow_none: bool = True) -> np.ndarray | None:
    if value is None and allow_none:
        return None
    arr = np.asarray(value)
    if arr.dtype.kind not in "fiub" or arr.ndim not in (1, 2) or arr.shape[-1] != width:
        raise InputError(f"{name} must be {width} numbers {what} or an array of shape (n_runs, {width}), "
                         f"got shape {arr.shape} ({arr.dtype})")
    check_range(arr, name)
    return np.atleast_2d(arr.astype(float))


def _n_runs(*leading: int | None) -> int:
    sizes = {n for n in leading if n is not None and n != 1}
    if len(sizes) > 1:
        raise InputError(f"the numbers of runs do not agree: {sorted(sizes)} (trims, initial_deviation, feedback, "
                         "configuration and input must have 1 or n_runs rows)")
    n = sizes.pop() if sizes else 1
    if n > RUNS_MAX:
        raise InputError(f"{n} runs requested; at most {RUNS_MAX} are allowed in one call: split the batch")
    return n


def check_step(dt, duration: float) -> float:
    """The integration step dt (s): positive, at most the duration and :data:`STEPS_MAX` steps."""
    return check_dt(dt, duration, count="steps", most=STEPS_MAX, what="the integration step")


def choose_step(trim_result: TrimResult, *, feedback=None, configuration: Configuration | None = None) -> float:
    """The automatic integration step of :func:`simulate_batch` for these runs, s.

    h = ``STEP_RULE`` / max |λ| over the runs, λ the eigenvalues of A4 (of A4 − B4[:, :1] K with
    a feedback gain) at each trim, rounded down to 1/n s with n in :data:`STEPS_PER_SECOND`,
    at most :data:`STEP_MAX`.

    Parameters
    ----------
    trim_result : TrimResult
        One point or a 1-d batch (points with an equilibrium).
    feedback : array_like, shape (4,) or (n_runs, 4), optional
        PHR feedback gains K on [V_a, α, θ, q].
    configuration : Configuration, optional
        The configuration flown, when it is not the trim's.

    Returns
    -------
    float
        The step, s.

    Examples
    --------
    >>> import flightdyn as fd
    >>> choose_step(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    0.04
    """
    tr = _check_trims(trim_result)
    state = np.asarray(tr.state, dtype=float).reshape(-1, 6)
    control = np.asarray(tr.control, dtype=float).reshape(-1, 2)
    cfg = tr.configuration if configuration is None else configuration
    n = _n_runs(state.shape[0], None if feedback is None else np.atleast_2d(feedback).shape[0], _cfg_runs(cfg))
    cfg = cfg.reshape(np.broadcast_shapes(cfg.shape, (n,)))
    state = np.broadcast_to(state, (n, 6))
    control = np.broadcast_to(control, (n, 2))
    return _auto_step(state, control, cfg, _rows(feedback, "feedback", 4, "[k_Va, k_alpha, k_theta, k_q]"))


def _cfg_runs(cfg: Configuration) -> int | None:
    if not isinstance(cfg, Configuration):
        raise InputError(f"configuration must be a flightdyn Configuration, got {type(cfg).__name__}")
    shape = cfg.shape
    if len(shape) > 1:
        raise InputError(f"configuration has shape {shape}: give one configuration or one per run (1-d)")
    return shape[0] if shape else None


def _auto_step(state: np.ndarray, control: np.ndarray, cfg: Configuration, gains: np.ndarray | None) -> float:
    a, b = jacobians(state, control, cfg)
    idx = list(IDX4)
    a4 = a[..., idx, :][..., :, idx]
    if gains is not None:
        a4 = a4 - b[..., idx, :1] * np.broadcast_to(gains, (state.shape[0], 4))[:, None, :]
    lam = np.abs(_eigenvalues_4x4(a4))
    fastest = float(np.nanmax(lam)) if np.isfinite(lam).any() else 0.0
    limit = STEP_MAX if fastest <= 0 else min(STEP_MAX, STEP_RULE / fastest)
    for n in STEPS_PER_SECOND:
        if 1.0 / n <= limit * (1.0 + 1e-12):
            return 1.0 / n
    return limit


# --------------------------------------------------------------------------------------------
# The batched simulation


@dataclass(frozen=True)
class BatchSimulationResult:
    """Many trajectories of the non-linear model flown together by :func:`simulate_batch`.

    Attributes
    ----------
    data : xarray.Dataset
        Dimensions ``run`` and ``time`` (s). Trajectories (when stored), each (run, time), in
        absolute SI values: x_G, h_G (m), V_a (m/s), alpha, theta (rad), q (rad/s), dphr (rad),
        dth (1), gamma (rad), n_z (1); after its ``exit_time`` a run holds its exit state.
        Per-run summaries (run,): peak_alpha_excursion (rad), peak_load_factor,
        min_load_factor (1), peak_dphr_excursion (rad), left_domain (bool), exit_time (s, NaN
        when the run stayed inside), exit_reason (str, one of :data:`EXIT_REASONS`); the trims
        (trim_status, trim_altitude, trim_va, trim_alpha, trim_dphr, trim_dth, static_margin,
        mass_coeff, mass) and the gains ``feedback_gain`` (run, gain). Every variable has
        ``units`` and ``long_name``.
    dt : float
        Integration step, s.
    n_steps : int
        Number of steps (``duration = n_steps * dt``).
    store_every : int
        Steps between stored samples (0 when no trajectory was stored).
    method : str
        ``"rk4"`` (classical fourth-order Runge–Kutta, fixed step).
    """

    data: xr.Dataset
    dt: float
    n_steps: int
    store_every: int
    method: str = "rk4"

    def __getitem__(self, name: str) -> xr.DataArray:
        """The variable ``name`` of :attr:`data`."""
        return self.data[name]

    @property
    def n_runs(self) -> int:
        """Number of runs."""
        return int(self.data.sizes["run"])

    @property
    def left_domain(self) -> np.ndarray:
        """True for the runs that left the model's domain, shape (n_runs,)."""
        return self.data["left_domain"].values

    @property
    def success(self) -> bool:
        """True when every run stayed inside the domain for the whole duration."""
        return not bool(self.left_domain.any())

    @property
    def message(self) -> str:
        """One line: how many runs, how long, how many left the domain and why."""
        reasons = self.data["exit_reason"].values
        counts = {r: int(np.sum(reasons == r)) for r in EXIT_REASONS[1:] if np.any(reasons == r)}
        text = ", ".join(f"{n} {r}" for r, n in counts.items()) or "none"
        return (f"{self.n_runs} runs of {self.n_steps * self.dt:g} s (RK4, dt = {self.dt:g} s); "
                f"left the domain: {text}")

    def summary(self) -> xr.Dataset:
        """The per-run variables only (no time dimension)."""
        return self.data[[name for name, v in self.data.data_vars.items() if "time" not in v.dims]]

    def masked(self) -> xr.Dataset:
        """The trajectories with NaN after each run's exit time (where the model has no answer)."""
        names = [name for name, v in self.data.data_vars.items() if "time" in v.dims]
        exit_time = self.data["exit_time"].fillna(np.inf)
        out = self.data.copy()
        for name in names:
            out[name] = self.data[name].where(self.data["time"] <= exit_time)
        return out


def simulate_batch(
    trim_result: TrimResult,
    *,
    duration: float,
    dt: float | None = None,
    initial_deviation=None,
    input: InputSignal | None = None,  # noqa: A002 - the name used by flightdyn.simulation.trajectory
    feedback=None,
    configuration: Configuration | None = None,
    store_every: int = 1,
    trajectories: bool = True,
    progress: bool = False,
) -> BatchSimulationResult:
    """Fly many trajectories of the non-linear model, eq. (3), at once (compiled fixed-step RK4).

    Run i starts at x(0) = x_e,i + ``initial_deviation[i]`` and flies the configuration
    ``configuration[i]`` (default: the one it was trimmed in) with the controls
    u(t) = ``input(t)[i]`` (absolute; default: held at the trim u_e,i) and, with a gain K_i, the
    PHR state feedback δ_PHR = u_1 − K_i (x4 − x4e,i), x4 = [V_a, α, θ, q] (SPEC decision 11).
    Runs that leave the domain of the model are frozen at that instant and flagged (module
    docstring); the others go on undisturbed.

    Parameters
    ----------
    trim_result : TrimResult
        One point or a 1-d batch of n_runs points, each with an equilibrium (select them with
        :func:`select_trims`; join several aircraft with :func:`concat_trims`).
    duration : float
        Simulated time, s, in (0, 3600].
    dt : float, optional
        Integration step, s; rounded down so that it divides ``duration``. Default
        :func:`choose_step` (about 1e-6 relative accuracy on the wind shear).
    initial_deviation : array_like, shape (6,) or (n_runs, 6), optional
        x(0) − x_e: [Δx_G (m), Δh_G (m), ΔV_a (m/s), Δα (rad), Δθ (rad), Δq (rad/s)]. Default 0.
    input : callable, optional
        ``input(t) -> [δ_PHR (rad), δ_th (1)]`` of shape (2,) or (n_runs, 2): the absolute
        controls at time t (s), called at t_k, t_k + dt/2 and t_k + dt. Default: the trims' u_e.
        Never clipped (SPEC decision 6).
    feedback : array_like, shape (4,) or (n_runs, 4), optional
        Gains K = [k_Va (rad s/m), k_α, k_θ (rad/rad), k_q (rad s/rad)]; a row of zeros is the
        open loop. Default: no feedback.
    configuration : Configuration, optional
        The configuration flown, one or one per run (default: each trim's own). Flying another
        configuration than the trim's (a mass or centre-of-gravity error) starts off-equilibrium.
    store_every : int, optional
        Store the trajectories every this many steps (and at the end). Default 1 (every step).
    trajectories : bool, optional
        False stores only the per-run summaries (memory O(n_runs)). Default True.
    progress : bool, optional
        Show a progress bar (tqdm, on stderr). Default False.

    Returns
    -------
    BatchSimulationResult

    Raises
    ------
    InputError
        For trims without an equilibrium, a bad duration, step, shape or value, numbers of runs
        that disagree, an ``input`` of the wrong shape or with non-finite values at t = 0, or
        trajectories that would need more than :data:`TRAJECTORY_BYTES_MAX` bytes.

    See Also
    --------
    flightdyn.simulation.trajectory.simulate : one trajectory with ``solve_ivp`` (the reference).

    References
    ----------
    Seed 000, eq. (3), §6 Q1–Q2, Q5; SPEC decisions 6, 7, 11.

    Examples
    --------
    >>> import numpy as np, flightdyn as fd
    >>> from flightdyn.simulation.trajectory import wind_shear_deviation
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=[0.2, 0.4], mass_coeff=0.5)
    >>> res = simulate_batch(tr, duration=60.0, initial_deviation=wind_shear_deviation(tr), store_every=32)
    >>> res.data["alpha"].shape, res.dt, res.success
    ((2, 61), 0.03125, True)
    >>> np.round(np.rad2deg(res["peak_alpha_excursion"].values), 4)
    array([0.5314, 0.5314])
    """
    tr = _check_trims(trim_result)
    duration = check_duration(duration)
    if isinstance(store_every, bool) or not isinstance(store_every, (int, np.integer)) or store_every < 1:
        raise InputError(f"store_every = {store_every!r} is not allowed: give a whole number of steps >= 1")
    if not isinstance(trajectories, (bool, np.bool_)):
        raise InputError(f"trajectories must be True or False, got {trajectories!r}")
    if input is not None and not callable(input):
        raise InputError(f"input must be a function t -> [dphr (rad), dth (1)] or None, got {type(input).__name__}")
    deviation = _rows(initial_deviation, "initial_deviation", 6,
                      "[dx_G (m), dh_G (m), dV_a (m/s), dalpha (rad), dtheta (rad), dq (rad/s)]")
    gains = _rows(feedback, "feedback", 4, "[k_Va, k_alpha, k_theta, k_q]")
    cfg = tr.configuration if configuration is None else configuration
    state_e = np.asarray(tr.state, dtype=float).reshape(-1, 6)
    control_e = np.asarray(tr.control, dtype=float).reshape(-1, 2)
    n = _n_runs(state_e.shape[0], None if deviation is None else deviation.shape[0],
                None if gains is None else gains.shape[0], _cfg_runs(cfg))
    state_e = np.broadcast_to(state_e, (n, 6))
    control_e = np.broadcast_to(control_e, (n, 2))
    cfg = cfg.reshape(np.broadcast_shapes(cfg.shape, (n,)))
    x0 = state_e + (0.0 if deviation is None else deviation)
    if gains is not None:
        gains = np.broadcast_to(gains, (n, 4))
    u_in0 = control_e if input is None else input_values(input, 0.0, n)
    if not np.all(np.isfinite(u_in0)):
        raise InputError("input(t = 0 s) returned NaN or inf: give finite controls [dphr (rad), dth (1)]")

    h = _auto_step(state_e, control_e, cfg, gains) if dt is None else check_step(dt, duration)
    n_steps = max(1, int(np.ceil(duration / h * (1.0 - 1e-12))))
    h = duration / n_steps
    sample_steps = np.arange(0, n_steps + 1, store_every) if trajectories else np.empty(0, dtype=int)
    if trajectories and sample_steps[-1] != n_steps:
        sample_steps = np.append(sample_steps, n_steps)
    n_samples = sample_steps.size
    stored = ("x_G", "h_G", "V_a", "alpha", "theta", "q", "dphr", "dth", "n_z")
    need = n * n_samples * (len(stored) + 1) * 8
    if need > TRAJECTORY_BYTES_MAX:
        raise InputError(f"storing {n} runs x {n_samples} samples x {len(stored) + 1} variables needs "
                         f"{need / 1e9:.2f} GB, more than {TRAJECTORY_BYTES_MAX / 1e9:.2f} GB: use store_every >= "
                         f"{int(np.ceil(store_every * need / TRAJECTORY_BYTES_MAX))} or trajectories=False")

    run = Integrator(cfg, state_e, control_e, gains, input, h, n)
    out = run.fly(x0, u_in0, n_steps, sample_steps, progress)
    return _result(tr, cfg, state_e, control_e, gains, out, h, n_steps, store_every if trajectories else 0,
                   sample_steps, input is not None)


def _result(tr, cfg, state_e, control_e, gains, out, h, n_steps, store_every, sample_steps, has_input):
    n = state_e.shape[0]
    exit_reason = out["exit_reason"]
    left = exit_reason > 0
    high, low = out["high"], out["low"]
    if not has_input and gains is None:
        high[2], low[2] = 0.0, 0.0
    data_vars = {}
    coords = {"run": ("run", np.arange(n), {"long_name": "run index"}),
              "gain": ("gain", list(GAIN_NAMES), {"long_name": "PHR feedback gain on [V_a, alpha, theta, q]"})}
    samples = out["samples"]
    if samples is not None:
        coords["time"] = ("time", out["times"], {"units": "s", "long_name": "time"})
        frozen = out["frozen"]
        after = np.arange(sample_steps.size)[None, :] > out["last_sample"][:, None]
        rows = np.flatnonzero(left)
        names = ("x_G", "h_G", "V_a", "alpha", "theta", "q", "dphr", "dth", "n_z")
        for j, name in enumerate(names):
            values = samples[j]
            if rows.size:
                values[rows] = np.where(after[rows], frozen[rows, j][:, None], values[rows])
            data_vars[name] = values
        data_vars["gamma"] = data_vars["theta"] - data_vars["alpha"]
        data_vars = {name: (("run", "time"), data_vars[name], {"units": UNITS[name], "long_name": LONG_NAMES[name]})
                     for name in VARIABLES}
    summary = {
        "peak_alpha_excursion": np.fmax(np.abs(high[0]), np.abs(low[0])),
        "peak_load_factor": high[1],
        "min_load_factor": low[1],
        "peak_dphr_excursion": np.fmax(np.abs(high[2]), np.abs(low[2])),
        "left_domain": left,
        "exit_time": out["exit_time"],
        "exit_reason": np.array(EXIT_REASONS, dtype=object)[exit_reason].astype(str),
    }
    for name, value in summary.items():
        data_vars[name] = ("run", value, {"units": SUMMARY_UNITS[name], "long_name": SUMMARY_LONG_NAMES[name]})
    status = np.broadcast_to(np.atleast_1d(np.asarray(tr.status)), (n,))
    per_run = {
        "trim_status": (status.astype(str), "1", "trim status"),
        "trim_altitude": (state_e[:, 1], "m", "trim altitude h_G"),
        "trim_va": (state_e[:, 2], "m/s", "trim true airspeed V_a"),
        "trim_alpha": (state_e[:, 3], "rad", "trim angle of attack alpha_e"),
        "trim_dphr": (control_e[:, 0], "rad", "trim PHR deflection dphr_e"),
        "trim_dth": (control_e[:, 1], "1", "trim throttle dth_e"),
        "static_margin": (np.broadcast_to(cfg.static_margin, (n,)), "1", "static margin m_s flown, eq. (78)"),
        "mass_coeff": (np.broadcast_to(cfg.mass_coeff, (n,)), "1", "mass coefficient k_m flown, eq. (8)"),
        "mass": (np.broadcast_to(cfg.mass, (n,)), "kg", "mass m flown, eq. (8)"),
    }
    for name, (value, unit, long_name) in per_run.items():
        data_vars[name] = ("run", np.array(value), {"units": unit, "long_name": long_name})
    k = np.zeros((n, 4)) if gains is None else np.array(gains)
    data_vars["feedback_gain"] = (("run", "gain"), k, {"units": ", ".join(GAIN_UNITS),
                                                        "long_name": "PHR feedback gains K, dphr = u1 - K (x4 - x4e)"})
    name = getattr(tr.aircraft, "name", "") or ""
    attrs = {
        "aircraft": name,
        "model": "non-linear, eq. (3)",
        "method": "classical Runge-Kutta 4, fixed step, compiled, runs shared between the cores",
        "dt": h,
        "n_steps": n_steps,
        "duration": n_steps * h,
        "store_every": store_every,
        "input": "input(t)" if has_input else "held at trim",
        "feedback": "none" if gains is None else "PHR state feedback",
        "runs_left_domain": int(left.sum()),
    }
    return BatchSimulationResult(data=xr.Dataset(data_vars, coords=coords, attrs=attrs), dt=h, n_steps=n_steps,
                                 store_every=store_every)


__all__ = [
    "BatchSimulationResult",
    "EXIT_REASONS",
    "STEP_RULE",
    "choose_step",
    "simulate_batch",
]

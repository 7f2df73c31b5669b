"""The seed's longitudinal modes against JSBSim's 737 and A320, trimmed and linearized.

JSBSim (Berndt 2004; the ``jsbsim`` wheel ships its aircraft) is trimmed in level flight, gear up,
flaps 0, engines running, at JSBSim's own mass, then:

- linearized with ``jsbsim.FGLinearization`` (numerical Jacobian of its non-linear model): the
  longitudinal block [V_t, α, θ, q] (the seed's A4) and [V_t, α, θ, q, h] (with the density
  gradient, the seed's A5). **These are the values reported.**
- checked on the non-linear run: a 1 s elevator pulse, then damped sinusoids fitted to q (short
  period) and to V_t (phugoid) — :func:`pulse_fit`.

Its static margin about its centre of gravity, −(∂C_m/∂α)/(∂C_L/∂α), is measured at the trim by
perturbing α (±0.005 rad) and reading JSBSim's aerodynamic force and moment. The seed model is
trimmed at the same mass, altitude and Mach, at m_s = 0.2 and at JSBSim's static margin.

JSBSim runs quietly: the 737 file's ``<input port>`` (listening sockets) and any ``<output>``
elements are removed from a copy of the aircraft file in a temporary root, deleted once the model
is loaded; its banner (printed on the C stdout) is sent to the null device; no file is written.
"""

from __future__ import annotations

import contextlib
import io
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from flightdyn.core.constants import FOOT
from flightdyn.core.errors import FlightdynError, InputError
from flightdyn.core.status import Status
from flightdyn.model.aircraft import require_aircraft

#: The JSBSim models compared (an aircraft names its own: :attr:`Aircraft.jsbsim_model
#: <flightdyn.model.aircraft.Aircraft.jsbsim_model>`, from ``model/data/limits.toml`` for the six).
JSBSIM_MODELS = ("A320", "737")
#: Default comparison conditions: (altitude m, Mach).
DEFAULT_CONDITIONS = ((6000.0, 0.7), (10000.0, 0.7))
#: Above this static margin a JSBSim file is no fair reference for an airliner's modes (JSBSim's A320: 0.83–0.85;
#: airliners fly at about 0.05–0.3 of the mean chord).
AIRLINER_MAX_STATIC_MARGIN = 0.5
#: Integration step of the non-linear run, s (the Python bindings leave dt = 0 after do_trim).
DT = 1.0 / 120.0
POUND = 0.45359237
#: Indices of [V_t, α, θ, q] and of h in FGLinearization's 12 states.
_LONG = (0, 1, 2, 3)
_ALT = 11
_ELEVATOR = 2  # DeCmd in the 4 inputs


def _flush_c_stdout() -> None:
    """fflush(NULL): JSBSim's buffered C++ output must leave while fd 1 is still the null device."""
    import ctypes

    ctypes.CDLL(None).fflush(None)


@contextlib.contextmanager
def _quiet():
    """Send the C-level stdout (JSBSim's banner) to the null device for the duration."""
    sys.stdout.flush()
    saved = os.dup(1)
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        with contextlib.redirect_stdout(io.StringIO()):  # also when sys.stdout is not fd 1 (a captured stream)
            yield
    finally:
        _flush_c_stdout()
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)


def load_jsbsim(model: str):
    """A quiet ``jsbsim.FGFDMExec`` with ``model`` loaded from a sanitized copy of its file.

    Parameters
    ----------
    model : {"737", "A320"}

    Returns
    -------
    jsbsim.FGFDMExec
    """
    import jsbsim

    if model not in JSBSIM_MODELS:
        raise InputError(f"JSBSim model {model!r}: use one of {sorted(JSBSIM_MODELS)}")
    root = Path(jsbsim.get_default_root_dir())
    with tempfile.TemporaryDirectory(prefix="flightdyn-jsbsim-") as tmp:
        tmp = Path(tmp)
        for sub in ("engine", "systems"):
            (tmp / sub).symlink_to(root / sub, target_is_directory=True)
        (tmp / "aircraft" / model).mkdir(parents=True)
        tree = ET.parse(root / "aircraft" / model / f"{model}.xml")
        top = tree.getroot()
        for tag in ("input", "output"):
            for element in top.findall(tag):
                top.remove(element)
        tree.write(tmp / "aircraft" / model / f"{model}.xml")
        with _quiet():
            fdm = jsbsim.FGFDMExec(str(tmp), None)
            fdm.set_debug_level(0)
            if not fdm.load_model(model):
                raise FlightdynError(f"JSBSim could not load its {model} model")
    return fdm


#: Fuel loadings: the contents the aircraft file gives, or every tank at its capacity.
FUEL_CHOICES = ("file", "full")
#: JSBSim's mass by default: the 737 file has no payload, and its file's fuel (48.5 t) is a light
#: aircraft, so its tanks are filled (53.7 t, k_m ≈ 0.42 on the B737-800); the A320 file's fuel
#: gives 64.0 t (k_m ≈ 0.72 on the seed's A320) and is kept.
DEFAULT_FUEL = {"737": "full", "A320": "file"}


def tank_capacities(model: str) -> list[float]:
    """Capacity of each fuel tank of a JSBSim model, lb (from its aircraft file, in file order).

    Parameters
    ----------
    model : {"737", "A320"}

    Returns
    -------
    list of float
    """
    import jsbsim

    top = ET.parse(Path(jsbsim.get_default_root_dir()) / "aircraft" / model / f"{model}.xml").getroot()
    out = []
    for tank in top.iter("tank"):
        cap = tank.find("capacity")
        unit = (cap.get("unit") or "LBS").upper()
        value = float(cap.text)
        out.append(value / POUND if unit == "KG" else value)
    return out


def set_fuel(fdm, model: str, fuel: str) -> None:
    """Fill every tank to its capacity (``"full"``) or leave the file's contents (``"file"``)."""
    if fuel not in FUEL_CHOICES:
        raise InputError(f"fuel = {fuel!r}: use one of {', '.join(FUEL_CHOICES)}")
    if fuel == "full":
        for i, cap in enumerate(tank_capacities(model)):
            fdm[f"propulsion/tank[{i}]/contents-lbs"] = cap


@dataclass(frozen=True)
class JSBSimTrim:
    """One trimmed, linearized JSBSim condition.

    Attributes
    ----------
    model : str
    altitude, mach, mass : float
        m, Mach, kg.
    alpha, va : float
        Trim α (rad) and true airspeed (m/s).
    accelerations : dict
        ``udot``, ``wdot`` (m/s²), ``qdot`` (rad/s²) at the trim.
    A : ndarray, shape (12, 12)
        FGLinearization's system matrix (JSBSim units: ft, s, rad).
    x_names : tuple of str
    static_margin : float
        −(∂C_m/∂α)/(∂C_L/∂α) about JSBSim's centre of gravity.
    cl_alpha, cm_alpha : float
        ∂C_L/∂α and ∂C_m/∂α, 1/rad.
    pulse : dict or None
        :func:`pulse_fit` on the non-linear run.
    """

    model: str
    altitude: float
    mach: float
    mass: float
    alpha: float
    va: float
    accelerations: dict
    A: np.ndarray = field(repr=False)
    x_names: tuple
    static_margin: float
    cl_alpha: float
    cm_alpha: float
    pulse: dict | None = None

    @property
    def A4(self) -> np.ndarray:
        """[V_t, α, θ, q] block (V_t in ft/s)."""
        return self.A[np.ix_(_LONG, _LONG)]

    @property
    def A5(self) -> np.ndarray:
        """[V_t, α, θ, q, h] block (with the density gradient)."""
        idx = _LONG + (_ALT,)
        return self.A[np.ix_(idx, idx)]


def _set_condition(fdm, altitude: float, mach: float) -> None:
    for key, value in {"ic/h-sl-ft": altitude / FOOT, "ic/mach": mach, "ic/gamma-deg": 0.0, "ic/q-rad_sec": 0.0,
                       "gear/gear-cmd-norm": 0.0, "fcs/flap-cmd-norm": 0.0, "propulsion/set-running": -1}.items():
        fdm[key] = value


def _aero(fdm) -> tuple[float, float, float]:
    """α (rad), C_L and C_m of JSBSim's aerodynamic force and moment about its CG."""
    qs = fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"]
    return fdm["aero/alpha-rad"], fdm["forces/fwz-aero-lbs"] / qs, fdm["moments/m-aero-lbsft"] / (qs * fdm["metrics/cbarw-ft"])


def trim_jsbsim(fdm, model: str, altitude: float, mach: float, *, pulse: bool = True) -> JSBSimTrim | None:
    """Trim ``fdm`` in level flight at (altitude, Mach); linearize; optionally fit a pulse; None if the trim fails.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        From :func:`load_jsbsim`.
    model : str
    altitude : float
        m.
    mach : float
    pulse : bool, optional
        Also run the non-linear elevator-pulse check (about 1 s).

    Returns
    -------
    JSBSimTrim or None
    """
    import jsbsim

    with _quiet():
        _set_condition(fdm, altitude, mach)
        fdm.run_ic()
        try:
            fdm.do_trim(0)
        except jsbsim.TrimFailureError:
            return None
        acc = {"udot": fdm["accelerations/udot-ft_sec2"] * FOOT, "wdot": fdm["accelerations/wdot-ft_sec2"] * FOOT,
               "qdot": fdm["accelerations/qdot-rad_sec2"]}
        lin = jsbsim.FGLinearization(fdm)
        a_matrix = np.array(lin.system_matrix, dtype=float)
        names = tuple(lin.x_names)
        mass = fdm["inertia/weight-lbs"] * POUND
        alpha, va = fdm["aero/alpha-rad"], fdm["velocities/vt-fps"] * FOOT
        fit = pulse_fit(fdm, a_matrix) if pulse else None
        # static margin: α perturbed about the trim (same speed, altitude, controls)
        samples = []
        for d_alpha in (-0.005, 0.005):
            _set_condition(fdm, altitude, mach)
            fdm["ic/alpha-rad"] = alpha + d_alpha
            fdm["ic/theta-rad"] = alpha + d_alpha
            fdm.run_ic()
            samples.append(_aero(fdm))
    (a1, cl1, cm1), (a2, cl2, cm2) = samples
    cl_alpha, cm_alpha = (cl2 - cl1) / (a2 - a1), (cm2 - cm1) / (a2 - a1)
    return JSBSimTrim(model=model, altitude=float(altitude), mach=float(mach), mass=float(mass), alpha=float(alpha),
                      va=float(va), accelerations=acc, A=a_matrix, x_names=names, static_margin=float(-cm_alpha / cl_alpha),
                      cl_alpha=float(cl_alpha), cm_alpha=float(cm_alpha), pulse=fit)


def _damped(t, amp, sigma, omega, phase, offset, slope):
    """A damped sinusoid on a linear drift (the slow altitude/fuel mode)."""
    return amp * np.exp(sigma * t) * np.cos(omega * t + phase) + offset + slope * t


def _fit(t, y, sigma0, omega0) -> dict:
    from scipy.optimize import curve_fit

    amp0 = 0.5 * (np.max(y) - np.min(y))
    best = None
    for phase0 in np.linspace(-np.pi, np.pi, 8, endpoint=False):
        try:
            p, _ = curve_fit(_damped, t, y, p0=(amp0, sigma0, omega0, phase0, float(np.mean(y)), 0.0),
                             maxfev=4000)
        except RuntimeError:
            continue
        err = float(np.sum((_damped(t, *p) - y) ** 2))
        if best is None or err < best[0]:
            best = (err, p)
    if best is None:
        return {"wn_radps": None, "zeta": None, "period_s": None}
    _, (amp, sigma, omega, phase, offset, slope) = best
    omega = abs(omega)
    wn = float(np.hypot(sigma, omega))
    return {"wn_radps": wn, "zeta": float(-sigma / wn), "period_s": float(2 * np.pi / omega)}


def pulse_fit(fdm, a_matrix, *, amplitude: float = 0.02, width: float = 1.0, duration: float = 300.0) -> dict:
    """Fit damped sinusoids to JSBSim's non-linear response to an elevator pulse.

    From the trim, ``fcs/elevator-cmd-norm`` is raised by ``amplitude`` for ``width`` s; the
    short period is fitted on q over the 12 s after the pulse, the phugoid on V_t from 20 s to
    ``duration``, each as a damped sinusoid on a linear drift (JSBSim's fuel burn and slow
    altitude mode). The starting guesses of the fit come from the linearization's eigenvalues.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        Trimmed.
    a_matrix : ndarray
        FGLinearization's system matrix (for the fit's starting guesses only).
    amplitude : float, optional
        Normalised elevator command step.
    width : float, optional
        s.
    duration : float, optional
        s.

    Returns
    -------
    dict
        ``short_period`` and ``phugoid``, each ``{"wn_radps", "zeta", "period_s"}``.
    """
    eigs = np.linalg.eigvals(np.asarray(a_matrix)[np.ix_(_LONG + (_ALT,), _LONG + (_ALT,))])
    osc = eigs[eigs.imag > 1e-6]
    sp0 = osc[np.argmax(np.abs(osc))] if osc.size else -1 + 2j
    ph0 = osc[np.argmin(np.abs(osc))] if osc.size else -0.003 + 0.06j
    fdm.set_dt(DT)
    base = fdm["fcs/elevator-cmd-norm"]
    n = int(round(duration / DT))
    t = np.empty(n)
    q = np.empty(n)
    vt = np.empty(n)
    for k in range(n):
        fdm["fcs/elevator-cmd-norm"] = base + (amplitude if k * DT < width else 0.0)
        fdm.run()
        t[k], q[k], vt[k] = (k + 1) * DT, fdm["velocities/q-rad_sec"], fdm["velocities/vt-fps"]
    fdm["fcs/elevator-cmd-norm"] = base
    sp = (t > width + 0.2) & (t < width + 12.0)
    ph = t > 20.0
    return {"short_period": _fit(t[sp] - t[sp][0], q[sp], sp0.real, sp0.imag),
            "phugoid": _fit(t[ph] - t[ph][0], vt[ph] * FOOT, ph0.real, ph0.imag)}


def modes_of(a4, a5=None) -> dict:
    """``sp_wn_radps``, ``sp_zeta``, ``ph_period_s``, ``ph_zeta`` (A4) and ``ph5_period_s``, ``ph5_zeta`` (A5).

    Parameters
    ----------
    a4 : ndarray, shape (4, 4)
    a5 : ndarray, shape (5, 5), optional

    Returns
    -------
    dict
    """
    from flightdyn.analysis.modes import drop_altitude_root, modes_from_eigenvalues

    md = modes_from_eigenvalues(np.linalg.eigvals(np.asarray(a4, dtype=float)))
    out = {"sp_wn_radps": float(md.short_period.wn), "sp_zeta": float(md.short_period.zeta),
           "ph_period_s": float(md.phugoid.period), "ph_zeta": float(md.phugoid.zeta)}
    if a5 is not None:
        m5 = modes_from_eigenvalues(drop_altitude_root(np.linalg.eigvals(np.asarray(a5, dtype=float))))
        out.update(ph5_period_s=float(m5.phugoid.period), ph5_zeta=float(m5.phugoid.zeta))
    return out


def seed_mass_coeff(aircraft, mass: float) -> tuple[float, float]:
    """k_m giving ``mass`` by eq. (8), clipped to [0.1, 1]; and the seed's mass at that k_m (kg)."""
    ac = require_aircraft(aircraft)
    k = float(np.clip((mass - ac.owe) / (ac.mtow - ac.owe), 0.1, 1.0))
    return k, float((1 - k) * ac.owe + k * ac.mtow)


def seed_modes(aircraft, altitude: float, mach: float, *, static_margin: float, mass_coeff: float) -> dict:
    """The seed model's modes (A4, and the phugoid of A5) at a level-flight trim."""
    from flightdyn.analysis.linear import linearize
    from flightdyn.analysis.trim import trim

    tr = trim(aircraft, altitude=altitude, mach=mach, static_margin=static_margin, mass_coeff=mass_coeff)
    if tr.status not in (Status.OK, Status.THRUST_LIMITED):
        return {"status": tr.status}
    lin = linearize(tr)
    return {"status": tr.status, **modes_of(lin.A4, lin.A5)}


def compare_jsbsim(aircraft, *, conditions=DEFAULT_CONDITIONS, static_margin: float = 0.2, pulse: bool = True,
                   fuel: str | None = None) -> dict:
    """The seed's modes against JSBSim's at each condition, at m_s = ``static_margin`` and at JSBSim's.

    Parameters
    ----------
    aircraft : Aircraft or str
        One of the six airliners.
    conditions : sequence of (altitude m, Mach), optional
        Default 6000 m and 10 000 m at M 0.7.
    static_margin : float, optional
        The seed's usual static margin (0.2).
    pulse : bool, optional
        Also fit the non-linear pulse response.
    fuel : {"file", "full"}, optional
        JSBSim's mass: the fuel its file gives (737 48.5 t, A320 64.0 t) or full tanks (737 53.7 t,
        A320 72.1 t); default :data:`DEFAULT_FUEL` (737 full, A320 as its file gives).

    Returns
    -------
    dict
        The ``jsbsim`` block of ``flightdyn validate --json``: ``model``, ``method``, ``points``
        (two per condition: the seed at ``static_margin`` and at JSBSim's, each with ``altitude_m``,
        ``mach``, ``mass_kg``, ``static_margin``, ``jsbsim_static_margin``, ``seed``, ``jsbsim``,
        ``jsbsim_pulse``), ``failed`` (conditions JSBSim could not trim), ``airliner_margin`` (every
        JSBSim static margin at most :data:`AIRLINER_MAX_STATIC_MARGIN`: a fair reference for the modes).

    References
    ----------
    JSBSim 1.3 (FGTrim, FGLinearization); seed 000 eqs. (3), (8); SPEC decision 8.
    """
    ac = require_aircraft(aircraft)
    if not ac.jsbsim_model:
        raise InputError(f"no JSBSim model stands for {ac.name!r}: JSBSim models the A320 and the 737 "
                         "(a file names one with jsbsim_model = \"A320\" or \"737\")")
    model = ac.jsbsim_model
    fuel = DEFAULT_FUEL[model] if fuel is None else fuel
    fdm = load_jsbsim(model)
    set_fuel(fdm, model, fuel)
    points, failed = [], []
    for altitude, mach in conditions:
        js = trim_jsbsim(fdm, model, float(altitude), float(mach), pulse=pulse)
        if js is None:
            failed.append({"altitude_m": float(altitude), "mach": float(mach)})
            continue
        km, seed_mass = seed_mass_coeff(ac, js.mass)
        jmodes = modes_of(js.A4, js.A5)
        for ms, matched in ((static_margin, False), (js.static_margin, True)):
            points.append({
                "altitude_m": js.altitude, "mach": js.mach, "mass_kg": js.mass, "seed_mass_kg": seed_mass,
                "mass_coeff": km, "static_margin": float(ms), "matched": matched,
                "jsbsim_static_margin": js.static_margin, "jsbsim_cl_alpha": js.cl_alpha, "jsbsim_cm_alpha": js.cm_alpha,
                "jsbsim_alpha_rad": js.alpha, "jsbsim_accelerations": js.accelerations,
                "seed": seed_modes(ac, js.altitude, js.mach, static_margin=float(ms), mass_coeff=km),
                "jsbsim": jmodes, "jsbsim_pulse": js.pulse,
            })
    return {"aircraft": ac.name, "model": model, "fuel": fuel, "method": "FGLinearization ([Vt, alpha, theta, q]; phugoid with altitude as ph5); "
                                      "non-linear elevator-pulse fit as a check (jsbsim_pulse)",
            "points": points, "failed": failed,
            "airliner_margin": bool(points) and all(p["jsbsim_static_margin"] <= AIRLINER_MAX_STATIC_MARGIN
                                                    for p in points),
            "weak_reference": ("JSBSim's A320 has C_malpha near -4.4 /rad: a static margin near 0.85, far more stable "
                               "than an airliner; a weak reference for the short period") if model == "A320" else ""}

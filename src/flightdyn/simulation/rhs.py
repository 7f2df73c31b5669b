"""The fused right-hand side ẋ = f(x, u) of eq. (3) used by the batched RK4 integrator.

The evaluation is a fused form of :func:`flightdyn.model.dynamics.state_derivative` — the same
equations (3), (4), (5), (18)–(24), (59)–(80) with δ_el = 0 (SPEC decision 5), the per-run
coefficients combined once before the loop (:class:`_Coefficients`), sin/cos from the
half-angle tangent, the density and the thrust lapse from one logarithm — about twice as fast,
and equal to it to rounding (tested to 1e-12 relative). Arrays are component-major, (6, n).

References
----------
Seed 000, eqs. (3), (18)–(24), (59)–(80); SPEC decision 5.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from flightdyn.core.constants import (
    ALPHA0,
    C_D0,
    C_LTQ,
    C_M0,
    C_STALL,
    DEPSILON_DALPHA,
    G0,
    KAPPA,
    N_STALL,
    R_S,
    RHO0,
    T0,
    T_H,
    THRUST_DENSITY_EXPONENT,
)
from flightdyn.model.aircraft import Configuration
from flightdyn.model.atmosphere import DENSITY_EXPONENT

#: C_stall (180/π)^N of eq. (59).
_STALL_FACTOR = C_STALL * (180.0 / np.pi) ** N_STALL
_HALF_N_STALL = N_STALL / 2.0
_LAPSE_EXPONENT = THRUST_DENSITY_EXPONENT * DENSITY_EXPONENT
_ALTITUDE_SLOPE = T_H / T0
_SOUND = KAPPA * R_S



def _compact(value, n: int) -> np.ndarray:
    """A field as a 0-d array when it is the same for every run, else a contiguous (n,) array."""
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,))
    first = arr[0] if n else 0.0
    if n == 0 or np.all(arr == first):
        return np.asarray(first, dtype=float)
    return np.ascontiguousarray(arr)


@dataclass(frozen=True)
class _Coefficients:
    """Per-run constants of eq. (3), combined once (0-d arrays when common to every run)."""

    rho0_half_area: np.ndarray  # ρ0 S / 2, kg/m
    inv_mass: np.ndarray  # 1 / m, 1/kg
    chord_per_inertia: np.ndarray  # c̄ / I_yy, m / (kg m²)
    cl0: np.ndarray
    cl_alpha: np.ndarray
    cl_dphr: np.ndarray
    cl_q: np.ndarray  # m
    cl_w_alpha: np.ndarray
    cl_t_alpha: np.ndarray
    tail_rate_arm: np.ndarray  # C_Ltq l_t, m
    area_ratio: np.ndarray
    induced_wing: np.ndarray  # 1 / (π λ)
    induced_tail: np.ndarray  # (S_t / S) / (π λ_t)
    cm_alpha: np.ndarray
    cm_dphr: np.ndarray
    cm_q_arm: np.ndarray  # C_mq l_t, m
    max_thrust: np.ndarray  # N

    @classmethod
    def from_configuration(cls, cfg: Configuration, n: int) -> "_Coefficients":
        ratio = np.asarray(cfg.tail_area, dtype=float) / np.asarray(cfg.wing_area, dtype=float)
        values = {
            "rho0_half_area": 0.5 * RHO0 * np.asarray(cfg.wing_area, dtype=float),
            "inv_mass": 1.0 / np.asarray(cfg.mass, dtype=float),
            "chord_per_inertia": np.asarray(cfg.mean_chord, dtype=float) / np.asarray(cfg.inertia, dtype=float),
            "cl0": cfg.cl0, "cl_alpha": cfg.cl_alpha, "cl_dphr": cfg.cl_dphr, "cl_q": cfg.cl_q,
            "cl_w_alpha": cfg.cl_w_alpha, "cl_t_alpha": cfg.cl_t_alpha,
            "tail_rate_arm": C_LTQ * np.asarray(cfg.tail_arm, dtype=float),
            "area_ratio": ratio,
            "induced_wing": 1.0 / (np.pi * np.asarray(cfg.aspect_ratio, dtype=float)),
            "induced_tail": ratio / (np.pi * np.asarray(cfg.tail_aspect_ratio, dtype=float)),
            "cm_alpha": cfg.cm_alpha, "cm_dphr": cfg.cm_dphr,
            "cm_q_arm": np.asarray(cfg.cm_q, dtype=float) * np.asarray(cfg.tail_arm, dtype=float),
            "max_thrust": cfg.max_thrust,
        }
        return cls(**{name: _compact(value, n) for name, value in values.items()})

    def take(self, keep: np.ndarray) -> "_Coefficients":
        """The coefficients of the runs ``keep`` (boolean mask or indices)."""
        return _Coefficients(**{f.name: (v if v.ndim == 0 else v[keep])
                                for f in fields(self) for v in (getattr(self, f.name),)})


def _derivative(c: _Coefficients, x: np.ndarray, dphr: np.ndarray, dth: np.ndarray, out: np.ndarray) -> np.ndarray:
    """ẋ = f(x, u) of eq. (3) written into ``out`` (6, n); returns n_z = (L + F sin α)/(m g), (n,).

    ``x`` is component-major (6, n). Same equations as :func:`flightdyn.model.dynamics.state_derivative`.
    """
    h, va, alpha, theta, q = x[1], x[2], x[3], x[4], x[5]
    log_ratio = np.log1p(_ALTITUDE_SLOPE * h)  # ln(T/T0), eqs. (18), (21)
    qbar_s = c.rho0_half_area * np.exp(DENSITY_EXPONENT * log_ratio) * (va * va)  # ½ ρ V² S
    mach = va / np.sqrt(_SOUND * (T0 + T_H * h))  # eq. (23)
    inv_v = 1.0 / va
    q_v = q * inv_v
    a0 = alpha - ALPHA0
    stall = _STALL_FACTOR * np.exp(_HALF_N_STALL * np.log(a0 * a0))  # eq. (59): ((α − α0)²)^(N/2)
    cl = c.cl0 + c.cl_alpha * alpha + c.cl_dphr * dphr + c.cl_q * q_v - stall  # eq. (59)
    cl_w = c.cl_w_alpha * a0  # eq. (69)
    cl_t = c.cl_t_alpha * (alpha - DEPSILON_DALPHA * a0 + dphr + c.tail_rate_arm * q_v)  # eqs. (70), (74)
    cd = C_D0 + cl_w * (cl_w + c.area_ratio * cl_t) * c.induced_wing + cl_t * cl_t * c.induced_tail  # (71)-(74)
    cm = C_M0 + c.cm_alpha * a0 + c.cm_dphr * dphr + c.cm_q_arm * q_v  # eq. (75), δ_el = 0
    m3 = 1.2 - mach
    thrust = (c.max_thrust * np.exp(_LAPSE_EXPONENT * log_ratio)) * ((0.568 + 0.25 * (m3 * m3 * m3)) * dth)  # (24)
    # sin and cos from t = tan(x/2): exact identities, cheaper than np.sin + np.cos.
    t_a = np.tan(0.5 * alpha)
    t_g = np.tan(0.5 * (theta - alpha))  # γ = θ − α, eq. (2)
    t_a2, t_g2 = t_a * t_a, t_g * t_g
    s_a = 1.0 / (1.0 + t_a2)
    s_g = 1.0 / (1.0 + t_g2)
    cos_a, sin_a = (1.0 - t_a2) * s_a, (2.0 * t_a) * s_a
    cos_g, sin_g = (1.0 - t_g2) * s_g, (2.0 * t_g) * s_g
    normal = (qbar_s * cl + thrust * sin_a) * c.inv_mass  # (L + F sin α) / m
    np.multiply(va, cos_g, out=out[0])
    np.multiply(va, sin_g, out=out[1])
    out[2] = (thrust * cos_a - qbar_s * cd) * c.inv_mass - G0 * sin_g
    out[3] = (G0 * cos_g - normal) * inv_v + q
    out[4] = q
    np.multiply(qbar_s * cm, c.chord_per_inertia, out=out[5])
    return normal / G0



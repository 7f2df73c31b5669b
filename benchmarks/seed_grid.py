"""Benchmark: the whole seed study (6 aircraft x 160 points: trim + linearization + modes).

``flightdyn.trim_grid`` (the compiled kernel, the xarray Dataset included) against two per-point
baselines, timed interleaved in the same run, best of N each:

- the course's way: the model written plainly for scalars (``math``, floats), one
  ``scipy.optimize.root`` per point on (V̇, α̇, q̇) = 0, a central-difference A4 with step 0.05,
  ``numpy.linalg.eigvals`` (:func:`course_point`);
- the library-based baseline (kept from before): the same per point, but built on flightdyn's
  ``configure`` and array-generic ``state_derivative`` (:func:`baseline_point`).

Prints the times, both ratios, and how the baselines' answers compare with flightdyn's (they have
no notion of front side or of no-equilibrium).

Usage: ``python benchmarks/seed_grid.py [--smoke] [--repeat N]``
"""

from __future__ import annotations

import argparse
import math
import platform
import time

import numpy as np
from scipy.optimize import root

import flightdyn as fd
from flightdyn.model.aircraft import configure
from flightdyn.model.atmosphere import speed_of_sound
from flightdyn.model.dynamics import state_derivative


# --- the course's way: the model written again, plainly, for scalars (the baseline, not the product) ---

def course_coefficients(ac, ms, km):
    """The coefficients of §7 for one point, plain floats (eqs. (8), (15), (60)–(67), (77)–(80))."""
    def gradient(lam):
        return math.pi * lam / (1 + math.sqrt(1 + (lam / 2) ** 2))

    a0 = -2 * math.pi / 180
    clw, clt = gradient(ac.aspect_ratio), gradient(ac.tail_aspect_ratio)
    ratio = ac.tail_area / ac.wing_area
    lt = 0.5 * ac.fuselage_length
    vt = lt * ac.tail_area / (ac.mean_chord * ac.wing_area)
    m = (1 - km) * ac.owe + km * ac.mtow
    return dict(m=m, iyy=0.5 * m * ac.fuselage_length ** 2 / 12, f0=ac.max_thrust, s=ac.wing_area, c=ac.mean_chord,
                lam=ac.aspect_ratio, lamt=ac.tail_aspect_ratio, ratio=ratio, lt=lt, clw=clw, clt=clt,
                cl0=-(clw - clt * ratio * 0.25) * a0, cla=clw + ratio * clt * 0.75, cld=ratio * clt,
                clq=lt * ratio * clt * 1.3, cma=-ms * clw, cmd=-vt * clt, cmq=-vt * clt * 1.3)


def course_f(x, u, k):
    """ẋ of eq. (3) for one point, plain scalar arithmetic (as the course's script writes it)."""
    _, h, v, alpha, theta, q = x
    dphr, dth = u
    a0 = -2 * math.pi / 180
    t = 288.15 - 0.0065 * h
    rho = 1.225 * (t / 288.15) ** (9.80665 / (287.05 * 0.0065) - 1)
    mach = v / math.sqrt(1.4 * 287.05 * t)
    qs = 0.5 * rho * v * v * k["s"]
    cl = k["cl0"] + k["cla"] * alpha + k["cld"] * dphr + k["clq"] * q / v - 2e-6 * abs((alpha - a0) * 180 / math.pi) ** 4.2
    clw = k["clw"] * (alpha - a0)
    clt = k["clt"] * (alpha - 0.25 * (alpha - a0) + dphr + 1.3 * q * k["lt"] / v)
    cd = 0.025 + clw ** 2 / (math.pi * k["lam"]) + k["ratio"] * clt ** 2 / (math.pi * k["lamt"]) \
        + k["ratio"] * clt * clw / (math.pi * k["lam"])
    cm = -0.59 + k["cma"] * (alpha - a0) + k["cmd"] * dphr + k["cmq"] * q * k["lt"] / v
    f = k["f0"] * (rho / 1.225) ** 0.6 * (0.568 + 0.25 * (1.2 - mach) ** 3) * dth
    gamma = theta - alpha
    m = k["m"]
    return [v * math.cos(gamma), v * math.sin(gamma),
            (f * math.cos(alpha) - qs * cd) / m - 9.80665 * math.sin(gamma),
            q - (qs * cl + f * math.sin(alpha)) / (m * v) + 9.80665 * math.cos(gamma) / v,
            q, qs * k["c"] * cm / k["iyy"]]


def course_point(ac, h, mach, ms, km):
    """The course's way for one point: scipy root on (V̇, α̇, q̇), central-difference A4 (step 0.05), eigvals."""
    k = course_coefficients(ac, ms, km)
    va = mach * math.sqrt(1.4 * 287.05 * (288.15 - 0.0065 * h))

    def residual(z):
        alpha, dphr, dth = z
        f = course_f((0.0, h, va, alpha, alpha, 0.0), (dphr, dth), k)
        return [f[2], f[3], f[5]]

    sol = root(residual, x0=[0.05, -0.1, 0.5], method="hybr")
    alpha, dphr, dth = sol.x
    x = np.array([0.0, h, va, alpha, alpha, 0.0])
    u = (dphr, dth)
    step = 0.05
    a4 = np.empty((4, 4))
    for j, col in enumerate((2, 3, 4, 5)):
        up, down = x.copy(), x.copy()
        up[col] += step
        down[col] -= step
        a4[:, j] = (np.array(course_f(up, u, k)[2:]) - np.array(course_f(down, u, k)[2:])) / (2 * step)
    eig = np.linalg.eigvals(a4)
    return sol.success, alpha, dth, eig


# --- the library-based baseline (kept from before, labelled as such) --------------------------

def baseline_point(ac, h, mach, ms, km):
    """Trim + central-difference Jacobian + eigvals for one point, on flightdyn's configure and state_derivative."""
    cfg = configure(ac, static_margin=ms, mass_coeff=km)
    va = mach * float(speed_of_sound(h))

    def residual(z):
        alpha, dphr, dth = z
        x = np.array([0.0, h, va, alpha, alpha, 0.0])
        return state_derivative(x, np.array([dphr, dth]), cfg)[[2, 3, 5]]

    sol = root(residual, x0=[0.05, -0.1, 0.5], method="hybr")
    alpha, dphr, dth = sol.x
    x = np.array([0.0, h, va, alpha, alpha, 0.0])
    u = np.array([dphr, dth])
    step = 1e-6
    a = np.empty((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = step
        a[:, j] = (state_derivative(x + e, u, cfg) - state_derivative(x - e, u, cfg)) / (2 * step)
    eig = np.linalg.eigvals(a[2:, 2:])
    return sol.success, alpha, dth, eig


def run_baseline(point, flat, fleet_by_name):
    """All points through ``point``: (seconds, agree, diverged, wrong) against flightdyn's α."""
    t0 = time.perf_counter()
    agree = diverged = wrong = 0
    for i, (name, h, mach, ms, km) in enumerate(flat.indexes["p"]):
        success, alpha, _, _ = point(fleet_by_name[name], h, mach, ms, km)
        ours = float(flat.alpha.values[i])
        if not success:
            diverged += 1
        elif np.isfinite(ours) and abs(alpha - ours) < 1e-8:
            agree += 1
        else:
            wrong += 1
    return time.perf_counter() - t0, agree, diverged, wrong


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="one aircraft, two altitudes (CI: keeps it from rotting)")
    parser.add_argument("--repeat", type=int, default=5, help="interleaved repetitions (the best of each is kept)")
    args = parser.parse_args()
    fleet = fd.list_aircraft()[:1] if args.smoke else fd.list_aircraft()
    axes = dict(altitude=[3000.0, 10000.0]) if args.smoke else {}
    by_name = {a.name: a for a in fleet}
    ds = fd.trim_grid(fleet, **axes)  # warm-up: loads the compiled kernel
    flat = ds.stack(p=("aircraft", "altitude", "mach", "static_margin", "mass_coeff"))
    n = int(ds.status.size)
    best = {"trim_grid": np.inf, "course": np.inf, "library": np.inf}
    answers = {}
    for r in range(max(1, args.repeat)):
        t0 = time.perf_counter()
        ds = fd.trim_grid(fleet, **axes)
        best["trim_grid"] = min(best["trim_grid"], time.perf_counter() - t0)
        seconds, *answers["course"] = run_baseline(course_point, flat, by_name)
        best["course"] = min(best["course"], seconds)
        if r < 2:  # 2 s a pass: best of two is enough
            seconds, *answers["library"] = run_baseline(baseline_point, flat, by_name)
            best["library"] = min(best["library"], seconds)

    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}, numpy {np.__version__}")
    print(f"points: {n} ({len(fleet)} aircraft); statuses: {fd.status_counts(ds)}")
    print(f"flightdyn.trim_grid (compiled kernel + Dataset, best of {args.repeat}): {best['trim_grid'] * 1e3:9.2f} ms  "
          f"({best['trim_grid'] / n * 1e6:.2f} us/point)")
    print(f"course's way (plain scalar model, root, central-diff A4 step 0.05, eigvals): {best['course'] * 1e3:9.2f} ms  "
          f"({best['course'] / n * 1e6:.1f} us/point)")
    print(f"library-based baseline (configure + state_derivative per point, root, central diff, eigvals): "
          f"{best['library'] * 1e3:9.2f} ms  ({best['library'] / n * 1e6:.1f} us/point)")
    print(f"ratio course's way / trim_grid: {best['course'] / best['trim_grid']:.1f}x")
    print(f"ratio library-based baseline / trim_grid: {best['library'] / best['trim_grid']:.1f}x")
    for label, key in (("course's way", "course"), ("library-based", "library")):
        agree, diverged, wrong = answers[key]
        print(f"{label} answers: {agree} agree with flightdyn to 1e-8 rad, {diverged} did not converge, "
              f"{wrong} converged elsewhere (a no-equilibrium point or the back side of the lift curve)")


if __name__ == "__main__":
    main()

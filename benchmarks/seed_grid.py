"""Benchmark: the whole seed study (6 aircraft x 160 points: trim + linearization + modes).

Vectorised ``flightdyn.trim_grid`` against a per-point baseline written the usual way, in the
same run: one ``scipy.optimize.root`` per point on (V̇, α̇, q̇) = 0, a central-difference
Jacobian, ``numpy.linalg.eigvals``. Prints both times, the ratio, and how the baseline's
answers compare with flightdyn's (it has no notion of front side or of no-equilibrium).

Usage: ``python benchmarks/seed_grid.py [--smoke] [--repeat N]``
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np
from scipy.optimize import root

import flightdyn as fd
from flightdyn.model.aircraft import configure
from flightdyn.model.atmosphere import speed_of_sound
from flightdyn.model.dynamics import state_derivative


def baseline_point(ac, h, mach, ms, km):
    """Trim + central-difference Jacobian + eigvals for one point, the per-point way."""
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="one aircraft, two altitudes (CI: keeps it from rotting)")
    parser.add_argument("--repeat", type=int, default=5, help="repetitions of the vectorised run (best is kept)")
    args = parser.parse_args()
    fleet = fd.list_aircraft()[:1] if args.smoke else fd.list_aircraft()
    axes = dict(altitude=[3000.0, 10000.0]) if args.smoke else {}

    best = np.inf
    for _ in range(max(1, args.repeat)):
        t0 = time.perf_counter()
        ds = fd.trim_grid(fleet, **axes)
        best = min(best, time.perf_counter() - t0)
    n = int(ds.status.size)

    t0 = time.perf_counter()
    agree = diverged = wrong = 0
    flat = ds.stack(p=("aircraft", "altitude", "mach", "static_margin", "mass_coeff"))
    for i, (name, h, mach, ms, km) in enumerate(flat.indexes["p"]):
        success, alpha, dth, _ = baseline_point(fd.get_aircraft(name), h, mach, ms, km)
        ours = float(flat.alpha.values[i])
        if not success:
            diverged += 1
        elif np.isfinite(ours) and abs(alpha - ours) < 1e-8:
            agree += 1
        else:
            wrong += 1
    baseline = time.perf_counter() - t0

    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}, numpy {np.__version__}")
    print(f"points: {n} ({len(fleet)} aircraft); statuses: {fd.status_counts(ds)}")
    print(f"flightdyn.trim_grid (vectorised, best of {args.repeat}): {best * 1e3:9.2f} ms  ({best / n * 1e6:.1f} us/point)")
    print(f"per-point scipy baseline (root + central diff + eigvals):  {baseline * 1e3:9.2f} ms  ({baseline / n * 1e6:.1f} us/point)")
    print(f"ratio baseline / vectorised: {baseline / best:.1f}x")
    print(f"baseline answers: {agree} agree with flightdyn to 1e-8 rad, {diverged} did not converge, "
          f"{wrong} converged elsewhere (a no-equilibrium point or the back side of the lift curve)")


if __name__ == "__main__":
    main()

"""Benchmark: cost per point of the compiled trim-grid kernel and of ``trim_grid``, 10^2 to 10^7 points.

For each size, in a fresh process (its peak resident memory is its own), timed interleaved, best
of N: the bare kernel on one thread and on two (``flightdyn.analysis.kernel.run_grid``: trim +
status + A4 + eigenvalues + modes, no Dataset), and ``fd.trim_grid`` (the same plus the envelope
flags and the xarray Dataset). In the parent, the course's way (``seed_grid.course_point``:
scipy root, central-difference A4 step 0.05, eigvals) is timed on a random sample of points.
Then the compile cost: the first grid in a process with an empty numba cache (compilation), the
same with the cache warm, and the wall time of ``flightdyn trim …`` from a cold start.

Before the children, 4 GB of fresh memory is touched once (``--warm-memory-mb``, see :func:`warm_memory`).

Usage: ``python benchmarks/kernel_scale.py [--smoke] [--max-points N] [--repeat N] [--warm-memory-mb MB]``
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from envelope import SHAPES as ENVELOPE_SHAPES  # noqa: E402  (the same grids, 10^2 … 10^6)

#: (altitudes, Machs, static margins, mass coefficients) for one aircraft (A320).
SHAPES = {**ENVELOPE_SHAPES, 10**7: (100, 100, 100, 10)}

CHILD = r"""
import json, resource, sys, time
import numpy as np
import flightdyn as fd
from flightdyn.analysis import kernel
from flightdyn.model.aircraft import NUMERIC_FIELDS, configure_parameters
n_alt, n_mach, n_ms, n_km, repeat = map(int, sys.argv[1:6])
axes = dict(altitude=np.linspace(0, 11000, n_alt), mach=np.linspace(0.3, 0.85, n_mach),
            static_margin=np.linspace(0.05, 1.0, n_ms), mass_coeff=np.linspace(0.1, 1.0, n_km))
ac = fd.get_aircraft("A320")
params = {k: np.array([getattr(ac, k)]).reshape(1, 1, 1) for k in NUMERIC_FIELDS}
cfg = configure_parameters(params, static_margin=axes["static_margin"].reshape(1, -1, 1),
                           mass_coeff=axes["mass_coeff"].reshape(1, 1, -1))
ptab = kernel.parameter_table(cfg, (1, n_ms, n_km))
for par in (False, True):  # warm-up: load both kernels from the cache
    kernel.run_grid(ptab, axes["altitude"][:1], axes["mach"][:1], 0.0, parallel=par)
fd.trim_grid("A320", altitude=[5000.0], mach=[0.6], static_margin=[0.2], mass_coeff=[0.5])
best = {"serial": 1e99, "parallel": 1e99, "trim_grid": 1e99}
for _ in range(repeat):
    for key in best:
        t0 = time.perf_counter()
        if key == "trim_grid":
            ds = fd.trim_grid("A320", **axes)
        else:
            out = kernel.run_grid(ptab, axes["altitude"], axes["mach"], 0.0, parallel=key == "parallel")
        best[key] = min(best[key], time.perf_counter() - t0)
        if key == "trim_grid":
            n, counts = int(ds.status.size), fd.status_counts(ds)
        out = ds = None  # each run allocates its outputs anew, as a user's call does
print(json.dumps({"points": n, **best, "counts": counts,
                  "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""

COMPILE = r"""
import time
t0 = time.perf_counter()
import flightdyn as fd
from flightdyn.analysis import kernel
t1 = time.perf_counter()
fd.trim_grid("A320")
t2 = time.perf_counter()
kernel.run_grid(kernel.parameter_table(fd.configure(fd.get_aircraft("A320"), static_margin=0.2, mass_coeff=0.5),
                                       (1, 1, 1)), [5000.0], [0.6], 0.0, parallel=True)
t3 = time.perf_counter()
print(f"{t1 - t0:.2f} {t2 - t1:.2f} {t3 - t2:.2f}")
"""


def course_per_point(sample: int) -> float:
    from seed_grid import course_point

    import flightdyn as fd

    rng = np.random.default_rng(0)
    ac = fd.get_aircraft("A320")
    points = [(rng.uniform(0, 11000), rng.uniform(0.3, 0.85), rng.uniform(0.05, 1.0), rng.uniform(0.1, 1.0))
              for _ in range(sample)]
    t0 = time.perf_counter()
    for p in points:
        course_point(ac, *p)
    return (time.perf_counter() - t0) / sample


def compile_times(env_cache: str | None) -> list[float]:
    env = dict(os.environ, **({"NUMBA_CACHE_DIR": env_cache} if env_cache else {}))
    out = subprocess.run([sys.executable, "-c", COMPILE], capture_output=True, text=True, check=True, env=env)
    return [float(v) for v in out.stdout.split()]


def cold_trim(repeat: int) -> float:
    exe = Path(sys.executable).with_name("flightdyn")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "flightdyn.cli"]
    cmd += "trim --aircraft A320 --altitude FL260 --mach 0.7 --static-margin 0.2 --mass-coeff 0.5".split()
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True)
        best = min(best, time.perf_counter() - t0)
    return best


WARM = r"""
import sys, time
import numpy as np
t0 = time.perf_counter()
block = np.ones(int(sys.argv[1]) * 2**20 // 8)
print(time.perf_counter() - t0)
"""


def warm_memory(megabytes: int) -> float:
    """Touch ``megabytes`` of fresh memory once, in a process of its own, and return the cost in seconds per GB.

    On a freshly started virtual machine (this sandbox is one), the first touch of memory the VM
    has never used is slow (the host backs the page then: about 3.5 s/GB seen here, against 0.1-0.2
    s/GB for memory the VM has used before); a physical machine has no such cost. Touching it once
    before the timed children run keeps that start-up artefact out of the per-point figures; the
    cost is printed. (In a process of its own: a child's peak RSS would otherwise start at this one's.)
    """
    if megabytes <= 0:
        return 0.0
    out = subprocess.run([sys.executable, "-c", WARM, str(megabytes)], capture_output=True, text=True, check=True)
    return float(out.stdout) / (megabytes / 1024)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="10^2 and 10^3 points only, no compile run (CI)")
    parser.add_argument("--repeat", type=int, default=3, help="interleaved repetitions per size (best kept)")
    parser.add_argument("--max-points", type=int, default=10**7)
    parser.add_argument("--sample", type=int, default=200, help="points timed for the course's way")
    parser.add_argument("--warm-memory-mb", type=int, default=None,
                        help="fresh memory touched once before the children run (default: 4096, 0 with --smoke)")
    args = parser.parse_args()
    sizes = [n for n in SHAPES if n <= (10**3 if args.smoke else args.max_points)]
    sample = 20 if args.smoke else args.sample
    base = course_per_point(sample)
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores (shared), python {platform.python_version()}, "
          f"numpy {np.__version__}")
    print(f"course's way: {base * 1e6:.0f} us/point (sample of {sample})")
    warm_mb = (0 if args.smoke else 4096) if args.warm_memory_mb is None else args.warm_memory_mb
    if warm_mb:
        print(f"first touch of {warm_mb} MB of fresh memory (done once, before the timed runs): "
              f"{warm_memory(warm_mb):.2f} s/GB")
    print(f"{'points':>9} {'kernel 1 thread':>16} {'kernel 2 threads':>17} {'trim_grid':>10} {'grid/kernel':>12} "
          f"{'course/grid':>12} {'peak RSS (MB)':>14}   (us/point)")
    for n in sizes:
        out = subprocess.run([sys.executable, "-c", CHILD, *map(str, SHAPES[n]), str(max(1, args.repeat))],
                             capture_output=True, text=True, check=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        per = {k: r[k] / r["points"] for k in ("serial", "parallel", "trim_grid")}
        fastest = min(per["serial"], per["parallel"])
        print(f"{r['points']:>9} {per['serial'] * 1e6:>16.3f} {per['parallel'] * 1e6:>17.3f} "
              f"{per['trim_grid'] * 1e6:>10.3f} {per['trim_grid'] / fastest:>11.2f}x {base / per['trim_grid']:>11.0f}x "
              f"{r['max_rss_mb']:>14.0f}")
    print(f"ratio course's way / trim_grid at {r['points']} points: {base / per['trim_grid']:.0f}x; "
          f"ratio trim_grid / fastest bare kernel: {per['trim_grid'] / fastest:.2f}x")
    if not args.smoke:
        with tempfile.TemporaryDirectory() as cache:
            cold = compile_times(cache)
        warm = compile_times(None)
        print(f"compile (empty numba cache): import {cold[0]:.2f} s, first seed-size grid {cold[1]:.2f} s, "
              f"first parallel grid {cold[2]:.2f} s")
        print(f"warm cache: import {warm[0]:.2f} s, first seed-size grid {warm[1]:.2f} s, first parallel grid {warm[2]:.2f} s")
        print(f"flightdyn trim ... cold start, wall (best of 5): {cold_trim(5):.2f} s")


if __name__ == "__main__":
    main()

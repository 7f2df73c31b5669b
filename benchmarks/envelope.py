"""Benchmark: cost growth of ``trim_grid`` (trim + Jacobian + eigenvalues + modes) from 10^2 to
10^6 points, time and peak memory, against the two per-point baselines of
``benchmarks/seed_grid.py``, timed in the same run (interleaved, point by point) on a random
sample of points: the course's way (the model written plainly for scalars, one
``scipy.optimize.root``, a central-difference A4 with step 0.05, ``numpy.linalg.eigvals``) and the
library-based baseline (the same on flightdyn's ``configure`` and array-generic ``state_derivative``).

Each size runs in a fresh subprocess so that its peak resident memory is its own.
Usage: ``python benchmarks/envelope.py [--smoke] [--max-points N]``
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

SHAPES = {  # (altitudes, Machs, static margins, mass coefficients) for one aircraft
    10**2: (10, 10, 1, 1),
    10**3: (10, 10, 10, 1),
    10**4: (10, 10, 10, 10),
    10**5: (100, 10, 10, 10),
    10**6: (100, 100, 10, 10),
}

CHILD = r"""
import json, resource, sys, time
import numpy as np
import flightdyn as fd
n_alt, n_mach, n_ms, n_km = map(int, sys.argv[1:5])
axes = dict(altitude=np.linspace(0, 11000, n_alt), mach=np.linspace(0.3, 0.85, n_mach),
            static_margin=np.linspace(0.05, 1.0, n_ms), mass_coeff=np.linspace(0.1, 1.0, n_km))
fd.trim_grid("A320", altitude=[5000.0], mach=[0.6], static_margin=[0.2], mass_coeff=[0.5])  # warm up
t0 = time.perf_counter()
ds = fd.trim_grid("A320", **axes)
elapsed = time.perf_counter() - t0
counts = fd.status_counts(ds)
print(json.dumps({"seconds": elapsed, "points": int(ds.status.size), "counts": counts,
                  "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def baselines_per_point(sample: int) -> tuple[float, float]:
    """Seconds per point of the course's way and of the library-based baseline, interleaved point by point."""
    sys.path.insert(0, str(Path(__file__).parent))
    from seed_grid import baseline_point, course_point

    import flightdyn as fd

    rng = np.random.default_rng(0)
    ac = fd.get_aircraft("A320")
    spent = [0.0, 0.0]
    for _ in range(sample):
        point = (rng.uniform(0, 11000), rng.uniform(0.3, 0.85), rng.uniform(0.05, 1.0), rng.uniform(0.1, 1.0))
        for k, way in enumerate((course_point, baseline_point)):
            t0 = time.perf_counter()
            way(ac, *point)
            spent[k] += time.perf_counter() - t0
    return spent[0] / sample, spent[1] / sample


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="10^2 and 10^3 points only (CI)")
    parser.add_argument("--repeat", type=int, default=1, help="accepted for the smoke runner")
    parser.add_argument("--max-points", type=int, default=10**6)
    parser.add_argument("--sample", type=int, default=200, help="points timed for the per-point baselines")
    args = parser.parse_args()
    sizes = [n for n in SHAPES if n <= (10**3 if args.smoke else args.max_points)]
    sample = 20 if args.smoke else args.sample
    course, library = baselines_per_point(sample)
    print(f"machine: {platform.machine()}, python {platform.python_version()}, numpy {np.__version__}")
    print(f"course's way: {course * 1e6:.0f} us/point, library-based baseline: {library * 1e6:.0f} us/point "
          f"(sample of {sample}, interleaved)")
    print(f"{'points':>9} {'time (s)':>9} {'us/point':>9} {'peak RSS (MB)':>14} {'course':>7} {'library':>8}  statuses")
    for n in sizes:
        out = subprocess.run([sys.executable, "-c", CHILD, *map(str, SHAPES[n])], capture_output=True, text=True, check=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        per = r["seconds"] / r["points"]
        print(f"{r['points']:>9} {r['seconds']:>9.3f} {per * 1e6:>9.2f} {r['max_rss_mb']:>14.0f} {course / per:>6.0f}x "
              f"{library / per:>7.0f}x  {r['counts']}")
    print(f"ratios at the largest grid: course's way / trim_grid {course / per:.0f}x, "
          f"library-based baseline / trim_grid {library / per:.0f}x")


if __name__ == "__main__":
    main()

"""Benchmarks run in smoke mode so that they never rot (figures are in BENCHMARKS.md, not asserted).

No time is asserted: each script's run is checked on a number it computes that can be had
independently (the statuses of the same grid computed here, the agreement with a reference
integrator or solver, an identity between the printed figures, no failed request).
"""

import ast
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.core.status import EQUILIBRIUM_STATUSES

BENCH = Path(__file__).resolve().parent.parent / "benchmarks"
NUMBER = r"([-+0-9.eE]+)"


def _seed_grid(out: str) -> None:
    # the smoke grid: the first aircraft at two altitudes, the seed's other axes
    n, counts = re.search(r"points: (\d+) \(1 aircraft\); statuses: (\{.*\})", out).groups()
    ds = fd.trim_grid(fd.list_aircraft()[:1], altitude=[3000.0, 10000.0])
    assert ast.literal_eval(counts) == fd.status_counts(ds) and int(n) == ds.status.size
    agree, diverged, wrong = map(int, re.search(r"(\d+) agree with flightdyn to 1e-8 rad, (\d+) did not converge, "
                                                r"(\d+) converged elsewhere", out).groups())
    # scipy.optimize.root, point by point, finds flightdyn's alpha wherever flightdyn has an equilibrium
    found = fd.status_counts(ds)
    assert agree == sum(found.get(s, 0) for s in EQUILIBRIUM_STATUSES) and wrong == 0
    assert agree + diverged == int(n)


def _envelope(out: str) -> None:
    rows = re.findall(r"^\s*(\d+)\s+\S+\s+\S+\s+\S+\s+\S+x\s+\S+x\s+(\{.*\})$", out, flags=re.M)
    assert [int(n) for n, _ in rows] == [100, 1000]
    for (n, counts), n_ms in zip(rows, (1, 10)):  # SHAPES of benchmarks/envelope.py: 10 x 10 x n_ms x 1
        axes = dict(altitude=np.linspace(0, 11000, 10), mach=np.linspace(0.3, 0.85, 10),
                    static_margin=np.linspace(0.05, 1.0, n_ms), mass_coeff=np.linspace(0.1, 1.0, 1))
        assert ast.literal_eval(counts) == fd.status_counts(fd.trim_grid("A320", **axes)), n


def _batch_simulation(out: str) -> None:
    # the batched RK4 against solve_ivp(DOP853, rtol=1e-10) on a sample of the same runs
    error = float(re.search(rf"max error / response amplitude = {NUMBER} \(goal 1e-6\)", out).group(1))
    assert error < 1e-6
    assert re.search(r"left the domain: 0\b", out)
    # the numpy baseline (before issue 12) and the compiled integrator: the same RK4 at the same step
    assert float(re.search(rf"numpy baseline vs compiled: max difference / n_z range {NUMBER}", out).group(1)) < 1e-9
    batch = float(re.search(rf"summaries only \(best of \d+\):\s+{NUMBER} s", out).group(1))
    numpy_s, bare = map(float, re.search(rf"one core, baseline\):\s+{NUMBER} s; .*same step\):\s+{NUMBER} s",
                                         out).groups())
    for name, (num, den) in {"numpy baseline / simulate_batch": (numpy_s, batch),
                             "simulate_batch / bare compiled two-thread RK4": (batch, bare)}.items():
        ratio = float(re.search(rf"ratio {re.escape(name)}: {NUMBER}x", out).group(1))
        # each time is printed to 0.005 s, the ratio to 0.005
        assert (num - 0.005) / (den + 0.005) - 0.005 <= ratio <= (num + 0.005) / max(den - 0.005, 1e-9) + 0.005, name


def _report_time(out: str) -> None:
    rows = re.findall(rf"^(session1 \(en\)|sum of the sections, one process each)\s+{NUMBER}\s+{NUMBER}\s+{NUMBER}x$", out,
                      flags=re.M)
    assert [r[0] for r in rows] == ["session1 (en)", "sum of the sections, one process each"]
    for _, base, this, ratio in rows:
        base, this, ratio = float(base), float(this), float(ratio)
        # the ratio is the quotient of the two printed times (each rounded to 0.005 s, the ratio to 0.005)
        assert (base - 0.005) / (this + 0.005) - 0.005 <= ratio <= (base + 0.005) / (this - 0.005) + 0.005


def _figure_save(out: str) -> None:
    rows = re.findall(r"^(\S+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)$", out, flags=re.M)
    assert [r[0] for r in rows][-1] == "total" and len(rows) == 2  # the smoke run: one figure and the total
    figure, total = ([int(v) for v in r[1:]] for r in rows)
    assert figure == total
    before, saved = total[0], total[1]
    ratio = float(re.search(rf"ratio before / save\(\): {NUMBER}x", out).group(1))
    # each total is printed to 0.5 ms, the ratio to 0.005
    assert (before - 0.5) / (saved + 0.5) - 0.005 <= ratio <= (before + 0.5) / max(saved - 0.5, 1e-9) + 0.005


def _import_time(out: str) -> None:
    for label in ("import flightdyn", "flightdyn trim", "flightdyn turn"):
        assert re.search(rf"^{label} \(this\): imports \d+ ms, top 10 packages", out, flags=re.M), label
        base, this, ratio = map(float, re.search(rf"{label}, wall of a fresh process: baseline {NUMBER} s, this "
                                                 rf"{NUMBER} s, ratio {NUMBER}x", out).groups())
        # each time is printed to 0.0005 s, the ratio to 0.005
        assert (base - 5e-4) / (this + 5e-4) - 0.005 <= ratio <= (base + 5e-4) / (this - 5e-4) + 0.005
    assert "pint" not in re.search(r"flightdyn trim \(this\).*\n(.*)", out).group(1)  # a bare number needs no pint
    assert "pint" not in re.search(r"flightdyn turn \(this\).*\n(.*)", out).group(1)  # nor 180kt


def _web_load(out: str) -> None:
    counts = [int(n) for n in re.findall(r"n=\s*(\d+)", out)]
    errors = [int(e) for e in re.findall(r"errors (\d+)", out)]
    assert counts and min(counts) > 0 and errors and max(errors) == 0
    shares = [int(p) for p in re.findall(r"\((\d+)%\)", out.split("\n", 2)[1])]
    assert len(shares) == 6 and abs(sum(shares) - 100) <= 3  # the parts of one /api/modes, rounded to 1 %


def _kernel_scale(out: str) -> None:
    course = float(re.search(rf"course's way: {NUMBER} us/point", out).group(1))
    rows = re.findall(rf"^\s*(\d+)\s+{NUMBER}\s+{NUMBER}\s+{NUMBER}\s+{NUMBER}x\s+(\d+)x\s+\d+$", out, flags=re.M)
    assert [int(r[0]) for r in rows] == [100, 1000]
    for _, one, two, grid, grid_over_kernel, course_over_grid in rows:
        one, two, grid = float(one), float(two), float(grid)
        # identities between the printed columns (each rounded as printed)
        assert abs(float(grid_over_kernel) - grid / min(one, two)) <= 0.01 * grid / min(one, two) + 0.005
        assert abs(int(course_over_grid) - course / grid) <= 0.5 + 1e-3 * course / grid


def _explorer_drag(out: str) -> None:
    # the responses wait for the release: no simulation asked for during the drag, and no error shown
    during = re.findall(r"requests during the drag (\{.*\})", out)
    assert during and all("/api/modes" in d and "/api/simulate" not in d for d in during)
    assert int(re.search(r"error states shown: (\d+)", out).group(1)) == 0
    drag = float(re.search(rf"responses after release: best {NUMBER} s, median {NUMBER}", out).group(2))
    step = float(re.search(rf"responses after one step: best {NUMBER} s, median {NUMBER}", out).group(2))
    assert abs(float(re.search(rf"ratio drag/step \(median\): {NUMBER}", out).group(1)) - drag / step) <= 0.01 + 0.005 * drag / step


CHECKS = {"seed_grid.py": _seed_grid, "explorer_drag.py": _explorer_drag, "kernel_scale.py": _kernel_scale, "envelope.py": _envelope, "batch_simulation.py": _batch_simulation,
          "report_time.py": _report_time, "figure_save.py": _figure_save, "import_time.py": _import_time, "web_load.py": _web_load}


def test_every_benchmark_is_checked():
    assert sorted(CHECKS) == sorted(p.name for p in BENCH.glob("*.py"))


@pytest.mark.slow
@pytest.mark.parametrize("script", sorted(CHECKS))
def test_benchmark_smoke(script):
    proc = subprocess.run([sys.executable, str(BENCH / script), "--smoke", "--repeat", "1"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "ratio" in proc.stdout
    CHECKS[script](proc.stdout)

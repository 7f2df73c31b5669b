"""Benchmark: the cost of writing a report figure, per format and for the layout engine.

For each figure of the chosen sections (drawn once per repetition by its study's ``plot``), timed
interleaved, best of ``--repeat``:

- **before**: PNG (150 dpi) then SVG, constrained layout run by each ``savefig`` (the report's way
  before issue 23);
- **save()**: :func:`flightdyn.plotting.style.save` (PNG laid out, SVG with that layout frozen);
- the parts: the PNG with the layout frozen (rendering alone), the SVG with the layout frozen,
  the PNG laid out (so the engine's cost is PNG laid out − PNG frozen).

Prints ms per figure, the totals and the ratio before / save(). Figures are written to a
temporary folder. Usage: ``python benchmarks/figure_save.py [--sections session3 ...] [--repeat 3]``
(``--smoke``: the first figure of session 1, once).
"""

from __future__ import annotations

import argparse
import io
import os
import platform
import tempfile
import time
from pathlib import Path

import flightdyn as fd
from flightdyn.plotting.style import DPI, save
from flightdyn.report import _builder

SECTIONS = ("session1", "session2", "session3", "turn", "envelope", "validity")
COLUMNS = ("before", "save()", "png laid out", "png frozen", "svg frozen")


def _savefig(fig, fmt: str) -> None:
    fig.savefig(io.BytesIO(), format=fmt, dpi=DPI, metadata={"Date": None} if fmt == "svg" else {"Software": None})


def _timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def measure(study, out: Path) -> dict:
    """One repetition for one figure: seconds of each column."""
    times = {}
    fig = study.plot(lang="en")
    times["before"] = _timed(lambda: (_savefig(fig, "png"), _savefig(fig, "svg")))
    fig.clear()
    fig = study.plot(lang="en")
    times["save()"] = _timed(lambda: save(fig, out / study.key))
    fig.clear()
    fig = study.plot(lang="en")
    times["png laid out"] = _timed(lambda: _savefig(fig, "png"))
    engine = fig.get_layout_engine()
    fig.set_layout_engine("none")
    times["png frozen"] = _timed(lambda: _savefig(fig, "png"))
    times["svg frozen"] = _timed(lambda: _savefig(fig, "svg"))
    fig.set_layout_engine(engine)
    fig.clear()
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sections", nargs="+", choices=SECTIONS, default=["session3"])
    parser.add_argument("--aircraft", default="A320")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--smoke", action="store_true", help="the first figure of session 1, once (CI)")
    args = parser.parse_args()
    if args.smoke:
        args.sections, args.repeat = ["session1"], 1
    aircraft = fd.get_aircraft(args.aircraft)  # the edge: the studies take the Aircraft
    studies = [s for name in args.sections for s in _builder(name)(aircraft)]
    if args.smoke:
        studies = studies[:1]
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores (shared), python {platform.python_version()}; "
          f"load average {os.getloadavg()[0]:.1f}; {len(studies)} figures of {', '.join(args.sections)}, "
          f"best of {args.repeat}")
    best = {s.key: dict.fromkeys(COLUMNS, float("inf")) for s in studies}
    with tempfile.TemporaryDirectory() as out:
        for _ in range(args.repeat):
            for study in studies:
                for col, t in measure(study, Path(out)).items():
                    best[study.key][col] = min(best[study.key][col], t)
    print(f"{'figure (ms)':12s}" + "".join(f"{c:>14s}" for c in COLUMNS))
    for key, row in best.items():
        print(f"{key:12s}" + "".join(f"{1000 * row[c]:14.0f}" for c in COLUMNS))
    total = {c: sum(row[c] for row in best.values()) for c in COLUMNS}
    print(f"{'total':12s}" + "".join(f"{1000 * total[c]:14.0f}" for c in COLUMNS))
    layout = total["png laid out"] - total["png frozen"]
    print(f"shares of 'before': layout engine (twice) {200 * layout / total['before']:.0f} %, "
          f"PNG rendering {100 * total['png frozen'] / total['before']:.0f} %, "
          f"SVG rendering {100 * total['svg frozen'] / total['before']:.0f} %")
    print(f"ratio before / save(): {total['before'] / total['save()']:.2f}x")


if __name__ == "__main__":
    main()

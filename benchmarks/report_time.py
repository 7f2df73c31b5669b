"""Benchmark: wall time of ``flightdyn report``, section by section, this checkout against another.

Each measured thing is one fresh ``flightdyn report`` process, as a student runs it (Python start,
imports, computation, figures, files): one section at a time (``--sections NAME --workers 1``),
then the whole report (all sections, the default parallel processes). The two checkouts — this
one and ``--baseline DIR`` (another checkout of flightdyn, e.g. ``git worktree add DIR HEAD~1`` or
``git archive HEAD~1 | tar -x -C DIR``) — are timed interleaved, in the same run, with the same
Python (``PYTHONPATH=DIR/src``); best of ``--repeat``; the ratio is baseline / this checkout.
Without ``--baseline`` this checkout is timed against itself (the noise of the machine).

Bytecode caches are written and used, and one untimed warm-up report per checkout fills the
numba cache (``--no-warm-up`` to skip it): the figures are those of a user's second run.

Usage: ``python benchmarks/report_time.py [--baseline DIR] [--repeat 3] [--lang en fr] [--fleet]``
(``--smoke``: session 1 of one aircraft, once, no warm-up).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
SECTIONS = ("session1", "session2", "session3", "turn", "envelope", "validity")


def run_report(tree: Path, args: list[str]) -> float:
    """Wall time of one ``flightdyn report`` process on the checkout ``tree``, s."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(tree / "src")
    code = "import sys; from flightdyn.cli import main; sys.exit(main(sys.argv[1:]))"
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", code, "report", "--quiet", "--out", out, *args], env=env,
                              cwd=out, capture_output=True, text=True)
        wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"report {' '.join(args)} failed on {tree}:\n{proc.stderr[-2000:]}")
    return wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, default=None, metavar="DIR", help="the other checkout of flightdyn")
    parser.add_argument("--aircraft", default="A320")
    parser.add_argument("--sections", nargs="+", choices=SECTIONS, default=list(SECTIONS))
    parser.add_argument("--lang", nargs="+", choices=("en", "fr"), default=["en"])
    parser.add_argument("--repeat", type=int, default=3, help="best of N (default 3)")
    parser.add_argument("--fleet", action="store_true", help="also time --aircraft all (every section)")
    parser.add_argument("--no-warm-up", dest="warm_up", action="store_false")
    parser.add_argument("--smoke", action="store_true", help="session 1 of one aircraft, once (CI)")
    args = parser.parse_args()
    if args.smoke:
        args.sections, args.lang, args.repeat, args.warm_up = ["session1"], ["en"], 1, False
    base = (args.baseline or HERE).resolve()
    if not (base / "src" / "flightdyn").is_dir():
        raise SystemExit(f"--baseline {base}: not a flightdyn checkout (no src/flightdyn)")
    trees = {"baseline": base, "this": HERE}
    if args.smoke and base == HERE:
        trees = {"this": HERE}  # the smoke run checks that the script works: one run, not the same one twice
    cases = []
    for lang in args.lang:
        cases += [(f"{s} ({lang})", ["--aircraft", args.aircraft, "--lang", lang, "--sections", s, "--workers", "1"])
                  for s in args.sections]
        if not args.smoke:
            cases.append((f"whole report ({lang}, parallel)", ["--aircraft", args.aircraft, "--lang", lang,
                                                              "--sections", *args.sections]))
        if args.fleet:
            cases.append((f"--aircraft all ({lang})", ["--aircraft", "all", "--lang", lang, "--sections", *args.sections]))
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores (shared), python {platform.python_version()}; "
          f"load average at start {os.getloadavg()[0]:.1f}")
    print(f"baseline: {base}{' (this checkout: no --baseline)' if base == HERE else ''}\nthis:     {HERE}")
    if args.warm_up:
        for tree in trees.values():
            run_report(tree, ["--aircraft", args.aircraft, "--sections", *args.sections])
    best = {(label, name): float("inf") for label, _ in cases for name in trees}
    for _ in range(args.repeat):
        for label, report_args in cases:
            for name, tree in trees.items():
                best[label, name] = min(best[label, name], run_report(tree, report_args))
    if "baseline" not in trees:  # smoke, against itself: the one run stands for both columns
        best.update({(label, "baseline"): best[label, "this"] for label, _ in cases})
    print(f"best of {args.repeat}, interleaved; load average at end {os.getloadavg()[0]:.1f}")
    print(f"{'report':38s} {'baseline (s)':>12s} {'this (s)':>9s} {'ratio':>7s}")
    for label, _ in cases:
        b, t = best[label, "baseline"], best[label, "this"]
        print(f"{label:38s} {b:12.2f} {t:9.2f} {b / t:6.2f}x")
    sums = {name: sum(best[f"{s} ({lang})", name] for s in args.sections for lang in args.lang)
            for name in ("baseline", "this")}
    print(f"{'sum of the sections, one process each':38s} {sums['baseline']:12.2f} {sums['this']:9.2f} "
          f"{sums['baseline'] / sums['this']:6.2f}x")
    print(f"ratio baseline / this, sum of the sections: {sums['baseline'] / sums['this']:.2f}x")


if __name__ == "__main__":
    main()

"""Benchmark: what ``import flightdyn``, a cold ``flightdyn trim`` and ``turn`` load, this checkout against another.

For each checkout (this one and ``--baseline DIR``, another checkout of flightdyn; ``PYTHONPATH=DIR/src``,
the same Python), interleaved, best of ``--repeat`` fresh processes, with bytecode caches:

- ``python -X importtime -c "import flightdyn"``: the total and the ten packages that cost the most
  (self times of their modules summed);
- the same for ``flightdyn trim --aircraft A320 --altitude 8000 --mach 0.7 --static-margin 0.2
  --mass-coeff 0.5`` (imports done while parsing and answering included);
- the same for ``flightdyn turn --speed 180kt --bank 27`` (a quantity with a unit);
- the wall time of each without ``-X importtime``.

Usage: ``python benchmarks/import_time.py [--baseline DIR] [--repeat 7]`` (``--smoke``: 1 run).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
TRIM = ["trim", "--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2",
        "--mass-coeff", "0.5"]
TURN = ["turn", "--speed", "180kt", "--bank", "27"]
CODE = {"import flightdyn": "import flightdyn",
        "flightdyn trim": f"import sys; from flightdyn.cli import main; sys.exit(main({TRIM!r}))",
        "flightdyn turn": f"import sys; from flightdyn.cli import main; sys.exit(main({TURN!r}))"}


def _env(tree: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(tree / "src")
    return env


def importtime(tree: Path, code: str) -> tuple[float, dict]:
    """Total import time (s) and self time per top-level package (s) of one fresh process."""
    proc = subprocess.run([sys.executable, "-X", "importtime", "-c", code], env=_env(tree), capture_output=True,
                          text=True, cwd=tree)
    if proc.returncode != 0:
        raise SystemExit(f"{code!r} failed on {tree}:\n{proc.stderr[-2000:]}")
    total, packages = 0.0, defaultdict(float)
    for line in proc.stderr.splitlines():
        if not line.startswith("import time:") or "self [us]" in line:
            continue
        own, cumulative, name = line[len("import time:"):].split("|")
        if not name.startswith("  "):  # depth 0: its cumulative time counts once
            total += int(cumulative) / 1e6
        packages[name.strip().split(".")[0]] += int(own) / 1e6
    return total, dict(packages)


def wall(tree: Path, code: str) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], env=_env(tree), capture_output=True, cwd=tree, check=True)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, default=None, metavar="DIR", help="the other checkout of flightdyn")
    parser.add_argument("--repeat", type=int, default=7, help="best of N (default 7)")
    parser.add_argument("--smoke", action="store_true", help="one run (CI)")
    args = parser.parse_args()
    repeat = 1 if args.smoke else args.repeat
    base = (args.baseline or HERE).resolve()
    if not (base / "src" / "flightdyn").is_dir():
        raise SystemExit(f"--baseline {base}: not a flightdyn checkout (no src/flightdyn)")
    trees = {"baseline": base, "this": HERE}
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores (shared), python {platform.python_version()}; "
          f"load average {os.getloadavg()[0]:.1f}; best of {repeat}, interleaved")
    print(f"baseline: {base}{' (this checkout: no --baseline)' if base == HERE else ''}\nthis:     {HERE}")
    best = {}
    for _ in range(repeat):
        for label, code in CODE.items():
            for name, tree in trees.items():
                result = importtime(tree, code)
                if result[0] < best.get((label, name), (float("inf"),))[0]:
                    best[label, name] = result
            for name, tree in trees.items():
                key = ("wall " + label, name)
                best[key] = min(best.get(key, float("inf")), wall(tree, CODE[label]))
    for label in CODE:
        for name in trees:
            total, packages = best[label, name]
            top = sorted(packages.items(), key=lambda kv: -kv[1])[:10]
            print(f"\n{label} ({name}): imports {1000 * total:.0f} ms, top 10 packages by self time (ms):")
            print("  " + ", ".join(f"{pkg} {1000 * t:.0f}" for pkg, t in top))
    print()
    for label in CODE:
        b, t = best["wall " + label, "baseline"], best["wall " + label, "this"]
        print(f"{label}, wall of a fresh process: baseline {b:.3f} s, this {t:.3f} s, ratio {b / t:.2f}x")


if __name__ == "__main__":
    main()

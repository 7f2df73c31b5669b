"""The ``flightdyn montecarlo`` command: wind shear over drawn gusts, masses and centres of gravity."""

from __future__ import annotations

import sys

import numpy as np

from flightdyn.model.registry import get_aircraft
from flightdyn.core.errors import InputError
from flightdyn.core.files import atomic_outputs, check_output_file
from flightdyn.core.status import CATEGORIES, DEFAULT_CATEGORY, Status
from flightdyn.core.units import parse_altitude, parse_duration, parse_mach
from flightdyn.cli._common import add_command, fmt, print_json, table, typed

_EPILOG = """examples:
  flightdyn montecarlo --aircraft A320 --altitude 8000 --mach 0.7 --runs 1000 --seed 1
  flightdyn montecarlo --aircraft A320 --altitude FL260 --mach 0.7 --runs 10000 --seed 7 \\
      --wind-shear "normal(2, 0.5)" --mass-coeff "uniform(0.1, 1)" --static-margin "uniform(0.1, 0.5)" \\
      --feedback both --out mc.nc --figure mc.png
  flightdyn montecarlo --aircraft B737-800 --altitude 3000 --mach 0.5 --runs 200 --seed 3 --feedback off --json

distributions: a number, normal(mu, sigma), uniform(low, high), lognormal(mu, sigma) (of the
logarithm), truncnormal(mu, sigma, low, high); W_h in m/s (> 0 upward). k_m is clipped to [0.1, 1].
The same seed gives the same numbers. Runs whose trim has no equilibrium are counted, not flown."""

_LABELS = {
    "peak_alpha_excursion": ("peak |Δα| (deg)", np.rad2deg),
    "peak_load_factor": ("max n_z (1)", None),
    "min_load_factor": ("min n_z (1)", None),
    "peak_dphr_excursion": ("peak |Δδ_PHR| (deg)", np.rad2deg),
}


def _whole(text: str, what: str, low: int) -> int:
    try:
        value = int(str(text).strip())
    except ValueError:
        raise InputError(f"{what} {text!r} is not a whole number") from None
    if value < low:
        raise InputError(f"{what} = {value} is not allowed: give a whole number >= {low}")
    return value


def _step(text: str) -> float:
    """The ``--dt`` integration step, s, named as such in messages (its range is checked with the duration)."""
    return parse_duration(text, what="integration step", examples="0.01, 0.01s or 10ms (> 0, at most the duration)")


#: The ``montecarlo --help`` description (printed as written).
_DESCRIPTION = """Draw the wind-shear gust W_h, the mass coefficient k_m and the static margin m_s from
distributions, trim every run, fly the session-3 wind shear (alpha = alpha_e + atan(W_h / V))
with the batched RK4 integrator, open loop and/or with a PHR state feedback designed per run
(Level 1 targets), and report the distributions of the peak alpha excursion, load factor and
PHR excursion, and how many runs leave the model's domain."""


def register(subparsers) -> None:
    """Add the ``montecarlo`` sub-command to ``subparsers``."""
    p = add_command(subparsers, "montecarlo", description=_DESCRIPTION, epilog=_EPILOG,
                    help="Monte-Carlo wind shear: drawn W_h, k_m, m_s; peak alpha, load factor, PHR; feedback off/on")
    p.add_argument("--aircraft", required=True, type=typed(get_aircraft, "aircraft"),
                   help="A320, B737-800, A319, A321, B737-700, B737-300 (any case, dash optional), or a .toml file")
    p.add_argument("--altitude", required=True, type=typed(parse_altitude, "altitude"),
                   help="8000, 8000m, 26000ft or FL260")
    p.add_argument("--mach", required=True, type=typed(parse_mach, "mach"), help="Mach number, 0 < M < 1 (0.7 or M0.7)")
    p.add_argument("--runs", type=typed(lambda t: _whole(t, "number of runs", 1), "whole number"), default=1000,
                   help="number of runs drawn (default 1000)")
    p.add_argument("--seed", type=typed(lambda t: _whole(t, "seed", 0), "whole number"), default=1,
                   help="random seed, >= 0 (default 1): the same seed gives the same numbers")
    p.add_argument("--wind-shear", default="normal(2, 0.5)", metavar="DIST",
                   help="distribution of the vertical gust W_h, m/s (default 'normal(2, 0.5)')")
    p.add_argument("--mass-coeff", default="uniform(0.1, 1)", metavar="DIST",
                   help="distribution of k_m, clipped to [0.1, 1] (default 'uniform(0.1, 1)')")
    p.add_argument("--static-margin", default="uniform(0.1, 0.5)", metavar="DIST",
                   help="distribution of m_s (default 'uniform(0.1, 0.5)')")
    p.add_argument("--feedback", choices=("both", "on", "off"), default="both",
                   help="open loop (off), PHR feedback designed per run (on), or both (default)")
    p.add_argument("--category", choices=[str(c) for c in CATEGORIES], default=str(DEFAULT_CATEGORY),
                   help=f"MIL-F-8785C category of the feedback's Level 1 targets (default {DEFAULT_CATEGORY})")
    p.add_argument("--duration", type=typed(parse_duration, "duration"), default=240.0,
                   help="simulated time (240, 240s, 4min; default 240 s)")
    p.add_argument("--dt", type=typed(_step, "integration step"), default=None,
                   help="integration step (default: chosen from the fastest mode, about 1e-6 accuracy)")
    p.add_argument("--out", metavar="FILE.nc", help="write every run (draws, trims, outcomes) to a NetCDF file")
    p.add_argument("--figure", metavar="FILE.png", help="write the histograms (16:9; .png, .svg or .pdf)")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_montecarlo)


def cmd_montecarlo(args) -> int:
    """``flightdyn montecarlo``."""
    # lazy: the Monte-Carlo module imports scipy, xarray and pandas (about 1 s)
    from flightdyn.simulation.montecarlo import monte_carlo

    if args.out is not None:
        check_output_file(args.out, suffixes=(".nc",), what="--out")
    if args.figure is not None:
        check_output_file(args.figure, suffixes=(".png", ".svg", ".pdf"), what="--figure")
    result = monte_carlo(args.aircraft, altitude=args.altitude, mach=args.mach, n_runs=args.runs, seed=args.seed,
                         w_h=args.wind_shear, mass_coeff=args.mass_coeff, static_margin=args.static_margin,
                         feedback=args.feedback, duration=args.duration, dt=args.dt, category=args.category,
                         progress=not args.quiet and sys.stderr.isatty())
    files = write_outputs(result, netcdf=args.out, figure=args.figure)
    if args.json:
        print_json(result.summary() | {"files": files})
        return 0
    print(_summary_text(result, files))
    return 0


def write_outputs(result, *, netcdf: str | None, figure: str | None) -> dict:
    """Write the NetCDF file and the figure of ``result`` as one set (both or neither): ``{kind: path}``."""
    files = {kind: path for kind, path in (("netcdf", netcdf), ("figure", figure)) if path}
    if not files:
        return files
    with atomic_outputs(list(files.values())) as tmps:
        where = dict(zip(files, tmps))
        if "netcdf" in where:
            result.to_netcdf(where["netcdf"])
        if "figure" in where:
            from flightdyn.plotting.montecarlo import monte_carlo_figure  # lazy: matplotlib only with --figure

            monte_carlo_figure(result, path=where["figure"])
    return files


def _summary_text(result, files: dict) -> str:
    doc = result.summary()
    counts = doc["trim_counts"]
    lines = [
        f"Monte-Carlo wind shear: {result.aircraft} at {result.altitude:.0f} m ({result.altitude / 0.3048:.0f} ft), "
        f"Mach {result.mach:g}; {result.n_runs} runs, seed {result.seed}",
        f"  draws: W_h {doc['distributions']['w_h_mps']} m/s; k_m {doc['distributions']['mass_coeff']} "
        f"({doc['clipped']['mass_coeff']} clipped to [0.1, 1]); m_s {doc['distributions']['static_margin']}",
        "  trims: " + ", ".join(f"{n} {s}" for s, n in counts.items() if n or s in (Status.OK, Status.NO_EQUILIBRIUM))
        + f" -> {result.n_trimmed} flown, {doc['not_flown_no_equilibrium']} without equilibrium not flown",
        f"  flight: {result.duration:g} s from alpha_e + atan(W_h / V), RK4 with dt = {fmt(result.dt)} s; "
        f"feedback: {', '.join(result.feedback)} (category {result.category} Level 1 targets)",
        "",
    ]
    rows = []
    for mode, entry in doc["feedback"].items():
        reasons = ", ".join(f"{entry[r]} {r}" for r in ("airspeed", "alpha", "altitude", "non-finite") if entry[r])
        rows.append([mode, str(entry["flown"]), str(entry["left_domain"]), reasons or "-",
                     str(entry.get("design_failed", "-"))])
    lines.append(table(["feedback", "runs flown", "left the domain", "limits reached", "designs failed"], rows))
    lines.append("")
    q = result.quantiles()
    heads = ["quantity", "feedback"] + [_qname(v) for v in q["quantile"].values]
    rows = []
    for name, (label, convert) in _LABELS.items():
        for mode in result.feedback:
            values = q[name].sel(feedback=mode).values
            values = convert(values) if convert is not None else values
            rows.append([label, mode] + [fmt(float(v), 4) for v in values])
    lines.append(table(heads, rows))
    for kind, path in files.items():
        lines.append(f"wrote {kind}: {path}")
    return "\n".join(lines)


def _qname(q: float) -> str:
    return {0.0: "min", 1.0: "max", 0.5: "median"}.get(float(q), f"{100 * q:g}%")

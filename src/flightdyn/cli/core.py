"""Core commands: ``trim``, ``modes``, ``sweep``."""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from flightdyn import conditions
from flightdyn.analysis.linear import linearize
from flightdyn.analysis.modes import modes
from flightdyn.analysis.trim import trim
from flightdyn.cli._common import fmt, print_json, table, typed
from flightdyn.conditions import parse_gamma, parse_mass_coeff, parse_static_margin
from flightdyn.core.constants import FOOT, KNOT
from flightdyn.core.errors import FlightdynError, InputError
from flightdyn.core.files import check_output_file
from flightdyn.model.aircraft import check_mass_coeff
from flightdyn.core.units import parse_altitude, parse_mach, parse_speed, parse_values
from flightdyn.model.registry import get_aircraft
from flightdyn.records import grid_records, modes_record, trim_record

#: Most points one ``flightdyn sweep`` computes (the result is held in memory: ~0.4 kB a point).
MAX_SWEEP_POINTS = 5_000_000

_TRIM_EXAMPLE = "example: flightdyn {cmd} --aircraft A320 --altitude FL260 --mach 0.7 --static-margin 0.2 --mass-coeff 0.5"


def register(sub) -> None:
    """Add the core sub-commands to ``sub``."""
    for name, func, text in (
        ("trim", cmd_trim, "trim one flight condition: alpha, delta_PHR, delta_th and a status"),
        ("modes", cmd_modes, "trim, linearize and give the short period and the phugoid"),
    ):
        p = sub.add_parser(name, help=text, description=text[0].upper() + text[1:] + ".",
                           epilog=_TRIM_EXAMPLE.format(cmd=name) + "\nunits: altitude 8000, 8000m, 26000ft, FL260; "
                           "speed 180kt, 92.6m/s, M0.7; angles in degrees unless a unit is given",
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        add_condition_arguments(p)
        p.add_argument("--json", action="store_true", help="print one JSON document")
        if name == "modes":
            p.add_argument("--shapes", action="store_true",
                           help="also give each mode's shape: per state, the normalised eigenvector's magnitude and "
                                "phase (theta = 1 rad at phase 0) and its participation factor, for A4 and A5")
        p.set_defaults(func=func)

    p = sub.add_parser(
        "sweep", help="trim + modes on a grid (default: the seed's 160 points x 6 aircraft)",
        description="Trim, linearize and find the modes on every point of a grid. Lists take several "
        "values or a range START:STOP:STEP (STOP included).",
        epilog="examples:\n  flightdyn sweep\n  flightdyn sweep --aircraft A320 --altitude 3000:10000:1000 --mach 0.4 0.8 --out a320.nc\n"
        "  flightdyn sweep --aircraft all --json",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--aircraft", nargs="+", default=["all"], metavar="NAME|FILE",
                   help="aircraft names, aircraft files (.toml/.json) or 'all' (default all)")
    p.add_argument("--altitude", nargs="+", metavar="H", help="altitudes (default 3000 ... 10000 m)")
    p.add_argument("--mach", nargs="+", metavar="M", help="Mach numbers (default 0.4 ... 0.8)")
    p.add_argument("--static-margin", nargs="+", metavar="MS", help="static margins (default 0.2 1)")
    p.add_argument("--mass-coeff", nargs="+", metavar="KM", help="mass coefficients (default 0.1 1)")
    p.add_argument("--gamma", type=typed(parse_gamma, "angle"), default=0.0,
                   help="flight-path angle (deg), |gamma| <= 45, default 0")
    out = p.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="print one JSON document {\"points\": [...]}")
    out.add_argument("--out", metavar="FILE", help="write the grid to FILE.nc (NetCDF) or FILE.csv")
    p.add_argument("--chunk-size", type=int, default=None, metavar="N",
                   help="points evaluated at once (default 50000; bounds the memory)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--dask", choices=("local",), help="compute chunk by chunk on a local dask cluster (one worker a core)")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="compute on an existing dask.distributed cluster")
    p.set_defaults(func=cmd_sweep)


def add_condition_arguments(p) -> None:
    """Flags of one flight condition (shared by trim, modes and other commands)."""
    p.add_argument("--aircraft", required=True, type=typed(get_aircraft, "aircraft"), metavar="NAME|FILE",
                   help="A320, B737-800, A319, A321, B737-700, B737-300 (any case, dash optional), or an aircraft "
                        "file .toml/.json (flightdyn aircraft --template)")
    p.add_argument("--altitude", required=True, type=typed(parse_altitude, "altitude"), help="8000, 8000m, 26000ft or FL260")
    speed = p.add_mutually_exclusive_group(required=True)
    speed.add_argument("--mach", type=typed(parse_mach, "mach"), help="Mach number, 0 < M < 1 (0.7 or M0.7)")
    speed.add_argument("--speed", type=typed(parse_speed, "speed"), help="true airspeed (250kt, 128m/s) or Mach (M0.7)")
    p.add_argument("--static-margin", required=True, type=typed(parse_static_margin, "number"),
                   help="static margin m_s (eq. 78), e.g. 0.2")
    p.add_argument("--mass-coeff", required=True, type=typed(parse_mass_coeff, "number"),
                   help="mass coefficient k_m in [0.1, 1] (eq. 8)")
    p.add_argument("--gamma", type=typed(parse_gamma, "angle"), default=0.0,
                   help="flight-path angle (deg), |gamma| <= 45, default 0")


def condition_kwargs(args) -> dict:
    """Keyword arguments of :func:`flightdyn.analysis.trim.trim` from parsed condition flags
    (:func:`flightdyn.conditions.condition_kwargs`; argparse makes --mach and --speed exclusive)."""
    return conditions.condition_kwargs(altitude=args.altitude, static_margin=args.static_margin,
                                       mass_coeff=args.mass_coeff, mach=args.mach, speed=args.speed, gamma=args.gamma)


def _do_trim(args):
    return trim(args.aircraft, **condition_kwargs(args))


def _trim_lines(rec: dict) -> list[str]:
    deg = np.rad2deg
    lines = [
        f"aircraft         {rec['aircraft']}",
        f"altitude         {rec['altitude_m']:.1f} m ({rec['altitude_m'] / FOOT:.0f} ft)",
        f"Mach / TAS       {rec['mach']:.4f} / {rec['va_mps']:.3f} m/s ({rec['va_mps'] / KNOT:.1f} kt)",
        f"static margin    {rec['static_margin']:g}",
        f"mass coeff       {rec['mass_coeff']:g} (mass {rec['mass_kg']:.1f} kg)",
        f"flight path      {deg(rec['gamma_rad']):.3f} deg",
        f"status           {rec['status']}",
    ]
    if rec["state"] is None:
        lines.append(f"                 no level equilibrium: the peak trimmed lift is "
                     f"{rec['max_trimmed_lift_ratio']:.3f} x the lift required")
        return lines
    lines += [
        f"alpha            {deg(rec['alpha_rad']):.4f} deg ({rec['alpha_rad']:.6f} rad)",
        f"delta_PHR        {deg(rec['dphr_rad']):.4f} deg ({rec['dphr_rad']:.6f} rad)",
        f"delta_th         {rec['dth']:.4f}" + ("  (above full thrust)" if rec["dth"] > 1 else ""),
        f"C_L              {rec['cl']:.4f}",
        f"residual         {rec['residual']:.2e} (max |f3..f6|, SI)",
    ]
    return lines


def cmd_trim(args) -> int:
    """``flightdyn trim``."""
    rec = trim_record(_do_trim(args))
    if args.json:
        print_json(rec)
    else:
        print("\n".join(_trim_lines(rec)))
    return 0


def _mode_line(name: str, m: dict | None) -> str:
    if m is None:
        return f"{name:14s} -"
    if not m["oscillatory"]:
        return (f"{name:14s} real pair, dominant root {m['re']:.5g} 1/s; "
                f"{'t_half ' + fmt(m['t_half_s']) + ' s' if m['t_half_s'] else 't_double ' + fmt(m['t_double_s']) + ' s'}")
    half = f"t_half {fmt(m['t_half_s'])} s" if m["t_half_s"] is not None else f"t_double {fmt(m['t_double_s'])} s"
    return (f"{name:14s} {m['re']:.5f} ± {abs(m['im']):.5f}j  wn {m['wn_radps']:.4f} rad/s  zeta {m['zeta']:.4f}  "
            f"period {m['period_s']:.3f} s  {half}")


def cmd_modes(args) -> int:
    """``flightdyn modes``."""
    tr = _do_trim(args)
    lin = linearize(tr)
    rec = modes_record(tr, lin, modes(lin), md5=modes(lin, order=5))
    shapes = None
    if getattr(args, "shapes", False) and rec["state"] is not None:
        from flightdyn.analysis.mode_shapes import mode_shapes

        shapes = mode_shapes(lin)
        rec["shapes"] = shapes.to_record()
    if args.json:
        print_json(rec)
        return 0
    lines = _trim_lines(rec)
    if rec["state"] is not None:
        lines += ["", "eigenvalues of A4 [V_a, alpha, theta, q]:"]
        lines += [f"  {re:+.6f} {im:+.6f}j" for re, im in rec["eigenvalues"]]
        lines += [_mode_line("short period", rec["short_period"]), _mode_line("phugoid", rec["phugoid"]),
                  _mode_line("phugoid (A5)", rec["phugoid_a5"]) + "  (5-state model with h_G: density gradient kept)"]
    if shapes is not None:
        lines += ["", "mode shapes (V_a/V_e, alpha, theta, q c/(2 V_e), h_G g/V_e^2; theta = 1 rad at phase 0):",
                  str(shapes)]
    print("\n".join(lines))
    return 0


def cmd_sweep(args) -> int:
    """``flightdyn sweep``."""
    # lazy: the grid module imports xarray and pandas (about 0.4 s), which the other commands never need
    from flightdyn.analysis.grid import DEFAULT_CHUNK_POINTS, grid_axes, resolve_aircraft, status_counts, write_grid

    if args.out is not None:
        check_output_file(args.out, suffixes=(".nc", ".csv"), what="--out")
    names = args.aircraft
    fleet = resolve_aircraft(names[0] if len(names) == 1 else names)
    axes = grid_axes(
        altitude=parse_values(args.altitude, parse_altitude, "altitude", unit="m"),
        mach=parse_values(args.mach, parse_mach, "Mach number"),
        static_margin=parse_values(args.static_margin, parse_static_margin, "static margin"),
        mass_coeff=parse_values(args.mass_coeff, parse_mass_coeff, "mass coefficient"),
    )
    total = len(fleet) * int(np.prod([len(v) for v in axes.values()], dtype=float))
    if total > MAX_SWEEP_POINTS:
        raise InputError(f"the sweep has {total:.4g} points; at most {MAX_SWEEP_POINTS:.0e} fit in memory "
                         "(about 0.4 kB a point): use larger steps or split it")
    check_mass_coeff(axes["mass_coeff"])
    chunk = DEFAULT_CHUNK_POINTS if args.chunk_size is None else args.chunk_size
    if chunk < 1:
        raise InputError(f"--chunk-size {chunk}: give a number of points >= 1")
    if args.dask or args.scheduler:
        ds = _sweep_on_dask(fleet, axes, args, chunk)
    else:
        ds = _sweep_in_memory(fleet, axes, args, chunk)
    if args.out:
        write_grid(ds, args.out)
        counts = status_counts(ds)
        print(f"wrote {args.out}: {ds['status'].size} points; " + ", ".join(f"{k} {v}" for k, v in counts.items()),
              file=sys.stderr)
        return 0
    records = grid_records(ds)
    if args.json:
        print_json({"points": records})
        return 0
    rows = []
    for r in records:
        sp, ph = r["short_period"], r["phugoid"]
        rows.append([
            r["aircraft"], f"{r['altitude_m']:.0f}", f"{r['mach']:.2f}", f"{r['static_margin']:g}", f"{r['mass_coeff']:g}",
            r["status"], fmt(_deg(r["alpha_rad"]), 4), fmt(_deg(r["dphr_rad"]), 4), fmt(r["dth"], 4),
            fmt(sp and sp["wn_radps"], 4), fmt(sp and sp["zeta"], 3), fmt(ph and ph["period_s"], 4), fmt(ph and ph["zeta"], 3),
        ])
    print(table(["aircraft", "h (m)", "Mach", "m_s", "k_m", "status", "α (deg)", "δPHR (deg)", "δth",
                 "ωn_sp (rad/s)", "ζ_sp", "T_ph (s)", "ζ_ph"], rows))
    counts = status_counts(ds)
    print(f"\n{len(records)} points: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    return 0


def _sweep_in_memory(fleet, axes, args, chunk):
    """The grid block by block, with a progress bar on a terminal."""
    from flightdyn.analysis.grid import chunked_grid  # lazy: xarray (see cmd_sweep)

    total = len(fleet) * int(np.prod([len(v) for v in axes.values()]))
    bar = None
    if sys.stderr.isatty() and total > chunk:
        from tqdm import tqdm  # lazy: only on a terminal, for a long sweep

        bar = tqdm(total=total, unit="pt", unit_scale=True, file=sys.stderr, leave=False, desc="sweep")
    done = [0]

    def progress(now, _total):
        if bar is not None:
            bar.update(now - done[0])
        done[0] = now

    try:
        return chunked_grid(fleet, axes, chunk_points=chunk, progress=progress, gamma=args.gamma)
    finally:
        if bar is not None:
            bar.close()


def _sweep_on_dask(fleet, axes, args, chunk):
    """The grid as a dask graph, computed on a local cluster or on the given scheduler."""
    from flightdyn.analysis.grid import DIMS, block_shape, lazy_grid  # lazy: xarray (see cmd_sweep)

    try:  # lazy: dask.distributed takes about a second to import and only --dask/--scheduler need it
        from dask.distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - dask[distributed] is a dependency
        raise FlightdynError("dask.distributed is not installed: pip install 'dask[distributed]'") from None
    sizes = (len(fleet),) + tuple(len(v) for v in axes.values())
    block = block_shape(sizes, chunk)
    chunks = dict(zip(DIMS, block))
    lazy = lazy_grid(fleet, axes, chunks=chunks, gamma=args.gamma)
    n_chunks = int(np.prod([-(-n // b) for n, b in zip(sizes, block)]))
    if args.scheduler:
        if not args.scheduler.startswith(("tcp://", "tls://", "inproc://", "ws://", "wss://")):
            raise InputError(f"--scheduler {args.scheduler!r}: give the scheduler address as tcp://HOST:PORT")
        try:
            client = Client(args.scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise FlightdynError(f"cannot reach the dask scheduler {args.scheduler}: {exc}") from None
        cluster = None
    else:
        cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        print(f"computing {n_chunks} chunk(s) of up to {int(np.prod(block))} points on {client.scheduler.address}",
              file=sys.stderr)
        return lazy.compute()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _deg(x):
    return None if x is None else float(np.rad2deg(x))

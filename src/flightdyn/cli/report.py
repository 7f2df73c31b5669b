"""``flightdyn report``: the main job — every question of sessions 1–3, as HTML, figures and data."""

from __future__ import annotations

import argparse
import sys
import time

from flightdyn.cli._common import typed
from flightdyn.core.errors import InputError
from flightdyn.i18n import languages
from flightdyn.core.files import check_output_dir
from flightdyn.model.registry import get_aircraft


def _aircraft_or_all(text: str):
    return "all" if text.strip().lower() == "all" else get_aircraft(text)


def register(sub) -> None:
    """Add the ``report`` sub-command."""
    p = sub.add_parser(
        "report", help="build the HTML report of sessions 1-3 (figures, data, findings, summary.json)",
        description="Answer every question of the seed's sessions 1-3 for an aircraft: DIR/<aircraft>/index.html, "
        "figures (16:9 PNG at 150 dpi; also SVG with --svg), data (CSV, NetCDF) and summary.json.",
        epilog="examples:\n  flightdyn report\n  flightdyn report --aircraft all --out report --lang fr",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--aircraft", default="A320", type=typed(_aircraft_or_all, "aircraft"),
                   help="an aircraft name or 'all' (default A320)")
    p.add_argument("--out", default="report", metavar="DIR", help="output folder (default ./report)")
    p.add_argument("--lang", default="en", choices=languages(), help="language of titles, labels and findings")
    p.add_argument("--sections", nargs="+", choices=("session1", "session2", "session3", "turn", "envelope", "validity"),
                   metavar="NAME", help="only these sections: session1 session2 session3 turn envelope validity (default all)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="parallel processes (default: the number of cores)")
    p.add_argument("--svg", action="store_true",
                   help="also write every figure as SVG (vector, for print; about 30%% more time per figure)")
    p.add_argument("--no-keep", dest="keep", action="store_false",
                   help="do not keep the studies' results for 'flightdyn slides' (kept by default in the user's "
                        "cache folder, or $FLIGHTDYN_CACHE_DIR)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_report)


def cmd_report(args) -> int:
    """``flightdyn report``."""
    from flightdyn.report import build_report  # lazy: the report imports xarray and pandas (about 0.5 s)

    start = time.perf_counter()
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers {args.workers}: give 1 or more processes")
    check_output_dir(args.out)
    paths = build_report(args.aircraft, args.out, lang=args.lang, progress=not args.quiet and sys.stderr.isatty(),
                         workers=args.workers, sections=args.sections, svg=args.svg,
                         keep=args.keep)
    for path in paths:
        print(path)
    print(f"{len(paths)} report{'s' if len(paths) > 1 else ''} in {time.perf_counter() - start:.1f} s", file=sys.stderr)
    return 0

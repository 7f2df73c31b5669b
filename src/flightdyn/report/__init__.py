"""``flightdyn report``: every question of sessions 1–3 for an aircraft, as one HTML page.

``DIR/<aircraft>/index.html`` with, for each question, a 16:9 figure (PNG at 150 dpi; SVG too on request),
its data (CSV or NetCDF), a table and a finding written from the numbers; ``summary.json`` with
the keys of the public contract. The report is built in a temporary folder and moved into place
at the end; nothing outside ``DIR/<aircraft>/`` is left behind. Output is deterministic.
"""

from __future__ import annotations

import importlib
import json
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from flightdyn.model.aircraft import require_aircraft
from flightdyn.model.registry import list_aircraft
from flightdyn.core.errors import InputError
from flightdyn.core.files import atomic_folder, check_output_dir
from flightdyn.i18n import check_lang, locale, message, text, translate
from flightdyn.core.processes import worker_pool
from flightdyn.core.status import Status
from flightdyn.core.jsonable import to_jsonable_tree
from flightdyn.report import html as page_html
from flightdyn.report.data import write_data

#: Sections of the report: (anchor, English heading, French heading, builder name).
SECTIONS = ("session1", "session2", "session3", "turn", "envelope", "validity")


#: The study function of each section: (module of :mod:`flightdyn.studies`, function), imported on use.
_BUILDERS = {"session1": ("session1", "session1"), "session2": ("session2", "session2"),
             "session3": ("session3", "session3"), "turn": ("turns", "turn_studies"),
             "envelope": ("envelope", "envelope_studies"), "validity": ("validity", "validity_studies")}


#: Sections whose studies are partly independent of the aircraft: (module, the common part, the aircraft's
#: part). A fleet's report computes and draws the common part once and copies its files to every aircraft.
_SPLIT = {"turn": ("turns", "common_turn_studies", "aircraft_turn_studies")}


def _builder(name: str, part: str = "whole") -> Callable:
    """The study function of section ``name`` (``part``: ``"whole"``, or ``"common"`` / ``"own"`` of a
    section of :data:`_SPLIT`); imports only its module (a worker imports what its section needs)."""
    module, function = _BUILDERS[name]
    if part != "whole":
        module, common, own = _SPLIT[name]
        function = common if part == "common" else own
    return getattr(importlib.import_module(f"flightdyn.studies.{module}"), function)


def _builders() -> dict[str, Callable]:
    """Every section's study function (imports every study module)."""
    from flightdyn.studies import envelope, session1, session2, session3, turns, validity  # noqa: F401 (the layers)

    return {name: _builder(name) for name in _BUILDERS}


#: The sections from the longest to build to the shortest (seconds of one section alone, quiet machine,
#: BENCHMARKS.md issue 23): handed to the workers in this order, so that the longest does not start last.
LONGEST_FIRST = ("session3", "session2", "turn", "validity", "envelope", "session1")


def _build_section(name: str, ac, work: Path, lang: str, progress=None, formats=("png",),
                   keep_for: tuple = (), part: str = "whole") -> tuple[list[str], dict]:
    """Compute, draw and save one section's studies (figures in ``formats``); returns their HTML blocks and
    numbers. ``keep_for``: the aircraft for which each study's results are kept for the decks
    (:mod:`flightdyn.studies.store`); ``part``: as for :func:`_builder` (``ac`` is None for ``"common"``)."""
    from flightdyn.plotting.style import save

    blocks, numbers = [], {}
    for study in _section_studies(name, ac, part):
        for owner in keep_for:
            from flightdyn.studies import store

            store.save(owner, study)
        figure = None
        if study.plotter is not None:  # a study without a figure (what an aircraft file leaves out) is text only
            fig = study.plot(lang=lang)
            save(fig, work / "figures" / study.key, formats=formats)
            fig.clear()
            figure = f"figures/{study.key}"
        data_file = write_data(study, work / "data")
        blocks.append(page_html.block(study, figure, data_file and f"data/{data_file}", lang, formats))
        numbers[study.key] = study.numbers
        if progress:
            progress(study.key)
    return blocks, numbers


def _section_studies(name: str, ac, part: str = "whole") -> list:
    """The studies of section ``name`` (or of its ``part``), or one text block saying that they need an
    equilibrium the aircraft does not have (an aircraft of a user's file that cannot fly level there)."""
    from flightdyn.core.errors import NoEquilibriumError

    try:
        return _builder(name, part)() if part == "common" else _builder(name, part)(ac)
    except NoEquilibriumError as exc:
        from flightdyn.studies.base import no_equilibrium_study

        return [no_equilibrium_study(name, ac, str(exc).split(";")[0])]


def check_sections(sections) -> tuple[str, ...]:
    """Section names, checked (default: all of :data:`SECTIONS`)."""
    known = list(SECTIONS)
    if sections is None:
        return tuple(known)
    bad = [s for s in sections if s not in known]
    if bad or not sections:
        raise InputError(f"unknown report section{'s' if len(bad) > 1 else ''} {', '.join(bad) or '(none given)'}: choose among {', '.join(known)}")
    return tuple(sections)


def figure_formats(svg: bool) -> tuple[str, ...]:
    """The formats of the report's figures: the PNG the page shows, and the SVG (vector, for print) if asked for.

    The SVG is not written by default: the page only links it, and it cost about 30 % of the time of
    writing a figure (BENCHMARKS.md, issue 23, item 3).
    """
    return ("png", "svg") if svg else ("png",)


def build_aircraft_report(aircraft, out_dir, *, lang: str = "en", progress=None, workers: int = 1,
                          sections=None, svg: bool = False, keep: bool = False) -> Path:
    """Build ``out_dir/<aircraft>/``; returns the path of its ``index.html``.

    With ``workers`` > 1 the sections are built in parallel processes; ``sections`` restricts the
    report to some of ``session1``, ``session2``, ``session3``, ``turn``, ``envelope``; ``svg`` also
    writes each figure as SVG; ``keep`` keeps the studies' results for the decks
    (:mod:`flightdyn.studies.store`). The report
    is built in a temporary folder inside ``out_dir`` and swapped into place only when complete:
    an interrupted build (error, Ctrl-C, SIGTERM) leaves the previous report and nothing else.
    """
    ac = require_aircraft(aircraft)
    lang = check_lang(lang)
    wanted = check_sections(sections)
    out_dir = check_output_dir(out_dir)
    with atomic_folder(out_dir, ac.name) as work:
        _build_into(ac, work, lang=lang, wanted=wanted, workers=workers, progress=progress, formats=figure_formats(svg),
                    keep=keep)
    return out_dir / ac.name / "index.html"


def _build_into(ac, work: Path, *, lang: str, wanted, workers: int = 1, progress=None, formats=("png",),
                keep: bool = False) -> None:
    """Every file of one aircraft's report, written into the folder ``work``."""
    _make_folders(work)
    # every section has a builder now (they were optional when session 3 and the turns could be
    # missing): only the sections asked for are built, in the order of SECTIONS
    names = [name for name in SECTIONS if name in wanted]
    keep_for = (ac,) if keep else ()
    if workers > 1:
        with worker_pool(min(workers, len(names))) as pool:
            order = sorted(names, key=LONGEST_FIRST.index)
            pending = {name: pool.apply_async(_build_section, (name, ac, work, lang, None, formats, keep_for))
                       for name in order}
            done = {}
            for name in order:
                done[name] = pending[name].get()
                if progress:
                    progress(None)
            results = {name: done[name] for name in names}
    else:
        results = {name: _build_section(name, ac, work, lang, progress, formats, keep_for) for name in names}
    _write_page(ac, work, lang, results)


def _make_folders(work: Path) -> None:
    (work / "figures").mkdir()
    (work / "data").mkdir()


def _write_page(ac, work: Path, lang: str, results: dict) -> None:
    """``index.html`` and ``summary.json`` of one aircraft from its sections' (blocks, numbers), in the order
    of :data:`SECTIONS`."""
    sections = [(name, message(f"report.sections.{name}", lang), results[name][0]) for name in SECTIONS if name in results]
    numbers = {key: value for _, found in results.values() for key, value in found.items()}
    summary = summarise(ac, numbers)
    (work / "summary.json").write_text(json.dumps(to_jsonable_tree(summary), indent=2, allow_nan=False) + "\n",
                                       encoding="utf-8")
    title = message("report.title", lang, name=ac.full_name)
    (work / "index.html").write_text(page_html.page(title, sections, _summary_html(summary, lang), lang), encoding="utf-8")


def summarise(ac, numbers: dict) -> dict:
    """``summary.json`` from the studies' numbers, keyed by study (SPEC public contract)."""
    summary: dict = {"aircraft": ac.name, "full_name": ac.full_name}
    if "s1q6" in numbers:
        summary["max_lift_to_drag"] = numbers["s1q6"]["max_lift_to_drag"]
    if "s2q5" in numbers:
        counts = numbers["s2q5"]["status_counts"]
        summary["trim_counts"] = {str(k): int(counts.get(k, 0))
                                  for k in (Status.OK, Status.THRUST_LIMITED, Status.NO_EQUILIBRIUM)}
        summary["trim_counts"].update({k: int(v) for k, v in counts.items() if k not in summary["trim_counts"]})
    for found in numbers.values():
        summary.update(found.get("summary", {}))
    return summary


def _summary_html(summary: dict, lang: str) -> str:
    loc = locale(lang)
    f = loc.format
    items = []
    if "max_lift_to_drag" in summary:
        items.append(text("maximum_lift_to_drag_ratio", lang) + ": " + ", ".join(
            f"{f(e['value'], '.2f')} (m_s = {f(e['static_margin'], 'g')}, α = {f(np.rad2deg(e['alpha_rad']), '.2f')}°)"
            for e in summary["max_lift_to_drag"]))
    if "trim_counts" in summary:
        items.append(text("trim_statuses_on_the_seed_grid", lang) + ": " + ", ".join(
            f"{translate(k, lang)} {v}" for k, v in summary["trim_counts"].items()))
    if "handling_counts" in summary:
        h = summary["handling_counts"]
        items.append(text("level_1_points_category_b_ok_points", lang)
                     + f": A4 {h['a4']['level_1']}, " + text("five_state_model", lang) + f" {h['a5']['level_1']}")
    if "robustness" in summary:
        r = summary["robustness"]
        items.append(text("closed_loop_level_1_on_both_models", lang)
                     + f": {text('one_gain', lang)} {r['single_gain_level_1_points']}/{r['points']}, "
                     + f"{text('gain_schedule', lang)} {r['scheduled_gain_level_1_points']}/{r['points']}")
    if "phugoid" in summary:
        p = summary["phugoid"]
        items.append(text("phugoid_period", lang)
                     + f": A4 {loc.unit(p['period_a4_s'], 1, 's')}, A5 {loc.unit(p['period_a5_s'], 1, 's')}, "
                     + text("non_linear_simulation", lang) + f" {loc.unit(p['period_sim_s'], 1, 's')}")
    if "feedback" in summary:
        k = summary["feedback"]["K"]
        items.append(text("phr_feedback_gain_k", lang) + " = [" + ("; " if lang == "fr" else ", ").join(f(v, ".4g") for v in k) + "]")
    if "validity" in summary and summary["validity"].get("drag_ratio_median") is not None \
            and summary["validity"].get("grid_outside") is not None:
        v = summary["validity"]
        items.append(message("report.summary.validity", lang, drag=v["drag_ratio_median"],
                             thrust=v["thrust_ratio_cruise_median"], seed=v["ld_max"]["seed"],
                             openap=v["ld_max"]["openap"], outside=v["grid_outside"], points=v["grid_points"]))
    lis = "".join(f"<li>{page_html.html.escape(loc.punctuate(i))}</li>" for i in items)
    return f"<ul>{lis}</ul>" if lis else ""


def build_report(aircraft=None, out_dir="report", *, lang: str = "en", progress: bool = False,
                 workers: int | None = None, sections=None, svg: bool = False, keep: bool = False) -> list[Path]:
    """Build the report of one :class:`~flightdyn.Aircraft`, a list of them or ``"all"``; returns the
    ``index.html`` paths. The figures are PNG (150 dpi), and also SVG with ``svg=True``; ``keep=True``
    keeps the studies' results on disk for the decks (``flightdyn report`` does).

    Several aircraft are built in parallel processes (``workers``, default: the number of cores),
    each writing only its own ``out_dir/<aircraft>/``.

    Examples
    --------
    >>> import tempfile
    >>> import flightdyn as fd
    >>> paths = build_report(fd.get_aircraft("A320"), tempfile.mkdtemp())  # doctest: +SKIP
    """
    import os

    check_lang(lang)
    sections = check_sections(sections)
    if aircraft is None:
        fleet = list_aircraft()[:1]  # the default aircraft, the A320 (team Alpha)
    elif isinstance(aircraft, str) and aircraft.strip().lower() == "all":
        fleet = list_aircraft()
    elif isinstance(aircraft, (list, tuple)):
        fleet = [require_aircraft(a) for a in aircraft]
    else:
        fleet = [require_aircraft(aircraft)]
    out_dir = check_output_dir(out_dir)
    bar = None
    if progress:
        from tqdm import tqdm

        total = len(sections) if len(fleet) == 1 else len(fleet)
        bar = tqdm(total=total, unit="section" if len(fleet) == 1 else "aircraft", file=sys.stderr, leave=False)
    try:
        if len(fleet) == 1:
            n = max(1, min(workers or os.cpu_count() or 1, len(sections)))
            return [build_aircraft_report(fleet[0], out_dir, lang=lang, workers=n, sections=sections, svg=svg,
                                          keep=keep, progress=(lambda _k: bar.update(1)) if bar else None)]
        n = max(1, min(workers or os.cpu_count() or 1, len(fleet)))
        return _build_fleet(fleet, out_dir, lang=lang, sections=sections, workers=n, formats=figure_formats(svg),
                            keep=keep, progress=(lambda: bar.update(1)) if bar else None)
    finally:
        if bar is not None:
            bar.close()


def _build_fleet(fleet, out_dir: Path, *, lang: str, sections, workers: int, formats, keep: bool = False,
                 progress=None) -> list[Path]:
    """Several aircraft in parallel processes; the parent owns every temporary folder and swaps each in.

    The common part of a section of :data:`_SPLIT` (the turn section's seed tables, rules, rate-one
    table and worked examples) is computed and drawn once, into a scratch folder of ``out_dir`` removed at
    the end, and its files copied to each aircraft's folder (BENCHMARKS.md, issue 23).
    """
    import secrets
    import shutil
    from contextlib import ExitStack

    split = [name for name in sections if name in _SPLIT]
    with ExitStack() as stack:
        works = [stack.enter_context(atomic_folder(out_dir, ac.name)) for ac in fleet]
        scratch = out_dir / f".common-{secrets.token_hex(8)}"
        stack.callback(shutil.rmtree, scratch, ignore_errors=True)  # bound before it exists: nothing is left
        scratch.mkdir()
        for work in (scratch, *works):
            _make_folders(work)
        with worker_pool(workers) as pool:
            keep_for = tuple(fleet) if keep else ()
            common_jobs = {name: pool.apply_async(_build_section, (name, None, scratch, lang, None, formats, keep_for),
                                                  dict(part="common")) for name in split}
            pending = [pool.apply_async(_fleet_sections, (ac, work, lang, sections, formats, keep)) for ac, work in
                       zip(fleet, works)]
            common = {name: job.get() for name, job in common_jobs.items()}
            for ac, work, job in zip(fleet, works, pending):
                results = job.get()
                for name, part in common.items():
                    own, results[name] = results[name], _with_common(part, results[name])
                    if results[name] is not own:
                        _copy_files(scratch, work, part[1])
                _write_page(ac, work, lang, results)
                if progress:
                    progress()
    return [out_dir / ac.name / "index.html" for ac in fleet]


def _fleet_sections(ac, work: Path, lang: str, sections, formats, keep: bool) -> dict:
    """One aircraft's sections in a fleet (only its own part of a section of :data:`_SPLIT`)."""
    keep_for = (ac,) if keep else ()
    return {name: _build_section(name, ac, work, lang, None, formats, keep_for, "own" if name in _SPLIT else "whole")
            for name in SECTIONS if name in sections}


def _with_common(common: tuple[list[str], dict], own: tuple[list[str], dict]) -> tuple[list[str], dict]:
    """A split section's (blocks, numbers): the common part's, then the aircraft's own; or the own part alone
    when it says that the aircraft has no equilibrium (as the whole section says alone, in
    :func:`_section_studies`)."""
    (blocks, numbers), (own_blocks, own_numbers) = common, own
    if any(key.endswith("-none") for key in own_numbers):
        return own
    return blocks + own_blocks, {**numbers, **own_numbers}


def _copy_files(source: Path, target: Path, numbers: dict) -> None:
    """Copy the figures and data files of the studies keyed in ``numbers`` from one report folder to another."""
    import shutil

    for key in numbers:
        for folder in ("figures", "data"):
            for path in (source / folder).glob(f"{key}.*"):
                shutil.copyfile(path, target / folder / path.name)


__all__ = ["build_aircraft_report", "build_report", "summarise", "InputError"]

"""Guided exercises of the explorer (issue 27, item 7): ``?exercise=NAME`` opens a sequence of steps, each a preset
point, a question and an answer computed live at that point, in the page's language.

The exercises are data: ``exercises.toml`` beside this module (its header says the format), or an instructor's
own copy given to ``flightdyn serve --exercises FILE`` — read by the command line at start, never by a route. A step
names what its answer is computed from (:data:`COMPUTES`); its texts' ``{name}`` / ``{name:.2f}`` fields are
filled with those values (:data:`VALUES`), each number written by the language's :class:`~flightdyn.i18n.Locale`.

- ``GET /api/exercises`` — the exercises served: name, session, title, number of steps;
- ``GET /api/exercise?name=NAME&step=K`` — step K (1-based): the point it sets (the steps' points up to K, merged),
  its question and its answer in every language.
"""

from __future__ import annotations

import string
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from flightdyn.core.errors import InputError
from flightdyn.i18n import explorer_texts, languages, locale
from flightdyn.web.parsing import Params, choice_parser
from flightdyn.web.routing import Route

#: What a step's answer may be computed from.
COMPUTES = ("trim", "modes", "handling", "turn")
#: The values each kind of computation gives to the texts (SI unless the name says the unit).
VALUES = {
    "trim": ("status", "status_word", "va_mps", "alpha_deg", "dphr_deg", "dth", "max_trimmed_lift_ratio"),
    "modes": ("va_mps", "lanchester_s", "phugoid_period_s", "phugoid_a5_period_s", "short_period_period_s",
              "short_period_zeta", "phugoid_zeta"),
    "handling": ("sp_zeta", "cap", "sp_wn_radps", "ph_zeta", "sp_damping_level", "sp_frequency_level", "phugoid_level",
                 "overall_level"),
    "turn": ("speed_kt", "bank_deg", "load_factor", "radius_nm", "rate_deg_per_min", "half_turn_s"),
}
#: The side panel's inputs a step may set, and the tabs it may open.
POINT_KEYS = ("aircraft", "altitude", "mach", "static_margin", "mass_coeff", "category", "w_h")
TABS = ("analysis", "feedback", "envelope", "turn", "modes")
TURN_KEYS = ("speed_kt", "bank_deg", "radius_nm", "rate_deg_per_min", "half_turn_s")
PACKAGED = Path(__file__).with_name("exercises.toml")


@dataclass(frozen=True)
class Step:
    """One step: the inputs it sets (``point``, texts as the side panel takes them), the tab it opens, what its
    answer is computed from, and its question and answer per language."""

    point: dict
    tab: str
    compute: str
    turn: dict
    question: dict
    answer: dict


@dataclass(frozen=True)
class Exercise:
    """A guided exercise: its name (the ``?exercise=`` of the page), session (1–3 or ``"turn"``), title per
    language and steps."""

    name: str
    session: object
    title: dict
    steps: tuple


def _texts(table, what: str) -> dict:
    if not isinstance(table, Mapping) or set(table) != set(languages()):
        raise InputError(f"{what}: give one text per language ({', '.join(languages())})")
    return {lang: str(text) for lang, text in table.items()}


def _fields(template: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(template) if name}


def _step(raw: Mapping, where: str) -> Step:
    compute = raw.get("compute")
    if compute not in COMPUTES:
        raise InputError(f"{where}: compute = {compute!r} is not allowed: use one of {', '.join(COMPUTES)}")
    point = dict(raw.get("point", {}))
    tab = point.pop("tab", "analysis")
    unknown = sorted(set(point) - set(POINT_KEYS))
    if unknown or tab not in TABS:
        raise InputError(f"{where}: point may set {', '.join(POINT_KEYS)} and tab (one of {', '.join(TABS)}); "
                         f"got {', '.join(unknown) or 'tab = ' + repr(tab)}")
    turn = dict(raw.get("turn", {}))
    if compute == "turn" and (len(turn) != 2 or not set(turn) <= set(TURN_KEYS)):
        raise InputError(f"{where}: a turn step gives two of {', '.join(TURN_KEYS)} in turn = {{…}}")
    question, answer = _texts(raw.get("question"), f"{where}.question"), _texts(raw.get("answer"), f"{where}.answer")
    for lang in languages():
        wrong = sorted((_fields(question[lang]) | _fields(answer[lang])) - set(VALUES[compute]))
        if wrong:
            raise InputError(f"{where} ({lang}): {', '.join(wrong)} is not a value of compute = {compute!r}: "
                             f"use {', '.join(VALUES[compute])}")
    return Step({k: str(v) for k, v in point.items()}, tab, compute, turn, question, answer)


def parse_exercises(doc: Mapping, source: str) -> tuple[Exercise, ...]:
    """The exercises of a parsed file ``doc`` (its ``[[exercise]]`` tables); ``source`` names it in the errors."""
    found = []
    for k, raw in enumerate(doc.get("exercise", []), start=1):
        name = str(raw.get("name", ""))
        where = f"{source}: exercise {k} ({name or 'no name'})"
        if not name or not all(c.isalnum() or c == "-" for c in name):
            raise InputError(f"{where}: name must be letters, digits and hyphens")
        steps = tuple(_step(s, f"{where}, step {i}") for i, s in enumerate(raw.get("step", []), start=1))
        if not steps:
            raise InputError(f"{where}: no step")
        found.append(Exercise(name, raw.get("session", ""), _texts(raw.get("title"), f"{where}.title"), steps))
    names = [e.name for e in found]
    if not found or len(set(names)) != len(names):
        raise InputError(f"{source}: give at least one exercise, each name once")
    return tuple(found)


def load_exercises(path) -> tuple[Exercise, ...]:
    """The exercises of a TOML file (``flightdyn serve --exercises``), or a one-line error naming the file."""
    path = Path(path)
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"exercise file {str(path)[:200]!r} cannot be read: {exc.strerror}") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"exercise file {str(path)[:200]!r} is not TOML: {exc}") from None
    return parse_exercises(doc, path.name)


@lru_cache(maxsize=1)
def packaged_exercises() -> tuple[Exercise, ...]:
    """The exercises shipped with flightdyn (the three sessions and the turn)."""
    return load_exercises(PACKAGED)


_SERVED: list = []


def serve_exercises(exercises) -> None:
    """Serve ``exercises`` (from the server's command line) instead of the shipped ones, in this process."""
    _SERVED[:] = list(exercises)


def served_exercises() -> tuple[Exercise, ...]:
    """The exercises this server offers: those of ``flightdyn serve --exercises``, else the shipped ones."""
    return tuple(_SERVED) or packaged_exercises()


def point_of(exercise: Exercise, step: int) -> dict:
    """The inputs in force at ``step`` (1-based): the steps' points up to it, merged (a later one wins)."""
    point = {}
    for s in exercise.steps[:step]:
        point.update(s.point)
    return point


def _values(step: Step, point: dict) -> dict:
    """The values of ``step.compute`` at ``point`` (raw parameters, as the side panel sends them)."""
    from flightdyn.web import app, classroom

    condition = {k: v for k, v in point.items() if k in ("aircraft", "altitude", "mach", "static_margin", "mass_coeff")}
    if step.compute == "trim":
        rec = app.api_trim(condition)
        words = {lang: explorer_texts(lang)["messages"][f"status.{rec['status']}"] for lang in languages()}
        return {**{k: rec[k] for k in VALUES["trim"] if k in rec}, "status_word": words}
    if step.compute == "modes":
        from flightdyn.validation.approximations import lanchester_period

        rec = app.api_modes(condition)
        if rec["state"] is None:
            raise InputError("this step's point has no equilibrium, hence no modes: change its point", code="no_equilibrium")
        return {"va_mps": rec["va_mps"], "lanchester_s": float(lanchester_period(rec["va_mps"])),
                "phugoid_period_s": rec["phugoid"]["period_s"], "phugoid_a5_period_s": rec["phugoid_a5"]["period_s"],
                "short_period_period_s": rec["short_period"]["period_s"], "short_period_zeta": rec["short_period"]["zeta"],
                "phugoid_zeta": rec["phugoid"]["zeta"]}
    if step.compute == "handling":
        doc = classroom.api_handling_table({**condition, "category": point.get("category", "B")})
        if not doc["assessed"]:
            raise InputError("this step's point has no equilibrium, hence no handling qualities: change its point",
                             code="no_equilibrium")
        column = next(c for c in doc["columns"] if c["loop"] == "open" and c["model"] == "A5")
        v, lv = column["values"], column["levels"]
        return {"sp_zeta": v["sp_zeta"], "cap": v["cap"], "sp_wn_radps": v["sp_wn_radps"], "ph_zeta": v["ph_zeta"],
                "sp_damping_level": lv["sp_damping"], "sp_frequency_level": lv["sp_frequency"],
                "phugoid_level": lv["phugoid"], "overall_level": lv["overall"]}
    from flightdyn.turns.relations import level_turn_aviation

    record = level_turn_aviation(**step.turn).record()
    return {k: record[k] for k in VALUES["turn"]}


def fill(template: str, values: Mapping, lang: str) -> str:
    """``template`` with its fields filled from ``values`` (a value may be ``{lang: text}``), numbers written by the
    locale of ``lang``."""
    loc = locale(lang)
    out = []
    for text, name, spec, _ in string.Formatter().parse(template):
        out.append(text)
        if name:
            value = values.get(name)
            value = value.get(lang) if isinstance(value, Mapping) else value
            out.append(loc.fill_field(value, spec or "") if value is not None else "–")
    return loc.punctuate("".join(out))


def _exercise(raw: Mapping, route: str) -> tuple[Exercise, Params]:
    p = Params(raw, EXERCISE, route)
    found = {e.name: e for e in served_exercises()}
    name = p.get("name", choice_parser("exercise", tuple(found)), required=True)
    return found[name], p


def api_exercises(raw: Mapping) -> dict:
    """The exercises served: name, session, title per language and number of steps."""
    Params(raw, {}, "/api/exercises")
    return {"exercises": [{"name": e.name, "session": e.session, "title": e.title, "steps": len(e.steps)}
                          for e in served_exercises()]}


def api_exercise(raw: Mapping) -> dict:
    """One step of an exercise: the point it sets, its tab, its question and its answer in every language."""
    exercise, p = _exercise(raw, "/api/exercise")
    n = len(exercise.steps)

    def step_number(text: str) -> int:
        if not text.strip().isdigit() or not 1 <= int(text) <= n:
            raise InputError(f"step = {text!r} is not allowed: exercise {exercise.name!r} has steps 1 to {n}",
                             code="exercise_step", given=text[:40], steps=n)
        return int(text)

    k = p.get("step", step_number, default=1)
    step = exercise.steps[k - 1]
    point = point_of(exercise, k)
    values = _values(step, point)
    return {"name": exercise.name, "session": exercise.session, "title": exercise.title, "step": k, "steps": n,
            "point": point, "tab": step.tab, "turn": step.turn,
            "question": {lang: fill(step.question[lang], values, lang) for lang in languages()},
            "answer": {lang: fill(step.answer[lang], values, lang) for lang in languages()}}


EXERCISE = {"name": "the exercise's name (GET /api/exercises lists them)", "step": "the step, 1 to the number of steps"}

#: The exercise routes, merged into :data:`flightdyn.web.app.ROUTES`.
EXERCISE_ROUTES = {
    "/api/exercises": Route(api_exercises, {}, "The guided exercises served (name, session, title, steps)", post=False),
    "/api/exercise": Route(api_exercise, EXERCISE, "One step of a guided exercise: its point, question and live answer",
                           "name=lanchester&step=1", post=False),
}

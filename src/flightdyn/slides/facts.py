"""The numbers a deck quotes, taken from the report's own study functions (``flightdyn.studies``)
and from :func:`flightdyn.report.summarise` — the same functions that write ``summary.json``.

Nothing here computes physics: it calls the studies once per aircraft (cached) and reads their
``numbers`` and ``data``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from flightdyn.model.aircraft import require_aircraft
from flightdyn.studies.base import Numbers

#: Studies of the report that the decks use, by key.
SESSION_KEYS = ("s1q1", "s1q2", "s1q3", "s1q4", "s1q5", "s1q6", "s2q1", "s2q3", "s2q4", "s2q5",
                "s3q1", "s3q2", "s3q3", "s3q4b", "s3q5a", "s3q5b", "t3")
#: The subset compared across the fleet.
FLEET_KEYS = ("s1q1", "s1q2", "s1q6", "s2q5", "s3q1", "s3q2", "s3q5a", "s3q5b", "t3")


def _functions():
    from flightdyn.studies import session1 as s1
    from flightdyn.studies import session2 as s2
    from flightdyn.studies import session3 as s3
    from flightdyn.studies import turns

    return {"s1q1": s1.q1_max_thrust, "s1q2": s1.q2_lift, "s1q3": s1.q3_pitch_moment, "s1q4": s1.q4_trim_dphr,
            "s1q5": s1.q5_trimmed_lift, "s1q6": s1.q6_trimmed_polar, "s2q1": s2.q1_thrust_needed,
            "s2q3": s2.q3_small_alpha, "s2q4": s2.q4_trajectory, "s2q5": s2.q5_eigenvalues, "s3q1": s3.q1_phugoid,
            "s3q2": s3.q2_short_period, "s3q3": s3.q3_other_trim, "s3q4b": s3.q4_mode_shapes, "s3q5a": s3.q5_handling,
            "s3q5b": s3.q5_feedback, "t3": turns.turn_limits_study}


@dataclass(frozen=True)
class Facts:
    """The studies of one aircraft and its ``summary.json`` content."""

    aircraft: object
    studies: dict
    summary: dict
    #: Whether the studies were read from (and kept in) :mod:`flightdyn.studies.store`: the deck's other studies are too.
    keep: bool = False

    def numbers(self, key: str) -> Numbers:
        """The typed ``numbers`` of study ``key`` (its class of :mod:`flightdyn.studies.results`)."""
        return self.studies[key].numbers

    def data(self, key: str):
        """The ``data`` of study ``key``."""
        return self.studies[key].data

    @property
    def point(self) -> dict:
        """The session-3 trim point (altitude, mach, static_margin, mass_coeff)."""
        return dict(self.numbers("s3q1").point)

    def at_point(self, name: str, **change):
        """Variable ``name`` of the seed-grid trim dataset (session 2 Q5) at the chosen point."""
        point = dict(self.point, **change)
        return self.data("s2q5")[name].sel(**point).values.item()


@lru_cache(maxsize=16)
def facts(aircraft, keys: tuple[str, ...] = SESSION_KEYS, keep: bool = False) -> Facts:
    """Run the studies ``keys`` for ``aircraft`` (an Aircraft; cached by aircraft and keys).

    ``keep``: read the studies kept by an earlier command (``flightdyn report``, another deck) instead
    of running them, and keep those run here (:mod:`flightdyn.studies.store`).
    """
    from flightdyn.report import summarise

    ac = require_aircraft(aircraft)
    if keep:
        from flightdyn.studies import store

        found = {key: store.load(ac, key) for key in keys}
    else:
        found = dict.fromkeys(keys)
    functions = _functions() if None in found.values() else {}  # the study modules cost about 1 s to import
    studies = {key: study if study is not None else functions[key](ac) for key, study in found.items()}
    if keep:
        for key in keys:
            if found[key] is None:
                store.save(ac, studies[key])
    return Facts(ac, studies, summarise(ac, {k: s.numbers for k, s in studies.items()}), keep)


@lru_cache(maxsize=8)
def margin_facts(aircraft, keep: bool = False) -> dict:
    """Session 3 at the chosen point with the other static margin of the seed grid.

    Returns ``{static_margin: {"s3q1": Study, "s3q2": Study, "s3q5b": Study}}`` for both margins.
    """
    from flightdyn.analysis.grid import SEED_STATIC_MARGINS
    from flightdyn.studies import session3 as s3

    from flightdyn.studies import store

    base = facts(aircraft, keep=keep)
    functions = {"s3q1": s3.q1_phugoid, "s3q2": s3.q2_short_period, "s3q5b": s3.q5_feedback}
    out = {}
    for ms in SEED_STATIC_MARGINS:
        if ms == base.point["static_margin"]:
            out[float(ms)] = {k: base.studies[k] for k in functions}
        else:
            point = dict(base.point, static_margin=float(ms))
            variant = repr(sorted(point.items()))
            out[float(ms)] = {k: (store.fetch(base.aircraft, k, lambda f=f: f(base.aircraft, point=point), variant)
                                  if keep else f(base.aircraft, point=point)) for k, f in functions.items()}
    return out


def fleet_facts(fleet, keep: bool = False) -> list[Facts]:
    """:func:`facts` (:data:`FLEET_KEYS`) of each aircraft of ``fleet`` (Aircraft), in its order."""
    return [facts(require_aircraft(ac), FLEET_KEYS, keep) for ac in fleet]

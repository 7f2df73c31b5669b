"""The storylines ("axes de présentation"): each a thesis, argued in nine slides between a title,
a plan and a conclusion, followed by one backup slide per session.

``STORIES`` maps a storyline's name to its :class:`Story`: its thesis, the parts of its plan and
the slide functions of its argument.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from flightdyn.slides import backup_slides, fleet_slides as fl, margin_slides as ms, model_slides as m, reality_slides as rs, response_slides as r
from flightdyn.slides.deck import Slide
from flightdyn.slides.text import g, lift_to_drag, num, pct, period, say, text_slide


@dataclass(frozen=True)
class Story:
    """A storyline: ``thesis(F, lang)`` → (title, notes), the slide count of each part of the plan,
    the argument's slide functions and ``conclusion(F, lang)``.

    The plan's title and parts are the texts ``storylines.<name>.plan_title`` and
    message ``slides.storylines.<name>.parts.<i>`` of the catalogue.
    """

    name: str
    thesis: Callable
    counts: tuple[int, ...]
    argument: tuple
    conclusion: Callable
    fleet: bool = False

    @property
    def parts(self) -> tuple[tuple[str, int], ...]:
        """((text id of the part's name, slide count), …)."""
        return tuple((f"storylines.{self.name}.parts.{i}", count) for i, count in enumerate(self.counts))

    def plan_title(self, lang: str) -> str:
        """The plan slide's title in ``lang``."""
        return say(f"storylines.{self.name}.plan_title", lang)


def _title(F, story: Story, lang: str) -> Slide:
    ac = (F[0] if story.fleet else F).aircraft
    team = getattr(ac, "team", None)
    title, opening = story.thesis(F, lang)
    v = dict(team=team)
    sub = (ac.full_name + (say("storylines.title.team", lang, **v) if team else ""),
           say("storylines.title.sub.1", lang))
    return Slide("title", title, opening, sub)


def _plan(story: Story, argument: list[Slide], lang: str, budget_words: int = 145) -> Slide:
    """The plan: the parts, each with its slides' titles (the slide lists them all, the thesis read title by
    title: issue 26, item 6); the notes read as many of the titles as fit ~65 s."""
    bullets = [say(text_id, lang) for text_id, _ in story.parts]
    groups, start = [], 0
    for _, count in story.parts:
        groups.append([s.title for s in argument[start:start + count]])
        start += count
    v = dict(bullets=len(bullets))
    intro = say("storylines.plan.intro", lang, **v)
    outro = say("storylines.plan.outro", lang)
    chosen = [[] for _ in groups]
    words = len((intro + " " + outro).split()) + sum(len(b.split()) + 1 for b in bullets)
    for depth in range(max(len(group) for group in groups)):
        for i, group in enumerate(groups):
            if depth < len(group) and words + len(group[depth].split()) <= budget_words:
                chosen[i].append(group[depth])
                words += len(group[depth].split())
    sep = " ; " if lang == "fr" else "; "
    colon = " : " if lang == "fr" else ": "
    parts = [b + (colon + sep.join(c) if c else "") + "." for b, c in zip(bullets, chosen)]
    title = story.plan_title(lang)
    outline = tuple((bullet, tuple(group)) for bullet, group in zip(bullets, groups))
    return Slide("plan", title, " ".join([intro] + parts + [outro]), tuple(bullets), outline=outline)


def build(F, story: Story, lang: str) -> list[Slide]:
    """The slides of ``story`` for the facts ``F`` (a list of Facts for the fleet storyline)."""
    base = F[0] if story.fleet else F
    argument = [make(F, lang) for make in story.argument]
    return ([_title(F, story, lang), _plan(story, argument, lang)] + argument
            + [story.conclusion(F, lang)] + backup_slides.backups(base, lang))


def _phugoid(F, lang) -> dict:
    """The phugoid periods of ``summary.json`` as the storylines quote them (A4, A5, simulation)."""
    p = F.summary["phugoid"]
    a4, a5, sim = p["period_a4_s"], p["period_a5_s"], p["period_sim_s"]
    return dict(ph_a4=period(a4, lang), ph_sim=period(sim, lang), ph_a5=period(a5, lang), ph_a5_s=period(a5, lang, "s"),
                ph_sim_s=period(sim, lang, "s"), ph_a4_error=pct(a4 / sim - 1, 0, lang))


# --- overview --------------------------------------------------------------------------------

def _overview_thesis(F, lang):
    ac = F.aircraft.name
    c = F.summary["trim_counts"]
    v = dict(**_phugoid(F, lang), ac=ac, full_name=F.aircraft.full_name, c=sum(c.values()))
    title = say("storylines.overview_thesis.title", lang, **v)
    notes = say("storylines.overview_thesis.notes", lang, **v)
    return title, notes


def _overview_conclusion(F, lang):
    ld = F.summary["max_lift_to_drag"][0]
    c = F.summary["trim_counts"]
    n5 = F.numbers("s3q5a")
    fixed, l1 = min(n5["brought_to_level1"].values()), n5["criteria_counts"]["a5"]["overall"]["level_1"]
    rate = n5["stabiliser_rate"]  # the designs flown through the stabiliser at its rate (issue 25, item 6)
    v = dict(**_phugoid(F, lang), fixed=fixed, n5_fail_level1=n5['fail_level1'], ld=lift_to_drag(ld['value'], lang),
             c_no_equilibrium=c['no-equilibrium'], l1=l1, n5_ok_points=n5['ok_points'],
             rate_sat=rate["rate_saturated"], rate_flown=rate["flown"])
    return text_slide("conclusion", "storylines.overview_conclusion", lang, v)


# --- fleet -----------------------------------------------------------------------------------

def _fleet_thesis(fleet, lang):
    names = ", ".join(f.aircraft.name for f in fleet)
    over = [f.summary["phugoid"]["period_a4_s"] / f.summary["phugoid"]["period_sim_s"] - 1 for f in fleet]
    from flightdyn.slides.fleet_slides import span

    span = span(over, lang)
    title = say("storylines.fleet_thesis.title", lang)
    v = dict(full_name_fleet=fleet[0].aircraft.full_name, names=names, span=span)
    notes = say("storylines.fleet_thesis.notes", lang, **v)
    return title, notes


def _fleet_conclusion(fleet, lang):
    ld = [f.summary["max_lift_to_drag"][0]["value"] for f in fleet]
    over = [f.summary["phugoid"]["period_a4_s"] / f.summary["phugoid"]["period_sim_s"] - 1 for f in fleet]
    fails = sum(f.numbers("s3q5a").fail_level1 for f in fleet)
    fixed = sum(min(f.numbers("s3q5a").brought_to_level1.values()) for f in fleet)
    from flightdyn.slides.fleet_slides import span

    span = span(over, lang)
    best = fleet[int(max(range(len(ld)), key=ld.__getitem__))].aircraft.name
    v = dict(fixed=fixed, fails=fails, best=best, ld=lift_to_drag(max(ld), lang), span=span)
    return text_slide("conclusion", "storylines.fleet_conclusion", lang, v)


# --- linear-vs-nonlinear ---------------------------------------------------------------------

def _linear_thesis(F, lang):
    e = F.numbers("s3q2").error_a4["alpha"]
    v = dict(**_phugoid(F, lang), full_name=F.aircraft.full_name, e=pct(e, 1, lang))
    title = say("storylines.linear_thesis.title", lang, **v)
    notes = say("storylines.linear_thesis.notes", lang, **v)
    return title, notes


def _linear_conclusion(F, lang):
    c = F.summary["trim_counts"]
    err = F.numbers("s2q3").max_errors
    e = F.numbers("s3q2").error_a4["alpha"]
    v = dict(**_phugoid(F, lang), err_alpha=num(np.rad2deg(err['alpha']), 2, lang), e=pct(e, 1, lang),
             c_no_equilibrium=c['no-equilibrium'])
    return text_slide("conclusion", "storylines.linear_conclusion", lang, v)


# --- static-margin ---------------------------------------------------------------------------

def _margin_thesis(F, lang):
    lo, hi = F.summary["max_lift_to_drag"][:2]
    w = {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5").trends}[("static_margin", "ω_sp")]
    v = dict(lo_static_margin=g(lo['static_margin'], lang), hi_static_margin=g(hi['static_margin'], lang),
             full_name=F.aircraft.full_name, lo=lift_to_drag(lo['value'], lang), hi=lift_to_drag(hi['value'], lang),
             w=num(w, 1, lang))
    title = say("storylines.margin_thesis.title", lang)
    notes = say("storylines.margin_thesis.notes", lang, **v)
    return title, notes


def _margin_conclusion(F, lang):
    lo, hi = F.summary["max_lift_to_drag"][:2]
    trend = {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5").trends}
    w, z = trend[("static_margin", "ω_sp")], trend[("static_margin", "ζ_sp")]
    from flightdyn.slides.facts import margin_facts

    periods = [mf["s3q1"].numbers["period_sim_s"] for _, mf in sorted(margin_facts(F.aircraft, F.keep).items())]
    v = dict(hi_lo=pct(hi['value'] / lo['value'] - 1, 0, lang), ph_change=pct(periods[-1] / periods[0] - 1, 0, lang), w=num(w, 1, lang), z=num(z, 2, lang),
             lo_static_margin=g(lo['static_margin'], lang), hi_static_margin=g(hi['static_margin'], lang),
             lo=lift_to_drag(lo['value'], lang), hi=lift_to_drag(hi['value'], lang), w_2=num(w, 2, lang))
    return text_slide("conclusion", "storylines.margin_conclusion", lang, v)


# --- reality ---------------------------------------------------------------------------------

def _reality_thesis(F, lang):
    v1, v2 = rs.validity(F.aircraft)["v1"].numbers, rs.validity(F.aircraft)["v2"].numbers
    d = v2["ratios"]["drag_ratio"]["median"]
    v = dict(full_name=F.aircraft.full_name, outside_v1_grid=v1['grid']['outside'],
             points_v1_grid=v1['grid']['points'], d=num(d, 2, lang))
    title = say("storylines.reality_thesis.title", lang)
    notes = say("storylines.reality_thesis.notes", lang, **v)
    return title, notes


def _reality_conclusion(F, lang):
    v = rs.validity(F.aircraft)
    v1, v2 = v["v1"].numbers, v["v2"].numbers
    reference = rs.mechanism_reference(F)  # the mechanisms at an airliner's margin (JSBSim's 737), if the own file has none
    if reference is not None:
        matched_m_s, mechanism_model = reference["points"][1]["static_margin"], reference["model"]
    else:
        matched_m_s, mechanism_model = v["v3"].numbers["points"][1]["m_s"], v["v3"].numbers["model"]
    d, ld = v2["ratios"]["drag_ratio"]["median"], v2["ld_max"]
    v = dict(d=num(d, 2, lang), ld_seed=lift_to_drag(ld['seed'], lang), ld_openap=lift_to_drag(ld['openap'], lang),
             outside_v1_grid=v1['grid']['outside'], p1_m_s=num(matched_m_s, 2, lang), mechanism_model=mechanism_model,
             points_v1_grid=v1['grid']['points'])
    return text_slide("conclusion", "storylines.reality_conclusion", lang, v)


#: The storylines by name, in the order of :data:`flightdyn.slides.STORY_NAMES`.
STORIES: dict[str, Story] = {story.name: story for story in (
    Story("overview", _overview_thesis, (3, 2, 2, 2),
          (m.stall, m.pitch, m.polar, m.trim_grid, r.modes_table, r.short_period, r.phugoid, r.handling, r.feedback),
          _overview_conclusion),
    Story("static-margin", _margin_thesis, (5, 2, 2),
          (m.pitch, m.dphr, m.trimmed_lift, m.polar, ms.trim, ms.short_period, ms.modes, ms.handling, ms.feedback),
          _margin_conclusion),
    Story("linear-vs-nonlinear", _linear_thesis, (2, 3, 3, 1),
          (m.small_alpha, m.trim_drift, m.stall, m.trimmed_lift, m.trim_grid, r.modes_table, r.short_period, r.phugoid, r.feedback),
          _linear_conclusion),
    Story("fleet", _fleet_thesis, (3, 3, 2, 1),
          (fl.thrust, fl.stall, fl.lift_to_drag, fl.trim_counts, fl.short_period, fl.phugoid, fl.handling, fl.feedback, fl.turns),
          _fleet_conclusion,
          fleet=True),
    Story("reality", _reality_thesis, (3, 2, 3, 1),
          (rs.limits, rs.drag, rs.polar, m.trim_grid, r.modes_table, rs.short_period, r.phugoid, rs.phugoid, rs.lanchester),
          _reality_conclusion),
)}

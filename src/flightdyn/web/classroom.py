"""Routes of the explorer for the classroom (issue 16): the palette, the handling table, the
aircraft's turn limits and the domains of the rules of thumb.

Each handler takes the raw parameters and returns one JSON-ready document, as the handlers of
:mod:`flightdyn.web.app`, with the parameter parsing of :mod:`flightdyn.web.conditions`;
:data:`CLASSROOM_ROUTES` is merged into the application's ``ROUTES``. Texts stay language-neutral (keys and numbers): the page translates.

- ``GET /api/palette`` — :func:`flightdyn.core.palette.palette_record`;
- ``GET /api/locale`` — how each language writes its numbers (:meth:`flightdyn.i18n.Locale.to_json`):
  the page writes every number by these rules, not by rules of its own;
- ``GET|POST /api/handling_table`` — every MIL-F-8785C criterion with its Level 1/2/3 bands
  and, side by side, its value and level in open loop and (``closed_loop=true``) closed by
  the PHR feedback of ``/api/feedback``, each on A4 and on the 5-state model (SPEC decision 14);
- ``GET|POST /api/turn_limits`` — ``flightdyn turn --aircraft … --json`` at a flight condition;
- ``GET /api/rule_domains`` — the speed and bank range each rule of thumb is meant for;
- ``GET|POST /api/mode_shapes`` — ``flightdyn modes --shapes --json``: the trim, its modes and each mode's
  shape (:meth:`flightdyn.analysis.mode_shapes.ModeShapes.to_record`), for the page's animation (issue 28).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from flightdyn.analysis.linear import linearize
from flightdyn.analysis.modes import drop_altitude_root, eigenvalues
from flightdyn.core.errors import InputError
from flightdyn.core.jsonable import finite_or_none
from flightdyn.core.palette import palette_record
from flightdyn.core.status import DEFAULT_CATEGORY
from flightdyn.i18n import explorer_texts, languages, locale
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.qualities.handling import (check_category, criteria, handling_from_eigenvalues,
                                          n_per_alpha_from_trim)
from flightdyn.turns.performance import turn_limits
from flightdyn.records import eigen_list
from flightdyn.web.conditions import CATEGORY, CONDITION, DESIGN, EXAMPLE, condition_fields, levels_doc
from flightdyn.web.conditions import request_aircraft, trim_point
from flightdyn.web.parsing import Params
from flightdyn.web.parsing import flag_parser as _flag
from flightdyn.web.routing import Route
from flightdyn.web.simulation import design_options
from flightdyn.turns.rules import RULES, SPECIAL_BANK_TOLERANCE

#: Parameters of /api/turn_limits (those of ``flightdyn turn --aircraft``).
TURN_LIMITS = ("aircraft", "altitude", "mach", "speed", "static_margin", "mass_coeff")
#: Slack on the rule domains' bank ends (:data:`flightdyn.turns.rules.RULE_DOMAINS`), deg: the
#: rate-one bank at 240 kt is 35.97° (g = 9.80665), the 27° rules are listed within
#: :data:`flightdyn.turns.rules.SPECIAL_BANK_TOLERANCE` of 27°.
DOMAIN_BANK_SLACK_DEG = float(np.rad2deg(SPECIAL_BANK_TOLERANCE))


def api_palette(raw: Mapping) -> dict:
    """The status and level colours (Okabe–Ito), one home with the report's figures."""
    Params(raw, {}, "/api/palette")
    return palette_record()


def api_locale(raw: Mapping) -> dict:
    """Every language the explorer can show: the rules of its :class:`~flightdyn.i18n.Locale` (one home with
    the report and the slides), its texts (the catalogue's ``explorer.*`` messages, by key) and Plotly's
    (``plotly``: English text -> the language's)."""
    Params(raw, {}, "/api/locale")
    return {lang: {**locale(lang).to_json(), **explorer_texts(lang)} for lang in languages()}


def _bands(category: str) -> list[dict]:
    table = criteria(category)
    return [
        {"criterion": "phugoid", "quantity": "ph_zeta", "section": "3.2.1.2",
         "bands": [{"level": k, "zeta_min": finite_or_none(lim.zeta_min),
                    "t_double_min_s": finite_or_none(lim.t_double_min) or None}
                   for k, lim in enumerate(table["phugoid"], start=1)]},
        {"criterion": "sp_damping", "quantity": "sp_zeta", "section": "3.2.2.1.2",
         "bands": [{"level": k, "low": finite_or_none(b.low), "high": finite_or_none(b.high)}
                   for k, b in enumerate(table["sp_damping"], start=1)]},
        {"criterion": "sp_frequency", "quantity": "cap", "unit": "rad s-2 g-1", "section": "3.2.2.1.1",
         "bands": [{"level": k, "cap_low": finite_or_none(b.cap_low), "cap_high": finite_or_none(b.cap_high),
                    "wn_min_radps": finite_or_none(b.wn_min) or None}
                   for k, b in enumerate(table["sp_frequency"], start=1)]},
    ]


def _column(loop: str, model: str, eigs4, n_alpha: float, category: str) -> dict:
    hl = handling_from_eigenvalues(eigs4, n_alpha=n_alpha, category=category)
    lv = levels_doc(hl)
    return {"loop": loop, "model": model, "eigenvalues": eigen_list(eigs4),
            "levels": {k: lv[k] for k in ("overall", "phugoid", "sp_damping", "sp_frequency")},
            "values": {k: lv[k] for k in ("ph_zeta", "ph_t_double_s", "sp_zeta", "cap", "sp_wn_radps", "n_alpha")}}


def api_handling_table(raw: Mapping) -> dict:
    """Handling qualities as a table: criteria, bands, and open/closed loop on A4 and A5.

    The 5-state model [h_G, V_a, α, θ, q] keeps the density gradient; its altitude root is
    dropped (:func:`flightdyn.analysis.modes.drop_altitude_root`) and its other four eigenvalues graded
    as A4's. The closed loop applies δ_PHR = δ_PHRe − K (x4 − x4e), on A5 as A5 − b5 [0, K].
    The overall level of the aircraft is the 5-state model's (SPEC decision 14).
    """
    p = Params(raw, {**CONDITION, **CATEGORY, **DESIGN,
                     "closed_loop": "also the loop closed by the PHR feedback of /api/feedback (default false)"},
               "/api/handling_table")
    category = p.get("category", check_category, default=DEFAULT_CATEGORY)
    closed = p.get("closed_loop", _flag("closed_loop"), default=False)
    if not closed:
        extra = [n for n in DESIGN if p.given(n)]
        if extra:
            raise InputError(f"{', '.join(extra)} appl{'ies' if len(extra) == 1 else 'y'} to closed_loop=true only")
    tr = trim_point(p)
    doc = {"aircraft": tr.aircraft.name, "status": tr.status, "category": category, "criteria": _bands(category)}
    if not tr.success:
        return doc | {"assessed": False, "columns": [], "overall": {"model": "A5", "open_loop": 0, "closed_loop": None}}
    lin = linearize(tr)
    n_alpha = float(n_per_alpha_from_trim(tr))
    a4, a5 = np.asarray(lin.A4), np.asarray(lin.A5)
    columns = [_column("open", "A4", eigenvalues(a4), n_alpha, category),
               _column("open", "A5", drop_altitude_root(eigenvalues(a5)), n_alpha, category)]
    gains = None
    if closed:
        design = design_phr_feedback(tr, **design_options(p))
        k4 = np.asarray(design.K, dtype=float)
        k5 = np.concatenate([[0.0], k4])
        b4, b5 = np.asarray(lin.B4)[:, :1], np.asarray(lin.B5)[:, :1]
        columns += [_column("closed", "A4", eigenvalues(a4 - b4 @ k4[None, :]), n_alpha, category),
                    _column("closed", "A5", drop_altitude_root(eigenvalues(a5 - b5 @ k5[None, :])), n_alpha, category)]
        gains = [float(k) for k in k4]
    by = {(c["loop"], c["model"]): c["levels"]["overall"] for c in columns}
    return doc | {"assessed": True, "n_alpha": n_alpha, "K": gains, "columns": columns,
                  "overall": {"model": "A5", "open_loop": by[("open", "A5")], "closed_loop": by.get(("closed", "A5"))}}


def api_turn_limits(raw: Mapping) -> dict:
    """``flightdyn turn --aircraft NAME --altitude H --mach M --json``: the steepest level turn."""
    p = Params(raw, {k: CONDITION[k] for k in TURN_LIMITS}, "/api/turn_limits")
    ac = request_aircraft(p)
    if p.given("mach") == p.given("speed"):
        raise InputError("give exactly one of mach (0.7) or speed (250kt, M0.7), as --mach and --speed")
    rec = turn_limits(ac, **condition_fields(p, gamma=False)).record()
    return {k: (finite_or_none(v) if isinstance(v, float) else v) for k, v in rec.items()}


def api_rule_domains(raw: Mapping) -> dict:
    """Each rule of thumb's intended speed and bank range, by key of :data:`flightdyn.turns.rules.RULES`."""
    Params(raw, {}, "/api/rule_domains")
    out = {}
    for key, rule in RULES.items():
        d = rule.domain
        out[key] = {"speed_kt": list(d.speed_kt), "bank_deg": list(d.bank_deg), "source": d.source,
                    "condition": str(rule.condition)}
    return {"bank_slack_deg": DOMAIN_BANK_SLACK_DEG, "rules": out}


def api_mode_shapes(raw: Mapping) -> dict:
    """``flightdyn modes --shapes --json`` without the matrices: the trim fields, the modes of A4 and A5 and, at an
    equilibrium, ``shapes`` (per model and mode: eigenvalue, period, damping, time to half, normalised eigenvector);
    ``shapes`` is ``None`` where there is no equilibrium."""
    from flightdyn.analysis.mode_shapes import mode_shapes
    from flightdyn.analysis.modes import modes
    from flightdyn.records import modes_record

    tr = trim_point(Params(raw, CONDITION, "/api/mode_shapes"))
    lin = linearize(tr)
    record = modes_record(tr, lin, modes(lin), md5=modes(lin, order=5), matrices=False)
    record["shapes"] = mode_shapes(lin).to_record() if record["state"] is not None else None
    return record


#: The classroom routes, merged into :data:`flightdyn.web.app.ROUTES`.
CLASSROOM_ROUTES = {
    "/api/palette": Route(api_palette, {}, "Colour-blind-safe colours of the status and level maps", post=False),
    "/api/locale": Route(api_locale, {}, "How each language writes its numbers (decimal mark, thousands, minus, "
                         "powers of ten)", post=False),
    "/api/handling_table": Route(
        api_handling_table,
        {**CONDITION, **CATEGORY, **DESIGN, "closed_loop": "true: also the loop closed by the PHR feedback"},
        "Handling criteria, Level 1/2/3 bands, open and closed loop on A4 and the 5-state model",
        EXAMPLE + "&category=B&closed_loop=true"),
    "/api/turn_limits": Route(api_turn_limits, {k: CONDITION[k] for k in TURN_LIMITS},
                              "The aircraft's steepest level turn (flightdyn turn --aircraft --json)", EXAMPLE),
    "/api/rule_domains": Route(api_rule_domains, {}, "Speed and bank range of each rule of thumb", post=False),
    "/api/mode_shapes": Route(api_mode_shapes, CONDITION, "Each mode's shape: normalised eigenvector, period, damping "
                              "(flightdyn modes --shapes --json)", EXAMPLE),
}

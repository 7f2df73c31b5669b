"""Every word and number a person reads, in their language (the course is in French).

A language is one catalogue file, ``en.toml``, ``fr.toml`` (``catalogue.py``): its ``[locale]`` table
says how the language writes numbers (:class:`Locale`, ``locales.py``: every number a person reads is
written by it); its messages are the findings of the studies (``studies.*``), the texts of the oral
(``slides.*``), the labels (``text(key, lang)``: axis labels carry their unit), the tables' headers
(:func:`column`) and the counted phrases (:func:`message`). :data:`FR_PHRASES` still translates what
library charts draw in English, and some short texts are still chosen in the code by :func:`pick`.
"""

from __future__ import annotations

from flightdyn.core.status import Status
from flightdyn.i18n.catalogue import (CatalogueError, check_lang, column, has_message, languages, locale,
                                      message)
from flightdyn.i18n.locales import Locale

__all__ = ["CatalogueError", "Locale", "check_lang", "column", "has_message", "languages", "locale", "message",
           "pick", "text", "translate_fr"]


def text(key: str, lang: str = "en") -> str:
    """The label ``key`` in ``lang``: message ``labels.<key>`` of the catalogue."""
    return message(f"labels.{key}", check_lang(lang))


def pick(en: str, fr: str, lang: str) -> str:
    """``en`` or ``fr`` by language (English for a language that is neither)."""
    return fr if check_lang(lang) == "fr" else en


#: English phrases drawn by language-neutral library charts (turn, turn_performance, envelope,
#: handling) and table headers or cells, with their French translation. Applied, longest first,
#: to every text of a French figure and to French tables.
FR_PHRASES: dict[str, str] = {
    # flightdyn.plotting.turns.plot_rule_error_map
    "Rules of thumb of the level turn against the exact relations": "Règles pratiques du virage en palier et relations exactes",
    "|relative error| of the rule (%)": "|erreur relative| de la règle (%)",
    "true airspeed V (kt)": "vitesse propre V (kt)",
    "true airspeed (kt)": "vitesse propre (kt)",
    "bank φ (°)": "inclinaison φ (°)",
    "general": "cas général",
    "general ·": "cas général ·",
    "rate one": "taux 1",
    # flightdyn.plotting.turns.plot_turn_performance
    "steepest coordinated level turn": "virage coordonné en palier le plus serré",
    "Mach number M": "nombre de Mach M",
    "limiting bank φ (°)": "inclinaison limite φ (°)",
    "minimum turn radius (NM)": "rayon de virage minimal (NM)",
    "thrust-limited (δ_th = 1)": "limité par la poussée (δ_th = 1)",
    "stall-limited (no equilibrium)": "limité par le décrochage (pas d'équilibre)",
    "stall bank": "inclinaison de décrochage",
    "limit load factor": "facteur de charge limite",
    "the model alone": "le modèle seul",
    # trim statuses as displayed (the JSON keys stay as the contract says)
    Status.NO_EQUILIBRIUM: "pas d'équilibre",
    Status.THRUST_LIMITED: "poussée insuffisante",
    Status.IDLE_LIMITED: "ralenti insuffisant",
    # table headers and cells
    "min thrust needed (kN)": "poussée minimale nécessaire (kN)",
    "thrust needed at (L/D)max, W/(L/D)max (kN)": "poussée à finesse max., W/(L/D)max (kN)",
    "altitude (m)": "altitude (m)",
    "at Mach": "au Mach",
    "feasible Mach": "Mach possibles",
    "no equilibrium above (m)": "pas d'équilibre au-dessus de (m)",
    "thrust-limited at (m)": "poussée insuffisante à (m)",
    "at 3000 / 10000 m": "à 3000 / 10000 m",
    "none": "aucun",
    "quantity": "grandeur",
    "small-α method": "méthode α petit",
    "numerical trim": "trim numérique",
    "state": "état",
    "max |deviation| over 100 s": "max |écart| sur 100 s",
    "unit": "unité",
    "parameter": "paramètre",
    "from": "de",
    "to": "à",
    "pairs": "paires",
    "mean ratio": "rapport moyen",
    "share increasing": "part croissante",
    "static_margin": "marge statique",
    "mass_coeff": "coefficient de masse",
    "stability": "stabilité",
    "unstable": "instable",
    "neutral": "neutre",
    "α_e at max (deg)": "α_e au maximum (deg)",
    "source": "source",
    "phugoid period (s)": "période de la phugoïde (s)",
    "A4 eigenvalues": "valeurs propres de A4",
    "A5 eigenvalues (with h_G)": "valeurs propres de A5 (avec h_G)",
    "non-linear simulation (measured)": "simulation non linéaire (mesurée)",
    "variable": "variable",
    "max |linear − non-linear| / max |non-linear|": "max |linéaire − non linéaire| / max |non linéaire|",
    "linear model of the other trim": "modèle linéaire de l'autre trim",
    "linear model of the same trim": "modèle linéaire du même trim",
    "mode": "mode",
    "eigenvalue": "valeur propre",
    "short period": "oscillation d'incidence",
    "phugoid": "phugoïde",
    "model": "modèle",
    "criterion": "critère",
    "overall": "global",
    "sp_damping": "amortissement d'incidence",
    "sp_frequency": "pulsation d'incidence (CAP)",
    "level_1": "niveau 1",
    "level_2": "niveau 2",
    "level_3": "niveau 3",
    "worse": "pire que 3",
    "target pole": "pôle visé",
    "closed-loop eigenvalue": "valeur propre en boucle fermée",
    "open-loop eigenvalue": "valeur propre en boucle ouverte",
    "open-loop level": "niveau en boucle ouverte",
    "closed-loop level": "niveau en boucle fermée",
    "closed-loop eigenvalues": "valeurs propres en boucle fermée",
    "gain": "gain",
    "single": "gain unique",
    "schedule": "table de gains",
    "table": "table",
    "rule": "règle",
    "within 5 %": "à 5 % près",
    "within 10 %": "à 10 % près",
    "max |error|": "max |erreur|",
    "speed_kt": "vitesse (kt)",
    "Mach": "Mach",
    "max bank (deg)": "inclinaison max. (deg)",
    "min radius (NM)": "rayon min. (NM)",
    "limited by": "limité par",
    "thrust": "poussée",
    "stall": "décrochage",
    "share of the map": "part de la carte",
    "status": "statut",
    "speed (kt)": "vitesse (kt)",
    "bank (deg)": "inclinaison (deg)",
    "exact": "exact",
    "radius (NM)": "rayon (NM)",
    "rate (deg/min)": "taux (deg/min)",
    "half turn (s)": "demi-tour (s)",
    "rule of thumb": "règle pratique",
    "relative error": "écart relatif",
    "seed bank (deg)": "inclinaison du document (deg)",
    "rule 0.15 V (deg)": "règle 0,15 V (deg)",
    "exact bank (deg)": "inclinaison exacte (deg)",
    "seed radius (NM)": "rayon du document (NM)",
    "rule 0.005 V (NM)": "règle 0,005 V (NM)",
    "exact radius (NM)": "rayon exact (NM)",
    "example": "exemple",
    "short-period damping": "amortissement d'incidence",
    "short-period frequency (CAP)": "pulsation d'incidence (CAP)",
    "A5 (h_G)": "A5 (avec h_G)",
    "Level 1": "niveau 1",
    "Level 2": "niveau 2",
    "Level 3": "niveau 3",
    "worse than Level 3": "pire que le niveau 3",
    "bank_deg": "inclinaison (deg)",
    "reference_value": "valeur du document",
    "radius": "rayon",
    "rate": "taux",
    "half-turn": "demi-tour",
    "27° bank": "inclinaison 27°",
    "term": "terme",
    "value": "valeur",
    "C_L trim": "C_L équilibré",
    "(peak q)": "(q maximal)",
    "(peak Δα)": "(Δα maximal)",
    "seed": "document",
    "seed − exact": "document − exact",
    ": bank (deg)": " : inclinaison (deg)",
    ": radius (NM)": " : rayon (NM)",
    ": half turn (s)": " : demi-tour (s)",
}


def translate_fr(value: str) -> str:
    """``value`` in French when it is, or contains, a phrase of :data:`FR_PHRASES` (longest first).

    Whole cells and labels are looked up first; inside a longer text only phrases of more than one
    word are replaced, so that a short word is never translated inside another.

    Examples
    --------
    >>> translate_fr("thrust-limited"), translate_fr("Mach number M")
    ('poussée insuffisante', 'nombre de Mach M')
    """
    if value in FR_PHRASES:
        return FR_PHRASES[value]
    out = value
    for en in sorted((p for p in FR_PHRASES if " " in p or "-" in p or "|" in p), key=len, reverse=True):
        if en in out:
            out = out.replace(en, FR_PHRASES[en])
    return out

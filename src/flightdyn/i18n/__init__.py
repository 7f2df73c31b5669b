"""Labels and short texts in English and French (the course is in French).

``text(key, lang)`` returns the label; axis labels carry their unit. Findings are written by the
study functions from their numbers, one template per language.
"""

from __future__ import annotations

from flightdyn.core.errors import InputError
from flightdyn.core.status import Status
from flightdyn.i18n.locales import Locale, locale
from flightdyn.i18n.catalogue import CatalogueError, column, has_message, message

__all__ = ["CatalogueError", "Locale", "check_lang", "column", "has_message", "locale", "message", "pick", "text",
           "translate_fr"]

LANGUAGES = ("en", "fr")

LABELS: dict[str, tuple[str, str]] = {
    "mach": ("Mach number", "Nombre de Mach"),
    "alpha_deg": ("angle of attack α (deg)", "incidence α (deg)"),
    "alpha_e_deg": ("trim angle of attack α_e (deg)", "incidence d'équilibre α_e (deg)"),
    "dphr_deg": ("stabiliser δ_PHR (deg)", "braquage PHR δ_PHR (deg)"),
    "dphre_deg": ("trim stabiliser δ_PHRe (deg)", "PHR d'équilibre δ_PHRe (deg)"),
    "dth": ("throttle δ_th (-)", "manette des gaz δ_th (-)"),
    "cl": ("lift coefficient C_L (-)", "coefficient de portance C_L (-)"),
    "cle": ("trimmed lift coefficient C_Le (-)", "portance équilibrée C_Le (-)"),
    "cde": ("trimmed drag coefficient C_De (-)", "traînée équilibrée C_De (-)"),
    "cm": ("pitch moment coefficient C_m (-)", "coefficient de moment de tangage C_m (-)"),
    "thrust_kn": ("thrust (kN)", "poussée (kN)"),
    "max_thrust_kn": ("maximum thrust F_max (kN)", "poussée maximale F_max (kN)"),
    "altitude_m": ("altitude (m)", "altitude (m)"),
    "time_s": ("time (s)", "temps (s)"),
    "va_mps": ("airspeed V_a (m/s)", "vitesse V_a (m/s)"),
    "theta_deg": ("pitch attitude θ (deg)", "assiette θ (deg)"),
    "q_degps": ("pitch rate q (deg/s)", "vitesse de tangage q (deg/s)"),
    "real": ("real part (1/s)", "partie réelle (1/s)"),
    "imag": ("imaginary part (rad/s)", "partie imaginaire (rad/s)"),
    "static_margin": ("static margin m_s", "marge statique m_s"),
    "mass_coeff": ("mass coefficient k_m", "coefficient de masse k_m"),
    "altitude": ("altitude", "altitude"),
    "needed": ("needed for level flight", "nécessaire au vol en palier"),
    "available": ("maximum available", "maximale disponible"),
    "no_equilibrium": ("no equilibrium (stall)", "pas d'équilibre (décrochage)"),
    "thrust_limited": ("thrust-limited (δ_th > 1)", "poussée insuffisante (δ_th > 1)"),
    "short_period": ("short period", "oscillation d'incidence"),
    "phugoid": ("phugoid", "phugoïde"),
    "nonlinear": ("non-linear model", "modèle non linéaire"),
    "linear": ("linear model", "modèle linéaire"),
    "tail_volume": ("tail volume", "volume d'empennage"),
    "stall": ("stall", "décrochage"),
    "max_ld": ("maximum L/D", "finesse maximale"),
}


def check_lang(lang: str) -> str:
    """Refuse a language other than ``en`` or ``fr``."""
    if lang not in LANGUAGES:
        raise InputError(f"language {lang!r} is not available: use 'en' or 'fr'")
    return lang


def text(key: str, lang: str = "en") -> str:
    """The label ``key`` in ``lang`` (``en`` or ``fr``)."""
    return LABELS[key][LANGUAGES.index(check_lang(lang))]


def pick(en: str, fr: str, lang: str) -> str:
    """``en`` or ``fr`` by language."""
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

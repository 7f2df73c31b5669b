"""A user's aircraft file written out (``flightdyn aircraft --template``) and checked (``--check``).

:func:`template` prints a commented TOML of every field :mod:`flightdyn.model.registry` reads,
with its unit, plausible range and meaning (the seed's symbol and table), filled with the values
of an aircraft so that it is ready to edit. :func:`derived_quantities` gives what the model derives
from a file: aspect ratio, lift gradients, C_mα over the static margins, masses (§7, eqs. (8),
(15), (60)–(80)).
"""

from __future__ import annotations

import math

from flightdyn.model.aircraft import Aircraft, configure, require_aircraft
from flightdyn.model.limits import LIMIT_FIELDS
from flightdyn.model.registry import FIELD_RANGES, FILE_FIELDS

#: Meaning of each numeric field of a file: (seed symbol, where the seed gives it, meaning).
FIELD_MEANINGS: dict[str, tuple[str, str, str]] = {
    "f0_total_n": ("F_0", "Table 1, eq. (24)", "total sea-level static thrust of all engines, N (Table 1 writes 2 x F)"),
    "aspect_ratio": ("λ", "Table 2, eq. (61)", "wing aspect ratio b²/S"),
    "tail_aspect_ratio": ("λ_t", "Table 2, eq. (62)", "horizontal tail aspect ratio"),
    "wing_area_m2": ("S", "Table 2", "wing reference area, m²"),
    "tail_area_m2": ("S_t", "Table 2", "horizontal tail area, m²"),
    "mean_chord_m": ("c̄", "Table 2", "mean aerodynamic chord, m"),
    "fuselage_length_m": ("L_fus", "Table 2, eqs. (15), (67)", "fuselage length, m (tail arm l_t = 0.5 L_fus)"),
    "mtow_kg": ("MTOW", "Table 3, eq. (8)", "maximum take-off mass of the model, kg (k_m = 1)"),
    "owe_kg": ("OWE", "Table 3, eq. (8)", "operating empty mass of the model, kg (k_m = 0)"),
}


def _number(value: float) -> str:
    return repr(float(value)) if math.isfinite(value) else "nan"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def template(aircraft: Aircraft, *, name: str | None = None) -> str:
    """A commented TOML file of ``aircraft`` (every field, unit, range, meaning), ready to edit.

    Parameters
    ----------
    aircraft : Aircraft
        Whose values fill the file.
    name : str, optional
        The ``name`` written (default ``<name>-mod``: a file may not reuse a built-in's name).

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> text = template(get_aircraft("A320"))
    >>> 'name = "A320-mod"' in text and "wing_area_m2 = 122.44" in text
    True
    """
    ac = require_aircraft(aircraft)
    lines = [
        "# A flightdyn aircraft file (TOML; a .json file with the same keys works too).",
        "# The model is the seed's (000): numbers of tables 1-3, SI units. Check it with",
        "#   flightdyn aircraft --check FILE",
        "# and use it anywhere an aircraft is asked for: flightdyn report --aircraft FILE",
        "schema = 1",
        "",
        "[[aircraft]]",
        f"name = {_quote(name or ac.name + '-mod')}"
        "          # names the outputs; 1-64 letters, digits, _ . + -; not a built-in's name",
        f"full_name = {_quote(ac.full_name)}",
        f"team = {_quote(ac.team)}",
        f"engine = {_quote(ac.engine)}",
        f"engine_count = {ac.engine_count}          # 1 to 8",
    ]
    for key, attr in FILE_FIELDS.items():
        symbol, where, meaning = FIELD_MEANINGS[key]
        low, high = FIELD_RANGES[key]
        lines.append(f"{key} = {_number(getattr(ac, attr))}    # {symbol}, {where}: {meaning}; plausible {low:g} to {high:g}")
    lines += [
        "",
        "# Optional: what the model is compared with (flightdyn validate; left out, the comparison is skipped).",
        f"openap_type = {_quote(ac.openap_type)}        # OpenAP type code (a320, b738, ...) for drag and thrust",
        f"jsbsim_model = {_quote(ac.jsbsim_model)}       # \"A320\" or \"737\": the JSBSim aircraft for the modes",
        "",
        "# Optional: the real operating limits (not in the seed). Each value may be a number or",
        "# { value = ..., source = \"...\" }; a limit left out is not checked, and said so.",
        "[aircraft.limits]",
    ]
    lim = ac.limits
    for key, (attr, factor, (low, high), meaning) in LIMIT_FIELDS.items():
        value = getattr(lim, attr) / factor if lim is not None else float("nan")
        source = lim.source.get(key, "") if lim is not None else ""
        if math.isfinite(value):
            lines.append(f"{key} = {{ value = {_number(round(value, 9))}, source = {_quote(source)} }}"
                         f"    # {meaning}; plausible {low:g} to {high:g}")
        else:
            lines.append(f"# {key} = {{ value = ..., source = \"...\" }}    # {meaning}; plausible {low:g} to {high:g}")
    return "\n".join(lines) + "\n"


def derived_quantities(aircraft: Aircraft, *, static_margins=(0.2, 1.0)) -> dict:
    """What the model derives from an aircraft's numbers (§7), for ``flightdyn aircraft --check``.

    Returns
    -------
    dict
        ``aspect_ratio``, ``tail_aspect_ratio``, ``cl_w_alpha`` and ``cl_alpha`` (per rad, eqs. (61),
        (64)), ``tail_volume`` (79), ``cm_dphr`` (80), ``cm_alpha`` by static margin (77),
        ``mass_kg`` at k_m 0.1, 0.5 and 1 (8), ``inertia_kgm2`` at k_m 0.5 (15), the reference
        fields given and ``limits_missing``.

    Examples
    --------
    >>> from flightdyn import get_aircraft
    >>> d = derived_quantities(get_aircraft("A320"))
    >>> round(d["cl_w_alpha"], 4), d["mass_kg"]["0.5"]
    (5.0859, 56616.5)
    """
    ac = require_aircraft(aircraft)
    mid = configure(ac, static_margin=static_margins[0], mass_coeff=0.5)
    out = {
        "name": ac.name, "full_name": ac.full_name, "source": ac.source,
        "aspect_ratio": ac.aspect_ratio, "tail_aspect_ratio": ac.tail_aspect_ratio,
        "area_ratio": ac.tail_area / ac.wing_area,
        "cl_w_alpha": float(mid.cl_w_alpha), "cl_t_alpha": float(mid.cl_t_alpha), "cl_alpha": float(mid.cl_alpha),
        "tail_arm_m": float(mid.tail_arm), "tail_volume": float(mid.tail_volume), "cm_dphr": float(mid.cm_dphr),
        "cm_q": float(mid.cm_q),
        "cm_alpha": {f"{ms:g}": float(configure(ac, static_margin=ms, mass_coeff=0.5).cm_alpha) for ms in static_margins},
        "mass_kg": {f"{km:g}": float(configure(ac, static_margin=0.2, mass_coeff=km).mass) for km in (0.1, 0.5, 1.0)},
        "inertia_kgm2": float(mid.inertia),
        "openap_type": ac.openap_type or None, "jsbsim_model": ac.jsbsim_model or None,
        "limits_missing": list(LIMIT_FIELDS) if ac.limits is None else ac.limits.missing(),
    }
    return out

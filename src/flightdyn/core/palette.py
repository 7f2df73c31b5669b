"""The colours of the trim-status and handling-level maps, for the report's figures and the explorer.

One home for them: the report's matplotlib figures read these tuples, the web explorer reads
:func:`palette_record` through ``/api/palette``. The colours are taken from the Okabe–Ito
palette (Okabe & Ito, *Color Universal Design*, 2008; Wong, *Nature Methods* 8, 441, 2011),
designed to stay apart for the red-green colour-blind (deuteranopia, protanopia), and given the
same meaning on both maps: blue is good, yellow is a warning, vermillion is bad, black is
worse or a failure, grey is "no value". ``tests/test_palette.py`` measures, with colorspacious'
CVD simulation, the smallest CAM02-UCS distance between two categories of a map.

Each category also has a hatch pattern (matplotlib's hatch codes), so that a region stays named
in a grey print.
"""

from __future__ import annotations

from flightdyn.core.status import Status

#: The Okabe–Ito colours used here, by their published names.
OKABE_ITO: dict[str, str] = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky blue": "#56B4E9",
    "bluish green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish purple": "#CC79A7",
}
#: The neutral grey of Paul Tol's "bright" scheme, for "no value" (not assessed).
NEUTRAL_GREY = "#BBBBBB"

#: Trim status (SPEC decision 4, plus the trim's own ``idle-limited`` and ``not-converged``) ->
#: colour, in the order of the status codes of :data:`flightdyn.envelope.STATUS_CODES`.
STATUS_COLOURS: dict[str, str] = {
    Status.OK: OKABE_ITO["blue"],
    Status.THRUST_LIMITED: OKABE_ITO["yellow"],
    Status.IDLE_LIMITED: OKABE_ITO["sky blue"],
    Status.NO_EQUILIBRIUM: OKABE_ITO["vermillion"],
    Status.NOT_CONVERGED: OKABE_ITO["black"],
}
#: Handling level (0 not assessed, 1–3 MIL-F-8785C levels, 4 worse than Level 3) -> colour.
LEVEL_COLOURS: dict[int, str] = {
    0: NEUTRAL_GREY,
    1: OKABE_ITO["blue"],
    2: OKABE_ITO["yellow"],
    3: OKABE_ITO["vermillion"],
    4: OKABE_ITO["black"],
}
#: Hatch patterns (matplotlib codes) beside the colours, by status and by level.
STATUS_HATCHES: dict[str, str] = {
    Status.OK: "",
    Status.THRUST_LIMITED: "//",
    Status.IDLE_LIMITED: "..",
    Status.NO_EQUILIBRIUM: "xx",
    Status.NOT_CONVERGED: "--",
}
LEVEL_HATCHES: dict[int, str] = {0: "..", 1: "", 2: "//", 3: "xx", 4: "--"}


def relative_luminance(colour: str) -> float:
    """WCAG 2 relative luminance of a ``#RRGGBB`` colour, 0 (black) to 1 (white).

    >>> relative_luminance("#FFFFFF"), relative_luminance("#000000")
    (1.0, 0.0)
    """
    channels = [int(colour[i:i + 2], 16) / 255 for i in (1, 3, 5)]
    r, g, b = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in channels]
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def readable_text_colour(background: str) -> str:
    """Black or white, whichever has the higher WCAG contrast ratio on ``background``.

    >>> readable_text_colour(OKABE_ITO["yellow"]), readable_text_colour(OKABE_ITO["black"])
    ('#000000', '#FFFFFF')
    """
    lum = relative_luminance(background)
    return "#000000" if (lum + 0.05) / 0.05 >= 1.05 / (lum + 0.05) else "#FFFFFF"


def status_colours() -> tuple[str, ...]:
    """The status colours in the order of the status codes (ok, thrust-limited, idle-limited, …).

    Returns
    -------
    tuple of str
        Hex colours ``#RRGGBB``.

    Examples
    --------
    >>> status_colours()[0]
    '#0072B2'
    """
    return tuple(STATUS_COLOURS.values())


def level_colours() -> tuple[str, ...]:
    """The level colours for levels 0 (not assessed) to 4 (worse than Level 3).

    Returns
    -------
    tuple of str
        Hex colours ``#RRGGBB``, index = level.

    Examples
    --------
    >>> level_colours()[1], level_colours()[3]
    ('#0072B2', '#D55E00')
    """
    return tuple(LEVEL_COLOURS[k] for k in sorted(LEVEL_COLOURS))


def palette_record() -> dict:
    """The palette as a JSON document (served by the explorer's ``/api/palette``).

    Returns
    -------
    dict
        ``{"name", "source", "status": {status: colour}, "level": {"0".."4": colour},
        "status_hatches", "level_hatches"}``.

    Examples
    --------
    >>> palette_record()["level"]["1"]
    '#0072B2'
    """
    return {
        "name": "Okabe-Ito",
        "source": "Okabe & Ito, Color Universal Design (2008); Wong, Nature Methods 8, 441 (2011)",
        "status": dict(STATUS_COLOURS),
        "level": {str(k): v for k, v in LEVEL_COLOURS.items()},
        "status_hatches": dict(STATUS_HATCHES),
        "level_hatches": {str(k): v for k, v in LEVEL_HATCHES.items()},
    }

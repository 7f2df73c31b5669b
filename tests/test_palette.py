"""The status and level colours stay apart for red-green colour-blind readers.

Each colour is passed through colorspacious' simulation of a full deuteranopia and a full
protanopia (Machado, Oliveira & Fernandes 2009, severity 100), then every two categories of a
map are compared in CAM02-UCS (ΔE, where about 1 is a just-noticeable difference). The map's
smallest distance must exceed :data:`MIN_DISTANCE`; the green / yellow / red maps the explorer
had before reach 7–14 and fail.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import flightdyn as fd

from flightdyn.core import palette

colorspacious = pytest.importorskip("colorspacious")

#: Smallest CAM02-UCS distance between two categories of one map under simulated CVD.
MIN_DISTANCE = 20.0
CVD = ("deuteranomaly", "protanomaly")
#: The previous maps' colours (web: status, levels), which this check must reject.
OLD_STATUS = ("#4daf4a", "#e6c200", "#7fb3d5", "#c0392b", "#555555")
OLD_LEVELS = ("#8a96a3", "#4daf4a", "#e6c200", "#f07b3f", "#c0392b")


def _rgb(hex_colour: str) -> np.ndarray:
    h = hex_colour.lstrip("#")
    return np.array([int(h[i:i + 2], 16) for i in (0, 2, 4)]) / 255.0


def min_distance(colours, cvd_type: str | None) -> float:
    """Smallest CAM02-UCS distance between two of ``colours`` as seen with ``cvd_type``."""
    seen = []
    for c in colours:
        rgb = _rgb(c)
        if cvd_type is not None:
            space = {"name": "sRGB1+CVD", "cvd_type": cvd_type, "severity": 100}
            rgb = np.clip(colorspacious.cspace_convert(rgb, space, "sRGB1"), 0.0, 1.0)
        seen.append(colorspacious.cspace_convert(rgb, "sRGB1", "CAM02-UCS"))
    return min(float(np.linalg.norm(a - b)) for a, b in itertools.combinations(seen, 2))


MAPS = {"status": palette.status_colours(), "level": palette.level_colours()}


@pytest.mark.parametrize("cvd_type", CVD)
@pytest.mark.parametrize("name", MAPS)
def test_categories_stay_apart_under_cvd(name, cvd_type):
    d = min_distance(MAPS[name], cvd_type)
    print(f"{name} map, {cvd_type}: smallest CAM02-UCS distance {d:.1f}")
    assert d > MIN_DISTANCE, (name, cvd_type, d)


@pytest.mark.parametrize("cvd_type", CVD)
@pytest.mark.parametrize("colours", [OLD_STATUS, OLD_LEVELS], ids=["old-status", "old-level"])
def test_the_check_rejects_green_yellow_red(colours, cvd_type):
    assert min_distance(colours, cvd_type) < MIN_DISTANCE


def test_simulation_is_not_the_identity():
    """The CVD simulation merges red and green, as a deuteranope sees them."""
    red_green = ("#FF0000", "#00FF00")
    assert min_distance(red_green, "deuteranomaly") < 0.5 * min_distance(red_green, None)


def test_one_home_and_published_colours():
    published = set(palette.OKABE_ITO.values()) | {palette.NEUTRAL_GREY}
    assert set(MAPS["status"]) <= published and set(MAPS["level"]) <= published
    rec = palette.palette_record()
    assert tuple(rec["status"].values()) == palette.status_colours()
    assert tuple(rec["level"][str(k)] for k in range(5)) == palette.level_colours()
    from flightdyn.envelope import STATUS_CODES

    assert list(palette.STATUS_COLOURS) == list(STATUS_CODES)
    hatches = list(palette.STATUS_HATCHES.values())
    assert len(set(hatches)) == len(hatches) and len(set(palette.LEVEL_HATCHES.values())) == 5


def test_report_figures_use_the_palette():
    """The envelope figure of the report colours its status map with the palette."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.colors import to_hex

    from flightdyn.envelope import envelope_maps
    from flightdyn.plotting.envelope import plot_envelope

    ds = envelope_maps(fd.get_aircraft("A320"), altitude=[2000.0, 11000.0], mach=[0.3, 0.7], static_margin=0.2, mass_coeff=1.0)
    fig = plot_envelope(ds)
    ax = fig.axes[0]
    mesh = ax.collections[0]
    used = {to_hex(mesh.cmap(i)).upper() for i in range(mesh.cmap.N)}
    assert used == {c.upper() for c in palette.status_colours()}
    # Each status present, but "ok", is hatched with its own pattern (the legend shows it too).
    present = set(np.unique(ds["status"].values))
    assert "no-equilibrium" in present
    hatched = {p.get_hatch(): p for p in ax.patches if p.get_hatch()}
    assert set(hatched) == {palette.STATUS_HATCHES[s] for s in present if palette.STATUS_HATCHES[s]}
    status_legend = fig.legends[0]  # the statuses' legend, under the figure (the maps fill their panels)
    assert {h.get_hatch() for h in status_legend.get_patches()} >= set(hatched)
    # each status's hatch covers the centres of its cells and of no other (one patch, the union of its cells)
    mach, alt = np.meshgrid(ds.mach.values, ds.altitude.values)
    centres = np.column_stack([mach.ravel(), alt.ravel()])
    for status in present:
        if palette.STATUS_HATCHES[status]:
            inside = hatched[palette.STATUS_HATCHES[status]].get_path().contains_points(centres)
            assert (inside == (ds["status"].values.ravel() == status)).all(), status


def test_badge_text_has_the_higher_contrast_on_every_status_colour():
    """WCAG contrast (L1 + 0.05) / (L2 + 0.05), computed here from the sRGB formula independently."""
    def lum(hex_colour):
        c = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)]) / 255
        c = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
        return float(c @ [0.2126, 0.7152, 0.0722])

    for colour in palette.STATUS_COLOURS.values():
        text = palette.readable_text_colour(colour)
        other = "#FFFFFF" if text == "#000000" else "#000000"
        ratio = lambda a, b: (max(lum(a), lum(b)) + 0.05) / (min(lum(a), lum(b)) + 0.05)  # noqa: E731
        assert ratio(text, colour) >= ratio(other, colour) and ratio(text, colour) >= 4.5, colour

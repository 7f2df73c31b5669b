"""The chart of a Monte-Carlo wind-shear study: histograms of the outcomes, feedback off against on.

The study itself is :func:`flightdyn.simulation.montecarlo.monte_carlo`; this module only draws
it, in the house style of :mod:`flightdyn.plotting.style`.
"""

from __future__ import annotations

import numpy as np

from flightdyn.core.errors import InputError
from flightdyn.plotting.style import COLORS, axes, new_figure, save_figure
from flightdyn.simulation.montecarlo import MonteCarloResult


def monte_carlo_figure(result: MonteCarloResult, *, path=None):
    """Histograms of the Monte-Carlo outcomes, feedback off against on (16:9).

    Four panels: peak α excursion (deg), largest and smallest load factor n_z (1), peak PHR
    excursion (deg); one histogram per feedback mode, on the same bins; the title gives the
    condition, the number of runs and how many left the domain.

    Parameters
    ----------
    result : MonteCarloResult
    path : str or pathlib.Path, optional
        Also save the figure there (the format from the suffix, e.g. ``.png``, ``.svg``).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from flightdyn.simulation.montecarlo import monte_carlo
    >>> mc = monte_carlo(get_aircraft("A320"), altitude=8000, mach=0.7, n_runs=10, seed=2, duration=20.0)
    >>> fig = monte_carlo_figure(mc)
    >>> len(fig.axes), fig.get_size_inches().round(2).tolist()
    (4, [12.8, 7.2])
    """
    if not isinstance(result, MonteCarloResult):
        raise InputError(f"result must be a MonteCarloResult from monte_carlo(), got {type(result).__name__}")
    fig = new_figure()
    grid = axes(fig, 2, 2)
    panels = (
        ("peak_alpha_excursion", np.rad2deg, "peak |Δα| (deg)"),
        ("peak_load_factor", None, "largest load factor n_z (1)"),
        ("min_load_factor", None, "smallest load factor n_z (1)"),
        ("peak_dphr_excursion", np.rad2deg, "peak |Δδ_PHR| (deg)"),
    )
    label = {"off": "feedback off (open loop)", "on": "PHR feedback on"}
    for ax, (name, convert, xlabel) in zip(grid.ravel(), panels):
        series = []
        for mode in result.feedback:
            values = result.data[name].sel(feedback=mode).values[result.data["flown"].sel(feedback=mode).values]
            series.append(convert(values) if convert is not None else values)
        finite = np.concatenate([s[np.isfinite(s)] for s in series]) if series else np.empty(0)
        if finite.size:
            low, high = float(finite.min()), float(finite.max())
            pad = 0.05 * (high - low) + 1e-9 * max(1.0, abs(high))
            bins = np.linspace(low - pad, high + pad, 31)
            for k, (mode, values) in enumerate(zip(result.feedback, series)):
                counts = result.counts(mode)
                text = f"{label[mode]}: {counts['flown']} runs, {counts['left_domain']} left the domain"
                shown = values[np.isfinite(values)]
                ax.hist(shown, bins=bins, histtype="stepfilled", alpha=0.3, color=COLORS[k])
                ax.hist(shown, bins=bins, histtype="step", linewidth=2.0, color=COLORS[k],
                        label=text if ax is grid[0, 0] else None)
        else:
            ax.text(0.5, 0.5, "no run flown", ha="center", va="center", transform=ax.transAxes)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("runs")
    if any(grid[0, 0].get_legend_handles_labels()):
        fig.legend(loc="outside lower center", ncols=len(result.feedback), frameon=False)
    fig.suptitle(f"Monte-Carlo wind shear: {result.aircraft}, {result.altitude:g} m, Mach {result.mach:g}, "
                 f"{result.n_runs} runs (seed {result.seed}), {result.duration:g} s\n"
                 f"W_h {result.distributions['w_h']} m/s, k_m {result.distributions['mass_coeff']}, "
                 f"m_s {result.distributions['static_margin']}; {result.n_runs - result.n_trimmed} without "
                 "equilibrium (not flown)", fontsize=14)
    if path is not None:
        save_figure(fig, path)
    return fig


__all__ = ["monte_carlo_figure"]

"""The charts of session 3 (seed 000 §6, the longitudinal response), each a function of its study's result.

As in :mod:`flightdyn.plotting.session1`: a chart reads ``study.data`` (the runs, one per ``model``),
``study.numbers``, ``study.subject`` and ``study.heading(lang)``, computes nothing, and has the
signature of a study's plotter, ``(study, fig, lang, ax=None)``.
"""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import locale, message, text
from flightdyn.plotting.style import COLORS, axes, label_axes, literal, loading_title

#: The four panels of a wind-shear response: (variable, scale to the unit shown, label).
RESPONSE_PANELS = (("V_a", 1.0, "va_mps"), ("alpha", 180 / np.pi, "alpha_deg"), ("theta", 180 / np.pi, "theta_deg"),
                   ("q", 180 / np.pi, "q_degps"))


def _title(study, lang: str) -> str:
    return f"{literal(study.subject)} — {study.heading(lang)}"


def _runs(study):
    """The runs of ``study.data``, one per ``model``, in its order."""
    return [study.data.sel(model=name) for name in study.data.model.values]


def _model_label(model: str, lang: str) -> str:
    """The legend of a run: ``non-linear``, ``linear A4``, ``linear A5``."""
    if model == "non-linear":
        return text("nonlinear", lang)
    return {"linear A4": f"{text('linear', lang)} A4", "linear A5": f"{text('linear', lang)} A5 (+h_G)"}[model]


def _responses(study, fig, lang: str, ax, title: str, styles=("-", "--", ":")):
    grid = axes(fig, 2, 2, ax=ax, sharex=True) if ax is None else axes(fig, 2, 2, ax=ax)
    runs = _runs(study)
    for k, (name, scale, label) in enumerate(RESPONSE_PANELS):
        a = grid[k // 2, k % 2]
        for j, run in enumerate(runs):
            a.plot(run.time, run[name].values * scale, ls=styles[j % len(styles)], color=COLORS[j],
                   label=_model_label(str(run.model.values), lang))
        a.set_ylabel(text(label, lang))
        if k // 2 == 1:
            a.set_xlabel(text("time_s", lang))
    handles, names = grid[0, 0].get_legend_handles_labels()  # one legend for the four panels, under them
    fig.legend(handles, names, loc="outside lower center", ncol=len(names), fontsize=12)
    fig.suptitle(title)


def phugoid_response_chart(study, fig, lang: str, ax=None):
    """Q1: the 240 s wind-shear response, non-linear and linear (A4, A5), with the phugoid's periods."""
    n = study.numbers
    _responses(study, fig, lang, ax, f"{_title(study, lang)}\n"
               + message("labels.phugoid_periods", lang, a4=n["period_a4_s"], a5=n["period_a5_s"],
                         simulated=n["period_sim_s"]))


def short_period_response_chart(study, fig, lang: str, ax=None):
    """Q2: the first 10 s of the wind-shear response, non-linear and linear A4: the short period."""
    _responses(study, fig, lang, ax, _title(study, lang))


def other_trim_chart(study, fig, lang: str, ax=None):
    """Q3: the deviations of the non-linear run from another trim, against the 5-state linear models of its
    own trim and of the first trim, all from the same perturbation, and the first trim's model from its
    own trim's perturbation (``data``: one run per ``model``; ``numbers``: ``point``, the first trim, and
    ``other``)."""
    grid = axes(fig, 2, 2, ax=ax, sharex=True) if ax is None else axes(fig, 2, 2, ax=ax)
    p, o = study.numbers.point, study.numbers.other

    def at(trim):
        return {"altitude": trim["altitude"], "mach": trim["mach"]}

    labels = {"nonlinear": message("labels.nonlinear_at", lang, **at(o)),
              "own_trim": message("labels.linear_a5_of", lang, **at(o)),
              "borrowed": message("labels.linear_a5_of", lang, **at(p)),
              "borrowed_own_start": message("labels.linear_a5_of_own_start", lang, **at(p))}
    styles = {"nonlinear": ("-", COLORS[0], 2.6), "own_trim": ("--", COLORS[2], 2.0), "borrowed": ("-", COLORS[1], 1.6),
              "borrowed_own_start": (":", COLORS[1], 1.6)}
    d = study.data
    for k, (name, scale, label) in enumerate(RESPONSE_PANELS):
        a = grid[k // 2, k % 2]
        for model in d.model.values:
            ls, colour, width = styles[str(model)]
            run = d.sel(model=model)
            a.plot(run.time, run[name].values * scale, ls=ls, color=colour, lw=width, label=labels[str(model)])
        a.set_ylabel("Δ " + text(label, lang))
        if k // 2 == 1:
            a.set_xlabel(text("time_s", lang))
    handles, names = grid[0, 0].get_legend_handles_labels()
    fig.legend(handles, names, loc="outside lower center", ncol=2, fontsize=11)
    fig.suptitle(_title(study, lang))


def modal_form_chart(study, fig, lang: str, ax=None):
    """Q4: the eigenvalues of A4 named by their mode, and the modal form T⁻¹ A4 T written cell by cell
    (``numbers``: ``eigenvalues``, ``blocks``, ``A_modal``)."""
    grid = axes(fig, 1, 2, ax=ax)
    a, b = grid[0, 0], grid[0, 1]
    n = study.numbers
    eig = np.asarray(n["eigenvalues"])
    a.plot(eig.real, eig.imag, "x", ms=12, mew=3, color=COLORS[1])
    for block in n["blocks"]:
        lam = block["eigenvalue"]
        mode, real_root = block["name"].removesuffix(" (real)"), block["name"].endswith(" (real)")
        a.annotate(text(mode.replace(" ", "_"), lang) + (" (λ ∈ ℝ)" if real_root else ""), (lam.real, lam.imag), textcoords="offset points", xytext=(8, 8), fontsize=12)
    a.axvline(0, color="0.3", lw=1)
    label_axes(a, text("real", lang), text("imag", lang), text("eigenvalues_of_a4", lang), legend=False)
    m = np.asarray(n["A_modal"])
    scale = np.max(np.abs(m))
    b.imshow(np.abs(m) / scale, cmap="Blues", vmin=0, vmax=1)
    for i in range(4):
        for j in range(4):
            b.text(j, i, locale(lang).format(m[i, j], ".3g"), ha="center", va="center", fontsize=12)
    b.set_xticks(range(4), [f"z{i + 1}" for i in range(4)])
    b.set_yticks(range(4), [f"z{i + 1}" for i in range(4)])
    b.grid(False)
    b.set_title(text("modal_form_t1_a4_t", lang))
    fig.suptitle(_title(study, lang))


def handling_levels_chart(study, fig, lang: str, ax=None):
    """Q5: the MIL-F-8785C charts of every criterion on the ok points, the short period (damping against CAP,
    and the CAP lines) and the phugoid (its damping), open loop and closed by the PHR feedback where it fails Level 1 (``numbers``:
    ``open_loop_levels``, ``closed_loop_levels``, ``category``, ``ok_points``)."""
    from flightdyn.plotting.handling import cap_chart, phugoid_chart, short_period_chart

    grid = axes(fig, 1, 3, ax=ax)
    n = study.numbers
    before, closed, category = n["open_loop_levels"], n["closed_loop_levels"], n["category"]
    labels = (text("open_loop", lang), text("closed_loop_phr_feedback", lang))
    short_period_chart(before, closed_loop=closed, category=category, labels=labels, ax=grid[0, 0], lang=lang,
                       title=text("short_period_damping_and_cap", lang))
    cap_chart(before, closed_loop=closed, category=category, labels=labels, ax=grid[0, 1], lang=lang,
              title=text("short_period_frequency_cap_lines", lang))
    phugoid_chart(before, closed_loop=closed, labels=labels, ax=grid[0, 2], lang=lang)
    # Three panels side by side: each keeps the legend of its zones under it, the two point sets share one.
    from matplotlib.collections import PathCollection

    for a in grid[0]:
        for label in (a.title, a.xaxis.label, a.yaxis.label):
            label.set_fontsize(12)
        a.tick_params(labelsize=11)
        handles, names = a.get_legend_handles_labels()
        zones = [(h, t) for h, t in zip(handles, names) if not isinstance(h, PathCollection)]
        a.legend(*zip(*zones), fontsize=10, loc="upper center", bbox_to_anchor=(0.5, -0.16), framealpha=0.9)
    points = [(h, t) for h, t in zip(*grid[0, 0].get_legend_handles_labels()) if isinstance(h, PathCollection)]
    fig.legend(*zip(*points), loc="outside lower center", ncol=2, fontsize=11)
    fig.suptitle(f"{_title(study, lang)}\n"
                 + message("labels.handling_chart_subtitle", lang, category=category, n_ok=n["ok_points"]))


def feedback_response_chart(study, fig, lang: str, ax=None):
    """Q5: the wind-shear response in open loop, in closed loop (non-linear) and in closed loop on A4,
    with the stabiliser's deflection (``data``: the three runs; ``numbers.K``: the gains)."""
    grid = axes(fig, 2, 2, ax=ax, sharex=True) if ax is None else axes(fig, 2, 2, ax=ax)
    labels = (text("open_loop", lang), text("closed_loop_non_linear", lang), text("closed_loop_linear_a4", lang))
    panels = (("V_a", 1.0, "va_mps"), ("alpha", 180 / np.pi, "alpha_deg"), ("theta", 180 / np.pi, "theta_deg"),
              ("dphr", 180 / np.pi, "dphr_deg"))
    for i, (name, scale, label) in enumerate(panels):
        a = grid[i // 2, i % 2]
        for j, (run, lab) in enumerate(zip(_runs(study), labels)):
            a.plot(run.time, run[name].values * scale, ls=("-", "-", "--")[j], color=COLORS[j], label=lab)
        a.set_ylabel(text(label, lang))
        if i // 2 == 1:
            a.set_xlabel(text("time_s", lang))
    grid[0, 0].legend(fontsize=12)
    loc = locale(lang)
    gains = loc.join(loc.format(v, ".4g") for v in study.numbers.K)
    fig.suptitle(f"{_title(study, lang)}\nK = [{gains}]")


def robustness_chart(study, fig, lang: str, ax=None):
    """Q6: the closed-loop level on the 5-state model over the grid, one gain (above) and the gain schedule
    (below), one column per loading; A4's level written where it differs, × where the trim's δ_PHRe is
    beyond the stabiliser's travel (``data``: ``level_<gains>_<model>``, ``status``, ``trim_outside_phr_travel``)."""
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from flightdyn.core.palette import LEVEL_COLOURS
    from flightdyn.core.status import Status

    d = study.data
    combos = [(ms, km) for ms in d.static_margin.values for km in d.mass_coeff.values]
    grid = axes(fig, 2, len(combos), ax=ax, sharex=True, sharey=True) if ax is None else axes(fig, 2, len(combos), ax=ax)
    cmap = ListedColormap([LEVEL_COLOURS[k] for k in range(5)])
    norm = BoundaryNorm(np.arange(-0.5, 5.5), cmap.N)
    x, y = d.mach.values, d.altitude.values
    loc = locale(lang)

    def plane(name, ms, km):
        return d[name].sel(static_margin=ms, mass_coeff=km).transpose("altitude", "mach").values

    for r, c in enumerate(("single", "schedule")):
        for j, (ms, km) in enumerate(combos):
            a = grid[r, j]
            l5, l4, st = plane(f"level_{c}_a5", ms, km), plane(f"level_{c}_a4", ms, km), plane("status", ms, km)
            a.pcolormesh(x, y, np.where(st == Status.OK, l5, 0), cmap=cmap, norm=norm, shading="nearest")
            beyond = plane("trim_outside_phr_travel", ms, km)
            jj, ii = np.meshgrid(x, y)
            a.plot(jj[beyond], ii[beyond], "x", color="0.15", ms=6, mew=1.5)
            for ii, alt in enumerate(y):
                for jj, mach in enumerate(x):
                    if st[ii, jj] == Status.OK and l4[ii, jj] != l5[ii, jj]:
                        a.text(mach, alt, loc.punctuate(f"A4: {l4[ii, jj]}"), ha="center", va="center", fontsize=8)
            a.grid(False)
            if r == 0:
                a.set_title(loading_title(ms, km, lang), fontsize=12)
            if r == 1:
                a.set_xlabel(text("mach", lang), fontsize=12)
            if j == 0:
                a.set_ylabel((text("one_gain", lang) if c == "single" else
                              text("gain_schedule", lang)) + "\n" + text("altitude_m", lang), fontsize=12)
            a.tick_params(labelsize=10)
    handles = [Patch(color=cmap(1), label=text("level_1", lang)),
               Patch(color=cmap(2), label=text("level_2", lang)),
               Patch(color=cmap(3), label=text("level_3", lang)),
               Patch(color=cmap(0), label=text("not_ok_no_trim_or_th_1", lang)),
               Line2D([], [], ls="", marker="x", color="0.15", mew=1.5,
                      label=text("trim_phre_beyond_the_a320_ths_travel", lang))]
    fig.legend(handles=handles, loc="outside lower center", ncol=5, fontsize=10)
    # the heading is long (76 characters in French): with a long full name, the name goes on a line of its own
    title = _title(study, lang) if len(study.subject) <= 14 else f"{literal(study.subject)}\n{study.heading(lang)}"
    fig.suptitle(f"{title}\n" + text("closed_loop_level_on_the_5_state", lang))


def failing_point_chart(study, fig, lang: str, ax=None):
    """The PHR feedback at a point that fails Level 1: the wind-shear response in open loop, in closed loop, in
    closed loop with the stabiliser's travel and rate limits, and with the same poles placed through the elevator
    (``data``: the two runs, one per ``model``, and ``limited_*``, ``elevator_*`` on ``time_limited``;
    ``numbers``: ``point``, ``K``, ``rate_limit_deg_s``). The last panel is the moving surface's deflection from
    its trim: Δδ_PHR, or δ_el for the elevator loop (its trim 0)."""
    d, n = study.data, study.numbers
    names = ("V_a", "alpha", "theta", "dphr")
    runs = [(run.time, {k: run[k].values for k in names}) for run in _runs(study)]
    for prefix in ("limited", "elevator"):
        runs.append((d.time_limited.values, {k: d[f"{prefix}_{k}"].values for k in names}))
    trim_dphr = float(runs[0][1]["dphr"][0])
    labels = (text("open_loop", lang), text("closed_loop", lang),
              message("labels.closed_loop_phr_rate", lang, rate_deg=n["rate_limit_deg_s"]),
              text("closed_loop_elevator", lang))
    grid = axes(fig, 2, 2, ax=ax, sharex=True) if ax is None else axes(fig, 2, 2, ax=ax)
    panels = (("V_a", 1.0, "va_mps"), ("alpha", 180 / np.pi, "alpha_deg"), ("theta", 180 / np.pi, "theta_deg"),
              ("dphr", 180 / np.pi, "surface_deflection_deg"))
    for i, (name, scale, label) in enumerate(panels):
        a = grid[i // 2, i % 2]
        for j, ((t, y), lab) in enumerate(zip(runs, labels)):
            values = y[name] - (trim_dphr if name == "dphr" and j < 3 else 0.0)
            a.plot(t, values * scale, ls=("-", "-", "--", ":")[j], color=COLORS[j], label=lab)
        a.set_ylabel(text(label, lang))
        a.ticklabel_format(axis="y", useOffset=False)
        if i // 2 == 1:
            a.set_xlabel(text("time_s", lang))
    handles, legend_names = grid[0, 0].get_legend_handles_labels()
    fig.legend(handles, legend_names, loc="outside lower center", ncol=2, fontsize=11)
    p, loc = n["point"], locale(lang)
    gains = loc.join(loc.format(v, ".4g") for v in n["K"])
    fig.suptitle(f"{_title(study, lang)}\n"
                 f"{loc.number(p['altitude'], 0)} m, M {loc.shortest(p['mach'])}, m_s {loc.shortest(p['static_margin'])}, "
                 f"k_m {loc.shortest(p['mass_coeff'])} ; "
                 f"K = [{gains}]")


#: The phasor diagram's arrows: the state, its label (message ``labels.phasor_<state>``) and its colour.
PHASOR_STATES = (("V_a", "phasor_v_a"), ("alpha", "phasor_alpha"), ("theta", "phasor_theta"), ("q", "phasor_q"))


def phasor_panel(ax, states: dict, lang: str, *, arrow_lw: float = 2.5, values: bool = True) -> None:
    """One mode's phasor (Argand) diagram on ``ax``: an arrow per state of :data:`PHASOR_STATES` from its
    ``magnitude`` and ``phase_deg`` (``states``: one mode of :meth:`ModeShapes.to_record`), on square axes
    reaching 1.15 times the longest; each arrow's legend entry says its magnitude and phase if ``values``."""
    reach = max(states[name]["magnitude"] for name, _ in PHASOR_STATES)
    for k, (name, label) in enumerate(PHASOR_STATES):
        z = states[name]["magnitude"] * np.exp(1j * np.deg2rad(states[name]["phase_deg"]))
        ax.annotate("", (z.real, z.imag), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color=COLORS[k], lw=arrow_lw))
        entry = (message(f"labels.{label}", lang, magnitude=locale(lang).significant(states[name]["magnitude"], 2),
                         phase=locale(lang).number(states[name]["phase_deg"], 0)) if values else text(f"{label}_name", lang))
        ax.plot([], [], color=COLORS[k], lw=arrow_lw, label=entry)
    lim = 1.15 * reach
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.axvline(0, color="0.5", lw=0.8)


def mode_shapes_chart(study, fig, lang: str, ax=None):
    """Q4, the shapes: one phasor (Argand) diagram per oscillatory mode of A4, an arrow per state of its
    normalised eigenvector on one dimensionless scale, V_a/V_e, α, θ = 1 at phase 0, q c̄/(2 V_e)
    (``numbers.shapes``: per mode, per state, ``magnitude`` and ``phase_deg``; ``numbers.periods``)."""
    grid = axes(fig, 1, 2, ax=ax)
    shapes, periods = study.numbers.shapes, study.numbers.periods
    for a, mode in zip(grid[0, :], ("phugoid", "short_period")):
        phasor_panel(a, shapes[mode]["states"], lang)
        title = message("labels.phasor_title", lang, mode=text(mode, lang), period=locale(lang).number(periods[mode], 1))
        label_axes(a, text("phasor_re", lang), text("phasor_im", lang), title,
                   loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1, fontsize=11)
    fig.suptitle(_title(study, lang))


#: The smallest modal coordinate :func:`modes_alone_chart` shows (relative): below it, round-off.
ROUND_OFF_FLOOR = 1e-6
#: The modal coordinates drawn by :func:`modes_alone_chart`: the mode, its label and its colour.
MODE_COLOURS = (("phugoid", "phugoid", COLORS[0]), ("short_period", "short_period", COLORS[1]),
                ("altitude", "altitude_mode", COLORS[2]))


def modes_alone_chart(study, fig, lang: str, ax=None):
    """Q4, each mode alone: the modal coordinates |c(t)| of the non-linear runs started in the pure phugoid and in
    the pure short period (relative to ε), and of Q1's wind shear (relative to its Δα), on a log scale
    (``numbers.series``: per run, ``time_s`` and one array per mode)."""
    grid = axes(fig, 1, 3, ax=ax)
    series = study.numbers.series
    for a, run in zip(grid[0, :], ("phugoid", "short_period", "wind_shear")):
        data = series[run]
        for mode, label, colour in MODE_COLOURS:
            values = np.asarray(data[mode])
            a.plot(data["time_s"], np.where(values > 0, values, np.nan), color=colour, label=text(label, lang))
        a.set_yscale("log")
        a.set_ylim(bottom=ROUND_OFF_FLOOR)  # below: the round-off of a coordinate that starts at 0
        title = text(f"alone_{run}", lang)
        label_axes(a, text("time_s", lang), text("modal_coordinate", lang) if run != "wind_shear"
                   else text("modal_coordinate_shear", lang), title, fontsize=10)
    fig.suptitle(_title(study, lang))

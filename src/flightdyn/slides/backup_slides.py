"""The three backup slides, one per session, kept for the jury's questions: a small table of the
numbers a question needs (session 3: the phasors of its two modes), and in the notes two or three likely
questions with short answers."""

from __future__ import annotations

import numpy as np

from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import g, num, pct, period, say, text_slide
from flightdyn.core.status import Status


def session1(F, lang):
    """Session 1: why q = 0, why the stall does not move with the PHR, what m_s < 0 does."""
    cm = F.numbers("s1q3").cm_alpha_per_rad
    sl = F.numbers("s1q4").slope["Vt x1"]
    stall = F.numbers("s1q2").stall_alpha_deg
    v = dict(stall=num(stall, 1, lang), get_0_1_nan=num(cm.get('-0.1', np.nan), 3, lang))
    rows = tuple((g(float(ms), lang), num(v, 3, lang), num(sl.get(f"ms {ms}", np.nan), 3, lang)) for ms, v in cm.items())
    table = Table(("m_s", "C_mα (1/rad)", "dδ_PHRe/dα_e"), rows)
    return text_slide("backup", "backup_slides.session1", lang, v, table=table)


def session2(F, lang):
    """Session 2: why some points have no equilibrium, how the trim is checked, the small-α error."""
    c = F.summary["trim_counts"]
    ct = F.summary["chosen_trim"]
    err = F.numbers("s2q3").max_errors
    v = dict(ct_residual=ct['residual'], c_no_equilibrium=c['no-equilibrium'],
             ct_max_trimmed_lift_ratio=num(1 / ct['max_trimmed_lift_ratio'], 2, lang),
             h_G_drift_s2q4=num(F.numbers('s2q4')['drift']['h_G'] * 1e9, 1, lang),
             err_alpha=num(np.rad2deg(err['alpha']), 2, lang), err_dth_rel=pct(err['dth_rel'], 1, lang),
             solved=F.numbers("s2q3").solved_points, ok=F.numbers("s2q3").ok_points)
    title = say("backup_slides.session2.title", lang, **v).replace("e-", "e−")
    words = {Status.OK: say("figures.status.ok", lang), Status.THRUST_LIMITED: say("words.thrust_limited", lang), Status.NO_EQUILIBRIUM: say("words.no_equilibrium", lang),
             Status.IDLE_LIMITED: say("backup_slides.session2.idle_limited", lang), Status.NOT_CONVERGED: say("words.not_converged", lang)}
    table = Table((say("backup_slides.session2.trim_status", lang), say("backup_slides.session2.points", lang)),
                  tuple((words.get(k, k), str(v)) for k, v in c.items()))
    notes = say("backup_slides.session2.notes", lang, **v).replace("e-", "e−")
    return Slide("backup", title, notes, table=table)


def session3(F, lang):
    """Session 3: what each mode moves (the phasors of A4's phugoid and short period, the report's S3Q4), the
    phugoid of A4, the static margin and the short period, the residual mode."""
    from flightdyn.plotting.slides import phasors

    p = F.summary["phugoid"]
    lan = F.numbers("s3q1").lanchester_s
    trend = {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5").trends}
    w, z = trend[("static_margin", "ω_sp")], trend[("static_margin", "ζ_sp")]
    shapes = F.studies["s3q4b"]
    ph, sp = (shapes.numbers.shapes[mode]["states"] for mode in ("phugoid", "short_period"))
    v = dict(p_period_a4_s=period(p["period_a4_s"], lang), p_period_a5_s=period(p["period_a5_s"], lang),
             p_period_sim_s=period(p["period_sim_s"], lang), lanchester=num(lan, 1, lang),
             sp_period=period(shapes.numbers.periods["short_period"], lang), w=num(w, 2, lang), z=num(z, 2, lang),
             ph_v=num(ph["V_a"]["magnitude"], 2, lang), ph_v_phase=num(ph["V_a"]["phase_deg"], 0, lang),
             ph_alpha=num(ph["alpha"]["magnitude"], 2, lang), sp_alpha=num(sp["alpha"]["magnitude"], 2, lang),
             sp_alpha_phase=num(sp["alpha"]["phase_deg"], 0, lang), sp_v=num(sp["V_a"]["magnitude"], 3, lang))
    caption = say("backup_slides.session3.caption", lang, **v)
    return text_slide("backup", "backup_slides.session3", lang, v, figure=lambda lang: phasors(shapes, lang, caption))


def backups(F, lang) -> list[Slide]:
    """The three backup slides."""
    return [session1(F, lang), session2(F, lang), session3(F, lang)]

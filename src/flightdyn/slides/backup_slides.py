"""The three backup slides, one per session, kept for the jury's questions: a small table of the
numbers a question needs, and in the notes two or three likely questions with short answers."""

from __future__ import annotations

import numpy as np

from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import g, num, pct, tr, unit
from flightdyn.core.status import Status


def session1(F, lang):
    """Session 1: why q = 0, why the stall does not move with the PHR, what m_s < 0 does."""
    t = tr(lang)
    cm = F.numbers("s1q3")["cm_alpha_per_rad"]
    sl = F.numbers("s1q4")["slope"]["Vt x1"]
    stall = F.numbers("s1q2")["stall_alpha_deg"]
    title = t("Backup, session 1: with q = 0 the static margin alone sets the slopes of C_m and δ_PHRe",
              "Annexe, séance 1 : avec q = 0, la marge statique fixe seule les pentes de C_m et de δ_PHRe")
    rows = tuple((g(float(ms), lang), num(v, 3, lang), num(sl.get(f"ms {ms}", np.nan), 3, lang)) for ms, v in cm.items())
    table = Table(("m_s", "C_mα (1/rad)", "dδ_PHRe/dα_e"), rows)
    notes = t(
        f"Q: Why q = 0 in session 1? A: Session 1 studies the static coefficients, for a steady straight flight; the pitch "
        f"rate terms belong to the dynamics of session 3, and with q = 0 the coefficients no longer depend on the speed. "
        f"Q: Why does the stall angle not depend on the PHR? A: In equation 59 the stall term depends on the angle of "
        f"attack only; the PHR adds C_L delta times delta, a shift of the whole curve, so the maximum stays at "
        f"{num(stall, 1, lang)} degrees. Q: What happens with a negative static margin? A: C_m alpha becomes positive "
        f"({num(cm.get('-0.1', np.nan), 3, lang)} per radian at m_s = −0.1): a disturbance in angle of attack is amplified, "
        f"the aircraft is statically unstable, and the trim deflection slope reverses.",
        f"Q : Pourquoi q = 0 en séance 1 ? R : La séance 1 étudie les coefficients statiques, en vol rectiligne établi ; les "
        f"termes en vitesse de tangage relèvent de la dynamique de la séance 3, et avec q = 0 les coefficients ne dépendent "
        f"plus de la vitesse. Q : Pourquoi l'incidence de décrochage ne dépend-elle pas du PHR ? R : Dans l'équation 59 le "
        f"terme de décrochage ne dépend que de l'incidence ; le PHR ajoute C_L delta fois delta, une translation de toute la "
        f"courbe, donc le maximum reste à {num(stall, 1, lang)} degrés. Q : Que se passe-t-il avec une marge statique "
        f"négative ? R : C_m alpha devient positif ({num(cm.get('-0.1', np.nan), 3, lang)} par radian à m_s = −0,1) : une "
        f"perturbation d'incidence est amplifiée, l'avion est statiquement instable, et la pente du braquage d'équilibre "
        f"s'inverse.")
    return Slide("backup", title, notes, table=table)


def session2(F, lang):
    """Session 2: why some points have no equilibrium, how the trim is checked, the small-α error."""
    t = tr(lang)
    c = F.summary["trim_counts"]
    ct = F.summary["chosen_trim"]
    err = F.numbers("s2q3")["max_errors"]
    title = t(f"Backup, session 2: the trim is exact to {ct['residual']:.0e}, and {c['no-equilibrium']} grid points have none",
              f"Annexe, séance 2 : le trim est exact à {ct['residual']:.0e} près, et {c['no-equilibrium']} points de la grille n'en ont pas"
              ).replace("e-", "e−")
    words = {Status.THRUST_LIMITED: t("thrust-limited", "poussée insuffisante"), Status.NO_EQUILIBRIUM: t("no equilibrium", "sans équilibre"),
             Status.IDLE_LIMITED: t("idle-limited", "ralenti insuffisant"), Status.NOT_CONVERGED: t("not converged", "non convergé")}
    table = Table((t("trim status", "statut du trim"), t("points", "points")),
                  tuple((words.get(k, k), str(v)) for k, v in c.items()))
    notes = t(
        f"Q: Why do {c['no-equilibrium']} points have no equilibrium? A: Level flight needs C_L = m g over q bar S; at low "
        f"speed, high altitude and high mass this exceeds the maximum of the trimmed lift curve, about "
        f"{num(1 / ct['max_trimmed_lift_ratio'], 2, lang)} of it at our point, so no angle of attack can hold the aircraft. "
        f"Q: How do you know the trim is right? A: The residual of the equations is {ct['residual']:.0e}, and the non-linear "
        f"model released there drifts by {num(F.numbers('s2q4')['drift']['h_G'] * 1e9, 1, lang)} nanometres in 100 seconds. "
        f"Q: How good is the small-angle method? A: Within {num(np.rad2deg(err['alpha']), 2, lang)} degrees of angle of "
        f"attack and {pct(err['dth_rel'], 1, lang)} of throttle on every ordinary point; it neglects F sin alpha.",
        f"Q : Pourquoi {c['no-equilibrium']} points n'ont-ils aucun équilibre ? R : Le palier demande C_L = m g sur q barre S ; "
        f"à basse vitesse, haute altitude et forte masse, cela dépasse le maximum de la portance équilibrée, dont notre "
        f"point n'utilise que {num(1 / ct['max_trimmed_lift_ratio'], 2, lang)} : aucune incidence ne peut alors tenir "
        f"l'avion. Q : Comment savez-vous que le trim est juste ? R : Le résidu des équations vaut {ct['residual']:.0e}, et "
        f"le modèle non linéaire lâché là dérive de {num(F.numbers('s2q4')['drift']['h_G'] * 1e9, 1, lang)} nanomètres en "
        f"100 secondes. Q : Que vaut la méthode « α petit » ? R : Elle reste à {num(np.rad2deg(err['alpha']), 2, lang)} "
        f"degré d'incidence et {pct(err['dth_rel'], 1, lang)} de manette sur tous les points ordinaires ; elle néglige "
        f"F sinus alpha.").replace("e-", "e−")
    return Slide("backup", title, notes, table=table)


def session3(F, lang):
    """Session 3: the phugoid of A4, the static margin and the short period, the residual mode."""
    t = tr(lang)
    p = F.summary["phugoid"]
    lan = F.numbers("s3q1")["lanchester_s"]
    trend = {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5")["trends"]}
    w, z = trend[("static_margin", "ω_sp")], trend[("static_margin", "ζ_sp")]
    title = t(f"Backup, session 3: A4 misses the density gradient, hence its {unit(p['period_a4_s'], 0, 's', lang)} phugoid",
              f"Annexe, séance 3 : A4 ignore le gradient de densité, d'où sa phugoïde de {unit(p['period_a4_s'], 0, 's', lang)}")
    table = Table((t("phugoid period from", "période de la phugoïde par"), t("period (s)", "période (s)")),
                  ((t("A4 eigenvalues", "valeurs propres de A4"), num(p["period_a4_s"], 1, lang)),
                   (t("A5 eigenvalues (with h)", "valeurs propres de A5 (avec h)"), num(p["period_a5_s"], 1, lang)),
                   (t("non-linear simulation", "simulation non linéaire"), num(p["period_sim_s"], 1, lang)),
                   ("Lanchester π√2 V/g", num(lan, 1, lang))))
    notes = t(
        f"Q: Why is the phugoid period of A4 longer than the simulation's? A: A4 drops the altitude, so the lift does not "
        f"change with the density as the aircraft climbs and dives; that gradient stiffens the phugoid. With the altitude "
        f"kept, A5 gives {num(p['period_a5_s'], 1, lang)} seconds, against {num(p['period_sim_s'], 1, lang)} measured. "
        f"Q: What does the static margin do to the short period? A: From m_s 0.2 to 1 its frequency is multiplied by "
        f"{num(w, 2, lang)} on average, since omega squared goes with minus C_m alpha, but its damping by {num(z, 2, lang)}: "
        f"the aircraft becomes stiffer and less damped. Q: Why does some airspeed error remain with the feedback? A: A slow "
        f"real altitude mode is left, which a law on the four states of A4 cannot move.",
        f"Q : Pourquoi la période de la phugoïde de A4 est-elle plus longue que celle de la simulation ? R : A4 néglige "
        f"l'altitude, donc la portance ne varie pas avec la densité quand l'avion monte et descend ; ce gradient raidit la "
        f"phugoïde. En gardant l'altitude, A5 donne {num(p['period_a5_s'], 1, lang)} secondes, contre "
        f"{num(p['period_sim_s'], 1, lang)} mesurées. Q : Que fait la marge statique à l'oscillation d'incidence ? R : De "
        f"m_s 0,2 à 1, sa pulsation est multipliée par {num(w, 2, lang)} en moyenne, car oméga carré suit moins C_m alpha, "
        f"mais son amortissement par {num(z, 2, lang)} : l'avion devient plus raide et moins amorti. Q : Pourquoi reste-t-il "
        f"un écart de vitesse avec le retour d'état ? R : Il reste un mode réel lent d'altitude, qu'une loi sur les quatre "
        f"états de A4 ne peut pas déplacer.")
    return Slide("backup", title, notes, table=table)


def backups(F, lang) -> list[Slide]:
    """The three backup slides."""
    return [session1(F, lang), session2(F, lang), session3(F, lang)]

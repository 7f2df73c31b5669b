"""The fleet storyline: the six aircraft of the seed's table on the same axes.

Every function takes the list of the six aircraft's Facts (the team's aircraft first) and a
language; the numbers are the studies' numbers of each aircraft.
"""

from __future__ import annotations

import numpy as np

from flightdyn.slides import figures
from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import g, le, num, pct, tr, unit
from flightdyn.core.status import Status


def _names(fleet):
    return [f.aircraft.name for f in fleet]


def _extremes(fleet, value):
    """(name, value) of the lowest and of the highest ``value(F)``."""
    values = [value(f) for f in fleet]
    lo, hi = int(np.argmin(values)), int(np.argmax(values))
    return (fleet[lo].aircraft.name, values[lo]), (fleet[hi].aircraft.name, values[hi])


def _span(values, lang):
    """A range of fractions as text, ``(en, fr)``: "12% to 14%", or "13.1% (all)" when they agree."""
    lo, hi = pct(min(values), 1, lang), pct(max(values), 1, lang)
    if lo == hi:
        return f"{lo} each", f"de {lo} chacun"
    return f"{lo} to {hi}", f"de {lo} à {hi}"


def thrust(fleet, lang):
    """Session 1 Q1 across the fleet: maximum thrust at 3000 m and 10000 m, M 0.4."""
    t = tr(lang)
    at = lambda f, h: f.numbers("s1q1")["max_thrust_n"][h]["M0.40"] / 1e3  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: at(f, "3000m"))
    ratio = fleet[0].numbers("s1q1")["altitude_ratio"]
    title = t(f"The {hi_n} has the most thrust, {unit(hi_v, 0, 'kN', lang)} at 3000 m, the {lo_n} the least, {unit(lo_v, 0, 'kN', lang)}",
              f"{le(hi_n, True)} a le plus de poussée, {unit(hi_v, 0, 'kN', lang)} à 3000 m, {le(lo_n)} le moins, {unit(lo_v, 0, 'kN', lang)}")
    bullets = (t("Mach 0.4, full throttle, eq. (24)", "Mach 0,4, plein gaz, éq. (24)"),
               t(f"Every aircraft × {num(ratio, 2, lang)} from 3000 to 10000 m", f"Tous × {num(ratio, 2, lang)} de 3000 à 10000 m"),
               t("Same law, only F0 differs", "Même loi, seul F0 change"))
    notes = t(
        f"We compare the six aircraft of the seed's table, one per team, with exactly the same code and the same grid. "
        f"First the engines. Equation 24 gives the maximum thrust as the static thrust F0 times a density factor and a Mach "
        f"factor that are the same for every aircraft. So the ranking is the ranking of F0: at 3000 metres and Mach 0.4, "
        f"the {hi_n} has {num(hi_v, 0, lang)} kilonewtons, the {lo_n} only {num(lo_v, 0, lang)}. The shape of the law is "
        f"shared: from 3000 to 10000 metres every aircraft keeps the same fraction of its thrust, "
        f"{num(ratio, 2, lang)}, the density ratio to the power 0.6. What makes the aircraft differ in performance is "
        f"therefore thrust divided by weight and by drag, which we see next. Keep in mind that thrust is what limits the "
        f"fast end of the envelope and the steepest turns at the end of this talk.",
        f"Nous comparons les six avions du tableau du sujet, un par équipe, avec exactement le même code et la même grille. "
        f"D'abord les moteurs. L'équation 24 donne la poussée maximale comme la poussée statique F0 fois un facteur de "
        f"densité et un facteur de Mach identiques pour tous les avions. Le classement est donc celui de F0 : à 3000 mètres "
        f"et Mach 0,4, {le(hi_n)} dispose de {num(hi_v, 0, lang)} kilonewtons, {le(lo_n)} de seulement {num(lo_v, 0, lang)}. "
        f"La forme de la loi est commune : de 3000 à 10000 mètres, chaque avion garde la même fraction de sa poussée, "
        f"{num(ratio, 2, lang)}, le rapport des densités à la puissance 0,6. Ce qui distingue les performances, c'est donc "
        f"la poussée rapportée au poids et à la traînée, que nous voyons ensuite. Retenez que la poussée limite le haut de "
        f"la plage de vitesse et les virages les plus serrés, à la fin de l'exposé.")
    series = {"3000 m": [at(f, "3000m") for f in fleet], "10000 m": [at(f, "10000m") for f in fleet]}
    return Slide("content", title, notes, bullets,
                 figure=lambda lang: figures.bars(_names(fleet), series, lang, ylabel=tr(lang)("F_max (kN), M 0.4", "F_max (kN), M 0,4")))


def stall(fleet, lang):
    """Session 1 Q2 across the fleet: lift slope, stall angle and maximum lift."""
    t = tr(lang)
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: f.numbers("s1q2")["stall_alpha_deg"])
    (slo_n, slo_v), (shi_n, shi_v) = _extremes(fleet, lambda f: f.numbers("s1q2")["cl_alpha_per_rad"])
    title = t(f"Stall angles differ by only {num(hi_v - lo_v, 1, lang)}°: a higher lift slope stalls earlier",
              f"Les incidences de décrochage ne diffèrent que de {num(hi_v - lo_v, 1, lang)}° : plus de pente, décrochage plus tôt")
    rows = tuple((f.aircraft.name, num(f.numbers("s1q2")["cl_alpha_per_rad"], 2, lang),
                  num(f.numbers("s1q2")["stall_alpha_deg"], 1, lang) + "°") for f in fleet)
    table = Table((t("aircraft", "avion"), "C_Lα (1/rad)", "α_stall"), rows)
    bullets = (t(f"Lift slope from {num(slo_v, 2, lang)} ({slo_n}) to {num(shi_v, 2, lang)} /rad ({shi_n})",
                 f"Pente de {num(slo_v, 2, lang)} ({slo_n}) à {num(shi_v, 2, lang)} /rad ({shi_n})"),
               t(f"Stall from {num(lo_v, 1, lang)}° ({lo_n}) to {num(hi_v, 1, lang)}° ({hi_n})",
                 f"Décrochage de {num(lo_v, 1, lang)}° ({lo_n}) à {num(hi_v, 1, lang)}° ({hi_n})"),
               t("Set by the aspect ratio through C_Lα", "Fixé par l'allongement via C_Lα"))
    notes = t(
        f"The lift curves are close. The slope C_L alpha comes from the aspect ratio of each wing, from "
        f"{num(slo_v, 2, lang)} per radian for the {slo_n} to {num(shi_v, 2, lang)} for the {shi_n}. The stall term of equation "
        f"59 is the same function for everyone, so the stall occurs where the slope of that term equals the lift slope: a "
        f"steeper wing reaches it sooner. This is why the stall angles only span {num(hi_v - lo_v, 1, lang)} degrees, from "
        f"{num(lo_v, 1, lang)} for the {lo_n} to {num(hi_v, 1, lang)} for the {hi_n}. For the jury this is a useful check of "
        f"the model rather than a real difference between airliners: real stall angles depend on high-lift devices and "
        f"wing sections that the course model does not contain. What will separate the aircraft more is the tail, through "
        f"the trimmed polar and the modes, on the next slides. The table lists the six values.",
        f"Les courbes de portance sont proches. La pente C_L alpha vient de l'allongement de chaque aile, de "
        f"{num(slo_v, 2, lang)} par radian pour {le(slo_n)} à {num(shi_v, 2, lang)} pour {le(shi_n)}. Le terme de décrochage de "
        f"l'équation 59 est la même fonction pour tous : le décrochage se produit là où la pente de ce terme égale la pente "
        f"de portance, et une aile plus raide l'atteint plus tôt. C'est pourquoi les incidences de décrochage ne couvrent "
        f"que {num(hi_v - lo_v, 1, lang)} degré, de {num(lo_v, 1, lang)} pour {le(lo_n)} à {num(hi_v, 1, lang)} pour le "
        f"{hi_n}. Pour le jury, c'est une vérification du modèle plutôt qu'une vraie différence entre avions de ligne : les "
        f"incidences de décrochage réelles dépendent des hypersustentateurs et des profils, que le modèle du cours ne "
        f"contient pas. Ce qui séparera davantage les avions, c'est l'empennage, par la polaire équilibrée et les modes.")
    return Slide("content", title, notes, bullets, table=table)


def lift_to_drag(fleet, lang):
    """Session 1 Q6 across the fleet: maximum L/D at both static margins (summary.json)."""
    t = tr(lang)
    ld = lambda f, i: f.summary["max_lift_to_drag"][i]["value"]  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: ld(f, 0))
    losses = [ld(f, 1) / ld(f, 0) - 1 for f in fleet]
    m0, m1 = (fleet[0].summary["max_lift_to_drag"][i]["static_margin"] for i in (0, 1))
    title = t(f"The {hi_n} has the best maximum L/D, {num(hi_v, 1, lang)}; all lose {pct(-max(losses), 0, lang)} to {pct(-min(losses), 0, lang)} at m_s = {g(m1, lang)}",
              f"{le(hi_n, True)} a la meilleure finesse, {num(hi_v, 1, lang)} ; tous perdent {pct(-max(losses), 0, lang)} à {pct(-min(losses), 0, lang)} à m_s = {g(m1, lang)}")
    bullets = (t(f"m_s = {g(m0, lang)}: from {num(lo_v, 1, lang)} ({lo_n}) to {num(hi_v, 1, lang)}",
                 f"m_s = {g(m0, lang)} : de {num(lo_v, 1, lang)} ({lo_n}) à {num(hi_v, 1, lang)}"),
               t("The trimmed polar includes the tail's drag", "La polaire équilibrée inclut la traînée de l'empennage"),
               t("Stability costs every aircraft fuel", "La stabilité coûte du carburant à tous"))
    notes = t(
        f"The trimmed polar, with the tail deflected to cancel the moment at each angle of attack, gives each aircraft's "
        f"best lift-to-drag ratio. With the usual static margin of {g(m0, lang)} the {hi_n} is best, at {num(hi_v, 2, lang)}, and "
        f"the {lo_n} last, at {num(lo_v, 2, lang)}; wing aspect ratio and tail size explain the ranking, since the induced drag "
        f"falls with the aspect ratio while the tail adds its own. The second bar of each pair is the same aircraft with a "
        f"static margin of {g(m1, lang)}: every one of them loses between {pct(-max(losses), 0, lang)} and "
        f"{pct(-min(losses), 0, lang)} of its efficiency, because the tail must push down harder to trim a more stable "
        f"aircraft. The lesson of session 1 therefore holds across the fleet: stability is paid in drag, and a designer "
        f"keeps the centre of gravity as far aft as the handling qualities allow.",
        f"La polaire équilibrée, avec l'empennage braqué pour annuler le moment à chaque incidence, donne la finesse "
        f"maximale de chaque avion. Avec la marge statique usuelle de {g(m0, lang)}, {le(hi_n)} est le meilleur, à "
        f"{num(hi_v, 2, lang)}, et {le(lo_n)} le dernier, à {num(lo_v, 2, lang)} ; l'allongement de l'aile et la taille de "
        f"l'empennage expliquent le classement, car la traînée induite diminue avec l'allongement et l'empennage ajoute la "
        f"sienne. La seconde barre de chaque paire est le même avion avec une marge statique de {g(m1, lang)} : chacun "
        f"perd entre {pct(-max(losses), 0, lang)} et {pct(-min(losses), 0, lang)} de sa finesse, car l'empennage doit "
        f"déporter davantage pour équilibrer un avion plus stable. La leçon de la séance 1 vaut donc pour toute la flotte : "
        f"la stabilité se paie en traînée, et un concepteur garde le centre de gravité aussi en arrière que les qualités de "
        f"vol le permettent.")
    series = {f"m_s = {g(m0, lang)}": [ld(f, 0) for f in fleet], f"m_s = {g(m1, lang)}": [ld(f, 1) for f in fleet]}
    return Slide("content", title, notes, bullets,
                 figure=lambda lang: figures.bars(_names(fleet), series, lang, ylabel=tr(lang)("maximum L/D (−)", "finesse maximale (−)")))


def trim_counts(fleet, lang):
    """Session 2 across the fleet: trim statuses on the seed grid (summary.json's trim_counts)."""
    t = tr(lang)
    c = lambda f, k: f.summary["trim_counts"][k]  # noqa: E731
    total = sum(fleet[0].summary["trim_counts"].values())
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: c(f, Status.OK))
    title = t(f"On the same {total} points, from {lo_v} ({lo_n}) to {hi_v} ({hi_n}) trim normally",
              f"Sur les mêmes {total} points, de {lo_v} ({lo_n}) à {hi_v} ({hi_n}) s'équilibrent normalement")
    rows = tuple((f.aircraft.name, str(c(f, Status.OK)), str(c(f, Status.THRUST_LIMITED)), str(c(f, Status.NO_EQUILIBRIUM))) for f in fleet)
    table = Table((t("aircraft", "avion"), "ok", t("thrust-limited", "poussée insuffisante"), t("no equilibrium", "sans équilibre")), rows)
    (nlo_n, nlo_v), (nhi_n, nhi_v) = _extremes(fleet, lambda f: c(f, Status.NO_EQUILIBRIUM))
    (tlo_n, tlo_v), (thi_n, thi_v) = _extremes(fleet, lambda f: c(f, Status.THRUST_LIMITED))
    bullets = (t(f"No equilibrium: {nlo_v} to {nhi_v} points", f"Sans équilibre : {nlo_v} à {nhi_v} points"),
               t(f"Thrust-limited: {tlo_v} to {thi_v} points", f"Poussée insuffisante : {tlo_v} à {thi_v} points"),
               t("Same grid, same solver, same statuses", "Même grille, même solveur, mêmes statuts"))
    notes = t(
        f"Session 2 trims each aircraft on the seed's grid of {total} points, with the same statuses for everyone. "
        f"An ordinary equilibrium exists at {lo_v} points for the {lo_n} and up to {hi_v} for the {hi_n}. Two things limit "
        f"the others. At the fast and low corner the drag exceeds the maximum thrust, the thrust-limited points, from "
        f"{tlo_v} for the {tlo_n} to {thi_v} for the {thi_n}: this follows the thrust-to-drag ranking of the previous "
        f"slides. At the slow, high and heavy corner the lift required exceeds the maximum trimmed lift and there is no "
        f"equilibrium at all, from {nlo_v} points for the {nlo_n} to {nhi_v} for the {nhi_n}: this follows the wing loading, "
        f"mass over wing area. The same grid therefore sits at a different place of each aircraft's envelope, which is "
        f"why the next slides use each aircraft's own chosen point.",
        f"La séance 2 équilibre chaque avion sur la grille du sujet de {total} points, avec les mêmes statuts pour tous. "
        f"Un équilibre ordinaire existe en {lo_v} points pour {le(lo_n)} et jusqu'à {hi_v} pour {le(hi_n)}. Deux choses "
        f"limitent les autres. Au coin rapide et bas, la traînée dépasse la poussée maximale : ce sont les points à poussée "
        f"insuffisante, de {tlo_v} pour {le(tlo_n)} à {thi_v} pour {le(thi_n)}, ce qui suit le rapport poussée sur traînée des "
        f"planches précédentes. Au coin lent, haut et lourd, la portance nécessaire dépasse la portance équilibrée maximale "
        f"et il n'y a aucun équilibre, de {nlo_v} points pour {le(nlo_n)} à {nhi_v} pour {le(nhi_n)} : cela suit la charge "
        f"alaire, masse sur surface. La même grille ne tombe pas au même endroit du domaine de vol de chaque avion.")
    return Slide("content", title, notes, bullets, table=table)


def short_period(fleet, lang):
    """The short period of each aircraft at its chosen point (session 2 Q5 dataset)."""
    t = tr(lang)
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, lambda f: f.at_point("sp_wn"))
    (zlo_n, zlo_v), (zhi_n, zhi_v) = _extremes(fleet, lambda f: f.at_point("sp_zeta"))
    title = t(f"Short-period frequencies span {num(lo_v, 2, lang)} to {num(hi_v, 2, lang)} rad/s, dampings {num(zlo_v, 2, lang)} to {num(zhi_v, 2, lang)}",
              f"Pulsations d'incidence de {num(lo_v, 2, lang)} à {num(hi_v, 2, lang)} rad/s, amortissements de {num(zlo_v, 2, lang)} à {num(zhi_v, 2, lang)}")
    rows = tuple((f.aircraft.name, num(f.at_point("sp_wn"), 2, lang), num(f.at_point("sp_zeta"), 2, lang),
                  num(f.at_point("sp_period"), 1, lang)) for f in fleet)
    table = Table((t("aircraft", "avion"), "ω_sp (rad/s)", "ζ_sp", t("period (s)", "période (s)")), rows)
    p = fleet[0].point
    bullets = (t(f"Each at its own chosen trim (here {num(p['altitude'], 0, lang)} m, M {g(p['mach'], lang)})",
                 f"Chacun à son trim choisi (ici {num(p['altitude'], 0, lang)} m, M {g(p['mach'], lang)})"),
               t(f"Stiffest: {hi_n}; best damped: {zhi_n}", f"Le plus raide : {hi_n} ; le mieux amorti : {zhi_n}"),
               t("ω_sp² ∝ q̄ S c̄ (−C_mα) / I_yy", "ω_sp² ∝ q̄ S c̄ (−C_mα) / I_yy"))
    notes = t(
        f"Now the dynamics, at each aircraft's chosen trim point of session 3. The short period is the fast oscillation of "
        f"angle of attack. Its natural frequency goes as the square root of the dynamic pressure times the wing area, the "
        f"chord and the static stability, divided by the pitch inertia. Across the fleet it ranges from "
        f"{num(lo_v, 2, lang)} radians per second for the {lo_n} to {num(hi_v, 2, lang)} for the {hi_n}. The damping ratio "
        f"ranges from {num(zlo_v, 2, lang)} for the {zlo_n} to {num(zhi_v, 2, lang)} for the {zhi_n}; it comes mostly from the "
        f"tail's pitch damping, so the size and lever arm of the tail matter. All these pairs are oscillatory and stable, "
        f"with periods of a few seconds, far from the phugoid. In the table each aircraft keeps its own trim point, chosen "
        f"by the same rule, so the comparison is fair for the flight condition the seed asks about.",
        f"Passons à la dynamique, au point de trim choisi de chaque avion pour la séance 3. L'oscillation d'incidence est "
        f"l'oscillation rapide de l'incidence. Sa pulsation propre varie comme la racine de la pression dynamique fois la "
        f"surface, la corde et la stabilité statique, divisée par l'inertie de tangage. Sur la flotte, elle va de "
        f"{num(lo_v, 2, lang)} radian par seconde pour {le(lo_n)} à {num(hi_v, 2, lang)} pour {le(hi_n)}. L'amortissement va de "
        f"{num(zlo_v, 2, lang)} pour {le(zlo_n)} à {num(zhi_v, 2, lang)} pour {le(zhi_n)} ; il vient surtout de l'amortissement "
        f"en tangage de l'empennage, donc de sa taille et de son bras de levier. Toutes ces paires sont oscillantes et "
        f"stables, avec des périodes de quelques secondes, loin de la phugoïde. Dans le tableau, chaque avion garde son "
        f"propre point de trim, choisi par la même règle, pour une comparaison juste.")
    return Slide("content", title, notes, bullets, table=table)


def phugoid(fleet, lang):
    """Session 3 Q1 across the fleet: phugoid periods from A4, A5 and the simulation (summary.json)."""
    t = tr(lang)
    per = lambda f, k: f.summary["phugoid"][k]  # noqa: E731
    over = [per(f, "period_a4_s") / per(f, "period_sim_s") - 1 for f in fleet]
    span_en, span_fr = _span(over, lang)
    title = t(f"For every aircraft A4 overestimates the phugoid period, by {span_en}; A5 does not",
              f"Pour tous les avions A4 surestime la période de la phugoïde {span_fr} ; pas A5")
    rows = tuple((f.aircraft.name, num(per(f, "period_a4_s"), 1, lang), num(per(f, "period_a5_s"), 1, lang),
                  num(per(f, "period_sim_s"), 1, lang)) for f in fleet)
    table = Table((t("aircraft", "avion"), "A4 (s)", "A5 (s)", t("simulation (s)", "simulation (s)")), rows)
    a5 = [abs(per(f, "period_a5_s") / per(f, "period_sim_s") - 1) for f in fleet]
    bullets = (t(f"A5 within {pct(max(a5), 1, lang)} of the simulation", f"A5 à {pct(max(a5), 1, lang)} près de la simulation"),
               t("The cause is the density gradient that A4 drops", "La cause : le gradient de densité que A4 ignore"),
               t("Period ≈ π√2 V/g: set by the speed", "Période ≈ π√2 V/g : fixée par la vitesse"))
    notes = t(
        f"The phugoid tells the same story for every aircraft, which is the strongest result of this comparison. The "
        f"period from the four-state model A4, the one the course asks for, is always too long: by "
        f"{span_en} compared with the period measured on the non-linear "
        f"wind-shear response. The five-state model A5, which keeps the altitude and therefore the change of air density "
        f"as the aircraft climbs and dives, is within {pct(max(a5), 1, lang)} of the simulation for all six. So the error is "
        f"not a property of one aircraft, it is a property of the model reduction. The periods themselves are close "
        f"across the fleet because, as Lanchester showed, the phugoid period is about pi root two times the speed over g, "
        f"and the chosen points fly at similar speeds. For the jury's question on the phugoid, this table is our answer.",
        f"La phugoïde raconte la même histoire pour tous les avions, et c'est le résultat le plus solide de cette "
        f"comparaison. La période tirée du modèle à quatre états A4, celle que demande le cours, est toujours trop longue : "
        f"{span_fr} par rapport à la période mesurée sur la réponse non "
        f"linéaire au cisaillement. Le modèle à cinq états A5, qui garde l'altitude et donc la variation de densité de "
        f"l'air quand l'avion monte et descend, reste à {pct(max(a5), 1, lang)} près de la simulation pour les six. L'erreur "
        f"n'est donc pas propre à un avion, elle vient de la réduction du modèle. Les périodes elles-mêmes sont proches "
        f"d'un avion à l'autre car, comme l'a montré Lanchester, la période de la phugoïde vaut environ pi racine de deux "
        f"fois la vitesse sur g, et les points choisis volent à des vitesses voisines.")
    return Slide("content", title, notes, bullets, table=table)


def handling(fleet, lang):
    """Session 3 Q5 across the fleet: Level counts on the grid in category B."""
    t = tr(lang)
    cat = fleet[0].numbers("s3q5a")["category"]
    names = {1: "level_1", 2: "level_2", 3: "level_3", 4: "worse"}
    lv = lambda f, k: f.numbers("s3q5a")["criteria_counts"]["a5"]["overall"][names[k]]  # noqa: E731
    share = lambda f: lv(f, 1) / f.numbers("s3q5a")["ok_points"]  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, share)
    title = t(f"Open loop, {pct(lo_v, 0, lang)} ({lo_n}) to {pct(hi_v, 0, lang)} ({hi_n}) of the trimmed points are Level 1 in cruise",
              f"En boucle ouverte, {pct(lo_v, 0, lang)} ({lo_n}) à {pct(hi_v, 0, lang)} ({hi_n}) des points équilibrés sont de niveau 1 en croisière")
    rows = tuple((f.aircraft.name, str(f.numbers("s3q5a")["ok_points"]), str(lv(f, 1)), str(lv(f, 2)), str(lv(f, 3) + lv(f, 4)))
                 for f in fleet)
    table = Table((t("aircraft", "avion"), "ok", t("Level 1", "niveau 1"), t("Level 2", "niveau 2"), t("Level 3+", "niveau 3+")), rows)
    bullets = (t(f"MIL-F-8785C, class III, category {cat}", f"MIL-F-8785C, classe III, catégorie {cat}"),
               t("Damping fails, not frequency", "Les amortissements échouent, pas la pulsation"),
               t("Worst: large m_s (short period), low speed (phugoid)", "Pires cas : grande m_s (incidence), basse vitesse (phugoïde)"))
    notes = t(
        f"The handling qualities are judged with MIL-F-8785C for large aircraft, category {cat}: climb, cruise and "
        f"descent. On each aircraft's ordinary trim points we grade the phugoid damping, the short-period damping and the "
        f"short-period frequency, and keep the worst level. Open loop, the share of Level 1 points ranges from "
        f"{pct(lo_v, 0, lang)} for the {lo_n} to {pct(hi_v, 0, lang)} for the {hi_n}. The pattern is the same for all six: "
        f"the short-period frequency is acceptable almost everywhere, and what fails is damping, the short period when the "
        f"static margin is large, which makes the aircraft stiff and less damped, and the phugoid at low speed. So no "
        f"airliner of the table is Level 1 over the whole grid without help, and the differences between them are smaller "
        f"than the effect of the centre of gravity. This is the argument for a feedback, which comes next.",
        f"Les qualités de vol sont jugées avec la norme MIL-F-8785C pour les gros avions, catégorie {cat} : montée, "
        f"croisière et descente. Sur les points de trim ordinaires de chaque avion, on note l'amortissement de la phugoïde, "
        f"l'amortissement et la pulsation de l'oscillation d'incidence, et l'on garde le plus mauvais niveau. En boucle "
        f"ouverte, la part de points de niveau 1 va de {pct(lo_v, 0, lang)} pour {le(lo_n)} à {pct(hi_v, 0, lang)} pour le "
        f"{hi_n}. Le schéma est le même pour les six : la pulsation d'incidence est presque partout acceptable, et ce qui "
        f"échoue, ce sont les amortissements, celui de l'oscillation d'incidence quand la marge statique est grande, ce qui "
        f"rend l'avion raide et moins amorti, et celui de la phugoïde à basse vitesse. Aucun avion du tableau n'est donc de "
        f"niveau 1 sur toute la grille sans aide, et les écarts entre eux sont plus faibles que l'effet du centrage.")
    return Slide("content", title, notes, bullets, table=table)


def feedback(fleet, lang):
    """Session 3 Q5 across the fleet: the PHR feedback on the failing points."""
    t = tr(lang)
    fails = [f.numbers("s3q5a")["fail_level1"] for f in fleet]
    fixed = [min(f.numbers("s3q5a")["brought_to_level1"].values()) for f in fleet]
    share_en = f"all {sum(fails)}" if sum(fixed) == sum(fails) else f"{sum(fixed)} of the {sum(fails)}"
    share_fr = f"les {sum(fails)}" if sum(fixed) == sum(fails) else f"{sum(fixed)} des {sum(fails)}"
    title = t(f"A state feedback on the PHR alone brings {share_en} failing points of the fleet to Level 1",
              f"Un retour d'état sur le seul PHR ramène {share_fr} points défaillants de la flotte au niveau 1")
    rows = tuple((f.aircraft.name, str(a), str(b), num(f.summary["feedback"]["K"][3], 3, lang)) for f, a, b in zip(fleet, fails, fixed))
    table = Table((t("aircraft", "avion"), t("not Level 1", "hors niveau 1"), t("fixed", "corrigés"),
                   t("k_q at the chosen point (s)", "k_q au point choisi (s)")), rows)
    bullets = (t("Pole placement at each failing point", "Placement de pôles en chaque point défaillant"),
               t("Checked on the non-linear model", "Vérifié sur le modèle non linéaire"),
               t("Gains differ: one law per aircraft and point", "Gains différents : une loi par avion et par point"))
    notes = t(
        f"At every point that fails Level 1, for every aircraft, we design a state feedback on the stabiliser alone by "
        f"pole placement, with Level 1 targets for both modes. Across the fleet, {sum(fixed)} of the {sum(fails)} failing "
        f"points reach Level 1 on every criterion. The table also gives the pitch-rate gain k_q at each aircraft's chosen "
        f"point: it differs from one aircraft to the next, because the same targets need more or less action depending on "
        f"the tail's effectiveness and the inertia. The PBH test, run on the modal form, says why one control is enough: "
        f"every mode of A4 is controllable from the PHR. And each design at the chosen point is proven on the non-linear "
        f"model with the wind shear, not only on the linear one. So weak damping is fixed by a law scheduled with the flight condition.",
        f"En chaque point hors niveau 1, pour chaque avion, nous calculons un retour d'état sur le seul PHR par placement "
        f"de pôles, avec des cibles de niveau 1 pour les deux modes. Sur la flotte, {sum(fixed)} des {sum(fails)} points "
        f"défaillants atteignent le niveau 1 sur tous les critères. Le tableau donne aussi le gain en vitesse de tangage "
        f"k_q au point choisi de chaque avion : il change d'un avion à l'autre, car les mêmes cibles demandent plus ou moins "
        f"d'action selon l'efficacité de l'empennage et l'inertie. Le test PBH, sur la forme modale, dit pourquoi une seule "
        f"commande suffit : chaque mode de A4 est commandable par le PHR. Et chaque loi au point choisi est validée sur le "
        f"modèle non linéaire avec le cisaillement, pas seulement sur le linéaire. Le faible amortissement se corrige donc par une loi adaptée au point de vol.")
    return Slide("content", title, notes, bullets, table=table)


def turns(fleet, lang):
    """The turn limits of each aircraft at 10000 m, M 0.7 (turn study)."""
    t = tr(lang)
    bank = lambda f: np.rad2deg(f.numbers("t3")["max_bank_rad"])  # noqa: E731
    (lo_n, lo_v), (hi_n, hi_v) = _extremes(fleet, bank)
    p = fleet[0].numbers("t3")["point"]
    title = t(f"At {num(p['altitude'], 0, lang)} m, M {g(p['mach'], lang)} the steepest level turn ranges from {num(lo_v, 0, lang)}° ({lo_n}) to {num(hi_v, 0, lang)}° ({hi_n})",
              f"À {num(p['altitude'], 0, lang)} m, M {g(p['mach'], lang)} le virage en palier le plus serré va de {num(lo_v, 0, lang)}° ({lo_n}) à {num(hi_v, 0, lang)}° ({hi_n})")
    word = {"thrust": t("thrust", "poussée"), "stall": t("stall", "décrochage"), "load-factor": t("load factor (2.5 g)", "facteur de charge (2,5 g)"),
            "search-limit": t("search range", "plage de recherche"), Status.NOT_CONVERGED: t("not converged", "non convergé")}
    rows = tuple((f.aircraft.name, num(bank(f), 1, lang) + "°", num(f.numbers("t3")["max_load_factor"], 2, lang),
                  num(f.numbers("t3")["min_radius_m"] / 1852.0, 2, lang), word.get(f.numbers("t3")["limited_by"], f.numbers("t3")["limited_by"]))
                 for f in fleet)
    table = Table((t("aircraft", "avion"), t("bank", "inclinaison"), "n", t("radius (NM)", "rayon (NM)"), t("limit", "limite")), rows)
    limits = sorted({r[-1] for r in rows})
    bullets = (t(f"k_m = {g(p['mass_coeff'], lang)}, m_s = {g(p['static_margin'], lang)}, coordinated, no wind",
                 f"k_m = {g(p['mass_coeff'], lang)}, m_s = {g(p['static_margin'], lang)}, coordonné, sans vent"),
               t("Limited by: " + ", ".join(limits), "Limité par : " + ", ".join(limits)),
               t("n = 1/cos φ: lift and drag grow with bank", "n = 1/cos φ : portance et traînée croissent avec l'inclinaison"))
    nmax = max(f.numbers("t3")["max_load_factor"] for f in fleet)
    n_thrust = sum(f.numbers("t3")["limited_by"] == "thrust" for f in fleet)
    who_en = f"Here the engines set the limit for {n_thrust} of the six aircraft."
    who_fr = f"Ici les moteurs fixent la limite pour {n_thrust} des six avions."
    below_en = (f"All these turns stay below the structural limit of 2.5 g (at most {num(nmax, 2, lang)} g)." if nmax < 2.5
                else f"Some exceed the structural limit of 2.5 g (up to {num(nmax, 2, lang)} g), which the model ignores.")
    below_fr = (f"Tous ces virages restent sous la limite structurale de 2,5 g (au plus {num(nmax, 2, lang)} g)." if nmax < 2.5
                else f"Certains dépassent la limite structurale de 2,5 g (jusqu'à {num(nmax, 2, lang)} g), que le modèle ignore.")
    notes = t(
        f"Finally the turn document, applied to each aircraft. In a coordinated level turn at constant speed, the load "
        f"factor is one over the cosine of the bank angle, so the wing must carry more lift, at a higher angle of attack "
        f"and with more drag. At {num(p['altitude'], 0, lang)} metres and Mach {g(p['mach'], lang)}, half loaded, the steepest "
        f"turn each aircraft can hold ranges from {num(lo_v, 0, lang)} degrees of bank for the {lo_n} to "
        f"{num(hi_v, 0, lang)} for the {hi_n}. The table gives the load factor, the minimum radius in nautical miles and what "
        f"stops the turn, radii in nautical miles: either the thrust, when full throttle no longer balances the drag, or the stall, when the trimmed "
        f"lift reaches its maximum. {who_en} {below_en}",
        f"Enfin le document sur les virages, appliqué à chaque avion. En virage en palier coordonné à vitesse constante, le "
        f"facteur de charge vaut un sur le cosinus de l'inclinaison : l'aile doit porter davantage, à plus forte incidence "
        f"et avec plus de traînée. À {num(p['altitude'], 0, lang)} mètres et Mach {g(p['mach'], lang)}, à mi-charge, le "
        f"virage le plus serré que chaque avion peut tenir va de {num(lo_v, 0, lang)} degrés d'inclinaison pour {le(lo_n)} à "
        f"{num(hi_v, 0, lang)} pour {le(hi_n)}. Le tableau donne le facteur de charge, le rayon minimal en milles nautiques et "
        f"ce qui arrête le virage : soit la poussée, quand le plein gaz n'équilibre plus la traînée, soit le décrochage, "
        f"quand la portance équilibrée atteint son maximum. {who_fr} {below_fr}")
    return Slide("content", title, notes, bullets, table=table)

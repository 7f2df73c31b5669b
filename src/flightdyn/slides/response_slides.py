"""Slides on the modes, the responses, the handling qualities and the feedback (session 3)."""

from __future__ import annotations

import numpy as np

from flightdyn.slides import figures
from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import g, num, pct, tr, unit


def _labels(lang, *names):
    t = tr(lang)
    words = {"non-linear": t("non-linear", "non linéaire"), "linear A4": t("linear A4", "linéaire A4"),
             "linear A5": t("linear A5 (+h)", "linéaire A5 (+h)")}
    return tuple(words.get(n, n) for n in names)


def modes_table(F, lang):
    """The two modes of A4 at the chosen point (session 2 Q5 dataset)."""
    t = tr(lang)
    sp_wn, sp_z, sp_T = F.at_point("sp_wn"), F.at_point("sp_zeta"), F.at_point("sp_period")
    ph_wn, ph_z, ph_T = F.at_point("ph_wn"), F.at_point("ph_zeta"), F.at_point("ph_period")
    p = F.point
    title = t(f"Two modes: a {unit(sp_T, 1, 's', lang)} short period and a {unit(ph_T, 0, 's', lang)} phugoid",
              f"Deux modes : une oscillation d'incidence de {unit(sp_T, 1, 's', lang)} et une phugoïde de {unit(ph_T, 0, 's', lang)}")
    table = Table((t("mode", "mode"), "ω_n (rad/s)", "ζ", t("period (s)", "période (s)")),
                  ((t("short period", "incidence"), num(sp_wn, 3, lang), num(sp_z, 3, lang), num(sp_T, 1, lang)),
                   (t("phugoid", "phugoïde"), num(ph_wn, 4, lang), num(ph_z, 3, lang), num(ph_T, 1, lang))))
    h = num(p["altitude"], 0, lang)
    bullets = (t(f"Trim point: {h} m, M {g(p['mach'], lang)}, m_s {g(p['static_margin'], lang)}, k_m {g(p['mass_coeff'], lang)}",
                 f"Point de trim : {h} m, M {g(p['mach'], lang)}, m_s {g(p['static_margin'], lang)}, k_m {g(p['mass_coeff'], lang)}"),
               t(f"The phugoid is {num(ph_T / sp_T, 0, lang)} times slower", f"La phugoïde est {num(ph_T / sp_T, 0, lang)} fois plus lente"),
               t(f"{F.numbers('s2q5')['unstable_points']} unstable points on the grid",
                 f"{F.numbers('s2q5')['unstable_points']} point instable sur la grille" if F.numbers("s2q5")["unstable_points"] < 2
                 else f"{F.numbers('s2q5')['unstable_points']} points instables sur la grille"))
    notes = t(
        f"We now linearise the equations at the trim of session 3, {h} metres, Mach {g(p['mach'], lang)}, heavy, with a "
        f"margin of {g(p['static_margin'], lang)}. The Jacobians are exact, by complex step, not by a coarse finite difference. "
        f"The four-state matrix A4 has two pairs of complex eigenvalues, so two oscillations. The short period, an "
        f"oscillation of angle of attack and pitch rate, has a natural frequency of {num(sp_wn, 2, lang)} radians per second, "
        f"a damping ratio of {num(sp_z, 2, lang)} and a period of {num(sp_T, 1, lang)} seconds. The phugoid, an exchange "
        f"between speed and height at almost constant angle of attack, has a period of {num(ph_T, 0, lang)} seconds and a "
        f"damping ratio of only {num(ph_z, 3, lang)}. The two are {num(ph_T / sp_T, 0, lang)} times apart in time, which is "
        f"why we can study them separately: ten seconds show the short period, four minutes show the phugoid. On the whole "
        f"grid no equilibrium is unstable.",
        f"Linéarisons maintenant les équations au trim de la séance 3 : {h} mètres, Mach {g(p['mach'], lang)}, masse "
        f"maximale, marge de {g(p['static_margin'], lang)}. Les jacobiennes sont exactes, par pas complexe, et non par une "
        f"différence finie grossière. La matrice A4 à quatre états a deux paires de valeurs propres complexes, donc deux "
        f"oscillations. L'oscillation d'incidence, sur l'incidence et la vitesse de tangage, a une pulsation propre de "
        f"{num(sp_wn, 2, lang)} radian par seconde, un amortissement de {num(sp_z, 2, lang)} et une période de "
        f"{num(sp_T, 1, lang)} secondes. La phugoïde, un échange entre vitesse et altitude à incidence presque constante, a "
        f"une période de {num(ph_T, 0, lang)} secondes et un amortissement de seulement {num(ph_z, 3, lang)}. Les deux sont "
        f"séparées d'un facteur {num(ph_T / sp_T, 0, lang)} en temps, ce qui permet de les étudier séparément : dix secondes "
        f"montrent l'oscillation d'incidence, quatre minutes la phugoïde. Sur toute la grille, aucun équilibre n'est instable.")
    return Slide("content", title, notes, bullets, table=table)


def short_period(F, lang):
    """Session 3 Q2: the 10 s wind-shear response, linear against non-linear."""
    t, s = tr(lang), F.studies["s3q2"]
    n = s.numbers
    e = n["error_a4"]
    title = t(f"Over 10 s the linear model follows the non-linear one to {pct(e['alpha'], 1, lang)} in α",
              f"Sur 10 s le modèle linéaire suit le non linéaire à {pct(e['alpha'], 1, lang)} près en incidence")
    bullets = (t(f"ω_sp = {num(n['sp_wn'], 2, lang)} rad/s, ζ_sp = {num(n['sp_zeta'], 2, lang)}",
                 f"ω_sp = {num(n['sp_wn'], 2, lang)} rad/s, ζ_sp = {num(n['sp_zeta'], 2, lang)}"),
               t(f"Half amplitude in {unit(n['sp_t_half'], 1, 's', lang)}", f"Demi-amplitude en {unit(n['sp_t_half'], 1, 's', lang)}"),
               t(f"Error on q: {pct(e['q'], 1, lang)} of the response", f"Écart sur q : {pct(e['q'], 1, lang)} de la réponse"))
    notes = t(
        f"Session 3 hits the aircraft with a vertical wind shear of 2 metres per second, which suddenly raises the angle of "
        f"attack by about half a degree. Over the first ten seconds the response is the short period: the angle of attack "
        f"comes back with a small overshoot, with a natural frequency of {num(n['sp_wn'], 2, lang)} radians per second and a "
        f"damping ratio of {num(n['sp_zeta'], 2, lang)}; the amplitude halves in {num(n['sp_t_half'], 1, lang)} seconds. The "
        f"solid line is the non-linear model, the dashed one the linear model A4 from the same trim. They are on top of each "
        f"other: the largest difference is {pct(e['alpha'], 1, lang)} of the angle-of-attack response and {pct(e['q'], 1, lang)} "
        f"of the pitch-rate response. For a small disturbance near the trim, and over a short time, the linear model is "
        f"therefore all we need. The next slide shows that this is no longer true over four minutes.",
        f"La séance 3 soumet l'avion à un cisaillement de vent vertical de 2 mètres par seconde, qui augmente brusquement "
        f"l'incidence d'environ un demi-degré. Pendant les dix premières secondes, la réponse est l'oscillation "
        f"d'incidence : l'incidence revient avec un léger dépassement, avec une pulsation propre de {num(n['sp_wn'], 2, lang)} "
        f"radian par seconde et un amortissement de {num(n['sp_zeta'], 2, lang)} ; l'amplitude est divisée par deux en "
        f"{num(n['sp_t_half'], 1, lang)} seconde. Le trait plein est le modèle non linéaire, le tireté le modèle linéaire A4 "
        f"du même trim. Les deux courbes se superposent : l'écart maximal vaut {pct(e['alpha'], 1, lang)} de la réponse en "
        f"incidence et {pct(e['q'], 1, lang)} de celle en vitesse de tangage. Pour une petite perturbation près du trim, et "
        f"sur un temps court, le modèle linéaire suffit donc. La planche suivante montre que ce n'est plus vrai sur quatre "
        f"minutes.")
    runs = [s.data.sel(model=m) for m in ("non-linear", "linear A4")]
    return Slide("content", title, notes, bullets,
                 figure=lambda lang: figures.response(runs, lang, variable="alpha", labels=_labels(lang, "non-linear", "linear A4")))


def phugoid(F, lang):
    """Session 3 Q1: the phugoid period three ways (summary.json's ``phugoid``)."""
    t, s = tr(lang), F.studies["s3q1"]
    p = F.summary["phugoid"]
    a4, a5, sim = p["period_a4_s"], p["period_a5_s"], p["period_sim_s"]
    title = t(f"The phugoid lasts {unit(sim, 1, 's', lang)}: A5 predicts it, A4 overestimates it by {pct(a4 / sim - 1, 0, lang)}",
              f"La phugoïde dure {unit(sim, 1, 's', lang)} : A5 la prédit, A4 la surestime de {pct(a4 / sim - 1, 0, lang)}")
    bullets = (t(f"A4: {unit(a4, 1, 's', lang)}; A5 (with h): {unit(a5, 1, 's', lang)}",
                 f"A4 : {unit(a4, 1, 's', lang)} ; A5 (avec h) : {unit(a5, 1, 's', lang)}"),
               t(f"Non-linear, measured: {unit(sim, 1, 's', lang)}", f"Non linéaire, mesurée : {unit(sim, 1, 's', lang)}"),
               t(f"Error of A4 on V_a: {pct(s.numbers['error_a4']['V_a'], 0, lang)}; of A5: {pct(s.numbers['error_a5']['V_a'], 1, lang)}",
                 f"Écart de A4 sur V_a : {pct(s.numbers['error_a4']['V_a'], 0, lang)} ; de A5 : {pct(s.numbers['error_a5']['V_a'], 1, lang)}"))
    notes = t(
        f"Over four minutes the same wind shear excites the phugoid: the airspeed oscillates slowly while the aircraft climbs "
        f"and descends. The course asks for its period from A4: {num(a4, 1, lang)} seconds. Measured on the non-linear "
        f"response, it is {num(sim, 1, lang)} seconds, {pct(a4 / sim - 1, 0, lang)} shorter. The reason is what A4 leaves "
        f"out: the altitude. In the phugoid the aircraft moves by tens of metres, the air density changes with height, and so "
        f"does the lift; this density gradient stiffens the oscillation. Keeping the altitude as a fifth state, the model "
        f"A5 gives {num(a5, 1, lang)} seconds, within a fraction of a percent of the simulation. On the airspeed the A4 "
        f"response drifts in phase until its error reaches {pct(s.numbers['error_a4']['V_a'], 0, lang)} of the response, "
        f"while A5 stays within {pct(s.numbers['error_a5']['V_a'], 1, lang)}. So the linear model is right in shape, but only "
        f"the right linear model is right in time.",
        f"Sur quatre minutes, le même cisaillement excite la phugoïde : la vitesse oscille lentement pendant que l'avion "
        f"monte et descend. Le cours demande sa période à partir de A4 : {num(a4, 1, lang)} secondes. Mesurée sur la réponse "
        f"non linéaire, elle vaut {num(sim, 1, lang)} secondes, soit {pct(a4 / sim - 1, 0, lang)} de moins. La raison est ce "
        f"que A4 oublie : l'altitude. Dans la phugoïde l'avion se déplace de plusieurs dizaines de mètres, la densité de "
        f"l'air change avec l'altitude, et la portance aussi ; ce gradient de densité raidit l'oscillation. En gardant "
        f"l'altitude comme cinquième état, le modèle A5 donne {num(a5, 1, lang)} secondes, à une fraction de pour cent de la "
        f"simulation. Sur la vitesse, la réponse de A4 se déphase jusqu'à un écart de {pct(s.numbers['error_a4']['V_a'], 0, lang)} "
        f"de la réponse, alors que A5 reste à {pct(s.numbers['error_a5']['V_a'], 1, lang)}. Le modèle linéaire a donc la "
        f"bonne forme, mais seul le bon modèle linéaire a le bon rythme.")
    runs = [s.data.sel(model=m) for m in ("non-linear", "linear A4", "linear A5")]
    return Slide("content", title, notes, bullets,
                 figure=lambda lang: figures.response(runs, lang, variable="V_a",
                                                      labels=_labels(lang, "non-linear", "linear A4", "linear A5")))


def handling(F, lang):
    """Session 3 Q5: MIL-F-8785C levels on the grid, on the 5-state model (the verdict, SPEC 14) and on A4."""
    t, n = tr(lang), F.numbers("s3q5a")
    ok, cat = n["ok_points"], n["category"]
    crit = n["criteria_counts"]
    a4, a5 = crit["a4"]["overall"], crit["a5"]["overall"]
    title = t(f"{a5['level_1']} of the {ok} trimmed points are Level 1 in cruise; damping, not frequency, fails the rest",
              f"{a5['level_1']} des {ok} points équilibrés sont de niveau 1 en croisière ; les amortissements font échouer les autres")
    rows = tuple((label, str(c["level_1"]), str(c["level_2"]), str(c["level_3"]), str(c["worse"])) for label, c in (
        (t(f"{cat}, 5 states (with h)", f"{cat}, 5 états (avec h)"), a5), (f"{cat}, A4", a4),
        *((f"{c}, A4", v) for c, v in n["level_counts"].items() if c != cat)))
    table = Table((t("category, model", "catégorie, modèle"), t("Level 1", "niveau 1"), t("Level 2", "niveau 2"),
                   t("Level 3", "niveau 3"), t("worse", "au-delà")), rows)
    miss = lambda k: ok - crit["a5"][k]["level_1"]  # noqa: E731
    bullets = (t(f"Category {cat} (climb, cruise, descent), 5-state model", f"Catégorie {cat} (montée, croisière, descente), modèle à 5 états"),
               t(f"Phugoid damping misses Level 1 at {miss('phugoid')} points", f"Amortissement de la phugoïde hors niveau 1 : {miss('phugoid')} points"),
               t(f"Short-period damping misses it at {miss('sp_damping')} points", f"Amortissement d'incidence hors niveau 1 : {miss('sp_damping')} points"),
               t(f"Frequency (CAP) misses it at {miss('sp_frequency')} points", f"Pulsation (CAP) hors niveau 1 : {miss('sp_frequency')} points"))
    notes = t(
        f"Are these modes good enough for a pilot? The seed's figure of handling qualities is not in the text, so we use "
        f"the military standard MIL-F-8785C for large aircraft. Each trimmed point gets a level for the phugoid damping, "
        f"the short-period damping and the short-period frequency, and we judge on the five-state model, the one the "
        f"non-linear response follows. In category {cat}, climb, cruise and descent, {a5['level_1']} of the {ok} ordinary "
        f"points are Level 1; with A4, as the course asks, {a4['level_1']}. What fails is damping: the phugoid at "
        f"{miss('phugoid')} points and the short period at {miss('sp_damping')} points, while the frequency misses Level 1 "
        f"at {miss('sp_frequency')}. The two models differ only on the phugoid, since their short periods are the same. "
        f"Category A, precise manoeuvres, is far more demanding. These {n['fail_level1']} points, failing on either model, "
        f"are the ones the feedback must fix.",
        f"Ces modes conviennent-ils à un pilote ? La figure des qualités de vol du sujet n'est pas dans le texte ; nous "
        f"utilisons donc la norme militaire MIL-F-8785C pour les gros avions. Chaque point équilibré reçoit un niveau pour "
        f"l'amortissement de la phugoïde, l'amortissement et la pulsation de l'oscillation d'incidence, et nous jugeons "
        f"sur le modèle à cinq états, celui que suit la réponse non linéaire. En catégorie {cat}, montée, croisière et "
        f"descente, {a5['level_1']} des {ok} points ordinaires sont de niveau 1 ; avec A4, comme le demande le cours, "
        f"{a4['level_1']}. Ce qui échoue, ce sont les amortissements : celui de la phugoïde en {miss('phugoid')} points et "
        f"celui de l'oscillation d'incidence en {miss('sp_damping')} points, la pulsation manquant le niveau 1 en "
        f"{miss('sp_frequency')}. Les deux modèles ne diffèrent que sur la phugoïde. Ces {n['fail_level1']} points, défaillants sur l'un ou l'autre modèle, sont ceux que le "
        f"retour d'état doit corriger.")
    return Slide("content", title, notes, bullets, table=table)


def feedback(F, lang):
    """Session 3 Q5: the PHR state feedback at the chosen trim, proven on the non-linear model."""
    t, s = tr(lang), F.studies["s3q5b"]
    n, n5a = s.numbers, F.numbers("s3q5a")
    k = F.summary["feedback"]["K"]
    fixed = min(n5a["brought_to_level1"].values())  # Level 1 on both models
    every = fixed == n5a["fail_level1"]
    share_en = f"all {n5a['fail_level1']}" if every else f"{fixed} of the {n5a['fail_level1']}"
    share_fr = f"les {n5a['fail_level1']}" if every else f"{fixed} des {n5a['fail_level1']}"
    title = t(f"A state feedback on the PHR alone brings {share_en} failing points to Level 1",
              f"Un retour d'état sur le seul PHR ramène {share_fr} points défaillants au niveau 1")
    bullets = (t(f"K = [{', '.join(num(v, 3, lang) if abs(v) > 1e-3 else f'{v:.2e}' for v in k)}]",
                 f"K = [{' ; '.join(num(v, 3, lang) if abs(v) > 1e-3 else f'{v:.2e}'.replace('.', ',') for v in k)}]"),
               t(f"θ after 240 s: {pct(n['decay_closed']['theta'], 2, lang)} of its peak (open loop {pct(n['decay_open']['theta'], 0, lang)})",
                 f"θ après 240 s : {pct(n['decay_closed']['theta'], 2, lang)} du maximum (boucle ouverte {pct(n['decay_open']['theta'], 0, lang)})"),
               t(f"At most {num(np.rad2deg(n['dphr_peak_rad']), 2, lang)}° of PHR", f"Au plus {num(np.rad2deg(n['dphr_peak_rad']), 2, lang)}° de PHR"))
    notes = t(
        f"The last question asks for a state feedback on the stabiliser alone. The PBH test shows that every mode can be "
        f"moved by the PHR, so we place the poles: Level 1 targets for the short period and a phugoid damping of 0.5, and "
        f"we compute the gain K on the four states. At our trim the placement is exact to machine precision. The proof is "
        f"on the non-linear model: with the same wind shear, after 240 seconds the pitch attitude keeps only "
        f"{pct(n['decay_closed']['theta'], 2, lang)} of its peak deviation, against {pct(n['decay_open']['theta'], 0, lang)} "
        f"open loop, and the stabiliser moves by at most {num(np.rad2deg(n['dphr_peak_rad']), 2, lang)} degrees. Designed at "
        f"each failing point of the grid, the same method brings {fixed} of the {n5a['fail_level1']} to "
        f"Level 1 on every criterion. One honest limit: a slow altitude mode, with a time constant of about "
        f"{num(-1 / n['altitude_mode_eigenvalue'].real / 60, 0, lang)} minutes, remains, because A4 has no altitude to feed back.",
        f"La dernière question demande un retour d'état sur le seul PHR. Le test PBH montre que chaque mode est "
        f"commandable par le PHR ; on place donc les pôles : des cibles de niveau 1 pour l'oscillation d'incidence et un "
        f"amortissement de 0,5 pour la phugoïde, et l'on calcule le gain K sur les quatre états. La preuve se fait sur le modèle non linéaire : avec le même cisaillement, après "
        f"240 secondes l'assiette ne garde que {pct(n['decay_closed']['theta'], 2, lang)} de son écart maximal, contre "
        f"{pct(n['decay_open']['theta'], 0, lang)} en boucle ouverte, et le PHR bouge d'au plus "
        f"{num(np.rad2deg(n['dphr_peak_rad']), 2, lang)} degré. Calculée en chaque point défaillant de la grille, la même "
        f"méthode en ramène {fixed} sur {n5a['fail_level1']} au niveau 1 sur tous les critères. Une limite : il reste un mode lent d'altitude, de constante de temps d'environ "
        f"{num(-1 / n['altitude_mode_eigenvalue'].real / 60, 0, lang)} minutes, car A4 n'a pas d'altitude à boucler.")
    runs = [s.data.sel(model=m) for m in ("open loop", "closed loop")]
    labels = (t("open loop", "boucle ouverte"), t("closed loop", "boucle fermée"))
    return Slide("content", title, notes, bullets,
                 figure=lambda lang: figures.response(runs, lang, variable="theta", labels=labels))

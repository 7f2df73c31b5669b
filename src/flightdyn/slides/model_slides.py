"""Slides on the aircraft model and its trim (sessions 1 and 2), one function per finding.

Every function takes the :class:`~flightdyn.slides.facts.Facts` of an aircraft and a language
and returns a :class:`~flightdyn.slides.deck.Slide` whose numbers are read from the studies.
"""

from __future__ import annotations

import numpy as np

from flightdyn.slides import figures
from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import deg, g, le, num, pct, sci, tr, unit


def stall(F, lang):
    """Session 1 Q2: the lift curve and its stall."""
    t, s = tr(lang), F.studies["s1q2"]
    n = s.numbers
    a = unit(n["stall_alpha_deg"], 1, "°", lang).replace("\u00a0°", "°")
    clmax = max(n["cl_max"].values())
    title = t(f"The model stalls at α = {a}: lift is linear up to there, then falls",
              f"Le modèle décroche à α = {a} : la portance est linéaire jusque-là, puis chute")
    bullets = (t(f"Slope C_Lα = {num(n['cl_alpha_per_rad'], 2, lang)} /rad below the stall",
                 f"Pente C_Lα = {num(n['cl_alpha_per_rad'], 2, lang)} /rad avant le décrochage"),
               t(f"C_Lmax = {num(clmax, 2, lang)} with the PHR nose-down (20°)",
                 f"C_Lmax = {num(clmax, 2, lang)} avec le PHR à piquer (20°)"),
               t("The stall angle does not depend on the PHR", "L'incidence de décrochage ne dépend pas du PHR"))
    notes = t(
        f"Everything starts with the lift curve of equation 59. Below the stall the lift coefficient grows linearly with "
        f"the angle of attack, with a slope of {num(n['cl_alpha_per_rad'], 2, lang)} per radian for the {F.aircraft.name}. "
        f"The stall term, a power 4.2 of the distance to the zero-lift angle, then bends the curve down: the maximum is "
        f"at {a}. The tail deflection only shifts the curve up or down, by C_L delta times delta PHR, so the stall angle "
        f"is the same for every deflection; only the maximum lift changes, up to {num(clmax, 2, lang)} here. This one "
        f"non-linear term matters for the whole talk: it is why some points of the seed's grid have no equilibrium at all, "
        f"and why a linear model can only hold well below this angle. Keep {a} in mind: every trim we show sits far "
        f"below it, on the front side of the curve.",
        f"Tout part de la courbe de portance de l'équation 59. Avant le décrochage, le coefficient de portance croît "
        f"linéairement avec l'incidence, avec une pente de {num(n['cl_alpha_per_rad'], 2, lang)} par radian pour "
        f"{le(F.aircraft.name)}. Le terme de décrochage, une puissance 4,2 de l'écart à l'incidence de portance nulle, fait "
        f"ensuite chuter la courbe : le maximum est atteint à {a}. Le braquage du PHR ne fait que translater la courbe, de "
        f"C_L delta fois delta PHR, si bien que l'incidence de décrochage est la même pour tous les braquages ; seule la "
        f"portance maximale change, jusqu'à {num(clmax, 2, lang)} ici. Ce seul terme non linéaire compte pour tout "
        f"l'exposé : c'est lui qui prive certains points de la grille de tout équilibre, et lui qui limite le modèle "
        f"linéaire aux incidences bien plus faibles. Retenez {a} : tous nos équilibres sont loin en dessous.")
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.lift(s, lang))


def pitch(F, lang):
    """Session 1 Q3: C_m(α) and the static margin."""
    t, s = tr(lang), F.studies["s1q3"]
    slopes = s.numbers["cm_alpha_per_rad"]
    stable, strong = slopes["0.2"], slopes["1"]
    title = t("A positive static margin makes the aircraft stable in pitch: C_mα = −m_s C_Lwα",
              "Une marge statique positive rend l'avion stable en tangage : C_mα = −m_s C_Lwα")
    bullets = (t(f"m_s = 0.2: C_mα = {num(stable, 2, lang)} /rad; m_s = 1: {num(strong, 2, lang)} /rad",
                 f"m_s = 0,2 : C_mα = {num(stable, 2, lang)} /rad ; m_s = 1 : {num(strong, 2, lang)} /rad"),
               t("m_s = 0 is neutral, m_s < 0 unstable", "m_s = 0 est neutre, m_s < 0 instable"),
               t(f"C_m0 = {num(s.numbers['cm0'], 2, lang)}: the PHR must be deflected to trim",
                 f"C_m0 = {num(s.numbers['cm0'], 2, lang)} : il faut braquer le PHR pour équilibrer"))
    notes = t(
        f"The second ingredient is the pitching moment. With the tail fixed, the slope of C_m against the angle of attack "
        f"is minus the static margin times the wing lift slope. For the usual margin of 0.2 it is {num(stable, 2, lang)} per "
        f"radian, for a margin of 1 it is {num(strong, 2, lang)}: five times steeper. A negative slope is what stability "
        f"means: if a gust raises the angle of attack, the aircraft gets a nose-down moment that brings it back. At zero "
        f"margin the moment no longer changes with the angle, the aircraft is neutral; with a negative margin, the centre "
        f"of gravity behind the neutral point, the moment pushes the angle further away. Note also that C_m at zero lift "
        f"is {num(s.numbers['cm0'], 2, lang)}: without a tail deflection the aircraft cannot be in equilibrium, so every trim "
        f"needs a PHR angle. The static margin will come back on almost every slide that follows.",
        f"Deuxième ingrédient : le moment de tangage. PHR fixe, la pente de C_m en fonction de l'incidence vaut moins la "
        f"marge statique fois la pente de portance de l'aile. Pour la marge usuelle de 0,2 elle vaut {num(stable, 2, lang)} "
        f"par radian, pour une marge de 1 elle vaut {num(strong, 2, lang)} : cinq fois plus raide. Une pente négative, "
        f"c'est la définition de la stabilité : si une rafale augmente l'incidence, l'avion reçoit un moment piqueur qui "
        f"la ramène. À marge nulle le moment ne dépend plus de l'incidence, l'avion est neutre ; avec une marge négative, "
        f"centre de gravité en arrière du foyer, le moment éloigne encore l'incidence. Notez aussi que C_m à portance "
        f"nulle vaut {num(s.numbers['cm0'], 2, lang)} : sans braquage de l'empennage, aucun équilibre n'est possible, donc "
        f"chaque trim demande un angle de PHR. La marge statique reviendra sur presque toutes les planches suivantes.")
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.pitch_moment(s, lang))


def polar(F, lang):
    """Session 1 Q6: the trimmed polar and the maximum lift-to-drag ratio."""
    t, s = tr(lang), F.studies["s1q6"]
    (lo, hi) = F.summary["max_lift_to_drag"][:2]
    drop = hi["value"] / lo["value"] - 1.0
    title = t(f"Trimming costs efficiency: maximum L/D {num(lo['value'], 1, lang)} at m_s = {g(lo['static_margin'], lang)}, "
              f"{num(hi['value'], 1, lang)} at m_s = {g(hi['static_margin'], lang)}",
              f"Équilibrer coûte de la finesse : {num(lo['value'], 1, lang)} à m_s = {g(lo['static_margin'], lang)}, "
              f"{num(hi['value'], 1, lang)} à m_s = {g(hi['static_margin'], lang)}")
    spread = s.numbers["drag_spread_at_equal_lift"]
    bullets = (t(f"(L/D)max = {num(lo['value'], 2, lang)} at α_e = {deg(lo['alpha_rad'], 1, lang)} (m_s = {g(lo['static_margin'], lang)})",
                 f"Finesse max {num(lo['value'], 2, lang)} à α_e = {deg(lo['alpha_rad'], 1, lang)} (m_s = {g(lo['static_margin'], lang)})"),
               t(f"{pct(drop, 0, lang)} with m_s = {g(hi['static_margin'], lang)}", f"{pct(drop, 0, lang)} avec m_s = {g(hi['static_margin'], lang)}"),
               t(f"Up to {pct(spread, 0, lang)} more drag at equal trimmed lift",
                 f"Jusqu'à {pct(spread, 0, lang)} de traînée en plus à portance égale"))
    notes = t(
        f"Now we combine lift, drag and moment: for every angle of attack we set the PHR that cancels the moment, and we "
        f"plot the trimmed lift against the trimmed drag. This trimmed polar is what the aircraft really flies. Its tangent "
        f"from the origin gives the best lift-to-drag ratio: {num(lo['value'], 2, lang)} for a static margin of "
        f"{g(lo['static_margin'], lang)}, at an angle of attack of {deg(lo['alpha_rad'], 1, lang)}. With a margin of "
        f"{g(hi['static_margin'], lang)} it falls to {num(hi['value'], 2, lang)}, that is {pct(drop, 0, lang)}. The reason "
        f"is the tail: a more stable aircraft needs a larger nose-up deflection, the tail pushes down, the wing must carry "
        f"that extra load, and the induced drag of both surfaces grows. At equal trimmed lift the drag differs by up to "
        f"{pct(spread, 0, lang)} between the two margins. So stability is paid in fuel: this is the first price of the "
        f"static margin, and not the last one.",
        f"Combinons maintenant portance, traînée et moment : pour chaque incidence on prend le PHR qui annule le moment, "
        f"et l'on trace la portance équilibrée en fonction de la traînée équilibrée. Cette polaire équilibrée est celle que "
        f"l'avion vole vraiment. Sa tangente issue de l'origine donne la finesse maximale : {num(lo['value'], 2, lang)} pour "
        f"une marge statique de {g(lo['static_margin'], lang)}, à une incidence de {deg(lo['alpha_rad'], 1, lang)}. Avec "
        f"une marge de {g(hi['static_margin'], lang)} elle tombe à {num(hi['value'], 2, lang)}, soit {pct(drop, 0, lang)}. "
        f"La raison est l'empennage : un avion plus stable demande un braquage plus cabreur, l'empennage déporte vers le "
        f"bas, l'aile doit porter cette charge en plus, et la traînée induite des deux surfaces augmente. À portance "
        f"équilibrée égale, la traînée diffère jusqu'à {pct(spread, 0, lang)} entre les deux marges. La stabilité se paie "
        f"donc en carburant : premier prix de la marge statique, et pas le dernier.")
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.polar(s, lang))


def trim_grid(F, lang):
    """Session 2 Q1 and Q5: the statuses of the 160 trims and the thrust needed."""
    t = tr(lang)
    c = F.summary["trim_counts"]
    total = sum(c.values())
    q1 = F.numbers("s1q1")
    p = F.point
    title = t(f"{c['ok']} of the {total} points of the seed grid can be trimmed; {c['no-equilibrium']} have no equilibrium",
              f"{c['ok']} des {total} points de la grille s'équilibrent ; {c['no-equilibrium']} n'ont aucun équilibre")
    bullets = (t(f"{c['thrust-limited']} points need δ_th > 1 (thrust-limited)", f"{c['thrust-limited']} points demandent δ_th > 1"),
               t(f"{c['no-equilibrium']} points need more lift than the stall allows",
                 f"{c['no-equilibrium']} points demandent plus de portance que le décrochage n'en donne"),
               t(f"F_max × {num(q1['altitude_ratio'], 2, lang)} from 3000 to 10000 m",
                 f"F_max × {num(q1['altitude_ratio'], 2, lang)} de 3000 à 10000 m"))
    notes = t(
        f"Session 2 solves the trim on the seed's grid: eight altitudes, five Mach numbers, two static margins and two "
        f"masses, {total} points. We solve the full non-linear equations, with a status for each point. {c['ok']} points "
        f"are ordinary equilibria. {c['thrust-limited']} exist but would need more than full throttle: the drag at high "
        f"speed exceeds the maximum thrust, which itself falls with altitude, multiplied by {num(q1['altitude_ratio'], 2, lang)} "
        f"between 3000 and 10000 metres, exactly the density ratio to the power 0.6. And {c['no-equilibrium']} points have no "
        f"equilibrium at all: slow, high and heavy, they need more lift than the trimmed lift curve can give before it "
        f"stalls. A solver that returns its last iterate there would hand you a false trim; ours says so. The figure shows "
        f"the thrust needed for level flight at m_s {g(p['static_margin'], lang)} and k_m {g(p['mass_coeff'], lang)}, with its "
        f"minimum near the speed of best lift-to-drag ratio.",
        f"La séance 2 résout le trim sur la grille du sujet : huit altitudes, cinq Mach, deux marges statiques et deux "
        f"masses, soit {total} points. On résout les équations non linéaires complètes, avec un statut par point. "
        f"{c['ok']} points sont des équilibres ordinaires. {c['thrust-limited']} existent mais demanderaient plus que la "
        f"pleine poussée : à grande vitesse la traînée dépasse la poussée maximale, qui diminue elle-même avec l'altitude, "
        f"multipliée par {num(q1['altitude_ratio'], 2, lang)} entre 3000 et 10000 mètres, exactement le rapport des densités "
        f"à la puissance 0,6. Et {c['no-equilibrium']} points n'ont aucun équilibre : lents, hauts et lourds, ils demandent "
        f"plus de portance que la courbe de portance équilibrée n'en donne avant le décrochage. Un solveur qui rendrait là "
        f"sa dernière itération donnerait un faux trim ; le nôtre le signale. La figure montre la poussée nécessaire au "
        f"palier à m_s {g(p['static_margin'], lang)} et k_m {g(p['mass_coeff'], lang)}, minimale près de la finesse maximale.")
    return Slide("content", title, notes, bullets,
                 figure=lambda lang: figures.thrust_needed(F.studies["s2q1"], lang, p))


def dphr(F, lang):
    """Session 1 Q4: the trim deflection and its slope in α_e."""
    t, s = tr(lang), F.studies["s1q4"]
    sl = s.numbers["slope"]["Vt x1"]
    title = t("The more stable the aircraft, the more nose-up PHR each degree of α_e costs",
              "Plus l'avion est stable, plus chaque degré d'incidence demande de PHR cabreur")
    bullets = (t(f"dδ_PHRe/dα_e = {num(sl['ms 0.2'], 2, lang)} at m_s = 0.2", f"dδ_PHRe/dα_e = {num(sl['ms 0.2'], 2, lang)} à m_s = 0,2"),
               t(f"{num(sl['ms 1'], 2, lang)} at m_s = 1, 0 at m_s = 0", f"{num(sl['ms 1'], 2, lang)} à m_s = 1, 0 à m_s = 0"),
               t(f"Half the tail volume: {deg(np.deg2rad(s.numbers['dphr_at_alpha0_deg']['Vt x0.5']), 1, lang)} instead of "
                 f"{deg(np.deg2rad(s.numbers['dphr_at_alpha0_deg']['Vt x1']), 1, lang)} at α0",
                 f"Volume d'empennage divisé par 2 : {deg(np.deg2rad(s.numbers['dphr_at_alpha0_deg']['Vt x0.5']), 1, lang)} au lieu de "
                 f"{deg(np.deg2rad(s.numbers['dphr_at_alpha0_deg']['Vt x1']), 1, lang)} en α0"))
    notes = t(
        f"To trim we need C_m equal to zero, which gives the PHR deflection as a straight line in the trim angle of attack. "
        f"Its slope is minus the static margin times the wing lift slope, divided by the tail volume times the tail lift "
        f"slope. For a margin of 0.2 it is {num(sl['ms 0.2'], 2, lang)}: each extra degree of angle of attack costs a fifth of "
        f"a degree of nose-up stabiliser. For a margin of 1 it is {num(sl['ms 1'], 2, lang)}, five times more; at zero margin "
        f"the deflection does not depend on the angle, and with a negative margin the slope reverses. The tail volume scales every deflection: with half the volume, the deflection at the "
        f"zero-lift angle doubles. This is the mechanism behind the loss of efficiency we will see: a stable aircraft "
        f"flies with its tail pushing down harder as the angle of attack grows.",
        f"Pour équilibrer il faut C_m nul, ce qui donne le braquage du PHR comme une droite en fonction de l'incidence "
        f"d'équilibre. Sa pente vaut moins la marge statique fois la pente de portance de l'aile, divisée par le volume "
        f"d'empennage fois la pente de portance de l'empennage. Pour une marge de 0,2 elle vaut {num(sl['ms 0.2'], 2, lang)} : "
        f"chaque degré d'incidence en plus coûte un cinquième de degré de PHR cabreur. Pour une marge de 1 elle vaut "
        f"{num(sl['ms 1'], 2, lang)}, cinq fois plus ; à marge nulle le braquage ne dépend plus de l'incidence, et avec une "
        f"marge négative la pente s'inverse. Le volume d'empennage fixe "
        f"l'échelle de tous les braquages : avec un volume moitié, le braquage à l'incidence de portance nulle double. "
        f"C'est le mécanisme de la perte de finesse que nous allons voir : un avion stable vole avec un empennage qui "
        f"déporte de plus en plus quand l'incidence augmente.")
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.trim_dphr(s, lang))


def trimmed_lift(F, lang):
    """Session 1 Q5: the trimmed lift and its maximum."""
    t, s = tr(lang), F.studies["s1q5"]
    n = s.numbers
    lo, hi = n["cle_max"]["0.2"], n["cle_max"]["1"]
    title = t(f"A larger static margin lowers the maximum trimmed lift from {num(lo, 2, lang)} to {num(hi, 2, lang)}",
              f"Une marge statique plus grande abaisse la portance équilibrée maximale de {num(lo, 2, lang)} à {num(hi, 2, lang)}")
    bullets = (t(f"Trimmed slope {num(n['slope_per_rad']['0.2'], 2, lang)} /rad (m_s = 0.2), {num(n['slope_per_rad']['1'], 2, lang)} /rad (m_s = 1)",
                 f"Pente équilibrée {num(n['slope_per_rad']['0.2'], 2, lang)} /rad (m_s = 0,2), {num(n['slope_per_rad']['1'], 2, lang)} /rad (m_s = 1)"),
               t(f"Maximum at α_e = {num(n['alpha_cle_max_deg']['0.2'], 1, lang)}° and {num(n['alpha_cle_max_deg']['1'], 1, lang)}°",
                 f"Maximum à α_e = {num(n['alpha_cle_max_deg']['0.2'], 1, lang)}° et {num(n['alpha_cle_max_deg']['1'], 1, lang)}°"),
               t(f"{pct(hi / lo - 1, 0, lang)} of lift: a higher minimum speed", f"{pct(hi / lo - 1, 0, lang)} de portance : une vitesse minimale plus haute"))
    notes = t(
        f"Put that deflection back into the lift: the tail's download is subtracted from the wing's lift. The trimmed lift "
        f"curve is therefore flatter than the untrimmed one, and flatter still for a stable aircraft: its slope is "
        f"{num(n['slope_per_rad']['0.2'], 2, lang)} per radian with a margin of 0.2 and {num(n['slope_per_rad']['1'], 2, lang)} "
        f"with a margin of 1. Its maximum falls too, from {num(lo, 2, lang)} to {num(hi, 2, lang)}, that is "
        f"{pct(hi / lo - 1, 0, lang)}, reached near {num(n['alpha_cle_max_deg']['0.2'], 1, lang)} degrees. Since the minimum "
        f"level-flight speed goes as one over the square root of the maximum lift, the stable aircraft must fly faster "
        f"before it runs out of lift. This maximum is also the boundary of the trim: every point of the grid that would "
        f"need more trimmed lift has no equilibrium at all, and the number of such points grows with the static margin. "
        f"We will meet this boundary again on the grid of session 2.",
        f"Réinjectons ce braquage dans la portance : la déportance de l'empennage se retranche de la portance de l'aile. "
        f"La courbe de portance équilibrée est donc moins raide que la courbe non équilibrée, et encore moins pour un avion "
        f"stable : sa pente vaut {num(n['slope_per_rad']['0.2'], 2, lang)} par radian avec une marge de 0,2 et "
        f"{num(n['slope_per_rad']['1'], 2, lang)} avec une marge de 1. Son maximum baisse aussi, de {num(lo, 2, lang)} à "
        f"{num(hi, 2, lang)}, soit {pct(hi / lo - 1, 0, lang)}, atteint vers {num(n['alpha_cle_max_deg']['0.2'], 1, lang)} "
        f"degrés. Comme la vitesse minimale de palier varie comme un sur la racine de la portance maximale, l'avion stable "
        f"doit voler plus vite avant de manquer de portance. Ce maximum est aussi la frontière du trim : tout point de la "
        f"grille qui demanderait davantage de portance équilibrée n'a aucun équilibre, et ces points sont plus nombreux "
        f"quand la marge statique augmente. Nous retrouverons cette frontière sur la grille de la séance 2.")
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.trimmed_lift(s, lang))


def small_alpha(F, lang):
    """Session 2 Q3: the graphical (small-α) method against the numerical trim."""
    t, s = tr(lang), F.studies["s2q3"]
    c, err = s.numbers["chosen"], s.numbers["max_errors"]
    title = t(f"The small-α method is within {num(np.rad2deg(err['alpha']), 2, lang)}° of the exact trim on every point",
              f"La méthode « α petit » reste à {num(np.rad2deg(err['alpha']), 2, lang)}° du trim exact sur tous les points")
    rows = (("C_L", num(c["cl_small"], 4, lang), num(c["cl_trim"], 4, lang)),
            ("α_e", deg(c["alpha_small"], 2, lang), deg(c["alpha_trim"], 2, lang)),
            ("δ_PHRe", deg(c["dphr_small"], 2, lang), deg(c["dphr_trim"], 2, lang)),
            ("δ_th", num(c["dth_small"], 3, lang), num(c["dth_trim"], 3, lang)))
    table = Table((t("quantity", "grandeur"), t("small α", "α petit"), t("exact trim", "trim exact")), rows)
    bullets = (t(f"Worst case on the grid: {num(np.rad2deg(err['dphr']), 2, lang)}° of δ_PHRe",
                 f"Pire cas sur la grille : {num(np.rad2deg(err['dphr']), 2, lang)}° de δ_PHRe"),
               t(f"δ_th within {pct(err['dth_rel'], 1, lang)}", f"δ_th à {pct(err['dth_rel'], 1, lang)} près"),
               t("It neglects F sin α in the lift equation", "Elle néglige F sin α dans l'équation de sustentation"))
    notes = t(
        f"Is the non-linearity needed to trim? The course's graphical method says almost not. With a small angle of attack, "
        f"the lift equation gives C_L equals m g over the dynamic pressure times the area: {num(c['cl_small'], 4, lang)} at "
        f"our point, against {num(c['cl_trim'], 4, lang)} for the exact trim. Reading the angle of attack, the deflection and "
        f"the drag on the session-1 curves then gives the whole trim: {deg(c['alpha_small'], 2, lang)} against "
        f"{deg(c['alpha_trim'], 2, lang)}, and a throttle of {num(c['dth_small'], 3, lang)} against {num(c['dth_trim'], 3, lang)}. "
        f"Over all the ordinary points of the grid the method is never more than {num(np.rad2deg(err['alpha']), 2, lang)} "
        f"degrees off in angle of attack and {pct(err['dth_rel'], 1, lang)} in throttle. What it neglects is the thrust's "
        f"share of the lift, F sin alpha, small at these angles. So at the trim, linear thinking is excellent; the "
        f"question is what happens when the aircraft moves away from it.",
        f"Faut-il le non-linéaire pour équilibrer ? La méthode graphique du cours dit presque non. À petite incidence, "
        f"l'équation de sustentation donne C_L égal à m g sur la pression dynamique fois la surface : {num(c['cl_small'], 4, lang)} "
        f"à notre point, contre {num(c['cl_trim'], 4, lang)} pour le trim exact. Lire ensuite l'incidence, le braquage et la "
        f"traînée sur les courbes de la séance 1 donne tout le trim : {deg(c['alpha_small'], 2, lang)} contre "
        f"{deg(c['alpha_trim'], 2, lang)}, et une manette de {num(c['dth_small'], 3, lang)} contre {num(c['dth_trim'], 3, lang)}. "
        f"Sur tous les points ordinaires de la grille, la méthode ne s'écarte jamais de plus de "
        f"{num(np.rad2deg(err['alpha']), 2, lang)} degré en incidence et de {pct(err['dth_rel'], 1, lang)} en manette. Ce "
        f"qu'elle néglige, c'est la part de la poussée dans la portance, F sinus alpha, faible à ces incidences. Au trim, "
        f"raisonner linéaire est donc excellent ; toute la question est de savoir ce qui se passe quand l'avion s'en écarte.")
    return Slide("content", title, notes, bullets, table=table)


def trim_drift(F, lang):
    """Session 2 Q4: the non-linear model released at the trim stays there."""
    t, s = tr(lang), F.studies["s2q4"]
    d = s.numbers["drift"]
    title = t(f"Released at the trim, the non-linear model stays level: {sci(d['h_G'], 1, lang)} m of altitude change in 100 s",
              f"Lâché au trim, le modèle non linéaire reste en palier : {sci(d['h_G'], 1, lang)} m d'écart d'altitude en 100 s")
    rows = (("h_G (m)", sci(d["h_G"], 1, lang)), ("V_a (m/s)", sci(d["V_a"], 1, lang)), ("α (rad)", sci(d["alpha"], 1, lang)),
            ("θ (rad)", sci(d["theta"], 1, lang)), ("q (rad/s)", sci(d["q"], 1, lang)))
    table = Table((t("state", "état"), t("max deviation in 100 s", "écart max en 100 s")), rows)
    bullets = (t(f"{num(s.numbers['distance_m'] / 1000, 1, lang)} km flown, controls held",
                 f"{num(s.numbers['distance_m'] / 1000, 1, lang)} km parcourus, commandes fixes"),
               t("The trim is an equilibrium to the integrator's accuracy", "Le trim est un équilibre à la précision de l'intégrateur"),
               t("Residual of the equations below 10⁻⁹", "Résidu des équations inférieur à 10⁻⁹"))
    notes = t(
        f"Before we trust any linear model we check the equilibrium itself, with the full non-linear equations. We start "
        f"the model exactly at our trim, hold the stabiliser and the throttle, and let it fly for 100 seconds, about "
        f"{num(s.numbers['distance_m'] / 1000, 1, lang)} kilometres. If the trim were slightly wrong, the aircraft would start "
        f"a phugoid and drift by metres. Instead the altitude moves by {sci(d['h_G'], 1, lang)} metres and the airspeed by "
        f"{sci(d['V_a'], 1, lang)} metres per second: these are round-off errors of the integrator, not physics. This matters "
        f"for the rest of the argument, because every comparison we make between the linear and the non-linear models "
        f"starts from this point: whatever difference we find afterwards comes from the linearisation and from the "
        f"disturbance, not from a bad trim. It is also our answer to a classic question, how do you know your trim is "
        f"right? We flew it, and it stayed.",
        f"Avant de croire un modèle linéaire, on vérifie l'équilibre lui-même, avec les équations non linéaires complètes. "
        f"On lance le modèle exactement au trim, PHR et manette fixes, et on le laisse voler 100 secondes, soit environ "
        f"{num(s.numbers['distance_m'] / 1000, 1, lang)} kilomètres. Si le trim était un peu faux, l'avion partirait en "
        f"phugoïde et dériverait de plusieurs mètres. Au lieu de cela, l'altitude varie de {sci(d['h_G'], 1, lang)} mètre et "
        f"la vitesse de {sci(d['V_a'], 1, lang)} mètre par seconde : ce sont des erreurs d'arrondi de l'intégrateur, pas de la "
        f"physique. C'est important pour la suite, car toutes nos comparaisons entre modèle linéaire et non linéaire partent "
        f"de ce point : les écarts que nous trouverons viennent de la linéarisation et de la perturbation, pas d'un mauvais "
        f"trim. C'est aussi notre réponse à une question classique : comment savez-vous que votre trim est juste ? Nous "
        f"l'avons fait voler, et il est resté en palier.")
    return Slide("content", title, notes, bullets, table=table)

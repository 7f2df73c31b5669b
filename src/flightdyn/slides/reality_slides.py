"""The reality storyline's slides: the course model against the real aircraft's limits (OpenAP,
CS-25), OpenAP's drag and thrust, JSBSim's modes and the textbook approximations — the numbers of
the report's section "How real is the model?" (:mod:`flightdyn.studies.validity`)."""

from __future__ import annotations

from functools import lru_cache

from flightdyn.core.errors import InputError
from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.text import g, le, num, pct, tr


@lru_cache(maxsize=8)
def validity(aircraft) -> dict:
    """The validity studies of the report, by key (``v1`` … ``v4``); JSBSim's (``v3``) is required."""
    from flightdyn.studies.validity import validity_studies

    found = {s.key: s for s in validity_studies(aircraft)}
    if "v3" not in found:
        raise InputError("the reality storyline compares the modes with JSBSim, which could not run here: "
                         "install jsbsim (pip) or choose another storyline")
    return found


def _v(F, key):
    return validity(F.aircraft)[key].numbers


def limits(F, lang):
    """v1: the real limits, and the grid points beyond them."""
    t = tr(lang)
    n = _v(F, "v1")
    lim, grid = n["limits"], n["grid"]
    reasons = ", ".join(f"{v} {k}" for k, v in grid["by_reason"].items()) or t("none", "aucun")
    title = t(f"{grid['outside']} of the {grid['points']} grid points lie outside the real {F.aircraft.name}'s envelope",
              f"{grid['outside']} des {grid['points']} points de la grille sont hors du domaine réel de {le(F.aircraft.name)}")
    rows = (("M_MO", num(lim["mmo"], 2, lang)), ("V_MO (CAS)", f"{num(lim['vmo_kt'], 0, lang)} kt"),
            (t("ceiling", "plafond"), f"{num(lim['ceiling_m'], 0, lang)} m"),
            ("MTOW / OEW", f"{num(lim['mtow_kg'] / 1000, 1, lang)} / {num(lim['oew_kg'] / 1000, 1, lang)} t"),
            (t("load factor (CS-25.337)", "facteur de charge (CS-25.337)"), f"+{num(lim['load_factor_limit'], 1, lang)} g"))
    table = Table((t("limit", "limite"), t("value", "valeur")), rows)
    bullets = (t(f"Outside: {reasons}", f"Hors domaine : {reasons}"),
               t("Source: OpenAP aircraft data, CS-25", "Source : données avion d'OpenAP, CS-25"),
               t("The course model knows none of these limits", "Le modèle du cours ne connaît aucune de ces limites"))
    notes = t(
        f"Our axis is reality: how far can we trust the course model of the {F.aircraft.full_name} when we set it "
        f"against the real aircraft? We start with the limits. The real aircraft is certified to a maximum operating "
        f"Mach of {num(lim['mmo'], 2, lang)}, a maximum operating speed of {num(lim['vmo_kt'], 0, lang)} knots calibrated, a "
        f"ceiling of {num(lim['ceiling_m'], 0, lang)} metres and a limit load factor of {num(lim['load_factor_limit'], 1, lang)} "
        f"g, from OpenAP's aircraft data and the certification rules CS-25. The seed's model knows none of them: it "
        f"trims wherever the equations balance. On the course grid, {grid['outside']} of the {grid['points']} points are "
        f"outside the real envelope ({reasons}), low and fast, where the model still finds an equilibrium. We keep them, "
        f"because the course asks for them, but we flag them, and every comparison that follows uses only points inside "
        f"the real envelope. The table lists the five limits.",
        f"Notre axe est la réalité : jusqu'où croire le modèle du cours de {le(F.aircraft.full_name)} face à l'avion réel ? "
        f"Commençons par les limites. L'avion réel est certifié à un Mach maximal d'utilisation de {num(lim['mmo'], 2, lang)}, "
        f"une vitesse maximale d'utilisation de {num(lim['vmo_kt'], 0, lang)} nœuds conventionnels, un plafond de "
        f"{num(lim['ceiling_m'], 0, lang)} mètres et un facteur de charge limite de {num(lim['load_factor_limit'], 1, lang)} g, "
        f"d'après les données avion d'OpenAP et le règlement de certification CS-25. Le modèle du sujet n'en connaît "
        f"aucune : il s'équilibre partout où les équations le permettent. Sur la grille du cours, {grid['outside']} des "
        f"{grid['points']} points sont hors du domaine réel ({reasons}), bas et rapides, là où le modèle trouve encore un "
        f"équilibre. Nous les gardons, car le cours les demande, mais nous les signalons, et toutes les comparaisons "
        f"suivantes n'utilisent que des points du domaine réel.")
    return Slide("content", title, notes, bullets, table=table)


def drag(F, lang):
    """v2: the model's drag and thrust against OpenAP at the same trims."""
    t = tr(lang)
    n = _v(F, "v2")
    d, th, thc = n["ratios"]["drag_ratio"], n["ratios"]["thrust_ratio_cruise"], n["ratios"]["thrust_ratio_climb"]
    title = t(f"The course model has {num(d['median'], 2, lang)} times OpenAP's drag, and {num(th['median'], 2, lang)} times its cruise thrust",
              f"Le modèle du cours a {num(d['median'], 2, lang)} fois la traînée d'OpenAP, et {num(th['median'], 2, lang)} fois sa poussée de croisière")
    rows = ((t("drag", "traînée"), num(d["median"], 2, lang), f"{num(d['min'], 2, lang)}–{num(d['max'], 2, lang)}"),
            (t("max thrust / cruise", "poussée max / croisière"), num(th["median"], 2, lang), f"{num(th['min'], 2, lang)}–{num(th['max'], 2, lang)}"),
            (t("max thrust / climb", "poussée max / montée"), num(thc["median"], 2, lang), f"{num(thc['min'], 2, lang)}–{num(thc['max'], 2, lang)}"))
    table = Table((t("model / OpenAP", "modèle / OpenAP"), t("median", "médiane"), t("range", "plage")), rows)
    bullets = (t("Same mass, altitude and true airspeed", "Même masse, altitude et vitesse propre"),
               t("Trims inside the real envelope only", "Trims du domaine réel seulement"),
               t("Too much drag, balanced by too much thrust", "Trop de traînée, compensée par trop de poussée"))
    notes = t(
        f"Next, performance, against OpenAP, an open model of drag and thrust fitted to real aircraft. At the same mass, "
        f"altitude and true airspeed, on the trims of the course grid inside the real envelope, the course model's drag "
        f"is {num(d['median'], 2, lang)} times OpenAP's clean drag in the median, from {num(d['min'], 2, lang)} to "
        f"{num(d['max'], 2, lang)}. The course model is therefore a draggy airliner. Its maximum thrust is also larger: "
        f"{num(th['median'], 2, lang)} times OpenAP's cruise thrust and {num(thc['median'], 2, lang)} times its climb thrust. "
        f"The two errors partly cancel: the throttle settings of the course trims look plausible, but for the wrong "
        f"reason. For our talk this matters in one place: the thrust-limited points of session 2 and the turn limits are "
        f"set by thrust against drag, so they are right in shape but not in value. The stability and the modes, on the "
        f"other hand, do not depend on the drag level much, as the next slides show.",
        f"Ensuite les performances, face à OpenAP, un modèle ouvert de traînée et de poussée ajusté sur des avions réels. "
        f"À même masse, altitude et vitesse propre, sur les trims de la grille du cours situés dans le domaine réel, la "
        f"traînée du modèle du cours vaut en médiane {num(d['median'], 2, lang)} fois la traînée lisse d'OpenAP, de "
        f"{num(d['min'], 2, lang)} à {num(d['max'], 2, lang)}. Le modèle du cours est donc un avion qui traîne. Sa poussée "
        f"maximale est aussi plus grande : {num(th['median'], 2, lang)} fois la poussée de croisière d'OpenAP et "
        f"{num(thc['median'], 2, lang)} fois sa poussée de montée. Les deux erreurs se compensent en partie : les réglages "
        f"de manette des trims semblent plausibles, mais pour une mauvaise raison. Cela compte à un endroit : les points à poussée insuffisante de la séance 2 et les limites de virage opposent poussée et traînée, "
        f"ils sont justes en forme mais pas en valeur.")
    return Slide("content", title, notes, bullets, table=table)


def polar(F, lang):
    """v2: maximum L/D and the fitted polar against OpenAP's."""
    t = tr(lang)
    n = _v(F, "v2")
    ld, p = n["ld_max"], n["polar"]
    title = t(f"Maximum L/D {num(ld['seed'], 1, lang)} (course) vs {num(ld['openap'], 1, lang)} (OpenAP): a zero-lift drag {num(p['seed_cd0'] / p['openap_cd0'], 1, lang)} times larger",
              f"Finesse max {num(ld['seed'], 1, lang)} (cours) contre {num(ld['openap'], 1, lang)} (OpenAP) : une traînée à portance nulle {num(p['seed_cd0'] / p['openap_cd0'], 1, lang)} fois plus grande")
    rows = (("C_D0", num(p["seed_cd0"], 4, lang), num(p["openap_cd0"], 4, lang)),
            ("k", num(p["seed_k"], 4, lang), num(p["openap_k"], 4, lang)),
            (t("max L/D", "finesse max"), num(ld["seed"], 1, lang), num(ld["openap"], 1, lang)),
            (t("C_L at max L/D", "C_L à la finesse max"), num(ld["cl_seed"], 2, lang), num(ld["cl_openap"], 2, lang)))
    table = Table(("", t("course model", "modèle du cours"), "OpenAP"), rows)
    bullets = (t("Polar fitted as C_D = C_D0 + k C_L²", "Polaire ajustée en C_D = C_D0 + k C_L²"),
               t(f"Induced term close: k {num(p['seed_k'], 3, lang)} vs {num(p['openap_k'], 3, lang)}",
                 f"Terme induit proche : k {num(p['seed_k'], 3, lang)} contre {num(p['openap_k'], 3, lang)}"),
               t("The difference is the profile drag", "L'écart vient de la traînée de profil"))
    notes = t(
        f"Where does the extra drag come from? We fit the course model's trimmed polar with the classic parabola, C_D "
        f"equals C_D0 plus k C_L squared, and compare it with OpenAP's. The induced-drag factor k is close, "
        f"{num(p['seed_k'], 4, lang)} against {num(p['openap_k'], 4, lang)}: the wing's aspect ratio is treated consistently. "
        f"The zero-lift drag is the difference: {num(p['seed_cd0'], 4, lang)} in the course model against "
        f"{num(p['openap_cd0'], 4, lang)} for OpenAP, {num(p['seed_cd0'] / p['openap_cd0'], 1, lang)} times larger, because the "
        f"course's drag coefficients are textbook values rather than the clean aircraft's. As a result the maximum "
        f"lift-to-drag ratio is {num(ld['seed'], 1, lang)} in the course model against {num(ld['openap'], 1, lang)} for OpenAP, "
        f"reached at a higher lift coefficient, {num(ld['cl_seed'], 2, lang)} against {num(ld['cl_openap'], 2, lang)}. So our "
        f"session-1 numbers on efficiency should be read as trends: the effect of the static margin is real, the absolute "
        f"level is pessimistic. The session-2 thrust-limited points are affected in the same way.",
        f"D'où vient la traînée en trop ? Nous ajustons la polaire équilibrée du modèle du cours par la parabole "
        f"classique, C_D égale C_D0 plus k C_L au carré, et la comparons à celle d'OpenAP. Le coefficient de traînée "
        f"induite k est proche, {num(p['seed_k'], 4, lang)} contre {num(p['openap_k'], 4, lang)} : l'allongement de l'aile "
        f"est traité de façon cohérente. La traînée à portance nulle fait la différence : {num(p['seed_cd0'], 4, lang)} pour "
        f"le modèle du cours contre {num(p['openap_cd0'], 4, lang)} pour OpenAP, {num(p['seed_cd0'] / p['openap_cd0'], 1, lang)} "
        f"fois plus, car les coefficients de traînée du cours sont des valeurs de manuel et non celles de l'avion lisse. "
        f"La finesse maximale vaut donc {num(ld['seed'], 1, lang)} pour le modèle du cours contre {num(ld['openap'], 1, lang)} "
        f"pour OpenAP, atteinte à un coefficient de portance plus élevé, {num(ld['cl_seed'], 2, lang)} contre "
        f"{num(ld['cl_openap'], 2, lang)}. Nos chiffres de finesse de la séance 1 se lisent donc comme des tendances : "
        f"l'effet de la marge statique est réel, le niveau absolu est pessimiste.")
    return Slide("content", title, notes, bullets, table=table)


def _jsbsim_points(F):
    n = _v(F, "v3")
    return n["points"]


def short_period(F, lang):
    """v3: the short period against JSBSim at the seed's margin and at JSBSim's own margin."""
    t = tr(lang)
    pts = _jsbsim_points(F)
    p0, p1 = pts[0], pts[1]
    model = validity(F.aircraft)["v3"].title["en"].split("JSBSim's ")[-1]
    title = t(f"With JSBSim's static margin ({g(round(p1['m_s'], 2), lang)}) the short-period frequency matches: {num(p1['sp_wn seed'], 2, lang)} vs {num(p1['sp_wn JSBSim'], 2, lang)} rad/s",
              f"Avec la marge statique de JSBSim ({g(round(p1['m_s'], 2), lang)}) la pulsation d'incidence concorde : {num(p1['sp_wn seed'], 2, lang)} contre {num(p1['sp_wn JSBSim'], 2, lang)} rad/s")
    rows = tuple((g(round(p["m_s"], 2), lang), num(p["sp_wn seed"], 2, lang), num(p["sp_wn JSBSim"], 2, lang),
                  num(p["sp_zeta seed"], 2, lang), num(p["sp_zeta JSBSim"], 2, lang)) for p in (p0, p1))
    table = Table(("m_s", t("ω_sp model", "ω_sp modèle"), "ω_sp JSBSim", t("ζ_sp model", "ζ_sp modèle"), "ζ_sp JSBSim"), rows)
    bullets = (t(f"{num(p0['altitude_m'], 0, lang)} m, M {g(p0['mach'], lang)}, {num(p0['mass_kg'] / 1000, 1, lang)} t",
                 f"{num(p0['altitude_m'], 0, lang)} m, M {g(p0['mach'], lang)}, {num(p0['mass_kg'] / 1000, 1, lang)} t"),
               t(f"JSBSim's {model}, linearised by FGLinearization", f"{le(model, True)} de JSBSim, linéarisé par FGLinearization"),
               t("The course model is better damped", "Le modèle du cours est mieux amorti"))
    notes = t(
        f"Now the dynamics, against JSBSim, an open flight simulator whose {model} model we trim and linearise at the "
        f"same mass, altitude and Mach: {num(p0['altitude_m'], 0, lang)} metres, Mach {g(p0['mach'], lang)}. With the "
        f"course's usual margin of {g(p0['m_s'], lang)}, the short-period frequency is {num(p0['sp_wn seed'], 2, lang)} radians "
        f"per second against {num(p0['sp_wn JSBSim'], 2, lang)} for JSBSim. But JSBSim's aircraft file has a much larger "
        f"static margin, about {num(p1['m_s'], 2, lang)}. Given that margin, the course model gives "
        f"{num(p1['sp_wn seed'], 2, lang)} radians per second: the frequencies meet, which confirms what we argued in "
        f"session 2, that the short-period frequency is set by the static margin. The damping does not meet: "
        f"{num(p1['sp_zeta seed'], 2, lang)} in the course model against {num(p1['sp_zeta JSBSim'], 2, lang)} in JSBSim, "
        f"because the course's pitch damping comes from the tail volume alone. Our handling verdicts on damping are "
        f"therefore on the optimistic side: a real airliner would need more artificial damping than the course model suggests.",
        f"Passons à la dynamique, face à JSBSim, un simulateur de vol ouvert dont nous équilibrons et linéarisons le "
        f"modèle {model} à même masse, altitude et Mach : {num(p0['altitude_m'], 0, lang)} mètres, Mach {g(p0['mach'], lang)}. "
        f"Avec la marge usuelle du cours, {g(p0['m_s'], lang)}, la pulsation d'incidence vaut {num(p0['sp_wn seed'], 2, lang)} "
        f"radian par seconde contre {num(p0['sp_wn JSBSim'], 2, lang)} pour JSBSim. Mais le fichier avion de JSBSim a une "
        f"marge statique bien plus grande, environ {num(p1['m_s'], 2, lang)}. Avec cette marge, le modèle du cours donne "
        f"{num(p1['sp_wn seed'], 2, lang)} radians par seconde : les pulsations se rejoignent, ce qui confirme ce que nous "
        f"avons montré en séance 2, la pulsation d'incidence est fixée par la marge statique. L'amortissement, lui, ne se "
        f"rejoint pas : {num(p1['sp_zeta seed'], 2, lang)} pour le modèle du cours contre {num(p1['sp_zeta JSBSim'], 2, lang)} "
        f"pour JSBSim, car l'amortissement en tangage du cours vient du seul volume d'empennage. Nos verdicts sur "
        f"l'amortissement sont donc plutôt optimistes.")
    return Slide("content", title, notes, bullets, table=table)


def phugoid(F, lang):
    """v3: the phugoid periods of both models, with and without altitude, and JSBSim's pulse fit."""
    t = tr(lang)
    p0 = _jsbsim_points(F)[0]
    a4, a5, j4, j5, fit = (p0[k] for k in ("T_ph seed (A4)", "T_ph seed (A5)", "T_ph JSBSim (4)", "T_ph JSBSim (5)", "T_ph pulse fit"))
    title = t(f"Both models agree that altitude shortens the phugoid: JSBSim {num(j4, 0, lang)} → {num(j5, 0, lang)} s, the course model {num(a4, 0, lang)} → {num(a5, 0, lang)} s",
              f"Les deux modèles montrent que l'altitude raccourcit la phugoïde : JSBSim {num(j4, 0, lang)} → {num(j5, 0, lang)} s, le cours {num(a4, 0, lang)} → {num(a5, 0, lang)} s")
    rows = ((t("4 states", "4 états"), num(a4, 1, lang), num(j4, 1, lang)), (t("5 states (with h)", "5 états (avec h)"), num(a5, 1, lang), num(j5, 1, lang)),
            (t("non-linear pulse fit", "ajustement non linéaire"), "–", num(fit, 1, lang)))
    table = Table((t("phugoid period (s)", "période de la phugoïde (s)"), t("course model", "modèle du cours"), "JSBSim"), rows)
    bullets = (t(f"Altitude effect: {pct(a5 / a4 - 1, 0, lang)} (model), {pct(j5 / j4 - 1, 0, lang)} (JSBSim)",
                 f"Effet de l'altitude : {pct(a5 / a4 - 1, 0, lang)} (modèle), {pct(j5 / j4 - 1, 0, lang)} (JSBSim)"),
               t(f"JSBSim's 5-state period within {pct(abs(j5 / fit - 1), 1, lang)} of its own simulation",
                 f"Période à 5 états de JSBSim à {pct(abs(j5 / fit - 1), 1, lang)} de sa propre simulation"),
               t(f"The course phugoid is {pct(a5 / j5 - 1, 0, lang)} longer", f"La phugoïde du cours est {pct(a5 / j5 - 1, 0, lang)} plus longue"))
    notes = t(
        f"The phugoid gives the most useful check of our argument on the linear models. In JSBSim too, the four-state "
        f"linear model gives a period of {num(j4, 1, lang)} seconds, while keeping the altitude gives {num(j5, 1, lang)}, "
        f"and a fit on JSBSim's own non-linear response to an elevator pulse gives {num(fit, 1, lang)} seconds. So the "
        f"effect we found in session 3, the density gradient shortening the phugoid, is not an artefact of the course "
        f"model: it is {pct(j5 / j4 - 1, 0, lang)} in JSBSim and {pct(a5 / a4 - 1, 0, lang)} in the course model, and in both "
        f"the five-state model is the one that matches the non-linear simulation. In absolute terms the course phugoid is "
        f"{pct(a5 / j5 - 1, 0, lang)} longer than JSBSim's, {num(a5, 1, lang)} against {num(j5, 1, lang)} seconds, which is "
        f"consistent with its different lift-to-drag ratio and thrust law. The method is validated; the numbers carry "
        f"the course model's drag, as the previous slides showed.",
        f"La phugoïde donne la vérification la plus utile de notre argument sur les modèles linéaires. Dans JSBSim "
        f"aussi, le modèle linéaire à quatre états donne une période de {num(j4, 1, lang)} secondes, garder l'altitude donne "
        f"{num(j5, 1, lang)}, et un ajustement sur la réponse non linéaire de JSBSim à une impulsion de profondeur donne "
        f"{num(fit, 1, lang)} secondes. L'effet trouvé en séance 3, le gradient de densité qui raccourcit la phugoïde, n'est "
        f"donc pas un artefact du modèle du cours : il vaut {pct(j5 / j4 - 1, 0, lang)} dans JSBSim et "
        f"{pct(a5 / a4 - 1, 0, lang)} dans le modèle du cours, et dans les deux le modèle à cinq états est celui qui suit la "
        f"simulation non linéaire. En valeur absolue, la phugoïde du cours est {pct(a5 / j5 - 1, 0, lang)} plus longue que "
        f"celle de JSBSim, {num(a5, 1, lang)} contre {num(j5, 1, lang)} secondes. La méthode est validée ; les chiffres portent la traînée du modèle du cours.")
    return Slide("content", title, notes, bullets, table=table)


def lanchester(F, lang):
    """v4: Lanchester's phugoid and the two-state short period against the exact linear models."""
    t = tr(lang)
    r = _v(F, "v4")["summary_ratios"]
    l4, l5, lz = r["lanchester_vs_a4"], r["lanchester_vs_a5"], r["lanchester_zeta_vs_a4"]
    sw, sz = r["sp_wn_2state"], r["sp_zeta_2state"]
    err_w = max(abs(sw["min"] - 1), abs(sw["max"] - 1))
    err_z = max(abs(sz["min"] - 1), abs(sz["max"] - 1))
    title = t(f"Textbook formulas: Lanchester gives {num(l5['median'], 2, lang)} of the A5 phugoid period, the two-state short period is exact to {pct(err_w, 2, lang)}",
              f"Formules de manuel : Lanchester donne {num(l5['median'], 2, lang)} fois la période de A5, l'incidence à deux états est exacte à {pct(err_w, 2, lang)}")
    rows = ((t("Lanchester / A4 period", "Lanchester / période A4"), num(l4["median"], 2, lang)),
            (t("Lanchester / A5 period", "Lanchester / période A5"), num(l5["median"], 2, lang)),
            (t("Lanchester / A4 damping", "Lanchester / amortissement A4"), num(lz["median"], 2, lang)),
            (t("2 states / 4 states, ω_sp", "2 états / 4 états, ω_sp"), num(sw["median"], 4, lang)))
    table = Table((t("ratio (median)", "rapport (médiane)"), t("value", "valeur")), rows)
    bullets = (t("Points of the grid inside the real envelope", "Points de la grille dans le domaine réel"),
               t(f"ζ_sp from two states within {pct(err_z, 2, lang)}", f"ζ_sp à deux états à {pct(err_z, 2, lang)} près"),
               t("The modes are well separated", "Les modes sont bien séparés"))
    notes = t(
        f"Finally, the formulas a pilot or a jury knows by heart. Lanchester's phugoid period, pi root two times the "
        f"speed over g, is {num(l4['median'], 2, lang)} times the A4 period in the median over the points inside the real "
        f"envelope, and {num(l5['median'], 2, lang)} times the A5 period: closer to the right model, but still short, "
        f"because it neglects the thrust and drag terms. Its damping, one over root two times the lift-to-drag ratio, is "
        f"{num(lz['median'], 2, lang)} times the exact one. For the short period, the two-state approximation on the angle of "
        f"attack and the pitch rate is exact to {pct(err_w, 2, lang)} in frequency and {pct(err_z, 2, lang)} in damping. This "
        f"is the deeper reason why our linear analysis worked so well for the short period: the two modes are so far "
        f"apart in time that each can be studied alone. Lanchester is a good first guess for the phugoid, never a "
        f"substitute for the five-state model.",
        f"Enfin, les formules qu'un pilote ou un jury connaît par cœur. La période de Lanchester, pi racine de deux fois "
        f"la vitesse sur g, vaut en médiane {num(l4['median'], 2, lang)} fois la période de A4 sur les points du domaine "
        f"réel, et {num(l5['median'], 2, lang)} fois celle de A5 : plus proche du bon modèle, mais encore courte, car elle "
        f"néglige les termes de poussée et de traînée. Son amortissement, un sur racine de deux fois la finesse, vaut "
        f"{num(lz['median'], 2, lang)} fois l'amortissement exact. Pour l'oscillation d'incidence, l'approximation à deux "
        f"états, incidence et vitesse de tangage, est exacte à {pct(err_w, 2, lang)} près en pulsation et "
        f"{pct(err_z, 2, lang)} en amortissement. C'est la raison profonde du succès de notre analyse linéaire pour "
        f"l'oscillation d'incidence : les deux modes sont si éloignés en temps que chacun s'étudie seul. Lanchester est une "
        f"bonne première estimation de la phugoïde, jamais un substitut au modèle à cinq états.")
    return Slide("content", title, notes, bullets, table=table)

"""The static-margin storyline's own slides: the two static margins of the seed grid compared at
the same trim point and over the grid (trim, modes, handling, feedback)."""

from __future__ import annotations

import numpy as np

from flightdyn.slides import figures
from flightdyn.slides.deck import Slide, Table
from flightdyn.slides.facts import margin_facts
from flightdyn.slides.text import deg, g, num, tr
from flightdyn.core.status import Status


def _margins(F):
    return [float(v) for v in F.data("s2q5").static_margin.values]


def _trend(F, quantity):
    return {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5")["trends"]}[("static_margin", quantity)]


def trim(F, lang):
    """The trim at the chosen point and the grid statuses for each static margin."""
    t = tr(lang)
    lo, hi = _margins(F)
    ds = F.data("s2q5")
    counts = {ms: {k: int((ds.status.sel(static_margin=ms) == k).sum()) for k in (Status.OK, Status.THRUST_LIMITED, Status.NO_EQUILIBRIUM)}
              for ms in (lo, hi)}
    rows = tuple((g(ms, lang), deg(F.at_point("alpha", static_margin=ms), 2, lang), deg(F.at_point("dphr", static_margin=ms), 2, lang),
                  num(F.at_point("dth", static_margin=ms), 3, lang), str(counts[ms][Status.NO_EQUILIBRIUM])) for ms in (lo, hi))
    table = Table(("m_s", "α_e", "δ_PHRe", "δ_th", t("no equilibrium", "sans équilibre")), rows)
    d_dphr = np.rad2deg(F.at_point("dphr", static_margin=hi) - F.at_point("dphr", static_margin=lo))
    dth = F.at_point("dth", static_margin=hi) / F.at_point("dth", static_margin=lo) - 1
    p = F.point
    title = t(f"At the same flight point, m_s = {g(hi, lang)} needs {num(abs(d_dphr), 1, lang)}° more nose-up PHR and {num(100 * dth, 0, lang)}% more throttle",
              f"Au même point de vol, m_s = {g(hi, lang)} demande {num(abs(d_dphr), 1, lang)}° de PHR cabreur et {num(100 * dth, 0, lang)} % de manette en plus")
    bullets = (t(f"{num(p['altitude'], 0, lang)} m, M {g(p['mach'], lang)}, k_m {g(p['mass_coeff'], lang)}",
                 f"{num(p['altitude'], 0, lang)} m, M {g(p['mach'], lang)}, k_m {g(p['mass_coeff'], lang)}"),
               t(f"Grid points without equilibrium: {counts[lo]['no-equilibrium']} → {counts[hi]['no-equilibrium']}",
                 f"Points sans équilibre : {counts[lo]['no-equilibrium']} → {counts[hi]['no-equilibrium']}"),
               t("The angle of attack barely changes", "L'incidence change à peine"))
    notes = t(
        f"Session 2 turns these curves into trims. At our cruise point, {num(p['altitude'], 0, lang)} metres, Mach "
        f"{g(p['mach'], lang)}, heavy, the two margins of the grid give almost the same angle of attack, "
        f"{deg(F.at_point('alpha', static_margin=lo), 2, lang)} and {deg(F.at_point('alpha', static_margin=hi), 2, lang)}: the "
        f"weight sets the lift, and the lift sets the angle. What changes is the price. With the large margin the "
        f"stabiliser must be {num(abs(d_dphr), 1, lang)} degrees more nose-up, and the throttle must rise by "
        f"{num(100 * dth, 0, lang)} percent to pay for the extra drag of the tail. Over the whole grid the loss of "
        f"maximum trimmed lift shows up as lost equilibria: {counts[lo]['no-equilibrium']} points have none with the small "
        f"margin, {counts[hi]['no-equilibrium']} with the large one. So far the static margin has only cost us: "
        f"efficiency, lift and control travel; the aircraft flies the same, but costs more. The table gives both trims "
        f"side by side. The next slides show what it changes in the dynamics.",
        f"La séance 2 transforme ces courbes en trims. À notre point de croisière, {num(p['altitude'], 0, lang)} mètres, "
        f"Mach {g(p['mach'], lang)}, masse maximale, les deux marges de la grille donnent presque la même incidence, "
        f"{deg(F.at_point('alpha', static_margin=lo), 2, lang)} et {deg(F.at_point('alpha', static_margin=hi), 2, lang)} : le "
        f"poids fixe la portance, et la portance fixe l'incidence. Ce qui change, c'est le prix. Avec la grande marge, le "
        f"PHR doit être braqué de {num(abs(d_dphr), 1, lang)} degrés de plus à cabrer, et la manette doit augmenter de "
        f"{num(100 * dth, 0, lang)} pour cent pour payer la traînée supplémentaire de l'empennage. Sur toute la grille, la "
        f"perte de portance équilibrée maximale se voit en équilibres perdus : {counts[lo]['no-equilibrium']} points n'en "
        f"ont pas avec la petite marge, {counts[hi]['no-equilibrium']} avec la grande. Jusqu'ici, la marge statique n'a fait "
        f"que coûter : finesse, portance et débattement. Les planches suivantes montrent ce qu'elle change à la dynamique.")
    return Slide("content", title, notes, bullets, table=table)


def short_period(F, lang):
    """Short-period eigenvalues over the grid for each static margin, and the mean trends."""
    t = tr(lang)
    w, z = _trend(F, "ω_sp"), _trend(F, "ζ_sp")
    lo, hi = _margins(F)
    title = t(f"From m_s = {g(lo, lang)} to {g(hi, lang)} the short period gets {num(w, 1, lang)} times stiffer and half as damped",
              f"De m_s = {g(lo, lang)} à {g(hi, lang)} l'oscillation d'incidence devient {num(w, 1, lang)} fois plus raide et deux fois moins amortie")
    if abs(z - 0.5) > 0.1:
        title = title.replace(t("and half as damped", "et deux fois moins amortie"),
                              t(f"and its damping × {num(z, 2, lang)}", f"et son amortissement × {num(z, 2, lang)}"))
    bullets = (t(f"ω_sp × {num(w, 2, lang)} on average over the grid", f"ω_sp × {num(w, 2, lang)} en moyenne sur la grille"),
               t(f"ζ_sp × {num(z, 2, lang)}", f"ζ_sp × {num(z, 2, lang)}"),
               t("ω_sp² ∝ −C_mα = m_s C_Lwα", "ω_sp² ∝ −C_mα = m_s C_Lwα"))
    notes = t(
        f"Here is the short period for every trimmed point of the grid, one colour per static margin. The large margin "
        f"moves the eigenvalues up, to higher frequencies, and closer to the imaginary axis in relative terms. On average, "
        f"at equal altitude, Mach and mass, going from a margin of {g(lo, lang)} to {g(hi, lang)} multiplies the "
        f"short-period frequency by {num(w, 2, lang)} and its damping ratio by {num(z, 2, lang)}. The reason is in the "
        f"equations: the square of the frequency grows with minus C_m alpha, which is the static margin times the wing "
        f"lift slope, while the damping comes from the pitch-damping terms, which do not grow with the margin; the same "
        f"damping spread over a stiffer spring gives a smaller damping ratio. A more stable aircraft therefore answers "
        f"faster, but oscillates more. This is the answer to a classic jury question: what does the static margin do to "
        f"the short period?",
        f"Voici l'oscillation d'incidence pour chaque point équilibré de la grille, une couleur par marge statique. La "
        f"grande marge déplace les valeurs propres vers le haut, vers les hautes pulsations, et relativement plus près de "
        f"l'axe imaginaire. En moyenne, à altitude, Mach et masse égaux, passer d'une marge de {g(lo, lang)} à "
        f"{g(hi, lang)} multiplie la pulsation d'incidence par {num(w, 2, lang)} et son amortissement par {num(z, 2, lang)}. "
        f"La raison est dans les équations : le carré de la pulsation croît avec moins C_m alpha, c'est-à-dire la marge "
        f"statique fois la pente de portance de l'aile, alors que l'amortissement vient des termes d'amortissement en "
        f"tangage, qui ne croissent pas avec la marge ; le même amortissement sur un ressort plus raide donne un taux "
        f"d'amortissement plus faible. Un avion plus stable répond donc plus vite, mais oscille davantage. C'est la "
        f"réponse à une question classique du jury : que fait la marge statique à l'oscillation d'incidence ?")
    return Slide("content", title, notes, bullets, figure=lambda lang: figures.short_period_eigenvalues(F.studies["s2q5"], lang))


def modes(F, lang):
    """Both modes at the chosen point for each static margin (session 3 studies at that point)."""
    t = tr(lang)
    mf = margin_facts(F.aircraft)
    lo, hi = sorted(mf)
    sp = {ms: mf[ms]["s3q2"].numbers for ms in (lo, hi)}
    ph = {ms: mf[ms]["s3q1"].numbers for ms in (lo, hi)}
    sig = {ms: sp[ms]["sp_wn"] * sp[ms]["sp_zeta"] for ms in (lo, hi)}
    rows = tuple((g(ms, lang), num(sp[ms]["sp_wn"], 2, lang), num(sp[ms]["sp_zeta"], 2, lang), num(ph[ms]["period_sim_s"], 1, lang),
                  num(F.at_point("ph_zeta", static_margin=ms), 3, lang)) for ms in (lo, hi))
    table = Table(("m_s", "ω_sp (rad/s)", "ζ_sp", t("phugoid (s)", "phugoïde (s)"), "ζ_ph"), rows)
    title = t(f"At our trim point, ζ_sp falls from {num(sp[lo]['sp_zeta'], 2, lang)} to {num(sp[hi]['sp_zeta'], 2, lang)}; the phugoid barely moves",
              f"À notre point de trim, ζ_sp passe de {num(sp[lo]['sp_zeta'], 2, lang)} à {num(sp[hi]['sp_zeta'], 2, lang)} ; la phugoïde bouge peu")
    bullets = (t(f"ω_sp: {num(sp[lo]['sp_wn'], 2, lang)} → {num(sp[hi]['sp_wn'], 2, lang)} rad/s", f"ω_sp : {num(sp[lo]['sp_wn'], 2, lang)} → {num(sp[hi]['sp_wn'], 2, lang)} rad/s"),
               t(f"Phugoid (simulation): {num(ph[lo]['period_sim_s'], 1, lang)} → {num(ph[hi]['period_sim_s'], 1, lang)} s",
                 f"Phugoïde (simulation) : {num(ph[lo]['period_sim_s'], 1, lang)} → {num(ph[hi]['period_sim_s'], 1, lang)} s"),
               t("The phugoid is set by the speed, not the margin", "La phugoïde dépend de la vitesse, pas de la marge"))
    notes = t(
        f"At our own trim point the picture is the same. With the usual margin of {g(lo, lang)} the short period has a "
        f"frequency of {num(sp[lo]['sp_wn'], 2, lang)} radians per second and a damping ratio of "
        f"{num(sp[lo]['sp_zeta'], 2, lang)}; with a margin of {g(hi, lang)}, {num(sp[hi]['sp_wn'], 2, lang)} and only "
        f"{num(sp[hi]['sp_zeta'], 2, lang)}. The phugoid, on the other hand, hardly cares: its period measured on the "
        f"non-linear response goes from {num(ph[lo]['period_sim_s'], 1, lang)} to {num(ph[hi]['period_sim_s'], 1, lang)} "
        f"seconds, because it is an exchange between speed and height at almost constant angle of attack, and Lanchester's "
        f"approximation, pi root two times the speed over g, does not contain the margin at all. Its damping ratio moves "
        f"from {num(F.at_point('ph_zeta', static_margin=lo), 3, lang)} to {num(F.at_point('ph_zeta', static_margin=hi), 3, lang)}. "
        f"The decay rate, zeta times omega, stays at {num(sig[lo], 2, lang)} and {num(sig[hi], 2, lang)} per second. "
        f"Both rows use the same session-3 studies. So the centre of gravity acts on one mode, the fast one, and that is the mode a pilot feels first.",
        f"À notre propre point de trim, le constat est le même. Avec la marge usuelle de {g(lo, lang)}, l'oscillation "
        f"d'incidence a une pulsation de {num(sp[lo]['sp_wn'], 2, lang)} radian par seconde et un amortissement de "
        f"{num(sp[lo]['sp_zeta'], 2, lang)} ; avec une marge de {g(hi, lang)}, {num(sp[hi]['sp_wn'], 2, lang)} et seulement "
        f"{num(sp[hi]['sp_zeta'], 2, lang)}. La phugoïde, elle, y est presque insensible : sa période mesurée sur la "
        f"réponse non linéaire passe de {num(ph[lo]['period_sim_s'], 1, lang)} à {num(ph[hi]['period_sim_s'], 1, lang)} "
        f"secondes, car c'est un échange entre vitesse et altitude à incidence presque constante, et l'approximation de "
        f"Lanchester, pi racine de deux fois la vitesse sur g, ne contient pas la marge. Son amortissement passe de "
        f"{num(F.at_point('ph_zeta', static_margin=lo), 3, lang)} à {num(F.at_point('ph_zeta', static_margin=hi), 3, lang)}. "
        f"Le taux de décroissance, zêta fois oméga, reste à {num(sig[lo], 2, lang)} et {num(sig[hi], 2, lang)} par seconde. "
        f"Le centrage agit donc sur un mode, le rapide, celui que le pilote ressent en premier.")
    return Slide("content", title, notes, bullets, table=table)


def handling(F, lang):
    """MIL-F-8785C levels over the grid on the 5-state model (SPEC 14), split by static margin."""
    from flightdyn.analysis.grid import trim_grid
    from flightdyn.qualities.robustness import grid_levels, level_counts

    t = tr(lang)
    cat = F.numbers("s3q5a")["category"]
    ds = trim_grid(F.aircraft, include_matrices=True).squeeze("aircraft")
    lv = grid_levels(ds, model="a5", category=cat)
    axis = ds.status.dims.index("static_margin")
    lo, hi = _margins(F)
    ok = ds.status.values == Status.OK
    at = {ms: list(ds.static_margin.values).index(ms) for ms in (lo, hi)}
    mask = {ms: ok & (np.indices(ok.shape)[axis] == at[ms]) for ms in (lo, hi)}
    counts = {ms: level_counts(lv, mask[ms]) for ms in (lo, hi)}
    c = {ms: {1: counts[ms]["level_1"], 2: counts[ms]["level_2"], 3: counts[ms]["level_3"], 4: counts[ms]["worse"]} for ms in (lo, hi)}
    n_ok = {ms: int(mask[ms].sum()) for ms in (lo, hi)}
    miss = {(name, ms): n_ok[ms] - level_counts(lv, mask[ms], name)["level_1"]
            for name in ("sp_damping", "sp_frequency", "phugoid") for ms in (lo, hi)}
    rows = tuple((g(ms, lang), str(n_ok[ms]), str(c[ms][1]), str(c[ms][2]), str(c[ms][3] + c[ms][4])) for ms in (lo, hi))
    table = Table(("m_s", "ok", t("Level 1", "niveau 1"), t("Level 2", "niveau 2"), t("Level 3+", "niveau 3+")), rows)
    title = t(f"Level 1 points in cruise: {c[lo][1]} of {n_ok[lo]} at m_s = {g(lo, lang)}, {c[hi][1]} of {n_ok[hi]} at m_s = {g(hi, lang)}",
              f"Points de niveau 1 en croisière : {c[lo][1]} sur {n_ok[lo]} à m_s = {g(lo, lang)}, {c[hi][1]} sur {n_ok[hi]} à m_s = {g(hi, lang)}")
    bullets = (t(f"MIL-F-8785C, class III, category {cat}", f"MIL-F-8785C, classe III, catégorie {cat}"),
               t(f"ζ_sp not Level 1: {miss[('sp_damping', lo)]} → {miss[('sp_damping', hi)]} points",
                 f"ζ_sp hors niveau 1 : {miss[('sp_damping', lo)]} → {miss[('sp_damping', hi)]} points"),
               t(f"ω_sp (CAP) not Level 1: {miss[('sp_frequency', lo)]} → {miss[('sp_frequency', hi)]} points",
                 f"ω_sp (CAP) hors niveau 1 : {miss[('sp_frequency', lo)]} → {miss[('sp_frequency', hi)]} points"),
               t(f"Phugoid not Level 1: {miss[('phugoid', lo)]} → {miss[('phugoid', hi)]} points",
                 f"Phugoïde hors niveau 1 : {miss[('phugoid', lo)]} → {miss[('phugoid', hi)]} points"))
    notes = t(
        f"The handling qualities turn this into a verdict. With the military standard MIL-F-8785C, category {cat}, climb, "
        f"cruise and descent, {c[lo][1]} of the {n_ok[lo]} trimmed points with the usual margin of {g(lo, lang)} are Level 1, "
        f"the best level. With the margin of {g(hi, lang)} only {c[hi][1]} of {n_ok[hi]} are, and the others fall to Level 2 "
        f"or worse. Per criterion, the short-period damping misses Level 1 at {miss[('sp_damping', lo)]} points with the "
        f"small margin and {miss[('sp_damping', hi)]} with the large one; the phugoid at {miss[('phugoid', lo)]} and "
        f"{miss[('phugoid', hi)]}. The paradox: a designer needs the margin for static stability, but "
        f"too much of it makes the aircraft stiff, slow to trim, costly in drag, and badly damped. The centre of gravity "
        f"therefore has an optimum, between the neutral point and a forward limit set by the handling qualities and the "
        f"stabiliser's travel. Next, we show that a feedback can recover what the margin costs.",
        f"Les qualités de vol transforment cela en verdict. Avec la norme militaire MIL-F-8785C, catégorie {cat}, montée, "
        f"croisière et descente, {c[lo][1]} des {n_ok[lo]} points équilibrés avec la marge usuelle de {g(lo, lang)} sont de "
        f"niveau 1, le meilleur. Avec la marge de {g(hi, lang)}, seulement {c[hi][1]} sur {n_ok[hi]} le sont, les autres "
        f"tombant au niveau 2 ou moins. Par critère, l'amortissement d'incidence manque le niveau 1 en "
        f"{miss[('sp_damping', lo)]} points avec la petite marge et {miss[('sp_damping', hi)]} avec la grande ; la phugoïde "
        f"en {miss[('phugoid', lo)]} et {miss[('phugoid', hi)]}. C'est le paradoxe de la marge statique : le "
        f"concepteur en a besoin pour la stabilité statique, mais trop de marge rend l'avion raide, lent à équilibrer, "
        f"coûteux en traînée et mal amorti. Le centrage a donc un optimum, entre le foyer et une limite avant fixée par les "
        f"qualités de vol et le débattement du PHR. Montrons ensuite qu'un retour d'état rattrape ce que la marge coûte.")
    return Slide("content", title, notes, bullets, table=table)


def feedback(F, lang):
    """The PHR feedback at the chosen point for each static margin."""
    t = tr(lang)
    mf = margin_facts(F.aircraft)
    lo, hi = sorted(mf)
    n = {ms: mf[ms]["s3q5b"].numbers for ms in (lo, hi)}
    rows = tuple((g(ms, lang), str(n[ms]["levels_before"]), str(n[ms]["levels_after"]), num(n[ms]["K"][1], 3, lang),
                  num(n[ms]["K"][3], 3, lang)) for ms in (lo, hi))
    table = Table(("m_s", t("level before", "niveau avant"), t("after", "après"), "k_α", "k_q (s)"), rows)
    ratio = n[hi]["K"][3] / n[lo]["K"][3]
    title = t(f"One PHR feedback restores Level 1 at m_s = {g(hi, lang)}, with a pitch-rate gain {num(ratio, 1, lang)} times larger",
              f"Un retour d'état sur le PHR rend le niveau 1 à m_s = {g(hi, lang)}, avec un gain en q {num(ratio, 1, lang)} fois plus grand")
    bullets = (t(f"m_s = {g(hi, lang)}: Level {n[hi]['levels_before']} → {n[hi]['levels_after']}",
                 f"m_s = {g(hi, lang)} : niveau {n[hi]['levels_before']} → {n[hi]['levels_after']}"),
               t("Same Level 1 targets, pole placement on A4", "Mêmes cibles de niveau 1, placement de pôles sur A4"),
               t("Proven on the non-linear wind-shear response", "Validé sur la réponse non linéaire au cisaillement"))
    notes = t(
        f"Session 3 ends with a state feedback on the stabiliser alone, and the static margin decides how hard it must "
        f"work. At our trim point with the usual margin the aircraft is already Level {n[lo]['levels_before']}, and the "
        f"feedback only adds phugoid damping, with a pitch-rate gain of {num(n[lo]['K'][3], 3, lang)} seconds. With the "
        f"margin of {g(hi, lang)} the aircraft starts at Level {n[hi]['levels_before']}, with a short-period damping of "
        f"{num(mf[hi]['s3q2'].numbers['sp_zeta'], 2, lang)}; the same Level 1 targets then need a pitch-rate gain of {num(n[hi]['K'][3], 3, lang)} seconds, "
        f"{num(ratio, 1, lang)} times larger, and the result is Level {n[hi]['levels_after']}. The pitch-rate feedback is "
        f"exactly the artificial damping the large margin lacks. Both designs are checked on the non-linear model with the "
        f"wind shear, not only on A4. So the feedback widens the range of acceptable centre-of-gravity positions, which is "
        f"what fly-by-wire aircraft do in service.",
        f"La séance 3 se termine par un retour d'état sur le seul PHR, et la marge statique décide de l'effort qu'il doit "
        f"fournir. À notre point de trim avec la marge usuelle, l'avion est déjà de niveau {n[lo]['levels_before']}, et le "
        f"retour n'ajoute que de l'amortissement à la phugoïde, avec un gain en vitesse de tangage de "
        f"{num(n[lo]['K'][3], 3, lang)} seconde. Avec la marge de {g(hi, lang)}, l'avion part du niveau "
        f"{n[hi]['levels_before']}, avec un amortissement d'incidence de {num(mf[hi]['s3q2'].numbers['sp_zeta'], 2, lang)} ; les mêmes cibles de niveau 1 demandent "
        f"alors un gain en tangage de {num(n[hi]['K'][3], 3, lang)} seconde, {num(ratio, 1, lang)} fois plus grand, et le "
        f"résultat est le niveau {n[hi]['levels_after']}. Le retour en vitesse de tangage est exactement l'amortissement "
        f"artificiel qui manque à la grande marge. Les deux lois sont vérifiées sur le modèle non linéaire avec le "
        f"cisaillement. Le retour d'état élargit donc la plage de centrage acceptable, comme sur les "
        f"avions à commandes de vol électriques.")
    return Slide("content", title, notes, bullets, table=table)

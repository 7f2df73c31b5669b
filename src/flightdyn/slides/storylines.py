"""The storylines ("axes de présentation"): each a thesis, argued in nine slides between a title,
a plan and a conclusion, followed by one backup slide per session.

``STORIES`` maps a storyline's name to its :class:`Story`: its thesis, the parts of its plan and
the slide functions of its argument.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from flightdyn.slides import backup_slides, fleet_slides as fl, margin_slides as ms, model_slides as m, reality_slides as rs, response_slides as r
from flightdyn.slides.deck import Slide
from flightdyn.slides.text import du, g, le, num, pct, tr, unit


@dataclass(frozen=True)
class Story:
    """A storyline: ``thesis(F, lang)``, plan ``parts`` ((en, fr), slide count), argument slides."""

    name: str
    thesis: Callable
    parts: tuple
    argument: tuple
    conclusion: Callable
    plan_title: Callable
    fleet: bool = False


def _title(F, story: Story, lang: str) -> Slide:
    t = tr(lang)
    ac = (F[0] if story.fleet else F).aircraft
    team = getattr(ac, "team", None)
    title, opening = story.thesis(F, lang)
    sub = (ac.full_name + (t(f" — team {team}", f" — équipe {team}") if team else ""),
           t("ENAC synthesis study: longitudinal flight dynamics", "Étude de synthèse ENAC : dynamique longitudinale"))
    return Slide("title", title, opening, sub)


def _plan(story: Story, argument: list[Slide], lang: str, budget_words: int = 150) -> Slide:
    """The plan: the parts as bullets; the notes read the argument's titles, as many as fit ~65 s."""
    t = tr(lang)
    bullets = [t(en, fr) for (en, fr), _ in story.parts]
    groups, start = [], 0
    for _, count in story.parts:
        groups.append([s.title for s in argument[start:start + count]])
        start += count
    intro = t(f"Our talk has {len(bullets)} parts, each one step of the argument.",
              f"Notre exposé a {len(bullets)} parties, chacune une étape de l'argument.")
    outro = t("We end with what to remember, and keep one backup slide per session for your questions.",
              "Nous terminerons par ce qu'il faut retenir, et gardons une planche d'annexe par séance pour vos questions.")
    chosen = [[] for _ in groups]
    words = len((intro + " " + outro).split()) + sum(len(b.split()) + 1 for b in bullets)
    for depth in range(max(len(group) for group in groups)):
        for i, group in enumerate(groups):
            if depth < len(group) and words + len(group[depth].split()) <= budget_words:
                chosen[i].append(group[depth])
                words += len(group[depth].split())
    sep = " ; " if lang == "fr" else "; "
    colon = " : " if lang == "fr" else ": "
    parts = [b + (colon + sep.join(c) if c else "") + "." for b, c in zip(bullets, chosen)]
    title = story.plan_title(lang)
    return Slide("plan", title, " ".join([intro] + parts + [outro]), tuple(bullets))


def build(F, story: Story, lang: str) -> list[Slide]:
    """The slides of ``story`` for the facts ``F`` (a list of Facts for the fleet storyline)."""
    base = F[0] if story.fleet else F
    argument = [make(F, lang) for make in story.argument]
    return ([_title(F, story, lang), _plan(story, argument, lang)] + argument
            + [story.conclusion(F, lang)] + backup_slides.backups(base, lang))


# --- overview --------------------------------------------------------------------------------

def _overview_thesis(F, lang):
    t, ac = tr(lang), F.aircraft.name
    p = F.summary["phugoid"]
    c = F.summary["trim_counts"]
    title = t(f"From the equations to the pilot: the {ac} is stable, and one PHR feedback makes it Level 1",
              f"De l'équation au pilote : {le(ac)} est stable, et un retour d'état sur le PHR le met au niveau 1")
    notes = t(
        f"We present the three sessions of the synthesis study as one story: how the equations of the "
        f"{F.aircraft.full_name} lead to what a pilot feels. Our thesis fits in one sentence: the course model gives a "
        f"stable aircraft everywhere it can fly level, its weak points are damping, not stability, and a state feedback "
        f"on the stabiliser alone is enough to fix them. To argue it we follow the chain of the sessions. The "
        f"coefficients of session 1 set the trim; the trim of session 2, over {sum(c.values())} flight conditions, sets the "
        f"modes; the modes of session 3 set the handling qualities and the feedback. Along the way we check each model "
        f"against the next one, for example the phugoid period, {num(p['period_a4_s'], 0, lang)} seconds from A4 but "
        f"{num(p['period_sim_s'], 0, lang)} in simulation. Every number here comes from our own code.",
        f"Nous présentons les trois séances de l'étude de synthèse comme une seule histoire : comment les équations "
        f"{du(F.aircraft.full_name)} conduisent à ce que ressent le pilote. Notre thèse tient en une phrase : le modèle du "
        f"cours donne un avion stable partout où il peut voler en palier, ses points faibles sont les amortissements, pas "
        f"la stabilité, et un retour d'état sur le seul PHR suffit à les corriger. Pour le montrer, nous suivons la chaîne "
        f"des séances. Les coefficients de la séance 1 fixent le trim ; le trim de la séance 2, sur {sum(c.values())} points "
        f"de vol, fixe les modes ; les modes de la séance 3 fixent les qualités de vol et le retour d'état. En chemin, nous "
        f"confrontons chaque modèle au suivant, par exemple la période de la phugoïde, {num(p['period_a4_s'], 0, lang)} "
        f"secondes avec A4 mais {num(p['period_sim_s'], 0, lang)} en simulation. Chaque chiffre sort de notre code.")
    return title, notes


def _overview_conclusion(F, lang):
    t = tr(lang)
    ld = F.summary["max_lift_to_drag"][0]
    c = F.summary["trim_counts"]
    p = F.summary["phugoid"]
    n5 = F.numbers("s3q5a")
    fixed, l1 = min(n5["brought_to_level1"].values()), n5["criteria_counts"]["a5"]["overall"]["level_1"]
    title = t(f"Stable everywhere, under-damped in places, Level 1 with one PHR feedback: {fixed} of {n5['fail_level1']} points fixed",
              f"Stable partout, parfois peu amorti, niveau 1 avec un retour sur le PHR : {fixed} points sur {n5['fail_level1']} corrigés")
    bullets = (t(f"Maximum L/D {num(ld['value'], 1, lang)} at m_s = 0.2; {c['no-equilibrium']} points cannot be trimmed",
                 f"Finesse max {num(ld['value'], 1, lang)} à m_s = 0,2 ; {c['no-equilibrium']} points sans équilibre"),
               t(f"Phugoid: {unit(p['period_sim_s'], 0, 's', lang)} (A5 right, A4 {pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)})",
                 f"Phugoïde : {unit(p['period_sim_s'], 0, 's', lang)} (A5 juste, A4 {pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)})"),
               t(f"{l1} of {n5['ok_points']} points Level 1 open loop",
                 f"{l1} points sur {n5['ok_points']} au niveau 1 en boucle ouverte"),
               t("One gain per point on the PHR alone is enough", "Un gain par point sur le seul PHR suffit"))
    notes = t(
        f"To conclude, three things to remember. First, the model: the tail that trims the aircraft also costs it "
        f"efficiency, a maximum lift-to-drag ratio of {num(ld['value'], 1, lang)} at the usual margin, and the stall leaves "
        f"{c['no-equilibrium']} points of the grid without any equilibrium. Second, the linear model: it is excellent near "
        f"the trim and over the short period, but for the phugoid only the model that keeps the altitude is right, "
        f"{num(p['period_a5_s'], 1, lang)} seconds against {num(p['period_sim_s'], 1, lang)} measured, where A4 is "
        f"{pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)} off. Third, the pilot: open loop, "
        f"{l1} of the {n5['ok_points']} ordinary points are Level 1; the others "
        f"lack damping, and a state feedback on the stabiliser alone, proven on the non-linear model, brings "
        f"{fixed} of the {n5['fail_level1']} to Level 1. So our thesis holds: stable everywhere, "
        f"under-damped in places, and fixed with one control. Thank you; we are ready for your questions.",
        f"Pour conclure, trois choses à retenir. D'abord le modèle : l'empennage qui équilibre l'avion lui coûte aussi de "
        f"la finesse, une finesse maximale de {num(ld['value'], 1, lang)} à la marge usuelle, et le décrochage laisse "
        f"{c['no-equilibrium']} points de la grille sans aucun équilibre. Ensuite le modèle linéaire : il est excellent près "
        f"du trim et pour l'oscillation d'incidence, mais pour la phugoïde seul le modèle qui garde l'altitude est juste, "
        f"{num(p['period_a5_s'], 1, lang)} secondes contre {num(p['period_sim_s'], 1, lang)} mesurées, là où A4 se trompe de "
        f"{pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)}. Enfin le pilote : en boucle ouverte, "
        f"{l1} des {n5['ok_points']} points ordinaires sont de niveau 1 ; les "
        f"autres manquent d'amortissement, et un retour d'état sur le seul PHR, validé sur le modèle non linéaire, en ramène "
        f"{fixed} sur {n5['fail_level1']} au niveau 1. Notre thèse tient : stable partout, parfois peu "
        f"amorti, et corrigé avec une seule commande. Merci ; nous sommes prêts pour vos questions.")
    return Slide("conclusion", title, notes, bullets)


OVERVIEW = Story(
    "overview", _overview_thesis,
    ((("Session 1: the model", "Séance 1 : le modèle"), 3), (("Session 2: the trim and its modes", "Séance 2 : le trim et ses modes"), 2),
     (("Session 3: responses", "Séance 3 : les réponses"), 2), (("Session 3: the pilot", "Séance 3 : le pilote"), 2)),
    (m.stall, m.pitch, m.polar, m.trim_grid, r.modes_table, r.short_period, r.phugoid, r.handling, r.feedback),
    _overview_conclusion,
    lambda lang: tr(lang)("Our thread: from the model to the trim, from the trim to the modes, from the modes to the pilot",
                          "Notre fil : du modèle au trim, du trim aux modes, des modes au pilote"))



# --- fleet -----------------------------------------------------------------------------------

def _fleet_thesis(fleet, lang):
    t = tr(lang)
    names = ", ".join(f.aircraft.name for f in fleet)
    over = [f.summary["phugoid"]["period_a4_s"] / f.summary["phugoid"]["period_sim_s"] - 1 for f in fleet]
    from flightdyn.slides.fleet_slides import _span

    span_en, span_fr = _span(over, lang)
    title = t("Six airliners, one model: the differences are of degree, the lessons are the same",
              "Six avions de ligne, un seul modèle : les écarts sont de degré, les leçons sont les mêmes")
    notes = t(
        f"Our team flew the {fleet[0].aircraft.full_name}, but the other teams flew five other airliners with the same "
        f"equations. We chose to present the three sessions across the whole table: {names}. Each one is run through "
        f"exactly the same code, on the same grid of flight conditions, with the same rules for choosing the trim point, "
        f"for judging the handling qualities and for designing the feedback. Our thesis is that the differences between "
        f"these aircraft are differences of degree, set by a few numbers of tables 1 to 3, thrust, aspect ratio, tail "
        f"volume and wing loading, while every lesson of the course holds for all six. One example: for every aircraft "
        f"the four-state model overestimates the phugoid period, by {span_en}. "
        f"We go from performance to dynamics, then to the pilot. Every number on these slides comes from our own code.",
        f"Notre équipe a travaillé sur {le(fleet[0].aircraft.full_name)}, mais les autres équipes ont fait voler cinq autres "
        f"avions de ligne avec les mêmes équations. Nous avons choisi de présenter les trois séances sur tout le tableau : "
        f"{names}. Chacun passe exactement par le même code, sur la même grille de points de vol, avec les mêmes règles "
        f"pour choisir le point de trim, juger les qualités de vol et calculer le retour d'état. Notre thèse : les écarts "
        f"entre ces avions sont des écarts de degré, fixés par quelques nombres des tableaux 1 à 3, poussée, allongement, "
        f"volume d'empennage et charge alaire, alors que chaque leçon du cours vaut pour les six. Un exemple : pour tous les "
        f"avions, le modèle à quatre états surestime la période de la phugoïde {span_fr}. Nous irons des performances à la dynamique, puis au pilote.")
    return title, notes


def _fleet_conclusion(fleet, lang):
    t = tr(lang)
    ld = [f.summary["max_lift_to_drag"][0]["value"] for f in fleet]
    over = [f.summary["phugoid"]["period_a4_s"] / f.summary["phugoid"]["period_sim_s"] - 1 for f in fleet]
    fails = sum(f.numbers("s3q5a")["fail_level1"] for f in fleet)
    fixed = sum(min(f.numbers("s3q5a")["brought_to_level1"].values()) for f in fleet)
    from flightdyn.slides.fleet_slides import _span

    span_en, span_fr = _span(over, lang)
    best = fleet[int(max(range(len(ld)), key=ld.__getitem__))].aircraft.name
    title = t(f"Same model, same lessons: A4 misses the phugoid for all six, and one PHR law fixes {fixed} of {fails} points",
              f"Même modèle, mêmes leçons : A4 manque la phugoïde des six, et une loi sur le PHR corrige {fixed} points sur {fails}")
    bullets = (t(f"Best maximum L/D: {best}, {num(max(ld), 1, lang)}", f"Meilleure finesse : {best}, {num(max(ld), 1, lang)}"),
               t("Stability costs efficiency on all six", "La stabilité coûte de la finesse aux six"),
               t("Damping, not stability, is the weak point", "Le point faible : l'amortissement, pas la stabilité"),
               t(f"{fixed} of {fails} failing points fixed by a PHR feedback", f"{fixed} des {fails} points défaillants corrigés par le PHR"))
    notes = t(
        f"To conclude. The six airliners differ in degree: the {best} has the best maximum lift-to-drag ratio, "
        f"{num(max(ld), 1, lang)}, the engines set who flies fastest and turns tightest, and the wing loading sets where "
        f"the grid runs out of equilibria. But the lessons are the same for all six. Stability costs efficiency: a larger "
        f"static margin lowers every aircraft's lift-to-drag ratio. The linear model is excellent near the trim, yet the "
        f"four-state model misses the phugoid period by {span_en}, for every "
        f"aircraft, because it drops the density gradient; the five-state model gets it right. And the weak point is "
        f"damping, not stability: a state feedback on the stabiliser alone brings {fixed} of the {fails} failing points of "
        f"the fleet to Level 1, checked on the non-linear model. Thank you; the backup slides hold the details for your questions.",
        f"Pour conclure. Les six avions diffèrent en degré : {le(best)} a la meilleure finesse maximale, "
        f"{num(max(ld), 1, lang)}, et la charge alaire "
        f"décide où la grille manque d'équilibres. Mais les leçons sont les mêmes pour les six. La stabilité coûte de la "
        f"finesse : une marge statique plus grande abaisse la finesse de chaque avion. Le modèle linéaire est excellent près "
        f"du trim, mais le modèle à quatre états manque la période de la phugoïde "
        f"{span_fr}, pour tous les avions, car il ignore le gradient de densité ; le modèle à cinq états la "
        f"trouve. Et le point faible est l'amortissement, pas la stabilité : un retour d'état sur le seul PHR ramène {fixed} "
        f"des {fails} points défaillants de la flotte au niveau 1, vérifié sur le modèle non linéaire. Merci ; les annexes gardent le détail pour vos questions.")
    return Slide("conclusion", title, notes, bullets)


FLEET = Story(
    "fleet", _fleet_thesis,
    ((("Performance", "Performances"), 3), (("Trim and modes", "Trim et modes"), 3),
     (("The pilot", "Le pilote"), 2), (("Turns", "Virages"), 1)),
    (fl.thrust, fl.stall, fl.lift_to_drag, fl.trim_counts, fl.short_period, fl.phugoid, fl.handling, fl.feedback, fl.turns),
    _fleet_conclusion,
    lambda lang: tr(lang)("Our thread: performance, then dynamics, then the pilot, for six aircraft at once",
                          "Notre fil : les performances, puis la dynamique, puis le pilote, pour six avions à la fois"),
    fleet=True)



# --- linear-vs-nonlinear ---------------------------------------------------------------------

def _linear_thesis(F, lang):
    t = tr(lang)
    p = F.summary["phugoid"]
    e = F.numbers("s3q2")["error_a4"]["alpha"]
    title = t(f"The linear model holds near the trim and over seconds; it fails at the stall and on the phugoid's {unit(p['period_sim_s'], 0, 's', lang)}",
              f"Le modèle linéaire tient près du trim et sur quelques secondes ; il échoue au décrochage et sur la phugoïde de {unit(p['period_sim_s'], 0, 's', lang)}")
    notes = t(
        f"Our axis is one question that runs through the three sessions: when can we trust the linear model of the "
        f"{F.aircraft.full_name}? The course linearises everything, the trim by the small-angle method, the dynamics by "
        f"the matrices A4 and B4, the feedback by pole placement. We checked each step against the full non-linear "
        f"equations, with the same code. Our thesis: the linear model is excellent near the trim and over a few seconds, "
        f"within {pct(e, 1, lang)} on the short period; it fails in two places. First at the stall, the one strongly "
        f"non-linear term of the model, which removes some equilibria altogether. Second on the phugoid, where the "
        f"four-state model predicts {num(p['period_a4_s'], 0, lang)} seconds instead of the {num(p['period_sim_s'], 0, lang)} "
        f"we measure, because it drops the altitude. We end with the feedback, designed on the linear model and proven "
        f"on the non-linear one.",
        f"Notre axe est une question qui traverse les trois séances : quand peut-on croire le modèle linéaire de "
        f"{le(F.aircraft.full_name)} ? Le cours linéarise tout : le trim par la méthode des petits angles, la dynamique par "
        f"les matrices A4 et B4, le retour d'état par placement de pôles. Nous avons vérifié chaque étape contre les "
        f"équations non linéaires complètes, avec le même code. Notre thèse : le modèle linéaire est excellent près du trim "
        f"et sur quelques secondes, à {pct(e, 1, lang)} près sur l'oscillation d'incidence ; il échoue à deux endroits. "
        f"D'abord au décrochage, le seul terme fortement non linéaire du modèle, qui supprime certains équilibres. Ensuite "
        f"sur la phugoïde, où le modèle à quatre états prédit {num(p['period_a4_s'], 0, lang)} secondes au lieu des "
        f"{num(p['period_sim_s'], 0, lang)} mesurées, car il ignore l'altitude. Nous finirons par le retour d'état, calculé "
        f"sur le linéaire et validé sur le non linéaire.")
    return title, notes


def _linear_conclusion(F, lang):
    t = tr(lang)
    p = F.summary["phugoid"]
    c = F.summary["trim_counts"]
    err = F.numbers("s2q3")["max_errors"]
    e = F.numbers("s3q2")["error_a4"]["alpha"]
    title = t(f"Trust the linear model near the trim and for seconds; keep the altitude for the phugoid ({unit(p['period_a5_s'], 1, 's', lang)} vs {unit(p['period_sim_s'], 1, 's', lang)})",
              f"Croire le linéaire près du trim et sur quelques secondes ; garder l'altitude pour la phugoïde ({unit(p['period_a5_s'], 1, 's', lang)} contre {unit(p['period_sim_s'], 1, 's', lang)})")
    bullets = (t(f"Small-α trim within {num(np.rad2deg(err['alpha']), 2, lang)}° of the exact trim", f"Trim « α petit » à {num(np.rad2deg(err['alpha']), 2, lang)}° du trim exact"),
               t(f"{c['no-equilibrium']} grid points lost to the stall", f"{c['no-equilibrium']} points de la grille perdus au décrochage"),
               t(f"Short period: linear within {pct(e, 1, lang)}", f"Oscillation d'incidence : linéaire à {pct(e, 1, lang)} près"),
               t(f"Phugoid: A4 {pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)} off, A5 right", f"Phugoïde : A4 à {pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)}, A5 juste"))
    notes = t(
        f"To conclude, where does the linear model hold? At the trim itself, very well: the small-angle method is within "
        f"{num(np.rad2deg(err['alpha']), 2, lang)} degrees of the exact trim on every ordinary point, and the non-linear "
        f"model released at the trim stays there. Over seconds, very well too: the short period of the linear model "
        f"follows the non-linear response within {pct(e, 1, lang)}. Where does it fail? At the stall, the one strong "
        f"non-linearity, which leaves {c['no-equilibrium']} points of the grid with no equilibrium at all; and on the "
        f"phugoid, where A4 is {pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)} off because it drops the altitude, "
        f"while A5, with the altitude kept, gives {num(p['period_a5_s'], 1, lang)} seconds against "
        f"{num(p['period_sim_s'], 1, lang)} measured. The practical rule is therefore: design on the linear model, choose "
        f"the right states, and always prove the result on the non-linear one, as we did for the feedback. Thank you; we "
        f"are ready for your questions.",
        f"Pour conclure, où le modèle linéaire tient-il ? Au trim lui-même, très bien : la méthode des petits angles reste "
        f"à {num(np.rad2deg(err['alpha']), 2, lang)} degré du trim exact sur tous les points ordinaires, et le modèle non "
        f"linéaire lâché au trim y reste. Sur quelques secondes, très bien aussi : l'oscillation d'incidence du modèle "
        f"linéaire suit la réponse non linéaire à {pct(e, 1, lang)} près. Où échoue-t-il ? Au décrochage, la seule forte "
        f"non-linéarité, qui laisse {c['no-equilibrium']} points de la grille sans aucun équilibre ; et sur la phugoïde, où "
        f"A4 se trompe de {pct(p['period_a4_s'] / p['period_sim_s'] - 1, 0, lang)} car il ignore l'altitude, alors que A5, "
        f"qui la garde, donne {num(p['period_a5_s'], 1, lang)} secondes contre {num(p['period_sim_s'], 1, lang)} mesurées. La "
        f"règle pratique : calculer sur le linéaire, choisir les bons états, et toujours valider sur le non linéaire, comme "
        f"pour le retour d'état. Merci ; nous sommes prêts pour vos questions.")
    return Slide("conclusion", title, notes, bullets)


LINEAR = Story(
    "linear-vs-nonlinear", _linear_thesis,
    ((("At the trim", "Au trim"), 2), (("Where it breaks: the stall", "Là où il casse : le décrochage"), 3),
     (("Around the trim: the modes", "Autour du trim : les modes"), 3), (("The closed loop", "La boucle fermée"), 1)),
    (m.small_alpha, m.trim_drift, m.stall, m.trimmed_lift, m.trim_grid, r.modes_table, r.short_period, r.phugoid, r.feedback),
    _linear_conclusion,
    lambda lang: tr(lang)("Our thread: at the trim, at the stall, around the trim, then in closed loop",
                          "Notre fil : au trim, au décrochage, autour du trim, puis en boucle fermée"))



# --- static-margin ---------------------------------------------------------------------------

def _margin_thesis(F, lang):
    t = tr(lang)
    lo, hi = F.summary["max_lift_to_drag"][:2]
    w = {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5")["trends"]}[("static_margin", "ω_sp")]
    title = t("The centre of gravity decides everything: trim, efficiency, modes, handling, and the feedback needed",
              "Le centrage décide de tout : trim, finesse, modes, qualités de vol et retour d'état nécessaire")
    notes = t(
        f"Our axis follows one parameter through the three sessions: the static margin, the distance between the centre "
        f"of gravity and the neutral point, in chords. The seed's grid has two values, {g(lo['static_margin'], lang)} and "
        f"{g(hi['static_margin'], lang)}, and we compare them on the {F.aircraft.full_name}. Our thesis: the margin is the "
        f"one number a crew changes with every load sheet, and it shapes everything the course computes. In session 1 it "
        f"sets the pitching-moment slope, the trim deflection and the trimmed polar, from a maximum lift-to-drag ratio of "
        f"{num(lo['value'], 1, lang)} down to {num(hi['value'], 1, lang)}. In session 2 it sets the trim and the modes, with "
        f"a short-period frequency {num(w, 1, lang)} times higher for the large margin. In session 3 it sets the handling "
        f"level and how much feedback the stabiliser must provide. We go from statics to dynamics, then to the pilot.",
        f"Notre axe suit un paramètre à travers les trois séances : la marge statique, la distance entre le centre de "
        f"gravité et le foyer, en cordes. La grille du sujet en a deux valeurs, {g(lo['static_margin'], lang)} et "
        f"{g(hi['static_margin'], lang)}, que nous comparons sur {le(F.aircraft.full_name)}. Notre thèse : la marge est le seul "
        f"nombre qu'un équipage change à chaque devis de masse et centrage, et elle façonne tout ce que le cours calcule. En "
        f"séance 1, elle fixe la pente du moment de tangage, le braquage d'équilibre et la polaire équilibrée, d'une "
        f"finesse maximale de {num(lo['value'], 1, lang)} jusqu'à {num(hi['value'], 1, lang)}. En séance 2, elle fixe le trim "
        f"et les modes, avec une pulsation d'incidence {num(w, 1, lang)} fois plus haute pour la grande marge. En séance 3, "
        f"elle fixe le niveau de qualités de vol et l'effort demandé au retour d'état. Nous irons de la statique à la "
        f"dynamique, puis au pilote.")
    return title, notes


def _margin_conclusion(F, lang):
    t = tr(lang)
    lo, hi = F.summary["max_lift_to_drag"][:2]
    trend = {(r["parameter"], r["quantity"]): r["mean ratio"] for r in F.numbers("s2q5")["trends"]}
    w, z = trend[("static_margin", "ω_sp")], trend[("static_margin", "ζ_sp")]
    title = t(f"More static margin: {pct(hi['value'] / lo['value'] - 1, 0, lang)} of L/D, a short period × {num(w, 1, lang)} stiffer and × {num(z, 2, lang)} damped, and more feedback",
              f"Plus de marge : {pct(hi['value'] / lo['value'] - 1, 0, lang)} de finesse, incidence × {num(w, 1, lang)} plus raide et amortie × {num(z, 2, lang)}, plus de retour d'état")
    bullets = (t(f"Maximum L/D {num(lo['value'], 1, lang)} → {num(hi['value'], 1, lang)}", f"Finesse max {num(lo['value'], 1, lang)} → {num(hi['value'], 1, lang)}"),
               t(f"ω_sp × {num(w, 2, lang)}, ζ_sp × {num(z, 2, lang)}", f"ω_sp × {num(w, 2, lang)}, ζ_sp × {num(z, 2, lang)}"),
               t("The phugoid hardly changes", "La phugoïde change peu"),
               t("A pitch-rate feedback restores Level 1", "Un retour en vitesse de tangage rend le niveau 1"))
    notes = t(
        f"To conclude, what does the centre of gravity do? Moving it forward, from a margin of "
        f"{g(lo['static_margin'], lang)} to {g(hi['static_margin'], lang)}, makes the aircraft more stable, and we paid for "
        f"it at every step. In statics: more nose-up stabiliser, less trimmed lift, more lost equilibria on the grid, and a "
        f"maximum lift-to-drag ratio down from {num(lo['value'], 1, lang)} to {num(hi['value'], 1, lang)}, "
        f"{pct(hi['value'] / lo['value'] - 1, 0, lang)}. In dynamics: a short period {num(w, 2, lang)} times stiffer but with "
        f"a damping ratio multiplied by {num(z, 2, lang)}, while the phugoid, set by the speed, hardly moves. For the pilot: "
        f"fewer Level 1 points, and a state feedback with a much larger pitch-rate gain to bring the damping back. So static "
        f"stability is necessary, but more is not better: the best centre of gravity is as far aft as the handling "
        f"qualities allow. Thank you; we are ready for your questions.",
        f"Pour conclure, que fait le centrage ? L'avancer, d'une marge de {g(lo['static_margin'], lang)} à "
        f"{g(hi['static_margin'], lang)}, rend l'avion plus stable, et nous l'avons payé à chaque étape. En statique : plus "
        f"de PHR à cabrer, moins de portance équilibrée, plus d'équilibres perdus sur la grille, et une finesse maximale "
        f"qui passe de {num(lo['value'], 1, lang)} à {num(hi['value'], 1, lang)}, soit {pct(hi['value'] / lo['value'] - 1, 0, lang)}. "
        f"En dynamique : une oscillation d'incidence {num(w, 2, lang)} fois plus raide mais un amortissement multiplié par "
        f"{num(z, 2, lang)}, alors que la phugoïde, fixée par la vitesse, bouge à peine. Pour le pilote : moins de points de "
        f"niveau 1, et un retour d'état avec un gain en tangage bien plus grand pour rendre l'amortissement. La stabilité "
        f"statique est nécessaire, mais plus n'est pas mieux : le meilleur centrage est aussi arrière que les qualités de "
        f"vol le permettent. Merci ; nous sommes prêts pour vos questions.")
    return Slide("conclusion", title, notes, bullets)


MARGIN = Story(
    "static-margin", _margin_thesis,
    ((("Statics: what the margin costs", "Statique : ce que coûte la marge"), 5), (("Dynamics: the modes", "Dynamique : les modes"), 2),
     (("The pilot: handling and feedback", "Le pilote : qualités de vol et retour d'état"), 2)),
    (m.pitch, m.dphr, m.trimmed_lift, m.polar, ms.trim, ms.short_period, ms.modes, ms.handling, ms.feedback),
    _margin_conclusion,
    lambda lang: tr(lang)("Our thread: one parameter, the static margin, from the statics to the pilot",
                          "Notre fil : un seul paramètre, la marge statique, de la statique au pilote"))



# --- reality ---------------------------------------------------------------------------------

def _reality_thesis(F, lang):
    t = tr(lang)
    v1, v2 = rs.validity(F.aircraft)["v1"].numbers, rs.validity(F.aircraft)["v2"].numbers
    d = v2["ratios"]["drag_ratio"]["median"]
    title = t("The course model is wrong in level but right in mechanism: set against the real aircraft",
              "Le modèle du cours se trompe de niveau mais pas de mécanisme : face à l'avion réel")
    notes = t(
        f"The course gives us a model of the {F.aircraft.full_name} built from textbook coefficients. Our axis is to set "
        f"it against the real aircraft, with three independent references: the certified limits from OpenAP's aircraft "
        f"data and the CS-25 rules, OpenAP's drag and thrust models fitted to real aircraft, and JSBSim, an open flight "
        f"simulator with its own aircraft file. Our thesis: the course model is wrong in level but right in mechanism. "
        f"Wrong in level, because it knows no operating limit, {v1['grid']['outside']} of the {v1['grid']['points']} grid "
        f"points are outside the real envelope, and its drag is {num(d, 2, lang)} times too high. Right in mechanism, "
        f"because the effects we built the talk on, the static margin setting the short-period frequency and the "
        f"altitude shortening the phugoid, appear in JSBSim too. We go from limits to performance, then to the modes. "
        f"Every number comes from our own code.",
        f"Le cours nous donne un modèle de {le(F.aircraft.full_name)} bâti sur des coefficients de manuel. Notre axe est de le "
        f"confronter à l'avion réel, avec trois références indépendantes : les limites certifiées des données avion "
        f"d'OpenAP et du règlement CS-25, les modèles de traînée et de poussée d'OpenAP ajustés sur des avions réels, et "
        f"JSBSim, un simulateur de vol ouvert avec son propre fichier avion. Notre thèse : le modèle du cours se trompe de "
        f"niveau mais pas de mécanisme. De niveau, car il ne connaît aucune limite d'utilisation, "
        f"{v1['grid']['outside']} des {v1['grid']['points']} points de la grille sont hors du domaine réel, et sa traînée "
        f"est {num(d, 2, lang)} fois trop forte. Pas de mécanisme, car les effets sur lesquels repose notre exposé, la marge "
        f"statique qui fixe la pulsation d'incidence et l'altitude qui raccourcit la phugoïde, se retrouvent dans JSBSim. "
        f"Nous irons des limites aux performances, puis aux modes.")
    return title, notes


def _reality_conclusion(F, lang):
    t = tr(lang)
    v = rs.validity(F.aircraft)
    v1, v2 = v["v1"].numbers, v["v2"].numbers
    p1 = v["v3"].numbers["points"][1]
    d, ld = v2["ratios"]["drag_ratio"]["median"], v2["ld_max"]
    title = t(f"Trust the course model's mechanisms, not its levels: drag × {num(d, 2, lang)}, L/D {num(ld['seed'], 1, lang)} vs {num(ld['openap'], 1, lang)}, modes right in trend",
              f"Croire les mécanismes du modèle du cours, pas ses niveaux : traînée × {num(d, 2, lang)}, finesse {num(ld['seed'], 1, lang)} contre {num(ld['openap'], 1, lang)}")
    bullets = (t(f"{v1['grid']['outside']} of {v1['grid']['points']} grid points outside the real envelope",
                 f"{v1['grid']['outside']} des {v1['grid']['points']} points hors du domaine réel"),
               t(f"Drag × {num(d, 2, lang)}, from the zero-lift drag", f"Traînée × {num(d, 2, lang)}, par la traînée à portance nulle"),
               t(f"Short period matches JSBSim at its margin ({num(p1['m_s'], 2, lang)})", f"Incidence conforme à JSBSim à sa marge ({num(p1['m_s'], 2, lang)})"),
               t("Altitude shortens the phugoid in both models", "L'altitude raccourcit la phugoïde dans les deux modèles"))
    notes = t(
        f"To conclude, what should a student believe in the course model? Not its levels. It flies at {v1['grid']['outside']} "
        f"grid points where the real aircraft may not, beyond its certified limits; its drag is {num(d, 2, lang)} times "
        f"OpenAP's, mostly zero-lift drag, so its maximum lift-to-drag ratio is {num(ld['seed'], 1, lang)} instead of "
        f"{num(ld['openap'], 1, lang)}; and its short period is better damped than JSBSim's. But its mechanisms hold. Given "
        f"the same static margin, about {num(p1['m_s'], 2, lang)}, its short-period frequency meets JSBSim's. The density "
        f"gradient shortens the phugoid in JSBSim as in the course model, and in both the five-state model matches the "
        f"non-linear response. And the textbook approximations tell us why the linear analysis works: the modes are well "
        f"separated. So the course model is the right tool to learn how an airliner behaves, and the wrong one to quote its "
        f"performance. Thank you; we are ready for your questions.",
        f"Pour conclure, que faut-il croire dans le modèle du cours ? Pas ses niveaux. Il vole en {v1['grid']['outside']} "
        f"points de la grille où l'avion réel n'a pas le droit d'aller, au-delà de ses limites certifiées ; sa traînée vaut "
        f"{num(d, 2, lang)} fois celle d'OpenAP, surtout par la traînée à portance nulle, d'où une finesse maximale de "
        f"{num(ld['seed'], 1, lang)} au lieu de {num(ld['openap'], 1, lang)} ; et son oscillation d'incidence est mieux "
        f"amortie que celle de JSBSim. Mais ses mécanismes tiennent. À marge statique égale, environ "
        f"{num(p1['m_s'], 2, lang)}, sa pulsation d'incidence rejoint celle de JSBSim. Le gradient de densité raccourcit la "
        f"phugoïde dans JSBSim comme dans le modèle du cours, et dans les deux le modèle à cinq états suit la réponse non "
        f"linéaire. Le modèle du cours est donc le bon outil pour comprendre un avion de ligne, pas pour citer ses performances. "
        f"Merci ; nous sommes prêts pour vos questions.")
    return Slide("conclusion", title, notes, bullets)


REALITY = Story(
    "reality", _reality_thesis,
    ((("Limits and performance", "Limites et performances"), 3), (("The course's trim and modes", "Trim et modes du cours"), 2),
     (("Modes against JSBSim", "Modes face à JSBSim"), 3), (("Textbook formulas", "Formules de manuel"), 1)),
    (rs.limits, rs.drag, rs.polar, m.trim_grid, r.modes_table, rs.short_period, r.phugoid, rs.phugoid, rs.lanchester),
    _reality_conclusion,
    lambda lang: tr(lang)("Our thread: the real limits, then OpenAP's performance, then JSBSim's modes",
                          "Notre fil : les limites réelles, puis les performances d'OpenAP, puis les modes de JSBSim"))

STORIES: dict[str, Story] = {"overview": OVERVIEW, "static-margin": MARGIN, "linear-vs-nonlinear": LINEAR, "fleet": FLEET,
                             "reality": REALITY}

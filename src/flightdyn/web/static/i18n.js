/* flightdyn explorer: texts in English and French, and numbers written the way each language writes them.
   French typography: decimal comma, a no-break space before ":" and a narrow one before ";", "?" and "!",
   thousands grouped by a narrow no-break space. The API's messages stay in English (as the command line's). */
"use strict";

(() => {
  const NB = "\u00a0";   // no-break space, before ":" in French
  const NNB = "\u202f";  // narrow no-break space, before ";" "?" "!" and between thousands
  const MINUS = "\u2212";

  /* key: [English, French]. Values may hold HTML (our own text only; never data from a request). */
  const T = {
    "title.explorer": ["explorer", "explorateur"],
    "title.sub": ["Longitudinal flight dynamics of six airliners (ENAC synthesis study) and level turns",
                  "Dynamique longitudinale de six avions de ligne (étude de synthèse ENAC) et virages en palier"],
    "page.title": ["flightdyn explorer", "flightdyn, explorateur"],
    "busy": ["computing…", "calcul en cours…"],
    "copy_link": ["Copy link", "Copier le lien"],
    "copy_link.tip": ["Copy the link of this view: tab and every input", "Copier le lien de cette vue (onglet et toutes les entrées)"],
    "copied": ["Link copied", "Lien copié"],
    "copy.manual": ["Copy this link:", "Copiez ce lien" + NB + ":"],
    "language": ["Language", "Langue"],
    "api_reference": ["API reference", "Référence de l'API"],
    "flight_condition": ["Flight condition", "Condition de vol"],
    "aircraft": ["Aircraft", "Avion"],
    "custom.label": ["Custom aircraft (JSON record, data-file schema)", "Avion personnalisé (enregistrement JSON, schéma des fichiers de données)"],
    "custom.apply": ["Use this aircraft", "Utiliser cet avion"],
    "custom.option": ["Custom aircraft (JSON)…", "Avion personnalisé (JSON)…"],
    "custom.not_shared": ["A custom aircraft is not stored in the link.", "Un avion personnalisé n'est pas conservé dans le lien."],
    "custom.bad_json": ["not valid JSON: {m}", "JSON non valide" + NB + ": {m}"],
    "fleet.error": ["cannot list the aircraft: {m}", "impossible de lister les avions" + NB + ": {m}"],
    "category": ["Handling category", "Catégorie de phase de vol"],
    "category.A": ["A — rapid manoeuvring, tracking", "A — manœuvres rapides, poursuite"],
    "category.B": ["B — climb, cruise, descent", "B — montée, croisière, descente"],
    "category.C": ["C — take-off, approach, landing", "C — décollage, approche, atterrissage"],
    "altitude": ["Altitude", "Altitude"],
    "altitude.tip": ["8000, 8000m, 26000ft or FL260", "8000, 8000m, 26000ft ou FL260"],
    "mach": ["Mach", "Mach"],
    "mach.tip": ["Mach number, 0 < M < 1 (0.7 or M0.7)", "Nombre de Mach, 0 < M < 1 (0.7 ou M0.7)"],
    "static_margin": ["Static margin m<sub>s</sub>", "Marge statique m<sub>s</sub>"],
    "static_margin.tip": ["static margin m_s, eq. (78)", "marge statique m_s, éq. (78)"],
    "mass_coeff": ["Mass coefficient k<sub>m</sub>", "Coefficient de masse k<sub>m</sub>"],
    "mass_coeff.tip": ["0.1 ≤ k_m ≤ 1, eq. (8)", "0,1 ≤ k_m ≤ 1, éq. (8)"],
    "w_h": ["Wind shear W<sub>h</sub>", "Cisaillement de vent W<sub>h</sub>"],
    "w_h.tip": ["vertical gust speed, m/s", "vitesse verticale de la rafale, m/s"],
    "controls.note": [
      "Type values with units in the boxes: <code>FL260</code>, <code>26000ft</code>, <code>M0.78</code>. The API behind the page: <code>/api/…</code> with the command line's flags.",
      "Les cases acceptent les unités" + NB + ": <code>FL260</code>, <code>26000ft</code>, <code>M0.78</code>. L'API derrière la page" + NB + ": <code>/api/…</code>, avec les options de la ligne de commande."],
    "hint.altitude": ["= {m} m ({ft} ft)", "= {m} m ({ft} ft)"],
    "hint.mach": ["V<sub>a</sub> = {mps} m/s = {kt} kt true airspeed", "V<sub>a</sub> = {mps} m/s = {kt} kt (vitesse vraie)"],
    "hint.mass": ["mass {kg} kg", "masse {kg} kg"],

    "tab.analysis": ["Analysis", "Analyse"],
    "tab.feedback": ["Feedback", "Retour d'état"],
    "tab.envelope": ["Envelope", "Domaine de vol"],
    "tab.turn": ["Turn calculator", "Virage"],

    "trim": ["Trim", "Équilibre"],
    "trim.alpha": ["angle of attack α<sub>e</sub>", "incidence α<sub>e</sub>"],
    "trim.dphr": ["stabiliser δ<sub>PHR,e</sub>", "braquage du PHR δ<sub>PHR,e</sub>"],
    "trim.dth": ["throttle δ<sub>th,e</sub>", "manette des gaz δ<sub>th,e</sub>"],
    "trim.va": ["true airspeed V<sub>a</sub>", "vitesse vraie V<sub>a</sub>"],
    "trim.altitude": ["altitude", "altitude"],
    "trim.mach": ["Mach number", "nombre de Mach"],
    "trim.mass": ["mass", "masse"],
    "trim.cl": ["lift coefficient C<sub>L,e</sub>", "coefficient de portance C<sub>L,e</sub>"],
    "trim.residual": ["equation residual", "résidu des équations"],
    "trim.residual.tip": ["largest |f₃…f₆| at the trim, SI units", "plus grand |f₃…f₆| à l'équilibre, unités SI"],
    "trim.note.noeq": ["No level equilibrium: the peak trimmed lift is {r} × the lift required.",
                       "Pas d'équilibre en palier" + NB + ": la portance équilibrée maximale vaut {r} × la portance nécessaire."],
    "trim.note.thrust": ["The equilibrium needs δ<sub>th</sub> = {d} > 1 (more than full thrust).",
                         "L'équilibre demande δ<sub>th</sub> = {d} > 1 (plus que la poussée maximale)."],
    "status.ok": ["trimmed", "équilibré"],
    "status.thrust-limited": ["thrust-limited (δ_th > 1)", "poussée insuffisante (δ_th > 1)"],
    "status.idle-limited": ["below idle (δ_th < 0)", "sous le ralenti (δ_th < 0)"],
    "status.no-equilibrium": ["no equilibrium", "pas d'équilibre"],
    "status.not-converged": ["not converged", "non convergé"],
    "status.error": ["error", "erreur"],

    "hq": ["Handling qualities", "Qualités de vol"],
    "hq.note": ["MIL-F-8785C, Class III airplanes (SPEC decision 10).", "MIL-F-8785C, avions de classe III (décision 10 de la SPEC)."],
    "hq.models": [
      "The level of the aircraft is the 5-state model's, which the non-linear response follows; A4's is shown beside it because the course asks for A4 (SPEC decision 14).",
      "Le niveau de l'avion est celui du modèle à 5 états, que suit la réponse non linéaire" + NNB + "; celui de A4 figure à côté car le cours le demande (décision 14 de la SPEC)."],
    "hq.verdict": ["{level} on the 5-state model (A4: {level4}), category {cat}.",
                   "{level} sur le modèle à 5 états (A4" + NB + ": {level4}), catégorie {cat}."],
    "hq.verdict_fb": ["Open loop: {open}; closed loop: {closed} (5-state model; on A4: {open4} → {closed4}), category {cat}.",
                      "Boucle ouverte" + NB + ": {open}" + NNB + "; boucle fermée" + NB + ": {closed} (modèle à 5 états" + NNB + "; sur A4" + NB + ": {open4} → {closed4}), catégorie {cat}."],
    "hq.not_assessed": ["Not assessed: the trim has no equilibrium, hence no modes.",
                        "Non évalué" + NB + ": pas d'équilibre, donc pas de modes."],
    "level.0": ["not assessed", "non évalué"],
    "level.1": ["Level 1", "Niveau 1"],
    "level.2": ["Level 2", "Niveau 2"],
    "level.3": ["Level 3", "Niveau 3"],
    "level.4": ["worse than Level 3", "pire que le niveau 3"],
    "level.short.4": ["worse than 3", "pire que 3"],
    "crit.phugoid": ["phugoid damping ζ<sub>p</sub>", "amortissement de la phugoïde ζ<sub>p</sub>"],
    "crit.sp_damping": ["short-period damping ζ<sub>sp</sub>", "amortissement de l'oscillation d'incidence ζ<sub>sp</sub>"],
    "crit.sp_frequency": ["short-period frequency: CAP (rad·s⁻²/g)", "pulsation de l'oscillation d'incidence" + NB + ": CAP (rad·s⁻²/g)"],
    "crit.overall": ["level of the point", "niveau du point"],
    "col.criterion": ["criterion (MIL-F-8785C §)", "critère (MIL-F-8785C §)"],
    "col.band": ["{level} band", "bande du {level}"],
    "band.t2": ["time to double t<sub>2</sub> ≥ {t} s", "temps de doublement t<sub>2</sub> ≥ {t} s"],
    "band.wn": ["ω<sub>sp</sub> ≥ {w} rad/s", "ω<sub>sp</sub> ≥ {w} rad/s"],
    "band.none": ["no bound", "sans borne"],
    "band.and": ["and", "et"],
    "col.value_level": ["{loop}, {model}", "{loop}, {model}"],
    "t2": ["t<sub>2</sub> = {t} s", "t<sub>2</sub> = {t} s"],

    "modes.title": ["Modes of A4 [V<sub>a</sub>, α, θ, q] and of the 5-state model", "Modes de A4 [V<sub>a</sub>, α, θ, q] et du modèle à 5 états"],
    "modes.note": ["The 5-state model [h, V<sub>a</sub>, α, θ, q] keeps the altitude (density gradient): the non-linear phugoid follows it (SPEC decision 8).",
                   "Le modèle à 5 états [h, V<sub>a</sub>, α, θ, q] garde l'altitude (gradient de masse volumique)" + NB + ": la phugoïde non linéaire le suit (décision 8 de la SPEC)."],
    "col.mode": ["mode", "mode"],
    "col.model": ["model", "modèle"],
    "col.loop": ["loop", "boucle"],
    "col.eigenvalue": ["eigenvalue (s⁻¹)", "valeur propre (s⁻¹)"],
    "col.wn": ["ω<sub>n</sub> (rad/s)", "ω<sub>n</sub> (rad/s)"],
    "col.period": ["period (s)", "période (s)"],
    "col.thalf": ["t<sub>½</sub> or t<sub>2</sub> (s)", "t<sub>½</sub> ou t<sub>2</sub> (s)"],
    "mode.short_period": ["short period", "oscillation d'incidence"],
    "mode.phugoid": ["phugoid", "phugoïde"],
    "mode.real": ["real pair", "racines réelles"],
    "half": ["{t} (half)", "{t} (moitié)"],
    "double": ["{t} (double)", "{t} (double)"],
    "model.A4": ["A4", "A4"],
    "model.A5": ["5 states", "5 états"],
    "loop.open": ["open loop", "boucle ouverte"],
    "loop.closed": ["closed loop", "boucle fermée"],
    "loop.target": ["target", "cible"],

    "chart.poles": ["Pole map with MIL-F-8785C level regions", "Carte des pôles et régions des niveaux MIL-F-8785C"],
    "chart.long": ["Wind-shear response, 240 s (phugoid)", "Réponse au cisaillement de vent, 240 s (phugoïde)"],
    "chart.short": ["Wind-shear response, 10 s (short period)", "Réponse au cisaillement de vent, 10 s (oscillation d'incidence)"],
    "chart.fb": ["Closed-loop wind-shear response, 240 s", "Réponse en boucle fermée au cisaillement de vent, 240 s"],
    "ax.re": ["real part (s⁻¹)", "partie réelle (s⁻¹)"],
    "ax.im": ["imaginary part (rad/s)", "partie imaginaire (rad/s)"],
    "ax.re_ph": ["real part (s⁻¹), phugoid zoom", "partie réelle (s⁻¹), zoom sur la phugoïde"],
    "ax.t": ["time t (s)", "temps t (s)"],
    "ax.dVa": ["ΔV<sub>a</sub> (m/s)", "ΔV<sub>a</sub> (m/s)"],
    "ax.dtheta": ["Δθ (°)", "Δθ (°)"],
    "ax.dh": ["Δh (m)", "Δh (m)"],
    "ax.dalpha": ["Δα (°)", "Δα (°)"],
    "ax.q": ["q (°/s)", "q (°/s)"],
    "ax.nz": ["n<sub>z</sub> (g)", "n<sub>z</sub> (g)"],
    "ax.ddphr": ["Δδ<sub>PHR</sub> (°)", "Δδ<sub>PHR</sub> (°)"],
    "ax.mach": ["Mach number", "nombre de Mach"],
    "ax.altitude": ["altitude (m)", "altitude (m)"],
    "pole.sp_region": ["short period, {level}", "oscillation d'incidence, {level}"],
    "pole.ph_region": ["phugoid, {level}", "phugoïde, {level}"],
    "pole.eig4": ["eigenvalues of A4", "valeurs propres de A4"],
    "pole.ph5": ["phugoid of the 5-state model", "phugoïde du modèle à 5 états"],
    "run.non-linear": ["non-linear", "non linéaire"],
    "run.linear-4": ["linear A4", "linéaire A4"],
    "run.linear-5": ["linear, 5 states (with h)", "linéaire, 5 états (avec h)"],
    "run.linear-6": ["linear, 6 states", "linéaire, 6 états"],
    "run.open_nl": ["open loop, non-linear", "boucle ouverte, non linéaire"],
    "run.closed_nl": ["closed loop, non-linear", "boucle fermée, non linéaire"],
    "run.closed_l4": ["closed loop, linear A4", "boucle fermée, linéaire A4"],
    "resp.note": ["W<sub>h</sub> = {w} m/s; α(0) = α<sub>e</sub> + atan(W<sub>h</sub>/V<sub>a</sub>); controls held at trim; non-linear model at relative tolerance {rtol}.",
                  "W<sub>h</sub> = {w} m/s" + NNB + "; α(0) = α<sub>e</sub> + atan(W<sub>h</sub>/V<sub>a</sub>)" + NNB + "; commandes fixes à l'équilibre" + NNB + "; modèle non linéaire à la tolérance relative {rtol}."],
    "resp.failed": ["{run}: stopped early ({m})", "{run}" + NB + ": arrêt prématuré ({m})"],

    "fb.title": ["PHR state feedback δ<sub>PHR</sub> = δ<sub>PHRe</sub> − K (x<sub>4</sub> − x<sub>4e</sub>)",
                 "Retour d'état sur le PHR δ<sub>PHR</sub> = δ<sub>PHRe</sub> − K (x<sub>4</sub> − x<sub>4e</sub>)"],
    "fb.note": ["Targets: the Level 1 rule (short period ζ<sub>sp</sub>, CAP moved into the Level 1 band; phugoid ζ raised to at least ζ<sub>ph,min</sub>), or your own (ω<sub>n</sub>, ζ) pairs. Leave a box empty to use the rule.",
                "Cibles" + NB + ": la règle du niveau 1 (oscillation d'incidence ζ<sub>sp</sub>, CAP ramené dans la bande du niveau 1" + NNB + "; ζ de la phugoïde porté au moins à ζ<sub>ph,min</sub>), ou vos propres couples (ω<sub>n</sub>, ζ). Laissez une case vide pour appliquer la règle."],
    "fb.sp_zeta": ["short-period ζ<sub>sp</sub> target", "ζ<sub>sp</sub> visé (oscillation d'incidence)"],
    "fb.sp_wn": ["short-period ω<sub>sp</sub> target (rad/s)", "ω<sub>sp</sub> visée (rad/s)"],
    "fb.ph_zeta_min": ["lowest phugoid ζ<sub>ph,min</sub> of the rule", "ζ<sub>ph,min</sub> minimal de la règle (phugoïde)"],
    "fb.ph_wn": ["phugoid ω<sub>ph</sub> target (rad/s)", "ω<sub>ph</sub> visée (rad/s)"],
    "fb.ph_zeta": ["phugoid ζ<sub>ph</sub> target", "ζ<sub>ph</sub> visé (phugoïde)"],
    "fb.rule": ["rule", "règle"],
    "fb.gains": ["Gains", "Gains"],
    "fb.poles": ["Poles, one row per mode", "Pôles, une ligne par mode"],
    "fb.hq": ["Handling qualities, open and closed loop", "Qualités de vol, boucle ouverte et boucle fermée"],
    "fb.no_design": ["no design", "pas de synthèse"],
    "fb.targets": ["Targets: short period ω<sub>n</sub> = {spw} rad/s, ζ = {spz}; phugoid ω<sub>n</sub> = {phw} rad/s, ζ = {phz} ({source}).",
                   "Cibles" + NB + ": oscillation d'incidence ω<sub>n</sub> = {spw} rad/s, ζ = {spz}" + NNB + "; phugoïde ω<sub>n</sub> = {phw} rad/s, ζ = {phz} ({source})."],
    "fb.source.rule": ["the Level 1 rule", "règle du niveau 1"],
    "fb.source.given": ["your targets", "vos cibles"],
    "fb.source.mixed": ["your targets and the rule", "vos cibles et la règle"],
    "fb.placement": ["Pole placement error {e} s⁻¹.", "Erreur de placement des pôles" + NB + ": {e} s⁻¹."],
    "col.gain": ["gain", "gain"],
    "col.value": ["value", "valeur"],
    "col.unit": ["unit", "unité"],

    "env.title": ["Envelope over altitude × Mach", "Domaine de vol en altitude × Mach"],
    "env.note": ["At the static margin, mass coefficient and category of the side panel. The cross marks the current point.",
                 "À la marge statique, au coefficient de masse et à la catégorie du panneau latéral. La croix marque le point courant."],
    "env.status": ["trim status", "statut de l'équilibre"],
    "env.level": ["handling level on A4, category {cat}", "niveau de qualités de vol sur A4, catégorie {cat}"],
    "env.sp_zeta": ["short-period damping ζ<sub>sp</sub>", "amortissement de l'oscillation d'incidence ζ<sub>sp</sub>"],
    "env.ph_zeta": ["phugoid damping ζ<sub>ph</sub> (A4)", "amortissement de la phugoïde ζ<sub>ph</sub> (A4)"],
    "env.current": ["current point", "point courant"],
    "env.real": ["real envelope: M ≤ min(M<sub>MO</sub>, Mach of V<sub>MO</sub>)", "domaine réel" + NB + ": M ≤ min(M<sub>MO</sub>, Mach de V<sub>MO</sub>)"],
    "env.real.note": ["Black line: the real envelope's speed boundary (M<sub>MO</sub> {mmo}, V<sub>MO</sub> {vmo} kt CAS, ceiling {ceiling} m; OpenAP data). The model knows no such limit: to its right, the points are outside the real envelope.",
                      "Trait noir" + NB + ": la limite de vitesse du domaine réel (M<sub>MO</sub> {mmo}, V<sub>MO</sub> {vmo} kt en vitesse conventionnelle, plafond {ceiling} m" + NNB + "; données OpenAP). Le modèle ignore cette limite" + NNB + ": à sa droite, les points sont hors du domaine réel."],
    "env.real.unknown": ["The real limits of this aircraft are unknown: no real envelope is drawn.",
                         "Les limites réelles de cet avion sont inconnues" + NNB + ": aucun domaine réel n'est tracé."],
    "real.inside": ["inside the real envelope", "dans le domaine de vol réel"],
    "real.outside": ["outside the real envelope: {reason}", "hors du domaine de vol réel" + NB + ": {reason}"],
    "real.unknown": ["real envelope unknown", "domaine de vol réel inconnu"],
    "real.tip": ["The aircraft's certified limits (M_MO, V_MO, ceiling from OpenAP; MTOW; CS-25.337 load factor), which the course model does not know",
                 "Les limites certifiées de l'avion (M_MO, V_MO et plafond d'OpenAP, MTOW, facteur de charge de la CS-25.337), que le modèle du cours ignore"],
    "reason.above MMO": ["above M<sub>MO</sub>", "au-delà de M<sub>MO</sub>"],
    "reason.above VMO": ["above V<sub>MO</sub>", "au-delà de V<sub>MO</sub>"],
    "reason.above ceiling": ["above the ceiling", "au-dessus du plafond"],
    "reason.above MTOW": ["above the MTOW", "au-delà de la masse maximale au décollage"],
    "reason.above load factor limit": ["above the limit load factor", "au-delà du facteur de charge limite"],
    "reason.limits unknown": ["limits unknown", "limites réelles inconnues"],
    "slides.title": ["Slides for the oral", "Diapositives de l'oral"],
    "slides.story": ["Storyline", "Axe de présentation"],
    "slides.format": ["Format", "Format"],
    "slides.download": ["Download the slides", "Télécharger les diapositives"],
    "slides.tip": ["The 15-minute oral (flightdyn slides) for the side panel's aircraft, in the page's language",
                   "L'exposé de 15 minutes (flightdyn slides) pour l'avion du panneau latéral, dans la langue de la page"],
    "slides.building": ["building… (about 20 s)", "préparation… (environ 20 s)"],
    "slides.done": ["downloaded: {name}", "téléchargé" + NB + ": {name}"],
    "slides.custom": ["the slides exist for the six aircraft of the course only, not for a custom aircraft",
                      "les diapositives n'existent que pour les six avions du cours, pas pour un avion personnalisé"],
    "slides.error": ["slides not built: {m}", "diapositives non produites" + NB + ": {m}"],
    "story.overview": ["overview", "vue d'ensemble"],
    "story.static-margin": ["static margin", "marge statique"],
    "story.linear-vs-nonlinear": ["linear vs non-linear", "linéaire ou non linéaire"],
    "story.fleet": ["the six aircraft", "les six avions"],
    "story.reality": ["model vs reality", "modèle face à la réalité"],

    "turn.title": ["Coordinated level turn: give any two", "Virage coordonné en palier" + NB + ": donnez deux grandeurs"],
    "turn.first": ["first quantity", "première grandeur"],
    "turn.second": ["second quantity", "seconde grandeur"],
    "turn.g": ["gravity g (m/s²)", "pesanteur g (m/s²)"],
    "turn.exact": ["Exact values", "Valeurs exactes"],
    "turn.speed": ["true airspeed", "vitesse vraie"],
    "turn.bank": ["bank φ", "inclinaison φ"],
    "turn.n": ["load factor n", "facteur de charge n"],
    "turn.radius": ["radius R", "rayon R"],
    "turn.rate": ["rate of turn ω", "vitesse de virage ω"],
    "turn.half": ["half turn (180°)", "demi-tour (180°)"],
    "turn.full": ["full turn (360°)", "tour complet (360°)"],
    "turn.same": ["choose two different quantities", "choisissez deux grandeurs différentes"],
    "q.speed": ["true airspeed (kt)", "vitesse vraie (kt)"],
    "q.bank": ["bank (°)", "inclinaison (°)"],
    "q.radius": ["radius (NM)", "rayon (NM)"],
    "q.rate": ["rate of turn (°/min)", "vitesse de virage (°/min)"],
    "q.half_turn": ["half-turn time (s)", "durée du demi-tour (s)"],
    "limits.title": ["The aircraft's steepest level turn", "Virage en palier le plus serré de l'avion"],
    "limits.note": ["The trimmed aircraft model in a coordinated level turn at the side panel's altitude, Mach number, static margin and mass (flightdyn turn --aircraft).",
                    "Le modèle d'avion équilibré en virage coordonné en palier, à l'altitude, au Mach, à la marge statique et à la masse du panneau latéral (flightdyn turn --aircraft)."],
    "limits.condition": ["{aircraft} at {alt} m, Mach {mach}, m<sub>s</sub> = {ms}, k<sub>m</sub> = {km}: true airspeed {kt} kt.",
                         "{aircraft} à {alt} m, Mach {mach}, m<sub>s</sub> = {ms}, k<sub>m</sub> = {km}" + NB + ": vitesse vraie {kt} kt."],
    "lim.level_status": ["straight level flight", "vol rectiligne en palier"],
    "lim.max_bank_deg": ["maximum bank φ<sub>max</sub>", "inclinaison maximale φ<sub>max</sub>"],
    "lim.limited_by": ["limited by", "limitée par"],
    "lim.stall_bank_deg": ["bank at the stall limit", "inclinaison à la limite de décrochage"],
    "lim.thrust_bank_deg": ["bank at full thrust", "inclinaison à pleine poussée"],
    "lim.load_factor_bank_deg": ["bank at the limit load factor", "inclinaison au facteur de charge limite"],
    "lim.min_radius_nm": ["minimum radius", "rayon minimal"],
    "lim.min_radius_m": ["minimum radius", "rayon minimal"],
    "lim.max_rate_deg_per_s": ["maximum rate of turn", "vitesse de virage maximale"],
    "lim.max_rate_deg_per_min": ["maximum rate of turn", "vitesse de virage maximale"],
    "lim.max_load_factor": ["load factor n at φ<sub>max</sub>", "facteur de charge n à φ<sub>max</sub>"],
    "lim.alpha_deg": ["angle of attack α at φ<sub>max</sub>", "incidence α à φ<sub>max</sub>"],
    "lim.dphr_deg": ["stabiliser δ<sub>PHR</sub> at φ<sub>max</sub>", "braquage du PHR δ<sub>PHR</sub> à φ<sub>max</sub>"],
    "lim.dth": ["throttle δ<sub>th</sub> at φ<sub>max</sub>", "manette des gaz δ<sub>th</sub> à φ<sub>max</sub>"],
    "lim.inside_envelope": ["inside the aircraft's real envelope", "dans le domaine de vol réel de l'avion"],
    "lim.envelope_reason": ["outside the real envelope because", "hors du domaine réel car"],
    "lim.load_factor_limit": ["limit load factor", "facteur de charge limite"],
    "lim.model_max_bank_deg": ["maximum bank of the model alone", "inclinaison maximale du modèle seul"],
    "lim.model_limited_by": ["the model alone is limited by", "le modèle seul est limité par"],
    "limit.thrust": ["thrust (δ<sub>th</sub> = 1)", "poussée (δ<sub>th</sub> = 1)"],
    "limit.stall": ["stall (maximum trimmed lift)", "décrochage (portance équilibrée maximale)"],
    "limit.load-factor": ["limit load factor (CS-25.337)", "facteur de charge limite (CS-25.337)"],
    "limit.load_factor": ["limit load factor (CS-25.337)", "facteur de charge limite (CS-25.337)"],
    "limit.search-limit": ["search range (n = 10 or q = 1 rad/s)", "bornes de recherche (n = 10 ou q = 1 rad/s)"],
    "limit.not-converged": ["not converged", "non convergé"],
    "yes": ["yes", "oui"],
    "no": ["no", "non"],
    "rules.title": ["Rules of thumb beside the exact values", "Règles pratiques face aux valeurs exactes"],
    "rules.note": ["Seed 001 §2; V in kt, φ in °, ω in °/min. The error is shown only inside the speed and bank range each rule is meant for; outside it the row is greyed.",
                   "Document 001 §2" + NNB + "; V en kt, φ en °, ω en °/min. L'erreur n'est affichée que dans la plage de vitesse et d'inclinaison prévue pour chaque règle" + NNB + "; en dehors, la ligne est grisée."],
    "col.rule": ["rule", "règle"],
    "col.case": ["case", "cas"],
    "col.domain_speed": ["meant for V (kt)", "prévue pour V (kt)"],
    "col.domain_bank": ["meant for φ (°)", "prévue pour φ (°)"],
    "col.rule_gives": ["rule gives", "la règle donne"],
    "col.exact": ["exact", "valeur exacte"],
    "col.error": ["error", "écart"],
    "case.rate one": ["rate one (180°/min)", "taux 1 (180°/min)"],
    "case.27° bank": ["27° bank", "inclinaison de 27°"],
    "case.general": ["any turn", "tout virage"],
    "rules.outside": ["outside its domain", "hors de son domaine"],

    "export.png": ["PNG", "PNG"],
    "export.csv": ["CSV", "CSV"],
    "export.png.tip": ["Download the chart as a PNG image", "Télécharger le graphique en image PNG"],
    "export.csv.tip": ["Download the chart's data as CSV", "Télécharger les données du graphique en CSV"],
    "export.table.tip": ["Download the table as CSV", "Télécharger le tableau en CSV"],
  };

  /* Plotly's own texts (mode bar), and its number format, in French. */
  const PLOTLY_FR = {
    moduleType: "locale", name: "fr",
    dictionary: {
      "Autoscale": "Échelle automatique", "Box Select": "Sélection rectangulaire", "Click to enter Colorscale title": "",
      "Compare data on hover": "Comparer les données au survol", "Double-click to zoom back out": "Double-cliquez pour dézoomer",
      "Download plot as a PNG": "Télécharger le graphique en PNG", "Download plot": "Télécharger le graphique",
      "Lasso Select": "Sélection au lasso", "Pan": "Translation", "Reset axes": "Réinitialiser les axes",
      "Reset view": "Réinitialiser la vue", "Show closest data on hover": "Afficher la donnée la plus proche au survol",
      "Toggle Spike Lines": "Afficher ou masquer les lignes de repère", "Zoom": "Zoom", "Zoom in": "Zoom avant",
      "Zoom out": "Zoom arrière", "Produced with Plotly.js": "Produit avec Plotly.js",
    },
    format: {decimal: ",", thousands: NNB},
  };

  let lang = "en";

  function fill(text, vars) {
    return vars ? text.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? String(vars[k]) : m)) : text;
  }

  /** The text of `key` in the current language (HTML allowed), with {name} filled from `vars`. */
  function t(key, vars) {
    const entry = T[key];
    if (!entry) return fill(key, vars);
    return fill(entry[lang === "fr" ? 1 : 0], vars);
  }

  const has = (key) => Object.prototype.hasOwnProperty.call(T, key);

  /** Plain text of an HTML label: subscripts become "_x" (for chart hover, CSV and tooltips). */
  function plain(html) {
    return String(html).replace(/<sub>(.*?)<\/sub>/g, "_$1").replace(/<[^>]+>/g, "");
  }

  /* ---------- numbers ----------
     Written by the rules of flightdyn.i18n.Locale, served by /api/locale (the report's and the slides'
     rules: one home), loaded before anything is shown. Should that fail, numbers are shown plain. */
  const PLAIN = {decimal: ".", thousands: "", minus: "-", percent_space: "", group_from: Infinity, sci_below: 0,
                 sci_from: Infinity, missing: "–", times_ten: "e", superscripts: "0123456789-"};
  let LOCALES = null;
  const rules = () => (LOCALES ? LOCALES[lang === "fr" ? "fr" : "en"] : PLAIN);
  const finite = (v) => typeof v === "number" && Number.isFinite(v);

  function setLocales(served) {
    if (served && served.en && served.fr) LOCALES = served;
  }

  function localise(s) {
    // s: a plain JavaScript number string ("-1234.5"): the locale's minus, decimal mark and grouping.
    const r = rules();
    let neg = s.startsWith("-");
    if (neg) s = s.slice(1);
    let [int, frac] = s.split(".");
    if (Number(int) >= r.group_from) int = int.replace(/\B(?=(\d{3})+(?!\d))/g, r.thousands);
    const out = frac !== undefined ? int + r.decimal + frac : int;
    if (neg && /[1-9]/.test(out)) return r.minus + out;
    return out;
  }

  /** `v` with `d` decimals. */
  function fixed(v, d) {
    return finite(v) ? localise(v.toFixed(d)) : rules().missing;
  }

  /** `v` with `sig` significant digits; a × 10ⁿ outside the locale's range. */
  function sig(v, digits = 4) {
    if (!finite(v)) return rules().missing;
    if (v === 0) return "0";
    const a = Math.abs(v);
    if (a < rules().sci_below || a >= rules().sci_from) return sci(v, digits);
    const e = Math.floor(Math.log10(a));
    const d = Math.max(0, digits - 1 - e);
    return localise(v.toFixed(d));
  }

  /** Scientific notation a × 10ⁿ with `digits` significant digits. */
  function sci(v, digits = 3) {
    const r = rules();
    if (!finite(v)) return r.missing;
    if (v === 0) return "0";
    const [m, e] = v.toExponential(digits - 1).split("e");
    const exp = String(Number(e)).split("").map((c) => (c === "-" ? r.superscripts[10] : r.superscripts[Number(c)])).join("");
    return `${localise(m)}${r.times_ten}${exp}`;
  }

  /** A complex pair as one text: "−0.0274 ± 0.0475j"; a real value alone. */
  function complexPair(re, im, digits = 4) {
    if (!finite(re)) return "–";
    if (!finite(im) || im === 0) return sig(re, digits);
    return `${sig(re, digits)} ± ${sig(Math.abs(im), digits)}j`;
  }

  /** Number read back from a text of this page (for checks and CSV): French or English. */
  function parse(text) {
    const r = rules();
    let s = String(text).replace(/[\u202f\u00a0 ]/g, "").split(r.thousands || "\u0000").join("");
    return Number(s.replace(r.minus, "-").replace(MINUS, "-").replace(r.decimal, "."));
  }

  function setLang(value) {
    lang = value === "fr" ? "fr" : "en";
    document.documentElement.lang = lang;
    document.title = t("page.title");
    for (const el of document.querySelectorAll("[data-i18n]")) el.textContent = plain(t(el.dataset.i18n));
    for (const el of document.querySelectorAll("[data-i18n-html]")) el.innerHTML = t(el.dataset.i18nHtml);
    for (const el of document.querySelectorAll("[data-i18n-title]")) el.title = plain(t(el.dataset.i18nTitle));
    for (const el of document.querySelectorAll("[data-i18n-placeholder]")) el.placeholder = plain(t(el.dataset.i18nPlaceholder));
    for (const el of document.querySelectorAll("[data-i18n-aria]")) el.setAttribute("aria-label", plain(t(el.dataset.i18nAria)));
    if (window.Plotly && !setLang.registered) {
      Plotly.register(PLOTLY_FR);
      setLang.registered = true;
    }
  }

  /** The language of a first visit: the browser's, French or English. */
  function browserLang() {
    const langs = navigator.languages && navigator.languages.length ? navigator.languages : [navigator.language || "en"];
    for (const l of langs) {
      const base = String(l).toLowerCase().slice(0, 2);
      if (base === "fr" || base === "en") return base;
    }
    return "en";
  }

  window.I18N = {t, has, plain, fixed, sig, sci, complexPair, parse, setLang, setLocales, browserLang,
                 get lang() { return lang; }, MINUS, NB, NNB};
})();

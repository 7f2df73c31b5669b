/* flightdyn explorer: the page over the JSON API (/api/...). No external resources.
   The view lives in the URL's query string (tab, language and every input): opening a link restores it,
   changing an input rewrites the URL without reloading. Texts come from i18n.js, exports from export.js. */
"use strict";

(() => {
  const I = window.I18N;
  const {t, plain} = I;
  const {$, stopText, renderPoleMap, renderFeedback, renderFeedbackTable, buildSliders, plotConfig, finite, short, setNum, badge, cell, fillRows, levelText, levelBadge, typesetUnit, bandText, criterionValue, VALUE_KEY, fillHandlingTable, columnOf, sector, rgba, pastel, STATE_INDEX, drawRuns, RUN_STYLE, modePairs, poleRow, STATUS_ORDER, discreteScale, regionLabels, renderEnvelope, insideDomain, renderTurn, LIMIT_ECHO, LIMIT_BESIDE, LIMIT_UNITS, limitUnit, limitValueHtml, renderLimits, renderRealFlag} = window.FDV;
  const KNOT = 1852 / 3600;
  const DEG = 180 / Math.PI;
  const DEBOUNCE_MS = 120;
  const SLIDERS = ["altitude", "mach", "static_margin", "mass_coeff", "w_h"];
  const TABS = ["analysis", "feedback", "envelope", "turn", "modes"];
  const {design: DESIGN, turn: TURN} = window.FDF;
  const FDK = window.FDK;
  /* The status and level colours: flightdyn.core.palette, served by /api/palette (one home with the report). */
  let palette = {status: {}, level: {}, status_hatches: {}, level_hatches: {}};

  const state = {
    aircraft: "A320", custom: null, category: "B",
    altitude: "8000", mach: "0.7", static_margin: "0.2", mass_coeff: "0.5", w_h: "2",
  };
  let activeTab = "analysis";
  let fleet = [];
  const stale = {analysis: true, feedback: true, envelope: true, turn: true, modes: true};
  const cache = {};
  const controllers = {};
  let pending = 0;
  let lastPoint = null;
  const timers = {};
  function later(key, ms, fn) {
    clearTimeout(timers[key]);
    timers[key] = setTimeout(fn, ms);
  }

  /** A failed answer: its message in the page's language, from the error's code and params (SPEC, errors). */
  class ApiError extends Error {
    constructor(status, doc) {
      const found = doc && typeof doc === "object" ? doc : {error: String(doc)};
      super(errorText(found, status));
      this.status = status;
      this.code = found.code || "error";
      this.params = found.params || {};
    }
  }

  /** The message ids of the label of each request parameter the page's forms name otherwise (its `.tip`: what it takes). */
  const PARAMETER_WORDS = {speed: "q.speed", bank: "q.bank", radius: "q.radius", rate: "q.rate", half_turn: "q.half_turn",
                           g: "turn.g", sp_zeta: "fb.sp_zeta", sp_wn: "fb.sp_wn", ph_zeta_min: "fb.ph_zeta_min",
                           ph_wn: "fb.ph_wn", ph_zeta: "fb.ph_zeta"};

  /** The text of a failure `doc` ({error, code, params}): message `error.<code>` of the catalogue, the
      parameter it names by the page's own label and hint; the English sentence when there is no message. */
  function errorText(doc, status) {
    const params = {message: doc.error || String(status), ...(doc.params || {})};
    for (const [k, v] of Object.entries(params)) if (typeof v === "number") params[k] = I.shortest(v);
    if (params.name) {
      const key = PARAMETER_WORDS[params.name] || params.name;
      params.label = I.has(key) ? plain(t(key)) : params.name;
      params.expected = I.has(`${key}.tip`) ? plain(t(`${key}.tip`)) : params.message;
    }
    const key = `error.${doc.code}`;
    return doc.code && I.has(key) ? plain(t(key, params)) : params.message;
  }

  function setBusy(delta) {
    pending += delta;
    document.body.dataset.busy = pending > 0 ? "1" : "0";
    $("busy").hidden = pending <= 0;
    window.FDA.busy(pending > 0);
  }

  /* One request per channel at a time: a newer request aborts the older one. */
  async function api(channel, path, params) {
    if (controllers[channel]) controllers[channel].abort();
    const ctrl = new AbortController();
    controllers[channel] = ctrl;
    setBusy(+1);
    try {
      let resp;
      if (state.custom && Object.prototype.hasOwnProperty.call(params, "aircraft")) {
        resp = await fetch(path, {
          method: "POST", headers: {"Content-Type": "application/json"},
          body: JSON.stringify({...params, aircraft: state.custom}), signal: ctrl.signal,
        });
      } else {
        resp = await fetch(path + "?" + new URLSearchParams(params).toString(), {signal: ctrl.signal});
      }
      let doc;
      try {
        doc = await resp.json();
      } catch (e) {
        if (aborted(e) || ctrl.signal.aborted) throw e;  // superseded while its body was read: not an error
        throw new ApiError(resp.status, `${resp.status} ${resp.statusText}`);
      }
      if (!resp.ok) throw new ApiError(resp.status, doc && doc.error ? doc : `${resp.status} ${resp.statusText}`);
      return doc;
    } finally {
      setBusy(-1);
      if (controllers[channel] === ctrl) delete controllers[channel];
    }
  }

  const aborted = (err) => err && err.name === "AbortError";
  /** A request whose answer may never be awaited (an earlier one failed): its rejection is handled. */
  const later_ok = (promise) => { promise.catch(() => {}); return promise; };

  function showError(message) {
    const bar = $("error-bar");
    bar.textContent = message;
    bar.hidden = !message;
  }

  function condition() {
    return {aircraft: state.aircraft, altitude: state.altitude, mach: state.mach,
            static_margin: state.static_margin, mass_coeff: state.mass_coeff};
  }


  /* ---------- the URL: tab, language and every input ---------- */
  function writeUrl() {
    const q = new URLSearchParams();
    q.set("tab", activeTab);
    q.set("aircraft", state.custom ? (fleet[0] ? fleet[0].name : "A320") : state.aircraft);
    for (const name of SLIDERS) q.set(name, state[name]);
    q.set("category", state.category);
    for (const [name, v] of Object.entries(DESIGN.params())) q.set(name, v);
    for (const [name, v] of Object.entries(TURN.inputs())) q.set(name, v);
    for (const [name, v] of Object.entries(window.FDM.inputs())) q.set(name, v);
    for (const [name, v] of Object.entries(window.FDX.inputs())) q.set(name, v);
    for (const [name, v] of Object.entries(window.FDC.inputs())) q.set(name, v);
    q.set("story", $("slides-story").value);
    q.set("lang", I.lang);
    if (window.FDS.projector) q.set("view", "projector");
    window.FDS.sayCondition(state);
    const url = `${location.pathname}?${q.toString()}`;
    if (url !== location.pathname + location.search) history.replaceState(null, "", url);
  }

  function fleetName(text) {
    const key = String(text).toLowerCase().replace(/[\s-]/g, "");
    const hit = fleet.find((a) => a.name.toLowerCase().replace(/-/g, "") === key ||
                                  a.full_name.toLowerCase().replace(/[\s-]/g, "") === key);
    return hit ? hit.name : null;
  }

  /** Apply the query string to the inputs (before the first request). */
  function readUrl() {
    const q = new URLSearchParams(location.search);
    if (q.has("tab") && TABS.includes(q.get("tab"))) activeTab = q.get("tab");
    if (q.has("aircraft")) {
      const name = fleetName(q.get("aircraft"));
      if (name) state.aircraft = name;
      else showError(`aircraft=${q.get("aircraft")}: ${fleet.map((a) => a.name).join(", ")}`);
    }
    for (const name of SLIDERS) {
      if (!q.has(name) || !q.get(name).trim()) continue;
      state[name] = q.get(name).trim();
      $(`${name}-text`).value = I.shownTyped(state[name]);
      const n = Number(state[name]);
      if (Number.isFinite(n)) $(`${name}-range`).value = String(n);
    }
    if (q.has("category") && ["A", "B", "C"].includes(q.get("category").toUpperCase())) state.category = q.get("category").toUpperCase();
    $("category").value = state.category;
    $("aircraft").value = state.aircraft;
    DESIGN.restore(q);
    TURN.restore(q);
    window.FDM.restore(q);
    if (q.has("story") && [...$("slides-story").options].some((o) => o.value === q.get("story"))) $("slides-story").value = q.get("story");
  }

  /* ---------- language ---------- */
  function applyLanguage(lang) {
    const before = [...document.querySelectorAll(".typed, .form-grid input[type=text]")].map((box) => [box, I.typed(box.value)]);
    I.setLang(lang);
    for (const [box, value] of before) box.value = I.shownTyped(value);  // every box in the new language's numbers
    $("lang").value = I.lang;
    const custom = $("aircraft").querySelector('option[value="__custom__"]');
    if (custom) custom.textContent = t("custom.option");
    TURN.fill();
    window.EXPORT.decorate(() => (state.custom ? "custom" : state.aircraft));
    window.FDA.nameScrolls();
    window.FDX.render();
    renderAll();
  }

  function renderAll() {
    const safe = (fn) => { try { fn(); } catch (err) { console.warn(err); } };
    if (cache.modes) safe(() => { renderTrim(cache.modes); FDK.renderModes(cache.modes); });
    if (cache.table) safe(() => FDK.renderHandlingCard(cache.table));
    if (cache.modes || cache.handling) safe(() => { renderPoleMap(cache.modes, cache.handling, palette); window.FDC.decoratePoles($("pole-map")); });
    if (cache.simLong) safe(() => drawResponse(cache.simLong, "resp-long", "resp-long-note", LONG_ROWS));
    if (cache.simShort) safe(() => drawResponse(cache.simShort, "resp-short", "resp-short-note", SHORT_ROWS));
    if (cache.fb) safe(() => renderFeedback(cache.fb));
    if (cache.fbTable) safe(() => renderFeedbackTable(cache.fbTable, cache.fb));
    if (cache.env) safe(() => renderEnvelope(cache.env, palette, envelopePoint()));
    if (cache.turn) safe(() => renderTurn(cache.turn, cache.domains));
    if (cache.limits) safe(() => renderLimits(cache.limits));
    if (cache.shapes) safe(() => { renderShapesStatus(cache.shapes); window.FDM.relabel(); });
    safe(renderCompare);
  }

  /** A and B side by side (compare.js): B's documents are the side panel's. */
  function renderCompare() {
    window.FDC.render({modes: cache.modes, table: cache.table, long: cache.simLong, limits: cache.bLimits || cache.limits});
  }

  /* ---------- inputs ---------- */
  /** A new condition: every tab is out of date; the shown one is computed again after a short pause. While a
      slider is dragged (`heavy` false) only its light results follow (trim, poles, handling); the responses
      wait for the release and are marked out of date meanwhile. */
  function schedule(heavy = true) {
    writeUrl();
    later("condition", DEBOUNCE_MS, () => {
      for (const k of Object.keys(stale)) stale[k] = true;
      refresh(activeTab, heavy);
    });
  }

  function setupSliders() {
    for (const name of SLIDERS) {
      const range = $(`${name}-range`);
      const text = $(`${name}-text`);
      let dragging = false;
      range.addEventListener("pointerdown", () => { dragging = true; });
      range.addEventListener("input", () => {
        text.value = I.shownTyped(range.value);
        text.classList.remove("bad");
        $(`${name}-hint`).textContent = "";
        state[name] = range.value;
        schedule(!dragging);
      });
      range.addEventListener("change", () => { dragging = false; schedule(true); });  // released: everything
      const fromText = () => {
        const value = I.typed(text.value);  // "0,78" on a French page is 0.78
        if (!value || value === state[name]) return;
        state[name] = value;
        const number = Number(value);
        if (Number.isFinite(number)) range.value = String(number);
        schedule();
      };
      text.addEventListener("change", fromText);
      text.addEventListener("keydown", (ev) => { if (ev.key === "Enter") fromText(); });
    }
    $("category").addEventListener("change", () => { state.category = $("category").value; schedule(); });
  }

  /** Mark the input a failure names (its `params.name`, given by the server). */
  function markBadInput(err) {
    for (const name of SLIDERS) $(`${name}-text`).classList.remove("bad");
    const name = err && err.params ? err.params.name : null;
    if (SLIDERS.includes(name)) $(`${name}-text`).classList.add("bad");
  }

  async function setupAircraft() {
    const select = $("aircraft");
    try {
      fleet = (await api("aircraft", "/api/aircraft", {})).aircraft;
    } catch (err) {
      showError(plain(t("fleet.error", {m: err.message})));
    }
    for (const a of fleet) {
      const opt = document.createElement("option");
      opt.value = a.name;
      opt.textContent = `${a.name} — ${a.full_name} (${a.team})`;
      select.append(opt);
    }
    const custom = document.createElement("option");
    custom.value = "__custom__";
    custom.textContent = t("custom.option");
    select.append(custom);
    select.value = state.aircraft;
    const template = fleet.find((a) => a.name === "A320") || fleet[0];
    if (template) $("custom-aircraft").value = JSON.stringify({...template, name: "Custom", full_name: "Custom aircraft"}, null, 2);
    select.addEventListener("change", () => {
      const isCustom = select.value === "__custom__";
      $("custom-box").hidden = !isCustom;
      if (!isCustom) {
        state.aircraft = select.value;
        state.custom = null;
        schedule();
      }
    });
    $("custom-apply").addEventListener("click", () => {
      try {
        state.custom = JSON.parse($("custom-aircraft").value);
        state.aircraft = "custom";
        $("custom-error").textContent = "";
        schedule();
      } catch (err) {
        $("custom-error").textContent = plain(t("custom.bad_json", {m: err.message}));
      }
    });
  }

  async function loadLocales() {
    try {
      I18N.setLocales(await api("locale", "/api/locale", {}));
    } catch (err) {
      showError(`/api/locale: ${err.message}`);
    }
  }

  async function loadPalette() {
    try {
      palette = await api("palette", "/api/palette", {});
    } catch (err) {
      showError(`/api/palette: ${err.message}`);
    }
    const root = document.documentElement.style;
    for (const [k, c] of Object.entries(palette.level)) root.setProperty(`--l${k}`, c);
    for (const [k, c] of Object.entries(palette.status)) root.setProperty(`--st-${k}`, c);
  }

  /* ---------- tabs ---------- */
  function showTab(tab) {
    activeTab = tab;
    for (const b of document.querySelectorAll(".tab")) b.classList.toggle("active", b.dataset.tab === tab);
    window.FDA.selectTab(tab);
    for (const p of document.querySelectorAll(".panel")) p.hidden = p.dataset.tab !== tab;
    window.FDM.play(window.FDM.playing);  // the animation runs only while its tab is shown
  }

  function openTab(tab) {
    showTab(tab);
    writeUrl();
    refresh(activeTab);
    window.dispatchEvent(new Event("resize"));
  }

  function setupTabs() {
    for (const btn of document.querySelectorAll(".tab")) btn.addEventListener("click", () => openTab(btn.dataset.tab));
    window.FDA.setupTabs(openTab);
    // every tab's point (the side panel's) can be sent to the mode animation
    for (const btn of document.querySelectorAll(".send-modes")) btn.addEventListener("click", () => openTab("modes"));
  }

  function refresh(tab, heavy = true) {
    if (!stale[tab]) return;
    if (heavy || tab !== "analysis") stale[tab] = false;  // a light pass leaves the responses to do
    if (!heavy && (tab === "feedback" || tab === "envelope")) { stale[tab] = true; return; }  // heavy work: on release
    ({analysis: refreshAnalysis, feedback: refreshFeedback, envelope: refreshEnvelope, turn: refreshTurn, modes: refreshShapes})[tab](heavy);
  }

  /* ---------- analysis ---------- */
  const LONG_ROWS = [["V_a", "ax.dVa", 1, true], ["theta", "ax.dtheta", DEG, true], ["h_G", "ax.dh", 1, true], ["alpha", "ax.dalpha", DEG, true]];
  const SHORT_ROWS = [["alpha", "ax.dalpha", DEG, true], ["q", "ax.q", DEG, false], ["theta", "ax.dtheta", DEG, true], ["n_z", "ax.nz", 1, false]];

  /** The wind-shear responses already computed, by condition (a drag back to a condition is answered at once). */
  const responses = new Map();
  const RESPONSES_KEPT = 40;

  function response(cond, duration) {
    const params = {...cond, w_h: state.w_h, duration};
    const key = JSON.stringify([params, state.custom]);  // a custom aircraft is sent whole: it is part of the key
    if (responses.has(key)) return Promise.resolve(responses.get(key));
    return later_ok(api(`sim-${duration}`, "/api/simulate", params).then((doc) => {
      responses.set(key, doc);
      if (responses.size > RESPONSES_KEPT) responses.delete(responses.keys().next().value);
      return doc;
    }));
  }

  /** Mark the response charts as showing another condition than the side panel's, until their update comes. */
  function markStale(on) {
    for (const id of ["resp-long", "resp-short"]) {
      const card = $(id).closest(".card");
      card.classList.toggle("stale", on);
      $(id).setAttribute("aria-busy", on ? "true" : "false");
      let label = card.querySelector(".stale-note");
      if (!label) {
        label = Object.assign(document.createElement("span"), {className: "stale-note"});
        card.querySelector("h2").firstElementChild.after(label);
      }
      label.textContent = on ? plain(t("resp.stale")) : "";
    }
  }

  async function refreshAnalysis(heavy = true) {
    const cond = condition();
    showError("");
    const modes = later_ok(api("modes", "/api/modes", cond));
    const handling = later_ok(api("handling", "/api/handling", {...cond, category: state.category}));
    const table = later_ok(api("table", "/api/handling_table", {...cond, category: state.category}));
    for (const key of ["modes", "handling", "table", "simLong", "simShort"]) delete cache[key];
    try {
      cache.modes = await modes;
      renderTrim(cache.modes);
      FDK.renderModes(cache.modes);
      markBadInput("");
    } catch (err) {
      if (aborted(err)) return;
      FDK.renderTrimError(err.message);
      markBadInput(err);
    }
    // no equilibrium (or a refused input): one card says why; nothing is computed from a point that has none
    if (!showEquilibrium(cache.modes)) return;
    markStale(true);
    const long = heavy ? response(cond, "240") : null;
    const short = heavy ? response(cond, "10") : null;
    try {
      cache.handling = await handling;
    } catch (err) {
      if (aborted(err)) return;
    }
    try {
      cache.table = await table;
      FDK.renderHandlingCard(cache.table);
    } catch (err) {
      if (aborted(err)) return;
      badge($("hq-overall"), t("status.error"), "");
      $("hq-verdict").textContent = err.message;
      $("hq-table").querySelector("thead").replaceChildren();
      $("hq-table").querySelector("tbody").replaceChildren();
    }
    renderPoleMap(cache.modes, cache.handling, palette);
    window.FDC.remember(cache.modes);
    window.FDC.decoratePoles($("pole-map"));
    if (window.FDC.frozen) {  // B's turn limits beside A's
      later_ok(api("b-limits", "/api/turn_limits", cond)).then((doc) => { cache.bLimits = doc; renderCompare(); }).catch(() => {});
    }
    renderCompare();
    if (!heavy) return;  // the responses follow on release
    const pending = new Set(["resp-long", "resp-short"]);
    for (const [promise, key, div, note, rows] of [[long, "simLong", "resp-long", "resp-long-note", LONG_ROWS],
                                                    [short, "simShort", "resp-short", "resp-short-note", SHORT_ROWS]]) {
      promise.then((doc) => {
        cache[key] = doc;
        drawResponse(doc, div, note, rows);
        if (div === "resp-long") window.FDC.decorateRuns($(div), rows);
        $(div).dataset.shows = JSON.stringify(cond);  // the condition the chart is of
        renderCompare();
        pending.delete(div);
        if (!pending.size && JSON.stringify(condition()) === JSON.stringify(cond)) markStale(false);
      }).catch((err) => {
        if (aborted(err)) return;
        $(note).textContent = err.message;
        if (window.Plotly) Plotly.purge($(div));
      });
    }
  }

  /** Show the cards computed from the equilibrium if `rec` has one; else hide them and say why in one card.
      Returns whether there is an equilibrium. */
  function showEquilibrium(rec) {
    const has = !!(rec && rec.state);
    for (const card of document.querySelectorAll("#panel-analysis .needs-trim")) card.hidden = !has;
    $("noeq-card").hidden = has;
    $("trim-real").hidden = !has;  // the real envelope is said of a flight condition that can be flown
    if (!has) {
      $("noeq-text").innerHTML = rec ? t("noeq.text", {why: $("trim-note").innerHTML})
        : t("noeq.refused", {why: $("trim-note").textContent});
    }
    return has;
  }

  function renderTrim(rec) {
    badge($("trim-status"), plain(t(`status.${rec.status}`)), rec.status, rec.status);
    renderRealFlag($("trim-real"), rec);
    setNum("trim-alpha", rec.alpha_deg, (v) => I.fixed(v, 4));
    setNum("trim-dphr", rec.dphr_deg, (v) => I.fixed(v, 4));
    setNum("trim-dth", rec.dth, (v) => I.fixed(v, 4));
    setNum("trim-va", rec.va_mps, (v) => I.fixed(v, 2));
    setNum("trim-va-kt", finite(rec.va_mps) ? rec.va_mps / KNOT : null, (v) => I.fixed(v, 1));
    setNum("trim-altitude", rec.altitude_m, (v) => I.fixed(v, 1));
    setNum("trim-mach", rec.mach, (v) => I.fixed(v, 4));
    setNum("trim-mass", rec.mass_kg, (v) => I.fixed(v, 0));
    setNum("trim-cl", rec.cl, (v) => I.fixed(v, 4));
    setNum("trim-residual", rec.residual, (v) => I.sci(v, 2));
    let note = "";
    if (rec.status === "no-equilibrium" && finite(rec.max_trimmed_lift_ratio)) {
      note = t("trim.note.noeq", {r: I.fixed(rec.max_trimmed_lift_ratio, 3)});
    } else if (rec.status === "thrust-limited") {
      note = t("trim.note.thrust", {d: I.fixed(rec.dth, 3)});
    }
    $("trim-note").innerHTML = note;
    lastPoint = {altitude_m: rec.altitude_m, mach: rec.mach};
    syncSlider("altitude", rec.altitude_m, (v) => t("hint.altitude", {m: I.fixed(v, 1), ft: I.fixed(v / 0.3048, 0)}));
    if (finite(rec.va_mps)) {
      syncSlider("mach", rec.mach, () => t("hint.mach", {mps: I.fixed(rec.va_mps, 1), kt: I.fixed(rec.va_mps / KNOT, 1)}));
    }
    if (finite(rec.mass_kg)) syncSlider("mass_coeff", rec.mass_coeff, () => t("hint.mass", {kg: I.fixed(rec.mass_kg, 0)}));
  }

  /** Move a slider to the value an answer was computed at (a text such as FL260 read in SI units), and say it.
      A slider being moved is left where the user has it: an answer to an earlier position, arriving while
      the keys or the mouse still move it, would pull it back (and the next step would start from there). */
  function syncSlider(name, value, hint) {
    if (!finite(value)) return;
    const range = $(`${name}-range`);
    if (document.activeElement !== range) range.value = String(value);
    $(`${name}-hint`).innerHTML = hint(value);
  }

  /* ---------- responses ---------- */
  function drawResponse(doc, divId, noteId, rows) {
    const clipped = drawRuns($(divId), doc.trim.state, doc.runs, rows, {});
    const msgs = doc.runs.filter((r) => !r.success).map((r) => plain(t("resp.failed", {run: t(RUN_STYLE[r.model].key), m: stopText(r)})));
    if (clipped.length) msgs.push(plain(t("resp.clipped", {runs: clipped.join(t("a11y.separator"))})));
    $(noteId).innerHTML = t("resp.note", {w: I.sig(doc.w_h_mps, 3), rtol: I.sci(doc.rtol, 1)}) + (msgs.length ? " " + msgs.join(" ") : "");
  }

  /* ---------- feedback ---------- */
  async function refreshFeedback() {
    const cond = condition();
    const design = DESIGN.params();
    delete cache.fb; delete cache.fbTable;
    let trimmed;
    try {  // the trim first (light): a point without equilibrium gets one card, and no design is asked for
      trimmed = await api("fb-trim", "/api/trim", cond);
    } catch (err) {
      if (aborted(err)) return;
      trimmed = null;
    }
    const none = !!trimmed && !trimmed.state;
    for (const card of document.querySelectorAll("#panel-feedback .needs-trim")) card.hidden = none;
    $("fb-noeq").hidden = !none;
    if (none) {
      $("fb-error").textContent = "";
      $("fb-noeq-text").innerHTML = t("noeq.feedback");
      return;
    }
    const fb = later_ok(api("feedback", "/api/feedback", {...cond, category: state.category, w_h: state.w_h, duration: "240", ...design}));
    const table = later_ok(api("fb-table", "/api/handling_table", {...cond, category: state.category, closed_loop: "true", ...design}));
    try {
      cache.fb = await fb;
    } catch (err) {
      if (aborted(err)) return;
      $("fb-error").textContent = err.message;
      badge($("fb-level"), t("fb.no_design"), "");
      for (const id of ["fb-gains", "fb-poles"]) $(id).querySelector("tbody").replaceChildren();
      $("fb-hq-table").querySelector("tbody").replaceChildren();
      if (window.Plotly) Plotly.purge($("fb-resp"));
      return;
    }
    $("fb-error").textContent = "";
    renderFeedback(cache.fb);
    try {
      cache.fbTable = await table;
      renderFeedbackTable(cache.fbTable, cache.fb);
    } catch (err) {
      if (aborted(err)) return;
      $("fb-error").textContent = err.message;
    }
  }

  /* ---------- envelope ---------- */

  /** The point marked on the maps: the last trim shown, else the typed condition. */
  function envelopePoint() {
    if (lastPoint && Number.isFinite(lastPoint.mach)) return lastPoint;
    return {altitude_m: Number(state.altitude), mach: Number(state.mach)};
  }

  async function refreshEnvelope() {
    delete cache.env;
    try {
      cache.env = await api("envelope", "/api/envelope", {aircraft: state.aircraft, static_margin: state.static_margin,
                                                          mass_coeff: state.mass_coeff, category: state.category});
    } catch (err) {
      if (aborted(err)) return;
      $("env-counts").textContent = err.message;
      return;
    }
    renderEnvelope(cache.env, palette, envelopePoint());
  }

  /* ---------- turn ---------- */
  async function refreshTurn() {
    refreshLimits();
    const params = TURN.params();
    if (params === null) {
      $("turn-error").textContent = t("turn.same");
      return;
    }
    try {
      if (!cache.domains) cache.domains = await api("domains", "/api/rule_domains", {});
      cache.turn = await api("turn", "/api/turn", params);
    } catch (err) {
      if (aborted(err)) return;
      $("turn-error").textContent = err.message;
      return;
    }
    $("turn-error").textContent = "";
    renderTurn(cache.turn, cache.domains);
  }

  async function refreshLimits() {
    delete cache.limits;
    try {
      cache.limits = await api("limits", "/api/turn_limits", condition());
    } catch (err) {
      if (aborted(err)) return;
      badge($("limits-by"), t("status.error"), "no-equilibrium", "error");
      $("limits-condition").textContent = err.message;
      $("limits-table").querySelector("tbody").replaceChildren();
      return;
    }
    renderLimits(cache.limits);
  }

  /* ---------- guided exercises ---------- */
  /** Set the side panel to an exercise step's `point` (texts as the boxes take them), open its `tab`, and fill the
      turn form with `turn` ([quantity, text] pairs), then compute the new condition. */
  function applyPoint(point, tab, turn) {
    for (const name of SLIDERS) {
      if (point[name] === undefined) continue;
      state[name] = String(point[name]);
      $(`${name}-text`).value = I.shownTyped(state[name]);
      const n = Number(state[name]);
      if (Number.isFinite(n)) $(`${name}-range`).value = String(n);
    }
    if (point.aircraft && fleetName(point.aircraft)) state.aircraft = fleetName(point.aircraft);
    $("aircraft").value = state.aircraft;
    if (point.category) state.category = $("category").value = String(point.category).toUpperCase();
    TURN.set(turn);
    showTab(TABS.includes(tab) ? tab : activeTab);
    schedule();
  }

  /* ---------- mode shapes ---------- */
  async function refreshShapes() {
    delete cache.shapes;
    try {
      cache.shapes = await api("shapes", "/api/mode_shapes", condition());
    } catch (err) {
      if (aborted(err)) return;
      badge($("anim-status"), t("status.error"), "no-equilibrium", "error");
      window.FDM.render(null);
      $("anim-none").hidden = false;
      $("anim-none").textContent = err.message;
      return;
    }
    renderShapesStatus(cache.shapes);
    window.FDM.render(cache.shapes);
  }

  function renderShapesStatus(doc) {
    badge($("anim-status"), plain(t(`status.${doc.status}`)), doc.status, doc.status);
  }

  /* ---------- copy link ---------- */
  function setupCopyLink() {
    $("copy-link").addEventListener("click", async () => {
      writeUrl();
      const url = location.href;
      const done = $("copy-done");
      try {
        await navigator.clipboard.writeText(url);
        done.textContent = t("copied");
      } catch (err) {
        done.textContent = `${plain(t("copy.manual"))} ${url}`;
      }
      done.dataset.url = url;
      later("copied", 4000, () => { done.textContent = ""; });
    });
  }

  /* ---------- start ---------- */
  async function start() {
    document.body.dataset.busy = "0";
    window.FDS.setup();
    buildSliders();
    const q = new URLSearchParams(location.search);
    await loadLocales();  // before any text or number is written
    $("lang").replaceChildren(...I.languages().map((code) => new Option(I.languageName(code), code)));
    I.setLang(I.languages().includes(q.get("lang")) ? q.get("lang") : I.browserLang());
    $("lang").value = I.lang;
    setupSliders();
    setupTabs();
    DESIGN.setup(() => {
      writeUrl();
      later("feedback", 250, () => { stale.feedback = true; refresh("feedback"); });
    });
    TURN.setup(() => {
      writeUrl();
      later("turn", DEBOUNCE_MS, () => { stale.turn = true; refresh("turn"); });
    });
    setupCopyLink();
    window.FDM.setup(writeUrl);
    window.EXPORT.setupSlides(() => (state.custom ? {error: t("slides.custom")}
      : {aircraft: state.aircraft, story: $("slides-story").value, lang: I.lang, format: $("slides-format").value}));
    $("slides-story").addEventListener("change", writeUrl);
    $("lang").addEventListener("change", () => { applyLanguage($("lang").value); writeUrl(); });
    await Promise.all([setupAircraft(), loadPalette()]);
    readUrl();
    // after the URL's inputs are read: an exercise's step and a frozen A rewrite the URL from them
    window.FDX.setup(applyPoint, writeUrl, errorText);
    window.FDC.setup(() => ({...condition(), category: state.category, w_h: state.w_h}), () => { writeUrl(); renderAll(); });
    showTab(activeTab);
    applyLanguage(I.lang);
    writeUrl();
    refresh(activeTab);
    document.body.dataset.ready = "1";
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();

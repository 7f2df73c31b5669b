/* flightdyn explorer: the forms of two tabs — the feedback's design targets and the turn's two given quantities —
   their inputs read as the API takes them, written to and restored from the URL, and labelled in the page's
   language. Exports window.FDF; app.js holds the state and the requests. */
"use strict";

(() => {
  const I = window.I18N;
  const {t} = I;
  const $ = (id) => document.getElementById(id);

  /* ---------- the feedback's design targets ---------- */
  /** Each design target the API takes, by the id of its box. */
  const DESIGN_INPUTS = {sp_zeta: "fb-sp-zeta", sp_wn: "fb-sp-wn", ph_zeta_min: "fb-ph-zeta-min", ph_wn: "fb-ph-wn",
                         ph_zeta: "fb-ph-zeta"};

  /** The targets typed (an empty box: the rule's), as the API and the URL take them. */
  function designParams() {
    const p = {};
    for (const [name, id] of Object.entries(DESIGN_INPUTS)) {
      const v = I.typed($(id).value);
      if (v) p[name] = v;
    }
    return p;
  }

  function restoreDesign(query) {
    for (const [name, id] of Object.entries(DESIGN_INPUTS)) if (query.has(name)) $(id).value = I.shownTyped(query.get(name));
  }

  /** Call `onChange` when a target is typed. */
  function setupDesign(onChange) {
    for (const id of Object.values(DESIGN_INPUTS)) $(id).addEventListener("input", onChange);
  }

  /* ---------- the turn's two given quantities ---------- */
  const QUANTITIES = ["speed", "bank", "radius", "rate", "half_turn"];
  /** Standard gravity (m/s²): the URL leaves it out. */
  const DEFAULT_G = "9.80665";

  function relabelTurn() {
    $("turn-v1-label").textContent = t(`q.${$("turn-q1").value}`);
    $("turn-v2-label").textContent = t(`q.${$("turn-q2").value}`);
  }

  /** The two quantity menus in the page's language, their choices kept. */
  function fillTurn() {
    for (const id of ["turn-q1", "turn-q2"]) {
      const s = $(id);
      const keep = s.value;
      s.replaceChildren(...QUANTITIES.map((q) => {
        const o = document.createElement("option");
        o.value = q; o.textContent = t(`q.${q}`);
        return o;
      }));
      if (keep) s.value = keep;
    }
    relabelTurn();
  }

  /** The menus filled (speed and bank given), and `onChange` called when a choice or a value changes. */
  function setupTurn(onChange) {
    fillTurn();
    $("turn-q1").value = "speed";
    $("turn-q2").value = "bank";
    relabelTurn();
    const update = () => { relabelTurn(); onChange(); };
    for (const id of ["turn-q1", "turn-q2", "turn-v1", "turn-v2", "turn-g"]) {
      $(id).addEventListener(id.includes("-q") ? "change" : "input", update);
    }
  }

  /** The parameters of /api/turn, or null when the same quantity is given twice. */
  function turnParams() {
    const q1 = $("turn-q1").value, q2 = $("turn-q2").value;
    if (q1 === q2) return null;
    const params = {[q1]: I.typed($("turn-v1").value), [q2]: I.typed($("turn-v2").value)};
    const g = I.typed($("turn-g").value);
    if (g) params.g = g;
    return params;
  }

  /** The turn's inputs in the URL: each given quantity with its value, g unless standard. */
  function turnInputs() {
    const q1 = $("turn-q1").value, q2 = $("turn-q2").value;
    const v1 = I.typed($("turn-v1").value), v2 = I.typed($("turn-v2").value), g = I.typed($("turn-g").value);
    const out = {};
    if (v1) out[q1] = v1;
    if (v2 && q2 !== q1) out[q2] = v2;
    if (g && g !== DEFAULT_G) out.g = g;
    return out;
  }

  function restoreTurn(query) {
    const given = [...query.keys()].filter((k) => QUANTITIES.includes(k));
    if (given.length >= 2) setTurn([[given[0], I.shownTyped(query.get(given[0]))], [given[1], I.shownTyped(query.get(given[1]))]]);
    if (query.has("g")) $("turn-g").value = I.shownTyped(query.get("g"));
  }

  /** Give the turn form two [quantity, text] pairs (an exercise's step, a restored link). */
  function setTurn(pairs) {
    if (pairs.length !== 2) return;
    [["turn-q1", "turn-v1"], ["turn-q2", "turn-v2"]].forEach(([q, v], k) => { $(q).value = pairs[k][0]; $(v).value = pairs[k][1]; });
    relabelTurn();
  }

  window.FDF = {
    design: {params: designParams, restore: restoreDesign, setup: setupDesign},
    turn: {setup: setupTurn, fill: fillTurn, params: turnParams, inputs: turnInputs, restore: restoreTurn, set: setTurn},
  };
})();

/* flightdyn explorer: a guided exercise (issue 27, item 7). ?exercise=NAME&step=K opens step K of exercise NAME
   from /api/exercise: the point it sets (applied to the side panel by app.js), its question, and a « reveal »
   button showing the answer the server computed at that point, in the page's language. The exercises are data
   (flightdyn/web/exercises.toml, or an instructor's own file: flightdyn serve --exercises FILE). */
"use strict";

(() => {
  const I = window.I18N;
  const {t, plain} = I;
  const $ = (id) => document.getElementById(id);
  const query = new URLSearchParams(location.search);
  const name = query.get("exercise");
  let step = Math.max(1, Number.parseInt(query.get("step") || "1", 10) || 1);
  let doc = null;
  let apply = () => {};
  let changed = () => {};
  let failure = (found, status) => (found && found.error) || String(status);

  /** An exercise's text as HTML: everything escaped, then <sub>…</sub> alone let through (the file's only markup). */
  function safe(text) {
    const escaped = String(text).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
    return escaped.replace(/&lt;sub&gt;(.*?)&lt;\/sub&gt;/g, "<sub>$1</sub>");
  }

  /** The turn quantities of a step as the turn form takes them. */
  const TURN_FIELDS = {speed_kt: ["speed", "kt"], bank_deg: ["bank", "deg"], radius_nm: ["radius", "NM"],
                       rate_deg_per_min: ["rate", "deg/min"], half_turn_s: ["half_turn", "s"]};

  function render() {
    if (!doc) return;
    const lang = I.lang;
    $("ex-title").textContent = doc.title[lang] || doc.title.en;
    $("ex-step").textContent = plain(t("exercise.step", {k: doc.step, n: doc.steps}));
    $("ex-question").innerHTML = safe(doc.question[lang] || doc.question.en);
    $("ex-answer").innerHTML = safe(doc.answer[lang] || doc.answer.en);
    $("ex-prev").disabled = doc.step <= 1;
    $("ex-next").disabled = doc.step >= doc.steps;
  }

  function reveal(on) {
    $("ex-answer").hidden = !on;
    $("ex-reveal").setAttribute("aria-expanded", on ? "true" : "false");
    $("ex-reveal").textContent = plain(t(on ? "exercise.hide" : "exercise.reveal"));
  }

  async function load(k) {
    $("ex-error").textContent = "";
    try {
      const resp = await fetch(`/api/exercise?${new URLSearchParams({name, step: String(k)})}`);
      const found = await resp.json();
      if (!resp.ok) throw new Error(failure(found, resp.status));
      doc = found;
    } catch (err) {
      $("ex-error").textContent = plain(t("exercise.error", {name, m: err.message}));
      return;
    }
    step = doc.step;
    reveal(false);
    render();
    const turn = Object.entries(doc.turn || {}).map(([key, value]) => [TURN_FIELDS[key][0], `${value}${TURN_FIELDS[key][1]}`]);
    apply(doc.point, doc.tab, turn);
    changed();
  }

  /** Open the exercise of the URL, if any: `applyPoint(point, tab, turn)` sets the side panel, the tab and the turn
      form; `onChange()` is told when the step changes (the URL keeps it); `errorText(found, status)` says a failed
      answer in the page's language (app.js, from its code and params). */
  function setup(applyPoint, onChange, errorText) {
    if (errorText) failure = errorText;
    if (!name) return;
    apply = applyPoint;
    changed = onChange;
    $("exercise-card").hidden = false;
    $("ex-reveal").addEventListener("click", () => reveal($("ex-answer").hidden));
    $("ex-prev").addEventListener("click", () => load(step - 1));
    $("ex-next").addEventListener("click", () => load(step + 1));
    load(step);
  }

  /** The URL's part of the exercise: its name and step. */
  function inputs() {
    return name ? {exercise: name, step: String(step)} : {};
  }

  window.FDX = {setup, render, inputs, get active() { return !!name; }};
})();

/* flightdyn explorer: compare two conditions (issue 27, item 6). « Freeze A » keeps the current configuration as A;
   B follows the side panel. A's poles are drawn on the pole map beside B's (and B's recent poles as a trail while
   a slider moves), A's non-linear wind-shear response beside B's, and a card sets the key numbers, handling levels
   and turn limits of A and B side by side with their difference. The shared link holds both (a_* parameters).
   A's documents are the API's at A's condition; nothing is computed here. */
"use strict";

(() => {
  const I = window.I18N;
  const {t, plain} = I;
  const $ = (id) => document.getElementById(id);
  const KEYS = ["aircraft", "altitude", "mach", "static_margin", "mass_coeff", "category", "w_h"];
  const TRAIL = 12;
  const GREY = "#555555";

  let A = null;          // {cond, modes, table, long, limits}
  const trail = [];      // B's recent eigenvalues (A4), oldest first

  async function get(path, params) {
    const resp = await fetch(`${path}?${new URLSearchParams(params)}`);
    const doc = await resp.json();
    if (!resp.ok) throw new Error(doc && doc.error ? doc.error : String(resp.status));
    return doc;
  }

  const conditionOf = (c) => ({aircraft: c.aircraft, altitude: c.altitude, mach: c.mach, static_margin: c.static_margin,
                               mass_coeff: c.mass_coeff});

  /** Freeze `cond` (the side panel's inputs) as A and fetch its documents; `done()` when they are in. */
  async function freeze(cond, done) {
    const mine = A = {cond: {...cond}};
    say();
    done();  // the link holds A at once; its numbers follow when its documents are in
    const base = conditionOf(cond);
    try {
      const [modes, table, long, limits] = await Promise.all([
        get("/api/modes", base), get("/api/handling_table", {...base, category: cond.category}),
        get("/api/simulate", {...base, w_h: cond.w_h, duration: "240"}).catch(() => null),
        get("/api/turn_limits", base).catch(() => null)]);
      if (A === mine) Object.assign(A, {modes, table, long, limits});  // not superseded by another freeze
      $("compare-error").textContent = "";
    } catch (err) {
      $("compare-error").textContent = plain(t("compare.error", {m: err.message}));
    }
    done();
  }

  function release(done) {
    A = null;
    trail.length = 0;
    say();
    done();
  }

  /** The side panel's line about A, and the freeze/release buttons. */
  function say() {
    $("compare-release").hidden = !A;
    $("compare-freeze").textContent = plain(t(A ? "compare.refreeze" : "compare.freeze"));
    $("compare-a").textContent = A ? plain(t("compare.a", {aircraft: A.cond.aircraft, altitude: I.shownTyped(A.cond.altitude),
      mach: I.shownTyped(A.cond.mach), ms: I.shownTyped(A.cond.static_margin), km: I.shownTyped(A.cond.mass_coeff)})) : "";
    $("compare-card").hidden = !A;
  }

  /** Keep B's poles for the trail (light updates while a slider moves). */
  function remember(modes) {
    if (!A || !modes || !modes.eigenvalues) return;
    trail.push(modes.eigenvalues);
    while (trail.length > TRAIL) trail.shift();
  }

  /** A's poles (hollow grey) and B's trail (small dots) on the pole map `div`, on both panels. */
  function decoratePoles(div) {
    if (!A || !A.modes || !A.modes.eigenvalues || !window.Plotly || !div.data) return;
    const points = (eigs) => ({x: eigs.map((e) => e[0]), y: eigs.map((e) => e[1])});
    const traces = [];
    for (const axes of [["x", "y"], ["x2", "y2"]]) {
      const past = trail.slice(0, -1).flat();
      if (past.length) traces.push({...points(past), mode: "markers", marker: {size: 4, color: "rgba(0,0,0,0.35)"}, xaxis: axes[0],
                                    yaxis: axes[1], name: plain(t("compare.trail")), showlegend: axes[0] === "x", hoverinfo: "skip"});
      traces.push({...points(A.modes.eigenvalues), mode: "markers", marker: {size: 11, symbol: "circle-open", color: GREY, line: {width: 2.5}},
                   xaxis: axes[0], yaxis: axes[1], name: plain(t("compare.poles_a")), showlegend: axes[0] === "x",
                   hovertemplate: `A: %{x:.4f} ± %{y:.4f}j<extra></extra>`});
    }
    window.Plotly.addTraces(div, traces);
  }

  /** A's non-linear response in each panel of the response chart `div` (rows as drawRuns takes them). */
  function decorateRuns(div, rows) {
    if (!A || !A.long || !window.Plotly || !div.data) return;
    const run = A.long.runs.find((r) => r.model === "non-linear");
    if (!run) return;
    const index = {h_G: 1, V_a: 2, alpha: 3, theta: 4, q: 5};
    const traces = rows.map(([variable, , scale, deviation], i) => {
      const ref = deviation ? A.long.trim.state[index[variable]] : 0;
      return {x: run.time_s, y: run[variable].map((v) => (v === null ? null : (v - ref) * scale)), mode: "lines",
              line: {color: GREY, dash: "longdash", width: 2}, name: plain(t("compare.run_a")), legendgroup: "A", showlegend: i === 0,
              xaxis: i === 0 ? "x" : `x${i + 1}`, yaxis: i === 0 ? "y" : `y${i + 1}`};
    });
    window.Plotly.addTraces(div, traces);
  }

  /** The key numbers of a condition's documents. */
  function numbers(d) {
    const m = d.modes || {}, sp = m.short_period || {}, ph = m.phugoid || {};
    const col = d.table && d.table.columns ? d.table.columns.find((c) => c.loop === "open" && c.model === "A5") : null;
    return {alpha: m.alpha_deg, dphr: m.dphr_deg, sp_wn: sp.wn_radps, sp_zeta: sp.zeta, ph_period: ph.period_s, ph_zeta: ph.zeta,
            level: col ? col.levels.overall : null, bank: d.limits ? d.limits.max_bank_deg : null,
            n: d.limits ? d.limits.max_load_factor : null};
  }
  const ROWS = [["alpha", "compare.alpha", 3], ["dphr", "compare.dphr", 3], ["sp_wn", "compare.sp_wn", 3], ["sp_zeta", "compare.sp_zeta", 3],
                ["ph_period", "compare.ph_period", 1], ["ph_zeta", "compare.ph_zeta", 4], ["level", "compare.level", 0],
                ["bank", "compare.bank", 1], ["n", "compare.n", 3]];

  /** The comparison card: each key number of A and B and B − A. `B` holds the current documents. */
  function render(B) {
    if (!A) return;
    const a = numbers(A), b = numbers(B);
    const finite = (v) => typeof v === "number" && Number.isFinite(v);
    const body = $("compare-table").querySelector("tbody");
    body.replaceChildren(...ROWS.map(([key, label, digits]) => {
      const tr = document.createElement("tr");
      const shown = (v) => (!finite(v) ? "–" : key === "level" ? plain(window.FDV.levelText(v)) : I.fixed(v, digits));
      const diff = finite(a[key]) && finite(b[key]) && key !== "level"  // a level has no difference: its two words say it
        ? (b[key] - a[key] > 0 ? "+" : "") + I.fixed(b[key] - a[key], digits) : "–";
      const cells = [t(label), shown(a[key]), shown(b[key]), diff];
      cells.forEach((text, k) => {
        const td = document.createElement(k === 0 ? "th" : "td");
        if (k === 0) td.innerHTML = text; else td.textContent = text;
        if (k > 0) { td.className = "num"; td.dataset.key = `${key}-${["a", "b", "diff"][k - 1]}`; }
        tr.append(td);
      });
      return tr;
    }));
    say();
  }

  /** The URL's part: A's inputs as a_* parameters. */
  function inputs() {
    return A ? Object.fromEntries(KEYS.filter((k) => A.cond[k] !== undefined).map((k) => [`a_${k}`, String(A.cond[k])])) : {};
  }

  /** Wire the buttons; A from the URL if the link holds one. `current()` gives the side panel's inputs,
      `changed()` redraws and rewrites the URL. */
  function setup(current, changed) {
    $("compare-freeze").addEventListener("click", () => freeze(current(), changed));
    $("compare-release").addEventListener("click", () => release(changed));
    const q = new URLSearchParams(location.search);
    if (q.has("a_aircraft")) {
      const cond = {...current()};
      for (const k of KEYS) if (q.has(`a_${k}`)) cond[k] = q.get(`a_${k}`);
      freeze(cond, changed);
    }
    say();
  }

  window.FDC = {setup, render, remember, decoratePoles, decorateRuns, inputs, relabel: say,
                get frozen() { return !!A; }};
})();

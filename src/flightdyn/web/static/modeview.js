/* flightdyn explorer: one mode flown alone (issue 28). From a document of /api/mode_shapes (the normalised
   eigenvector v and eigenvalue λ of each mode), the page draws the deviation Δx(t) = Re(ε v e^{λt}) as a side
   view of the aircraft — its attitude θ, incidence α and flight path γ = θ − α drawn as angles, the speed as
   the spacing of a trail of dots dropped at equal times — and the mode's phasor turning with it: each state's
   arrow is its component of v e^{λt} (dimensionless), and its shadow on the real axis is the state's value now.
   Pure drawing from the document; app.js fetches it and holds the URL. */
"use strict";

(() => {
  const I = window.I18N;
  const {t, plain} = I;
  const $ = (id) => document.getElementById(id);
  const NS = "http://www.w3.org/2000/svg";
  const DEG = 180 / Math.PI;
  /** Default time scale of each mode: the phugoid's minutes at ×10, the short period's seconds as they are. */
  const DEFAULT_RATE = {phugoid: 10, short_period: 1, altitude: 50};
  /** Dots of the trail, and their spacing at the trim speed V_e (px of the side view). */
  const TRAIL_DOTS = 10;
  const TRAIL_STEP = 20;
  /** Where the trail starts behind the centre of gravity (px: behind the tail). */
  const TRAIL_START = 110;
  /** Radius (px) of each angle's arc: γ inside, then α, then θ; the velocity arrow is shorter than all. */
  const RADIUS = {gamma: 190, alpha: 240, theta: 290};
  const VELOCITY_PX = 160;
  /** The phasor's states: the record's key, the label's message, the colour (the report's phasors). */
  const PHASOR = [["V_a", "anim.state.v", "#1f4e79"], ["alpha", "anim.state.alpha", "#c0392b"],
                  ["theta", "anim.state.theta", "#27ae60"], ["q", "anim.state.q", "#8e44ad"]];
  const ANGLES = {theta: "#27ae60", alpha: "#c0392b", gamma: "#1f4e79"};
  const PHASOR_RADIUS = 120;

  let doc = null;
  let run = {mode: "phugoid", model: "A5", amplitudeDeg: 5, rate: DEFAULT_RATE.phugoid, time: 0, playing: true};
  let frame = null;
  let lastStamp = null;

  const mul = ([a, b], [c, d]) => [a * c - b * d, a * d + b * c];
  const expLambda = ([re, im], time) => { const m = Math.exp(re * time); return [m * Math.cos(im * time), m * Math.sin(im * time)]; };

  /** The chosen mode's record: {eigenvalue, period_s, zeta, t_half_s, t_double_s, states}, or null. */
  function shape() {
    const models = doc && doc.shapes;
    return models && models[run.model] ? models[run.model][run.mode] || null : null;
  }

  /** The deviations of the states at `time` (s): Re(ε v e^{λt}) in the record's physical units. */
  function deviation(s, time) {
    const e = expLambda(s.eigenvalue, time);
    const eps = run.amplitudeDeg / DEG;
    const out = {};
    for (const [name, c] of Object.entries(s.states)) out[name] = eps * mul(c.vector, e)[0];
    return out;
  }

  /** How long one loop of the animation lasts (s of flight): at least a period, at most two, shorter once the
      mode has faded to 5 % (or grown fourfold); three times to half for a real mode. */
  function loopSeconds(s) {
    const sigma = s.eigenvalue[0];
    const fade = sigma < 0 ? Math.log(20) / -sigma : sigma > 0 ? Math.log(4) / sigma : Infinity;
    const span = s.period_s ? Math.min(2 * s.period_s, Math.max(s.period_s, fade)) : fade;
    return Number.isFinite(span) && span > 0 ? span : 60;
  }

  /** The angles (deg) and speed (m/s) drawn at `time`: trim values plus the mode's deviations. */
  function flown(s, time) {
    const d = deviation(s, time);
    const alpha = doc.alpha_rad + d.alpha;
    const theta = doc.alpha_rad + doc.gamma_rad + d.theta;
    return {time, theta_deg: theta * DEG, alpha_deg: alpha * DEG, gamma_deg: (theta - alpha) * DEG, va_mps: doc.va_mps + d.V_a,
            d_theta_deg: d.theta * DEG, d_alpha_deg: d.alpha * DEG, d_gamma_deg: (d.theta - d.alpha) * DEG, d_va_mps: d.V_a};
  }

  function el(name, attrs = {}, parent = null) {
    const node = document.createElementNS(NS, name);
    for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
    if (parent) parent.append(node);
    return node;
  }

  /** An arc of radius r from the direction a0 to a1 (deg, counter-clockwise positive, y up on screen). */
  function arc(r, a0, a1) {
    const p = (a) => [r * Math.cos(a / DEG), -r * Math.sin(a / DEG)];
    const [x0, y0] = p(a0);
    const [x1, y1] = p(a1);
    return `M ${x0.toFixed(2)} ${y0.toFixed(2)} A ${r} ${r} 0 0 ${a1 > a0 ? 0 : 1} ${x1.toFixed(2)} ${y1.toFixed(2)}`;
  }

  /** The side view's fixed parts, once: horizon, trail, velocity arrow, aircraft, angle arcs and labels. */
  function buildScene() {
    const svg = $("anim-view");
    svg.replaceChildren();
    el("line", {x1: -380, y1: 0, x2: 340, y2: 0, class: "horizon"}, svg);
    const reference = el("g", {id: "anim-reference"}, svg);
    const trail = el("g", {id: "anim-trail"}, svg);
    for (let k = 1; k <= TRAIL_DOTS; k++) {
      const x = -TRAIL_START - (k - 1) * TRAIL_STEP;
      el("line", {x1: x, y1: -6, x2: x, y2: 6, class: "tick"}, reference);
      el("circle", {r: 4, cx: x, cy: 0, class: "dot"}, trail);
    }
    const velocity = el("g", {id: "anim-velocity"}, svg);
    el("line", {x1: 0, y1: 0, x2: VELOCITY_PX, y2: 0, stroke: ANGLES.gamma, "stroke-width": 3, "marker-end": "url(#anim-head)"}, velocity);
    const defs = el("defs", {}, svg);
    const head = el("marker", {id: "anim-head", viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 7, markerHeight: 7,
                               orient: "auto-start-reverse"}, defs);
    el("path", {d: "M 0 0 L 10 5 L 0 10 z", fill: ANGLES.gamma}, head);
    const aircraft = el("g", {id: "anim-aircraft"}, svg);
    el("line", {x1: -100, y1: 0, x2: RADIUS.theta + 10, y2: 0, class: "body-axis", stroke: ANGLES.theta}, aircraft);
    // fuselage, fin and tailplane, wing (side view, nose to the right, y up), at 0.6 of the path's size
    const body = el("g", {transform: "scale(0.6)"}, aircraft);
    el("path", {class: "silhouette", d: "M 150 0 C 140 -14 110 -18 80 -18 L -110 -16 L -150 -56 L -170 -56 L -160 -10 " +
                                        "C -158 2 -140 10 -110 12 L 80 16 C 115 16 142 10 150 0 Z"}, body);
    el("path", {class: "wing", d: "M 30 4 L -40 6 L -52 14 L 22 12 Z"}, body);
    el("path", {class: "wing", d: "M -128 -6 L -168 -6 L -172 0 L -132 0 Z"}, body);
    el("circle", {r: 4, cx: 0, cy: 0, class: "cg"}, svg);
    for (const name of Object.keys(RADIUS)) {
      el("path", {id: `anim-arc-${name}`, class: "arc", stroke: ANGLES[name], d: ""}, svg);
      el("text", {id: `anim-arc-label-${name}`, class: "arc-label", fill: ANGLES[name], x: RADIUS[name] + 10, y: 0}, svg);
    }
    const legend = el("g", {class: "readout"}, svg);
    ["theta", "alpha", "gamma", "va"].forEach((name, k) => {
      el("text", {id: `anim-read-${name}`, x: -370, y: -122 + 24 * k, fill: ANGLES[name] || "#1b2733"}, legend);
    });
  }

  /** The phasor's fixed parts: axes, the unit circle of the longest state, one arrow and shadow per state. */
  function buildPhasor() {
    const svg = $("anim-phasor");
    svg.replaceChildren();
    el("line", {x1: -150, y1: 0, x2: 150, y2: 0, class: "axis"}, svg);
    el("line", {x1: 0, y1: -150, x2: 0, y2: 150, class: "axis"}, svg);
    el("circle", {cx: 0, cy: 0, r: PHASOR_RADIUS, class: "reach"}, svg);
    const defs = el("defs", {}, svg);
    for (const [name, label, colour] of PHASOR) {
      const head = el("marker", {id: `ph-head-${name}`, viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 6, markerHeight: 6,
                                 orient: "auto-start-reverse"}, defs);
      el("path", {d: "M 0 0 L 10 5 L 0 10 z", fill: colour}, head);
      el("line", {id: `ph-shadow-${name}`, class: "shadow", stroke: colour}, svg);
      el("line", {id: `ph-arrow-${name}`, stroke: colour, "stroke-width": 3, "marker-end": `url(#ph-head-${name})`}, svg);
      el("text", {id: `ph-label-${name}`, fill: colour, class: "ph-label"}, svg).textContent = plain(t(label));
    }
    PHASOR.forEach(([name, label, colour], k) => {  // every state named once, short arrows included
      el("text", {x: -120 + 80 * k, y: 152, fill: colour, class: "ph-label"}, svg).textContent = plain(t(label));
    });
  }

  /** Draw the side view and the phasor at `time`; return what was drawn. */
  function draw(time) {
    const s = shape();
    if (!s) return null;
    const f = flown(s, time);
    $("anim-aircraft").setAttribute("transform", `rotate(${(-f.theta_deg).toFixed(5)})`);
    $("anim-velocity").setAttribute("transform", `rotate(${(-f.gamma_deg).toFixed(5)})`);
    for (const group of ["anim-trail", "anim-reference"]) $(group).setAttribute("transform", `rotate(${(-f.gamma_deg).toFixed(5)})`);
    const spacing = TRAIL_STEP * f.va_mps / doc.va_mps;  // dots dropped at equal times: spacing ∝ V
    [...$("anim-trail").children].forEach((dot, k) => dot.setAttribute("cx", (-TRAIL_START - k * spacing).toFixed(3)));
    $("anim-arc-theta").setAttribute("d", arc(RADIUS.theta, 0, f.theta_deg));
    $("anim-arc-gamma").setAttribute("d", arc(RADIUS.gamma, 0, f.gamma_deg));
    $("anim-arc-alpha").setAttribute("d", arc(RADIUS.alpha, f.gamma_deg, f.theta_deg));
    for (const [name, a] of [["theta", f.theta_deg], ["gamma", f.gamma_deg], ["alpha", (f.theta_deg + f.gamma_deg) / 2]]) {
      const label = $(`anim-arc-label-${name}`);
      label.setAttribute("transform", `rotate(${(-a).toFixed(3)})`);
      label.textContent = plain(t(`anim.symbol.${name}`));
    }
    $("anim-read-theta").textContent = plain(t("anim.read.theta", {v: I.fixed(f.theta_deg, 2), d: I.fixed(f.d_theta_deg, 2)}));
    $("anim-read-alpha").textContent = plain(t("anim.read.alpha", {v: I.fixed(f.alpha_deg, 2), d: I.fixed(f.d_alpha_deg, 2)}));
    $("anim-read-gamma").textContent = plain(t("anim.read.gamma", {v: I.fixed(f.gamma_deg, 2), d: I.fixed(f.d_gamma_deg, 2)}));
    $("anim-read-va").textContent = plain(t("anim.read.va", {v: I.fixed(f.va_mps, 1), d: I.fixed(f.d_va_mps, 2)}));
    drawPhasor(s, time);
    const view = $("anim-view");
    for (const [k, v] of Object.entries(f)) view.dataset[k.replace(/_(\w)/g, (m, c) => c.toUpperCase())] = String(v);
    $("anim-time").value = String(time);
    $("anim-time-out").textContent = plain(t("anim.clock", {t: I.fixed(time, time < 20 ? 2 : 1)}));
    return f;
  }

  function drawPhasor(s, time) {
    const e = expLambda(s.eigenvalue, time);
    const reach = Math.max(...PHASOR.map(([name]) => s.states[name] ? s.states[name].magnitude : 0)) || 1;
    for (const [name] of PHASOR) {
      const c = s.states[name];
      if (!c) continue;
      const z0 = [c.magnitude * Math.cos(c.phase_deg / DEG), c.magnitude * Math.sin(c.phase_deg / DEG)];
      const [x, y] = mul(z0, e).map((v) => v * PHASOR_RADIUS / reach);
      const arrow = $(`ph-arrow-${name}`);
      for (const [k, v] of Object.entries({x1: 0, y1: 0, x2: x.toFixed(2), y2: (-y).toFixed(2)})) arrow.setAttribute(k, v);
      const shadow = $(`ph-shadow-${name}`);
      for (const [k, v] of Object.entries({x1: x.toFixed(2), y1: (-y).toFixed(2), x2: x.toFixed(2), y2: 0})) shadow.setAttribute(k, v);
      const label = $(`ph-label-${name}`);
      const r = Math.hypot(x, y) || 1;
      label.setAttribute("x", (x + 14 * x / r).toFixed(1));
      label.setAttribute("y", (-y - 14 * y / r + 5).toFixed(1));
      label.setAttribute("visibility", r > 24 ? "visible" : "hidden");  // a short arrow's name would sit on the others
    }
  }

  /** The mode's numbers beside the view, and the text alternative of both drawings. */
  function describe(s) {
    const model = plain(t(`anim.model.${run.model}`));
    const mode = plain(t(`anim.mode.${run.mode}`));
    const rows = [["anim.n.eigenvalue", I.complexPair(s.eigenvalue[0], s.eigenvalue[1], 4) + " s⁻¹"],
                  ["anim.n.period", s.period_s ? `${I.fixed(s.period_s, 1)} s` : plain(t("anim.n.none"))],
                  ["anim.n.zeta", s.zeta !== null && s.zeta !== undefined ? I.fixed(s.zeta, 3) : plain(t("anim.n.none"))],
                  [s.t_half_s ? "anim.n.t_half" : "anim.n.t_double", `${I.fixed(s.t_half_s || s.t_double_s, 1)} s`]];
    const body = $("anim-numbers").querySelector("tbody");
    body.replaceChildren(...rows.map(([key, v]) => {
      const tr = document.createElement("tr");
      const th = document.createElement("th");
      th.innerHTML = t(key);
      const td = document.createElement("td");
      td.textContent = v;
      td.className = "num";
      tr.append(th, td);
      return tr;
    }));
    const st = s.states;
    const summary = plain(t("anim.summary", {mode, model, period: rows[1][1], zeta: rows[2][1],
                                            v: I.fixed(st.V_a.magnitude, 3), v_phase: I.fixed(st.V_a.phase_deg, 0),
                                            alpha: I.fixed(st.alpha.magnitude, 3), alpha_phase: I.fixed(st.alpha.phase_deg, 0)}));
    $("anim-summary").textContent = summary;
    $("anim-view").setAttribute("aria-label", plain(t("anim.view.label", {mode, model})) + " " + summary);
    $("anim-phasor").setAttribute("aria-label", plain(t("anim.phasor.label", {mode, model})));
  }

  function tick(stamp) {
    frame = null;
    const s = shape();
    if (!s || !run.playing) return;
    if (lastStamp !== null) run.time = (run.time + (stamp - lastStamp) / 1000 * run.rate) % loopSeconds(s);
    lastStamp = stamp;
    draw(run.time);
    frame = requestAnimationFrame(tick);
  }

  function play(on) {
    run.playing = on;
    $("anim-play").textContent = plain(t(on ? "anim.pause" : "anim.play"));
    $("anim-play").setAttribute("aria-pressed", on ? "true" : "false");
    lastStamp = null;
    if (frame) cancelAnimationFrame(frame);
    frame = null;
    const visible = !$("panel-modes").hidden;
    if (on && visible && shape()) frame = requestAnimationFrame(tick);
  }

  /** Show `d` (a /api/mode_shapes document): the chosen mode from time 0, or why there is none. */
  function render(d) {
    doc = d;
    const ok = d && d.shapes;
    $("anim-body").hidden = !ok;
    $("anim-none").hidden = !!ok;
    if (!ok) {
      $("anim-none").textContent = d ? plain(t("anim.no_equilibrium", {status: plain(t(`status.${d.status}`))})) : "";
      play(false);
      return;
    }
    $("anim-mode").querySelector('option[value="altitude"]').disabled = run.model !== "A5";
    if (run.model !== "A5" && run.mode === "altitude") run.mode = "phugoid";
    $("anim-mode").value = run.mode;
    const s = shape();
    $("anim-time").max = String(loopSeconds(s));
    run.time = Math.min(run.time, loopSeconds(s));
    buildScene();
    buildPhasor();
    describe(s);
    draw(run.time);
    play(run.playing);
  }

  function rateOptions() {
    const select = $("anim-rate");
    select.replaceChildren(...[0.5, 1, 2, 5, 10, 20, 50].map((r) => {
      const o = document.createElement("option");
      o.value = String(r);
      o.textContent = `× ${I.shortest(r)}`;
      return o;
    }));
    select.value = String(run.rate);
  }

  /** Wire the controls; `changed()` is told when an input the URL keeps has changed. */
  function setup(changed) {
    rateOptions();
    $("anim-mode").addEventListener("change", () => {
      run.mode = $("anim-mode").value;
      run.rate = DEFAULT_RATE[run.mode];
      $("anim-rate").value = String(run.rate);
      run.time = 0;
      render(doc);
      changed();
    });
    $("anim-model").addEventListener("change", () => { run.model = $("anim-model").value; run.time = 0; render(doc); changed(); });
    $("anim-amplitude").addEventListener("input", () => {
      run.amplitudeDeg = Number($("anim-amplitude").value);
      $("anim-amplitude-out").textContent = `${I.shortest(run.amplitudeDeg)}°`;
      if (shape()) draw(run.time);
      changed();
    });
    $("anim-rate").addEventListener("change", () => { run.rate = Number($("anim-rate").value); changed(); });
    $("anim-play").addEventListener("click", () => play(!run.playing));
    $("anim-restart").addEventListener("click", () => { run.time = 0; if (shape()) draw(0); });
    $("anim-time").addEventListener("input", () => {
      if (run.playing) play(false);
      run.time = Number($("anim-time").value);
      if (shape()) draw(run.time);
    });
  }

  /** The inputs the URL keeps (those that differ from their defaults), and setting them back from it. */
  function inputs() {
    const given = {anim_mode: [run.mode, "phugoid"], anim_model: [run.model, "A5"], anim_amplitude: [run.amplitudeDeg, 5],
                   anim_rate: [run.rate, DEFAULT_RATE[run.mode]]};
    return Object.fromEntries(Object.entries(given).filter(([, [v, d]]) => v !== d).map(([k, [v]]) => [k, String(v)]));
  }

  function restore(q) {
    if (["phugoid", "short_period", "altitude"].includes(q.get("anim_mode"))) run.mode = q.get("anim_mode");
    if (["A4", "A5"].includes(q.get("anim_model"))) run.model = q.get("anim_model");
    run.rate = DEFAULT_RATE[run.mode];
    const amplitude = Number(q.get("anim_amplitude"));
    if (q.has("anim_amplitude") && amplitude >= 0.5 && amplitude <= 15) run.amplitudeDeg = amplitude;
    const rate = Number(q.get("anim_rate"));
    if (q.has("anim_rate") && rate > 0 && rate <= 100) run.rate = rate;
    $("anim-mode").value = run.mode;
    $("anim-model").value = run.model;
    $("anim-amplitude").value = String(run.amplitudeDeg);
    $("anim-amplitude-out").textContent = `${I.shortest(run.amplitudeDeg)}°`;
    rateOptions();
  }

  /** Re-say everything in the page's language (numbers and labels), the animation where it was. */
  function relabel() {
    rateOptions();
    $("anim-amplitude-out").textContent = `${I.shortest(run.amplitudeDeg)}°`;
    if (doc) render(doc);
  }

  window.FDM = {setup, render, play, inputs, restore, relabel, get playing() { return run.playing; }};
})();

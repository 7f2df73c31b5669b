/* flightdyn explorer: the building blocks of the page — cells and tables, the handling-quality table,
   the pole-map geometry, the response charts, the envelope maps and the turn tables. Pure functions of the
   API's documents (and of the palette given); app.js holds the state, the URL and the requests. */
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const DEG = 180 / Math.PI;
  const I = window.I18N;
  const {t, plain} = I;
  const plotConfig = () => ({displaylogo: false, responsive: true, locale: I.lang,
                             modeBarButtonsToRemove: ["sendDataToCloud", "sendChartToCloud", "toImage", "select2d", "lasso2d"]});

  /** Each .slider of index.html as a label (its own label text and unit), a range, a typed value and a hint. */
  function buildSliders() {
    for (const box of document.querySelectorAll(".slider[data-range]")) {
      const name = box.dataset.name;
      const [min, max, step] = box.dataset.range.split(" ");
      const label = document.createElement("label");
      label.htmlFor = `${name}-range`;
      const unit = document.createElement("span");
      unit.className = "unit";
      unit.textContent = box.dataset.unit;
      label.append(...box.childNodes, " ", unit);
      const range = Object.assign(document.createElement("input"), {type: "range", id: `${name}-range`, min, max, step,
                                                                     value: box.dataset.value});
      const text = Object.assign(document.createElement("input"), {type: "text", id: `${name}-text`, className: "typed",
                                                                    value: box.dataset.value});
      text.dataset.i18nTitle = `${name}.tip`;
      label.id = `${name}-label`;
      text.setAttribute("aria-labelledby", label.id);  // named by its slider's label, the tooltip says what it takes
      const hint = Object.assign(document.createElement("span"), {className: "hint", id: `${name}-hint`});
      box.replaceChildren(label, range, text, hint);
    }
  }

  const finite = (v) => typeof v === "number" && Number.isFinite(v);

  const short = (v) => (finite(v) ? I.fixed(v, Math.max(0, Math.min(6, -Math.floor(Math.log10(Math.abs(v) || 1)) + 3)))
    .replace(/([.,]\d*?)0+$/, "$1").replace(/[.,]$/, "") : "–");

  function setNum(id, value, text) {
    const el = $(id);
    if (!finite(value)) {
      el.textContent = "–";
      el.dataset.value = "";
    } else {
      el.textContent = text(value);
      el.dataset.value = String(value);
    }
  }

  /** A badge of `text` (markup of the catalogue's if `html`: its subscripts shown), class `cls`, `value` in data-value. */
  function badge(el, text, cls, value, html = false) {
    if (html) el.innerHTML = text; else el.textContent = text;
    el.className = "badge " + (cls || "");
    el.dataset.value = value === undefined ? text : String(value);
  }

  function cell(content, opts = {}) {
    const td = document.createElement(opts.th ? "th" : "td");
    if (opts.html) td.innerHTML = content; else td.textContent = content;
    if (opts.cls) td.className = opts.cls;
    if (opts.value !== undefined && opts.value !== null) td.dataset.value = String(opts.value);
    if (opts.key) td.dataset.key = opts.key;
    if (opts.level !== undefined) td.dataset.level = String(opts.level);
    if (opts.title) td.title = opts.title;
    if (opts.colspan) td.colSpan = opts.colspan;
    return td;
  }

  function fillRows(tbody, rows) {
    tbody.replaceChildren(...rows.map((cells) => {
      const tr = document.createElement("tr");
      if (cells.cls) tr.className = cells.cls;
      tr.append(...cells.map((c) => (c instanceof HTMLElement ? c : cell(c))));
      return tr;
    }));
  }

  function levelText(level) { return t(`level.${level}`); }

  function levelBadge(level) {
    const span = document.createElement("span");
    span.className = `lvl level-${level}`;
    span.textContent = levelText(level);
    return span;
  }

  /** "rad s m-1" -> "rad·s/m"; "rad s-2 g-1" -> "rad/(s²·g)". */
  function typesetUnit(unit) {
    const sup = {"2": "²", "3": "³"};
    const num = [], den = [];
    for (const tok of String(unit).trim().split(/\s+/)) {
      const m = tok.match(/^([^\d-]+)(-?\d+)?$/);
      if (!m) { num.push(tok); continue; }
      const p = m[2] ? Number(m[2]) : 1;
      const base = m[1] + (Math.abs(p) > 1 ? sup[String(Math.abs(p))] || `^${Math.abs(p)}` : "");
      (p < 0 ? den : num).push(base);
    }
    const top = num.join("·") || "1";
    if (!den.length) return top;
    return `${top}/${den.length > 1 ? "(" + den.join("·") + ")" : den[0]}`;
  }

  function bandText(criterion, band) {
    const and = ` ${t("band.and")} `;
    if (criterion === "phugoid") {
      if (band.zeta_min !== null) return `ζ<sub>p</sub> ≥ ${short(band.zeta_min)}`;
      if (band.t_double_min_s !== null) return t("band.t2", {t: short(band.t_double_min_s)});
      return t("band.none");
    }
    if (criterion === "sp_damping") {
      return band.high === null ? `≥ ${short(band.low)}` : `${short(band.low)} – ${short(band.high)}`;
    }
    const cap = band.cap_high === null ? `≥ ${short(band.cap_low)}` : `${short(band.cap_low)} – ${short(band.cap_high)}`;
    return band.wn_min_radps ? cap + and + t("band.wn", {w: short(band.wn_min_radps)}) : cap;
  }

  function criterionValue(criterion, values) {
    if (criterion === "phugoid") {
      const z = `ζ<sub>p</sub> = ${I.sig(values.ph_zeta, 3)}`;
      return finite(values.ph_t_double_s) ? `${z}, ${t("t2", {t: I.sig(values.ph_t_double_s, 3)})}` : z;
    }
    // two real roots (a negative static margin): no oscillation, hence no ζ_sp, ω_sp or CAP to show
    if (criterion !== "phugoid" && !finite(values.sp_zeta)) return t("hq.real_roots");
    if (criterion === "sp_damping") return `ζ<sub>sp</sub> = ${I.sig(values.sp_zeta, 3)}`;
    return `CAP = ${I.sig(values.cap, 3)}<br>ω<sub>sp</sub> = ${I.sig(values.sp_wn_radps, 3)} rad/s`;
  }

  const VALUE_KEY = {phugoid: "ph_zeta", sp_damping: "sp_zeta", sp_frequency: "cap"};

  function fillHandlingTable(table, doc) {
    const head = document.createElement("tr");
    head.append(cell(t("col.criterion"), {th: true}));
    for (const level of [1, 2, 3]) head.append(cell(t("col.band", {level: levelText(level)}), {th: true}));
    for (const c of doc.columns) {
      head.append(cell(t("col.value_level", {loop: t(`loop.${c.loop}`), model: t(`model.${c.model}`)}), {th: true,
                       key: `${c.loop}-${c.model}`}));
    }
    table.querySelector("thead").replaceChildren(head);
    const rows = doc.criteria.map((crit) => {
      const cells = [cell(`${t(`crit.${crit.criterion}`)} <span class="sec">§${crit.section}</span>`, {html: true, key: crit.criterion})];
      for (const band of crit.bands) cells.push(cell(bandText(crit.criterion, band), {html: true, cls: "band"}));
      for (const c of doc.columns) {
        const level = c.levels[crit.criterion];
        const td = cell(criterionValue(crit.criterion, c.values), {html: true, level, value: c.values[VALUE_KEY[crit.criterion]],
                                                                    key: `${c.loop}-${c.model}`, cls: "hqv"});
        td.append(document.createElement("br"), levelBadge(level));
        cells.push(td);
      }
      return cells;
    });
    const overall = [cell(t("crit.overall"), {key: "overall"}), cell("", {colspan: 3})];
    for (const c of doc.columns) {
      const td = cell("", {level: c.levels.overall, key: `${c.loop}-${c.model}`, cls: "hqv"});
      td.append(levelBadge(c.levels.overall));
      overall.push(td);
    }
    rows.push(overall);
    fillRows(table.querySelector("tbody"), rows);
  }

  function columnOf(doc, loop, model) {
    return doc.columns.find((c) => c.loop === loop && c.model === model);
  }

  function sector(z0, z1, r0, r1) {
    const a0 = Math.acos(Math.min(1, Math.max(-1, z0)));
    const a1 = Math.acos(Math.min(1, Math.max(-1, z1)));
    const n = 40;
    const xs = [], ys = [];
    const arc = (r, from, to) => {
      for (let i = 0; i <= n; i++) {
        const a = from + (to - from) * i / n;
        xs.push(-r * Math.cos(a)); ys.push(r * Math.sin(a));
      }
    };
    arc(r1, a0, a1); arc(r0, a1, a0);
    xs.push(null); ys.push(null);
    arc(r1, -a0, -a1); arc(r0, -a1, -a0);
    return {xs, ys};
  }

  function rgba(hex, alpha) {
    const h = hex.replace("#", "");
    const [r, g, b] = [0, 2, 4].map((i) => parseInt(h.slice(i, i + 2), 16));
    return `rgba(${r},${g},${b},${alpha})`;
  }

  /** The colour mixed with white: opaque, so that the nested level regions do not blend. */
  function pastel(hex, amount) {
    const h = hex.replace("#", "");
    const c = [0, 2, 4].map((i) => Math.round(255 - (255 - parseInt(h.slice(i, i + 2), 16)) * amount));
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }

  const STATE_INDEX = {h_G: 1, V_a: 2, alpha: 3, theta: 4, q: 5};

  /** The readable range of each panel: the first run's (the non-linear model's) deviations, with a margin, when
      another run leaves it by far (an unstable linear model grows without bound); null where every run fits. */
  function readableRanges(traces, n) {
    const CLIP = 3;
    return [...Array(n).keys()].map((i) => {
      const panel = traces.filter((tr) => tr.panel === i);
      const extent = (tr) => Math.max(0, ...tr.y.filter(finite).map(Math.abs));
      const own = extent(panel[0] || {y: []});
      if (!(own > 0) || !panel.slice(1).some((tr) => extent(tr) > CLIP * own)) return null;
      const ys = panel[0].y.filter(finite);
      const pad = 0.15 * (Math.max(...ys) - Math.min(...ys) || own);
      return [Math.min(...ys) - pad, Math.max(...ys) + pad];
    });
  }

  /** Draw the runs' rows (state, label key, scale, deviation from trim) in panels; returns the names of the runs cut
      by a panel's readable range (see readableRanges), empty if none. */
  function drawRuns(div, trimState, runs, rows, styles, trimDphr) {
    if (!window.Plotly) return [];
    const traces = [];
    const n = rows.length;
    runs.forEach((run, k) => {
      const style = styles[k] || RUN_STYLE[run.model] || {color: "#333", dash: "solid", key: run.model};
      const name = plain(t(style.key));
      rows.forEach(([variable, , scale, deviation], i) => {
        let ref = 0;
        if (deviation) ref = variable === "dphr" ? trimDphr : trimState[STATE_INDEX[variable]];
        traces.push({
          x: run.time_s, y: run[variable].map((v) => (v === null ? null : (v - ref) * scale)),
          mode: "lines", line: {color: style.color, dash: style.dash, width: 1.8}, name,
          legendgroup: name, showlegend: i === 0, xaxis: i === 0 ? "x" : `x${i + 1}`, yaxis: i === 0 ? "y" : `y${i + 1}`,
          panel: i, run: name,
        });
      });
    });
    // the legend above the top panel, in the margin: never on a curve
    const layout = {margin: {l: 70, r: 10, t: 36, b: 40}, grid: {rows: n, columns: 1, pattern: "independent", ygap: 0.12},
                    legend: {orientation: "h", x: 0, y: 1, yanchor: "bottom"}, hovermode: "x unified"};
    const ranges = readableRanges(traces, n);
    const clipped = new Set();
    rows.forEach(([, key], i) => {
      const s = i === 0 ? "" : String(i + 1);
      layout[`yaxis${s}`] = {title: {text: t(key), font: {size: 11}}, ...(ranges[i] ? {range: ranges[i], autorange: false} : {})};
      if (ranges[i]) traces.filter((tr) => tr.panel === i && tr.y.some((v) => finite(v) && (v < ranges[i][0] || v > ranges[i][1])))
        .forEach((tr) => clipped.add(tr.run));
      layout[`xaxis${s}`] = {matches: i === 0 ? undefined : "x", showticklabels: i === n - 1,
                             title: i === n - 1 ? {text: t("ax.t")} : undefined};
    });
    Plotly.react(div, traces.map(({panel, run, ...trace}) => trace), layout, plotConfig());
    const deviationOf = (run) => (i, v) => {
      const [variable, , , deviation] = rows[i];
      return deviation ? v - (variable === "dphr" ? trimDphr : trimState[STATE_INDEX[variable]]) : v;
    };
    window.FDA.summarise(div, runs.map((run, k) => window.FDA.runsText([run], rows, deviationOf(run),
      () => plain(t((styles[k] || RUN_STYLE[run.model] || {key: run.model}).key)))).join(" "));
    return [...clipped];
  }

  /** Why a run stopped, in the page's language (its event and time), or its own message. */
  function stopText(run) {
    const key = `resp.event.${run.event}`;
    return run.event && I.has(key) ? plain(t(key, {t: I.sig(run.event_time_s, 4)})) : run.message;
  }

  const RUN_STYLE = {
    "non-linear": {color: "#0072B2", dash: "solid", key: "run.non-linear"},
    "linear-4": {color: "#D55E00", dash: "dash", key: "run.linear-4"},
    "linear-5": {color: "#E69F00", dash: "dot", key: "run.linear-5"},
    "linear-6": {color: "#CC79A7", dash: "dashdot", key: "run.linear-6"},
  };

  /** Group eigenvalues into modes: conjugate pairs stay together, real roots pair up; larger modulus first. */
  function modePairs(eigs) {
    const TOL = 1e-12;
    const complex = eigs.filter((e) => e[1] > TOL);
    const reals = eigs.filter((e) => Math.abs(e[1]) <= TOL).sort((a, b) => Math.abs(b[0]) - Math.abs(a[0]));
    const units = complex.map((e) => ({kind: "pair", re: e[0], im: e[1]}));
    for (let i = 0; i + 1 < reals.length; i += 2) units.push({kind: "real", roots: [reals[i][0], reals[i + 1][0]]});
    const mag = (u) => (u.kind === "pair" ? Math.hypot(u.re, u.im) : Math.max(...u.roots.map(Math.abs)));
    return units.sort((a, b) => mag(b) - mag(a));
  }

  function poleRow(loopLabel, loopKey, modeKey, u) {
    let text, wn, zeta, period = null;
    if (u.kind === "pair") {
      text = I.complexPair(u.re, u.im, 3);
      wn = Math.hypot(u.re, u.im); zeta = -u.re / wn; period = 2 * Math.PI / u.im;
    } else {
      text = u.roots.map((r) => I.sig(r, 3)).join(" ; ");
      const prod = u.roots[0] * u.roots[1];
      wn = prod > 0 ? Math.sqrt(prod) : NaN;
      zeta = prod > 0 ? -(u.roots[0] + u.roots[1]) / (2 * wn) : NaN;
    }
    return [cell(loopLabel, {key: loopKey}), cell(t(`mode.${modeKey}`), {key: modeKey}),
            cell(text, {cls: "num", value: u.kind === "pair" ? JSON.stringify([u.re, u.im]) : JSON.stringify(u.roots)}),
            cell(I.sig(wn, 4), {cls: "num", value: finite(wn) ? wn : null}), cell(I.sig(zeta, 3), {cls: "num", value: finite(zeta) ? zeta : null}),
            cell(period === null ? t("mode.real") : I.sig(period, 4), {cls: "num", value: period})];
  }

  const STATUS_ORDER = ["ok", "thrust-limited", "idle-limited", "no-equilibrium", "not-converged"];

  function discreteScale(colours) {
    const n = colours.length, out = [];
    colours.forEach((c, i) => { out.push([i / n, c], [(i + 1) / n, c]); });
    return out;
  }

  /** One name per region of a category map: at the cell of each connected region farthest from the other categories. */
  function regionLabels(codes, xs, ys, nameOf, colourOf, minCells = 4) {
    const ny = codes.length, nx = ny ? codes[0].length : 0;
    const seen = codes.map((row) => row.map(() => false));
    const dist = codes.map((row) => row.map(() => Infinity));
    const queue = [];
    for (let i = 0; i < ny; i++) for (let j = 0; j < nx; j++) {
      for (const [di, dj] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        const a = i + di, b = j + dj;
        if (a < 0 || a >= ny || b < 0 || b >= nx || codes[a][b] !== codes[i][j]) { dist[i][j] = 0; queue.push([i, j]); break; }
      }
    }
    for (let k = 0; k < queue.length; k++) {
      const [i, j] = queue[k];
      for (const [di, dj] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        const a = i + di, b = j + dj;
        if (a >= 0 && a < ny && b >= 0 && b < nx && codes[a][b] === codes[i][j] && dist[a][b] > dist[i][j] + 1) {
          dist[a][b] = dist[i][j] + 1; queue.push([a, b]);
        }
      }
    }
    const out = [];
    for (let i = 0; i < ny; i++) for (let j = 0; j < nx; j++) {
      if (seen[i][j]) continue;
      const code = codes[i][j], cells = [[i, j]];
      seen[i][j] = true;
      let best = [i, j];
      for (let k = 0; k < cells.length; k++) {
        const [a, b] = cells[k];
        const score = (c) => dist[c[0]][c[1]] - 1e-3 * Math.hypot(c[0] - ny / 2, c[1] - nx / 2);
        if (score([a, b]) > score(best)) best = [a, b];
        for (const [di, dj] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
          const p = a + di, q = b + dj;
          if (p >= 0 && p < ny && q >= 0 && q < nx && !seen[p][q] && codes[p][q] === code) { seen[p][q] = true; cells.push([p, q]); }
        }
      }
      if (cells.length < minCells || code === null || code === undefined) continue;
      const xanchor = best[1] > 0.66 * nx ? "right" : best[1] < 0.33 * nx ? "left" : "center";
      out.push({x: xs[best[1]], y: ys[best[0]], text: nameOf(code), showarrow: false, font: {size: 11, color: "#000000"}, xanchor,
                bgcolor: "rgba(255,255,255,0.82)", bordercolor: colourOf(code), borderwidth: 1.5, borderpad: 2});
    }
    return out;
  }

  /** The four envelope maps; `point` {altitude_m, mach} is marked with a cross. */
  function renderEnvelope(doc, palette, point) {
    if (!window.Plotly) return;
    const c = doc.counts;
    $("env-counts").textContent = Object.entries(c).map(([k, v]) => `${plain(t(`status.${k}`))} ${v}`).join(" · ");
    $("env-counts").dataset.value = JSON.stringify(c);
    const x = doc.mach, y = doc.altitude_m;
    const marker = finite(point.mach) && finite(point.altitude_m) ? [{x: [point.mach], y: [point.altitude_m], mode: "markers",
      marker: {symbol: "x-thin", size: 16, line: {width: 3, color: "#FFFFFF"}}, name: plain(t("env.current")), showlegend: false,
      hoverinfo: "skip"}, {x: [point.mach], y: [point.altitude_m], mode: "markers",
      marker: {symbol: "x-thin", size: 13, line: {width: 1.5, color: "#000000"}}, showlegend: false, hoverinfo: "skip"}] : [];
    const span = (v) => {
      const step = v.length > 1 ? (v[v.length - 1] - v[0]) / (v.length - 1) : 1;
      return [v[0] - step / 2, v[v.length - 1] + step / 2];
    };
    const base = (title, extra = {}) => ({margin: {l: 70, r: 10, t: 35, b: 80}, title: {text: title, font: {size: 13}},
                                          xaxis: {title: {text: t("ax.mach")}, range: span(x)},
                                          yaxis: {title: {text: t("ax.altitude")}, range: span(y), tickformat: ",d"}, ...extra});
    const statusNames = STATUS_ORDER.map((s) => plain(t(`status.${s}`)));
    // a colour bar's labels on lines of a dozen characters: a long French label no longer squeezes the map
    const wrap = (text) => text.replace(/(.{8,}?) (?=\S{3})/g, "$1<br>");
    const statusColours = STATUS_ORDER.map((s) => palette.status[s]);
    const statusZ = doc.status.map((row) => row.map((s) => STATUS_ORDER.indexOf(s)));
    const statusText = doc.status.map((row) => row.map((s) => plain(t(`status.${s}`))));
    const hoverAt = "M %{x:.3f}, h %{y:.0f} m";
    const real = realTraces(doc);
    // the real envelope's legend under the map (a map has no free corner)
    const withReal = (extra = {}) => ({...extra, showlegend: real.length > 0, legend: {orientation: "h", x: 0, xanchor: "left",
      y: -0.2, yanchor: "top", font: {size: 11}}});
    const lim = doc.real_limits;
    $("env-real-note").innerHTML = lim ? t("env.real.note", {mmo: short(lim.mmo), vmo: I.fixed(lim.vmo_kt, 0), ceiling: I.fixed(lim.ceiling_m, 0)})
      : t("env.real.unknown");
    Plotly.react($("env-status"), [{z: statusZ, x, y, type: "heatmap", zmin: -0.5, zmax: 4.5, text: statusText,
      name: plain(t("env.status")), hovertemplate: `${hoverAt}: %{text}<extra></extra>`, colorscale: discreteScale(statusColours),
      colorbar: {tickvals: [0, 1, 2, 3, 4], ticktext: statusNames.map(wrap)}}, ...real, ...marker],
    base(t("env.status"), withReal({annotations: regionLabels(statusZ, x, y, (k) => statusNames[k], (k) => statusColours[k])})), plotConfig());
    const levelColours = [0, 1, 2, 3, 4].map((k) => palette.level[String(k)]);
    const levelNames = [0, 1, 2, 3, 4].map((k) => (k === 4 ? t("level.short.4") : levelText(k)));
    Plotly.react($("env-level"), [{z: doc.level_overall, x, y, type: "heatmap", zmin: -0.5, zmax: 4.5, name: plain(t("col.value")),
      text: doc.level_overall.map((row) => row.map((k) => levelNames[k])), hovertemplate: `${hoverAt}: %{text}<extra></extra>`,
      colorscale: discreteScale(levelColours), colorbar: {tickvals: [0, 1, 2, 3, 4], ticktext: levelNames.map((n) => wrap(plain(n)))}},
      ...real, ...marker],
    base(t("env.level", {cat: doc.category}), withReal({annotations: regionLabels(doc.level_overall, x, y, (k) => levelNames[k],
                                                                         (k) => levelColours[k])})), plotConfig());
    Plotly.react($("env-sp-zeta"), [{z: doc.sp_zeta, x, y, type: "heatmap", colorscale: "Viridis", name: "ζ_sp",
      hovertemplate: `${hoverAt}: ζ<sub>sp</sub> %{z:.3f}<extra></extra>`, colorbar: {title: {text: "ζ<sub>sp</sub>"}}}, ...real, ...marker],
    base(t("env.sp_zeta"), withReal()), plotConfig());
    Plotly.react($("env-ph-zeta"), [{z: doc.ph_zeta, x, y, type: "heatmap", colorscale: "RdBu", zmid: 0, name: "ζ_ph",
      hovertemplate: `${hoverAt}: ζ<sub>ph</sub> %{z:.4f}<extra></extra>`, colorbar: {title: {text: "ζ<sub>ph</sub>"}}}, ...real, ...marker],
    base(t("env.ph_zeta"), withReal()), plotConfig());
    window.FDA.summarise($("env-status"), window.FDA.envelopeText(doc));
  }

  /** The real envelope's speed boundary (/api/envelope `real_max_mach`, up to the ceiling) as a black line; none if unknown. */
  function realTraces(doc) {
    if (!Array.isArray(doc.real_max_mach) || !doc.real_limits) return [];
    const keep = doc.altitude_m.map((h, k) => (h <= doc.real_limits.ceiling_m && finite(doc.real_max_mach[k]) ? k : -1)).filter((k) => k >= 0);
    return [{x: keep.map((k) => doc.real_max_mach[k]), y: keep.map((k) => doc.altitude_m[k]), type: "scatter", mode: "lines",
             line: {color: "#000000", width: 2.5}, name: t("env.real"), meta: "real-envelope", showlegend: true,
             hovertemplate: `${plain(t("env.real"))}: M %{x:.3f}, h %{y:.0f} m<extra></extra>`}];
  }

  /** The reasons of `envelope_reason` ("above MMO, above VMO") in the page's language. */
  function reasonText(reason) {
    return String(reason).split(", ").map((r) => (I.has(`reason.${r}`) ? t(`reason.${r}`) : r)).join(", ");
  }

  /** The real-envelope flag of a trim or modes record (`inside_envelope`, `envelope_reason`) as a badge. */
  function renderRealFlag(el, rec) {
    const inside = rec.inside_envelope;
    const text = inside === true ? t("real.inside") : inside === false ? t("real.outside", {reason: reasonText(rec.envelope_reason)})
      : t("real.unknown");
    el.innerHTML = text;
    el.className = "badge real " + (inside === true ? "real-in" : inside === false ? "real-out" : "");
    el.dataset.value = String(inside);
    el.dataset.reason = rec.envelope_reason || "";
    el.title = plain(t("real.tip"));
  }

  function insideDomain(dom, speedKt, bankDeg, slack) {
    return speedKt >= dom.speed_kt[0] && speedKt <= dom.speed_kt[1] &&
           bankDeg >= dom.bank_deg[0] - slack && bankDeg <= dom.bank_deg[1] + slack;
  }

  /** The exact values of a level turn and the rules of thumb, each against its domain (`domains`: /api/rule_domains). */
  function renderTurn(rec, domains) {
    setNum("turn-speed-kt", rec.speed_kt, (v) => I.fixed(v, 1));
    setNum("turn-speed-mps", rec.speed_mps, (v) => I.fixed(v, 2));
    setNum("turn-bank", rec.bank_deg, (v) => I.fixed(v, 2));
    setNum("turn-n", rec.load_factor, (v) => I.fixed(v, 3));
    setNum("turn-radius-nm", rec.radius_nm, (v) => I.fixed(v, 3));
    setNum("turn-radius-m", rec.radius_m, (v) => I.fixed(v, 0));
    setNum("turn-radius-ft", rec.radius_ft, (v) => I.fixed(v, 0));
    setNum("turn-rate", rec.rate_deg_per_min, (v) => I.fixed(v, 1));
    setNum("turn-rate-s", rec.rate_deg_per_s, (v) => I.fixed(v, 2));
    setNum("turn-half", rec.half_turn_s, (v) => I.fixed(v, 1));
    setNum("turn-full", rec.full_turn_s, (v) => I.fixed(v, 1));
    domains = domains || {rules: {}, bank_slack_deg: 0};
    const pct = I.percentSign();
    fillRows($("turn-rules").querySelector("tbody"), rec.rules_of_thumb.map((r) => {
      const dom = domains.rules[r.rule];
      const inside = dom ? insideDomain(dom, rec.speed_kt, rec.bank_deg, domains.bank_slack_deg) : true;
      const range = (a) => (a[0] === a[1] ? short(a[0]) : `${short(a[0])}–${short(a[1])}`);
      const err = inside ? cell(`${r.relative_error >= 0 ? "+" : ""}${I.fixed(100 * r.relative_error, 1)}${pct}`,
                                {cls: "num", value: r.relative_error})
        : cell(t("rules.outside"), {cls: "outside-note"});
      const formula = I.numeralsIn(r.formula);
      const row = [cell(formula, {key: r.rule}), cell(t(`case.${r.case}`), {key: r.case}),
                   cell(dom ? range(dom.speed_kt) : "–", {cls: "num"}), cell(dom ? range(dom.bank_deg) : "–", {cls: "num"}),
                   cell(`${I.sig(r.value, 4)} ${r.unit}`, {cls: "num", value: r.value}),
                   cell(`${I.sig(r.exact, 4)} ${r.unit}`, {cls: "num", value: r.exact}), err];
      row.cls = inside ? "inside" : "outside";
      return row;
    }));
  }

  const LIMIT_ECHO = new Set(["aircraft", "altitude_m", "mach", "va_mps", "speed_kt", "static_margin", "mass_coeff"]);

  const LIMIT_BESIDE = {min_radius_nm: "min_radius_m", max_rate_deg_per_s: "max_rate_deg_per_min"};

  const LIMIT_UNITS = [["_deg_per_min", "°/min"], ["_deg_per_s", "°/s"], ["_deg", "°"], ["_nm", "NM"], ["_mps", "m/s"],
                       ["_kt", "kt"], ["_kg", "kg"], ["_m", "m"], ["_s", "s"]];

  function limitUnit(key) {
    for (const [suffix, unit] of LIMIT_UNITS) if (key.endsWith(suffix)) return unit;
    return "";
  }

  function limitValueHtml(key, value) {
    if (value === null || value === undefined) return "–";
    if (typeof value === "boolean") return t(value ? "yes" : "no");
    if (typeof value === "number") return `${I.sig(value, 4)}${limitUnit(key) ? " " + limitUnit(key) : ""}`;
    if (key === "envelope_reason" && typeof value === "string") return reasonText(value);
    if (typeof value === "string") {
      for (const prefix of key === "level_status" ? ["status."] : ["limit.", "status."]) {
        if (I.has(prefix + value)) return t(prefix + value);
      }
      return value.replace(/[-_]/g, " ");
    }
    return JSON.stringify(value);
  }

  function renderLimits(rec) {
    const by = rec.limited_by;
    badge($("limits-by"), limitValueHtml("limited_by", by), by === "thrust" ? "thrust-limited" : by === "stall" ? "no-equilibrium" : "",
          by, true);
    $("limits-condition").innerHTML = t("limits.condition", {aircraft: rec.aircraft, alt: I.fixed(rec.altitude_m, 0), mach: short(rec.mach),
                                                             ms: short(rec.static_margin), km: short(rec.mass_coeff), kt: I.fixed(rec.speed_kt, 1)});
    const beside = new Set(Object.values(LIMIT_BESIDE));
    const rows = [];
    for (const [key, value] of Object.entries(rec)) {
      if (LIMIT_ECHO.has(key) || beside.has(key)) continue;
      const label = I.has(`lim.${key}`) ? t(`lim.${key}`) : key.replace(/_/g, " ");
      const td = document.createElement("td");
      const main = document.createElement("span");
      main.className = "num";
      main.innerHTML = limitValueHtml(key, value);
      main.dataset.key = key;
      main.dataset.value = typeof value === "object" ? JSON.stringify(value) : String(value);
      td.append(main);
      const other = LIMIT_BESIDE[key];
      if (other && other in rec) {
        const extra = document.createElement("span");
        extra.className = "num";
        extra.innerHTML = limitValueHtml(other, rec[other]);
        extra.dataset.key = other;
        extra.dataset.value = String(rec[other]);
        td.append(" (", extra, ")");
      }
      rows.push([cell(label, {th: true, html: true}), td]);
    }
    fillRows($("limits-table").querySelector("tbody"), rows);
  }

  /* ---------- pole map ---------- */

  function regionStyle(level, palette) {
    const colour = palette.level[String(level)] || "#BBBBBB";
    return {fill: "toself", mode: "lines", line: {width: 1, color: colour}, fillcolor: pastel(colour, 0.35)};
  }

  /** The pole map: the eigenvalues of `modesDoc` (/api/modes) over the MIL-F-8785C level regions of `handlingDoc`
      (/api/handling), the short period's and the phugoid's side by side, every eigenvalue in view. */
  function renderPoleMap(modesDoc, handlingDoc, palette) {
    const div = $("pole-map");
    if (!window.Plotly) return;
    const traces = [];
    const eig = modesDoc && modesDoc.eigenvalues ? modesDoc.eigenvalues : [];
    const sp = modesDoc && modesDoc.short_period, ph = modesDoc && modesDoc.phugoid;
    const spMag = sp && finite(sp.re) ? Math.hypot(sp.re, sp.im || 0) : 2;
    const phMag = ph && finite(ph.re) ? Math.hypot(ph.re, ph.im || 0) : 0.06;
    // every eigenvalue in view: the second real root of an unstable short period (−2 s⁻¹ or so) too
    const farthest = Math.max(0, ...eig.filter((e) => finite(e[0])).map((e) => Math.hypot(e[0], e[1])));
    const R = Math.max(2.0 * spMag, 1.0, 1.15 * farthest);
    const Rp = Math.max(2.2 * phMag, 0.03);
    if (handlingDoc) {
      for (const reg of [...handlingDoc.regions.short_period].reverse()) {
        const r1 = reg.wn_high === null ? 3 * R : Math.min(reg.wn_high, 3 * R);
        const s = sector(reg.zeta_low, reg.zeta_high === null ? 1 : Math.min(reg.zeta_high, 1), reg.wn_low, r1);
        traces.push({x: s.xs, y: s.ys, ...regionStyle(reg.level, palette), name: plain(t("pole.sp_region", {level: levelText(reg.level)})),
                     hoverinfo: "name", xaxis: "x", yaxis: "y", legendgroup: `L${reg.level}`});
      }
      for (const reg of [...handlingDoc.regions.phugoid].reverse()) {
        const X = 3 * Rp, Y = 3 * Rp;
        let xs, ys;
        if (reg.zeta_min !== null && reg.zeta_min > 0) {
          const slope = Math.sqrt(1 - reg.zeta_min ** 2) / reg.zeta_min;
          const xe = -Y / slope;
          xs = [0, xe, -X, -X, xe, 0]; ys = [0, Y, Y, -Y, -Y, 0];
        } else {
          const re = reg.re_max === null ? 0 : reg.re_max;
          xs = [re, -X, -X, re, re]; ys = [Y, Y, -Y, -Y, Y];
        }
        traces.push({x: xs, y: ys, ...regionStyle(reg.level, palette), name: plain(t("pole.ph_region", {level: levelText(reg.level)})),
                     hoverinfo: "name", xaxis: "x2", yaxis: "y2", legendgroup: `P${reg.level}`});
      }
    }
    const ex = eig.map((e) => e[0]), ey = eig.map((e) => e[1]);
    const hover = "%{x:.4g} %{y:+.4g}j<extra></extra>";
    traces.push({x: ex, y: ey, mode: "markers", marker: {symbol: "x", size: 11, color: "#000000"}, name: plain(t("pole.eig4")),
                 xaxis: "x", yaxis: "y", hovertemplate: hover, legendgroup: "eig"});
    traces.push({x: ex, y: ey, mode: "markers", marker: {symbol: "x", size: 11, color: "#000000"}, showlegend: false,
                 xaxis: "x2", yaxis: "y2", hovertemplate: hover, legendgroup: "eig", name: plain(t("pole.eig4"))});
    const a5 = modesDoc && modesDoc.phugoid_a5;
    if (a5 && finite(a5.re)) {
      traces.push({x: [a5.re, a5.re], y: [a5.im, -a5.im], mode: "markers", name: plain(t("pole.ph5")),
                   marker: {symbol: "circle-open", size: 11, color: "#E69F00", line: {width: 2}}, xaxis: "x2", yaxis: "y2",
                   hovertemplate: hover});
    }
    const layout = {
      margin: {l: 60, r: 10, t: 30, b: 45}, showlegend: true, legend: {orientation: "h", y: -0.2},
      grid: {rows: 1, columns: 2, pattern: "independent"},
      xaxis: {title: {text: t("ax.re")}, range: [-R, Math.max(0.25 * R, 1.15 * Math.max(0, ...eig.map((e) => e[0]).filter(finite)))],
              zeroline: true},
      yaxis: {title: {text: t("ax.im")}, range: [-R, R], zeroline: true},
      xaxis2: {title: {text: t("ax.re_ph")}, range: [-Rp, Math.max(0.5 * Rp, 0.02)], zeroline: true},
      yaxis2: {range: [-Rp, Rp], zeroline: true},
      annotations: [
        {text: t("mode.short_period"), xref: "x domain", yref: "y domain", x: 0.02, y: 0.98, showarrow: false, font: {size: 12}},
        {text: t("mode.phugoid"), xref: "x2 domain", yref: "y2 domain", x: 0.02, y: 0.98, showarrow: false, font: {size: 12}},
      ],
    };
    Plotly.react(div, traces, layout, plotConfig());
    window.FDA.summarise(div, window.FDA.polesText(modesDoc));
  }

  /* ---------- feedback ---------- */

  const GAIN_HTML = {k_Va: "k<sub>V<sub>a</sub></sub>", k_alpha: "k<sub>α</sub>", k_theta: "k<sub>θ</sub>", k_q: "k<sub>q</sub>"};

  /** The feedback tab's gains, target note and closed-loop responses from a /api/feedback document. */
  function renderFeedback(doc) {
    fillRows($("fb-gains").querySelector("tbody"), doc.K.map((k, i) => {
      const v = cell(I.sig(k, 4), {cls: "num", value: k});
      v.id = `fb-k-${i}`;
      return [cell(GAIN_HTML[doc.gain_names[i]] || doc.gain_names[i], {html: true, key: doc.gain_names[i]}), v,
              cell(typesetUnit(doc.gain_units[i]), {key: doc.gain_units[i]})];
    }));
    const tg = doc.targets;
    const source = {rule: "fb.source.rule", pairs: "fb.source.mixed", poles: "fb.source.given"}[tg.source] || "fb.source.rule";
    $("fb-reason").innerHTML = t("fb.targets", {spw: I.sig(tg.sp_wn_radps, 3), spz: I.sig(tg.sp_zeta, 3), phw: I.sig(tg.ph_wn_radps, 3),
                                                phz: I.sig(tg.ph_zeta, 3), source: t(source)});
    $("fb-placement").innerHTML = t("fb.placement", {e: I.sci(doc.placement_error, 2)});
    const r = doc.responses;
    const runs = [r.open_loop[0], ...r.closed_loop];
    const styles = [{color: "#888888", dash: "solid", key: "run.open_nl"}, {color: "#0072B2", dash: "solid", key: "run.closed_nl"},
                    {color: "#D55E00", dash: "dash", key: "run.closed_l4"}];
    const clipped = drawRuns($("fb-resp"), doc.trim.state, runs, [
      ["V_a", "ax.dVa", 1, true], ["alpha", "ax.dalpha", DEG, true], ["theta", "ax.dtheta", DEG, true], ["dphr", "ax.ddphr", DEG, true],
    ], styles, doc.trim.control[0]);
    $("fb-resp-note").textContent = clipped.length ? plain(t("resp.clipped", {runs: clipped.join(t("a11y.separator"))})) : "";
  }

  /** The feedback tab's poles (target, open and closed loop on both models) and its handling table. */
  function renderFeedbackTable(doc, fb) {
    if (!doc.assessed) return;
    const loops = [["target", "A4", fb ? fb.target_poles : null]];
    for (const c of doc.columns) loops.push([c.loop, c.model, c.eigenvalues]);
    const rows = [];
    for (const [loop, model, eigs] of loops) {
      if (!eigs) continue;
      const label = loop === "target" ? t("loop.target") : `${t(`loop.${loop}`)}, ${t(`model.${model}`)}`;
      modePairs(eigs).forEach((u, i) => rows.push(poleRow(label, `${loop}-${model}`, i === 0 ? "short_period" : "phugoid", u)));
    }
    fillRows($("fb-poles").querySelector("tbody"), rows);
    fillHandlingTable($("fb-hq-table"), doc);
    const open = doc.overall.open_loop, closed = doc.overall.closed_loop;
    const open4 = columnOf(doc, "open", "A4").levels.overall, closed4 = columnOf(doc, "closed", "A4").levels.overall;
    badge($("fb-level"), `${levelText(open)} → ${levelText(closed)}`, `level-${closed}`, closed);
    badge($("fb-hq-overall"), levelText(closed), `level-${closed}`, closed);
    $("fb-verdict").innerHTML = t("hq.verdict_fb", {open: levelText(open), closed: levelText(closed), open4: levelText(open4),
                                                     closed4: levelText(closed4), cat: doc.category});
  }

  window.FDV = {$, stopText, renderPoleMap, renderFeedback, renderFeedbackTable, buildSliders, plotConfig, finite, short, setNum, badge, cell, fillRows, levelText, levelBadge, typesetUnit, bandText, criterionValue, VALUE_KEY, fillHandlingTable, columnOf, sector, rgba, pastel, STATE_INDEX, drawRuns, RUN_STYLE, modePairs, poleRow, STATUS_ORDER, discreteScale, regionLabels, renderEnvelope, insideDomain, renderTurn, LIMIT_ECHO, LIMIT_BESIDE, LIMIT_UNITS, limitUnit, limitValueHtml, renderLimits, renderRealFlag, reasonText};
})();

/* flightdyn explorer: the analysis tab's cards drawn from the API's documents — the modes table (every root of an
   unstable point) with what diverges, the trim card of a refused condition, the handling-qualities card. Exports
   window.FDK; app.js holds the state and the requests. */
"use strict";

(() => {
  const I = window.I18N;
  const {t} = I;
  const {$, badge, cell, columnOf, fillHandlingTable, fillRows, finite, levelText, modePairs, setNum} = window.FDV;

  function renderTrimError(message) {
    $("modes-alert").innerHTML = "";
    badge($("trim-status"), t("status.error"), "no-equilibrium", "error");
    badge($("trim-real"), "–", "real");
    for (const id of ["trim-alpha", "trim-dphr", "trim-dth", "trim-va", "trim-va-kt", "trim-altitude", "trim-mach",
                      "trim-mass", "trim-cl", "trim-residual"]) setNum(id, null);
    $("trim-note").textContent = message;
    $("mode-table").querySelector("tbody").replaceChildren();
  }

  /** One mode's row; a mode of two real roots shows both (found among `eigs`, the model's eigenvalues). */
  function modeCells(modeKey, modelKey, m, eigs) {
    const name = cell(t(`mode.${modeKey}`), {key: modeKey});
    const model = cell(t(`model.${modelKey}`), {key: modelKey});
    if (!m || !finite(m.re)) return [name, model, "–", "–", "–", "–", "–"];
    const pair = !m.oscillatory && eigs ? modePairs(eigs).find((u) => u.kind === "real" && u.roots.some((r) => Math.abs(r - m.re) <= 1e-9 * Math.max(1, Math.abs(m.re)))) : null;
    const roots = pair ? [...pair.roots].sort((a, b) => b - a).map((r) => I.sig(r, 3)).join(" ; ") : I.complexPair(m.re, m.im, 3);
    const half = finite(m.t_half_s) ? t("half", {t: I.sig(m.t_half_s, 4)})
      : finite(m.t_double_s) ? t("double", {t: I.sig(m.t_double_s, 4)}) : "–";
    return [name, model, cell(roots, {cls: "num", value: JSON.stringify([m.re, m.im])}),
            cell(I.sig(m.wn_radps, 4), {cls: "num", value: m.wn_radps}), cell(I.sig(m.zeta, 3), {cls: "num", value: m.zeta}),
            cell(m.oscillatory ? I.sig(m.period_s, 4) : t("mode.real"), {cls: "num", value: m.oscillatory ? m.period_s : null}),
            cell(half, {cls: "num"})];
  }

  function renderModes(rec) {
    fillRows($("mode-table").querySelector("tbody"), [
      modeCells("short_period", "A4", rec.short_period, rec.eigenvalues), modeCells("phugoid", "A4", rec.phugoid, rec.eigenvalues),
      modeCells("phugoid", "A5", rec.phugoid_a5),
    ]);
    $("modes-alert").innerHTML = divergence(rec);
  }

  /** What diverges at an unstable point: the mode, its growing root and its time to double; "" where all decay. */
  function divergence(rec) {
    const found = [["short_period", "A4", rec.short_period], ["phugoid", "A4", rec.phugoid], ["phugoid", "A5", rec.phugoid_a5]]
      .filter(([, , m]) => m && finite(m.re) && m.re > 0);
    return found.map(([mode, model, m]) => t(m.oscillatory ? "modes.diverges_oscillating" : "modes.diverges_real",
      {mode: t(`mode.${mode}`), model: t(`model.${model}`), root: I.sig(m.re, 3), t2: I.sig(m.t_double_s, 3)})).join(" ");
  }


  function renderHandlingCard(doc) {
    const table = $("hq-table");
    if (!doc.assessed) {
      badge($("hq-overall"), levelText(0), "level-0", 0);
      $("hq-verdict").textContent = t("hq.not_assessed");
      fillHandlingTable(table, {...doc, columns: []});
      return;
    }
    const a5 = doc.overall.open_loop, a4 = columnOf(doc, "open", "A4").levels.overall;
    badge($("hq-overall"), levelText(a5), `level-${a5}`, a5);
    $("hq-verdict").innerHTML = t("hq.verdict", {level: levelText(a5), level4: levelText(a4), cat: doc.category});
    fillHandlingTable(table, doc);
  }

  window.FDK = {renderModes, renderTrimError, renderHandlingCard};
})();

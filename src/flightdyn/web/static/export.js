/* flightdyn explorer: each chart as PNG and its data as CSV, each table as CSV, named and headed in the page's
   language (the JSON API keeps its identifiers).
   CSV files are for programs: comma-separated, decimal point, full precision (the data-value of a cell when
   it has one), UTF-8 with a byte-order mark so that spreadsheets read the Greek letters. */
"use strict";

(() => {
  const {t, plain} = window.I18N;

  function csvField(v) {
    if (v === null || v === undefined) return "";
    const s = String(v);
    return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  }

  function toCsv(rows) {
    return "\ufeff" + rows.map((r) => r.map(csvField).join(",")).join("\r\n") + "\r\n";
  }

  function download(filename, text, type = "text/csv;charset=utf-8") {
    const url = URL.createObjectURL(new Blob([text], {type}));
    const a = document.createElement("a");
    a.href = url;
    a.download = filename;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  /** Rows of a table: header then body; a cell's data-value (full precision) wins over its text. */
  function tableRows(table) {
    const rows = [];
    for (const tr of table.querySelectorAll("tr")) {
      const cells = [...tr.children].map((c) => {
        const exact = c.querySelectorAll("[data-value]");
        if (c.dataset.value !== undefined && c.dataset.value !== "" && c.dataset.level === undefined) return c.dataset.value;
        if (exact.length === 1 && exact[0].dataset.value !== "" && c.children.length === 1 &&
            c.textContent.trim() === exact[0].textContent.trim()) return exact[0].dataset.value;
        return c.innerText.replace(/\s+/g, " ").trim();
      });
      rows.push(cells);
    }
    return rows;
  }

  /** Long-format rows of a Plotly chart: series, panel (y-axis title), x, y (and z for maps). */
  function plotRows(div) {
    const data = div.data || [];
    const layout = div.layout || {};
    const axisTitle = (name) => {
      const key = name && name !== "y" ? "yaxis" + name.slice(1) : "yaxis";
      const ax = layout[key];
      return ax && ax.title ? plain(typeof ax.title === "string" ? ax.title : ax.title.text || "") : "";
    };
    const xTitle = (name) => {
      const key = name && name !== "x" ? "xaxis" + name.slice(1) : "xaxis";
      const ax = layout[key];
      return ax && ax.title ? plain(typeof ax.title === "string" ? ax.title : ax.title.text || "") : plain(t("csv.x"));
    };
    const heat = data.find((tr) => tr.type === "heatmap");
    if (heat) {
      const rows = [[xTitle(heat.xaxis), axisTitle(heat.yaxis) || plain(t("csv.y")), plain(heat.name || t("csv.value")), plain(t("csv.label"))]];
      heat.y.forEach((yv, i) => heat.x.forEach((xv, j) => {
        const label = heat.text && heat.text[i] ? heat.text[i][j] : "";
        rows.push([xv, yv, heat.z[i][j], label]);
      }));
      return rows;
    }
    const rows = [["csv.series", "csv.panel", "csv.x", "csv.y"].map((k) => plain(t(k)))];  // headers in the page's language
    for (const tr of data) {
      if (!tr.x || !tr.y || tr.fill === "toself") continue;
      const name = plain(tr.name || tr.legendgroup || "");
      const panel = axisTitle(tr.yaxis);
      for (let i = 0; i < tr.x.length; i++) {
        if (tr.x[i] === null || tr.x[i] === undefined) continue;
        rows.push([name, panel, tr.x[i], tr.y[i]]);
      }
    }
    return rows;
  }

  function button(label, tip, onClick) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = "tool";
    b.textContent = label;
    b.title = tip;
    b.addEventListener("click", onClick);
    return b;
  }

  /** Put the PNG/CSV buttons into every [data-export-plot] and [data-export-table] holder (again on a language change). */
  function decorate(stem) {
    for (const holder of document.querySelectorAll("[data-export-plot]")) {
      const div = document.getElementById(holder.dataset.exportPlot);
      const name = () => `${stem()}_${plain(t(`file.${holder.dataset.name}`))}`;  // the file's name in the page's language
      holder.replaceChildren(
        button(t("export.png"), plain(t("export.png.tip")), () => {
          if (window.Plotly && div.data) Plotly.downloadImage(div, {format: "png", filename: name(), scale: 2});
        }),
        button(t("export.csv"), plain(t("export.csv.tip")), () => download(`${name()}.csv`, toCsv(plotRows(div)))),
      );
      holder.querySelectorAll("button")[0].dataset.kind = "png";
      holder.querySelectorAll("button")[1].dataset.kind = "csv";
    }
    for (const holder of document.querySelectorAll("[data-export-table]")) {
      const table = document.getElementById(holder.dataset.exportTable);
      const name = () => `${stem()}_${plain(t(`file.${holder.dataset.name}`))}`;
      const b = button(t("export.csv"), plain(t("export.table.tip")), () => download(`${name()}.csv`, toCsv(tableRows(table))));
      b.dataset.kind = "csv";
      holder.replaceChildren(b);
    }
  }

  /** The slide deck of the oral (GET /api/slides, a heavy route): `params()` gives {aircraft, story, lang, format}
      or {error}. The button shows "building…" while the file is made and the API's one-line error if it fails. */
  function setupSlides(params) {
    const btn = document.getElementById("slides-download");
    const note = document.getElementById("slides-state");
    btn.addEventListener("click", async () => {
      const p = params();
      note.dataset.state = "error";
      if (p.error) { note.textContent = plain(t("slides.error", {m: p.error})); return; }
      btn.disabled = true;
      note.dataset.state = "building";
      note.textContent = plain(t("slides.building"));
      try {
        const resp = await fetch("/api/slides?" + new URLSearchParams(p).toString());
        if (!resp.ok) {
          let message = `${resp.status} ${resp.statusText}`;
          try { message = (await resp.json()).error || message; } catch (e) { /* not JSON: the status line */ }
          note.dataset.state = "error";
          note.textContent = plain(t("slides.error", {m: message}));
          return;
        }
        const match = /filename="([^"]+)"/.exec(resp.headers.get("Content-Disposition") || "");
        const name = match ? match[1] : `${p.aircraft}-${p.story}.${p.format}`;
        download(name, await resp.blob(), resp.headers.get("Content-Type") || "application/octet-stream");
        note.dataset.state = "done";
        note.textContent = plain(t("slides.done", {name}));
      } catch (err) {
        note.dataset.state = "error";
        note.textContent = plain(t("slides.error", {m: err.message}));
      } finally {
        btn.disabled = false;
      }
    });
  }

  window.EXPORT = {decorate, tableRows, plotRows, toCsv, setupSlides};
})();

/* flightdyn explorer: what the page says to a screen reader and a keyboard (issue 27, item 5) — the tabs as the
   ARIA tabs pattern (arrow keys, Home, End), a text summary after each chart (its key numbers, written by the
   page's locale from the same document the chart draws), the scrolling tables named and focusable, and the
   progress announced. Texts come from the catalogue (i18n.js). */
"use strict";

(() => {
  const I = window.I18N;
  const {t, plain} = I;
  const $ = (id) => document.getElementById(id);

  /** The tabs as ARIA tabs: each tab controls its panel, only the selected one is in the Tab order, the arrow
      keys (and Home, End) move to the other tabs and open them with `open(tab)`. */
  function setupTabs(open) {
    const tabs = [...document.querySelectorAll("[role=tab]")];
    for (const tab of tabs) {
      const panel = $(`panel-${tab.dataset.tab}`);
      tab.setAttribute("aria-controls", panel.id);
      panel.setAttribute("role", "tabpanel");
      panel.setAttribute("aria-labelledby", tab.id);
      tab.addEventListener("keydown", (ev) => {
        const k = tabs.indexOf(tab);
        const next = {ArrowRight: k + 1, ArrowLeft: k - 1, Home: 0, End: tabs.length - 1}[ev.key];
        if (next === undefined) return;
        ev.preventDefault();
        const target = tabs[(next + tabs.length) % tabs.length];
        target.focus();
        open(target.dataset.tab);
      });
    }
  }

  /** After the tab `active` is shown: it alone is reachable by Tab, and says it is selected. */
  function selectTab(active) {
    for (const tab of document.querySelectorAll("[role=tab]")) {
      const on = tab.dataset.tab === active;
      tab.setAttribute("aria-selected", on ? "true" : "false");
      tab.tabIndex = on ? 0 : -1;
    }
  }

  /** Each table that scrolls sideways: focusable (to scroll it with the keyboard) and named by its card's title. */
  function nameScrolls() {
    for (const box of document.querySelectorAll(".scroll")) {
      box.tabIndex = 0;
      box.setAttribute("role", "region");
      const card = box.closest(".card");
      const title = card.querySelector("h2 span") || card.querySelector("h2");
      box.setAttribute("aria-label", title ? title.textContent.trim() : "");
    }
  }

  /** Write `text` as the summary of the chart `div` (a paragraph after it, read by screen readers). */
  function summarise(div, text) {
    let p = $(`${div.id}-summary`);
    if (!p) {
      p = document.createElement("p");
      p.id = `${div.id}-summary`;
      p.className = "sr-only chart-summary";
      div.after(p);
    }
    p.textContent = text;
  }

  /** The key numbers of response runs: per run, each row's largest deviation and when it happens. */
  function runsText(runs, rows, deviationOf, nameOf) {
    return runs.map((run) => {
      const parts = rows.map(([variable, key, scale], i) => {
        const values = run[variable] || [];
        let best = -1, peak = 0;
        values.forEach((v, j) => {
          if (v === null) return;
          const d = deviationOf(i, v) * scale;
          if (Math.abs(d) > Math.abs(peak) || best < 0) { peak = d; best = j; }
        });
        return best < 0 ? "" : plain(t("a11y.peak", {label: plain(t(key)), value: I.sig(peak, 3), t: I.sig(run.time_s[best], 3)}));
      }).filter(Boolean);
      return plain(t("a11y.run", {run: nameOf(run), peaks: parts.join(t("a11y.separator"))}));
    }).join(" ");
  }

  /** The poles of the modes record `rec`, in words. */
  function polesText(rec) {
    if (!rec || !rec.short_period || rec.short_period.re === null) return plain(t("a11y.poles.none"));
    const mode = (m) => plain(t("a11y.pole", {lambda: I.complexPair(m.re, m.im, 4), wn: I.sig(m.wn_radps, 3),
                                              zeta: I.sig(m.zeta, 3)}));
    return plain(t("a11y.poles", {sp: mode(rec.short_period), ph: mode(rec.phugoid)}));
  }

  /** The envelope maps' key numbers: the points of each status. */
  function envelopeText(doc) {
    const counts = Object.entries(doc.counts).map(([k, v]) => `${plain(t(`status.${k}`))} ${v}`).join(", ");
    return plain(t("a11y.envelope", {n: doc.altitude_m.length * doc.mach.length, counts}));
  }

  /** Announce the work in progress (a polite live region, always in the page). */
  function busy(on) {
    const live = $("busy-live");
    if (live) live.textContent = on ? plain(t("busy")) : "";
  }

  window.FDA = {setupTabs, selectTab, nameScrolls, summarise, runsText, polesText, envelopeText, busy};
})();

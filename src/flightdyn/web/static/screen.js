/* flightdyn explorer: the page on any screen (issue 27, item 1) — the side panel as a drawer on a small screen and
   in projector mode (one button says the flight condition and opens it), and the projector mode itself
   (?view=projector: one column, large charts, text of 20 px and more, high contrast; style.css does the rest and
   the charts' texts are raised to PROJECTOR_PX here, in one place, whatever their own size). */
"use strict";

(() => {
  const I = window.I18N;
  const {t, plain} = I;
  const $ = (id) => document.getElementById(id);
  const PROJECTOR_PX = 20;
  const projector = new URLSearchParams(location.search).get("view") === "projector";

  /** A Plotly layout with every font at PROJECTOR_PX at least, in black (a copy: the caller's is left as it is). */
  function projectorLayout(layout) {
    const raise = (value, key) => {
      if (Array.isArray(value)) return value.map((v) => raise(v));
      if (!value || typeof value !== "object") return value;
      const out = {};
      for (const [k, v] of Object.entries(value)) out[k] = raise(v, k);
      if (key === "font" || key === "tickfont") {
        out.size = Math.max(Number(out.size) || 0, PROJECTOR_PX);
        out.color = "#000";
      }
      return out;
    };
    const raised = raise(layout || {});
    raised.font = {...(raised.font || {}), size: Math.max((raised.font && raised.font.size) || 0, PROJECTOR_PX), color: "#000"};
    for (const [k, v] of Object.entries(raised)) {  // axis titles and ticks
      if (/^[xy]axis\d*$/.test(k)) raised[k] = {...v, tickfont: {size: PROJECTOR_PX, color: "#000", ...(v.tickfont || {})}};
    }
    return raised;
  }

  /** Set the projector mode up if the URL asks for it: the class on <body>, and Plotly's charts drawn at its size. */
  function setup() {
    document.body.classList.toggle("projector", projector);
    document.documentElement.classList.toggle("projector", projector);  // the rem sizes of the page follow
    if (projector && window.Plotly) {
      const react = window.Plotly.react.bind(window.Plotly);
      window.Plotly.react = (div, data, layout, config) => react(div, data, projectorLayout(layout), config);
    }
    const toggle = $("drawer-toggle");
    toggle.addEventListener("click", () => {
      const open = !$("controls").classList.contains("open");
      $("controls").classList.toggle("open", open);
      toggle.setAttribute("aria-expanded", open ? "true" : "false");
    });
  }

  /** The drawer's button: the flight condition in one line (what the closed drawer holds). */
  function sayCondition(state) {
    $("drawer-toggle").textContent = plain(t("drawer.condition", {aircraft: state.aircraft === "custom" ? t("custom.option") : state.aircraft,
      altitude: I.shownTyped(state.altitude), mach: I.shownTyped(state.mach), ms: I.shownTyped(state.static_margin),
      km: I.shownTyped(state.mass_coeff)}));
  }

  window.FDS = {setup, sayCondition, projectorLayout, get projector() { return projector; }};
})();

/* flightdyn explorer: the page's texts and numbers in the user's language, both served by /api/locale from
   the message catalogue (flightdyn/i18n/<lang>.toml: its texts, and its Locale's rules for numbers). An
   API failure is said from its code and params (app.js, errorText); its "error" sentence is the command
   line's, in English. */
"use strict";

(() => {
  const NB = "\u00a0";   // no-break space, before ":" in French
  const NNB = "\u202f";  // narrow no-break space, before ";" "?" "!" and between thousands
  const MINUS = "\u2212";

  /* Every text of the page comes from the message catalogue of its language (flightdyn/i18n/<lang>.toml,
     the explorer.* messages), served by /api/locale with the language's number rules; values may hold HTML
     (our own text only; never data from a request). Until it is loaded, a text is its key. */
  let SERVED = null;

  let lang = "en";

  function fill(text, vars) {
    return vars ? text.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? String(vars[k]) : m)) : text;
  }

  /** The text of `key` in the current language (HTML allowed), with {name} filled from `vars`. */
  const texts = () => (SERVED && SERVED[lang] ? SERVED[lang].messages : {});

  function t(key, vars) {
    const found = texts()[key];
    return fill(found === undefined ? key : found, vars);
  }

  const has = (key) => Object.prototype.hasOwnProperty.call(texts(), key);

  /** Plain text of an HTML label: subscripts become "_x" (for chart hover, CSV and tooltips). */
  function plain(html) {
    return String(html).replace(/<sub>(.*?)<\/sub>/g, "_$1").replace(/<[^>]+>/g, "");
  }

  /* ---------- numbers ----------
     Written by the rules of flightdyn.i18n.Locale, served by /api/locale (the report's and the slides'
     rules: one home), loaded before anything is shown. Should that fail, numbers are shown plain. */
  const PLAIN = {decimal: ".", thousands: "", minus: "-", percent_space: "", group_from: Infinity, sci_below: 0,
                 sci_from: Infinity, missing: "–", times_ten: "e", superscripts: "0123456789-"};
  const rules = () => (SERVED && SERVED[lang] ? SERVED[lang] : PLAIN);
  const finite = (v) => typeof v === "number" && Number.isFinite(v);

  /** Keep the languages /api/locale served: {lang: {number rules…, messages: {key: text}, plotly: {…}}}. */
  function setLocales(served) {
    if (served && served.en && served.en.messages) SERVED = served;
  }

  /** The languages served, English first. */
  function languages() {
    return SERVED ? Object.keys(SERVED) : ["en"];
  }

  /** A language's own name ("Français"), for the language menu. */
  function languageName(code) {
    return SERVED && SERVED[code] ? SERVED[code].messages["language.name"] || code : code;
  }

  function localise(s) {
    // s: a plain JavaScript number string ("-1234.5"): the locale's minus, decimal mark and grouping.
    const r = rules();
    let neg = s.startsWith("-");
    if (neg) s = s.slice(1);
    let [int, frac] = s.split(".");
    if (Number(int) >= r.group_from) int = int.replace(/\B(?=(\d{3})+(?!\d))/g, r.thousands);
    const out = frac !== undefined ? int + r.decimal + frac : int;
    if (neg && /[1-9]/.test(out)) return r.minus + out;
    return out;
  }

  /** A percent sign as the language writes it after a number ("12.5%", "12,5 %"). */
  function percentSign() {
    return rules().percent_space + "%";
  }

  /** The numbers of a formula written by the language ("0.15 V" / "0,15 V"). */
  function numeralsIn(text) {
    return String(text).replace(/(\d)\.(\d)/g, `$1${rules().decimal}$2`);
  }

  /** `v` as JavaScript writes it shortest ("0.1", "11000"), in the locale. */
  function shortest(v) {
    return finite(v) ? localise(String(v)) : rules().missing;
  }

  /** `v` with `d` decimals. */
  function fixed(v, d) {
    return finite(v) ? localise(v.toFixed(d)) : rules().missing;
  }

  /** `v` with `sig` significant digits; a × 10ⁿ outside the locale's range. */
  function sig(v, digits = 4) {
    if (!finite(v)) return rules().missing;
    if (v === 0) return "0";
    const a = Math.abs(v);
    if (a < rules().sci_below || a >= rules().sci_from) return sci(v, digits);
    const e = Math.floor(Math.log10(a));
    const d = Math.max(0, digits - 1 - e);
    return localise(v.toFixed(d));
  }

  /** Scientific notation a × 10ⁿ with `digits` significant digits. */
  function sci(v, digits = 3) {
    const r = rules();
    if (!finite(v)) return r.missing;
    if (v === 0) return "0";
    const [m, e] = v.toExponential(digits - 1).split("e");
    const exp = String(Number(e)).split("").map((c) => (c === "-" ? r.superscripts[10] : r.superscripts[Number(c)])).join("");
    return `${localise(m)}${r.times_ten}${exp}`;
  }

  /** A complex pair as one text: "−0.0274 ± 0.0475j"; a real value alone. */
  function complexPair(re, im, digits = 4) {
    if (!finite(re)) return "–";
    if (!finite(im) || im === 0) return sig(re, digits);
    return `${sig(re, digits)} ± ${sig(Math.abs(im), digits)}j`;
  }

  /** Number read back from a text of this page (for checks and CSV): French or English. */
  function parse(text) {
    const r = rules();
    let s = String(text).replace(/[\u202f\u00a0 ]/g, "").split(r.thousands || "\u0000").join("");
    return Number(s.replace(r.minus, "-").replace(MINUS, "-").replace(r.decimal, "."));
  }

  /** A value typed in a box, as the API reads it: in a language whose decimal mark is a comma, "0,78",
      "M0,78" or "12,5kt" become "0.78", "M0.78", "12.5kt"; the locale's minus and its thousands spaces are
      read too ("−0,15", "8 000"). Anything else (FL260, 26000ft) is left as typed. */
  function typed(text) {
    const r = rules();
    let s = String(text).trim().replace(/[\u2212]/g, "-");
    if (r.thousands && r.thousands !== r.decimal) s = s.replace(new RegExp(`(\\d)[${r.thousands}\u00a0\u202f ](?=\\d{3}(\\D|$))`, "g"), "$1");
    if (r.decimal === ",") s = s.replace(/(\d),(\d)/g, "$1.$2");
    return s;
  }

  /** A value the API reads ("0.78"), as a box of this language shows it ("0,78"); a text such as FL260 as it is. */
  function shownTyped(text) {
    const s = String(text).trim();
    return /^-?\d+(\.\d+)?$/.test(s) ? localise(s).replace(new RegExp(`[${rules().thousands || " "}]`, "g"), "") : s;
  }

  function setLang(value) {
    lang = languages().includes(value) ? value : "en";
    document.documentElement.lang = lang;
    document.title = t("page.title");
    for (const el of document.querySelectorAll("[data-i18n]")) el.textContent = plain(t(el.dataset.i18n));
    for (const el of document.querySelectorAll("[data-i18n-html]")) el.innerHTML = t(el.dataset.i18nHtml);
    for (const el of document.querySelectorAll("[data-i18n-title]")) el.title = plain(t(el.dataset.i18nTitle));
    for (const el of document.querySelectorAll("[data-i18n-placeholder]")) el.placeholder = plain(t(el.dataset.i18nPlaceholder));
    for (const el of document.querySelectorAll("[data-i18n-aria]")) el.setAttribute("aria-label", plain(t(el.dataset.i18nAria)));
    if (window.Plotly && SERVED && lang !== "en" && !setLang.registered[lang]) {
      // Plotly's own texts (mode bar) and its number format, in this language
      Plotly.register({moduleType: "locale", name: lang, dictionary: SERVED[lang].plotly,
                       format: {decimal: rules().decimal, thousands: rules().thousands}});
      setLang.registered[lang] = true;
    }
  }
  setLang.registered = {};

  /** The language of a first visit: the browser's, French or English. */
  function browserLang() {
    const langs = navigator.languages && navigator.languages.length ? navigator.languages : [navigator.language || "en"];
    for (const l of langs) {
      const code = String(l);
      if (languages().includes(code)) return code;
      if (languages().includes(code.toLowerCase().slice(0, 2))) return code.toLowerCase().slice(0, 2);
    }
    return "en";
  }

  window.I18N = {t, has, plain, fixed, sig, sci, complexPair, parse, typed, shownTyped, setLang, setLocales, browserLang, languages, languageName, percentSign, numeralsIn, shortest,
                 get lang() { return lang; }, MINUS, NB, NNB};
})();

"""``flightdyn validate``: how far the seed's model is from the real aircraft (OpenAP, JSBSim, CS-25)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from flightdyn.cli._common import add_command, fmt, print_json, table, to_jsonable, typed
from flightdyn.i18n import languages
from flightdyn.core.files import atomic_outputs, check_output_dir
from flightdyn.model.registry import get_aircraft
from flightdyn import validation


def register(sub) -> None:
    """Add the ``validate`` sub-command."""
    p = add_command(
        sub, "validate", help="compare the seed's model with the real aircraft: limits, OpenAP drag/thrust, JSBSim modes",
        description="The real limits (OpenAP data, CS-25.337), the seed's drag, thrust and L/D against OpenAP at the "
        "seed-grid trims inside the real envelope, its modes against JSBSim's trimmed and linearized 737 or A320, "
        "and the textbook approximations.",
        epilog="examples:\n  flightdyn validate --aircraft B737-800\n  flightdyn validate --aircraft A320 --json\n"
        "  flightdyn validate --aircraft A320 --out validation")
    p.add_argument("--aircraft", default="A320", type=typed(get_aircraft, "aircraft"), help="an aircraft (default A320)")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.add_argument("--out", metavar="DIR", help="also write figures (PNG, SVG) and data (JSON, CSV) into DIR")
    p.add_argument("--no-jsbsim", action="store_true", help="skip the JSBSim comparison")
    p.add_argument("--jsbsim-fuel", default=None, choices=("file", "full"),
                   help="JSBSim's mass: the fuel its file gives or full tanks (default: 737 full, 53.7 t; A320 as its file, 64.0 t)")
    p.add_argument("--lang", default="en", choices=languages(), help="language of the figures written with --out")
    p.set_defaults(func=cmd_validate)


def cmd_validate(args) -> int:
    """``flightdyn validate``."""
    out = check_output_dir(args.out) if args.out else None  # refused before the work (about 10 s)
    doc = validation.validate(args.aircraft, jsbsim=not args.no_jsbsim, jsbsim_fuel=args.jsbsim_fuel)
    if out is not None:
        written = write_outputs(doc, out, lang=args.lang, aircraft=args.aircraft)
        print(f"wrote {len(written)} files in {args.out}", file=sys.stderr)
    if args.json:
        print_json(doc)
        return 0
    print("\n".join(text_report(doc)))
    return 0


def write_outputs(doc: dict, out: Path, *, lang: str = "en", aircraft=None) -> list[Path]:
    """Figures and data of a :func:`~flightdyn.validation.validate` document of ``aircraft`` into ``out``.

    Every file is built aside and all are swapped in together (:func:`~flightdyn.core.files.atomic_outputs`):
    a failure (a full disk) or an interruption leaves the previous files of ``out`` as they were.
    """
    # lazy: pandas, matplotlib and the validity study (about 0.5 s), needed with --out only
    import pandas as pd

    from flightdyn.plotting.style import save
    from flightdyn.studies.validity import VALIDITY_FIGURE_NAMES, validity_figures

    out = check_output_dir(out)
    writers = {"validation.json": lambda tmp: tmp.write_text(
        json.dumps(to_jsonable(doc), indent=2, allow_nan=False) + "\n", encoding="utf-8")}
    if doc.get("openap"):
        openap = pd.DataFrame(doc["openap"]["points"])
        writers["openap_points.csv"] = lambda tmp: openap.to_csv(tmp, index=False, float_format="%.8g")
    if doc.get("jsbsim"):
        rows = [{"altitude_m": p["altitude_m"], "mach": p["mach"], "mass_kg": p["mass_kg"], "static_margin": p["static_margin"],
                 **{f"seed_{k}": v for k, v in p["seed"].items()}, **{f"jsbsim_{k}": v for k, v in p["jsbsim"].items()}}
                for p in doc["jsbsim"]["points"]]
        jsbsim = pd.DataFrame(rows)
        writers["jsbsim_points.csv"] = lambda tmp: jsbsim.to_csv(tmp, index=False, float_format="%.8g")
    for key, fig in validity_figures(aircraft, doc, lang=lang).items():
        for fmt_ in ("png", "svg"):
            writers[f"{key}.{fmt_}"] = lambda tmp, fig=fig, fmt_=fmt_: save(fig, tmp, formats=(fmt_,))
    written = [out / name for name in writers]
    every = ["openap_points.csv", "jsbsim_points.csv"] + [f"{n}.{f}" for n in VALIDITY_FIGURE_NAMES.values() for f in ("png", "svg")]
    stale = [out / name for name in every if name not in writers]  # e.g. the JSBSim files of a run with JSBSim
    with atomic_outputs(written, stale=stale) as tmps:
        for write, tmp in zip(writers.values(), tmps):
            write(tmp)
    return written


def text_report(doc: dict) -> list[str]:
    """The comparison tables for a terminal."""
    from flightdyn.studies.prose import texts

    lim = doc["limits"]
    lines = [f"{doc['aircraft']} against the real aircraft"]
    for key in doc.get("missing") or []:
        keys = ", ".join(k for k in ("mmo", "vmo_kt", "ceiling_m", "mtow_kg", "oew_kg", "load_factor_limit")
                         if lim is not None and lim.get(k) is None)
        found = texts(f"validity.missing.{key}", **({"keys": keys} if key == "limits_partial" else {}))["en"]
        lines.append(found[:1].upper() + found[1:])
    if lim is not None:
        def shown(key, unit=""):
            return "not given" if lim[key] is None else f"{lim[key]:g}{unit}"

        lines.append(f"Real limits: M_MO {shown('mmo')}, V_MO {shown('vmo_kt', ' kt CAS')}, ceiling {shown('ceiling_m', ' m')}, "
                     f"MTOW {shown('mtow_kg', ' kg')}, OEW {shown('oew_kg', ' kg')} (OpenAP {lim['openap_type'] or 'none'}: "
                     f"{lim['openap_aircraft'] or '-'}); limit load factor {shown('load_factor_limit')} (CS-25.337)")
        if lim["note"]:
            lines.append(f"  note: {lim['note']}")
        g = doc["grid"]
        lines.append(f"Seed grid: {g['outside']} of {g['points']} points outside the real envelope "
                     f"({', '.join(f'{k}: {v}' for k, v in g['by_reason'].items()) or 'none'})")
    oa = doc["openap"]
    if oa is None:
        return lines + _approximation_lines(doc, _jsbsim_lines(doc))
    lines += ["", f"Seed model / OpenAP at the seed-grid trims inside the envelope (m_s {oa['static_margin']:g}, "
                  f"k_m {oa['mass_coeff']:g}; climb thrust at {oa['climb_roc_ftmin']:g} ft/min)"]
    rows = [[fmt(p["altitude_m"], 5), fmt(p["mach"], 2), fmt(p["mass_kg"] / 1000, 4), fmt(p["drag_seed_n"] / 1000, 4),
             fmt(p["drag_openap_n"] / 1000, 4), fmt(p["drag_ratio"], 3), fmt(p["thrust_ratio_cruise"], 3),
             fmt(p["thrust_ratio_climb"], 3)] for p in oa["points"]]
    lines.append(table(["h (m)", "M", "m (t)", "D seed (kN)", "D OpenAP (kN)", "D ratio", "F/F_cruise", "F/F_climb"], rows))
    r = oa["ratios"]
    lines.append(f"median ratios: drag {r['drag_ratio']['median']:.3f} ({r['drag_ratio']['min']:.2f}-{r['drag_ratio']['max']:.2f}), "
                 f"max thrust / cruise {r['thrust_ratio_cruise']['median']:.3f}, / climb {r['thrust_ratio_climb']['median']:.3f}")
    ld, pol = oa["ld_max"], oa["polar"]
    lines.append(f"L/D max: seed {ld['seed']:.2f} at C_L {ld['cl_seed']:.3f}; OpenAP {ld['openap']:.2f} at C_L {ld['cl_openap']:.3f}. "
                 f"Polar C_D0 + k C_L^2: seed (trimmed, fitted) {pol['seed_cd0']:.4f} + {pol['seed_k']:.4f}; "
                 f"OpenAP {pol['openap_cd0']:.4f} + {pol['openap_k']:.4f}")
    return lines + _approximation_lines(doc, _jsbsim_lines(doc))


def _jsbsim_lines(doc: dict) -> list[str]:
    lines: list[str] = []
    js = doc.get("jsbsim")
    if js:
        lines += ["", f"Modes: seed against JSBSim's {js['model']}, fuel '{js['fuel']}' ({js['method']})"]
        rows = []
        for p in js["points"]:
            s, j, pu = p["seed"], p["jsbsim"], p["jsbsim_pulse"] or {}
            rows.append([fmt(p["altitude_m"], 5), fmt(p["mach"], 2), fmt(p["mass_kg"] / 1000, 4), fmt(p["static_margin"], 3),
                         fmt(s.get("sp_wn_radps"), 3), fmt(j["sp_wn_radps"], 3), fmt(s.get("sp_zeta"), 3), fmt(j["sp_zeta"], 3),
                         fmt(s.get("ph_period_s"), 4), fmt(j["ph_period_s"], 4), fmt(s.get("ph5_period_s"), 4),
                         fmt(j.get("ph5_period_s"), 4), fmt((pu.get("phugoid") or {}).get("period_s"), 4)])
        lines.append(table(["h (m)", "M", "m (t)", "m_s seed", "ω_sp seed", "ω_sp JSB", "ζ_sp seed", "ζ_sp JSB",
                            "T_ph seed", "T_ph JSB", "T_ph5 seed", "T_ph5 JSB", "T_ph pulse"], rows))
        if js["points"]:
            lines.append("JSBSim's static margin about its CG: "
                         + ", ".join(f"{p['jsbsim_static_margin']:.3f} at {p['altitude_m']:g} m" for p in js["points"][::2]))
        if js["weak_reference"]:
            lines.append(f"  note: {js['weak_reference']}")
        if js["failed"]:
            lines.append("  JSBSim could not trim at: " + ", ".join(f"{c['altitude_m']:g} m M {c['mach']:g}" for c in js["failed"]))
    return lines


def _approximation_lines(doc: dict, lines: list[str]) -> list[str]:
    s = doc["approximations"]["summary"]
    lines += ["", "Textbook approximations / exact (seed model, grid points inside the envelope): "
              f"Lanchester π√2 V/g vs A4 phugoid {s['lanchester_vs_a4']['median']:.3f}, vs A5 {s['lanchester_vs_a5']['median']:.3f}; "
              f"with the density gradient vs A5 {s['lanchester_density_vs_a5']['median']:.3f}; "
              f"two-state short period ω_n {s['sp_wn_2state']['median']:.4f}, ζ {s['sp_zeta_2state']['median']:.4f}"]
    return lines

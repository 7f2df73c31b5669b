"""``flightdyn aircraft``: the six aircraft of tables 1–3, a template for a file of one's own, and its check."""

from __future__ import annotations

import sys

from flightdyn.cli._common import add_command, fmt, print_json, table, typed
from flightdyn.model.registry import get_aircraft, list_aircraft, load_aircraft_file
from flightdyn.records import aircraft_record

_DESCRIPTION = """\
List the aircraft of tables 1-3 of the seed with their data (SI units), or work with an aircraft
file of your own: any command takes --aircraft FILE.toml (or .json) wherever it takes a name.

  --template [NAME]  prints a commented TOML file with every field, its unit, plausible range and
                     meaning (the seed's symbol and table), filled with NAME's values (default A320)
                     and named NAME-mod: redirect it to a file and edit it;
  --check FILE       reads FILE, checks every field and prints what the model derives from it
                     (aspect ratio, lift gradients, C_m_alpha per static margin, masses), or the
                     one-line error.

The schema is the one of the built-in data, src/flightdyn/model/data/airliners.toml (tables 1-3),
with optional real limits ([aircraft.limits]) and references (openap_type, jsbsim_model) as in
src/flightdyn/model/data/limits.toml. A file may not reuse a built-in aircraft's name."""

_EPILOG = """\
examples:
  flightdyn aircraft --json
  flightdyn aircraft --template > my-a320.toml
  flightdyn aircraft --template B737-800 > my-737.toml
  flightdyn aircraft --check my-a320.toml
  flightdyn report --aircraft my-a320.toml"""


def register(sub) -> None:
    """Add the ``aircraft`` sub-command."""
    p = add_command(sub, "aircraft", help="the six aircraft of the seed; --template / --check for a file of your own",
                    description=_DESCRIPTION, epilog=_EPILOG)
    what = p.add_mutually_exclusive_group()
    what.add_argument("--template", nargs="?", const="A320", default=None, metavar="NAME",
                      type=typed(get_aircraft, "aircraft"),
                      help="print a commented aircraft file filled with NAME's values (default A320)")
    what.add_argument("--check", metavar="FILE", help="check an aircraft file and print its derived quantities")
    p.add_argument("--json", action="store_true", help="print one JSON document")
    p.set_defaults(func=cmd_aircraft)


def cmd_aircraft(args) -> int:
    """``flightdyn aircraft``."""
    if args.template is not None:
        from flightdyn.model.aircraft_file import template

        text = template(args.template)
        if args.json:
            print_json({"template": text})
        else:
            sys.stdout.write(text)
        return 0
    if args.check is not None:
        return _check(args)
    fleet = list_aircraft()
    if args.json:
        print_json({"aircraft": [aircraft_record(a) for a in fleet]})
        return 0
    rows = [[a.name, a.full_name, a.team, a.engine, f"{a.max_thrust / 1000:.1f}", f"{a.aspect_ratio:g}",
             f"{a.tail_aspect_ratio:g}", f"{a.wing_area:g}", f"{a.tail_area:g}", f"{a.mean_chord:g}",
             f"{a.fuselage_length:g}", f"{a.mtow:g}", f"{a.owe:g}"] for a in fleet]
    print(table(["name", "aircraft", "team", "engine", "F0 (kN)", "λ", "λt", "S (m²)", "St (m²)", "c̄ (m)",
                 "Lfus (m)", "MTOW (kg)", "OWE (kg)"], rows))
    return 0


def _check(args) -> int:
    from flightdyn.model.aircraft_file import derived_quantities

    found = load_aircraft_file(args.check)
    docs = [{**aircraft_record(ac), "derived": derived_quantities(ac)} for ac in found]
    if args.json:
        print_json({"aircraft": docs})
        return 0
    for doc in docs:
        d = doc["derived"]
        print(f"{d['name']} ({d['full_name']}): a valid aircraft file ({d['source']})")
        rows = [["aspect ratio λ, λ_t", f"{fmt(d['aspect_ratio'], 4)}, {fmt(d['tail_aspect_ratio'], 4)}", "", "Table 2"],
                ["S_t / S", fmt(d["area_ratio"], 4), "", "Table 2"],
                ["C_Lwα, C_Ltα", f"{fmt(d['cl_w_alpha'], 5)}, {fmt(d['cl_t_alpha'], 5)}", "1/rad", "(61), (62)"],
                ["C_Lα", fmt(d["cl_alpha"], 5), "1/rad", "(64)"],
                ["tail arm l_t", fmt(d["tail_arm_m"], 5), "m", "(67)"],
                ["tail volume V_t", fmt(d["tail_volume"], 5), "", "(79)"],
                ["C_mδ", fmt(d["cm_dphr"], 5), "1/rad", "(80)"],
                ["C_mq", fmt(d["cm_q"], 5), "as in (80)", "(80): −V_t C_Ltα C_Ltq"]]
        rows += [[f"C_mα at m_s = {ms}", fmt(v, 5), "1/rad", "(77): −m_s C_Lwα"] for ms, v in d["cm_alpha"].items()]
        rows += [[f"mass at k_m = {km}", fmt(v, 7), "kg", "(8)"] for km, v in d["mass_kg"].items()]
        rows += [["I_yy at k_m = 0.5", fmt(d["inertia_kgm2"], 5), "kg m²", "(15)"],
                 ["OpenAP type", d["openap_type"] or "none (no drag and thrust comparison)", "", ""],
                 ["JSBSim model", d["jsbsim_model"] or "none (no modes comparison)", "", ""],
                 ["real limits not given", ", ".join(d["limits_missing"]) or "none", "", ""]]
        print(table(["quantity", "value", "unit", "seed"], rows))
    return 0

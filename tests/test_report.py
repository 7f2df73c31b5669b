"""The report builds for one aircraft, with the contract's summary keys; bad input is refused."""

import json
import re
import subprocess
import sys

import pytest

import flightdyn as fd

from flightdyn.model.aircraft_file import template
from flightdyn.report import build_report

from test_golden import differences, recorded


@pytest.mark.slow
def test_report_builds_with_contract(tmp_path):
    """The whole report, in French and with the SVG, of the A320 given as a user's file (its template,
    renamed A320X): the contract's keys, and every number of the A320's recorded report. Nothing below
    the edge looks a name up (issue 21), so the copy's report is the A320's but for the name: one
    report proves both (it was two, 35 s each)."""
    copy = tmp_path / "a320x.toml"
    copy.write_text(template(fd.get_aircraft("A320"), name="A320X"), encoding="utf-8")
    (path,) = build_report(fd.get_aircraft(str(copy)), tmp_path / "out", lang="fr", workers=2, svg=True)
    folder = path.parent
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["A320X"]  # nothing else left behind
    summary = json.loads((folder / "summary.json").read_text().replace("A320X", "A320"))
    # recorded before issue 11's restructuring; floats to 1e-12 relative since issue 12 (test_golden.differences)
    assert differences(summary, recorded("report_A320_summary.json")) == []
    assert {"max_lift_to_drag", "trim_counts", "chosen_trim", "phugoid", "feedback"} <= set(summary)
    assert [e["static_margin"] for e in summary["max_lift_to_drag"]] == [0.2, 1.0]
    assert set(summary["trim_counts"]) >= {"ok", "thrust-limited", "no-equilibrium"}
    assert sum(summary["trim_counts"].values()) == 160
    assert {"period_a4_s", "period_a5_s", "period_sim_s"} == set(summary["phugoid"])
    assert len(summary["feedback"]["K"]) == 4 and len(summary["feedback"]["closed_loop_eigenvalues"]) == 4
    assert set(summary["handling_counts"]) == {"a4", "a5"}
    for counts in summary["handling_counts"].values():
        assert set(counts) == {"level_1", "level_2", "level_3", "worse"} and sum(counts.values()) == summary["trim_counts"]["ok"]
    assert set(summary["feedback_failing_point"]) == {"altitude_m", "mach", "static_margin", "mass_coeff", "K",
                                                      "closed_loop_eigenvalues", "open_loop_level", "closed_loop_level"}
    assert summary["feedback_failing_point"]["closed_loop_level"] == 1 < summary["feedback_failing_point"]["open_loop_level"]
    assert set(summary["robustness"]) == {"single_gain_level_1_points", "scheduled_gain_level_1_points", "points"}
    assert summary["robustness"]["points"] == summary["trim_counts"]["ok"]
    chosen = summary["chosen_trim"]
    assert {"aircraft", "altitude_m", "mach", "va_mps", "status", "alpha_rad", "dphr_rad", "dth", "residual"} <= set(chosen)
    html = (folder / "index.html").read_text()
    assert 'lang="fr"' in html and "Séance 3" in html
    for key in ("s1q1", "s1q6", "s1q7", "s2q1", "s2q5", "s3q1", "s3q5a", "s3q5b", "s3q5c", "s3q6", "t1", "t3", "t4", "t5"):
        assert (folder / "figures" / f"{key}.png").stat().st_size > 10000
        assert (folder / "figures" / f"{key}.svg").read_text().startswith("<?xml")
        assert f'href="figures/{key}.svg"' in html and f'id="{key}"' in html
    assert any((folder / "data").glob("*.csv")) and any((folder / "data").glob("*.nc"))
    for table in (folder / "data").glob("*.csv"):  # each table has its CSVW metadata beside it
        meta = json.loads(table.with_name(table.name + "-metadata.json").read_text(encoding="utf-8"))
        assert meta["url"] == table.name
        assert [c["titles"] for c in meta["tableSchema"]["columns"]] == table.read_text().splitlines()[0].split(",")
    assert "e+0" not in html  # numbers such as 10000 are never printed as 1e+04


@pytest.mark.slow
def test_fleet_report_shares_the_common_turn_studies(tmp_path):
    """In a fleet, the turn studies that do not depend on the aircraft are drawn once and copied: an
    aircraft's folder is byte for byte the one it gets alone."""
    build_report([fd.get_aircraft("A319"), fd.get_aircraft("B737-800")], tmp_path / "fleet", lang="fr",
                 sections=["turn"], workers=2)
    build_report(fd.get_aircraft("B737-800"), tmp_path / "alone", lang="fr", sections=["turn"], workers=2)
    assert sorted(p.name for p in (tmp_path / "fleet").iterdir()) == ["A319", "B737-800"]  # no scratch left

    def files(folder):
        return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}

    fleet, alone = files(tmp_path / "fleet" / "B737-800"), files(tmp_path / "alone" / "B737-800")
    assert sorted(fleet) == sorted(alone) and fleet == alone
    a319 = files(tmp_path / "fleet" / "A319")
    assert {f"figures/t{i}.png" for i in range(1, 6)} <= set(a319)
    assert all(a319[f"figures/t{i}.png"] == fleet[f"figures/t{i}.png"] for i in (1, 2, 4, 5))
    assert a319["figures/t3.png"] != fleet["figures/t3.png"]  # the aircraft's own turn limits


def test_a_fleets_section_without_equilibrium_is_its_text_alone():
    """The common part is added to a split section, except when the aircraft's part says it has no
    equilibrium: that text stands alone, as when the whole section is built for the aircraft alone."""
    from flightdyn.report import _with_common

    common = (["<t1>", "<t2>"], {"t1": {"a": 1}, "t2": {}})
    assert _with_common(common, (["<t3>"], {"t3": {"b": 2}})) == (["<t1>", "<t2>", "<t3>"],
                                                                  {"t1": {"a": 1}, "t2": {}, "t3": {"b": 2}})
    none = (["<no equilibrium>"], {"turn-none": {"no_equilibrium": True}})
    assert _with_common(common, none) == none


def test_report_writes_png_only_by_default(tmp_path, capsys):
    """The page shows the PNG; the SVG only with ``--svg`` (the contract test above writes and links it).
    The command says what it made in words (« 1 report in 4.2 s », never « report(s) »)."""
    from flightdyn.cli import main

    assert main(["report", "--sections", "session1", "--workers", "1", "--quiet", "--out", str(tmp_path)]) == 0
    assert re.fullmatch(r"1 report in \d+\.\d s\n", capsys.readouterr().err)
    figures = sorted(p.name for p in (tmp_path / "A320" / "figures").iterdir())
    html = (tmp_path / "A320" / "index.html").read_text()
    assert figures and all(n.endswith(".png") and f'src="figures/{n}"' in html for n in figures)
    assert ".svg" not in html


def test_report_svg_flag_reaches_the_builder(monkeypatch, tmp_path):
    import flightdyn.report

    seen = []
    monkeypatch.setattr(flightdyn.report, "build_report", lambda *a, **k: seen.append(k["svg"]) or [])
    from flightdyn.cli import main

    assert main(["report", "--svg", "--quiet", "--out", str(tmp_path)]) == 0
    assert main(["report", "--quiet", "--out", str(tmp_path)]) == 0
    assert seen == [True, False]


def test_report_cli_bad_input(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "flightdyn", "report", "--aircraft", "A350", "--out", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "A350" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    proc = subprocess.run([sys.executable, "-m", "flightdyn", "report", "--lang", "de", "--out", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "de" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_every_section_has_a_builder():
    """The report builds every section it lists (no section is skipped for want of its builder)."""
    from flightdyn import report

    assert list(report._builders()) == list(report.SECTIONS)


def test_a_data_file_keeps_identifiers_and_carries_the_words(tmp_path):
    """Issue 24, item 3: the CSV's header is the data's identifiers; its CSVW metadata gives each column's
    words in every language (the catalogue's ``columns.*``); a NetCDF variable carries them as attributes."""
    import xarray as xr

    from flightdyn.i18n import column
    from flightdyn.studies.session1 import q1_max_thrust
    from flightdyn.studies.turns import rate_one_table
    from flightdyn.report.data import write_data

    study = rate_one_table()
    assert write_data(study, tmp_path) == "t4.csv"
    header = (tmp_path / "t4.csv").read_text().splitlines()[0].split(",")
    assert header == ["speed_kt", "bank_seed_deg", "bank_rule_deg", "bank_exact_deg", "radius_seed_nm",
                      "radius_rule_nm", "radius_exact_nm"]
    meta = json.loads((tmp_path / "t4.csv-metadata.json").read_text(encoding="utf-8"))
    assert meta["@context"] == "http://www.w3.org/ns/csvw" and meta["url"] == "t4.csv"
    by_name = {c["titles"]: c for c in meta["tableSchema"]["columns"]}
    assert by_name["bank_exact_deg"]["rdfs:label"] == {"en": "exact bank (deg)", "fr": "inclinaison exacte (deg)"}
    assert all(c["datatype"] == "number" for c in by_name.values())
    assert write_data(q1_max_thrust(fd.get_aircraft("A320")), tmp_path) == "s1q1.nc"
    with xr.open_dataset(tmp_path / "s1q1.nc") as ds:
        assert ds["altitude"].attrs["label_fr"] == column("altitude", "fr") == "altitude"
        assert ds["mach"].attrs["label_en"] == "Mach number" and ds["mach"].attrs["label_fr"] == "nombre de Mach"
        assert ds["max_thrust"].attrs["label_fr"] == "poussée maximale F_max (N)" and ds["max_thrust"].attrs["units"] == "N"

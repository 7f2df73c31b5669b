"""The report builds for one aircraft, with the contract's summary keys; bad input is refused."""

import json
import subprocess
import sys

import pytest

import flightdyn as fd

from flightdyn.report import build_report

from test_golden import differences, recorded


@pytest.mark.slow
def test_report_builds_with_contract(tmp_path):
    (path,) = build_report(fd.get_aircraft("A320"), tmp_path, lang="fr", workers=2, svg=True)
    folder = path.parent
    assert sorted(p.name for p in tmp_path.iterdir()) == ["A320"]  # nothing else left behind
    summary = json.loads((folder / "summary.json").read_text())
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
    assert "e+0" not in html  # numbers such as 10000 are never printed as 1e+04


def test_report_writes_svg_only_when_asked(tmp_path):
    """PNG only by default (the page shows the PNG); ``--svg`` adds the vector figures and their links."""
    for flags, folder in (([], tmp_path / "png"), (["--svg"], tmp_path / "svg")):
        proc = subprocess.run([sys.executable, "-m", "flightdyn", "report", "--sections", "envelope", "--quiet",
                               "--out", str(folder), *flags], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
        figures = sorted(p.name for p in (folder / "A320" / "figures").iterdir())
        html = (folder / "A320" / "index.html").read_text()
        pngs = [n for n in figures if n.endswith(".png")]
        assert pngs and all(f'src="figures/{n}"' in html for n in pngs)
        if flags:
            assert figures == sorted(pngs + [n[:-4] + ".svg" for n in pngs]) and html.count('.svg">SVG</a>') == len(pngs)
        else:
            assert figures == pngs and ".svg" not in html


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

    assert list(report._builders()) == [name for *_, name in report.SECTIONS]

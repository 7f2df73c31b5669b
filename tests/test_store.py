"""Kept studies (flightdyn.studies.store): a deck after the report reads the report's results; a change
of the sources, of the aircraft or a damaged file means computing again; nothing fails a command; the
web explorer never reads them."""

from __future__ import annotations

import dataclasses

import pytest

import flightdyn as fd
from flightdyn.studies import session1, store


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv(store.ENV_DIR, str(tmp_path / "cache"))
    return tmp_path / "cache" / "studies"


def _same(a, b) -> bool:
    """Two results equal in every value (numbers, findings, data)."""
    from flightdyn.core.jsonable import to_jsonable_tree

    if to_jsonable_tree(a.numbers) != to_jsonable_tree(b.numbers) or a.findings != b.findings or a.title != b.title:
        return False
    return a.data is None and b.data is None or a.data.equals(b.data)


def test_the_reports_studies_are_read_back_by_a_deck(cache, tmp_path, monkeypatch):
    from flightdyn.report import _build_section
    from flightdyn.slides import facts as slide_facts

    ac = fd.get_aircraft("A320")
    work = tmp_path / "work"
    (work / "figures").mkdir(parents=True)
    (work / "data").mkdir()
    _build_section("session1", ac, work, "en", keep_for=(ac,))
    kept = sorted(p.name for p in cache.iterdir())
    assert len(kept) == 7  # s1q1 ... s1q7, one file each
    computed = session1.q1_max_thrust(ac)
    read = store.load(ac, "s1q1")
    assert read is not None and _same(read, computed)
    assert read.plotter is computed.plotter  # a function of flightdyn.plotting, kept by name: the kept study draws
    assert read.plot().axes[0].get_xlabel() == computed.plot().axes[0].get_xlabel() == "Mach number"

    # facts() reads them: a question function that would run fails the test
    slide_facts.facts.cache_clear()
    real = slide_facts._functions()
    monkeypatch.setattr(slide_facts, "_functions", lambda: {k: (f if not k.startswith("s1") else _refuse)
                                                            for k, f in real.items()})
    found = slide_facts.facts(ac, ("s1q1", "s1q2", "s2q4"), keep=True)
    assert _same(found.studies["s1q2"], session1.q2_lift(ac))
    assert store.load(ac, "s2q4") is not None  # what it ran, it kept
    slide_facts.facts.cache_clear()


def _refuse(_aircraft):
    raise AssertionError("this study was kept: it must not run again")


def test_other_sources_another_aircraft_or_a_damaged_file_compute_again(cache, monkeypatch):
    ac = fd.get_aircraft("A320")
    study = session1.q2_lift(ac)
    assert store.save(ac, study)
    assert store.load(ac, "s1q2") is not None
    other = dataclasses.replace(ac, wing_area=ac.wing_area * 1.01)  # the same name, another aircraft
    assert store.load(other, "s1q2") is None and store.load(ac, "s1q2", variant="point=x") is None
    path = store.entry_path(ac, "s1q2")
    path.write_bytes(path.read_bytes()[:100])  # cut short (a crash while writing cannot do it: the rename is atomic)
    assert store.load(ac, "s1q2") is None
    assert store.fetch(ac, "s1q2", lambda: study) is study and store.load(ac, "s1q2") is not None

    monkeypatch.setattr(store, "stamp", lambda: "f" * 64)  # an edited flightdyn: the old entries are removed
    monkeypatch.setattr(store, "_PRUNED", set())
    assert store.load(ac, "s1q2") is None
    assert store.save(ac, study) and [p.name[:24] for p in cache.iterdir()] == ["f" * 24]


def test_the_stamp_follows_every_source_file(tmp_path, monkeypatch):
    before = store.stamp()
    store.stamp.cache_clear()
    try:
        assert store.stamp() == before  # deterministic
        source = tmp_path / "flightdyn"
        monkeypatch.setattr(store, "__file__", str(source / "studies" / "store.py"))
        (source / "studies").mkdir(parents=True)
        (source / "model.py").write_text("x = 1\n")
        store.stamp.cache_clear()
        one = store.stamp()
        (source / "model.py").write_text("x = 2\n")
        store.stamp.cache_clear()
        assert store.stamp() != one
    finally:
        store.stamp.cache_clear()


def test_a_folder_that_cannot_be_written_fails_nothing(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv(store.ENV_DIR, str(blocker))
    ac = fd.get_aircraft("A320")
    study = session1.q2_lift(ac)
    assert store.save(ac, study) is False and store.load(ac, "s1q2") is None
    assert store.fetch(ac, "s1q2", lambda: study) is study


@pytest.mark.slow
def test_the_web_deck_reads_and_keeps_no_study(cache, monkeypatch):
    """The explorer reads no file (issue 22): its deck runs the studies, whatever is kept."""
    from flightdyn.slides import deck_file
    from flightdyn.slides import facts as slide_facts

    slide_facts.facts.cache_clear()
    slide_facts.margin_facts.cache_clear()
    monkeypatch.setattr(store, "load", _refuse)
    monkeypatch.setattr(store, "save", _refuse)
    name, media, blob = deck_file(fd.get_aircraft("A319"), "static-margin", "en", "pptx")
    assert name == "A319-static-margin.pptx" and blob[:2] == b"PK" and not cache.exists()
    slide_facts.facts.cache_clear()
    slide_facts.margin_facts.cache_clear()

"""Shared fixtures: the six aircraft, ids for parametrised tests, the web explorer's test client."""

from __future__ import annotations

import pytest

import flightdyn as fd

AIRCRAFT_NAMES = ["A320", "B737-800", "A319", "A321", "B737-700", "B737-300"]

#: Tests that share a costly per-worker cache run on one xdist worker (``--dist loadgroup``, pyproject's
#: addopts), so that it is built once rather than once per worker: the A320's report studies (the
#: :func:`a320_report_sections` fixture), and the decks of ``test_slides.py`` with their figures drawn (the
#: recorded texts of ``test_texts_golden.py`` render the same decks, from the same cached studies).
XDIST_GROUPS = {"a320_report_sections": "a320-report-studies"}
XDIST_MODULE_GROUPS = {"test_slides.py": "a320-decks", "test_texts_golden.py": "a320-decks"}


def pytest_collection_modifyitems(config, items):
    """Put each test in the xdist group of the shared cache it reads (:data:`XDIST_GROUPS`, by fixture, first)."""
    for item in items:
        group = next((g for name, g in XDIST_GROUPS.items() if name in getattr(item, "fixturenames", ())),
                     XDIST_MODULE_GROUPS.get(item.path.name))
        if group is not None:
            item.add_marker(pytest.mark.xdist_group(group))


@pytest.fixture(scope="session", autouse=True)
def study_cache(tmp_path_factory):
    """The kept studies of the commands run by the tests (``flightdyn report`` and ``slides`` keep them) go
    to one folder of this test session, shared by the xdist workers, never to the user's cache."""
    import os

    from flightdyn.studies.store import ENV_DIR

    folder = tmp_path_factory.getbasetemp().parent / "flightdyn-cache"
    os.environ[ENV_DIR] = str(folder)
    return folder


@pytest.fixture(params=AIRCRAFT_NAMES, ids=AIRCRAFT_NAMES)
def aircraft(request):
    return fd.get_aircraft(request.param)


@pytest.fixture(scope="session")
def seed_grid():
    return fd.trim_grid("all")


@pytest.fixture(scope="session")
def a320_report_sections():
    """The A320's studies of the report's sections 1-3, the turns and the envelope, by section (computed
    once per worker: the figure-geometry, the language and the pseudo-locale checks read the same ones;
    their texts are written when read, in whichever catalogues exist then)."""
    from flightdyn.report import _builders

    builders = _builders()
    return {section: builders[section](fd.get_aircraft("A320"))
            for section in ("session1", "session2", "session3", "turn", "envelope")}


@pytest.fixture(scope="session")
def a320_report_studies(a320_report_sections):
    """:func:`a320_report_sections`, one list."""
    return [study for studies in a320_report_sections.values() for study in studies]


@pytest.fixture(scope="module")
def client(request):
    """A started test client of the web explorer, one per test module.

    The module sets ``WEB_HEAVY_WORKERS`` (0: the heavy routes in server threads; 1: one worker
    process, as served) or leaves it out for the application's default.
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from fastapi.testclient import TestClient

    from flightdyn.web import create_app

    with TestClient(create_app(heavy_workers=getattr(request.module, "WEB_HEAVY_WORKERS", None))) as c:
        yield c


@pytest.fixture(scope="session")
def small_monte_carlo():
    """A Monte-Carlo study of 3 runs, 5 s, open loop (the writers of its files are what tests use it for)."""
    from flightdyn.simulation.montecarlo import monte_carlo

    import flightdyn as fd

    return monte_carlo(fd.get_aircraft("A320"), altitude=8000, mach=0.7, n_runs=3, seed=1, feedback="off", duration=5.0)

"""Guided exercises (issue 27, item 7): the shipped file's exercises, their answers computed live, a bad file refused
in one line, and the page opening ``?exercise=NAME``, revealing the answer and moving to the next step."""

from __future__ import annotations

import math
import subprocess
import sys

import pytest

import flightdyn as fd
from flightdyn.core.errors import InputError
from flightdyn.i18n import languages, locale
from flightdyn.web.exercises import api_exercise, api_exercises, load_exercises, packaged_exercises, parse_exercises


def test_the_shipped_exercises_cover_the_three_sessions_and_the_turn():
    sessions = {e.session for e in packaged_exercises()}
    assert {1, 2, 3, "turn"} <= sessions
    listed = api_exercises({})["exercises"]
    assert [e["name"] for e in listed] == [e.name for e in packaged_exercises()]
    for exercise in packaged_exercises():
        for k in range(1, len(exercise.steps) + 1):
            doc = api_exercise({"name": exercise.name, "step": str(k)})
            for lang in languages():
                for text in (doc["question"][lang], doc["answer"][lang]):
                    assert "{" not in text and "–" not in text and text.strip(), (exercise.name, k, lang, text)


def test_an_answer_is_the_librarys_number_in_the_pages_language():
    doc = api_exercise({"name": "lanchester", "step": "2"})  # step 2 keeps step 1's point but Mach 0.5
    assert doc["point"] == {"aircraft": "A320", "altitude": "8000", "mach": "0.5", "static_margin": "0.2", "mass_coeff": "0.5"}
    tr = fd.trim(fd.get_aircraft("A320"), altitude=8000.0, mach=0.5, static_margin=0.2, mass_coeff=0.5)
    md = fd.modes(fd.linearize(tr))
    lanchester = math.pi * math.sqrt(2.0) * tr.va / 9.80665  # T = π√2 V/g, by hand
    for lang in languages():
        loc = locale(lang)
        answer = doc["answer"][lang]
        assert loc.number(float(md.phugoid.period), 1) + "\u00a0s" in answer  # no line break before the unit
        assert loc.number(lanchester, 1) + "\u00a0s" in answer
    assert "69,8\u00a0s" in doc["answer"]["fr"] and "69.8\u00a0s" in doc["answer"]["en"]
    turn = api_exercise({"name": "rate-one-turn", "step": "1"})
    bank = fd.level_turn_aviation(speed_kt=180, rate_deg_per_min=180).record()["bank_deg"]
    assert f"φ =\u00a0{bank:.1f}°" in turn["answer"]["en"] and turn["tab"] == "turn"


@pytest.mark.parametrize("raw, message", [
    ({"name": "nope"}, "exercise = 'nope' is not allowed: use one of trim-and-margin"),
    ({"name": "lanchester", "step": "9"}, "step = '9' is not allowed: exercise 'lanchester' has steps 1 to 2"),
])
def test_a_bad_request_names_the_value(raw, message):
    with pytest.raises(InputError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        api_exercise(raw)


@pytest.mark.parametrize("change, message", [
    (lambda e: e["step"][0].update(compute="fly"), "compute = 'fly' is not allowed: use one of trim, modes, handling, turn"),
    (lambda e: e["step"][0]["answer"].update(en="ζ = {zeta_sp:.2f}"), "zeta_sp is not a value of compute = 'trim'"),
    (lambda e: e["step"][0]["point"].update(speed="250kt"), "point may set aircraft, altitude"),
    (lambda e: e["title"].pop("fr"), "title: give one text per language"),
])
def test_a_bad_exercise_file_is_refused_in_one_line(change, message):
    doc = {"exercise": [{"name": "mine", "session": 1, "title": {"en": "Mine", "fr": "À moi"},
                         "step": [{"point": {"altitude": "8000"}, "compute": "trim",
                                   "question": {"en": "Q", "fr": "Q"}, "answer": {"en": "{dphr_deg:.1f}", "fr": "{dphr_deg:.1f}"}}]}]}
    assert parse_exercises(doc, "mine.toml")[0].name == "mine"
    change(doc["exercise"][0])
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")) as info:
        parse_exercises(doc, "mine.toml")
    assert "\n" not in str(info.value) and "mine.toml" in str(info.value)


def test_an_instructors_file_is_read_by_the_command_line(tmp_path):
    good = tmp_path / "mine.toml"
    good.write_text('[[exercise]]\nname = "mine"\nsession = 2\ntitle.en = "Mine"\ntitle.fr = "À moi"\n'
                    '[[exercise.step]]\npoint = { altitude = "3000" }\ncompute = "trim"\n'
                    'question.en = "Q"\nquestion.fr = "Q"\nanswer.en = "{alpha_deg:.2f}"\nanswer.fr = "{alpha_deg:.2f}"\n',
                    encoding="utf-8")
    assert [e.name for e in load_exercises(good)] == ["mine"]
    bad = tmp_path / "bad.toml"
    bad.write_text("[[exercise]\n", encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "flightdyn", "serve", "--exercises", str(bad), "--port", "0"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "is not TOML" in proc.stderr and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) <= 2  # argparse's usage line and the one-line error


@pytest.mark.slow
def test_the_page_opens_an_exercise_reveals_and_moves_on():
    import test_web_browser as wb

    if not wb.CHROMIUM.exists():
        wb._unavailable(f"{wb.CHROMIUM} is missing")
    from playwright.sync_api import sync_playwright

    with wb.serving() as base, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(wb.CHROMIUM), args=wb.CHROMIUM_FLAGS)
        page = browser.new_page(viewport={"width": 1440, "height": 1000})
        try:
            wb.open_view(page, base, exercise="lanchester", lang="fr")
            page.wait_for_selector("#ex-question:not(:empty)", timeout=wb.TIMEOUT_MS)
            assert page.is_visible("#exercise-card") and not page.is_visible("#ex-answer")
            assert "Lanchester" in page.inner_text("#ex-question") and "étape 1 sur 2" in page.inner_text("#ex-step")
            page.click("#ex-reveal")
            assert page.is_visible("#ex-answer") and "115,0\u00a0s" in page.inner_text("#ex-answer")
            page.click("#ex-next")
            wb.wait_value(page, "#trim-mach", 0.5)  # the step's point applied to the side panel
            assert wb.query(page)["step"] == "2" and wb.query(page)["exercise"] == "lanchester"
            assert page.input_value("#mach-text") == "0,5" and not page.is_visible("#ex-answer")
            page.select_option("#lang", "en")
            assert "step 2 of 2" in page.inner_text("#ex-step") and "Lanchester" in page.inner_text("#ex-question")
            # a step the exercise lacks is said in the page's language, from the error's code and values
            wb.open_view(page, base, exercise="lanchester", step="9", lang="fr")
            page.wait_for_selector("#ex-error:not(:empty)", timeout=wb.TIMEOUT_MS)
            assert "les étapes 1 à 2 : il n'y a pas d'étape « 9 »" in page.inner_text("#ex-error").replace("\u00a0", " ")
        finally:
            browser.close()

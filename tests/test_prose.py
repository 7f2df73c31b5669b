"""The texts kept out of the code (``slides/texts.toml``, ``studies/texts.toml``) and the one
function that fills them (:mod:`flightdyn.studies.prose`).

The placeholder sets are read here with a regular expression, not with the module's own parser;
that every text is used is checked in ``tests/test_texts_golden.py``, which renders them all.
"""

from __future__ import annotations

import ast
import re
import tomllib
from pathlib import Path

import pytest

from flightdyn.studies import prose
from flightdyn.studies.prose import TemplateError, fill, templates

SRC = Path(__file__).resolve().parents[1] / "src" / "flightdyn"
FILES = {"flightdyn.slides": SRC / "slides" / "texts.toml", "flightdyn.studies": SRC / "studies" / "texts.toml"}
#: Functions whose first argument (``text_slide``: second; ``listed``: also ``empty``) is a text id.
FILLERS = {"say", "both", "texts", "listed", "text_slide", "fill"}


def _entries(path: Path):
    """(dotted id, {"en", "fr"}) of a texts file, read on their own."""
    def walk(table, prefix):
        for key, value in table.items():
            here = f"{prefix}.{key}" if prefix else key
            if "en" in value or "fr" in value:
                yield here, value
            else:
                yield from walk(value, here)
    return list(walk(tomllib.loads(path.read_text(encoding="utf-8")), ""))


def _names(template: str) -> set[str]:
    bare = template.replace("{{", "").replace("}}", "")
    return set(re.findall(r"\{([A-Za-z_]\w*)(?::[^{}]*)?\}", bare))


@pytest.mark.parametrize("package", FILES, ids=list(FILES))
def test_every_text_has_english_and_french_naming_the_same_placeholders(package):
    entries = _entries(FILES[package])
    assert len(entries) > 10
    for text_id, entry in entries:
        assert set(entry) == {"en", "fr"}, text_id
        assert entry["en"].strip() and entry["fr"].strip(), text_id
        assert _names(entry["en"]) == _names(entry["fr"]), text_id
    assert {text_id for text_id, _ in entries} == set(templates(package))


def _literals(node):
    """The string constants an argument may evaluate to (through ``a if c else b``), not f-string fragments."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        yield node.value
    elif isinstance(node, ast.IfExp):
        yield from _literals(node.body)
        yield from _literals(node.orelse)


def _ids_in_sources() -> dict[str, set[str]]:
    """{package: ids named as string literals in the first argument of a filler, anywhere in its code}."""
    found = {package: set() for package in FILES}
    for path in (SRC / "slides").glob("*.py"), (SRC / "studies").glob("*.py"):
        for file in path:
            for node in ast.walk(ast.parse(file.read_text(encoding="utf-8"))):
                if isinstance(node, ast.Call) and getattr(node.func, "id", None) in FILLERS and node.args:
                    first = node.args[1] if node.func.id == "text_slide" else node.args[0]
                    named = set(_literals(first)) | {v for k in node.keywords if k.arg == "empty" for v in _literals(k.value)}
                    found["flightdyn.studies" if file.parent.name == "studies" else "flightdyn.slides"] |= named
    return found


def test_every_id_the_code_names_is_in_its_file():
    named = _ids_in_sources()
    assert len(named["flightdyn.slides"]) > 100 and len(named["flightdyn.studies"]) > 10
    for package, ids in named.items():
        have = set(templates(package))
        prefixes = {i.rsplit(".", 1)[0] for i in have} | {i.rsplit(".bullets.", 1)[0] for i in have}
        missing = {i for i in ids if i not in have and i not in prefixes}
        assert not missing, (package, sorted(missing))


def test_fill_formats_values_specs_and_french_articles():
    values = dict(a=0.25, name="A320", other="B737-800")
    template = {"en": "{a:.1f} for the {name}", "fr": "{a:.1f} pour {name:le}, {other:Le}, {other:du}, {name:du}"}
    assert prose._FORMATTERS["en"].vformat(template["en"], (), values) == "0.2 for the A320"  # 0.25 rounds half to even
    assert prose._FORMATTERS["fr"].vformat(template["fr"], (), values) == "0,2 pour l'A320, Le B737-800, du B737-800, de l'A320"


def test_unknown_id_and_missing_value_are_clear_errors():
    with pytest.raises(TemplateError, match=r"no text \[slides\.nothing\] in flightdyn\.slides/texts\.toml"):
        fill("flightdyn.slides", "slides.nothing", "en")
    some = next(i for i, e in templates("flightdyn.slides").items() if _names(e["en"]))
    with pytest.raises(TemplateError, match=rf"text \[{re.escape(some)}\] needs the values"):
        fill("flightdyn.slides", some, "fr")
    with pytest.raises(ValueError):
        fill("flightdyn.slides", some, "de")


def _package(tmp_path, monkeypatch, name: str, toml: str) -> str:
    root = tmp_path / name
    root.mkdir()
    (root / "__init__.py").write_text("")
    (root / "texts.toml").write_text(toml, encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    return name


@pytest.mark.parametrize("toml, message", [
    ('[a.b]\nen = "{x} and {y}"\nfr = "{x}"\n', r"\[a\.b\]: the placeholders differ, English only \['y'\], French only \[\]"),
    ('[a.b]\nen = "text"\n', r"\[a\.b\]: give exactly 'en' and 'fr' strings"),
    ('[a.b]\nen = "{p.q}"\nfr = "{p.q}"\n', r"placeholder \{p\.q\}.*use a plain name"),
    ('[a]\nb = "loose"\n', r"a\.b: a text is a table"),
], ids=["placeholders-differ", "french-missing", "attribute", "not-a-table"])
def test_a_bad_file_is_refused_with_its_id(tmp_path, monkeypatch, toml, message):
    package = _package(tmp_path, monkeypatch, f"prose_case_{abs(hash(toml))}", toml)
    with pytest.raises(TemplateError, match=message):
        templates(package)


def test_both_texts_and_listed_take_per_language_values(tmp_path, monkeypatch):
    package = _package(tmp_path, monkeypatch, "prose_case_lists",
                       '[row]\nen = "{w} at M {m:g}"\nfr = "{w} à M {m:g}"\n[none]\nen = "nothing"\nfr = "rien"\n')
    monkeypatch.setattr(prose, "say", lambda text_id, lang, /, **values: fill(package, text_id, lang, **values))
    rows = [{"w": {"en": "grows", "fr": "augmente"}, "m": 0.4}, {"w": {"en": "falls", "fr": "diminue"}, "m": 0.8}]
    assert prose.listed("row", rows) == {"en": "grows at M 0.4, falls at M 0.8", "fr": "augmente à M 0,4, diminue à M 0,8"}
    assert prose.listed("row", [], empty="none") == {"en": "nothing", "fr": "rien"}
    assert prose.both("row", w="x", m=1.5) == ("x at M 1.5", "x à M 1,5")

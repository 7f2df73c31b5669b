"""The documentation site: every public name is in the API reference, every seed equation is on
*The model* and citations become links.

The API test reads the Sphinx inventory (objects.inv) of ``docs/_build/html`` when that build is
newer than every source it documents (``.ci/run`` builds the site just before the tests); otherwise
it builds the site itself into a temporary folder, without running the gallery.
"""

import ast
import importlib
import inspect
import re
import runpy
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import flightdyn as fd

pytest.importorskip("sphinx_gallery", reason="the docs extra is not installed: pip install -e '.[docs]'")

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(DOCS / "_ext"))
import flightdyn_docs  # noqa: E402

GENERATED = ("_build", "api", "tutorials", "howto")


def api_modules() -> list[str]:
    return runpy.run_path(str(DOCS / "conf.py"))["flightdyn_api_modules"]


def _newest_source() -> float:
    files = [p for p in (ROOT / "src" / "flightdyn").rglob("*.py")]
    files += [p for p in DOCS.rglob("*") if p.is_file() and p.relative_to(DOCS).parts[0] not in GENERATED
              and "__pycache__" not in p.parts and p.name != "sg_execution_times.rst"]
    return max(p.stat().st_mtime for p in files)


@pytest.fixture(scope="module")
def inventory(tmp_path_factory):
    from sphinx.util.inventory import InventoryFile

    built = DOCS / "_build" / "html" / "objects.inv"
    if not built.exists() or built.stat().st_mtime < _newest_source():
        # A copy of docs/ (the build writes generated pages into its source folder), gallery not run.
        out = tmp_path_factory.mktemp("site")
        shutil.copytree(DOCS, out / "docs", ignore=shutil.ignore_patterns(*GENERATED, "__pycache__"))
        shutil.copy(ROOT / "BENCHMARKS.md", out / "BENCHMARKS.md")
        subprocess.run([sys.executable, "-m", "sphinx", "-W", "-q", "-D", "plot_gallery=0", "-d", str(out / "doctrees"),
                        str(out / "docs"), str(out / "html")], check=True, cwd=out)
        built = out / "html" / "objects.inv"
    with open(built, "rb") as f:
        inv = InventoryFile.load(f, "", lambda base, uri: uri)
    return {name for entries in inv.values() for name in entries}


def public_names(module_name: str) -> list[str]:
    """``__all__`` if the module has one; otherwise the functions and classes defined in the module
    and its top-level assigned constants."""
    module = importlib.import_module(f"flightdyn.{module_name}")
    if hasattr(module, "__all__"):
        return sorted(module.__all__)
    names = [n for n, obj in vars(module).items() if not n.startswith("_")
             and (inspect.isfunction(obj) or inspect.isclass(obj)) and obj.__module__ == module.__name__]
    tree = ast.parse(Path(module.__file__).read_text())
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) else []
        names += [t.id for t in targets if isinstance(t, ast.Name) and not t.id.startswith("_")]
    return sorted(set(names))


@pytest.mark.slow
def test_every_top_level_name_is_in_the_api_reference(inventory):
    missing = [n for n in fd.__all__ if f"{flightdyn_docs.defining_module(n)}.{n}" not in inventory]
    assert not missing


@pytest.mark.slow
@pytest.mark.parametrize("module_name", api_modules())
def test_every_public_name_of_a_module_is_in_the_api_reference(inventory, module_name):
    assert f"flightdyn.{module_name}" in inventory
    missing = [n for n in public_names(module_name) if f"flightdyn.{module_name}.{n}" not in inventory]
    assert not missing, f"flightdyn.{module_name}: {missing}"


def test_the_readme_layout_names_every_module():
    """Each module of the package (the API reference lists them all) is named in the README's layout,
    under its package's line, and each name there is a module."""
    layout = re.search(r"## Layout\n\n.*?```\n(.*?)```", (ROOT / "README.md").read_text(), re.S).group(1)
    lines, package = {}, ""
    for line in layout.splitlines()[1:]:
        head = re.match(r"  (\w+)/", line)
        package = head.group(1) if head else (package if line.startswith("     ") else "")
        if head:
            lines.setdefault(package, line)
        for name in re.findall(r"\b(\w+)\.py\b", line):
            lines.setdefault(f"{package}.{name}".strip("."), line)
    named = {m.removesuffix(".__init__") for m in lines}
    modules = set(api_modules())
    assert not named - modules, sorted(named - modules)
    assert not modules - named, sorted(modules - named)


def test_the_model_page_has_every_seed_equation_once():
    text = (DOCS / "model.rst").read_text()
    labels = [int(n) for n in re.findall(r"^\.\. _eq-(\d+):$", text, re.M)]
    tags = [int(n) for n in re.findall(r"\\tag\{(\d+)\}", text)]
    assert labels == list(range(1, 81)) and tags == list(range(1, 81))
    assert text.count(".. seed-implemented::") == 80


def test_citations_become_links_and_ranges_expand():
    line = "C_L, eq. (59); ISA, eqs. (18)–(20), and (61)/(62)."
    assert flightdyn_docs.cited_numbers(line) == {59, 18, 19, 20}  # "(61)/(62)" has no "eq." before it
    assert flightdyn_docs.cited_numbers("eqs. (61)/(62): slope") == {61, 62}
    linked = flightdyn_docs.link_citations(line)
    assert ":seed-eq:`59`" in linked and ":seed-eq:`18`–:seed-eq:`20`" in linked
    assert flightdyn_docs.link_citations(">>> f()  # eq. (3)") == ">>> f()  # eq. (3)"
    assert flightdyn_docs.cited_numbers("eq. (99)") == set()  # the seed stops at (80)


def test_the_docstrings_cite_most_implemented_equations():
    """The model's equations (1)–(24), (59)–(80) are each cited by some docstring of the API modules,
    except the ones the seed only restates (9)–(14), (16), (17)."""
    cited = set()
    for name in api_modules():
        module = importlib.import_module(f"flightdyn.{name}")
        for obj in [module, *vars(module).values()]:
            doc = getattr(obj, "__doc__", None)
            if isinstance(doc, str) and getattr(obj, "__module__", module.__name__) == module.__name__:
                cited |= flightdyn_docs.cited_numbers(doc)
    restated = {1, 2, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 16, 17}
    expected = (set(range(1, 25)) | set(range(59, 81))) - restated
    assert not expected - cited, sorted(expected - cited)


def test_tutorials_one_per_session_and_turns():
    names = sorted(p.name for p in (DOCS / "tutorials_src").glob("*.py"))
    assert names == ["plot_1_session1.py", "plot_2_session2.py", "plot_3_session3.py", "plot_4_turns.py"]
    guides = sorted(p.stem for p in (DOCS / "howto_src").glob("*.py"))
    assert len(guides) == 5

"""The architecture holds: layers import only downward, the library draws nothing, pyflakes is clean,
no module is over 800 lines, and ``ARCHITECTURE.md`` names every package of the layers.

The contracts themselves are in ``pyproject.toml`` (``[tool.importlinter]``, ``[tool.ruff]``).
"""

import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "flightdyn"
MAX_LINES = 800


def _tool(name: str) -> str:
    path = Path(sys.executable).with_name(name)
    found = str(path) if path.exists() else shutil.which(name)
    if not found:
        pytest.fail(f"{name} is not installed: pip install -e '.[test]'")
    return found


def test_import_contracts_are_kept():
    proc = subprocess.run([_tool("lint-imports"), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert re.search(r"Contracts: (\d+) kept, 0 broken", proc.stdout)


def test_ruff_is_clean():
    proc = subprocess.run([_tool("ruff"), "check", "--no-cache", "src", "tests", "benchmarks", "docs"], cwd=ROOT,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]


def test_no_module_is_over_800_lines():
    long = {str(p.relative_to(SRC)): n for p in SRC.rglob("*.py") if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long


def test_every_layer_of_the_contract_is_a_package_named_in_architecture_md():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"][0]
    layers = [name.strip() for layer in config["layers"] for name in re.split(r"[|:]", layer)]
    text = (ROOT / "ARCHITECTURE.md").read_text()
    for dotted in layers:
        leaf = dotted.removeprefix("flightdyn.")
        assert (SRC / leaf).is_dir() or (SRC / f"{leaf}.py").is_file(), dotted
        assert f"`{leaf}" in text, f"ARCHITECTURE.md does not name {leaf}"
    top = {p.name for p in SRC.iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    top |= {p.stem for p in SRC.glob("*.py") if p.stem not in {"__init__", "__main__"}}
    assert top <= {d.removeprefix("flightdyn.") for d in layers}, "a top-level module is in no layer of the contract"


def test_the_public_namespace_holds_the_api_only():
    """``dir(flightdyn)`` lists the public API and the packages, nothing the module imports for itself
    (it listed ``importlib``; issue 24, item 5)."""
    import flightdyn as fd

    public = {n for n in dir(fd) if not n.startswith("_")}
    assert public == set(fd.__all__) | set(fd._PACKAGES)
    assert "importlib" not in public


FD_SLIDES_AFTER_IMPORT = """
import importlib, inspect, sys, types
import flightdyn.slides            # the package imported first, as a user's script may
import flightdyn.slides.builder    # and a module of it
import flightdyn as fd
package = importlib.import_module("flightdyn.slides")
print(inspect.isfunction(fd.slides), type(package) is types.ModuleType, fd.slides is package.slides,
      hasattr(package, "build_deck"))
"""


def test_fd_slides_is_a_function_and_its_package_a_plain_module():
    """``fd.slides(...)`` is the function :func:`flightdyn.slides.slides`, whatever was imported before; the
    package stays importable as ``flightdyn.slides`` and is an ordinary module (no class swapped to make it
    callable; issue 24, item 5)."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", FD_SLIDES_AFTER_IMPORT], capture_output=True, text=True, timeout=60)
    assert out.stdout.split() == ["True"] * 4, out.stderr


def test_no_module_imports_another_modules_private_name():
    """What one module takes from another is public in it (issue 24, item 5: 35 private names were
    imported across modules)."""
    import ast
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent / "src" / "flightdyn"
    found = [f"{path.relative_to(root)}: {alias.name} from {node.module}"
             for path in root.rglob("*.py") for node in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
             if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("flightdyn")
             for alias in node.names if alias.name.startswith("_") and not alias.name.startswith("__")]
    assert not found, found

"""Every public function and class of the library has a docstring, and the top-level API has examples
(in the spirit of python-control's docstring test)."""

import importlib
import inspect
import pkgutil

import pytest

import flightdyn as fd

MODULES = sorted(m.name for m in pkgutil.walk_packages(fd.__path__, "flightdyn.") if m.name != "flightdyn.__main__")


@pytest.mark.parametrize("name", MODULES)
def test_public_objects_have_docstrings(name):
    module = importlib.import_module(name)
    assert module.__doc__, name
    missing = [n for n, obj in vars(module).items()
               if not n.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
               and getattr(obj, "__module__", "") == module.__name__ and not inspect.getdoc(obj)]
    assert not missing, f"{name}: no docstring for {missing}"


@pytest.mark.parametrize("name", ["trim", "linearize", "modes", "trim_grid", "get_aircraft", "level_turn", "turn_limits"])
def test_top_level_api_has_an_example(name):
    doc = inspect.getdoc(getattr(fd, name))
    assert doc and ">>>" in doc, name

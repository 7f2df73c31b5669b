"""The first compile after an install says so on stderr, once (issue 23, item 6)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import numpy as np

import flightdyn as fd
from flightdyn.model import compiled

TINY = textwrap.dedent('''
    import numba

    @numba.njit(cache=True)
    def twice(x):
        return 2.0 * x
''')
CHECK = ("import tiny; from flightdyn.model import compiled; cold = compiled.cache_is_cold(tiny.twice); "
         "printed = compiled.announce_compile(tiny.twice, 'the tiny kernel', 1.0); tiny.twice(1.0); "
         "print(cold, printed, compiled.cache_is_cold(tiny.twice))")


def test_cold_cache_detected_then_warm(tmp_path):
    (tmp_path / "tiny.py").write_text(TINY)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache"), "PYTHONPATH": str(tmp_path)}
    runs = [subprocess.run([sys.executable, "-c", CHECK], env=env, cwd=tmp_path, capture_output=True, text=True,
                           check=True) for _ in range(2)]
    assert runs[0].stdout.split() == ["True", "True", "False"]  # cold: announced, compiled, then in memory
    assert runs[0].stderr.strip() == "flightdyn: compiling the tiny kernel, once: ~1 s"
    assert runs[1].stdout.split() == ["False", "False", "False"] and runs[1].stderr == ""  # loaded from the disk cache


def test_the_grid_kernel_announces_its_compile(monkeypatch, capsys):
    fd.trim_grid("A320", altitude=[8000.0], mach=[0.7])
    capsys.readouterr()
    assert not compiled.cache_is_cold(fd.analysis.kernel.grid_kernel_serial)  # compiled or loaded: no line
    fd.trim_grid("A320", altitude=[8000.0], mach=[0.7])
    assert capsys.readouterr().err == ""
    monkeypatch.setattr(compiled, "cache_is_cold", lambda dispatcher: True)
    fd.trim_grid("A320", altitude=[8000.0], mach=[0.7])
    assert capsys.readouterr().err == "flightdyn: compiling the grid kernel, once: ~10 s\n"


def test_the_limited_rk4_announces_its_compile(monkeypatch, capsys):
    from flightdyn.simulation.limited import simulate_phr_limited

    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)
    monkeypatch.setattr(compiled, "cache_is_cold", lambda dispatcher: True)
    simulate_phr_limited(tr, feedback=np.zeros(4), initial_deviation=np.zeros(6), duration=0.1)
    assert capsys.readouterr().err == "flightdyn: compiling the PHR-limited RK4, once: ~5 s\n"

"""plotting.style.save: the layout engine runs once per figure, the PNG unchanged (issue 23, item 3)."""

from __future__ import annotations

import numpy as np
from PIL import Image

from flightdyn.plotting.style import axes, new_figure, save


def _figure():
    fig = new_figure()
    grid = axes(fig, 1, 2)
    for k, ax in enumerate(grid[0]):
        ax.plot(np.linspace(0, 1, 50), np.linspace(0, 1, 50) ** (k + 1), label=f"curve {k}")
        ax.set_xlabel("a long label on the x axis, laid out by the engine")
        ax.set_ylabel("value (1)")
        ax.legend()
    fig.suptitle("a title on two lines\nso that the layout has something to do")
    return fig


def test_png_is_the_one_laid_out_alone_and_the_engine_is_put_back(tmp_path):
    alone = _figure()
    alone.savefig(tmp_path / "alone.png", dpi=150, metadata={"Software": None})
    fig = _figure()
    engine = fig.get_layout_engine()
    paths = save(fig, tmp_path / "both")
    assert [p.name for p in paths] == ["both.png", "both.svg"] and all(p.stat().st_size > 0 for p in paths)
    assert np.array_equal(np.asarray(Image.open(tmp_path / "alone.png")), np.asarray(Image.open(paths[0])))
    assert fig.get_layout_engine() is engine
    assert "<svg" in paths[1].read_text()

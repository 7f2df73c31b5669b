"""Study results kept on disk between commands: a deck made after the report computes nothing again.

``flightdyn report`` keeps the result of every question it answers, and ``flightdyn slides`` reads
them back instead of running the studies again (they were about 4 s of a deck's 6 s before its
PDF). What is kept is the :class:`~flightdyn.studies.base.Study` without its plotter: its data,
numbers, findings, title and table. A kept study is for reading, not for drawing (its ``plot``
is gone): the decks draw their own figures from the data.

A result is read back only if everything it was computed from is the same:

- the sources of this installation of flightdyn (every file of the package, hashed) and the
  versions of Python and of the numerical libraries (:func:`stamp`);
- the aircraft, field by field (its ``repr``: a file's aircraft and a built-in differ by name);
- the question (its key) and its variant (the arguments it was called with, if not the defaults).

Files are pickles in the user's cache folder (``platformdirs.user_cache_dir("flightdyn")``, or
``$FLIGHTDYN_CACHE_DIR``), each written whole (a temporary file renamed); entries of other
sources are removed when a new one is written. Nothing here may fail a command: a folder that
cannot be written, a full disk or a damaged file only means the study is computed again. The web
explorer never uses this (it reads no file): only the commands that ask for it, with ``keep=True``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import pickle
import sys
import tempfile
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

from flightdyn.studies.base import Study

#: The libraries whose versions are part of the key (a new numpy may change a last digit).
LIBRARIES = ("numpy", "scipy", "xarray", "pandas", "numba", "control")
#: Environment variable naming another cache folder.
ENV_DIR = "FLIGHTDYN_CACHE_DIR"
_SUFFIX = ".study.pkl"


def cache_dir() -> Path:
    """The folder of the kept studies: ``$FLIGHTDYN_CACHE_DIR`` or the user's cache folder, ``studies/``."""
    root = os.environ.get(ENV_DIR)
    if not root:
        import platformdirs

        root = platformdirs.user_cache_dir("flightdyn")
    return Path(root) / "studies"


@lru_cache(maxsize=1)
def stamp() -> str:
    """SHA-256 of every file of the installed package (sorted by path) and of the Python and library versions."""
    from importlib import metadata

    package = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256(sys.version.encode())
    for name in LIBRARIES:
        try:
            digest.update(f"{name} {metadata.version(name)}".encode())
        except metadata.PackageNotFoundError:
            digest.update(name.encode())
    for path in sorted(p for p in package.rglob("*") if p.is_file() and "__pycache__" not in p.parts):
        digest.update(str(path.relative_to(package)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def entry_path(aircraft, key: str, variant: str = "") -> Path:
    """The file of study ``key`` (``variant``: its non-default arguments) of ``aircraft``."""
    who = hashlib.sha256(f"{aircraft!r}\n{key}\n{variant}".encode()).hexdigest()[:24]
    return cache_dir() / f"{stamp()[:24]}-{who}{_SUFFIX}"


def load(aircraft, key: str, variant: str = "") -> Study | None:
    """The kept study ``key`` of ``aircraft``, or None (never kept, other sources, unreadable)."""
    try:
        blob = entry_path(aircraft, key, variant).read_bytes()
        study = pickle.loads(blob)
    except Exception:  # noqa: BLE001 - a missing, partial or foreign file: compute again
        return None
    return study if isinstance(study, Study) and study.key == key else None


def save(aircraft, study: Study, variant: str = "") -> bool:
    """Keep ``study`` of ``aircraft`` (its plotter is a function of :mod:`flightdyn.plotting`, kept by name: a
    kept study draws its figure; one that does not pickle, a closure, is kept without it); returns whether it
    was written."""
    try:
        try:
            blob = pickle.dumps(study, protocol=pickle.HIGHEST_PROTOCOL)
        except (pickle.PicklingError, TypeError, AttributeError):
            blob = pickle.dumps(dataclasses.replace(study, plotter=None), protocol=pickle.HIGHEST_PROTOCOL)
        target = entry_path(aircraft, study.key, variant)
        target.parent.mkdir(parents=True, exist_ok=True)
        _prune(target.parent)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=".tmp-", suffix=_SUFFIX)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(blob)
            os.replace(tmp, target)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except (OSError, pickle.PicklingError, TypeError, AttributeError):
        return False  # a read-only or full disk, or a result that does not pickle: it is computed next time
    return True


def fetch(aircraft, key: str, compute: Callable[[], Study], variant: str = "") -> Study:
    """Study ``key`` of ``aircraft``: the kept one if any, else ``compute()`` (then kept)."""
    found = load(aircraft, key, variant)
    if found is not None:
        return found
    study = compute()
    save(aircraft, study, variant)
    return study


_PRUNED: set[Path] = set()


def _prune(folder: Path) -> None:
    """Remove, once per process, the kept studies of other sources and temporary files left by a crash."""
    if folder in _PRUNED:
        return
    _PRUNED.add(folder)
    import time

    prefix, now = stamp()[:24], time.time()
    for path in folder.glob(f"*{_SUFFIX}"):
        try:
            if path.name.startswith(".tmp-") and now - path.stat().st_mtime < 3600:
                continue  # perhaps another command writing now
            if not path.name.startswith(prefix):
                path.unlink()
        except OSError:
            pass

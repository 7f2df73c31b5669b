"""Safe output files: checked before any work, written whole or not at all.

Every file flightdyn writes (grids, Monte-Carlo runs, figures, reports) goes through
:func:`atomic_output`: it is written to a temporary file in the destination folder and renamed
onto its name only once complete, so an interrupted run (Ctrl-C, ``kill``) leaves the previous
file as it was and no partial file behind. :func:`check_output_file` and
:func:`check_output_dir` refuse a destination that cannot be written *before* a long
computation starts, with a message that names the path and the reason.
"""

from __future__ import annotations

import ctypes
import errno
import os
import re
import secrets
import shutil
import stat
import sys
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from flightdyn.core.errors import InputError

#: An aircraft name that may be used as a file or folder name as it is.
SAFE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}")  # used with fullmatch: no trailing newline


def safe_name(name: str) -> str:
    """``name`` if it is safe as a file name in an output folder (no path, no control character).

    Parameters
    ----------
    name : str
        An aircraft name, e.g. ``"B737-800"``.

    Returns
    -------
    str
        ``name`` unchanged.

    Raises
    ------
    InputError
        If ``name`` holds a path separator, starts with a dot or a dash, or has characters other
        than letters, digits and ``_ . + -`` (at most 64).

    Examples
    --------
    >>> safe_name("B737-800")
    'B737-800'
    """
    if not isinstance(name, str) or not SAFE_NAME.fullmatch(name) or name in (".", ".."):
        raise InputError(f"name {name!r} cannot be used as a file name: use 1-64 letters, digits, '_', '.', '+' "
                         "or '-', starting with a letter or a digit")
    return name


def check_regular_file(path, error: type[Exception], *, unreadable: str, not_regular: str) -> None:
    """Raise ``error`` unless ``path`` (links followed) is a regular file.

    Parameters
    ----------
    path : str or Path
        The file.
    error : type of Exception
        The exception raised, e.g. :class:`~flightdyn.core.errors.InputError`.
    unreadable : str
        Start of the message when the file cannot be examined; the system's reason follows ": ".
    not_regular : str
        The message when it is a folder, a device or a pipe.

    Raises
    ------
    error
        With one of the two messages.

    Examples
    --------
    >>> import tempfile
    >>> check_regular_file(tempfile.gettempdir(), ValueError, unreadable="x", not_regular="a folder")
    Traceback (most recent call last):
    ...
    ValueError: a folder
    """
    try:
        mode = Path(path).stat().st_mode
    except OSError as exc:
        raise error(f"{unreadable}: {exc.strerror or exc}") from None
    if not stat.S_ISREG(mode):
        raise error(not_regular)


def _describe(path: Path) -> str:
    return repr(str(path))


def _check_folder(folder: Path, what: str) -> None:
    if not folder.exists():
        raise InputError(f"{what}: the folder {_describe(folder)} does not exist: create it first")
    if not folder.is_dir():
        raise InputError(f"{what}: {_describe(folder)} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"{what}: the folder {_describe(folder)} is not writable")
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        raise InputError(f"{what}: cannot write in {_describe(folder)}: {exc.strerror or exc}") from None


def check_output_file(path, *, suffixes: Sequence[str], what: str = "--out") -> Path:
    """Refuse an output file that cannot be written, before any computation.

    Parameters
    ----------
    path : str or Path
        The destination. Its folder must exist and be writable; if it exists, it must be a
        regular file (it is replaced whole at the end).
    suffixes : sequence of str
        Allowed suffixes, e.g. ``(".nc", ".csv")`` (case-insensitive).
    what : str, optional
        The option named in messages.

    Returns
    -------
    Path
        The path.

    Raises
    ------
    InputError
        Naming the path and what is wrong with it.

    Examples
    --------
    >>> import tempfile, os
    >>> check_output_file(os.path.join(tempfile.gettempdir(), "grid.nc"), suffixes=(".nc",)).suffix
    '.nc'
    """
    try:
        return _check_output_file(path, suffixes=suffixes, what=what)
    except OSError as exc:
        raise InputError(f"{what} {_shortened(path)}: {exc.strerror or exc}") from None


def check_output_dir(path, *, what: str = "--out") -> Path:
    """Refuse an output folder that cannot be created or written, before any computation.

    Parameters
    ----------
    path : str or Path
        The folder; it is created (with its parents) if missing.
    what : str, optional
        The option named in messages.

    Returns
    -------
    Path
        The folder, created.

    Raises
    ------
    InputError
        If the name is empty, a file is in the way, or the folder is not writable.

    Examples
    --------
    >>> import tempfile
    >>> check_output_dir(tempfile.mkdtemp()).is_dir()
    True
    """
    try:
        return _check_output_dir(path, what=what)
    except OSError as exc:
        raise InputError(f"{what} {_shortened(path)}: {exc.strerror or exc}") from None


def _shortened(path) -> str:
    text = repr(str(path))
    return text if len(text) <= 80 else text[:77] + "..."


def _path_text(path, what: str, kind: str, example: str) -> str:
    """The text of an output path: not empty, no control character."""
    text = os.fspath(path) if isinstance(path, (str, os.PathLike)) else None
    if not text or not text.strip():
        raise InputError(f"{what}: give a {kind} name{example}")
    if any(ord(c) < 32 for c in text):
        raise InputError(f"{what} {text!r}: a {kind} name cannot hold control characters")
    return text


def _check_output_file(path, *, suffixes: Sequence[str], what: str = "--out") -> Path:
    """The checks of :func:`check_output_file` (may raise ``OSError``)."""
    text = _path_text(path, what, "file", f" ending in {' or '.join(suffixes)}")
    target = Path(text)
    if target.suffix.lower() not in suffixes:
        raise InputError(f"{what} {text!r}: the suffix must be {' or '.join(suffixes)}")
    if target.exists() or target.is_symlink():
        check_regular_file(target, InputError, unreadable=f"{what} {text!r}",
                           not_regular=f"{what} {text!r} exists and is not a regular file: choose another name")
    _check_folder(target.parent if str(target.parent) else Path("."), f"{what} {text!r}")
    return target


def _check_output_dir(path, *, what: str = "--out") -> Path:
    """The checks of :func:`check_output_dir` (may raise ``OSError``)."""
    text = _path_text(path, what, "folder", " (e.g. --out report)")
    folder = Path(text)
    if folder.exists() and not folder.is_dir():
        raise InputError(f"{what} {text!r} exists and is not a folder: choose another name")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{what} {text!r}: cannot create the folder: {exc.strerror or exc}") from None
    _check_folder(folder, f"{what} {text!r}")
    return folder


def _umask_mode(base: int) -> int:
    mask = os.umask(0)
    os.umask(mask)
    return base & ~mask


def _part_name(target: Path) -> Path:
    """A new temporary name beside ``target``, with its suffix (writers choose a format from it)."""
    folder = target.parent if str(target.parent) else Path(".")
    return folder / f".{target.stem}-{secrets.token_hex(8)}.part{target.suffix}"


@contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP held (delivered at the end of the block), where the system allows it."""
    import signal
    import threading

    held = {signal.SIGINT, signal.SIGTERM, signal.SIGHUP}
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


@contextmanager
def atomic_outputs(paths, *, stale=()) -> Iterator[list[Path]]:
    """Write several files as one set: yield temporary paths; rename them all onto ``paths`` at the end.

    Each temporary file is in its target's folder (so each rename is atomic) and has its suffix.
    If the block raises anything, Ctrl-C and SIGTERM included, every temporary file is removed and
    every target is left as it was. The renames themselves run with SIGINT, SIGTERM and SIGHUP
    held, so a signal cannot fall between two of them: the outputs of one command are swapped in
    together or not at all (only a SIGKILL or a crash of the machine there could split them).

    Parameters
    ----------
    paths : sequence of str or Path
        The final files, all different.
    stale : sequence of str or Path, optional
        Files of a previous run that this one does not make (e.g. a comparison skipped now):
        removed with the same renames, so that no old file is left beside the new set.

    Yields
    ------
    list of Path
        Where to write each, in the order of ``paths``.

    Examples
    --------
    >>> import tempfile, os
    >>> root = tempfile.mkdtemp()
    >>> with atomic_outputs([os.path.join(root, "a.nc"), os.path.join(root, "a.png")]) as (nc, png):
    ...     _ = nc.write_text("data"), png.write_text("figure")
    >>> sorted(os.listdir(root))
    ['a.nc', 'a.png']
    """
    targets = [Path(p) for p in paths]
    if len({os.path.abspath(t) for t in targets}) != len(targets):
        raise InputError(f"the same output file is given twice among {', '.join(map(str, targets))}: give different names")
    # Each name is bound before its file exists, so that an interruption at any instant after its
    # creation (Ctrl-C, SIGTERM) still finds it in the ``finally`` below.
    tmps: list[Path] = []
    try:
        for target in targets:
            tmp = _part_name(target)
            tmps.append(tmp)
            try:
                os.close(os.open(tmp, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600))
            except FileExistsError:  # 64 random bits taken by another file: not ours to remove
                tmps.pop()
                raise
        yield list(tmps)
        mode = _umask_mode(0o666)
        for tmp in tmps:
            os.chmod(tmp, mode)
        with _signals_held():
            for tmp, target in zip(tmps, targets):
                os.replace(tmp, target)
            for old in stale:
                if Path(old) not in targets:
                    Path(old).unlink(missing_ok=True)
    finally:
        for tmp in tmps:
            if tmp.exists():
                tmp.unlink()


@contextmanager
def atomic_output(path) -> Iterator[Path]:
    """Write ``path`` whole or not at all: yield a temporary path, rename it onto ``path`` at the end.

    The temporary file is in the same folder (so the rename is atomic) and has the same suffix
    (so writers that choose a format from it work). If the block raises anything, Ctrl-C and
    SIGTERM included, the temporary file is removed and ``path`` is left as it was. Several
    files written as one set: :func:`atomic_outputs`.

    Parameters
    ----------
    path : str or Path
        The final file.

    Yields
    ------
    Path
        Where to write.

    Examples
    --------
    >>> import tempfile, os
    >>> target = os.path.join(tempfile.mkdtemp(), "a.txt")
    >>> with atomic_output(target) as tmp:
    ...     _ = tmp.write_text("done")
    >>> open(target).read()
    'done'
    """
    with atomic_outputs([path]) as (tmp,):
        yield tmp


#: Flags of Linux's ``renameat2``: fail if the target exists; swap two paths atomically.
RENAME_NOREPLACE, RENAME_EXCHANGE = 1, 2
_AT_FDCWD = -100


def _renameat2():
    """libc's ``renameat2`` (Linux, glibc >= 2.28) through ctypes, or None where there is none.

    ``FLIGHTDYN_NO_RENAME_EXCHANGE=1`` makes it None (the lock is then used: tests run both ways).
    """
    if not sys.platform.startswith("linux") or os.environ.get("FLIGHTDYN_NO_RENAME_EXCHANGE"):
        return None
    try:
        function = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return None
    function.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    function.restype = ctypes.c_int
    return function


_RENAMEAT2 = _renameat2()


def _rename2(src: Path, dst: Path, flags: int) -> None:
    """``renameat2(src, dst, flags)``; an ``OSError`` with its errno on failure."""
    if _RENAMEAT2(_AT_FDCWD, os.fsencode(src), _AT_FDCWD, os.fsencode(dst), flags) != 0:
        code = ctypes.get_errno()
        raise OSError(code, os.strerror(code), str(dst))


def _present(path: Path) -> bool:
    return path.exists() or path.is_symlink()


def _remove(path: Path) -> None:
    """Remove ``path`` if present: a link or a file unlinked, a folder with its contents."""
    if path.is_symlink() or path.is_file():
        path.unlink(missing_ok=True)
    elif path.exists():
        shutil.rmtree(path, ignore_errors=True)


def _swap_exchanging(work: Path, final: Path) -> bool:
    """Put ``work`` at ``final`` atomically, whatever other processes do at the same time.

    The previous ``final`` (if any) ends at ``work``, to be removed. False when the file system
    cannot exchange (nothing is moved then).
    """
    while True:
        try:
            _rename2(work, final, RENAME_NOREPLACE)
            return True
        except OSError as exc:
            if exc.errno in (errno.EINVAL, errno.ENOSYS, errno.EPERM):
                return False
            if exc.errno != errno.EEXIST:
                raise
        try:
            _rename2(work, final, RENAME_EXCHANGE)  # the previous folder is now at ``work``
            return True
        except OSError as exc:
            if exc.errno in (errno.EINVAL, errno.ENOSYS, errno.EPERM):
                return False
            if exc.errno != errno.ENOENT:  # removed in between by another writer: try again
                raise


@contextmanager
def _folder_locked(folder: Path) -> Iterator[None]:
    """An exclusive lock on ``folder`` itself (``flock`` of the folder: no lock file is left)."""
    import fcntl

    fd = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _swap_locked(work: Path, final: Path, old: Path) -> None:
    """Put ``work`` at ``final`` with two renames, under the folder's lock; the previous one ends at ``old``."""
    with _folder_locked(final.parent):
        try:
            if _present(final):
                final.rename(old)
            work.rename(final)
        finally:
            if _present(old) and not _present(final):
                old.rename(final)  # interrupted between the two renames: the previous folder comes back


@contextmanager
def atomic_folder(folder, name: str) -> Iterator[Path]:
    """Build ``folder/name`` in a temporary folder beside it; swap it into place at the end.

    The previous ``folder/name`` (if any) stays whole until the new one is complete; on any
    exception the temporary folder is removed and the previous one is kept. Several processes
    may swap the same folder at once: each swap is atomic and the last one wins, with Linux's
    ``renameat2(RENAME_EXCHANGE)`` where the system and file system have it, else under an
    exclusive lock of ``folder``.

    Parameters
    ----------
    folder : str or Path
        The output folder (must exist).
    name : str
        The sub-folder built, checked by :func:`safe_name`.

    Yields
    ------
    Path
        The temporary folder to fill.

    Examples
    --------
    >>> import tempfile
    >>> root = tempfile.mkdtemp()
    >>> with atomic_folder(root, "A320") as work:
    ...     _ = (work / "index.html").write_text("<p>")
    >>> sorted(p.name for p in Path(root).iterdir())
    ['A320']
    """
    folder = Path(folder)
    final = folder / safe_name(name)
    token = secrets.token_hex(8)
    # Both names are bound before anything is created or moved, so that an interruption at any
    # instant finds, in the ``finally`` below, what there is to remove.
    work: Path | None = folder / f".{name}-{token}"
    old = folder / f".{name}-old-{token}"
    try:
        try:
            work.mkdir(mode=_umask_mode(0o777))
        except FileExistsError:  # 64 random bits taken by another folder: not ours to remove
            work = None
            raise
        yield work
        if _RENAMEAT2 is None or not _swap_exchanging(work, final):
            _swap_locked(work, final, old)
    finally:
        _remove(old)
        if work is not None:
            _remove(work)  # the unfinished folder, or the previous one after an exchange

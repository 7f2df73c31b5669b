"""The PDF of a deck: LibreOffice Impress renders the PPTX itself (``soffice --headless
--convert-to pdf``), so the PDF shows the same slides in the same order. Its dates and document
ID are then fixed so that two runs give the same file."""

from __future__ import annotations

import os
import re
import shutil
import signal
import stat
import subprocess
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from flightdyn.core.errors import FlightdynError
from flightdyn.core.processes import processes_where, unix_socket_paths

#: Debian's package that provides ``soffice`` with Impress.
DEBIAN_PACKAGE = "libreoffice-impress"
_DATE = re.compile(rb"D:\d{14}([+\-Z]\d{0,2}'?\d{0,2}'?)?")
_XMP_DATE = re.compile(rb"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(?:\.\d+)?(?:[+\-]\d{2}:\d{2}|Z)?)")
_ID = re.compile(rb"/ID\s*\[\s*<([0-9A-Fa-f]+)>\s*<([0-9A-Fa-f]+)>\s*\]")
_CHECKSUM = re.compile(rb"/DocChecksum\s*/([0-9A-Fa-f]+)")


class PdfUnavailable(FlightdynError):
    """No LibreOffice on this machine, or the conversion failed."""


def soffice() -> str | None:
    """Path of LibreOffice's ``soffice`` (or ``libreoffice``), or None."""
    return shutil.which("soffice") or shutil.which("libreoffice")


def _same_length(pattern, blob: bytes, make) -> bytes:
    return pattern.sub(lambda m: make(m).ljust(len(m.group(0)), b" ")[: len(m.group(0))], blob)


def fix_metadata(blob: bytes) -> bytes:
    """Replace the PDF's creation dates, ID and checksum (which hashes the date) by constants of the
    same length.

    Lengths are kept so that the cross-reference offsets stay valid.
    """
    blob = _same_length(_DATE, blob, lambda m: b"D:20000101000000Z")
    blob = _same_length(_XMP_DATE, blob, lambda m: b"2000-01-01T00:00:00Z")
    blob = _CHECKSUM.sub(lambda m: b"/DocChecksum /" + b"0" * len(m.group(1)), blob)
    return _ID.sub(lambda m: re.sub(rb"<[0-9A-Fa-f]+>", lambda h: b"<" + b"0" * (len(h.group(0)) - 2) + b">",
                                    m.group(0)), blob)


#: Longest wait for LibreOffice's processes to be gone once killed, s.
KILL_WAIT_S = 5.0


def _group_alive(pgid: int) -> bool:
    """Whether a process of group ``pgid`` still runs. A killed process that its parent has not reaped
    yet (a zombie: LibreOffice's helpers are reparented to init, which can take a second) holds no
    file any more and does not count, where ``/proc`` tells."""
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # a process of the group we may not signal: it exists
        return True
    return not os.path.isdir("/proc") or bool(processes_where(2, pgid, zombies=False))


def office_pipes(pids) -> list[Path]:
    """LibreOffice's single-instance pipes (``/tmp/OSL_PIPE_*``) that processes ``pids`` hold.

    LibreOffice makes that socket in ``/tmp`` whatever ``TMPDIR`` says and removes it only when it
    exits by itself: a killed LibreOffice leaves it behind unless it is removed with it.
    """
    return [Path(p) for p in unix_socket_paths(pids) if Path(p).name.startswith("OSL_PIPE_")]


def office_pipe(profile: Path) -> Path:
    """The single-instance pipe LibreOffice makes for the profile folder ``profile``.

    ``/tmp/OSL_PIPE_<uid>_SingleOfficeIPC_<digest>``, the digest being the MD5 of the profile's URL
    in UTF-16-LE, each byte in hex without its leading zero (as LibreOffice 7 names it; checked
    against a running LibreOffice by ``tests/test_slides.py``).
    """
    import hashlib

    digest = hashlib.md5(profile.as_uri().encode("utf-16-le"), usedforsecurity=False).digest()
    return Path("/tmp") / f"OSL_PIPE_{os.getuid()}_SingleOfficeIPC_{''.join(f'{b:x}' for b in digest)}"


def remove_pipes(paths) -> None:
    """Remove the sockets ``paths`` (those already gone are skipped)."""
    for path in paths:
        try:
            if stat.S_ISSOCK(os.lstat(path).st_mode):
                os.unlink(path)
        except OSError:
            pass


def end_group(proc: subprocess.Popen) -> None:
    """Kill ``proc``'s process group (LibreOffice and the ``soffice.bin`` it starts) and wait for it.

    A no-op for a group already gone; waits at most :data:`KILL_WAIT_S` for the processes to
    leave, so that their folders can be removed after, and removes the pipe LibreOffice made.
    """
    pipes = office_pipes(processes_where(2, proc.pid))
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    try:
        proc.wait(KILL_WAIT_S)
    except subprocess.TimeoutExpired:
        pass
    end = time.monotonic() + KILL_WAIT_S
    while _group_alive(proc.pid) and time.monotonic() < end:
        time.sleep(0.05)
    remove_pipes(pipes)


def convert(pptx_path, pdf_path, *, timeout: float = 300.0) -> Path:
    """Render ``pptx_path`` to ``pdf_path`` with LibreOffice; raises :class:`PdfUnavailable`.

    One deck: :func:`convert_all` with one pair.
    """
    return convert_all([(pptx_path, pdf_path)], timeout=timeout)[0]


@dataclass
class Office:
    """A LibreOffice of our own: its profile, temporary files and outputs in ``folder``.

    ``primary`` is the instance started ahead by :func:`started_office`, idle until a conversion is
    handed to it (None: the conversion starts LibreOffice itself).
    """

    exe: str
    folder: Path
    primary: subprocess.Popen | None = None

    @property
    def profile(self) -> Path:
        return self.folder / "profile"

    def spawn(self, *args: str) -> subprocess.Popen:
        """``soffice`` with this profile and ``args``, in a process group of its own."""
        scratch = self.folder / "tmp"
        scratch.mkdir(exist_ok=True)
        cmd = [self.exe, f"-env:UserInstallation={self.profile.as_uri()}", "--headless", "--norestore",
               "--nolockcheck", *args]
        env = dict(os.environ, TMPDIR=str(scratch), TMP=str(scratch), TEMP=str(scratch))
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                                text=True, env=env, process_group=0)

    def wait_ready(self, timeout: float) -> None:
        """Wait until the primary instance listens on its pipe (a conversion started earlier would
        start a second LibreOffice on the same profile), has exited, or ``timeout`` s have passed."""
        end = time.monotonic() + timeout
        while self.primary is not None and self.primary.poll() is None and time.monotonic() < end:
            if office_pipes(processes_where(2, self.primary.pid)):
                return
            time.sleep(0.05)

    def end(self, proc: subprocess.Popen) -> None:
        """Kill ``proc``'s group (:func:`end_group`) and remove this profile's pipe, even one made by a
        LibreOffice killed while it started (after :func:`end_group` looked for its pipes)."""
        end_group(proc)
        remove_pipes([office_pipe(self.profile)])


@contextmanager
def started_office() -> Iterator[Office | None]:
    """A LibreOffice started now, in the background, for the conversions to come (None if it is not
    installed: :func:`convert_all` then says so).

    Its start (about 1.4 s of the 2.3 s one deck's PDF takes alone) runs beside the writing of the
    PPTX; :func:`convert_all` then hands the decks to it through its pipe (BENCHMARKS.md, issue 23).
    On every way out (success, error, Ctrl-C, SIGTERM) its group is killed and its folder removed.
    """
    exe = soffice()
    if exe is None:
        yield None
        return
    with tempfile.TemporaryDirectory(prefix="flightdyn-soffice-") as tmp:
        office = Office(exe, Path(tmp))
        office.primary = office.spawn("--nologo", "--nodefault")
        try:
            yield office
        finally:
            office.end(office.primary)


def convert_all(pairs, *, timeout: float = 300.0, office: Office | None = None) -> list[Path]:
    """Render each ``(pptx_path, pdf_path)`` of ``pairs`` with one LibreOffice process; raises :class:`PdfUnavailable`.

    LibreOffice starts once (most of the 2.3 s one deck's PDF takes) and converts every file given on
    its command line; with ``office`` (from :func:`started_office`) the files go to the LibreOffice
    already started. It runs in a process group of its own, with its profile and temporary files in one
    temporary folder; on every way out of this function (success, failure, timeout, Ctrl-C,
    SIGTERM) the group is killed and the folder removed, so no ``soffice.bin`` outlives it. The
    PDFs are written only once all are made (each by the caller's ``pdf_path``; their dates and
    document IDs fixed).
    """
    pairs = [(Path(a), Path(b)) for a, b in pairs]
    stems = [a.stem for a, _ in pairs]
    if len(set(stems)) != len(stems):  # LibreOffice names each PDF by its deck: one would overwrite another
        raise ValueError(f"two decks of one conversion share a file name: {sorted(stems)}")
    if office is not None:
        return _convert(office, pairs, timeout)
    exe = soffice()
    if exe is None:
        raise PdfUnavailable(f"no PDF: LibreOffice is not installed (Debian: apt-get install {DEBIAN_PACKAGE}); "
                             "the .pptx is written, or use --no-pdf")
    with tempfile.TemporaryDirectory(prefix="flightdyn-soffice-") as tmp:
        return _convert(Office(exe, Path(tmp)), pairs, timeout)


def _convert(office: Office, pairs: list[tuple[Path, Path]], timeout: float) -> list[Path]:
    start = time.monotonic()
    office.wait_ready(timeout)
    out = office.folder / "out"
    out.mkdir(exist_ok=True)
    proc = office.spawn("--convert-to", "pdf", "--outdir", str(out), *(str(a) for a, _ in pairs))
    try:
        stdout, stderr = proc.communicate(timeout=max(1.0, timeout - (time.monotonic() - start)))
    except subprocess.TimeoutExpired as exc:
        raise PdfUnavailable(f"no PDF: LibreOffice did not finish within {timeout:.0f} s") from exc
    finally:  # the pipe is the primary's while it lives: removed with it
        office.end(proc) if office.primary is None else end_group(proc)
    made = [out / (a.stem + ".pdf") for a, _ in pairs]
    missing = [a.name for (a, _), pdf in zip(pairs, made) if not pdf.exists()]
    if proc.returncode != 0 or missing:
        why = (stderr or stdout).strip().splitlines()
        what = f"; not converted: {', '.join(missing)}" if missing and len(pairs) > 1 else ""
        raise PdfUnavailable(f"no PDF: LibreOffice failed (status {proc.returncode}: "
                             f"{why[-1] if why else 'no message'}){what}")
    for pdf, (_, pdf_path) in zip(made, pairs):
        pdf_path.write_bytes(fix_metadata(pdf.read_bytes()))
    return [pdf_path for _, pdf_path in pairs]


def page_count(pdf_path) -> int:
    """Number of pages of a PDF (its page objects, counted without a PDF library)."""
    blob = Path(pdf_path).read_bytes()
    return len(re.findall(rb"/Type\s*/Page(?![a-zA-Z])", blob))

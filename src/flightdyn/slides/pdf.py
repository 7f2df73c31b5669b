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


def convert_all(pairs, *, timeout: float = 300.0) -> list[Path]:
    """Render each ``(pptx_path, pdf_path)`` of ``pairs`` with one LibreOffice process; raises :class:`PdfUnavailable`.

    LibreOffice starts once (most of the 2.5 s one deck's PDF takes) and converts every file given on
    its command line. It runs in a process group of its own, with its profile and temporary files in one
    temporary folder; on every way out of this function (success, failure, timeout, Ctrl-C,
    SIGTERM) the group is killed and the folder removed, so no ``soffice.bin`` outlives it. The
    PDFs are written only once all are made (each by the caller's ``pdf_path``; their dates and
    document IDs fixed).
    """
    exe = soffice()
    if exe is None:
        raise PdfUnavailable(f"no PDF: LibreOffice is not installed (Debian: apt-get install {DEBIAN_PACKAGE}); "
                             "the .pptx is written, or use --no-pdf")
    pairs = [(Path(a), Path(b)) for a, b in pairs]
    stems = [a.stem for a, _ in pairs]
    if len(set(stems)) != len(stems):  # LibreOffice names each PDF by its deck: one would overwrite another
        raise ValueError(f"two decks of one conversion share a file name: {sorted(stems)}")
    with tempfile.TemporaryDirectory(prefix="flightdyn-soffice-") as tmp:
        profile, scratch = Path(tmp) / "profile", Path(tmp) / "tmp"
        scratch.mkdir()
        cmd = [exe, f"-env:UserInstallation={profile.as_uri()}", "--headless", "--norestore", "--nolockcheck",
               "--convert-to", "pdf", "--outdir", tmp, *(str(a) for a, _ in pairs)]
        env = dict(os.environ, TMPDIR=str(scratch), TMP=str(scratch), TEMP=str(scratch))
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                                text=True, env=env, process_group=0)
        try:
            stdout, stderr = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired as exc:
            raise PdfUnavailable(f"no PDF: LibreOffice did not finish within {timeout:.0f} s") from exc
        finally:
            end_group(proc)
        made = [Path(tmp) / (a.stem + ".pdf") for a, _ in pairs]
        missing = [a.name for (a, _), out in zip(pairs, made) if not out.exists()]
        if proc.returncode != 0 or missing:
            why = (stderr or stdout).strip().splitlines()
            what = f"; not converted: {', '.join(missing)}" if missing and len(pairs) > 1 else ""
            raise PdfUnavailable(f"no PDF: LibreOffice failed (status {proc.returncode}: "
                                 f"{why[-1] if why else 'no message'}){what}")
        for out, (_, pdf_path) in zip(made, pairs):
            pdf_path.write_bytes(fix_metadata(out.read_bytes()))
    return [pdf_path for _, pdf_path in pairs]


def page_count(pdf_path) -> int:
    """Number of pages of a PDF (its page objects, counted without a PDF library)."""
    blob = Path(pdf_path).read_bytes()
    return len(re.findall(rb"/Type\s*/Page(?![a-zA-Z])", blob))

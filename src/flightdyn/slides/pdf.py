"""The PDF of a deck: LibreOffice Impress renders the PPTX itself (``soffice --headless
--convert-to pdf``), so the PDF shows the same slides in the same order. Its dates and document
ID are then fixed so that two runs give the same file."""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from flightdyn.core.errors import FlightdynError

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


def convert(pptx_path, pdf_path, *, timeout: float = 300.0) -> Path:
    """Render ``pptx_path`` to ``pdf_path`` with LibreOffice; raises :class:`PdfUnavailable`."""
    exe = soffice()
    if exe is None:
        raise PdfUnavailable(f"no PDF: LibreOffice is not installed (Debian: apt-get install {DEBIAN_PACKAGE}); "
                             "the .pptx is written, or use --no-pdf")
    pptx_path, pdf_path = Path(pptx_path), Path(pdf_path)
    with tempfile.TemporaryDirectory(prefix="flightdyn-soffice-") as tmp:
        profile = Path(tmp) / "profile"
        cmd = [exe, f"-env:UserInstallation={profile.as_uri()}", "--headless", "--norestore", "--nolockcheck",
               "--convert-to", "pdf", "--outdir", tmp, str(pptx_path)]
        try:
            run = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
        except subprocess.TimeoutExpired as exc:
            raise PdfUnavailable(f"no PDF: LibreOffice did not finish within {timeout:.0f} s") from exc
        out = Path(tmp) / (pptx_path.stem + ".pdf")
        if run.returncode != 0 or not out.exists():
            why = (run.stderr or run.stdout).strip().splitlines()
            raise PdfUnavailable(f"no PDF: LibreOffice failed (status {run.returncode}: {why[-1] if why else 'no message'})")
        pdf_path.write_bytes(fix_metadata(out.read_bytes()))
    return pdf_path


def page_count(pdf_path) -> int:
    """Number of pages of a PDF (its page objects, counted without a PDF library)."""
    blob = Path(pdf_path).read_bytes()
    return len(re.findall(rb"/Type\s*/Page(?![a-zA-Z])", blob))

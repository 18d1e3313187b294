"""Reading skill files as untrusted bytes: size limits, UTF-8 decoding with a located error."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

from sctc.diagnostics import Diagnostic, error
from sctc.ir import Span

MAX_BYTES = 2_000_000  # a skill is a few kB; anything beyond this is not a skill file


class Source(NamedTuple):
    path: str
    text: str


def decode(data: bytes, path: str) -> tuple[Source | None, list[Diagnostic]]:
    """Decode ``data`` as UTF-8; on failure, a diagnostic at the first bad byte."""
    if len(data) > MAX_BYTES:
        return None, [
            error(
                "file-too-large",
                f"file is {len(data)} bytes; skill files are limited to {MAX_BYTES} bytes",
                Span(path, 1, 1),
                "split the skill into library files with `import`",
            )
        ]
    if b"\x00" in data:
        off = data.index(b"\x00")
        line = data.count(b"\n", 0, off) + 1
        col = off - (data.rfind(b"\n", 0, off) + 1) + 1
        return None, [
            error(
                "binary-file",
                "file holds a NUL byte: this is not a text file",
                Span(path, line, col),
            )
        ]
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        off = exc.start
        line = data.count(b"\n", 0, off) + 1
        col = off - (data.rfind(b"\n", 0, off) + 1) + 1
        return None, [
            error(
                "not-utf8",
                f"byte 0x{data[off]:02x} is not valid UTF-8",
                Span(path, line, col),
                "save the file as UTF-8",
            )
        ]
    if text.startswith("\ufeff"):
        text = text[1:]
    return Source(path, text.replace("\r\n", "\n").replace("\r", "\n")), []


def read(path: str | Path) -> tuple[Source | None, list[Diagnostic]]:
    p = Path(path)
    try:
        if p.is_dir():
            return None, [error("not-a-file", f"{p} is a directory", Span(str(p), 0, 0))]
        size = p.stat().st_size
        if size > MAX_BYTES:
            return None, [
                error(
                    "file-too-large",
                    f"file is {size} bytes; skill files are limited to {MAX_BYTES} bytes",
                    Span(str(p), 1, 1),
                    "split the skill into library files with `import`",
                )
            ]
        data = p.read_bytes()
    except OSError as exc:
        return None, [error("cannot-read", f"cannot read {p}: {exc.strerror}", Span(str(p), 0, 0))]
    return decode(data, str(p))

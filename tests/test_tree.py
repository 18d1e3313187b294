"""The repository tracks sources, not artifacts: no wheels, archives or shared libraries, and
no file over 1 MiB outside an explicit allow-list of documentation images."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MAX_BYTES = 1 << 20
# documentation images allowed to exceed MAX_BYTES, by path relative to the root (none yet)
LARGE_ALLOWED: frozenset[str] = frozenset()
BANNED_SUFFIXES = (
    ".whl",
    ".egg",
    ".zip",
    ".tar",
    ".gz",
    ".tgz",
    ".bz2",
    ".xz",
    ".zst",
    ".7z",
    ".rar",
    ".so",
    ".dylib",
    ".dll",
    ".pyd",
    ".a",
    ".o",
    ".exe",
    ".jar",
    ".npz",
    ".pkl",
)
MAGIC = {
    b"\x7fELF": "ELF binary",
    b"PK\x03\x04": "zip archive",
    b"\x1f\x8b": "gzip archive",
    b"MZ": "Windows binary",
    b"\xcf\xfa\xed\xfe": "Mach-O binary",
}
SKIP_DIRS = {
    ".git",
    ".venv",
    "runs",
    "out",
    "build",
    "dist",
    "__pycache__",
    ".pytest_cache",
    ".ruff_cache",
    ".hypothesis",
    "node_modules",
}


def tracked_files() -> list[str]:
    """The files git tracks; outside a git checkout (an sdist), every file of the tree."""
    if (ROOT / ".git").exists():
        out = subprocess.run(
            ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
        ).stdout
        return [p for p in out.decode().split("\0") if p and (ROOT / p).is_file()]
    files = []
    for d, dirs, names in os.walk(ROOT):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.endswith(".egg-info")]
        files += [str((Path(d) / n).relative_to(ROOT)) for n in names]
    return files


def problems(paths: list[str]) -> list[str]:
    out = []
    for rel in paths:
        p = ROOT / rel
        if rel.lower().endswith(BANNED_SUFFIXES):
            out.append(f"{rel}: an artifact ({Path(rel).suffix}) is tracked")
            continue
        with open(p, "rb") as f:
            head = f.read(4)
        kind = next((k for m, k in MAGIC.items() if head.startswith(m)), None)
        if kind:
            out.append(f"{rel}: a {kind} is tracked")
        size = p.stat().st_size
        if size > MAX_BYTES and rel not in LARGE_ALLOWED:
            out.append(f"{rel}: {size / 2**20:.1f} MiB, over 1 MiB and not in LARGE_ALLOWED")
    return out


def test_the_tree_tracks_no_binaries_or_large_files():
    files = tracked_files()
    assert len(files) > 50 and "pyproject.toml" in files
    bad = problems(files)
    assert not bad, "remove these from the tree (git rm --cached), or allow-list an image:\n" + (
        "\n".join(bad)
    )


def test_the_check_catches_a_wheel_a_library_and_a_large_file(tmp_path, monkeypatch):
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    (tmp_path / "x21-0.5.3-cp311.whl").write_bytes(b"PK\x03\x04rest")
    (tmp_path / "lib").write_bytes(b"\x7fELF" + b"\0" * 16)
    (tmp_path / "big.txt").write_bytes(b"a" * (MAX_BYTES + 1))
    (tmp_path / "ok.py").write_text("print('fine')\n")
    found = problems(["x21-0.5.3-cp311.whl", "lib", "big.txt", "ok.py"])
    assert [f.split(":")[0] for f in found] == ["x21-0.5.3-cp311.whl", "lib", "big.txt"]


# How the work was organised is no business of the product's: no session or issue numbers,
# no "the lead", no notes to colleagues. ("session" alone is a tablet session: allowed.)
PROCESS_TALK = re.compile(
    r"\bsessions?\s+\d+|\b(this|previous|next|earlier|last|the lead's)\s+session\b"
    r"|\bissues?\s+#?\d+|\bthe issue'?s\b|\bthe lead\b|\bwork periods?\b|\binternal notes?\b"
    r"|\bCEO\b|\bstop\s+\d+\b",
    re.IGNORECASE,
)
PRODUCT = (
    "sctc/",
    "docs/",
    "models/",
    "skills/",
    "grammar/",
    "tests/",
    "README.md",
    "pyproject.toml",
    ".ci/",
)


def test_the_product_does_not_talk_about_how_it_was_made():
    me = str(Path(__file__).resolve().relative_to(ROOT))
    hits = []
    for rel in tracked_files():
        if not rel.startswith(PRODUCT) or rel == me or rel.endswith((".png", ".jpg", ".gif")):
            continue
        text = (ROOT / rel).read_text(encoding="utf-8", errors="replace")
        for n, line in enumerate(text.splitlines(), 1):
            m = PROCESS_TALK.search(line)
            if m:
                hits.append(f"{rel}:{n}: {m.group(0)!r}: {line.strip()[:90]}")
    assert not hits, "state the fact, not the process:\n" + "\n".join(hits)

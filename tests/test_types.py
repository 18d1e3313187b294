"""The type checker over the packages held to it: mypy at its default strictness (stated in
pyproject.toml's [tool.mypy]); the list only grows. The rest of sctc is not clean yet."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHECKED = [
    "sctc/artifact.py",
    "sctc/bench",
    "sctc/cli",
    "sctc/codegen",
    "sctc/control",
    "sctc/describe.py",
    "sctc/errors.py",
    "sctc/ir",
    "sctc/located_yaml.py",
    "sctc/lsp",
    "sctc/native",
    "sctc/parse",
    "sctc/robot",
    "sctc/sim",
    "sctc/stats.py",
    "sctc/study",
    "sctc/tablet",
    "sctc/users",
    "sctc/verify",
    "sctc/viz",
    "sctc/yamlskill",
]


def test_mypy_is_clean_on_the_checked_packages():
    r = subprocess.run(
        [sys.executable, "-m", "mypy", "--config-file", str(ROOT / "pyproject.toml"), *CHECKED],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    assert "Success" in r.stdout

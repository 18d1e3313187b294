"""An installed wheel carries the grammar, skills and models: `pip install .` into a fresh
venv, then `sctc compile` a bundled skill from another directory."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_install_compiles_bundled_skill(tmp_path: Path):
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    py = env_dir / "bin" / "python"
    # The dependencies (casadi, pin, mujoco, lark...) come from the environment running the
    # tests, through a .pth file that sits after the venv's own site-packages; sctc itself is
    # installed into the venv from the source tree as a regular (non-editable) wheel.
    site = subprocess.run(
        [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    deps |= {p for p in sys.path if "site-packages" in p}  # e.g. cmeel's prefix (proxsuite, pin)
    (Path(site) / "zz_test_deps.pth").write_text("\n".join(sorted(deps)) + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    r = subprocess.run(
        [str(py), "-m", "pip", "install", "-q", "--no-deps", str(ROOT)],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert r.returncode == 0, r.stderr
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = (
        "import sctc.paths as p, sys; print(p.skills_dir()); "
        "sys.exit(0 if '_data' in str(p.skills_dir()) else 1)"
    )
    r = subprocess.run(
        [str(py), "-c", code], capture_output=True, text=True, cwd=elsewhere, env=env
    )
    assert r.returncode == 0, (r.stdout, r.stderr)
    data = Path(r.stdout.strip())
    assert (data / "pour_water.sct").is_file()
    assert (data.parent / "grammar" / "sct.lark").is_file()
    assert (data.parent / "models" / "objects" / "classes.yaml").is_file()
    assert (data.parent / "docs" / "language.md").is_file()  # SARIF's informationUri
    sctc = env_dir / "bin" / "sctc"
    r = subprocess.run(
        [str(sctc), "compile", str(data / "pour_water.sct")],
        capture_output=True,
        text=True,
        cwd=elsewhere,
        env=env,
    )
    assert r.returncode == 0, r.stderr
    assert "ok: skill pour_water" in r.stdout
    r = subprocess.run(
        [str(sctc), "tasks", "kitchen"], capture_output=True, text=True, cwd=elsewhere, env=env
    )
    assert r.returncode == 0 and "pour_water" in r.stdout, r.stderr
    # the tablet's page ships in the wheel and is served from it
    p = subprocess.Popen(
        [str(sctc), "tablet", "--port", "0", "--world", "drawer"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=elsewhere,
        env=env,
    )
    try:
        line = p.stdout.readline()
        if "serving http://127.0.0.1:" not in line:
            p.wait(10)
            raise AssertionError((line, p.returncode, p.stderr.read()))
        url = line.split("serving ", 1)[1].split()[0]
        import urllib.request

        page = urllib.request.urlopen(url, timeout=10).read().decode()
        assert "<title>sctc tablet</title>" in page
        assert b"new WebSocket" in urllib.request.urlopen(url + "app.js", timeout=10).read()
    finally:
        p.terminate()
        p.wait(10)


def test_the_version_is_pyproject_s():
    import re

    import sctc

    text = (ROOT / "pyproject.toml").read_text()
    assert sctc.__version__ == re.search(r'^version = "([^"]+)"', text, re.M).group(1)

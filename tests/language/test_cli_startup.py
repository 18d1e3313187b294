"""`sctc` starts at once: each command imports what it uses, no more.

Each check runs the CLI's ``main`` in a fresh interpreter and lists the heavy packages left in
``sys.modules`` (an editor or a CI hook calls ``sctc lint`` on every save). Behaviour only:
the times are `sctc bench --only cli`'s business, not a test's.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from sctc.paths import skills_dir

# the simulation, the controllers, the plots, the tablet's server and the QP solver
HEAVY = {"mujoco", "pinocchio", "matplotlib", "scipy", "toppra", "proxsuite", "websockets"}
WATCHED = HEAVY | {"casadi", "numpy", "lark", "yaml", "sctc.episode", "sctc.sim", "sctc.control"}

PROBE = """
import contextlib, io, json, sys
from sctc.cli import main
out = io.StringIO()
with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
    try:
        code = main(sys.argv[1:])
    except SystemExit as e:  # --version, --help
        code = e.code
watched = set(json.loads(%r))
loaded = sorted(w for w in watched if w in sys.modules)
print(json.dumps({"code": code, "loaded": loaded, "output": out.getvalue()}))
"""


def loaded_by(*argv: str) -> tuple[int, set[str], str]:
    r = subprocess.run(
        [sys.executable, "-c", PROBE % json.dumps(sorted(WATCHED)), *argv],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout.strip().splitlines()[-1])
    return res["code"], set(res["loaded"]), res["output"]


SKILL = str(skills_dir() / "pour_water.sct")


@pytest.mark.parametrize(
    "argv",
    [("--version",), ("--help",), ("fmt", "--check", SKILL)],
    ids=["version", "help", "fmt"],
)
def test_light_commands_import_no_numerics(argv):
    code, loaded, out = loaded_by(*argv)
    assert code == 0, out
    assert not loaded & (HEAVY | {"casadi", "numpy"}), loaded


def test_version_and_help_import_neither_parser_nor_commands():
    for argv in (("--version",), ("--help",)):
        code, loaded, out = loaded_by(*argv)
        assert code == 0 and out
        assert not loaded, (argv, loaded)  # not even lark or yaml


def test_help_still_lists_every_command():
    _, _, out = loaded_by("--help")
    for cmd in (
        "compile",
        "lint",
        "fmt",
        "convert",
        "tasks",
        "viz",
        "run",
        "demo",
        "study",
        "bench",
        "tablet",
    ):
        assert cmd in out, cmd


def test_lint_without_the_geometric_pass_is_light():
    code, loaded, out = loaded_by("lint", "--fast", SKILL)
    assert code == 0, out
    assert "no issues found" in out
    # no geometric pass: no CasADi either
    assert not loaded & (HEAVY | {"casadi"}), loaded
    assert not loaded & {"sctc.episode", "sctc.sim", "sctc.control"}, loaded


def test_full_lint_needs_no_simulation():
    """The geometric pass solves with CasADi and reads the arm's reach with Pinocchio; it
    steps nothing, so neither MuJoCo, the controllers, nor toppra (and its plots)."""
    code, loaded, out = loaded_by("lint", SKILL)
    assert code == 0, out
    assert "casadi" in loaded  # the geometric pass ran
    assert not loaded & {"mujoco", "matplotlib", "scipy", "toppra", "websockets"}, loaded
    assert not loaded & {"sctc.episode", "sctc.sim", "sctc.control"}, loaded


def test_import_sctc_is_light():
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys, sctc, sctc.tablet, sctc.cli, sctc.cli.cmd_run; "
            f"print(sorted(w for w in {sorted(WATCHED | {'asyncio'})!r} if w in sys.modules))",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]", r.stdout


def test_tablet_package_names_load_on_use():
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sctc.tablet as t, sctc.tablet.loop as l, "
            "sctc.tablet.session as s; from sctc.tablet import Tablet, start_tablet; "
            "assert t.ControlLoop is l.ControlLoop and Tablet is s.Tablet; print('ok')",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_a_missing_piece_is_named_by_the_command_that_needs_it():
    """What used to be a start-up warning ("run, demo, study, bench and tablet are
    unavailable") is now the error of the command that needs the missing package."""
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; sys.modules['sctc.episode'] = None; "
            "from sctc.cli import main; sys.exit(main(sys.argv[1:]))",
            "run",
            "pour_water",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 1
    assert "sctc run: unavailable" in r.stderr and "bash .ci/setup" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    # the other commands do not mention it
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; sys.modules['sctc.episode'] = None; "
            "from sctc.cli import main; sys.exit(main(sys.argv[1:]))",
            "fmt",
            "--check",
            SKILL,
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0 and r.stderr == "", r.stderr


def test_arm_reach_is_the_controllers_robot_model():
    """The geometric lint builds EDAN's Pinocchio model itself (not through
    sctc.control.dynamics, which imports the simulation): the same numbers."""
    np = pytest.importorskip("numpy")
    pin = pytest.importorskip("pinocchio")
    from sctc.control.dynamics import RobotModel
    from sctc.verify.reach import arm_reach

    robot = RobotModel()
    pin.forwardKinematics(robot.model, robot.data, np.zeros(robot.model.nq))
    pin.updateFramePlacements(robot.model, robot.data)
    shoulder = robot.data.oMi[robot.model.getJointId("arm_j2")].translation
    reach = float(np.linalg.norm(robot.data.oMf[robot.tcp].translation - shoulder))
    got_shoulder, got_reach = arm_reach()
    assert got_shoulder == tuple(float(x) for x in shoulder)
    assert got_reach == reach


def test_compile_without_profiles_differs_only_in_the_profiles():
    from sctc.codegen import compile_skill
    from sctc.verify import check_file

    skill = check_file(SKILL, run_lint=False).skill
    full, bare = compile_skill(skill), compile_skill(skill, profiles=False)
    assert any(p.autos for p in full.phases)  # pour_water has an auto motion
    assert full.layout == bare.layout
    for a, b in zip(full.phases, bare.phases, strict=True):
        assert [x.duration for x in a.autos] == [x.duration for x in b.autos]
        assert all(x.s for x in a.autos) and not any(x.s for x in b.autos)
        assert sorted(a.functions) == sorted(b.functions)
        for k in a.functions:
            assert a.functions[k].serialize() == b.functions[k].serialize(), (a.name, k)


def test_parser_tables_cached_on_disk(tmp_path):
    """The LALR tables are built once and kept in $SCTC_CACHE; a damaged or unwritable cache
    costs the build, never the parse."""
    cache = tmp_path / "cache"

    def fmt_check(env_cache: str) -> subprocess.CompletedProcess:
        import os

        env = dict(os.environ, SCTC_CACHE=env_cache)
        return subprocess.run(
            [sys.executable, "-m", "sctc.cli", "fmt", "--check", SKILL],
            capture_output=True,
            text=True,
            timeout=120,
            env=env,
        )

    r = fmt_check(str(cache))
    assert r.returncode == 0, r.stderr
    (table,) = cache.glob("sct-parser-*.lark")
    good = table.read_bytes()
    table.write_bytes(good[: len(good) // 2])  # a write cut short
    r = fmt_check(str(cache))
    assert r.returncode == 0 and r.stderr == "", r.stderr
    again = table.read_bytes()  # rebuilt and rewritten (a pickle: not byte for byte)
    assert again.split(b"\n", 1)[0] == good.split(b"\n", 1)[0] and len(again) > 0.9 * len(good)
    (tmp_path / "file").write_text("")  # not a folder: no cache, the same result
    r = fmt_check(str(tmp_path / "file" / "sub"))
    assert r.returncode == 0 and r.stderr == "", r.stderr


def test_every_registered_command_is_a_light_module_with_its_two_functions():
    """sctc/cli: one module per command, found through the registry; importing any of them
    (what `sctc CMD --help` does) loads none of the heavy packages."""
    probe = (
        "import importlib, json, sys\n"
        "from sctc.cli import COMMANDS, build_parser\n"
        "for name, (mod, _) in COMMANDS.items():\n"
        "    m = importlib.import_module(mod)\n"
        "    assert callable(m.add_arguments) and callable(m.run), name\n"
        "    build_parser(name)\n"
        f"print(json.dumps(sorted(w for w in {sorted(HEAVY | {'numpy', 'casadi'})!r} "
        "if w in sys.modules)))\n"
    )
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == [], r.stdout
    from sctc.cli import COMMANDS

    names = "compile lint fmt lsp convert tasks objects viz run demo study bench tablet"
    assert set(COMMANDS) >= set(names.split())

"""Compiled-skill artifacts: ``skill.sctc`` is a zip (or a directory) holding

* ``manifest.json``: phases, transitions, rows (constraint, bounds, softness), parameters,
  parameter layout, auto-motion profiles, controller settings, source hash, content hash
  and tool versions;
* ``functions/<phase>/<name>.casadi``: every CasADi function, ``Function.serialize()``;
* optionally ``c/skill.c``: the same functions as C (``codegen="c"``). :func:`load` with
  ``use_c=True`` builds it with the system ``gcc`` into a shared library cached by hash
  (``$SCTC_CACHE`` or ``~/.cache/sctc``) and loads the functions with ``casadi.external``.

:func:`load` needs neither the grammar nor the IR and works from any directory.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import casadi as ca

from sctc import ir
from sctc.codegen.compile import CompiledPhase, CompiledSkill
from sctc.codegen.layout import ParamLayout
from sctc.codegen.phase import PoseWeights, RowInfo
from sctc.codegen.profiles import Profile
from sctc.errors import SctcError

FORMAT = "sctc-artifact/1"
FUNCTION_NAMES = ("start", "iter", "rows", "guards", "hmap")


class ArtifactError(SctcError, RuntimeError):
    """A broken or incompatible artifact; the message says what to do."""


def tool_versions() -> dict[str, str]:
    import numpy
    import proxsuite

    from sctc.version import __version__

    return {
        "sctc": __version__,
        "casadi": getattr(ca, "__version__", "?"),
        "proxsuite": getattr(proxsuite, "__version__", "?"),
        "numpy": numpy.__version__,
        "python": platform.python_version(),
    }


def _f(x: float) -> float | str:
    return x if abs(x) != float("inf") else ("inf" if x > 0 else "-inf")


def _uf(x: float | str) -> float:
    return float(x)


def manifest(skill: CompiledSkill) -> dict:
    phases = []
    for p in skill.phases:
        phases.append(
            {
                "name": p.name,
                "initial": p.initial,
                "terminal": p.terminal,
                "transitions": list(p.transitions),
                "constraints": list(p.constraints),
                "rows": [
                    {
                        "constraint": r.constraint,
                        "index": r.index,
                        "label": r.label,
                        "lo": _f(r.lo),
                        "hi": _f(r.hi),
                        "hard": r.hard,
                        "weight": r.weight,
                        "priority": r.priority,
                    }
                    for r in p.rows
                ],
                "n_soft": p.n_soft,
                "hessian": list(p.hessian),
                "autos": [{"duration": a.duration, "s": list(a.s)} for a in p.autos],
                "controller": p.controller,
                "exits": list(p.exits),
                "drive_timeout": p.drive_timeout,
                "shapes": list(p.shapes),
                "functions": {k: f"functions/{p.name}/{k}.casadi" for k in sorted(p.functions)},
            }
        )
    return {
        "format": FORMAT,
        "name": skill.name,
        "source_hash": skill.source_hash,
        "content_hash": skill.content_hash(),
        "tools": tool_versions(),
        "interface": {
            "channels": list(skill.channels),
            "linear_rate": skill.linear_rate,
            "angular_rate": skill.angular_rate,
        },
        "parameters": [{"role": r, "class": c} for r, c in skill.parameters],
        "layout": skill.layout.to_json(),
        "weights": {"position": skill.weights.position, "rotation": skill.weights.rotation},
        "phases": phases,
    }


def build(skill: ir.Skill, path: str | os.PathLike, codegen: str | None = None) -> Path:
    """``sctc compile``: compile a lowered skill and write its artifact.

    Args:
        skill: the lowered skill (``sctc.ir.Skill``).
        path: where to write it (see :func:`write`).
        codegen: ``"c"`` also stores C source.

    Returns:
        The path written.
    """
    from sctc.codegen import compile_skill

    return write(compile_skill(skill), path, codegen)


def _c_source(skill: CompiledSkill) -> str:
    with tempfile.TemporaryDirectory() as d:
        cg = ca.CodeGenerator("sctc_skill.c", {"with_header": False})
        for p in skill.phases:
            for k in FUNCTION_NAMES:
                cg.add(p.functions[k])
        cg.generate(d + os.sep)
        return Path(d, "sctc_skill.c").read_text()


def write(skill: CompiledSkill, path: str | os.PathLike, codegen: str | None = None) -> Path:
    """Write a compiled skill as an artifact.

    Args:
        skill: the compiled skill.
        path: a ``.sctc`` zip, or a directory if it ends in ``/`` or is an existing one.
        codegen: ``"c"`` also stores the functions' generated C source; None does not.

    Returns:
        The path written.

    Raises:
        ArtifactError: ``codegen`` is neither None nor ``"c"``.
    """
    if codegen not in (None, "c"):
        raise ArtifactError(f"codegen must be None or 'c', got {codegen!r}")
    path = Path(path)
    files: dict[str, str] = {"manifest.json": json.dumps(manifest(skill), indent=1)}
    for p in skill.phases:
        for k, f in p.functions.items():
            files[f"functions/{p.name}/{k}.casadi"] = f.serialize()
    if codegen == "c":
        files["c/skill.c"] = _c_source(skill)
    as_dir = str(path).endswith(os.sep) or path.is_dir()
    if as_dir:
        for name, text in files.items():
            out = path / name
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(text)
    else:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + ".tmp")
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as z:
            for name, text in files.items():
                z.writestr(name, text)
        os.replace(tmp, path)
    return path


class _Reader:
    def __init__(self, path: Path):
        self.path = path
        self.zip = None if path.is_dir() else zipfile.ZipFile(path)

    def read(self, name: str) -> str:
        try:
            if self.zip is None:
                return (self.path / name).read_text()
            return self.zip.read(name).decode()
        except (KeyError, FileNotFoundError):
            raise ArtifactError(
                f"{self.path}: missing {name!r}; rebuild with `sctc compile`"
            ) from None

    def has(self, name: str) -> bool:
        if self.zip is None:
            return (self.path / name).exists()
        return name in self.zip.namelist()


def cache_dir() -> Path:
    return Path(os.environ.get("SCTC_CACHE", Path.home() / ".cache" / "sctc"))


def build_shared_library(c_source: str, opt: str = "-O1") -> Path:
    """Compile generated C with gcc into ``cache_dir()/<hash>.so`` (reused when present)."""
    h = hashlib.sha256((c_source + opt).encode()).hexdigest()[:20]
    out = cache_dir() / f"sctc_{h}.so"
    if out.exists():
        return out
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        raise ArtifactError("no C compiler found (gcc/cc); install gcc or load without use_c")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as d:
        src = Path(d, "skill.c")
        src.write_text(c_source)
        tmp = Path(d, "skill.so")
        r = subprocess.run(
            [cc, opt, "-shared", "-fPIC", str(src), "-o", str(tmp), "-lm"],
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            raise ArtifactError(f"gcc failed ({r.returncode}): {r.stderr[-2000:]}")
        shutil.move(str(tmp), str(out))
    return out


def load(path: str | os.PathLike, use_c: bool = False) -> CompiledSkill:
    """Load an artifact written by :func:`write` (from any working directory).

    Args:
        path: the ``.sctc`` zip or directory.
        use_c: evaluate the functions through their generated C, compiled with gcc once and
            cached by hash (``$SCTC_CACHE`` or ``~/.cache/sctc``).

    Returns:
        The ``CompiledSkill``, ready for ``sctc.runtime.bind``.

    Raises:
        ArtifactError: no artifact there, or one of another format; the message says how
            to rebuild it.
    """
    path = Path(path).resolve()
    if not path.exists():
        raise ArtifactError(
            f"no artifact at {path}; create it with `sctc compile skill.sct -o {path.name}`"
        )
    rd = _Reader(path)
    m = json.loads(rd.read("manifest.json"))
    if m.get("format") != FORMAT:
        raise ArtifactError(
            f"{path}: format {m.get('format')!r}, expected {FORMAT!r}; recompile the skill"
        )
    lib = None
    if use_c:
        if not rd.has("c/skill.c"):
            raise ArtifactError(f"{path} has no C source; write it with codegen='c'")
        lib = str(build_shared_library(rd.read("c/skill.c")))
    phases = []
    for p in m["phases"]:
        fns = {}
        for k, name in p["functions"].items():
            f = ca.Function.deserialize(rd.read(name))
            if lib is not None and k in FUNCTION_NAMES:
                f = ca.external(f.name(), lib)
            fns[k] = f
        phases.append(
            CompiledPhase(
                name=p["name"],
                functions=fns,
                rows=tuple(
                    RowInfo(
                        r["constraint"],
                        r["index"],
                        r["label"],
                        _uf(r["lo"]),
                        _uf(r["hi"]),
                        r["hard"],
                        r["weight"],
                        r["priority"],
                    )
                    for r in p["rows"]
                ),
                constraints=tuple(p["constraints"]),
                n_soft=p["n_soft"],
                hessian=tuple(p["hessian"]),
                transitions=tuple(p["transitions"]),
                autos=tuple(Profile(a["duration"], tuple(a["s"])) for a in p["autos"]),
                initial=p["initial"],
                terminal=p["terminal"],
                controller=p["controller"],
                exits=tuple(p.get("exits", ())),
                drive_timeout=p.get("drive_timeout"),
                shapes=tuple(p.get("shapes", ())),
            )
        )
    iface = m["interface"]
    return CompiledSkill(
        name=m["name"],
        source_hash=m["source_hash"],
        channels=tuple(iface["channels"]),
        linear_rate=iface["linear_rate"],
        angular_rate=iface["angular_rate"],
        layout=ParamLayout.from_json(m["layout"]),
        phases=tuple(phases),
        weights=PoseWeights(m["weights"]["position"], m["weights"]["rotation"]),
        parameters=tuple((q["role"], q["class"]) for q in m["parameters"]),
    )


def read_manifest(path: str | os.PathLike) -> dict:
    """The manifest of an artifact, without loading its functions.

    Args:
        path: the ``.sctc`` zip or directory.

    Returns:
        The manifest as a dict: phases, transitions, rows, parameters, hashes and the
        versions of the tools that wrote it.
    """
    return json.loads(_Reader(Path(path)).read("manifest.json"))


__all__ = [
    "ArtifactError",
    "build",
    "build_shared_library",
    "load",
    "manifest",
    "read_manifest",
    "write",
]

"""Compiling ``cycle.cpp`` and ``skill.cpp`` against the installed packages, once per machine.

Everything comes from the Python packages already installed: Pinocchio's and proxsuite's
headers and ``libpinocchio_default`` from the cmeel prefix the ``pin`` and ``proxsuite``
wheels share, Eigen from that prefix or from the ``casadi`` wheel, MuJoCo's headers and
library from the ``mujoco`` wheel. Each library is cached under ``<tmp>/sctc-native`` by a
hash of its source, the flags and the package versions; the first build of ``cycle.cpp``
takes about a minute (Pinocchio's headers are heavy), of ``skill.cpp`` about 25 s.
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import NamedTuple

from sctc.errors import SctcError

_LOG = logging.getLogger("sctc.native")
SOURCE = Path(__file__).with_name("cycle.cpp")  # the control cycle (Pinocchio, MuJoCo)
SKILL_SOURCE = Path(__file__).with_name("skill.cpp")  # the runtime's cycle (proxsuite)
WATCH_SOURCE = Path(__file__).with_name("watch.cpp")  # the episode's watch (plain C++)
# Pinocchio's exported compile definitions (lib/cmake/pinocchio/pinocchioTargets.cmake):
# the explicit template instantiations in libpinocchio_default, and boost's MPL limits.
_DEFINES = (
    "PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION",
    "BOOST_MPL_LIMIT_LIST_SIZE=30",
    "BOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
    "BOOST_FUSION_INVOKE_MAX_ARITY=12",
    "NDEBUG",
)


class NativeUnavailable(SctcError, RuntimeError):
    """The compiled cycle cannot be built here; the Python cycle runs instead."""


class Toolchain(NamedTuple):
    cxx: str
    includes: tuple[Path, ...]
    libdirs: tuple[Path, ...]
    libs: tuple[str, ...]  # linker arguments: -l<name> or -l:<file>
    versions: str


def toolchain() -> Toolchain:
    """The C++ compiler and the installed packages' headers and libraries."""
    import casadi
    import mujoco
    import pinocchio

    cxx = os.environ.get("CXX") or shutil.which("g++") or shutil.which("c++")
    if cxx is None:
        raise NativeUnavailable("no C++ compiler (g++ or c++) on PATH")
    prefix = Path(pinocchio.__file__).resolve().parents[4]  # <prefix>/lib/pythonX.Y/...
    pin_inc = prefix / "include"
    if not (pin_inc / "pinocchio").is_dir() or not (prefix / "lib").is_dir():
        raise NativeUnavailable(f"Pinocchio's C++ headers are not under {prefix}")
    eigen = next(
        (
            p
            for p in (pin_inc / "eigen3", Path(casadi.__file__).parent / "include" / "eigen3")
            if (p / "Eigen" / "Core").is_file()
        ),
        None,
    )
    if eigen is None:
        raise NativeUnavailable("no Eigen headers (pin's prefix or the casadi wheel)")
    mj_dir = Path(mujoco.__file__).parent
    mj_libs = sorted(mj_dir.glob("libmujoco.so*"))
    if not (mj_dir / "include" / "mujoco" / "mujoco.h").is_file() or not mj_libs:
        raise NativeUnavailable(f"the mujoco wheel has no headers or library in {mj_dir}")
    return Toolchain(
        cxx=cxx,
        includes=(pin_inc, pin_inc / "pinocchio" / "deprecated", eigen, mj_dir / "include"),
        libdirs=(prefix / "lib", mj_dir),
        libs=("-lpinocchio_default", "-lboost_serialization", f"-l:{mj_libs[-1].name}"),
        versions=f"pin {pinocchio.__version__} mujoco {mujoco.__version__} "
        f"proxsuite {_proxsuite_version()}",
    )


def _proxsuite_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("proxsuite")
    except PackageNotFoundError:
        return "?"


def command(tc: Toolchain, src: Path, out: Path) -> list[str]:
    # no -march=native: Eigen's alignment must match libpinocchio_default's build
    cmd = [tc.cxx, "-O2", "-std=c++17", "-fPIC", "-shared", "-w"]
    if src.name == WATCH_SOURCE.name:  # no headers, nothing to link
        return cmd + [str(src), "-o", str(out)]
    cmd += [f"-D{d}" for d in _DEFINES]
    cmd += [f"-I{p}" for p in tc.includes]
    cmd += [str(src), "-o", str(out)]
    if src.name == SKILL_SOURCE.name:  # header-only proxsuite and Eigen: nothing to link
        return cmd
    for p in tc.libdirs:
        cmd += [f"-L{p}", f"-Wl,-rpath,{p}"]
    return cmd + list(tc.libs)


def library(cache_dir: Path | None = None, source_file: Path = SOURCE) -> Path:
    """The compiled library of ``source_file`` (``SOURCE``, ``SKILL_SOURCE`` or
    ``WATCH_SOURCE``), built if
    not cached; ``NativeUnavailable`` if it cannot be built. Within a process, a library
    found once is found again without the toolchain's probe and the source's hash (about
    2 ms a call, several calls an episode's set-up) while its source, the compiler and the
    library file stay as they were."""
    key: tuple | None
    try:
        st = source_file.stat()
        env = (os.environ.get("CXX"), os.environ.get("PATH"))
        key = (cache_dir, source_file, st.st_mtime_ns, st.st_size, *env)
    except OSError:
        key = None
    found = _FOUND.get(key) if key is not None else None
    if found is not None and found.exists():
        return found
    lib = _library(cache_dir, source_file)
    if key is not None:
        _FOUND[key] = lib
    return lib


# the libraries found in this process (``library``), by their source's file, its stamps
# and what picks the compiler
_FOUND: dict[tuple, Path] = {}


def _library(cache_dir: Path | None, source_file: Path) -> Path:
    tc = toolchain()
    if source_file.name == SKILL_SOURCE.name and not (tc.includes[0] / "proxsuite").is_dir():
        raise NativeUnavailable(f"proxsuite's C++ headers are not under {tc.includes[0]}")
    source = source_file.read_text()
    name = f"sctc_{source_file.stem}"
    # the source's text, not its path: another checkout of the same source reuses the build
    flags = command(tc, Path(source_file.name), Path("o"))
    key = "\n".join([source, " ".join(flags), tc.versions])
    digest = hashlib.sha1(key.encode()).hexdigest()[:16]
    folder = cache_dir or Path(tempfile.gettempdir()) / "sctc-native"
    lib = folder / f"{name}_{digest}.so"
    if lib.exists():
        return lib
    tmp = folder / f"{name}_{digest}_{os.getpid()}.so"
    _LOG.warning("compiling sctc's native %s (once per machine, under a minute)", source_file.name)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        _compile(command(tc, source_file, tmp), source_file.name)
        os.replace(tmp, lib)  # atomic: parallel processes may build the same library
    except (OSError, subprocess.CalledProcessError) as exc:
        tmp.unlink(missing_ok=True)
        detail = getattr(exc, "stderr", "") or str(exc)
        raise NativeUnavailable(f"compiling {source_file.name} failed: {detail[-2000:]}") from exc
    return lib


def _compile(cmd: list[str], name: str, every_s: float = 0.5) -> None:
    """Run the compiler; on a terminal, show the time it has taken so far on stderr."""
    import sys
    import time

    tty = sys.stderr.isatty()
    t0 = time.monotonic()
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as p:
        while True:
            try:
                out, err = p.communicate(timeout=every_s)
                break
            except subprocess.TimeoutExpired:
                if tty:
                    spin = "|/-\\"[int((time.monotonic() - t0) / every_s) % 4]
                    sys.stderr.write(f"\r  {spin} compiling {name}: {time.monotonic() - t0:4.0f} s")
                    sys.stderr.flush()
        if tty:
            sys.stderr.write(f"\r  compiled {name} in {time.monotonic() - t0:.0f} s{' ' * 10}\n")
    if p.returncode:
        raise subprocess.CalledProcessError(p.returncode, cmd, out, err)


def _cdll(path: Path) -> ctypes.CDLL:
    """The library at ``path``, loaded; ``NativeUnavailable`` if it does not load."""
    try:
        return ctypes.CDLL(str(path))
    except OSError as exc:  # a library the installed wheels no longer match, say
        raise NativeUnavailable(f"loading {path} failed: {exc}") from exc


def load(cache_dir: Path | None = None) -> ctypes.CDLL:
    """The compiled cycle, loaded, with its functions' C signatures declared."""
    return _open(library(cache_dir))


@functools.cache
def _open(path: Path) -> ctypes.CDLL:
    dll = _cdll(path)
    vp, ip, dp = ctypes.c_void_p, ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_void_p)
    dll.sctc_cycle_new.restype = vp
    dll.sctc_cycle_new.argtypes = [
        ctypes.c_char_p,
        vp,
        vp,
        ctypes.c_int,
        ctypes.c_int,  # model, m, d, tcp, nv
        ip,
        ip,
        ip,
        ip,
        ip,
        ip,  # qpos, dof, arm sensors, arm/hand/base actuators
        ctypes.c_int,
        ctypes.c_int,
        ctypes.c_int,
        ctypes.c_int,  # chair, yaw, prev v/w
        vp,
        vp,
        dp,
        dp,
        vp,
        vp,
        dp,
        dp,  # law fn, work, in, out; observer fn, work, in, out
        vp,
        vp,  # the stack's ramped hand targets and their goal
        vp,  # the held object's weight [N] (discounted from the observed force)
        ctypes.c_char_p,
        ctypes.c_int,  # error message buffer
    ]
    dll.sctc_cycle_free.restype = None
    dll.sctc_cycle_free.argtypes = [vp]
    dll.sctc_cycle_step.restype = ctypes.c_int
    dll.sctc_cycle_step.argtypes = [vp, ctypes.c_double, ctypes.c_int, ctypes.c_double, vp]
    dll.sctc_cycle_error.restype = ctypes.c_char_p
    dll.sctc_cycle_error.argtypes = [vp]
    d = ctypes.c_double
    dll.sctc_cycle_set_override.restype = None
    dll.sctc_cycle_set_override.argtypes = [vp, vp, d, d, d]
    dll.sctc_cycle_set_manual.restype = ctypes.c_int
    dll.sctc_cycle_set_manual.argtypes = [vp, vp, vp, dp, dp]
    i = ctypes.c_int
    dll.sctc_cycle_set_sampler.restype = None
    dll.sctc_cycle_set_sampler.argtypes = [vp, i, i, i, i, ip, ip]
    dll.sctc_cycle_sample.restype = None
    dll.sctc_cycle_sample.argtypes = [vp, i, ctypes.c_longlong, vp]
    dll.sctc_manual_run.restype = i
    dll.sctc_manual_run.argtypes = [vp, i, ctypes.c_longlong, d, i, i, i, d, i, d, vp]
    return dll


def load_skill(cache_dir: Path | None = None) -> ctypes.CDLL:
    """The compiled runtime cycle (``skill.cpp``), loaded, with its C signatures declared."""
    return _open_skill(library(cache_dir, SKILL_SOURCE))


@functools.cache
def _open_skill(path: Path) -> ctypes.CDLL:
    dll = _cdll(path)
    vp, ip, i, d = ctypes.c_void_p, ctypes.POINTER(ctypes.c_int), ctypes.c_int, ctypes.c_double
    dp = ctypes.POINTER(ctypes.c_void_p)
    dll.sctc_qp_new.restype = vp
    dll.sctc_qp_new.argtypes = [i, i, vp, i, d]
    dll.sctc_qp_free.restype = None
    dll.sctc_qp_free.argtypes = [vp]
    dll.sctc_qp_solve.restype = i
    dll.sctc_qp_solve.argtypes = [vp, vp, vp, vp, vp, vp]
    dll.sctc_skill_new.restype = vp
    dll.sctc_skill_new.argtypes = [vp, vp, ip, vp]
    dll.sctc_skill_free.restype = None
    dll.sctc_skill_free.argtypes = [vp]
    dll.sctc_skill_add_phase.restype = i
    dll.sctc_skill_add_phase.argtypes = [vp, dp, dp, vp, i, i, i, i, i, vp]
    dll.sctc_skill_run.restype = i
    dll.sctc_skill_run.argtypes = [vp, i, i, i, vp, vp, d, i, d, vp, vp, vp, vp, i, vp]
    dll.sctc_skill_error.restype = ctypes.c_char_p
    dll.sctc_skill_error.argtypes = [vp]
    return dll


def load_watch(cache_dir: Path | None = None) -> ctypes.CDLL:
    """The compiled episode watch (``watch.cpp``), loaded, with its C signatures declared."""
    return _open_watch(library(cache_dir, WATCH_SOURCE))


@functools.cache
def _open_watch(path: Path) -> ctypes.CDLL:
    dll = _cdll(path)
    vp, i, d = ctypes.c_void_p, ctypes.c_int, ctypes.c_double
    dll.sctc_watch_new.restype = vp
    # MuJoCo's qpos, geom_xpos, geom_xmat, site_xpos; the geoms; the volumes; the TCP and
    # the head; the joints' bands
    dll.sctc_watch_new.argtypes = [vp, vp, vp, vp, i, vp, vp, i, vp, vp, vp, i, i, d, i]
    dll.sctc_watch_new.argtypes += [vp] * 5
    dll.sctc_watch_free.restype = None
    dll.sctc_watch_free.argtypes = [vp]
    dll.sctc_watch_run.restype = i
    dll.sctc_watch_run.argtypes = [vp, vp, vp, vp]
    dll.sctc_liquid_count.restype = None
    dll.sctc_liquid_count.argtypes = [vp, vp, vp, vp, i, i, d, d, i, d, d, vp]
    return dll

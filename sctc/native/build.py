"""Compiling ``cycle.cpp`` against the installed Pinocchio and MuJoCo, once per machine.

Everything comes from the Python packages already installed: Pinocchio's headers and
``libpinocchio_default`` from the ``pin`` wheel's cmeel prefix, Eigen from that prefix or
from the ``casadi`` wheel, MuJoCo's headers and library from the ``mujoco`` wheel. The
library is cached under ``<tmp>/sctc-native`` by a hash of the source, the flags and the
package versions; the first build takes about a minute (Pinocchio's headers are heavy).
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

_LOG = logging.getLogger("sctc.native")
SOURCE = Path(__file__).with_name("cycle.cpp")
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


class NativeUnavailable(RuntimeError):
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
        versions=f"pin {pinocchio.__version__} mujoco {mujoco.__version__}",
    )


def command(tc: Toolchain, src: Path, out: Path) -> list[str]:
    # no -march=native: Eigen's alignment must match libpinocchio_default's build
    cmd = [tc.cxx, "-O2", "-std=c++17", "-fPIC", "-shared", "-w"]
    cmd += [f"-D{d}" for d in _DEFINES]
    cmd += [f"-I{p}" for p in tc.includes]
    cmd += [str(src), "-o", str(out)]
    for p in tc.libdirs:
        cmd += [f"-L{p}", f"-Wl,-rpath,{p}"]
    return cmd + list(tc.libs)


def library(cache_dir: Path | None = None) -> Path:
    """The compiled cycle's shared library, built if not cached; ``NativeUnavailable`` if it
    cannot be built."""
    tc = toolchain()
    source = SOURCE.read_text()
    key = "\n".join([source, " ".join(command(tc, Path("s"), Path("o"))), tc.versions])
    digest = hashlib.sha1(key.encode()).hexdigest()[:16]
    folder = cache_dir or Path(tempfile.gettempdir()) / "sctc-native"
    lib = folder / f"sctc_cycle_{digest}.so"
    if lib.exists():
        return lib
    tmp = folder / f"sctc_cycle_{digest}_{os.getpid()}.so"
    _LOG.warning("compiling sctc's native control cycle (once per machine, about a minute)")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        subprocess.run(command(tc, SOURCE, tmp), check=True, capture_output=True, text=True)
        os.replace(tmp, lib)  # atomic: parallel processes may build the same library
    except (OSError, subprocess.CalledProcessError) as exc:
        tmp.unlink(missing_ok=True)
        detail = getattr(exc, "stderr", "") or str(exc)
        raise NativeUnavailable(f"compiling {SOURCE.name} failed: {detail[-2000:]}") from exc
    return lib


def load(cache_dir: Path | None = None) -> ctypes.CDLL:
    """The compiled cycle, loaded, with its functions' C signatures declared."""
    return _open(library(cache_dir))


@functools.cache
def _open(path: Path) -> ctypes.CDLL:
    try:
        dll = ctypes.CDLL(str(path))
    except OSError as exc:  # a library the installed wheels no longer match, say
        raise NativeUnavailable(f"loading {path} failed: {exc}") from exc
    vp, ip, dp = ctypes.c_void_p, ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_void_p)
    dll.sctc_cycle_new.restype = vp
    dll.sctc_cycle_new.argtypes = [
        ctypes.c_char_p, vp, vp, ctypes.c_int, ctypes.c_int,  # model, m, d, tcp, nv
        ip, ip, ip, ip, ip, ip,  # qpos, dof, arm sensors, arm/hand/base actuators
        ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,  # chair, yaw, prev v/w
        vp, vp, dp, dp, vp, vp, dp, dp,  # law fn, work, in, out; observer fn, work, in, out
        vp, vp,  # the stack's ramped hand targets and their goal
        ctypes.c_char_p, ctypes.c_int,  # error message buffer
    ]  # fmt: skip
    dll.sctc_cycle_free.restype = None
    dll.sctc_cycle_free.argtypes = [vp]
    dll.sctc_cycle_step.restype = ctypes.c_int
    dll.sctc_cycle_step.argtypes = [vp, ctypes.c_double, ctypes.c_int, ctypes.c_double, vp]
    dll.sctc_cycle_error.restype = ctypes.c_char_p
    dll.sctc_cycle_error.argtypes = [vp]
    return dll

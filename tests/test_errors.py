"""One root exception: every exception class sctc defines derives from SctcError."""

import importlib
import inspect
import pkgutil

import sctc
from sctc.errors import SctcError


def test_every_sctc_exception_derives_from_the_root():
    found = []
    for mod in pkgutil.walk_packages(sctc.__path__, "sctc."):
        if mod.name.endswith("__main__"):  # runs the command line when imported
            continue
        module = importlib.import_module(mod.name)
        for _, cls in inspect.getmembers(module, inspect.isclass):
            if issubclass(cls, BaseException) and cls.__module__ == module.__name__:
                found.append(cls)
    assert len(found) >= 20
    strays = [f"{c.__module__}.{c.__name__}" for c in found if not issubclass(c, SctcError)]
    assert not strays, strays


def test_the_builtin_bases_are_kept():
    from sctc.episode import EpisodeError
    from sctc.native.build import NativeUnavailable

    assert issubclass(EpisodeError, ValueError) and issubclass(NativeUnavailable, RuntimeError)

"""sctc: the Shared Control Template compiler."""

from sctc.version import __version__


def load(path, use_c: bool = False):
    """Load a compiled skill artifact (``sctc compile -o skill.sctc``); no grammar needed."""
    from sctc.artifact import load as _load

    return _load(path, use_c=use_c)


__all__ = ["__version__", "load"]

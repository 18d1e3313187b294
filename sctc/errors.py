"""The root of sctc's exceptions.

Every exception sctc raises derives from :class:`SctcError`, so that a caller embedding sctc
can catch them all in one place (``except SctcError``). Each also keeps the builtin base its
callers relied on before (``ValueError``, ``RuntimeError``), as its second base.
"""

from __future__ import annotations


class SctcError(Exception):
    """An error from sctc (a bad skill or world file, a start the arm cannot reach, a missing
    extra, a native build that failed); its message says what to do."""

"""CasADi functions bound once to numpy arrays (``Function.buffer()``): a call then reads
its inputs and writes its outputs in place, ~1 us instead of ~40 us from numpy."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import casadi as ca
import numpy as np


def bind(
    fn: ca.Function, args: Sequence[np.ndarray], results: Sequence[np.ndarray]
) -> tuple[Any, Callable[[], None]]:
    """Bind ``fn``'s inputs and outputs to arrays, in order.

    Args:
        fn: the CasADi function.
        args: one contiguous float64 array per input, of the input's size (CasADi reads
            column-major: a 4x4 input is a 16-array in Fortran order).
        results: one contiguous float64 array per output that is read.

    Returns:
        The buffer (keep it alive as long as the arrays are used) and the call that
        evaluates ``fn`` into ``results``.
    """
    buf, call = fn.buffer()
    # CasADi's stubs ask for a size; its binding takes the buffer's own (numpy arrays)
    for i, a in enumerate(args):
        buf.set_arg(i, memoryview(a))  # type: ignore[call-arg, arg-type]
    for i, r in enumerate(results):
        buf.set_res(i, memoryview(r))  # type: ignore[call-arg, arg-type]
    return buf, call

"""The 1 kHz control cycle compiled to C++ (``cycle.cpp``), built once per machine.

``NativeCycle`` runs ``ControllerStack.step`` with ``Simulation.state/apply/step`` in one C++
call per cycle, on the stack's own buffers: the same simulation as the Python cycle, bit for
bit, in about two thirds of the time. ``sctc.native.loop.run_closed_loop`` uses it where it can
be built (a C++ compiler and the pin and mujoco wheels' headers), the Python cycle otherwise.
"""

from sctc.native.build import NativeUnavailable
from sctc.native.cycle import NativeCycle, native_cycle

__all__ = ["NativeCycle", "NativeUnavailable", "native_cycle"]

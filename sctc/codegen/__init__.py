"""IR -> CasADi: per-phase functions for mapping (Algorithm 1), constraints and guards."""

from sctc.codegen.compile import CompiledPhase, CompiledSkill, compile_skill
from sctc.codegen.layout import ParamLayout
from sctc.codegen.lower import LoweringError, Scope
from sctc.codegen.phase import PoseWeights, RowInfo

__all__ = [
    "CompiledPhase",
    "CompiledSkill",
    "LoweringError",
    "ParamLayout",
    "PoseWeights",
    "RowInfo",
    "Scope",
    "compile_skill",
]

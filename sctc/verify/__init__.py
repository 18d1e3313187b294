"""Verification of the lowered skill (the IR), before it runs: the deep lint (what the
phases' constraints and mappings leave free or hold fixed) and the geometric lint (which
poses the hard constraints allow, solved over sampled worlds, within the arm's reach).

``check_file`` runs the whole chain on a file: the front end, lowering and these checks.
They run after lowering (``sctc.lower``) and, for the geometric lint, after code generation
(``sctc.codegen``), on the compiled constraint functions the runtime will use.
"""

from sctc.verify.check import CheckResult, check_file

__all__ = ["CheckResult", "check_file"]

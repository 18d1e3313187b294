"""The paper's YAML as its Listings 1 and 2 show it: a file of only ``input_mapping`` and
``active_constraints``, imported as a one-phase skill whose roles are the object classes it
names (done on the trigger)."""

from __future__ import annotations

from pathlib import Path

from sctc.diagnostics import did_you_mean
from sctc.frontend.parse import ast as A
from sctc.frontend.yamlskill.blocks import Blocks
from sctc.frontend.yamlskill.values import (
    _fail,
)
from sctc.located_yaml import LV

LISTING_KEYS = {"input_mapping", "active_constraints"}


def is_listing(root: LV) -> bool:
    """True if ``root`` (a mapping) is a listing: only the listings' keys, no ``skill``."""
    d = root.value
    return "skill" not in d and bool(set(d) & LISTING_KEYS) and not set(d) - LISTING_KEYS


class ListingImporter(Blocks):
    """A listing file -> a one-phase skill AST."""

    def skill(self, root: LV) -> A.Module:
        """A file holding only ``input_mapping`` and/or ``active_constraints`` (Listings 1, 2)."""
        self.listing = True
        body: list[A.Stmt] = []
        if "input_mapping" in root.value:
            body += self.mappings(root.value["input_mapping"])
        if "active_constraints" in root.value:
            body += self.constraints(root.value["active_constraints"])
        body.append(
            A.TransitionStmt("done", "success", A.GWord("trigger", None, root.span), root.span)
        )
        params = []
        needs_goal = False
        for role in self.roles:
            if not self.db.has(role):
                _fail(
                    "unknown-class",
                    f"`{role}` is not an object class",
                    root.span,
                    did_you_mean(role, self.db.names),
                )
            params.append(A.Param(role, role, True, root.span))
            needs_goal |= any(
                f.facing_toward and f.facing_toward[0] == "goal"
                for f in self.db.frames(role).values()
            )
        if needs_goal and "goal" not in self.roles:
            params.append(A.Param("goal", "container", False, root.span))
        name = Path(self.path).stem.replace("-", "_").replace(".", "_") or "listing"
        if not name.isidentifier():
            name = "listing"
        phase = A.PhaseDef("main", ("initial",), None, tuple(body), root.span)
        sk = A.SkillDef(name, tuple(params), None, None, (), (phase,), (), root.span)
        return A.Module(self.path, (), (), (sk,), "yaml")

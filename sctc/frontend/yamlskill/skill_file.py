"""sctc's whole-skill YAML: a skill with its parameters, interface, frames and states
(phases), each state's blocks in the paper's vocabulary (docs/yaml.md)."""

from __future__ import annotations

from sctc.diagnostics import did_you_mean
from sctc.frontend.parse import ast as A
from sctc.frontend.yamlskill.blocks import Blocks
from sctc.frontend.yamlskill.values import (
    DOF_UNITS,
    _channel,
    _fail,
    _frame_ref,
    _num,
    _sct_stmt,
)
from sctc.located_yaml import LV

SKILL_KEYS = {
    "skill",
    "doc",
    "parameters",
    "interface",
    "rates",
    "frames",
    "controller",
    "states",
    "imports",
}
STATE_KEYS = {
    "name",
    "initial",
    "terminal",
    "extends",
    "input_mapping",
    "active_constraints",
    "transitions",
    "controller",
    "auto",
    "auto_drive",
    "use",
    "constraints",
}
LISTING_KEYS = {"input_mapping", "active_constraints"}


class SkillImporter(Blocks):
    """A whole-skill YAML file -> the skill AST."""

    def phase(self, name: str, st: LV) -> A.PhaseDef:
        if not st.is_map:
            _fail("yaml-type", f"state `{name}` is a mapping", st.span)
        unknown = set(st.value) - STATE_KEYS
        if unknown:
            k = sorted(unknown)[0]
            _fail(
                "yaml-key",
                f"unknown key `{k}` in state `{name}`",
                st.key_span(k),
                did_you_mean(k, STATE_KEYS),
            )
        flags = []
        if (init := st.get("initial")) is not None and init.value:
            flags.append("initial")
        term = st.get("terminal")
        if term is not None:
            if term.value not in ("success", "abort"):
                _fail("yaml-value", "terminal is success or abort", term.span)
            flags.append(str(term.value))
        body: list[A.Stmt] = []
        uses = st.get("use")
        for u in uses.value if uses is not None else []:
            body.append(_sct_stmt(LV("use " + str(u.value), u.span)))
        if (im := st.get("input_mapping")) is not None:
            body += self.mappings(im)
        if (a := st.get("auto")) is not None:
            frame = _frame_ref(self._need(a, "frame"))
            dof = str(self._need(a, "dof").value)
            if dof not in DOF_UNITS:
                _fail("unknown-dof", f"`{dof}` is not a DoF", a.span)
            body.append(
                A.AutoStmt(
                    A.Ref(frame.parts + (dof,), a.span),
                    _num(self._need(a, "by"), DOF_UNITS[dof]),
                    _num(self._need(a, "within"), "s"),
                    a.span,
                )
            )
        if (a := st.get("auto_drive")) is not None:
            body.append(
                A.AutoDriveStmt(
                    _frame_ref(self._need(a, "to")), _num(self._need(a, "within"), "s"), a.span
                )
            )
        for key in ("active_constraints", "constraints"):
            if (cv := st.get(key)) is not None:
                body += self.constraints(cv)
        if (ctl := st.get("controller")) is not None:
            body += self.controller(ctl)
        trans = st.get("transitions")
        for t in trans.value if trans is not None else []:
            if not t.is_map:
                _fail("yaml-type", "a transition is {to: phase, when: condition}", t.span)
            to = self._need(t, "to")
            outcome = t.get("outcome")
            when = t.get("when")
            body.append(
                A.TransitionStmt(
                    str(to.value),
                    str(outcome.value) if outcome is not None else None,
                    self.guard(when) if when is not None else None,
                    t.span,
                )
            )
        ext = st.get("extends")
        return A.PhaseDef(
            name, tuple(flags), str(ext.value) if ext is not None else None, tuple(body), st.span
        )

    def skill(self, root: LV) -> A.Module:
        d = root.value
        assert isinstance(d, dict)
        unknown = set(d) - SKILL_KEYS
        if unknown:
            k = sorted(unknown)[0]
            _fail(
                "yaml-key",
                f"unknown top-level key `{k}`",
                root.key_span(k),
                did_you_mean(k, SKILL_KEYS | LISTING_KEYS)
                or "a skill has: skill, parameters, interface, frames, states",
            )
        name = self._need(root, "skill")
        params = []
        for pname, pv in d["parameters"].value.items() if "parameters" in d else []:
            if isinstance(pv.value, str):
                params.append(A.Param(pname, pv.value, False, pv.span))
            elif pv.is_map:
                cls = self._need(pv, "class")
                ih = pv.get("in_hand")
                params.append(
                    A.Param(pname, str(cls.value), bool(ih.value) if ih else False, pv.span)
                )
            else:
                _fail(
                    "yaml-type",
                    "a parameter is a class name or {class: ..., in_hand: ...}",
                    pv.span,
                )
        iface = None
        if "interface" in d:
            iv = d["interface"]
            if not iv.is_list:
                _fail("yaml-type", "interface is a list: [x1, x2, x3, trigger]", iv.span)
            iface = A.InterfaceDecl(tuple(_channel(str(x.value)) for x in iv.value), iv.span)
        rates = None
        if "rates" in d:
            rv = d["rates"]
            rates = A.RatesDecl(
                _num(self._need(rv, "linear"), "m/s"),
                _num(self._need(rv, "angular"), "rad/s"),
                rv.span,
            )
        frames = []
        for fname, fv in d["frames"].value.items() if "frames" in d else []:
            base = _frame_ref(self._need(fv, "frame"))
            facing = _frame_ref(fv.get("facing")) if fv.get("facing") is not None else None
            ffrom = fv.get("facing_from")
            off = fv.get("offset")
            rot = fv.get("rotated")
            frames.append(
                A.FrameDef(
                    fname,
                    base,
                    facing,
                    A.Vec(tuple(_num(x) for x in off.value), "m", off.span) if off else None,
                    A.Vec(tuple(_num(x) for x in rot.value), "rad", rot.span) if rot else None,
                    fv.span,
                    _frame_ref(ffrom) if ffrom is not None else None,
                )
            )
        defaults = self.controller(d["controller"]) if "controller" in d else []
        phases = []
        states = d.get("states")
        if states is None:
            _fail("yaml-missing", "`states` is missing", root.span)
        if states.is_map:
            items = list(states.value.items())
        elif states.is_list:
            items = []
            for s in states.value:
                items.append((str(self._need(s, "name").value), s))
        else:
            _fail("yaml-type", "states is a list or a mapping", states.span)
        for sname, sv in items:
            phases.append(self.phase(sname, sv))
        imports = tuple(
            A.Import(str(x.value), x.span) for x in (d["imports"].value if "imports" in d else [])
        )
        sk = A.SkillDef(
            str(name.value),
            tuple(params),
            iface,
            rates,
            tuple(frames),
            tuple(phases),
            tuple(defaults),
            root.span,
        )
        return A.Module(self.path, imports, (), (sk,), "yaml")
